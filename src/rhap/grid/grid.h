#pragma once
// Dense D-dimensional grid of T with its geometry (see geometry.h for the index convention).
// Allocation is checked against the process memory limit (core/memory_limit.h) before it happens.
#include <algorithm>
#include <vector>

#include "rhap/core/memory_limit.h"
#include "rhap/grid/geometry.h"

namespace rhap::grid {

template <typename T, int D>
class Grid {
 public:
  using value_type = T;
  static constexpr int kDim = D;

  Grid() = default;
  explicit Grid(const GridGeometry<D>& geometry, T fill = T{}) : geometry_(geometry) {
    geometry_.validate("grid");
    check_allocation(static_cast<uint64_t>(geometry_.count()), sizeof(T),
                     "grid of " + describe(geometry_));
    data_.assign(static_cast<size_t>(geometry_.count()), fill);
  }

  const GridGeometry<D>& geometry() const { return geometry_; }
  const Veci<D>& size() const { return geometry_.size; }
  int64_t count() const { return static_cast<int64_t>(data_.size()); }
  bool empty() const { return data_.empty(); }

  T& operator[](int64_t linear) { return data_[static_cast<size_t>(linear)]; }
  const T& operator[](int64_t linear) const { return data_[static_cast<size_t>(linear)]; }
  T& at(const Veci<D>& idx) { return data_[static_cast<size_t>(geometry_.linear(idx))]; }
  const T& at(const Veci<D>& idx) const {
    return data_[static_cast<size_t>(geometry_.linear(idx))];
  }
  T* data() { return data_.data(); }
  const T* data() const { return data_.data(); }
  std::vector<T>& values() { return data_; }
  const std::vector<T>& values() const { return data_; }

  void fill(T v) { std::fill(data_.begin(), data_.end(), v); }

 private:
  GridGeometry<D> geometry_;
  std::vector<T> data_;
};

template <typename T>
using Grid2 = Grid<T, 2>;
template <typename T>
using Grid3 = Grid<T, 3>;

// Occupancy: 0 = free, any other value = occupied.
template <int D>
using OccupancyGrid = Grid<uint8_t, D>;
using OccupancyGrid2 = OccupancyGrid<2>;
using OccupancyGrid3 = OccupancyGrid<3>;

}  // namespace rhap::grid
