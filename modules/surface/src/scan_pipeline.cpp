#include <olsa/surface/scan_pipeline.h>

#include <olsa/io/kd_tree.h>
#include <olsa/mesh/boundary_loops.h>
#include <olsa/mesh/edge_table.h>
#include <olsa/segmentation/height_field_check.h>
#include <olsa/triangulation/triangulation.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace olsa::surface {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Nearest boundary vertex of another shell: FLANN kd-tree over the boundary vertices (float,
/// pivot-relative), candidates confirmed in double precision.
class BoundaryIndex {
 public:
  BoundaryIndex(const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::int32_t>& owner,
                const std::vector<std::vector<stitching::Triangle>>& shells)
      : vertices_(vertices), owner_(owner) {
    for (const auto& shell : shells)
      for (const auto& loop : mesh::boundaryLoops(shell))
        for (const std::int32_t v : loop) boundary_.push_back(v);
    if (boundary_.empty()) return;
    std::vector<Eigen::Vector3d> points;
    points.reserve(boundary_.size());
    for (const std::int32_t v : boundary_) points.push_back(vertices[v]);
    tree_.build(points, vertices[boundary_[0]]);
  }

  std::int32_t nearest(std::int32_t vertex, std::int32_t shell) const {
    if (boundary_.empty()) return -1;
    pcl::Indices found;
    std::vector<double> distances;
    for (int k = 16; k / 4 < static_cast<int>(boundary_.size()); k *= 4) {
      const int want = std::min<int>(k, static_cast<int>(boundary_.size()));
      tree_.nearest(vertices_[vertex], static_cast<std::size_t>(want), found, distances);
      std::int32_t best = -1;
      double best_d = std::numeric_limits<double>::infinity();
      for (const int f : found) {
        const std::int32_t v = boundary_[static_cast<std::size_t>(f)];
        if (owner_[v] == shell) continue;
        const double d = (vertices_[v] - vertices_[vertex]).squaredNorm();
        if (d < best_d || (d == best_d && v < best)) {
          best_d = d;
          best = v;
        }
      }
      if (best >= 0 || want == static_cast<int>(boundary_.size())) return best;
    }
    return -1;
  }

 private:
  const std::vector<Eigen::Vector3d>& vertices_;
  const std::vector<std::int32_t>& owner_;
  std::vector<std::int32_t> boundary_;
  io::KdTree tree_{true};  // pivot: the first boundary vertex
};

/// The cloud in a kd-tree: is a fill triangle on the scanned surface? Its centre and the
/// midpoints of its edges must each lie within 2 point spacings (plus a tenth of its longest
/// edge, for the curvature of a chord) of a point.
class CloudIndex {
 public:
  CloudIndex(const std::vector<Eigen::Vector3d>& local, const Eigen::Vector3d& pivot) : pivot_(pivot) {
    if (local.size() < 2) return;
    tree_.build(local);  // already pivot-relative
    // The median distance from a point to its nearest other point, over up to 2,000 points.
    std::vector<double> nearest;
    pcl::Indices found;
    std::vector<double> distances;
    const std::size_t step = std::max<std::size_t>(1, local.size() / 2000);
    for (std::size_t i = 0; i < local.size(); i += step)
      if (tree_.nearest(local[i], 2, found, distances) == 2) nearest.push_back(std::sqrt(distances[1]));
    if (nearest.empty()) return;
    std::nth_element(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(nearest.size() / 2), nearest.end());
    spacing_ = nearest[nearest.size() / 2];
    ready_ = spacing_ > 0.0;
  }

  bool onSurface(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) const {
    if (!ready_) return true;
    const double longest = std::max({(a - b).norm(), (b - c).norm(), (c - a).norm()});
    const double reach = 2.0 * spacing_ + 0.1 * longest;
    for (const Eigen::Vector3d& q : {Eigen::Vector3d((a + b + c) / 3.0), Eigen::Vector3d(0.5 * (a + b)),
                                     Eigen::Vector3d(0.5 * (b + c)), Eigen::Vector3d(0.5 * (c + a))})
      if (distance(q) > reach) return false;
    return true;
  }

 private:
  double distance(const Eigen::Vector3d& world) const {
    double squared = 0.0;
    if (tree_.nearest(Eigen::Vector3d(world - pivot_), &squared) < 0) return std::numeric_limits<double>::infinity();
    return std::sqrt(squared);
  }

  Eigen::Vector3d pivot_;
  io::KdTree tree_;
  double spacing_ = 0.0;
  bool ready_ = false;
};

/// A remainder of a few points (what no automatic cap took: points between caps, noise) would be
/// a shell of its own spanning across the model; each of them joins the sub-domain of its
/// nearest other point instead.
void mergeStragglers(const std::vector<Eigen::Vector3d>& points, std::vector<segmentation::SubDomainSelection>& selections,
                     std::size_t limit) {
  if (selections.size() < 2 || selections.back().cut >= 0 || selections.back().indices.size() > limit) return;
  const std::vector<std::size_t> stragglers = std::move(selections.back().indices);
  selections.pop_back();
  std::vector<Eigen::Vector3d> tree_points;
  std::vector<std::pair<std::size_t, std::size_t>> where;  // (selection, position) of each tree point
  for (std::size_t s = 0; s < selections.size(); ++s)
    for (const std::size_t i : selections[s].indices) {
      tree_points.push_back(points[i]);
      where.push_back({s, i});
    }
  io::KdTree tree;
  tree.build(tree_points);
  for (const std::size_t i : stragglers) {
    const std::int32_t found = tree.nearest(points[i]);
    if (found < 0) continue;
    selections[where[static_cast<std::size_t>(found)].first].indices.push_back(i);
  }
}

}  // namespace

double ScanResult::initialError() const {
  double e = 0.0;
  for (const auto& s : shells) e += s.stats.initial_error;
  return e;
}
double ScanResult::finalError() const {
  double e = 0.0;
  for (const auto& s : shells) e += s.stats.final_error;
  return e;
}
std::int64_t ScanResult::iterations() const {
  std::int64_t n = 0;
  for (const auto& s : shells) n += s.stats.iterations;
  return n;
}
std::int64_t ScanResult::accepted() const {
  std::int64_t n = 0;
  for (const auto& s : shells) n += s.stats.accepted;
  return n;
}

namespace {

/// Steps 1 and 2: the cuts, the projected sub-domains and their summaries (in out).
struct Prepared {
  ScanResult out;
  std::vector<HeightFieldProblem> problems;
  std::vector<annealing::SubDomain> domains;
  bool patches = false;  ///< the sub-domains are surface patches (CutMode::Patches)
  bool trim = false, front_fill = false;  ///< what assemble() does (ScanOptions::trim, front_fill)
  std::vector<double> spacings;           ///< with trim: each sub-domain's median site spacing
  std::shared_ptr<const CloudIndex> cloud;  ///< with front_fill: the cloud, for its surface test
};

/// The finite points re-centred on the first of them, in double precision (`pivot` gets that
/// point); `kept`, if given, the input index of each.
std::vector<Eigen::Vector3d> recentred(const std::vector<Eigen::Vector3d>& points, Eigen::Vector3d& pivot,
                                       std::vector<std::size_t>* kept = nullptr) {
  std::vector<Eigen::Vector3d> local;
  local.reserve(points.size());
  pivot = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) continue;
    if (local.empty()) pivot = points[i];
    local.push_back(points[i] - pivot);
    if (kept) kept->push_back(i);
  }
  return local;
}

Prepared prepare(const std::vector<Eigen::Vector3d>& points, const ScanOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Prepared prepared;
  ScanResult& out = prepared.out;
  out.cut_mode = options.cut_mode;
  std::vector<HeightFieldProblem>& problems = prepared.problems;
  std::vector<annealing::SubDomain>& domains = prepared.domains;

  // Re-centre on the first finite point, in double precision.
  const bool given_normals = options.cut_mode == CutMode::Patches && !options.normals.empty();
  if (given_normals && options.normals.size() != points.size())
    throw std::invalid_argument("olsa: " + std::to_string(options.normals.size()) + " normals for " +
                                std::to_string(points.size()) + " points");
  Eigen::Vector3d pivot;
  std::vector<std::size_t> kept;
  const std::vector<Eigen::Vector3d> local = recentred(points, pivot, given_normals ? &kept : nullptr);
  out.skipped_points = points.size() - local.size();
  std::vector<Eigen::Vector3d> local_normals;
  local_normals.reserve(kept.size());
  for (const std::size_t i : kept)
    local_normals.push_back(options.normals[i].allFinite() ? options.normals[i] : Eigen::Vector3d::Zero());
  if (local.size() < 3)
    throw std::invalid_argument("olsa: need at least 3 usable points, got " + std::to_string(local.size()));

  // A line is no surface, whatever the cuts: the second principal spread vanishes next to the
  // first (up to rounding; exact predicates would find the rounded projection non-collinear).
  {
    const Eigen::Vector3d c = geometry::centroid(local);
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& p : local) cov.noalias() += (p - c) * (p - c).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    if (!(eig.eigenvalues()[1] > 1e-20 * eig.eigenvalues()[2]))
      throw std::invalid_argument("olsa: the points are collinear up to rounding (they span a line, not a surface)");
  }

  // 1. Cuts (pivot-relative: n . (q + pivot) + d = n . q + (d + n . pivot)).
  std::vector<segmentation::HalfSpace> cuts;
  if (options.cut_mode == CutMode::Given) {
    for (segmentation::HalfSpace c : options.cuts) {
      c.offset += c.normal.dot(pivot);
      cuts.push_back(c);
    }
  } else if (options.cut_mode == CutMode::Automatic) {
    const segmentation::AutoCutResult chosen = segmentation::chooseCuts(local, options.auto_cuts);
    if (!chosen.complete && !options.force)
      throw std::invalid_argument("olsa: automatic cutting gave up: " + chosen.message + " (-force optimizes anyway)");
    cuts = chosen.cuts;
  }
  for (segmentation::HalfSpace c : cuts) {
    c.offset -= c.normal.dot(pivot);
    out.cuts.push_back(c);
  }
  std::vector<segmentation::SubDomainSelection> selections;
  if (options.cut_mode == CutMode::Patches) {
    segmentation::PatchOptions patch_options = options.patches;
    if (patch_options.threads == 0) patch_options.threads = options.threads;  // the pipeline's count
    segmentation::PatchResult chosen = segmentation::choosePatches(local, local_normals, patch_options);
    if (!chosen.complete && !options.force)
      throw std::invalid_argument("olsa: surface patches: " + chosen.message + " (-force optimizes anyway)");
    selections = std::move(chosen.patches);
    prepared.patches = true;
  } else if (options.cut_mode == CutMode::None) {
    segmentation::SubDomainSelection all;
    all.indices.resize(local.size());
    std::iota(all.indices.begin(), all.indices.end(), std::size_t{0});
    selections.push_back(std::move(all));
  } else {
    selections = segmentation::applyCuts(local, cuts);
    mergeStragglers(local, selections, std::max<std::size_t>(options.auto_cuts.min_points, local.size() / 200));
  }
  const Eigen::Vector3d centre = geometry::centroid(local);
  // An open sheet (the whole cloud is one height field over its least-squares plane, as a single
  // scan is) has one "up": every sub-domain faces it, and the stitching keeps that orientation.
  // A closed model has none: the remainder faces away from the centre, the seams orient the rest.
  // Only given cuts need the check: automatic cutting makes no cut in a cloud that passes it.
  Eigen::Vector3d sheet_up = Eigen::Vector3d::Zero();
  if (options.cut_mode == CutMode::Given && selections.size() > 1) {
    std::vector<std::size_t> everything(local.size());
    std::iota(everything.begin(), everything.end(), std::size_t{0});
    segmentation::AutoCutOptions single_scan = options.auto_cuts;
    single_scan.max_folded_share = single_scan.scan_folded_share;
    if (segmentation::isHeightFieldAlong(local, everything, Eigen::Vector3d::Zero(), single_scan))
      sheet_up = geometry::fitLeastSquaresPlane(local).n;  // the frame a single-field run would use
  }
  out.open_sheet = sheet_up.squaredNorm() > 0.0;

  // 2. Project every sub-domain; refuse folds unless forced.
  for (std::size_t s = 0; s < selections.size(); ++s) {
    const auto& sel = selections[s];
    std::vector<Eigen::Vector3d> subset;
    subset.reserve(sel.indices.size());
    for (const std::size_t i : sel.indices) subset.push_back(local[i]);
    if (subset.size() < 3) {
      if (options.force) continue;
      throw std::invalid_argument("olsa: sub-domain " + std::to_string(s) + " has only " + std::to_string(subset.size()) +
                                  " points");
    }
    PlaneChoice plane = options.plane;
    if (options.cut_mode != CutMode::None) {
      Eigen::Vector3d n;
      if (sel.has_plane) {
        n = sel.normal;
      } else {
        // The remainder: its least-squares normal, pointing away from the cloud's centre.
        const geometry::ProjectionFrame f = geometry::fitLeastSquaresPlane(subset);
        n = f.n.dot(f.origin - centre) >= 0.0 ? f.n : Eigen::Vector3d(-f.n);
      }
      if (n.dot(sheet_up) < 0.0) n = -n;  // an open sheet: every piece faces its up
      plane = PlaneChoice::fromNormal(n);
    }
    HeightFieldProblem problem = projectHeightField(subset, plane);
    problem.pivot += pivot;
    ShellSummary summary;
    summary.points = subset.size();
    summary.cut = sel.cut;
    summary.normal = problem.local_frame.n;
    const segmentation::HeightFieldCheck check = segmentation::checkHeightField(problem.domain);
    summary.folded_share = check.foldedShare();
    if (!options.force) {
      try {
        requireHeightField(problem, check, segmentation::kMaxFoldedShare);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string(e.what()) + " [sub-domain " + std::to_string(s) + " of " +
                                    std::to_string(selections.size()) + "]");
      }
    }
    domains.push_back(problem.domain);
    problems.push_back(std::move(problem));
    out.shells.push_back(summary);
  }
  // What every assemble() (one per level of a hierarchy) needs of the points, made once.
  prepared.trim = options.trim == ScanOptions::Trim::Always || (options.trim == ScanOptions::Trim::Default && prepared.patches);
  prepared.front_fill = options.front_fill == ScanOptions::FrontFill::Always ||
                        (options.front_fill == ScanOptions::FrontFill::Default && prepared.patches);
  if (prepared.trim)
    for (const auto& d : domains) prepared.spacings.push_back(stitching::medianSpacing(d.sites));
  if (prepared.front_fill && domains.size() > 1 && !options.stitch.front.on_surface)
    prepared.cloud = std::make_shared<const CloudIndex>(local, pivot);
  out.seconds_cutting = secondsSince(start);
  return prepared;
}

/// Steps 4 and 5 for one set of shell results (one per sub-domain of `prepared`): trimmed,
/// mapped to 3D, stitched.
ScanResult assemble(const Prepared& prepared, std::vector<annealing::Result> results, const ScanOptions& options) {
  ScanResult out = prepared.out;
  const auto& problems = prepared.problems;
  const auto& domains = prepared.domains;
  auto start = std::chrono::steady_clock::now();
  // 4. Trim the webbing of every shell.
  if (prepared.trim)
    for (std::size_t s = 0; s < results.size(); ++s) {
      auto& r = results[s];
      const double spacing = prepared.spacings[s];
      const std::vector<char> keep = stitching::keepSupportedTriangles(r.sites, r.triangles, domains[s].sites, spacing,
                                                                      options.trim_options);
      std::size_t kept = 0;
      for (std::size_t t = 0; t < r.triangles.size(); ++t)
        if (keep[t]) r.triangles[kept++] = r.triangles[t];
      out.shells[s].trimmed_triangles = r.triangles.size() - kept;
      r.triangles.resize(kept);
    }

  // 5. Shells in world coordinates, then stitched.
  std::vector<std::vector<stitching::Triangle>> shells;
  std::vector<std::int32_t> owner;
  for (std::size_t s = 0; s < results.size(); ++s) {
    HeightFieldResult shell = toHeightFieldResult(problems[s], std::move(results[s]));
    const auto base = static_cast<std::int32_t>(out.vertices.size());
    out.shells[s].vertices = static_cast<std::int32_t>(shell.vertices.size());
    out.shells[s].triangles = shell.triangles.size();
    out.shells[s].stats = shell.result.stats;
    out.vertices.insert(out.vertices.end(), shell.vertices.begin(), shell.vertices.end());
    owner.insert(owner.end(), shell.vertices.size(), static_cast<std::int32_t>(s));
    std::vector<stitching::Triangle> tris;
    tris.reserve(shell.triangles.size());
    for (const auto& t : shell.triangles) tris.push_back({t[0] + base, t[1] + base, t[2] + base});
    shells.push_back(std::move(tris));
  }
  if (shells.size() == 1) {
    out.triangles = shells[0];
    out.stitch.shell_triangles = out.triangles.size();
    out.stitch.components = 1;
    out.stitch.boundary_edges = mesh::edgeStatistics(out.triangles).boundary_edges;
  } else {
    const BoundaryIndex index(out.vertices, owner, shells);
    stitching::StitchOptions stitch = options.stitch;
    // Patches face their points' oriented normals: the orientation is known, not voted.
    stitch.keep_orientation = stitch.keep_orientation || out.open_sheet || prepared.patches;
    stitch.front_fill = prepared.front_fill;
    if (const CloudIndex* cloud = prepared.cloud.get())
      stitch.front.on_surface = [cloud](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
        return cloud->onSurface(a, b, c);
      };
    out.stitch = stitching::stitchShells(
        out.vertices, shells, [&index](std::int32_t v, std::int32_t s) { return index.nearest(v, s); }, stitch);
    out.triangles = std::move(out.stitch.triangles);
    out.stitch.triangles.clear();
  }
  out.seconds_stitching = secondsSince(start);
  return out;
}

/// The annealing options of the sub-domains: a part of a model gets its own floor of steps.
annealing::Options subDomainAnnealing(const Prepared& prepared, const ScanOptions& options) {
  annealing::Options a = options.annealing;
  if (prepared.domains.size() > 1) a.min_iterations = options.sub_domain_min_iterations;
  return a;
}

ScanResult reconstructOne(const std::vector<Eigen::Vector3d>& points, const ScanOptions& options) {
  Prepared prepared = prepare(points, options);
  // 3. Budgets (each at most its sub-domain's distinct sites); optimize in parallel.
  const auto optimize = std::chrono::steady_clock::now();
  const std::vector<std::int32_t> budgets =
      annealing::splitBudget(prepared.domains, options.annealing.vertices, options.budget_rule);
  std::vector<annealing::Result> results =
      annealing::approximateAll(prepared.domains, subDomainAnnealing(prepared, options), budgets, options.threads);
  prepared.out.seconds_optimizing = secondsSince(optimize);
  return assemble(prepared, std::move(results), options);
}

std::vector<ScanResult> levelsOne(const std::vector<Eigen::Vector3d>& points, const ScanOptions& options,
                                  const std::vector<std::int32_t>& levels) {
  Prepared prepared = prepare(points, options);
  const auto optimize = std::chrono::steady_clock::now();
  const std::size_t n = prepared.domains.size();
  // Budgets per level, nested: no sub-domain gets fewer vertices than at the level before; the
  // excess this causes comes off the sub-domains that grew most.
  std::vector<std::vector<std::int32_t>> budget(levels.size());
  for (std::size_t k = 0; k < levels.size(); ++k) {
    budget[k] = annealing::splitBudget(prepared.domains, levels[k], options.budget_rule);
    if (k == 0) continue;
    std::int64_t excess = -static_cast<std::int64_t>(levels[k]);
    for (std::size_t i = 0; i < n; ++i) {
      budget[k][i] = std::max(budget[k][i], budget[k - 1][i]);
      excess += budget[k][i];
    }
    while (excess > 0) {
      std::size_t grow = n;
      for (std::size_t i = 0; i < n; ++i)
        if (budget[k][i] > budget[k - 1][i] && (grow == n || budget[k][i] - budget[k - 1][i] > budget[k][grow] - budget[k - 1][grow]))
          grow = i;
      if (grow == n) break;
      --budget[k][grow];
      --excess;
    }
  }
  // Each sub-domain's own hierarchy over its distinct budgets (seed + i), in parallel.
  std::vector<std::vector<std::int32_t>> own(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < levels.size(); ++k)
      if (own[i].empty() || budget[k][i] > own[i].back()) own[i].push_back(budget[k][i]);
  const std::vector<std::vector<annealing::Result>> hierarchies =
      annealing::approximateAllLevels(prepared.domains, subDomainAnnealing(prepared, options), own, options.threads);
  prepared.out.seconds_optimizing = secondsSince(optimize);
  std::vector<ScanResult> out;
  for (std::size_t k = 0; k < levels.size(); ++k) {
    std::vector<annealing::Result> results(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto at = std::find(own[i].begin(), own[i].end(), budget[k][i]) - own[i].begin();
      results[i] = hierarchies[i][static_cast<std::size_t>(at)];
    }
    out.push_back(assemble(prepared, std::move(results), options));
  }
  return out;
}

ScanResult toErrorOne(const std::vector<Eigen::Vector3d>& points, const ScanOptions& options, double max_error,
                      annealing::ErrorNorm norm) {
  Prepared prepared = prepare(points, options);
  const auto optimize = std::chrono::steady_clock::now();
  std::vector<annealing::Result> results =
      annealing::approximateAllToError(prepared.domains, subDomainAnnealing(prepared, options), max_error, norm, options.threads);
  prepared.out.seconds_optimizing = secondsSince(optimize);
  return assemble(prepared, std::move(results), options);
}

/// Whether chooseCuts would leave the cloud uncut (one height field at a single scan's fold
/// limit), decided on the finite points re-centred as prepare() does.
bool isOneHeightField(const std::vector<Eigen::Vector3d>& points, const segmentation::AutoCutOptions& options) {
  Eigen::Vector3d pivot;
  const std::vector<Eigen::Vector3d> local = recentred(points, pivot);
  if (local.size() < 3) return true;  // the half-space run refuses it with the usual message
  std::vector<std::size_t> all(local.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  segmentation::AutoCutOptions scan = options;
  scan.max_folded_share = options.scan_folded_share;
  return segmentation::isHeightFieldAlong(local, all, Eigen::Vector3d::Zero(), scan);
}

/// CutMode::Best (see CutMode): one field if the cloud is one; else the surface patches, kept at
/// once if every level is one closed component (nothing can be cleaner, and a tie keeps them);
/// else the half-space cuts too, and the cleaner of the two.
std::vector<ScanResult> bestSplit(const std::vector<Eigen::Vector3d>& points, const ScanOptions& options,
                                  const std::function<std::vector<ScanResult>(const ScanOptions&)>& run) {
  std::vector<SplitTrial> trials;
  std::vector<std::vector<ScanResult>> results;
  auto attempt = [&](CutMode mode) {
    ScanOptions one = options;
    one.cut_mode = mode;
    SplitTrial trial;
    trial.mode = mode;
    std::vector<ScanResult> levels;
    try {
      levels = run(one);
    } catch (const std::invalid_argument& e) {
      trial.failed = true;
      trial.message = e.what();
    }
    for (const ScanResult& r : levels) {
      trial.components += r.stitch.components;
      trial.boundary_edges += r.stitch.boundary_edges;
    }
    trials.push_back(trial);
    results.push_back(std::move(levels));
  };
  if (isOneHeightField(points, options.auto_cuts)) {
    attempt(CutMode::Automatic);
  } else {
    attempt(CutMode::Patches);
    const bool clean = !trials[0].failed && trials[0].components == results[0].size() && trials[0].boundary_edges == 0;
    if (!clean) attempt(CutMode::Automatic);
  }
  const std::size_t keep = keptSplit(trials);
  if (keep >= trials.size()) {
    // Every split refused the cloud: each distinct reason, the split it came from named.
    const bool same = trials.size() == 1 || trials[0].message == trials[1].message;
    std::string message = trials[0].message;
    if (!same)
      message = trials[0].message + " (surface patches); " + trials[1].message + " (half-space cuts)";
    throw std::invalid_argument(message);
  }
  trials[keep].kept = true;
  std::vector<ScanResult> out = std::move(results[keep]);
  for (ScanResult& r : out) r.trials = trials;
  return out;
}

}  // namespace

std::size_t keptSplit(const std::vector<SplitTrial>& trials) {
  std::size_t keep = trials.size();
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (trials[i].failed) continue;
    if (keep == trials.size()) {
      keep = i;
      continue;
    }
    const auto a = std::make_pair(trials[i].components, trials[i].boundary_edges);
    const auto b = std::make_pair(trials[keep].components, trials[keep].boundary_edges);
    if (a < b || (a == b && trials[i].mode == CutMode::Patches)) keep = i;
  }
  return keep;
}

ScanResult reconstructScan(const std::vector<Eigen::Vector3d>& points, const ScanOptions& options) {
  if (options.cut_mode != CutMode::Best) return reconstructOne(points, options);
  return bestSplit(points, options, [&](const ScanOptions& one) { return std::vector<ScanResult>{reconstructOne(points, one)}; }).front();
}

std::vector<ScanResult> reconstructScanLevels(const std::vector<Eigen::Vector3d>& points, const ScanOptions& options,
                                              const std::vector<std::int32_t>& levels) {
  for (std::size_t k = 0; k < levels.size(); ++k)
    if (levels[k] < 3 || (k > 0 && levels[k] <= levels[k - 1]))
      throw std::invalid_argument("olsa: levels must be strictly increasing vertex counts >= 3");
  if (levels.empty()) return {};
  if (options.cut_mode != CutMode::Best) return levelsOne(points, options, levels);
  return bestSplit(points, options, [&](const ScanOptions& one) { return levelsOne(points, one, levels); });
}

ScanResult reconstructScanToError(const std::vector<Eigen::Vector3d>& points, const ScanOptions& options,
                                  double max_error, annealing::ErrorNorm norm) {
  if (options.cut_mode != CutMode::Best) return toErrorOne(points, options, max_error, norm);
  return bestSplit(points, options, [&](const ScanOptions& one) {
           return std::vector<ScanResult>{toErrorOne(points, one, max_error, norm)};
         }).front();
}

}  // namespace olsa::surface
