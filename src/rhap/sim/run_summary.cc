#include "rhap/sim/run_summary.h"

#include <algorithm>
#include <cmath>

#include "rhap/core/timer.h"

namespace rhap::sim {
namespace {

double finite_or_nan(double v) { return std::isfinite(v) ? v : NAN; }
double med(std::vector<double> v) { return v.empty() ? NAN : median(v); }
double minimum(const std::vector<double>& v) {
  return v.empty() ? NAN : *std::min_element(v.begin(), v.end());
}
double maximum(const std::vector<double>& v) {
  return v.empty() ? NAN : *std::max_element(v.begin(), v.end());
}
double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? NAN : s / static_cast<double>(v.size());
}

}  // namespace

nlohmann::json run_metrics_json(const EpisodeMetrics& m, bool with_timing) {
  nlohmann::json j = {{"collisions", m.collisions},
                      {"person_collisions", m.person_collisions},
                      {"robot_into_person", m.robot_into_person},
                      {"person_into_robot", m.person_into_robot},
                      {"obstacle_collisions", m.obstacle_collisions},
                      {"forced_yields", m.forced_yields},
                      {"goal_reached", m.goal_reached},
                      {"time_to_goal_s", finite_or_nan(m.time_to_goal_s)},
                      {"min_person_clearance_m", finite_or_nan(m.min_person_clearance_m)},
                      {"mean_person_distance_m", finite_or_nan(m.mean_person_distance_m)},
                      {"intimate_share", m.intimate_share},
                      {"personal_share", m.personal_share},
                      {"social_share", m.social_share},
                      {"min_obstacle_clearance_m", finite_or_nan(m.min_obstacle_clearance_m)},
                      {"path_length_m", m.path_length_m},
                      {"path_irregularity_rad_per_m", m.path_irregularity_rad_per_m},
                      {"jerk_mean_mps3", m.jerk_mean_mps3},
                      {"replans", m.replans},
                      {"recoveries", m.recoveries},
                      {"evasions", m.evasions},
                      {"stops", m.stops},
                      {"cycles", m.cycles},
                      {"budget_misses", m.budget_misses},
                      {"charged_median_ms", m.charged_median_ms}};
  if (with_timing) {
    j["cycle_median_ms"] = m.cycle_median_ms;
    j["cycle_p99_ms"] = m.cycle_p99_ms;
    j["plan_median_ms"] = m.plan_median_ms;
  }
  return j;
}

nlohmann::json RunSummary::json(bool with_timing) const {
  int collisions = 0, with_collision = 0, robot_into = 0, person_into = 0, yields = 0,
      with_yield = 0, goals = 0, replans = 0, recoveries = 0, evasions = 0, stops = 0,
      budget_misses = 0, camera_frames = 0, visible = 0, reported = 0;
  int64_t spurious = 0, missing = 0;
  std::vector<double> perception_ms, map_ms;
  std::vector<double> t_goal, clearance, mean_dist, intimate, personal, social, obstacle, path,
      irregularity, jerk, cycle_med, cycle_p99;
  for (const EpisodeMetrics& m : runs) {
    collisions += m.collisions;
    with_collision += m.collisions > 0;
    robot_into += m.robot_into_person;
    person_into += m.person_into_robot;
    yields += m.forced_yields;
    with_yield += m.forced_yields > 0;
    goals += m.goal_reached;
    if (m.goal_reached) t_goal.push_back(m.time_to_goal_s);
    if (std::isfinite(m.min_person_clearance_m)) clearance.push_back(m.min_person_clearance_m);
    if (std::isfinite(m.mean_person_distance_m)) mean_dist.push_back(m.mean_person_distance_m);
    intimate.push_back(m.intimate_share);
    personal.push_back(m.personal_share);
    social.push_back(m.social_share);
    obstacle.push_back(m.min_obstacle_clearance_m);
    path.push_back(m.path_length_m);
    irregularity.push_back(m.path_irregularity_rad_per_m);
    jerk.push_back(m.jerk_mean_mps3);
    replans += m.replans;
    recoveries += m.recoveries;
    evasions += m.evasions;
    stops += m.stops;
    budget_misses += m.budget_misses;
    cycle_med.push_back(m.cycle_median_ms);
    cycle_p99.push_back(m.cycle_p99_ms);
    camera_frames += m.camera_frames;
    visible += m.person_frames_visible;
    reported += m.person_frames_reported;
    if (m.camera_frames) perception_ms.push_back(m.perception_median_ms);
    if (m.map_frames) map_ms.push_back(m.map_median_ms);
    spurious = std::max(spurious, m.map_spurious_voxels_max);
    missing = std::max(missing, m.map_missing_voxels_max);
  }
  const int n = static_cast<int>(runs.size());
  nlohmann::json j = {
      {"scenario", scenario},
      {"method", method},
      {"sensing", sensing},
      {"runs", n},
      {"collisions", collisions},
      {"runs_with_collision", with_collision},
      {"robot_into_person", robot_into},
      {"person_into_robot", person_into},
      {"forced_yields", yields},
      {"runs_with_forced_yield", with_yield},
      {"goal_reached", goals},
      {"goal_reached_fraction", n ? static_cast<double>(goals) / n : 0.0},
      {"time_to_goal_median_s", med(t_goal)},
      {"min_person_clearance_m", minimum(clearance)},
      {"median_min_person_clearance_m", med(clearance)},
      {"mean_person_distance_m", mean(mean_dist)},
      {"intimate_share", mean(intimate)},
      {"personal_share", mean(personal)},
      {"social_share", mean(social)},
      {"min_obstacle_clearance_m", minimum(obstacle)},
      {"path_length_median_m", med(path)},
      {"path_irregularity_rad_per_m", mean(irregularity)},
      {"jerk_mean_mps3", mean(jerk)},
      {"replans", replans},
      {"recoveries", recoveries},
      {"evasions", evasions},
      {"stops", stops},
      {"budget_misses", budget_misses},
      {"camera_frames", camera_frames},
      {"visible_people_reported_fraction", visible ? static_cast<double>(reported) / visible : NAN},
      {"map_spurious_voxels_max", spurious},
      {"map_missing_voxels_max", missing}};
  if (with_timing) {
    j["cycle_median_ms"] = med(cycle_med);
    j["cycle_p99_ms"] = maximum(cycle_p99);
    j["perception_median_ms"] = med(perception_ms);
    j["map_update_median_ms"] = med(map_ms);
  }
  return j;
}

}  // namespace rhap::sim
