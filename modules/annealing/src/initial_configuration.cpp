#include "initial_configuration.h"

#include "plane.h"

#include <cmath>
#include <queue>
#include <unordered_set>

namespace olsa::annealing {

namespace {
using SiteHash = geometry::Point2Hash;

// The start vertices, each distinct site once (the first occurrence), appended to sites / heights.
void addDistinctStart(const StartVertices& start, std::unordered_set<Point2, SiteHash>& used, std::vector<Point2>& sites,
                      std::vector<double>& heights) {
  for (std::size_t i = 0; i < start.sites.size(); ++i) {
    if (!used.insert(start.sites[i]).second) continue;
    sites.push_back(start.sites[i]);
    heights.push_back(start.heights[i]);
  }
}

// The worst point of triangle t that does not sit on one of its corners (a corner can carry other
// points of the same site: duplicates with other heights), nor closer to one than the model's
// minimum separation (SplineModel::crowded); -1 when every point sits on a corner.
std::int32_t worstPointOffCorners(const SplineModel& model, std::int32_t t) {
  const Triangulation& tri = model.triangulation();
  const auto& pts = model.buckets().points(t);
  const std::int32_t c0 = tri.origin(3 * t), c1 = tri.origin(3 * t + 1), c2 = tri.origin(3 * t + 2);
  auto on_corner = [&](const Point2& s) {
    return model.tooClose(s, tri.site(c0)) || model.tooClose(s, tri.site(c1)) || model.tooClose(s, tri.site(c2));
  };
  std::int32_t best = model.fitTriangle(t).worst;
  if (best < 0 || !on_corner(pts[best].site())) return best;
  const LinearPiece piece(tri.site(c0), model.height(c0), tri.site(c1), model.height(c1), tri.site(c2), model.height(c2));
  double best_abs = -1.0;
  best = -1;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (on_corner(pts[i].site())) continue;
    const double r = std::fabs(pts[i].value - piece(pts[i].s, pts[i].t));
    if (r > best_abs) {
      best_abs = r;
      best = static_cast<std::int32_t>(i);
    }
  }
  return best;
}

// Data that a linear spline already fits exactly leaves nothing to chase: the rest of the budget
// goes to random distinct sites, so the vertex count is always exact.
void fillWithRandomSites(SplineModel& model, const SubDomain& domain, std::int32_t vertices, HeightMode mode,
                         Random& random) {
  const Triangulation& tri = model.triangulation();
  std::unordered_set<Point2, SiteHash> used;
  for (std::int32_t v = 0; v < tri.vertexSlots(); ++v)
    if (tri.vertexAlive(v)) used.insert(tri.site(v));
  const std::uint64_t n = domain.sites.size();
  while (tri.vertexCount() < vertices) {
    const auto i = static_cast<std::size_t>(random.below(n));
    if (used.count(domain.sites[i])) continue;
    model.beginStep();
    const std::int32_t v = model.triangulation().insertVertex(domain.sites[i], kNone, true);
    if (v == kNone || model.onLockedOutline(v)) {
      model.reject();
      continue;
    }
    used.insert(domain.sites[i]);
    model.setHeight(v, domain.heights[i], domain.heights[i]);
    model.settle(v, mode);
    model.accept();
  }
}
}  // namespace

std::unique_ptr<SplineModel> randomConfiguration(const SubDomain& domain, const StartVertices& start,
                                                 std::int32_t vertices, double height_prior, Random& random) {
  std::vector<Point2> sites;
  std::vector<double> heights;
  std::unordered_set<Point2, SiteHash> used;
  addDistinctStart(start, used, sites, heights);
  // Rejection sampling of distinct sites; the caller checked that enough distinct sites exist.
  const std::uint64_t n = domain.sites.size();
  while (static_cast<std::int32_t>(sites.size()) < vertices) {
    const auto i = static_cast<std::size_t>(random.below(n));
    if (!used.insert(domain.sites[i]).second) continue;
    sites.push_back(domain.sites[i]);
    heights.push_back(domain.heights[i]);
  }
  Triangulation tri = Triangulation::build(sites);  // distinct sites: vertex v is sites[v]
  return std::make_unique<SplineModel>(domain, std::move(tri), heights, heights, height_prior);
}

std::unique_ptr<SplineModel> greedyConfiguration(const SubDomain& domain, const StartVertices& start,
                                                 std::int32_t vertices, InitMode rule, HeightMode mode,
                                                 double height_prior, Random& random) {
  std::vector<Point2> sites;
  std::vector<double> heights;
  {
    std::unordered_set<Point2, SiteHash> seen;
    addDistinctStart(start, seen, sites, heights);
  }
  auto model = std::make_unique<SplineModel>(domain, Triangulation::build(sites), heights, heights, height_prior);
  model->lockOutline(start.outline);
  if (mode == HeightMode::LeastSquares) model->refitHeights();

  // Max-heap of (key, slot, version); entries of rewritten slots are stale and skipped.
  struct Entry {
    double key;
    std::int32_t slot;
    std::uint32_t version;
    bool operator<(const Entry& o) const { return key < o.key || (key == o.key && slot > o.slot); }
  };
  std::priority_queue<Entry> heap;
  std::vector<std::uint32_t> version;
  // A triangle's candidate: its worst point whose site is not already a vertex (duplicate sites).
  auto push = [&](std::int32_t t) {
    if (static_cast<std::size_t>(t) >= version.size()) version.resize(t + 1, 0);
    ++version[t];
    if (!model->triangulation().triangleAlive(t)) return;
    const TriangleFit fit = model->fitTriangle(t);
    if (fit.worst < 0 || fit.max_abs <= 0.0) return;
    heap.push({rule == InitMode::GreedyMax ? fit.max_abs : fit.sse, t, version[t]});
  };
  for (std::int32_t t = 0; t < model->triangulation().triangleSlots(); ++t) push(t);

  const Triangulation& tri = model->triangulation();
  std::vector<std::int32_t> touched;
  while (tri.vertexCount() < vertices && !heap.empty()) {
    const Entry top = heap.top();
    heap.pop();
    if (top.version != version[top.slot]) continue;
    const std::int32_t best = worstPointOffCorners(*model, top.slot);
    if (best < 0) continue;  // every point of this triangle sits on a vertex: nothing to gain here
    const triangulation::BucketPoint p = model->buckets().points(top.slot)[best];
    model->beginStep();
    const std::int32_t v = model->triangulation().insertVertex(p.site(), top.slot, true);
    if (v == kNone || model->misplaced(v)) {
      model->reject();
      continue;
    }
    model->setHeight(v, p.value, p.value);
    touched.assign(tri.touchedTriangles().begin(), tri.touchedTriangles().end());
    model->settle(v, mode);
    model->accept();
    for (const std::int32_t t : touched) push(t);
  }
  fillWithRandomSites(*model, domain, vertices, mode, random);
  if (mode == HeightMode::LeastSquares) model->refitHeights();
  model->compact();  // the first insertions re-bucketed all points at once
  return model;
}

}  // namespace olsa::annealing
