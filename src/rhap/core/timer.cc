#include "rhap/core/timer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rhap {

double quantile(std::vector<double> samples, double q) {
  if (samples.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(samples.begin(), samples.end());
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(samples.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, samples.size() - 1);
  const double w = pos - static_cast<double>(lo);
  return samples[lo] * (1.0 - w) + samples[hi] * w;
}

}  // namespace rhap
