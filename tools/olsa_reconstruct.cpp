// olsa_reconstruct: optimal linear spline approximation of a laser scan (simulated annealing).
//
//   olsa_reconstruct input output [options]      (-h lists every option and its default)
//
// Loads the scan (.pcd, .ply, .xyz/.txt) in double precision and runs the library's pipeline
// (surface::reconstruct): one height field projected onto its least-squares plane (or -plane, or
// -viewpoint: the PCD sensor's view direction), or with -cuts a split into height fields that are
// optimized and stitched; a mesh with exactly -vertices vertices (or one per -levels count, or the
// fewest within -max_error) minimizing the squared distance to the points, written atomically
// (.ply binary by default, .obj, .vtk, .stl binary by default, .off). The finest mesh as written is measured against the points
// both ways in 3D, as olsa_evaluate measures it (evaluation::evaluateMesh). -report writes the
// statistics as JSON; -svg draws the triangulation coloured by each triangle's error and -plot the
// error per temperature level.
// Exit status 0 only when every file asked for was written; on failure none of them is left.

#include <olsa/evaluation/mesh_evaluation.h>
#include <olsa/io/cloud_io.h>
#include <olsa/io/mesh_io.h>
#include <olsa/io/svg.h>
#include <olsa/surface/float32_rounding.h>
#include <olsa/surface/scan_pipeline.h>
#include <olsa/surface/vertex_attributes.h>

#include "command_line.h"
#include "distance_report.h"
#include "load_points.h"
#include "options.h"
#include "output_transaction.h"
#include "progress.h"
#include "reconstruct_settings.h"
#include "report.h"

#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using olsa::tools::ReconstructSettings;
using pcl::console::print_error;
using pcl::console::print_highlight;
using pcl::console::print_info;
using pcl::console::print_value;
namespace surface = olsa::surface;

std::string formatSeconds(double s) {
  char buffer[32];
  if (s < 60.0)
    std::snprintf(buffer, sizeof buffer, "%.1f s", s);
  else
    std::snprintf(buffer, sizeof buffer, "%d min %02d s", static_cast<int>(s / 60.0), static_cast<int>(std::fmod(s, 60.0)));
  return buffer;
}

/// The annealing's progress (sub-domains optimized at once: summed over those started so far): on
/// a terminal the live line with the temperature, in a log a line every few seconds with the
/// time so far.
void attachProgress(olsa::tools::ProgressLine& progress, olsa::annealing::Options& options) {
  if (!progress.enabled()) return;
  std::int64_t first_step = -1;
  double first_seconds = 0.0;
  options.progress = [&progress, first_step, first_seconds](const olsa::annealing::Progress& p) mutable {
    double eta = 0.0;
    const auto left = static_cast<double>(p.total_steps - p.step);
    if (first_step < 0) {
      first_step = p.step;
      first_seconds = p.seconds;
      eta = p.step > 0 ? p.seconds / static_cast<double>(p.step) * left : 0.0;
    } else if (p.step > first_step) {
      eta = (p.seconds - first_seconds) / static_cast<double>(p.step - first_step) * left;
    }
    char line[200], detail[48];
    if (progress.terminal()) std::snprintf(detail, sizeof detail, "T %.3e", p.temperature);
    else std::snprintf(detail, sizeof detail, "elapsed %s", formatSeconds(p.seconds).c_str());
    std::snprintf(line, sizeof line, "annealing: step %lld/%lld (%3.0f%%)  %s  E/E0 %.4f  ETA %s",
                  static_cast<long long>(p.step), static_cast<long long>(p.total_steps),
                  p.total_steps > 0 ? 100.0 * static_cast<double>(p.step) / static_cast<double>(p.total_steps) : 100.0,
                  detail, p.initial_error > 0.0 ? p.error / p.initial_error : 0.0, formatSeconds(eta).c_str());
    progress.update(line, progress.terminal() && p.step >= p.total_steps);  // a log's final line: finish()
  };
}

/// Where the step count came from: "given", "automatic", "-quality fast", "planned for -seconds 2",
/// the last with ", stopped by the clock" when the budget ended the annealing.
std::string stepsSource(const ReconstructSettings& s, const surface::Reconstruction& r) {
  const olsa::annealing::Options& a = s.options.annealing;
  std::string source = !r.iterations_automatic ? "given" : a.quality ? std::string("-quality ") + olsa::annealing::toString(*a.quality) : "automatic";
  if (a.seconds && r.iterations_automatic) {
    char text[64];
    std::snprintf(text, sizeof text, "planned for -seconds %g", *a.seconds);
    source = text;
  }
  for (const auto& sh : r.finest().shells)
    if (sh.stats.stopped_by_time) return source + ", stopped by the clock";
  return source;
}

/// The mesh files: with -levels one per level, <stem>_<V><ext> (the finest too), else the output.
std::vector<std::string> meshPaths(const ReconstructSettings& s) {
  if (s.options.levels.empty()) return {s.output};
  const std::size_t dot = s.output.find_last_of('.');
  std::vector<std::string> paths;
  for (const std::int32_t v : s.options.levels)
    paths.push_back(s.output.substr(0, dot) + "_" + std::to_string(v) + s.output.substr(dot));
  return paths;
}

/// Every output file declared up front: directories exist, no two on one path, none is an input.
bool planOutputs(olsa::tools::OutputTransaction& files, const ReconstructSettings& s, std::string& error) {
  files.protect("input", s.input);
  if (!s.cuts.empty() && !surface::parseSplit(s.cuts)) files.protect("cut", s.cuts);
  if (!files.plan("output", s.output, error)) return false;
  for (const std::string& path : meshPaths(s))
    if (path != s.output && !files.plan("level mesh", path, error)) return false;
  return (s.report.empty() || files.plan("report", s.report, error)) && (s.svg.empty() || files.plan("-svg", s.svg, error)) &&
         (s.plot.empty() || files.plan("-plot", s.plot, error));
}

/// What the run is about to do, before it starts.
void printStart(const ReconstructSettings& s) {
  const surface::ReconstructOptions& o = s.options;
  print_highlight("Reconstructing ");
  const std::string split = o.split == surface::Split::None ? "one height field (" + olsa::tools::planeSource(s) + " plane)"
                                                            : std::string("split: ") + surface::toString(o.split);
  if (o.max_error)
    print_info("%s, the fewest vertices with %s vertical error at most %g", split.c_str(),
               olsa::annealing::toString(o.max_error_norm), *o.max_error);
  else
    print_info("%s, %d vertices", split.c_str(), o.levels.empty() ? o.annealing.vertices : o.levels.back());
  print_info(", init %s, heights %s, seed %llu\n", olsa::annealing::toString(o.annealing.init),
             olsa::annealing::toString(o.annealing.heights), static_cast<unsigned long long>(o.annealing.seed));
}

/// The stages of the run: split trials, the split or projection, each sub-domain, the optimizer,
/// the stitching.
void printStages(const ReconstructSettings& s, const surface::Reconstruction& r) {
  const surface::Model& m = r.finest();
  for (const auto& trial : r.trials) {
    print_highlight("Trying ");
    if (trial.failed)
      print_info("%s: refused (%s)\n", surface::toString(trial.split), trial.message.c_str());
    else
      print_info("%s: %zu components, %zu boundary edges%s\n", surface::toString(trial.split), trial.components,
                 trial.boundary_edges, trial.kept ? " [kept]" : "");
  }
  if (r.split == surface::Split::None) {
    const Eigen::Vector3d n = m.shells[0].normal + Eigen::Vector3d::Zero();  // no "-0.000000"
    print_highlight("Projecting ");
    print_info("onto the %s plane, n = (%.6f, %.6f, %.6f) [done, %g ms]\n", m.shells[0].plane_name.c_str(), n.x(),
               n.y(), n.z(), 1000.0 * r.seconds_cutting);
  } else {
    print_highlight("Cutting ");
    if (r.split == surface::Split::Patches)
      print_info("%zu surface patches from %s normals", m.shells.size(), s.options.normals.empty() ? "estimated" : "the cloud's");
    else
      print_info("%zu cuts -> %zu sub-domains", r.cuts.size(), m.shells.size());
    print_info(" [done, %g ms]\n", 1000.0 * r.seconds_cutting);
    for (std::size_t i = 0; i < m.shells.size(); ++i) {
      const auto& sh = m.shells[i];
      std::printf("  sub-domain %zu: %zu points, %d vertices, cut %d, n = (%.3f, %.3f, %.3f), folded %.1f%%, E %.4g -> %.4g, "
                  "%zu hull triangles trimmed\n", i, sh.points, sh.vertices, sh.cut, sh.normal.x() + 0.0, sh.normal.y() + 0.0,
                  sh.normal.z() + 0.0, 100.0 * sh.folded_share, sh.stats.initial_error, sh.stats.final_error,
                  sh.trimmed_triangles);
    }
  }
  print_highlight("Optimizing ");
  print_info("[done, %g ms : E %.6g -> %.6g, %lld steps (%s), %lld accepted]\n", 1000.0 * r.seconds_optimizing, m.initialError(),
             m.finalError(), static_cast<long long>(m.iterations()), stepsSource(s, r).c_str(), static_cast<long long>(m.accepted()));
  std::size_t fallbacks = 0;
  for (const auto& sh : m.shells) fallbacks += sh.stats.hull_fallback ? 1 : 0;
  if (fallbacks > 0)
    pcl::console::print_warn("The data domain found no place on the data for the budget of %zu of %zu sub-domains (too few points "
                             "per vertex, or a fold forced through): those use the convex hull (-domain hull)\n",
                             fallbacks, m.shells.size());
  if (m.shells.size() > 1) {
    print_highlight("Stitching ");
    print_info("[done, %g ms : %zu strip + %zu gap triangles, %zu boundary edges, %zu non-manifold edges, %zu components]\n",
               1000.0 * r.seconds_stitching, m.stitch.strip_triangles, m.stitch.gap_triangles, m.stitch.boundary_edges,
               m.stitch.non_manifold_edges, m.stitch.components);
  }
}

/// Every level's mesh, float64 where float32 would quantize it or break a triangle; `rounding` is
/// the finest's check.
bool saveMeshes(olsa::tools::OutputTransaction& files, const ReconstructSettings& s, const surface::Reconstruction& r,
                const std::vector<Eigen::Vector3d>& points, const olsa::io::Attributes& point_attributes,
                surface::Float32Rounding& rounding, std::vector<std::string>& written_attributes, std::string& error) {
  const std::vector<std::string> paths = meshPaths(s);
  for (std::size_t k = 0; k < r.levels.size(); ++k) {
    const surface::Model& level = r.levels[k];
    rounding = surface::checkFloat32Rounding(level.vertices, level.triangles, surface::orientationFrames(r, level));
    // OBJ faces refer to vertex normals; the other formats carry them on request.
    const bool normals = s.attributes && (s.normals || olsa::io::extensionOf(paths[k]) == ".obj");
    olsa::io::Attributes attributes;
    if (s.attributes)
      attributes = surface::transferAttributes(points, point_attributes, level.vertices, level.triangles, normals);
    written_attributes.clear();
    if (!attributes.colors.empty()) written_attributes.push_back("colors");
    if (!attributes.intensities.empty()) written_attributes.push_back("intensities");
    if (!attributes.normals.empty()) written_attributes.push_back("normals");
    const pcl::PolygonMesh mesh = olsa::io::makeMesh(level.vertices, level.triangles, rounding.needsFloat64(), &attributes);
    if (!files.write(paths[k], [&](const std::string& path, std::string& e) { return olsa::io::saveMesh(path, mesh, s.binary, &e); },
                     error))
      return false;
    if (!s.quiet && r.levels.size() > 1)
      std::printf("  level %zu: %zu vertices, %zu triangles, E %.6g, %zu boundary edges -> %s\n", k, level.vertices.size(),
                  level.triangles.size(), level.finalError(), level.stitch.boundary_edges, paths[k].c_str());
  }
  return true;
}

/// The finest mesh as written (its float32 or float64 coordinates) against the loaded points, with
/// olsa_evaluate's defaults: the figures olsa_evaluate gives for the file (but the vertical
/// residuals, which the optimizer's statistics give). Fills run.evaluation; a mesh the evaluation
/// refuses is still a result: a warning, and the report's distance keys stay null.
void evaluateWritten(const std::vector<Eigen::Vector3d>& points, const ReconstructSettings& s, const surface::Reconstruction& r,
                     olsa::evaluation::Evaluation& ev, olsa::tools::ReportRun& run) {
  pcl::console::TicToc tt;
  tt.tic();
  try {
    ev = olsa::tools::evaluateWritten(points, r.finest(), run.float64);
  } catch (const std::invalid_argument& e) {
    pcl::console::print_warn("%s: not evaluated: %s\n", run.output.c_str(), e.what());
    return;
  }
  run.evaluate_ms = tt.toc();
  run.evaluation = &ev;
  if (s.quiet) return;
  print_highlight("Evaluating ");
  print_info("%s [done, %g ms : both directions in 3D, %lld area samples]\n", run.output.c_str(), run.evaluate_ms,
             static_cast<long long>(ev.samples));
}

/// The report, if asked for; false with `error`.
bool saveReport(olsa::tools::OutputTransaction& files, const ReconstructSettings& s, const surface::Reconstruction& r,
                const olsa::tools::ReportRun& run, std::string& error) {
  if (s.report.empty()) return true;
  const std::string report = olsa::tools::buildReport(s, r, run);
  return files.write(s.report, [&](const std::string& path, std::string& e) { return olsa::io::writeFileAtomically(path, report, &e); },
                     error);
}

/// -svg (the single field's triangulation coloured by the optimizer's per-triangle RMS; with the data
/// domain its removed triangles hatched, and a legend of both) and -plot.
bool savePictures(olsa::tools::OutputTransaction& files, const ReconstructSettings& s, const surface::Reconstruction& r,
                  std::string& error) {
  if (!r.field) return s.svg.empty() && s.plot.empty();
  const olsa::annealing::Result& field = r.field->result;
  const olsa::annealing::Statistics& st = field.stats;
  const std::string base = s.input.substr(s.input.find_last_of('/') == std::string::npos ? 0 : s.input.find_last_of('/') + 1);
  char text[256];
  if (!s.svg.empty()) {
    olsa::io::SvgPanel panel;
    panel.sites = field.sites;
    panel.triangles = field.triangles;
    for (std::size_t t = 0; t < field.triangles.size(); ++t)
      panel.triangle_error.push_back(field.triangle_points[t] > 0
                                         ? std::sqrt(field.triangle_errors[t] / static_cast<double>(field.triangle_points[t]))
                                         : std::nan(""));
    panel.points = r.field->points.sites;
    panel.removed = field.removed_triangles;
    olsa::io::SvgOptions options;
    options.surface_legend = s.options.annealing.domain != olsa::annealing::DomainMode::Hull && !st.hull_fallback;
    const std::size_t n = panel.points.size(), stride = (n + options.max_points - 1) / options.max_points;
    std::snprintf(text, sizeof text, "projection plane (s, t), %zu points", n);
    panel.title = text;
    if (stride > 1) panel.title += " (dots: 1 in " + std::to_string(stride) + ")";
    std::snprintf(text, sizeof text, ": %zu vertices, %zu triangles, E = %.4g (RMS %.4g)", field.sites.size(),
                  field.triangles.size(), st.final_error, st.final_rms);
    options.title = base + text;
    if (!files.write(s.svg, [&](const std::string& path, std::string& e) { return olsa::io::writeTriangulationSvg(path, {panel}, options, &e); },
                     error))
      return false;
  }
  if (s.plot.empty()) return true;
  olsa::io::PlotOptions options;
  std::snprintf(text, sizeof text, ": E / E0 per temperature level (E0 = %.4g, final %.4g)", st.initial_error, st.final_error);
  options.title = base + text;
  std::snprintf(text, sizeof text, "temperature level (%lld steps in %zu levels)", static_cast<long long>(st.iterations),
                st.level_errors.empty() ? std::size_t{0} : st.level_errors.size() - 1);
  options.x_label = text;
  return files.write(s.plot, [&](const std::string& path, std::string& e) {
    return olsa::io::writeErrorPlotSvg(path, {olsa::io::PlotSeries{"", st.level_errors}}, options, &e);
  }, error);
}

void printSummary(const ReconstructSettings& s, const surface::Reconstruction& r, const olsa::tools::ReportRun& run,
                  double total_ms) {
  const surface::Model& m = r.finest();
  const double anneal = m.annealSeconds();
  std::printf("olsa_reconstruct: %zu points (%zu non-finite skipped) in %zu sub-domain%s -> %zu vertices, %zu triangles -> %s\n",
              m.points(), run.load_skipped + r.skipped_points, m.shells.size(), m.shells.size() == 1 ? "" : "s",
              m.vertices.size(), m.triangles.size(), run.output.c_str());
  std::printf("  vertical error E %.6g -> %.6g, RMS %.6g, max |residual| %.6g; %lld steps (%s), %.0f steps/s; "
              "%zu boundary edges, %zu non-manifold edges\n", m.initialError(), m.finalError(),
              std::sqrt(m.finalError() / static_cast<double>(std::max<std::size_t>(m.points(), 1))), m.finalMax(),
              static_cast<long long>(m.iterations()), stepsSource(s, r).c_str(),
              anneal > 0.0 ? static_cast<double>(m.iterations()) / anneal : 0.0, m.stitch.boundary_edges,
              m.stitch.non_manifold_edges);
  if (run.evaluation) olsa::tools::printDistanceLine(*run.evaluation);
  std::printf("  time: load %.2f s, cut %.2f s, optimize %.2f s, stitch %.2f s, save %.2f s, evaluate %.2f s, total %.2f s\n",
              run.load_ms / 1000.0, r.seconds_cutting, r.seconds_optimizing, r.seconds_stitching, run.save_ms / 1000.0,
              run.evaluate_ms / 1000.0, total_ms / 1000.0);
  for (const auto& [name, path] : {std::pair<const char*, const std::string*>{"report", &s.report}, {"picture", &s.svg}, {"plot", &s.plot}})
    if (!path->empty()) std::printf("  %s: %s\n", name, path->c_str());
}

/// After a refusal the options could avoid: what to try.
void printWaysOut(const ReconstructSettings& s, const std::exception& e) {
  if (dynamic_cast<const surface::NotAHeightField*>(&e) && s.options.split == surface::Split::None)
    print_error("  ways out: -cuts auto (split the cloud into height fields and stitch them), -plane a,b,c,d (a plane it "
               "does not fold over), -force (optimize it anyway, folds and all)\n");
}

/// The output's extension is one olsa writes, every output file can be planned and the settings
/// complete; false after printing the error.
bool prepareOutputs(olsa::tools::OutputTransaction& files, ReconstructSettings& s) {
  std::string error;
  if (!olsa::io::checkMeshExtension(s.output, &error)) {
    print_error("%s\n", error.c_str());
    return false;
  }
  if (!planOutputs(files, s, error) || !olsa::tools::completeSettings(s, error)) {
    print_error("%s\n", error.c_str());
    return false;
  }
  return true;
}

/// The save line: the format and the coordinate type, and why float64 if it is.
void printSaved(const ReconstructSettings& s, const olsa::tools::ReportRun& run, const surface::Float32Rounding& rounding) {
  std::string why;
  if (rounding.large_offset) why = ": float32 would quantize the offset coordinates";
  else if (rounding.folded + rounding.flattened > 0)
    why = ": float32 would fold " + std::to_string(rounding.folded) + " and flatten " + std::to_string(rounding.flattened) +
          " triangles";
  print_highlight("Saving ");
  print_info("%s [done, %g ms : %s, %s coordinates%s]\n", run.output.c_str(), run.save_ms,
             olsa::io::meshFormatName(run.output, s.binary, run.float64).c_str(), run.float64 ? "float64" : "float32", why.c_str());
}

}  // namespace

// The tool's stages in order (parse, load, reconstruct, save, report), PCL-tool style: one
// linear sequence of calls; the work is in the library and tools/common.
int main(int argc, char** argv) {
  olsa::tools::Options options;
  olsa::tools::declareReconstructOptions(options);
  if (const int status = olsa::tools::startTool(options, argc, argv,
          "Optimal linear spline approximation of a scan: a mesh with exactly -vertices vertices\n"
          "minimizing the squared distance to the points (simulated annealing).",
          "input.{pcd,ply,las,xyz,txt,csv,pts} output.{ply,obj,vtk,stl,off}", "an input and an output file");
      status >= 0)
    return status;
  ReconstructSettings s;
  s.input = options.positional()[0];
  s.output = options.positional()[1];
  std::string error;
  if (!olsa::tools::readReconstructSettings(options, s, error)) {
    print_error("%s: %s\n", argv[0], error.c_str());
    return 1;
  }
  olsa::tools::OutputTransaction files;  // removes everything it wrote unless committed
  if (!prepareOutputs(files, s)) return 1;
  try {
    pcl::console::TicToc total, tt;
    total.tic();
    // --- Load ---
    std::vector<Eigen::Vector3d> points;
    olsa::io::LoadReport load_report;
    olsa::tools::ReportRun run;
    const bool want_normals = (s.options.split == surface::Split::Patches || s.options.split == surface::Split::Auto) &&
                              !s.estimate_normals;
    olsa::io::Attributes point_attributes;
    if (!olsa::tools::loadPointsVerbosely(s.input, points, load_report, s.quiet, run.load_ms, &point_attributes, s.load))
      return 1;
    if (want_normals) s.options.normals = std::move(point_attributes.normals);
    run.loaded_points = points.size();
    run.load_skipped = load_report.nonfinite_skipped;
    run.class_skipped = load_report.class_skipped;

    // --- Reconstruct ---
    if (!s.quiet) printStart(s);
    olsa::tools::ProgressLine progress(!s.quiet);
    attachProgress(progress, s.options.annealing);
    surface::Reconstruction result;
    try {
      result = surface::reconstruct(points, s.options);
    } catch (const std::invalid_argument& e) {
      progress.finish();
      print_error("%s: %s\n", s.input.c_str(), e.what());
      printWaysOut(s, e);
      return 1;
    }
    progress.finish();
    if (!s.quiet) printStages(s, result);

    // --- Save: every mesh, the report, the pictures; a failure removes all of them ---
    tt.tic();
    run.output = meshPaths(s).back();
    surface::Float32Rounding rounding;
    if (!saveMeshes(files, s, result, points, point_attributes, rounding, run.vertex_attributes, error)) {
      print_error("Error saving %s\n", error.c_str());
      return 1;
    }
    run.float64 = rounding.needsFloat64();
    run.save_ms = tt.toc();
    if (!s.quiet) printSaved(s, run, rounding);
    olsa::evaluation::Evaluation evaluation;
    if (s.evaluate) evaluateWritten(points, s, result, evaluation, run);
    if (!saveReport(files, s, result, run, error)) {
      print_error("Error writing the report %s\n", error.c_str());
      return 1;
    }
    if (!savePictures(files, s, result, error)) {
      print_error("Error writing the picture %s\n", error.c_str());
      return 1;
    }
    files.commit();
    if (!s.quiet) printSummary(s, result, run, total.toc());
    return 0;
  } catch (const std::exception& e) {
    print_error("%s: %s\n", argv[0], e.what());
    return 1;  // the transaction removes the files written
  }
}
