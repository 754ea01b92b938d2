// isValid(): the invariant checker that tests call after every batch of operations.
#include <olsa/triangulation/triangulation.h>

#include <cmath>
#include <sstream>

namespace olsa::triangulation {

using geometry::orient2d;

namespace {
bool fail(std::string* why, const std::string& message) {
  if (why) *why = message;
  return false;
}
}  // namespace

// Triangles: alive vertices, distinct, strictly counter-clockwise; twins symmetric and reversed.
bool Triangulation::checkTriangles(std::int64_t& hull_edges, double& area_sum, std::string* why) const {
  std::ostringstream msg;
  const std::int32_t T = triangleSlots();
  const std::int32_t V = vertexSlots();
  for (std::int32_t t = 0; t < T; ++t) {
    if (!tri_alive_[t]) continue;
    for (std::int32_t i = 0; i < 3; ++i) {
      const std::int32_t e = 3 * t + i;
      const std::int32_t v = tri_vertex_[e];
      if (v < 0 || v >= V || !vertex_alive_[v]) {
        msg << "triangle " << t << " uses dead vertex " << v;
        return fail(why, msg.str());
      }
      const std::int32_t f = twin_[e];
      if (f == kNone) {
        ++hull_edges;
        continue;
      }
      if (f < 0 || f >= 3 * T || !tri_alive_[f / 3] || twin_[f] != e) {
        msg << "half-edge " << e << " has an inconsistent twin " << f;
        return fail(why, msg.str());
      }
      if (tri_vertex_[f] != tri_vertex_[next(e)] || tri_vertex_[next(f)] != v) {
        msg << "half-edges " << e << " and " << f << " are twins but not reversed";
        return fail(why, msg.str());
      }
    }
    const std::int32_t a = tri_vertex_[3 * t], b = tri_vertex_[3 * t + 1], c = tri_vertex_[3 * t + 2];
    if (a == b || b == c || c == a) {
      msg << "triangle " << t << " repeats a vertex";
      return fail(why, msg.str());
    }
    if (orient2d(sites_[a], sites_[b], sites_[c]) <= 0) {
      msg << "triangle " << t << " (" << a << ", " << b << ", " << c << ") is not strictly counter-clockwise";
      return fail(why, msg.str());
    }
    const Point2 &pa = sites_[a], &pb = sites_[b], &pc = sites_[c];
    area_sum += 0.5 * ((pb.x - pa.x) * (pc.y - pa.y) - (pb.y - pa.y) * (pc.x - pa.x));
  }
  return true;
}

// Free lists agree with the alive flags.
bool Triangulation::checkFreeLists(std::string* why) const {
  std::int32_t dead_triangles = 0, dead_vertices = 0;
  for (std::int32_t t = 0; t < triangleSlots(); ++t) dead_triangles += tri_alive_[t] ? 0 : 1;
  for (std::int32_t v = 0; v < vertexSlots(); ++v) dead_vertices += vertex_alive_[v] ? 0 : 1;
  if (dead_triangles != static_cast<std::int32_t>(free_triangles_.size()) ||
      dead_vertices != static_cast<std::int32_t>(free_vertices_.size()))
    return fail(why, "free lists disagree with alive flags");
  return true;
}

// Vertices: vertexEdge starts at v; the fan closes (Interior) or runs hull edge to hull edge.
bool Triangulation::checkVertexFans(std::int64_t& alive_vertices, std::int64_t& boundary_vertices, std::string* why) const {
  std::ostringstream msg;
  const std::int32_t T = triangleSlots();
  for (std::int32_t v = 0; v < vertexSlots(); ++v) {
    if (!vertex_alive_[v]) continue;
    ++alive_vertices;
    const std::int32_t start = vertex_edge_[v];
    if (start < 0 || start >= 3 * T || !tri_alive_[start / 3] || tri_vertex_[start] != v) {
      msg << "vertex " << v << " has a stale vertex edge " << start;
      return fail(why, msg.str());
    }
    const bool on_hull = kinds_[v] != VertexKind::Interior;
    if (on_hull) {
      ++boundary_vertices;
      if (twin_[start] != kNone) {
        msg << "hull vertex " << v << " does not point at its outgoing hull edge";
        return fail(why, msg.str());
      }
    }
    std::int32_t e = start, steps = 0;
    do {
      e = twin_[prev(e)];
      if (++steps > T + 1) return fail(why, "vertex fan does not close");
    } while (e != kNone && e != start);
    if (on_hull != (e == kNone)) {
      msg << "vertex " << v << (on_hull ? " is marked on the hull but its fan closes" : " is interior but its fan is open");
      return fail(why, msg.str());
    }
  }
  return true;
}

// Hull: walk the hull edges; corners strictly convex, Boundary vertices collinear between them.
bool Triangulation::checkHullWalk(std::int64_t hull_edges, std::int64_t& walked, std::string* why) const {
  std::ostringstream msg;
  const std::int32_t start = vertex_edge_[corners_[0]];
  std::int32_t e = start;
  std::size_t corner_index = 0;
  do {
    const std::int32_t v = tri_vertex_[e];
    const std::int32_t w = tri_vertex_[next(e)];
    if (kinds_[v] == VertexKind::Corner) {
      if (corners_[corner_index % corners_.size()] != v) return fail(why, "hull corners out of order");
      ++corner_index;
    }
    // The hull edge after w.
    const std::int32_t next_hull = vertex_edge_[w];
    const std::int32_t x = tri_vertex_[next(next_hull)];
    const int o = orient2d(sites_[v], sites_[w], sites_[x]);
    if (kinds_[w] == VertexKind::Corner ? o <= 0 : o != 0) {
      msg << "hull vertex " << w << (kinds_[w] == VertexKind::Corner ? " is not a strictly convex corner" : " is not on its hull edge");
      return fail(why, msg.str());
    }
    e = next_hull;
    if (++walked > vertexSlots()) return fail(why, "hull walk does not close");
  } while (e != start);
  if (walked != hull_edges || corner_index != corners_.size()) return fail(why, "hull edges are not one closed loop through every corner");
  return true;
}

// Euler count, hull vertex count, and triangle areas summing to the hull polygon's area.
bool Triangulation::checkHullCounts(std::int64_t alive_vertices, std::int64_t boundary_vertices, std::int64_t walked,
                                    double area_sum, std::string* why) const {
  std::ostringstream msg;
  // Euler: a triangulation of a convex polygon with b boundary and i interior vertices has
  // 2 i + b - 2 triangles.
  const std::int64_t expected = 2 * (alive_vertices - boundary_vertices) + boundary_vertices - 2;
  if (expected != triangleCount()) {
    msg << "Euler count fails: " << triangleCount() << " triangles, expected " << expected;
    return fail(why, msg.str());
  }
  if (boundary_vertices != walked) return fail(why, "hull vertex count disagrees with the hull walk");
  // Areas sum to the hull polygon's area (floating point, relative tolerance).
  double hull_area = 0.0;
  const Point2& o0 = sites_[corners_[0]];
  for (std::size_t i = 1; i + 1 < corners_.size(); ++i) {
    const Point2 &pb = sites_[corners_[i]], &pc = sites_[corners_[i + 1]];
    hull_area += 0.5 * ((pb.x - o0.x) * (pc.y - o0.y) - (pb.y - o0.y) * (pc.x - o0.x));
  }
  if (std::fabs(area_sum - hull_area) > 1e-9 * std::fabs(hull_area) + 1e-300) {
    msg << "triangle areas sum to " << area_sum << " but the hull area is " << hull_area;
    return fail(why, msg.str());
  }
  return true;
}

// The empty-circle property of every interior edge.
bool Triangulation::checkDelaunay(std::string* why) const {
  for (std::int32_t e = 0; e < 3 * triangleSlots(); ++e) {
    if (!tri_alive_[e / 3] || twin_[e] == kNone || twin_[e] < e) continue;
    if (!isLocallyDelaunay(e)) {
      std::ostringstream msg;
      msg << "edge " << tri_vertex_[e] << "-" << tri_vertex_[next(e)] << " is not locally Delaunay";
      return fail(why, msg.str());
    }
  }
  return true;
}

bool Triangulation::isValid(bool check_delaunay, std::string* why) const {
  const std::int32_t T = triangleSlots();
  if (static_cast<std::int32_t>(tri_vertex_.size()) != 3 * T || static_cast<std::int32_t>(twin_.size()) != 3 * T)
    return fail(why, "array sizes disagree");
  std::int64_t hull_edges = 0, alive_vertices = 0, boundary_vertices = 0, walked = 0;
  double area_sum = 0.0;
  if (!checkTriangles(hull_edges, area_sum, why) || !checkFreeLists(why) ||
      !checkVertexFans(alive_vertices, boundary_vertices, why))
    return false;
  if (!corners_.empty() && (!checkHullWalk(hull_edges, walked, why) ||
                            !checkHullCounts(alive_vertices, boundary_vertices, walked, area_sum, why)))
    return false;
  return !check_delaunay || checkDelaunay(why);
}

}  // namespace olsa::triangulation
