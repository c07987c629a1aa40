// rhap predict eval --dataset PATH [--format atlas|eth|csv] [--goals FILE] [--map MAP.yaml |
//                   --map MAP.png --homography H.txt] [--methods …] [--horizons …] [--json]
//                   [--protocol atlas|atlas-causal] [--k K] [--plot OUT.png] [--shard k/N]
//                   [--out TABLE.json] [--diagnose] [--plot-worst K OUT.png]
//                   [--diagnose-rows ROWS.csv] [--diagnose-horizon S]
// rhap predict merge SHARD.json… [--json]
// The ATLAS protocol over a dataset, every method scored on the same problems (evaluate.h);
// with a goal file every problem gets its goals, without one each problem gets the goals
// discovered from the samples up to its last observed step (causal_goals.h). --diagnose and
// --plot-worst say which people carry rhap's error (diagnosis.h).
#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.h"
#include "config_sections.h"
#include "dataset_input.h"
#include "json_file.h"
#include "output_path.h"
#include "parse_vector.h"
#include "plot.h"
#include "rhap/core/error.h"
#include "rhap/io/output_files.h"
#include "rhap/prediction/causal_goals.h"
#include "rhap/prediction/diagnosis.h"
#include "rhap/prediction/evaluate.h"
#include "rhap/prediction/geodesic.h"
#include "rhap/prediction/gp_predictor.h"
#include "rhap/prediction/registry.h"
#include "shard_option.h"

namespace rhap::cli {
namespace {

using namespace rhap::prediction;

struct EvalOptions {
  DatasetOptions data;
  std::string methods = "cvm,lvm,sof,zan,kara,rhap,rhap-no-intent,rhap-no-robot";
  std::string horizons = "1.6,3.2,4.8,8.0";
  std::string protocol = "atlas";
  std::string sf_params = "default";
  std::string preset = "default";
  std::string config;  // --config: its predictor section, over the preset
  int k = 3;
  double qc = 0.0;
  double min_goal_probability = -1.0, max_goal_bearing_deg = -1.0;
  int velocity_steps = 0;
  double goal_lambda = 0.0, none_prior = -1.0, goal_sigma = 0.0, obstacle_epsilon = -1.0;
  double goal_velocity_sigma = -1.0, goal_radius = -1.0, route_epsilon = -1.0;
  int max_goals = 0;
  bool per_horizon = false;
  std::string completeness = "window";
  std::string resampling;
  std::string shard = "0/1";
  bool json = false;
  std::string plot, out;
  std::vector<std::string> plot_worst_args;  // K OUT.png
  int plot_worst = 0;
  std::string plot_worst_path;
  bool diagnose = false;
  std::string diagnose_rows;
  double diagnose_horizon_s = 4.8;
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, sep)) {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// A comma list of numbers (parse_vector's rules: finite, at least one).
std::vector<double> parse_numbers(const std::string& s, const std::string& what) {
  const VecX v = parse_vector(s, what);
  return std::vector<double>(v.data(), v.data() + v.size());
}

GpPredictorParams gp_params(const EvalOptions& o) {
  GpPredictorParams p = gp_predictor_preset(o.preset);
  apply_config(o.config, "predictor", &p);
  if (o.qc > 0.0) p.qc = o.qc;
  if (o.min_goal_probability >= 0.0) p.intention.min_probability = o.min_goal_probability;
  if (o.max_goal_bearing_deg >= 0.0) p.max_goal_bearing_rad = o.max_goal_bearing_deg * M_PI / 180;
  if (o.velocity_steps > 0) p.velocity_steps = o.velocity_steps;
  if (o.goal_lambda > 0.0) p.hypotheses.lambda_per_rad = o.goal_lambda;
  if (o.none_prior >= 0.0) p.hypotheses.none_prior = p.discovered_none_prior = o.none_prior;
  if (o.goal_sigma > 0.0) p.goal_sigma = o.goal_sigma;
  if (o.obstacle_epsilon >= 0.0) p.obstacle_epsilon_m = o.obstacle_epsilon;
  if (o.route_epsilon >= 0.0) p.route_obstacle_epsilon_m = o.route_epsilon;
  if (o.goal_velocity_sigma >= 0.0) p.goal_velocity_sigma = o.goal_velocity_sigma;
  if (o.goal_radius >= 0.0) p.goal_radius_m = o.goal_radius;
  if (o.max_goals > 0) p.max_goal_hypotheses = o.max_goals;
  return p;
}

std::unique_ptr<Predictor> make_method(const std::string& m, const EvalOptions& o) {
  PredictorChoice choice;
  choice.rhap = gp_params(o);
  choice.social_force = o.sf_params;
  return make_predictor(m, choice);
}

nlohmann::json rows_json(const EvaluationTable& t) {
  nlohmann::json rows = nlohmann::json::array();
  for (const MethodResult& m : t.methods) {
    for (const EvaluationCell& c : m.cells) {
      rows.push_back({{"method", m.method},
                      {"horizon_s", c.horizon_s},
                      {"ade", c.ade_m.mean()},
                      {"ade_std", c.ade_m.std()},
                      {"fde", c.fde_m.mean()},
                      {"fde_std", c.fde_m.std()},
                      {"problems", c.problems()},
                      {"agents", c.agent_ade_m.count},
                      {"agent_ade", c.agent_ade_m.mean()},
                      {"agent_fde", c.agent_fde_m.mean()},
                      {"kade", c.kade_m.mean()},
                      {"kfde", c.kfde_m.mean()},
                      {"nll", c.nll.mean()},
                      {"tracks", c.tracks.size()},
                      {"track_ade", c.per_track_mean().ade_m},
                      {"track_fde", c.per_track_mean().fde_m}});
    }
  }
  return rows;
}

void plot_table(const std::string& path, const EvaluationTable& t) {
  PlotPanel ade{"ADE on " + t.dataset, "horizon (s)", "ADE (m)", {}};
  PlotPanel fde{"FDE on " + t.dataset, "horizon (s)", "FDE (m)", {}};
  for (const MethodResult& m : t.methods) {
    PlotSeries a{m.method, {}, {}}, f{m.method, {}, {}};
    for (const EvaluationCell& c : m.cells) {
      a.x.push_back(c.horizon_s);
      a.y.push_back(c.ade_m.mean());
      f.x.push_back(c.horizon_s);
      f.y.push_back(c.fde_m.mean());
    }
    ade.series.push_back(a);
    fde.series.push_back(f);
  }
  write_line_plot(path, {ade, fde});
}

void print_table(const EvaluationTable& t, bool json, const std::string& extra_key = {},
                 const nlohmann::json& extra = {}) {
  if (json) {
    nlohmann::json j;
    j["dataset"] = t.dataset;
    j["protocol"] = t.protocol;
    j["rows"] = rows_json(t);
    if (!extra_key.empty()) j[extra_key] = extra;
    j["table"] = t;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << format_table(t);
  }
}

// The diagnosis at one horizon (diagnosis.h) and a picture of the K people rhap predicts worst.
void run_diagnosis(const EvalOptions& o, const DatasetInput& in, const ProtocolParams& protocol,
                   const EvaluationParams& params, io::OutputFiles& files) {
  const std::vector<int> steps = horizon_steps({o.diagnose_horizon_s}, protocol.step_s);
  const int longest =
      *std::max_element(protocol.horizon_steps.begin(), protocol.horizon_steps.end());
  std::vector<PredictionProblem> problems =
      extract_problems(in.dataset, protocol, o.per_horizon ? steps[0] : longest);
  for (PredictionProblem& pb : problems) {
    apply_context(pb.scene, params.context);
    if (params.scene_context) params.scene_context(pb.scene);
  }
  const GpPredictor rhap(gp_params(o));
  std::vector<DiagnosisRow> rows = diagnose(in.dataset, problems, rhap, steps[0]);
  std::cerr << "rhap: diagnosis at " << o.diagnose_horizon_s << " s over " << rows.size()
            << " people of " << problems.size() << " problems\n";
  if (o.diagnose) std::cout << "\n" << format_diagnosis(rows);
  if (!o.diagnose_rows.empty()) {
    std::ofstream f(files.add(o.diagnose_rows));
    check(f.good(), o.diagnose_rows, "cannot open for writing");
    f << "problem,id,t_now_s,rhap_ade_m,cvm_ade_m,rhap_fde_m,cvm_fde_m,cause,true_goal,"
         "predicted_goal,true_goal_posterior,none_posterior,predicted_arrival_s,true_arrival_s,"
         "true_goal_bearing_rad,true_goal_distance_m\n";
    for (const DiagnosisRow& d : rows) {
      double bearing = NAN, distance = NAN;
      for (size_t c = 0; c < d.prediction.candidate_goals.size(); ++c)
        if (d.prediction.candidate_goals[c] == d.true_goal &&
            c < d.prediction.intention.mean_relative_bearing_rad.size())
          bearing = d.prediction.intention.mean_relative_bearing_rad[c];
      if (d.true_goal >= 0)
        distance = (problems[d.problem].scene.goals_m[d.true_goal] - d.prediction.start_m).norm();
      f << d.problem << "," << d.id << "," << d.t_now_s << "," << d.rhap.ade_m << "," << d.cvm.ade_m
        << "," << d.rhap.fde_m << "," << d.cvm.fde_m << ",\"" << to_string(d.cause) << "\","
        << d.true_goal << "," << d.predicted_goal << "," << d.true_goal_posterior << ","
        << d.none_posterior << "," << d.predicted_arrival_s << "," << d.true_arrival_s << ","
        << bearing << "," << distance << "\n";
    }
    f.close();
    check(f.good(), o.diagnose_rows, "write failed");
  }
  if (o.plot_worst <= 0) return;
  std::sort(rows.begin(), rows.end(), [](const DiagnosisRow& a, const DiagnosisRow& b) {
    return a.rhap.ade_m > b.rhap.ade_m;
  });
  // Obstacle cells, thinned to one in four on each axis.
  std::vector<std::pair<double, double>> obstacles;
  if (in.map) {
    const auto& g = in.map->occupancy.geometry();
    for (int64_t i = 0; i < g.size[0]; i += 2)
      for (int64_t j = 0; j < g.size[1]; j += 2)
        if (in.map->occupancy.at(Vec2i(i, j)) > 0) {
          const Vec2 c = g.centre_m(Vec2i(i, j));
          obstacles.emplace_back(c.x(), c.y());
        }
  }
  const auto line = [](const std::vector<Vec2>& v) {
    std::vector<std::pair<double, double>> out;
    for (const Vec2& p : v) out.emplace_back(p.x(), p.y());
    return out;
  };
  std::vector<ScenePanel> panels;
  for (int r = 0; r < std::min<int>(o.plot_worst, static_cast<int>(rows.size())); ++r) {
    const DiagnosisRow& d = rows[r];
    const PredictionProblem& pb = problems[d.problem];
    const Vec2 now = pb.scene.people[d.person].positions_m.back();
    std::vector<Vec2> truth = {now}, mine = {now}, cvm = {now};
    for (const Vec2& p : pb.futures_m[d.person]) truth.push_back(p);
    truth.resize(steps[0] + 1);
    for (int k = 1; k <= steps[0]; ++k)
      mine.push_back(d.prediction.position_at(pb.scene.t_now_s + k * pb.scene.dt_s));
    for (const Vec2& p : d.cvm_m) cvm.push_back(p);
    ScenePanel panel;
    char title[160];
    std::snprintf(title, sizeof title, "id %d t %.1f s: rhap %.2f, CVM %.2f m; p(none) %.2f", d.id,
                  pb.scene.t_now_s, d.rhap.ade_m, d.cvm.ade_m, d.none_posterior);
    panel.title = title;
    panel.obstacles_m = obstacles;
    panel.lines.push_back({"observed", line(pb.scene.people[d.person].positions_m), 7, false});
    panel.lines.push_back({"truth", line(truth), 2, false});
    panel.lines.push_back({"rhap", line(mine), 3, false});
    panel.lines.push_back({"CVM", line(cvm), 0, true});
    for (size_t k = 0; k < pb.scene.goals_m.size(); ++k) {
      double post = 0.0;
      for (size_t c = 0; c < d.prediction.candidate_goals.size(); ++c)
        if (d.prediction.candidate_goals[c] == static_cast<int>(k))
          post = c < d.prediction.posterior.goal.size()        ? d.prediction.posterior.goal[c]
                 : c < d.prediction.intention.posterior.size() ? d.prediction.intention.posterior[c]
                                                               : 0.0;
      char label[32];
      std::snprintf(label, sizeof label, "%s%.2f", static_cast<int>(k) == d.true_goal ? "*" : "",
                    post);
      panel.markers.push_back({pb.scene.goals_m[k].x(), pb.scene.goals_m[k].y(), label});
    }
    panels.push_back(std::move(panel));
  }
  files.write(o.plot_worst_path, [&](const std::string& t) { write_scene_plot(t, panels, 3); });
}

int run_eval(EvalOptions o) {
  if (!o.plot_worst_args.empty()) {
    const std::string& k = o.plot_worst_args[0];
    check(o.plot_worst_args.size() == 2 && !k.empty() &&
              k.find_first_not_of("0123456789") == std::string::npos && std::stoi(k) >= 1,
          "--plot-worst", "needs K OUT.png with K >= 1, e.g. --plot-worst 6 worst.png");
    o.plot_worst = std::stoi(k);
    o.plot_worst_path = o.plot_worst_args[1];
  }
  // Every output is checked before the evaluation starts, and none is written over an input.
  const std::vector<std::pair<std::string, std::string>> outputs = {
      {"--out", o.out},
      {"--plot", o.plot},
      {"--diagnose-rows", o.diagnose_rows},
      {"--plot-worst", o.plot_worst_path}};
  check_distinct_outputs(outputs);
  for (const auto& [option, path] : outputs) {
    check_output_folder(path, option);
    check_not_input(path, option,
                    {{"--dataset", o.data.path},
                     {"--goals", o.data.goals_path},
                     {"--map", o.data.map_path},
                     {"--homography", o.data.homography_path},
                     {"--obstacles", o.data.obstacles_path}});
  }
  const DatasetInput in = load_dataset_input(o.data, true);
  ProtocolParams protocol = o.protocol == "atlas"          ? ProtocolParams::atlas()
                            : o.protocol == "atlas-causal" ? ProtocolParams::atlas_causal()
                                                           : ProtocolParams{};
  check(o.protocol == "atlas" || o.protocol == "atlas-causal", "--protocol",
        "'" + o.protocol + "' is not atlas or atlas-causal");
  protocol.step_s = o.data.step_s;
  // Frame-numbered files fall into ATLAS's step bins; free timestamps (CSV) are interpolated.
  const std::string resampling =
      o.resampling.empty() ? (in.dataset.frame_period_s > 0 ? "bins" : "linear") : o.resampling;
  check(resampling == "bins" || resampling == "linear", "--resampling",
        "'" + resampling + "' is not bins or linear");
  protocol.resampling = resampling == "bins" ? Resampling::kAtlasBins : Resampling::kLinear;
  check(o.completeness == "window" || o.completeness == "agent", "--completeness",
        "'" + o.completeness + "' is not window or agent");
  protocol.completeness = o.completeness == "agent" ? Completeness::kAgent : Completeness::kWindow;
  EvaluationParams params;
  params.horizons_s = parse_numbers(o.horizons, "--horizons");
  protocol.horizon_steps = horizon_steps(params.horizons_s, protocol.step_s);
  params.windows_per_horizon = o.per_horizon;
  check(o.k >= 1, "--k", "must be >= 1");
  params.forecast_scores.k = o.k;
  std::tie(params.shard_index, params.shard_count) = parse_shard(o.shard);
  // File goals are the same for every problem; discovered goals come, per problem, from the
  // samples seen up to its last observed step (no future sample reaches a problem).
  std::shared_ptr<CausalGoalDiscovery> causal;
  if (in.goals_discovered) {
    causal = std::make_shared<CausalGoalDiscovery>(in.dataset, in.min_m, in.max_m, o.data.goal_map);
    params.scene_context = [causal](PredictionScene& scene) { causal->apply(scene); };
    std::cerr << "rhap: each problem is given the goals discovered from the samples up to its "
                 "last observed step\n";
  } else {
    params.context.goals_m = in.goals_m;
    params.context.goal_prior = in.goal_prior;
  }
  if (in.map) {
    params.context.obstacles = in.map->field;
    const auto& g = in.map->occupancy.geometry();
    params.context.goal_paths =
        std::make_shared<GoalGeodesics>(in.map->field, g.min_corner_m(), g.max_corner_m());
  }
  params.context.point_obstacles = in.point_obstacles;

  std::vector<std::unique_ptr<Predictor>> owned;
  std::vector<const Predictor*> predictors;
  for (const std::string& m : split(o.methods, ',')) {
    owned.push_back(make_method(m, o));
    predictors.push_back(owned.back().get());
  }
  check(!predictors.empty(), "--methods", "names no method");
  using Clock = std::chrono::steady_clock;
  auto last = Clock::now() - std::chrono::seconds(10);
  params.progress = [&last](const std::string& method, int64_t done, int64_t total) {
    const auto now = Clock::now();
    if (done < total && now - last < std::chrono::milliseconds(500)) return;
    last = now;
    std::cerr << "\r  " << method << ": " << done << " / " << total << " problems" << std::flush;
    if (done == total) std::cerr << "\n";
  };
  std::cerr << "rhap: " << in.dataset.name << ": " << in.dataset.tracks.size() << " tracks, "
            << in.goals_m.size() << " goals" << (in.goals_discovered ? " (discovered)" : "")
            << (in.map ? ", map " + in.map->source : std::string(", no map")) << "\n";
  const EvaluationTable table = evaluate(in.dataset, protocol, predictors, params);
  // A whole dataset (not one shard of it) without a single problem is a mistake in the input,
  // not a result: say what a problem needs instead of printing a table of NaN.
  bool any = false;
  for (const auto& m : table.methods)
    for (const auto& c : m.cells) any = any || c.problems() > 0;
  check(any || params.shard_count > 1, in.dataset.name,
        "no prediction problem: no track covers an observation and a horizon (" +
            protocol.describe() + "; the shortest horizon " +
            format_number(*std::min_element(params.horizons_s.begin(), params.horizons_s.end())) +
            " s)");
  nlohmann::json goals = nlohmann::json::array();
  for (size_t k = 0; k < in.goals_m.size(); ++k)
    goals.push_back(
        {{"x_m", in.goals_m[k].x()}, {"y_m", in.goals_m[k].y()}, {"prior", in.goal_prior[k]}});
  print_table(table, o.json, "goals", goals);
  // The table, the plots and the diagnosis rows appear together once all are written.
  io::OutputFiles files;
  if (!o.out.empty())
    files.write(o.out, [&](const std::string& t) { write_json_file(t, nlohmann::json(table)); });
  if (!o.plot.empty()) files.write(o.plot, [&](const std::string& t) { plot_table(t, table); });
  if (o.diagnose || o.plot_worst > 0 || !o.diagnose_rows.empty())
    run_diagnosis(o, in, protocol, params, files);
  files.commit();
  return 0;
}

int run_merge(const std::vector<std::string>& files, bool json, const std::string& plot) {
  check_output_folder(plot, "--plot");
  std::vector<std::pair<std::string, std::string>> inputs;
  for (const std::string& f : files) inputs.emplace_back("parts", f);
  check_not_input(plot, "--plot", inputs);
  std::vector<EvaluationTable> shards;
  for (const std::string& path : files) {
    const nlohmann::json j = read_json_file(path);
    // Accept both `--out` files and `--json` output (the table under "table").
    const nlohmann::json& t = j.contains("table") ? j.at("table") : j;
    try {
      shards.push_back(t.get<EvaluationTable>());
    } catch (const Error& e) {
      throw Error(path + ": " + e.what());
    }
  }
  const EvaluationTable merged = merge_shards(shards);
  print_table(merged, json);
  if (!plot.empty()) plot_table(plot, merged);
  return 0;
}

}  // namespace

Command add_predict(CLI::App& root) {
  CLI::App* app = root.add_subcommand("predict", "Evaluate trajectory predictors on a dataset");
  app->require_subcommand(1);
  auto o = std::make_shared<EvalOptions>();
  CLI::App* eval = app->add_subcommand("eval", "ADE/FDE of methods under the ATLAS protocol");
  o->data.add_to(eval, true);
  eval->add_option("--methods", o->methods,
                   "comma list of cvm, lvm, atlas-cvm, sof, zan, kara, rhap, rhap-no-intent, "
                   "rhap-no-robot, rhap-no-map, rhap-no-blend, rhap-no-trend, rhap-paper")
      ->default_val(o->methods);
  eval->add_option("--horizons", o->horizons, "prediction horizons in s")->default_val(o->horizons);
  eval->add_option("--protocol", o->protocol, "atlas (centred smoothing) or atlas-causal")
      ->default_val("atlas");
  eval->add_option("--step", o->data.step_s, "protocol step in s")->default_val(0.4);
  eval->add_flag("--per-horizon", o->per_horizon,
                 "extract windows per horizon (ATLAS runs one experiment per horizon)");
  eval->add_option("--completeness", o->completeness,
                   "window: drop a window when anyone in view is incomplete (ATLAS); agent: score "
                   "each complete person, others are context")
      ->default_val("window");
  eval->add_option("--resampling", o->resampling,
                   "bins (ATLAS, default for atlas/eth) or linear (default for csv)");
  eval->add_option("--sf-params", o->sf_params, "social-force parameters: default, thor1, thor3")
      ->default_val("default");
  eval->add_option("--preset", o->preset,
                   "rhap parameters: default, or the paper's method as thor (Qc 0.05) or "
                   "oxford-ihm (Qc 0.2)")
      ->default_val("default");
  eval->add_option("--config", o->config,
                   "YAML whose predictor section overrides the preset for rhap and its ablations "
                   "(rhap config defaults predictor); the single options below apply after it");
  eval->add_option("--k", o->k, "hypotheses scored by kADE / kFDE / NLL")->default_val(3);
  eval->add_option("--qc", o->qc,
                   "override the rhap GP prior's Qc (unset: the preset's or config's value)");
  eval->add_option("--min-goal-probability", o->min_goal_probability,
                   "rhap: drop the goal factor below this MAP probability (unset: the preset's or "
                   "config's value)");
  eval->add_option("--max-goal-bearing", o->max_goal_bearing_deg,
                   "rhap: drop the goal factor when the MAP goal is more than this many degrees "
                   "off the heading (unset: the preset's or config's value)");
  eval->add_option("--goal-lambda", o->goal_lambda,
                   "rhap: λ (1/rad) of the calibrated heading likelihood (unset: the preset's or "
                   "config's value)");
  eval->add_option("--none-prior", o->none_prior,
                   "rhap: prior probability that the person heads for none of the goals (unset: "
                   "the preset's or config's value)");
  eval->add_option("--goal-sigma", o->goal_sigma,
                   "rhap: σ (m) of the goal factor (unset: the preset's or config's value)");
  eval->add_option("--goal-velocity-sigma", o->goal_velocity_sigma,
                   "rhap: σ (m/s) of the zero-velocity prior at the goal (0 = velocity free) "
                   "(unset: the preset's or config's value)");
  eval->add_option("--goal-radius", o->goal_radius,
                   "rhap: people stop this far (m) before the goal point, on their path (unset: "
                   "the preset's or config's value)");
  eval->add_option("--route-epsilon", o->route_epsilon,
                   "rhap: ε (m) for goal hypotheses that start on a walking path (unset: the "
                   "preset's or config's value)");
  eval->add_option("--obstacle-epsilon", o->obstacle_epsilon,
                   "rhap: ε (m), the distance from obstacles where their hinge starts (unset: the "
                   "preset's or config's value)");
  eval->add_option(
      "--max-goals", o->max_goals,
      "rhap: goals solved as hypotheses besides none (unset: the preset's or config's value)");
  eval->add_option("--velocity-steps", o->velocity_steps,
                   "rhap: start velocity = mean over the last this many steps (unset: the preset's "
                   "or config's value)");
  eval->add_option("--shard", o->shard, "evaluate problems k, k+N, … (k/N)")->default_val("0/1");
  eval->add_option("--out", o->out, "also write the mergeable table JSON here");
  eval->add_option("--plot", o->plot, "draw ADE and FDE against the horizon to this PNG");
  eval->add_flag("--json", o->json, "print JSON (rows: method, horizon_s, ade, fde, …)");
  eval->add_flag("--diagnose", o->diagnose,
                 "after the table: which people carry rhap's error, by cause (Markdown)");
  eval->add_option("--diagnose-rows", o->diagnose_rows,
                   "write the diagnosis per person (CSV) to this file");
  eval->add_option("--diagnose-horizon", o->diagnose_horizon_s,
                   "horizon (s) of --diagnose and --plot-worst")
      ->default_val(4.8);
  eval->add_option("--plot-worst", o->plot_worst_args,
                   "K OUT.png: the K people rhap predicts worst (observed, truth, rhap, CVM, goals "
                   "with posteriors; * = where the track ends)")
      ->expected(2);

  auto files = std::make_shared<std::vector<std::string>>();
  auto merge_json = std::make_shared<bool>(false);
  auto merge_plot = std::make_shared<std::string>();
  CLI::App* merge = app->add_subcommand("merge", "Combine `predict eval --shard` outputs");
  merge->add_option("files", *files, "shard tables (--out or --json output)")->required();
  merge->add_flag("--json", *merge_json, "print JSON");
  merge->add_option("--plot", *merge_plot, "draw ADE and FDE against the horizon to this PNG");
  return {app, [=] {
            if (eval->parsed()) return run_eval(*o);
            return run_merge(*files, *merge_json, *merge_plot);
          }};
}

}  // namespace rhap::cli
