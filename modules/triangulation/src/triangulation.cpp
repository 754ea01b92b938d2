// Dynamic triangulation: journaled writes, location, insertion, removal, flips.
// The Delaunay build lives in build.cpp, the local slide in slide.cpp, checks in validity.cpp.
#include <olsa/triangulation/triangulation.h>

#include <algorithm>
#include <cassert>
#include <cstring>

namespace olsa::triangulation {

using geometry::incircle;
using geometry::orient2d;

enum class Triangulation::Field : std::uint8_t {
  VertexEdge,
  SiteX,
  SiteY,
  Kind,
  VertexAlive,
  FreeTrianglePush,
  FreeTrianglePop,
  FreeVertexPush,
  FreeVertexPop,
  TriangleGrow,
  VertexGrow,
  TriangleSnapshot,  // index: slot; old_value: position in snapshots_
};

namespace {
std::int64_t bitsOf(double d) {
  std::int64_t b;
  std::memcpy(&b, &d, sizeof b);
  return b;
}
double doubleOf(std::int64_t b) {
  double d;
  std::memcpy(&d, &b, sizeof d);
  return d;
}
}  // namespace

// --- Journal ------------------------------------------------------------------------------------

void Triangulation::touch(std::int32_t t) {
  if (!track_touched_) return;
  if (touch_stamp_.size() < tri_alive_.size()) touch_stamp_.resize(tri_alive_.size(), 0);
  if (touch_stamp_[t] != touch_epoch_) {
    touch_stamp_[t] = touch_epoch_;
    touched_.push_back(t);
  }
}

void Triangulation::markTouched() {
  touched_.clear();
  if (++touch_epoch_ == 0) {  // wrapped: reset the stamps
    std::fill(touch_stamp_.begin(), touch_stamp_.end(), 0u);
    touch_epoch_ = 1;
  }
}

void Triangulation::saveTriangle(std::int32_t t) {
  // A whole slot is saved once per step (or transaction): far fewer journal entries than one per
  // field write.
  if (!journaling_) return;
  if (snapshot_stamp_.size() < tri_alive_.size()) snapshot_stamp_.resize(tri_alive_.size(), 0);
  if (snapshot_stamp_[t] == snapshot_epoch_) return;
  snapshot_stamp_[t] = snapshot_epoch_;
  TriangleSnapshot snap;
  for (std::int32_t i = 0; i < 3; ++i) {
    snap.vertex[i] = tri_vertex_[3 * t + i];
    snap.twin[i] = twin_[3 * t + i];
  }
  snap.alive = tri_alive_[t];
  snapshots_.push_back(snap);
  journal(Field::TriangleSnapshot, t, static_cast<std::int64_t>(snapshots_.size() - 1));
}

void Triangulation::newSnapshotEpoch() {
  if (++snapshot_epoch_ == 0) {
    std::fill(snapshot_stamp_.begin(), snapshot_stamp_.end(), 0u);
    snapshot_epoch_ = 1;
  }
}

void Triangulation::setTriangleVertex(std::int32_t e, std::int32_t v) {
  saveTriangle(e / 3);
  tri_vertex_[e] = v;
}

void Triangulation::setTwin(std::int32_t e, std::int32_t f) {
  saveTriangle(e / 3);
  twin_[e] = f;
  if (f != kNone) {
    saveTriangle(f / 3);
    twin_[f] = e;
  } else {
    // A hull edge: it is the clockwise-most outgoing edge of its origin.
    setVertexEdge(tri_vertex_[e], e);
  }
}

void Triangulation::setVertexEdge(std::int32_t v, std::int32_t e) {
  if (vertex_edge_[v] == e) return;
  journal(Field::VertexEdge, v, vertex_edge_[v]);
  vertex_edge_[v] = e;
}

void Triangulation::setSite(std::int32_t v, const Point2& p) {
  journal(Field::SiteX, v, bitsOf(sites_[v].x));
  journal(Field::SiteY, v, bitsOf(sites_[v].y));
  sites_[v] = p;
}

void Triangulation::setKind(std::int32_t v, VertexKind k) {
  journal(Field::Kind, v, static_cast<std::int64_t>(kinds_[v]));
  kinds_[v] = k;
}

std::int32_t Triangulation::newTriangle() {
  std::int32_t t;
  if (!free_triangles_.empty()) {
    t = free_triangles_.back();
    journal(Field::FreeTrianglePop, 0, t);
    free_triangles_.pop_back();
  } else {
    t = triangleSlots();
    journal(Field::TriangleGrow, 0, t);
    tri_vertex_.resize(tri_vertex_.size() + 3, kNone);
    twin_.resize(twin_.size() + 3, kNone);
    tri_alive_.push_back(0);
  }
  saveTriangle(t);
  tri_alive_[t] = 1;
  touch(t);
  return t;
}

void Triangulation::freeTriangle(std::int32_t t) {
  saveTriangle(t);
  tri_alive_[t] = 0;
  journal(Field::FreeTrianglePush, 0, t);
  free_triangles_.push_back(t);
  touch(t);
}

std::int32_t Triangulation::newVertex() {
  std::int32_t v;
  if (!free_vertices_.empty()) {
    v = free_vertices_.back();
    journal(Field::FreeVertexPop, 0, v);
    free_vertices_.pop_back();
  } else {
    v = vertexSlots();
    journal(Field::VertexGrow, 0, v);
    sites_.push_back({});
    kinds_.push_back(VertexKind::Interior);
    vertex_edge_.push_back(kNone);
    vertex_alive_.push_back(0);
  }
  journal(Field::VertexAlive, v, vertex_alive_[v]);
  vertex_alive_[v] = 1;
  return v;
}

void Triangulation::freeVertex(std::int32_t v) {
  journal(Field::VertexAlive, v, vertex_alive_[v]);
  vertex_alive_[v] = 0;
  journal(Field::FreeVertexPush, 0, v);
  free_vertices_.push_back(v);
}

void Triangulation::beginStep() {
  assert(!journaling_);
  journaling_ = true;
  journal_.clear();
  snapshots_.clear();
  newSnapshotEpoch();
  markTouched();
}

void Triangulation::commitStep() {
  journaling_ = false;
  journal_.clear();
  snapshots_.clear();
}

void Triangulation::rollbackStep() {
  undoTo(0);
  journaling_ = false;
}

void Triangulation::undoTo(std::size_t mark) {
  // Replay the journal backwards; the touched list keeps growing so the buckets see every slot.
  while (journal_.size() > mark) {
    const JournalEntry j = journal_.back();
    journal_.pop_back();
    switch (j.field) {
      case Field::VertexEdge: vertex_edge_[j.index] = static_cast<std::int32_t>(j.old_value); break;
      case Field::SiteX: sites_[j.index].x = doubleOf(j.old_value); break;
      case Field::SiteY: sites_[j.index].y = doubleOf(j.old_value); break;
      case Field::Kind: kinds_[j.index] = static_cast<VertexKind>(j.old_value); break;
      case Field::VertexAlive: vertex_alive_[j.index] = static_cast<std::uint8_t>(j.old_value); break;
      case Field::FreeTrianglePush: free_triangles_.pop_back(); break;
      case Field::FreeTrianglePop: free_triangles_.push_back(static_cast<std::int32_t>(j.old_value)); break;
      case Field::FreeVertexPush: free_vertices_.pop_back(); break;
      case Field::FreeVertexPop: free_vertices_.push_back(static_cast<std::int32_t>(j.old_value)); break;
      case Field::TriangleGrow: {
        const auto t = static_cast<std::size_t>(j.old_value);
        tri_vertex_.resize(3 * t);
        twin_.resize(3 * t);
        tri_alive_.resize(t);
        break;
      }
      case Field::TriangleSnapshot: {
        const TriangleSnapshot& snap = snapshots_[static_cast<std::size_t>(j.old_value)];
        for (std::int32_t i = 0; i < 3; ++i) {
          tri_vertex_[3 * j.index + i] = snap.vertex[i];
          twin_[3 * j.index + i] = snap.twin[i];
        }
        tri_alive_[j.index] = snap.alive;
        snapshots_.pop_back();  // entries are undone in reverse order
        touch(j.index);
        break;
      }
      case Field::VertexGrow: {
        const auto v = static_cast<std::size_t>(j.old_value);
        sites_.resize(v);
        kinds_.resize(v);
        vertex_edge_.resize(v);
        vertex_alive_.resize(v);
        break;
      }
    }
  }
  if (last_triangle_ >= triangleSlots() || !triangleAlive(last_triangle_)) last_triangle_ = anyAliveTriangle();
}

// --- Small queries ------------------------------------------------------------------------------

void Triangulation::outgoingEdges(std::int32_t v, std::vector<std::int32_t>& out) const {
  out.clear();
  const std::int32_t start = vertex_edge_[v];
  std::int32_t e = start;
  do {
    out.push_back(e);
    const std::int32_t incoming = prev(e);  // ends at v
    e = twin_[incoming];                    // next outgoing edge counter-clockwise
  } while (e != kNone && e != start);
}

bool Triangulation::hasNeighbourWithin(std::int32_t v, double distance) const {
  // Both other corners of every triangle at v: a hull vertex's last neighbour is on no outgoing edge.
  const Point2 p = sites_[v];
  auto near = [&](std::int32_t w) {
    const double dx = sites_[w].x - p.x, dy = sites_[w].y - p.y;
    return dx * dx + dy * dy <= distance * distance;
  };
  const std::int32_t start = vertex_edge_[v];
  std::int32_t e = start;
  do {
    if (near(tri_vertex_[next(e)]) || near(tri_vertex_[prev(e)])) return true;
    e = twin_[prev(e)];
  } while (e != kNone && e != start);
  return false;
}

std::int32_t Triangulation::degree(std::int32_t v) const {
  std::int32_t n = 0;
  const std::int32_t start = vertex_edge_[v];
  std::int32_t e = start;
  do {
    ++n;
    e = twin_[prev(e)];
  } while (e != kNone && e != start);
  // A boundary vertex has one more neighbour than outgoing edges in triangles.
  return kinds_[v] == VertexKind::Interior ? n : n + 1;
}

std::int32_t Triangulation::anyAliveTriangle() const {
  for (std::int32_t t = 0; t < triangleSlots(); ++t)
    if (tri_alive_[t]) return t;
  return kNone;
}

void Triangulation::writeTriangle(std::int32_t t, std::int32_t a, std::int32_t b, std::int32_t c) {
  const std::int32_t e = 3 * t;
  setTriangleVertex(e, a);
  setTriangleVertex(e + 1, b);
  setTriangleVertex(e + 2, c);
  touch(t);
  // Interior vertices may point at any outgoing edge; hull vertices get theirs from setTwin(., kNone).
  if (kinds_[a] == VertexKind::Interior) setVertexEdge(a, e);
  if (kinds_[b] == VertexKind::Interior) setVertexEdge(b, e + 1);
  if (kinds_[c] == VertexKind::Interior) setVertexEdge(c, e + 2);
  last_triangle_ = t;
}

// --- Location -----------------------------------------------------------------------------------

std::int32_t Triangulation::randomFirstEdge() const {
  // xorshift32: which edge a walk tests first, so it cannot cycle in a non-Delaunay triangulation.
  walk_state_ ^= walk_state_ << 13;
  walk_state_ ^= walk_state_ >> 17;
  walk_state_ ^= walk_state_ << 5;
  return static_cast<std::int32_t>(walk_state_ % 3u);
}

Location Triangulation::classify(std::int32_t t, const int signs[3]) {
  // p is in closed triangle t (no sign negative): inside, on one edge, or at the vertex two share.
  int zeros = 0;
  std::int32_t zero_edge[3];
  for (std::int32_t i = 0; i < 3; ++i)
    if (signs[i] == 0) zero_edge[zeros++] = 3 * t + i;
  if (zeros == 0) return {Location::Kind::Inside, 3 * t};
  if (zeros == 1) return {Location::Kind::OnEdge, zero_edge[0]};
  const std::int32_t e0 = zero_edge[0], e1 = zero_edge[1];
  return {Location::Kind::OnVertex, next(e0) == e1 ? e1 : e0};  // the edge starting at the shared vertex
}

Location Triangulation::locate(const Point2& p, std::int32_t hint) const {
  std::int32_t t = (hint >= 0 && hint < triangleSlots() && tri_alive_[hint]) ? hint : last_triangle_;
  if (t < 0 || t >= triangleSlots() || !tri_alive_[t]) t = anyAliveTriangle();
  if (t == kNone) return {};
  // Remembering stochastic walk: never go back through the edge we came by, and start the edge
  // tests at a pseudo-random edge so the walk cannot cycle in a non-Delaunay triangulation.
  std::int32_t came_from = kNone;
  const std::int64_t max_steps = 4 * static_cast<std::int64_t>(triangleSlots()) + 16;
  for (std::int64_t step = 0; step < max_steps; ++step) {
    const std::int32_t r = randomFirstEdge();
    std::int32_t crossed = kNone;
    int signs[3];
    for (std::int32_t k = 0; k < 3; ++k) {
      const std::int32_t i = (r + k) % 3;
      const std::int32_t e = 3 * t + i;
      if (e == came_from) {
        signs[i] = 1;
        continue;
      }
      signs[i] = orient2d(sites_[tri_vertex_[e]], sites_[tri_vertex_[next(e)]], p);
      if (signs[i] < 0) {
        crossed = e;
        break;
      }
    }
    if (crossed != kNone) {
      if (twin_[crossed] == kNone) return {Location::Kind::Outside, crossed};
      came_from = twin_[crossed];
      t = came_from / 3;
      continue;
    }
    // No edge separates p from t; the edge we came by was checked from the other side (>= 0 there,
    // so it may be 0 here).
    if (came_from != kNone) {
      const std::int32_t i = came_from % 3;
      signs[i] = orient2d(sites_[tri_vertex_[came_from]], sites_[tri_vertex_[next(came_from)]], p);
    }
    return classify(t, signs);
  }
  // Unreachable for a valid triangulation; fall back to a scan.
  for (std::int32_t s = 0; s < triangleSlots(); ++s) {
    if (!tri_alive_[s]) continue;
    int signs[3];
    bool inside = true;
    for (std::int32_t i = 0; i < 3 && inside; ++i) {
      const std::int32_t e = 3 * s + i;
      signs[i] = orient2d(sites_[tri_vertex_[e]], sites_[tri_vertex_[next(e)]], p);
      inside = signs[i] >= 0;
    }
    if (inside) return classify(s, signs);
  }
  return {};
}

bool Triangulation::ownsPointAcross(std::int32_t e, const Point2& p) const {
  // Whether p, perturbed, lies strictly left of half-edge e (a -> b).
  const Point2& a = sites_[tri_vertex_[e]];
  const Point2& b = sites_[tri_vertex_[next(e)]];
  const int o = orient2d(a, b, p);
  if (o != 0) return o > 0;
  // p on the line ab: first-order perturbation toward the interior reference c0 decides, since
  // orient(a, b, p + eps (c0 - p)) has the sign of orient(a, b, c0) when orient(a, b, p) = 0.
  const int o2 = orient2d(a, b, interior_reference_);
  if (o2 != 0) return o2 > 0;
  // c0 on the line too: second order, along (1, delta): sign of cross(b - a, (1, delta)).
  if (b.y != a.y) return b.y < a.y;
  return b.x > a.x;
}

bool Triangulation::ownsPoint(std::int32_t t, const Point2& p) const {
  return ownsPointAcross(3 * t, p) && ownsPointAcross(3 * t + 1, p) && ownsPointAcross(3 * t + 2, p);
}

std::int32_t Triangulation::locateOwner(const Point2& p, std::int32_t hint) const {
  std::int32_t t = (hint >= 0 && hint < triangleSlots() && tri_alive_[hint]) ? hint : last_triangle_;
  if (t < 0 || t >= triangleSlots() || !tri_alive_[t]) t = anyAliveTriangle();
  if (t == kNone) return kNone;
  // The perturbed point is in general position, so this walk never meets a degenerate case.
  std::int32_t came_from = kNone;
  const std::int64_t max_steps = 4 * static_cast<std::int64_t>(triangleSlots()) + 16;
  for (std::int64_t step = 0; step < max_steps; ++step) {
    const std::int32_t r = randomFirstEdge();
    std::int32_t crossed = kNone;
    for (std::int32_t k = 0; k < 3; ++k) {
      const std::int32_t e = 3 * t + (r + k) % 3;
      if (e == came_from) continue;
      if (!ownsPointAcross(e, p)) {
        crossed = e;
        break;
      }
    }
    if (crossed == kNone) return t;
    if (twin_[crossed] == kNone) return kNone;
    came_from = twin_[crossed];
    t = came_from / 3;
  }
  for (std::int32_t s = 0; s < triangleSlots(); ++s)
    if (tri_alive_[s] && ownsPoint(s, p)) return s;
  return kNone;
}

// --- Fans, flips, Lawson ------------------------------------------------------------------------

void Triangulation::fan(std::int32_t apex, const std::vector<std::int32_t>& chain,
                        const std::vector<std::int32_t>& outer, bool closed, std::vector<std::int32_t>& created) {
  // chain[i] -> chain[i+1] are the boundary edges (outer[i] their outside twins); for a closed
  // chain the last edge runs chain.back() -> chain.front().
  const std::size_t edges = closed ? chain.size() : chain.size() - 1;
  const std::size_t first = created.size();
  for (std::size_t i = 0; i < edges; ++i) {
    const std::int32_t t = newTriangle();
    created.push_back(t);
    writeTriangle(t, chain[i], chain[(i + 1) % chain.size()], apex);
  }
  for (std::size_t i = 0; i < edges; ++i) {
    const std::int32_t t = created[first + i];
    setTwin(3 * t, outer[i]);
    if (i + 1 < edges) {
      setTwin(3 * t + 1, 3 * created[first + i + 1] + 2);  // (b -> apex) with (apex -> b)
    } else if (closed) {
      setTwin(3 * t + 1, 3 * created[first] + 2);
    } else {
      setTwin(3 * t + 1, kNone);  // last spoke lies on the hull
    }
  }
  if (!closed) setTwin(3 * created[first] + 2, kNone);  // first spoke (apex -> chain[0]) on the hull
}

bool Triangulation::isFlippable(std::int32_t e) const {
  if (e < 0 || e >= 3 * triangleSlots() || !tri_alive_[e / 3] || twin_[e] == kNone) return false;
  return flippableWith(e);
}

bool Triangulation::flippableWith(std::int32_t e) const {
  // Triangles (a, b, c) on e = a -> b and (b, a, d) on its twin; the new diagonal is c -> d.
  const std::int32_t f = twin_[e];
  const Point2& a = sites_[tri_vertex_[e]];
  const Point2& b = sites_[tri_vertex_[next(e)]];
  const Point2& c = sites_[tri_vertex_[prev(e)]];
  const Point2& d = sites_[tri_vertex_[prev(f)]];
  return orient2d(c, a, d) > 0 && orient2d(d, b, c) > 0;
}

bool Triangulation::flipEdge(std::int32_t e) {
  if (!isFlippable(e)) return false;
  flipUnchecked(e);
  return true;
}

void Triangulation::flipUnchecked(std::int32_t e) {
  const std::int32_t f = twin_[e];
  const std::int32_t t0 = e / 3, t1 = f / 3;
  const std::int32_t a = tri_vertex_[e], b = tri_vertex_[next(e)], c = tri_vertex_[prev(e)];
  const std::int32_t d = tri_vertex_[prev(f)];
  const std::int32_t out_bc = twin_[next(e)], out_ca = twin_[prev(e)];
  const std::int32_t out_ad = twin_[next(f)], out_db = twin_[prev(f)];
  // New triangles (c, a, d) and (d, b, c); their first edges are the shared diagonal's neighbours.
  writeTriangle(t0, c, a, d);
  writeTriangle(t1, d, b, c);
  setTwin(3 * t0, out_ca);
  setTwin(3 * t0 + 1, out_ad);
  setTwin(3 * t0 + 2, 3 * t1 + 2);  // d -> c with c -> d
  setTwin(3 * t1, out_db);
  setTwin(3 * t1 + 1, out_bc);
}

bool Triangulation::isLocallyDelaunay(std::int32_t e) const {
  const std::int32_t f = twin_[e];
  if (f == kNone) return true;
  return incircle(sites_[tri_vertex_[e]], sites_[tri_vertex_[next(e)]], sites_[tri_vertex_[prev(e)]],
                  sites_[tri_vertex_[prev(f)]]) <= 0;
}

void Triangulation::lawsonAroundApex(std::vector<std::int32_t>& stack) {
  // `stack` holds half-edges e whose triangle's third vertex origin(prev(e)) is the apex (the
  // vertex just inserted or whose star is being restored); flips keep that invariant.
  while (!stack.empty()) {
    const std::int32_t e = stack.back();
    stack.pop_back();
    const std::int32_t f = twin_[e];
    if (f == kNone || isLocallyDelaunay(e)) continue;
    // Strictly inside the circle means the quad is strictly convex: flip always valid.
    const std::int32_t t0 = e / 3, t1 = f / 3;
    flipUnchecked(e);
    // After the flip (c = apex): t0 = (apex, a, d) and t1 = (d, b, apex); the edges opposite the
    // apex are a -> d (3 t0 + 1) and d -> b (3 t1).
    stack.push_back(3 * t0 + 1);
    stack.push_back(3 * t1);
  }
}

void Triangulation::restoreDelaunayAround(std::int32_t v) {
  // Seed with the link edges of v, oriented so that v is the third vertex of their triangle.
  auto& stack = scratch_stack_;
  stack.clear();
  outgoingEdges(v, scratch_edges_);
  // e = v -> x in triangle (v, x, y): the link edge x -> y = next(e) has v as its third vertex.
  for (const std::int32_t e : scratch_edges_) stack.push_back(next(e));
  lawsonAroundApex(stack);
}

void Triangulation::restoreDelaunay() {
  auto& stack = scratch_stack_;
  stack.clear();
  if (journaling_) {
    for (const std::int32_t t : touched_)
      if (tri_alive_[t])
        for (std::int32_t i = 0; i < 3; ++i) stack.push_back(3 * t + i);
  } else {
    for (std::int32_t t = 0; t < triangleSlots(); ++t)
      if (tri_alive_[t])
        for (std::int32_t i = 0; i < 3; ++i) stack.push_back(3 * t + i);
  }
  while (!stack.empty()) {
    const std::int32_t e = stack.back();
    stack.pop_back();
    if (!tri_alive_[e / 3] || twin_[e] == kNone || isLocallyDelaunay(e)) continue;
    const std::int32_t f = twin_[e];
    const std::int32_t t0 = e / 3, t1 = f / 3;
    flipUnchecked(e);
    // The four outer edges of the quad.
    stack.push_back(3 * t0);
    stack.push_back(3 * t0 + 1);
    stack.push_back(3 * t1);
    stack.push_back(3 * t1 + 1);
  }
}

// --- Insertion ----------------------------------------------------------------------------------

std::int32_t Triangulation::insertVertex(const Point2& p, std::int32_t hint, bool restore_delaunay) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return kNone;
  const Location loc = locate(p, hint);
  if (loc.kind == Location::Kind::Outside || loc.kind == Location::Kind::OnVertex) return kNone;
  const std::int32_t v = newVertex();
  insertAt(v, p, loc, restore_delaunay);
  return v;
}

void Triangulation::insertAt(std::int32_t v, const Point2& p, const Location& loc, bool restore_delaunay) {
  // loc: p is Inside or OnEdge (checked by the caller).
  setSite(v, p);
  auto& chain = scratch_chain_;
  auto& outer = scratch_outer_;
  auto& created = scratch_created_;
  chain.clear();
  outer.clear();
  created.clear();
  const std::int32_t e = loc.edge;
  if (loc.kind == Location::Kind::Inside) {
    setKind(v, VertexKind::Interior);
    const std::int32_t t = e / 3;
    for (std::int32_t i = 0; i < 3; ++i) {
      chain.push_back(tri_vertex_[3 * t + i]);
      outer.push_back(twin_[3 * t + i]);
    }
    freeTriangle(t);
    fan(v, chain, outer, true, created);
  } else {  // OnEdge
    const std::int32_t f = twin_[e];
    if (f == kNone) {
      // Splitting a hull edge a -> b of triangle (a, b, c): open chain b -> c -> a.
      setKind(v, VertexKind::Boundary);
      chain = {tri_vertex_[next(e)], tri_vertex_[prev(e)], tri_vertex_[e]};
      outer = {twin_[next(e)], twin_[prev(e)]};
      freeTriangle(e / 3);
      fan(v, chain, outer, false, created);
    } else {
      // Interior edge a -> b between (a, b, c) and (b, a, d): closed chain b -> c -> a -> d.
      setKind(v, VertexKind::Interior);
      chain = {tri_vertex_[next(e)], tri_vertex_[prev(e)], tri_vertex_[e], tri_vertex_[prev(f)]};
      outer = {twin_[next(e)], twin_[prev(e)], twin_[next(f)], twin_[prev(f)]};
      freeTriangle(e / 3);
      freeTriangle(f / 3);
      fan(v, chain, outer, true, created);
    }
  }
  if (restore_delaunay) {
    auto& stack = scratch_stack_;
    stack.clear();
    for (const std::int32_t t : created) stack.push_back(3 * t);  // chain edges: apex is third
    lawsonAroundApex(stack);
  }
}

std::size_t Triangulation::openTransaction(bool& owned) {
  // Operations that may fail half-way journal themselves so they can undo; inside a step they
  // share the step's journal.
  owned = !journaling_;
  if (owned) {
    journaling_ = true;
    journal_.clear();
    snapshots_.clear();
  }
  // Slots written from here on are saved again, so undoTo(mark) restores the state at the mark.
  newSnapshotEpoch();
  return journal_.size();
}

bool Triangulation::closeTransaction(bool owned, std::size_t mark, bool ok) {
  if (!ok) undoTo(mark);
  newSnapshotEpoch();  // snapshots undone above must not count as taken
  if (owned) {
    journaling_ = false;
    journal_.clear();
    snapshots_.clear();
  }
  return ok;
}

// --- Removal ------------------------------------------------------------------------------------

bool Triangulation::removeVertex(std::int32_t v) {
  if (v < 0 || v >= vertexSlots() || !vertex_alive_[v] || kinds_[v] == VertexKind::Corner) return false;
  bool owned;
  const std::size_t mark = openTransaction(owned);
  return closeTransaction(owned, mark, removeUnchecked(v));
}

bool Triangulation::removeUnchecked(std::int32_t v) {
  // The hole's boundary: link vertices in counter-clockwise order with the outside twins of the
  // link edges; a Boundary vertex's hole is closed by the straight hull segment (no twin).
  auto& cycle = scratch_chain_;
  auto& outer = scratch_outer_;
  cycle.clear();
  outer.clear();
  outgoingEdges(v, scratch_edges_);
  for (const std::int32_t e : scratch_edges_) {
    cycle.push_back(tri_vertex_[next(e)]);
    outer.push_back(twin_[next(e)]);
  }
  if (kinds_[v] == VertexKind::Boundary) {
    cycle.push_back(tri_vertex_[prev(scratch_edges_.back())]);  // the far end of the last link edge
    outer.push_back(kNone);                                     // closing hull segment
  }
  for (const std::int32_t e : scratch_edges_) freeTriangle(e / 3);
  freeVertex(v);
  return triangulateHole(cycle, outer);
}

bool Triangulation::triangulateHole(std::vector<std::int32_t>& cycle, std::vector<std::int32_t>& edge_twin) {
  // Ear clipping of the simple polygon cycle[0..n) (counter-clockwise); edge i runs
  // cycle[i] -> cycle[i+1] with outside twin edge_twin[i]. Then Lawson flips on the hole's edges.
  // Both vectors are consumed.
  auto& created = scratch_created_;
  auto& inner = scratch_stack_;  // half-edges created inside the hole, for the Lawson pass
  created.clear();
  inner.clear();
  while (cycle.size() > 3) {
    const std::size_t n = cycle.size();
    std::size_t ear = n;
    for (std::size_t i = 0; i < n && ear == n; ++i) {
      const std::int32_t ia = cycle[(i + n - 1) % n], ib = cycle[i], ic = cycle[(i + 1) % n];
      const Point2 &a = sites_[ia], &b = sites_[ib], &c = sites_[ic];
      if (orient2d(a, b, c) <= 0) continue;
      bool empty = true;
      for (std::size_t k = 0; k < n && empty; ++k) {
        const std::int32_t iq = cycle[k];
        if (iq == ia || iq == ib || iq == ic) continue;
        const Point2& q = sites_[iq];
        empty = !(orient2d(a, b, q) >= 0 && orient2d(b, c, q) >= 0 && orient2d(c, a, q) >= 0);
      }
      if (empty) ear = i;
    }
    if (ear == n) return false;  // not a simple polygon: cannot happen for a valid star
    const std::size_t im = (ear + n - 1) % n;
    const std::int32_t t = newTriangle();
    created.push_back(t);
    // Triangle (a, b, c): edge a -> b is polygon edge im, b -> c is polygon edge ear, c -> a new.
    writeTriangle(t, cycle[im], cycle[ear], cycle[(ear + 1) % n]);
    setTwin(3 * t, edge_twin[im]);
    setTwin(3 * t + 1, edge_twin[ear]);
    // The polygon loses vertex `ear`; its new edge a -> c has the new triangle's c -> a outside.
    edge_twin[im] = 3 * t + 2;
    inner.push_back(3 * t + 2);
    cycle.erase(cycle.begin() + static_cast<std::ptrdiff_t>(ear));
    edge_twin.erase(edge_twin.begin() + static_cast<std::ptrdiff_t>(ear));
  }
  const std::int32_t t = newTriangle();
  created.push_back(t);
  writeTriangle(t, cycle[0], cycle[1], cycle[2]);
  for (std::int32_t i = 0; i < 3; ++i) setTwin(3 * t + i, edge_twin[i]);
  // Lawson restricted to the hole: flip its inner diagonals until they are locally Delaunay. The
  // flips stay inside the hole, so connectivity outside (possibly data-dependent) is kept.
  auto in_hole = [&](std::int32_t tri) { return std::find(created.begin(), created.end(), tri) != created.end(); };
  auto& stack = inner;
  std::size_t guard = 0;
  while (!stack.empty() && guard++ < 64 * created.size() + 64) {
    const std::int32_t e = stack.back();
    stack.pop_back();
    const std::int32_t f = twin_[e];
    if (f == kNone || !in_hole(e / 3) || !in_hole(f / 3) || isLocallyDelaunay(e)) continue;
    const std::int32_t t0 = e / 3, t1 = f / 3;
    flipUnchecked(e);
    stack.push_back(3 * t0);
    stack.push_back(3 * t0 + 1);
    stack.push_back(3 * t1);
    stack.push_back(3 * t1 + 1);
  }
  return true;
}

// --- Global move --------------------------------------------------------------------------------

bool Triangulation::moveVertex(std::int32_t v, const Point2& p, std::int32_t hint_triangle) {
  if (v < 0 || v >= vertexSlots() || !vertex_alive_[v] || kinds_[v] == VertexKind::Corner) return false;
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || p == sites_[v]) return false;
  // Check the target before touching anything: inside the closed domain, not on another vertex.
  const bool usable = hint_triangle >= 0 && hint_triangle < triangleSlots() && tri_alive_[hint_triangle];
  const std::int32_t hint = usable ? hint_triangle : vertex_edge_[v] / 3;
  Location loc = locate(p, hint);
  if (loc.kind == Location::Kind::Outside || loc.kind == Location::Kind::OnVertex) return false;
  bool owned;
  const std::size_t mark = openTransaction(owned);
  bool ok = removeUnchecked(v);
  if (ok) {
    // removeUnchecked freed v last, so newVertex() hands the same id back.
    const std::int32_t reused = newVertex();
    assert(reused == v);
    (void)reused;
    const std::int32_t near = loc.edge / 3;  // where p was before the removal, if still alive
    loc = locate(p, tri_alive_[near] ? near : last_triangle_);
    ok = loc.kind == Location::Kind::Inside || loc.kind == Location::Kind::OnEdge;
    if (ok) insertAt(v, p, loc, true);
  }
  return closeTransaction(owned, mark, ok);
}

}  // namespace olsa::triangulation
