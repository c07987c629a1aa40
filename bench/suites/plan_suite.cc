#include "suites/plan_suite.h"

#include <time.h>

#include <iomanip>
#include <sstream>

#include "peers/ceres_peer.h"
#include "rhap/core/parallel.h"
#include "rhap/distance/composite.h"
#include "rhap/distance/grid_field.h"
#include "rhap/io/scene.h"
#include "rhap/planning/planner.h"
#include "rhap/robot/mobile_manipulator.h"
#include "rhap/robot/point_robot.h"
#include "suites/timing.h"

namespace rhap::bench {
namespace {

// CPU time of the calling thread, in ms.
double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

template <int D>
PlanBenchRow run_case(const std::string& problem, const std::string& settings,
                      const planning::Planner<D>& planner, const planning::PlanRequest& request,
                      const PlanBenchOptions& o) {
  if (o.progress) o.progress(problem + " N=" + std::to_string(request.num_states) + " " + settings);
  PlanBenchRow row;
  row.problem = problem;
  row.states = request.num_states;
  row.settings = settings;
  row.duration_s = request.total_time_s;
  row.min_duration_s =
      planning::minimum_duration_s(planner.robot(), request.start_q, request.goal_q);
  row.too_short = row.duration_s < row.min_duration_s;
  planning::PlanResult res;
  std::vector<double> solve_ms, check_ms, cpu_ms;
  const Timing tr = time_it(
      [&] {
        const double cpu0 = thread_cpu_ms();
        res = planner.plan(request);
        cpu_ms.push_back(thread_cpu_ms() - cpu0);
        solve_ms.push_back(res.timings.ms("build") + res.timings.ms("solve"));
        check_ms.push_back(res.timings.ms("check"));
      },
      5, o.budget_ms);
  row.rhap_ms = tr.median_ms;
  row.rhap_solve_ms = median(solve_ms);
  row.rhap_check_ms = median(check_ms);
  row.rhap_cpu_ms = median(cpu_ms);
  row.rhap_iterations = res.solve.iterations;
  row.rhap_cost = res.solve.final_cost;
  row.collision_free = res.check.collision_free;
  row.status = planning::to_string(res.status);
  row.max_velocity_ratio = res.check.max_velocity_ratio;
  // Ceres on the identical graph and straight-line start, with the same stopping rule
  // (relative cost decrease) and iteration limit; timed like rhap's plan() (build + solve).
  // Without the plugin (built without Ceres): no peer columns (NaN in the table, null in JSON).
  row.ceres_ms = row.ceres_cost = row.speedup_vs_ceres = NAN;
  row.ceres_iterations = -1;
  if (const CeresPeerSolve ceres = ceres_peer()) {
    const planning::PlannerParams& p = planner.params();
    CeresPeerSettings cs;
    cs.function_tolerance = p.lm.relative_error_tol;
    cs.gradient_tolerance = 1e-10;
    cs.parameter_tolerance = 1e-10;
    cs.max_num_iterations = p.lm.max_iterations;
    cs.initial_trust_region_radius = 1.0 / p.lm.lambda_initial;
    const planning::Trajectory init = planning::straight_line(
        request.start_q, request.goal_q, request.t0_s, request.total_time_s, request.num_states,
        planner.robot().base_type(),
        p.qc * MatX::Identity(planner.robot().dof(), planner.robot().dof()));
    CeresPeerResult peer;
    const Timing tc = time_it(
        [&] {
          const graph::FactorGraph g = planner.build_graph(request);
          peer = ceres(g, graph::Values(init.states), cs);
        },
        5, o.budget_ms);
    row.ceres_ms = tc.median_ms;
    row.ceres_iterations = peer.iterations;
    row.ceres_cost = peer.final_cost;
    row.speedup_vs_ceres = tc.median_ms / tr.median_ms;
  }
  return row;
}

}  // namespace

std::vector<PlanBenchRow> run_plan_bench(const PlanBenchOptions& o) {
  ScopedThreads one(1);  // single core, as the targets are stated
  std::vector<PlanBenchRow> rows;
  const io::Scene p2 = io::read_scene(o.scenes_dir + "/point2d_boxes.yaml");
  auto f2 = std::make_shared<distance::StaticTimedField<2>>(
      std::make_shared<distance::GridDistanceField2>(
          distance::GridDistanceField2::from_occupancy(io::rasterise2(p2))));
  auto point = std::make_shared<robot::PointRobot>(2, 0.2);
  for (int inter : {5, 0}) {
    planning::PlannerParams params = planning::PlannerParams::point2d_example();
    params.check_inter = inter;
    const planning::Planner<2> planner(point, f2, params);
    for (int n : o.quick ? std::vector<int>{20} : std::vector<int>{20, 50, 100}) {
      const planning::PlanRequest r{*p2.start, *p2.goal, {}, {}, *p2.total_time_s, n, 0.0};
      rows.push_back(
          run_case<2>("point2d_boxes", "check_inter " + std::to_string(inter), planner, r, o));
    }
  }
  const io::Scene hs = io::read_scene(o.scenes_dir + "/hsr_table_reach.yaml");
  auto field = std::make_shared<distance::GridDistanceField3>(
      distance::GridDistanceField3::from_occupancy(io::rasterise3(hs)));
  auto hsr = std::make_shared<robot::MobileManipulator>(robot::hsr());
  // Time-indexed: a person crossing the arena ahead of the robot, composited lazily.
  auto lazy = std::make_shared<distance::LazyCompositeField>(field);
  distance::Predictions pred;
  distance::PersonPrediction person;
  for (int k = 0; k < 20; ++k) person.positions_m.push_back(Vec2(0.0, -2.0 + 0.2 * k));
  pred.people.push_back(person);
  lazy->update(pred);
  const std::vector<std::pair<std::string, std::shared_ptr<const distance::TimedField3>>> fields = {
      {"hsr_table_reach static", std::make_shared<distance::StaticTimedField<3>>(field)},
      {"hsr_table_reach timed", lazy}};
  for (const auto& [name, f] : fields) {
    for (const auto& [pname, params] :
         {std::pair{"original_release", planning::PlannerParams::original_release()},
          std::pair{"rhap_hsr", planning::PlannerParams::rhap_hsr()}}) {
      const planning::Planner<3> planner(hsr, f, params);
      for (int n : o.quick ? std::vector<int>{20} : std::vector<int>{20, 40, 80, 160}) {
        // The scene's fixed duration, and the released code's 0.5 s per interval.
        for (const double t_s : {*hs.total_time_s, (n - 1) * 0.5}) {
          const planning::PlanRequest r{*hs.start, *hs.goal, {}, {}, t_s, n, 0.0};
          rows.push_back(run_case<3>(name, pname, planner, r, o));
        }
      }
    }
  }
  return rows;
}

std::string format_table(const std::vector<PlanBenchRow>& rows) {
  std::ostringstream os;
  os << std::left << std::setw(26) << "problem" << std::setw(18) << "settings" << std::right
     << std::setw(5) << "N" << std::setw(8) << "T s" << std::setw(8) << "Tmin s" << std::setw(11)
     << "rhap ms" << std::setw(9) << "cpu ms" << std::setw(10) << "solve" << std::setw(9) << "check"
     << std::setw(6) << "it" << std::setw(11) << "ceres ms" << std::setw(6) << "it" << std::setw(10)
     << "speed-up" << std::setw(13) << "rhap cost" << std::setw(13) << "ceres cost" << std::setw(7)
     << "free" << std::setw(9) << "|v|/lim"
     << "\n";
  bool any_short = false;
  for (const PlanBenchRow& r : rows) {
    os << std::left << std::setw(26) << r.problem << std::setw(18) << r.settings << std::right
       << std::setw(5) << r.states << std::fixed << std::setprecision(1) << std::setw(8)
       << r.duration_s << std::setw(7) << r.min_duration_s << (r.too_short ? "!" : " ")
       << std::setprecision(3) << std::setw(11) << r.rhap_ms << std::setw(9) << r.rhap_cpu_ms
       << std::setw(10) << r.rhap_solve_ms << std::setw(9) << r.rhap_check_ms << std::setw(6)
       << r.rhap_iterations << std::setw(11) << r.ceres_ms << std::setw(6) << r.ceres_iterations
       << std::setprecision(2) << std::setw(10) << r.speedup_vs_ceres << std::setprecision(4)
       << std::setw(13) << r.rhap_cost << std::setw(13) << r.ceres_cost << std::setw(7)
       << (r.collision_free ? "yes" : "NO") << std::setprecision(2) << std::setw(9)
       << r.max_velocity_ratio << "\n";
    any_short = any_short || r.too_short;
  }
  if (any_short)
    os << "! T is shorter than the velocity limits allow (Tmin): no plan of that duration can "
          "respect them, whatever the solver (|v|/lim > 1)\n";
  return os.str();
}

nlohmann::json to_json(const std::vector<PlanBenchRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const PlanBenchRow& r : rows) {
    out.push_back({{"problem", r.problem},
                   {"states", r.states},
                   {"settings", r.settings},
                   {"duration_s", r.duration_s},
                   {"min_duration_s", r.min_duration_s},
                   {"too_short_for_limits", r.too_short},
                   {"rhap_cpu_median_ms", r.rhap_cpu_ms},
                   {"rhap_median_ms", r.rhap_ms},
                   {"rhap_solve_median_ms", r.rhap_solve_ms},
                   {"rhap_check_median_ms", r.rhap_check_ms},
                   {"ceres_median_ms", r.ceres_ms},
                   {"rhap_iterations", r.rhap_iterations},
                   {"ceres_iterations", r.ceres_iterations},
                   {"rhap_final_cost", r.rhap_cost},
                   {"ceres_final_cost", r.ceres_cost},
                   {"collision_free", r.collision_free},
                   {"status", r.status},
                   {"max_velocity_ratio", r.max_velocity_ratio},
                   {"speedup_vs_ceres", r.speedup_vs_ceres}});
  }
  return out;
}

}  // namespace rhap::bench
