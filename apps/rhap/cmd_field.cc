// rhap field MAP.yaml --png OUT.png: the signed distance field of a ROS map_server map as a
// colour heatmap (obstacles dark, contours, colour bar in metres, 1 m scale bar).
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "output_path.h"
#include "rhap/core/timer.h"
#include "rhap/distance/edt.h"
#include "rhap/grid/occupancy.h"
#include "rhap/io/heatmap.h"
#include "rhap/io/ros_map.h"

namespace rhap::cli {
namespace {

struct FieldOptions {
  std::string map, png;
  bool unknown_occupied = false;
  double max_distance_m = 0.0;
  bool json = false;
};

int run_field(const FieldOptions& o) {
  io::RosMapOptions map_options;
  map_options.unknown_is_occupied = o.unknown_occupied;
  check_output_folder(o.png, "--png");
  check_not_input(o.png, "--png", {{"map", o.map}});
  const io::RosMap map = io::read_ros_map(o.map, map_options);
  check_not_input(o.png, "--png", {{"the map's image", map.image_path}});
  Stopwatch sw;
  const grid::Grid<float, 2> sdf = distance::signed_distance(map.occupancy);
  const double edt_ms = sw.elapsed_ms();
  float lo = INFINITY, hi = -INFINITY;
  for (float v : sdf.values()) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!o.png.empty()) {
    io::HeatmapOptions h;
    h.max_distance_m = o.max_distance_m;
    h.title = "signed distance field of " + o.map;
    io::write_png(o.png, io::render_distance_heatmap(sdf, h).image);
  }
  const int64_t occupied = grid::count_occupied(map.occupancy);
  const int64_t unknown = grid::count_occupied(map.unknown_mask);
  if (o.json) {
    nlohmann::json j = {{"map", o.map},
                        {"width", map.occupancy.size().x()},
                        {"height", map.occupancy.size().y()},
                        {"resolution_m", map.resolution_m},
                        {"occupied_cells", occupied},
                        {"unknown_cells", unknown},
                        {"min_distance_m", lo},
                        {"max_distance_m", hi},
                        {"edt_ms", edt_ms}};
    if (!o.png.empty()) j["png"] = o.png;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << o.map << ": " << grid::describe(map.occupancy.geometry()) << "\n"
              << "  occupied cells " << occupied << ", unknown cells " << unknown << " (treated as "
              << (o.unknown_occupied ? "occupied" : "free") << ")\n"
              << "  signed distance from " << lo << " m to " << hi << " m, EDT " << edt_ms
              << " ms\n";
    if (!o.png.empty()) std::cout << "  wrote " << o.png << "\n";
  }
  return 0;
}

}  // namespace

Command add_field(CLI::App& root) {
  auto o = std::make_shared<FieldOptions>();
  CLI::App* app = root.add_subcommand(
      "field",
      "Signed distance field of a ROS map_server map (YAML + PGM), drawn as a PNG heatmap");
  app->add_option("map", o->map, "map_server YAML file")->required();
  app->add_option("--png", o->png, "write the heatmap to this PNG file");
  app->add_flag("--unknown-occupied", o->unknown_occupied,
                "treat unknown cells as obstacles (default: free)");
  app->add_option("--max-distance", o->max_distance_m,
                  "top of the colour scale in metres (0 = the largest distance in the map)")
      ->default_val(0.0);
  app->add_flag("--json", o->json, "print the summary as JSON");
  return {app, [o] { return run_field(*o); }};
}

}  // namespace rhap::cli
