#pragma once
// Rasterising solids and point clouds into occupancy grids. A voxel is marked occupied (value 1)
// when its centre lies inside the solid (boundary included); a point marks the voxel whose cell
// contains it.
#include <vector>

#include "rhap/core/shapes.h"
#include "rhap/grid/grid.h"

namespace rhap::grid {

// Marks voxels whose centre is inside `box`; returns how many voxels it newly marked. Throws
// rhap::Error if the box is inverted or non-finite.
template <int D>
int64_t mark_box(OccupancyGrid<D>& grid, const AxisBox<D>& box);

// Marks voxels whose centre is inside the cylinder (3-D) or its disc (2-D footprint).
int64_t mark_cylinder(OccupancyGrid3& grid, const VerticalCylinder& cylinder);
int64_t mark_cylinder(OccupancyGrid2& grid, const VerticalCylinder& cylinder);

// Marks voxels whose centre is inside the ball.
template <int D>
int64_t mark_ball(OccupancyGrid<D>& grid, const Ball<D>& ball);

// What happened to every point of a cloud: nothing is dropped without being counted.
struct PointInsertReport {
  int64_t inserted = 0;    // points that marked a voxel (possibly already occupied)
  int64_t outside = 0;     // finite points outside the grid's box
  int64_t non_finite = 0;  // points with a NaN or infinite coordinate
};

template <int D>
PointInsertReport mark_points(OccupancyGrid<D>& grid, const std::vector<Vec<D>>& points_m);

// Number of occupied voxels.
template <int D>
int64_t count_occupied(const OccupancyGrid<D>& grid);

}  // namespace rhap::grid
