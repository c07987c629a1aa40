#pragma once
// Runs predictors over a dataset's problems (protocol.h) and tabulates ADE/FDE (metrics.h) and
// the multi-hypothesis kADE / kFDE / NLL (forecast_metrics.h) per method × horizon. Per cell:
// problems — mean ± std over problems of the per-problem mean over people (ATLAS's figure);  agents
// — over every (person, problem) pair;  tracks — the mean over track ids of each track's mean, so
// long tracks do not dominate. All figures are kept as counts, sums and sums of squares, so shards
// (`shard k of N` = problems k, k+N, …) merge exactly.
#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "rhap/prediction/forecast_metrics.h"
#include "rhap/prediction/metrics.h"
#include "rhap/prediction/protocol.h"
#include "rhap/prediction/scene.h"

namespace rhap::prediction {

struct EvaluationParams {
  std::vector<double> horizons_s = {1.6, 3.2, 4.8, 8.0};  // each a whole number of protocol steps
  // false: one problem set whose windows have a complete future up to the longest horizon (the
  // README's rule; every horizon scores the same problems). true: a separate extraction per
  // horizon, as ATLAS runs one experiment per prediction horizon (more problems at short ones).
  bool windows_per_horizon = false;
  // false: predict once per problem at the longest horizon and score its prefixes (exact for
  // predictors whose first k steps do not depend on the horizon, e.g. CVM/LVM); true: call
  // predict() once per horizon.
  bool predict_each_horizon = false;
  int shard_index = 0;  // evaluate problems shard_index, shard_index + shard_count, …
  int shard_count = 1;
  // evaluate(): goals and maps given to every extracted problem (apply_context).
  SceneContext context;
  // evaluate(): then called on every extracted scene (may be empty), e.g. to set the goals known
  // at the scene's t_now_s (causal_goals.h).
  std::function<void(PredictionScene&)> scene_context;
  ForecastScoreParams forecast_scores;  // k = 3, NLL σ = 0.1 m + 0.2 m/s · t
  // Called after each scored problem with (problems done, problems in this shard) per method
  // pass; may be empty.
  std::function<void(const std::string& method, int64_t done, int64_t total)> progress;

  // The context (goals and maps, data rather than settings) and the callbacks are left out.
  template <class V>
  void visit(V& v) {
    v.field("horizons_s", horizons_s, "each a whole number of protocol steps");
    v.field("windows_per_horizon", windows_per_horizon,
            "true: a separate problem extraction per horizon (as ATLAS)");
    v.field("predict_each_horizon", predict_each_horizon,
            "true: predict once per horizon (false: score prefixes of the longest)");
    v.field("shard_index", shard_index, "evaluate problems shard_index, + shard_count, …");
    v.field("shard_count", shard_count, "");
    v.group("forecast_scores", forecast_scores, "kADE / kFDE / NLL");
  }
};

struct TrackSums {
  int64_t count = 0;  // (problem) windows this track was scored in
  double ade_sum_m = 0.0;
  double fde_sum_m = 0.0;
};

struct EvaluationCell {
  double horizon_s = 0.0;
  int horizon_steps = 0;
  RunningStats ade_m, fde_m;              // over problems
  RunningStats agent_ade_m, agent_fde_m;  // over (person, problem) pairs
  RunningStats kade_m, kfde_m, nll;       // over problems (per-problem mean over people)
  std::map<int, TrackSums> tracks;        // per track id

  int64_t problems() const { return ade_m.count; }
  // Mean over tracks of each track's mean ADE/FDE (NaN when empty).
  DisplacementError per_track_mean() const;
};

struct MethodResult {
  std::string method;
  std::vector<EvaluationCell> cells;  // one per horizon, in EvaluationParams order
};

struct EvaluationTable {
  std::string dataset;
  std::string protocol;  // ProtocolParams::describe()
  bool windows_per_horizon = false;
  int shard_index = 0;
  int shard_count = 1;
  std::vector<MethodResult> methods;
};

// Protocol horizon steps of `horizons_s` (throws unless each is a whole number of steps ≥ 1).
std::vector<int> horizon_steps(const std::vector<double>& horizons_s, double step_s);

// Extracts problems (protocol.h) and scores every predictor. Throws rhap::Error on bad params, a
// predictor that throws (the message names method and problem), or a non-finite prediction.
EvaluationTable evaluate(const Dataset& dataset, const ProtocolParams& protocol,
                         const std::vector<const Predictor*>& predictors,
                         const EvaluationParams& params = {});

// Scores predictors on given problems (each with futures at least the longest horizon long).
// params.windows_per_horizon is ignored (the problems are fixed).
EvaluationTable evaluate_problems(const std::vector<PredictionProblem>& problems, double step_s,
                                  const std::vector<const Predictor*>& predictors,
                                  const EvaluationParams& params = {});

// Combines the shards 0 … N−1 of one evaluation into the unsharded table. Throws when shards are
// missing, repeated, or disagree on dataset, protocol, methods or horizons.
EvaluationTable merge_shards(const std::vector<EvaluationTable>& shards);

void to_json(nlohmann::json& j, const EvaluationTable& table);
void from_json(const nlohmann::json& j, EvaluationTable& table);

// A human table: one row per method × horizon with ADE/FDE mean ± std, problem and agent counts,
// and the per-track means.
std::string format_table(const EvaluationTable& table);

}  // namespace rhap::prediction
