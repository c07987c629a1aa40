// rhap dataset generate --arena oxford-ihm --minutes M --seed S OUT.csv [--walkers N]
//                       [--map MAP.yaml] [--png OUT.png] [--json]
// rhap goals discover --dataset PATH [--png heatmap.png [--map MAP.yaml]] [--true-goals FILE]
// [--json] Oxford-IHM-like recordings from simulated walkers, and goal discovery on any dataset.
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "commands.h"
#include "dataset_input.h"
#include "output_path.h"
#include "rhap/core/error.h"
#include "rhap/distance/edt.h"
#include "rhap/io/datasets.h"
#include "rhap/io/heatmap.h"
#include "rhap/io/output_files.h"
#include "rhap/io/prediction_map.h"
#include "rhap/io/ros_map.h"
#include "rhap/sim/arena.h"
#include "rhap/sim/walker_dataset.h"

namespace rhap::cli {
namespace {

struct GenerateOptions {
  std::string arena = "oxford-ihm", map, out, png, goals;
  double minutes = 10.0;
  uint64_t seed = 1;
  int walkers = 2;
  double noise_m = 0.02;
  bool json = false;
};

std::string sibling(const std::string& csv, const std::string& suffix) {
  std::filesystem::path p(csv);
  return (p.parent_path() / (p.stem().string() + suffix)).string();
}

void draw_tracks(const std::string& path, const grid::Grid<float, 2>& sdf,
                 const prediction::Dataset& d, const std::vector<Vec2>& goals,
                 const std::string& title) {
  io::HeatmapOptions h;
  h.title = title;
  io::HeatmapCanvas c = io::render_distance_heatmap(sdf, h);
  const cv::Scalar colours[] = {{255, 255, 255}, {0, 0, 0}, {255, 0, 255}, {0, 255, 255}};
  for (size_t k = 0; k < d.tracks.size(); ++k) {
    const auto& t = d.tracks[k];
    for (size_t i = 1; i < t.positions_m.size(); ++i)
      if (t.times_s[i] - t.times_s[i - 1] < 0.5)
        cv::line(c.image, c.world_to_pixel(t.positions_m[i - 1]),
                 c.world_to_pixel(t.positions_m[i]), colours[k % 4], 1, cv::LINE_AA);
  }
  for (const Vec2& g : goals) {
    cv::drawMarker(c.image, c.world_to_pixel(g), cv::Scalar(0, 0, 255), cv::MARKER_TILTED_CROSS, 16,
                   3, cv::LINE_AA);
  }
  io::write_png(path, c.image);
}

int run_generate(const GenerateOptions& o) {
  check(o.arena == "oxford-ihm", "--arena", "'" + o.arena + "' is unknown; use oxford-ihm");
  check(std::isfinite(o.minutes) && o.minutes > 0, "--minutes", "must be > 0");
  check_output_folder(o.out, "out");
  check_output_folder(o.png, "--png");
  check_not_input(o.png, "--png", {{"--map", o.map}, {"--goals", o.goals}});
  check_not_input(o.out, "out", {{"--map", o.map}, {"--goals", o.goals}});
  grid::Grid<float, 2> sdf;
  grid::OccupancyGrid2 occupancy;
  if (o.map.empty()) {
    occupancy = io::rasterise2(sim::oxford_ihm_arena());
    sdf = distance::signed_distance(occupancy);
  } else {
    io::PredictionMap m = io::load_prediction_map(o.map);
    occupancy = m.occupancy;
    sdf = m.field->values();
  }
  const std::vector<Vec2> goals =
      o.goals.empty() ? sim::oxford_ihm_goals() : io::read_points(o.goals);
  sim::WalkerDatasetParams p;
  p.duration_s = o.minutes * 60.0;
  p.walkers = o.walkers;
  p.position_noise_m = o.noise_m;
  std::cerr << "rhap: simulating " << o.walkers << " walkers for " << o.minutes << " min in the "
            << o.arena << " arena (seed " << o.seed << ")\n";
  const sim::WalkerDataset d = sim::generate_walker_dataset(sdf, goals, p, o.seed);
  // The tracks, their goals, the map (YAML + PGM) and the picture appear together or not at all
  // (--map or --goals may name the files written here: they were read above).
  io::OutputFiles files;
  files.write(o.out, [&](const std::string& t) { io::write_csv_tracks(t, d.dataset); });
  const std::string goals_path = sibling(o.out, ".goals.txt");
  files.write(goals_path, [&](const std::string& t) {
    io::write_points(t, d.goals_m, "true goals of " + o.out + " (x_m y_m)");
  });
  const std::string map_path = sibling(o.out, ".map.yaml");
  io::write_ros_map(files, map_path, occupancy);
  size_t rows = 0;
  for (const auto& t : d.dataset.tracks) rows += t.times_s.size();
  if (!o.png.empty())
    files.write(o.png, [&](const std::string& t) {
      draw_tracks(t, sdf, d.dataset, d.goals_m, "walkers: " + o.out);
    });
  files.commit();
  if (o.json) {
    nlohmann::json goals_json = nlohmann::json::array();
    for (size_t k = 0; k < d.goals_m.size(); ++k)
      goals_json.push_back({{"x_m", d.goals_m[k].x()},
                            {"y_m", d.goals_m[k].y()},
                            {"arrivals", k < d.visits.size() ? d.visits[k] : 0}});
    nlohmann::json j = {{"csv", o.out},         {"goals_file", goals_path},
                        {"map", map_path},      {"arena", o.arena},
                        {"minutes", o.minutes}, {"seed", o.seed},
                        {"walkers", o.walkers}, {"tracks", d.dataset.tracks.size()},
                        {"samples", rows},      {"goals", goals_json}};
    if (!o.png.empty()) j["png"] = o.png;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "wrote " << o.out << " (" << rows << " samples, " << d.dataset.tracks.size()
            << " walkers), " << goals_path << " and " << map_path << "\n  arrivals per goal:";
  for (int v : d.visits) std::cout << " " << v;
  std::cout << "\n";
  if (!o.png.empty()) std::cout << "  wrote " << o.png << "\n";
  return 0;
}

struct DiscoverOptions {
  DatasetOptions data;
  std::string png, true_goals;
  bool json = false;
};

// The map's obstacle cells on the picture where no visits were counted (the light grey "none"
// cells), so the visits stay on top and the reader sees where the walls are.
void draw_map_under(const io::PredictionMap& m, io::HeatmapCanvas* c) {
  const cv::Vec3b none(235, 235, 235), wall(120, 120, 120);
  const auto& g = m.occupancy.geometry();
  const cv::Rect area(c->map_left_px, c->map_top_px, c->geometry.size.x() * c->scale_px,
                      c->geometry.size.y() * c->scale_px);
  const Vec2 half = g.voxel_size_m / 2;
  for (int y = 0; y < g.size.y(); ++y)
    for (int x = 0; x < g.size.x(); ++x) {
      if (m.occupancy.at(Vec2i(x, y)) == 0) continue;
      const Vec2 p = g.origin_m + Vec2(x * g.voxel_size_m.x(), y * g.voxel_size_m.y());
      const cv::Point a = c->world_to_pixel(p - half), b = c->world_to_pixel(p + half);
      const cv::Rect r = cv::Rect(cv::Point(std::min(a.x, b.x), std::min(a.y, b.y)),
                                  cv::Point(std::max(a.x, b.x) + 1, std::max(a.y, b.y) + 1)) &
                         area;
      for (int v = r.y; v < r.y + r.height; ++v)
        for (int u = r.x; u < r.x + r.width; ++u)
          if (c->image.at<cv::Vec3b>(v, u) == none) c->image.at<cv::Vec3b>(v, u) = wall;
    }
}

int run_discover(const DiscoverOptions& o) {
  check_output_folder(o.png, "--png");
  check_not_input(
      o.png, "--png",
      {{"--dataset", o.data.path}, {"--map", o.data.map_path}, {"--true-goals", o.true_goals}});
  DatasetOptions opts = o.data;
  opts.goals_path.clear();  // always discover
  // The picture's map: --map, else the map `dataset generate` wrote beside the tracks.
  if (!o.png.empty() && opts.map_path.empty()) {
    const std::filesystem::path beside =
        std::filesystem::path(opts.path).replace_extension(".map.yaml");
    if (std::filesystem::exists(beside)) {
      opts.map_path = beside.string();
      std::cerr << "rhap: drawing the map " << opts.map_path << " under the visits (--map)\n";
    }
  }
  const DatasetInput in = load_dataset_input(opts, !o.png.empty());
  const prediction::GoalMap& map = *in.goal_map;
  const std::vector<prediction::Goal> goals = map.goals();
  std::vector<Vec2> truth;
  if (!o.true_goals.empty()) truth = io::read_points(o.true_goals);
  // For each true goal, the nearest discovered one.
  std::vector<double> match_m;
  for (const Vec2& t : truth) {
    double best = INFINITY;
    for (const auto& g : goals) best = std::min(best, (g.position_m - t).norm());
    match_m.push_back(best);
  }
  if (o.json) {
    nlohmann::json j;
    j["dataset"] = in.dataset.name;
    j["counted_samples"] = map.counted_samples();
    j["max_visits"] = map.max_visits();
    for (const auto& g : goals)
      j["goals"].push_back({{"x_m", g.position_m.x()},
                            {"y_m", g.position_m.y()},
                            {"visits", g.visits},
                            {"prior", g.prior}});
    for (size_t k = 0; k < truth.size(); ++k)
      j["true_goals"].push_back(
          {{"x_m", truth[k].x()}, {"y_m", truth[k].y()}, {"nearest_found_m", match_m[k]}});
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << in.dataset.name << ": " << goals.size() << " goals from " << map.counted_samples()
              << " slow samples (N_max " << map.max_visits() << ")\n";
    for (const auto& g : goals) {
      char b[128];
      std::snprintf(b, sizeof b, "  (%7.3f, %7.3f)  visits %6.0f  prior %.3f\n", g.position_m.x(),
                    g.position_m.y(), g.visits, g.prior);
      std::cout << b;
    }
    for (size_t k = 0; k < truth.size(); ++k) {
      char b[128];
      std::snprintf(b, sizeof b, "  true (%7.3f, %7.3f): nearest found %.3f m\n", truth[k].x(),
                    truth[k].y(), match_m[k]);
      std::cout << b;
    }
  }
  if (!o.png.empty()) {
    io::HeatmapOptions h;
    h.counts = true;
    h.unit = "visits";
    h.title = "goal discovery: " + in.dataset.name + " (o found, x true" +
              (in.map ? ", grey: the map's obstacles)" : ")");
    io::HeatmapCanvas c = io::render_distance_heatmap(map.visits(), h);
    if (in.map) draw_map_under(*in.map, &c);
    for (const auto& g : goals)
      cv::circle(c.image, c.world_to_pixel(g.position_m), 9, cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
    for (const Vec2& t : truth)
      cv::drawMarker(c.image, c.world_to_pixel(t), cv::Scalar(0, 0, 255), cv::MARKER_TILTED_CROSS,
                     16, 2, cv::LINE_AA);
    io::write_png(o.png, c.image);
  }
  return 0;
}

}  // namespace

Command add_dataset(CLI::App& root) {
  CLI::App* app = root.add_subcommand("dataset", "Generate pedestrian datasets");
  app->require_subcommand(1);
  auto o = std::make_shared<GenerateOptions>();
  CLI::App* gen = app->add_subcommand(
      "generate",
      "Oxford-IHM-like walkers going goal to goal; writes OUT.csv, OUT.goals.txt, OUT.map.yaml");
  gen->add_option("out", o->out, "output CSV (t_s,id,x_m,y_m)")->required();
  gen->add_option("--arena", o->arena, "oxford-ihm")->default_val("oxford-ihm");
  gen->add_option("--minutes", o->minutes, "recorded minutes")->default_val(10.0);
  gen->add_option("--seed", o->seed, "random seed")->default_val(1);
  gen->add_option("--walkers", o->walkers, "people in the arena at once")->default_val(2);
  gen->add_option("--noise", o->noise_m, "σ of recorded positions (m)")->default_val(0.02);
  gen->add_option("--map", o->map, "ROS map YAML instead of the built-in arena");
  gen->add_option("--goals", o->goals, "goal file instead of the arena's four goals");
  gen->add_option("--png", o->png, "draw the map, tracks and goals");
  gen->add_flag("--json", o->json,
                "print what was written (files, samples, arrivals per goal) as JSON");
  return {app, [o] { return run_generate(*o); }};
}

Command add_goals(CLI::App& root) {
  CLI::App* app = root.add_subcommand("goals", "Goal discovery");
  app->require_subcommand(1);
  auto o = std::make_shared<DiscoverOptions>();
  CLI::App* d = app->add_subcommand("discover", "Find goals where people slow down (paper)");
  o->data.add_to(d, true);
  d->add_option("--png", o->png,
                "draw the visit heatmap with the found (and true) goals over the map (--map, "
                "else DATASET.map.yaml when it exists)");
  d->add_option("--true-goals", o->true_goals, "true goals, `x y` per line, to compare");
  d->add_option("--speed-threshold", o->data.goal_map.speed_threshold_mps,
                "v_thres: slower samples count as visits (m/s)")
      ->default_val(0.3);
  d->add_flag("--json", o->json, "print JSON");
  return {app, [o] { return run_discover(*o); }};
}

}  // namespace rhap::cli
