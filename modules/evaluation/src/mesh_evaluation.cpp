#include <olsa/evaluation/mesh_evaluation.h>

#include <olsa/geometry/point_triangle_distance.h>
#include <olsa/geometry/predicates.h>
#include <olsa/io/mesh_io.h>

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <chrono>
#include <cmath>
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

pcl::PointXYZ toFloat(const Vec3& p) {
  return {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])};
}

/// A float32 kd-tree over sample balls of triangles: every triangle is cut into m x m congruent
/// sub-triangles (m = ceil(R_T / h), R_T its largest centroid-vertex distance), so that every
/// point of a triangle lies within h of the centroid of one of its pieces. h starts at the median
/// R_T and doubles while the pieces would exceed 16 per triangle; one large triangle then costs a
/// few more tree entries instead of widening every search.
class SampleIndex {
 public:
  SampleIndex() : tree_(false) {}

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
    auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    auto add = [&](const Vec3& a, const Vec3& b, const Vec3& c, std::size_t t) {
      const auto ball = ballOf(a, b, c);
      owner_.push_back(static_cast<std::int32_t>(t));
      radius_.push_back(ball.second);
      cloud->push_back(toFloat(ball.first));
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
    tree_.setInputCloud(cloud);
  }

  bool empty() const { return owner_.empty(); }
  std::size_t size() const { return owner_.size(); }
  /// The largest piece radius: every point of a triangle is within it of one of its pieces.
  double pieceRadius() const { return h_; }
  std::int32_t owner(std::int32_t item) const { return owner_[static_cast<std::size_t>(item)]; }
  double radius(std::int32_t item) const { return radius_[static_cast<std::size_t>(item)]; }
  /// Slack for float32 distances (and the rounding of the pieces) around p.
  double margin(const Vec3& p) const { return kTreeSlack * (maxAbs(p) + centre_scale_) + 1e-300; }

  /// Pieces whose centre is within `r` of p (plus slack); `sq` gets the float squared distances.
  void within(const Vec3& p, double r, pcl::Indices& items, std::vector<float>& sq) const {
    tree_.radiusSearch(toFloat(p), r * (1.0 + kTreeSlack) + margin(p), items, sq);
  }
  void nearest(const Vec3& p, int k, pcl::Indices& items, std::vector<float>& sq) const {
    tree_.nearestKSearch(toFloat(p), std::min<int>(k, static_cast<int>(owner_.size())), items, sq);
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
  pcl::KdTreeFLANN<pcl::PointXYZ> tree_;
};

struct Scratch {
  pcl::Indices items;
  std::vector<float> sq;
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
      if (std::sqrt(static_cast<double>(s.sq[k])) - index.radius(s.items[k]) > bound + slack) continue;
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

struct UnionFind {
  std::vector<std::size_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t{0}); }
  std::size_t find(std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
};

bool hasRepeatedVertex(const Triangle& t) { return t[0] == t[1] || t[1] == t[2] || t[2] == t[0]; }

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
  // Edge records: (min, max) key, and whether the triangle runs min -> max.
  struct EdgeUse {
    std::uint64_t key;
    bool forward;
  };
  std::vector<EdgeUse> uses;
  uses.reserve(3 * triangles.size());
  std::vector<char> referenced(vertex_count, 0);
  for (const auto& t : triangles) {
    for (const auto v : t) referenced[static_cast<std::size_t>(v)] = 1;
    if (hasRepeatedVertex(t)) {
      ++out.repeated_vertex_triangles;
      ++out.degenerate_triangles;
      continue;
    }
    if (vertices.size() == vertex_count && collinear(vertices[t[0]], vertices[t[1]], vertices[t[2]])) {
      ++out.degenerate_triangles;
    }
    for (int i = 0; i < 3; ++i) {
      const auto a = static_cast<std::uint64_t>(t[i]);
      const auto b = static_cast<std::uint64_t>(t[(i + 1) % 3]);
      uses.push_back({a < b ? (a << 32 | b) : (b << 32 | a), a < b});
    }
  }
  out.unreferenced_vertices = static_cast<std::size_t>(std::count(referenced.begin(), referenced.end(), 0));
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return x.key < y.key || (x.key == y.key && x.forward < y.forward);
  });
  UnionFind loops(vertex_count);
  std::vector<char> on_boundary(vertex_count, 0);
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    std::size_t forward = 0;
    while (j < uses.size() && uses[j].key == uses[i].key) forward += uses[j++].forward ? 1 : 0;
    const std::size_t count = j - i, backward = count - forward;
    ++out.edges;
    if (count == 1) {
      ++out.boundary_edges;
      const auto a = static_cast<std::size_t>(uses[i].key >> 32);
      const auto b = static_cast<std::size_t>(uses[i].key & 0xffffffffu);
      on_boundary[a] = on_boundary[b] = 1;
      loops.unite(a, b);
    }
    if (count > 2) ++out.non_manifold_edges;
    if (forward > 1 || backward > 1) ++out.inconsistent_edges;
    i = j;
  }
  for (std::size_t v = 0; v < vertex_count; ++v) {
    if (on_boundary[v] && loops.find(v) == v) ++out.boundary_loops;
  }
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

}  // namespace

Evaluation evaluateMesh(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& vertices,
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

  Evaluation ev;
  ev.points = points.size();
  ev.vertices = vertices.size();
  ev.triangles = triangles.size();
  ev.pivot = points.front();

  // --- Index ---
  auto start = Clock::now();
  const MeshEngine mesh(vertices, triangles, ev.pivot);
  ev.index_samples = mesh.index.size();
  ev.index_seconds = secondsSince(start);

  // --- Cloud -> mesh ---
  start = Clock::now();
  std::vector<double> dist(points.size());
  {
    Scratch scratch;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Vec3 p = mesh.local(points[i]);
      dist[i] = std::sqrt(options.brute_force ? mesh.bruteForce(p, nullptr) : mesh.query(p, scratch, nullptr));
    }
  }
  ev.cloud_to_mesh = distanceStatistics(dist);
  if (options.keep_distances) ev.distances = std::move(dist);
  ev.cloud_to_mesh_seconds = secondsSince(start);

  // --- Mesh -> cloud: referenced vertices, then samples uniform by area ---
  start = Clock::now();
  {
    std::vector<Vec3> cloud_local(points.size());
    auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    cloud->reserve(points.size());
    double cloud_scale = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      cloud_local[i] = mesh.local(points[i]);
      cloud_scale = std::max(cloud_scale, maxAbs(cloud_local[i]));
      cloud->push_back(toFloat(cloud_local[i]));
    }
    pcl::KdTreeFLANN<pcl::PointXYZ> tree(false);
    tree.setInputCloud(cloud);
    pcl::Indices items;
    std::vector<float> sq;
    // Exact (double) nearest cloud point: the float32 nearest, then every point within its
    // distance plus slack. `index`, if given, receives the nearest point.
    auto nearest = [&](const Vec3& q, std::size_t* index = nullptr) {
      double best = kInf;
      std::size_t best_index = 0;
      auto consider = [&](std::size_t i) {
        const Vec3& c = cloud_local[i];
        const double dx = q[0] - c[0], dy = q[1] - c[1], dz = q[2] - c[2];
        const double d = dx * dx + dy * dy + dz * dz;
        if (d < best) {
          best = d;
          best_index = i;
        }
      };
      auto done = [&] {
        if (index) *index = best_index;
        return std::sqrt(best);
      };
      if (options.brute_force) {
        for (std::size_t i = 0; i < cloud_local.size(); ++i) consider(i);
        return done();
      }
      const pcl::PointXYZ qf = toFloat(q);
      const double margin = kTreeSlack * (maxAbs(q) + cloud_scale) + 1e-300;
      // The 4 nearest in float32; when the farthest of them is clearly beyond the best exact
      // distance, no other point can be nearer. Otherwise every point within that distance.
      const int k = static_cast<int>(std::min<std::size_t>(4, cloud_local.size()));
      tree.nearestKSearch(qf, k, items, sq);
      for (const auto i : items) consider(static_cast<std::size_t>(i));
      const double first = std::sqrt(best);
      if (items.size() == cloud_local.size() ||
          std::sqrt(static_cast<double>(*std::max_element(sq.begin(), sq.end()))) > first * (1.0 + kTreeSlack) + margin) {
        return done();
      }
      tree.radiusSearch(qf, first * (1.0 + kTreeSlack) + margin, items, sq);
      for (const auto i : items) consider(static_cast<std::size_t>(i));
      return done();
    };

    std::vector<char> referenced(vertices.size(), 0);
    for (const auto& t : triangles)
      for (const auto v : t) referenced[static_cast<std::size_t>(v)] = 1;
    std::vector<double> vertex_dist;
    for (std::size_t v = 0; v < vertices.size(); ++v) {
      if (referenced[v]) vertex_dist.push_back(nearest(mesh.v[v]));
    }

    std::vector<double> cumulative(triangles.size());
    std::vector<Vec3> normal(triangles.size());  // area vectors (x 2), for the orientation check
    double total = 0.0;
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      const Vec3& a = mesh.v[triangles[t][0]];
      const Vec3& b = mesh.v[triangles[t][1]];
      const Vec3& c = mesh.v[triangles[t][2]];
      const Vec3 ab{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, ac{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      normal[t] = {ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2], ab[0] * ac[1] - ab[1] * ac[0]};
      total += 0.5 * norm3(normal[t]);
      cumulative[t] = total;
    }
    const std::int64_t want = options.samples >= 0 ? options.samples : defaultSamples(points.size());
    std::vector<double> sample_dist;
    const bool with_normals = options.point_normals != nullptr && options.point_normals->size() == points.size();
    std::size_t agreeing = 0, judged = 0;
    if (total > 0.0 && std::isfinite(total) && want > 0) {
      sample_dist.reserve(static_cast<std::size_t>(want));
      std::uint64_t state = options.seed;
      for (std::int64_t k = 0; k < want; ++k) {
        const double u = uniform01(state) * total;
        auto it = std::upper_bound(cumulative.begin(), cumulative.end(), u);
        if (it == cumulative.end()) --it;
        // cumulative[t - 1] <= u < cumulative[t]: triangle t, never one of zero area.
        const auto drawn = static_cast<std::size_t>(it - cumulative.begin());
        const auto& tri = triangles[drawn];
        const double s = std::sqrt(uniform01(state));
        const double r2 = uniform01(state);
        const double wa = 1.0 - s, wb = s * (1.0 - r2), wc = s * r2;
        const Vec3& a = mesh.v[tri[0]];
        const Vec3& b = mesh.v[tri[1]];
        const Vec3& c = mesh.v[tri[2]];
        const Vec3 q{wa * a[0] + wb * b[0] + wc * c[0], wa * a[1] + wb * b[1] + wc * c[1], wa * a[2] + wb * b[2] + wc * c[2]};
        std::size_t at = 0;
        sample_dist.push_back(nearest(q, &at));
        if (with_normals) {
          const Eigen::Vector3d& m = (*options.point_normals)[at];
          const double dot = normal[drawn][0] * m.x() + normal[drawn][1] * m.y() + normal[drawn][2] * m.z();
          if (dot != 0.0) {
            ++judged;
            agreeing += dot > 0.0 ? 1 : 0;
          }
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
  ev.mesh_to_cloud_seconds = secondsSince(start);

  // --- Vertical residuals in the projection frame ---
  start = Clock::now();
  geometry::HeightFieldProblem problem;
  try {
    problem = geometry::projectHeightField(points, options.plane);
    ev.vertical_available = true;
  } catch (const std::invalid_argument&) {
    // Fewer than 3 points: no frame, no vertical statistics (a bad plane was rejected above).
  }
  std::vector<geometry::Point2> vsite;
  std::vector<double> vheight;
  if (ev.vertical_available) {
    ev.frame = problem.worldFrame();
    ev.plane.head<3>() = ev.frame.n;
    ev.plane[3] = -(problem.local_frame.n.dot(problem.local_frame.origin) + problem.local_frame.n.dot(problem.pivot));
    vsite.reserve(vertices.size());
    vheight.reserve(vertices.size());
    double lo_s = kInf, hi_s = -kInf, lo_t = kInf, hi_t = -kInf;
    for (const auto& x : vertices) {
      const Eigen::Vector3d l = problem.local_frame.toLocal(x - problem.pivot);
      vsite.push_back({l.x(), l.y()});
      vheight.push_back(l.z());
    }
    for (const auto& t : triangles)
      for (const auto v : t) {
        lo_s = std::min(lo_s, vsite[v].x), hi_s = std::max(hi_s, vsite[v].x);
        lo_t = std::min(lo_t, vsite[v].y), hi_t = std::max(hi_t, vsite[v].y);
      }
    const double tol = 1e-9 * std::max(hi_s - lo_s, hi_t - lo_t) + std::max(0.0, options.vertex_precision);

    // Projected triangles with a non-zero projected area, in a 2D sample index (z = 0).
    std::vector<std::int32_t> flat;  // flat triangle -> triangle
    std::vector<int> orientation(triangles.size(), 0);
    std::vector<std::array<Vec3, 3>> corners;
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      const auto& tri = triangles[t];
      orientation[t] = geometry::orient2d(vsite[tri[0]], vsite[tri[1]], vsite[tri[2]]);
      if (orientation[t] == 0) continue;
      flat.push_back(static_cast<std::int32_t>(t));
      corners.push_back({Vec3{vsite[tri[0]].x, vsite[tri[0]].y, 0.0}, Vec3{vsite[tri[1]].x, vsite[tri[1]].y, 0.0},
                         Vec3{vsite[tri[2]].x, vsite[tri[2]].y, 0.0}});
    }
    SampleIndex index2;
    index2.build(corners);

    double sse = 0.0, sum_abs = 0.0, mx = 0.0;
    std::size_t covered = 0;
    if (options.keep_distances) ev.vertical_residuals.assign(problem.domain.sites.size(), std::nan(""));
    Scratch s;
    std::vector<std::int32_t> candidates;
    for (std::size_t i = 0; i < problem.domain.sites.size(); ++i) {
      const geometry::Point2 p = problem.domain.sites[i];
      const double h = problem.domain.heights[i];
      const Vec3 p3{p.x, p.y, 0.0};
      candidates.clear();
      if (options.brute_force) {
        for (std::size_t f = 0; f < flat.size(); ++f) candidates.push_back(static_cast<std::int32_t>(f));
      } else if (!index2.empty()) {
        // A site in (or within tol of) a triangle is within R_S + tol of one of its pieces S.
        s.next(flat.size());
        index2.within(p3, index2.pieceRadius() + tol, s.items, s.sq);
        const double slack = index2.margin(p3) + tol;
        for (std::size_t k = 0; k < s.items.size(); ++k) {
          if (std::sqrt(static_cast<double>(s.sq[k])) - index2.radius(s.items[k]) > slack) continue;
          const std::int32_t f = index2.owner(s.items[k]);
          if (s.first(f)) candidates.push_back(f);
        }
      }
      double best_abs = kInf, best_res = 0.0;   // inside a triangle
      double near_d2 = kInf, near_res = 0.0;    // else the nearest within tol
      for (const auto item : candidates) {
        const auto t = static_cast<std::size_t>(flat[static_cast<std::size_t>(item)]);
        const auto& tri = triangles[t];
        const geometry::Point2 &a = vsite[tri[0]], &b = vsite[tri[1]], &c = vsite[tri[2]];
        const int o = orientation[t];
        const bool inside = geometry::orient2d(a, b, p) * o >= 0 && geometry::orient2d(b, c, p) * o >= 0 &&
                            geometry::orient2d(c, a, p) * o >= 0;
        double d2 = 0.0;
        if (!inside) {
          const double p2[3] = {p.x, p.y, 0.0}, a2[3] = {a.x, a.y, 0.0}, b2[3] = {b.x, b.y, 0.0}, c2[3] = {c.x, c.y, 0.0};
          d2 = geometry::pointTriangleSquaredDistance(p2, a2, b2, c2);
          if (!(d2 <= tol * tol) || d2 > near_d2) continue;
        }
        // Barycentric interpolation of the vertex heights (extrapolated by < tol outside).
        const double det = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
        const double wb = ((p.x - a.x) * (c.y - a.y) - (p.y - a.y) * (c.x - a.x)) / det;
        const double wc = ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / det;
        const double wa = 1.0 - wb - wc;
        const double res = h - (wa * vheight[tri[0]] + wb * vheight[tri[1]] + wc * vheight[tri[2]]);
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
      double res = 0.0;
      if (best_abs < kInf) {
        res = best_res;
      } else if (near_d2 < kInf) {
        res = near_res;
      } else {
        continue;  // not covered
      }
      if (options.keep_distances) ev.vertical_residuals[i] = res;
      ++covered;
      sse += res * res;
      sum_abs += std::fabs(res);
      mx = std::max(mx, std::fabs(res));
    }
    ev.covered_points = covered;
    ev.uncovered_points = problem.domain.sites.size() - covered;
    ev.sse_vertical = sse;
    ev.rms_vertical = covered > 0 ? std::sqrt(sse / static_cast<double>(covered)) : 0.0;
    ev.mean_vertical = covered > 0 ? sum_abs / static_cast<double>(covered) : 0.0;
    ev.max_vertical = mx;

    // Projected orientation: the minority is folded.
    std::size_t ccw = 0, cw = 0, vertical = 0;
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      if (hasRepeatedVertex(triangles[t])) continue;
      if (orientation[t] > 0) ++ccw;
      else if (orientation[t] < 0) ++cw;
      else ++vertical;
    }
    ev.validity.ccw_triangles = ccw;
    ev.validity.cw_triangles = cw;
    ev.validity.vertical_triangles = vertical;
    ev.validity.folded_triangles = ccw > cw ? cw : ccw;
  } else {
    ev.uncovered_points = points.size();
  }
  ev.vertical_seconds = secondsSince(start);

  // --- Topology ---
  start = Clock::now();
  {
    const Validity projected = ev.validity;
    ev.validity = checkTopology(vertices.size(), triangles, vertices);
    ev.validity.ccw_triangles = projected.ccw_triangles;
    ev.validity.cw_triangles = projected.cw_triangles;
    ev.validity.vertical_triangles = projected.vertical_triangles;
    ev.validity.folded_triangles = projected.folded_triangles;
  }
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
