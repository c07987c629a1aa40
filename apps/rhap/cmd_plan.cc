// rhap plan --scene SCENE.yaml --robot hsr|point|planar3|URDF [--start "…"] [--goal "…"]
//           [--time S] [--states N] [--preset …] [--csv OUT.csv] [--png OUT.png]
//           [--mcap OUT.mcap] [--json]
// One GPMP2 solve on a scene's signed distance field, then a dense collision and velocity check.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "commands.h"
#include "config_sections.h"
#include "mcap_export.h"
#include "output_path.h"
#include "parse_vector.h"
#include "rhap/core/error.h"
#include "rhap/distance/edt.h"
#include "rhap/distance/grid_field.h"
#include "rhap/grid/collapse.h"
#include "rhap/io/heatmap.h"
#include "rhap/io/scene.h"
#include "rhap/planning/planner.h"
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

void draw_plan(const std::string& path, const grid::Grid<float, 2>& floor_sdf,
               const planning::Trajectory& t, const robot::RobotModel& robot,
               const planning::PlanResult& res) {
  io::HeatmapOptions h;
  h.title = std::string("plan: ") + planning::to_string(res.status) + ", " + robot.name();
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
  VecX q;
  cv::Point prev;
  const int steps = 10 * (t.size() - 1);
  for (int i = 0; i <= steps; ++i) {
    t.at(t.t0_s + t.duration_s() * i / steps, &q);
    const cv::Point p = c.world_to_pixel(q.head<2>());
    if (i > 0) cv::line(c.image, prev, p, cv::Scalar(255, 0, 255), 2, cv::LINE_AA);
    prev = p;
  }
  cv::circle(c.image, c.world_to_pixel(t.q(0).head<2>()), 5, cv::Scalar(0, 200, 0), -1);
  cv::circle(c.image, c.world_to_pixel(t.q(t.size() - 1).head<2>()), 5, cv::Scalar(0, 0, 255), -1);
  io::write_png(path, c.image);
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
  check_output_folder(o.mcap, "--mcap");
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
  const planning::PlanResult res =
      planar ? solve<2>(o, scene, robot, r, &floor_sdf) : solve<3>(o, scene, robot, r, &floor_sdf);
  if (!o.csv.empty()) write_csv(o.csv, res.trajectory, *robot);
  if (!o.png.empty()) draw_plan(o.png, floor_sdf, res.trajectory, *robot, res);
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
  if (!o.mcap.empty()) write_plan_mcap(o.mcap, scene, *robot, res, floor_sdf, j);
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
