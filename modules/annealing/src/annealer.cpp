// Simulated annealing of a linear spline (paper section 3, Algorithms 1 and 2).
#include <olsa/annealing/approximate.h>
#include "spline_model.h"
#include "location_hints.h"

#include "initial_configuration.h"
#include "flat_hull.h"
#include "random.h"
#include "surface_budget.h"
#include "surface_support.h"
#include "point_sample.h"
#include "temperature.h"
#include "time_budget.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace olsa::annealing {

// The knee of E against steps on the shared scans (docs/benchmarks.md, "Time to quality"): more
// vertices need more steps per vertex.
std::int64_t defaultIterations(std::int32_t vertices, std::int64_t min_iterations) {
  const std::int64_t floor = std::max<std::int64_t>(min_iterations, 0);
  const double v = static_cast<double>(std::max(vertices, 0));
  const double growth = std::pow(std::max(1.0, v / static_cast<double>(kStepsGrowFrom)), kStepsGrowth);
  const double steps = static_cast<double>(kDefaultStepsPerVertex) * v * growth;
  const std::int64_t cap = std::max<std::int64_t>(floor, kMaxDefaultIterations);
  return steps >= static_cast<double>(cap) ? cap : std::max<std::int64_t>(floor, std::llround(steps));
}

namespace {

// The start temperature's mean acceptance of bad steps: the paper's 1/2 from a random start; a
// greedy start is already good, and a hot start would first undo it (docs/benchmarks.md).
constexpr double kRandomStartAcceptance = 0.5;
constexpr double kGreedyStartAcceptance = 0.3;
// Temperature levels of the automatic schedule (Options::steps_per_temperature).
constexpr std::int64_t kAutomaticLevels = 100;
// Places tried for each vertex the data domain spends (spendBudgetOnSurface): few for the start,
// which the annealing reworks; many where the tail and the end place the last vertices.
constexpr std::size_t kStartSpendCandidates = 16;
constexpr std::size_t kTailSpendCandidates = 96;

using detail::Clock;
using detail::Deadline;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::size_t countDistinct(std::vector<Point2> sites) {
  std::sort(sites.begin(), sites.end(), geometry::lexLess);
  return static_cast<std::size_t>(std::unique(sites.begin(), sites.end()) - sites.begin());
}

/// Options::outline_sites: finite, distinct, counter-clockwise and convex, winding once (its
/// strict corners are those of its convex hull), with a greedy start and the hull domain.
void validateOutline(const Options& o) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("olsa: invalid outline: " + what); };
  const std::vector<Point2>& q = o.outline_sites;
  if (q.empty() && o.outline_heights.empty()) return;
  if (q.size() != o.outline_heights.size()) bad("outline_sites and outline_heights differ in size");
  if (q.size() < 3) bad("fewer than 3 vertices");
  for (std::size_t i = 0; i < q.size(); ++i)
    if (!std::isfinite(q[i].x) || !std::isfinite(q[i].y) || !std::isfinite(o.outline_heights[i]))
      bad("vertex " + std::to_string(i) + " is not finite");
  if (countDistinct(q) != q.size()) bad("two vertices coincide");
  std::size_t corners = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const int turn = geometry::orient2d(q[(i + q.size() - 1) % q.size()], q[i], q[(i + 1) % q.size()]);
    if (turn < 0) bad("not convex and counter-clockwise at vertex " + std::to_string(i));
    if (turn > 0) ++corners;
  }
  if (corners != triangulation::strictConvexHull(q).size()) bad("it winds more than once");
  if (o.init == InitMode::Random) bad("it needs a greedy start (init greedy or greedy_max)");
  if (o.domain == DomainMode::Data) bad("it needs the hull domain");
}

void validate(const SubDomain& d, const Options& o) {
  if (d.sites.size() != d.heights.size())
    throw std::invalid_argument("olsa: " + std::to_string(d.sites.size()) + " sites but " +
                                std::to_string(d.heights.size()) + " heights");
  if (d.sites.size() < 3) throw std::invalid_argument("olsa: need at least 3 points, got " + std::to_string(d.sites.size()));
  if (d.sites.size() > 0xFFFFFFF0u) throw std::invalid_argument("olsa: too many points for one sub-domain");
  for (std::size_t i = 0; i < d.sites.size(); ++i)
    if (!std::isfinite(d.sites[i].x) || !std::isfinite(d.sites[i].y) || !std::isfinite(d.heights[i]))
      throw std::invalid_argument("olsa: point " + std::to_string(i) + " is not finite");
  auto bad = [](const std::string& what) { throw std::invalid_argument("olsa: invalid option: " + what); };
  if (!(o.move_vertex >= 0.0 && o.move_vertex <= 1.0)) bad("move_vertex must lie in [0, 1]");
  if (!(o.cooling > 0.0 && o.cooling < 1.0)) bad("cooling must lie in (0, 1)");
  if (o.iterations && *o.iterations < 0) bad("iterations must be >= 0");
  if (o.steps_per_temperature && *o.steps_per_temperature <= 0) bad("steps_per_temperature must be > 0");
  if (o.local_factor && !(*o.local_factor >= 0.0)) bad("local_factor must be >= 0");
  if (o.start_temperature_factor && !(*o.start_temperature_factor > 0.0)) bad("start_temperature_factor must be > 0");
  if (o.start_acceptance && !(*o.start_acceptance > 0.0 && *o.start_acceptance < 1.0))
    bad("start_acceptance must lie in (0, 1)");
  if (o.trial_steps < 1) bad("trial_steps must be >= 1");
  if (o.sample_per_vertex < 0) bad("sample_per_vertex must be >= 0");
  if (!(o.tail_share >= 0.0 && o.tail_share <= 1.0)) bad("tail_share must lie in [0, 1]");
  if (o.seconds && !(*o.seconds > 0.0 && std::isfinite(*o.seconds))) bad("seconds must be a finite number > 0");
  if (!(o.height_prior >= 0.0) || !std::isfinite(o.height_prior)) bad("height_prior must be a finite value >= 0");
  if (o.refit_every < 0 && o.refit_every != kRefitEveryLevel) bad("refit_every must be >= 0, or kRefitEveryLevel");
  if (o.fixed_sites.size() != o.fixed_heights.size()) bad("fixed_sites and fixed_heights differ in size");
  for (std::size_t i = 0; i < o.fixed_sites.size(); ++i)
    if (!std::isfinite(o.fixed_sites[i].x) || !std::isfinite(o.fixed_sites[i].y) || !std::isfinite(o.fixed_heights[i]))
      bad("fixed site " + std::to_string(i) + " is not finite");
  validateOutline(o);
}

/// The output arrays of the model's current state: its surface triangles (all of them with the
/// hull domain) and the vertices they use; the other triangles by their corners.
Result extract(const SplineModel& model, bool data_domain) {
  Result r;
  const Triangulation& tri = model.triangulation();
  const std::vector<char> used = data_domain ? usedBySurface(model) : std::vector<char>(tri.vertexSlots(), 1);
  std::vector<std::int32_t> index(tri.vertexSlots(), kNone);
  for (std::int32_t v = 0; v < tri.vertexSlots(); ++v) {
    if (!tri.vertexAlive(v) || !used[v]) continue;
    index[v] = static_cast<std::int32_t>(r.sites.size());
    r.sites.push_back(tri.site(v));
    r.heights.push_back(model.height(v));
  }
  for (std::int32_t t = 0; t < tri.triangleSlots(); ++t) {
    if (!tri.triangleAlive(t)) continue;
    if (data_domain && !model.isSurface(t)) {
      r.removed_triangles.push_back({tri.site(tri.origin(3 * t)), tri.site(tri.origin(3 * t + 1)), tri.site(tri.origin(3 * t + 2))});
      continue;
    }
    r.triangles.push_back({index[tri.origin(3 * t)], index[tri.origin(3 * t + 1)], index[tri.origin(3 * t + 2)]});
    const TriangleFit fit = model.fitTriangle(t);
    r.triangle_errors.push_back(fit.sse);
    r.triangle_points.push_back(model.buckets().points(t).size());
  }
  return r;
}

/// One configuration change (Algorithm 2) applied inside an open step. Returns the vertex whose
/// height must be settled (kNone for a swap), or sets `applied` false when nothing changed.
class Stepper {
 public:
  Stepper(SplineModel& model, const SubDomain& domain, const Options& options, double local_factor, Random& random,
          std::int32_t fixed_vertices)
      : fixed_vertices_(fixed_vertices),
        model_(model),
        domain_(domain),
        options_(options),
        local_factor_(local_factor),
        random_(random),
        hints_(model.triangulation(), model.triangulation().vertexCount()) {}

  /// Applies a random change; false if the chosen change was not possible (the step is void).
  bool change(std::int32_t& moved) {
    Triangulation& tri = model_.triangulation();
    moved = kNone;
    if (random_.uniform() < options_.move_vertex) {
      const std::int32_t v = randomMovableVertex();
      if (v == kNone) return false;
      const bool interior = tri.kind(v) == triangulation::VertexKind::Interior;
      const bool global = !interior || model_.plateletError(v) < local_factor_ * model_.error();
      if (!global) {
        triangulation::BucketPoint point;
        if (randomPointInPlatelet(v, point)) {
          // With least-squares heights the target need not be a data site: go a uniform fraction of
          // the way to the sampled point, so small adjustments are proposed as often as big ones
          // (measured on top2/samp11 at 400 and 1000 vertices: 4-19 % lower E than jumping to the point).
          Point2 target = point.site();
          if (options_.heights == HeightMode::LeastSquares) {
            const Point2 from = tri.site(v);
            const double u = 1.0 - random_.uniform();  // (0, 1]
            target = {from.x + u * (target.x - from.x), from.y + u * (target.y - from.y)};
          }
          if (!tri.slideVertex(v, target) || model_.misplaced(v)) return false;
          if (options_.move_vertex == 1.0) tri.restoreDelaunay();
          model_.setHeight(v, point.value, point.value);
          moved = v;
          return true;
        }
        // No point in the platelet to slide to: move globally instead.
      }
      // Target: a random point of a triangle drawn with probability proportional to its error, so
      // vertices are proposed where the error is (measured against uniformly random data points:
      // E -35 % to -50 % on top2/bun045 at 1000 vertices, -4 % on samp11 at 400). Uniform when
      // E = 0.
      Point2 site;
      double z;
      const std::int32_t drawn = model_.sampleTriangleByError(random_.uniform());
      if (drawn != kNone && !model_.buckets().points(drawn).empty()) {
        const auto& pts = model_.buckets().points(drawn);
        const auto& p = pts[static_cast<std::size_t>(random_.below(pts.size()))];
        site = p.site();
        z = p.value;
      } else {
        const auto point = static_cast<std::size_t>(random_.below(domain_.sites.size()));
        site = domain_.sites[point];
        z = domain_.heights[point];
      }
      if (!tri.moveVertex(v, site, hints_.hint(site)) || model_.misplaced(v)) return false;
      hints_.remember(site, tri.vertexEdge(v) / 3);
      model_.setHeight(v, z, z);
      moved = v;
      return true;
    }
    const std::int32_t e = randomInteriorEdge();
    if (e == kNone) return false;
    // The new edge must not join two crowded vertices (see SplineModel::crowded).
    if (model_.tooClose(tri.site(tri.origin(Triangulation::prev(e))), tri.site(tri.origin(Triangulation::prev(tri.twin(e))))))
      return false;
    return tri.flipEdge(e);
  }

 private:
  std::int32_t randomMovableVertex() {
    const Triangulation& tri = model_.triangulation();
    for (int tries = 0; tries < 32; ++tries) {
      // Ids below fixed_vertices_ are the start vertices (corners and fixed sites): never moved.
      const auto movable = static_cast<std::uint64_t>(tri.vertexSlots() - fixed_vertices_);
      if (movable == 0) return kNone;
      const auto v = fixed_vertices_ + static_cast<std::int32_t>(random_.below(movable));
      if (tri.vertexAlive(v) && tri.kind(v) != triangulation::VertexKind::Corner) return v;
    }
    return kNone;
  }

  std::int32_t randomInteriorEdge() {
    const Triangulation& tri = model_.triangulation();
    for (int tries = 0; tries < 32; ++tries) {
      const auto e = static_cast<std::int32_t>(random_.below(3 * static_cast<std::uint64_t>(tri.triangleSlots())));
      if (tri.triangleAlive(e / 3) && tri.twin(e) != kNone) return e;
    }
    return kNone;
  }

  /// A uniformly chosen data point of v's star that does not sit on v.
  bool randomPointInPlatelet(std::int32_t v, triangulation::BucketPoint& point) {
    const Triangulation& tri = model_.triangulation();
    tri.outgoingEdges(v, star_);
    std::size_t total = 0;
    for (const std::int32_t e : star_) total += model_.buckets().points(e / 3).size();
    if (total == 0) return false;
    std::size_t k = static_cast<std::size_t>(random_.below(total));
    for (const std::int32_t e : star_) {
      const auto& pts = model_.buckets().points(e / 3);
      if (k < pts.size()) {
        if (pts[k].site() == tri.site(v)) return false;
        point = pts[k];
        return true;
      }
      k -= pts.size();
    }
    return false;
  }

  std::int32_t fixed_vertices_;
  SplineModel& model_;
  const SubDomain& domain_;
  const Options& options_;
  double local_factor_;
  Random& random_;
  triangulation::LocationHints hints_;
  std::vector<std::int32_t> star_;
};

}  // namespace

namespace {

/// Appends the fixed sites to the start; each must lie in the closed convex polygon `corners`
/// (counter-clockwise). Then checks that V covers the start and that `places` (the distinct sites
/// a vertex can take) cover V.
void addFixedSitesAndCheckBudget(const std::vector<Point2>& corners, const Options& options, std::size_t places,
                                 StartVertices& start) {
  for (std::size_t i = 0; i < options.fixed_sites.size(); ++i) {
    const Point2& p = options.fixed_sites[i];
    for (std::size_t k = 0; k < corners.size(); ++k)
      if (geometry::orient2d(corners[k], corners[(k + 1) % corners.size()], p) < 0)
        throw std::invalid_argument("olsa: fixed site " + std::to_string(i) + " lies outside the " +
                                    (start.outline > 0 ? "outline" : "convex hull of the data"));
    start.sites.push_back(p);
    start.heights.push_back(options.fixed_heights[i]);
  }
  const std::int32_t V = options.vertices;
  const std::size_t start_count = countDistinct(start.sites);
  if (static_cast<std::size_t>(V) < start_count)
    throw std::invalid_argument("olsa: vertex budget " + std::to_string(V) + " is below the " + std::to_string(start_count) +
                                (start.outline > 0 ? " outline vertices and fixed sites" : " hull corners and fixed sites"));
  if (static_cast<std::size_t>(V) > places)
    throw std::invalid_argument("olsa: vertex budget " + std::to_string(V) + " exceeds the " + std::to_string(places) +
                                (start.outline > 0 ? " places a vertex can take (the outline vertices and the distinct sites inside it)" : " distinct sites"));
}

/// The start vertices of an outline (Options::outline_sites), then the fixed sites: every site
/// must lie in the outline; the vertices other than the outline's take the sites strictly inside.
StartVertices outlineStartVertices(const SubDomain& domain, const Options& options) {
  const std::vector<Point2>& q = options.outline_sites;
  std::vector<Point2> corners;  // strict corners, counter-clockwise (validateOutline)
  for (std::size_t i = 0; i < q.size(); ++i)
    if (geometry::orient2d(q[(i + q.size() - 1) % q.size()], q[i], q[(i + 1) % q.size()]) > 0) corners.push_back(q[i]);
  std::vector<Point2> inside;
  for (std::size_t i = 0; i < domain.sites.size(); ++i) {
    int least = 1;
    for (std::size_t k = 0; k < corners.size(); ++k)
      least = std::min(least, geometry::orient2d(corners[k], corners[(k + 1) % corners.size()], domain.sites[i]));
    if (least < 0) throw std::invalid_argument("olsa: point " + std::to_string(i) + " lies outside the outline");
    if (least > 0) inside.push_back(domain.sites[i]);
  }
  StartVertices start{q, options.outline_heights, static_cast<std::int32_t>(q.size())};
  addFixedSitesAndCheckBudget(corners, options, q.size() + countDistinct(std::move(inside)), start);
  return start;
}

/// The start vertices (hull corners, or an outline, then the fixed sites) of a budget that fits
/// the data: checks the sites and the budget.
StartVertices startVertices(const SubDomain& domain, const Options& options) {
  if (!options.outline_sites.empty()) return outlineStartVertices(domain, options);
  std::size_t distinct = 0;
  const std::vector<std::int32_t> hull = triangulation::strictConvexHull(domain.sites, &distinct);
  if (hull.empty())
    throw std::invalid_argument(distinct < 3 ? "olsa: fewer than 3 distinct sites" : "olsa: all sites are collinear");
  if (detail::isFlatHull(domain.sites, hull))
    throw std::invalid_argument("olsa: the sites are collinear up to rounding (the points span a line, not a surface)");
  const std::int32_t V = options.vertices;
  if (V < static_cast<std::int32_t>(hull.size()))
    throw std::invalid_argument("olsa: vertex budget " + std::to_string(V) + " is below the " +
                                std::to_string(hull.size()) + " corners of the convex hull");
  StartVertices start;
  std::vector<Point2> corners;
  for (const std::int32_t i : hull) {
    start.sites.push_back(domain.sites[i]);
    start.heights.push_back(domain.heights[i]);
    corners.push_back(domain.sites[i]);
  }
  addFixedSitesAndCheckBudget(corners, options, distinct, start);
  return start;
}

/// The schedule with every automatic value resolved: levels of per_level steps up to iterations;
/// `planned` the steps its levels were sized for (a time budget's plan: the levels go on, colder,
/// while the budget and `iterations` allow).
struct Schedule {
  std::int64_t iterations = 0, per_level = 1, planned = 0;
  double local_factor = 0.0, start_temperature_factor = 1.0, start_acceptance = 0.5;
  std::int64_t tail_from = 0;  ///< the first step of the cold tail
  std::size_t sample = 0;      ///< points of the sample before the tail; 0: all points
};

/// The schedule of `iterations` steps (the given count, the automatic one or a time budget's plan)
/// over `points` points.
Schedule resolveSchedule(const Options& options, std::int64_t iterations, std::size_t points) {
  Schedule s;
  const std::int32_t V = options.vertices;
  s.iterations = s.planned = iterations;
  s.per_level = options.steps_per_temperature ? *options.steps_per_temperature : std::max<std::int64_t>(1, s.iterations / kAutomaticLevels);
  s.local_factor = options.local_factor ? *options.local_factor : 1.0 / V;
  // The tail: the levels after the first (1 - tail_share) of the automatic schedule's
  // kAutomaticLevels (a time budget's levels go on, colder, in the tail).
  s.tail_from = std::llround((1.0 - options.tail_share) * kAutomaticLevels) * s.per_level;
  // A sample only where it thins the points by a third or more.
  const auto sample = static_cast<std::size_t>(options.sample_per_vertex) * static_cast<std::size_t>(V);
  if (s.tail_from > 0 && options.sample_per_vertex > 0 && 3 * sample < 2 * points) s.sample = sample;
  s.start_temperature_factor = options.start_temperature_factor.value_or(1.0);
  s.start_acceptance = options.start_acceptance ? *options.start_acceptance
                       : options.init == InitMode::Random ? kRandomStartAcceptance
                                                          : kGreedyStartAcceptance;
  return s;
}

/// The steps of a run without a budget's plan: Options::iterations, else the preset's automatic count.
std::int64_t givenOrAutomaticIterations(const Options& options) {
  if (options.iterations) return *options.iterations;
  return automaticIterations(options.vertices, options.min_iterations, options.quality.value_or(Quality::Default));
}

/// Options::seconds without Options::iterations: levels sized for the steps that fit before the
/// loop's deadline at the rate of the trial steps (which underestimates the loop's), run until the
/// deadline or the preset's automatic count (Best's without a preset).
Schedule budgetSchedule(const Options& options, double trial_seconds, Clock::time_point loop_deadline, std::size_t points) {
  const double rate = trial_seconds > 0.0 ? static_cast<double>(options.trial_steps) / trial_seconds
                                          : std::numeric_limits<double>::infinity();
  const std::int64_t cap = automaticIterations(options.vertices, options.min_iterations, options.quality.value_or(Quality::Best));
  Schedule s = resolveSchedule(options, detail::plannedIterations(rate, loop_deadline, cap), points);
  s.iterations = cap;
  return s;
}

/// Initial temperature: the trial steps' bad steps (rejected after sampling) are accepted with
/// mean probability Options::start_acceptance, times the factor.
double initialTemperature(SplineModel& model, Stepper& stepper, const Options& options, const Schedule& schedule) {
  if (schedule.iterations <= 0) return 0.0;
  std::vector<double> bad;
  for (std::int64_t i = 0; i < options.trial_steps; ++i) {
    model.beginStep();
    std::int32_t moved;
    if (stepper.change(moved)) {
      const double delta = model.settle(moved, options.heights);
      if (delta > 0.0) bad.push_back(delta);
    }
    model.reject();
  }
  if (bad.empty()) return schedule.start_temperature_factor * 1e-12 * std::max(model.error(), 1e-300);
  return schedule.start_temperature_factor * temperatureForAcceptance(bad, schedule.start_acceptance);
}

/// The internal checks of Options::debug_checks at the end of a level.
void checkModel(const SplineModel& model, const Options& options) {
  const double fresh = model.recomputeError();
  if (std::fabs(fresh - model.error()) > 1e-9 * std::max(1.0, fresh))
    throw std::logic_error("olsa: internal error: incremental error drifted from the recomputed one");
  std::string why;
  if (!model.triangulation().isValid(options.move_vertex == 1.0, &why))
    throw std::logic_error("olsa: internal error: invalid triangulation: " + why);
}

/// The data domain: a refit minimizes the points' residuals alone, and moves the surface, which
/// may bring an unused vertex (a hull corner) into use, strand one, or move part of the surface
/// off the data; it is kept only if the surface still uses exactly `vertices` and E (with the data
/// domain's terms) does not rise.
void refitWithinBudget(SplineModel& model, std::int32_t vertices) {
  const std::vector<double> before = model.heights();
  const double error_before = model.error();
  model.refitHeights();
  if (model.usedVertices() != vertices || model.error() > error_before) model.restoreHeights(before);
}

/// The global least-squares refit of the heights (within the budget for the data domain).
void refit(SplineModel& model, const Options& options) {
  if (options.domain == DomainMode::Data) refitWithinBudget(model, options.vertices);
  else model.refitHeights();
}

/// The data domain cannot place the budget on the data (approximate falls back to the hull).
struct NoPlaceOnData : std::invalid_argument {
  explicit NoPlaceOnData(std::int32_t vertices)
      : std::invalid_argument("olsa: the data domain found no place on the scanned surface for " + std::to_string(vertices) +
                              " vertices") {}
};

/// The annealing loop (Algorithm 1): levels of per_level steps at one temperature, cooled after
/// each, until the steps run out, a level accepts nothing or the deadline passes (a level it cuts
/// short ends there, as the last level of a run of that many steps would). Fills iterations,
/// accepted, anneal_seconds, level_errors and stopped_by_time of `stats`.
void anneal(SplineModel& model, Stepper& stepper, Random& random, const Options& options, const Schedule& schedule,
            double temperature, std::int32_t fixed, Statistics& stats, Clock::time_point t_start, Deadline& deadline) {
  const HeightMode mode = options.heights;
  const auto t_anneal = Clock::now();
  std::int64_t step = 0, accepted = 0;
  bool sampled = schedule.sample > 0, tail = false;
  const bool data = options.domain == DomainMode::Data;
  while (step < schedule.iterations) {
    if (!tail && step >= schedule.tail_from) {
      if (sampled) model.usePoints({});
      sampled = false;
      if (data && !spendBudgetOnSurface(model, options.vertices, fixed, mode, kTailSpendCandidates))
        throw NoPlaceOnData(options.vertices);
      tail = true;
    }
    std::int64_t accepted_in_level = 0;
    const std::int64_t level_begin = step;
    const std::int64_t level_end = std::min(schedule.iterations, step + schedule.per_level);
    for (; step < level_end; ++step) {
      if (deadline.passed(step)) break;
      model.beginStep();
      std::int32_t moved;
      if (!stepper.change(moved)) {
        model.reject();
        continue;
      }
      // One acceptance draw per step. The points' part of the change comes first: when even it is
      // worse than the draw allows, the step is rejected without the data domain's terms.
      const double draw = random.uniform();
      const double bound = model.settleFit(moved, mode, -temperature * std::log(draw));
      if (bound > 0.0 && !(draw < std::exp(-bound / temperature))) {
        model.reject();
        continue;
      }
      const double delta = model.settleEnergy();
      // The data domain: the surface uses at most V vertices, exactly V in the tail; a step that
      // brings an unused vertex (a hull corner) into use beyond that, or strands one in the tail
      // (its triangles no longer surface), is void.
      if (data && (tail ? model.usedVertices() != options.vertices : model.usedVertices() > options.vertices)) {
        model.reject();
        continue;
      }
      if (delta <= 0.0 || draw < std::exp(-delta / temperature)) {
        model.accept();
        ++accepted_in_level;
      } else {
        model.reject();
      }
      if (options.refit_every > 0 && (step + 1) % options.refit_every == 0 && mode == HeightMode::LeastSquares)
        refit(model, options);
    }
    if (step == level_begin) break;  // the deadline, before the level's first step: no empty level
    accepted += accepted_in_level;
    if (options.refit_every == kRefitEveryLevel && mode == HeightMode::LeastSquares) {
      refit(model, options);  // also re-sums E
    } else {
      model.resumError();  // re-sum E from the triangles: no rounding drift in the running total
    }
    model.trimBuckets();  // memory only: a long run would otherwise hold twice the points
    stats.level_errors.push_back(model.error());
    if (options.debug_checks) checkModel(model, options);
    if (options.progress)
      options.progress({step, std::max(schedule.planned, step), temperature, model.error(), stats.initial_error, secondsSince(t_start)});
    if (accepted_in_level == 0 || deadline.fired()) break;  // frozen, or out of time
    temperature *= options.cooling;
  }
  if (sampled) model.usePoints({});
  stats.anneal_seconds = secondsSince(t_anneal);  // the loop alone: steps per second
  stats.iterations = step;
  stats.accepted = accepted;
  stats.stopped_by_time = deadline.fired();
}

/// The data domain's exact vertex count (spendBudgetOnSurface), refitting the heights once (a
/// refit moves the surface, and so what is near the data) and spending the budget again.
void spendBudget(SplineModel& model, std::int32_t vertices, std::int32_t fixed, HeightMode mode, std::size_t candidates) {
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1 && mode == HeightMode::LeastSquares) refitWithinBudget(model, vertices);
    if (!spendBudgetOnSurface(model, vertices, fixed, mode, candidates)) throw NoPlaceOnData(vertices);
  }
}

Result approximateIn(const SubDomain& domain, const Options& options);

}  // namespace

Result approximate(const SubDomain& domain, const Options& options) {
  if (options.domain == DomainMode::Automatic) {  // one height field: the data domain; a tile: the hull
    Options resolved = options;
    resolved.domain = options.outline_sites.empty() ? DomainMode::Data : DomainMode::Hull;
    return approximate(domain, resolved);
  }
  if (options.domain != DomainMode::Data) return approximateIn(domain, options);
  const auto t_start = Clock::now();
  try {
    return approximateIn(domain, options);
  } catch (const NoPlaceOnData&) {
    Options hull = options;
    hull.domain = DomainMode::Hull;
    if (hull.seconds) hull.seconds = std::max(*hull.seconds - secondsSince(t_start), 1e-3 * *hull.seconds);  // what is left
    Result result = approximateIn(domain, hull);
    result.stats.hull_fallback = true;
    return result;
  }
}

namespace {

Result approximateIn(const SubDomain& domain, const Options& options) {
  const auto t_start = Clock::now();
  validate(domain, options);
  const StartVertices start = startVertices(domain, options);
  const std::int32_t V = options.vertices;
  const HeightMode mode = options.heights;
  Random random(options.seed);
  std::unique_ptr<SplineModel> model =
      options.init == InitMode::Random
          ? randomConfiguration(domain, start, V, options.height_prior, random)
          : greedyConfiguration(domain, start, V, options.init, mode, options.height_prior, random);
  if (options.init == InitMode::Random && mode == HeightMode::LeastSquares) model->refitHeights();
  const std::int32_t fixed = static_cast<std::int32_t>(countDistinct(start.sites));
  // The data domain: the energy knows where the data is, and the start is a valid output too.
  std::unique_ptr<SurfaceSupport> support;
  if (options.domain == DomainMode::Data) {
    support = std::make_unique<SurfaceSupport>(domain, options.support_cell, options.outside_reach);
    model->setSupport(support.get(), options);
    spendBudget(*model, V, fixed, mode, kStartSpendCandidates);
  }

  Statistics stats;
  stats.points = domain.sites.size();
  stats.init_seconds = secondsSince(t_start);
  const double n = static_cast<double>(domain.sites.size());
  // The start, kept so the result is never worse than it.
  double initial_max = 0.0;
  stats.initial_error = model->recomputeError(&initial_max);
  stats.initial_rms = std::sqrt(stats.initial_error / n);
  Result initial = extract(*model, support != nullptr);

  Schedule schedule = resolveSchedule(options, givenOrAutomaticIterations(options), domain.sites.size());
  if (schedule.sample > 0) model->usePoints(hilbertSample(domain, schedule.sample));
  Stepper stepper(*model, domain, options, schedule.local_factor, random, fixed);
  const auto t_trial = Clock::now();
  const double temperature = initialTemperature(*model, stepper, options, schedule);
  Deadline deadline;
  if (options.seconds) {
    const Clock::time_point loop_deadline = detail::loopDeadline(t_start, *options.seconds);
    if (!options.iterations) schedule = budgetSchedule(options, secondsSince(t_trial), loop_deadline, domain.sites.size());
    deadline = Deadline(loop_deadline);
    stats.seconds_budget = *options.seconds;
  }
  stats.initial_temperature = temperature;
  stats.requested_iterations = schedule.planned;
  stats.steps_per_temperature = schedule.per_level;
  stats.level_errors.push_back(model->error());
  anneal(*model, stepper, random, options, schedule, temperature, fixed, stats, t_start, deadline);
  if (mode == HeightMode::LeastSquares) refit(*model, options);
  if (support) spendBudget(*model, V, fixed, mode, kTailSpendCandidates);

  double final_max = 0.0;
  double final_error = model->recomputeError(&final_max);
  Result result;
  if (final_error <= stats.initial_error) {
    result = extract(*model, support != nullptr);
  } else {
    result = std::move(initial);
    final_error = stats.initial_error;
    final_max = initial_max;
  }
  stats.final_error = final_error;
  stats.final_rms = std::sqrt(final_error / n);
  stats.final_max = final_max;
  // What is returned, not the initial triangulation: swaps and moves change the count on gridded data.
  stats.vertices = result.sites.size();
  stats.triangles = result.triangles.size();
  stats.seconds = secondsSince(t_start);
  result.stats = std::move(stats);
  return result;
}

}  // namespace

namespace {
/// A time budget is planned for one vertex budget; a hierarchy or a search runs several.
void refuseTimeBudget(const Options& options, const char* mode) {
  if (options.seconds)
    throw std::invalid_argument(std::string("olsa: a time budget (seconds) applies to one vertex count, not to ") + mode);
}
}  // namespace

std::vector<Result> approximateLevels(const SubDomain& domain, const Options& options,
                                      const std::vector<std::int32_t>& levels) {
  refuseTimeBudget(options, "a hierarchy of levels");
  for (std::size_t i = 1; i < levels.size(); ++i)
    if (levels[i] <= levels[i - 1]) throw std::invalid_argument("olsa: hierarchy levels must be strictly increasing");
  std::vector<Result> results;
  Options level_options = options;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    level_options.vertices = levels[i];
    level_options.seed = options.seed + i;
    if (i > 0) {
      // The coarser level's vertices stay where they are.
      level_options.fixed_sites = results.back().sites;
      level_options.fixed_heights = results.back().heights;
    }
    results.push_back(approximate(domain, level_options));
  }
  return results;
}

Result approximateToError(const SubDomain& domain, const Options& options, double max_error, ErrorNorm norm) {
  refuseTimeBudget(options, "an error bound");
  if (!(max_error >= 0.0) || !std::isfinite(max_error)) throw std::invalid_argument("olsa: max_error must be a finite value >= 0");
  std::size_t distinct_sites = 0;
  const std::vector<std::int32_t> hull = triangulation::strictConvexHull(domain.sites, &distinct_sites);
  const bool outline = !options.outline_sites.empty();
  if (hull.empty() && !outline) throw std::invalid_argument("olsa: fewer than 3 distinct sites, or all collinear");
  // The most vertices a level can have: every distinct site (and, with an outline, its vertices).
  const auto distinct = static_cast<std::int32_t>(distinct_sites + (outline ? options.outline_sites.size() : 0));
  // The first level: the hull's corners, or the outline.
  const auto first = static_cast<std::int32_t>(outline ? options.outline_sites.size() : hull.size());
  auto error_of = [norm](const Result& r) { return norm == ErrorNorm::Rms ? r.stats.final_rms : r.stats.final_max; };
  auto run = [&](std::int32_t vertices, const Result* coarse, std::uint64_t seed) {
    Options o = options;
    o.vertices = vertices;
    o.seed = seed;
    o.fixed_sites.clear();
    o.fixed_heights.clear();
    if (coarse) {
      o.fixed_sites = coarse->sites;
      o.fixed_heights = coarse->heights;
    }
    return approximate(domain, o);
  };
  // 1. Grow until the bound is met.
  std::uint64_t seed = options.seed;
  Result fail = run(first, nullptr, seed++);
  if (error_of(fail) <= max_error) return fail;
  Result meet;
  bool met = false;
  while (!met) {
    const auto n = static_cast<std::int32_t>(fail.sites.size());
    if (n >= distinct)
      throw std::invalid_argument("olsa: the error bound " + std::to_string(max_error) +
                                  " cannot be met even with every distinct site as a vertex");
    const std::int32_t next = std::min(distinct, std::max(n + 1, static_cast<std::int32_t>(std::ceil(1.5 * n))));
    Result r = run(next, &fail, seed++);
    if (error_of(r) <= max_error) {
      meet = std::move(r);
      met = true;
    } else {
      fail = std::move(r);
    }
  }
  // 2. Bisect between the failing level and the first level that meets the bound.
  std::int32_t lo = static_cast<std::int32_t>(fail.sites.size());
  std::int32_t hi = static_cast<std::int32_t>(meet.sites.size());
  while (hi - lo > std::max(1, hi / 100)) {
    const std::int32_t mid = lo + (hi - lo) / 2;
    Result r = run(mid, &fail, seed++);
    if (error_of(r) <= max_error) {
      meet = std::move(r);
      hi = mid;
    } else {
      fail = std::move(r);
      lo = mid;
    }
  }
  return meet;
}

}  // namespace olsa::annealing
