#pragma once
// Loading a cloud for a tool: io::loadPoints (double precision) timed with TicToc, with the
// pcl-style "Loading ... [done, ...]" line unless quiet, and a one-line error otherwise; the
// -classes option (LAS classes to keep) every tool that loads a cloud shares.
#include "options.h"

#include <olsa/io/cloud_io.h>

#include <Eigen/Core>
#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <string>
#include <vector>

namespace olsa::tools {

/// Declares -classes.
inline void declareClassesOption(Options& options) {
  options.value("-classes", "C1,C2,...",
                "keep only the points of these LAS classes, e.g. 2,9 (ground, water); .las input only "
                "(default: every point)");
}

/// Reads -classes ("2,9": whole numbers 0-255, each once) into `load`; false with a message naming
/// the option if malformed or if `input` is not a .las file.
inline bool readClassesOption(const Options& options, const std::string& input, io::LoadOptions& load, std::string& error) {
  load.classes.clear();
  if (!options.has("-classes")) return true;
  const std::string& text = options.valueOf("-classes");
  bool seen[256] = {};
  for (std::size_t start = 0;;) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    int c = -1;
    if (!Options::parseInteger(item, c) || c < 0 || c > 255 || seen[c]) {
      error = "-classes needs distinct LAS class codes 0-255 separated by commas (e.g. 2,9), got '" + text + "'";
      return false;
    }
    seen[c] = true;
    load.classes.push_back(c);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (io::extensionOf(input) != ".las") {
    error = "-classes needs a .las input, got '" + input + "' (other formats carry no classification)";
    return false;
  }
  return true;
}

/// False (after printing the error) when the file cannot be loaded; `ms` gets the time taken.
/// With `attributes`, also the points' normals, colours and intensities the file has (see
/// io::loadPointsWithAttributes). With `load`, only the points it chooses (the -classes option).
inline bool loadPointsVerbosely(const std::string& path, std::vector<Eigen::Vector3d>& points, io::LoadReport& report,
                                bool quiet, double& ms, io::Attributes* attributes = nullptr,
                                const io::LoadOptions& load = {}) {
  using pcl::console::print_error;
  using pcl::console::print_highlight;
  using pcl::console::print_info;
  using pcl::console::print_value;
  pcl::console::TicToc tt;
  tt.tic();
  std::string error;
  if (!io::loadPointsWithAttributes(path, points, attributes, load, &report, &error)) {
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
    print_info(" non-finite skipped");
    if (!load.classes.empty()) {
      print_info(", ");
      print_value("%zu", report.class_skipped);
      print_info(" of other classes skipped");
    }
    std::string with;
    if (attributes && !attributes->normals.empty()) with += ", with normals";
    if (attributes && !attributes->colors.empty()) with += ", with colours";
    if (attributes && !attributes->intensities.empty()) with += ", with intensities";
    print_info("%s]\n", with.c_str());
  }
  return true;
}

}  // namespace olsa::tools
