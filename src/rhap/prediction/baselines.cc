#include "rhap/prediction/baselines.h"

#include <cmath>

#include "rhap/core/error.h"

namespace rhap::prediction {

Prediction ConstantVelocityBase::predict(const PredictionScene& scene, int horizon_steps) const {
  const std::string where = name() + "::predict";
  check(horizon_steps >= 0, where, "horizon_steps must be >= 0");
  check(std::isfinite(scene.dt_s) && scene.dt_s > 0.0, where, "scene.dt_s must be > 0");
  Prediction out;
  out.reserve(scene.people.size());
  for (const ObservedTrack& person : scene.people) {
    const std::vector<Vec2>& x = person.positions_m;
    const std::string who = where + ": person " + std::to_string(person.id);
    check(!x.empty(), who, "has no observed positions");
    for (const Vec2& p : x) check(p.allFinite(), who, "has a non-finite observed position");
    Vec2 v = Vec2::Zero();
    if (x.size() == 1) {
      check(single_ == SingleSample::kStationary, who,
            "has a single observed position; a velocity needs >= 2 (construct the predictor "
            "with SingleSample::kStationary to predict standing still)");
    } else {
      v = step_velocity(x);
    }
    std::vector<Vec2> future;
    future.reserve(horizon_steps);
    for (int k = 1; k <= horizon_steps; ++k) future.push_back(x.back() + k * v);
    out.push_back(std::move(future));
  }
  return out;
}

Vec2 CvmPredictor::step_velocity(const std::vector<Vec2>& x) const {
  return x[x.size() - 1] - x[x.size() - 2];
}

Vec2 LvmPredictor::step_velocity(const std::vector<Vec2>& x) const {
  return (x.back() - x.front()) / static_cast<double>(x.size() - 1);
}

AtlasCvmPredictor::AtlasCvmPredictor(AtlasCvmParams params, SingleSample single)
    : ConstantVelocityBase(single), params_(params) {
  check(std::isfinite(params_.v0_sigma) && params_.v0_sigma > 0.0, "AtlasCvmPredictor",
        "v0_sigma must be > 0");
}

std::vector<double> AtlasCvmPredictor::weights(int steps) const {
  std::vector<double> w(steps);
  double total = 0.0;
  for (int j = 0; j < steps; ++j) {
    const double u = (j - steps + 0.5) / params_.v0_sigma;
    w[j] = std::exp(-0.5 * u * u);
    total += w[j];
  }
  for (double& v : w) v /= total;
  return w;
}

Vec2 AtlasCvmPredictor::step_velocity(const std::vector<Vec2>& x) const {
  const int m = static_cast<int>(x.size()) - 1;
  const std::vector<double> w = weights(m);
  Vec2 v = Vec2::Zero();
  for (int j = 0; j < m; ++j) v += w[j] * (x[j + 1] - x[j]);
  return v;
}

}  // namespace rhap::prediction
