// rhap.plan: one GPMP2 solve on a scene (YAML path), an occupancy array or a GridField, for a
// robot by name or a URDF with its sphere YAML, checked densely; rhap.robot_names.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <optional>

#include "bind_util.h"
#include "rhap/distance/grid_field.h"
#include "rhap/io/scene.h"
#include "rhap/planning/planner.h"
#include "rhap/robot/registry.h"

namespace rhap::python {
namespace {

py::dict timings_dict(const Timings& t) {
  py::dict d;
  for (const auto& [stage, ms] : t.stages()) d[py::str(stage)] = ms;
  d["total"] = t.total_ms();
  return d;
}

template <int D>
planning::PlanResult solve(std::shared_ptr<const robot::RobotModel> robot,
                           std::shared_ptr<const distance::DistanceField<D>> field,
                           const planning::PlannerParams& params,
                           const planning::PlanRequest& request) {
  const planning::Planner<D> planner(robot, std::make_shared<distance::StaticTimedField<D>>(field),
                                     params);
  py::gil_scoped_release release;
  return planner.plan(request);
}

py::dict result_dict(const planning::PlanResult& res, const robot::RobotModel& robot) {
  const planning::Trajectory& t = res.trajectory;
  const int dof = t.dof();
  std::vector<VecX> q, v, dense;
  std::vector<double> times, dense_t;
  for (int k = 0; k < t.size(); ++k) {
    times.push_back(t.time(k));
    q.push_back(t.q(k));
    v.push_back(t.v(k));
  }
  const int steps = 10 * std::max(0, t.size() - 1);
  for (int i = 0; i <= steps && t.size() > 0; ++i) {
    const double ti = t.t0_s + (steps == 0 ? 0.0 : t.duration_s() * i / steps);
    VecX qi;
    t.at(ti, &qi);
    dense_t.push_back(ti);
    dense.push_back(qi);
  }
  py::dict check;
  check["collision_free"] = res.check.collision_free;
  check["min_clearance_m"] = res.check.min_clearance_m;
  check["first_collision_time_s"] = res.check.first_collision_time_s;
  check["max_velocity_ratio"] = res.check.max_velocity_ratio;
  check["within_velocity_limits"] = res.check.within_velocity_limits();
  check["checked_states"] = res.check.checked_states;
  py::dict solver;
  solver["status"] = graph::to_string(res.solve.status);
  solver["message"] = res.solve.message;
  solver["iterations"] = res.solve.iterations;
  solver["initial_cost"] = res.solve.initial_cost;
  solver["final_cost"] = res.solve.final_cost;
  py::dict d;
  d["status"] = planning::to_string(res.status);
  d["message"] = res.message;
  d["collision_free"] = res.collision_free();
  d["robot"] = robot.name();
  d["joint_names"] = robot.joint_names();
  d["times"] = py::array_t<double>(static_cast<py::ssize_t>(times.size()), times.data());
  d["q"] = vecx_rows(q, dof);
  d["v"] = vecx_rows(v, dof);
  d["dense_times"] = py::array_t<double>(static_cast<py::ssize_t>(dense_t.size()), dense_t.data());
  d["dense_q"] = vecx_rows(dense, dof);
  d["check"] = check;
  d["solver"] = solver;
  d["timings_ms"] = timings_dict(res.timings);
  d["brief"] = res.brief();
  return d;
}

// rhap.robot_names and rhap.Robot: joints, limits, spheres and their Jacobians.
void bind_robot(py::module_& m) {
  m.def("robot_names", &robot::robot_names, "the built-in robots rhap.plan knows by name");
  py::class_<robot::RobotModel, std::shared_ptr<robot::RobotModel>>(
      m, "Robot", "A robot model: joints, limits and body spheres (robot/robot_model.h)")
      .def(py::init([](const std::string& name, const std::string& spheres, double radius) {
             return std::const_pointer_cast<robot::RobotModel>(
                 robot::make_robot(name, spheres, radius));
           }),
           py::arg("name"), py::arg("spheres") = "", py::arg("point_radius_m") = 0.2,
           "A built-in robot by name (rhap.robot_names()) or a .urdf with its sphere YAML")
      .def_property_readonly("name", &robot::RobotModel::name)
      .def_property_readonly("dof", &robot::RobotModel::dof)
      .def_property_readonly("workspace_dim", &robot::RobotModel::workspace_dim)
      .def_property_readonly("joint_names", &robot::RobotModel::joint_names)
      .def_property_readonly("lower", [](const robot::RobotModel& r) { return r.limits().lower; })
      .def_property_readonly("upper", [](const robot::RobotModel& r) { return r.limits().upper; })
      .def_property_readonly("velocity_max",
                             [](const robot::RobotModel& r) { return r.limits().velocity_max; })
      .def_property_readonly("sphere_radii",
                             [](const robot::RobotModel& r) {
                               std::vector<double> radii;
                               for (const auto& s : r.spheres()) radii.push_back(s.radius_m);
                               return radii;
                             })
      .def(
          "sphere_centres",
          [](const robot::RobotModel& r, const VecX& q, bool jacobians) -> py::object {
            std::vector<Vec3> c;
            std::vector<robot::Mat3X> J;
            r.sphere_centres(q, &c, jacobians ? &J : nullptr);
            py::array_t<double> centres({static_cast<py::ssize_t>(c.size()), py::ssize_t{3}});
            auto w = centres.mutable_unchecked<2>();
            for (size_t s = 0; s < c.size(); ++s)
              for (int k = 0; k < 3; ++k) w(s, k) = c[s][k];
            if (!jacobians) return centres;
            py::array_t<double> jac({static_cast<py::ssize_t>(J.size()), py::ssize_t{3},
                                     static_cast<py::ssize_t>(r.dof())});
            auto jw = jac.mutable_unchecked<3>();
            for (size_t s = 0; s < J.size(); ++s)
              for (int k = 0; k < 3; ++k)
                for (int j = 0; j < r.dof(); ++j) jw(s, k, j) = J[s](k, j);
            return py::make_tuple(centres, jac);
          },
          py::arg("q"), py::arg("jacobians") = false,
          "Sphere centres in the map frame at q, (S, 3); with jacobians=True also ∂p/∂q, "
          "(S, 3, dof)");
}

// rhap.plan: one GPMP2 solve on a scene, occupancy or field, checked densely.
void bind_plan(py::module_& m) {
  m.def(
      "plan",
      [](const py::object& scene, const py::object& occupancy, const py::object& field,
         const py::object& voxel_size, const py::object& origin, const py::object& robot_arg,
         const std::string& spheres, std::optional<VecX> start, std::optional<VecX> goal,
         std::optional<double> time_s, std::optional<int> states, const std::string& preset,
         std::optional<int> check_inter, double point_radius_m) {
        const int given = !scene.is_none() + !occupancy.is_none() + !field.is_none();
        check(given == 1, "rhap.plan", "give exactly one of scene, occupancy, field");
        io::Scene sc;
        std::shared_ptr<const robot::RobotModel> robot;
        std::string robot_name;
        if (py::isinstance<robot::RobotModel>(robot_arg))
          robot = robot_arg.cast<std::shared_ptr<robot::RobotModel>>();
        else if (!robot_arg.is_none())
          robot_name = py::str(robot_arg).cast<std::string>();
        if (!scene.is_none()) {
          sc = io::read_scene(py::str(scene).cast<std::string>());
          if (robot_name.empty()) robot_name = sc.robot;
        }
        const std::string where = sc.file.empty() ? std::string("rhap.plan") : sc.file;
        if (!robot) {
          check(!robot_name.empty(), where, "no robot; pass robot=");
          robot = robot::make_robot(robot_name, spheres, point_radius_m);
        }
        planning::PlanRequest r;
        check(start || sc.start, where, "no start configuration; pass start=");
        check(goal || sc.goal, where, "no goal configuration; pass goal=");
        r.start_q = start ? *start : *sc.start;
        r.goal_q = goal ? *goal : *sc.goal;
        check(time_s || sc.total_time_s, where, "no total time; pass time_s=");
        r.total_time_s = time_s ? *time_s : *sc.total_time_s;
        r.num_states = states ? *states : (sc.states ? *sc.states : 20);
        planning::PlannerParams params =
            planning::PlannerParams::preset(preset, robot->base_type());
        if (check_inter) params.check_inter = *check_inter;
        const bool planar = robot->workspace_dim() == 2;
        planning::PlanResult res;
        if (!scene.is_none()) {
          check(!planar || sc.dimensions == 2, where,
                "robot '" + robot->name() + "' is planar; it needs a 2-D scene");
          check(planar || sc.dimensions == 3, where,
                "robot '" + robot->name() + "' is 3-D; it needs a 3-D scene");
          if (planar)
            res = solve<2>(robot,
                           std::make_shared<distance::GridDistanceField2>(
                               distance::GridDistanceField2::from_occupancy(io::rasterise2(sc))),
                           params, r);
          else
            res = solve<3>(robot,
                           std::make_shared<distance::GridDistanceField3>(
                               distance::GridDistanceField3::from_occupancy(io::rasterise3(sc))),
                           params, r);
        } else if (!occupancy.is_none()) {
          const py::array a = occupancy.cast<py::array>();
          check(a.ndim() == (planar ? 2 : 3), "rhap.plan",
                "robot '" + robot->name() + "' needs a " + (planar ? "2" : "3") +
                    "-D occupancy array; it has rank " + std::to_string(a.ndim()));
          if (planar)
            res = solve<2>(robot,
                           std::make_shared<distance::GridDistanceField2>(
                               distance::GridDistanceField2::from_occupancy(
                                   occupancy_from_array<2>(a, voxel_size, origin, "rhap.plan"))),
                           params, r);
          else
            res = solve<3>(robot,
                           std::make_shared<distance::GridDistanceField3>(
                               distance::GridDistanceField3::from_occupancy(
                                   occupancy_from_array<3>(a, voxel_size, origin, "rhap.plan"))),
                           params, r);
        } else if (planar) {
          auto f = field.cast<std::shared_ptr<distance::DistanceField2>>();
          res = solve<2>(robot, f, params, r);
        } else {
          auto f = field.cast<std::shared_ptr<distance::DistanceField3>>();
          res = solve<3>(robot, f, params, r);
        }
        return result_dict(res, *robot);
      },
      py::arg("scene") = py::none(), py::kw_only(), py::arg("occupancy") = py::none(),
      py::arg("field") = py::none(), py::arg("voxel_size") = 1.0, py::arg("origin") = py::none(),
      py::arg("robot") = py::none(), py::arg("spheres") = "", py::arg("start") = py::none(),
      py::arg("goal") = py::none(), py::arg("time_s") = py::none(), py::arg("states") = py::none(),
      py::arg("preset") = "default", py::arg("check_inter") = py::none(),
      py::arg("point_radius_m") = 0.2,
      "One GPMP2 solve, checked densely. The world: a scene YAML path, an occupancy array "
      "(rank 2 for planar robots, 3 otherwise; origin = world (x, y[, z]) of voxel 0) or a "
      "GridField. robot: a name (rhap.robot_names()), a .urdf with spheres=YAML or a rhap.Robot. "
      "Returns a "
      "dict: status, message, collision_free, times, q, v (support states), dense_times, "
      "dense_q, check, solver, timings_ms.");
}

}  // namespace

void init_planning(py::module_& m) {
  bind_robot(m);
  bind_plan(m);
}

}  // namespace rhap::python
