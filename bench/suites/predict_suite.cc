#include "suites/predict_suite.h"

#include <cstdio>
#include <sstream>

#include "rhap/core/parallel.h"
#include "rhap/core/timer.h"
#include "rhap/distance/edt.h"
#include "rhap/distance/grid_field.h"
#include "rhap/io/scene.h"
#include "rhap/prediction/baselines.h"
#include "rhap/prediction/geodesic.h"
#include "rhap/prediction/gp_predictor.h"
#include "rhap/prediction/social_force.h"
#include "rhap/sim/arena.h"
#include "rhap/sim/walker_dataset.h"

namespace rhap::bench {

PredictBenchReport run_predict_bench(const PredictBenchOptions& o) {
  ScopedThreads one(1);
  const auto say = [&](const std::string& s) {
    if (o.progress) o.progress(s);
  };
  say("generating " + std::to_string(o.minutes) + " min of Oxford-IHM-like walkers");
  const auto sdf = distance::signed_distance(io::rasterise2(sim::oxford_ihm_arena()));
  sim::WalkerDatasetParams dp;
  dp.duration_s = o.minutes * 60.0;
  const sim::WalkerDataset data = sim::generate_walker_dataset(sdf, sim::oxford_ihm_goals(), dp, 1);
  prediction::ProtocolParams protocol;
  protocol.resampling = prediction::Resampling::kLinear;
  const int steps = static_cast<int>(std::lround(o.horizon_s / protocol.step_s));
  std::vector<prediction::PredictionProblem> problems =
      prediction::extract_problems(data.dataset, protocol, steps);
  const size_t limit = static_cast<size_t>(o.quick ? 60 : o.max_problems);
  if (problems.size() > limit) problems.resize(limit);
  const auto field = std::make_shared<distance::GridDistanceField2>(sdf);
  const auto paths = std::make_shared<prediction::GoalGeodesics>(
      field, sdf.geometry().min_corner_m(), sdf.geometry().max_corner_m());
  for (auto& pb : problems) {
    pb.scene.goals_m = data.goals_m;
    pb.scene.obstacles = field;
    pb.scene.goal_paths = paths;
  }

  const prediction::CvmPredictor cvm;
  const prediction::SofPredictor sof;
  PredictBenchReport report;
  // Per-person latency: the GP predictor one person at a time; CVM and Sof per scene, divided by
  // its number of people (Sof simulates everyone jointly).
  const auto time_scenes = [&](const std::string& name, const prediction::Predictor& p) {
    say("timing " + name);
    std::vector<double> samples;
    int people = 0;
    for (const auto& pb : problems) {
      people += static_cast<int>(pb.scene.people.size());
      for (int rep = 0; rep < 3; ++rep) {
        Stopwatch sw;
        const auto out = p.predict(pb.scene, steps);
        samples.push_back(sw.elapsed_ms() / static_cast<double>(out.size()));
      }
    }
    PredictBenchRow r;
    r.method = name;
    r.people = people;
    r.median_ms = median(samples);
    r.p99_ms = quantile(samples, 0.99);
    return r;
  };
  report.rows.push_back(time_scenes("cvm", cvm));
  report.rows.push_back(time_scenes("sof", sof));
  // The GP predictor one person at a time: the paper's single hypothesis, the default with one
  // goal hypothesis (plus "none"), and the default with k = 3.
  prediction::GpPredictorParams k1, k3;
  k1.max_goal_hypotheses = 1;
  k3.max_goal_hypotheses = 3;
  const std::pair<std::string, prediction::GpPredictorParams> variants[] = {
      {"rhap-paper", prediction::GpPredictorParams::paper_oxford_ihm()},
      {"rhap-k1", k1},
      {"rhap-k3", k3}};
  for (const auto& [name, params] : variants) {
    const prediction::GpPredictor gp(params);
    say("timing " + name + " (GP predictor)");
    // The walking-path grids are built on first use; warm them so they are not timed.
    for (size_t i = 0; i < problems.front().scene.people.size(); ++i)
      gp.predict_person(problems.front().scene, i, o.horizon_s);
    std::vector<double> samples;
    double iterations = 0.0;
    int people = 0;
    for (const auto& pb : problems) {
      for (size_t i = 0; i < pb.scene.people.size(); ++i) {
        for (int rep = 0; rep < 3; ++rep) {
          Stopwatch sw;
          const prediction::PersonPrediction pp = gp.predict_person(pb.scene, i, o.horizon_s);
          samples.push_back(sw.elapsed_ms());
          if (rep == 0) {
            for (const auto& h : pp.hypotheses) iterations += h.solve.iterations;
            ++people;
          }
        }
      }
    }
    PredictBenchRow r;
    r.method = name;
    r.people = people;
    r.median_ms = median(samples);
    r.p99_ms = quantile(samples, 0.99);
    r.mean_iterations = people > 0 ? iterations / people : 0.0;
    report.rows.push_back(r);
  }
  for (auto& row : report.rows) row.ratio_vs_cvm = row.median_ms / report.rows.front().median_ms;
  report.target_met = report.rows[3].median_ms <= report.target_median_ms &&
                      report.rows[4].median_ms <= report.target_k3_median_ms;
  return report;
}

nlohmann::json to_json(const PredictBenchReport& report) {
  nlohmann::json j;
  for (const auto& r : report.rows)
    j["rows"].push_back({{"method", r.method},
                         {"people", r.people},
                         {"median_ms_per_person", r.median_ms},
                         {"p99_ms_per_person", r.p99_ms},
                         {"mean_lm_iterations", r.mean_iterations},
                         {"ratio_vs_cvm", r.ratio_vs_cvm}});
  j["target"] = {{"what", "rhap median per person (8 s horizon, one core): k = 1, k = 3"},
                 {"required_ms", report.target_median_ms},
                 {"required_k3_ms", report.target_k3_median_ms},
                 {"met", report.target_met}};
  return j;
}

std::string format_table(const PredictBenchReport& report) {
  std::ostringstream s;
  s << "per-person prediction latency, 8 s horizon, one core (Oxford-IHM-like windows)\n"
    << "method      people   median ms    p99 ms   LM iters   median / CVM\n";
  for (const auto& r : report.rows) {
    char b[160];
    std::snprintf(b, sizeof b, "%-10s %7d  %10.4f  %8.4f   %8.1f   %10.1f\n", r.method.c_str(),
                  r.people, r.median_ms, r.p99_ms, r.mean_iterations, r.ratio_vs_cvm);
    s << b;
  }
  s << "target: rhap-k1 median <= " << report.target_median_ms
    << " ms, rhap-k3 <= " << report.target_k3_median_ms
    << " ms per person: " << (report.target_met ? "met" : "NOT met") << "\n";
  return s.str();
}

}  // namespace rhap::bench
