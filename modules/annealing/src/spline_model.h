#pragma once
// The state the annealer optimizes: a triangulation of the sub-domain, a height per vertex, the
// data points bucketed by triangle and each triangle's sum of squared residuals, kept up to date
// incrementally: a step costs work proportional to the points of the triangles it touches.

#include <olsa/annealing/options.h>
#include <olsa/annealing/result.h>
#include "plane.h"
#include "point_buckets.h"
#include <olsa/triangulation/triangulation.h>

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace olsa::annealing {

class SurfaceSupport;

using triangulation::kNone;
using triangulation::PointBuckets;
using triangulation::Triangulation;

/// Residual statistics of a triangle's points.
struct TriangleFit {
  double sse = 0.0;                 ///< sum of squared residuals
  double max_abs = 0.0;             ///< largest |residual|
  std::int32_t worst = -1;          ///< index in the bucket of the largest |residual|
};

class SplineModel {
 public:
  /// `tri` holds the vertices; `heights[v]` and `data_heights[v]` are per vertex id.
  /// `height_prior`: see Options::height_prior.
  SplineModel(const SubDomain& domain, Triangulation tri, std::vector<double> heights, std::vector<double> data_heights,
              double height_prior = 0.0);

  /// Buckets only the domain's points `subset` (indices; empty: all of them), each counting for
  /// points() / subset size points in every sum (E, the heights' least squares), so that E keeps
  /// the scale of all points; recomputes E. The annealer's hot phase runs on a sample.
  void usePoints(const std::vector<std::uint32_t>& subset);
  /// How many points each bucketed point counts for (1 with all points).
  double pointWeight() const { return weight_; }

  const Triangulation& triangulation() const { return tri_; }
  Triangulation& triangulation() { return tri_; }
  const PointBuckets& buckets() const { return buckets_; }
  const SubDomain& domain() const { return *domain_; }
  /// Whether a neighbour of v (joined to it by an edge) lies closer than a millionth of the points'
  /// spacing: such a pair's triangles are slivers standing vertical over the plane, and their
  /// world coordinates may round to one point. Steps that make one are void.
  bool crowded(std::int32_t v) const { return tri_.hasNeighbourWithin(v, min_separation_); }
  /// Vertex ids below `count` are a fixed outline: their heights stay as they are through every
  /// refit, and a vertex placed on the domain's boundary is misplaced.
  void lockOutline(std::int32_t count) { locked_outline_ = count; }
  /// Whether v, just placed, lies on a locked outline (where only the outline's own vertices go).
  bool onLockedOutline(std::int32_t v) const {
    return locked_outline_ > 0 && v >= locked_outline_ && tri_.kind(v) != triangulation::VertexKind::Interior;
  }
  /// Whether a step that placed v is void: v crowds a neighbour or sits on a locked outline.
  bool misplaced(std::int32_t v) const { return crowded(v) || onLockedOutline(v); }
  /// Whether sites a and b are closer than that minimum separation (a millionth of the points'
  /// spacing, sqrt(bounding box area / points)).
  bool tooClose(const Point2& a, const Point2& b) const {
    const double dx = a.x - b.x, dy = a.y - b.y;
    return dx * dx + dy * dy <= min_separation_ * min_separation_;
  }
  double height(std::int32_t v) const { return heights_[v]; }
  double dataHeight(std::int32_t v) const { return data_heights_[v]; }
  const std::vector<double>& heights() const { return heights_; }

  /// The data domain (DomainMode::Data): from now on a triangle's energy also holds the data
  /// domain's terms (triangleEnergy); recomputes E. `support` must outlive the model.
  void setSupport(const SurfaceSupport* support, const Options& options);
  /// Whether triangle t is output: always with the hull domain, else when enough of it is near data
  /// (kept with its energy: as of the last settle or recompute, O(1)).
  bool isSurface(std::int32_t t) const;
  /// The vertices a surface triangle uses (all alive vertices with the hull domain); kept up to
  /// date by every settle and reject, O(1).
  std::int32_t usedVertices() const { return support_ ? used_vertices_ : tri_.vertexCount(); }
  /// Triangle t's energy: its squared residuals; with the data domain plus the uncovered part of
  /// a surface triangle, or a reach per point of a triangle that is not surface.
  double triangleEnergy(std::int32_t t) const;

  /// Sum of squared residuals over all points, as maintained incrementally.
  double error() const { return error_; }
  double triangleError(std::int32_t t) const { return tri_error_[t]; }
  /// The fit of triangle t's points against the current heights, computed from its bucket
  /// (unweighted: sse is the bucketed points' own sum).
  TriangleFit fitTriangle(std::int32_t t) const;
  /// E recomputed from scratch (for checks), and the largest |residual| (of surface triangles).
  double recomputeError(double* max_abs = nullptr) const;
  /// Sum of the errors of v's star triangles: v's contribution to E.
  double plateletError(std::int32_t v) const;
  /// The height of v that minimizes the squared residuals of the points in its platelet plus
  /// prior * (h - data height)^2 (the other heights fixed); its data height when nothing
  /// constrains it. Computed from the buckets, point by point (settleFit gets the same height
  /// from its staged sums; tests compare the two).
  double optimalHeight(std::int32_t v) const;
  /// Global least-squares refit of all heights (sparse normal equations, Cholesky), with the same
  /// prior toward the data heights (at least a tiny one, so the system stays regular).
  void refitHeights();
  /// Sets every height back to `heights` (as heights() returned them) and recomputes E.
  void restoreHeights(const std::vector<double>& heights) {
    heights_ = heights;
    recomputeAll();
  }
  /// The weight of the pull toward the data heights (Options::height_prior).
  void setHeightPrior(double weight) { height_prior_ = weight; }
  /// Releases memory left over from large re-bucketing steps (see PointBuckets::compact).
  void compact() { buckets_.compact(); }
  /// Releases the buckets' spare capacity where it is more than their points (PointBuckets::trim).
  void trimBuckets() { buckets_.trim(); }
  /// Recomputes every triangle's error and E.
  void recomputeAll();
  /// E re-summed from the per-triangle errors (O(triangles)): removes the rounding drift of the
  /// incremental updates.
  void resumError();

  /// A triangle slot drawn with probability proportional to its error (kNone when E = 0), from
  /// `u` uniform in [0, 1). O(log triangles): a Fenwick tree over the triangle errors.
  std::int32_t sampleTriangleByError(double u) const;

  // --- A step: begin, apply triangulation operations, settle, then accept or reject -------------
  void beginStep();
  /// Sets v's height (and the data height it sits on), journaled; its star is re-evaluated.
  void setHeight(std::int32_t v, double h, double data_h);
  /// Re-buckets the touched triangles, optionally re-optimizes `moved` vertex's height (least
  /// squares) or sets it to its data height, and updates the touched triangles' errors. Returns the
  /// change of E. The same as settleFit() then settleEnergy().
  double settle(std::int32_t moved, HeightMode mode) {
    settleFit(moved, mode);
    return settleEnergy();
  }
  /// settle()'s first half: re-buckets, sets the height and fits the touched triangles' points.
  /// Returns a lower bound of the change of E (the data domain's terms of the new triangles, which
  /// are >= 0, left out; exact with the hull domain). E and the triangle errors are not changed yet.
  /// Returns infinity, without fitting every point, as soon as the bound is sure to exceed
  /// `reject_above` (then only reject() may follow).
  double settleFit(std::int32_t moved, HeightMode mode,
                   double reject_above = std::numeric_limits<double>::infinity());
  /// settle()'s second half: the touched triangles' energies; returns the change of E.
  double settleEnergy();
  void accept();
  void reject();

 private:
  const SubDomain* domain_;
  Triangulation tri_;
  PointBuckets buckets_;
  std::vector<double> heights_, data_heights_;
  std::vector<double> tri_error_;
  std::vector<char> tri_surface_;  // the data domain: triangle t is surface (with tri_error_[t])
  double error_ = 0.0;
  double height_prior_ = 0.0;
  double weight_ = 1.0;  // points each bucketed point counts for (usePoints)
  double min_separation_ = 0.0;
  std::int32_t locked_outline_ = 0;
  const SurfaceSupport* support_ = nullptr;
  bool islands_ = false;  // the support has islands: a triangle that is not surface costs their mass
  double support_share_ = 0.5, near_ = 2.0, chord_ = 0.1, far_cap_ = 1.0, reach2_ = 0.0, outside2_ = 0.0;
  std::vector<double> fenwick_;  // prefix sums of tri_error_ (1-based)

  // The data domain's vertex use: per vertex, the surface triangles using it; per triangle slot,
  // the corners counted for it (kNone: not counted).
  std::vector<std::int32_t> vertex_uses_;
  std::vector<std::array<std::int32_t, 3>> counted_corners_;
  std::int32_t used_vertices_ = 0;
  /// Counts triangle slot t's corners as they are now (if alive and surface) instead of before.
  void recount(std::int32_t t);
  void countCorners(const std::array<std::int32_t, 3>& corners, std::int32_t delta);

  void setTriangleError(std::int32_t t, double e);
  /// Triangle t's energy and whether it is surface, from its current heights and bucket.
  double evaluate(std::int32_t t, bool& surface) const {
    return evaluate(t, weight_ * fitTriangle(t).sse, buckets_.points(t).size(), surface);
  }
  /// The same, given the weighted sum of squared residuals of its points and how many they are.
  double evaluate(std::int32_t t, double sse, std::size_t points, bool& surface) const;
  void rebuildFenwick();

  // Step journal.
  std::vector<std::int32_t> step_triangles_;
  std::vector<double> step_sse_;  // per step triangle, its points' weighted squared residuals (settleFit)
  std::vector<std::size_t> step_points_;  // and how many points it holds
  /// A staged triangle's sums (settleFit): residuals r against the heights before the moved
  /// vertex's least squares, its barycentric weight l (0 when not a corner).
  struct StagedFit {
    LinearPiece piece;
    BarycentricWeight weight;
    double rr = 0.0, lr = 0.0, ll = 0.0;
    std::size_t points = 0;
  };
  std::vector<StagedFit> staged_fits_;
  /// A lower bound of the staged triangles' weighted squared residuals from the points fitted so
  /// far, whatever the moved vertex's height.
  double stagedLowerBound() const;
  /// settleFit()'s parts: the staged region's pieces (`moved`: the vertex whose weight is summed,
  /// or kNone); one source's points added to the sums; the moved vertex's least-squares height
  /// from the sums.
  void prepareStagedFits(std::int32_t moved);
  void fitStagedSource(std::size_t j);
  double leastSquaresHeight(std::int32_t v) const;
  std::vector<std::pair<std::int32_t, double>> old_errors_;
  std::vector<std::pair<std::int32_t, char>> old_surface_;  // the data domain's surface flags
  std::vector<std::pair<std::int32_t, std::array<std::int32_t, 3>>> old_counted_;  // and counted corners
  std::vector<std::pair<std::int32_t, std::array<double, 2>>> old_heights_;
  double error_before_step_ = 0.0;
};

}  // namespace olsa::annealing
