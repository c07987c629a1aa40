#pragma once
// NumPy `.npy` files (format versions 1.0 and 2.0): magic "\x93NUMPY", version bytes, a
// little-endian header length (2 bytes in 1.0, 4 in 2.0), then a Python dict literal
// {'descr': '<f8', 'fortran_order': False, 'shape': (nz, ny, nx), } padded with spaces and a
// newline to a multiple of 64 bytes, then the raw element bytes. rhap reads and writes
// little-endian, C-order arrays of rank 1 to 3 with dtypes uint8 ('|u1'), bool ('|b1', read as
// uint8), int32 ('<i4'), float32 ('<f4') and float64 ('<f8').
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "rhap/core/error.h"
#include "rhap/grid/grid.h"

namespace rhap::io {

// A type-erased array as stored in a .npy file: element bytes in C order (last axis fastest),
// little-endian. `shape` lists the axes slowest first, exactly as NumPy prints it.
struct NpyArray {
  std::string dtype;           // "uint8", "int32", "float32" or "float64"
  std::vector<int64_t> shape;  // rank 1..3, each axis >= 0
  std::vector<uint8_t> bytes;  // count() * element_bytes() bytes

  // Product of the axes (1 for an empty shape).
  int64_t count() const;
  // Bytes of one element of `dtype`; throws rhap::Error for an unsupported dtype name.
  size_t element_bytes() const;
};

// Bytes of one element of a dtype name ("uint8" 1, "int32" 4, "float32" 4, "float64" 8); throws
// rhap::Error naming the allowed dtypes otherwise.
size_t npy_element_bytes(const std::string& dtype);

// Reads a .npy file. Throws rhap::Error naming the file on: a missing file, bad magic, a version
// other than 1.0/2.0, an unsupported or big-endian dtype, fortran_order True, a malformed header
// dict, a rank outside 1..3, a body shorter or longer than the shape says, or a body larger than
// the memory limit (checked before allocating).
NpyArray read_npy(const std::string& path);

// Writes `array` as a version 1.0 file (2.0 when the header would not fit 65535 bytes). Throws
// rhap::Error naming the path when its directory does not exist, the file cannot be written, or
// the array is inconsistent (dtype, rank, byte count).
void write_npy(const std::string& path, const NpyArray& array);

// The dtype name of an element type: uint8_t, int32_t, float, double.
template <typename T>
constexpr const char* npy_dtype_of() {
  if constexpr (std::is_same_v<T, uint8_t>) {
    return "uint8";
  } else if constexpr (std::is_same_v<T, int32_t>) {
    return "int32";
  } else if constexpr (std::is_same_v<T, float>) {
    return "float32";
  } else if constexpr (std::is_same_v<T, double>) {
    return "float64";
  } else {
    static_assert(!sizeof(T), "npy supports uint8_t, int32_t, float and double elements");
  }
}

// An NpyArray of `shape` (slowest axis first) holding `values` in C order. Throws rhap::Error if
// the shape's product is not values.size().
template <typename T>
NpyArray make_npy(const std::vector<int64_t>& shape, const std::vector<T>& values);

// The elements of `array` as T; its dtype must be exactly npy_dtype_of<T>() (throws rhap::Error
// naming `where` otherwise).
template <typename T>
std::vector<T> npy_values(const NpyArray& array, const std::string& where);

// A grid holding `array`: the shape (…, ny, nx) is reversed into the grid size (nx, ny, …), so
// element [k][j][i] becomes voxel (i, j, k). The origin and voxel size come from `geometry`; its
// size is ignored when all zero and must equal the array's otherwise. Throws rhap::Error naming
// `path_for_messages` when rank != D, an axis is 0, sizes disagree, or the dtype is not T's.
template <typename T, int D>
grid::Grid<T, D> npy_to_grid(const NpyArray& array, const grid::GridGeometry<D>& geometry,
                             const std::string& path_for_messages);

// Occupancy from an array of any supported dtype: non-zero → 1, zero → 0. A NaN element throws
// rhap::Error naming the file and the element's flat and per-axis index. Geometry as npy_to_grid.
template <int D>
grid::OccupancyGrid<D> npy_to_occupancy(const NpyArray& array,
                                        const grid::GridGeometry<D>& geometry,
                                        const std::string& path_for_messages);

// The array of a grid: shape (nz, ny, nx) for 3-D, (ny, nx) for 2-D; dtype of T.
template <typename T, int D>
NpyArray grid_to_npy(const grid::Grid<T, D>& grid);

// Convenience: read_npy + npy_to_grid, and grid_to_npy + write_npy.
template <typename T, int D>
grid::Grid<T, D> read_npy_grid(const std::string& path, const grid::GridGeometry<D>& geometry) {
  return npy_to_grid<T, D>(read_npy(path), geometry, path);
}
template <typename T, int D>
void write_npy_grid(const std::string& path, const grid::Grid<T, D>& grid) {
  write_npy(path, grid_to_npy(grid));
}

// ---------------------------------------------------------------------------------------------
// Template implementations. The host is little-endian (checked in npy.cc), so element bytes are
// copied as they are.

namespace detail {
// Throws unless rank == D, every axis >= 1, and a non-zero geometry size matches; returns the
// geometry with the size filled in from the reversed shape.
template <int D>
grid::GridGeometry<D> npy_grid_geometry(const NpyArray& array, const grid::GridGeometry<D>& g,
                                        const std::string& path);
// Shape as "(3, 4)" and a flat index as "[k, j, i]" for messages.
std::string npy_shape_string(const std::vector<int64_t>& shape);
std::string npy_index_string(const std::vector<int64_t>& shape, int64_t flat);
}  // namespace detail

template <typename T>
NpyArray make_npy(const std::vector<int64_t>& shape, const std::vector<T>& values) {
  NpyArray a;
  a.dtype = npy_dtype_of<T>();
  a.shape = shape;
  if (a.count() != static_cast<int64_t>(values.size())) {
    throw Error("make_npy: shape " + detail::npy_shape_string(shape) + " holds " +
                std::to_string(a.count()) + " elements but " + std::to_string(values.size()) +
                " values were given");
  }
  a.bytes.resize(values.size() * sizeof(T));
  if (!values.empty()) std::memcpy(a.bytes.data(), values.data(), a.bytes.size());
  return a;
}

template <typename T>
std::vector<T> npy_values(const NpyArray& array, const std::string& where) {
  if (array.dtype != npy_dtype_of<T>()) {
    throw Error(where + ": array has dtype " + array.dtype + " but " + npy_dtype_of<T>() +
                " is required");
  }
  const int64_t n = array.count();
  if (array.bytes.size() != static_cast<size_t>(n) * sizeof(T)) {
    throw Error(where + ": array holds " + std::to_string(array.bytes.size()) +
                " bytes but its shape needs " + std::to_string(n * sizeof(T)));
  }
  std::vector<T> out(static_cast<size_t>(n));
  if (n > 0) std::memcpy(out.data(), array.bytes.data(), array.bytes.size());
  return out;
}

template <typename T, int D>
grid::Grid<T, D> npy_to_grid(const NpyArray& array, const grid::GridGeometry<D>& geometry,
                             const std::string& path_for_messages) {
  const grid::GridGeometry<D> g = detail::npy_grid_geometry(array, geometry, path_for_messages);
  if (array.dtype != npy_dtype_of<T>()) {
    throw Error(path_for_messages + ": array has dtype " + array.dtype + " but a grid of " +
                npy_dtype_of<T>() + " was requested (the dtype must match exactly)");
  }
  if (array.bytes.size() != static_cast<size_t>(g.count()) * sizeof(T)) {
    throw Error(path_for_messages + ": array holds " + std::to_string(array.bytes.size()) +
                " bytes but its shape needs " + std::to_string(g.count() * sizeof(T)));
  }
  grid::Grid<T, D> out(g);
  std::memcpy(out.data(), array.bytes.data(), array.bytes.size());
  return out;
}

template <int D>
grid::OccupancyGrid<D> npy_to_occupancy(const NpyArray& array,
                                        const grid::GridGeometry<D>& geometry,
                                        const std::string& path_for_messages) {
  const grid::GridGeometry<D> g = detail::npy_grid_geometry(array, geometry, path_for_messages);
  const size_t eb = array.element_bytes();
  if (array.bytes.size() != static_cast<size_t>(g.count()) * eb) {
    throw Error(path_for_messages + ": array holds " + std::to_string(array.bytes.size()) +
                " bytes but its shape needs " + std::to_string(g.count() * eb));
  }
  grid::OccupancyGrid<D> out(g);
  const uint8_t* src = array.bytes.data();
  const int64_t n = g.count();
  auto convert = [&](auto tag) {
    using S = decltype(tag);
    for (int64_t i = 0; i < n; ++i) {
      S v;
      std::memcpy(&v, src + static_cast<size_t>(i) * sizeof(S), sizeof(S));
      if constexpr (std::is_floating_point_v<S>) {
        if (std::isnan(v)) {
          throw Error(path_for_messages + ": element " + std::to_string(i) + " (index " +
                      detail::npy_index_string(array.shape, i) +
                      ") is NaN; occupancy needs finite values (non-zero = occupied)");
        }
      }
      out[i] = v != S{0} ? 1 : 0;
    }
  };
  if (array.dtype == "uint8") {
    convert(uint8_t{});
  } else if (array.dtype == "int32") {
    convert(int32_t{});
  } else if (array.dtype == "float32") {
    convert(float{});
  } else {
    convert(double{});
  }
  return out;
}

template <typename T, int D>
NpyArray grid_to_npy(const grid::Grid<T, D>& grid) {
  std::vector<int64_t> shape(D);
  for (int a = 0; a < D; ++a) shape[D - 1 - a] = grid.size()[a];
  return make_npy<T>(shape, grid.values());
}

}  // namespace rhap::io
