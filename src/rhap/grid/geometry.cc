#include "rhap/grid/geometry.h"

#include <cmath>
#include <sstream>

#include "rhap/core/error.h"

namespace rhap::grid {

template <int D>
GridGeometry<D> GridGeometry<D>::make(const Veci<D>& size, const Vec<D>& origin_m,
                                      const Vec<D>& voxel_size_m, const std::string& where) {
  GridGeometry g;
  g.size = size;
  g.origin_m = origin_m;
  g.voxel_size_m = voxel_size_m;
  g.validate(where);
  return g;
}

template <int D>
GridGeometry<D> GridGeometry<D>::make(const Veci<D>& size, const Vec<D>& origin_m,
                                      double voxel_size_m, const std::string& where) {
  return make(size, origin_m, Vec<D>::Constant(voxel_size_m), where);
}

template <int D>
void GridGeometry<D>::validate(const std::string& where) const {
  for (int a = 0; a < D; ++a) {
    if (size[a] < 1) {
      std::ostringstream os;
      os << where << ": grid size along axis " << a << " is " << size[a]
         << "; every axis needs at least 1 voxel";
      throw Error(os.str());
    }
    if (!std::isfinite(voxel_size_m[a]) || voxel_size_m[a] <= 0.0) {
      std::ostringstream os;
      os << where << ": voxel size along axis " << a << " is " << voxel_size_m[a]
         << " m; it must be finite and > 0";
      throw Error(os.str());
    }
    if (!std::isfinite(origin_m[a])) {
      std::ostringstream os;
      os << where << ": origin along axis " << a << " is " << origin_m[a] << "; it must be finite";
      throw Error(os.str());
    }
  }
  // The voxel count must be representable (a wrapped product would pass every memory check).
  int64_t count = 1;
  for (int a = 0; a < D; ++a) {
    if (__builtin_mul_overflow(count, size[a], &count))
      throw Error(where + ": a grid of " + describe(*this) +
                  " has more voxels than can be counted (2^63); use fewer or larger voxels");
  }
}

template <int D>
std::string describe(const GridGeometry<D>& g) {
  std::ostringstream os;
  for (int a = 0; a < D; ++a) os << (a ? "x" : "") << g.size[a];
  os << " voxels of ";
  for (int a = 0; a < D; ++a) os << (a ? "x" : "") << g.voxel_size_m[a];
  os << " m, first centre at (";
  for (int a = 0; a < D; ++a) os << (a ? ", " : "") << g.origin_m[a];
  os << ")";
  return os.str();
}

template struct GridGeometry<2>;
template struct GridGeometry<3>;
template std::string describe(const GridGeometry<2>&);
template std::string describe(const GridGeometry<3>&);

}  // namespace rhap::grid
