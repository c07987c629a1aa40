#pragma once
// Helpers shared by the binding files: NumPy arrays <-> rhap grids and vectors, nlohmann::json ->
// Python objects. Arrays are indexed as NumPy prints them (slowest axis first): a rhap grid of
// size (nx, ny, nz), axis 0 (x) fastest, is the C-order array of shape (nz, ny, nx), so a grid
// comes out as a view of its own memory, without a copy.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstring>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rhap/core/error.h"
#include "rhap/core/types.h"
#include "rhap/grid/grid.h"

namespace rhap::python {

namespace py = pybind11;

void init_distance(py::module_& m);
void init_planning(py::module_& m);
void init_prediction(py::module_& m);
void init_sim(py::module_& m);

// NumPy shape (slowest axis first) of a grid.
template <int D>
std::vector<py::ssize_t> numpy_shape(const grid::GridGeometry<D>& g) {
  std::vector<py::ssize_t> shape(D);
  for (int a = 0; a < D; ++a) shape[D - 1 - a] = static_cast<py::ssize_t>(g.size[a]);
  return shape;
}

// Moves a grid onto the heap and hands its memory to NumPy (the array owns it; no copy).
template <class T, int D>
py::array_t<T> grid_to_array(grid::Grid<T, D>&& g) {
  auto* owned = new grid::Grid<T, D>(std::move(g));
  py::capsule free_when_done(owned, [](void* p) { delete static_cast<grid::Grid<T, D>*>(p); });
  return py::array_t<T>(numpy_shape(owned->geometry()), owned->data(), free_when_done);
}

// A read-only view of a grid that `owner` keeps alive (no copy).
template <class T, int D>
py::array_t<T> grid_view(const grid::Grid<T, D>& g, py::handle owner) {
  py::array_t<T> a(numpy_shape(g.geometry()), g.data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// Voxel edge per world axis (x, y[, z]) from a scalar or a sequence in NumPy axis order (as
// scipy.ndimage's `sampling`).
template <int D>
Vec<D> voxel_sizes(const py::object& voxel_size, const char* where) {
  Vec<D> v;
  if (py::isinstance<py::float_>(voxel_size) || py::isinstance<py::int_>(voxel_size)) {
    v.setConstant(voxel_size.cast<double>());
    return v;
  }
  const auto s = voxel_size.cast<std::vector<double>>();
  check(s.size() == static_cast<size_t>(D), where,
        "voxel_size has " + std::to_string(s.size()) + " entries; the array has " +
            std::to_string(D) + " axes");
  for (int a = 0; a < D; ++a) v[a] = s[D - 1 - a];
  return v;
}

// A world point (x, y[, z]) from a sequence; zero when None.
template <int D>
Vec<D> world_point(const py::object& p, const char* where, const char* name) {
  if (p.is_none()) return Vec<D>::Zero();
  const auto s = p.cast<std::vector<double>>();
  check(s.size() == static_cast<size_t>(D), where,
        std::string(name) + " has " + std::to_string(s.size()) + " entries; expected " +
            std::to_string(D) + " (x, y" + (D == 3 ? ", z)" : ")"));
  Vec<D> v;
  for (int a = 0; a < D; ++a) v[a] = s[a];
  return v;
}

// An occupancy grid from any NumPy array of rank D (non-zero = occupied). bool and uint8
// C-order arrays are read directly; other dtypes are compared with 0 first. One copy into the
// grid's own storage.
template <int D>
grid::OccupancyGrid<D> occupancy_from_array(const py::array& in, const py::object& voxel_size,
                                            const py::object& origin, const char* where) {
  check(in.ndim() == D, where,
        "the array has rank " + std::to_string(in.ndim()) + "; expected " + std::to_string(D));
  py::array a = in;
  const char kind = in.dtype().kind();
  if (kind == 'b')  // bool is one byte, 0 or 1: read as uint8 in place
    a = in.attr("view")(py::dtype::of<uint8_t>());
  else if (!(kind == 'u' && in.itemsize() == 1))
    a = py::module_::import("numpy").attr("not_equal")(in, 0);
  auto u8 = py::array_t<uint8_t, py::array::c_style | py::array::forcecast>::ensure(a);
  check(static_cast<bool>(u8), where, "cannot read the array as occupancy");
  Veci<D> size;
  for (int a2 = 0; a2 < D; ++a2) size[a2] = u8.shape(D - 1 - a2);
  const auto geometry = grid::GridGeometry<D>::make(size, world_point<D>(origin, where, "origin"),
                                                    voxel_sizes<D>(voxel_size, where), where);
  grid::OccupancyGrid<D> occ(geometry);
  std::memcpy(occ.data(), u8.data(), static_cast<size_t>(occ.count()));
  return occ;
}

// A float grid (e.g. signed distances in metres) from a rank-D array; one copy.
template <int D>
grid::Grid<float, D> float_grid_from_array(const py::array& in, const py::object& voxel_size,
                                           const py::object& origin, const char* where) {
  check(in.ndim() == D, where,
        "the array has rank " + std::to_string(in.ndim()) + "; expected " + std::to_string(D));
  auto f = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(in);
  check(static_cast<bool>(f), where, "cannot read the array as float32");
  Veci<D> size;
  for (int a = 0; a < D; ++a) size[a] = f.shape(D - 1 - a);
  const auto geometry = grid::GridGeometry<D>::make(size, world_point<D>(origin, where, "origin"),
                                                    voxel_sizes<D>(voxel_size, where), where);
  grid::Grid<float, D> g(geometry);
  std::memcpy(g.data(), f.data(), sizeof(float) * static_cast<size_t>(g.count()));
  return g;
}

// Rows of an (N, D) float64 array (or one point of shape (D,)) as points.
template <int D>
std::vector<Vec<D>> points_from_array(const py::handle& in, const char* where, bool* single) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(in);
  check(static_cast<bool>(a), where, "points must be numbers");
  *single = a.ndim() == 1;
  check((a.ndim() == 1 && a.shape(0) == D) || (a.ndim() == 2 && a.shape(1) == D), where,
        "points must have shape (N, " + std::to_string(D) + ") or (" + std::to_string(D) + ",)");
  const py::ssize_t n = a.ndim() == 1 ? 1 : a.shape(0);
  std::vector<Vec<D>> out(static_cast<size_t>(n));
  const double* p = a.data();
  for (py::ssize_t i = 0; i < n; ++i)
    for (int k = 0; k < D; ++k) out[i][k] = p[i * D + k];
  return out;
}

// (N, 2) positions as a list of Vec2 (rhap::Error naming `where` on a bad shape).
std::vector<Vec2> vec2_list(const py::handle& in, const std::string& where);
// A vector of Vec2 as an (N, 2) array; vectors of those as (N, K, 2) when all have length K.
py::array_t<double> vec2_array(const std::vector<Vec2>& v);
py::array_t<double> vecx_rows(const std::vector<VecX>& rows, int columns);
// nlohmann::json -> dict / list / float / int / str / bool / None.
py::object json_to_py(const nlohmann::json& j);

}  // namespace rhap::python
