#pragma once
// A dynamic 2D triangulation of a fixed convex domain, built for simulated annealing.
//
// Storage follows delaunator: flat arrays indexed by half-edge e = 3 * t + i (i = 0, 1, 2) of
// triangle slot t. origin(e) is the vertex e starts at; e runs to origin(next(e)); twin(e) is the
// opposite half-edge in the neighbouring triangle, or kNone on the hull. Triangles are strictly
// counter-clockwise. Slots of removed triangles and vertices are reused, so a remove + re-insert
// (the annealer's global move) leaves every array at its size.
//
// The domain is the strict convex hull of the sites given to build(): its corners never move and
// are never removed. Sites on a hull edge are Boundary vertices; all others are Interior.
//
// Every mutation is journaled between beginStep() and commitStep() / rollbackStep(), so a rejected
// annealing step is undone in time proportional to what it wrote. Geometry is decided by the exact
// predicates of olsa::geometry only.

#include <olsa/geometry/predicates.h>

#include <cstdint>
#include <string>
#include <vector>

namespace olsa::triangulation {

using geometry::Point2;
constexpr std::int32_t kNone = -1;

enum class VertexKind : std::uint8_t {
  Corner,    ///< strict convex hull vertex: fixed
  Boundary,  ///< on a hull edge between two corners
  Interior,
};

/// What build() did with its input sites.
struct BuildReport {
  std::vector<std::int32_t> site_to_vertex;  ///< for each input site, its vertex id
  std::size_t duplicate_sites = 0;           ///< input sites merged into an earlier identical site
};

/// Where a point lies relative to the triangulation (exactly, without perturbation).
struct Location {
  enum class Kind : std::uint8_t { Inside, OnEdge, OnVertex, Outside };
  Kind kind = Kind::Outside;
  /// Inside: any half-edge of the containing triangle. OnEdge: a half-edge containing the point.
  /// OnVertex: a half-edge starting at that vertex. Outside: the hull half-edge the walk left by.
  std::int32_t edge = kNone;
};

/// Indices of the corners of the strict convex hull of `sites` (collinear hull points excluded;
/// for duplicate sites the first occurrence), counter-clockwise. Empty when fewer than 3 distinct
/// sites remain or all are collinear. Sites must be finite. `distinct`, if given, receives the number
/// of distinct sites (the same sort serves both).
std::vector<std::int32_t> strictConvexHull(const std::vector<Point2>& sites, std::size_t* distinct = nullptr);

class Triangulation {
 public:
  Triangulation() = default;

  /// Delaunay triangulation of `sites`. Duplicates are merged (see `report`). Throws
  /// std::invalid_argument when a site is not finite, when fewer than 3 distinct sites remain, or
  /// when all sites are collinear. Vertex ids follow the first occurrence of each distinct site.
  static Triangulation build(const std::vector<Point2>& sites, BuildReport* report = nullptr);

  // --- Combinatorics ---------------------------------------------------------------------------
  static std::int32_t next(std::int32_t e) { return e % 3 == 2 ? e - 2 : e + 1; }
  static std::int32_t prev(std::int32_t e) { return e % 3 == 0 ? e + 2 : e - 1; }
  static std::int32_t triangleOf(std::int32_t e) { return e / 3; }

  std::int32_t origin(std::int32_t e) const { return tri_vertex_[e]; }
  std::int32_t destination(std::int32_t e) const { return tri_vertex_[next(e)]; }
  std::int32_t twin(std::int32_t e) const { return twin_[e]; }

  std::int32_t triangleSlots() const { return static_cast<std::int32_t>(tri_alive_.size()); }
  std::int32_t vertexSlots() const { return static_cast<std::int32_t>(sites_.size()); }
  bool triangleAlive(std::int32_t t) const { return tri_alive_[t] != 0; }
  bool vertexAlive(std::int32_t v) const { return vertex_alive_[v] != 0; }
  std::int32_t triangleCount() const { return triangleSlots() - static_cast<std::int32_t>(free_triangles_.size()); }
  std::int32_t vertexCount() const { return vertexSlots() - static_cast<std::int32_t>(free_vertices_.size()); }

  const Point2& site(std::int32_t v) const { return sites_[v]; }
  VertexKind kind(std::int32_t v) const { return kinds_[v]; }
  /// An outgoing half-edge of v; for Corner and Boundary vertices the clockwise-most one, which is
  /// the outgoing hull edge.
  std::int32_t vertexEdge(std::int32_t v) const { return vertex_edge_[v]; }
  /// Outgoing half-edges of v in counter-clockwise order (starting at vertexEdge(v)).
  void outgoingEdges(std::int32_t v, std::vector<std::int32_t>& out) const;
  /// Whether a vertex joined to alive vertex v by an edge lies within `distance` of it (in the plane).
  bool hasNeighbourWithin(std::int32_t v, double distance) const;
  std::int32_t degree(std::int32_t v) const;
  /// Corners of the domain in counter-clockwise order.
  const std::vector<std::int32_t>& corners() const { return corners_; }
  /// A point strictly inside the domain, toward which points on edges are perturbed (see ownsPoint).
  const Point2& interiorReference() const { return interior_reference_; }

  // --- Location ---------------------------------------------------------------------------------
  /// Walks from `hint_triangle` (or the last triangle created) to p, exactly.
  Location locate(const Point2& p, std::int32_t hint_triangle = kNone) const;
  /// Whether p belongs to triangle t under the bucketing rule: p is perturbed infinitesimally toward
  /// interiorReference(), then along (1, delta). Every point of the closed domain belongs to exactly
  /// one triangle, consistently for points on edges and at vertices.
  bool ownsPoint(std::int32_t t, const Point2& p) const;
  /// Whether p, perturbed as in ownsPoint, lies strictly left of half-edge e: ownsPoint(t, p) is
  /// this test on the three half-edges of t.
  bool ownsPointAcross(std::int32_t e, const Point2& p) const;
  /// The triangle owning p (see ownsPoint); kNone when p lies outside the closed domain.
  std::int32_t locateOwner(const Point2& p, std::int32_t hint_triangle = kNone) const;

  // --- Operations (each returns false / kNone and changes nothing when it does not apply) -------
  /// Inserts a vertex at p (inside the domain or on a hull edge; not on an existing vertex) and,
  /// if `restore_delaunay`, flips the edges around it until its star is Delaunay. Reuses a free
  /// vertex id (the most recently freed one). Returns the id, or kNone.
  std::int32_t insertVertex(const Point2& p, std::int32_t hint_triangle = kNone, bool restore_delaunay = true);
  /// Removes an Interior or Boundary vertex and fills its hole with a Delaunay triangulation of
  /// the hole (edges outside the hole are kept). Corners cannot be removed.
  bool removeVertex(std::int32_t v);
  /// The global move: remove v and insert it (same id) at p, Delaunay around p. Unchanged if p is
  /// outside the domain or on another vertex. `hint_triangle`: a triangle near p (see
  /// LocationHints); by default the walk starts at v.
  bool moveVertex(std::int32_t v, const Point2& p, std::int32_t hint_triangle = kNone);
  /// The local move (paper, Figure 4): slides Interior vertex v along the segment to `target`,
  /// flipping an edge just before a triangle would degenerate, so no triangle inverts. Unchanged
  /// (returns false) if the slide cannot be completed, e.g. target on another vertex or outside.
  bool slideVertex(std::int32_t v, const Point2& target);
  /// Whether the two triangles of interior half-edge e form a strictly convex quadrilateral.
  bool isFlippable(std::int32_t e) const;
  /// Replaces edge e by the other diagonal of its quadrilateral (only when isFlippable(e)).
  bool flipEdge(std::int32_t e);
  /// Whether interior edge e is locally Delaunay (its opposite vertex not strictly in the circle).
  bool isLocallyDelaunay(std::int32_t e) const;
  /// Lawson flips seeded with the edges of the triangles touched in the current step (or, outside
  /// a step, all edges) until every edge reached is locally Delaunay.
  void restoreDelaunay();
  /// Lawson flips on the link edges of v and the edges they expose (the insertion flip sequence).
  void restoreDelaunayAround(std::int32_t v);

  // --- Steps ------------------------------------------------------------------------------------
  /// Starts journaling. Calls do not nest.
  void beginStep();
  /// Keeps everything since beginStep().
  void commitStep();
  /// Undoes everything since beginStep().
  void rollbackStep();
  bool inStep() const { return journaling_; }
  /// Triangle slots written or reshaped (a moved vertex's star) since the last markTouched() (or
  /// beginStep()), each once.
  const std::vector<std::int32_t>& touchedTriangles() const { return touched_; }
  /// Starts a new touched list (the point buckets call this after re-bucketing).
  void markTouched();
  /// Adds v's star to the touched list: its triangles change (v moved, or its height changed).
  void touchStar(std::int32_t v);

  // --- Checking ---------------------------------------------------------------------------------
  /// Full consistency check: twins, vertex edges, strict counter-clockwise triangles, the hull
  /// (corners strictly convex, Boundary vertices on hull edges), Euler count, areas summing to the
  /// hull area, and (if `check_delaunay`) the empty-circle property of every interior edge.
  bool isValid(bool check_delaunay = false, std::string* why = nullptr) const;

 private:
  enum class Field : std::uint8_t;
  struct JournalEntry {
    Field field;
    std::int32_t index;
    std::int64_t old_value;
  };

  struct TriangleSnapshot {
    std::int32_t vertex[3];
    std::int32_t twin[3];
    std::uint8_t alive;
  };

  // Journaled writes.
  void saveTriangle(std::int32_t t);
  void newSnapshotEpoch();
  void setTriangleVertex(std::int32_t e, std::int32_t v);
  void setTwin(std::int32_t e, std::int32_t f);  // both directions; f may be kNone
  void setVertexEdge(std::int32_t v, std::int32_t e);
  void setSite(std::int32_t v, const Point2& p);
  void setKind(std::int32_t v, VertexKind k);
  std::int32_t newTriangle();
  void freeTriangle(std::int32_t t);
  std::int32_t newVertex();
  void freeVertex(std::int32_t v);
  void journal(Field f, std::int32_t index, std::int64_t old_value) {
    if (journaling_) journal_.push_back({f, index, old_value});
  }
  void touch(std::int32_t t);
  void undoTo(std::size_t mark);

  void writeTriangle(std::int32_t t, std::int32_t a, std::int32_t b, std::int32_t c);
  // Fan of triangles (chain[i], chain[i+1], apex), glued to outer twins; open chains leave the two
  // end spokes on the hull. Appends the new triangles to `created`.
  void fan(std::int32_t apex, const std::vector<std::int32_t>& chain, const std::vector<std::int32_t>& outer,
           bool closed, std::vector<std::int32_t>& created);
  void flipUnchecked(std::int32_t e);
  void lawsonAroundApex(std::vector<std::int32_t>& stack);
  std::int32_t randomFirstEdge() const;
  static Location classify(std::int32_t t, const int signs[3]);
  void insertAt(std::int32_t v, const Point2& p, const Location& loc, bool restore_delaunay);
  bool removeUnchecked(std::int32_t v);
  bool triangulateHole(std::vector<std::int32_t>& cycle, std::vector<std::int32_t>& outer);
  std::size_t openTransaction(bool& owned);
  bool closeTransaction(bool owned, std::size_t mark, bool ok);
  bool slideUnchecked(std::int32_t v, const Point2& target);
  bool starIsValidAt(std::int32_t v, const Point2& p) const;
  bool flippableWith(std::int32_t e) const;
  std::int32_t anyAliveTriangle() const;
  // The independent checks of isValid() (validity.cpp); each sets *why and returns false on failure.
  bool checkTriangles(std::int64_t& hull_edges, double& area_sum, std::string* why) const;
  bool checkFreeLists(std::string* why) const;
  bool checkVertexFans(std::int64_t& alive_vertices, std::int64_t& boundary_vertices, std::string* why) const;
  bool checkHullWalk(std::int64_t hull_edges, std::int64_t& walked, std::string* why) const;
  bool checkHullCounts(std::int64_t alive_vertices, std::int64_t boundary_vertices, std::int64_t walked, double area_sum,
                       std::string* why) const;
  bool checkDelaunay(std::string* why) const;

  std::vector<std::int32_t> tri_vertex_;
  std::vector<std::int32_t> twin_;
  std::vector<std::uint8_t> tri_alive_;
  std::vector<std::int32_t> free_triangles_;
  std::vector<Point2> sites_;
  std::vector<VertexKind> kinds_;
  std::vector<std::int32_t> vertex_edge_;
  std::vector<std::uint8_t> vertex_alive_;
  std::vector<std::int32_t> free_vertices_;
  std::vector<std::int32_t> corners_;
  Point2 interior_reference_;

  bool journaling_ = false;
  bool track_touched_ = true;
  std::vector<JournalEntry> journal_;
  std::vector<TriangleSnapshot> snapshots_;
  std::vector<std::uint32_t> snapshot_stamp_;
  std::uint32_t snapshot_epoch_ = 1;
  std::vector<std::int32_t> touched_;
  std::vector<std::uint32_t> touch_stamp_;
  std::uint32_t touch_epoch_ = 1;
  std::int32_t last_triangle_ = 0;
  mutable std::uint32_t walk_state_ = 0x9e3779b9u;

  // Scratch buffers reused across operations.
  std::vector<std::int32_t> scratch_chain_, scratch_outer_, scratch_created_, scratch_stack_, scratch_edges_;
};

}  // namespace olsa::triangulation
