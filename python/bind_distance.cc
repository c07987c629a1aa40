// rhap.edt, rhap.signed_distance, rhap.GridField2/3 (signed fields queried with gradients) and
// rhap.CompositeField (predicted composite fields, lazy or materialised).
#include <pybind11/stl.h>

#include <cmath>

#include "bind_util.h"
#include "rhap/distance/composite.h"
#include "rhap/distance/edt.h"
#include "rhap/distance/grid_field.h"

namespace rhap::python {
namespace {

using distance::DistanceField;
using distance::GridDistanceField;
using distance::Outside;

Outside parse_outside(const std::string& s) {
  if (s == "repel") return Outside::kRepel;
  if (s == "free") return Outside::kFree;
  throw Error("outside: '" + s + "' is not one of repel, free");
}

template <int D>
py::array edt_d(const py::array& occupancy, const py::object& voxel_size, bool signed_field) {
  const grid::OccupancyGrid<D> occ =
      occupancy_from_array<D>(occupancy, voxel_size, py::none(), "rhap.edt");
  if (signed_field) {
    grid::Grid<float, D> sdf;
    {
      py::gil_scoped_release release;
      sdf = distance::signed_distance(occ);
    }
    return grid_to_array(std::move(sdf));  // float32, the library's own buffer
  }
  grid::Grid<double, D> out;
  {
    py::gil_scoped_release release;
    const grid::Grid<float, D> d2 = distance::squared_edt(occ, distance::EdtTarget::kOccupied);
    out = grid::Grid<double, D>(occ.geometry());
    for (int64_t i = 0; i < out.count(); ++i) out[i] = std::sqrt(static_cast<double>(d2[i]));
  }
  return grid_to_array(std::move(out));
}

// distance(points) of any field: (d (N,), gradient (N, D)), or (float, (D,)) for one point.
template <int D, class F>
py::tuple query(const py::handle& points, const char* where, F&& distance_at) {
  bool single = false;
  const std::vector<Vec<D>> p = points_from_array<D>(points, where, &single);
  py::array_t<double> d(static_cast<py::ssize_t>(p.size()));
  py::array_t<double> g({static_cast<py::ssize_t>(p.size()), static_cast<py::ssize_t>(D)});
  auto dw = d.template mutable_unchecked<1>();
  auto gw = g.template mutable_unchecked<2>();
  Vec<D> J;
  for (size_t i = 0; i < p.size(); ++i) {
    dw(i) = distance_at(p[i], &J);
    for (int k = 0; k < D; ++k) gw(i, k) = J[k];
  }
  if (single) return py::make_tuple(dw(0), g[py::int_(0)]);
  return py::make_tuple(d, g);
}

template <int D>
void bind_grid_field(py::module_& m, const char* base_name, const char* name) {
  using Field = GridDistanceField<D>;
  py::class_<DistanceField<D>, std::shared_ptr<DistanceField<D>>>(m, base_name,
                                                                  "A signed distance field");
  py::class_<Field, DistanceField<D>, std::shared_ptr<Field>>(
      m, name,
      "Signed distance field on a voxel grid (metres, > 0 free, < 0 inside obstacles), queried "
      "by multilinear interpolation with its analytic gradient")
      .def(py::init([](const py::array& sdf_m, const py::object& voxel_size,
                       const py::object& origin, const std::string& outside) {
             return std::make_shared<Field>(
                 float_grid_from_array<D>(sdf_m, voxel_size, origin, "GridField"),
                 parse_outside(outside));
           }),
           py::arg("sdf_m"), py::arg("voxel_size") = 1.0, py::arg("origin") = py::none(),
           py::arg("outside") = "repel",
           "From signed distances in metres at the voxel centres (array indexed [z, y, x] / "
           "[y, x]); origin: the world (x, y[, z]) of voxel 0's centre")
      .def_static(
          "from_occupancy",
          [](const py::array& occupancy, const py::object& voxel_size, const py::object& origin,
             const std::string& outside) {
            const auto occ = occupancy_from_array<D>(occupancy, voxel_size, origin, "GridField");
            py::gil_scoped_release release;
            return std::make_shared<Field>(Field::from_occupancy(occ, parse_outside(outside)));
          },
          py::arg("occupancy"), py::arg("voxel_size") = 1.0, py::arg("origin") = py::none(),
          py::arg("outside") = "repel")
      .def(
          "distance",
          [](const Field& f, const py::object& points) {
            return query<D>(points, "GridField.distance",
                            [&](const Vec<D>& p, Vec<D>* J) { return f.distance(p, J); });
          },
          py::arg("points"),
          "Signed distance and gradient at world points (N, D) or (D,): (d, grad)")
      .def_property_readonly(
          "values",
          [](py::object self) { return grid_view(self.cast<const Field&>().values(), self); },
          "the stored field (float32, read-only view of the field's own memory)")
      .def_property_readonly("ndim", [](const Field&) { return D; })
      .def_property_readonly("origin", [](const Field& f) { return Vec<D>(f.geometry().origin_m); })
      .def_property_readonly("voxel_size",
                             [](const Field& f) { return Vec<D>(f.geometry().voxel_size_m); })
      .def("in_interpolation_box",
           [](const Field& f, const Vec<D>& p) { return f.in_interpolation_box(p); });
}

distance::Predictions predictions_from(const py::list& people, double t0_s) {
  distance::Predictions p;
  p.t0_s = t0_s;
  for (size_t i = 0; i < people.size(); ++i)
    p.people.push_back(
        {vec2_list(people[i], "CompositeField: predictions[" + std::to_string(i) + "]")});
  return p;
}

// A composite field of either kind behind one Python class.
struct Composite {
  std::shared_ptr<distance::TimedField3> field;
  std::shared_ptr<distance::MaterialisedCompositeField> materialised;  // null when lazy
};

}  // namespace

void init_distance(py::module_& m) {
  m.def(
      "edt",
      [](const py::array& occupancy, const py::object& voxel_size, bool signed_field) {
        if (occupancy.ndim() == 2) return edt_d<2>(occupancy, voxel_size, signed_field);
        if (occupancy.ndim() == 3) return edt_d<3>(occupancy, voxel_size, signed_field);
        throw Error("rhap.edt: the array has rank " + std::to_string(occupancy.ndim()) +
                    "; rhap.edt takes 2-D or 3-D arrays");
      },
      py::arg("occupancy"), py::arg("voxel_size") = 1.0, py::arg("signed") = false,
      "Exact EDT of a 2-D/3-D occupancy array (non-zero = occupied). Unsigned (float64): the "
      "distance to the nearest occupied voxel centre, equal to "
      "scipy.ndimage.distance_transform_edt(occupancy == 0, sampling=voxel_size). signed=True "
      "(float32): > 0 in free space, < 0 inside obstacles. voxel_size: a scalar or one per "
      "array axis.");

  bind_grid_field<2>(m, "DistanceField2", "GridField2");
  bind_grid_field<3>(m, "DistanceField3", "GridField3");

  m.def(
      "signed_field",
      [](const py::array& occupancy, const py::object& voxel_size, const py::object& origin,
         const std::string& outside) -> py::object {
        if (occupancy.ndim() == 2)
          return py::module_::import("rhap")
              .attr("GridField2")
              .attr("from_occupancy")(occupancy, voxel_size, origin, outside);
        if (occupancy.ndim() == 3)
          return py::module_::import("rhap")
              .attr("GridField3")
              .attr("from_occupancy")(occupancy, voxel_size, origin, outside);
        throw Error("rhap.signed_field: the array has rank " + std::to_string(occupancy.ndim()) +
                    "; expected 2 or 3");
      },
      py::arg("occupancy"), py::arg("voxel_size") = 1.0, py::arg("origin") = py::none(),
      py::arg("outside") = "repel", "GridField2 or GridField3 of an occupancy array (by its rank)");

  py::class_<Composite>(m, "CompositeField",
                        "Predicted composite distance field d(p, t) = min(static, the people's "
                        "cylinders at t) (distance/composite.h)")
      .def(py::init([](std::shared_ptr<GridDistanceField<3>> static_field, const py::list& people,
                       double t0_s, double dt_s, int num_steps, double person_radius_m,
                       double person_height_m, double radius_growth_mps, double truncation_m,
                       const std::string& kind) {
             check(static_cast<bool>(static_field), "CompositeField", "static_field is None");
             distance::CompositeParams params;
             params.dt_s = dt_s;
             params.num_steps = num_steps;
             params.person.radius_m = person_radius_m;
             params.person.height_m = person_height_m;
             params.radius_growth_mps = radius_growth_mps;
             params.truncation_m = truncation_m;
             params.validate();
             distance::Predictions p = predictions_from(people, t0_s);
             Composite c;
             if (kind == "lazy") {
               c.field = std::make_shared<distance::LazyCompositeField>(static_field, params,
                                                                        std::move(p));
             } else if (kind == "materialised") {
               c.materialised =
                   std::make_shared<distance::MaterialisedCompositeField>(static_field, params);
               py::gil_scoped_release release;
               c.materialised->update(p);
               c.field = c.materialised;
             } else {
               throw Error("CompositeField: kind '" + kind + "' is not one of lazy, materialised");
             }
             return c;
           }),
           py::arg("static_field"), py::arg("predictions"), py::arg("t0_s") = 0.0,
           py::arg("dt_s") = 0.5, py::arg("num_steps") = 20, py::arg("person_radius_m") = 0.3,
           py::arg("person_height_m") = 2.0, py::arg("radius_growth_mps") = 0.0,
           py::arg("truncation_m") = 1.0, py::arg("kind") = "lazy",
           "static_field: a GridField3; predictions: one (K, 2) array per person, positions at "
           "t0_s + k·dt_s")
      .def(
          "distance",
          [](const Composite& c, const py::object& points, double t_s) {
            return query<3>(points, "CompositeField.distance",
                            [&](const Vec3& p, Vec3* J) { return c.field->distance(p, t_s, J); });
          },
          py::arg("points"), py::arg("t_s"),
          "Composite distance and gradient at world points (N, 3) at time t_s: (d, grad)")
      .def_property_readonly("materialised",
                             [](const Composite& c) { return static_cast<bool>(c.materialised); })
      .def(
          "step_values",
          [](py::object self, int k) {
            const Composite& c = self.cast<const Composite&>();
            check(static_cast<bool>(c.materialised), "CompositeField.step_values",
                  "only materialised fields store grids (kind='materialised')");
            check(k >= 0 && k < c.materialised->num_steps(), "CompositeField.step_values",
                  "k = " + std::to_string(k) + " is outside 0 … " +
                      std::to_string(c.materialised->num_steps() - 1));
            return grid_view(c.materialised->step_field(k).values(), self);
          },
          py::arg("k"), "grid of timestep k (read-only view, [z, y, x])");
}

}  // namespace rhap::python
