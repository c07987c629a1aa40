#include "replay_html.h"

#include <cmath>
#include <fstream>
#include <map>
#include <memory>

#include "replay_template.h"
#include "rhap/core/error.h"
#include "rhap/distance/edt.h"
#include "rhap/grid/collapse.h"
#include "rhap/io/output_files.h"
#include "rhap/robot/registry.h"
#include "rhap/sim/run_summary.h"

namespace rhap::cli {
namespace {

double r3(double v) { return std::isfinite(v) ? std::round(v * 1000.0) / 1000.0 : 0.0; }
nlohmann::json xy(const Vec2& p) {
  if (!p.allFinite()) return nullptr;
  return nlohmann::json::array({r3(p.x()), r3(p.y())});
}

// The scenario's floor field at 0.1 m (every other 5 cm cell), for the heatmap.
nlohmann::json floor_map(const io::Scenario& sc) {
  const grid::Grid<float, 2> sdf =
      distance::signed_distance(grid::collapse_height_band(io::rasterise3(sc.scene)));
  const auto& g = sdf.geometry();
  const int step = 2;
  const int64_t nx = (g.size.x() + step - 1) / step, ny = (g.size.y() + step - 1) / step;
  nlohmann::json m;
  m["x0"] = g.origin_m.x();
  m["y0"] = g.origin_m.y();
  m["cell"] = g.voxel_size_m.x() * step;
  m["nx"] = nx;
  m["ny"] = ny;
  std::vector<double> v;
  for (int64_t y = 0; y < ny; ++y)
    for (int64_t x = 0; x < nx; ++x) {
      const float d = sdf.at(Vec2i(x * step, y * step));
      v.push_back(std::isfinite(d) ? std::round(d * 100.0) / 100.0 : 9.99);
    }
  m["sdf"] = v;
  return m;
}

}  // namespace

nlohmann::json replay_json(const std::vector<io::Scenario>& scenarios,
                           const std::vector<sim::EpisodeResult>& runs,
                           const nlohmann::json& summary) {
  nlohmann::json j;
  j["person_radius"] = 0.3;
  j["composite_dt"] = 0.5;
  j["frame_period"] = 0.2;
  j["summary"] = summary;
  // The scenarios' robots, for the side view: sphere centres from each frame's q (a robot that
  // cannot be built is drawn from above only).
  std::map<std::string, std::shared_ptr<const robot::RobotModel>> robots;
  for (const auto& sc : scenarios) {
    j["maps"][sc.name] = floor_map(sc);
    try {
      robots[sc.name] = robot::make_robot(sc.robot);
    } catch (const std::exception&) {
      robots[sc.name] = nullptr;
    }
  }
  j["runs"] = nlohmann::json::array();
  for (const auto& r : runs) {
    nlohmann::json run;
    run["scenario"] = r.scenario;
    run["method"] = r.method;
    run["seed"] = r.seed;
    // The table's names (sim/run_summary.h), NaN as -1 for the page.
    run["metrics"] = sim::run_metrics_json(r.metrics, true);
    for (auto& [k, v] : run["metrics"].items())
      if (v.is_number_float()) v = std::isfinite(v.get<double>()) ? r3(v.get<double>()) : -1.0;
    nlohmann::json frames = nlohmann::json::array();
    const auto found = robots.find(r.scenario);
    const robot::RobotModel* robot = found == robots.end() ? nullptr : found->second.get();
    std::vector<Vec3> centres;
    for (const auto& f : r.frames) {
      nlohmann::json fj;
      fj["t"] = r3(f.t_s);
      nlohmann::json spheres = nlohmann::json::array();
      for (const Vec3& s : f.spheres) spheres.push_back({r3(s.x()), r3(s.y()), r3(s.z())});
      fj["spheres"] = spheres;
      // Side view in the robot's frame: [forward of the base, height, radius] per sphere.
      if (robot != nullptr && robot->base_type() == robot::BaseType::kPlanarSE2 &&
          f.q.size() == robot->dof() && f.q.allFinite()) {
        robot->sphere_centres(f.q, &centres);
        const Vec2 heading(std::cos(f.q[2]), std::sin(f.q[2]));
        nlohmann::json side = nlohmann::json::array();
        for (size_t k = 0; k < centres.size(); ++k)
          side.push_back({r3((centres[k].head<2>() - f.q.head<2>()).dot(heading)),
                          r3(centres[k].z()), r3(robot->spheres()[k].radius_m)});
        fj["side"] = side;
      }
      nlohmann::json people = nlohmann::json::array();
      for (const Vec2& p : f.people) people.push_back(xy(p));
      fj["people"] = people;
      fj["pred_t0"] = r3(f.predictions_t0_s);
      fj["pred_dt"] = f.predictions_dt_s;
      nlohmann::json preds = nlohmann::json::array();
      for (const auto& pr : f.predictions) {
        nlohmann::json line = nlohmann::json::array();
        for (const Vec2& p : pr) line.push_back(xy(p));
        preds.push_back(line);
      }
      fj["predictions"] = preds;
      nlohmann::json goals = nlohmann::json::array();
      for (const Vec2& g : f.chosen_goals) goals.push_back(xy(g));
      fj["goals"] = goals;
      nlohmann::json plan = nlohmann::json::array();
      for (const Vec2& p : f.plan) plan.push_back(xy(p));
      fj["plan"] = plan;
      fj["collision"] = f.collision;
      fj["yielding"] = f.yielding;
      fj["evading"] = f.evading;
      fj["candidate"] = f.candidate;
      fj["action"] = f.action;
      frames.push_back(std::move(fj));
    }
    run["frames"] = std::move(frames);
    j["runs"].push_back(std::move(run));
  }
  return j;
}

void write_replay_html(const std::string& path, const std::vector<io::Scenario>& scenarios,
                       const std::vector<sim::EpisodeResult>& runs, const nlohmann::json& summary) {
  std::string html = kReplayTemplate;
  const std::string marker = "/*RHAP_REPLAY_DATA*/null";
  const size_t at = html.find(marker);
  check(at != std::string::npos, "write_replay_html", "the viewer template has no data marker");
  std::string data = replay_json(scenarios, runs, summary).dump();
  // Keep the JSON from closing the <script> element.
  for (size_t p = data.find("</"); p != std::string::npos; p = data.find("</", p + 2))
    data.replace(p, 2, "<\\/");
  html.replace(at, marker.size(), data);
  io::write_file_atomically(path, [&](const std::string& temp) {
    std::ofstream out(temp);
    check(out.good(), path, "cannot open for writing");
    out << html;
    out.close();
    check(out.good(), path, "write failed");
  });
}

}  // namespace rhap::cli
