#pragma once
// Where the goal-directed predictor's error comes from. For every scored person of every problem
// the GP predictor (gp_predictor.h) and CVM are scored, and the person's destination is taken as
// the goal nearest to where their track ends in the recording (within destination_radius_m; else
// "not in the goal list") — the destination is read for the diagnosis only, never by a predictor.
// Each person gets the first cause that applies:
//   kNotInGoalList  the track ends farther than destination_radius_m from every goal
//   kWrongGoal      the most probable hypothesis is another goal, or "none"
//   kWrongTiming    the right goal, but the predicted time to it, ‖ĝ − p‖/s̄, is off the true
//                   arrival time (when the recorded track comes closest to it) by more than
//                   timing_tolerance (relative) and 1 s
//   kObstacle       the true path passes within obstacle_clearance_m of an obstacle
//   kFine           none of these
#include <string>
#include <vector>

#include "rhap/prediction/gp_predictor.h"
#include "rhap/prediction/metrics.h"
#include "rhap/prediction/protocol.h"

namespace rhap::prediction {

enum class ErrorCause { kNotInGoalList, kWrongGoal, kWrongTiming, kObstacle, kFine };
const char* to_string(ErrorCause c);

struct DiagnosisParams {
  double destination_radius_m = 2.5;  // a track ending this close to a goal went there
  double timing_tolerance = 0.3;      // relative error of the time to goal that counts as wrong
  double obstacle_clearance_m = 0.3;  // a true path this close to an obstacle is "obstacles"

  template <class V>
  void visit(V& v) {
    v.field("destination_radius_m", destination_radius_m,
            "a track ending this close to a goal went there");
    v.field("timing_tolerance", timing_tolerance, "relative time-to-goal error that is wrong");
    v.field("obstacle_clearance_m", obstacle_clearance_m,
            "a true path this close to an obstacle: obstacles");
  }
};

struct DiagnosisRow {
  size_t problem = 0;  // index into the problems
  int person = 0;      // index into scene.people
  int id = 0;
  double t_now_s = 0.0;
  DisplacementError rhap, cvm;
  ErrorCause cause = ErrorCause::kFine;
  int true_goal = -1;              // into scene.goals_m (−1: not in the goal list)
  int predicted_goal = -1;         // most probable hypothesis (−1: none)
  double true_goal_posterior = 0;  // p(true goal | O) (0 when not in the list)
  double none_posterior = 0;       // p(none | O)
  double predicted_arrival_s = 0;  // ‖ĝ − p‖ / s̄ for the true goal (NaN without one)
  double true_arrival_s = 0;       // from the recording (NaN without a true goal)
  bool early_in_track = false;     // the observation starts within one step of the track's start
  PersonPrediction prediction;     // rhap's full prediction (hypotheses, posterior)
  std::vector<Vec2> cvm_m;         // CVM's prediction
};

// One row per scored person of `problems` (futures at least horizon_steps long), each scene with
// its goals and map. rhap::Error when a person's track id is not in `dataset`.
std::vector<DiagnosisRow> diagnose(const Dataset& dataset,
                                   const std::vector<PredictionProblem>& problems,
                                   const GpPredictor& rhap, int horizon_steps,
                                   const DiagnosisParams& params = {});

// Per cause: people, mean ADE of rhap and CVM, and the share of rhap's summed excess over CVM,
// Σ max(0, ADE_rhap − ADE_cvm), that the cause carries; as a Markdown table.
std::string format_diagnosis(const std::vector<DiagnosisRow>& rows);

}  // namespace rhap::prediction
