#include "rhap/prediction/free_space.h"

#include <algorithm>
#include <cmath>

#include "rhap/core/error.h"

namespace rhap::prediction {

int keep_in_free_space(std::vector<Vec2>& path, const distance::DistanceField2* field,
                       double substep_m) {
  check(std::isfinite(substep_m) && substep_m > 0.0, "keep_in_free_space", "substep_m must be > 0");
  if (!field || path.size() < 2) return 0;
  int changed = 0;
  bool stopped = false;
  Vec2 here = path.front();
  double d_here = field->distance(here, nullptr);
  for (size_t k = 1; k < path.size(); ++k) {
    if (stopped) {
      path[k] = here;
      continue;
    }
    const Vec2 target = path[k];
    const int n = std::max(1, static_cast<int>(std::ceil((target - here).norm() / substep_m)));
    const Vec2 step = (target - here) / n;
    for (int s = 0; s < n && !stopped; ++s) {
      Vec2 next = here + step;
      Vec2 J;
      double d = field->distance(next, &J);
      if (d < 0.0 && d < d_here) {
        ++changed;
        Vec2 slide = step;
        const double into = step.dot(J);
        if (into < 0.0 && J.squaredNorm() > 0.0) slide -= into * J / J.squaredNorm();
        next = here + slide;
        d = field->distance(next, nullptr);
        if (d < 0.0 && d < d_here) {
          stopped = true;
          break;
        }
      }
      here = next;
      d_here = d;
    }
    path[k] = here;
  }
  return changed;
}

}  // namespace rhap::prediction
