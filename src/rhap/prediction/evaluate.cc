#include "rhap/prediction/evaluate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "rhap/core/error.h"

namespace rhap::prediction {
namespace {

void check_shards(const EvaluationParams& p) {
  check(p.shard_count >= 1, "EvaluationParams", "shard_count must be >= 1");
  check(p.shard_index >= 0 && p.shard_index < p.shard_count, "EvaluationParams",
        "shard_index must be in [0, shard_count)");
  check(!p.horizons_s.empty(), "EvaluationParams", "horizons_s must not be empty");
}

// Scores `predicted` against problem `pb` at one horizon into `cell`.
void score(const Forecast& forecast, const PredictionProblem& pb, const ForecastScoreParams& fs,
           EvaluationCell& cell) {
  Prediction predicted;
  for (const PersonForecast& f : forecast) predicted.push_back(f.mean_m);
  const ProblemError e = problem_error(predicted, pb.futures_m, cell.horizon_steps);
  ForecastError k;
  for (size_t i : e.index) {
    const ForecastError f =
        forecast_error(forecast[i], pb.futures_m[i], cell.horizon_steps, pb.scene.dt_s, fs);
    k.kade_m += f.kade_m / e.index.size();
    k.kfde_m += f.kfde_m / e.index.size();
    k.nll += f.nll / e.index.size();
  }
  cell.kade_m.add(k.kade_m);
  cell.kfde_m.add(k.kfde_m);
  cell.nll.add(k.nll);
  cell.ade_m.add(e.mean.ade_m);
  cell.fde_m.add(e.mean.fde_m);
  for (size_t i = 0; i < e.people.size(); ++i) {
    cell.agent_ade_m.add(e.people[i].ade_m);
    cell.agent_fde_m.add(e.people[i].fde_m);
    TrackSums& t = cell.tracks[pb.scene.people[e.index[i]].id];
    ++t.count;
    t.ade_sum_m += e.people[i].ade_m;
    t.fde_sum_m += e.people[i].fde_m;
  }
}

Forecast run(const Predictor& predictor, const PredictionProblem& pb, size_t index, int horizon) {
  const std::string where = "evaluate: method " + predictor.name() + ", problem " +
                            std::to_string(index) + " (t_now " + std::to_string(pb.scene.t_now_s) +
                            " s)";
  Forecast out;
  try {
    out = predictor.forecast(pb.scene, horizon);
  } catch (const Error& e) {
    throw Error(where + ": " + e.what());
  }
  check(out.size() == pb.scene.people.size(), where,
        "predicted " + std::to_string(out.size()) + " people, the scene has " +
            std::to_string(pb.scene.people.size()));
  for (size_t i = 0; i < out.size(); ++i) {
    const std::string who = "person " + std::to_string(pb.scene.people[i].id);
    check(static_cast<int>(out[i].mean_m.size()) >= horizon, where,
          "prediction of " + who + " has " + std::to_string(out[i].mean_m.size()) +
              " steps, needs " + std::to_string(horizon));
    for (const Vec2& p : out[i].mean_m)
      check(p.allFinite(), where, "non-finite predicted position for " + who);
    for (const std::vector<Vec2>& h : out[i].hypotheses_m)
      for (const Vec2& p : h)
        check(p.allFinite(), where, "non-finite hypothesis position for " + who);
  }
  return out;
}

// Scores problems[shard_index::shard_count] into the cells listed in `cells` (indices into
// result.cells).
void score_problems(const std::vector<PredictionProblem>& problems, const Predictor& predictor,
                    const EvaluationParams& params, const std::vector<size_t>& cells,
                    MethodResult& result) {
  int longest = 0;
  for (size_t c : cells) longest = std::max(longest, result.cells[c].horizon_steps);
  const int64_t total =
      problems.size() > static_cast<size_t>(params.shard_index)
          ? (static_cast<int64_t>(problems.size()) - params.shard_index - 1) / params.shard_count +
                1
          : 0;
  int64_t done = 0;
  for (size_t i = params.shard_index; i < problems.size(); i += params.shard_count) {
    if (params.progress && done > 0) params.progress(predictor.name(), done, total);
    ++done;
    const PredictionProblem& pb = problems[i];
    if (params.predict_each_horizon) {
      for (size_t c : cells)
        score(run(predictor, pb, i, result.cells[c].horizon_steps), pb, params.forecast_scores,
              result.cells[c]);
    } else {
      const Forecast p = run(predictor, pb, i, longest);
      for (size_t c : cells) score(p, pb, params.forecast_scores, result.cells[c]);
    }
  }
  if (params.progress) params.progress(predictor.name(), done, total);
}

MethodResult empty_result(const Predictor& predictor, const std::vector<double>& horizons_s,
                          const std::vector<int>& steps) {
  MethodResult r;
  r.method = predictor.name();
  for (size_t h = 0; h < steps.size(); ++h) {
    EvaluationCell c;
    c.horizon_s = horizons_s[h];
    c.horizon_steps = steps[h];
    r.cells.push_back(c);
  }
  return r;
}

void check_predictors(const std::vector<const Predictor*>& predictors) {
  check(!predictors.empty(), "evaluate", "no predictors given");
  for (const Predictor* p : predictors) check(p != nullptr, "evaluate", "null predictor");
}

void to_json(nlohmann::json& j, const RunningStats& s) {
  j = {{"count", s.count},
       {"sum", s.sum},
       {"sum_sq", s.sum_sq},
       {"mean", s.mean()},
       {"std", s.std()}};
}

RunningStats stats_from_json(const nlohmann::json& j) {
  RunningStats s;
  s.count = j.at("count").get<int64_t>();
  s.sum = j.at("sum").get<double>();
  s.sum_sq = j.at("sum_sq").get<double>();
  return s;
}

std::string fmt(const char* format, double a, double b) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

}  // namespace

DisplacementError EvaluationCell::per_track_mean() const {
  DisplacementError e;
  if (tracks.empty()) {
    e.ade_m = e.fde_m = std::numeric_limits<double>::quiet_NaN();
    return e;
  }
  for (const auto& [id, t] : tracks) {
    (void)id;
    e.ade_m += t.ade_sum_m / static_cast<double>(t.count);
    e.fde_m += t.fde_sum_m / static_cast<double>(t.count);
  }
  e.ade_m /= static_cast<double>(tracks.size());
  e.fde_m /= static_cast<double>(tracks.size());
  return e;
}

std::vector<int> horizon_steps(const std::vector<double>& horizons_s, double step_s) {
  check(std::isfinite(step_s) && step_s > 0.0, "horizon_steps", "step_s must be > 0");
  std::vector<int> out;
  for (double h : horizons_s) {
    const double u = h / step_s;
    const double r = std::round(u);
    check(std::isfinite(u) && r >= 1.0 && std::abs(u - r) <= 1e-6, "horizon_steps",
          "horizon " + std::to_string(h) + " s is not a whole number (>= 1) of " +
              std::to_string(step_s) + " s steps");
    out.push_back(static_cast<int>(r));
  }
  return out;
}

EvaluationTable evaluate_problems(const std::vector<PredictionProblem>& problems, double step_s,
                                  const std::vector<const Predictor*>& predictors,
                                  const EvaluationParams& params) {
  check_shards(params);
  check_predictors(predictors);
  const std::vector<int> steps = horizon_steps(params.horizons_s, step_s);
  EvaluationTable table;
  table.shard_index = params.shard_index;
  table.shard_count = params.shard_count;
  std::vector<size_t> all(steps.size());
  for (size_t h = 0; h < steps.size(); ++h) all[h] = h;
  for (const Predictor* p : predictors) {
    MethodResult r = empty_result(*p, params.horizons_s, steps);
    score_problems(problems, *p, params, all, r);
    table.methods.push_back(std::move(r));
  }
  return table;
}

EvaluationTable evaluate(const Dataset& dataset, const ProtocolParams& protocol,
                         const std::vector<const Predictor*>& predictors,
                         const EvaluationParams& params) {
  check_shards(params);
  check_predictors(predictors);
  protocol.validate();
  const std::vector<int> steps = horizon_steps(params.horizons_s, protocol.step_s);
  EvaluationTable table;
  if (!params.windows_per_horizon) {
    const int longest = *std::max_element(steps.begin(), steps.end());
    std::vector<PredictionProblem> problems = extract_problems(dataset, protocol, longest);
    for (PredictionProblem& pb : problems) {
      apply_context(pb.scene, params.context);
      if (params.scene_context) params.scene_context(pb.scene);
    }
    table = evaluate_problems(problems, protocol.step_s, predictors, params);
  } else {
    table.shard_index = params.shard_index;
    table.shard_count = params.shard_count;
    for (const Predictor* p : predictors) {
      table.methods.push_back(empty_result(*p, params.horizons_s, steps));
    }
    for (size_t h = 0; h < steps.size(); ++h) {
      std::vector<PredictionProblem> problems = extract_problems(dataset, protocol, steps[h]);
      for (PredictionProblem& pb : problems) {
        apply_context(pb.scene, params.context);
        if (params.scene_context) params.scene_context(pb.scene);
      }
      for (size_t m = 0; m < predictors.size(); ++m) {
        score_problems(problems, *predictors[m], params, {h}, table.methods[m]);
      }
    }
  }
  table.dataset = dataset.name;
  table.protocol = protocol.describe();
  table.windows_per_horizon = params.windows_per_horizon;
  return table;
}

EvaluationTable merge_shards(const std::vector<EvaluationTable>& shards) {
  const std::string where = "merge_shards";
  check(!shards.empty(), where, "no shards given");
  const EvaluationTable& first = shards.front();
  const int n = first.shard_count;
  check(static_cast<int>(shards.size()) == n, where,
        "expected " + std::to_string(n) + " shards, got " + std::to_string(shards.size()));
  std::set<int> seen;
  EvaluationTable out = first;
  out.shard_index = 0;
  out.shard_count = 1;
  for (size_t s = 0; s < shards.size(); ++s) {
    const EvaluationTable& t = shards[s];
    check(t.shard_count == n, where, "shard " + std::to_string(s) + " has a different count");
    check(seen.insert(t.shard_index).second, where,
          "shard index " + std::to_string(t.shard_index) + " appears twice");
    check(t.dataset == first.dataset && t.protocol == first.protocol &&
              t.windows_per_horizon == first.windows_per_horizon,
          where, "shard " + std::to_string(s) + " comes from a different dataset or protocol");
    check(t.methods.size() == first.methods.size(), where, "shards list different methods");
    if (s == 0) continue;
    for (size_t m = 0; m < t.methods.size(); ++m) {
      const MethodResult& a = t.methods[m];
      MethodResult& b = out.methods[m];
      check(a.method == b.method && a.cells.size() == b.cells.size(), where,
            "shards list different methods or horizons");
      for (size_t c = 0; c < a.cells.size(); ++c) {
        const EvaluationCell& x = a.cells[c];
        EvaluationCell& y = b.cells[c];
        check(x.horizon_steps == y.horizon_steps, where, "shards use different horizons");
        y.ade_m.merge(x.ade_m);
        y.fde_m.merge(x.fde_m);
        y.agent_ade_m.merge(x.agent_ade_m);
        y.agent_fde_m.merge(x.agent_fde_m);
        y.kade_m.merge(x.kade_m);
        y.kfde_m.merge(x.kfde_m);
        y.nll.merge(x.nll);
        for (const auto& [id, tr] : x.tracks) {
          TrackSums& z = y.tracks[id];
          z.count += tr.count;
          z.ade_sum_m += tr.ade_sum_m;
          z.fde_sum_m += tr.fde_sum_m;
        }
      }
    }
  }
  return out;
}

void to_json(nlohmann::json& j, const EvaluationTable& table) {
  j = nlohmann::json::object();
  j["dataset"] = table.dataset;
  j["protocol"] = table.protocol;
  j["windows_per_horizon"] = table.windows_per_horizon;
  j["shard_index"] = table.shard_index;
  j["shard_count"] = table.shard_count;
  nlohmann::json methods = nlohmann::json::array();
  for (const MethodResult& m : table.methods) {
    nlohmann::json cells = nlohmann::json::array();
    for (const EvaluationCell& c : m.cells) {
      nlohmann::json cj;
      cj["horizon_s"] = c.horizon_s;
      cj["horizon_steps"] = c.horizon_steps;
      cj["problems"] = c.problems();
      to_json(cj["ade_m"], c.ade_m);
      to_json(cj["fde_m"], c.fde_m);
      to_json(cj["agent_ade_m"], c.agent_ade_m);
      to_json(cj["agent_fde_m"], c.agent_fde_m);
      to_json(cj["kade_m"], c.kade_m);
      to_json(cj["kfde_m"], c.kfde_m);
      to_json(cj["nll"], c.nll);
      const DisplacementError pt = c.per_track_mean();
      cj["track_count"] = c.tracks.size();
      cj["track_mean_ade_m"] = pt.ade_m;
      cj["track_mean_fde_m"] = pt.fde_m;
      nlohmann::json tracks = nlohmann::json::array();
      for (const auto& [id, t] : c.tracks) {
        tracks.push_back({{"id", id},
                          {"count", t.count},
                          {"ade_sum_m", t.ade_sum_m},
                          {"fde_sum_m", t.fde_sum_m}});
      }
      cj["tracks"] = std::move(tracks);
      cells.push_back(std::move(cj));
    }
    methods.push_back({{"method", m.method}, {"cells", std::move(cells)}});
  }
  j["methods"] = std::move(methods);
}

void from_json(const nlohmann::json& j, EvaluationTable& table) {
  try {
    table = EvaluationTable{};
    table.dataset = j.at("dataset").get<std::string>();
    table.protocol = j.at("protocol").get<std::string>();
    table.windows_per_horizon = j.at("windows_per_horizon").get<bool>();
    table.shard_index = j.at("shard_index").get<int>();
    table.shard_count = j.at("shard_count").get<int>();
    for (const nlohmann::json& mj : j.at("methods")) {
      MethodResult m;
      m.method = mj.at("method").get<std::string>();
      for (const nlohmann::json& cj : mj.at("cells")) {
        EvaluationCell c;
        c.horizon_s = cj.at("horizon_s").get<double>();
        c.horizon_steps = cj.at("horizon_steps").get<int>();
        c.ade_m = stats_from_json(cj.at("ade_m"));
        c.fde_m = stats_from_json(cj.at("fde_m"));
        c.agent_ade_m = stats_from_json(cj.at("agent_ade_m"));
        c.agent_fde_m = stats_from_json(cj.at("agent_fde_m"));
        if (cj.contains("kade_m")) {
          c.kade_m = stats_from_json(cj.at("kade_m"));
          c.kfde_m = stats_from_json(cj.at("kfde_m"));
          c.nll = stats_from_json(cj.at("nll"));
        }
        for (const nlohmann::json& tj : cj.at("tracks")) {
          TrackSums t;
          t.count = tj.at("count").get<int64_t>();
          t.ade_sum_m = tj.at("ade_sum_m").get<double>();
          t.fde_sum_m = tj.at("fde_sum_m").get<double>();
          c.tracks[tj.at("id").get<int>()] = t;
        }
        m.cells.push_back(std::move(c));
      }
      table.methods.push_back(std::move(m));
    }
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("evaluation table JSON: ") + e.what());
  }
}

std::string format_table(const EvaluationTable& table) {
  std::ostringstream s;
  s << "dataset " << table.dataset << ", protocol " << table.protocol
    << (table.windows_per_horizon ? ", windows per horizon"
                                  : ", windows complete to the longest horizon");
  if (table.shard_count > 1) s << ", shard " << table.shard_index << " of " << table.shard_count;
  s << "\n";
  s << "method      horizon  problems  ADE mean±std (m)  FDE mean±std (m)  agents  agent ADE/FDE"
       "   tracks  track ADE/FDE  kADE/kFDE      NLL\n";
  for (const MethodResult& m : table.methods) {
    for (const EvaluationCell& c : m.cells) {
      const DisplacementError pt = c.per_track_mean();
      char head[64];
      std::snprintf(head, sizeof head, "%-10s %5.1f s %9lld  ", m.method.c_str(), c.horizon_s,
                    static_cast<long long>(c.problems()));
      s << head << fmt("%.3f ± %.3f     ", c.ade_m.mean(), c.ade_m.std())
        << fmt("%.3f ± %.3f     ", c.fde_m.mean(), c.fde_m.std());
      char tail[160];
      std::snprintf(
          tail, sizeof tail, "%6lld  %.3f / %.3f   %6zu  %.3f / %.3f  %.3f / %.3f  %6.2f\n",
          static_cast<long long>(c.agent_ade_m.count), c.agent_ade_m.mean(), c.agent_fde_m.mean(),
          c.tracks.size(), pt.ade_m, pt.fde_m, c.kade_m.mean(), c.kfde_m.mean(), c.nll.mean());
      s << tail;
    }
  }
  return s.str();
}

}  // namespace rhap::prediction
