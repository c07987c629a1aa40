#pragma once
// Avoidance of a point that moves in time (the predictor's robot-avoidance factor; the authors'
// AgentAvoidanceFactor, with its uninitialised-Jacobian bug not repeated): for each body sphere s,
//   e_s = h(‖p_s(q) − o(t_i)‖; ε + r_s) / σ,   h(d; a) = max(0, a − d),
// ∂e_s/∂q = −(p_s − o)ᵀ/‖p_s − o‖ · J_s / σ inside the band (a fixed direction when p_s = o).
// The moving point o(t) is linear between timed samples and held before/after them.
#include <memory>
#include <vector>

#include "rhap/graph/factor.h"
#include "rhap/robot/robot_model.h"

namespace rhap::planning {

template <int D>
class MovingPoint {
 public:
  // Samples (t_k, o_k) with strictly increasing, finite times; at least one.
  MovingPoint(std::vector<double> times_s, std::vector<Vec<D>> positions_m);
  Vec<D> at(double t_s) const;

 private:
  std::vector<double> times_s_;
  std::vector<Vec<D>> positions_m_;
};

template <int D>
class AvoidanceFactor final : public graph::Factor {
 public:
  AvoidanceFactor(int key, std::shared_ptr<const robot::RobotModel> robot,
                  std::shared_ptr<const MovingPoint<D>> other, double t_s, double epsilon_m,
                  double sigma);

  void evaluate(const std::vector<const VecX*>& x, VecX* e, std::vector<MatX>* J) const override;
  std::string name() const override { return "avoidance"; }

 private:
  std::shared_ptr<const robot::RobotModel> robot_;
  std::shared_ptr<const MovingPoint<D>> other_;
  double t_s_, epsilon_m_, sigma_;
};

}  // namespace rhap::planning
