#include <olsa/stitching/stitching.h>

#include <olsa/mesh/boundary_loops.h>
#include <olsa/mesh/disjoint_sets.h>
#include <olsa/mesh/edge_table.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <functional>
#include <map>
#include <set>
#include <tuple>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

namespace olsa::stitching {

namespace {

using mesh::directedKey;
using mesh::EdgeTable;
using mesh::edgeKey;

/// Closed fans pinched at a vertex up to this size are flattened into lids over their rims
/// (phase 8); a larger one is more surface than a pinch, and stays.
constexpr std::size_t kMaxTentTriangles = 12;

double length(const std::vector<Eigen::Vector3d>& v, std::int32_t a, std::int32_t b) { return (v[a] - v[b]).norm(); }

/// A triangle's corners in increasing order: the same key for every orientation and rotation.
Triangle sortedCorners(Triangle t) {
  std::sort(t.begin(), t.end());
  return t;
}

/// The corner sets of the triangles (sortedCorners), to refuse a triangle repeating one.
std::set<Triangle> cornerSets(const std::vector<Triangle>& triangles) {
  std::set<Triangle> sets;
  for (const Triangle& t : triangles) sets.insert(sortedCorners(t));
  return sets;
}

/// A boundary loop of one shell and where its vertices are.
struct Loop {
  std::vector<std::int32_t> vertices;
  std::int32_t shell = -1;
};

/// Along the rungs between loops A and B, how much B's boundary runs the same way as A's (first)
/// and the opposite way (second): the dot products of the unit tangents at the two ends of every
/// rung. Shells oriented alike run opposite ways along their common seam.
std::pair<double, double> stripDirection(const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::int32_t>& a,
                                         const std::vector<std::int32_t>& b,
                                         const std::vector<std::pair<std::int32_t, std::int32_t>>& rungs) {
  auto tangent = [&](const std::vector<std::int32_t>& loop, std::int32_t p) -> Eigen::Vector3d {
    const auto n = static_cast<std::int32_t>(loop.size());
    const Eigen::Vector3d d = vertices[loop[static_cast<std::size_t>((p + 1) % n)]] - vertices[loop[static_cast<std::size_t>((p + n - 1) % n)]];
    const double l = d.norm();
    return l > 0.0 ? Eigen::Vector3d(d / l) : Eigen::Vector3d::Zero();
  };
  double same = 0.0, opposite = 0.0;
  for (const auto& [pa, pb] : rungs) {
    const double dot = tangent(a, pa).dot(tangent(b, pb));
    (dot > 0.0 ? same : opposite) += std::abs(dot);
  }
  return {same, opposite};
}

/// The strip between loops A and B along their rungs (positions pa in A, pb in B).
class StripTiler {
 public:
  StripTiler(const std::vector<Eigen::Vector3d>& vertices, EdgeTable& edges, std::vector<Triangle>& out,
             std::size_t& skipped, std::int32_t max_gap, double max_rung_factor)
      : vertices_(vertices), edges_(edges), out_(out), skipped_(skipped), max_gap_(max_gap), max_rung_factor_(max_rung_factor) {
    for (const Triangle& t : out_) rememberApexes(t);
  }

  std::size_t tile(const Loop& a, const Loop& b, std::vector<std::pair<std::int32_t, std::int32_t>> rungs) {
    const auto na = static_cast<std::int32_t>(a.vertices.size());
    const auto nb = static_cast<std::int32_t>(b.vertices.size());
    std::sort(rungs.begin(), rungs.end());
    rungs.erase(std::unique(rungs.begin(), rungs.end()), rungs.end());
    if (rungs.empty()) return 0;
    // Which way B runs while A advances: the majority of consecutive rungs decides. Shells of one
    // orientation run opposite ways; a strip between shells that disagree cannot be oriented.
    const auto [forward, backward] = stripDirection(vertices_, a.vertices, b.vertices, rungs);
    const bool reversed = backward > forward;
    if (!reversed) return 0;
    if (reversed)
      for (auto& r : rungs) r.second = (nb - r.second) % nb;
    auto vertexA = [&](std::int64_t k) { return a.vertices[static_cast<std::size_t>(k % na)]; };
    auto vertexB = [&](std::int64_t k) {
      const std::int64_t m = k % nb;
      return b.vertices[static_cast<std::size_t>(reversed ? (nb - m) % nb : m)];
    };
    // The longest chain of rungs monotone along both loops, over a few starting rungs.
    const std::size_t r = rungs.size();
    const std::size_t tries = std::min<std::size_t>(r, 16);
    std::vector<std::pair<std::int64_t, std::int64_t>> best;
    for (std::size_t t = 0; t < tries; ++t) {
      const std::size_t s = t * r / tries;
      std::vector<std::pair<std::int64_t, std::int64_t>> seq;  // unwrapped (ua, ub) from rung s
      seq.reserve(r);
      for (std::size_t k = 0; k < r; ++k) {
        const auto& q = rungs[(s + k) % r];
        seq.push_back({((q.first - rungs[s].first) % na + na) % na, ((q.second - rungs[s].second) % nb + nb) % nb});
      }
      // Longest non-decreasing subsequence in ub (ua is already non-decreasing).
      std::vector<std::int64_t> tails;
      std::vector<std::size_t> tail_index, parent(r, r);
      for (std::size_t k = 0; k < r; ++k) {
        const auto it = std::upper_bound(tails.begin(), tails.end(), seq[k].second);
        const auto pos = static_cast<std::size_t>(it - tails.begin());
        if (it == tails.end()) {
          tails.push_back(seq[k].second);
          tail_index.push_back(k);
        } else {
          *it = seq[k].second;
          tail_index[pos] = k;
        }
        parent[k] = pos > 0 ? tail_index[pos - 1] : r;
      }
      if (tails.size() <= best.size()) continue;
      std::vector<std::pair<std::int64_t, std::int64_t>> chain;
      for (std::size_t k = tail_index.back(); k != r; k = parent[k]) chain.push_back(seq[k]);
      std::reverse(chain.begin(), chain.end());
      // Back to absolute (unwrapped from position 0 of the start rung).
      for (auto& c : chain) {
        c.first += rungs[s].first;
        c.second += rungs[s].second;
      }
      best = std::move(chain);
    }
    // Tile between consecutive rungs, and across the wrap when the chain goes all the way round.
    std::size_t added = 0;
    const std::size_t m = best.size();
    for (std::size_t k = 0; k + 1 < m + (m >= 2 ? 1 : 0); ++k) {
      auto from = best[k];
      auto to = best[(k + 1) % m];
      if (k + 1 == m) {
        to.first += na;
        to.second += nb;
      }
      const std::int64_t da = to.first - from.first, db = to.second - from.second;
      if (da < 0 || db < 0 || da + db == 0 || da > max_gap_ || db > max_gap_) continue;
      if (da >= na || db >= nb) continue;  // a whole loop between two rungs: not a strip
      added += tileSegment(from, to, vertexA, vertexB);
    }
    return added;
  }

 private:
  template <class VA, class VB>
  std::size_t tileSegment(std::pair<std::int64_t, std::int64_t> from, std::pair<std::int64_t, std::int64_t> to,
                          const VA& vertexA, const VB& vertexB) {
    std::size_t added = 0;
    std::int64_t i = from.first, j = from.second;
    while (i < to.first || j < to.second) {
      bool advance_a = i < to.first;
      if (advance_a && j < to.second) {
        // Advance along the loop whose new diagonal is shorter.
        advance_a = length(vertices_, vertexA(i + 1), vertexB(j)) <= length(vertices_, vertexA(i), vertexB(j + 1));
      }
      // A's boundary edge runs A(i) -> A(i+1) in its shell, so the fill triangle uses it backwards.
      // Both kinds run the rung behind them A -> B and the rung ahead B -> A, so neighbours agree.
      const Triangle t = advance_a ? Triangle{vertexA(i + 1), vertexA(i), vertexB(j)}
                                   : Triangle{vertexA(i), vertexB(j), vertexB(j + 1)};
      const std::int32_t e0 = advance_a ? vertexA(i) : vertexB(j);
      const std::int32_t e1 = advance_a ? vertexA(i + 1) : vertexB(j + 1);
      // The new rung may not be much longer than the boundary edge it closes over: long fans
      // from one vertex would take boundary edges that face another shell.
      const double ahead = advance_a ? length(vertices_, vertexA(i + 1), vertexB(j)) : length(vertices_, vertexA(i), vertexB(j + 1));
      if (ahead > max_rung_factor_ * length(vertices_, e0, e1) && ahead > length(vertices_, vertexA(i), vertexB(j))) {
        ++skipped_;
        break;
      }
      // Two loops can share a vertex (where they touch): never a triangle with a repeated vertex.
      const bool repeated = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
      if (repeated || edges_.count(e0, e1) != 1 || !edges_.fits(t)) {
        ++skipped_;
        break;
      }
      // Where the seam ends at the model's outline (an open scan), the nearest vertices of the
      // other shell lie further along the outline: a triangle over a boundary edge whose apex
      // lies on that edge's line beyond its end is a sliver along the outline, not a bridge
      // across the gap; and a triangle that folds back over its neighbour bridges nothing.
      const std::int32_t apex = advance_a ? vertexB(j) : vertexA(i);
      if (liesAlongEdge(e0, e1, apex) || foldsOverNeighbour(t)) {
        ++skipped_;
        break;
      }
      edges_.add(t);
      rememberApexes(t);
      out_.push_back(t);
      ++added;
      (advance_a ? i : j) += 1;
    }
    return added;
  }

  void rememberApexes(const Triangle& t) {
    for (int k = 0; k < 3; ++k) apex_[directedKey(t[k], t[(k + 1) % 3])] = t[(k + 2) % 3];
  }

  Eigen::Vector3d normal(const Triangle& t) const {
    return (vertices_[t[1]] - vertices_[t[0]]).cross(vertices_[t[2]] - vertices_[t[0]]);
  }

  /// Whether p lies beyond an end of edge (a, b), within a few degrees of the edge's line: seen
  /// from that end, p continues the edge.
  bool liesAlongEdge(std::int32_t a, std::int32_t b, std::int32_t p) const {
    const Eigen::Vector3d d = vertices_[b] - vertices_[a];
    const double l2 = d.squaredNorm();
    if (!(l2 > 0.0)) return false;
    const Eigen::Vector3d r = vertices_[p] - vertices_[a];
    const double along = r.dot(d) / l2;
    const double off = (r - along * d).norm();
    const double beyond = (along > 1.0 ? along - 1.0 : along < 0.0 ? -along : 0.0) * std::sqrt(l2);
    return beyond > 0.0 && off < kContinuation * beyond;
  }

  /// Whether t turns more than 120 degrees against a consistently oriented neighbour.
  bool foldsOverNeighbour(const Triangle& t) const {
    const Eigen::Vector3d n = normal(t);
    for (int k = 0; k < 3; ++k) {
      const auto it = apex_.find(directedKey(t[(k + 1) % 3], t[k]));
      if (it == apex_.end()) continue;
      const Eigen::Vector3d m = normal(Triangle{t[(k + 1) % 3], t[k], it->second});
      if (n.dot(m) < -0.5 * n.norm() * m.norm()) return true;
    }
    return false;
  }

  static constexpr double kContinuation = 0.1;  ///< tan of the angle (~6 degrees) that counts as the edge's line

  const std::vector<Eigen::Vector3d>& vertices_;
  EdgeTable& edges_;
  std::unordered_map<std::uint64_t, std::int32_t> apex_;  // directed edge -> third vertex
  std::vector<Triangle>& out_;
  std::size_t& skipped_;
  std::int32_t max_gap_;
  double max_rung_factor_;
};

/// Closes one boundary loop by ear clipping: the shortest new diagonal first, never an edge that
/// exists already. Returns the triangles added (none if the loop cannot be closed that way).
std::vector<Triangle> clipEars(const std::vector<Eigen::Vector3d>& vertices, std::vector<std::int32_t> loop,
                               EdgeTable& edges, const std::set<Triangle>& existing) {
  // A loop of three edges around a lone triangle would get that triangle's twin, turned round:
  // a closed "pillow" of no volume. No ear may repeat an existing triangle's corners.
  auto repeats = [&existing](const Triangle& t) { return existing.count(sortedCorners(t)) != 0; };
  std::vector<Triangle> added;
  // Only a closed loop of boundary edges (each in one triangle) can be filled without giving an
  // edge a third triangle; an open chain (orientation inconsistent around it) is left alone.
  for (std::size_t i = 0; i < loop.size(); ++i)
    if (edges.count(loop[i], loop[(i + 1) % loop.size()]) != 1) return {};
  EdgeTable local = edges;  // committed only when the whole loop closes
  while (loop.size() > 3) {
    const std::size_t n = loop.size();
    std::size_t best = n;
    double best_length = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      const std::int32_t prev = loop[(i + n - 1) % n], next = loop[(i + 1) % n];
      if (prev == next || local.count(prev, next) != 0) continue;
      const double l = length(vertices, prev, next);
      if (l < best_length) {
        best_length = l;
        best = i;
      }
    }
    if (best == n) return {};
    const std::int32_t prev = loop[(best + n - 1) % n], next = loop[(best + 1) % n];
    const Triangle t{next, loop[best], prev};
    if (repeats(t)) return {};
    local.add(t);
    added.push_back(t);
    loop.erase(loop.begin() + static_cast<std::ptrdiff_t>(best));
  }
  if (loop.size() == 3) {
    const Triangle t{loop[2], loop[1], loop[0]};
    if (loop[0] == loop[1] || loop[1] == loop[2] || loop[0] == loop[2] || repeats(t)) return {};
    for (int k = 0; k < 3; ++k)
      if (local.count(t[k], t[(k + 1) % 3]) != 1) return {};
    local.add(t);
    added.push_back(t);
  }
  edges = std::move(local);
  return added;
}

/// Splits a closed vertex sequence that visits a vertex more than once into simple loops.
std::vector<std::vector<std::int32_t>> simpleLoops(const std::vector<std::int32_t>& loop) {
  std::vector<std::vector<std::int32_t>> parts;
  std::vector<std::int32_t> stack;
  std::unordered_map<std::int32_t, std::size_t> at;  // vertex -> position in stack
  for (const std::int32_t v : loop) {
    const auto it = at.find(v);
    if (it != at.end()) {
      // The cycle since the last visit of v is a loop of its own.
      std::vector<std::int32_t> part(stack.begin() + static_cast<std::ptrdiff_t>(it->second), stack.end());
      for (std::size_t k = it->second + 1; k < stack.size(); ++k) at.erase(stack[k]);
      stack.resize(it->second + 1);
      parts.push_back(std::move(part));
      continue;
    }
    at[v] = stack.size();
    stack.push_back(v);
  }
  parts.push_back(std::move(stack));
  return parts;
}

}  // namespace

NearestBoundaryVertex bruteForceNearest(const std::vector<Eigen::Vector3d>& vertices,
                                        const std::vector<std::vector<Triangle>>& shells) {
  std::vector<std::pair<std::int32_t, std::int32_t>> boundary;  // vertex, shell
  for (std::size_t s = 0; s < shells.size(); ++s)
    for (const auto& loop : mesh::boundaryLoops(shells[s]))
      for (const std::int32_t v : loop) boundary.push_back({v, static_cast<std::int32_t>(s)});
  return [&vertices, boundary](std::int32_t vertex, std::int32_t shell) {
    std::int32_t best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (const auto& [v, s] : boundary) {
      if (s == shell) continue;
      const double d = (vertices[v] - vertices[vertex]).squaredNorm();
      if (d < best_d) {
        best_d = d;
        best = v;
      }
    }
    return best;
  };
}

std::size_t orientConsistently(const std::vector<Eigen::Vector3d>& vertices, std::vector<Triangle>& triangles,
                               const std::vector<double>& keep_weight, std::size_t* conflicts, std::size_t* components) {
  const std::size_t n = triangles.size();
  const std::vector<Triangle> original = triangles;
  const mesh::EdgeTriangles users = mesh::edgeTriangles(triangles);  // only edges with exactly two triangles matter
  auto hasDirected = [&](const Triangle& t, std::int32_t a, std::int32_t b) {
    for (int k = 0; k < 3; ++k)
      if (t[k] == a && t[(k + 1) % 3] == b) return true;
    return false;
  };
  std::vector<std::int32_t> component(n, -1);
  std::size_t conflict_count = 0, flipped = 0;
  std::int32_t count = 0;
  std::vector<std::int32_t> queue;
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (component[seed] >= 0) continue;
    const std::int32_t c = count++;
    queue.assign(1, static_cast<std::int32_t>(seed));
    component[seed] = c;
    bool closed = true;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const Triangle t = triangles[static_cast<std::size_t>(queue[head])];
      for (int k = 0; k < 3; ++k) {
        const std::int32_t a = t[k], b = t[(k + 1) % 3];
        const auto found = users.find(edgeKey(a, b));
        if (found == users.end() || found->second.size() != 2) {
          closed = false;
          continue;
        }
        const auto& list = found->second;
        const std::int32_t other = list[0] == queue[head] ? list[1] : list[0];
        Triangle& o = triangles[static_cast<std::size_t>(other)];
        if (component[static_cast<std::size_t>(other)] < 0) {
          if (hasDirected(o, a, b)) std::swap(o[1], o[2]);
          component[static_cast<std::size_t>(other)] = c;
          queue.push_back(other);
        } else if (hasDirected(o, a, b)) {
          ++conflict_count;
        }
      }
    }
    // Which way round: outward for a closed component, else the weighted majority of the originals.
    double vote = 0.0;
    if (closed) {
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (const std::int32_t i : queue) centre += vertices[triangles[i][0]];
      centre /= static_cast<double>(queue.size());
      for (const std::int32_t i : queue) {
        const Triangle& t = triangles[i];
        vote += (vertices[t[0]] - centre).dot((vertices[t[1]] - centre).cross(vertices[t[2]] - centre));
      }
    } else {
      for (const std::int32_t i : queue) {
        const Triangle& t = triangles[i];
        const double area = 0.5 * (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]).norm();
        const double w = keep_weight.empty() ? area : keep_weight[static_cast<std::size_t>(i)];
        vote += hasDirected(original[i], t[0], t[1]) ? w : -w;
      }
    }
    if (vote < 0.0)
      for (const std::int32_t i : queue) std::swap(triangles[i][1], triangles[i][2]);
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!hasDirected(original[i], triangles[i][0], triangles[i][1])) ++flipped;
  if (conflicts) *conflicts = conflict_count / 2;
  if (components) *components = static_cast<std::size_t>(count);
  return flipped;
}

namespace {

/// Boundary loops of every shell, where each boundary vertex sits, and the rungs per loop pair.
/// Boundary loops and the rungs between them: every boundary vertex joined to its nearest
/// boundary vertex of another shell, kept when it links two different groups (shells, or pieces
/// of the model), grouped by pair of loops (an ordered map: deterministic order), each rung once.
struct Seams {
  std::vector<Loop> loops;
  std::unordered_map<std::int32_t, std::pair<std::int32_t, std::int32_t>> where;  // vertex -> (loop, position)
  std::map<std::pair<std::int32_t, std::int32_t>, std::vector<std::pair<std::int32_t, std::int32_t>>> strips;

  /// Each shell's own boundary loops; rungs between different shells.
  Seams(const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::vector<Triangle>>& shells,
        const std::vector<std::int32_t>& owner, const NearestBoundaryVertex& nearest, double max_rung_factor) {
    for (std::size_t s = 0; s < shells.size(); ++s)
      for (auto& l : mesh::boundaryLoops(shells[s])) addLoop(std::move(l), static_cast<std::int32_t>(s));
    connect(vertices, owner, nearest, max_rung_factor, [&](std::int32_t v) { return static_cast<std::int64_t>(owner[v]); });
  }

  /// Given loops (of the whole model, shell -1); rungs between vertices of different `group`s.
  template <class Group>
  Seams(const std::vector<Eigen::Vector3d>& vertices, std::vector<std::vector<std::int32_t>> given,
        const std::vector<std::int32_t>& owner, const NearestBoundaryVertex& nearest, double max_rung_factor,
        const Group& group) {
    for (auto& l : given) addLoop(std::move(l), -1);
    connect(vertices, owner, nearest, max_rung_factor, group);
  }

 private:
  void addLoop(std::vector<std::int32_t> l, std::int32_t shell) {
    const auto id = static_cast<std::int32_t>(loops.size());
    for (std::size_t p = 0; p < l.size(); ++p) where[l[p]] = {id, static_cast<std::int32_t>(p)};
    loops.push_back({std::move(l), shell});
  }

  template <class Group>
  void connect(const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::int32_t>& owner,
               const NearestBoundaryVertex& nearest, double max_rung_factor, const Group& group) {
    // A rung much longer than the boundary edges beside it crosses the model, not a gap.
    for (const auto& loop : loops)
      for (std::size_t p = 0; p < loop.vertices.size(); ++p) {
        const std::size_t m = loop.vertices.size();
        const std::int32_t v = loop.vertices[p];
        const std::int32_t w = nearest(v, owner[v]);
        const auto it = where.find(w);
        if (w < 0 || it == where.end() || group(w) == group(v)) continue;
        const double side = std::max(length(vertices, v, loop.vertices[(p + 1) % m]), length(vertices, v, loop.vertices[(p + m - 1) % m]));
        if (length(vertices, v, w) > max_rung_factor * side) continue;
        auto pv = where[v], pw = it->second;
        if (pv.first > pw.first) std::swap(pv, pw);
        strips[{pv.first, pw.first}].push_back({pv.second, pw.second});
      }
    for (auto& [key, rungs] : strips) {
      std::sort(rungs.begin(), rungs.end());
      rungs.erase(std::unique(rungs.begin(), rungs.end()), rungs.end());
    }
  }
};

double triangleArea(const std::vector<Eigen::Vector3d>& v, const Triangle& t) {
  return 0.5 * (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).norm();
}

/// The phases of stitchShells (stitching.h lists them), over one growing triangle list: the
/// shells' triangles first (result.shell_triangles of them), then the fill triangles.
class Stitcher {
 public:
  Stitcher(const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::vector<Triangle>>& input,
           const NearestBoundaryVertex& nearest, const StitchOptions& options)
      : vertices_(vertices), nearest_(nearest), options_(options), owner_(vertices.size(), -1), shells_(input),
        flipped_shell_(input.size(), 0) {
    for (std::size_t s = 0; s < input.size(); ++s)
      for (const auto& t : input[s])
        for (const std::int32_t v : t) {
          if (v < 0 || static_cast<std::size_t>(v) >= vertices.size())
            throw std::invalid_argument("olsa: stitching: vertex index " + std::to_string(v) + " out of range");
          if (owner_[v] >= 0 && owner_[v] != static_cast<std::int32_t>(s))
            throw std::invalid_argument("olsa: stitching: vertex " + std::to_string(v) + " belongs to two shells");
          owner_[v] = static_cast<std::int32_t>(s);
        }
  }

  /// Along a seam two shells must run opposite ways. Each pair of shells votes (rungs running
  /// forward: flip one of them); the strongest votes decide first (a maximum spanning tree of
  /// the shell graph, with parity). Then the shells' triangles start the result.
  void orientShells() {
    if (!options_.keep_orientation) {
      const Seams seams(vertices_, shells_, owner_, nearest_, options_.max_rung_factor);
      std::map<std::pair<std::int32_t, std::int32_t>, std::pair<double, double>> votes;  // (keep, flip)
      for (const auto& [key, rungs] : seams.strips) {
        const auto [forward, backward] =
            stripDirection(vertices_, seams.loops[key.first].vertices, seams.loops[key.second].vertices, rungs);
        auto pair = std::minmax(seams.loops[key.first].shell, seams.loops[key.second].shell);
        votes[{pair.first, pair.second}].first += backward;
        votes[{pair.first, pair.second}].second += forward;
      }
      std::vector<std::tuple<double, std::int32_t, std::int32_t, int>> edges;
      for (const auto& [key, v] : votes)
        if (v.first != v.second) edges.push_back({std::max(v.first, v.second), key.first, key.second, v.second > v.first ? 1 : 0});
      std::stable_sort(edges.begin(), edges.end(), [](const auto& a, const auto& b) { return std::get<0>(a) > std::get<0>(b); });
      mesh::ParityDisjointSets sets(shells_.size());
      for (const auto& [weight, a, b, relation] : edges) sets.join(static_cast<std::size_t>(a), static_cast<std::size_t>(b), relation);
      for (std::size_t s = 0; s < shells_.size(); ++s)
        if (sets.find(s).second == 1) {
          for (auto& t : shells_[s]) std::swap(t[1], t[2]);
          flipped_shell_[s] = 1;
        }
    }
    for (const auto& shell : shells_) result_.triangles.insert(result_.triangles.end(), shell.begin(), shell.end());
    result_.shell_triangles = result_.triangles.size();
    edges_ = EdgeTable(result_.triangles);
  }

  /// Strips along the seams, the pairs of loops with most rungs first.
  void tileSeamStrips() {
    const Seams seams(vertices_, shells_, owner_, nearest_, options_.max_rung_factor);
    std::vector<std::pair<std::size_t, std::pair<std::int32_t, std::int32_t>>> order;
    for (const auto& [key, rungs] : seams.strips) order.push_back({rungs.size(), key});
    std::stable_sort(order.begin(), order.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    StripTiler tiler = makeTiler();
    for (const auto& [size, key] : order)
      result_.strip_triangles += tiler.tile(seams.loops[key.first], seams.loops[key.second], seams.strips.at(key));
  }

  /// Where a seam's shells disagreed in orientation (a weak vote lost in the spanning tree) its
  /// strip was not built, and the model is in pieces whose boundaries face each other. Per pair
  /// of facing pieces: turn the smaller one round if their boundaries run the same way, then
  /// tile the strip between them (a few rounds).
  void joinFacingPieces() {
    for (int round = 0; round < 8; ++round) {
      const Pieces pieces(result_.triangles);
      if (pieces.size.size() < 2) break;
      // The model's boundary loops, and rungs between loops of different pieces.
      const Seams facing(vertices_, mesh::boundaryLoops(result_.triangles), owner_, nearest_, options_.max_rung_factor,
                         [&](std::int32_t v) { return static_cast<std::int64_t>(pieces.of_vertex.at(v)); });
      const auto& loops = facing.loops;
      std::pair<std::int32_t, std::int32_t> best{-1, -1};
      std::size_t best_count = 0;
      for (const auto& [key, rungs] : facing.strips)
        if (rungs.size() > best_count) {
          best_count = rungs.size();
          best = key;
        }
      if (best_count < 2) break;
      const auto& rungs = facing.strips.at(best);
      const auto [same, opposite] = stripDirection(vertices_, loops[best.first].vertices, loops[best.second].vertices, rungs);
      if (same > opposite) {
        if (options_.keep_orientation) break;  // the caller oriented the shells: nothing is turned
        // Turn the smaller piece round; the next round tiles.
        const std::size_t a = pieces.of_vertex.at(loops[best.first].vertices[0]);
        const std::size_t b = pieces.of_vertex.at(loops[best.second].vertices[0]);
        turnPiece(pieces, pieces.size.at(a) <= pieces.size.at(b) ? a : b);
        continue;
      }
      StripTiler tiler = makeTiler();
      const std::size_t added = tiler.tile(loops[best.first], loops[best.second], rungs);
      result_.strip_triangles += added;
      if (added == 0) break;
    }
  }

  /// The gaps left where three shells meet or a strip was cut short: the front fill first (if
  /// asked), then the short loops through at least two shells.
  void closeGaps() {
    if (options_.front_fill) {
      result_.gap_triangles += fillFront(vertices_, result_.triangles, options_.front);
      edges_ = EdgeTable(result_.triangles);
    }
    closeGapLoops();
  }

  /// A strip that starts at a vertex without sharing an edge there can leave two fans of
  /// triangles touching at one vertex. Fans made of fill triangles only go, and the gap they
  /// leave is closed again (a few rounds).
  void removePinchedFans() {
    for (int round = 0; round < 3; ++round) {
      const std::vector<char> drop = pinchedFillFans();
      if (std::find(drop.begin(), drop.end(), 1) == drop.end()) break;
      replaceTriangles(drop, {});
      edges_ = EdgeTable(result_.triangles);
      closeGapLoops();
    }
  }

  /// The fill's folds, flipped out where two fill triangles meet (the shells stay as annealed).
  void unfoldFillTriangles() {
    result_.fill_flips = unfoldFill(vertices_, result_.triangles, result_.shell_triangles, options_.squared_distance_to_data);
    edges_ = EdgeTable(result_.triangles);
  }

  /// Every connected component (over edges with two triangles) as a whole: a closed one outward
  /// by its signed volume, an open one as the larger part of its shells' area came in.
  void orientComponents() {
    const std::size_t n = result_.triangles.size();
    const mesh::EdgeTriangles users = mesh::edgeTriangles(result_.triangles);
    mesh::DisjointSets components(n);
    std::vector<char> open(n, 0);
    for (const auto& [key, list] : users) {
      if (list.size() == 2) components.unite(static_cast<std::size_t>(list[0]), static_cast<std::size_t>(list[1]));
      else
        for (const std::int32_t t : list) open[static_cast<std::size_t>(t)] = 1;
    }
    std::map<std::size_t, std::vector<std::int32_t>> members;
    for (std::size_t i = 0; i < n; ++i) members[components.find(i)].push_back(static_cast<std::int32_t>(i));
    for (const auto& [root, list] : members) {
      bool closed = true;
      for (const std::int32_t t : list) closed = closed && !open[static_cast<std::size_t>(t)];
      const double vote = closed ? signedVolumeVote(list) : shellAreaVote(list);
      const bool flip = vote < 0.0 && !(options_.keep_orientation && !closed);
      for (const std::int32_t t : list) {
        if (flip) std::swap(result_.triangles[t][1], result_.triangles[t][2]);
        const bool is_shell = static_cast<std::size_t>(t) < result_.shell_triangles;
        if (is_shell && (flip != static_cast<bool>(flipped_shell_[shellOf(t)]))) ++result_.flipped_triangles;
      }
    }
    result_.components = members.size();
    for (const auto& [root, list] : members)
      if (100 * list.size() < n) ++result_.small_components;
  }

  /// A vertex where closed fans (tents over the polygons of their rims) touch: the smallest fan
  /// (of at most kMaxTentTriangles) becomes a lid over its rim, oriented as the tent's rim edges
  /// run. The vertex stays in use through its other fans, and every rim edge keeps its number of
  /// triangles. A few rounds: a vertex where three fans touch needs two.
  void flattenPinchedTents() {
    for (int round = 0; round < 3; ++round) {
      const std::size_t flattened = flattenOneTentPerVertex();
      result_.flattened_tents += flattened;
      if (flattened == 0) break;
    }
  }

  std::size_t flattenOneTentPerVertex() {
    const auto around = trianglesAround();
    std::set<Triangle> existing = cornerSets(result_.triangles);
    EdgeTable edges(result_.triangles);
    std::vector<char> drop(result_.triangles.size(), 0);
    std::vector<Triangle> lids;
    std::size_t flattened = 0;
    std::vector<std::int32_t> apexes;  // in order of the vertices, for determinism
    for (const auto& [v, list] : around) apexes.push_back(v);
    std::sort(apexes.begin(), apexes.end());
    for (const std::int32_t v : apexes) {
      const std::vector<std::size_t>& list = around.at(v);
      if (list.size() < 4) continue;  // a closed fan of three and another fan
      mesh::DisjointSets fans = fansAround(v, list);
      std::map<std::size_t, std::vector<std::size_t>> members;
      for (std::size_t i = 0; i < list.size(); ++i) members[fans.find(i)].push_back(list[i]);
      if (members.size() < 2) continue;
      // Smallest fan first (then the first in the vertex's order).
      std::vector<const std::vector<std::size_t>*> order;
      for (const auto& [root, tent] : members) order.push_back(&tent);
      std::stable_sort(order.begin(), order.end(), [](const auto* a, const auto* b) { return a->size() < b->size(); });
      for (const std::vector<std::size_t>* tent : order) {
        if (tent->size() > kMaxTentTriangles ||
            std::any_of(tent->begin(), tent->end(), [&](std::size_t t) { return drop[t] != 0; }))
          continue;
        const std::vector<std::int32_t> rim = tentRim(v, *tent);
        if (rim.empty()) continue;
        const std::vector<Triangle> lid = lidOver(rim, edges, existing);
        if (lid.empty()) continue;
        for (const Triangle& t : lid) {
          edges.add(t);
          existing.insert(sortedCorners(t));
        }
        for (const std::size_t t : *tent) drop[t] = 1;
        lids.insert(lids.end(), lid.begin(), lid.end());
        ++flattened;
        break;  // one tent per vertex and round: its other fans keep it in use
      }
    }
    if (flattened > 0) replaceTriangles(drop, lids);
    return flattened;
  }

  /// The rim of a closed fan around v, in the fan's direction (each triangle's edge opposite v);
  /// empty unless the rim is one simple loop through every triangle.
  std::vector<std::int32_t> tentRim(std::int32_t v, const std::vector<std::size_t>& tent) const {
    std::map<std::int32_t, std::int32_t> next;
    for (const std::size_t t : tent) {
      const Triangle& tr = result_.triangles[t];
      const int k = tr[0] == v ? 0 : tr[1] == v ? 1 : 2;
      if (!next.emplace(tr[(k + 1) % 3], tr[(k + 2) % 3]).second) return {};
    }
    std::vector<std::int32_t> rim{next.begin()->first};
    while (rim.size() < next.size()) {
      const auto it = next.find(rim.back());
      if (it == next.end() || it->second == rim.front()) return {};
      rim.push_back(it->second);
    }
    const auto last = next.find(rim.back());
    if (last == next.end() || last->second != rim.front()) return {};
    return rim;
  }

  /// The rim polygon cut into triangles that run its way, each new diagonal the shortest left
  /// (ear clipping); empty if a diagonal would repeat an edge, a triangle would repeat one in
  /// `existing` or have no area.
  std::vector<Triangle> lidOver(std::vector<std::int32_t> rim, const EdgeTable& edges,
                                const std::set<Triangle>& existing) const {
    const auto has_area = [&](std::int32_t a, std::int32_t b, std::int32_t c) {
      return (vertices_[b] - vertices_[a]).cross(vertices_[c] - vertices_[a]).norm() > 0.0;
    };
    std::vector<Triangle> lid;
    while (rim.size() > 3) {
      const std::size_t n = rim.size();
      std::size_t best = n;
      double best_length = HUGE_VAL;
      for (std::size_t i = 0; i < n; ++i) {
        const std::int32_t a = rim[(i + n - 1) % n], b = rim[i], c = rim[(i + 1) % n];
        if (edges.count(a, c) > 0 || !has_area(a, b, c)) continue;
        const double length = (vertices_[c] - vertices_[a]).squaredNorm();
        if (length < best_length) {
          best_length = length;
          best = i;
        }
      }
      if (best == n) return {};
      lid.push_back({rim[(best + n - 1) % n], rim[best], rim[(best + 1) % n]});
      rim.erase(rim.begin() + static_cast<std::ptrdiff_t>(best));
    }
    if (existing.count(sortedCorners({rim[0], rim[1], rim[2]})) || !has_area(rim[0], rim[1], rim[2])) return {};
    lid.push_back({rim[0], rim[1], rim[2]});
    return lid;
  }

  /// Removes the triangles marked in `drop` and appends `added` as gap triangles; the shell, strip
  /// and gap counts follow.
  void replaceTriangles(const std::vector<char>& drop, const std::vector<Triangle>& added) {
    std::vector<Triangle> kept;
    std::size_t shell = 0, strip = 0;
    for (std::size_t t = 0; t < result_.triangles.size(); ++t) {
      if (drop[t]) continue;
      if (t < result_.shell_triangles) ++shell;
      else if (t < result_.shell_triangles + result_.strip_triangles) ++strip;
      kept.push_back(result_.triangles[t]);
    }
    kept.insert(kept.end(), added.begin(), added.end());
    result_.gap_triangles = kept.size() - shell - strip;
    result_.triangles = std::move(kept);
    result_.shell_triangles = shell;
    result_.strip_triangles = strip;
  }

  /// The result with its edge counts.
  StitchResult finish() {
    const mesh::EdgeStatistics counts = mesh::edgeStatistics(result_.triangles);
    result_.boundary_edges = counts.boundary_edges;
    result_.non_manifold_edges = counts.non_manifold_edges;
    result_.orientation_conflicts = counts.inconsistent_edges;
    result_.non_manifold_vertices = counts.non_manifold_vertices;
    return std::move(result_);
  }

 private:
  /// Connected pieces of the triangles over edges with two triangles: each piece named by its
  /// root triangle, each vertex by the piece of its first triangle.
  struct Pieces {
    std::vector<std::size_t> of_triangle;
    std::unordered_map<std::int32_t, std::size_t> of_vertex;
    std::map<std::size_t, std::size_t> size;  // piece -> triangles

    explicit Pieces(const std::vector<Triangle>& triangles) : of_triangle(triangles.size()) {
      mesh::DisjointSets sets(triangles.size());
      for (const auto& [key, list] : mesh::edgeTriangles(triangles))
        if (list.size() == 2) sets.unite(static_cast<std::size_t>(list[0]), static_cast<std::size_t>(list[1]));
      for (std::size_t t = 0; t < triangles.size(); ++t) {
        const std::size_t root = sets.find(t);
        of_triangle[t] = root;
        ++size[root];
        for (const std::int32_t v : triangles[t]) of_vertex.emplace(v, root);
      }
    }
  };

  StripTiler makeTiler() {
    return StripTiler(vertices_, edges_, result_.triangles, result_.skipped_triangles, options_.max_rung_gap,
                      options_.max_rung_factor);
  }

  std::size_t shellOf(std::int32_t triangle) const {
    return static_cast<std::size_t>(owner_[result_.triangles[static_cast<std::size_t>(triangle)][0]]);
  }

  /// Reverses every triangle of one piece, and flips the record of the shells it holds.
  void turnPiece(const Pieces& pieces, std::size_t piece) {
    std::vector<char> shell_turned(shells_.size(), 0);
    for (std::size_t t = 0; t < result_.triangles.size(); ++t) {
      if (pieces.of_triangle[t] != piece) continue;
      std::swap(result_.triangles[t][1], result_.triangles[t][2]);
      if (t < result_.shell_triangles) shell_turned[shellOf(static_cast<std::int32_t>(t))] = 1;
    }
    for (std::size_t sh = 0; sh < shells_.size(); ++sh)
      if (shell_turned[sh]) flipped_shell_[sh] = !flipped_shell_[sh];
  }

  /// A gap, not an opening of the data: its vector area (the size of a lid over it) is at most
  /// max_gap_area of the shells' shadow along the lid's normal, or it is short. The outline of
  /// an open scan is as large as the scan's own shadow on the lid; a gap in a closed model is a
  /// small part of its shadow (which covers every direction twice).
  bool smallEnoughToClose(const std::vector<std::int32_t>& loop) const {
    if (loop.size() <= static_cast<std::size_t>(options_.max_short_gap_edges)) return true;
    Eigen::Vector3d vector_area = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const Eigen::Vector3d& p = vertices_[loop[k]];
      const Eigen::Vector3d& q = vertices_[loop[(k + 1) % loop.size()]];
      vector_area += 0.5 * (p - vertices_[loop[0]]).cross(q - vertices_[loop[0]]);
    }
    const double lid = vector_area.norm();
    const Eigen::Vector3d axis = lid > 0.0 ? Eigen::Vector3d(vector_area / lid) : Eigen::Vector3d::UnitZ();
    double shadow = 0.0;
    for (std::size_t t = 0; t < result_.shell_triangles; ++t) {
      const Triangle& tr = result_.triangles[t];
      shadow += 0.5 * std::abs(axis.dot((vertices_[tr[1]] - vertices_[tr[0]]).cross(vertices_[tr[2]] - vertices_[tr[0]])));
    }
    return !(lid > options_.max_gap_area * shadow);
  }

  /// Short boundary loops through at least two shells (or notches), closed by ear clipping. The
  /// loops follow the oriented boundary, so the new triangles agree with their neighbours (and
  /// an ear shares an edge with its neighbours at each of its corners: it never pinches).
  void closeGapLoops() {
    std::set<Triangle> existing = cornerSets(result_.triangles);
    for (const auto& loop : mesh::boundaryLoops(result_.triangles)) {
      if (loop.size() < 3 || loop.size() > static_cast<std::size_t>(options_.max_hole_edges)) continue;
      if (!smallEnoughToClose(loop)) continue;
      bool several = loop.size() <= static_cast<std::size_t>(options_.max_notch_edges);
      for (const std::int32_t v : loop) several = several || owner_[v] != owner_[loop[0]];
      if (!several) continue;
      // A loop through a vertex twice (two gaps touching there) is closed as its simple parts.
      for (const auto& part : simpleLoops(loop)) {
        if (part.size() < 3) continue;
        const auto added = clipEars(vertices_, part, edges_, existing);
        for (const Triangle& t : added) existing.insert(sortedCorners(t));
        result_.gap_triangles += added.size();
        result_.triangles.insert(result_.triangles.end(), added.begin(), added.end());
      }
    }
  }

  /// Per triangle: whether it belongs to a fan of fill triangles only that touches a fan with a
  /// shell triangle at a vertex only (fans at a vertex: triangles joined when they share an edge
  /// at it).
  /// Per vertex, the triangles that use it.
  std::unordered_map<std::int32_t, std::vector<std::size_t>> trianglesAround() const {
    std::unordered_map<std::int32_t, std::vector<std::size_t>> around;
    for (std::size_t t = 0; t < result_.triangles.size(); ++t)
      for (const std::int32_t v : result_.triangles[t]) around[v].push_back(t);
    return around;
  }

  /// The fans around v: `list` (the triangles using v) joined where two share an edge ending at v.
  mesh::DisjointSets fansAround(std::int32_t v, const std::vector<std::size_t>& list) const {
    mesh::DisjointSets fans(list.size());
    for (std::size_t i = 0; i < list.size(); ++i)
      for (std::size_t j = i + 1; j < list.size(); ++j) {
        const Triangle& a = result_.triangles[list[i]];
        const Triangle& b = result_.triangles[list[j]];
        for (const std::int32_t x : a)
          if (x != v && std::find(b.begin(), b.end(), x) != b.end()) {
            fans.unite(i, j);
            break;
          }
      }
    return fans;
  }

  std::vector<char> pinchedFillFans() const {
    std::vector<char> drop(result_.triangles.size(), 0);
    for (const auto& [v, list] : trianglesAround()) {
      mesh::DisjointSets fans = fansAround(v, list);
      std::map<std::size_t, bool> has_shell;
      for (std::size_t i = 0; i < list.size(); ++i) {
        bool& h = has_shell[fans.find(i)];
        h = h || list[i] < result_.shell_triangles;
      }
      if (has_shell.size() < 2) continue;
      for (std::size_t i = 0; i < list.size(); ++i)
        if (!has_shell[fans.find(i)]) drop[list[i]] = 1;
    }
    return drop;
  }

  /// Signed volume of a closed component about its centre (positive: outward).
  double signedVolumeVote(const std::vector<std::int32_t>& list) const {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const std::int32_t t : list) centre += vertices_[result_.triangles[t][0]];
    centre /= static_cast<double>(list.size());
    double vote = 0.0;
    for (const std::int32_t t : list) {
      const Triangle& tr = result_.triangles[t];
      vote += (vertices_[tr[0]] - centre).dot((vertices_[tr[1]] - centre).cross(vertices_[tr[2]] - centre));
    }
    return vote;
  }

  /// The shell area of an open component, positive where it came in as given (flipped_shell_).
  double shellAreaVote(const std::vector<std::int32_t>& list) const {
    double vote = 0.0;
    for (const std::int32_t t : list) {
      if (static_cast<std::size_t>(t) >= result_.shell_triangles) continue;
      const double a = triangleArea(vertices_, result_.triangles[t]);
      vote += flipped_shell_[shellOf(t)] ? -a : a;
    }
    return vote;
  }

  const std::vector<Eigen::Vector3d>& vertices_;
  const NearestBoundaryVertex& nearest_;
  const StitchOptions& options_;
  std::vector<std::int32_t> owner_;             // vertex -> shell
  std::vector<std::vector<Triangle>> shells_;   // as oriented by orientShells
  std::vector<char> flipped_shell_;             // shells turned round so far
  StitchResult result_;
  EdgeTable edges_;
};

}  // namespace

StitchResult stitchShells(const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::vector<Triangle>>& shells,
                          const NearestBoundaryVertex& nearest, const StitchOptions& options) {
  Stitcher stitcher(vertices, shells, nearest, options);
  stitcher.orientShells();
  stitcher.tileSeamStrips();
  stitcher.joinFacingPieces();
  stitcher.closeGaps();
  stitcher.removePinchedFans();
  stitcher.unfoldFillTriangles();
  stitcher.orientComponents();
  stitcher.flattenPinchedTents();
  return stitcher.finish();
}

}  // namespace olsa::stitching
