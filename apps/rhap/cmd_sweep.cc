// rhap sweep SPEC.yaml [--json]                        the numbered tasks of a parameter study
// rhap sweep run SPEC.yaml --task I --out PART.json    run one (a point's shard)
// rhap sweep merge PART.json… [--json] [--png OUT.png] one row per point, metrics over seeds
// Parameter studies over any key of the simulation's parameter tree (sim/sweep.h), run as
// independent tasks (tools/slurm/ runs them as a Slurm job array) and merged exactly.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "json_file.h"
#include "output_path.h"
#include "plot.h"
#include "rhap/core/error.h"
#include "rhap/core/timer.h"
#include "rhap/sim/sweep.h"

namespace rhap::cli {
namespace {

struct SweepOptions {
  std::string spec;
  int task = -1;
  int jobs = 0;
  std::string out;
  std::vector<std::string> parts;
  std::string png;
  bool json = false;
};

int run_list(const SweepOptions& o) {
  check(!o.spec.empty(), "rhap sweep", "give SPEC.yaml (or the run / merge subcommand)");
  const sim::SweepSpec spec = sim::read_sweep_spec(o.spec);
  if (o.json) {
    nlohmann::json j = {{"spec", spec.file}, {"keys", spec.keys}, {"tasks", spec.tasks()}};
    j["list"] = nlohmann::json::array();
    for (int t = 0; t < spec.tasks(); ++t)
      j["list"].push_back({{"task", t},
                           {"point", t / spec.shards_per_point},
                           {"shard", t % spec.shards_per_point},
                           {"values", spec.points[t / spec.shards_per_point]}});
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  const sim::ExperimentParams& e = spec.experiments.front();
  const size_t runs = e.scenarios.size() * e.modes.size() * e.sensings.size() * e.seeds;
  std::cout << spec.file << ": " << spec.points.size() << " points × " << spec.shards_per_point
            << " shards = " << spec.tasks() << " tasks (run each with rhap sweep run " << spec.file
            << " --task I --out PART.json); " << runs << " runs per point\n";
  for (int t = 0; t < spec.tasks(); ++t) {
    std::cout << "  task " << t << ": point " << t / spec.shards_per_point << ", shard "
              << t % spec.shards_per_point << "/" << spec.shards_per_point;
    for (size_t k = 0; k < spec.keys.size(); ++k)
      std::cout << (k ? ", " : ": ") << spec.keys[k] << " = "
                << spec.points[t / spec.shards_per_point][k];
    std::cout << "\n";
  }
  return 0;
}

int run_task(const SweepOptions& o) {
  check(o.task >= 0, "--task", "give the task's number (rhap sweep SPEC.yaml lists them)");
  check(!o.out.empty(), "--out", "give the part file to write");
  check(o.jobs >= 0, "--jobs", "must be >= 0 (0: all cores)");
  check_output_folder(o.out, "--out");
  check_not_input(o.out, "--out", {{"spec", o.spec}});
  const sim::SweepSpec spec = sim::read_sweep_spec(o.spec);
  Stopwatch clock;
  const nlohmann::json part = sim::run_sweep_task(spec, o.task, o.jobs);
  write_json_file(o.out, part);
  std::cerr << "rhap sweep: task " << o.task << " of " << spec.tasks() << ": "
            << part["runs"].size() << " runs in " << clock.elapsed_ms() / 1000.0 << " s, wrote "
            << o.out << "\n";
  return 0;
}

// A value's number, or NaN when it is not one.
double as_number(const std::string& v) {
  try {
    size_t used = 0;
    const double x = std::stod(v, &used);
    if (used == v.size() && std::isfinite(x)) return x;
  } catch (const std::exception&) {
  }
  return NAN;
}

// Each metric against the first swept key whose values are all numbers (else the first key, by
// position), one line per scenario, method, sensing and value of the other keys.
void write_sweep_plot(const std::string& path, const sim::SweepTable& t) {
  const std::vector<std::pair<std::string, std::string>> metrics = {
      {"runs_with_collision", "runs with a collision (share)"},
      {"runs_with_forced_yield", "runs with a forced yield (share)"},
      {"goal_reached_fraction", "goal reached (share)"},
      {"time_to_goal_median_s", "time to goal, median (s)"},
      {"median_min_person_clearance_m", "min person clearance, median (m)"}};
  size_t xk = 0;
  for (size_t k = t.keys.size(); k-- > 0;) {
    bool numeric = true;
    for (const auto& p : t.points) numeric = numeric && std::isfinite(as_number(p[k]));
    if (numeric) xk = k;
  }
  const std::string x_key = t.keys.empty() ? "point" : t.keys[xk];
  std::vector<std::string> seen;
  for (const auto& p : t.points)
    if (!p.empty() && std::find(seen.begin(), seen.end(), p[xk]) == seen.end())
      seen.push_back(p[xk]);
  const auto x_of = [&](int point) {
    if (t.keys.empty()) return static_cast<double>(point);
    const double x = as_number(t.points[point][xk]);
    return std::isfinite(x)
               ? x
               : static_cast<double>(std::find(seen.begin(), seen.end(), t.points[point][xk]) -
                                     seen.begin());
  };
  std::vector<PlotPanel> panels;
  for (const auto& [key, title] : metrics) {
    PlotPanel panel{title, x_key, "", {}};
    std::map<std::string, size_t> series;
    for (const sim::SweepTable::Row& r : t.rows) {
      std::string name = r.summary.scenario + " " + r.summary.method;
      if (r.summary.sensing != "oracle") name += " " + r.summary.sensing;
      for (size_t k = 0; k < t.keys.size(); ++k)
        if (k != xk) name += " " + t.keys[k] + "=" + t.points[r.point][k];
      if (!series.count(name)) {
        series[name] = panel.series.size();
        panel.series.push_back({name, {}, {}});
      }
      const nlohmann::json j = r.summary.json(false);
      double y = j[key].is_number() ? j[key].get<double>() : NAN;
      if (key.rfind("runs_with_", 0) == 0) y /= j["runs"].get<double>();
      panel.series[series[name]].x.push_back(x_of(r.point));
      panel.series[series[name]].y.push_back(y);
    }
    panels.push_back(std::move(panel));
  }
  write_line_plot(path, panels);
}

int run_merge(const SweepOptions& o) {
  check_output_folder(o.png, "--png");
  std::vector<std::pair<std::string, std::string>> inputs;
  for (const std::string& f : o.parts) inputs.emplace_back("parts", f);
  check_not_input(o.png, "--png", inputs);
  std::vector<nlohmann::json> parts;
  for (const std::string& f : o.parts) parts.push_back(read_json_file(f));
  const sim::SweepTable table = sim::merge_sweep(parts, o.parts);
  if (o.json) {
    std::cout << sim::to_json(table).dump(2) << "\n";
  } else {
    std::cout << sim::format_table(table);
  }
  if (!o.png.empty()) {
    write_sweep_plot(o.png, table);
    std::cerr << "rhap sweep merge: wrote " << o.png << "\n";
  }
  return 0;
}

}  // namespace

Command add_sweep(CLI::App& root) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* app = root.add_subcommand(
      "sweep",
      "Parameter studies: a grid over any parameter × scenarios × methods × seeds, as "
      "numbered tasks (a Slurm job array: tools/slurm/)");
  app->add_option("spec", o->spec, "the sweep spec (YAML; sim/sweep.h): list its tasks");
  app->add_flag("--json", o->json, "list the tasks as JSON");
  CLI::App* run = app->add_subcommand("run", "Run one task of a sweep");
  run->add_option("spec", o->spec, "the sweep spec")->required();
  run->add_option("--task", o->task, "the task's number (0 … tasks − 1)")->required();
  run->add_option("--out", o->out, "the part file to write (JSON)")->required();
  run->add_option("--jobs", o->jobs, "runs in parallel (0: all cores)")->capture_default_str();
  CLI::App* merge = app->add_subcommand("merge", "Merge a sweep's parts into its table");
  merge->add_option("parts", o->parts, "every task's part file, any order")->required();
  merge->add_flag("--json", o->json, "print JSON rows");
  merge->add_option("--png", o->png, "plot each metric against the swept parameters");
  return {app, [o, run, merge] {
            if (run->parsed()) return run_task(*o);
            if (merge->parsed()) return run_merge(*o);
            return run_list(*o);
          }};
}

}  // namespace rhap::cli
