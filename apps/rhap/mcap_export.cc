#include "mcap_export.h"

#include <cmath>
#include <vector>

#include "rhap/io/foxglove_log.h"
#include "rhap/io/foxglove_messages.h"

namespace rhap::cli {
namespace {

namespace fg = io::foxglove;
using json = nlohmann::json;
constexpr const char* kMap = "map";

json spheres_entity(double t, const std::string& id, const robot::RobotModel& robot, const VecX& q,
                    const fg::Rgba& c) {
  json e = fg::scene_entity(t, kMap, id);
  std::vector<Vec3> centres;
  robot.sphere_centres(q, &centres);
  for (size_t s = 0; s < centres.size(); ++s)
    e["spheres"].push_back(fg::sphere(centres[s], robot.spheres()[s].radius_m, c));
  return e;
}

// Where a support state is shown: an SE(2) base's pose, else the last sphere's centre (a point
// robot's position, an arm's tip).
json support_pose(const robot::RobotModel& robot, const VecX& q) {
  if (robot.base_type() == robot::BaseType::kPlanarSE2)
    return fg::pose(Vec3(q[0], q[1], 0.0), q[2]);
  std::vector<Vec3> centres;
  robot.sphere_centres(q, &centres);
  return fg::pose(centres.empty() ? Vec3::Zero() : centres.back());
}

fg::LogLevel verdict_level(const planning::PlanResult& r) {
  if (r.collision_free()) return fg::LogLevel::kInfo;
  return r.status == planning::PlanStatus::kSolverFailed ? fg::LogLevel::kError
                                                         : fg::LogLevel::kWarning;
}

}  // namespace

void write_plan_mcap(const std::string& path, const io::Scene& scene,
                     const robot::RobotModel& robot, const planning::PlanResult& result,
                     const grid::Grid<float, 2>& floor_sdf, const nlohmann::json& report,
                     const PlanMcapParams& params) {
  io::FoxgloveLog log(path);
  const planning::Trajectory& tr = result.trajectory;
  const double t0 = std::max(0.0, tr.t0_s), t1 = t0 + tr.duration_s();
  log.publish("/log", "foxglove.Log", t0,
              fg::log(t0, verdict_level(result), "rhap.plan",
                      std::string(planning::to_string(result.status)) + ": " + result.message));
  log.publish("/scene", "foxglove.SceneUpdate", t0,
              fg::scene_update(t0, {fg::scene_solids(t0, scene, kMap)}));
  if (!floor_sdf.empty())
    log.publish("/map", "foxglove.Grid", t0, fg::grid(t0, kMap, floor_sdf, 0.0, "distance"));
  std::vector<json> poses, states;
  for (int k = 0; k < tr.size(); ++k) {
    poses.push_back(support_pose(robot, tr.q(k)));
    states.push_back(
        spheres_entity(t0, "state/" + std::to_string(k), robot, tr.q(k), {0.85, 0.85, 0.95, 0.2}));
  }
  log.publish("/plan", "foxglove.PosesInFrame", t0, fg::poses_in_frame(t0, kMap, poses));
  log.publish("/plan/spheres", "foxglove.SceneUpdate", t0, fg::scene_update(t0, states));
  const fg::Rgba moving =
      result.collision_free() ? fg::Rgba{0.25, 0.55, 0.95, 0.6} : fg::Rgba{0.95, 0.3, 0.2, 0.6};
  const int steps =
      std::max(1, static_cast<int>(std::ceil(tr.duration_s() / params.robot_period_s)));
  VecX q;
  for (int i = 0; i <= steps && tr.size() > 0; ++i) {
    const double t = t0 + tr.duration_s() * i / steps;
    tr.at(tr.t0_s + (t - t0), &q);
    log.publish("/robot", "foxglove.SceneUpdate", t,
                fg::scene_update(t, {spheres_entity(t, "robot", robot, q, moving)}));
    if (robot.base_type() == robot::BaseType::kPlanarSE2) {
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.translation() = Vec3(q[0], q[1], 0.0);
      T.linear() = Eigen::AngleAxisd(q[2], Vec3::UnitZ()).toRotationMatrix();
      log.publish("/tf", "foxglove.FrameTransforms", t,
                  fg::frame_transforms({fg::frame_transform(t, kMap, "base_link", T)}));
    }
  }
  log.publish("/log", "foxglove.Log", t1,
              fg::log(t1, verdict_level(result), "rhap.plan.report", report.dump()));
  log.close();
}

}  // namespace rhap::cli
