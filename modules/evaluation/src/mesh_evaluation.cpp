#include <olsa/evaluation/mesh_evaluation.h>
#include <olsa/evaluation/cloud_scale.h>

#include <olsa/geometry/point_triangle_distance.h>
#include <olsa/geometry/predicates.h>
#include <olsa/io/kd_tree.h>
#include <olsa/io/mesh_io.h>
#include <olsa/mesh/edge_table.h>
#include <olsa/segmentation/plane_choice.h>


#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace olsa::evaluation {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

constexpr double kInf = std::numeric_limits<double>::infinity();
// Relative slack that covers the float32 kd-tree (2^-24 per coordinate) many times over.
constexpr double kTreeSlack = 1e-5;

using Vec3 = std::array<double, 3>;

double maxAbs(const Vec3& p) { return std::max({std::fabs(p[0]), std::fabs(p[1]), std::fabs(p[2])}); }

Eigen::Vector3d toEigen(const Vec3& p) { return {p[0], p[1], p[2]}; }

/// A float32 kd-tree over sample balls of triangles: every triangle is cut into m x m congruent
/// sub-triangles (m = ceil(R_T / h), R_T its largest centroid-vertex distance), so that every
/// point of a triangle lies within h of the centroid of one of its pieces. h starts at the median
/// R_T and doubles while the pieces would exceed 16 per triangle; one large triangle then costs a
/// few more tree entries instead of widening every search.
class SampleIndex {
 public:

  void build(const std::vector<std::array<Vec3, 3>>& tris) {
    const std::size_t n = tris.size();
    owner_.clear();
    radius_.clear();
    centre_scale_ = 0.0;
    std::vector<double> r(n);
    for (std::size_t t = 0; t < n; ++t) {
      r[t] = ballOf(tris[t][0], tris[t][1], tris[t][2]).second;
      for (const auto& q : tris[t]) centre_scale_ = std::max(centre_scale_, maxAbs(q));
    }
    if (n == 0) return;
    std::vector<double> sorted = r;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(n / 2), sorted.end());
    double step = sorted[n / 2];
    const double largest = *std::max_element(r.begin(), r.end());
    if (!(step > 0.0)) step = largest > 0.0 ? largest / 64.0 : 1.0;
    auto pieces = [&](double radius) {
      const double m = std::min(4096.0, std::max(1.0, std::ceil(radius / step)));
      return m * m;
    };
    for (;;) {
      double total = 0.0;
      for (const double x : r) total += pieces(x);
      if (total <= 16.0 * static_cast<double>(n) + 1024.0) break;
      step *= 2.0;
    }
    std::vector<Eigen::Vector3d> centres;
    auto add = [&](const Vec3& a, const Vec3& b, const Vec3& c, std::size_t t) {
      const auto ball = ballOf(a, b, c);
      owner_.push_back(static_cast<std::int32_t>(t));
      radius_.push_back(ball.second);
      centres.push_back(toEigen(ball.first));
    };
    for (std::size_t t = 0; t < n; ++t) {
      const auto m = static_cast<int>(std::sqrt(pieces(r[t])) + 0.5);
      const Vec3 &a = tris[t][0], &b = tris[t][1], &c = tris[t][2];
      if (m == 1) {
        add(a, b, c, t);
        continue;
      }
      auto at = [&](int i, int j) {
        const double u = static_cast<double>(i) / m, v = static_cast<double>(j) / m;
        return Vec3{a[0] + u * (b[0] - a[0]) + v * (c[0] - a[0]), a[1] + u * (b[1] - a[1]) + v * (c[1] - a[1]),
                    a[2] + u * (b[2] - a[2]) + v * (c[2] - a[2])};
      };
      for (int j = 0; j < m; ++j) {
        for (int i = 0; i + j < m; ++i) {
          add(at(i, j), at(i + 1, j), at(i, j + 1), t);
          if (i + j + 2 <= m) add(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1), t);
        }
      }
    }
    h_ = *std::max_element(radius_.begin(), radius_.end());
    tree_.build(centres);
  }

  bool empty() const { return owner_.empty(); }
  std::size_t size() const { return owner_.size(); }
  /// The largest piece radius: every point of a triangle is within it of one of its pieces.
  double pieceRadius() const { return h_; }
  std::int32_t owner(std::int32_t item) const { return owner_[static_cast<std::size_t>(item)]; }
  double radius(std::int32_t item) const { return radius_[static_cast<std::size_t>(item)]; }
  /// Slack for float32 distances (and the rounding of the pieces) around p.
  double margin(const Vec3& p) const { return kTreeSlack * (maxAbs(p) + centre_scale_) + 1e-300; }

  /// Pieces whose centre is within `r` of p (plus slack); `sq` gets the float32 squared distances.
  void within(const Vec3& p, double r, pcl::Indices& items, std::vector<double>& sq) const {
    tree_.within(toEigen(p), r * (1.0 + kTreeSlack) + margin(p), items, sq);
  }
  void nearest(const Vec3& p, std::size_t k, pcl::Indices& items, std::vector<double>& sq) const {
    tree_.nearest(toEigen(p), k, items, sq);
  }

  /// Centroid and largest centroid-vertex distance (slightly enlarged for its own rounding).
  static std::pair<Vec3, double> ballOf(const Vec3& a, const Vec3& b, const Vec3& c) {
    Vec3 m;
    for (int k = 0; k < 3; ++k) m[k] = (a[k] + b[k] + c[k]) / 3.0;
    double r = 0.0;
    for (const Vec3* q : {&a, &b, &c}) {
      const double dx = (*q)[0] - m[0], dy = (*q)[1] - m[1], dz = (*q)[2] - m[2];
      r = std::max(r, std::sqrt(dx * dx + dy * dy + dz * dz));
    }
    return {m, r * (1.0 + 1e-12)};
  }

 private:
  std::vector<std::int32_t> owner_;
  std::vector<double> radius_;
  double h_ = 0.0;
  double centre_scale_ = 0.0;
  io::KdTree tree_{false};
};

struct Scratch {
  pcl::Indices items;
  std::vector<double> sq;
  std::vector<std::uint32_t> stamp;  // per triangle: the query that last tested it
  std::uint32_t query = 0;
  /// Starts a query over `triangles` triangles.
  void next(std::size_t triangles) {
    if (stamp.size() != triangles) stamp.assign(triangles, 0);
    if (++query == 0) {
      std::fill(stamp.begin(), stamp.end(), 0);
      query = 1;
    }
  }
  /// True the first time `t` is seen in this query.
  bool first(std::int32_t t) {
    auto& s = stamp[static_cast<std::size_t>(t)];
    if (s == query) return false;
    s = query;
    return true;
  }
};

void checkMesh(const std::vector<Eigen::Vector3d>& vertices, const std::vector<Triangle>& triangles) {
  if (triangles.empty()) throw std::invalid_argument("olsa: the mesh has no triangles");
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (!vertices[i].allFinite()) throw std::invalid_argument("olsa: mesh vertex " + std::to_string(i) + " is not finite");
  }
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (const auto v : triangles[t]) {
      if (v < 0 || static_cast<std::size_t>(v) >= vertices.size()) {
        throw std::invalid_argument("olsa: triangle " + std::to_string(t) + " references vertex " + std::to_string(v) +
                                    " of " + std::to_string(vertices.size()));
      }
    }
  }
}

}  // namespace

// --- Exact point-to-mesh distance ----------------------------------------------------------------

namespace {

struct MeshEngine {
  Eigen::Vector3d pivot;
  std::vector<Vec3> v;  // re-centred vertices
  std::vector<Triangle> tris;
  SampleIndex index;

  MeshEngine(const std::vector<Eigen::Vector3d>& vertices, const std::vector<Triangle>& triangles, const Eigen::Vector3d& p)
      : pivot(p), tris(triangles) {
    checkMesh(vertices, triangles);
    if (!pivot.allFinite()) throw std::invalid_argument("olsa: the re-centring pivot is not finite");
    v.reserve(vertices.size());
    for (const auto& x : vertices) v.push_back({x.x() - pivot.x(), x.y() - pivot.y(), x.z() - pivot.z()});
    std::vector<std::array<Vec3, 3>> corners(tris.size());
    for (std::size_t t = 0; t < tris.size(); ++t) corners[t] = {v[tris[t][0]], v[tris[t][1]], v[tris[t][2]]};
    index.build(corners);
  }

  Vec3 local(const Eigen::Vector3d& p) const { return {p.x() - pivot.x(), p.y() - pivot.y(), p.z() - pivot.z()}; }

  double triangle(const Vec3& p, std::int32_t t) const {
    const Triangle& tri = tris[static_cast<std::size_t>(t)];
    return geometry::pointTriangleSquaredDistance(p.data(), v[tri[0]].data(), v[tri[1]].data(), v[tri[2]].data());
  }

  double bruteForce(const Vec3& p, std::int32_t* which) const {
    double best = kInf;
    std::int32_t arg = -1;
    for (std::size_t t = 0; t < tris.size(); ++t) {
      const double d = triangle(p, static_cast<std::int32_t>(t));
      if (d < best) best = d, arg = static_cast<std::int32_t>(t);
    }
    if (which) *which = arg;
    return best;
  }

  double query(const Vec3& p, Scratch& s, std::int32_t* which) const {
    double best = kInf;
    std::int32_t arg = -1;
    s.next(tris.size());
    auto consider = [&](std::int32_t t) {
      if (!s.first(t)) return;
      const double d = triangle(p, t);
      if (d < best) best = d, arg = t;
    };
    // A first bound from the nearest pieces, then every piece that can hold a closer point: the
    // closest point q* of the closest triangle lies in a piece S, |p - c_S| <= d* + R_S.
    index.nearest(p, 2, s.items, s.sq);
    for (const auto i : s.items) consider(index.owner(i));
    const double bound = std::sqrt(best);
    index.within(p, bound + index.pieceRadius(), s.items, s.sq);
    const double slack = bound * kTreeSlack + index.margin(p);
    for (std::size_t k = 0; k < s.items.size(); ++k) {
      // |p - c_S| - R_S is a lower bound of the distance to the piece.
      if (std::sqrt(s.sq[k]) - index.radius(s.items[k]) > bound + slack) continue;
      consider(index.owner(s.items[k]));
    }
    if (which) *which = arg;
    return best;
  }
};

}  // namespace

struct PointToMeshDistance::Impl : MeshEngine {
  using MeshEngine::MeshEngine;
};

PointToMeshDistance::PointToMeshDistance(const std::vector<Eigen::Vector3d>& vertices,
                                         const std::vector<Triangle>& triangles, const Eigen::Vector3d& pivot)
    : impl_(std::make_unique<Impl>(vertices, triangles, pivot)) {}
PointToMeshDistance::~PointToMeshDistance() = default;

double PointToMeshDistance::squaredDistance(const Eigen::Vector3d& p, std::int32_t* triangle) const {
  Scratch s;
  return impl_->query(impl_->local(p), s, triangle);
}

double PointToMeshDistance::squaredDistanceBruteForce(const Eigen::Vector3d& p, std::int32_t* triangle) const {
  return impl_->bruteForce(impl_->local(p), triangle);
}

std::size_t PointToMeshDistance::indexSamples() const { return impl_->index.size(); }

// --- Statistics ------------------------------------------------------------------------------------

std::int64_t defaultSamples(std::size_t points) { return std::max<std::int64_t>(static_cast<std::int64_t>(points), 10000); }

DistanceStatistics distanceStatistics(std::vector<double> d) {
  DistanceStatistics s;
  s.count = d.size();
  if (d.empty()) return s;
  double sum = 0.0, sum2 = 0.0, mx = 0.0;
  for (const double x : d) {
    sum += x;
    sum2 += x * x;
    mx = std::max(mx, x);
  }
  const double n = static_cast<double>(d.size());
  s.mean = sum / n;
  s.rms = std::sqrt(sum2 / n);
  s.max = mx;
  // Nearest rank: the ceil(0.95 n)-th smallest (1-based), computed in integers.
  std::size_t rank = (95 * d.size() + 99) / 100;
  rank = std::max<std::size_t>(rank, 1);
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(rank - 1), d.end());
  s.p95 = d[rank - 1];
  return s;
}

// --- Validity ----------------------------------------------------------------------------------------

namespace {

/// Exactly collinear in 3D: collinear in each coordinate plane.
bool collinear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  using geometry::Point2;
  return geometry::orient2d(Point2{a.x(), a.y()}, Point2{b.x(), b.y()}, Point2{c.x(), c.y()}) == 0 &&
         geometry::orient2d(Point2{a.y(), a.z()}, Point2{b.y(), b.z()}, Point2{c.y(), c.z()}) == 0 &&
         geometry::orient2d(Point2{a.z(), a.x()}, Point2{b.z(), b.x()}, Point2{c.z(), c.x()}) == 0;
}

}  // namespace

Validity checkTopology(std::size_t vertex_count, const std::vector<Triangle>& triangles,
                       const std::vector<Eigen::Vector3d>& vertices) {
  Validity out;
  std::vector<char> referenced(vertex_count, 0);
  for (const auto& t : triangles) {
    for (const auto v : t) referenced[static_cast<std::size_t>(v)] = 1;
    if (mesh::hasRepeatedVertex(t) ||
        (vertices.size() == vertex_count && collinear(vertices[t[0]], vertices[t[1]], vertices[t[2]]))) {
      ++out.degenerate_triangles;
    }
  }
  out.unreferenced_vertices = static_cast<std::size_t>(std::count(referenced.begin(), referenced.end(), 0));
  const mesh::EdgeStatistics edges = mesh::edgeStatistics(triangles);
  out.repeated_vertex_triangles = edges.repeated_vertex_triangles;
  out.edges = edges.edges;
  out.non_manifold_edges = edges.non_manifold_edges;
  out.inconsistent_edges = edges.inconsistent_edges;
  out.boundary_edges = edges.boundary_edges;
  out.boundary_loops = edges.boundary_components;
  return out;
}

// --- Evaluation ----------------------------------------------------------------------------------------

namespace {

/// Uniform double in [0, 1) from 53 random bits (the same sequence on every platform).
double uniform01(std::uint64_t& state) {
  // splitmix64
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1p-53;
}

double norm3(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

void checkInputs(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& vertices,
                 const std::vector<Triangle>& triangles, const Options& options) {
  if (points.empty()) throw std::invalid_argument("olsa: the cloud has no points");
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) throw std::invalid_argument("olsa: cloud point " + std::to_string(i) + " is not finite");
  }
  if (options.samples < -1) throw std::invalid_argument("olsa: samples must be >= 0 (or -1: automatic)");
  checkMesh(vertices, triangles);
  if (options.plane.kind == geometry::PlaneChoice::Kind::Plane &&
      (!options.plane.plane.allFinite() || options.plane.plane.head<3>().isZero(0.0))) {
    throw std::invalid_argument("olsa: the projection plane needs finite a, b, c, d with (a, b, c) != 0");
  }
  if ((options.plane.kind == geometry::PlaneChoice::Kind::Normal || options.plane.kind == geometry::PlaneChoice::Kind::SensorView) &&
      (!options.plane.normal.allFinite() || options.plane.normal.isZero(0.0))) {
    throw std::invalid_argument("olsa: the projection normal needs to be finite and non-zero");
  }
}

/// Cloud -> mesh: the exact distance of every point to the mesh.
std::vector<double> cloudToMesh(const std::vector<Eigen::Vector3d>& points, const MeshEngine& mesh, bool brute_force) {
  std::vector<double> dist(points.size());
  Scratch scratch;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 p = mesh.local(points[i]);
    dist[i] = std::sqrt(brute_force ? mesh.bruteForce(p, nullptr) : mesh.query(p, scratch, nullptr));
  }
  return dist;
}

/// The exact (double) nearest cloud point of a re-centred query: the 4 nearest in the float32
/// tree, then, unless the farthest of them is clearly beyond the best exact distance, every
/// point within that distance plus slack.
class NearestCloudPoint {
 public:
  NearestCloudPoint(const std::vector<Eigen::Vector3d>& points, const MeshEngine& mesh, bool brute_force)
      : brute_force_(brute_force) {
    // The distinct positions only (distinctPoints: copies make the tree degenerate); an index
    // found is a position's first occurrence.
    DistinctPoints distinct = distinctPoints(points);
    first_ = std::move(distinct.first);
    local_.reserve(distinct.points.size());
    std::vector<Eigen::Vector3d> tree_points;
    tree_points.reserve(distinct.points.size());
    for (const auto& p : distinct.points) {
      local_.push_back(mesh.local(p));
      scale_ = std::max(scale_, maxAbs(local_.back()));
      tree_points.push_back(toEigen(local_.back()));
    }
    tree_.build(tree_points);
  }

  /// The distance to the nearest cloud point; `index`, if given, receives that point.
  double distance(const Vec3& q, std::size_t* index = nullptr) {
    best_ = kInf;
    best_index_ = 0;
    if (brute_force_) {
      for (std::size_t i = 0; i < local_.size(); ++i) consider(q, i);
      return done(index);
    }
    const double margin = kTreeSlack * (maxAbs(q) + scale_) + 1e-300;
    tree_.nearest(toEigen(q), 4, items_, sq_);
    for (const auto i : items_) consider(q, static_cast<std::size_t>(i));
    const double first = std::sqrt(best_);
    if (items_.size() == local_.size() ||
        std::sqrt(*std::max_element(sq_.begin(), sq_.end())) > first * (1.0 + kTreeSlack) + margin) {
      return done(index);
    }
    tree_.within(toEigen(q), first * (1.0 + kTreeSlack) + margin, items_, sq_);
    for (const auto i : items_) consider(q, static_cast<std::size_t>(i));
    return done(index);
  }

 private:
  void consider(const Vec3& q, std::size_t i) {
    const Vec3& c = local_[i];
    const double dx = q[0] - c[0], dy = q[1] - c[1], dz = q[2] - c[2];
    const double d = dx * dx + dy * dy + dz * dz;
    if (d < best_) {
      best_ = d;
      best_index_ = i;
    }
  }
  double done(std::size_t* index) const {
    if (index) *index = first_[best_index_];
    return std::sqrt(best_);
  }

  bool brute_force_;
  std::vector<std::size_t> first_;  // per tree point, the cloud index it stands for
  std::vector<Vec3> local_;
  double scale_ = 0.0;
  io::KdTree tree_{false};
  pcl::Indices items_;
  std::vector<double> sq_;
  double best_ = kInf;
  std::size_t best_index_ = 0;
};

/// Distances of the referenced mesh vertices to the cloud.
std::vector<double> vertexDistances(const std::vector<Eigen::Vector3d>& vertices, const std::vector<Triangle>& triangles,
                                    const MeshEngine& mesh, NearestCloudPoint& nearest) {
  std::vector<char> referenced(vertices.size(), 0);
  for (const auto& t : triangles)
    for (const auto v : t) referenced[static_cast<std::size_t>(v)] = 1;
  std::vector<double> out;
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    if (referenced[v]) out.push_back(nearest.distance(mesh.v[v]));
  }
  return out;
}

/// Points drawn uniformly by area over the triangles (fixed-seed splitmix64), each with its
/// triangle's area vector (twice the area, along the normal) for the orientation check.
class AreaSampler {
 public:
  AreaSampler(const MeshEngine& mesh, std::uint64_t seed) : mesh_(mesh), state_(seed) {
    const auto& tris = mesh.tris;
    cumulative_.resize(tris.size());
    normal_.resize(tris.size());
    for (std::size_t t = 0; t < tris.size(); ++t) {
      const Vec3& a = mesh.v[tris[t][0]];
      const Vec3& b = mesh.v[tris[t][1]];
      const Vec3& c = mesh.v[tris[t][2]];
      const Vec3 ab{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, ac{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      normal_[t] = {ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2], ab[0] * ac[1] - ab[1] * ac[0]};
      total_ += 0.5 * norm3(normal_[t]);
      cumulative_[t] = total_;
    }
  }

  /// Whether there is an area to sample.
  bool usable() const { return total_ > 0.0 && std::isfinite(total_); }
  const Vec3& normal(std::size_t triangle) const { return normal_[triangle]; }

  /// The next sample; `triangle` gets the triangle it lies in.
  Vec3 next(std::size_t& triangle) {
    const double u = uniform01(state_) * total_;
    auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), u);
    if (it == cumulative_.end()) --it;
    // cumulative[t - 1] <= u < cumulative[t]: triangle t, never one of zero area.
    triangle = static_cast<std::size_t>(it - cumulative_.begin());
    const auto& tri = mesh_.tris[triangle];
    const double s = std::sqrt(uniform01(state_));
    const double r2 = uniform01(state_);
    const double wa = 1.0 - s, wb = s * (1.0 - r2), wc = s * r2;
    const Vec3& a = mesh_.v[tri[0]];
    const Vec3& b = mesh_.v[tri[1]];
    const Vec3& c = mesh_.v[tri[2]];
    return {wa * a[0] + wb * b[0] + wc * c[0], wa * a[1] + wb * b[1] + wc * c[1], wa * a[2] + wb * b[2] + wc * c[2]};
  }

 private:
  const MeshEngine& mesh_;
  std::uint64_t state_;
  std::vector<double> cumulative_;
  std::vector<Vec3> normal_;
  double total_ = 0.0;
};

/// Mesh -> cloud: the referenced vertices, then `samples` points uniform by area, each with its
/// distance to the nearest cloud point; with point normals, the share of the samples whose
/// triangle faces the way the nearest point's normal does (Evaluation::normal_agreement).
void meshToCloud(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& vertices,
                 const std::vector<Triangle>& triangles, const MeshEngine& mesh, const Options& options, Evaluation& ev) {
  NearestCloudPoint nearest(points, mesh, options.brute_force);
  const std::vector<double> vertex_dist = vertexDistances(vertices, triangles, mesh, nearest);
  AreaSampler sampler(mesh, options.seed);
  const std::int64_t want = options.samples >= 0 ? options.samples : defaultSamples(points.size());
  const bool with_normals = options.point_normals != nullptr && options.point_normals->size() == points.size();
  std::vector<double> sample_dist;
  std::size_t agreeing = 0, judged = 0;
  if (sampler.usable() && want > 0) {
    sample_dist.reserve(static_cast<std::size_t>(want));
    for (std::int64_t k = 0; k < want; ++k) {
      std::size_t drawn = 0, at = 0;
      const Vec3 q = sampler.next(drawn);
      sample_dist.push_back(nearest.distance(q, &at));
      if (!with_normals) continue;
      const Eigen::Vector3d& m = (*options.point_normals)[at];
      const Vec3& n = sampler.normal(drawn);
      const double dot = n[0] * m.x() + n[1] * m.y() + n[2] * m.z();
      if (dot != 0.0) {
        ++judged;
        agreeing += dot > 0.0 ? 1 : 0;
      }
    }
    ev.samples = want;
    if (with_normals && judged > 0) ev.normal_agreement = static_cast<double>(agreeing) / static_cast<double>(judged);
  }
  const double vertex_max = vertex_dist.empty() ? 0.0 : *std::max_element(vertex_dist.begin(), vertex_dist.end());
  ev.mesh_to_cloud = distanceStatistics(sample_dist.empty() ? vertex_dist : sample_dist);
  ev.mesh_to_cloud.max = std::max(ev.mesh_to_cloud.max, vertex_max);
  ev.hausdorff = std::max(ev.cloud_to_mesh.max, ev.mesh_to_cloud.max);
}

/// The mesh projected into the frame of the vertical residuals: sites and heights of the
/// vertices, each triangle's projected orientation, and a 2D sample index (z = 0) over the
/// triangles of non-zero projected area.
class ProjectedMesh {
 public:
  ProjectedMesh(const std::vector<Eigen::Vector3d>& vertices, const std::vector<Triangle>& triangles,
                const geometry::HeightFieldProblem& problem, double vertex_precision)
      : triangles_(triangles) {
    site_.reserve(vertices.size());
    height_.reserve(vertices.size());
    for (const auto& x : vertices) {
      const Eigen::Vector3d l = problem.local_frame.toLocal(x - problem.pivot);
      site_.push_back({l.x(), l.y()});
      height_.push_back(l.z());
    }
    double lo_s = kInf, hi_s = -kInf, lo_t = kInf, hi_t = -kInf;
    for (const auto& t : triangles)
      for (const auto v : t) {
        lo_s = std::min(lo_s, site_[v].x), hi_s = std::max(hi_s, site_[v].x);
        lo_t = std::min(lo_t, site_[v].y), hi_t = std::max(hi_t, site_[v].y);
      }
    tol_ = 1e-9 * std::max(hi_s - lo_s, hi_t - lo_t) + std::max(0.0, vertex_precision);
    orientation_.assign(triangles.size(), 0);
    std::vector<std::array<Vec3, 3>> corners;
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      const auto& tri = triangles[t];
      orientation_[t] = geometry::orient2d(site_[tri[0]], site_[tri[1]], site_[tri[2]]);
      if (orientation_[t] == 0) continue;
      flat_.push_back(static_cast<std::int32_t>(t));
      corners.push_back({Vec3{site_[tri[0]].x, site_[tri[0]].y, 0.0}, Vec3{site_[tri[1]].x, site_[tri[1]].y, 0.0},
                         Vec3{site_[tri[2]].x, site_[tri[2]].y, 0.0}});
    }
    index_.build(corners);
  }

  const std::vector<int>& orientation() const { return orientation_; }

  /// Height minus mesh height at the site p, if a projected triangle covers it (see the header);
  /// false if none does.
  bool residual(const geometry::Point2& p, double h, bool brute_force, double& out) {
    gatherCandidates(p, brute_force);
    double best_abs = kInf, best_res = 0.0;  // inside a triangle
    double near_d2 = kInf, near_res = 0.0;   // else the nearest within tol
    for (const auto item : candidates_) {
      const auto t = static_cast<std::size_t>(flat_[static_cast<std::size_t>(item)]);
      const auto& tri = triangles_[t];
      const geometry::Point2 &a = site_[tri[0]], &b = site_[tri[1]], &c = site_[tri[2]];
      const int o = orientation_[t];
      const bool inside = geometry::orient2d(a, b, p) * o >= 0 && geometry::orient2d(b, c, p) * o >= 0 &&
                          geometry::orient2d(c, a, p) * o >= 0;
      double d2 = 0.0;
      if (!inside) {
        const double p2[3] = {p.x, p.y, 0.0}, a2[3] = {a.x, a.y, 0.0}, b2[3] = {b.x, b.y, 0.0}, c2[3] = {c.x, c.y, 0.0};
        d2 = geometry::pointTriangleSquaredDistance(p2, a2, b2, c2);
        if (!(d2 <= tol_ * tol_) || d2 > near_d2) continue;
      }
      const double res = h - interpolatedHeight(tri, p);
      // Ties are broken by the values, so that the order of the candidates never matters.
      const auto better = [](double r, double than) {
        return std::fabs(r) < std::fabs(than) || (std::fabs(r) == std::fabs(than) && r < than);
      };
      if (inside) {
        if (best_abs == kInf || better(res, best_res)) best_abs = std::fabs(res), best_res = res;
      } else if (d2 < near_d2 || better(res, near_res)) {
        near_d2 = d2, near_res = res;
      }
    }
    if (best_abs < kInf) {
      out = best_res;
    } else if (near_d2 < kInf) {
      out = near_res;
    } else {
      return false;
    }
    return true;
  }

 private:
  /// The projected triangles (positions in flat_) that may cover p: a site in (or within tol of)
  /// a triangle is within R_S + tol of one of its pieces S.
  void gatherCandidates(const geometry::Point2& p, bool brute_force) {
    candidates_.clear();
    if (brute_force) {
      for (std::size_t f = 0; f < flat_.size(); ++f) candidates_.push_back(static_cast<std::int32_t>(f));
      return;
    }
    if (index_.empty()) return;
    const Vec3 p3{p.x, p.y, 0.0};
    scratch_.next(flat_.size());
    index_.within(p3, index_.pieceRadius() + tol_, scratch_.items, scratch_.sq);
    const double slack = index_.margin(p3) + tol_;
    for (std::size_t k = 0; k < scratch_.items.size(); ++k) {
      if (std::sqrt(scratch_.sq[k]) - index_.radius(scratch_.items[k]) > slack) continue;
      const std::int32_t f = index_.owner(scratch_.items[k]);
      if (scratch_.first(f)) candidates_.push_back(f);
    }
  }

  /// Barycentric interpolation of the vertex heights (extrapolated by < tol outside).
  double interpolatedHeight(const Triangle& tri, const geometry::Point2& p) const {
    const geometry::Point2 &a = site_[tri[0]], &b = site_[tri[1]], &c = site_[tri[2]];
    const double det = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    const double wb = ((p.x - a.x) * (c.y - a.y) - (p.y - a.y) * (c.x - a.x)) / det;
    const double wc = ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / det;
    const double wa = 1.0 - wb - wc;
    return wa * height_[tri[0]] + wb * height_[tri[1]] + wc * height_[tri[2]];
  }

  const std::vector<Triangle>& triangles_;
  std::vector<geometry::Point2> site_;
  std::vector<double> height_;
  double tol_ = 0.0;
  std::vector<int> orientation_;
  std::vector<std::int32_t> flat_;  // flat triangle -> triangle
  SampleIndex index_;
  Scratch scratch_;
  std::vector<std::int32_t> candidates_;
};

/// The vertical residual statistics over the covered points.
void verticalStatistics(const geometry::HeightFieldProblem& problem, ProjectedMesh& projected, const Options& options,
                        Evaluation& ev) {
  double sse = 0.0, sum_abs = 0.0, mx = 0.0;
  std::size_t covered = 0;
  const std::size_t n = problem.domain.sites.size();
  if (options.keep_distances) ev.vertical_residuals.assign(n, std::nan(""));
  for (std::size_t i = 0; i < n; ++i) {
    double res = 0.0;
    if (!projected.residual(problem.domain.sites[i], problem.domain.heights[i], options.brute_force, res)) continue;
    if (options.keep_distances) ev.vertical_residuals[i] = res;
    ++covered;
    sse += res * res;
    sum_abs += std::fabs(res);
    mx = std::max(mx, std::fabs(res));
  }
  ev.covered_points = covered;
  ev.uncovered_points = n - covered;
  ev.sse_vertical = sse;
  ev.rms_vertical = covered > 0 ? std::sqrt(sse / static_cast<double>(covered)) : 0.0;
  ev.mean_vertical = covered > 0 ? sum_abs / static_cast<double>(covered) : 0.0;
  ev.max_vertical = mx;
}

/// Projected orientation: counter-clockwise, clockwise and vertical triangles; the minority is folded.
void projectedOrientation(const std::vector<Triangle>& triangles, const std::vector<int>& orientation, Validity& v) {
  std::size_t ccw = 0, cw = 0, vertical = 0;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    if (mesh::hasRepeatedVertex(triangles[t])) continue;
    if (orientation[t] > 0) ++ccw;
    else if (orientation[t] < 0) ++cw;
    else ++vertical;
  }
  v.ccw_triangles = ccw;
  v.cw_triangles = cw;
  v.vertical_triangles = vertical;
  v.folded_triangles = ccw > cw ? cw : ccw;
}

/// Vertical residuals in the projection frame, and the projected orientation of the triangles.
void verticalResiduals(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& vertices,
                       const std::vector<Triangle>& triangles, const Options& options, Evaluation& ev) {
  geometry::HeightFieldProblem problem;
  try {
    ev.plane_name = options.plane.describe();
    if (options.plane.kind == geometry::PlaneChoice::Kind::Automatic) {
      segmentation::AutomaticPlane chosen = segmentation::chooseProjectionPlane(points);
      ev.plane_name = "automatic: " + chosen.name;
      problem = std::move(chosen.problem);
    } else {
      problem = geometry::projectHeightField(points, options.plane);
    }
    ev.vertical_available = true;
  } catch (const std::invalid_argument&) {
    // Fewer than 3 points: no frame, no vertical statistics (a bad plane was rejected before).
    ev.uncovered_points = points.size();
    return;
  }
  ev.frame = problem.worldFrame();
  ev.plane.head<3>() = ev.frame.n;
  ev.plane[3] = -(problem.local_frame.n.dot(problem.local_frame.origin) + problem.local_frame.n.dot(problem.pivot));
  ProjectedMesh projected(vertices, triangles, problem, options.vertex_precision);
  verticalStatistics(problem, projected, options, ev);
  projectedOrientation(triangles, projected.orientation(), ev.validity);
}

}  // namespace

Evaluation evaluateMesh(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& vertices,
                        const std::vector<Triangle>& triangles, const Options& options) {
  checkInputs(points, vertices, triangles, options);
  Evaluation ev;
  ev.points = points.size();
  ev.vertices = vertices.size();
  ev.triangles = triangles.size();
  ev.pivot = points.front();

  auto start = Clock::now();
  const MeshEngine mesh(vertices, triangles, ev.pivot);
  ev.index_samples = mesh.index.size();
  ev.index_seconds = secondsSince(start);

  // Two independent halves on two threads, each writing its own fields of ev: the distances both
  // ways (mesh->cloud reads cloud->mesh's maximum), and the cloud's scales with the vertical check.
  auto scales_and_vertical = [&] {
    auto begin = Clock::now();
    ev.diagonal = boundingBoxDiagonal(points);
    ev.median_spacing = medianSpacing(points, options.brute_force);
    ev.spacing_seconds = secondsSince(begin);
    begin = Clock::now();
    if (options.vertical) verticalResiduals(points, vertices, triangles, options, ev);
    else ev.uncovered_points = points.size();
    ev.vertical_seconds = secondsSince(begin);
  };
  std::future<void> second_half = std::async(std::launch::async, scales_and_vertical);
  try {
    start = Clock::now();
    std::vector<double> dist = cloudToMesh(points, mesh, options.brute_force);
    ev.cloud_to_mesh = distanceStatistics(dist);
    if (options.keep_distances) ev.distances = std::move(dist);
    ev.cloud_to_mesh_seconds = secondsSince(start);

    start = Clock::now();
    meshToCloud(points, vertices, triangles, mesh, options, ev);
    ev.mesh_to_cloud_seconds = secondsSince(start);
    ev.two_sided_rms = twoSidedRms(ev.cloud_to_mesh.rms, ev.mesh_to_cloud.rms);
  } catch (...) {
    second_half.wait();  // it reads the inputs: let it finish before they go
    throw;
  }
  second_half.get();

  start = Clock::now();
  const Validity projected = ev.validity;
  ev.validity = checkTopology(vertices.size(), triangles, vertices);
  ev.validity.ccw_triangles = projected.ccw_triangles;
  ev.validity.cw_triangles = projected.cw_triangles;
  ev.validity.vertical_triangles = projected.vertical_triangles;
  ev.validity.folded_triangles = projected.folded_triangles;
  ev.validity_seconds = secondsSince(start);
  return ev;
}

Evaluation evaluateMesh(const std::vector<Eigen::Vector3d>& points, const pcl::PolygonMesh& mesh, const Options& options) {
  std::vector<Eigen::Vector3d> vertices;
  std::string error;
  if (!io::meshVertices(mesh, vertices, &error)) throw std::invalid_argument("olsa: " + error);
  std::vector<Triangle> triangles;
  triangles.reserve(mesh.polygons.size());
  for (std::size_t i = 0; i < mesh.polygons.size(); ++i) {
    const auto& poly = mesh.polygons[i].vertices;
    if (poly.size() != 3) {
      throw std::invalid_argument("olsa: polygon " + std::to_string(i) + " has " + std::to_string(poly.size()) +
                                  " vertices (a triangle mesh is needed)");
    }
    Triangle t{};
    for (int k = 0; k < 3; ++k) {
      const auto idx = poly[static_cast<std::size_t>(k)];
      if (idx < 0 || static_cast<std::size_t>(idx) >= vertices.size()) {
        throw std::invalid_argument("olsa: polygon " + std::to_string(i) + " references vertex " + std::to_string(idx) +
                                    " of " + std::to_string(vertices.size()));
      }
      t[static_cast<std::size_t>(k)] = static_cast<std::int32_t>(idx);
    }
    triangles.push_back(t);
  }
  Options o = options;
  if (o.vertex_precision == 0.0) {
    bool float32 = false;
    for (const auto& f : mesh.cloud.fields) {
      if ((f.name == "x" || f.name == "y" || f.name == "z") && f.datatype == pcl::PCLPointField::FLOAT32) float32 = true;
    }
    if (float32) {
      double max_abs = 0.0;
      for (const auto& v : vertices) max_abs = std::max(max_abs, v.cwiseAbs().maxCoeff());
      o.vertex_precision = 0x1p-23 * max_abs;
    }
  }
  return evaluateMesh(points, vertices, triangles, o);
}

}  // namespace olsa::evaluation
