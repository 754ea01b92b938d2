#include <olsa/geometry/principal_axes.h>
#include <olsa/segmentation/automatic_cuts.h>
#include <olsa/segmentation/normals.h>
#include <olsa/segmentation/patches.h>

#include <olsa/mesh/disjoint_sets.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <string>

namespace olsa::segmentation {

namespace {

/// The six directions +-e1, +-e2, +-e3 of the cloud's principal frame.
std::array<Eigen::Vector3d, 6> principalDirections(const std::vector<Eigen::Vector3d>& points) {
  std::vector<std::size_t> all(points.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  const Eigen::Matrix3d axes = geometry::principalFrame(points, all);
  std::array<Eigen::Vector3d, 6> dirs;
  for (int k = 0; k < 3; ++k) {
    dirs[static_cast<std::size_t>(2 * k)] = axes.col(k);
    dirs[static_cast<std::size_t>(2 * k + 1)] = -axes.col(k);
  }
  return dirs;
}

/// The label most of i's neighbours (and i itself) carry; -1 labels do not vote; ties keep i's
/// own label, then the smallest.
int majority(std::size_t i, const std::vector<int>& label, const NeighbourGraph& g) {
  std::array<int, 6> votes{};
  if (label[i] >= 0) ++votes[static_cast<std::size_t>(label[i])];
  for (std::size_t a = g.offsets[i]; a < g.offsets[i + 1]; ++a) {
    const int l = label[static_cast<std::size_t>(g.adjacent[a])];
    if (l >= 0) ++votes[static_cast<std::size_t>(l)];
  }
  int best = label[i];
  int best_votes = best >= 0 ? votes[static_cast<std::size_t>(best)] : 0;
  for (int l = 0; l < 6; ++l)
    if (votes[static_cast<std::size_t>(l)] > best_votes) {
      best = l;
      best_votes = votes[static_cast<std::size_t>(l)];
    }
  return best;
}

/// Labels: the closest of the six principal directions, smoothed by majority; points without a
/// normal (or without labelled neighbours yet) take their neighbours' label.
std::vector<int> directionLabels(const std::vector<Eigen::Vector3d>& normals, const std::array<Eigen::Vector3d, 6>& dirs,
                                 const NeighbourGraph& graph, int smoothing_rounds) {
  const std::size_t n = normals.size();
  std::vector<int> label(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(normals[i].squaredNorm() > 0.0) || !normals[i].allFinite()) continue;
    double best = -2.0;
    for (int d = 0; d < 6; ++d)
      if (const double c = dirs[static_cast<std::size_t>(d)].dot(normals[i]); c > best) {
        best = c;
        label[i] = d;
      }
  }
  std::vector<int> next(n);
  for (int round = 0; round < smoothing_rounds; ++round) {
    for (std::size_t i = 0; i < n; ++i) next[i] = majority(i, label, graph);
    label.swap(next);
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < n; ++i)
      if (label[i] < 0 && (label[i] = majority(i, label, graph)) >= 0) changed = true;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (label[i] < 0) label[i] = 0;  // an isolated point without a normal: any label
  return label;
}

/// The projection direction of a set of points: their mean normal, or the principal direction
/// closest to it if that folds less; returns the folded share along it.
class PartDirection {
 public:
  PartDirection(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& normals,
                const std::array<Eigen::Vector3d, 6>& dirs, const PatchOptions& options)
      : points_(points), normals_(normals), dirs_(dirs), options_(options) {}

  double operator()(const std::vector<std::size_t>& indices, Eigen::Vector3d& dir) const {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const std::size_t i : indices)
      if (normals_[i].allFinite()) mean += normals_[i];
    std::size_t nearest_axis = 0;
    for (std::size_t d = 1; d < 6; ++d)
      if (dirs_[d].dot(mean) > dirs_[nearest_axis].dot(mean)) nearest_axis = d;
    const Eigen::Vector3d axis = dirs_[nearest_axis];
    dir = mean.norm() > 1e-9 * static_cast<double>(indices.size()) ? Eigen::Vector3d(mean.normalized()) : axis;
    double share = foldedShareAlong(points_, indices, dir, options_.spread_cells);
    if (share > options_.max_folded_share) {
      const double along_axis = foldedShareAlong(points_, indices, axis, options_.spread_cells);
      if (along_axis < share) {
        dir = axis;
        share = along_axis;
      }
    }
    return share;
  }
  /// Whether the points pass the height-field check along their direction.
  bool passes(const std::vector<std::size_t>& indices) const {
    Eigen::Vector3d dir;
    return (*this)(indices, dir) <= options_.max_folded_share;
  }

 private:
  const std::vector<Eigen::Vector3d>& points_;
  const std::vector<Eigen::Vector3d>& normals_;
  const std::array<Eigen::Vector3d, 6>& dirs_;
  const PatchOptions& options_;
};

/// The parts' points by root (the smallest point of each part: ordered by first point).
std::map<std::size_t, std::vector<std::size_t>> partMembers(mesh::DisjointSets& parts) {
  std::map<std::size_t, std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < parts.size(); ++i) members[parts.find(i)].push_back(i);
  return members;
}

/// One round of merging: each small part joins the neighbouring part it shares most edges with,
/// if the union stays a height field; a part whose neighbours changed this round waits for the
/// next. Returns whether any part merged.
bool mergeSmallPartsOnce(mesh::DisjointSets& parts, const NeighbourGraph& graph, std::size_t min_points,
                         const PartDirection& direction) {
  std::map<std::size_t, std::vector<std::size_t>> members = partMembers(parts);
  std::vector<std::pair<std::size_t, std::size_t>> small;  // (size, root)
  for (const auto& [root, list] : members)
    if (list.size() < min_points) small.push_back({list.size(), root});
  if (small.empty() || members.size() == 1) return false;
  std::sort(small.begin(), small.end());
  // Edges from each small part to the others.
  std::map<std::size_t, std::map<std::size_t, std::size_t>> touching;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::size_t ri = parts.find(i);
    if (members[ri].size() >= min_points) continue;
    for (std::size_t a = graph.offsets[i]; a < graph.offsets[i + 1]; ++a) {
      const std::size_t rj = parts.find(static_cast<std::size_t>(graph.adjacent[a]));
      if (rj != ri) ++touching[ri][rj];
    }
  }
  bool merged = false;
  std::map<std::size_t, std::size_t> into;  // small root -> the root it joins
  std::vector<char> changed_root(parts.size(), 0);
  for (const auto& [count, root] : small) {
    if (changed_root[root]) continue;
    const auto it = touching.find(root);
    if (it == touching.end()) continue;  // an isolated part: it stays a patch of its own
    // Neighbours by shared edges, most first; the first whose union with it is still a
    // height field takes it (a small part across a crease would fold its neighbour).
    std::vector<std::pair<std::size_t, std::size_t>> candidates;  // (edges, root)
    for (const auto& [other, edges] : it->second)
      if (!changed_root[other]) candidates.push_back({edges, other});
    std::stable_sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    for (const auto& [edges, other] : candidates) {
      std::vector<std::size_t> together = members[other];
      together.insert(together.end(), members[root].begin(), members[root].end());
      if (!direction.passes(together)) continue;
      changed_root[root] = changed_root[other] = 1;
      into[root] = other;
      merged = true;
      break;
    }
  }
  for (const auto& [root, best] : into) parts.unite(root, best);
  return merged;
}

/// One selection per part, largest first (ties: the part whose first point comes first),
/// projected along its direction.
void selectParts(mesh::DisjointSets& parts, const PartDirection& direction, const PatchOptions& options,
                 PatchResult& result) {
  std::map<std::size_t, std::vector<std::size_t>> members = partMembers(parts);
  std::vector<std::vector<std::size_t>*> order;
  for (auto& [root, list] : members) order.push_back(&list);
  std::stable_sort(order.begin(), order.end(), [](const auto* a, const auto* b) { return a->size() > b->size(); });
  result.complete = true;
  for (auto* list : order) {
    SubDomainSelection patch;
    patch.indices = std::move(*list);
    patch.has_plane = true;
    patch.cut = -1;
    Eigen::Vector3d dir;
    const double share = direction(patch.indices, dir);
    patch.normal = dir;
    if (share > options.max_folded_share && result.complete) {
      result.complete = false;
      result.message = "patch " + std::to_string(result.patches.size()) + " (" + std::to_string(patch.indices.size()) +
                       " points) folds over its plane: " + std::to_string(100.0 * share) + " % of its cells";
    }
    result.folded_share.push_back(share);
    result.patches.push_back(std::move(patch));
  }
}

}  // namespace

PatchResult choosePatches(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& given_normals,
                          const PatchOptions& options) {
  PatchResult result;
  const std::size_t n = points.size();
  if (n < 3) {
    result.message = "need at least 3 points";
    return result;
  }
  const int k = std::max(options.neighbours, 3);
  const std::vector<std::int32_t> rows = nearestNeighbours(points, k, options.threads);
  const NeighbourGraph graph = symmetricGraph(rows, n, k);

  // Oriented normals: the scan's own, or PCA normals with one sign propagated.
  std::vector<Eigen::Vector3d> normals;
  if (given_normals.size() == n) {
    normals = given_normals;
  } else {
    normals = estimateNormals(points, rows, k);
    orientNormals(points, normals, rows, k);
  }
  const std::array<Eigen::Vector3d, 6> dirs = principalDirections(points);
  const std::vector<int> label = directionLabels(normals, dirs, graph, options.smoothing_rounds);

  // Connected parts of one label.
  mesh::DisjointSets parts(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t a = graph.offsets[i]; a < graph.offsets[i + 1]; ++a) {
      const auto j = static_cast<std::size_t>(graph.adjacent[a]);
      if (label[i] == label[j]) parts.unite(i, j);
    }

  // Small parts join a neighbouring part, smallest first, while the union stays a height field.
  const PartDirection direction(points, normals, dirs, options);
  const std::size_t min_points =
      options.min_points > 0 ? options.min_points
                             : std::max<std::size_t>(30, static_cast<std::size_t>(options.min_share * static_cast<double>(n)));
  for (int round = 0; round < 64; ++round)
    if (!mergeSmallPartsOnce(parts, graph, min_points, direction)) break;

  selectParts(parts, direction, options, result);
  return result;
}

}  // namespace olsa::segmentation
