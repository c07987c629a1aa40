#pragma once
// What a trajectory predictor sees at one moment (an ATLAS "problem"): the observed history of
// every person in view, sampled at a fixed step, plus context — goals, a 2-D obstacle field,
// point obstacles and, when there is one, the robot's planned motion. Positions in metres in the
// `map` frame; times in seconds.
#include <memory>
#include <string>
#include <vector>

#include "rhap/core/types.h"
#include "rhap/distance/field.h"

namespace rhap::prediction {

class GoalGeodesics;  // geodesic.h

// One person's observed history, oldest first, equally spaced by PredictionScene::dt_s; the last
// sample is the present.
struct ObservedTrack {
  int id = 0;
  std::vector<Vec2> positions_m;
};

struct PointObstacle {
  Vec2 centre_m = Vec2::Zero();
  double radius_m = 0.0;
};

struct PredictionScene {
  double dt_s = 0.4;                  // spacing of observed (and predicted) samples
  double t_now_s = 0.0;               // absolute time of the last observed sample
  std::vector<ObservedTrack> people;  // everyone observed
  std::vector<Vec2> goals_m;          // candidate destinations (may be empty)
  std::vector<double> goal_prior;     // p(G = g_k), same size as goals_m (empty = uniform)
  bool goals_discovered = false;      // goals_m come from goal discovery (goals.h), not a list
  std::shared_ptr<const distance::DistanceField2> obstacles;  // 2-D signed field (may be null)
  std::vector<PointObstacle> point_obstacles;                 // ATLAS obstacles.txt (may be empty)
  // Walking paths to goals around `obstacles` (geodesic.h; null: straight lines).
  std::shared_ptr<const GoalGeodesics> goal_paths;
  // The robot's positions at t_now + k·dt, k = 0, 1, … (empty when there is no robot).
  std::vector<Vec2> robot_positions_m;
};

// What a whole recording shares (goals, maps): copied into every problem's scene by
// apply_context, each part only when it is set here.
struct SceneContext {
  std::vector<Vec2> goals_m;
  std::vector<double> goal_prior;
  std::shared_ptr<const distance::DistanceField2> obstacles;
  std::vector<PointObstacle> point_obstacles;
  std::shared_ptr<const GoalGeodesics> goal_paths;
};

inline void apply_context(PredictionScene& scene, const SceneContext& context) {
  if (!context.goals_m.empty()) {
    scene.goals_m = context.goals_m;
    scene.goal_prior = context.goal_prior;
  }
  if (context.obstacles) scene.obstacles = context.obstacles;
  if (!context.point_obstacles.empty()) scene.point_obstacles = context.point_obstacles;
  if (context.goal_paths) scene.goal_paths = context.goal_paths;
}

// Predicted positions per person (same order as scene.people): [person][k] at t_now + (k+1)·dt,
// k = 0 … horizon_steps − 1.
using Prediction = std::vector<std::vector<Vec2>>;

// A multi-hypothesis prediction of one person: the point prediction (`mean_m`, what predict()
// returns) and alternatives with probabilities summing to 1 (most probable first), each laid out
// like mean_m.
struct PersonForecast {
  std::vector<Vec2> mean_m;
  std::vector<std::vector<Vec2>> hypotheses_m;
  std::vector<double> probabilities;
};
using Forecast = std::vector<PersonForecast>;  // same order as scene.people

class Predictor {
 public:
  virtual ~Predictor() = default;
  virtual std::string name() const = 0;
  // Throws rhap::Error on a scene it cannot handle (e.g. a person with no observation).
  virtual Prediction predict(const PredictionScene& scene, int horizon_steps) const = 0;
  // Multi-hypothesis prediction; by default predict() as one hypothesis of probability 1.
  virtual Forecast forecast(const PredictionScene& scene, int horizon_steps) const {
    Forecast out;
    for (std::vector<Vec2>& p : predict(scene, horizon_steps))
      out.push_back(PersonForecast{p, {p}, {1.0}});
    return out;
  }
};

}  // namespace rhap::prediction
