// rhap demo [--out DIR] [--json]: the distance-field demo (`make demo`). A 3-D arena the size of
// the Oxford-IHM one (walls, a table, a half wall), a person walking across it with a
// constant-velocity prediction, and the predicted composite distance fields the planner would
// see at t = 0, 2.5 and 5 s: pictures, timings and an exactness check of the two composites.
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "commands.h"
#include "rhap/core/timer.h"
#include "rhap/distance/composite.h"
#include "rhap/distance/edt.h"
#include "rhap/distance/slice.h"
#include "rhap/grid/collapse.h"
#include "rhap/grid/occupancy.h"
#include "rhap/io/heatmap.h"
#include "rhap/io/output_files.h"

namespace rhap::cli {
namespace {

// 7.5 x 4.6 x 2 m at 0.05 m: the 7.1 x 4.2 m arena inside 0.1 m walls, a table and a half wall.
grid::OccupancyGrid3 arena() {
  grid::OccupancyGrid3 occ(
      grid::GridGeometry3::make(Vec3i(150, 92, 40), Vec3(-3.725, -2.275, 0.025), 0.05), 0);
  const double wx = 3.55, wy = 2.1, ex = 3.75, ey = 2.3;
  grid::mark_box(occ, Box3{Vec3(-ex, -ey, 0), Vec3(-wx, ey, 2)});
  grid::mark_box(occ, Box3{Vec3(wx, -ey, 0), Vec3(ex, ey, 2)});
  grid::mark_box(occ, Box3{Vec3(-ex, -ey, 0), Vec3(ex, -wy, 2)});
  grid::mark_box(occ, Box3{Vec3(-ex, wy, 0), Vec3(ex, ey, 2)});
  grid::mark_box(occ, Box3{Vec3(1.6, -0.6, 0), Vec3(2.4, 0.6, 0.75)});  // table
  grid::mark_box(occ, Box3{Vec3(-1.0, 0.6, 0), Vec3(-0.9, 2.2, 1.0)});  // half wall
  return occ;
}

struct DemoOptions {
  std::string out = "out";
  bool json = false;
};

int run_demo(const DemoOptions& o) {
  const std::string& out_dir = o.out;
  std::filesystem::create_directories(out_dir);
  // With --json the human-readable lines go nowhere and one JSON object goes to stdout.
  std::ostringstream discard;
  std::ostream& text = o.json ? discard : std::cout;
  Stopwatch sw;
  const grid::OccupancyGrid3 occ = arena();
  auto field = std::make_shared<distance::GridDistanceField3>(
      distance::GridDistanceField3::from_occupancy(occ));
  const double edt_ms = sw.elapsed_ms();
  text << "rhap demo — predicted composite distance fields\n"
       << "  static map: " << grid::describe(occ.geometry()) << ", " << grid::count_occupied(occ)
       << " occupied voxels\n"
       << "  3-D signed distance field (exact EDT): " << std::fixed << std::setprecision(1)
       << edt_ms << " ms\n";

  // A person walking across the arena at 0.65 m/s, predicted by a constant-velocity model.
  distance::CompositeParams params;
  params.radius_growth_mps = 0.05;
  distance::Predictions pred;
  distance::PersonPrediction person;
  for (int k = 0; k < params.num_steps; ++k) {
    person.positions_m.push_back(Vec2(-3.0, -1.5) + 0.5 * k * Vec2(0.6, 0.25));
  }
  pred.people.push_back(person);

  distance::LazyCompositeField lazy(field, params);
  distance::MaterialisedCompositeField mat(field, params);
  sw.restart();
  lazy.update(pred);
  const double lazy_ms = sw.elapsed_ms();
  sw.restart();
  mat.update(pred);
  const double mat_ms = sw.elapsed_ms();
  // The paper's baseline: voxelise the person at each step and recompute the field.
  sw.restart();
  grid::OccupancyGrid3 scratch = occ;
  grid::Grid<float, 3> recomputed;
  for (int k = 0; k < params.num_steps; ++k) {
    std::memcpy(scratch.data(), occ.data(), occ.count());
    grid::mark_cylinder(scratch, distance::person_cylinder_at(pred, 0, params, k * params.dt_s));
    distance::signed_distance<3>(scratch, &recomputed);
  }
  const double recompute_ms = sw.elapsed_ms();
  // Exactness: materialised grids vs the lazy composite at voxel centres within the truncation.
  double max_err = 0.0;
  int64_t compared = 0;
  const auto& g = field->geometry();
  for (int k = 0; k < params.num_steps; k += 4) {
    for (int64_t l = 0; l < occ.count(); l += 3) {
      const double want = lazy.distance(g.centre_m(g.unravel(l)), k * params.dt_s);
      if (want > params.truncation_m) continue;
      max_err = std::max(max_err, std::abs(mat.step_field(k).values()[l] - want));
      ++compared;
    }
  }
  text << "  one person, 20 predicted steps of 0.5 s (CVM, radius growing 0.05 m/s):\n"
       << "    lazy update        " << std::setprecision(4) << lazy_ms << " ms\n"
       << "    materialised x20   " << std::setprecision(1) << mat_ms << " ms\n"
       << "    recompute x20      " << recompute_ms
       << " ms (voxelise + EDT, the paper's baseline)\n"
       << "    materialised vs lazy at " << compared << " voxel centres within "
       << params.truncation_m << " m: max |diff| = " << std::scientific << std::setprecision(2)
       << max_err << std::fixed << " m\n";

  // Pictures: the static field and composite slices at table height (0.5 m).
  const grid::GridGeometry2 xy = grid::floor_geometry(g);
  io::HeatmapOptions h;
  h.max_distance_m = 2.0;
  h.title = "static signed distance field at z = 0.5 m";
  const std::string static_png = out_dir + "/static_field.png";
  io::OutputFiles files;  // both pictures or neither
  files.write(static_png, [&](const std::string& t) {
    io::write_png(t,
                  io::render_distance_heatmap(distance::slice_at_height(*field, xy, 0.5), h).image);
  });
  std::vector<cv::Mat> panels;
  for (double t : {0.0, 2.5, 5.0}) {
    std::ostringstream title;
    title << "composite at t = " << std::fixed << std::setprecision(1) << t << " s, z = 0.5 m";
    h.title = title.str();
    io::HeatmapCanvas c =
        io::render_distance_heatmap(distance::slice_at_height(lazy, xy, 0.5, t), h);
    for (size_t k = 0; k + 1 < person.positions_m.size(); ++k) {
      cv::line(c.image, c.world_to_pixel(person.positions_m[k]),
               c.world_to_pixel(person.positions_m[k + 1]), cv::Scalar(255, 255, 255), 1,
               cv::LINE_AA);
    }
    const VerticalCylinder cyl = distance::person_cylinder_at(pred, 0, params, t);
    cv::circle(c.image, c.world_to_pixel(cyl.centre_xy_m),
               static_cast<int>(cyl.radius_m * c.pixels_per_metre()), cv::Scalar(255, 255, 255), 2,
               cv::LINE_AA);
    panels.push_back(c.image);
  }
  cv::Mat strip;
  cv::vconcat(panels, strip);
  const std::string composite_png = out_dir + "/composite_fields.png";
  files.write(composite_png, [&](const std::string& t) { io::write_png(t, strip); });
  files.commit();
  text << "  wrote " << static_png << " and " << composite_png << "\n";
  if (o.json) {
    nlohmann::json j = {
        {"static_map",
         {{"size", {occ.geometry().size[0], occ.geometry().size[1], occ.geometry().size[2]}},
          {"voxel_m", occ.geometry().voxel_size_m[0]},
          {"occupied", grid::count_occupied(occ)}}},
        {"edt_ms", edt_ms},
        {"steps", params.num_steps},
        {"dt_s", params.dt_s},
        {"lazy_update_ms", lazy_ms},
        {"materialised_ms", mat_ms},
        {"recompute_ms", recompute_ms},
        {"compared_voxels", compared},
        {"truncation_m", params.truncation_m},
        {"max_abs_diff_m", max_err},
        {"pictures", {static_png, composite_png}}};
    std::cout << j.dump(2) << "\n";
  }
  return 0;
}

}  // namespace

Command add_demo(CLI::App& root) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* app = root.add_subcommand(
      "demo",
      "Distance-field demo: a walking person composited into predicted fields (PNG + timings)");
  app->add_option("--out", o->out, "folder for the pictures")->default_val("out");
  app->add_flag("--json", o->json, "print the timings and the exactness check as JSON");
  return {app, [o] { return run_demo(*o); }};
}

}  // namespace rhap::cli
