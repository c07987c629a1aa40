#include "rhap/grid/connectivity.h"

#include <vector>

#include "rhap/core/error.h"

namespace rhap::grid {

template <int D>
ComponentFilterReport remove_small_components(OccupancyGrid<D>& grid,
                                              const ComponentFilterParams& params) {
  check(params.min_voxels >= 0, "remove_small_components", "min_voxels must be >= 0");
  const GridGeometry<D>& g = grid.geometry();
  // Neighbour offsets: every combination of {-1, 0, 1} per axis except the zero offset.
  std::vector<Veci<D>> offsets;
  int combos = 1;
  for (int a = 0; a < D; ++a) combos *= 3;
  for (int c = 0; c < combos; ++c) {
    Veci<D> o;
    int rest = c;
    for (int a = 0; a < D; ++a, rest /= 3) o[a] = rest % 3 - 1;
    if (!o.isZero()) offsets.push_back(o);
  }

  ComponentFilterReport report;
  std::vector<uint8_t> visited(static_cast<size_t>(grid.count()), 0);
  std::vector<int64_t> component, stack;
  for (int64_t seed = 0; seed < grid.count(); ++seed) {
    if (grid[seed] == 0 || visited[seed]) continue;
    component.clear();
    stack.assign(1, seed);
    visited[seed] = 1;
    while (!stack.empty()) {
      const int64_t l = stack.back();
      stack.pop_back();
      component.push_back(l);
      const Veci<D> idx = g.unravel(l);
      for (const Veci<D>& o : offsets) {
        const Veci<D> n = idx + o;
        if (!g.contains_index(n)) continue;
        const int64_t nl = g.linear(n);
        if (grid[nl] == 0 || visited[nl]) continue;
        visited[nl] = 1;
        stack.push_back(nl);
      }
    }
    ++report.components;
    if (static_cast<int64_t>(component.size()) < params.min_voxels) {
      ++report.removed_components;
      report.removed_voxels += static_cast<int64_t>(component.size());
      for (int64_t l : component) grid[l] = 0;
    }
  }
  return report;
}

template ComponentFilterReport remove_small_components(OccupancyGrid2&,
                                                       const ComponentFilterParams&);
template ComponentFilterReport remove_small_components(OccupancyGrid3&,
                                                       const ComponentFilterParams&);

}  // namespace rhap::grid
