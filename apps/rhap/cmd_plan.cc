// rhap plan --scene SCENE.yaml --robot hsr|point|planar3|URDF [--start "…"] [--goal "…"]
//           [--time S] [--states N] [--preset …] [--csv OUT.csv] [--png OUT.png]
//           [--mcap OUT.mcap] [--json]
// One GPMP2 solve on a scene's signed distance field, then a dense collision and velocity check.
// --png: the field with the plan from above (the base path, or an arm drawn in its workspace),
// for a 3-D robot a side view (x-z) of its spheres over the obstacles it passes, and a legend.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <sstream>

#include "commands.h"
#include "config_sections.h"
#include "mcap_export.h"
#include "output_path.h"
#include "parse_vector.h"
#include "rhap/core/error.h"
#include "rhap/core/memory_budget.h"
#include "rhap/distance/edt.h"
#include "rhap/distance/grid_field.h"
#include "rhap/grid/collapse.h"
#include "rhap/io/heatmap.h"
#include "rhap/io/output_files.h"
#include "rhap/io/scene.h"
#include "rhap/planning/planner.h"
#include "rhap/robot/planar_arm.h"
#include "rhap/robot/registry.h"

namespace rhap::cli {
namespace {

struct PlanOptions {
  std::string scene, robot, spheres, start, goal, preset = "default", csv, png, mcap, config;
  std::optional<double> time_s;    // --time (unset: the scene's total_time_s)
  std::optional<int> states;       // --states (unset: the scene's, else 20)
  std::optional<int> check_inter;  // --check-inter (unset: the preset's)
  bool json = false;
};

void write_csv(const std::string& path, const planning::Trajectory& t,
               const robot::RobotModel& robot) {
  std::ofstream out(path);
  check(out.good(), path, "cannot open for writing");
  const auto names = robot.joint_names();
  out << "# support states of the planned trajectory; positions in m (x, y, prismatic) or rad "
         "(yaw, revolute), velocities per second (base velocities in the body frame)\n";
  out << "t_s";
  for (const auto& n : names) out << "," << n;
  for (const auto& n : names) out << "," << n << "_per_s";
  out << "\n" << std::setprecision(9);
  for (int k = 0; k < t.size(); ++k) {
    out << t.time(k);
    for (int j = 0; j < 2 * t.dof(); ++j) out << "," << t.states[k][j];
    out << "\n";
  }
  check(out.good(), path, "write failed");
}

// Colour of the robot at fraction f ∈ [0, 1] of the plan: start green → goal red (BGR).
cv::Scalar plan_colour(double f) { return cv::Scalar(0, 170.0 * (1 - f), 230.0 * f); }

// Support-state indices of up to n snapshots, evenly spaced, the first and the last included.
std::vector<int> snapshot_states(const planning::Trajectory& t, int n) {
  std::vector<int> k;
  const int m = std::min(n, t.size());
  for (int i = 0; i < m; ++i) {
    const int s = m == 1 ? 0 : static_cast<int>(std::lround(i * (t.size() - 1.0) / (m - 1)));
    if (k.empty() || k.back() != s) k.push_back(s);
  }
  return k;
}

void put_text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45,
              cv::Scalar colour = cv::Scalar(30, 30, 30)) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

std::string metres(double v) {
  std::ostringstream s;
  s << std::setprecision(3) << (std::abs(v) < 1e-9 ? 0.0 : v);
  return s.str();
}

// Side view (x right, z up, equal scale) of the robot's spheres at snapshots along the plan, over
// the obstacles whose voxels lie in the y band the robot sweeps: the arm's reach over the table.
cv::Mat draw_side_view(const grid::OccupancyGrid3& occ, const planning::Trajectory& t,
                       const robot::RobotModel& robot, int width_px) {
  std::vector<Vec3> c;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300, z1 = 0.5;
  for (int k = 0; k < t.size(); ++k) {
    robot.sphere_centres(t.q(k), &c);
    for (size_t s = 0; s < c.size(); ++s) {
      const double r = robot.spheres()[s].radius_m;
      x0 = std::min(x0, c[s].x() - r), x1 = std::max(x1, c[s].x() + r);
      y0 = std::min(y0, c[s].y() - r), y1 = std::max(y1, c[s].y() + r);
      z1 = std::max(z1, c[s].z() + r);
    }
  }
  x0 -= 0.6, x1 += 0.6;
  const auto& g = occ.geometry();
  const Vec3 v = g.voxel_size_m;
  // Obstacles in the band: their tops raise the picture's ceiling.
  struct Box {
    double xa, xb, za, zb;
  };
  std::vector<Box> boxes;
  for (int64_t l = 0; l < occ.count(); ++l) {
    if (occ[l] == 0) continue;
    const Veci<3> i = g.unravel(l);
    const double x = g.origin_m.x() + i.x() * v.x(), y = g.origin_m.y() + i.y() * v.y(),
                 z = g.origin_m.z() + i.z() * v.z();
    if (y + v.y() / 2 < y0 || y - v.y() / 2 > y1 || x + v.x() / 2 < x0 || x - v.x() / 2 > x1)
      continue;
    boxes.push_back({x - v.x() / 2, x + v.x() / 2, z - v.z() / 2, z + v.z() / 2});
    z1 = std::max(z1, z + v.z() / 2);
  }
  z1 += 0.2;
  const double z0 = std::min(0.0, g.origin_m.z() - v.z() / 2);
  const int left = 60, right = 20, top = 28, bottom = 40;
  const double ppm = (width_px - left - right) / (x1 - x0);
  const int h = top + bottom + static_cast<int>(std::ceil((z1 - z0) * ppm));
  cv::Mat img(h, width_px, CV_8UC3, cv::Scalar(255, 255, 255));
  auto px = [&](double x, double z) {
    return cv::Point(left + static_cast<int>(std::lround((x - x0) * ppm)),
                     top + static_cast<int>(std::lround((z1 - z) * ppm)));
  };
  cv::rectangle(img, px(x0, z1), px(x1, z0), cv::Scalar(245, 240, 235), -1);
  for (const Box& b : boxes)
    cv::rectangle(img, px(std::max(b.xa, x0), b.zb), px(std::min(b.xb, x1), b.za),
                  cv::Scalar(90, 90, 90), -1);
  cv::line(img, px(x0, 0), px(x1, 0), cv::Scalar(60, 60, 60), 1);  // the floor
  // Ticks every metre along x, every 0.5 m along z.
  for (double x = std::ceil(x0); x <= x1; x += 1.0) {
    cv::line(img, px(x, z0), px(x, z0) + cv::Point(0, 5), cv::Scalar(30, 30, 30), 1);
    put_text(img, metres(x), px(x, z0) + cv::Point(-8, 20), 0.4);
  }
  for (double z = std::ceil(z0 * 2) / 2; z <= z1; z += 0.5) {
    cv::line(img, px(x0, z), px(x0, z) - cv::Point(5, 0), cv::Scalar(30, 30, 30), 1);
    put_text(img, metres(z), px(x0, z) + cv::Point(-38, 4), 0.4);
  }
  put_text(img, "x (m)", cv::Point(width_px - right - 40, h - 4), 0.4);
  put_text(img, "z (m)", cv::Point(4, top - 8), 0.4);
  put_text(img,
           "side view (x-z): robot at " + std::to_string(snapshot_states(t, 5).size()) +
               " times, obstacles with y in [" + metres(y0) + ", " + metres(y1) + "] m",
           cv::Point(left, top - 8), 0.45);
  const std::vector<int> snaps = snapshot_states(t, 5);
  for (size_t i = 0; i < snaps.size(); ++i) {
    const double f = snaps.size() == 1 ? 0.0 : static_cast<double>(i) / (snaps.size() - 1);
    const bool end = i == 0 || i + 1 == snaps.size();
    robot.sphere_centres(t.q(snaps[i]), &c);
    for (size_t s = 0; s < c.size(); ++s)
      cv::circle(img, px(c[s].x(), c[s].z()),
                 std::max(1, static_cast<int>(std::lround(robot.spheres()[s].radius_m * ppm))),
                 plan_colour(f), end ? 2 : 1, cv::LINE_AA);
  }
  cv::rectangle(img, px(x0, z1), px(x1, z0), cv::Scalar(30, 30, 30), 1);
  return img;
}

// A strip naming what the marks mean.
cv::Mat draw_legend(int width_px, const std::string& path_name, bool snapshots) {
  cv::Mat img(30, width_px, CV_8UC3, cv::Scalar(255, 255, 255));
  int x = 12;
  const int y = 15;
  auto item = [&](const std::string& text) {
    put_text(img, text, cv::Point(x, y + 5));
    int base = 0;
    x += cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &base).width + 22;
  };
  cv::circle(img, cv::Point(x + 5, y), 5, plan_colour(0), -1), x += 14, item("start");
  cv::circle(img, cv::Point(x + 5, y), 5, plan_colour(1), -1), x += 14, item("goal");
  cv::line(img, cv::Point(x, y), cv::Point(x + 22, y), cv::Scalar(255, 0, 255), 2), x += 28;
  item(path_name);
  cv::circle(img, cv::Point(x + 6, y), 6, cv::Scalar(150, 150, 150), 1, cv::LINE_AA), x += 16;
  item("robot spheres along the plan");
  if (snapshots) {
    for (int i = 0; i < 5; ++i)
      cv::circle(img, cv::Point(x + 5 + 9 * i, y), 4, plan_colour(i / 4.0), 2, cv::LINE_AA);
    x += 52;
    item("robot at times from start to goal");
  }
  return img;
}

void draw_plan(const std::string& path, const grid::Grid<float, 2>& floor_sdf,
               const planning::Trajectory& t, const robot::RobotModel& robot,
               const planning::PlanResult& res, const io::Scene& scene) {
  io::HeatmapOptions h;
  h.title = std::string("plan: ") + planning::to_string(res.status) + ", " + robot.name() +
            (robot.workspace_dim() == 3 ? " (top view)" : "");
  io::HeatmapCanvas c = io::render_distance_heatmap(floor_sdf, h);
  cv::Mat overlay = c.image.clone();
  std::vector<Vec3> centres;
  for (int k = 0; k < t.size(); ++k) {
    robot.sphere_centres(t.q(k), &centres);
    for (size_t s = 0; s < centres.size(); ++s) {
      cv::circle(overlay, c.world_to_pixel(centres[s].head<2>()),
                 std::max(1, static_cast<int>(robot.spheres()[s].radius_m * c.pixels_per_metre())),
                 cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    }
  }
  cv::addWeighted(overlay, 0.35, c.image, 0.65, 0.0, c.image);
  // The path: the base for a mobile base, else the last sphere (the tip of an arm; a point
  // robot's only sphere) — joint angles are not positions.
  const bool mobile = robot.base_type() == robot::BaseType::kPlanarSE2;
  const bool many = robot.spheres().size() > 1;
  auto path_point = [&](const VecX& q) -> Vec2 {
    if (mobile || robot.spheres().empty()) return q.head<2>();
    robot.sphere_centres(q, &centres);
    return centres.back().head<2>();
  };
  // Snapshots of the robot: an arm's links (planar arm) or its spheres, start green → goal red.
  const std::vector<int> snaps = snapshot_states(t, many ? 5 : 2);
  const auto* arm = dynamic_cast<const robot::PlanarArm*>(&robot);
  for (size_t i = 0; many && i < snaps.size(); ++i) {
    const double f = snaps.size() == 1 ? 0.0 : static_cast<double>(i) / (snaps.size() - 1);
    const bool end = i == 0 || i + 1 == snaps.size();
    const VecX q = t.q(snaps[i]);
    if (arm != nullptr) {
      std::vector<cv::Point> pts = {c.world_to_pixel(arm->params().base_xy_m)};
      for (const auto& pose : arm->link_poses(q))
        pts.push_back(c.world_to_pixel(pose.translation().head<2>()));
      cv::polylines(c.image, pts, false, plan_colour(f), end ? 4 : 2, cv::LINE_AA);
      for (const auto& p : pts) cv::circle(c.image, p, end ? 4 : 3, cv::Scalar(40, 40, 40), -1);
    } else {
      robot.sphere_centres(q, &centres);
      for (size_t s = 0; s < centres.size(); ++s)
        cv::circle(
            c.image, c.world_to_pixel(centres[s].head<2>()),
            std::max(1, static_cast<int>(robot.spheres()[s].radius_m * c.pixels_per_metre())),
            plan_colour(f), end ? 2 : 1, cv::LINE_AA);
    }
  }
  VecX q;
  cv::Point prev;
  const int steps = 10 * (t.size() - 1);
  for (int i = 0; i <= steps; ++i) {
    t.at(t.t0_s + t.duration_s() * i / steps, &q);
    const cv::Point p = c.world_to_pixel(path_point(q));
    if (i > 0) cv::line(c.image, prev, p, cv::Scalar(255, 0, 255), 2, cv::LINE_AA);
    prev = p;
  }
  cv::circle(c.image, c.world_to_pixel(path_point(t.q(0))), 5, plan_colour(0), -1);
  cv::circle(c.image, c.world_to_pixel(path_point(t.q(t.size() - 1))), 5, plan_colour(1), -1);
  std::vector<cv::Mat> parts = {c.image};
  if (robot.workspace_dim() == 3)
    parts.push_back(draw_side_view(io::rasterise3(scene), t, robot, c.image.cols));
  parts.push_back(
      draw_legend(c.image.cols, mobile ? "base path" : (many ? "tip path" : "path"), many));
  cv::Mat out;
  cv::vconcat(parts, out);
  io::write_png(path, out);
}

template <int D>
planning::PlanResult solve(const PlanOptions& o, const io::Scene& scene,
                           std::shared_ptr<const robot::RobotModel> robot,
                           const planning::PlanRequest& request, grid::Grid<float, 2>* floor_sdf) {
  std::shared_ptr<const distance::DistanceField<D>> field;
  if constexpr (D == 2) {
    auto f = std::make_shared<distance::GridDistanceField2>(
        distance::GridDistanceField2::from_occupancy(io::rasterise2(scene)));
    *floor_sdf = f->values();
    field = f;
  } else {
    const grid::OccupancyGrid3 occ = io::rasterise3(scene);
    field = std::make_shared<distance::GridDistanceField3>(
        distance::GridDistanceField3::from_occupancy(occ));
    if (!o.png.empty() || !o.mcap.empty())
      *floor_sdf = distance::signed_distance(grid::collapse_height_band(occ));
  }
  planning::PlannerParams params = planning::PlannerParams::preset(o.preset, robot->base_type());
  apply_config(o.config, "planner", &params);
  if (o.check_inter) params.check_inter = *o.check_inter;  // validated by the planner
  const planning::Planner<D> planner(robot, std::make_shared<distance::StaticTimedField<D>>(field),
                                     params);
  return planner.plan(request);
}

int run_plan(const PlanOptions& o) {
  // Every output is checked before the planning starts, and none is written over an input.
  check_output_folder(o.csv, "--csv");
  check_output_folder(o.png, "--png");
  check_output_folder(o.mcap, "--mcap");
  check_distinct_outputs({{"--csv", o.csv}, {"--png", o.png}, {"--mcap", o.mcap}});
  const std::vector<std::pair<std::string, std::string>> inputs = {
      {"--scene", o.scene}, {"--robot", o.robot}, {"--spheres", o.spheres}, {"--config", o.config}};
  for (const auto& [option, path] :
       {std::pair<std::string, std::string>{"--csv", o.csv}, {"--png", o.png}, {"--mcap", o.mcap}})
    check_not_input(path, option, inputs);
  const io::Scene scene = io::read_scene(o.scene);
  const std::string robot_name = o.robot.empty() ? scene.robot : o.robot;
  check(!robot_name.empty(), o.scene, "the scene names no robot; pass --robot");
  const auto robot = robot::make_robot(robot_name, o.spheres);
  planning::PlanRequest r;
  check(!o.start.empty() || scene.start, o.scene, "no start configuration; pass --start");
  check(!o.goal.empty() || scene.goal, o.scene, "no goal configuration; pass --goal");
  r.start_q = o.start.empty() ? *scene.start : parse_vector(o.start, "--start");
  r.goal_q = o.goal.empty() ? *scene.goal : parse_vector(o.goal, "--goal");
  // A given --time / --states is used or refused, never replaced by a default.
  if (o.time_s)
    check(std::isfinite(*o.time_s) && *o.time_s > 0, "--time",
          "is " + format_number(*o.time_s) + "; it must be a finite number of seconds > 0");
  if (o.states) check(*o.states >= 2, "--states", "must be >= 2 (start and goal)");
  check(o.time_s || scene.total_time_s, o.scene, "no total_time_s; pass --time");
  r.total_time_s = o.time_s ? *o.time_s : *scene.total_time_s;
  r.num_states = o.states ? *o.states : (scene.states ? *scene.states : 20);
  grid::Grid<float, 2> floor_sdf;
  const bool planar = robot->workspace_dim() == 2;
  check(!planar || scene.dimensions == 2, o.scene,
        "robot '" + robot->name() + "' is planar; it needs a 2-D scene");
  check(planar || scene.dimensions == 3, o.scene,
        "robot '" + robot->name() + "' is 3-D; it needs a 3-D scene");
  // The grids the planning holds at once, against the memory limit in total.
  {
    const uint64_t voxels = static_cast<uint64_t>(scene.geometry.count());
    const uint64_t columns = static_cast<uint64_t>(scene.geometry.size.x()) *
                             static_cast<uint64_t>(scene.geometry.size.y());
    MemoryBudget b(o.scene + ": planning on " + grid::describe(scene.geometry));
    b.add("occupancy", voxels, 1).add("signed distance field", voxels, 4);
    if (planar) {
      b.add("floor occupancy", columns, 1).add("copy of the field for the outputs", columns, 4);
    } else if (!o.png.empty() || !o.mcap.empty()) {
      b.add("floor occupancy and field", columns, 5);
      if (!o.png.empty()) b.add("occupancy for the side view", voxels, 1);
    }
    b.check();
  }
  const planning::PlanResult res =
      planar ? solve<2>(o, scene, robot, r, &floor_sdf) : solve<3>(o, scene, robot, r, &floor_sdf);
  // The CSV, the picture and the MCAP file appear together once all are written.
  io::OutputFiles files;
  if (!o.csv.empty())
    files.write(o.csv, [&](const std::string& t) { write_csv(t, res.trajectory, *robot); });
  if (!o.png.empty())
    files.write(o.png, [&](const std::string& t) {
      draw_plan(t, floor_sdf, res.trajectory, *robot, res, scene);
    });
  nlohmann::json j = {{"scene", scene.name},
                      {"robot", robot->name()},
                      {"status", planning::to_string(res.status)},
                      {"message", res.message},
                      {"collision_free", res.collision_free()},
                      {"solver", graph::to_string(res.solve.status)},
                      {"iterations", res.solve.iterations},
                      {"initial_cost", res.solve.initial_cost},
                      {"final_cost", res.solve.final_cost},
                      {"solve_ms", res.timings.ms("solve")},
                      {"total_ms", res.timings.total_ms()},
                      {"min_clearance_m", res.check.min_clearance_m},
                      {"max_velocity_ratio", res.check.max_velocity_ratio},
                      {"states", r.num_states},
                      {"total_time_s", r.total_time_s},
                      {"preset", o.preset}};
  nlohmann::json steps = nlohmann::json::array();
  for (const graph::SolveResult::Step& st : res.solve.log)
    steps.push_back({{"iteration", st.iteration},
                     {"cost", st.cost},
                     {"lambda", st.lambda},
                     {"rejected", st.rejected}});
  j["solver_log"] = steps;  // one entry per accepted LM step
  if (!o.mcap.empty())
    files.write(o.mcap, [&](const std::string& t) {
      write_plan_mcap(t, scene, *robot, res, floor_sdf, j);
    });
  files.commit();
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << scene.name << " / " << robot->name() << ": " << planning::to_string(res.status)
              << " — " << res.message << "\n"
              << "  states " << r.num_states << " over " << r.total_time_s << " s, preset "
              << o.preset << "\n  LM " << graph::to_string(res.solve.status) << " after "
              << res.solve.iterations << " iterations, cost " << res.solve.initial_cost << " -> "
              << res.solve.final_cost << ", solve " << res.timings.ms("solve") << " ms (total "
              << res.timings.total_ms() << " ms)\n"
              << "  min clearance " << res.check.min_clearance_m << " m, max |velocity|/limit "
              << res.check.max_velocity_ratio << " (" << res.check.checked_states
              << " densely checked states)\n";
  }
  return res.status == planning::PlanStatus::kSolverFailed ? 1 : 0;
}

}  // namespace

Command add_plan(CLI::App& root) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* app =
      root.add_subcommand("plan", "Plan one GPMP2 trajectory on a scene and check it densely");
  app->add_option("--scene", o->scene, "scene YAML (see examples/scenes/)")->required();
  app->add_option("--robot", o->robot,
                  "hsr, point, point3, planar3 or a .urdf (default: the scene's)");
  app->add_option("--spheres", o->spheres,
                  "sphere YAML for a URDF robot: rhap's (spheres:) or cuRobo's "
                  "(collision_spheres:); rhap robot spherize fits one (docs/robots.md)");
  app->add_option("--start", o->start,
                  "start configuration, e.g. \"0.5, 0.5\" (default: the scene's); hsr: x m, "
                  "y m, θ rad, arm_lift m, arm_flex, arm_roll, wrist_flex, wrist_roll rad");
  app->add_option("--goal", o->goal,
                  "goal configuration, in the same order (default: the scene's)");
  app->add_option_function<double>(
      "--time", [o](double v) { o->time_s = v; },
      "total time in s (default: the scene's total_time_s)");
  app->add_option_function<int>(
      "--states", [o](int v) { o->states = v; },
      "support states including start and goal (default: the scene's, else 20)");
  app->add_option_function<int>(
      "--check-inter", [o](int v) { o->check_inter = v; },
      "GP-interpolated obstacle states per interval, any robot (default: the preset's)");
  app->add_option("--preset", o->preset, "planner settings: default, original, rhap, point2d")
      ->default_val("default");
  app->add_option("--config", o->config,
                  "YAML whose planner section overrides the preset (rhap config defaults planner)");
  app->add_option("--csv", o->csv, "write the support states to this CSV");
  app->add_option("--png", o->png, "draw the map, the field and the trajectory to this PNG");
  app->add_option("--mcap", o->mcap,
                  "write the scene, field, plan and robot spheres as an MCAP file for Foxglove "
                  "(docs/mcap.md)");
  app->add_flag("--json", o->json, "print the result as JSON");
  return {app, [o] { return run_plan(*o); }};
}

}  // namespace rhap::cli
