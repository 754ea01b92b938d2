#include "reconstruct_settings.h"

#include "load_points.h"
#include "paths.h"

#include <olsa/annealing/options.h>
#include <olsa/annealing/parallel.h>
#include <olsa/io/cloud_io.h>
#include <olsa/segmentation/half_space_cuts.h>

#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace olsa::tools {

namespace {

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

/// "fast 0.25, default 1, best 8": each preset's factor on the automatic step count.
std::string qualityFactors() {
  std::string text;
  for (const auto q : {annealing::Quality::Fast, annealing::Quality::Default, annealing::Quality::Best})
    text += std::string(text.empty() ? "" : ", ") + annealing::toString(q) + " " + number(annealing::qualityFactor(q));
  return text;
}

/// The optimizer's options (one table row each).
void declareAnnealingOptions(Options& options) {
  const annealing::Options defaults;
  options.value("-vertices", "N", "exact vertex count of the mesh (default " + std::to_string(defaults.vertices) + ")");
  options.value("-iterations", "K",
                "annealing steps (default: automatic, from the vertex count: " +
                    std::to_string(annealing::defaultIterations(100)) + " for 100, " +
                    std::to_string(annealing::defaultIterations(400)) + " for 400, " +
                    std::to_string(annealing::defaultIterations(2000)) +
                    " for 2000; with -cuts and several sub-domains: per sub-domain, the count of its share of the vertices, at least " +
                    std::to_string(surface::ReconstructOptions{}.sub_domain_min_iterations) + ")");
  options.value("-quality", "fast|default|best",
                "preset of the automatic step count: " + qualityFactors() +
                    " times it; -iterations overrides it; with -seconds its count caps the steps (default default)");
  options.value("-seconds", "S",
                "time budget of the optimization in seconds, anytime: temperature levels sized from the measured "
                "step rate, then on, colder, until S (or the -quality count; best's without -quality), then the "
                "usual end; without -seconds, -iterations <iterations> -steps_per_temperature <steps_per_level> "
                "from the report give the same mesh; with -cuts the sub-domains share S by vertices and threads; "
                "not with -levels or -max_error (default: none)");
  options.value("-seed", "S", "random seed, the same seed gives the same mesh (default " + std::to_string(defaults.seed) + ")");
  options.value("-move_vertex", "P",
                "probability that a step moves a vertex, else it swaps an edge (default " + number(defaults.move_vertex) + ")");
  options.value("-local_factor", "F",
                "move a vertex anywhere when its platelet error < F * E, else locally (default: automatic, from the vertex count)");
  options.value("-cooling", "C", "temperature factor between levels, in (0, 1) (default " + number(defaults.cooling) + ")");
  options.value("-steps_per_temperature", "M", "steps per temperature level (default: automatic = iterations / 100)");
  options.value("-start_acceptance", "P",
                "start temperature: the one at which the sampled bad steps are accepted with mean probability P, in (0, 1) "
                "(default: automatic, 0.5 for -init random as in the paper, lower for greedy)");
  options.value("-start_temperature_factor", "F", "multiplies the start temperature (default 1)");
  options.value("-refit_every", "K",
                "global least-squares height refit every K steps (default " + std::to_string(defaults.refit_every) +
                    (defaults.refit_every == 0 ? ": at the end only)" : ")"));
  options.value("-init", "random|greedy|greedy_max",
                "start: random sites, greedy insertion, or largest residual first (default " +
                    std::string(annealing::toString(defaults.init)) + ")");
  options.value("-heights", "lsq|data",
                "vertex heights: least squares, or the data heights they sit on (default " +
                    std::string(annealing::toString(defaults.heights)) + ")");
  options.value("-height_prior", "W",
                "least-squares heights: weight of the pull toward the data heights, 0 = pure least squares (default " +
                    number(defaults.height_prior) + ")");
  options.value("-domain", "auto|hull|data",
                "which triangles are surface: hull, the convex hull of the projected points (the paper); data, only "
                "those whose surface lies near the data, with the vertices spent on them: gaps, holes, concave "
                "outlines and occlusion jumps stay open; auto, data for one height field and for surface "
                "patches (-cuts patches, and auto where it keeps them), hull for half-space cuts (default " +
                    std::string(annealing::toString(defaults.domain)) + ")");
}

/// The vertex-count modes, the projection and the split.
void declarePipelineOptions(Options& options) {
  options.value("-levels", "V1,V2,...",
                "multiresolution hierarchy: one mesh per vertex count, written as <stem>_<V><ext>, each level's "
                "vertices containing the previous level's (default: off, one mesh)");
  options.value("-max_error", "e",
                "error-bounded mode: the smallest vertex count whose vertical error is at most e, found through a "
                "hierarchy (default: off, -vertices decides)");
  options.value("-max_error_norm", "rms|max", "the error -max_error bounds: RMS or largest |residual| (default rms)");
  options.flag("-force",
               "optimize even if the cloud folds over its projection plane (default: refuse it, naming where it folds)");
  options.value("-plane", "auto|lsq|a,b,c,d",
                "the projection plane: auto, the least-squares plane unless the plane normal to a coordinate axis "
                "folds clearly less over it (a range scan in its scanner's frame, an airborne tile); lsq, the "
                "least-squares plane (the paper's); or a*x+b*y+c*z+d=0, the mesh faces (a,b,c) (default: auto)");
  options.flag("-viewpoint",
               "project along the .pcd VIEWPOINT orientation*(0,0,1), mesh facing the sensor (default: off)");
  options.value("-cuts", "auto|halfspaces|patches|file",
                "cut the cloud into height-field sub-domains, optimize each, stitch the shells into one mesh: "
                "'halfspaces' chooses half-space cuts; 'patches' splits it into connected patches facing one of six "
                "directions, from the cloud's normals if it has them; 'auto' keeps one field if the cloud is one, "
                "else runs the patches and keeps them if they give one closed component, else also the half-spaces "
                "and keeps the model with fewer components, then fewer boundary edges (patches at a tie); a file gives "
                "one cut per line as 'a b c d' (a*x+b*y+c*z+d >= 0) or 'px py pz nx ny nz' (default: none, one height field)");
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
}

/// The files written and what is printed.
void declareOutputOptions(Options& options) {
  options.flag("-ascii", "write ASCII PLY or STL (default: binary little-endian; .obj, .vtk and .off are text)");
  options.value("-report", "file.json", "write the statistics as JSON, atomically (default: no report)");
  options.value("-svg", "file.svg",
                "draw the triangulation in the projection plane over the points, each triangle coloured by its RMS "
                "residual (viridis, log scale), SVG (default: no picture)");
  options.value("-plot", "file.svg",
                "plot E relative to the start per temperature level, log y axis, SVG (default: no plot)");
  options.flag("-normals",
               "write the mesh's vertex normals in .ply and .vtk too (default: only in .obj, where faces refer to them)");
  options.flag("-no_attributes",
               "write positions only: no vertex colours or intensities from the cloud's, no normals (default: the "
               "cloud's colours and intensities, each vertex the mean over the points nearest to it)");
  options.flag("-no_evaluate",
               "skip measuring the mesh written against the points (3D distances both ways, as olsa_evaluate; "
               "the report's distance keys are then null) (default: measure it)");
  options.flag("-quiet", "print nothing but errors (default: print every stage and a summary)");
}

/// Reads option `name` with `parse` into `out` when given; false (and `error` naming the
/// option and `need`) when it does not parse or `valid` rejects it.
template <class T, class Parse, class Valid>
bool readValue(const Options& options, const char* name, T& out, const Parse& parse, const Valid& valid, const char* need,
               std::string& error) {
  if (!options.has(name)) return true;
  if (parse(options.valueOf(name), out) && valid(out)) return true;
  error = std::string(name) + " " + need + ", got '" + options.valueOf(name) + "'";
  return false;
}

/// An option whose absence means "automatic": read into `out` only when given.
template <class T, class Parse, class Valid>
bool readOptional(const Options& options, const char* name, std::optional<T>& out, const Parse& parse, const Valid& valid,
                  const char* need, std::string& error) {
  T value{};
  if (!options.has(name)) return true;
  if (!readValue(options, name, value, parse, valid, need, error)) return false;
  out = value;
  return true;
}

/// An enum option read with its parse function (the CLI words).
template <class Enum, class Parse>
bool readWord(const Options& options, const char* name, Enum& out, const Parse& parse, const char* need, std::string& error) {
  return readValue(options, name, out,
                   [&parse](const std::string& text, Enum& value) {
                     const auto parsed = parse(text);
                     if (parsed) value = *parsed;
                     return parsed.has_value();
                   },
                   [](const Enum&) { return true; }, need, error);
}

template <class Int>
bool parseInt(const std::string& text, Int& out) { return Options::parseInteger(text, out); }
bool parseReal(const std::string& text, double& out) { return Options::parseDouble(text, out); }

/// A -quality word as the optional preset it sets.
std::optional<std::optional<annealing::Quality>> parseQualityWord(std::string_view word) {
  const std::optional<annealing::Quality> quality = annealing::parseQuality(word);
  if (!quality) return std::nullopt;
  return std::optional<annealing::Quality>(quality);
}

/// The optimizer's values.
bool readAnnealing(const Options& o, annealing::Options& a, std::string& e) {
  auto any = [](const auto&) { return true; };
  return readValue(o, "-vertices", a.vertices, parseInt<std::int32_t>, [](std::int32_t v) { return v >= 3; },
                   "needs an integer >= 3", e) &&
         readOptional(o, "-iterations", a.iterations, parseInt<std::int64_t>, [](std::int64_t v) { return v >= 0; },
                   "needs an integer >= 0", e) &&
         readOptional(o, "-seconds", a.seconds, parseReal, [](double v) { return v > 0.0; }, "needs a number of seconds > 0", e) &&
         readWord(o, "-quality", a.quality, parseQualityWord, "needs fast, default or best", e) &&
         readValue(o, "-seed", a.seed, parseInt<std::uint64_t>, any, "needs an unsigned 64-bit integer", e) &&
         readValue(o, "-move_vertex", a.move_vertex, parseReal, [](double v) { return v >= 0.0 && v <= 1.0; },
                   "needs a probability in [0, 1]", e) &&
         readOptional(o, "-local_factor", a.local_factor, parseReal, [](double v) { return v >= 0.0; }, "needs a number >= 0", e) &&
         readValue(o, "-cooling", a.cooling, parseReal, [](double v) { return v > 0.0 && v < 1.0; }, "needs a number in (0, 1)", e) &&
         readOptional(o, "-steps_per_temperature", a.steps_per_temperature, parseInt<std::int64_t>,
                   [](std::int64_t v) { return v >= 1; }, "needs an integer >= 1", e) &&
         readOptional(o, "-start_acceptance", a.start_acceptance, parseReal, [](double v) { return v > 0.0 && v < 1.0; },
                   "needs a number in (0, 1)", e) &&
         readOptional(o, "-start_temperature_factor", a.start_temperature_factor, parseReal, [](double v) { return v > 0.0; },
                   "needs a number > 0", e) &&
         readValue(o, "-refit_every", a.refit_every, parseInt<std::int64_t>, [](std::int64_t v) { return v >= 0; },
                   "needs an integer >= 0", e) &&
         readWord(o, "-init", a.init, annealing::parseInitMode, "needs random, greedy or greedy_max", e) &&
         readValue(o, "-height_prior", a.height_prior, parseReal, [](double v) { return v >= 0.0; },
                   "needs a finite number >= 0", e) &&
         readWord(o, "-heights", a.heights, annealing::parseHeightMode, "needs lsq or data", e) &&
         readWord(o, "-domain", a.domain, annealing::parseDomainMode, "needs auto, hull or data", e);
}

/// Comma-separated, strictly increasing vertex counts >= 3.
bool parseLevels(const std::string& text, std::vector<std::int32_t>& levels) {
  levels.clear();
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    std::int32_t v = 0;
    if (!Options::parseInteger(std::string_view(text).substr(begin, end - begin), v) || v < 3 ||
        (!levels.empty() && v <= levels.back()))
      return false;
    levels.push_back(v);
    begin = end + 1;
  }
  return true;
}

/// -levels, -max_error, -max_error_norm and their exclusions.
bool readVertexMode(const Options& o, surface::ReconstructOptions& p, std::string& e) {
  double bound = 0.0;
  if (!readValue(o, "-max_error", bound, parseReal, [](double v) { return v >= 0.0; }, "needs a finite number >= 0", e))
    return false;
  if (o.has("-max_error")) {
    if (o.has("-vertices")) return (e = "-max_error chooses the vertex count itself: do not give -vertices too", false);
    p.max_error = bound;
  }
  if (!readValue(o, "-levels", p.levels, parseLevels, [](const auto&) { return true; },
                 "needs strictly increasing vertex counts >= 3 separated by commas", e))
    return false;
  if (o.has("-levels") && (o.has("-vertices") || o.has("-max_error")))
    return (e = "-levels sets the vertex counts itself: do not give -vertices or -max_error too", false);
  if (p.annealing.seconds && (o.has("-levels") || o.has("-max_error")))
    return (e = "-seconds plans the steps of one vertex count: do not give -levels or -max_error with it", false);
  if (!readWord(o, "-max_error_norm", p.max_error_norm, annealing::parseErrorNorm, "needs rms or max", e)) return false;
  if (o.has("-max_error_norm") && !o.has("-max_error")) return (e = "-max_error_norm needs -max_error", false);
  return true;
}

/// -plane, -viewpoint, -cuts, -budget, -estimate_normals, -trim, -threads and their exclusions.
bool readSplit(const Options& o, ReconstructSettings& s, std::string& e) {
  surface::ReconstructOptions& p = s.options;
  const std::string plane_word = o.has("-plane") ? o.valueOf("-plane") : std::string();
  if (plane_word == "auto") {
    p.plane = surface::PlaneChoice::automatic();
  } else if (plane_word == "lsq") {
    p.plane = surface::PlaneChoice::leastSquares();
  } else {
    std::vector<double> abcd;
    if (!readValue(o, "-plane", abcd, [](const std::string& text, std::vector<double>& v) { return Options::parseDoubleList(text, 4, v); },
                   [](const std::vector<double>& v) { return v[0] != 0.0 || v[1] != 0.0 || v[2] != 0.0; },
                   "needs auto, lsq or four finite numbers a,b,c,d with (a,b,c) != 0", e))
      return false;
    if (o.has("-plane")) p.plane = surface::PlaneChoice::fromPlane(Eigen::Vector4d(abcd[0], abcd[1], abcd[2], abcd[3]));
  }
  s.viewpoint = o.has("-viewpoint");
  if (s.viewpoint && o.has("-plane")) return (e = "-plane and -viewpoint exclude each other", false);
  if (o.has("-cuts")) {
    s.cuts = o.valueOf("-cuts");
    if (s.cuts.empty() || s.cuts.front() == '-')
      return (e = "-cuts needs auto, halfspaces, patches or a cut file, got '" + s.cuts + "'", false);
    for (const char* other : {"-plane", "-viewpoint", "-svg", "-plot"})
      if (o.has(other)) return (e = std::string("-cuts cannot be combined with ") + other + " (yet)", false);
  }
  if (!readWord(o, "-budget", p.budget_rule, annealing::parseBudgetRule, "needs points or area", e)) return false;
  if (o.has("-budget") && !o.has("-cuts"))
    return (e = "-budget splits the vertices over the sub-domains of -cuts: give -cuts too", false);
  s.estimate_normals = o.has("-estimate_normals");
  if (s.estimate_normals && s.cuts != "patches" && s.cuts != "auto")
    return (e = "-estimate_normals is for -cuts patches or auto", false);
  if (o.has("-trim")) {
    const std::string& v = o.valueOf("-trim");
    double share = 0.0;
    if (v == surface::toString(surface::Trim::Never)) {
      p.trim = surface::Trim::Never;
    } else if (Options::parseDouble(v, share) && share > 0.0 && share <= 1.0) {
      p.trim = surface::Trim::Always;
      p.trim_options.min_coverage = share;
    } else {
      return (e = "-trim needs off or a coverage share in (0, 1], got '" + v + "'", false);
    }
    if (!o.has("-cuts")) return (e = "-trim trims the shells of -cuts: give -cuts too", false);
  }
  p.force = o.has("-force");
  return readValue(o, "-threads", p.threads, parseInt<unsigned>, [](unsigned) { return true; }, "needs an integer >= 0", e);
}

/// -report, -svg, -plot, -quiet, -ascii.
bool readOutputs(const Options& o, ReconstructSettings& s, std::string& e) {
  s.quiet = o.has("-quiet");
  s.binary = !o.has("-ascii");
  s.evaluate = !o.has("-no_evaluate");
  s.attributes = !o.has("-no_attributes");
  s.normals = o.has("-normals");
  if (s.normals && !s.attributes) return (e = "-normals and -no_attributes exclude each other", false);
  if (o.has("-report")) {
    s.report = o.valueOf("-report");
    if (s.report.empty()) return (e = "-report needs a file name", false);
  }
  for (const char* name : {"-svg", "-plot"}) {
    if (!o.has(name)) continue;
    std::string& path = std::string_view(name) == "-svg" ? s.svg : s.plot;
    path = o.valueOf(name);
    if (path.empty() || path.front() == '-')  // "-svg -quiet": the option's value is missing
      return (e = std::string(name) + " needs a file name, got '" + path + "'", false);
  }
  return true;
}

}  // namespace

void declareReconstructOptions(Options& options) {
  options.flag("-h", "print this help and exit");
  declareClassesOption(options);
  declareAnnealingOptions(options);
  declarePipelineOptions(options);
  declareOutputOptions(options);
}

bool readReconstructSettings(const Options& options, ReconstructSettings& s, std::string& error) {
  return readAnnealing(options, s.options.annealing, error) && readVertexMode(options, s.options, error) &&
         readOutputs(options, s, error) && readSplit(options, s, error) &&
         readClassesOption(options, s.input, s.load, error);
}

bool completeSettings(ReconstructSettings& s, std::string& error) {
  surface::ReconstructOptions& p = s.options;
  if (s.viewpoint) {
    Eigen::Vector3d view;
    if (!io::readSensorViewDirection(s.input, view, &error)) return false;
    p.plane = surface::PlaneChoice::fromViewDirection(view);
  }
  if (s.cuts.empty()) return true;
  if (const auto split = surface::parseSplit(s.cuts); split && *split != surface::Split::None && *split != surface::Split::Given) {
    p.split = *split;
    return true;
  }
  std::ifstream in(s.cuts, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (!in || isDirectory(s.cuts)) return (error = s.cuts + ": cannot read the cut file", false);
  try {
    p.cuts = segmentation::parseCuts(buffer.str());
  } catch (const std::invalid_argument& e) {
    return (error = s.cuts + ": " + e.what(), false);
  }
  p.split = surface::Split::Given;
  return true;
}

std::string cutsSource(const ReconstructSettings& s) {
  if (s.cuts.empty()) return "none";
  if (s.options.split == surface::Split::Patches)
    return s.options.normals.empty() ? "patches (estimated normals)" : "patches (the cloud's normals)";
  return s.cuts;
}

std::string planeSource(const ReconstructSettings& s) {
  if (!s.cuts.empty()) return "per sub-domain";
  return s.options.plane.describe();
}

}  // namespace olsa::tools
