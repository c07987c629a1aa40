#pragma once
// Slow, obvious oracle for the EDT tests: for every voxel x, d²(x) = min over target voxels y of
// Σ_a (w_a·(x_a − y_a))², in double; +inf when there is no target. O(N·T), for small grids only.
#include <cmath>
#include <limits>
#include <vector>

#include "rhap/distance/edt.h"
#include "rhap/grid/grid.h"

namespace rhap::test {

template <int D>
std::vector<double> brute_force_squared_edt(const grid::OccupancyGrid<D>& occupancy,
                                            distance::EdtTarget target) {
  const grid::GridGeometry<D>& geo = occupancy.geometry();
  const bool to_occupied = target == distance::EdtTarget::kOccupied;
  std::vector<Veci<D>> targets;
  for (int64_t i = 0; i < occupancy.count(); ++i) {
    if ((occupancy[i] != 0) == to_occupied) targets.push_back(geo.unravel(i));
  }
  std::vector<double> d2(static_cast<size_t>(occupancy.count()),
                         std::numeric_limits<double>::infinity());
  for (int64_t i = 0; i < occupancy.count(); ++i) {
    const Veci<D> x = geo.unravel(i);
    for (const Veci<D>& y : targets) {
      double s = 0.0;
      for (int a = 0; a < D; ++a) {
        const double delta = geo.voxel_size_m[a] * static_cast<double>(x[a] - y[a]);
        s += delta * delta;
      }
      d2[static_cast<size_t>(i)] = std::min(d2[static_cast<size_t>(i)], s);
    }
  }
  return d2;
}

// √d²_to_occupied − √d²_to_free from the oracle.
template <int D>
std::vector<double> brute_force_signed_distance(const grid::OccupancyGrid<D>& occupancy) {
  const std::vector<double> to_occ =
      brute_force_squared_edt(occupancy, distance::EdtTarget::kOccupied);
  const std::vector<double> to_free =
      brute_force_squared_edt(occupancy, distance::EdtTarget::kFree);
  std::vector<double> sdf(to_occ.size());
  for (size_t i = 0; i < sdf.size(); ++i) sdf[i] = std::sqrt(to_occ[i]) - std::sqrt(to_free[i]);
  return sdf;
}

}  // namespace rhap::test
