#include "rhap/prediction/diagnosis.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

#include "rhap/core/error.h"
#include "rhap/prediction/baselines.h"

namespace rhap::prediction {

const char* to_string(ErrorCause c) {
  switch (c) {
    case ErrorCause::kNotInGoalList:
      return "destination not in the goal list";
    case ErrorCause::kWrongGoal:
      return "wrong most probable goal (or none)";
    case ErrorCause::kWrongTiming:
      return "right goal, wrong time to goal";
    case ErrorCause::kObstacle:
      return "right goal and time, near obstacles";
    case ErrorCause::kFine:
      return "right goal and time, open floor";
  }
  return "?";
}

std::vector<DiagnosisRow> diagnose(const Dataset& dataset,
                                   const std::vector<PredictionProblem>& problems,
                                   const GpPredictor& rhap, int horizon_steps,
                                   const DiagnosisParams& params) {
  std::map<int, const TrackRecord*> tracks;
  for (const TrackRecord& t : dataset.tracks) tracks[t.id] = &t;
  const CvmPredictor cvm(SingleSample::kStationary);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<DiagnosisRow> rows;
  for (size_t pi = 0; pi < problems.size(); ++pi) {
    const PredictionProblem& pb = problems[pi];
    const PredictionScene& scene = pb.scene;
    const Prediction c = cvm.predict(scene, horizon_steps);
    for (size_t i = 0; i < scene.people.size(); ++i) {
      if (pb.futures_m[i].empty()) continue;
      DiagnosisRow r;
      r.problem = pi;
      r.person = static_cast<int>(i);
      r.id = scene.people[i].id;
      r.t_now_s = scene.t_now_s;
      const auto it = tracks.find(r.id);
      check(it != tracks.end(), "diagnose", "track " + std::to_string(r.id) + " not in dataset");
      const TrackRecord& track = *it->second;
      r.prediction = rhap.predict_person(scene, i, horizon_steps * scene.dt_s);
      std::vector<Vec2> mine;
      for (int k = 1; k <= horizon_steps; ++k)
        mine.push_back(r.prediction.position_at(scene.t_now_s + k * scene.dt_s));
      r.cvm_m = c[i];
      r.rhap = displacement_error(mine, pb.futures_m[i], horizon_steps);
      r.cvm = displacement_error(c[i], pb.futures_m[i], horizon_steps);
      const double t_first = scene.t_now_s - (scene.people[i].positions_m.size() - 1) * scene.dt_s;
      r.early_in_track = t_first - track.times_s.front() < scene.dt_s;

      // Destination: the goal nearest the track's end.
      double best = params.destination_radius_m;
      for (size_t k = 0; k < scene.goals_m.size(); ++k) {
        const double d = (scene.goals_m[k] - track.positions_m.back()).norm();
        if (d < best) {
          best = d;
          r.true_goal = static_cast<int>(k);
        }
      }
      const PersonPrediction& p = r.prediction;
      r.predicted_goal = p.goal_index;
      r.none_posterior = p.posterior.goal.empty() ? nan : p.posterior.none;
      r.predicted_arrival_s = r.true_arrival_s = nan;
      if (r.true_goal >= 0) {
        for (size_t c2 = 0; c2 < p.candidate_goals.size(); ++c2)
          if (p.candidate_goals[c2] == r.true_goal)
            r.true_goal_posterior = c2 < p.posterior.goal.size()        ? p.posterior.goal[c2]
                                    : c2 < p.intention.posterior.size() ? p.intention.posterior[c2]
                                                                        : 0.0;
        const Vec2 g = scene.goals_m[r.true_goal];
        double closest = INFINITY;
        for (size_t k = 0; k < track.times_s.size(); ++k) {
          const double d = (track.positions_m[k] - g).norm();
          if (track.times_s[k] > scene.t_now_s && d < closest) {
            closest = d;
            r.true_arrival_s = track.times_s[k] - scene.t_now_s;
          }
        }
        for (const PredictedHypothesis& h : p.hypotheses)
          if (h.goal_index == r.true_goal) r.predicted_arrival_s = h.trajectory.duration_s();
      }
      double clearance = INFINITY;
      if (scene.obstacles)
        for (const Vec2& q : pb.futures_m[i])
          clearance = std::min(clearance, scene.obstacles->distance(q, nullptr));
      if (r.true_goal < 0) {
        r.cause = ErrorCause::kNotInGoalList;
      } else if (r.predicted_goal != r.true_goal) {
        r.cause = ErrorCause::kWrongGoal;
      } else if (std::isfinite(r.predicted_arrival_s) &&
                 std::abs(r.predicted_arrival_s - r.true_arrival_s) >
                     std::max(1.0, params.timing_tolerance * r.true_arrival_s)) {
        r.cause = ErrorCause::kWrongTiming;
      } else if (clearance < params.obstacle_clearance_m) {
        r.cause = ErrorCause::kObstacle;
      } else {
        r.cause = ErrorCause::kFine;
      }
      rows.push_back(std::move(r));
    }
  }
  return rows;
}

std::string format_diagnosis(const std::vector<DiagnosisRow>& rows) {
  struct Sum {
    int n = 0, early = 0;
    double rhap = 0, cvm = 0, excess = 0;
  };
  std::map<ErrorCause, Sum> by;
  double excess = 0.0;
  for (const DiagnosisRow& r : rows) {
    Sum& s = by[r.cause];
    ++s.n;
    s.early += r.early_in_track;
    s.rhap += r.rhap.ade_m;
    s.cvm += r.cvm.ade_m;
    s.excess += std::max(0.0, r.rhap.ade_m - r.cvm.ade_m);
    excess += std::max(0.0, r.rhap.ade_m - r.cvm.ade_m);
  }
  std::ostringstream o;
  o << "| cause | people | early in track | rhap ADE | CVM ADE | share of rhap's excess |\n"
    << "|---|---|---|---|---|---|\n";
  for (const auto& [cause, s] : by) {
    char line[200];
    std::snprintf(line, sizeof line, "| %s | %d | %d | %.3f | %.3f | %.0f %% |\n", to_string(cause),
                  s.n, s.early, s.rhap / s.n, s.cvm / s.n,
                  excess > 0 ? 100.0 * s.excess / excess : 0.0);
    o << line;
  }
  return o.str();
}

}  // namespace rhap::prediction
