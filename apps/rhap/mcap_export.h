#pragma once
// `rhap plan --mcap OUT.mcap`: one solve as an MCAP file that Foxglove opens (Foxglove JSON
// schemas, io/foxglove_log.h). Topics, in frame "map", times on the trajectory's clock:
//   /scene         foxglove.SceneUpdate      the scene's boxes, cylinders and walls (t0)
//   /map           foxglove.Grid             the static floor field (signed distance, m; t0)
//   /plan          foxglove.PosesInFrame     the support states (base pose; an arm's last
//                                            sphere) (t0)
//   /plan/spheres  foxglove.SceneUpdate      the robot's spheres at every support state (t0)
//   /robot         foxglove.SceneUpdate      the robot's spheres moving along the trajectory
//   /tf            foxglove.FrameTransforms  map → base_link along the trajectory (SE(2) bases)
//   /log           foxglove.Log              the verdict at t0, the JSON report at the end
#include <nlohmann/json.hpp>
#include <string>

#include "rhap/grid/grid.h"
#include "rhap/io/scene.h"
#include "rhap/planning/planner.h"
#include "rhap/robot/robot_model.h"

namespace rhap::cli {

struct PlanMcapParams {
  double robot_period_s = 0.1;  // /robot and /tf: one message per this much trajectory time
};

// Throws rhap::Error naming the file when it cannot be written.
void write_plan_mcap(const std::string& path, const io::Scene& scene,
                     const robot::RobotModel& robot, const planning::PlanResult& result,
                     const grid::Grid<float, 2>& floor_sdf, const nlohmann::json& report,
                     const PlanMcapParams& params = {});

}  // namespace rhap::cli
