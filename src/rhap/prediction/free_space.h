#pragma once
// Predicted positions that never enter an obstacle: a path p_0 … p_n (p_0 = the person now) is
// walked in sub-steps of at most substep_m; a sub-step that would end inside an obstacle
// (d < 0 on the field, and deeper than where the walker is) keeps only its component along the
// obstacle's surface (the walker slides along the wall, v − (v·∇d)∇d when v·∇d < 0); if that
// still ends inside, the walker stops there for the rest of the path. A path that starts inside
// an obstacle may walk out of it but never deeper. With a field that is free beyond the map's
// edge, a walker can leave the map only where no wall is in the way.
#include <vector>

#include "rhap/core/timed_path.h"
#include "rhap/core/types.h"
#include "rhap/distance/field.h"

namespace rhap::prediction {

// A predicted path: positions equally spaced in time from the present (core/timed_path.h).
using SampledPath = TimedPath;

// Rewrites `path` as described above (nothing changes without a field or with fewer than two
// positions). Returns the number of sub-steps that were bent or stopped.
int keep_in_free_space(std::vector<Vec2>& path_m, const distance::DistanceField2* field,
                       double substep_m = 0.05);

}  // namespace rhap::prediction
