// The `rhap` Python module (docs/python.md): distance fields, planning, prediction, the ATLAS
// evaluation and simulated episodes over NumPy arrays. rhap::Error becomes rhap.Error, a
// subclass of ValueError carrying the same message.
#include "bind_util.h"

namespace rhap::python {

std::vector<Vec2> vec2_list(const py::handle& in, const std::string& where) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(in);
  check(static_cast<bool>(a), where, "must be an array of numbers");
  if (a.ndim() == 1 && a.shape(0) == 0) return {};
  check(a.ndim() == 2 && a.shape(1) == 2, where, "must have shape (N, 2) (x, y in metres)");
  std::vector<Vec2> out(static_cast<size_t>(a.shape(0)));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out[i] = Vec2(a.at(i, 0), a.at(i, 1));
  return out;
}

py::array_t<double> vec2_array(const std::vector<Vec2>& v) {
  py::array_t<double> a({static_cast<py::ssize_t>(v.size()), py::ssize_t{2}});
  auto w = a.mutable_unchecked<2>();
  for (size_t i = 0; i < v.size(); ++i) {
    w(i, 0) = v[i].x();
    w(i, 1) = v[i].y();
  }
  return a;
}

py::array_t<double> vecx_rows(const std::vector<VecX>& rows, int columns) {
  py::array_t<double> a({static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(columns)});
  auto w = a.mutable_unchecked<2>();
  for (size_t i = 0; i < rows.size(); ++i)
    for (int k = 0; k < columns; ++k) w(i, k) = rows[i][k];
  return a;
}

py::object json_to_py(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = json_to_py(it.value());
      return d;
    }
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& e : j) l.append(json_to_py(e));
      return l;
    }
    case nlohmann::json::value_t::string:
      return py::str(j.get<std::string>());
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.get<int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.get<uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(j.get<double>());
    default:
      return py::none();
  }
}

}  // namespace rhap::python

PYBIND11_MODULE(rhap, m) {
  namespace py = pybind11;
  m.doc() =
      "rhap: exact EDTs, signed and composite distance fields, GPMP2 planning, trajectory "
      "predictors, the ATLAS evaluation and simulated episodes (docs/python.md)";
  m.attr("__version__") = RHAP_VERSION;
  // rhap::Error -> rhap.Error(ValueError) with the same message.
  py::register_exception<rhap::Error>(m, "Error", PyExc_ValueError);
  rhap::python::init_distance(m);
  rhap::python::init_planning(m);
  rhap::python::init_prediction(m);
  rhap::python::init_sim(m);
}
