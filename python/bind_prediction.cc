// rhap.predict (tracks -> predictions with probabilities), rhap.resample_track (timestamped
// samples -> the fixed step the predictors take), rhap.predictor_names and rhap.evaluate (the
// ATLAS protocol's ADE/FDE on a dataset).
#include <pybind11/stl.h>

#include <optional>

#include "bind_util.h"
#include "rhap/io/datasets.h"
#include "rhap/prediction/evaluate.h"
#include "rhap/prediction/registry.h"
#include "rhap/prediction/tracks.h"

namespace rhap::python {
namespace {

py::array_t<double> stack_paths(const std::vector<std::vector<Vec2>>& paths, int steps) {
  py::array_t<double> a(
      {static_cast<py::ssize_t>(paths.size()), static_cast<py::ssize_t>(steps), py::ssize_t{2}});
  auto w = a.mutable_unchecked<3>();
  for (size_t i = 0; i < paths.size(); ++i)
    for (int k = 0; k < steps; ++k) {
      const Vec2 p = k < static_cast<int>(paths[i].size()) ? paths[i][k] : Vec2::Constant(NAN);
      w(i, k, 0) = p.x();
      w(i, k, 1) = p.y();
    }
  return a;
}

prediction::PredictorChoice choice_for(const std::string& preset, const std::string& social) {
  prediction::PredictorChoice c;
  c.rhap = prediction::gp_predictor_preset(preset);
  c.social_force = social;
  return c;
}

py::dict cell_summary(const prediction::EvaluationCell& c) {
  py::dict d;
  d["horizon_s"] = c.horizon_s;
  d["horizon_steps"] = c.horizon_steps;
  d["problems"] = c.problems();
  d["ade_m"] = c.ade_m.mean();
  d["fde_m"] = c.fde_m.mean();
  d["agent_ade_m"] = c.agent_ade_m.mean();
  d["agent_fde_m"] = c.agent_fde_m.mean();
  d["kade_m"] = c.kade_m.mean();
  d["kfde_m"] = c.kfde_m.mean();
  d["nll"] = c.nll.mean();
  return d;
}

// A dataset file and the protocol to read it with: an ATLAS dataset config (frame period,
// smoothing, downsampling, observation, horizon) or the README's protocol with frame_period_s.
struct DatasetInput {
  prediction::Dataset data;
  prediction::ProtocolParams protocol = prediction::ProtocolParams::atlas();
};

DatasetInput read_dataset(const std::string& dataset, const std::string& config,
                          std::optional<double> frame_period_s, const std::string& format) {
  DatasetInput in;
  double period = frame_period_s.value_or(0.0);
  if (!config.empty()) {
    const io::AtlasDatasetConfig cfg = io::read_atlas_dataset_config(config);
    in.protocol = io::atlas_protocol(cfg);
    if (!frame_period_s) period = cfg.frame_period_s();
  }
  const auto ends_with = [&](const char* e) {
    const std::string x(e);
    return dataset.size() > x.size() &&
           dataset.compare(dataset.size() - x.size(), x.size(), x) == 0;
  };
  const std::string fmt = !format.empty()     ? format
                          : ends_with(".csv") ? "csv"
                          : ends_with(".txt") ? "eth"
                                              : "atlas";
  if (fmt == "csv") {
    in.data = io::read_csv_tracks(dataset);
    return in;
  }
  check(fmt == "atlas" || fmt == "eth", "rhap: format",
        "'" + fmt + "' is not one of atlas, eth, csv");
  check(period > 0, dataset, "frame-numbered data needs frame_period_s= or an ATLAS config=");
  in.data =
      fmt == "atlas" ? io::read_atlas_ndjson(dataset, period) : io::read_eth_txt(dataset, period);
  return in;
}

// rhap.predictor_names, rhap.predict and rhap.resample_track.
void bind_predictors(py::module_& m) {
  m.def("predictor_names", &prediction::predictor_names,
        "every method rhap.predict and rhap.evaluate accept");

  m.def(
      "predict",
      [](const py::object& tracks, const std::string& method, int horizon_steps, double dt_s,
         double t_now_s, const py::object& goals, std::vector<double> goal_prior,
         std::shared_ptr<distance::DistanceField2> obstacles, const py::object& robot_positions,
         const std::string& preset, const std::string& social_force) {
        prediction::PredictionScene scene;
        scene.dt_s = dt_s;
        scene.t_now_s = t_now_s;
        py::list items;
        std::vector<int> ids;
        if (py::isinstance<py::dict>(tracks)) {
          for (auto kv : tracks.cast<py::dict>()) {
            ids.push_back(kv.first.cast<int>());
            items.append(kv.second);
          }
        } else {
          items = py::list(tracks);
          for (size_t i = 0; i < items.size(); ++i) ids.push_back(static_cast<int>(i));
        }
        for (size_t i = 0; i < items.size(); ++i)
          scene.people.push_back({ids[i], vec2_list(items[i], "rhap.predict: tracks[" +
                                                                  std::to_string(ids[i]) + "]")});
        if (!goals.is_none()) scene.goals_m = vec2_list(goals, "rhap.predict: goals");
        check(goal_prior.empty() || goal_prior.size() == scene.goals_m.size(),
              "rhap.predict: goal_prior",
              "has " + std::to_string(goal_prior.size()) + " entries for " +
                  std::to_string(scene.goals_m.size()) + " goals");
        scene.goal_prior = std::move(goal_prior);
        scene.obstacles = obstacles;
        if (!robot_positions.is_none())
          scene.robot_positions_m = vec2_list(robot_positions, "rhap.predict: robot_positions");
        check(horizon_steps >= 1, "rhap.predict", "horizon_steps must be >= 1");
        const auto predictor = prediction::make_predictor(method, choice_for(preset, social_force));
        prediction::Forecast f;
        {
          py::gil_scoped_release release;
          f = predictor->forecast(scene, horizon_steps);
        }
        std::vector<std::vector<Vec2>> means;
        py::list hyps, probs;
        for (const prediction::PersonForecast& p : f) {
          means.push_back(p.mean_m);
          hyps.append(stack_paths(p.hypotheses_m, horizon_steps));
          probs.append(py::array_t<double>(static_cast<py::ssize_t>(p.probabilities.size()),
                                           p.probabilities.data()));
        }
        py::dict d;
        d["method"] = method;
        d["ids"] = ids;
        d["times"] = [&] {
          py::array_t<double> t(horizon_steps);
          for (int k = 0; k < horizon_steps; ++k) t.mutable_at(k) = t_now_s + (k + 1) * dt_s;
          return t;
        }();
        d["mean"] = stack_paths(means, horizon_steps);
        d["hypotheses"] = hyps;
        d["probabilities"] = probs;
        return d;
      },
      py::arg("tracks"), py::arg("method") = "rhap", py::arg("horizon_steps") = 12,
      py::arg("dt_s") = 0.4, py::arg("t_now_s") = 0.0, py::arg("goals") = py::none(),
      py::arg("goal_prior") = std::vector<double>{}, py::arg("obstacles") = nullptr,
      py::arg("robot_positions") = py::none(), py::arg("preset") = "default",
      py::arg("social_force") = "default",
      "Predicts every person: tracks is a list (or {id: array}) of observed (T, 2) positions, "
      "oldest first, dt_s apart, the last at t_now_s. Returns a dict: mean (P, H, 2) at "
      "t_now_s + (k+1)·dt_s, hypotheses (one (K, H, 2) array per person) and probabilities "
      "(one (K,) array per person, summing to 1).");

  m.def(
      "resample_track",
      [](const py::array_t<double, py::array::c_style | py::array::forcecast>& times,
         const py::object& positions, double t_end_s, double dt_s, int count) {
        const std::vector<Vec2> p = vec2_list(positions, "rhap.resample_track: positions");
        check(times.ndim() == 1 && static_cast<size_t>(times.shape(0)) == p.size(),
              "rhap.resample_track", "times must have one entry per position");
        prediction::TrackHistory h;
        for (size_t i = 0; i < p.size(); ++i) h.add(times.at(i), p[i]);
        const prediction::ResampledTrack r = h.resample(t_end_s, dt_s, count);
        check(r.ok(), "rhap.resample_track", r.message);
        return vec2_array(r.positions_m);
      },
      py::arg("times"), py::arg("positions"), py::arg("t_end_s"), py::arg("dt_s"), py::arg("count"),
      "count positions dt_s apart ending at t_end_s, interpolated from timestamped samples");
}

// rhap.problems and rhap.evaluate: the ATLAS protocol on a dataset.
void bind_evaluation(py::module_& m) {
  m.def(
      "problems",
      [](const std::string& dataset, const std::string& config,
         std::optional<double> frame_period_s, std::optional<int> observation_steps,
         std::optional<int> future_steps, const std::string& format) {
        DatasetInput in = read_dataset(dataset, config, frame_period_s, format);
        if (observation_steps) in.protocol.observation_steps = *observation_steps;
        if (future_steps) in.protocol.horizon_steps = {*future_steps};
        std::vector<prediction::PredictionProblem> problems;
        {
          py::gil_scoped_release release;
          problems = prediction::extract_problems(in.data, in.protocol);
        }
        py::list out;
        for (const prediction::PredictionProblem& p : problems) {
          py::dict d;
          py::list tracks, futures;
          std::vector<int> ids;
          for (const prediction::ObservedTrack& t : p.scene.people) {
            ids.push_back(t.id);
            tracks.append(vec2_array(t.positions_m));
          }
          for (const auto& f : p.futures_m) futures.append(vec2_array(f));
          d["t_now_s"] = p.scene.t_now_s;
          d["dt_s"] = p.scene.dt_s;
          d["ids"] = ids;
          d["tracks"] = tracks;
          d["futures"] = futures;
          out.append(d);
        }
        return out;
      },
      py::arg("dataset"), py::kw_only(), py::arg("config") = "",
      py::arg("frame_period_s") = py::none(), py::arg("observation_steps") = py::none(),
      py::arg("future_steps") = py::none(), py::arg("format") = "",
      "The ATLAS protocol's problems of a dataset, in window order: per problem t_now_s, dt_s, "
      "ids, tracks (observed (T, 2) per person, rhap.predict's input) and futures (the ground "
      "truth (H, 2) per person).");

  m.def(
      "evaluate",
      [](const std::string& dataset, std::vector<std::string> methods, const std::string& config,
         std::optional<double> frame_period_s, std::optional<std::vector<double>> horizons_s,
         const std::string& goals, const std::string& obstacles, const std::string& format,
         const std::string& preset) {
        DatasetInput in = read_dataset(dataset, config, frame_period_s, format);
        prediction::ProtocolParams& protocol = in.protocol;
        const prediction::Dataset& data = in.data;
        prediction::EvaluationParams params;
        if (horizons_s) {
          params.horizons_s = *horizons_s;
        } else {
          params.horizons_s.clear();
          for (int s : protocol.horizon_steps) params.horizons_s.push_back(s * protocol.step_s);
        }
        protocol.horizon_steps = prediction::horizon_steps(params.horizons_s, protocol.step_s);
        if (!goals.empty()) params.context.goals_m = io::read_points(goals);
        if (!obstacles.empty())
          params.context.point_obstacles = io::read_point_obstacles(obstacles);
        std::vector<std::unique_ptr<prediction::Predictor>> owned;
        std::vector<const prediction::Predictor*> predictors;
        for (const std::string& name : methods) {
          owned.push_back(prediction::make_predictor(name, choice_for(preset, "default")));
          predictors.push_back(owned.back().get());
        }
        prediction::EvaluationTable table;
        {
          py::gil_scoped_release release;
          table = prediction::evaluate(data, protocol, predictors, params);
        }
        py::dict summary;
        for (const prediction::MethodResult& r : table.methods) {
          py::list cells;
          for (const prediction::EvaluationCell& c : r.cells) cells.append(cell_summary(c));
          summary[py::str(r.method)] = cells;
        }
        nlohmann::json j;
        to_json(j, table);
        py::dict d;
        d["dataset"] = table.dataset;
        d["protocol"] = table.protocol;
        d["methods"] = summary;
        d["table"] = json_to_py(j);
        d["text"] = prediction::format_table(table);
        return d;
      },
      py::arg("dataset"), py::arg("methods") = std::vector<std::string>{"cvm", "lvm"},
      py::kw_only(), py::arg("config") = "", py::arg("frame_period_s") = py::none(),
      py::arg("horizons_s") = py::none(), py::arg("goals") = "", py::arg("obstacles") = "",
      py::arg("format") = "", py::arg("preset") = "default",
      "ADE/FDE of predictors under the ATLAS protocol. dataset: ATLAS .ndjson, ETH .txt or rhap "
      ".csv; config: an ATLAS dataset_config_*.yaml (protocol, frame period, horizon). Returns "
      "a dict: methods {name: [per-horizon means]}, table (the full JSON table, as `rhap "
      "predict eval --json`), text (the printed table).");
}

}  // namespace

void init_prediction(py::module_& m) {
  bind_predictors(m);
  bind_evaluation(m);
}

}  // namespace rhap::python
