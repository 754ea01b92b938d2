// olsa_evaluate: how good is a mesh for a point cloud?
//
//   olsa_evaluate cloud.{pcd,ply,xyz,txt} mesh.{ply,obj,vtk,stl,off} [options]      (-h lists every option and its default)
//
// Per point, the exact 3D distance to the mesh (closest point on a triangle, kd-tree candidates):
// RMS, mean, max (one-sided Hausdorff cloud -> mesh) and 95th percentile; mesh -> cloud by sampling
// the mesh uniformly by area (plus its vertices) with the distance to the nearest cloud point; the
// symmetric Hausdorff distance; the two-sided RMS; the cloud's bounding-box diagonal and median
// nearest-neighbour spacing, every distance also in % of that diagonal; the vertical residuals in
// the projection frame (the optimizer's error: the -plane, or the cloud's least-squares plane as
// olsa_reconstruct uses it) over the points covered by the projected mesh; and validity counts (degenerate triangles, non-manifold and
// inconsistently oriented edges, boundary edges and loops, folds in the projection).
// -report writes everything as JSON, atomically. Exit status 0 on success; on any error a one-line
// message, a non-zero status and no report.

#include <olsa/evaluation/mesh_evaluation.h>
#include <olsa/io/cloud_io.h>
#include <olsa/io/mesh_io.h>

#include "command_line.h"
#include "distance_report.h"
#include "json.h"
#include "load_points.h"
#include "options.h"
#include "paths.h"

#include <pcl/PolygonMesh.h>
#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <sys/stat.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace {

using olsa::tools::Options;
using pcl::console::print_error;
using pcl::console::print_highlight;
using pcl::console::print_info;
using pcl::console::print_value;


struct Settings {
  std::string cloud, mesh, report;
  bool quiet = false, have_plane = false;
  Eigen::Vector4d plane = Eigen::Vector4d::Zero();
  olsa::evaluation::Options evaluation;
  olsa::io::LoadOptions load;  // -classes
};

bool readSettings(const Options& options, Settings& s, std::string& error) {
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
  s.have_plane = options.has("-plane");
  if (s.have_plane && options.valueOf("-plane") == "auto") {
    s.evaluation.plane = olsa::geometry::PlaneChoice::automatic();
  } else if (s.have_plane && options.valueOf("-plane") == "lsq") {
    s.evaluation.plane = olsa::geometry::PlaneChoice::leastSquares();
  } else if (s.have_plane) {
    std::vector<double> abcd;
    if (!Options::parseDoubleList(options.valueOf("-plane"), 4, abcd) || (abcd[0] == 0.0 && abcd[1] == 0.0 && abcd[2] == 0.0))
      return bad("-plane", "needs auto, lsq or four finite numbers a,b,c,d with (a,b,c) != 0");
    s.plane = Eigen::Vector4d(abcd[0], abcd[1], abcd[2], abcd[3]);
    s.evaluation.plane = olsa::geometry::PlaneChoice::fromPlane(s.plane);
  }
  s.quiet = options.has("-quiet");
  if (options.has("-report")) {
    s.report = options.valueOf("-report");
    if (s.report.empty()) {
      error = "-report needs a file name";
      return false;
    }
  }
  return olsa::tools::readClassesOption(options, s.cloud, s.load, error);
}

void declareOptions(Options& options) {
  const olsa::evaluation::Options defaults;
  options.flag("-h", "print this help and exit");
  olsa::tools::declareClassesOption(options);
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

// The mesh is in a format olsa writes and the report, if any, goes to an existing directory and overwrites no input.
bool checkPaths(const Settings& s) {
  std::string error;
  if (!olsa::io::checkMeshExtension(s.mesh, &error)) {
    print_error("%s\n", error.c_str());
    return false;
  }
  if (!s.report.empty() && !olsa::tools::isDirectory(olsa::tools::directoryOf(s.report))) {
    print_error("%s: report directory '%s' does not exist\n", s.report.c_str(), olsa::tools::directoryOf(s.report).c_str());
    return false;
  }
  if (!s.report.empty() && (olsa::tools::samePath(s.report, s.cloud) || olsa::tools::samePath(s.report, s.mesh))) {
    print_error("%s: -report must not be an input file\n", s.report.c_str());
    return false;
  }
  return true;
}

// What one run loaded and how long each stage took.
struct EvaluateRun {
  olsa::io::LoadReport load_report;
  bool cloud_has_normals = false;
  double load_cloud_ms = 0.0, load_mesh_ms = 0.0, evaluate_ms = 0.0;
};

bool loadMeshVerbosely(const Settings& s, pcl::PolygonMesh& mesh, EvaluateRun& run) {
  pcl::console::TicToc tt;
  tt.tic();
  std::string error;
  if (!olsa::io::loadMesh(s.mesh, mesh, &error)) {
    print_error("Error loading %s\n", error.c_str());
    return false;
  }
  run.load_mesh_ms = tt.toc();
  if (mesh.polygons.empty()) {
    print_error("%s: the mesh has no faces\n", s.mesh.c_str());
    return false;
  }
  if (!s.quiet) {
    print_highlight("Loading ");
    print_value("%s ", s.mesh.c_str());
    print_info("[done, ");
    print_value("%g", run.load_mesh_ms);
    print_info(" ms : ");
    print_value("%u", static_cast<unsigned>(mesh.cloud.width * mesh.cloud.height));
    print_info(" vertices, ");
    print_value("%zu", mesh.polygons.size());
    print_info(" faces]\n");
  }
  return true;
}

bool evaluateVerbosely(const std::vector<Eigen::Vector3d>& points, const pcl::PolygonMesh& mesh, const Settings& s,
                       olsa::evaluation::Evaluation& ev, EvaluateRun& run) {
  pcl::console::TicToc tt;
  tt.tic();
  try {
    ev = olsa::evaluation::evaluateMesh(points, mesh, s.evaluation);
  } catch (const std::invalid_argument& e) {
    print_error("%s: %s\n", s.mesh.c_str(), e.what());
    return false;
  }
  run.evaluate_ms = tt.toc();
  if (!s.quiet) {
    print_highlight("Evaluating ");
    print_info("[done, ");
    print_value("%g", run.evaluate_ms);
    print_info(" ms : index %.0f ms, cloud->mesh %.0f ms, mesh->cloud %.0f ms, spacing %.0f ms, vertical %.0f ms, "
               "validity %.0f ms]\n", 1e3 * ev.index_seconds, 1e3 * ev.cloud_to_mesh_seconds, 1e3 * ev.mesh_to_cloud_seconds,
               1e3 * ev.spacing_seconds, 1e3 * ev.vertical_seconds, 1e3 * ev.validity_seconds);
  }
  return true;
}

std::string planeSource(const olsa::evaluation::Evaluation& ev) {
  return ev.vertical_available ? ev.plane_name : "none";
}

std::string buildReport(const Settings& s, const olsa::evaluation::Evaluation& ev, const EvaluateRun& run) {
  using U = std::uint64_t;
  const double nan = std::nan("");
  const auto vert = [&](double x) { return ev.vertical_available ? x : nan; };
  const auto& v = ev.validity;
  olsa::tools::JsonObject json;
  json.add("cloud", s.cloud)
      .add("mesh", s.mesh)
      .add("points", static_cast<U>(ev.points))
      .add("skipped_points", static_cast<U>(run.load_report.nonfinite_skipped))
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
  olsa::tools::addDistances(json, &ev);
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
      .add("plane_source", planeSource(ev))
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

void printSummary(const Settings& s, const olsa::evaluation::Evaluation& ev, const EvaluateRun& run, double total_ms) {
  const auto& v = ev.validity;
  std::printf("olsa_evaluate: %zu points, %zu vertices, %zu triangles\n", ev.points, ev.vertices, ev.triangles);
  olsa::tools::printDistanceTable(ev);
  if (ev.normal_agreement >= 0.0)
    std::printf("  orientation: %.1f %% of the area faces like the nearest point's normal (the cloud's normals)\n",
                100.0 * ev.normal_agreement);
  if (ev.vertical_available) {
    std::printf("  vertical (%s plane, n = (%.6f, %.6f, %.6f)): SSE %.6g, RMS %.6g, max %.6g over %zu covered points, %zu not covered\n",
                planeSource(ev).c_str(), ev.plane[0] + 0.0, ev.plane[1] + 0.0, ev.plane[2] + 0.0, ev.sse_vertical,
                ev.rms_vertical, ev.max_vertical, ev.covered_points, ev.uncovered_points);
  } else {
    std::printf("  vertical: not available (the cloud defines no projection plane)\n");
  }
  std::printf("  validity: %zu degenerate triangles, %zu non-manifold edges, %zu inconsistent edges, %zu boundary edges in %zu loops, %zu folded triangles\n",
              v.degenerate_triangles, v.non_manifold_edges, v.inconsistent_edges, v.boundary_edges,
              v.boundary_loops, v.folded_triangles);
  std::printf("  time: load %.2f s, evaluate %.2f s, total %.2f s\n", (run.load_cloud_ms + run.load_mesh_ms) / 1000.0,
              run.evaluate_ms / 1000.0, total_ms / 1000.0);
  if (!s.report.empty()) std::printf("  report: %s\n", s.report.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  declareOptions(options);
  if (const int status = olsa::tools::startTool(options, argc, argv,
          "Evaluates a triangle mesh against a point cloud: exact point-to-mesh distances, mesh-to-cloud\n"
          "distances, Hausdorff distance, two-sided RMS, the cloud's median spacing (every distance also in % of\n"
          "its bounding-box diagonal), vertical residuals in the projection frame, mesh validity.",
          "cloud.{pcd,ply,las,xyz,txt,csv,pts} mesh.{ply,obj,vtk,stl,off}", "a cloud and a mesh file");
      status >= 0)
    return status;
  std::string error;
  Settings s;
  s.cloud = options.positional()[0];
  s.mesh = options.positional()[1];
  if (!readSettings(options, s, error)) {
    print_error("%s: %s\n", argv[0], error.c_str());
    return 1;
  }
  if (!checkPaths(s)) return 1;

  try {
    pcl::console::TicToc total;
    total.tic();
    // --- Load ---
    std::vector<Eigen::Vector3d> points;
    olsa::io::Attributes attributes;
    EvaluateRun run;
    if (!olsa::tools::loadPointsVerbosely(s.cloud, points, run.load_report, s.quiet, run.load_cloud_ms, &attributes, s.load))
      return 1;
    const std::vector<Eigen::Vector3d>& normals = attributes.normals;
    if (!normals.empty()) s.evaluation.point_normals = &normals;
    run.cloud_has_normals = !normals.empty();
    pcl::PolygonMesh mesh;
    if (!loadMeshVerbosely(s, mesh, run)) return 1;

    // --- Evaluate ---
    olsa::evaluation::Evaluation ev;
    if (!evaluateVerbosely(points, mesh, s, ev, run)) return 1;

    // --- Report and summary ---
    if (!s.report.empty() && !olsa::io::writeFileAtomically(s.report, buildReport(s, ev, run), &error)) {
      print_error("Error writing the report %s\n", error.c_str());
      return 1;
    }
    if (!s.quiet) printSummary(s, ev, run, total.toc());
    return 0;
  } catch (const std::exception& e) {
    print_error("%s: %s\n", argv[0], e.what());
    return 1;
  }
}
