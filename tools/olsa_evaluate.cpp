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
#include "evaluate_report.h"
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

using olsa::tools::EvaluateRun;
using olsa::tools::Options;
using Settings = olsa::tools::EvaluateSettings;
using pcl::console::print_error;
using pcl::console::print_highlight;
using pcl::console::print_info;
using pcl::console::print_value;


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

void printSummary(const Settings& s, const olsa::evaluation::Evaluation& ev, const EvaluateRun& run, double total_ms) {
  const auto& v = ev.validity;
  std::printf("olsa_evaluate: %zu points, %zu vertices, %zu triangles\n", ev.points, ev.vertices, ev.triangles);
  olsa::tools::printDistanceTable(ev);
  if (ev.normal_agreement >= 0.0)
    std::printf("  orientation: %.1f %% of the area faces like the nearest point's normal (the cloud's normals)\n",
                100.0 * ev.normal_agreement);
  if (ev.vertical_available) {
    std::printf("  vertical (%s plane, n = (%.6f, %.6f, %.6f)): SSE %.6g, RMS %.6g, max %.6g over %zu covered points, %zu not covered\n",
                olsa::tools::evaluatePlaneSource(ev).c_str(), ev.plane[0] + 0.0, ev.plane[1] + 0.0, ev.plane[2] + 0.0, ev.sse_vertical,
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
  olsa::tools::declareEvaluateOptions(options);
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
  if (!olsa::tools::readEvaluateSettings(options, s, error)) {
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
    olsa::io::LoadReport load_report;
    if (!olsa::tools::loadPointsVerbosely(s.cloud, points, load_report, s.quiet, run.load_cloud_ms, &attributes, s.load))
      return 1;
    run.skipped_points = load_report.nonfinite_skipped;
    const std::vector<Eigen::Vector3d>& normals = attributes.normals;
    if (!normals.empty()) s.evaluation.point_normals = &normals;
    run.cloud_has_normals = !normals.empty();
    pcl::PolygonMesh mesh;
    if (!loadMeshVerbosely(s, mesh, run)) return 1;

    // --- Evaluate ---
    olsa::evaluation::Evaluation ev;
    if (!evaluateVerbosely(points, mesh, s, ev, run)) return 1;

    // --- Report and summary ---
    if (!s.report.empty() && !olsa::io::writeFileAtomically(s.report, olsa::tools::buildEvaluateReport(s, ev, run), &error)) {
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
