#pragma once
// Displacement errors (ATLAS evaluator). For one person, prediction p̂_k and truth p_k, k < H:
//   ADE = (1/H)·Σ_k ‖p̂_k − p_k‖,   FDE = ‖p̂_{H−1} − p_{H−1}‖.
// A problem's ADE/FDE is the mean over its people; a table reports mean ± (population) standard
// deviation over problems. Best-of-k over S samples: kADE = (1/H)·Σ_k min_s ‖p̂ˢ_k − p_k‖ and
// kFDE = min_s ‖p̂ˢ_{H−1} − p_{H−1}‖ per person (the minimum is taken per step), mean over people.
#include <cstdint>
#include <vector>

#include "rhap/core/types.h"
#include "rhap/prediction/scene.h"

namespace rhap::prediction {

struct DisplacementError {
  double ade_m = 0.0;
  double fde_m = 0.0;
};

// Errors over the first `horizon_steps` samples. Throws rhap::Error when either trajectory is
// shorter than that, or horizon_steps < 1.
DisplacementError displacement_error(const std::vector<Vec2>& predicted,
                                     const std::vector<Vec2>& truth, int horizon_steps);

// One problem: per-person errors and their mean over people. Throws when the numbers of people
// differ or there are none.
// People whose ground truth is empty are context only: predicted, not scored.
struct ProblemError {
  DisplacementError mean;                 // over scored people
  std::vector<DisplacementError> people;  // per scored person
  std::vector<size_t> index;              // index into the truth of each entry of `people`
};
ProblemError problem_error(const Prediction& predicted, const std::vector<std::vector<Vec2>>& truth,
                           int horizon_steps);

// ATLAS evaluate_scenario_ade_fde over several prediction samples: the problem error of each
// sample, averaged over samples.
DisplacementError mean_over_samples(const std::vector<Prediction>& samples,
                                    const std::vector<std::vector<Vec2>>& truth, int horizon_steps);
// ATLAS evaluate_scenario_kade_kfde: best-of-k per step (see above), averaged over people.
DisplacementError best_of_k(const std::vector<Prediction>& samples,
                            const std::vector<std::vector<Vec2>>& truth, int horizon_steps);

// Count, sum and sum of squares: mergeable exactly (up to floating-point summation order).
struct RunningStats {
  int64_t count = 0;
  double sum = 0.0;
  double sum_sq = 0.0;

  void add(double v) {
    ++count;
    sum += v;
    sum_sq += v * v;
  }
  void merge(const RunningStats& o) {
    count += o.count;
    sum += o.sum;
    sum_sq += o.sum_sq;
  }
  double mean() const;  // NaN when empty
  double std() const;   // population standard deviation (NumPy's np.std); NaN when empty
};

}  // namespace rhap::prediction
