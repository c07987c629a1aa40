#pragma once
// Constant-velocity baselines. Each person moves on from the last observed position x_{n−1} with
// one step displacement v̄ (metres per dt):  x̂_{n−1+k} = x_{n−1} + k·v̄,  k = 1 … H.
//   CvmPredictor (the paper's CVM):  v̄ = x_{n−1} − x_{n−2}
//   LvmPredictor (LVM / LIN):        v̄ = (x_{n−1} − x_0)/(n − 1)  (mean step velocity)
//   AtlasCvmPredictor ("CVM" in ATLAS's configs, v0_mode gaussian): v̄ = Σ_j w_j·(x_{j+1} − x_j)
//     over the m = n − 1 steps, w_j ∝ exp(−(j − m + ½)²/(2σ²)) normalised to sum 1 — the first
//     half of a 2m-point Gaussian window of std σ (scipy.signal.gaussian(2m, σ)[:m]), so the
//     latest step weighs most.
// Every person needs ≥ 2 observed samples; with exactly one, SingleSample says what happens.
#include <string>

#include "rhap/prediction/scene.h"

namespace rhap::prediction {

enum class SingleSample {
  kError,       // throw rhap::Error (default: a one-sample history has no velocity)
  kStationary,  // predict the person standing still
};

// Shared checks and roll-out: the scene must have dt_s > 0, finite positions and every person at
// least one sample; horizon_steps >= 0 (0 gives empty predictions).
class ConstantVelocityBase : public Predictor {
 public:
  explicit ConstantVelocityBase(SingleSample single = SingleSample::kError) : single_(single) {}
  Prediction predict(const PredictionScene& scene, int horizon_steps) const override;

 protected:
  // Step displacement of one track with >= 2 samples.
  virtual Vec2 step_velocity(const std::vector<Vec2>& positions_m) const = 0;

 private:
  SingleSample single_;
};

class CvmPredictor : public ConstantVelocityBase {
 public:
  using ConstantVelocityBase::ConstantVelocityBase;
  std::string name() const override { return "CVM"; }

 protected:
  Vec2 step_velocity(const std::vector<Vec2>& positions_m) const override;
};

class LvmPredictor : public ConstantVelocityBase {
 public:
  using ConstantVelocityBase::ConstantVelocityBase;
  std::string name() const override { return "LVM"; }

 protected:
  Vec2 step_velocity(const std::vector<Vec2>& positions_m) const override;
};

struct AtlasCvmParams {
  double v0_sigma = 1.5;  // std of the Gaussian window, in steps (ATLAS method_config_cvm.yaml)

  template <class V>
  void visit(V& v) {
    v.field("v0_sigma", v0_sigma, "std of the Gaussian window, in steps");
  }
};

class AtlasCvmPredictor : public ConstantVelocityBase {
 public:
  explicit AtlasCvmPredictor(AtlasCvmParams params = {},
                             SingleSample single = SingleSample::kError);
  std::string name() const override { return "ATLAS-CVM"; }
  // The m step weights (oldest first, summing to 1).
  std::vector<double> weights(int steps) const;

 protected:
  Vec2 step_velocity(const std::vector<Vec2>& positions_m) const override;

 private:
  AtlasCvmParams params_;
};

}  // namespace rhap::prediction
