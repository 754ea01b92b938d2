// olsa_triangulate: Delaunay triangulation of a laser scan in its projection plane.
//
//   olsa_triangulate input output [-ascii] [-plane a,b,c,d] [-quiet] [-h]
//
// Loads the scan (.pcd, .ply, .xyz/.txt), fits its least-squares plane (or uses -plane), projects
// the points to 2D sites, builds the Delaunay triangulation with olsa's exact core, lifts every
// vertex back to the first input point at its site, and writes a mesh whose triangles are
// counter-clockwise seen from +n (the plane normal). Exit status 0 on success, 1 on any error.

#include <olsa/io/cloud_io.h>
#include <olsa/io/mesh_io.h>
#include <olsa/geometry/projection.h>
#include <olsa/surface/float32_rounding.h>
#include <olsa/triangulation/triangulation.h>

#include "command_line.h"
#include "load_points.h"
#include "options.h"
#include "output_transaction.h"

#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using pcl::console::print_error;
using pcl::console::print_highlight;
using pcl::console::print_info;
using pcl::console::print_value;

/// The Delaunay mesh on the input points themselves: vertex v becomes the first input point at
/// its site (the same as the frame's lift of it up to rounding); false if a vertex has none.
bool liftToInputPoints(const olsa::triangulation::Triangulation& triangulation, const olsa::triangulation::BuildReport& build,
                       const std::vector<Eigen::Vector3d>& points, std::vector<Eigen::Vector3d>& vertices,
                       std::vector<std::array<std::int32_t, 3>>& triangles) {
  std::vector<std::int32_t> first_point(static_cast<std::size_t>(triangulation.vertexSlots()), -1);
  for (std::size_t i = 0; i < build.site_to_vertex.size(); ++i) {
    const std::int32_t v = build.site_to_vertex[i];
    if (v >= 0 && first_point[static_cast<std::size_t>(v)] < 0) first_point[static_cast<std::size_t>(v)] = static_cast<std::int32_t>(i);
  }
  std::vector<std::int32_t> mesh_id(first_point.size(), -1);
  vertices.reserve(first_point.size());
  for (std::int32_t v = 0; v < triangulation.vertexSlots(); ++v) {
    if (!triangulation.vertexAlive(v)) continue;
    const std::int32_t p = first_point[static_cast<std::size_t>(v)];
    if (p < 0) return false;
    mesh_id[static_cast<std::size_t>(v)] = static_cast<std::int32_t>(vertices.size());
    vertices.push_back(points[static_cast<std::size_t>(p)]);
  }
  triangles.reserve(static_cast<std::size_t>(triangulation.triangleCount()));
  for (std::int32_t t = 0; t < triangulation.triangleSlots(); ++t) {
    if (!triangulation.triangleAlive(t)) continue;
    std::array<std::int32_t, 3> tri{};
    for (int i = 0; i < 3; ++i) tri[static_cast<std::size_t>(i)] = mesh_id[static_cast<std::size_t>(triangulation.origin(3 * t + i))];
    triangles.push_back(tri);  // counter-clockwise in (u, v): the normal points along +n
  }
  return true;
}

/// -plane a,b,c,d and -classes; false (after printing the error) if malformed.
bool readPlaneAndClasses(const olsa::tools::Options& options, const char* tool, const std::string& input,
                         Eigen::Vector4d& plane, olsa::io::LoadOptions& load) {
  std::string error;
  if (!olsa::tools::readClassesOption(options, input, load, error)) {
    print_error("%s: %s\n", tool, error.c_str());
    return false;
  }
  if (!options.has("-plane")) return true;
  std::vector<double> abcd;
  if (!olsa::tools::Options::parseDoubleList(options.valueOf("-plane"), 4, abcd) ||
      (abcd[0] == 0.0 && abcd[1] == 0.0 && abcd[2] == 0.0)) {
    print_error("%s: -plane needs four finite numbers a,b,c,d with (a,b,c) != 0, got '%s'\n", tool,
                options.valueOf("-plane").c_str());
    return false;
  }
  plane = Eigen::Vector4d(abcd[0], abcd[1], abcd[2], abcd[3]);
  return true;
}

void declareOptions(olsa::tools::Options& options) {
  options.flag("-h", "print this help and exit");
  olsa::tools::declareClassesOption(options);
  options.flag("-ascii", "write ASCII PLY (default: binary little-endian PLY; ignored for .obj/.vtk)");
  options.value("-plane", "a,b,c,d",
                "project onto the plane a*x+b*y+c*z+d=0, normal (a,b,c) (default: least-squares plane)");
  options.flag("-quiet", "print nothing but errors (default: print every stage and a summary)");
}

/// The points' 2D sites in the given plane's frame, or the least-squares plane's; false (after
/// printing the error) if no frame fits.
bool projectVerbosely(const std::string& input, const std::vector<Eigen::Vector3d>& points, const Eigen::Vector4d* plane,
                      bool quiet, olsa::geometry::ProjectionFrame& frame, olsa::geometry::SubDomain& projected) {
  pcl::console::TicToc tt;
  tt.tic();
  try {
    frame = plane ? olsa::geometry::frameFromPlane(*plane, points) : olsa::geometry::fitLeastSquaresPlane(points);
    projected = olsa::geometry::toSites(points, frame);
  } catch (const std::invalid_argument& e) {
    print_error("%s: cannot fit a projection plane: %s\n", input.c_str(), e.what());
    return false;
  }
  if (!quiet) {
    print_highlight("Projecting ");
    print_info("onto %s plane, n = (", plane ? "the given" : "the least-squares");
    print_value("%.6f, %.6f, %.6f", frame.n.x(), frame.n.y(), frame.n.z());
    print_info(") [done, ");
    print_value("%g", tt.toc());
    print_info(" ms]\n");
  }
  return true;
}

/// The Delaunay triangulation of the sites; false (after printing the error) if there is none.
bool triangulateVerbosely(const std::string& input, const olsa::geometry::SubDomain& projected, bool quiet,
                          olsa::triangulation::Triangulation& triangulation, olsa::triangulation::BuildReport& build_report) {
  pcl::console::TicToc tt;
  tt.tic();
  try {
    triangulation = olsa::triangulation::Triangulation::build(projected.sites, &build_report);
  } catch (const std::invalid_argument& e) {
    print_error("%s: cannot triangulate: %s\n", input.c_str(), e.what());
    return false;
  }
  if (!quiet) {
    print_highlight("Triangulating ");
    print_info("[done, ");
    print_value("%g", tt.toc());
    print_info(" ms : ");
    print_value("%zu", build_report.duplicate_sites);
    print_info(" duplicates merged, ");
    print_value("%d", triangulation.vertexCount());
    print_info(" vertices, ");
    print_value("%d", triangulation.triangleCount());
    print_info(" triangles]\n");
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  olsa::tools::Options options;
  declareOptions(options);
  if (const int status = olsa::tools::startTool(options, argc, argv,
          "Delaunay triangulation of a scan in its projection plane.",
          "input.{pcd,ply,las,xyz,txt,csv,pts} output.{ply,obj,vtk}", "an input and an output file");
      status >= 0)
    return status;
  std::string error;
  const std::string input = options.positional()[0];
  const std::string output = options.positional()[1];
  const bool quiet = options.has("-quiet");
  const bool binary = !options.has("-ascii");
  Eigen::Vector4d plane = Eigen::Vector4d::Zero();
  olsa::io::LoadOptions load;
  if (!readPlaneAndClasses(options, argv[0], input, plane, load)) return 1;
  const std::string out_ext = olsa::io::extensionOf(output);
  if (out_ext != ".ply" && out_ext != ".obj" && out_ext != ".vtk") {
    print_error("%s: unsupported output extension '%s' (expected .ply, .obj or .vtk)\n", output.c_str(),
                out_ext.c_str());
    return 1;
  }
  // Fail before the work if the output directory does not exist.
  olsa::tools::OutputTransaction files;
  if (!files.plan("output", output, error)) {
    print_error("%s\n", error.c_str());
    return 1;
  }
  pcl::console::TicToc total, tt;
  total.tic();

  // --- Load, project, triangulate ---
  std::vector<Eigen::Vector3d> points;
  olsa::io::LoadReport load_report;
  double load_ms = 0.0;
  if (!olsa::tools::loadPointsVerbosely(input, points, load_report, quiet, load_ms, nullptr, load)) return 1;
  olsa::geometry::ProjectionFrame frame;
  olsa::geometry::SubDomain projected;
  if (!projectVerbosely(input, points, options.has("-plane") ? &plane : nullptr, quiet, frame, projected)) return 1;
  olsa::triangulation::BuildReport build_report;
  olsa::triangulation::Triangulation triangulation;
  if (!triangulateVerbosely(input, projected, quiet, triangulation, build_report)) return 1;

  // --- Mesh: vertex v -> the first input point with that site ---
  tt.tic();
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::int32_t, 3>> triangles;
  if (!liftToInputPoints(triangulation, build_report, points, vertices, triangles)) {
    print_error("%s: internal error: a vertex has no input point\n", input.c_str());
    return 1;
  }
  // float32 (PCL's convention) unless it would quantize the vertices (e.g. UTM) or break a triangle.
  const bool float64 = olsa::surface::needsFloat64(vertices, triangles, {{0, vertices.size(), frame}});
  const pcl::PolygonMesh mesh = olsa::io::makeMesh(vertices, triangles, float64);
  const double mesh_ms = tt.toc();

  // --- Save ---
  tt.tic();
  if (!files.write(output, [&](const std::string& path, std::string& e) { return olsa::io::saveMesh(path, mesh, binary, &e); },
                   error)) {
    print_error("Error saving %s\n", error.c_str());
    return 1;
  }
  files.commit();
  if (!quiet) {
    print_highlight("Saving ");
    print_value("%s ", output.c_str());
    print_info("[done, ");
    print_value("%g", tt.toc());
    print_info(" ms (mesh %g ms) : %s, %s coordinates]\n", mesh_ms,
               out_ext == ".ply" ? (binary ? "binary PLY" : "ASCII PLY") : out_ext.c_str() + 1,
               float64 ? "float64" : "float32");
    std::printf("olsa_triangulate: %zu points, %zu duplicates merged, %zu vertices, %zu triangles -> %s (%.2f s)\n",
                points.size(), build_report.duplicate_sites, vertices.size(), triangles.size(), output.c_str(),
                total.toc() / 1000.0);
  }
  return 0;
}
