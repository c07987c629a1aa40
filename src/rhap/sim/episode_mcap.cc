#include "rhap/sim/episode_mcap.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>

#include "rhap/core/error.h"
#include "rhap/distance/edt.h"
#include "rhap/distance/predicted_people.h"
#include "rhap/grid/collapse.h"
#include "rhap/io/foxglove_log.h"
#include "rhap/io/foxglove_messages.h"
#include "rhap/perception/camera.h"
#include "rhap/robot/registry.h"
#include "rhap/sim/rgbd_renderer.h"
#include "rhap/sim/run_summary.h"

namespace rhap::sim {
namespace {

namespace fg = io::foxglove;
using json = nlohmann::json;

constexpr const char* kMap = "map";
const fg::Rgba kRobot{0.25, 0.55, 0.95, 0.55}, kContact{0.95, 0.15, 0.15, 0.8},
    kPerson{0.95, 0.6, 0.15, 0.75}, kYielding{0.85, 0.2, 0.25, 0.85},
    kPrediction{0.6, 0.3, 0.9, 0.9}, kGoal{0.2, 0.75, 0.3, 0.9};

// The scenario's static floor field, sampled every `stride` cells: the grid /map shows and the
// base of /field.
grid::Grid<float, 2> floor_field(const io::Scenario& sc, double cell_m) {
  const grid::Grid<float, 2> sdf =
      distance::signed_distance(grid::collapse_height_band(io::rasterise3(sc.scene)));
  const auto& g = sdf.geometry();
  const int stride = std::max(1, static_cast<int>(std::lround(cell_m / g.voxel_size_m.x())));
  const Vec2i n((g.size.x() + stride - 1) / stride, (g.size.y() + stride - 1) / stride);
  grid::Grid<float, 2> out(grid::GridGeometry2::make(n, g.origin_m, g.voxel_size_m * stride));
  for (int64_t y = 0; y < n.y(); ++y)
    for (int64_t x = 0; x < n.x(); ++x) out.at(Vec2i(x, y)) = sdf.at(Vec2i(x, y) * stride);
  return out;
}

// The composite field at time t: the static floor field and the predicted people's cylinders
// (their distance in the plane), as the planner sees them t − (frame time) ahead.
grid::Grid<float, 2> composite_slice(const grid::Grid<float, 2>& floor, const Frame& f, double t,
                                     const SimMcapParams& p) {
  grid::Grid<float, 2> out = floor;
  distance::Predictions preds;
  preds.t0_s = f.predictions_t0_s;
  int steps = 1;
  for (const auto& path : f.predictions) {
    if (path.empty()) continue;
    preds.people.push_back({path});
    steps = std::max(steps, static_cast<int>(path.size()));
  }
  distance::CompositeParams cp;
  cp.num_steps = steps;
  cp.dt_s = f.predictions_dt_s;
  cp.radius_growth_mps = p.radius_growth_mps;
  cp.person.radius_m = p.planning_person_radius_m;
  const auto& g = out.geometry();
  for (size_t j = 0; j < preds.people.size(); ++j) {
    const VerticalCylinder c = distance::person_cylinder_at(preds, j, cp, t);
    for (int64_t i = 0; i < out.count(); ++i) {
      const Vec2 x = g.centre_m(g.unravel(i));
      out[i] = std::min(out[i], static_cast<float>((x - c.centre_xy_m).norm() - c.radius_m));
    }
  }
  return out;
}

json robot_update(double t, const robot::RobotModel& robot, const Frame& f) {
  json e = fg::scene_entity(t, kMap, "robot");
  std::vector<Vec3> centres;
  robot.sphere_centres(f.q, &centres);
  for (size_t s = 0; s < centres.size(); ++s)
    e["spheres"].push_back(
        fg::sphere(centres[s], robot.spheres()[s].radius_m, f.collision ? kContact : kRobot));
  return fg::scene_update(t, {e});
}

json people_update(double t, const Frame& f, const SimMcapParams& p) {
  std::vector<json> people;
  for (size_t i = 0; i < f.people.size(); ++i) {
    json e = fg::scene_entity(t, kMap, "person/" + std::to_string(i));
    const bool yielding = i < f.yielding.size() && f.yielding[i];
    e["cylinders"].push_back(
        fg::cylinder(Vec3(f.people[i].x(), f.people[i].y(), 0.5 * p.person_height_m),
                     p.person_radius_m, p.person_height_m, yielding ? kYielding : kPerson));
    people.push_back(std::move(e));
  }
  return fg::scene_update(t, std::move(people));
}

json predictions_update(double t, const Frame& f) {
  std::vector<json> paths;
  for (size_t j = 0; j < f.predictions.size(); ++j) {
    json e = fg::scene_entity(t, kMap, "prediction/" + std::to_string(j));
    std::vector<Vec3> points;
    for (const Vec2& q : f.predictions[j])
      if (q.allFinite()) points.emplace_back(q.x(), q.y(), 0.05);
    if (points.size() >= 2) e["lines"].push_back(fg::line_strip(points, 0.04, kPrediction));
    for (const Vec3& q : points) e["spheres"].push_back(fg::sphere(q, 0.04, kPrediction));
    if (j < f.chosen_goals.size() && f.chosen_goals[j].allFinite())
      e["spheres"].push_back(
          fg::sphere(Vec3(f.chosen_goals[j].x(), f.chosen_goals[j].y(), 0.1), 0.1, kGoal));
    paths.push_back(std::move(e));
  }
  return fg::scene_update(t, std::move(paths));
}

json plan_poses(double t, const Frame& f) {
  std::vector<json> poses;
  for (size_t k = 0; k < f.plan.size(); ++k) {
    Vec2 d = Vec2::Zero();
    if (k + 1 < f.plan.size())
      d = f.plan[k + 1] - f.plan[k];
    else if (k > 0)
      d = f.plan[k] - f.plan[k - 1];
    const double yaw = d.norm() > 1e-9 ? std::atan2(d.y(), d.x()) : (f.q.size() >= 3 ? f.q[2] : 0);
    poses.push_back(fg::pose(Vec3(f.plan[k].x(), f.plan[k].y(), 0.02), yaw));
  }
  return fg::poses_in_frame(t, kMap, std::move(poses));
}

Eigen::Isometry3d base_pose(const VecX& q) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Vec3(q[0], q[1], 0.0);
  T.linear() = Eigen::AngleAxisd(q[2], Vec3::UnitZ()).toRotationMatrix();
  return T;
}

fg::LogLevel action_level(const std::string& action) {
  if (action == "stopped" || action == "evaded" || action == "kept_after_failed_replan")
    return fg::LogLevel::kWarning;
  if (action == "kept") return fg::LogLevel::kDebug;
  return fg::LogLevel::kInfo;
}

// The head camera's RGB and depth at frame f (people facing their direction of motion since
// the previous frame), as two RawImages and the camera's frame transform.
void publish_camera(io::FoxgloveLog& log, double t, const Frame& f, const Frame* prev,
                    const RenderWorld& world, const SimMcapParams& p, uint64_t seed) {
  perception::PinholeIntrinsics K = perception::xtion_640x480();
  K.width = std::max(1, static_cast<int>(std::lround(K.width * p.camera_scale)));
  K.height = std::max(1, static_cast<int>(std::lround(K.height * p.camera_scale)));
  K.fx *= p.camera_scale, K.fy *= p.camera_scale, K.cx *= p.camera_scale, K.cy *= p.camera_scale;
  std::vector<RenderPerson> people;
  for (size_t i = 0; i < f.people.size(); ++i) {
    RenderPerson rp;
    rp.id = static_cast<int>(i);
    rp.position_m = f.people[i];
    if (prev && i < prev->people.size() && f.t_s > prev->t_s) {
      const Vec2 d = f.people[i] - prev->people[i];
      rp.speed_mps = d.norm() / (f.t_s - prev->t_s);
      if (d.norm() > 1e-6) rp.heading_rad = std::atan2(d.y(), d.x());
      rp.gait_phase_rad = 2.0 * M_PI * std::fmod(f.t_s * rp.speed_mps / 1.4, 1.0);
    }
    people.push_back(rp);
  }
  const Eigen::Isometry3d map_T_camera = perception::hsr_head_camera_pose(f.q);
  const perception::RgbdFrame frame =
      render(world, people, K, map_T_camera, t, RenderParams::exact(), seed);
  log.publish("/tf", "foxglove.FrameTransforms", t,
              fg::frame_transforms({fg::frame_transform(t, kMap, "head_camera", map_T_camera)}));
  const std::string_view rgb(reinterpret_cast<const char*>(frame.rgb.data.data()),
                             frame.rgb.data.size());
  log.publish("/camera/rgb", "foxglove.RawImage", t,
              fg::raw_image(t, "head_camera", K.width, K.height, "rgb8", 3 * K.width, rgb));
  std::string depth(frame.depth_m.data.size() * 4, '\0');
  for (size_t i = 0; i < frame.depth_m.data.size(); ++i) {
    const float z = frame.depth_m.data[i];
    uint32_t bits;
    std::memcpy(&bits, &z, 4);
    for (int b = 0; b < 4; ++b) depth[4 * i + b] = static_cast<char>((bits >> (8 * b)) & 0xFFu);
  }
  log.publish("/camera/depth", "foxglove.RawImage", t,
              fg::raw_image(t, "head_camera", K.width, K.height, "32FC1", 4 * K.width, depth));
}

void write_run(const std::string& path, const io::Scenario& sc, const EpisodeResult& run,
               const grid::Grid<float, 2>& floor, const json& summary, const SimMcapParams& p) {
  io::FoxgloveLog log(path, p.mcap);
  const auto robot = robot::make_robot(sc.robot);
  const bool se2 = robot->base_type() == robot::BaseType::kPlanarSE2;
  log.publish("/scene", "foxglove.SceneUpdate", 0.0,
              fg::scene_update(0.0, {fg::scene_solids(0.0, sc.scene, kMap)}));
  log.publish("/map", "foxglove.Grid", 0.0, fg::grid(0.0, kMap, floor, 0.0, "distance"));
  std::optional<RenderWorld> world;
  if (p.camera_images) world = render_world_from_scene(sc.scene);
  double next_image = 0.0;
  const Frame* prev = nullptr;
  for (const Frame& f : run.frames) {
    const double t = f.t_s;
    if (se2)
      log.publish(
          "/tf", "foxglove.FrameTransforms", t,
          fg::frame_transforms({fg::frame_transform(t, kMap, "base_link", base_pose(f.q))}));
    log.publish("/robot", "foxglove.SceneUpdate", t, robot_update(t, *robot, f));
    log.publish("/people", "foxglove.SceneUpdate", t, people_update(t, f, p));
    log.publish("/predictions", "foxglove.SceneUpdate", t, predictions_update(t, f));
    log.publish("/plan", "foxglove.PosesInFrame", t, plan_poses(t, f));
    log.publish(
        "/field", "foxglove.Grid", t,
        fg::grid(t, kMap, composite_slice(floor, f, t + p.lookahead_s, p), 0.01, "distance"));
    // Events: what the last cycle did when it changed (a new message too, but for "kept"),
    // contact and yield onsets.
    const bool changed =
        !prev || f.action != prev->action || (f.message != prev->message && f.action != "kept");
    if (!f.action.empty() && changed)
      log.publish("/events", "foxglove.Log", t,
                  fg::log(t, action_level(f.action), "rhap.sim",
                          f.action + (f.message.empty() ? "" : ": " + f.message)));
    if (f.collision && !(prev && prev->collision))
      log.publish("/events", "foxglove.Log", t,
                  fg::log(t, fg::LogLevel::kError, "rhap.sim",
                          "collision: a body sphere touches "
                          "a person or an obstacle"));
    for (size_t i = 0; i < f.yielding.size(); ++i)
      if (f.yielding[i] && !(prev && i < prev->yielding.size() && prev->yielding[i]))
        log.publish("/events", "foxglove.Log", t,
                    fg::log(t, fg::LogLevel::kWarning, "rhap.sim",
                            "forced yield: person " + std::to_string(i) +
                                " brakes for the robot in their way"));
    if (world && t >= next_image - 1e-9) {
      next_image = t + p.camera_period_s;
      publish_camera(log, t, f, prev, *world, p, run.seed);
    }
    prev = &f;
  }
  const double t_end = run.frames.empty() ? 0.0 : run.frames.back().t_s;
  json metrics = {{"scenario", run.scenario},
                  {"method", run.method},
                  {"seed", run.seed},
                  {"metrics", run_metrics_json(run.metrics, false)}};
  log.publish("/metrics", "foxglove.Log", t_end,
              fg::log(t_end, fg::LogLevel::kInfo, "rhap.sim.metrics", metrics.dump()));
  if (!summary.is_null())
    log.publish("/metrics", "foxglove.Log", t_end,
                fg::log(t_end, fg::LogLevel::kInfo, "rhap.sim.summary", summary.dump()));
  log.close();
}

}  // namespace

void SimMcapParams::validate() const {
  mcap.validate();
  check_non_negative(lookahead_s, "sim mcap params", "lookahead_s");
  check_positive(field_cell_m, "sim mcap params", "field_cell_m");
  check_positive(planning_person_radius_m, "sim mcap params", "planning_person_radius_m");
  check_non_negative(radius_growth_mps, "sim mcap params", "radius_growth_mps");
  check_positive(person_radius_m, "sim mcap params", "person_radius_m");
  check_positive(person_height_m, "sim mcap params", "person_height_m");
  check_positive(camera_period_s, "sim mcap params", "camera_period_s");
  check(std::isfinite(camera_scale) && camera_scale > 0.0 && camera_scale <= 1.0, "sim mcap params",
        "camera_scale = " + format_number(camera_scale) + " must be in (0, 1]");
}

std::string sim_mcap_path(const std::string& path, const EpisodeResult& run, bool single) {
  if (single) return path;
  const std::filesystem::path p(path);
  std::string name = p.stem().string() + "-" + run.scenario + "-" + run.method + "-" +
                     std::to_string(run.seed) + ".mcap";
  for (char& c : name)
    if (c == '/' || c == ' ') c = '_';
  return (p.parent_path() / name).string();
}

std::vector<std::string> write_sim_mcap(const std::string& path,
                                        const std::vector<io::Scenario>& scenarios,
                                        const std::vector<EpisodeResult>& runs,
                                        const nlohmann::json& summary, const SimMcapParams& params,
                                        io::OutputFiles* files) {
  params.validate();
  std::map<std::string, const io::Scenario*> by_name;
  for (const io::Scenario& sc : scenarios) by_name[sc.name] = &sc;
  std::map<std::string, grid::Grid<float, 2>> floors;  // one per scenario
  std::vector<std::string> written;
  for (const EpisodeResult& run : runs) {
    const auto sc = by_name.find(run.scenario);
    check(sc != by_name.end(), path,
          "run of scenario '" + run.scenario + "' but that scenario was not given");
    auto floor = floors.find(run.scenario);
    if (floor == floors.end())
      floor = floors.emplace(run.scenario, floor_field(*sc->second, params.field_cell_m)).first;
    written.push_back(sim_mcap_path(path, run, runs.size() == 1));
    const auto write = [&](const std::string& to) {
      write_run(to, *sc->second, run, floor->second, summary, params);
    };
    if (files != nullptr) {
      files->write(written.back(), write);
    } else {
      write(written.back());
    }
  }
  return written;
}

}  // namespace rhap::sim
