#include "evaluate_report.h"

#include "distance_report.h"
#include "json.h"
#include "load_points.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace olsa::tools {

void declareEvaluateOptions(Options& options) {
  const olsa::evaluation::Options defaults;
  options.flag("-h", "print this help and exit");
  declareClassesOption(options);
  options.value("-plane", "auto|lsq|a,b,c,d",
                "projection plane for the vertical residuals and folds: auto, chosen from the cloud as "
                "olsa_reconstruct chooses it; lsq, the cloud's least-squares plane; or a*x+b*y+c*z+d=0 (default: auto)");
  options.value("-samples", "N",
                "mesh -> cloud: N points sampled uniformly by area, plus the mesh vertices (default: one per "
                "cloud point, at least " + std::to_string(olsa::evaluation::defaultSamples(0)) + "; 0: vertices only)");
  options.value("-seed", "S", "seed of the area sampling (default " + std::to_string(defaults.seed) + ")");
  options.value("-report", "file.json", "write the statistics as JSON, atomically (default: no report)");
  options.flag("-quiet", "print nothing but errors (default: print every stage and a summary)");
}

bool readEvaluateSettings(const Options& options, EvaluateSettings& s, std::string& error) {
  auto bad = [&](const std::string& name, const std::string& what) {
    error = name + " " + what + ", got '" + options.valueOf(name) + "'";
    return false;
  };
  if (options.has("-samples")) {
    if (!Options::parseInteger(options.valueOf("-samples"), s.evaluation.samples) || s.evaluation.samples < 0)
      return bad("-samples", "needs an integer >= 0");
  }
  if (options.has("-seed")) {
    if (!Options::parseInteger(options.valueOf("-seed"), s.evaluation.seed)) return bad("-seed", "needs an unsigned 64-bit integer");
  }
  const bool have_plane = options.has("-plane");
  if (have_plane && options.valueOf("-plane") == "auto") {
    s.evaluation.plane = olsa::geometry::PlaneChoice::automatic();
  } else if (have_plane && options.valueOf("-plane") == "lsq") {
    s.evaluation.plane = olsa::geometry::PlaneChoice::leastSquares();
  } else if (have_plane) {
    std::vector<double> abcd;
    if (!Options::parseDoubleList(options.valueOf("-plane"), 4, abcd) || (abcd[0] == 0.0 && abcd[1] == 0.0 && abcd[2] == 0.0))
      return bad("-plane", "needs auto, lsq or four finite numbers a,b,c,d with (a,b,c) != 0");
    s.evaluation.plane = olsa::geometry::PlaneChoice::fromPlane(Eigen::Vector4d(abcd[0], abcd[1], abcd[2], abcd[3]));
  }
  s.quiet = options.has("-quiet");
  if (options.has("-report")) {
    s.report = options.valueOf("-report");
    if (s.report.empty()) {
      error = "-report needs a file name";
      return false;
    }
  }
  return readClassesOption(options, s.cloud, s.load, error);
}

std::string evaluatePlaneSource(const olsa::evaluation::Evaluation& ev) {
  return ev.vertical_available ? ev.plane_name : "none";
}

std::string buildEvaluateReport(const EvaluateSettings& s, const olsa::evaluation::Evaluation& ev, const EvaluateRun& run) {
  using U = std::uint64_t;
  const double nan = std::nan("");
  const auto vert = [&](double x) { return ev.vertical_available ? x : nan; };
  const auto& v = ev.validity;
  JsonObject json;
  json.add("cloud", s.cloud)
      .add("mesh", s.mesh)
      .add("points", static_cast<U>(ev.points))
      .add("skipped_points", static_cast<U>(run.skipped_points))
      .add("vertices", static_cast<U>(ev.vertices))
      .add("triangles", static_cast<U>(ev.triangles))
      .add("cloud_diagonal", ev.diagonal)
      .add("rms_3d", ev.cloud_to_mesh.rms)
      .add("mean_3d", ev.cloud_to_mesh.mean)
      .add("max_3d", ev.cloud_to_mesh.max)
      .add("p95_3d", ev.cloud_to_mesh.p95)
      .add("mesh_to_cloud_rms", ev.mesh_to_cloud.rms)
      .add("mesh_to_cloud_mean", ev.mesh_to_cloud.mean)
      .add("mesh_to_cloud_max", ev.mesh_to_cloud.max)
      .add("mesh_to_cloud_p95", ev.mesh_to_cloud.p95);
  addDistances(json, &ev);
  json.add("cloud_has_normals", run.cloud_has_normals)
      .add("normal_agreement", ev.normal_agreement)
      .add("samples", ev.samples)
      .add("seed", static_cast<U>(s.evaluation.seed))
      .add("vertical_available", ev.vertical_available)
      .add("sse_vertical", vert(ev.sse_vertical))
      .add("rms_vertical", vert(ev.rms_vertical))
      .add("mean_vertical", vert(ev.mean_vertical))
      .add("max_vertical", vert(ev.max_vertical))
      .add("covered_points", static_cast<U>(ev.covered_points))
      .add("uncovered_points", static_cast<U>(ev.uncovered_points))
      .add("plane_source", evaluatePlaneSource(ev))
      .add("plane", ev.vertical_available ? std::vector<double>{ev.plane[0], ev.plane[1], ev.plane[2], ev.plane[3]}
                                          : std::vector<double>{})
      .add("degenerate_triangles", static_cast<U>(v.degenerate_triangles))
      .add("repeated_vertex_triangles", static_cast<U>(v.repeated_vertex_triangles))
      .add("edges", static_cast<U>(v.edges))
      .add("non_manifold_edges", static_cast<U>(v.non_manifold_edges))
      .add("inconsistent_edges", static_cast<U>(v.inconsistent_edges))
      .add("boundary_edges", static_cast<U>(v.boundary_edges))
      .add("boundary_loops", static_cast<U>(v.boundary_loops))
      .add("unreferenced_vertices", static_cast<U>(v.unreferenced_vertices))
      .add("folded_triangles", static_cast<U>(v.folded_triangles))
      .add("ccw_triangles", static_cast<U>(v.ccw_triangles))
      .add("cw_triangles", static_cast<U>(v.cw_triangles))
      .add("vertical_triangles", static_cast<U>(v.vertical_triangles))
      .add("index_samples", static_cast<U>(ev.index_samples))
      .add("load_cloud_ms", run.load_cloud_ms)
      .add("load_mesh_ms", run.load_mesh_ms)
      .add("index_ms", 1e3 * ev.index_seconds)
      .add("cloud_to_mesh_ms", 1e3 * ev.cloud_to_mesh_seconds)
      .add("mesh_to_cloud_ms", 1e3 * ev.mesh_to_cloud_seconds)
      .add("spacing_ms", 1e3 * ev.spacing_seconds)
      .add("vertical_ms", 1e3 * ev.vertical_seconds)
      .add("validity_ms", 1e3 * ev.validity_seconds)
      .add("evaluate_ms", run.evaluate_ms);
  return json.str();
}

}  // namespace olsa::tools
