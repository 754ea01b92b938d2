#pragma once
// Loading a cloud for a tool: io::loadPoints (double precision) timed with TicToc, with the
// pcl-style "Loading ... [done, ...]" line unless quiet, and a one-line error otherwise.
#include <olsa/io/cloud_io.h>

#include <Eigen/Core>
#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <string>
#include <vector>

namespace olsa::tools {

/// False (after printing the error) when the file cannot be loaded; `ms` gets the time taken.
/// With `attributes`, also the points' normals, colours and intensities the file has (see
/// io::loadPointsWithAttributes).
inline bool loadPointsVerbosely(const std::string& path, std::vector<Eigen::Vector3d>& points, io::LoadReport& report,
                                bool quiet, double& ms, io::Attributes* attributes = nullptr) {
  using pcl::console::print_error;
  using pcl::console::print_highlight;
  using pcl::console::print_info;
  using pcl::console::print_value;
  pcl::console::TicToc tt;
  tt.tic();
  std::string error;
  if (!io::loadPointsWithAttributes(path, points, attributes, &report, &error)) {
    print_error("Error loading %s\n", error.c_str());
    return false;
  }
  ms = tt.toc();
  if (!quiet) {
    print_highlight("Loading ");
    print_value("%s ", path.c_str());
    print_info("[done, ");
    print_value("%g", ms);
    print_info(" ms : ");
    print_value("%zu", points.size());
    print_info(" points (%s), ", report.format.c_str());
    print_value("%zu", report.nonfinite_skipped);
    std::string with;
    if (attributes && !attributes->normals.empty()) with += ", with normals";
    if (attributes && !attributes->colors.empty()) with += ", with colours";
    if (attributes && !attributes->intensities.empty()) with += ", with intensities";
    print_info(" non-finite skipped%s]\n", with.c_str());
  }
  return true;
}

}  // namespace olsa::tools
