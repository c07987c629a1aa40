#pragma once
// The integrated framework's cycle (paper Fig. flowchart; docs/architecture.md "One cycle"): person
// observations → tracks → predictions (none | CVM | the paper's GP predictor) → predicted
// composite fields d(p, t) = min(static SDF, person cylinders at their predicted positions at t) →
// the receding-horizon planner. Knows nothing of simulation: the simulator, or a robot driver,
// feeds observations and the robot state and executes the trajectory it is handed.
//   none: each person composited at the last observed position, held for the whole horizon;
//   cvm:  p(t_now + k·dt) = p_last + v·(t_now − t_last + k·dt), v from the track's velocity fit
//         (prediction::TrackHistory::extrapolate);
//   rhap: the GP predictor (intention + GPMP2 on the 2-D floor field, the robot's current
//         position in its robot factor, as in the paper), read at t_now + k·dt;
//   true-future: the caller hands over each person's future (set_true_futures; a simulator's
//         ground truth): the upper bound of what prediction can give this planner.
// The composited people are also handed to the planner as moving obstacles (its left/right
// candidates, receding_horizon.h).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rhap/distance/composite.h"
#include "rhap/distance/grid_field.h"
#include "rhap/pipeline/observation.h"
#include "rhap/pipeline/rgbd_front_end.h"
#include "rhap/planning/receding_horizon.h"
#include "rhap/prediction/gp_predictor.h"
#include "rhap/prediction/tracks.h"

namespace rhap::pipeline {

enum class PredictionMode { kNone, kCvm, kRhap, kTrueFuture };
const char* to_string(PredictionMode m);
// "none" | "cvm" | "rhap" | "true-future" (rhap::Error otherwise).
PredictionMode parse_prediction_mode(const std::string& name);

struct PipelineParams {
  PredictionMode mode = PredictionMode::kRhap;
  distance::CompositeParams composite;  // 20 fields, 0.5 s apart, person cylinder r 0.3, h 2.0
  prediction::GpPredictorParams predictor = prediction::GpPredictorParams::paper_oxford_ihm();
  prediction::TrackParams tracks;
  double observation_dt_s = 0.4;  // the predictor's observation spacing
  int observation_steps = 8;      // ... and length (3.2 s)
  double forget_after_s = 2.0;    // a person not seen for this long is dropped (release: 2 s)
  planning::RecedingHorizonParams planner;
  // The HSR among walking people from perceived positions (what rhap sim and examples/driver
  // run): the rhap_hsr planner preset; people's velocity over two observation steps and slower
  // than 0.25 m/s standing (perceived positions are noisy: a still person's noise alone reads
  // ~0.1 m/s over one 0.4 s step); goals more than 90° off a person's heading not candidates
  // (someone who stopped at one goal, the only other behind them); no robot factor (people like
  // the paper's participants do not step around the robot, docs/results.md).
  static PipelineParams hsr_among_people();

  template <class V>
  void visit(V& v) {
    v.choice(
        "mode", mode, [](PredictionMode m) { return to_string(m); }, parse_prediction_mode,
        "none, cvm, rhap or true-future");
    v.group("composite", composite, "the predicted composite fields");
    v.group("predictor", predictor, "the GP predictor (rhap mode)");
    v.group("tracks", tracks, "the person tracks");
    v.field("observation_dt_s", observation_dt_s, "the predictor's observation spacing ...");
    v.field("observation_steps", observation_steps, "... and length");
    v.field("forget_after_s", forget_after_s, "a person not seen for this long is dropped");
    v.group("planner", planner, "the receding-horizon planner");
  }
  void validate() const;
};

struct CycleReport {
  planning::CycleResult plan;
  distance::Predictions predictions;  // what the fields were composited from
  std::vector<int> person_ids;        // id of each predictions.people[j]
  std::vector<int> chosen_goals;      // rhap: MAP goal index per person (−1 none)
  Timings timings;                    // stages "predict", "composite", "plan"
};

class PredictivePlanner {
 public:
  // static_field: the 3-D static SDF; floor_field: the 2-D field the predictor sees; person_goals:
  // the goal set of the intention recogniser (may be empty).
  PredictivePlanner(std::shared_ptr<const robot::RobotModel> robot,
                    std::shared_ptr<const distance::DistanceField3> static_field,
                    std::shared_ptr<const distance::DistanceField2> floor_field,
                    std::vector<Vec2> person_goals, PipelineParams params = {});
  void set_goal(const VecX& goal_q) { planner_.set_goal(goal_q); }
  void set_base_path_guess(planning::RecedingHorizonPlanner::BasePathGuess guess) {
    planner_.set_base_path_guess(std::move(guess));
  }
  // Person detections (any order of ids; per id increasing times, see TrackHistory).
  void observe(const std::vector<PersonObservation>& observations);
  // What the camera front end made of a frame: its new static map (when it changed), then its
  // people.
  void observe(const FrontEndStep& step);
  // A new static map (e.g. perception/static_map.h after a frame): the 3-D field for the planner
  // and the 2-D floor field for the predictor. rhap::Error when either is null.
  void update_map(std::shared_ptr<const distance::DistanceField3> static_field,
                  std::shared_ptr<const distance::DistanceField2> floor_field);
  // kTrueFuture: the people's futures for the next cycle, positions at t0_s + k·dt_s of the
  // composite's timesteps (validated: rhap::Error on bad input, keeping the previous ones).
  void set_true_futures(distance::Predictions futures, std::vector<int> ids);
  // One cycle at t_s with the robot's configuration and velocity (planner coordinates).
  CycleReport cycle(double t_s, const VecX& q, const VecX& v);
  const planning::RecedingHorizonPlanner& planner() const { return planner_; }
  // The composite field of the last cycle (before the first: the static field alone); each cycle
  // composites a new one and hands it to the planner, so a field given out is never changed.
  std::shared_ptr<const distance::LazyCompositeField> field() const { return field_; }
  const PipelineParams& params() const { return params_; }

 private:
  distance::Predictions predict(double t_s, const VecX& q, std::vector<int>* ids,
                                std::vector<int>* goals) const;

  std::shared_ptr<const robot::RobotModel> robot_;
  std::shared_ptr<const distance::DistanceField3> static_;
  std::shared_ptr<const distance::DistanceField2> floor_;
  std::vector<Vec2> person_goals_;
  PipelineParams params_;
  std::shared_ptr<const distance::LazyCompositeField> field_;
  planning::RecedingHorizonPlanner planner_;
  prediction::GpPredictor predictor_;
  std::map<int, prediction::TrackHistory> tracks_;
  distance::Predictions true_futures_;
  std::vector<int> true_future_ids_;
};

}  // namespace rhap::pipeline
