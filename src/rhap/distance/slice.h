#pragma once
// Horizontal slices of 3-D fields for pictures and replays: the field sampled at the centres of a
// 2-D grid at height z_m (and time t_s for timed fields).
#include "rhap/distance/field.h"
#include "rhap/grid/grid.h"

namespace rhap::distance {

grid::Grid<float, 2> slice_at_height(const DistanceField3& field, const grid::GridGeometry2& xy,
                                     double z_m);
grid::Grid<float, 2> slice_at_height(const TimedField3& field, const grid::GridGeometry2& xy,
                                     double z_m, double t_s);

}  // namespace rhap::distance
