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

bool spendBudgetOnSurface(SplineModel& model, std::int32_t vertices, std::int32_t fixed_vertices, HeightMode mode) {
  Triangulation& tri = model.triangulation();
  std::vector<char> tried;  // per triangle slot, reset after every kept change
  for (SurfaceUse use = surfaceUse(model, fixed_vertices); use.used < vertices;) {
    tried.resize(tri.triangleSlots(), 0);
    // The costliest untried surface triangle, or else the costliest one holding points (a vertex
    // among them may turn its pieces into surface).
    std::int32_t best = kNone;
    bool best_surface = false;
    for (std::int32_t t = 0; t < tri.triangleSlots(); ++t) {
      if (!tri.triangleAlive(t) || tried[t] || model.buckets().points(t).empty()) continue;
      const bool surface = model.isSurface(t);
      if (best == kNone || (surface && !best_surface) ||
          (surface == best_surface && model.triangleError(t) > model.triangleError(best))) {
        best = t;
        best_surface = surface;
      }
    }
    if (best == kNone) return false;
    tried[best] = 1;
    const std::int32_t pick = worstFreePoint(model, best);
    if (pick < 0) continue;
    const triangulation::BucketPoint p = model.buckets().points(best)[pick];
    // An unused vertex moves there if it can (the model stays as small as it is), else a new one.
    for (const bool move : {true, false}) {
      if (move && use.idle.empty()) continue;
      model.beginStep();
      const std::int32_t v = move ? (tri.moveVertex(use.idle.front(), p.site(), best) ? use.idle.front() : kNone)
                                  : tri.insertVertex(p.site(), best, true);
      SurfaceUse now;
      bool kept = false;
      if (v != kNone) {
        model.setHeight(v, p.value, p.value);
        model.settle(v, mode);
        now = surfaceUse(model, fixed_vertices);
        kept = now.used == use.used + 1 && now.idle.size() + (move ? 1 : 0) <= use.idle.size();
      }
      if (!kept) {
        model.reject();
        continue;
      }
      model.accept();
      use = std::move(now);
      std::fill(tried.begin(), tried.end(), 0);
      break;
    }
  }
  return true;
}

}  // namespace olsa::annealing
