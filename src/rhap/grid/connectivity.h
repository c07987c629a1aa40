#pragma once
// Connected-component filter for occupancy grids. Two occupied voxels are neighbours when their
// indices differ by at most 1 on every axis (26-connectivity in 3-D, 8 in 2-D). Components with
// fewer than min_voxels voxels are cleared: the paper drops spurious voxels in components of
// fewer than 5 (RHAP-GPMP2 section).
#include "rhap/grid/grid.h"

namespace rhap::grid {

struct ComponentFilterParams {
  int64_t min_voxels = 5;  // components with fewer voxels than this are removed

  template <class V>
  void visit(V& v) {
    v.field("min_voxels", min_voxels, "components with fewer voxels are removed");
  }
};

struct ComponentFilterReport {
  int64_t components = 0;          // connected components found before filtering
  int64_t removed_components = 0;  // of those, how many were cleared
  int64_t removed_voxels = 0;      // voxels cleared
};

template <int D>
ComponentFilterReport remove_small_components(OccupancyGrid<D>& grid,
                                              const ComponentFilterParams& params = {});

}  // namespace rhap::grid
