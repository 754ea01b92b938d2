#include <olsa/stitching/front_fill.h>

#include <olsa/mesh/disjoint_sets.h>
#include <olsa/mesh/edge_table.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <tuple>
#include <unordered_map>
#include <utility>

namespace olsa::stitching {

namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

constexpr auto directed = mesh::directedKey;
constexpr auto undirected = mesh::edgeKey;

/// The mesh as the front sees it: which triangle holds each directed edge, how many triangles
/// each edge has, the boundary edges (directed as in their triangle) and a grid over the
/// vertices that were on the boundary at the start (the front only ever shrinks onto them).
class Front {
 public:
  Front(const std::vector<Eigen::Vector3d>& vertices, std::vector<Triangle>& triangles, const FrontFillOptions& options)
      : vertices_(vertices), triangles_(triangles), options_(options),
        min_dot_(std::cos(options.max_fold_degrees * M_PI / 180.0)) {
    components_ = mesh::DisjointSets(vertices.size());
    for (std::size_t t = 0; t < triangles_.size(); ++t) record(static_cast<std::int32_t>(t));
    std::vector<double> lengths;
    for (const auto& [u, heads] : out_)
      for (const std::int32_t v : heads) lengths.push_back((vertices_[u] - vertices_[v]).norm());
    if (lengths.empty()) return;
    std::nth_element(lengths.begin(), lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2), lengths.end());
    cell_ = std::max(lengths[lengths.size() / 2], 1e-300);
    for (const auto& [u, heads] : out_) {
      grid_[cellKey(vertices_[u])].push_back(u);
      for (const std::int32_t v : heads) grid_[cellKey(vertices_[v])].push_back(v);
    }
    for (auto& [key, list] : grid_) {
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
      all_.insert(all_.end(), list.begin(), list.end());
    }
    std::sort(all_.begin(), all_.end());
  }

  std::size_t fill() {
    // (cost, u, v, w, and the versions of u, v, w when it was costed). An entry is taken as it
    // was costed while none of its corners has changed (its cost depends on them only, apart from
    // the handle test, which is repeated); else its edge is costed again. Comparing versions is
    // cheaper than costing it twice. One live entry per edge: pushing an edge again supersedes
    // its older entries.
    using Entry = std::tuple<double, std::int32_t, std::int32_t, std::int32_t, std::uint64_t, std::uint64_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    std::unordered_map<std::uint64_t, std::uint64_t> live;  // directed edge -> id of its entry
    std::uint64_t next_id = 0;
    auto stamp = [&](std::int32_t u, std::int32_t v, std::int32_t w) {
      return (version(u) * 0x9E3779B97F4A7C15ull) ^ (version(v) * 0xC2B2AE3D27D4EB4Full) ^ version(w);
    };
    auto push = [&](std::int32_t u, std::int32_t v) {
      const auto [cost, w] = best(u, v);
      const std::uint64_t id = ++next_id;
      live[directed(u, v)] = id;
      if (cost < kNever) queue.push({cost, u, v, w, stamp(u, v, w), id});
    };
    for (const auto& [u, heads] : out_)
      for (const std::int32_t v : heads) push(u, v);
    std::size_t added = 0;
    while (!queue.empty()) {
      const auto [cost, u, v, w, when, id] = queue.top();
      queue.pop();
      if (live[directed(u, v)] != id || !isBoundary(u, v)) continue;
      if (stamp(u, v, w) != when || makesHandle(u, v, w)) {  // the front changed since: look again
        push(u, v);
        continue;
      }
      triangles_.push_back({v, u, w});
      record(static_cast<std::int32_t>(triangles_.size() - 1));
      for (const std::int32_t x : {u, v, w}) ++version_[x];
      ++added;
      // The new boundary edges, and those beside the three corners (an ear may close now).
      std::vector<std::pair<std::int32_t, std::int32_t>> again;
      for (const std::int32_t x : {u, v, w}) {
        if (const auto it = out_.find(x); it != out_.end())
          for (const std::int32_t y : it->second) again.push_back({x, y});
        if (const auto it = in_.find(x); it != in_.end())
          for (const std::int32_t y : it->second) again.push_back({y, x});
      }
      std::sort(again.begin(), again.end());
      again.erase(std::unique(again.begin(), again.end()), again.end());
      for (const auto& [a, b] : again) push(a, b);
    }
    return added;
  }

 private:
  std::uint64_t cellKey(const Eigen::Vector3d& p) const {
    return cellKey(static_cast<std::int64_t>(std::floor(p.x() / cell_)), static_cast<std::int64_t>(std::floor(p.y() / cell_)),
                   static_cast<std::int64_t>(std::floor(p.z() / cell_)));
  }
  static std::uint64_t cellKey(std::int64_t i, std::int64_t j, std::int64_t k) {
    return (static_cast<std::uint64_t>(i & 0x1FFFFF) << 42) | (static_cast<std::uint64_t>(j & 0x1FFFFF) << 21) |
           static_cast<std::uint64_t>(k & 0x1FFFFF);
  }

  /// Adds triangle t to the edge tables and updates the boundary.
  void record(std::int32_t t) {
    const Triangle& tr = triangles_[static_cast<std::size_t>(t)];
    join(tr[0], tr[1]);
    join(tr[0], tr[2]);
    loops_dirty_ = true;
    for (int k = 0; k < 3; ++k) {
      const std::int32_t a = tr[k], b = tr[(k + 1) % 3];
      owner_[directed(a, b)] = t;
      const int count = ++count_[undirected(a, b)];
      if (count == 1) {
        out_[a].insert(b);
        in_[b].insert(a);
      } else {  // the edge is no longer on the boundary (or was not: a non-manifold input edge)
        erase(b, a);
        erase(a, b);
      }
    }
  }
  void erase(std::int32_t a, std::int32_t b) {
    if (auto it = out_.find(a); it != out_.end()) {
      it->second.erase(b);
      if (it->second.empty()) out_.erase(it);
    }
    if (auto it = in_.find(b); it != in_.end()) {
      it->second.erase(a);
      if (it->second.empty()) in_.erase(it);
    }
  }
  bool isBoundary(std::int32_t a, std::int32_t b) const {
    const auto it = out_.find(a);
    return it != out_.end() && it->second.count(b) != 0;
  }
  // --- Topology: components (they only merge) and boundary loops (relabelled after each addition).
  bool sameComponent(std::int32_t a, std::int32_t b) const {
    return components_.find(static_cast<std::size_t>(a)) == components_.find(static_cast<std::size_t>(b));
  }
  void join(std::int32_t a, std::int32_t b) { components_.unite(static_cast<std::size_t>(a), static_cast<std::size_t>(b)); }
  /// Labels every boundary edge with its loop: from edge a -> b the loop goes on along the
  /// outgoing edge at b that follows a -> b counter-clockwise (the open sector's other side).
  void labelLoops() const {
    if (!loops_dirty_) return;
    loops_dirty_ = false;
    loop_of_.clear();
    std::int32_t next_label = 0;
    for (const auto& [a0, heads] : out_)
      for (const std::int32_t b0 : heads) {
        if (loop_of_.count(directed(a0, b0))) continue;
        std::int32_t a = a0, b = b0;
        for (std::size_t guard = 0; guard <= count_.size(); ++guard) {
          if (!loop_of_.emplace(directed(a, b), next_label).second) break;
          const auto it = out_.find(b);
          if (it == out_.end()) break;
          const std::int32_t q =
              it->second.size() > 1 ? firstTurn(tangentNormal(b), b, a, it->second, false).first : *it->second.begin();
          a = b;
          b = q;
        }
        ++next_label;
      }
  }
  /// Whether (v, u, w) would join two loops of one component (a handle): w must lie on the loop
  /// of u -> v, or in another component.
  bool makesHandle(std::int32_t u, std::int32_t v, std::int32_t w) const {
    if (!sameComponent(w, u)) return false;
    labelLoops();
    const std::int32_t loop = loop_of_.at(directed(u, v));
    if (const auto it = out_.find(w); it != out_.end())
      for (const std::int32_t q : it->second)
        if (loop_of_.at(directed(w, q)) == loop) return false;
    if (const auto it = in_.find(w); it != in_.end())
      for (const std::int32_t p : it->second)
        if (loop_of_.at(directed(p, w)) == loop) return false;
    return true;
  }

  std::uint64_t version(std::int32_t x) const {
    const auto it = version_.find(x);
    return it == version_.end() ? 0 : it->second;
  }
  bool onFront(std::int32_t w) const { return out_.count(w) != 0 || in_.count(w) != 0; }
  int count(std::int32_t a, std::int32_t b) const {
    const auto it = count_.find(undirected(a, b));
    return it == count_.end() ? 0 : it->second;
  }
  Eigen::Vector3d unitNormal(std::int32_t t) const {
    const Triangle& tr = triangles_[static_cast<std::size_t>(t)];
    const Eigen::Vector3d n = (vertices_[tr[1]] - vertices_[tr[0]]).cross(vertices_[tr[2]] - vertices_[tr[0]]);
    const double l = n.norm();
    return l > 0.0 ? Eigen::Vector3d(n / l) : Eigen::Vector3d::Zero();
  }

  /// The tangent plane's normal at front vertex x: the unit normals of the triangles holding its
  /// boundary edges, summed.
  Eigen::Vector3d tangentNormal(std::int32_t x) const {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    if (const auto it = out_.find(x); it != out_.end())
      for (const std::int32_t q : it->second) n += unitNormal(owner_.at(directed(x, q)));
    if (const auto it = in_.find(x); it != in_.end())
      for (const std::int32_t p : it->second) n += unitNormal(owner_.at(directed(p, x)));
    const double l = n.norm();
    return l > 0.0 ? Eigen::Vector3d(n / l) : Eigen::Vector3d::Zero();
  }
  /// Counter-clockwise angle around n from the direction x -> a to x -> b, in [0, 2 pi).
  double turn(const Eigen::Vector3d& n, std::int32_t x, std::int32_t a, std::int32_t b) const {
    const Eigen::Vector3d da = vertices_[a] - vertices_[x], db = vertices_[b] - vertices_[x];
    const Eigen::Vector3d pa = da - n * n.dot(da), pb = db - n * n.dot(db);
    const double angle = std::atan2(n.dot(pa.cross(pb)), pa.dot(pb));
    return angle < 0.0 ? angle + 2.0 * M_PI : angle;
  }
  /// Among `candidates` (neighbours of x), the one reached first turning counter-clockwise from
  /// x -> from (to_from = false), or the one from which x -> from is reached first (to_from =
  /// true); a candidate equal to `from` counts as a full turn. (-1, 4 pi) if there is none.
  std::pair<std::int32_t, double> firstTurn(const Eigen::Vector3d& n, std::int32_t x, std::int32_t from,
                                            const std::set<std::int32_t>& candidates, bool to_from) const {
    std::int32_t best = -1;
    double least = 4.0 * M_PI;
    for (const std::int32_t c : candidates) {
      const double t = c == from ? 2.0 * M_PI : to_from ? turn(n, x, c, from) : turn(n, x, from, c);
      if (t < least) {
        least = t;
        best = c;
      }
    }
    return {best, least};
  }

  /// Whether the new triangle's corner at front vertex x, spanning counter-clockwise from x -> s
  /// to x -> e, lies in an open sector of x: between an incoming boundary edge p -> x and the
  /// outgoing one x -> q that follows it counter-clockwise (the existing triangles at x fill
  /// the turn from x -> q to x -> p). A new triangle never overlaps the fan of a corner.
  bool fitsAt(std::int32_t x, std::int32_t s, std::int32_t e) const {
    const auto out = out_.find(x);
    const auto in = in_.find(x);
    if (out == out_.end() || in == in_.end()) return false;
    const Eigen::Vector3d n = tangentNormal(x);
    if (n.squaredNorm() == 0.0) return false;
    constexpr double kTight = 1e-9;
    for (const std::int32_t q : out->second) {
      // The sector ending at q starts at the incoming edge closest clockwise from q.
      const auto [start, sweep] = firstTurn(n, x, q, in->second, true);
      if (start < 0) continue;
      const double to_s = s == start ? 0.0 : turn(n, x, start, s);
      const double to_e = e == q ? sweep : turn(n, x, start, e);
      if (to_s < to_e - kTight && to_e <= sweep + kTight && (s == start || to_s > kTight)) return true;
    }
    return false;
  }

  /// The cost of growing (v, u, w) over boundary edge u -> v; kNever if it may not be grown.
  double evaluate(std::int32_t u, std::int32_t v, std::int32_t w) const {
    if (w == u || w == v || !onFront(w)) return kNever;
    // Orientation: the new triangle runs v -> u -> w -> v; neither u -> w nor w -> v may exist.
    if (owner_.count(directed(u, w)) != 0 || owner_.count(directed(w, v)) != 0) return kNever;
    const int cu = count(u, w), cv = count(w, v);
    if (cu >= 2 || cv >= 2) return kNever;
    const Eigen::Vector3d& pu = vertices_[u];
    const Eigen::Vector3d& pv = vertices_[v];
    const Eigen::Vector3d& pw = vertices_[w];
    const double l = (pu - pv).norm(), lu = (pw - pu).norm(), lv = (pw - pv).norm();
    const double reach = options_.max_edge_factor * std::max(l, cell_);
    if (!(l > 0.0) || lu > reach || lv > reach) return kNever;
    const Eigen::Vector3d n = (pu - pv).cross(pw - pv);
    const double longest = std::max({l, lu, lv});
    // No sliver: twice the area at least a tenth of the longest edge squared (angles above ~5 degrees).
    if (!(n.norm() > 0.1 * longest * longest)) return kNever;
    const Eigen::Vector3d nt = n.normalized();
    double worst = nt.dot(unitNormal(owner_.at(directed(u, v))));
    if (cu == 1) worst = std::min(worst, nt.dot(unitNormal(owner_.at(directed(w, u)))));
    if (cv == 1) worst = std::min(worst, nt.dot(unitNormal(owner_.at(directed(v, w)))));
    if (worst < min_dot_) return kNever;
    // Manifold at the corners: at u the triangle turns from u -> w to u -> v, at v from v -> u to
    // v -> w, at w from w -> v to w -> u; each inside an open sector there.
    if (!fitsAt(u, w, v) || !fitsAt(v, u, w) || !fitsAt(w, v, u)) return kNever;
    if (makesHandle(u, v, w)) return kNever;
    if (options_.on_surface && !options_.on_surface(pv, pu, pw)) return kNever;
    // Short, flat, and closing what is open already.
    return (lu + lv) / l - 1.0 + (1.0 - worst) - 0.5 * (cu + cv);
  }

  std::pair<double, std::int32_t> best(std::int32_t u, std::int32_t v) const {
    const Eigen::Vector3d& pu = vertices_[u];
    const Eigen::Vector3d& pv = vertices_[v];
    const double reach = options_.max_edge_factor * std::max((pu - pv).norm(), cell_);
    const Eigen::Vector3d mid = 0.5 * (pu + pv);
    const double cells = std::ceil(reach / cell_);
    const auto r = static_cast<std::int64_t>(std::min(cells, 1e6));
    const auto ci = static_cast<std::int64_t>(std::floor(mid.x() / cell_)), cj = static_cast<std::int64_t>(std::floor(mid.y() / cell_)),
               ck = static_cast<std::int64_t>(std::floor(mid.z() / cell_));
    double best_cost = kNever;
    std::int32_t best_w = -1;
    auto consider = [&](std::int32_t w) {
      const double c = evaluate(u, v, w);
      if (c < best_cost || (c == best_cost && c < kNever && w < best_w)) {
        best_cost = c;
        best_w = w;
      }
    };
    // Cells around the edge, or every start vertex when that is fewer than the cells to look at.
    const double side = 2.0 * static_cast<double>(r) + 1.0;
    if (!(cells < 1e6) || side * side * side > static_cast<double>(all_.size())) {
      for (const std::int32_t w : all_)
        if ((vertices_[w] - mid).norm() <= reach) consider(w);
      return {best_cost, best_w};
    }
    for (std::int64_t i = ci - r; i <= ci + r; ++i)
      for (std::int64_t j = cj - r; j <= cj + r; ++j)
        for (std::int64_t k = ck - r; k <= ck + r; ++k) {
          const auto it = grid_.find(cellKey(i, j, k));
          if (it == grid_.end()) continue;
          for (const std::int32_t w : it->second) consider(w);
        }
    return {best_cost, best_w};
  }

  const std::vector<Eigen::Vector3d>& vertices_;
  std::vector<Triangle>& triangles_;
  FrontFillOptions options_;
  double min_dot_;
  double cell_ = 1.0;
  std::unordered_map<std::uint64_t, std::int32_t> owner_;  // directed edge -> triangle
  std::unordered_map<std::uint64_t, int> count_;           // undirected edge -> triangles
  std::map<std::int32_t, std::set<std::int32_t>> out_, in_;  // boundary edges u -> v, by u and by v
  std::unordered_map<std::uint64_t, std::vector<std::int32_t>> grid_;
  std::vector<std::int32_t> all_;  // the vertices of the grid, ascending
  std::unordered_map<std::int32_t, std::uint64_t> version_;  // triangles added at a vertex
  mutable mesh::DisjointSets components_;  // over the vertices (mutable: find halves paths)
  mutable std::unordered_map<std::uint64_t, std::int32_t> loop_of_;  // boundary edge -> loop label
  mutable bool loops_dirty_ = true;
};

}  // namespace

std::size_t fillFront(const std::vector<Eigen::Vector3d>& vertices, std::vector<Triangle>& triangles,
                      const FrontFillOptions& options) {
  Front front(vertices, triangles, options);
  return front.fill();
}

}  // namespace olsa::stitching
