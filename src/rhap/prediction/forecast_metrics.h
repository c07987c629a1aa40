#pragma once
// Multi-hypothesis scores of one person's forecast (scene.h) against the truth p_k, k < H, over
// the k most probable hypotheses μ^h with probabilities w_h renormalised over them:
//   kADE = (1/H)·Σ_k min_h ‖μ^h_k − p_k‖,   kFDE = min_h ‖μ^h_{H−1} − p_{H−1}‖   (ATLAS best-of-k)
//   NLL  = (1/H)·Σ_k −log Σ_h w_h·N(p_k; μ^h_k, σ_k²·I₂),   σ_k = σ₀ + γ·t_k,   t_k = (k+1)·dt
// The isotropic σ_k growing with the look-ahead turns point hypotheses into a density; every
// method is scored with the same σ_k, so a lower NLL means probability mass nearer the truth.
#include <vector>

#include "rhap/core/types.h"
#include "rhap/prediction/scene.h"

namespace rhap::prediction {

struct ForecastScoreParams {
  int k = 3;                          // hypotheses scored (most probable first)
  double nll_sigma0_m = 0.1;          // σ₀
  double nll_sigma_growth_mps = 0.2;  // γ

  template <class V>
  void visit(V& v) {
    v.field("k", k, "hypotheses scored (most probable first)");
    v.field("nll_sigma0_m", nll_sigma0_m, "σ₀ of the NLL's σ_k = σ₀ + γ·t_k");
    v.field("nll_sigma_growth_mps", nll_sigma_growth_mps, "γ");
  }
};

struct ForecastError {
  double kade_m = 0.0;
  double kfde_m = 0.0;
  double nll = 0.0;
};

// Throws rhap::Error when the forecast has no hypotheses, probabilities that are negative or sum
// to 0, or any trajectory shorter than horizon_steps (>= 1).
ForecastError forecast_error(const PersonForecast& forecast, const std::vector<Vec2>& truth,
                             int horizon_steps, double dt_s, const ForecastScoreParams& params);

}  // namespace rhap::prediction
