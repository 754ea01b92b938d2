#include "arrays.h"

#include <cstring>
#include <limits>

namespace py = pybind11;

namespace olsa::python {

static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double), "an (N, 3) float64 array is N packed Eigen::Vector3d");
static_assert(sizeof(std::array<std::int32_t, 3>) == 3 * sizeof(std::int32_t), "an (T, 3) int32 array is T packed triangles");

void requireRowsOfThree(const py::array& a, const char* what) {
  if (a.ndim() == 2 && a.shape(1) == 3) return;
  std::string shape = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(a.shape(d));
  if (a.ndim() == 1) shape += ",";
  throw py::value_error(std::string(what) + " must be an (N, 3) array, got shape " + shape + ")");
}

std::vector<Eigen::Vector3d> rows(const DoubleArray& a) {
  std::vector<Eigen::Vector3d> out(static_cast<std::size_t>(a.shape(0)));
  if (!out.empty()) std::memcpy(static_cast<void*>(out.data()), a.data(), out.size() * sizeof(Eigen::Vector3d));
  return out;
}

std::vector<Eigen::Vector3d> finitePoints(const DoubleArray& points, std::size_t& skipped) {
  const double* p = points.data();
  const auto n = static_cast<std::size_t>(points.shape(0));
  std::vector<Eigen::Vector3d> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i, p += 3) {
    const Eigen::Vector3d v(p[0], p[1], p[2]);
    if (v.allFinite()) out.push_back(v);
  }
  skipped = n - out.size();
  if (out.empty()) throw py::value_error("no finite point (" + std::to_string(skipped) + " NaN/Inf points)");
  return out;
}

std::vector<std::array<std::int32_t, 3>> triangleRows(const py::array& a) {
  const char kind = a.dtype().kind();
  if (kind != 'i' && kind != 'u') throw py::value_error("triangles must be an array of integer vertex indices");
  requireRowsOfThree(a, "triangles");
  const auto wide = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
  std::vector<std::array<std::int32_t, 3>> out(static_cast<std::size_t>(wide.shape(0)));
  const std::int64_t* v = wide.data();
  for (auto& t : out)
    for (std::int32_t& index : t) {
      const std::int64_t i = *v++;
      index = i < 0 || i > std::numeric_limits<std::int32_t>::max() ? -1 : static_cast<std::int32_t>(i);
    }
  return out;
}

py::array_t<double> vertexArray(const std::vector<Eigen::Vector3d>& vertices) {
  py::array_t<double> out({static_cast<py::ssize_t>(vertices.size()), py::ssize_t{3}});
  if (!vertices.empty()) std::memcpy(out.mutable_data(), vertices.data(), vertices.size() * sizeof(Eigen::Vector3d));
  return out;
}

py::array_t<std::int32_t> triangleArray(const std::vector<std::array<std::int32_t, 3>>& triangles) {
  py::array_t<std::int32_t> out({static_cast<py::ssize_t>(triangles.size()), py::ssize_t{3}});
  if (!triangles.empty()) std::memcpy(out.mutable_data(), triangles.data(), triangles.size() * sizeof(triangles[0]));
  return out;
}

py::dict reportDict(const std::string& json, const std::vector<std::string>& drop) {
  py::dict report = py::module_::import("json").attr("loads")(json);
  for (const std::string& key : drop)
    if (report.contains(key)) report.attr("pop")(key);
  return report;
}

}  // namespace olsa::python
