#include "rhap/prediction/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "rhap/core/error.h"

namespace rhap::prediction {

DisplacementError displacement_error(const std::vector<Vec2>& predicted,
                                     const std::vector<Vec2>& truth, int horizon_steps) {
  const std::string where = "displacement_error";
  check(horizon_steps >= 1, where, "horizon_steps must be >= 1");
  check(static_cast<int>(predicted.size()) >= horizon_steps, where,
        "prediction has " + std::to_string(predicted.size()) + " steps, horizon needs " +
            std::to_string(horizon_steps));
  check(static_cast<int>(truth.size()) >= horizon_steps, where,
        "ground truth has " + std::to_string(truth.size()) + " steps, horizon needs " +
            std::to_string(horizon_steps));
  DisplacementError e;
  double d = 0.0;
  for (int k = 0; k < horizon_steps; ++k) {
    d = (predicted[k] - truth[k]).norm();
    e.ade_m += d;
  }
  e.ade_m /= horizon_steps;
  e.fde_m = d;
  return e;
}

ProblemError problem_error(const Prediction& predicted, const std::vector<std::vector<Vec2>>& truth,
                           int horizon_steps) {
  check(!truth.empty(), "problem_error", "no people to evaluate");
  check(predicted.size() == truth.size(), "problem_error",
        "prediction has " + std::to_string(predicted.size()) + " people, ground truth " +
            std::to_string(truth.size()));
  ProblemError out;
  for (size_t i = 0; i < truth.size(); ++i) {
    if (truth[i].empty()) continue;
    out.people.push_back(displacement_error(predicted[i], truth[i], horizon_steps));
    out.index.push_back(i);
    out.mean.ade_m += out.people.back().ade_m;
    out.mean.fde_m += out.people.back().fde_m;
  }
  check(!out.people.empty(), "problem_error", "no person has ground truth to score");
  out.mean.ade_m /= static_cast<double>(out.people.size());
  out.mean.fde_m /= static_cast<double>(out.people.size());
  return out;
}

DisplacementError mean_over_samples(const std::vector<Prediction>& samples,
                                    const std::vector<std::vector<Vec2>>& truth,
                                    int horizon_steps) {
  check(!samples.empty(), "mean_over_samples", "no prediction samples");
  DisplacementError out;
  for (const Prediction& s : samples) {
    const ProblemError e = problem_error(s, truth, horizon_steps);
    out.ade_m += e.mean.ade_m;
    out.fde_m += e.mean.fde_m;
  }
  out.ade_m /= static_cast<double>(samples.size());
  out.fde_m /= static_cast<double>(samples.size());
  return out;
}

DisplacementError best_of_k(const std::vector<Prediction>& samples,
                            const std::vector<std::vector<Vec2>>& truth, int horizon_steps) {
  const std::string where = "best_of_k";
  check(!samples.empty(), where, "no prediction samples");
  check(!truth.empty(), where, "no people to evaluate");
  check(horizon_steps >= 1, where, "horizon_steps must be >= 1");
  DisplacementError out;
  for (size_t i = 0; i < truth.size(); ++i) {
    check(static_cast<int>(truth[i].size()) >= horizon_steps, where,
          "ground truth of person " + std::to_string(i) + " is shorter than the horizon");
    double ade = 0.0, last = 0.0;
    for (int k = 0; k < horizon_steps; ++k) {
      double best = std::numeric_limits<double>::infinity();
      for (const Prediction& s : samples) {
        check(s.size() == truth.size(), where, "a sample has a different number of people");
        check(static_cast<int>(s[i].size()) >= horizon_steps, where,
              "a sample is shorter than the horizon");
        best = std::min(best, (s[i][k] - truth[i][k]).norm());
      }
      ade += best;
      last = best;
    }
    out.ade_m += ade / horizon_steps;
    out.fde_m += last;
  }
  out.ade_m /= static_cast<double>(truth.size());
  out.fde_m /= static_cast<double>(truth.size());
  return out;
}

double RunningStats::mean() const {
  return count == 0 ? std::numeric_limits<double>::quiet_NaN() : sum / static_cast<double>(count);
}

double RunningStats::std() const {
  if (count == 0) return std::numeric_limits<double>::quiet_NaN();
  const double n = static_cast<double>(count);
  const double m = sum / n;
  // sum_sq/n − m² can dip below zero by rounding only (it is ≥ 0 in exact arithmetic).
  return std::sqrt(std::max(0.0, sum_sq / n - m * m));
}

}  // namespace rhap::prediction
