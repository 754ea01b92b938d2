#include "surface_budget.h"

#include <algorithm>
#include <utility>

namespace olsa::annealing {
namespace {

/// The vertices a surface triangle uses (usedBySurface) and the removable ones none uses.
struct SurfaceUse {
  std::int32_t used = 0;
  std::vector<std::int32_t> idle;  ///< unused, neither a hull corner nor a fixed site
};
SurfaceUse surfaceUse(const SplineModel& model, std::int32_t fixed_vertices) {
  const Triangulation& tri = model.triangulation();
  const std::vector<char> used = usedBySurface(model);
  SurfaceUse out;
  for (std::int32_t v = 0; v < tri.vertexSlots(); ++v) {
    if (!tri.vertexAlive(v)) continue;
    if (used[v]) ++out.used;
    else if (v >= fixed_vertices && tri.kind(v) != triangulation::VertexKind::Corner) out.idle.push_back(v);
  }
  return out;
}

/// The worst point of triangle t that is not one of its corners' sites (-1 if none).
std::int32_t worstFreePoint(const SplineModel& model, std::int32_t t) {
  const Triangulation& tri = model.triangulation();
  const auto& pts = model.buckets().points(t);
  const Point2 &a = tri.site(tri.origin(3 * t)), &b = tri.site(tri.origin(3 * t + 1)), &c = tri.site(tri.origin(3 * t + 2));
  auto free = [&](std::int32_t i) { return !(pts[i].site() == a || pts[i].site() == b || pts[i].site() == c); };
  const std::int32_t worst = model.fitTriangle(t).worst;
  if (worst >= 0 && free(worst)) return worst;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(pts.size()); ++i)
    if (free(i)) return i;
  return -1;
}

}  // namespace

std::vector<char> usedBySurface(const SplineModel& model) {
  const Triangulation& tri = model.triangulation();
  std::vector<char> used(tri.vertexSlots(), 0);
  for (std::int32_t t = 0; t < tri.triangleSlots(); ++t)
    if (tri.triangleAlive(t) && model.isSurface(t))
      for (int k = 0; k < 3; ++k) used[tri.origin(3 * t + k)] = 1;
  return used;
}

namespace {

/// The candidates for the next vertex: up to `count` untried triangles holding points, surface
/// ones first, each group by falling energy (ties by slot).
std::vector<std::int32_t> spendCandidates(const SplineModel& model, const std::vector<char>& tried, std::size_t count) {
  const Triangulation& tri = model.triangulation();
  std::vector<std::int32_t> all;
  for (std::int32_t t = 0; t < tri.triangleSlots(); ++t)
    if (tri.triangleAlive(t) && !tried[t] && !model.buckets().points(t).empty()) all.push_back(t);
  auto before = [&](std::int32_t x, std::int32_t y) {
    if (model.isSurface(x) != model.isSurface(y)) return model.isSurface(x);
    if (model.triangleError(x) != model.triangleError(y)) return model.triangleError(x) > model.triangleError(y);
    return x < y;
  };
  const std::size_t k = std::min(count, all.size());
  std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(k), all.end(), before);
  all.resize(k);
  return all;
}

}  // namespace

bool spendBudgetOnSurface(SplineModel& model, std::int32_t vertices, std::int32_t fixed_vertices, HeightMode mode,
                          std::size_t candidates_per_vertex) {
  Triangulation& tri = model.triangulation();
  std::vector<char> tried;  // per triangle slot, reset after every kept change
  for (SurfaceUse use = surfaceUse(model, fixed_vertices); use.used < vertices;) {
    tried.resize(tri.triangleSlots(), 0);
    const std::vector<std::int32_t> candidates = spendCandidates(model, tried, candidates_per_vertex);
    if (candidates.empty()) return false;
    // Each candidate's worst point takes an unused vertex moved there or a new vertex (moving one
    // re-triangulates where it was, which may cost more); of the changes that add exactly one used
    // vertex and no unused one, the one with the lowest E is kept.
    struct Change {
      Point2 site;
      double height = 0.0, error = 0.0;
      bool move = false;
      std::int32_t triangle = kNone;
    };
    Change best;
    auto apply = [&](const Change& c) {
      const std::int32_t idle = use.idle.empty() ? kNone : use.idle.front();
      const std::int32_t v = c.move ? (tri.moveVertex(idle, c.site, c.triangle) ? idle : kNone) : tri.insertVertex(c.site, c.triangle, true);
      if (v == kNone || model.misplaced(v)) return false;
      model.setHeight(v, c.height, c.height);
      model.settle(v, mode);
      return true;
    };
    for (const std::int32_t t : candidates) {
      tried[t] = 1;
      const std::int32_t pick = worstFreePoint(model, t);
      if (pick < 0) continue;
      const triangulation::BucketPoint p = model.buckets().points(t)[pick];
      for (const bool move : {true, false}) {
        if (move && use.idle.empty()) continue;
        const Change c{p.site(), p.value, 0.0, move, t};
        model.beginStep();
        bool kept = false;
        double error = 0.0;
        // The O(1) tests first (the used count, better than the best so far); the full count of
        // used and idle vertices, O(V + T), only for a change that passes them.
        if (apply(c) && model.usedVertices() == use.used + 1) {
          error = model.error();
          if (best.triangle == kNone || error < best.error) {
            const SurfaceUse now = surfaceUse(model, fixed_vertices);
            kept = now.used == use.used + 1 && now.idle.size() + (move ? 1 : 0) <= use.idle.size();
          }
        }
        model.reject();
        if (kept) best = {c.site, c.height, error, move, t};
      }
    }
    if (best.triangle == kNone) continue;  // none of these: the next candidates
    model.beginStep();
    apply(best);
    model.accept();
    use = surfaceUse(model, fixed_vertices);
    std::fill(tried.begin(), tried.end(), 0);
  }
  return true;
}

}  // namespace olsa::annealing
