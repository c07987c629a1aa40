#pragma once
// OpenCV's exact 2-D EDT as a peer for the benchmarks and tests: cv::distanceTransform with
// DIST_L2 / DIST_MASK_PRECISE (Felzenszwalb–Huttenlocher inside OpenCV) on the free mask, squared
// and scaled to m²: d²(x) = (voxel_size·dist_px(x))².
#include "rhap/grid/grid.h"

namespace rhap::bench {

// Squared distance in m² from every voxel centre to the nearest occupied centre. Throws
// rhap::Error unless the voxels are square. (OpenCV returns a large finite value, not +inf, when
// nothing is occupied.)
void opencv_squared_edt(const grid::OccupancyGrid2& occupancy, grid::Grid<float, 2>* out);

}  // namespace rhap::bench
