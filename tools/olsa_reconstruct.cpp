// olsa_reconstruct: optimal linear spline approximation of a laser scan (simulated annealing).
//
//   olsa_reconstruct input output [options]      (-h lists every option and its default)
//
// Loads the scan (.pcd, .ply, .xyz/.txt) in double precision, projects it onto its least-squares
// plane (or -plane, or -viewpoint: the PCD sensor's view direction), finds a triangulation with
// exactly -vertices vertices and heights minimizing the squared distance to the points, and writes
// the mesh (.ply binary by default, .obj, .vtk) atomically. Triangles are counter-clockwise seen
// from +n, the plane normal. -report writes the statistics as JSON (atomically, after the mesh);
// -svg draws the triangulation coloured by the error of each triangle and -plot the error per
// temperature level (both SVG, atomically, after the report). Exit status 0 only when the mesh and
// every file asked for were written; on failure none of them is left behind.

#include <olsa/annealing/options.h>
#include <olsa/io/cloud_io.h>
#include <olsa/io/mesh_io.h>
#include <olsa/io/svg.h>
#include <olsa/segmentation/height_field_check.h>
#include <olsa/surface/height_field_reconstruction.h>
#include <olsa/surface/scan_pipeline.h>
#include <olsa/segmentation/half_space_cuts.h>

#include "command_line.h"
#include "load_points.h"
#include "json.h"
#include "options.h"
#include "paths.h"
#include "progress.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/console/time.h>
#include <pcl/io/pcd_io.h>

#include <sys/stat.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace {

using pcl::console::print_error;
using pcl::console::print_highlight;
using pcl::console::print_info;
using pcl::console::print_value;
using olsa::tools::Options;

/// Why `dir` cannot hold an output file: "does not exist" or "is not a directory".
const char* directoryProblem(const std::string& dir) {
  struct stat st {};
  return ::stat(dir.c_str(), &st) == 0 ? "is not a directory" : "does not exist";
}

const char* initName(olsa::annealing::InitMode m) {
  switch (m) {
    case olsa::annealing::InitMode::Random: return "random";
    case olsa::annealing::InitMode::Greedy: return "greedy";
    case olsa::annealing::InitMode::GreedyMax: return "greedy_max";
  }
  return "?";
}

const char* splitName(olsa::surface::CutMode m) {
  switch (m) {
    case olsa::surface::CutMode::None: return "one field";
    case olsa::surface::CutMode::Given: return "given cuts";
    case olsa::surface::CutMode::Automatic: return "halfspaces";
    case olsa::surface::CutMode::Patches: return "patches";
    case olsa::surface::CutMode::Best: return "auto";
  }
  return "?";
}

const char* heightsName(olsa::annealing::HeightMode m) {
  return m == olsa::annealing::HeightMode::Data ? "data" : "lsq";
}

std::string formatSeconds(double s) {
  char buffer[32];
  if (s < 60.0) {
    std::snprintf(buffer, sizeof buffer, "%.1f s", s);
  } else {
    std::snprintf(buffer, sizeof buffer, "%d min %02d s", static_cast<int>(s / 60.0), static_cast<int>(std::fmod(s, 60.0)));
  }
  return buffer;
}

/// The parsed command line.
struct Settings {
  std::string input, output, report;
  std::string svg, plot;  // pictures (empty: none)
  bool quiet = false, binary = true, viewpoint = false, have_plane = false, force = false;
  bool estimate_normals = false;  // -estimate_normals: patches ignore the cloud's own normals
  double max_error = -1.0;  // error-bounded mode when >= 0: -vertices is ignored
  std::vector<std::int32_t> levels;  // hierarchy: one mesh per vertex count, <stem>_<V><ext>
  olsa::annealing::ErrorNorm max_error_norm = olsa::annealing::ErrorNorm::Rms;
  Eigen::Vector4d plane = Eigen::Vector4d::Zero();
  olsa::annealing::Options annealing;
  std::string cuts;  // "": one height field; "auto": automatic cutting; else a cut file
  olsa::annealing::BudgetRule budget = olsa::annealing::BudgetRule::Points;
  bool have_budget = false;
  double trim = -1.0;  // -trim: < 0 the default, 0 never, > 0 the coverage share below which a hull triangle goes
  unsigned threads = 0;
};

/// Parses and range-checks every option value; false with a message naming the option.
bool readSettings(const Options& options, Settings& s, std::string& error) {
  auto bad = [&](const std::string& name, const std::string& what) {
    error = name + " " + what + ", got '" + options.valueOf(name) + "'";
    return false;
  };
  auto& a = s.annealing;
  if (options.has("-vertices")) {
    if (!Options::parseInteger(options.valueOf("-vertices"), a.vertices) || a.vertices < 3)
      return bad("-vertices", "needs an integer >= 3");
  }
  if (options.has("-iterations")) {
    if (!Options::parseInteger(options.valueOf("-iterations"), a.iterations) || a.iterations < 0)
      return bad("-iterations", "needs an integer >= 0");
  }
  if (options.has("-seed")) {
    if (!Options::parseInteger(options.valueOf("-seed"), a.seed)) return bad("-seed", "needs an unsigned 64-bit integer");
  }
  if (options.has("-move_vertex")) {
    if (!Options::parseDouble(options.valueOf("-move_vertex"), a.move_vertex) || a.move_vertex < 0.0 || a.move_vertex > 1.0)
      return bad("-move_vertex", "needs a probability in [0, 1]");
  }
  if (options.has("-local_factor")) {
    if (!Options::parseDouble(options.valueOf("-local_factor"), a.local_factor) || a.local_factor < 0.0)
      return bad("-local_factor", "needs a number >= 0");
  }
  if (options.has("-cooling")) {
    if (!Options::parseDouble(options.valueOf("-cooling"), a.cooling) || !(a.cooling > 0.0 && a.cooling < 1.0))
      return bad("-cooling", "needs a number in (0, 1)");
  }
  if (options.has("-steps_per_temperature")) {
    if (!Options::parseInteger(options.valueOf("-steps_per_temperature"), a.steps_per_temperature) || a.steps_per_temperature < 1)
      return bad("-steps_per_temperature", "needs an integer >= 1");
  }
  if (options.has("-start_temperature_factor")) {
    if (!Options::parseDouble(options.valueOf("-start_temperature_factor"), a.start_temperature_factor) ||
        !(a.start_temperature_factor > 0.0))
      return bad("-start_temperature_factor", "needs a number > 0");
  }
  if (options.has("-refit_every")) {
    if (!Options::parseInteger(options.valueOf("-refit_every"), a.refit_every) || a.refit_every < 0)
      return bad("-refit_every", "needs an integer >= 0");
  }
  if (options.has("-init")) {
    const std::string& v = options.valueOf("-init");
    if (v == "random") a.init = olsa::annealing::InitMode::Random;
    else if (v == "greedy") a.init = olsa::annealing::InitMode::Greedy;
    else if (v == "greedy_max") a.init = olsa::annealing::InitMode::GreedyMax;
    else return bad("-init", "needs random, greedy or greedy_max");
  }
  if (options.has("-height_prior")) {
    if (!Options::parseDouble(options.valueOf("-height_prior"), a.height_prior) || !(a.height_prior >= 0.0))
      return bad("-height_prior", "needs a finite number >= 0");
  }
  s.force = options.has("-force");
  if (options.has("-max_error")) {
    if (!Options::parseDouble(options.valueOf("-max_error"), s.max_error) || !(s.max_error >= 0.0))
      return bad("-max_error", "needs a finite number >= 0");
    if (options.has("-vertices")) {
      error = "-max_error chooses the vertex count itself: do not give -vertices too";
      return false;
    }
  }
  if (options.has("-levels")) {
    // Comma-separated, strictly increasing vertex counts.
    const std::string& text = options.valueOf("-levels");
    std::size_t begin = 0;
    while (begin <= text.size()) {
      const std::size_t end = std::min(text.find(',', begin), text.size());
      std::int32_t v = 0;
      if (!Options::parseInteger(std::string_view(text).substr(begin, end - begin), v) || v < 3 ||
          (!s.levels.empty() && v <= s.levels.back()))
        return bad("-levels", "needs strictly increasing vertex counts >= 3 separated by commas");
      s.levels.push_back(v);
      begin = end + 1;
    }
    if (options.has("-vertices") || options.has("-max_error")) {
      error = "-levels sets the vertex counts itself: do not give -vertices or -max_error too";
      return false;
    }
  }
  if (options.has("-max_error_norm")) {
    const std::string& v = options.valueOf("-max_error_norm");
    if (v == "rms") s.max_error_norm = olsa::annealing::ErrorNorm::Rms;
    else if (v == "max") s.max_error_norm = olsa::annealing::ErrorNorm::Max;
    else return bad("-max_error_norm", "needs rms or max");
    if (!options.has("-max_error")) {
      error = "-max_error_norm needs -max_error";
      return false;
    }
  }
  if (options.has("-heights")) {
    const std::string& v = options.valueOf("-heights");
    if (v == "lsq") a.heights = olsa::annealing::HeightMode::LeastSquares;
    else if (v == "data") a.heights = olsa::annealing::HeightMode::Data;
    else return bad("-heights", "needs lsq or data");
  }
  s.have_plane = options.has("-plane");
  if (s.have_plane) {
    std::vector<double> abcd;
    if (!Options::parseDoubleList(options.valueOf("-plane"), 4, abcd) || (abcd[0] == 0.0 && abcd[1] == 0.0 && abcd[2] == 0.0))
      return bad("-plane", "needs four finite numbers a,b,c,d with (a,b,c) != 0");
    s.plane = Eigen::Vector4d(abcd[0], abcd[1], abcd[2], abcd[3]);
  }
  s.viewpoint = options.has("-viewpoint");
  if (s.viewpoint && s.have_plane) {
    error = "-plane and -viewpoint exclude each other";
    return false;
  }
  if (options.has("-cuts")) {
    s.cuts = options.valueOf("-cuts");
    if (s.cuts.empty() || s.cuts.front() == '-') return bad("-cuts", "needs auto, halfspaces, patches or a cut file");
    for (const char* other : {"-plane", "-viewpoint", "-svg", "-plot"})
      if (options.has(other)) {
        error = std::string("-cuts cannot be combined with ") + other + " (yet)";
        return false;
      }
  }
  if (options.has("-budget")) {
    const std::string& v = options.valueOf("-budget");
    if (v == "points") s.budget = olsa::annealing::BudgetRule::Points;
    else if (v == "area") s.budget = olsa::annealing::BudgetRule::Area;
    else return bad("-budget", "needs points or area");
    if (!options.has("-cuts")) {
      error = "-budget splits the vertices over the sub-domains of -cuts: give -cuts too";
      return false;
    }
  }
  s.estimate_normals = options.has("-estimate_normals");
  if (s.estimate_normals && s.cuts != "patches" && s.cuts != "auto") {
    error = "-estimate_normals is for -cuts patches or auto";
    return false;
  }
  if (options.has("-trim")) {
    const std::string& v = options.valueOf("-trim");
    double share = 0.0;
    if (v == "off") s.trim = 0.0;
    else if (Options::parseDouble(v, share) && share > 0.0 && share <= 1.0) s.trim = share;
    else return bad("-trim", "needs off or a coverage share in (0, 1]");
    if (!options.has("-cuts")) {
      error = "-trim trims the shells of -cuts: give -cuts too";
      return false;
    }
  }
  if (options.has("-threads")) {
    if (!Options::parseInteger(options.valueOf("-threads"), s.threads)) return bad("-threads", "needs an integer >= 0");
  }
  s.quiet = options.has("-quiet");
  s.binary = !options.has("-ascii");
  if (options.has("-report")) {
    s.report = options.valueOf("-report");
    if (s.report.empty()) {
      error = "-report needs a file name";
      return false;
    }
  }
  for (const char* name : {"-svg", "-plot"}) {
    if (!options.has(name)) continue;
    std::string& path = std::string_view(name) == "-svg" ? s.svg : s.plot;
    path = options.valueOf(name);
    if (path.empty() || path.front() == '-') {  // "-svg -quiet": the option's value is missing
      error = std::string(name) + " needs a file name, got '" + path + "'";
      return false;
    }
  }
  return true;
}

/// With -levels: writes every level but the finest as <stem>_<V><ext>, appending each path to
/// `written`, and returns the finest level's path (it takes the output's place). On a failure it
/// reports it, removes what it wrote and returns "". `describe(level, path)` prints a level's line.
template <class Level, class Describe>
std::string saveCoarseLevels(const Settings& s, const std::vector<Level>& hierarchy, std::vector<std::string>& written,
                             const Describe& describe) {
  const std::size_t dot = s.output.find_last_of('.');
  auto levelPath = [&](std::size_t level) {
    return s.output.substr(0, dot) + "_" + std::to_string(s.levels[level]) + s.output.substr(dot);
  };
  std::string error;
  for (std::size_t level = 0; level + 1 < hierarchy.size(); ++level) {
    const Level& h = hierarchy[level];
    const std::string path = levelPath(level);
    const pcl::PolygonMesh mesh = olsa::io::makeMesh(h.vertices, h.triangles, olsa::surface::needsFloat64(h.vertices));
    if (!olsa::io::saveMesh(path, mesh, s.binary, &error)) {
      print_error("Error saving %s\n", error.c_str());
      for (const std::string& w : written) std::remove(w.c_str());
      written.clear();
      return "";
    }
    written.push_back(path);
    if (!s.quiet) describe(level, path);
  }
  return levelPath(hierarchy.size() - 1);
}

/// The whole pipeline with -cuts (auto or a cut file): cut, optimize the sub-domains in parallel,
/// stitch; one mesh, a report with every shell and the stitching counts.
int runCutPipeline(Settings& s, const std::vector<Eigen::Vector3d>& points, std::vector<Eigen::Vector3d> normals,
                   const olsa::io::LoadReport& load_report, double load_ms, pcl::console::TicToc& total) {
  olsa::surface::ScanOptions options;
  options.annealing = s.annealing;
  options.budget_rule = s.budget;
  if (s.trim == 0.0) options.trim = olsa::surface::ScanOptions::Trim::Never;
  if (s.trim > 0.0) {
    options.trim = olsa::surface::ScanOptions::Trim::Always;
    options.trim_options.min_coverage = s.trim;
  }
  options.force = s.force;
  options.threads = s.threads;
  std::string cut_source = "auto";
  if (s.cuts == "auto") {
    options.cut_mode = olsa::surface::CutMode::Best;
    options.normals = std::move(normals);
  } else if (s.cuts == "halfspaces") {
    options.cut_mode = olsa::surface::CutMode::Automatic;
    cut_source = "halfspaces";
  } else if (s.cuts == "patches") {
    options.cut_mode = olsa::surface::CutMode::Patches;
    options.normals = std::move(normals);
    cut_source = options.normals.empty() ? "patches (estimated normals)" : "patches (the cloud's normals)";
  } else {
    std::ifstream in(s.cuts, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    if (!in || olsa::tools::isDirectory(s.cuts)) {
      print_error("%s: cannot read the cut file\n", s.cuts.c_str());
      return 1;
    }
    const std::string text = buffer.str();
    try {
      options.cuts = olsa::segmentation::parseCuts(text);
    } catch (const std::invalid_argument& e) {
      print_error("%s: %s\n", s.cuts.c_str(), e.what());
      return 1;
    }
    options.cut_mode = olsa::surface::CutMode::Given;
    cut_source = s.cuts;
  }
  if (!s.quiet) {
    print_highlight("Reconstructing ");
    const char* kind = options.cut_mode == olsa::surface::CutMode::Best        ? "automatic (half-space or surface-patch)"
                       : options.cut_mode == olsa::surface::CutMode::Automatic ? "automatic half-space"
                       : options.cut_mode == olsa::surface::CutMode::Patches   ? "surface-patch"
                                                                                : "the given";
    if (s.max_error >= 0.0)
      print_info("each sub-domain of %s cuts with the fewest vertices whose %s vertical error is at most %g, seed %llu\n",
                 kind, s.max_error_norm == olsa::annealing::ErrorNorm::Rms ? "RMS" : "max", s.max_error,
                 static_cast<unsigned long long>(s.annealing.seed));
    else
      print_info("%d vertices over the sub-domains of %s cuts, seed %llu\n",
                 s.levels.empty() ? s.annealing.vertices : s.levels.back(), kind,
                 static_cast<unsigned long long>(s.annealing.seed));
  }
  pcl::console::TicToc tt;
  tt.tic();
  olsa::surface::ScanResult result;
  std::vector<olsa::surface::ScanResult> hierarchy;  // with -levels: every level, coarse first
  try {
    if (!s.levels.empty()) {
      hierarchy = olsa::surface::reconstructScanLevels(points, options, s.levels);
      result = hierarchy.back();
    } else if (s.max_error >= 0.0) {
      result = olsa::surface::reconstructScanToError(points, options, s.max_error, s.max_error_norm);
    } else {
      result = olsa::surface::reconstructScan(points, options);
    }
  } catch (const std::invalid_argument& e) {
    print_error("%s: %s\n", s.input.c_str(), e.what());
    return 1;
  }
  const double reconstruct_ms = tt.toc();
  if (!s.quiet) {
    for (const auto& trial : result.trials) {
      print_highlight("Trying ");
      if (trial.failed)
        print_info("%s: refused (%s)\n", splitName(trial.mode), trial.message.c_str());
      else
        print_info("%s: %zu components, %zu boundary edges%s\n", splitName(trial.mode), trial.components,
                   trial.boundary_edges, trial.kept ? " [kept]" : "");
    }
    print_highlight("Cutting ");
    if (result.cut_mode == olsa::surface::CutMode::Patches)
      print_info("%zu surface patches from %s normals [done, ", result.shells.size(),
                 options.normals.empty() ? "estimated" : "the cloud's");
    else
      print_info("%zu cuts -> %zu sub-domains [done, ", result.cuts.size(), result.shells.size());
    print_value("%g", result.seconds_cutting * 1000.0);
    print_info(" ms]\n");
    for (std::size_t i = 0; i < result.shells.size(); ++i) {
      const auto& sh = result.shells[i];
      std::printf("  sub-domain %zu: %zu points, %d vertices, cut %d, n = (%.3f, %.3f, %.3f), folded %.1f%%, E %.4g -> %.4g, "
                  "%zu hull triangles trimmed\n", i, sh.points, sh.vertices, sh.cut, sh.normal.x() + 0.0,
                  sh.normal.y() + 0.0, sh.normal.z() + 0.0, 100.0 * sh.folded_share, sh.stats.initial_error,
                  sh.stats.final_error, sh.trimmed_triangles);
    }
    print_highlight("Optimizing ");
    print_info("[done, ");
    print_value("%g", result.seconds_optimizing * 1000.0);
    print_info(" ms : E ");
    print_value("%.6g", result.initialError());
    print_info(" -> ");
    print_value("%.6g", result.finalError());
    print_info("]\n");
    print_highlight("Stitching ");
    print_info("[done, ");
    print_value("%g", result.seconds_stitching * 1000.0);
    print_info(" ms : %zu strip + %zu gap triangles, %zu boundary edges, %zu non-manifold edges, %zu components]\n",
               result.stitch.strip_triangles, result.stitch.gap_triangles, result.stitch.boundary_edges,
               result.stitch.non_manifold_edges, result.stitch.components);
  }
  tt.tic();
  std::string error;
  // With -levels the coarser levels first, as <stem>_<V><ext>; the finest takes the output's place
  // under its own level name too. A failure removes what was written.
  std::vector<std::string> written;
  if (!hierarchy.empty()) {
    s.output = saveCoarseLevels(s, hierarchy, written, [&](std::size_t level, const std::string& path) {
      const auto& h = hierarchy[level];
      std::printf("  level %zu: %d vertices, %zu triangles, E %.6g, %zu boundary edges -> %s\n", level, s.levels[level],
                  h.triangles.size(), h.finalError(), h.stitch.boundary_edges, path.c_str());
    });
    if (s.output.empty()) return 1;
  }
  const bool float64 = olsa::surface::needsFloat64(result.vertices);
  const pcl::PolygonMesh mesh = olsa::io::makeMesh(result.vertices, result.triangles, float64);
  if (!olsa::io::saveMesh(s.output, mesh, s.binary, &error)) {
    print_error("Error saving %s\n", error.c_str());
    for (const std::string& w : written) std::remove(w.c_str());
    return 1;
  }
  const double save_ms = tt.toc();
  std::size_t n_points = 0;
  double final_max = 0.0, anneal_seconds = 0.0;
  for (const auto& sh : result.shells) {
    n_points += sh.points;
    final_max = std::max(final_max, sh.stats.final_max);
    anneal_seconds += sh.stats.anneal_seconds;
  }
  const double steps_per_second = anneal_seconds > 0.0 ? static_cast<double>(result.iterations()) / anneal_seconds : 0.0;
  const double np = static_cast<double>(std::max<std::size_t>(n_points, 1));
  if (!s.report.empty()) {
    olsa::tools::JsonObject json;
    std::string shells = "[";
    for (std::size_t i = 0; i < result.shells.size(); ++i) {
      const auto& sh = result.shells[i];
      olsa::tools::JsonObject o;
      o.add("points", static_cast<std::uint64_t>(sh.points))
          .add("vertices", sh.vertices)
          .add("triangles", static_cast<std::uint64_t>(sh.triangles))
          .add("cut", sh.cut)
          .add("normal", std::vector<double>{sh.normal.x(), sh.normal.y(), sh.normal.z()})
          .add("folded_share", sh.folded_share)
          .add("trimmed_triangles", static_cast<std::uint64_t>(sh.trimmed_triangles))
          .add("initial_error", sh.stats.initial_error)
          .add("final_error", sh.stats.final_error)
          .add("iterations", sh.stats.iterations)
          .add("accepted", sh.stats.accepted)
          .add("final_rms", sh.stats.final_rms)
          .add("final_max", sh.stats.final_max)
          .add("level_errors", sh.stats.level_errors);
      shells += (i ? ", " : "") + o.str();
    }
    shells += "]";
    std::string trials = "[";
    for (std::size_t i = 0; i < result.trials.size(); ++i) {
      const auto& t = result.trials[i];
      olsa::tools::JsonObject o;
      o.add("split", splitName(t.mode))
          .add("failed", t.failed)
          .add("message", t.message)
          .add("components", static_cast<std::uint64_t>(t.components))
          .add("boundary_edges", static_cast<std::uint64_t>(t.boundary_edges))
          .add("kept", t.kept);
      trials += (i ? ", " : "") + o.str();
    }
    trials += "]";
    std::string cuts = "[";
    for (std::size_t i = 0; i < result.cuts.size(); ++i) {
      const auto& c = result.cuts[i];
      char text[160];
      std::snprintf(text, sizeof text, "%s[%.17g, %.17g, %.17g, %.17g]", i ? ", " : "", c.normal.x(), c.normal.y(),
                    c.normal.z(), c.offset);
      cuts += text;
    }
    cuts += "]";
    json.add("input", s.input)
        .add("output", s.output)
        .add("input_points", static_cast<std::uint64_t>(points.size() + load_report.nonfinite_skipped))
        .add("skipped_points", static_cast<std::uint64_t>(load_report.nonfinite_skipped + result.skipped_points))
        .add("points", static_cast<std::uint64_t>(n_points))
        .add("vertices", static_cast<std::uint64_t>(result.vertices.size()))
        .add("triangles", static_cast<std::uint64_t>(result.triangles.size()))
        .add("initial_error", result.initialError())
        .add("final_error", result.finalError())
        .add("initial_rms", std::sqrt(result.initialError() / np))
        .add("final_rms", std::sqrt(result.finalError() / np))
        .add("final_max", final_max)
        .add("iterations", result.iterations())
        .add("accepted", result.accepted())
        .add("seconds", reconstruct_ms / 1000.0)
        .add("iterations_per_second", steps_per_second)
        .add("seed", static_cast<std::uint64_t>(s.annealing.seed))
        .add("init", initName(s.annealing.init))
        .add("heights", heightsName(s.annealing.heights))
        .add("height_prior", s.annealing.height_prior)
        .add("requested_iterations", s.annealing.iterations)  // per sub-domain; -1: automatic
        .add("cuts_source", cut_source)
        .add("split", splitName(result.cut_mode))
        .raw("split_trials", trials)
        .add("max_error", s.max_error)  // -1: off
        .add("max_error_norm", s.max_error_norm == olsa::annealing::ErrorNorm::Rms ? "rms" : "max")
        .add("budget", s.budget == olsa::annealing::BudgetRule::Points ? "points" : "area")
        .add("forced", s.force)
        .add("float64", float64)
        .add("cutting_seconds", result.seconds_cutting)
        .add("optimizing_seconds", result.seconds_optimizing)
        .add("stitching_seconds", result.seconds_stitching)
        .add("strip_triangles", static_cast<std::uint64_t>(result.stitch.strip_triangles))
        .add("gap_triangles", static_cast<std::uint64_t>(result.stitch.gap_triangles))
        .add("skipped_fill_triangles", static_cast<std::uint64_t>(result.stitch.skipped_triangles))
        .add("open_sheet", result.open_sheet)
        .add("boundary_edges", static_cast<std::uint64_t>(result.stitch.boundary_edges))
        .add("non_manifold_edges", static_cast<std::uint64_t>(result.stitch.non_manifold_edges))
        .add("non_manifold_vertices", static_cast<std::uint64_t>(result.stitch.non_manifold_vertices))
        .add("orientation_conflicts", static_cast<std::uint64_t>(result.stitch.orientation_conflicts))
        .add("components", static_cast<std::uint64_t>(result.stitch.components))
        .add("load_ms", load_ms)
        .add("save_ms", save_ms)
        .raw("cuts", cuts)
        .raw("shells", shells);
    if (!hierarchy.empty()) {
      std::vector<double> vertices, errors, boundary;
      for (std::size_t level = 0; level < hierarchy.size(); ++level) {
        vertices.push_back(static_cast<double>(s.levels[level]));
        errors.push_back(hierarchy[level].finalError());
        boundary.push_back(static_cast<double>(hierarchy[level].stitch.boundary_edges));
      }
      json.add("hierarchy_vertices", vertices).add("hierarchy_final_errors", errors).add("hierarchy_boundary_edges", boundary);
    }
    if (!olsa::io::writeFileAtomically(s.report, json.str(), &error)) {
      print_error("Error writing the report %s\n", error.c_str());
      std::remove(s.output.c_str());  // no mesh without its report
      for (const std::string& w : written) std::remove(w.c_str());
      return 1;
    }
  }
  if (!s.quiet) {
    std::printf("olsa_reconstruct: %zu points in %zu sub-domains -> %zu vertices, %zu triangles -> %s\n", n_points,
                result.shells.size(), result.vertices.size(), result.triangles.size(), s.output.c_str());
    std::printf("  vertical error E %.6g -> %.6g, %lld steps, %.0f steps/s; %zu boundary edges, %zu non-manifold edges\n",
                result.initialError(), result.finalError(), static_cast<long long>(result.iterations()), steps_per_second,
                result.stitch.boundary_edges, result.stitch.non_manifold_edges);
    std::printf("  time: load %.2f s, cut %.2f s, optimize %.2f s, stitch %.2f s, save %.2f s, total %.2f s\n",
                load_ms / 1000.0, result.seconds_cutting, result.seconds_optimizing, result.seconds_stitching,
                save_ms / 1000.0, total.toc() / 1000.0);
    if (!s.report.empty()) std::printf("  report: %s\n", s.report.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Defaults come from the optimizer itself, so that -h never disagrees with it.
  const olsa::annealing::Options defaults;
  auto num = [](double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", v);
    return std::string(buffer);
  };
  Options options;
  options.flag("-h", "print this help and exit");
  options.value("-vertices", "N", "exact vertex count of the mesh (default " + std::to_string(defaults.vertices) + ")");
  options.value("-iterations", "K",
                "annealing steps (default: automatic, from the vertex count: " +
                    std::to_string(olsa::annealing::defaultIterations(100)) + " for 100, " +
                    std::to_string(olsa::annealing::defaultIterations(400)) + " for 400, " +
                    std::to_string(olsa::annealing::defaultIterations(2000)) +
                    " for 2000; with -cuts and several sub-domains: per sub-domain, 5000 per vertex of its share, at least " +
                    std::to_string(olsa::surface::ScanOptions{}.sub_domain_min_iterations) + ")");
  options.value("-seed", "S", "random seed, the same seed gives the same mesh (default " + std::to_string(defaults.seed) + ")");
  options.value("-move_vertex", "P",
                "probability that a step moves a vertex, else it swaps an edge (default " + num(defaults.move_vertex) + ")");
  options.value("-local_factor", "F",
                "move a vertex anywhere when its platelet error < F * E, else locally (default: automatic, from the vertex count)");
  options.value("-cooling", "C", "temperature factor between levels, in (0, 1) (default " + num(defaults.cooling) + ")");
  options.value("-steps_per_temperature", "M", "steps per temperature level (default: automatic = iterations / 100)");
  options.value("-start_temperature_factor", "F",
                "multiplies the estimated start temperature (default: automatic, larger for -init random than greedy)");
  options.value("-refit_every", "K",
                "global least-squares height refit every K steps (default " + std::to_string(defaults.refit_every) +
                    (defaults.refit_every == 0 ? ": at the end only)" : ")"));
  options.value("-init", "random|greedy|greedy_max",
                "start: random sites, greedy insertion, or largest residual first (default " +
                    std::string(initName(defaults.init)) + ")");
  options.value("-heights", "lsq|data",
                "vertex heights: least squares, or the data heights they sit on (default " +
                    std::string(heightsName(defaults.heights)) + ")");
  options.value("-height_prior", "W",
                "least-squares heights: weight of the pull toward the data heights, 0 = pure least squares (default " +
                    num(defaults.height_prior) + ")");
  options.value("-levels", "V1,V2,...",
                "multiresolution hierarchy: one mesh per vertex count, written as <stem>_<V><ext>, each level's "
                "vertices containing the previous level's (default: off, one mesh)");
  options.value("-max_error", "e",
                "error-bounded mode: the smallest vertex count whose vertical error is at most e, found through a "
                "hierarchy (default: off, -vertices decides)");
  options.value("-max_error_norm", "rms|max", "the error -max_error bounds: RMS or largest |residual| (default rms)");
  options.flag("-force",
               "optimize even if the cloud folds over its projection plane (default: refuse it, naming where it folds)");
  options.value("-plane", "a,b,c,d",
                "project onto the plane a*x+b*y+c*z+d=0, the mesh faces (a,b,c) (default: least-squares plane)");
  options.flag("-viewpoint",
               "project along the .pcd VIEWPOINT orientation*(0,0,1), mesh facing the sensor (default: off)");
  options.value("-cuts", "auto|halfspaces|patches|file",
                "cut the cloud into height-field sub-domains, optimize each, stitch the shells into one mesh: "
                "'halfspaces' chooses half-space cuts; 'patches' splits it into connected patches facing one of six "
                "directions, from the cloud's normals if it has them; 'auto' keeps one field if the cloud is one, "
                "else runs the patches and keeps them if they give one closed component, else also the half-spaces "
                "and keeps the model with fewer components, then fewer boundary edges (patches at a tie); a file gives one cut per line as 'a b c d' (a*x+b*y+c*z+d >= 0) or "
                "'px py pz nx ny nz' (default: none, one height field)");
  options.flag("-estimate_normals",
               "with -cuts patches or auto: estimate the normals (PCA of 12 neighbours, oriented by propagation) even if the "
               "cloud has its own (default: use the cloud's)");
  options.value("-budget", "points|area",
                "with -cuts: split -vertices over the sub-domains by point count or hull area (default points)");
  options.value("-trim", "off|share",
                "with -cuts: remove the hull triangles of a shell, from its outline inwards, that the data covers less "
                "than this share of (webbing over concavities of its projection) (default 0.5 for patches, off for "
                "half-space cuts)");
  options.value("-threads", "N", "with -cuts: sub-domains optimized in parallel, 0 = all cores (default 0)");
  options.flag("-ascii", "write ASCII PLY (default: binary little-endian PLY; ignored for .obj/.vtk)");
  options.value("-report", "file.json", "write the statistics as JSON, atomically (default: no report)");
  options.value("-svg", "file.svg",
                "draw the triangulation in the projection plane over the points, each triangle coloured by its RMS "
                "residual (viridis, log scale), SVG (default: no picture)");
  options.value("-plot", "file.svg",
                "plot E relative to the start per temperature level, log y axis, SVG (default: no plot)");
  options.flag("-quiet", "print nothing but errors (default: print every stage and a summary)");

  if (const int status = olsa::tools::startTool(options, argc, argv,
          "Optimal linear spline approximation of a scan: a mesh with exactly -vertices vertices\n"
          "minimizing the squared distance to the points (simulated annealing).",
          "input.{pcd,ply,xyz,txt} output.{ply,obj,vtk}", "an input and an output file");
      status >= 0)
    return status;
  std::string error;
  Settings s;
  s.input = options.positional()[0];
  s.output = options.positional()[1];
  if (!readSettings(options, s, error)) {
    print_error("%s: %s\n", argv[0], error.c_str());
    return 1;
  }
  const std::string out_ext = olsa::io::extensionOf(s.output);
  if (out_ext != ".ply" && out_ext != ".obj" && out_ext != ".vtk") {
    print_error("%s: unsupported output extension '%s' (expected .ply, .obj or .vtk)\n", s.output.c_str(),
                out_ext.c_str());
    return 1;
  }
  // Fail before the work if an output directory does not exist (the writers check again).
  if (!olsa::tools::isDirectory(olsa::tools::directoryOf(s.output))) {
    print_error("%s: output directory '%s' %s\n", s.output.c_str(), olsa::tools::directoryOf(s.output).c_str(),
                directoryProblem(olsa::tools::directoryOf(s.output)));
    return 1;
  }
  if (!s.report.empty() && !olsa::tools::isDirectory(olsa::tools::directoryOf(s.report))) {
    print_error("%s: report directory '%s' %s\n", s.report.c_str(), olsa::tools::directoryOf(s.report).c_str(),
                directoryProblem(olsa::tools::directoryOf(s.report)));
    return 1;
  }
  if (!s.report.empty() && s.report == s.output) {
    print_error("%s: -report must not be the output mesh\n", s.report.c_str());
    return 1;
  }
  for (const auto& [name, path] : {std::pair<const char*, const std::string*>{"-svg", &s.svg}, {"-plot", &s.plot}}) {
    if (path->empty()) continue;
    if (!olsa::tools::isDirectory(olsa::tools::directoryOf(*path))) {
      print_error("%s: %s directory '%s' %s\n", path->c_str(), name, olsa::tools::directoryOf(*path).c_str(),
                  directoryProblem(olsa::tools::directoryOf(*path)));
      return 1;
    }
    if (*path == s.output || *path == s.report || (path == &s.plot && s.plot == s.svg)) {
      print_error("%s: %s must differ from the other output files\n", path->c_str(), name);
      return 1;
    }
  }

  bool mesh_written = false;
  std::vector<std::string> written;  // report and pictures, removed again if a later file fails
  auto removeWritten = [&]() {
    if (mesh_written) std::remove(s.output.c_str());
    for (const std::string& path : written) std::remove(path.c_str());
  };
  try {
    pcl::console::TicToc total;
    total.tic();
    pcl::console::TicToc tt;

    // --- Sensor viewpoint (PCD header) ---
    olsa::surface::PlaneChoice plane_choice = olsa::surface::PlaneChoice::leastSquares();
    std::string plane_source = "least-squares";
    if (s.have_plane) {
      plane_choice = olsa::surface::PlaneChoice::fromPlane(s.plane);
      plane_source = "given";
    } else if (s.viewpoint) {
      if (olsa::io::extensionOf(s.input) != ".pcd") {
        print_error("%s: -viewpoint needs a .pcd input (its VIEWPOINT header)\n", s.input.c_str());
        return 1;
      }
      pcl::PCDReader reader;
      pcl::PCLPointCloud2 header;
      Eigen::Vector4f origin;
      Eigen::Quaternionf orientation;
      int version = 0, data_type = 0;
      unsigned int data_idx = 0;
      if (reader.readHeader(s.input, header, origin, orientation, version, data_type, data_idx) != 0) {
        print_error("%s: cannot read the PCD header for -viewpoint\n", s.input.c_str());
        return 1;
      }
      const Eigen::Vector3d view = orientation.cast<double>().normalized() * Eigen::Vector3d::UnitZ();
      if (!view.allFinite()) {
        print_error("%s: the PCD VIEWPOINT orientation is not a valid quaternion\n", s.input.c_str());
        return 1;
      }
      plane_choice = olsa::surface::PlaneChoice::fromViewDirection(view);
      plane_source = "viewpoint";
    }

    // --- Load ---
    std::vector<Eigen::Vector3d> points;
    olsa::io::LoadReport load_report;
    double load_ms = 0.0;
    std::vector<Eigen::Vector3d> normals;  // surface patches start from the scan's own normals
    const bool want_normals = (s.cuts == "patches" || s.cuts == "auto") && !s.estimate_normals;
    if (!olsa::tools::loadPointsVerbosely(s.input, points, load_report, s.quiet, load_ms, want_normals ? &normals : nullptr))
      return 1;
    if (!s.cuts.empty()) return runCutPipeline(s, points, std::move(normals), load_report, load_ms, total);

    // --- Project ---
    tt.tic();
    olsa::surface::HeightFieldProblem problem;
    try {
      problem = olsa::surface::projectHeightField(points, plane_choice);
      if (!s.force) olsa::surface::requireHeightField(problem, olsa::segmentation::kMaxFoldedShare);
    } catch (const std::invalid_argument& e) {
      print_error("%s: %s\n", s.input.c_str(), e.what());
      return 1;
    }
    const double project_ms = tt.toc();
    if (!s.quiet) {
      const Eigen::Vector3d n = problem.local_frame.n + Eigen::Vector3d::Zero();  // no "-0.000000"
      print_highlight("Projecting ");
      print_info("onto the %s plane, n = (", plane_source.c_str());
      print_value("%.6f, %.6f, %.6f", n.x(), n.y(), n.z());
      print_info(") [done, ");
      print_value("%g", project_ms);
      print_info(" ms]\n");
    }

    // --- Optimize ---
    const std::int64_t iterations = s.annealing.iterations >= 0 ? s.annealing.iterations
                                                                : olsa::annealing::defaultIterations(s.annealing.vertices);
    if (!s.quiet) {
      print_highlight("Optimizing ");
      print_info("%d vertices, ", s.annealing.vertices);
      print_value("%lld", static_cast<long long>(iterations));
      print_info(" steps%s, init %s, heights %s, seed %llu\n",
                 s.annealing.iterations >= 0 ? "" : " (automatic for this vertex count)", initName(s.annealing.init),
                 heightsName(s.annealing.heights), static_cast<unsigned long long>(s.annealing.seed));
    }
    olsa::tools::ProgressLine progress;
    if (progress.enabled()) {
      std::int64_t first_step = -1;
      double first_seconds = 0.0;
      s.annealing.progress = [&progress, first_step, first_seconds](const olsa::annealing::Progress& p) mutable {
        double eta = 0.0;
        if (first_step < 0) {
          first_step = p.step;
          first_seconds = p.seconds;
          eta = p.step > 0 ? p.seconds / static_cast<double>(p.step) * static_cast<double>(p.total_steps - p.step) : 0.0;
        } else if (p.step > first_step) {
          eta = (p.seconds - first_seconds) / static_cast<double>(p.step - first_step) *
                static_cast<double>(p.total_steps - p.step);
        }
        char line[160];
        std::snprintf(line, sizeof line, "annealing: step %lld/%lld (%3.0f%%)  T %.3e  E/E0 %.4f  ETA %s",
                      static_cast<long long>(p.step), static_cast<long long>(p.total_steps),
                      p.total_steps > 0 ? 100.0 * static_cast<double>(p.step) / static_cast<double>(p.total_steps) : 100.0,
                      p.temperature, p.initial_error > 0.0 ? p.error / p.initial_error : 0.0,
                      formatSeconds(eta).c_str());
        progress.update(line, p.step >= p.total_steps);
      };
    }
    tt.tic();
    olsa::surface::HeightFieldResult result;
    std::vector<olsa::surface::HeightFieldResult> hierarchy;  // with -levels: every level, coarse first
    try {
      if (!s.levels.empty()) {
        hierarchy = olsa::surface::solveHeightFieldLevels(problem, s.annealing, s.levels);
        result = hierarchy.back();
      } else if (s.max_error >= 0.0) {
        result = olsa::surface::solveHeightFieldToError(problem, s.annealing, s.max_error, s.max_error_norm);
      } else {
        result = olsa::surface::solveHeightField(problem, s.annealing);
      }
    } catch (const std::invalid_argument& e) {
      progress.finish();
      print_error("%s: %s\n", s.input.c_str(), e.what());
      return 1;
    }
    progress.finish();
    const double optimize_ms = tt.toc();
    const olsa::annealing::Statistics& st = result.statistics();
    const double steps_per_second =
        st.anneal_seconds > 0.0 ? static_cast<double>(st.iterations) / st.anneal_seconds : 0.0;
    if (!s.quiet) {
      print_highlight("Optimizing ");
      print_info("[done, ");
      print_value("%g", optimize_ms);
      print_info(" ms : E ");
      print_value("%.6g", st.initial_error);
      print_info(" -> ");
      print_value("%.6g", st.final_error);
      print_info(", ");
      print_value("%lld", static_cast<long long>(st.iterations));
      print_info(" steps, ");
      print_value("%lld", static_cast<long long>(st.accepted));
      print_info(" accepted]\n");
    }

    // --- Save ---
    tt.tic();
    if (!hierarchy.empty()) {
      // The coarser levels first (they count as written files, removed if a later file fails);
      // the finest level then takes the place of the single mesh.
      s.output = saveCoarseLevels(s, hierarchy, written, [&](std::size_t level, const std::string& path) {
        std::printf("  level %zu: %d vertices, E %.6g -> %s\n", level, s.levels[level], hierarchy[level].statistics().final_error,
                    path.c_str());
      });
      if (s.output.empty()) return 1;
    }
    const bool float64 = olsa::surface::needsFloat64(result.vertices);
    const pcl::PolygonMesh mesh = olsa::io::makeMesh(result.vertices, result.triangles, float64);
    if (!olsa::io::saveMesh(s.output, mesh, s.binary, &error)) {
      print_error("Error saving %s\n", error.c_str());
      return 1;
    }
    mesh_written = true;
    const double save_ms = tt.toc();
    if (!s.quiet) {
      print_highlight("Saving ");
      print_value("%s ", s.output.c_str());
      print_info("[done, ");
      print_value("%g", save_ms);
      print_info(" ms : %s, %s coordinates]\n",
                 out_ext == ".ply" ? (s.binary ? "binary PLY" : "ASCII PLY") : out_ext.c_str() + 1,
                 float64 ? "float64" : "float32");
    }

    // --- Report ---
    if (!s.report.empty()) {
      olsa::tools::JsonObject json;
      json.add("input", s.input)
          .add("output", s.output)
          .add("input_points", static_cast<std::uint64_t>(points.size() + load_report.nonfinite_skipped))
          .add("skipped_points", static_cast<std::uint64_t>(load_report.nonfinite_skipped + result.skipped_points))
          .add("points", static_cast<std::uint64_t>(st.points))
          .add("vertices", static_cast<std::uint64_t>(st.vertices))
          .add("triangles", static_cast<std::uint64_t>(st.triangles))
          .add("initial_error", st.initial_error)
          .add("final_error", st.final_error)
          .add("initial_rms", st.initial_rms)
          .add("final_rms", st.final_rms)
          .add("final_max", st.final_max)
          .add("iterations", st.iterations)
          .add("requested_iterations", iterations)
          .add("iterations_automatic", s.annealing.iterations < 0)
          .add("accepted", st.accepted)
          .add("seconds", st.seconds)
          .add("init_seconds", st.init_seconds)
          .add("anneal_seconds", st.anneal_seconds)
          .add("iterations_per_second", steps_per_second)
          .add("initial_temperature", st.initial_temperature)
          .add("seed", static_cast<std::uint64_t>(s.annealing.seed))
          .add("init", initName(s.annealing.init))
          .add("heights", heightsName(s.annealing.heights))
          .add("height_prior", s.annealing.height_prior)
          .add("forced", s.force)
          .add("max_error", s.max_error)  // -1: off
          .add("max_error_norm", s.max_error_norm == olsa::annealing::ErrorNorm::Rms ? "rms" : "max")
          .add("move_vertex", s.annealing.move_vertex)
          .add("local_factor", s.annealing.local_factor)  // -1: automatic
          .add("cooling", s.annealing.cooling)
          .add("steps_per_temperature", s.annealing.steps_per_temperature)  // -1: automatic
          .add("start_temperature_factor", s.annealing.start_temperature_factor)  // -1: automatic
          .add("refit_every", s.annealing.refit_every)
          .add("plane_source", plane_source)
          .add("plane", std::vector<double>{result.plane[0], result.plane[1], result.plane[2], result.plane[3]})
          .add("plane_origin", std::vector<double>{result.frame.origin.x(), result.frame.origin.y(), result.frame.origin.z()})
          .add("float64", float64)
          .add("load_ms", load_ms)
          .add("project_ms", project_ms)
          .add("optimize_ms", optimize_ms)
          .add("save_ms", save_ms)
          .add("level_errors", st.level_errors);
      if (!hierarchy.empty()) {
        std::vector<double> vertices, errors;
        for (std::size_t level = 0; level < hierarchy.size(); ++level) {
          vertices.push_back(static_cast<double>(s.levels[level]));
          errors.push_back(hierarchy[level].statistics().final_error);
        }
        json.add("hierarchy_vertices", vertices).add("hierarchy_final_errors", errors);
      }
      if (!olsa::io::writeFileAtomically(s.report, json.str(), &error)) {
        print_error("Error writing the report %s\n", error.c_str());
        std::remove(s.output.c_str());  // no mesh without its report
        return 1;
      }
      written.push_back(s.report);
    }

    // --- Pictures (after the mesh and the report; a failure removes everything written) ---
    const std::string base = s.input.substr(s.input.find_last_of('/') == std::string::npos ? 0 : s.input.find_last_of('/') + 1);
    if (!s.svg.empty()) {
      tt.tic();
      const olsa::annealing::Result& r = result.result;
      olsa::io::SvgPanel panel;
      panel.sites = r.sites;
      panel.triangles = r.triangles;
      panel.triangle_error =
          olsa::io::triangleRmsErrors(r.sites, r.heights, r.triangles, problem.domain.sites, problem.domain.heights);
      panel.points = problem.domain.sites;
      olsa::io::SvgOptions svg_options;
      const std::size_t n = problem.domain.sites.size();
      const std::size_t stride = (n + svg_options.max_points - 1) / svg_options.max_points;
      char text[256];
      std::snprintf(text, sizeof text, "projection plane (s, t), %zu points", n);
      panel.title = text;
      if (stride > 1) {
        std::snprintf(text, sizeof text, " (dots: 1 in %zu)", stride);
        panel.title += text;
      }
      std::snprintf(text, sizeof text, ": %zu vertices, %zu triangles, E = %.4g (RMS %.4g)", st.vertices, st.triangles,
                    st.final_error, st.final_rms);
      svg_options.title = base + text;
      if (!olsa::io::writeTriangulationSvg(s.svg, {panel}, svg_options, &error)) {
        print_error("Error writing the picture %s\n", error.c_str());
        removeWritten();
        return 1;
      }
      written.push_back(s.svg);
      if (!s.quiet) {
        print_highlight("Drawing ");
        print_value("%s ", s.svg.c_str());
        print_info("[done, ");
        print_value("%g", tt.toc());
        print_info(" ms : %zu triangles coloured by RMS residual, log scale]\n", r.triangles.size());
      }
    }
    if (!s.plot.empty()) {
      olsa::io::PlotOptions plot_options;
      char text[256];
      std::snprintf(text, sizeof text, ": E / E0 per temperature level (E0 = %.4g, final %.4g)", st.initial_error,
                    st.final_error);
      plot_options.title = base + text;
      std::snprintf(text, sizeof text, "temperature level (%lld steps in %zu levels)", static_cast<long long>(st.iterations),
                    st.level_errors.empty() ? std::size_t{0} : st.level_errors.size() - 1);
      plot_options.x_label = text;
      if (!olsa::io::writeErrorPlotSvg(s.plot, {olsa::io::PlotSeries{"", st.level_errors}}, plot_options, &error)) {
        print_error("Error writing the plot %s\n", error.c_str());
        removeWritten();
        return 1;
      }
      written.push_back(s.plot);
      if (!s.quiet) {
        print_highlight("Plotting ");
        print_value("%s\n", s.plot.c_str());
      }
    }

    if (!s.quiet) {
      const std::size_t skipped = load_report.nonfinite_skipped + result.skipped_points;
      std::printf("olsa_reconstruct: %zu points (%zu non-finite skipped) -> %zu vertices, %zu triangles -> %s\n",
                  st.points, skipped, st.vertices, st.triangles, s.output.c_str());
      std::printf("  error E %.6g -> %.6g (%.2f%%), RMS %.6g -> %.6g, max |residual| %.6g\n", st.initial_error,
                  st.final_error, st.initial_error > 0.0 ? 100.0 * st.final_error / st.initial_error : 100.0,
                  st.initial_rms, st.final_rms, st.final_max);
      std::printf("  %lld steps%s, %lld accepted, %.0f steps/s, T0 %.6g, %zu levels, seed %llu, init %s, heights %s\n",
                  static_cast<long long>(st.iterations), s.annealing.iterations >= 0 ? "" : " (automatic)",
                  static_cast<long long>(st.accepted), steps_per_second, st.initial_temperature,
                  st.level_errors.empty() ? std::size_t{0} : st.level_errors.size() - 1,
                  static_cast<unsigned long long>(s.annealing.seed), initName(s.annealing.init),
                  heightsName(s.annealing.heights));
      std::printf("  time: load %.2f s, project %.2f s, optimize %.2f s (init %.2f s, anneal %.2f s), save %.2f s, total %.2f s\n",
                  load_ms / 1000.0, project_ms / 1000.0, optimize_ms / 1000.0, st.init_seconds, st.anneal_seconds,
                  save_ms / 1000.0, total.toc() / 1000.0);
      if (!s.report.empty()) std::printf("  report: %s\n", s.report.c_str());
      if (!s.svg.empty()) std::printf("  picture: %s\n", s.svg.c_str());
      if (!s.plot.empty()) std::printf("  plot: %s\n", s.plot.c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    print_error("%s: %s\n", argv[0], e.what());
    // Every writer is atomic; the files written before the failure go too.
    removeWritten();
    return 1;
  }
}
