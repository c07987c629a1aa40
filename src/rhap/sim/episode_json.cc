#include "rhap/sim/episode_json.h"

#include <cmath>
#include <limits>

#include "rhap/core/error.h"

namespace rhap::sim {
namespace {

using nlohmann::json;

// Every field of a run, listed once for both directions.
template <class V>
void visit_metrics(V& v, EpisodeMetrics& m) {
  v("collisions", m.collisions);
  v("person_collisions", m.person_collisions);
  v("robot_into_person", m.robot_into_person);
  v("person_into_robot", m.person_into_robot);
  v("obstacle_collisions", m.obstacle_collisions);
  v("forced_yields", m.forced_yields);
  v("mean_person_distance_m", m.mean_person_distance_m);
  v("intimate_share", m.intimate_share);
  v("personal_share", m.personal_share);
  v("social_share", m.social_share);
  v("path_irregularity_rad_per_m", m.path_irregularity_rad_per_m);
  v("jerk_mean_mps3", m.jerk_mean_mps3);
  v("evasions", m.evasions);
  v("min_person_clearance_m", m.min_person_clearance_m);
  v("min_obstacle_clearance_m", m.min_obstacle_clearance_m);
  v("goal_reached", m.goal_reached);
  v("time_to_goal_s", m.time_to_goal_s);
  v("path_length_m", m.path_length_m);
  v("replans", m.replans);
  v("recoveries", m.recoveries);
  v("stops", m.stops);
  v("cycles", m.cycles);
  v("budget_misses", m.budget_misses);
  v("charged_median_ms", m.charged_median_ms);
  v("cycle_median_ms", m.cycle_median_ms);
  v("cycle_p99_ms", m.cycle_p99_ms);
  v("plan_median_ms", m.plan_median_ms);
  v("camera_frames", m.camera_frames);
  v("person_frames_visible", m.person_frames_visible);
  v("person_frames_reported", m.person_frames_reported);
  v("perception_median_ms", m.perception_median_ms);
  v("map_frames", m.map_frames);
  v("map_spurious_voxels_max", m.map_spurious_voxels_max);
  v("map_missing_voxels_max", m.map_missing_voxels_max);
  v("map_median_ms", m.map_median_ms);
}

template <class V>
void visit_frame(V& v, Frame& f) {
  v("t_s", f.t_s);
  v("q", f.q);
  v("spheres", f.spheres);
  v("people", f.people);
  v("predictions_t0_s", f.predictions_t0_s);
  v("predictions_dt_s", f.predictions_dt_s);
  v("predictions", f.predictions);
  v("chosen_goals", f.chosen_goals);
  v("plan", f.plan);
  v("collision", f.collision);
  v("yielding", f.yielding);
  v("evading", f.evading);
  v("candidate", f.candidate);
  v("action", f.action);
  v("message", f.message);
}

json number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return x;
}

struct Writer {
  json& out;
  void operator()(const char* key, double& x) { out[key] = number(x); }
  template <class T>
  void operator()(const char* key, T& x) {
    out[key] = to(x);
  }
  static json to(double x) { return number(x); }
  static json to(int x) { return x; }
  static json to(int64_t x) { return x; }
  static json to(bool x) { return x; }
  static json to(const std::string& x) { return x; }
  template <class Derived>
  static json to(const Eigen::MatrixBase<Derived>& x) {
    json a = json::array();
    for (Eigen::Index i = 0; i < x.size(); ++i) a.push_back(number(x(i)));
    return a;
  }
  template <class T>
  static json to(const std::vector<T>& xs) {
    json a = json::array();
    for (const T& x : xs) a.push_back(to(x));
    return a;
  }
};

struct Reader {
  const json& in;
  std::string where;
  template <class T>
  void operator()(const char* key, T& x) {
    const std::string at = where + "." + key;
    check(in.is_object() && in.contains(key), at, "missing");
    from(in.at(key), at, x);
  }
  static void from(const json& j, const std::string& at, double& x) {
    if (j.is_number()) {
      x = j.get<double>();
    } else if (j.is_string() && j.get<std::string>() == "nan") {
      x = std::numeric_limits<double>::quiet_NaN();
    } else if (j.is_string() && j.get<std::string>() == "inf") {
      x = std::numeric_limits<double>::infinity();
    } else if (j.is_string() && j.get<std::string>() == "-inf") {
      x = -std::numeric_limits<double>::infinity();
    } else {
      throw Error(at + ": must be a number or \"nan\", \"inf\", \"-inf\", not " + j.dump());
    }
  }
  static void from(const json& j, const std::string& at, int& x) {
    check(j.is_number_integer(), at, "must be an integer, not " + j.dump());
    x = j.get<int>();
  }
  static void from(const json& j, const std::string& at, int64_t& x) {
    check(j.is_number_integer(), at, "must be an integer, not " + j.dump());
    x = j.get<int64_t>();
  }
  static void from(const json& j, const std::string& at, bool& x) {
    check(j.is_boolean(), at, "must be true or false, not " + j.dump());
    x = j.get<bool>();
  }
  static void from(const json& j, const std::string& at, std::string& x) {
    check(j.is_string(), at, "must be a string, not " + j.dump());
    x = j.get<std::string>();
  }
  template <int N>
  static void from(const json& j, const std::string& at, Vec<N>& x) {
    check(j.is_array() && j.size() == N, at, "must be a list of " + std::to_string(N) + " numbers");
    for (int i = 0; i < N; ++i) from(j[i], at, x(i));
  }
  static void from(const json& j, const std::string& at, VecX& x) {
    check(j.is_array(), at, "must be a list of numbers");
    x.resize(static_cast<Eigen::Index>(j.size()));
    for (size_t i = 0; i < j.size(); ++i) from(j[i], at, x(static_cast<Eigen::Index>(i)));
  }
  template <class T>
  static void from(const json& j, const std::string& at, std::vector<T>& xs) {
    check(j.is_array(), at, "must be a list");
    xs.resize(j.size());
    for (size_t i = 0; i < j.size(); ++i) from(j[i], at + "[" + std::to_string(i) + "]", xs[i]);
  }
};

}  // namespace

json episode_to_json(const EpisodeResult& run) {
  json j = {{"scenario", run.scenario}, {"method", run.method}, {"seed", run.seed}};
  EpisodeMetrics m = run.metrics;
  Writer metrics{j["metrics"]};
  visit_metrics(metrics, m);
  json frames = json::array();
  for (Frame f : run.frames) {
    json fj;
    Writer w{fj};
    visit_frame(w, f);
    frames.push_back(std::move(fj));
  }
  j["frames"] = std::move(frames);
  return j;
}

EpisodeResult episode_from_json(const json& j, const std::string& where) {
  EpisodeResult r;
  check(j.is_object(), where, "a run must be an object");
  Reader top{j, where};
  top("scenario", r.scenario);
  top("method", r.method);
  check(j.contains("seed") && j["seed"].is_number_unsigned(), where + ".seed",
        "must be an unsigned integer");
  r.seed = j["seed"].get<uint64_t>();
  check(j.contains("metrics") && j["metrics"].is_object(), where + ".metrics", "missing");
  Reader metrics{j["metrics"], where + ".metrics"};
  visit_metrics(metrics, r.metrics);
  check(j.contains("frames") && j["frames"].is_array(), where + ".frames", "must be a list");
  for (size_t i = 0; i < j["frames"].size(); ++i) {
    Reader fr{j["frames"][i], where + ".frames[" + std::to_string(i) + "]"};
    r.frames.emplace_back();
    visit_frame(fr, r.frames.back());
  }
  return r;
}

}  // namespace rhap::sim
