#include "suites/distance_suite.h"

#include <cstring>
#include <iomanip>
#include <map>
#include <opencv2/core.hpp>
#include <sstream>

#include "baselines/edt_baseline.h"
#include "baselines/opencv_edt.h"
#include "baselines/scenes.h"
#include "rhap/core/error.h"
#include "rhap/core/parallel.h"
#include "rhap/core/rng.h"
#include "rhap/distance/composite.h"
#include "rhap/distance/edt.h"
#include "rhap/grid/occupancy.h"
#include "suites/timing.h"

namespace rhap::bench {
namespace {

using distance::EdtTarget;

template <int D>
std::string size_name(const Veci<D>& s) {
  std::ostringstream os;
  for (int a = 0; a < D; ++a) os << (a ? "x" : "") << s[a];
  return os.str();
}

struct Runner {
  const DistanceBenchOptions& options;
  int threads;
  DistanceBenchReport& report;
  double budget_ms;

  BenchRow& add(const std::string& group, const std::string& scene, const std::string& method,
                int t, const Timing& timing, double voxels) {
    BenchRow row;
    row.group = group;
    row.scene = scene;
    row.method = method;
    row.threads = t;
    row.median_ms = timing.median_ms;
    row.p99_ms = timing.p99_ms;
    row.reps = timing.reps;
    row.mvox_per_s = voxels > 0 ? voxels / (timing.median_ms * 1e3) : 0.0;
    report.rows.push_back(row);
    return report.rows.back();
  }
  void progress(const std::string& what) const {
    if (options.progress) options.progress(what);
  }
  Timing time(const std::function<void()>& fn, int min_reps = 3) const {
    return time_it(fn, min_reps, budget_ms);
  }
};

void compare(BenchRow& row, const BenchRow& reference) {
  row.reference = reference.method + "@" + std::to_string(reference.threads);
  row.speedup = reference.median_ms / row.median_ms;
}

void bench_edt3d(Runner& r) {
  std::vector<Vec3i> sizes = {Vec3i(64, 64, 64), Vec3i(128, 128, 128), Vec3i(256, 256, 256),
                              Vec3i(256, 256, 32)};
  if (r.options.quick) sizes = {Vec3i(64, 64, 64), Vec3i(64, 64, 16)};
  for (const Vec3i& size : sizes) {
    for (const std::string scene : {"random5", "random20", "room"}) {
      const std::string name = scene + " " + size_name<3>(size);
      r.progress("edt3d " + name);
      const grid::OccupancyGrid3 occ = named_scene<3>(scene, size, 1);
      grid::Grid<float, 3> out;
      const double n = static_cast<double>(occ.count());
      const Timing tb = r.time([&] { baseline_squared_edt<3>(occ, EdtTarget::kOccupied, &out); });
      const BenchRow base = r.add("edt3d", name, "baseline", 1, tb, n);
      Timing t1, tn;
      {
        ScopedThreads st(1);
        t1 = r.time([&] { distance::squared_edt<3>(occ, EdtTarget::kOccupied, &out); });
      }
      compare(r.add("edt3d", name, "rhap", 1, t1, n), base);
      if (r.threads > 1) {
        ScopedThreads st(r.threads);
        tn = r.time([&] { distance::squared_edt<3>(occ, EdtTarget::kOccupied, &out); });
        compare(r.add("edt3d", name, "rhap", r.threads, tn, n), base);
      }
      if (size == Vec3i(256, 256, 256) && scene != "random20") {
        r.report.targets.push_back(
            BenchTarget::make("edt3d " + name + ": rhap (1 thread) time / baseline time",
                              t1.median_ms / tb.median_ms, 0.5, true));
        if (r.threads > 1) {
          r.report.targets.push_back(BenchTarget::make("edt3d " + name + ": rhap 1-thread time / " +
                                                           std::to_string(r.threads) +
                                                           "-thread time",
                                                       t1.median_ms / tn.median_ms, 1.8, false));
        }
      }
    }
  }
}

void bench_edt2d(Runner& r) {
  std::vector<Vec2i> sizes = {Vec2i(512, 512), Vec2i(2048, 2048)};
  if (r.options.quick) sizes = {Vec2i(256, 256)};
  for (const Vec2i& size : sizes) {
    for (const std::string scene : {"random5", "random20", "room"}) {
      const std::string name = scene + " " + size_name<2>(size);
      r.progress("edt2d " + name);
      const grid::OccupancyGrid2 occ = named_scene<2>(scene, size, 1);
      grid::Grid<float, 2> out;
      const double n = static_cast<double>(occ.count());
      std::map<int, BenchRow> opencv;
      std::vector<int> counts = {1};
      if (r.threads > 1) counts.push_back(r.threads);
      const int cv_threads = cv::getNumThreads();
      for (int t : counts) {
        cv::setNumThreads(t);
        opencv[t] =
            r.add("edt2d", name, "opencv", t, r.time([&] { opencv_squared_edt(occ, &out); }), n);
      }
      cv::setNumThreads(cv_threads);
      compare(r.add("edt2d", name, "baseline", 1,
                    r.time([&] { baseline_squared_edt<2>(occ, EdtTarget::kOccupied, &out); }), n),
              opencv[1]);
      for (int t : counts) {
        ScopedThreads st(t);
        BenchRow& row =
            r.add("edt2d", name, "rhap", t,
                  r.time([&] { distance::squared_edt<2>(occ, EdtTarget::kOccupied, &out); }), n);
        compare(row, opencv[t]);
        if (!r.options.quick && scene == "random5") {
          r.report.targets.push_back(BenchTarget::make("edt2d " + name +
                                                           ": OpenCV precise time / rhap time (" +
                                                           std::to_string(t) + " thread)",
                                                       row.speedup, 1.0, false));
        }
      }
    }
  }
}

distance::Predictions walkers(int people) {
  distance::Predictions p;
  p.t0_s = 0.0;
  for (int j = 0; j < people; ++j) {
    distance::PersonPrediction person;
    const Vec2 start(-3.0 + 1.5 * j, -2.0 + 0.8 * j), velocity(0.9 - 0.3 * j, 0.4 + 0.2 * j);
    for (int k = 0; k < 20; ++k) person.positions_m.push_back(start + 0.5 * k * velocity);
    p.people.push_back(person);
  }
  return p;
}

void bench_composite(Runner& r) {
  const Vec3i size = r.options.quick ? Vec3i(96, 96, 32) : Vec3i(256, 256, 32);
  const grid::OccupancyGrid3 occ = named_scene<3>("room", size, 1);
  const auto static_field = std::make_shared<distance::GridDistanceField3>(
      distance::GridDistanceField3::from_occupancy(occ));
  const double n = static_cast<double>(occ.count());
  const distance::CompositeParams params;  // n = 20, dt = 0.5 s, person 0.3 m x 2.0 m
  const double bytes = n * sizeof(float) * params.num_steps;
  ScopedThreads st(r.threads);
  for (int people = 1; people <= 3; ++people) {
    const std::string name = "room " + size_name<3>(size) + ", " + std::to_string(people) +
                             (people == 1 ? " person" : " people");
    r.progress("composite " + name);
    const distance::Predictions pred = walkers(people);
    // The paper's baseline: voxelise the people at each predicted step and recompute the field.
    grid::OccupancyGrid3 scratch = occ;
    grid::Grid<float, 3> out;
    const Timing tr = r.time([&] {
      for (int k = 0; k < params.num_steps; ++k) {
        std::memcpy(scratch.data(), occ.data(), occ.count());
        for (size_t j = 0; j < pred.people.size(); ++j) {
          grid::mark_cylinder(scratch,
                              distance::person_cylinder_at(pred, j, params, k * params.dt_s));
        }
        distance::signed_distance<3>(scratch, &out);
      }
    });
    const BenchRow recompute =
        r.add("composite", name, "recompute x20", r.threads, tr, n * params.num_steps);
    distance::MaterialisedCompositeField mat(static_field, params);
    BenchRow& m = r.add("composite", name, "materialised x20", r.threads,
                        r.time([&] { mat.update(pred); }, 5), n * params.num_steps);
    m.gb_per_s = bytes / (m.median_ms * 1e6);
    compare(m, recompute);
    const double mat_speedup = m.speedup;
    std::vector<std::vector<float>> copies(params.num_steps, std::vector<float>(occ.count()));
    BenchRow& c = r.add("composite", name, "memcpy x20 (bandwidth peer)", r.threads,
                        r.time(
                            [&] {
#pragma omp parallel for schedule(static)
                              for (int k = 0; k < params.num_steps; ++k) {
                                std::memcpy(copies[k].data(), static_field->values().data(),
                                            occ.count() * sizeof(float));
                              }
                            },
                            5),
                        n * params.num_steps);
    c.gb_per_s = bytes / (c.median_ms * 1e6);
    compare(c, recompute);
    distance::LazyCompositeField lazy(static_field, params);
    BenchRow& l = r.add("composite", name, "lazy update (covers 20)", r.threads,
                        time_it([&] { lazy.update(pred); }, 200, 50.0, 2000), 0.0);
    compare(l, recompute);
    if (!r.options.quick) {
      r.report.targets.push_back(BenchTarget::make(
          "composite " + name + ": recompute x20 / lazy update", l.speedup, 1000.0, false));
      r.report.targets.push_back(BenchTarget::make(
          "composite " + name + ": recompute x20 / materialised x20", mat_speedup, 50.0, false));
    }
    if (people == 1) {
      // What the lazy field moves to query time: 100k queries with gradients, random p and t.
      r.progress("query " + name);
      mat.update(pred);
      lazy.update(pred);
      Rng rng(3);
      const Vec3 lo = static_field->geometry().first_centre_m(),
                 hi = static_field->geometry().last_centre_m();
      std::vector<std::pair<Vec3, double>> queries(100000);
      for (auto& q : queries) {
        q.first = Vec3(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()),
                       rng.uniform(lo.z(), hi.z()));
        q.second = rng.uniform(0.0, 10.0);
      }
      volatile double sink = 0.0;
      ScopedThreads one(1);
      const auto run = [&](const std::function<double(const Vec3&, double, Vec3*)>& f) {
        return r.time([&] {
          double s = 0.0;
          Vec3 J;
          for (const auto& q : queries) s += f(q.first, q.second, &J);
          sink = sink + s;
        });
      };
      const BenchRow sq = r.add(
          "query", "100k queries+gradient, " + name, "static grid", 1,
          run([&](const Vec3& p, double, Vec3* J) { return static_field->distance(p, J); }), 1e5);
      compare(
          r.add("query", "100k queries+gradient, " + name, "lazy composite", 1,
                run([&](const Vec3& p, double t, Vec3* J) { return lazy.distance(p, t, J); }), 1e5),
          sq);
      compare(
          r.add("query", "100k queries+gradient, " + name, "materialised composite", 1,
                run([&](const Vec3& p, double t, Vec3* J) { return mat.distance(p, t, J); }), 1e5),
          sq);
    }
  }
}

}  // namespace

DistanceBenchReport run_distance_bench(const DistanceBenchOptions& options) {
  DistanceBenchReport report;
  check(options.budget_ms >= 0, "bench distance", "--budget-ms must be > 0");
  const double budget_ms = options.budget_ms > 0 ? options.budget_ms
                           : options.quick       ? kQuickBudgetMs
                                                 : kDefaultBudgetMs;
  Runner r{options, options.threads > 0 ? options.threads : num_threads(), report, budget_ms};
  report.threads = r.threads;
  report.quick = options.quick;
  report.budget_ms = budget_ms;
  const std::string& only = options.only;
  check(only.empty() || only == "edt3d" || only == "edt2d" || only == "composite", "bench distance",
        "--only must be edt3d, edt2d or composite, not '" + only + "'");
  if (only.empty() || only == "edt3d") bench_edt3d(r);
  if (only.empty() || only == "edt2d") bench_edt2d(r);
  if (only.empty() || only == "composite") bench_composite(r);
  return report;
}

std::string format_table(const DistanceBenchReport& report) {
  std::ostringstream os;
  std::string group;
  os << std::fixed;
  for (const BenchRow& row : report.rows) {
    if (row.group != group) {
      group = row.group;
      os << "\n"
         << group << "\n"
         << std::left << std::setw(62) << "  scene" << std::setw(30) << "method" << std::right
         << std::setw(4) << "thr" << std::setw(12) << "median ms" << std::setw(11) << "Mvox/s"
         << std::setw(8) << "GB/s" << std::setw(12) << "speed-up"
         << "  vs\n";
    }
    os << "  " << std::left << std::setw(60) << row.scene << std::setw(30) << row.method
       << std::right << std::setw(4) << row.threads << std::setw(12)
       << std::setprecision(row.median_ms < 0.1 ? 5 : 2) << row.median_ms << std::setw(11)
       << std::setprecision(1) << row.mvox_per_s << std::setw(8) << std::setprecision(2)
       << row.gb_per_s << std::setw(12) << std::setprecision(row.speedup >= 1000 ? 0 : 2)
       << row.speedup << "  " << row.reference << "\n";
  }
  if (!report.targets.empty()) {
    os << "\ntargets\n";
    for (const BenchTarget& t : report.targets) {
      os << "  [" << (t.met ? "met" : "MISSED") << "] " << t.what << " = " << std::setprecision(3)
         << t.measured << " (target " << (t.at_most ? "<= " : ">= ") << t.required << ")\n";
    }
  }
  return os.str();
}

nlohmann::json to_json(const DistanceBenchReport& report) {
  nlohmann::json rows = nlohmann::json::array();
  for (const BenchRow& r : report.rows) {
    rows.push_back({{"group", r.group},
                    {"scene", r.scene},
                    {"method", r.method},
                    {"threads", r.threads},
                    {"median_ms", r.median_ms},
                    {"p99_ms", r.p99_ms},
                    {"reps", r.reps},
                    {"mvox_per_s", r.mvox_per_s},
                    {"gb_per_s", r.gb_per_s},
                    {"reference", r.reference},
                    {"speedup", r.speedup}});
  }
  nlohmann::json targets = nlohmann::json::array();
  for (const BenchTarget& t : report.targets) {
    targets.push_back({{"what", t.what},
                       {"measured", t.measured},
                       {"required", t.required},
                       {"at_most", t.at_most},
                       {"met", t.met}});
  }
  return {{"threads", report.threads},
          {"quick", report.quick},
          {"budget_ms", report.budget_ms},
          {"rows", rows},
          {"targets", targets}};
}

}  // namespace rhap::bench
