#include "data_islands.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace olsa::annealing {
namespace {

/// One cell's points of one height range (a cell may hold several, e.g. a fold).
struct HeightNode {
  std::uint32_t cell;
  float lo, hi;
  std::uint32_t points;
};

/// Per cell, its points' heights split where two are more than `gap` apart; sorted by cell, as the
/// entries are.
std::vector<HeightNode> heightNodes(const std::vector<std::pair<std::uint32_t, float>>& entries, float gap) {
  std::vector<HeightNode> nodes;
  for (std::size_t k = 0; k < entries.size();) {
    const std::uint32_t c = entries[k].first;
    HeightNode node{c, entries[k].second, entries[k].second, 0};
    for (; k < entries.size() && entries[k].first == c; ++k) {
      if (entries[k].second - node.hi > gap) {
        nodes.push_back(node);
        node = {c, entries[k].second, entries[k].second, 0};
      }
      node.hi = entries[k].second;
      ++node.points;
    }
    nodes.push_back(node);
  }
  return nodes;
}

/// The nodes of cell (x, y) as a range [first, last) of `nodes` (empty outside the grid).
std::pair<std::size_t, std::size_t> nodesIn(const std::vector<HeightNode>& nodes, const CellGrid& grid, std::int64_t x,
                                            std::int64_t y) {
  if (x < 0 || y < 0 || x >= grid.ns || y >= grid.nt) return {0, 0};
  const auto c = static_cast<std::uint32_t>(x * grid.nt + y);
  const auto first = std::lower_bound(nodes.begin(), nodes.end(), c,
                                      [](const HeightNode& n, std::uint32_t cell) { return n.cell < cell; });
  auto last = first;
  while (last != nodes.end() && last->cell == c) ++last;
  return {static_cast<std::size_t>(first - nodes.begin()), static_cast<std::size_t>(last - nodes.begin())};
}

/// The height gap between two nodes' ranges (0 when they overlap).
float apart(const HeightNode& a, const HeightNode& b) { return std::max({0.0f, a.lo - b.hi, b.lo - a.hi}); }

/// Each node's component (its root): nodes of cells at most two apart (airborne scan lines leave
/// empty cells between them) whose heights are at most `gap` apart join.
std::vector<std::uint32_t> components(const std::vector<HeightNode>& nodes, const CellGrid& grid, float gap) {
  std::vector<std::uint32_t> parent(nodes.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::int64_t x = nodes[i].cell / grid.nt, y = nodes[i].cell % grid.nt;
    for (std::int64_t dx = 0; dx <= 2; ++dx)
      for (std::int64_t dy = -2; dy <= 2; ++dy) {
        if (dx == 0 && dy <= 0) continue;  // the cells that come later: each pair once
        const auto [first, last] = nodesIn(nodes, grid, x + dx, y + dy);
        for (std::size_t j = first; j < last; ++j)
          if (apart(nodes[i], nodes[j]) <= gap) parent[find(static_cast<std::uint32_t>(i))] = find(static_cast<std::uint32_t>(j));
      }
  }
  std::vector<std::uint32_t> root(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) root[i] = find(static_cast<std::uint32_t>(i));
  return root;
}

/// The squared distance from node i to the nearest node of another component, searched in rings
/// of cells out to `rings`; `best` if none is nearer.
double distanceToOtherData(const std::vector<HeightNode>& nodes, const std::vector<std::uint32_t>& root,
                           const CellGrid& grid, std::size_t i, std::int64_t rings, double best) {
  const std::int64_t x = nodes[i].cell / grid.nt, y = nodes[i].cell % grid.nt;
  for (std::int64_t r = 0; r <= rings; ++r) {
    const double ring_near = std::max<double>(0.0, static_cast<double>(r - 1)) * grid.cell;
    if (ring_near * ring_near >= best) break;
    for (std::int64_t dx = -r; dx <= r; ++dx)
      for (std::int64_t dy = -r; dy <= r; ++dy) {
        if (std::max(std::abs(dx), std::abs(dy)) != r) continue;  // the ring only
        const auto [first, last] = nodesIn(nodes, grid, x + dx, y + dy);
        const double planar = std::max(0.0, std::sqrt(static_cast<double>(dx * dx + dy * dy)) - 1.0) * grid.cell;
        for (std::size_t j = first; j < last; ++j) {
          if (root[j] == root[i]) continue;
          const double h = apart(nodes[i], nodes[j]);
          best = std::min(best, planar * planar + h * h);
        }
      }
  }
  return best;
}

}  // namespace

std::vector<float> islandMass(const std::vector<std::pair<std::uint32_t, float>>& entries, const CellGrid& grid,
                              double reach) {
  // 1. Nodes and their components.
  const auto gap = static_cast<float>(2.0 * grid.cell);
  const std::vector<HeightNode> nodes = heightNodes(entries, gap);
  const std::vector<std::uint32_t> root = components(nodes, grid, gap);
  // 2. The largest component is the body; the others with 3 points to a twentieth of all are islands.
  std::vector<std::size_t> component_points(nodes.size(), 0);
  for (std::size_t i = 0; i < nodes.size(); ++i) component_points[root[i]] += nodes[i].points;
  const auto body = static_cast<std::uint32_t>(std::max_element(component_points.begin(), component_points.end()) -
                                               component_points.begin());
  auto isIsland = [&](std::uint32_t r) {
    return r != body && component_points[r] >= 3 && 20 * component_points[r] < entries.size();
  };
  // 3. Each island's squared distance to the nearest other data (farther than 32 cells counts as 32).
  constexpr std::int64_t kRings = 32;
  std::vector<double> distance2(nodes.size(), (kRings * grid.cell) * (kRings * grid.cell));
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (isIsland(root[i])) distance2[root[i]] = distanceToOtherData(nodes, root, grid, i, kRings, distance2[root[i]]);
  // 4. Islands nearer than four reaches are left to the support rule, as every point left out
  //    (docs/design.md, "Islands").
  const double reach2 = reach * reach, far_enough = 16.0 * reach2;
  auto isFar = [&](std::size_t i) { return isIsland(root[i]) && distance2[root[i]] > far_enough; };
  bool any = false;
  for (std::size_t i = 0; i < nodes.size() && !any; ++i) any = isFar(i);
  if (!any) return {};
  // 5. Per cell, the far islands' points times their squared distance beyond the reach, per unit of
  //    projected area.
  std::vector<float> mass(static_cast<std::size_t>(grid.ns * grid.nt), 0.0f);
  const double per_area = 1.0 / (grid.cell * grid.cell);
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (isFar(i)) mass[nodes[i].cell] += static_cast<float>(nodes[i].points * (distance2[root[i]] - reach2) * per_area);
  return mass;
}

}  // namespace olsa::annealing
