#include "bindings.h"
#include "keywords.h"

#include "reconstruct_settings.h"
#include "report.h"

#include <olsa/surface/float32_rounding.h>
#include <olsa/surface/scan_pipeline.h>

#include <chrono>
#include <stdexcept>

namespace py = pybind11;

namespace olsa::python {

namespace {

/// olsa_reconstruct's options from the keywords; the files, what they hold (LAS classes, vertex
/// attributes) and the printing are the tool's own.
tools::ReconstructSettings readSettings(const py::object& vertices, py::kwargs kwargs) {
  if (!vertices.is_none()) kwargs["vertices"] = vertices;
  tools::Options options;
  tools::declareReconstructOptions(options);
  parseKeywords(options, kwargs, "reconstruct",
                {"h", "ascii", "report", "svg", "plot", "quiet", "viewpoint", "classes", "normals", "no_attributes"});
  tools::ReconstructSettings s;
  std::string error;
  if (!tools::readReconstructSettings(options, s, error) || !tools::completeSettings(s, error)) throw py::value_error(error);
  return s;
}

/// What the run gives besides the arrays: the report's inputs, as the tool computes them.
struct Run {
  surface::Reconstruction result;
  evaluation::Evaluation evaluation;
  tools::ReportRun report;
};

/// The pipeline, the coordinate type the tool would write the finest mesh with, and that mesh's
/// distances as written (GIL released by the caller). A mesh the evaluation refuses leaves the
/// distance keys null, as in the tool.
void run(const std::vector<Eigen::Vector3d>& points, const tools::ReconstructSettings& s, Run& r) {
  r.result = surface::reconstruct(points, s.options);
  r.report.float64 = surface::needsFloat64(r.result, r.result.finest());
  if (!s.evaluate) return;
  const auto start = std::chrono::steady_clock::now();
  try {
    r.evaluation = tools::evaluateWritten(points, r.result.finest(), r.report.float64);
  } catch (const std::invalid_argument&) {
    return;
  }
  r.report.evaluate_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  r.report.evaluation = &r.evaluation;
}

}  // namespace

py::tuple reconstruct(const DoubleArray& points, const py::object& vertices, const py::kwargs& options) {
  requireRowsOfThree(points, "points");
  const tools::ReconstructSettings s = readSettings(vertices, options);
  Run r;
  {
    const py::gil_scoped_release unlocked;
    const std::vector<Eigen::Vector3d> finite = finitePoints(points, r.report.load_skipped);
    r.report.loaded_points = finite.size();
    try {
      run(finite, s, r);
    } catch (const std::invalid_argument& e) {
      throw py::value_error(e.what());  // raised once the GIL is back
    }
  }
  py::dict report = reportDict(tools::buildReport(s, r.result, r.report), {"input", "output", "load_ms", "save_ms"});
  const surface::Model& finest = r.result.finest();
  if (!s.options.levels.empty()) {
    py::list levels;
    for (const surface::Model& level : r.result.levels)
      levels.append(py::make_tuple(vertexArray(level.vertices), triangleArray(level.triangles)));
    report["level_meshes"] = levels;
  }
  return py::make_tuple(vertexArray(finest.vertices), triangleArray(finest.triangles), report);
}

}  // namespace olsa::python
