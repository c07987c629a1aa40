#include "dataset_input.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "rhap/core/error.h"
#include "rhap/io/datasets.h"

namespace rhap::cli {
namespace {

std::string format_of(const DatasetOptions& o) {
  if (!o.format.empty()) return o.format;
  const std::string ext = std::filesystem::path(o.path).extension().string();
  if (ext == ".ndjson") return "atlas";
  if (ext == ".csv") return "csv";
  if (ext == ".txt") return "eth";
  throw Error(o.path + ": cannot tell the format from the extension '" + ext +
              "'; pass --format atlas|eth|csv");
}

// Median gap between consecutive samples of a track, over all tracks (file time units).
double median_gap(const prediction::Dataset& d) {
  std::vector<double> gaps;
  for (const auto& t : d.tracks)
    for (size_t k = 1; k < t.times_s.size(); ++k) gaps.push_back(t.times_s[k] - t.times_s[k - 1]);
  check(!gaps.empty(), d.name, "no track has two samples; cannot infer the frame period");
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  return gaps[gaps.size() / 2];
}

}  // namespace

void DatasetOptions::add_to(CLI::App* app, bool with_map) {
  app->add_option("dataset,--dataset", path, "tracks: ATLAS .ndjson, ETH/UCY .txt or rhap .csv")
      ->required();
  app->add_option("--format", format, "atlas, eth or csv (default: from the extension)")
      ->check(CLI::IsMember({"atlas", "eth", "csv"}));
  app->add_option("--frame-period", frame_period_s,
                  "seconds per file frame (atlas/eth; default: the median frame gap = one step)");
  app->add_option("--goals", goals_path, "goal file, `x y` per line (default: discover goals)");
  app->add_option("--goal-margin", goal_margin_m,
                  "drop file goals farther than this (m) outside the tracks' box (reported); 0 = "
                  "max(20 m, the box diagonal)")
      ->default_val(0.0);
  app->add_option("--goal-cell", goal_map.cell_size_m, "goal discovery cell size (m)")
      ->default_val(0.5);
  if (with_map) {
    app->add_option("--map", map_path, "obstacle map: ROS map YAML, or an image with --homography");
    app->add_option("--homography", homography_path, "pixel → world 3×3 homography for --map PNG");
    app->add_option("--obstacles", obstacles_path, "point obstacles, `x y radius` per line");
    app->add_option("--map-cell", map_cell_m, "cell size of a rasterised image map (m)")
        ->default_val(0.1);
  }
}

prediction::GoalMap discover_goals(const prediction::Dataset& dataset, const Vec2& min_m,
                                   const Vec2& max_m, const prediction::GoalMapParams& params) {
  prediction::GoalMap map = prediction::GoalMap::covering(min_m, max_m, params);
  for (const auto& t : dataset.tracks) {
    std::vector<prediction::TrackSample> s;
    s.reserve(t.times_s.size());
    for (size_t k = 0; k < t.times_s.size(); ++k) s.push_back({t.times_s[k], t.positions_m[k]});
    map.observe(s);
  }
  return map;
}

DatasetInput load_dataset_input(const DatasetOptions& o, bool with_map) {
  DatasetInput in;
  const std::string format = format_of(o);
  check(o.frame_period_s >= 0.0 && std::isfinite(o.frame_period_s), "--frame-period",
        "must be >= 0 (0 = infer)");
  if (format == "csv") {
    check(o.frame_period_s == 0.0, "--frame-period", "does not apply to CSV (rows carry seconds)");
    in.dataset = io::read_csv_tracks(o.path);
  } else {
    double period = o.frame_period_s;
    if (period == 0.0) {
      const prediction::Dataset frames =
          format == "atlas" ? io::read_atlas_ndjson(o.path, 1.0) : io::read_eth_txt(o.path, 1.0);
      const double gap = median_gap(frames);
      period = o.step_s / gap;
      std::cerr << "rhap: " << o.path << ": median frame gap " << gap << " frames = one "
                << o.step_s << " s step, so " << period
                << " s per frame (override with --frame-period)\n";
    }
    in.dataset = format == "atlas" ? io::read_atlas_ndjson(o.path, period)
                                   : io::read_eth_txt(o.path, period);
  }
  in.dataset.name = std::filesystem::path(o.path).stem().string();
  check(!in.dataset.tracks.empty(), o.path, "has no tracks");
  in.min_m = Vec2::Constant(INFINITY);
  in.max_m = Vec2::Constant(-INFINITY);
  for (const auto& t : in.dataset.tracks) {
    for (const Vec2& p : t.positions_m) {
      in.min_m = in.min_m.cwiseMin(p);
      in.max_m = in.max_m.cwiseMax(p);
    }
  }

  if (!o.goals_path.empty()) {
    check(std::isfinite(o.goal_margin_m) && o.goal_margin_m >= 0, "--goal-margin", "must be >= 0");
    const double margin =
        o.goal_margin_m > 0 ? o.goal_margin_m : std::max(20.0, (in.max_m - in.min_m).norm());
    for (const Vec2& g : io::read_points(o.goals_path)) {
      const bool inside = (g.array() >= in.min_m.array() - margin).all() &&
                          (g.array() <= in.max_m.array() + margin).all();
      (inside ? in.goals_m : in.dropped_goals_m).push_back(g);
    }
    for (const Vec2& g : in.dropped_goals_m) {
      std::cerr << "rhap: " << o.goals_path << ": goal (" << g.x() << ", " << g.y()
                << ") lies more than " << margin
                << " m outside the tracks' box; not used (see --goal-margin)\n";
    }
    check(!in.goals_m.empty(), o.goals_path, "no goal lies near the tracks (see --goal-margin)");
    in.goal_prior.assign(in.goals_m.size(), 1.0 / static_cast<double>(in.goals_m.size()));
  } else {
    try {
      in.goal_map = discover_goals(in.dataset, in.min_m, in.max_m, o.goal_map);
    } catch (const Error& e) {
      throw Error(o.path + ": goal discovery (no --goals given): " + e.what());
    }
    in.goals_m = in.goal_map->goal_positions();
    in.goal_prior = in.goal_map->goal_priors();
    in.goals_discovered = true;
    std::cerr << "rhap: " << in.goals_m.size() << " goals discovered from the dataset itself "
              << "(cells of " << o.goal_map.cell_size_m << " m, v < "
              << o.goal_map.speed_threshold_mps << " m/s)\n";
  }

  if (with_map && !o.map_path.empty()) {
    const std::string ext = std::filesystem::path(o.map_path).extension().string();
    if (ext == ".yaml" || ext == ".yml") {
      check(o.homography_path.empty(), "--homography", "is only for image maps, not a ROS YAML");
      in.map = io::load_prediction_map(o.map_path);
    } else {
      check(!o.homography_path.empty(), o.map_path,
            "an image map needs --homography (pixel → world); or pass a ROS map YAML");
      io::ImageMapOptions mo;
      mo.cell_m = o.map_cell_m;
      mo.cover_min_m = in.min_m;
      mo.cover_max_m = in.max_m;
      in.map = io::load_prediction_map(o.map_path, o.homography_path, mo);
    }
  } else if (with_map) {
    check(o.homography_path.empty(), "--homography", "needs --map");
  }
  if (with_map && !o.obstacles_path.empty())
    in.point_obstacles = io::read_point_obstacles(o.obstacles_path);
  return in;
}

}  // namespace rhap::cli
