// rhap.sim: one simulated episode of a scenario (sim/episode.h) with its metrics and, when
// recorded, its frames as NumPy arrays; rhap.scenario_names.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bind_util.h"
#include "rhap/io/scenario.h"
#include "rhap/sim/episode.h"
#include "rhap/sim/episode_json.h"
#include "rhap/sim/experiment.h"

namespace rhap::python {
namespace {

// episode_json writes NaN and ±inf as strings; metrics are numbers, so they become floats again.
py::object metric_value(const nlohmann::json& v) {
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    if (s == "nan") return py::float_(NAN);
    if (s == "inf") return py::float_(INFINITY);
    if (s == "-inf") return py::float_(-INFINITY);
  }
  return json_to_py(v);
}

py::array_t<double> spheres_array(const std::vector<Vec3>& s) {
  py::array_t<double> a({static_cast<py::ssize_t>(s.size()), py::ssize_t{3}});
  auto w = a.mutable_unchecked<2>();
  for (size_t i = 0; i < s.size(); ++i)
    for (int k = 0; k < 3; ++k) w(i, k) = s[i][k];
  return a;
}

py::dict frame_dict(const sim::Frame& f) {
  py::dict d;
  d["t_s"] = f.t_s;
  d["q"] = f.q;
  d["spheres"] = spheres_array(f.spheres);
  d["people"] = vec2_array(f.people);
  d["predictions_t0_s"] = f.predictions_t0_s;
  d["predictions_dt_s"] = f.predictions_dt_s;
  py::list preds;
  for (const auto& p : f.predictions) preds.append(vec2_array(p));
  d["predictions"] = preds;
  d["chosen_goals"] = vec2_array(f.chosen_goals);
  d["plan"] = vec2_array(f.plan);
  d["collision"] = f.collision;
  d["yielding"] = f.yielding;
  d["evading"] = f.evading;
  d["candidate"] = f.candidate;
  d["action"] = f.action;
  d["message"] = f.message;
  return d;
}

}  // namespace

void init_sim(py::module_& m) {
  m.def("scenario_names", &sim::paper_scenarios, "the paper's five experiments, by name");
  m.def(
      "sim",
      [](const std::string& scenario, const std::string& method, uint64_t seed,
         const std::string& people, bool record, int candidates, double record_period_s) {
        const io::Scenario sc = io::read_scenario(sim::find_scenario(scenario));
        sim::EpisodeParams params;
        params.people = sim::parse_robot_response(people);
        params.record = record;
        params.candidates = candidates;
        params.candidate_threads = 1;
        params.record_period_s = record_period_s;
        params.validate("rhap.sim");
        const pipeline::PredictionMode mode = pipeline::parse_prediction_mode(method);
        sim::EpisodeResult run;
        {
          py::gil_scoped_release release;
          run = sim::run_episode(sc, mode, seed, params);
        }
        const nlohmann::json j = sim::episode_to_json(run);
        py::dict metrics;
        for (auto it = j["metrics"].begin(); it != j["metrics"].end(); ++it)
          metrics[py::str(it.key())] = metric_value(it.value());
        py::list frames;
        for (const sim::Frame& f : run.frames) frames.append(frame_dict(f));
        py::dict d;
        d["scenario"] = run.scenario;
        d["method"] = run.method;
        d["seed"] = run.seed;
        d["metrics"] = metrics;
        d["frames"] = frames;
        // The frames' times and configurations stacked, for plotting.
        std::vector<VecX> qs;
        std::vector<double> ts;
        for (const sim::Frame& f : run.frames) {
          qs.push_back(f.q);
          ts.push_back(f.t_s);
        }
        d["frame_times"] = py::array_t<double>(static_cast<py::ssize_t>(ts.size()), ts.data());
        d["frame_q"] = vecx_rows(qs, qs.empty() ? 0 : static_cast<int>(qs[0].size()));
        return d;
      },
      py::arg("scenario"), py::arg("method") = "rhap", py::arg("seed") = 0,
      py::arg("people") = "yield-late", py::arg("record") = true, py::arg("candidates") = 4,
      py::arg("record_period_s") = 0.2,
      "One simulated episode (oracle sensing): scenario is a name (rhap.scenario_names()) or a "
      "YAML path; method none, cvm, rhap or true-future. Returns a dict: metrics (as `rhap sim "
      "--json` runs), frames (t_s, q, spheres (S, 3) x/y/radius, people (P, 2), predictions, "
      "plan, collision, action, ...) when record is true; frame_times (F,) and frame_q (F, dof) "
      "stack them.");
}

}  // namespace rhap::python
