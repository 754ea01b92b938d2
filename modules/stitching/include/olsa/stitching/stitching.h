#pragma once
// Stitching the shells of the sub-domains into one model (paper, section 4).
//
// Each shell is the triangulated height field of one sub-domain: a disk whose boundary is the
// convex hull of its projection, mapped back to 3D. The paper joins two shells with fill-the-gap
// triangles: every boundary vertex is matched to the closest boundary vertex of the other shell,
// duplicate matches are merged, and the strip between the two boundaries is triangulated along
// the matches. stitchShells keeps that construction and makes it safe for any number of shells,
// in eight phases:
//
//  1. orient the shells: along a common seam two shells must run opposite ways; every pair of
//     shells votes with its rungs (below), and a maximum spanning tree of these votes
//     (union-find with parity) decides which shells flip (skipped with keep_orientation);
//  2. tile the seam strips: each boundary vertex is joined by a rung to its nearest boundary
//     vertex on another shell (the caller supplies the query: a FLANN kd-tree in the PCL layer,
//     brute force in tests), unless that is more than max_rung_factor times longer than the
//     boundary edges beside it; per pair of boundary loops the rungs are made non-crossing (the
//     longest sequence monotone along both loops), and the strip between consecutive rungs is
//     triangulated by advancing along the loop whose new diagonal is shorter (one triangle per
//     boundary edge). No edge may get a third triangle, and no fill triangle may fold back over
//     its neighbour (more than 120 degrees) or lie along the boundary edge it stands on (its
//     apex beyond the edge's end, within ~6 degrees of its line: where a seam meets the outline
//     of an open model the nearest vertices of the other shell lie further along that outline);
//     the strip stops there. A strip between shells that still disagree is not built;
//  3. join facing pieces: where a strip was not built the model is in pieces whose boundaries
//     face each other; the smaller of two facing pieces is turned round if they run the same
//     way, and the strip between them is tiled (a few rounds);
//  4. close the gaps left where three shells meet, or where a strip was cut short: with
//     front_fill, stitching::fillFront first; then the boundary loops that run through two or more
//     shells and whose vector area (a lid over them) is at most `max_gap_area` of the shells'
//     shadow on the lid's plane (an open scan's outline: about 1; a gap in a closed model: its
//     shadow covers every direction twice), or that are at most `max_short_gap_edges` long, are
//     closed by ear clipping along the oriented boundary (shortest diagonal first, never
//     creating an edge that already exists; a loop through a vertex twice is closed as its
//     simple parts). A loop that stays inside one shell's boundary (unless at most
//     `max_notch_edges` long), or is longer, is a hole of the data and stays open;
//  5. remove pinched fans: fans of fill triangles that touch the rest only at a vertex are
//     removed and their gap closed again (a few rounds);
//  6. unfold the fill: a diagonal shared by two fill triangles is flipped where that brings the
//     pair closer to the data (stitching::unfoldFill, with a distance to the data), so a lid that
//     folded over itself, away from the points, lies on them again;
//  7. orient the components: each connected component is turned as a whole, a closed one
//     outward (positive signed volume), an open one the way most of its shells' area came in;
//  8. flatten pinched tents: where closed fans of triangles touch only at their apex (data-domain
//     shells can meet so), the smallest (at most 12 triangles) becomes a lid over its rim, cut by
//     ear clipping (shortest diagonal first, no edge repeated); the apex stays in use through its
//     other fans (a few rounds, one fan per vertex each).
//
// The vertex positions are only read (distances, orientation); nothing moves: the optimized
// shells stay as annealed, but for the tents of phase 8.

#include <olsa/stitching/fill_flips.h>
#include <olsa/stitching/front_fill.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace olsa::stitching {

using Triangle = std::array<std::int32_t, 3>;

/// For a boundary vertex `vertex` of shell `shell`, the nearest boundary vertex of any other
/// shell (-1 if there is none).
using NearestBoundaryVertex = std::function<std::int32_t(std::int32_t vertex, std::int32_t shell)>;

/// The brute-force NearestBoundaryVertex over the shells' boundary vertices (tests, tiny inputs).
NearestBoundaryVertex bruteForceNearest(const std::vector<Eigen::Vector3d>& vertices,
                                        const std::vector<std::vector<Triangle>>& shells);

struct StitchOptions {
  std::int32_t max_hole_edges = 400;  ///< gaps between shells up to this many edges are closed,
  double max_gap_area = 0.3;          ///< if a lid over them has at most this share of the shells' shadow on it
  std::int32_t max_short_gap_edges = 48;  ///< or whatever their size if they have at most this many edges
  std::int32_t max_notch_edges = 8;  ///< loops this short are closed even inside one shell's boundary
  std::int32_t max_rung_gap = 12;    ///< boundary edges between two consecutive rungs of one strip
  double max_rung_factor = 3.0;      ///< a rung may be this many times the longer boundary edge at its end
  /// The shells come oriented alike already (pieces of one open sheet, all facing its up): no
  /// seam votes, no pieces turned, open components keep it.
  bool keep_orientation = false;
  /// Before the gaps are closed loop by loop, grow fill triangles over the whole boundary
  /// (stitching::fillFront: short, consistently oriented continuations of the surface).
  bool front_fill = false;
  FrontFillOptions front;
  /// The squared distance of a point to the data: where given, phase 6 flips the fill's diagonals
  /// toward the data (unfoldFill); empty: the fill stays as the gaps were closed.
  SquaredDistanceToData squared_distance_to_data;
};

struct StitchResult {
  std::vector<Triangle> triangles;   ///< the shells' triangles, then the fill-the-gap triangles, oriented
  std::size_t shell_triangles = 0;
  std::size_t strip_triangles = 0;   ///< fill-the-gap triangles along matched boundaries
  std::size_t gap_triangles = 0;     ///< triangles closing gaps (phases 4 and 5: front fill, ear clipping)
  std::size_t skipped_triangles = 0; ///< fill triangles refused because an edge would get a third triangle
  std::size_t flattened_tents = 0;   ///< closed fans pinched at a vertex, replaced by lids over their rims
  std::size_t fill_flips = 0;        ///< diagonals of fill triangles flipped to unfold the fill (phase 6)
  // Counts of the result by mesh::edgeStatistics:
  std::size_t boundary_edges = 0;    ///< left open (holes of the data)
  std::size_t non_manifold_edges = 0;
  std::size_t non_manifold_vertices = 0;  ///< vertices where two fans of triangles touch
  std::size_t flipped_triangles = 0; ///< triangles whose orientation was reversed
  std::size_t orientation_conflicts = 0;  ///< edges used twice in one direction (0: consistently oriented)
  std::size_t components = 0;        ///< connected components over edges in two triangles (phase 7)
  std::size_t small_components = 0;  ///< of those, the ones with fewer than 1 % of the triangles
};

/// Stitches the shells (triangles over indices into `vertices`; the shells share no vertex).
/// Throws std::invalid_argument for an index out of range or a vertex used by two shells.
StitchResult stitchShells(const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::vector<Triangle>>& shells,
                          const NearestBoundaryVertex& nearest, const StitchOptions& options = {});

/// Orients every connected component (over edges in exactly two triangles) consistently and
/// returns the number of flipped triangles; `conflicts` gets the edges that stay inconsistent
/// (non-orientable input). Closed components are made outward (positive signed volume); open
/// ones keep the orientation of the larger part of their area (weights: `keep_weight`, per
/// triangle, 0 for triangles that should not vote; empty = all vote with their area).
std::size_t orientConsistently(const std::vector<Eigen::Vector3d>& vertices, std::vector<Triangle>& triangles,
                               const std::vector<double>& keep_weight, std::size_t* conflicts = nullptr,
                               std::size_t* components = nullptr);

}  // namespace olsa::stitching
