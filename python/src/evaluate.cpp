#include "bindings.h"
#include "keywords.h"

#include "evaluate_report.h"

#include <olsa/io/mesh_io.h>

#include <chrono>
#include <stdexcept>

namespace py = pybind11;

namespace olsa::python {

py::dict evaluate(const DoubleArray& points, const py::array& vertices, const py::array& triangles, const py::kwargs& options) {
  requireRowsOfThree(points, "points");
  requireRowsOfThree(vertices, "vertices");
  tools::Options table;
  tools::declareEvaluateOptions(table);
  parseKeywords(table, options, "evaluate", {"h", "report", "quiet", "classes"});
  tools::EvaluateSettings s;
  std::string error;
  if (!tools::readEvaluateSettings(table, s, error)) throw py::value_error(error);
  // float32 vertices are a mesh stored in float32, as olsa_evaluate reads a float32 file.
  const bool float64 = vertices.dtype().kind() != 'f' || vertices.dtype().itemsize() != 4;
  const pcl::PolygonMesh mesh = io::makeMesh(rows(DoubleArray::ensure(vertices)), triangleRows(triangles), float64);
  tools::EvaluateRun run;
  evaluation::Evaluation ev;
  {
    const py::gil_scoped_release unlocked;
    const std::vector<Eigen::Vector3d> finite = finitePoints(points, run.skipped_points);
    const auto start = std::chrono::steady_clock::now();
    try {
      ev = evaluation::evaluateMesh(finite, mesh, s.evaluation);
    } catch (const std::invalid_argument& e) {
      throw py::value_error(e.what());  // raised once the GIL is back
    }
    run.evaluate_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
  return reportDict(tools::buildEvaluateReport(s, ev, run), {"cloud", "mesh", "load_cloud_ms", "load_mesh_ms"});
}

}  // namespace olsa::python
