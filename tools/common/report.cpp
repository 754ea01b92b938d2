#include "report.h"

#include "distance_report.h"
#include "json.h"

#include <olsa/annealing/approximate.h>
#include <olsa/annealing/parallel.h>
#include <olsa/io/mesh_io.h>

#include <cmath>
#include <cstdio>
#include <limits>

namespace olsa::tools {

namespace {

constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();  // written as null

std::vector<double> vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
std::vector<double> vec(const Eigen::Vector4d& v) { return {v[0], v[1], v[2], v[3]}; }
std::uint64_t count(std::size_t n) { return static_cast<std::uint64_t>(n); }

std::string shellsJson(const surface::Model& model) {
  std::string out = "[";
  for (std::size_t i = 0; i < model.shells.size(); ++i) {
    const auto& sh = model.shells[i];
    JsonObject o;
    o.add("points", count(sh.points))
        .add("vertices", sh.vertices)
        .add("triangles", count(sh.triangles))
        .add("cut", sh.cut)
        .add("normal", vec(sh.normal))
        .add("plane", vec(sh.plane))
        .add("folded_share", sh.folded_share)
        .add("plane_source", sh.plane_name)
        .add("hull_fallback", sh.stats.hull_fallback)
        .add("trimmed_triangles", count(sh.trimmed_triangles))
        .add("initial_error", sh.stats.initial_error)
        .add("final_error", sh.stats.final_error)
        .add("requested_iterations", sh.stats.requested_iterations)
        .add("iterations", sh.stats.iterations)
        .add("steps_per_level", sh.stats.steps_per_temperature)
        .add("seconds_budget", sh.stats.seconds_budget > 0.0 ? sh.stats.seconds_budget : kNoValue)
        .add("stopped_by_time", sh.stats.stopped_by_time)
        .add("accepted", sh.stats.accepted)
        .add("final_rms", sh.stats.final_rms)
        .add("final_max", sh.stats.final_max)
        .add("level_errors", sh.stats.level_errors);
    out += (i ? ", " : "") + o.str();
  }
  return out + "]";
}

std::string trialsJson(const std::vector<surface::SplitTrial>& trials) {
  std::string out = "[";
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const auto& t = trials[i];
    JsonObject o;
    o.add("split", reportSplitName(t.split))
        .add("failed", t.failed)
        .add("message", t.message)
        .add("components", count(t.components))
        .add("small_components", count(t.small_components))
        .add("boundary_edges", count(t.boundary_edges))
        .add("kept", t.kept);
    out += (i ? ", " : "") + o.str();
  }
  return out + "]";
}

std::string cutsJson(const std::vector<segmentation::HalfSpace>& cuts) {
  std::string out = "[";
  for (std::size_t i = 0; i < cuts.size(); ++i) {
    const auto& c = cuts[i];
    char text[160];
    std::snprintf(text, sizeof text, "%s[%.17g, %.17g, %.17g, %.17g]", i ? ", " : "", c.normal.x(), c.normal.y(), c.normal.z(),
                  c.offset);
    out += text;
  }
  return out + "]";
}

/// The domain the sub-domains were optimized in: "hull", "data" or "mixed" (a data-domain
/// sub-domain that fell back to the hull beside others that did not).
std::string domainUsed(annealing::DomainMode asked, surface::Split split, const surface::Model& model) {
  using annealing::DomainMode;
  if (surface::shellDomain(asked, model.shells.size(), split == surface::Split::Patches) == DomainMode::Hull) return "hull";
  std::size_t fallbacks = 0;
  for (const auto& sh : model.shells) fallbacks += sh.stats.hull_fallback ? 1 : 0;
  return fallbacks == 0 ? "data" : (fallbacks == model.shells.size() ? "hull" : "mixed");
}

/// The input, the model's counts and errors, the steps and times of the optimizer.
void addModel(JsonObject& json, const surface::Reconstruction& r, const ReportRun& run) {
  const surface::Model& m = r.finest();
  const bool one = m.shells.size() == 1;
  const annealing::Statistics* st = one ? &m.shells[0].stats : nullptr;
  const double np = static_cast<double>(std::max<std::size_t>(m.points(), 1));
  double init_seconds = 0.0;
  bool stopped_by_time = false;
  for (const auto& sh : m.shells) {
    init_seconds += sh.stats.init_seconds;
    stopped_by_time = stopped_by_time || sh.stats.stopped_by_time;
  }
  const double anneal = m.annealSeconds();
  json.add("input_points", count(run.loaded_points + run.load_skipped + run.class_skipped))
      .add("skipped_points", count(run.load_skipped + r.skipped_points))
      .add("class_skipped_points", count(run.class_skipped))
      .add("vertex_attributes", run.vertex_attributes)
      .add("points", count(m.points()))
      .add("vertices", count(m.vertices.size()))
      .add("triangles", count(m.triangles.size()))
      .add("initial_error", m.initialError())
      .add("final_error", m.finalError())
      .add("initial_rms", std::sqrt(m.initialError() / np))
      .add("final_rms", std::sqrt(m.finalError() / np))
      .add("final_max", m.finalMax())
      .add("iterations", m.iterations())
      .add("requested_iterations", r.requested_iterations)  // per sub-domain; -1: each its own automatic count
      .add("iterations_automatic", r.iterations_automatic)
      .add("steps_per_level", one ? st->steps_per_temperature : std::int64_t{-1})  // -1: per sub-domain
      .add("stopped_by_time", stopped_by_time)
      .add("accepted", m.accepted())
      // One field: the optimizer's time; a split: the whole reconstruction's.
      .add("seconds", one ? st->seconds : r.seconds_cutting + r.seconds_optimizing + r.seconds_stitching)
      .add("init_seconds", init_seconds)
      .add("anneal_seconds", anneal)
      .add("iterations_per_second", anneal > 0.0 ? static_cast<double>(m.iterations()) / anneal : 0.0)
      .add("initial_temperature", one ? st->initial_temperature : kNoValue)
      .add("level_errors", one ? st->level_errors : std::vector<double>{});
}

/// The 3D distances of the finest mesh as written, both directions (null without an evaluation).
void addEvaluation(JsonObject& json, const ReportRun& run) {
  json.add("evaluated", run.evaluation != nullptr).add("evaluate_ms", run.evaluate_ms);
  addDistances(json, run.evaluation);
}

/// The parameters as used.
void addParameters(JsonObject& json, const ReconstructSettings& s) {
  const annealing::Options& a = s.options.annealing;
  json.add("seed", static_cast<std::uint64_t>(a.seed))
      .add("quality", annealing::toString(a.quality.value_or(annealing::Quality::Default)))
      .add("seconds_budget", a.seconds.value_or(kNoValue))  // null: none
      .add("init", annealing::toString(a.init))
      .add("heights", annealing::toString(a.heights))
      .add("domain", annealing::toString(a.domain))
      .add("height_prior", a.height_prior)
      .add("forced", s.options.force)
      .add("max_error", s.options.max_error ? *s.options.max_error : -1.0)  // -1: off
      .add("max_error_norm", annealing::toString(s.options.max_error_norm))
      .add("move_vertex", a.move_vertex)
      .add("local_factor", a.local_factor.value_or(-1.0))  // -1: automatic
      .add("cooling", a.cooling)
      .add("steps_per_temperature", a.steps_per_temperature.value_or(std::int64_t{-1}))  // -1: automatic
      .add("start_acceptance", a.start_acceptance.value_or(-1.0))  // -1: automatic
      .add("start_temperature_factor", a.start_temperature_factor.value_or(-1.0))  // -1: automatic
      .add("refit_every", a.refit_every)
      .add("budget", annealing::toString(s.options.budget_rule));
}

/// The projection of one field, the times of the stages, the hierarchy.
void addStages(JsonObject& json, const ReconstructSettings& s, const surface::Reconstruction& r, const ReportRun& run) {
  const surface::Model& m = r.finest();
  const bool one = m.shells.size() == 1;
  json.add("domain_used", domainUsed(s.options.annealing.domain, r.split, m))
      .add("plane_source", one && r.split == surface::Split::None ? m.shells[0].plane_name : planeSource(s))
      .add("plane", one ? vec(m.shells[0].plane) : std::vector<double>{})
      .add("plane_origin", one ? vec(m.shells[0].frame.origin) : std::vector<double>{})
      .add("float64", run.float64)
      .add("load_ms", run.load_ms)
      .add("project_ms", 1000.0 * r.seconds_cutting)
      .add("optimize_ms", 1000.0 * r.seconds_optimizing)
      .add("save_ms", run.save_ms)
      .add("cutting_seconds", r.seconds_cutting)
      .add("optimizing_seconds", r.seconds_optimizing)
      .add("stitching_seconds", r.seconds_stitching);
  std::vector<double> vertices, errors, boundary;
  for (const surface::Model& level : r.levels) {
    vertices.push_back(static_cast<double>(level.vertices.size()));
    errors.push_back(level.finalError());
    boundary.push_back(static_cast<double>(level.stitch.boundary_edges));
  }
  json.add("hierarchy_vertices", vertices).add("hierarchy_final_errors", errors).add("hierarchy_boundary_edges", boundary);
}

/// The split and the stitching.
void addSplit(JsonObject& json, const ReconstructSettings& s, const surface::Reconstruction& r) {
  const stitching::StitchResult& st = r.finest().stitch;
  json.add("cuts_source", cutsSource(s))
      .add("split", reportSplitName(r.split))
      .raw("split_trials", trialsJson(r.trials))
      .add("strip_triangles", count(st.strip_triangles))
      .add("gap_triangles", count(st.gap_triangles))
      .add("skipped_fill_triangles", count(st.skipped_triangles))
      .add("flattened_tents", count(st.flattened_tents))
      .add("fill_flips", count(st.fill_flips))
      .add("open_sheet", r.open_sheet)
      .add("boundary_edges", count(st.boundary_edges))
      .add("non_manifold_edges", count(st.non_manifold_edges))
      .add("non_manifold_vertices", count(st.non_manifold_vertices))
      .add("orientation_conflicts", count(st.orientation_conflicts))
      .add("components", count(st.components))
      .raw("cuts", cutsJson(r.cuts))
      .raw("shells", shellsJson(r.finest()));
}

}  // namespace

evaluation::Evaluation evaluateWritten(const std::vector<Eigen::Vector3d>& points, const surface::Model& model, bool float64) {
  evaluation::Options options;
  options.vertical = false;
  return evaluation::evaluateMesh(points, io::makeMesh(model.vertices, model.triangles, float64), options);
}

std::string reportSplitName(surface::Split split) {
  if (split == surface::Split::None) return "one field";
  if (split == surface::Split::Given) return "given cuts";
  return surface::toString(split);
}

std::string buildReport(const ReconstructSettings& settings, const surface::Reconstruction& result, const ReportRun& run) {
  JsonObject json;
  json.add("input", settings.input).add("output", run.output);
  addModel(json, result, run);
  addEvaluation(json, run);
  addParameters(json, settings);
  addStages(json, settings, result, run);
  addSplit(json, settings, result);
  return json.str();
}

const std::vector<std::string>& reportKeys() {
  static const std::vector<std::string> keys = {
      "input", "output", "input_points", "skipped_points", "class_skipped_points", "vertex_attributes", "points",
      "vertices", "triangles", "initial_error",
      "final_error", "initial_rms", "final_rms", "final_max", "iterations", "requested_iterations",
      "iterations_automatic", "steps_per_level", "stopped_by_time", "accepted", "seconds", "init_seconds", "anneal_seconds", "iterations_per_second",
      "initial_temperature", "level_errors", "evaluated", "evaluate_ms", "diagonal", "rms_cloud_to_mesh",
      "mean_cloud_to_mesh", "p95_cloud_to_mesh", "max_cloud_to_mesh", "rms_mesh_to_cloud", "mean_mesh_to_cloud",
      "p95_mesh_to_cloud", "max_mesh_to_cloud", "hausdorff", "two_sided_rms", "median_spacing",
      "mesh_to_cloud_rms_in_spacings", "percent_of_diagonal", "seed", "quality", "seconds_budget", "init", "heights", "domain", "height_prior",
      "forced", "max_error", "max_error_norm", "move_vertex", "local_factor", "cooling", "steps_per_temperature",
      "start_acceptance", "start_temperature_factor", "refit_every", "budget", "domain_used", "plane_source", "plane", "plane_origin", "float64", "load_ms",
      "project_ms", "optimize_ms", "save_ms", "cutting_seconds", "optimizing_seconds", "stitching_seconds",
      "hierarchy_vertices", "hierarchy_final_errors", "hierarchy_boundary_edges", "cuts_source", "split",
      "split_trials", "strip_triangles", "gap_triangles", "skipped_fill_triangles", "flattened_tents", "fill_flips", "open_sheet", "boundary_edges",
      "non_manifold_edges", "non_manifold_vertices", "orientation_conflicts", "components", "cuts", "shells"};
  return keys;
}

}  // namespace olsa::tools
