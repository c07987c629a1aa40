#include "rhap/io/scenario.h"

#include <yaml-cpp/yaml.h>
#include <filesystem>

#include "rhap/core/error.h"
#include "rhap/io/scene_yaml.h"
#include "rhap/io/yaml_util.h"

namespace rhap::io {
namespace {

// At most `max` points (what sim::ScenarioBounds allows), counted before any is read: reading a
// YAML list costs time quadratic in its length, so a list of 300000 (aliased) goals would not end.
std::vector<Vec2> points(const YAML::Node& list, const YamlReader& r, const std::string& key,
                         size_t max, const char* what) {
  std::vector<Vec2> out;
  if (!list || !list.IsSequence() || list.size() == 0)
    r.fail(key, "expected a non-empty list of [x, y]");
  if (list.size() > max)
    r.fail(key, std::to_string(list.size()) + " " + what + "; allowed at most " +
                    std::to_string(max) +
                    " (each planning cycle predicts every person towards every goal)");
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node item = list[i];
    if (!item.IsSequence() || item.size() != 2)
      r.fail(key + "[" + std::to_string(i) + "]", "expected [x, y]");
    YAML::Node wrap;
    wrap["p"] = item;
    out.push_back(r.child(key + "[" + std::to_string(i) + "]").fixed<2>(wrap, "p"));
  }
  return out;
}

}  // namespace

Scenario read_scenario(const std::string& path) {
  const YAML::Node root = YamlReader::load_file(path);
  const YamlReader r(path, "");
  r.check_keys(root, {"name", "scene", "boxes", "walls", "cylinders", "robot", "start", "goal",
                      "goal_kind", "timeout_s", "person_goals", "people"});
  Scenario s;
  s.file = path;
  s.name = root["name"] ? r.text(root, "name") : std::filesystem::path(path).stem().string();
  std::filesystem::path scene_path(r.text(root, "scene"));
  if (scene_path.is_relative()) scene_path = std::filesystem::path(path).parent_path() / scene_path;
  std::error_code ec;  // e.g. a name longer than the system allows
  if (!std::filesystem::exists(scene_path, ec)) {
    r.fail("scene", "file " + scene_path.string() +
                        (ec ? " cannot be looked up (" + ec.message() + ")" : " not found"));
  }
  s.scene = read_scene(scene_path.string());
  check(s.scene.dimensions == 3, path, "scene: the simulator needs a 3-D scene");
  // Extra solids: read them through a scene of the same geometry (one syntax for both files).
  if (root["boxes"] || root["walls"] || root["cylinders"]) {
    YAML::Node extra;
    extra["dimensions"] = 3;
    const auto& g = s.scene.geometry;
    extra["size"] = std::vector<int64_t>{g.size.x(), g.size.y(), g.size.z()};
    extra["voxel_size_m"] = g.voxel_size_m.x();
    extra["origin_m"] = std::vector<double>{g.origin_m.x(), g.origin_m.y(), g.origin_m.z()};
    for (const char* k : {"boxes", "walls", "cylinders"})
      if (root[k]) extra[k] = root[k];
    const Scene more = read_scene_node(extra, path);
    s.scene.boxes.insert(s.scene.boxes.end(), more.boxes.begin(), more.boxes.end());
    s.scene.walls.insert(s.scene.walls.end(), more.walls.begin(), more.walls.end());
    s.scene.cylinders.insert(s.scene.cylinders.end(), more.cylinders.begin(), more.cylinders.end());
  }
  s.name = root["name"] ? r.text(root, "name") : s.name;
  if (root["robot"]) s.robot = r.text(root, "robot");
  if (s.robot != "hsr")
    r.fail("robot", "only hsr is supported by the simulator, got '" + s.robot + "'");
  s.start_q = r.vector(root, "start", 8);
  s.goal_q = r.vector(root, "goal", 8);
  const std::string kind = root["goal_kind"] ? r.text(root, "goal_kind") : "base";
  if (kind != "base" && kind != "whole_body") r.fail("goal_kind", "must be base or whole_body");
  s.whole_body = kind == "whole_body";
  s.timeout_s = r.number_or(root, "timeout_s", 90.0);
  // A run is simulated step by step (20 Hz): an hour is the most a scenario may ask for.
  if (!(s.timeout_s > 0 && s.timeout_s <= 3600))
    r.fail("timeout_s", "is " + format_number(s.timeout_s) + "; allowed: > 0 and <= 3600 s");
  if (root["person_goals"])
    s.person_goals_m = points(root["person_goals"], r, "person_goals", 256, "goals");
  const YAML::Node people = root["people"];
  if (people) {
    if (!people.IsSequence()) r.fail("people", "expected a list");
    if (people.size() > 64)  // sim::ScenarioBounds; counted before any is read
      r.fail("people", std::to_string(people.size()) +
                           " people; allowed at most 64 (each planning cycle predicts every "
                           "person towards every goal)");
    for (size_t i = 0; i < people.size(); ++i) {
      const YamlReader c = r.child("people[" + std::to_string(i) + "]");
      const YAML::Node n = people[i];
      c.check_keys(
          n, {"start", "route", "start_delay_s", "speed_mps", "start_jitter_m", "choose_one"});
      ScenarioPerson p;
      p.start_m = c.fixed<2>(n, "start");
      p.route_m = points(n["route"], c, "route", 1024, "route points");
      if (n["start_delay_s"]) p.start_delay_s = c.fixed<2>(n, "start_delay_s");
      if (n["speed_mps"]) p.speed_mps = c.fixed<2>(n, "speed_mps");
      p.start_jitter_m = c.number_or(n, "start_jitter_m", 0.0);
      if (n["choose_one"]) {
        try {
          p.choose_one = n["choose_one"].as<bool>();
        } catch (const YAML::Exception&) {
          c.fail("choose_one", "must be true or false");
        }
      }
      if (p.start_delay_s[0] < 0 || p.start_delay_s[1] < p.start_delay_s[0])
        c.fail("start_delay_s", "must be [lo, hi] with 0 <= lo <= hi");
      if (p.speed_mps[0] <= 0 || p.speed_mps[1] < p.speed_mps[0])
        c.fail("speed_mps", "must be [lo, hi] with 0 < lo <= hi");
      if (p.start_jitter_m < 0) c.fail("start_jitter_m", "must be >= 0");
      s.people.push_back(p);
    }
  }
  return s;
}

}  // namespace rhap::io
