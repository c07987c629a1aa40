// rhap edt IN.npy OUT.npy [--signed] [--voxel-size M] [--json]
// Unsigned: the distance from every voxel to the nearest occupied one (0 on occupied voxels),
// equal to scipy.ndimage.distance_transform_edt(IN == 0); signed: positive in free space,
// negative inside obstacles (sdf = EDT(free) − EDT(occupied)). Voxels unless --voxel-size.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "output_path.h"
#include "rhap/core/error.h"
#include "rhap/core/timer.h"
#include "rhap/distance/edt.h"
#include "rhap/grid/occupancy.h"
#include "rhap/io/npy.h"

namespace rhap::cli {
namespace {

struct EdtOptions {
  std::string in, out;
  bool signed_field = false;
  double voxel_size_m = 1.0;
  bool json = false;
};

template <int D>
int run_edt(const io::NpyArray& array, const EdtOptions& o) {
  // Validates the voxel size; the size comes from the array (zero size = take it from there).
  auto geometry =
      grid::GridGeometry<D>::make(Veci<D>::Ones(), Vec<D>::Zero(), o.voxel_size_m, "--voxel-size");
  geometry.size.setZero();
  const grid::OccupancyGrid<D> occ = io::npy_to_occupancy<D>(array, geometry, o.in);
  Stopwatch sw;
  grid::Grid<double, D> out(occ.geometry());
  if (o.signed_field) {
    const grid::Grid<float, D> sdf = distance::signed_distance(occ);
    for (int64_t i = 0; i < out.count(); ++i) out[i] = sdf[i];
  } else {
    const grid::Grid<float, D> d2 = distance::squared_edt(occ, distance::EdtTarget::kOccupied);
    for (int64_t i = 0; i < out.count(); ++i) out[i] = std::sqrt(static_cast<double>(d2[i]));
  }
  const double ms = sw.elapsed_ms();
  io::write_npy(o.out, io::grid_to_npy(out));
  if (o.json) {
    const auto [lo, hi] = std::minmax_element(out.data(), out.data() + out.count());
    nlohmann::json j = {{"in", o.in},
                        {"out", o.out},
                        {"shape", array.shape},  // as NumPy gives it
                        {"voxel_size_m", o.voxel_size_m},
                        {"signed", o.signed_field},
                        {"occupied", grid::count_occupied(occ)},
                        {"min", out.count() > 0 ? *lo : 0.0},
                        {"max", out.count() > 0 ? *hi : 0.0},
                        {"ms", ms}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::cerr << "rhap edt: " << grid::describe(occ.geometry()) << ", "
              << (o.signed_field ? "signed" : "unsigned") << ", " << ms << " ms -> " << o.out
              << "\n";
  }
  return 0;
}

}  // namespace

Command add_edt(CLI::App& root) {
  auto o = std::make_shared<EdtOptions>();
  CLI::App* app =
      root.add_subcommand("edt",
                          "Exact Euclidean distance transform of a 2-D or 3-D .npy occupancy array "
                          "(0 = free, non-zero = occupied); writes float64 .npy");
  app->add_option("in", o->in, "input .npy (uint8, bool, int32, float32 or float64; rank 2 or 3)")
      ->required();
  app->add_option("out", o->out, "output .npy (float64, same shape)")->required();
  app->add_flag(
      "--signed", o->signed_field,
      "signed field: > 0 in free space, < 0 inside obstacles (default: unsigned distance "
      "to the nearest occupied voxel, as scipy's distance_transform_edt of the free mask)");
  app->add_option("--voxel-size", o->voxel_size_m,
                  "voxel edge in metres; distances in voxels when 1")
      ->default_val(1.0);
  app->add_flag("--json", o->json,
                "print a summary (shape, occupied voxels, distance range, time) as JSON");
  return {app, [o] {
            // IN may be OUT: the array is read fully before the result replaces it.
            check_output_folder(o->out, "out");
            const io::NpyArray array = io::read_npy(o->in);
            if (array.shape.size() == 2) return run_edt<2>(array, *o);
            if (array.shape.size() == 3) return run_edt<3>(array, *o);
            throw Error(o->in + ": array has rank " + std::to_string(array.shape.size()) +
                        "; rhap edt takes 2-D or 3-D arrays");
          }};
}

}  // namespace rhap::cli
