// Delaunay construction: merge duplicates, strict convex hull, Delaunay hull polygon, then
// incremental insertion of the remaining sites in Hilbert order with Lawson flips.
#include <olsa/triangulation/triangulation.h>

#include "hilbert.h"

#include <algorithm>
#include <stdexcept>

namespace olsa::triangulation {

using geometry::orient2d;


namespace {
struct SiteRecord {
  Point2 p;
  std::int32_t index;
};

// The sites as (site, index) records, lexicographically, ties by index (contiguous records sort
// much faster than indices into the sites).
std::vector<SiteRecord> lexSorted(const std::vector<Point2>& sites) {
  std::vector<SiteRecord> sorted(sites.size());
  for (std::size_t i = 0; i < sites.size(); ++i) sorted[i] = {sites[i], static_cast<std::int32_t>(i)};
  std::sort(sorted.begin(), sorted.end(), [](const SiteRecord& a, const SiteRecord& b) {
    if (a.p != b.p) return geometry::lexLess(a.p, b.p);
    return a.index < b.index;
  });
  return sorted;
}

// Andrew's monotone chain over ids sorted lexicographically by site, distinct sites; collinear
// points are dropped, so the result is the strict hull, counter-clockwise.
std::vector<std::int32_t> hullOfLexSorted(const std::vector<Point2>& S, const std::vector<std::int32_t>& lex) {
  std::vector<std::int32_t> hull;
  hull.reserve(64);
  const std::size_t n = lex.size();
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t base = hull.size();
    for (std::size_t k = 0; k < n; ++k) {
      const std::int32_t v = pass == 0 ? lex[k] : lex[n - 1 - k];
      while (hull.size() >= base + 2 && orient2d(S[hull[hull.size() - 2]], S[hull.back()], S[v]) <= 0) hull.pop_back();
      hull.push_back(v);
    }
    hull.pop_back();  // the chain's last point starts the other chain
  }
  return hull;
}
}  // namespace

std::vector<std::int32_t> strictConvexHull(const std::vector<Point2>& sites, std::size_t* distinct) {
  // The first occurrence of each distinct site, in lexicographic order.
  std::vector<std::int32_t> order;
  {
    const std::vector<SiteRecord> sorted = lexSorted(sites);
    order.reserve(sorted.size());
    for (std::size_t k = 0; k < sorted.size(); ++k)
      if (k == 0 || sorted[k].p != sorted[k - 1].p) order.push_back(sorted[k].index);
  }
  if (distinct) *distinct = order.size();
  if (order.size() < 3) return {};
  std::vector<std::int32_t> hull = hullOfLexSorted(sites, order);
  if (hull.size() < 3) return {};
  return hull;
}

namespace {
// Duplicate sites merged: site_to_vertex per input site; group_vertex (the vertex id) and
// first_of_group (the input index of its first occurrence) per distinct site, in lex order.
struct MergedSites {
  std::vector<std::int32_t> site_to_vertex, group_vertex, first_of_group;
};

// Vertex ids follow first occurrence.
MergedSites mergeDuplicates(const std::vector<Point2>& sites) {
  const std::size_t n = sites.size();
  const std::vector<SiteRecord> sorted = lexSorted(sites);
  MergedSites merged;
  merged.site_to_vertex.assign(n, kNone);
  std::vector<std::int32_t>& first_of_group = merged.first_of_group;  // representative per group, lex order
  first_of_group.reserve(n);
  std::vector<std::int32_t> group_of(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (k == 0 || sorted[k].p != sorted[k - 1].p) first_of_group.push_back(sorted[k].index);
    group_of[sorted[k].index] = static_cast<std::int32_t>(first_of_group.size() - 1);
  }
  const std::size_t distinct = first_of_group.size();
  if (distinct < 3)
    throw std::invalid_argument("olsa: need at least 3 distinct sites, got " + std::to_string(distinct));
  // Vertex id of a group = rank of its first occurrence in input order.
  merged.group_vertex.assign(distinct, kNone);
  std::int32_t next_id = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t g = group_of[i];
    if (merged.group_vertex[g] == kNone) merged.group_vertex[g] = next_id++;
    merged.site_to_vertex[i] = merged.group_vertex[g];
  }
  return merged;
}

// Interior reference for the bucketing perturbation: centroid of three corners spread around the
// hull, checked strictly inside (exactly) and otherwise replaced by a point nearer a corner.
Point2 interiorReferenceOf(const std::vector<Point2>& S, const std::vector<std::int32_t>& hull) {
  const std::size_t h = hull.size();
  const Point2 &a = S[hull[0]], &b = S[hull[h / 3]], &c = S[hull[(2 * h) / 3]];
  Point2 ref{(a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0};
  bool inside = true;
  for (std::size_t i = 0; i < h && inside; ++i) inside = orient2d(S[hull[i]], S[hull[(i + 1) % h]], ref) > 0;
  if (inside) return ref;
  // A rounding corner case on a sliver hull: fall back to the midpoint of a corner and the
  // centroid, halving toward the corner until strictly inside.
  Point2 q = ref;
  for (int k = 0; k < 1100 && !inside; ++k) {
    q = {0.5 * (q.x + a.x), 0.5 * (q.y + a.y)};
    q = {0.5 * (q.x + b.x), 0.5 * (q.y + b.y)};
    inside = true;
    for (std::size_t i = 0; i < h && inside; ++i) inside = orient2d(S[hull[i]], S[hull[(i + 1) % h]], q) > 0;
  }
  return q;
}
}  // namespace

Triangulation Triangulation::build(const std::vector<Point2>& sites, BuildReport* report) {
  const std::size_t n = sites.size();
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(sites[i].x) || !std::isfinite(sites[i].y))
      throw std::invalid_argument("olsa: site " + std::to_string(i) + " is not finite");

  // 1. Merge duplicates.
  MergedSites merged = mergeDuplicates(sites);
  const std::vector<std::int32_t>& group_vertex = merged.group_vertex;
  const std::size_t distinct = group_vertex.size();
  Triangulation tri;
  tri.track_touched_ = false;  // nothing to re-bucket while building
  tri.sites_.resize(distinct);
  tri.kinds_.assign(distinct, VertexKind::Interior);
  tri.vertex_edge_.assign(distinct, kNone);
  tri.vertex_alive_.assign(distinct, 1);
  for (std::size_t g = 0; g < distinct; ++g) tri.sites_[group_vertex[g]] = sites[merged.first_of_group[g]];

  // 2. Strict convex hull (Andrew's monotone chain; collinear points dropped) in lex order.
  const auto& S = tri.sites_;
  std::vector<std::int32_t> hull = hullOfLexSorted(S, group_vertex);
  if (hull.size() < 3) throw std::invalid_argument("olsa: all " + std::to_string(distinct) + " distinct sites are collinear");
  tri.corners_ = hull;
  for (const std::int32_t c : hull) tri.kinds_[c] = VertexKind::Corner;
  tri.interior_reference_ = interiorReferenceOf(S, hull);

  // 3. Fan-triangulate the hull polygon from corner 0, then make it Delaunay.
  const std::size_t expected_triangles = 2 * distinct;
  tri.tri_vertex_.reserve(3 * expected_triangles);
  tri.twin_.reserve(3 * expected_triangles);
  tri.tri_alive_.reserve(expected_triangles);
  {
    std::vector<std::int32_t> chain(hull.begin() + 1, hull.end());
    std::vector<std::int32_t> outer(chain.size() - 1, kNone);
    std::vector<std::int32_t> created;
    // fan() with an open chain: triangles (hull[i], hull[i+1], hull[0]). Chain edges are hull edges
    // (no twin); the two end spokes are the hull edges at corner 0.
    tri.fan(hull[0], chain, outer, false, created);
    tri.restoreDelaunay();
  }

  // 4. Insert the remaining sites in Hilbert order (spatially coherent walks).
  const HilbertFrame frame(S);
  std::vector<std::uint64_t> keyed;
  keyed.reserve(distinct);
  for (std::int32_t v = 0; v < static_cast<std::int32_t>(distinct); ++v)
    if (tri.kinds_[v] != VertexKind::Corner) keyed.push_back(frame.key(S[v], static_cast<std::uint32_t>(v)));
  std::sort(keyed.begin(), keyed.end());
  for (const std::uint64_t key : keyed) {
    const auto v = static_cast<std::int32_t>(key & 0xFFFFFFFFu);
    const Location loc = tri.locate(S[v], tri.last_triangle_);
    // Every remaining site is distinct and inside the closed hull.
    if (loc.kind != Location::Kind::Inside && loc.kind != Location::Kind::OnEdge)
      throw std::logic_error("olsa: internal error: site not located inside the hull during build");
    tri.insertAt(v, S[v], loc, true);
  }

  tri.track_touched_ = true;
  if (report) {
    report->site_to_vertex = std::move(merged.site_to_vertex);
    report->duplicate_sites = n - distinct;
  }
  return tri;
}

}  // namespace olsa::triangulation
