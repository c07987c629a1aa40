#include "rhap/core/timed_path.h"

#include <cmath>

#include "rhap/core/error.h"

namespace rhap {

Vec2 TimedPath::at(double t_s) const {
  check(!positions_m.empty(), "TimedPath::at", "the path is empty");
  const double u = (t_s - t0_s) / dt_s;
  if (!(u > 0.0)) return positions_m.front();
  const size_t k = static_cast<size_t>(std::floor(u));
  if (k + 1 >= positions_m.size()) return positions_m.back();
  const double a = u - static_cast<double>(k);
  return (1.0 - a) * positions_m[k] + a * positions_m[k + 1];
}

}  // namespace rhap
