#include "spline_model.h"

#include "plane.h"
#include "surface_support.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <limits>

namespace olsa::annealing {

SplineModel::SplineModel(const SubDomain& domain, Triangulation tri, std::vector<double> heights,
                         std::vector<double> data_heights, double height_prior)
    : domain_(&domain),
      tri_(std::move(tri)),
      heights_(std::move(heights)),
      data_heights_(std::move(data_heights)),
      height_prior_(height_prior) {
  if (!domain.sites.empty()) {
    const geometry::SubDomainBounds box = geometry::boundsOf(domain);
    min_separation_ = 1e-6 * std::sqrt(box.area() / static_cast<double>(domain.sites.size()));
  }
  usePoints({});
}

void SplineModel::usePoints(const std::vector<std::uint32_t>& subset) {
  const SubDomain& d = *domain_;
  const std::size_t count = subset.empty() ? d.sites.size() : subset.size();
  std::vector<triangulation::BucketPoint> points(count);
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t i = subset.empty() ? k : subset[k];
    points[k] = {d.sites[i].x, d.sites[i].y, d.heights[i]};
  }
  weight_ = static_cast<double>(d.sites.size()) / static_cast<double>(points.size());
  buckets_.assign(tri_, points);
  recomputeAll();
}

TriangleFit SplineModel::fitTriangle(std::int32_t t) const {
  TriangleFit fit;
  const auto& pts = buckets_.points(t);
  if (pts.empty()) return fit;
  const std::int32_t a = tri_.origin(3 * t), b = tri_.origin(3 * t + 1), c = tri_.origin(3 * t + 2);
  const LinearPiece piece(tri_.site(a), heights_[a], tri_.site(b), heights_[b], tri_.site(c), heights_[c]);
  double sse = 0.0, worst = -1.0;
  std::int32_t worst_index = -1;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double r = pts[i].value - piece(pts[i].s, pts[i].t);
    sse += r * r;
    if (std::fabs(r) > worst) {
      worst = std::fabs(r);
      worst_index = static_cast<std::int32_t>(i);
    }
  }
  fit.sse = sse;
  fit.max_abs = worst;
  fit.worst = worst_index;
  return fit;
}

void SplineModel::setSupport(const SurfaceSupport* support, const Options& options) {
  support_ = support;
  islands_ = support && support->hasIslands();
  support_share_ = options.support_share;
  near_ = options.support_near;
  chord_ = options.support_chord;
  far_cap_ = options.support_far_cap;
  const double spacing = support ? support->spacing() : 0.0;
  reach2_ = (options.support_reach * spacing) * (options.support_reach * spacing);
  outside2_ = (options.outside_reach * spacing) * (options.outside_reach * spacing);
  recomputeAll();
}

namespace {
SurfaceSupport::Coverage coverageOf(const SurfaceSupport& support, const Triangulation& tri,
                                    const std::vector<double>& heights, std::int32_t t, double near, double chord,
                                    double far_cap, bool island, double island_below) {
  const std::int32_t a = tri.origin(3 * t), b = tri.origin(3 * t + 1), c = tri.origin(3 * t + 2);
  return support.coverage(tri.site(a), heights[a], tri.site(b), heights[b], tri.site(c), heights[c], near, chord,
                          far_cap, island, island_below);
}
double surfaceArea(const Triangulation& tri, const std::vector<double>& heights, std::int32_t t) {
  const std::int32_t a = tri.origin(3 * t), b = tri.origin(3 * t + 1), c = tri.origin(3 * t + 2);
  const geometry::Point2 &pa = tri.site(a), &pb = tri.site(b), &pc = tri.site(c);
  const double u[3] = {pb.x - pa.x, pb.y - pa.y, heights[b] - heights[a]};
  const double v[3] = {pc.x - pa.x, pc.y - pa.y, heights[c] - heights[a]};
  const double x = u[1] * v[2] - u[2] * v[1], y = u[2] * v[0] - u[0] * v[2], z = u[0] * v[1] - u[1] * v[0];
  return 0.5 * std::sqrt(x * x + y * y + z * z);
}
}  // namespace

bool SplineModel::isSurface(std::int32_t t) const { return !support_ || tri_surface_[t] != 0; }

double SplineModel::triangleEnergy(std::int32_t t) const {
  bool surface = true;
  return evaluate(t, surface);
}

double SplineModel::evaluate(std::int32_t t, double sse, std::size_t points, bool& surface) const {
  surface = true;
  if (!support_) return sse;
  // The island mass only counts for a triangle that is not surface.
  const SurfaceSupport::Coverage cover =
      coverageOf(*support_, tri_, heights_, t, near_, chord_, far_cap_, islands_, support_share_);
  surface = cover.share >= support_share_;
  if (surface) {
    // The uncovered part of a surface triangle costs like the points it would hold if it were data,
    // each a reach away, or farther where the part lies farther from the data.
    const double missing = (1.0 - cover.share) * surfaceArea(tri_, heights_, t) / support_->areaPerPoint();
    return sse + missing * reach2_ * cover.far_factor;
  }
  // Points under a triangle that is not surface are left out: their residual still counts (leaving
  // a misfit out is never cheaper than fitting it), plus a reach each.
  // Points of an island that is left out lie as far from the mesh as the island from the other data.
  return sse + weight_ * static_cast<double>(points) * outside2_ + cover.island;
}

void SplineModel::recomputeAll() {
  tri_error_.assign(tri_.triangleSlots(), 0.0);
  tri_surface_.assign(tri_.triangleSlots(), 1);
  vertex_uses_.assign(tri_.vertexSlots(), 0);
  counted_corners_.assign(tri_.triangleSlots(), {kNone, kNone, kNone});
  used_vertices_ = 0;
  error_ = 0.0;
  for (std::int32_t t = 0; t < tri_.triangleSlots(); ++t) {
    if (!tri_.triangleAlive(t)) continue;
    bool surface = true;
    tri_error_[t] = evaluate(t, surface);
    tri_surface_[t] = surface;
    error_ += tri_error_[t];
    if (support_) recount(t);
  }
  rebuildFenwick();
}

void SplineModel::countCorners(const std::array<std::int32_t, 3>& corners, std::int32_t delta) {
  if (corners[0] == kNone) return;
  for (const std::int32_t v : corners) {
    if (static_cast<std::size_t>(v) >= vertex_uses_.size()) vertex_uses_.resize(v + 1, 0);
    const bool was_used = vertex_uses_[v] > 0;
    vertex_uses_[v] += delta;
    used_vertices_ += (vertex_uses_[v] > 0 ? 1 : 0) - (was_used ? 1 : 0);
  }
}

void SplineModel::recount(std::int32_t t) {
  if (counted_corners_.size() < static_cast<std::size_t>(tri_.triangleSlots()))
    counted_corners_.resize(tri_.triangleSlots(), {kNone, kNone, kNone});
  std::array<std::int32_t, 3> now{kNone, kNone, kNone};
  if (tri_.triangleAlive(t) && tri_surface_[t]) now = {tri_.origin(3 * t), tri_.origin(3 * t + 1), tri_.origin(3 * t + 2)};
  countCorners(counted_corners_[t], -1);
  countCorners(now, +1);
  counted_corners_[t] = now;
}

void SplineModel::resumError() {
  error_ = 0.0;
  for (std::int32_t t = 0; t < tri_.triangleSlots(); ++t)
    if (tri_.triangleAlive(t)) error_ += tri_error_[t];
  rebuildFenwick();  // also clears the rounding drift of the incremental updates
}

void SplineModel::rebuildFenwick() {
  const std::size_t n = tri_error_.size();
  fenwick_.assign(n + 1, 0.0);
  for (std::size_t i = 1; i <= n; ++i) {
    fenwick_[i] += tri_error_[i - 1];
    const std::size_t parent = i + (i & (~i + 1));
    if (parent <= n) fenwick_[parent] += fenwick_[i];
  }
}

void SplineModel::setTriangleError(std::int32_t t, double e) {
  const auto index = static_cast<std::size_t>(t);
  if (index >= tri_error_.size()) {
    tri_error_.resize(index + 1, 0.0);
    rebuildFenwick();
  }
  const double delta = e - tri_error_[index];
  tri_error_[index] = e;
  for (std::size_t i = index + 1; i < fenwick_.size(); i += i & (~i + 1)) fenwick_[i] += delta;
}

std::int32_t SplineModel::sampleTriangleByError(double u) const {
  const std::size_t n = fenwick_.size() - 1;
  double total = 0.0;
  for (std::size_t i = n; i > 0; i -= i & (~i + 1)) total += fenwick_[i];
  if (!(total > 0.0)) return kNone;
  double target = u * total;
  std::size_t pos = 0, step = 1;
  while (step * 2 <= n) step *= 2;
  for (; step > 0; step /= 2) {
    if (pos + step <= n && fenwick_[pos + step] <= target) {
      pos += step;
      target -= fenwick_[pos];
    }
  }
  // pos is the number of slots whose cumulative error is <= target: the slot drawn is pos.
  const auto t = static_cast<std::int32_t>(std::min(pos, n - 1));
  return tri_.triangleAlive(t) && tri_error_[t] > 0.0 ? t : kNone;
}

double SplineModel::recomputeError(double* max_abs) const {
  double e = 0.0, m = 0.0;
  for (std::int32_t t = 0; t < tri_.triangleSlots(); ++t) {
    if (!tri_.triangleAlive(t)) continue;
    if (!support_) {
      const TriangleFit fit = fitTriangle(t);
      e += weight_ * fit.sse;
      m = std::max(m, fit.max_abs);
      continue;
    }
    bool surface = true;
    e += evaluate(t, surface);
    if (surface) m = std::max(m, fitTriangle(t).max_abs);
  }
  if (max_abs) *max_abs = m;
  return e;
}

double SplineModel::plateletError(std::int32_t v) const {
  double e = 0.0;
  const std::int32_t start = tri_.vertexEdge(v);
  std::int32_t h = start;
  do {
    e += tri_error_[h / 3];
    h = tri_.twin(Triangulation::prev(h));
  } while (h != kNone && h != start);
  return e;
}

double SplineModel::optimalHeight(std::int32_t v) const {
  // Residual of point i: w_i - lambda_i h with w_i = z_i - (the other two corners' part). The
  // minimizer is h = sum(lambda w) / sum(lambda^2).
  double num = 0.0, den = 0.0;
  const std::int32_t start = tri_.vertexEdge(v);
  std::int32_t e = start;
  do {
    const std::int32_t t = e / 3;
    const std::int32_t b = tri_.destination(e), c = tri_.origin(Triangulation::prev(e));
    const BarycentricWeight weight_v(tri_.site(v), tri_.site(b), tri_.site(c));
    // The other corners with v's height set to 0.
    const LinearPiece rest(tri_.site(v), 0.0, tri_.site(b), heights_[b], tri_.site(c), heights_[c]);
    for (const auto& p : buckets_.points(t)) {
      const double lambda = weight_v(p.s, p.t);
      const double w = p.value - rest(p.s, p.t);
      num += lambda * w;
      den += lambda * lambda;
    }
    e = tri_.twin(Triangulation::prev(e));
  } while (e != kNone && e != start);
  num *= weight_;
  den *= weight_;
  num += height_prior_ * data_heights_[v];
  den += height_prior_;
  return den > 0.0 ? num / den : data_heights_[v];
}

void SplineModel::refitHeights() {
  const std::int32_t n = tri_.vertexSlots();
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(9 * static_cast<std::size_t>(tri_.triangleCount()) + static_cast<std::size_t>(n));
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  double trace = 0.0;
  for (std::int32_t t = 0; t < tri_.triangleSlots(); ++t) {
    if (!tri_.triangleAlive(t)) continue;
    const std::int32_t corner[3] = {tri_.origin(3 * t), tri_.origin(3 * t + 1), tri_.origin(3 * t + 2)};
    const BarycentricWeight w0(tri_.site(corner[0]), tri_.site(corner[1]), tri_.site(corner[2]));
    const BarycentricWeight w1(tri_.site(corner[1]), tri_.site(corner[2]), tri_.site(corner[0]));
    double m[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, r[3] = {0, 0, 0};
    for (const auto& p : buckets_.points(t)) {
      const double l0 = w0(p.s, p.t), l1 = w1(p.s, p.t);
      const double l[3] = {l0, l1, 1.0 - l0 - l1};
      for (int i = 0; i < 3; ++i) {
        r[i] += l[i] * p.value;
        for (int j = 0; j < 3; ++j) m[i][j] += l[i] * l[j];
      }
    }
    for (int i = 0; i < 3; ++i) {
      if (corner[i] < locked_outline_) continue;  // a locked height: its own row below
      rhs[corner[i]] += weight_ * r[i];
      trace += weight_ * m[i][i];
      for (int j = 0; j < 3; ++j) {
        if (m[i][j] == 0.0) continue;
        if (corner[j] < locked_outline_)
          rhs[corner[i]] -= weight_ * m[i][j] * heights_[corner[j]];  // a known term
        else
          triplets.emplace_back(corner[i], corner[j], weight_ * m[i][j]);
      }
    }
  }
  // A tiny pull toward the data heights keeps unconstrained vertices (no point in the platelet)
  // determined; it is far below the data term wherever points exist.
  const double mu = std::max(height_prior_, 1e-9 * std::max(trace / std::max(1, n), 1e-300));
  for (std::int32_t v = 0; v < n; ++v) {
    if (!tri_.vertexAlive(v)) continue;
    if (v < locked_outline_) {
      triplets.emplace_back(v, v, 1.0);
      rhs[v] = heights_[v];
      continue;
    }
    triplets.emplace_back(v, v, mu);
    rhs[v] += mu * data_heights_[v];
  }
  Eigen::SparseMatrix<double> normal(n, n);
  normal.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal);
  if (solver.info() != Eigen::Success) return;
  const Eigen::VectorXd h = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !h.allFinite()) return;
  for (std::int32_t v = locked_outline_; v < n; ++v)
    if (tri_.vertexAlive(v)) heights_[v] = h[v];
  recomputeAll();
}

void SplineModel::beginStep() {
  tri_.beginStep();
  step_triangles_.clear();
  old_errors_.clear();
  old_surface_.clear();
  old_counted_.clear();
  old_heights_.clear();
  error_before_step_ = error_;
}

void SplineModel::setHeight(std::int32_t v, double h, double data_h) {
  if (static_cast<std::size_t>(v) >= heights_.size()) {
    heights_.resize(v + 1, 0.0);
    data_heights_.resize(v + 1, 0.0);
  }
  old_heights_.push_back({v, {heights_[v], data_heights_[v]}});
  // The star's triangles change with the height: re-evaluate them in settle().
  if (v < tri_.vertexSlots() && tri_.vertexAlive(v) && heights_[v] != h) tri_.touchStar(v);
  heights_[v] = h;
  data_heights_[v] = data_h;
}

double SplineModel::stagedLowerBound() const {
  double fixed = 0.0, rr = 0.0, lr = 0.0, ll = 0.0;
  for (const StagedFit& f : staged_fits_) {
    if (f.weight.inv_det == 0.0) {
      fixed += f.rr;
    } else {
      rr += f.rr;
      lr += f.lr;
      ll += f.ll;
    }
  }
  // min over dz of rr - 2 dz lr + dz^2 ll
  const double moving = ll > 0.0 ? std::max(0.0, rr - lr * lr / ll) : rr;
  return weight_ * (fixed + moving);
}

void SplineModel::prepareStagedFits(std::int32_t moved) {
  const std::int32_t region = buckets_.stagedTriangles();
  staged_fits_.clear();
  for (std::int32_t k = 0; k < region; ++k) {
    const std::int32_t t = buckets_.stagedSlot(k);
    const std::int32_t c[3] = {tri_.origin(3 * t), tri_.origin(3 * t + 1), tri_.origin(3 * t + 2)};
    staged_fits_.push_back({LinearPiece(tri_.site(c[0]), heights_[c[0]], tri_.site(c[1]), heights_[c[1]], tri_.site(c[2]), heights_[c[2]]),
                            BarycentricWeight(tri_.site(c[0]), tri_.site(c[1]), tri_.site(c[2]))});
    StagedFit& f = staged_fits_.back();
    const std::int32_t corner = c[0] == moved ? 0 : c[1] == moved ? 1 : c[2] == moved ? 2 : -1;
    if (moved == kNone || corner < 0) {
      f.weight.inv_det = 0.0;  // l = 0: the moved vertex is not a corner
    } else {
      f.weight = BarycentricWeight(tri_.site(c[corner]), tri_.site(c[(corner + 1) % 3]), tri_.site(c[(corner + 2) % 3]));
    }
  }
}

void SplineModel::fitStagedSource(std::size_t j) {
  const std::int32_t* owner = buckets_.classify(tri_, j);
  const auto& points = buckets_.stagedPoints(j);
  // Runs of points with one owner (most of an old triangle's points stay together) are summed in
  // registers.
  for (std::size_t i = 0; i < points.size();) {
    const std::int32_t k = owner[i];
    StagedFit& f = staged_fits_[k];
    double rr = 0.0, lr = 0.0, ll = 0.0;
    const std::size_t run_begin = i;
    for (; i < points.size() && owner[i] == k; ++i) {
      const triangulation::BucketPoint& p = points[i];
      const double r = p.value - f.piece(p.s, p.t);
      const double l = f.weight(p.s, p.t);
      rr += r * r;
      lr += l * r;
      ll += l * l;
    }
    f.rr += rr;
    f.lr += lr;
    f.ll += ll;
    f.points += i - run_begin;
  }
}

double SplineModel::leastSquaresHeight(std::int32_t v) const {
  // Residual of point i at height z0 + dz: r_i - l_i dz; the minimizer of the weighted sum plus
  // prior * (z - data height)^2 over v's star (all of it in the region).
  const double z0 = heights_[v];
  double lr = 0.0, ll = 0.0;
  const std::int32_t start = tri_.vertexEdge(v);
  std::int32_t e = start;
  do {
    const std::int32_t k = buckets_.stagedIndex(e / 3);
    if (k < 0) throw std::logic_error("olsa: internal error: a moved vertex's triangle was not touched");
    lr += staged_fits_[k].lr;
    ll += staged_fits_[k].ll;
    e = tri_.twin(Triangulation::prev(e));
  } while (e != kNone && e != start);
  const double num = weight_ * (lr + z0 * ll) + height_prior_ * data_heights_[v];
  const double den = weight_ * ll + height_prior_;
  return den > 0.0 ? num / den : data_heights_[v];
}

double SplineModel::settleFit(std::int32_t moved, HeightMode mode, double reject_above) {
  // The triangles to re-evaluate: those the operations touched (staging clears the list).
  const auto& touched = tri_.touchedTriangles();
  step_triangles_.assign(touched.begin(), touched.end());
  buckets_.stage(tri_);
  if (tri_error_.size() < static_cast<std::size_t>(tri_.triangleSlots())) {
    tri_error_.resize(tri_.triangleSlots(), 0.0);
    rebuildFenwick();
  }
  // 1. The staged points, one old triangle at a time: per new triangle the residuals r against
  //    the current heights and the moved vertex's barycentric weight l (where it is a corner).
  //    Sums of r^2, l r and l^2 give the squared residuals for any height of the moved vertex.
  const bool optimize = moved != kNone && mode == HeightMode::LeastSquares;
  prepareStagedFits(optimize ? moved : kNone);
  // Every sum of squares only grows with more points, and so does its minimum over the moved
  // vertex's height: once that lower bound of the change of E passes `reject_above`, the step is
  // rejected without the rest of its points.
  double before = 0.0;
  for (const std::int32_t t : step_triangles_) before += tri_error_[t];
  const bool may_stop = reject_above < std::numeric_limits<double>::infinity();
  const double stop_above = reject_above + 1e-9 * std::fabs(reject_above);  // beyond rounding
  const std::size_t sources = buckets_.stagedSources();
  for (std::size_t j = 0; j < sources; ++j) {
    fitStagedSource(j);
    if (may_stop && j + 1 < sources && stagedLowerBound() - before > stop_above) return std::numeric_limits<double>::infinity();
  }
  // 2. The moved vertex's least-squares height.
  double dz = 0.0;
  if (optimize) {
    const double h = leastSquaresHeight(moved);
    dz = h - heights_[moved];
    setHeight(moved, h, data_heights_[moved]);
  }
  // 3. Each touched triangle's weighted squared residuals at that height.
  step_sse_.clear();
  step_points_.clear();
  double bound = 0.0;
  for (const std::int32_t t : step_triangles_) {
    const std::int32_t k = tri_.triangleAlive(t) ? buckets_.stagedIndex(t) : -1;
    double sse = 0.0;
    std::size_t points = 0;
    if (k >= 0) {
      const StagedFit& f = staged_fits_[k];
      sse = weight_ * std::max(0.0, f.rr - 2.0 * dz * f.lr + dz * dz * f.ll);
      points = f.points;
    }
    step_sse_.push_back(sse);
    step_points_.push_back(points);
    bound += sse - tri_error_[t];
  }
  return bound;
}

double SplineModel::settleEnergy() {
  double delta = 0.0;
  if (support_ && tri_surface_.size() < tri_error_.size()) tri_surface_.resize(tri_error_.size(), 1);
  for (std::size_t k = 0; k < step_triangles_.size(); ++k) {
    const std::int32_t t = step_triangles_[k];
    const double old = tri_error_[t];
    bool surface = true;
    const double now = tri_.triangleAlive(t) ? evaluate(t, step_sse_[k], step_points_[k], surface) : 0.0;
    old_errors_.push_back({t, old});
    setTriangleError(t, now);
    if (support_) {
      old_surface_.push_back({t, tri_surface_[t]});
      tri_surface_[t] = surface;
      old_counted_.push_back({t, t < static_cast<std::int32_t>(counted_corners_.size())
                                     ? counted_corners_[t]
                                     : std::array<std::int32_t, 3>{kNone, kNone, kNone}});
      recount(t);
    }
    delta += now - old;
  }
  error_ += delta;
  return delta;
}

void SplineModel::accept() {
  tri_.commitStep();
  buckets_.commit();
}

void SplineModel::reject() {
  tri_.rollbackStep();
  buckets_.rollback();
  for (auto it = old_errors_.rbegin(); it != old_errors_.rend(); ++it) setTriangleError(it->first, it->second);
  for (auto it = old_surface_.rbegin(); it != old_surface_.rend(); ++it) tri_surface_[it->first] = it->second;
  for (auto it = old_counted_.rbegin(); it != old_counted_.rend(); ++it) {
    countCorners(counted_corners_[it->first], -1);
    countCorners(it->second, +1);
    counted_corners_[it->first] = it->second;
  }
  for (auto it = old_heights_.rbegin(); it != old_heights_.rend(); ++it) {
    heights_[it->first] = it->second[0];
    data_heights_[it->first] = it->second[1];
  }
  error_ = error_before_step_;
}

}  // namespace olsa::annealing
