#include <olsa/surface/scan_pipeline.h>
#include <olsa/geometry/principal_axes.h>
#include <olsa/mesh/disjoint_sets.h>

#include <olsa/io/kd_tree.h>
#include <olsa/mesh/boundary_loops.h>
#include <olsa/mesh/edge_table.h>
#include <olsa/segmentation/height_field_check.h>
#include <olsa/triangulation/triangulation.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cstdio>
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

  /// The squared distance from `world` to the nearest point (infinity before the index is ready).
  double squaredDistance(const Eigen::Vector3d& world) const {
    double squared = 0.0;
    if (tree_.nearest(Eigen::Vector3d(world - pivot_), &squared) < 0) return std::numeric_limits<double>::infinity();
    return squared;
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

const char* toString(Split split) {
  switch (split) {
    case Split::None: return "none";
    case Split::Given: return "given";
    case Split::HalfSpaces: return "halfspaces";
    case Split::Patches: return "patches";
    case Split::Auto: return "auto";
  }
  return "?";
}

std::optional<Split> parseSplit(std::string_view word) {
  for (const Split s : {Split::None, Split::Given, Split::HalfSpaces, Split::Patches, Split::Auto})
    if (word == toString(s)) return s;
  return std::nullopt;
}

namespace {
const char* defaultOffOn(std::uint8_t value) {
  static const char* const words[] = {"default", "off", "on"};
  return value < 3 ? words[value] : "?";
}
template <class Enum>
std::optional<Enum> parseDefaultOffOn(std::string_view word) {
  for (std::uint8_t v = 0; v < 3; ++v)
    if (word == defaultOffOn(v)) return static_cast<Enum>(v);
  return std::nullopt;
}
}  // namespace

const char* toString(Trim trim) { return defaultOffOn(static_cast<std::uint8_t>(trim)); }
std::optional<Trim> parseTrim(std::string_view word) { return parseDefaultOffOn<Trim>(word); }
const char* toString(FrontFill fill) { return defaultOffOn(static_cast<std::uint8_t>(fill)); }
std::optional<FrontFill> parseFrontFill(std::string_view word) { return parseDefaultOffOn<FrontFill>(word); }

double Model::initialError() const {
  double e = 0.0;
  for (const auto& s : shells) e += s.stats.initial_error;
  return e;
}
double Model::finalError() const {
  double e = 0.0;
  for (const auto& s : shells) e += s.stats.final_error;
  return e;
}
std::int64_t Model::iterations() const {
  std::int64_t n = 0;
  for (const auto& s : shells) n += s.stats.iterations;
  return n;
}
std::int64_t Model::accepted() const {
  std::int64_t n = 0;
  for (const auto& s : shells) n += s.stats.accepted;
  return n;
}
std::size_t Model::points() const {
  std::size_t n = 0;
  for (const auto& s : shells) n += s.points;
  return n;
}
double Model::finalMax() const {
  double m = 0.0;
  for (const auto& s : shells) m = std::max(m, s.stats.final_max);
  return m;
}
double Model::annealSeconds() const {
  double t = 0.0;
  for (const auto& s : shells) t += s.stats.anneal_seconds;
  return t;
}

namespace {

/// Steps 1 and 2: the split, the projected sub-domains and what every level's assembly needs.
struct Prepared {
  Reconstruction out;                     ///< cuts, skipped points, open sheet, split, cutting time
  std::vector<ShellSummary> shells;       ///< one per sub-domain, before optimization
  std::vector<HeightFieldProblem> problems;
  std::vector<annealing::SubDomain> domains;
  bool patches = false;  ///< the sub-domains are surface patches (Split::Patches)
  bool trim = false, front_fill = false;  ///< what assemble() does (ReconstructOptions::trim, front_fill)
  std::vector<double> spacings;           ///< with trim: each sub-domain's median site spacing
  std::shared_ptr<const CloudIndex> cloud;  ///< with several sub-domains: the cloud, for the front fill's surface test and the fill's unfolding
};

/// The re-centred finite points and, for the patches, their normals (zero where not finite).
struct LocalCloud {
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> points, normals;
  std::size_t skipped = 0;
};

bool hasTwoPlaces(const std::vector<Eigen::Vector3d>& points) {
  return std::any_of(points.begin(), points.end(), [&](const Eigen::Vector3d& p) { return p != points.front(); });
}

/// Re-centres, and refuses fewer than 3 points or a line.
LocalCloud localCloud(const std::vector<Eigen::Vector3d>& points, const ReconstructOptions& options) {
  LocalCloud cloud;
  const bool given_normals = options.split == Split::Patches && !options.normals.empty();
  if (given_normals && options.normals.size() != points.size())
    throw std::invalid_argument("olsa: " + std::to_string(options.normals.size()) + " normals for " +
                                std::to_string(points.size()) + " points");
  geometry::Recentred local = geometry::recentre(points, given_normals);
  cloud.pivot = local.pivot;
  cloud.points = std::move(local.points);
  cloud.skipped = local.skipped;
  cloud.normals.reserve(local.kept.size());
  for (const std::size_t i : local.kept)
    cloud.normals.push_back(options.normals[i].allFinite() ? options.normals[i] : Eigen::Vector3d::Zero());
  if (cloud.points.size() < 3)
    throw std::invalid_argument("olsa: need at least 3 usable points, got " + std::to_string(cloud.points.size()) +
                                (cloud.skipped > 0 ? " (" + std::to_string(cloud.skipped) + " non-finite skipped)" : std::string()));
  // A line is no surface, whatever the split: every point lies on the principal line up to
  // rounding (exact predicates would find the rounded projection non-collinear and triangulate
  // slivers). One field with all points at one place: the optimizer names that, "fewer than 3
  // distinct sites".
  const double width = geometry::lineWidthRatio(cloud.points);
  const bool one_place = options.split == Split::None && !hasTwoPlaces(cloud.points);
  if (!one_place && width <= geometry::kLineWidthRatio) {
    char ratio[32];
    std::snprintf(ratio, sizeof ratio, "%.3g", width);
    throw std::invalid_argument(width > 0.0 ? std::string("olsa: the points are collinear up to rounding: they span a line, not a "
                                                          "surface (every point lies within ") + ratio +
                                                  " of their length of one straight line)"
                                            : std::string("olsa: the points are collinear: they span a line, not a surface"));
  }
  return cloud;
}

/// Step 1: the points of every sub-domain (and, for half-space splits, the cuts used, world
/// coordinates, into out.cuts).
std::vector<segmentation::SubDomainSelection> selectSubDomains(const LocalCloud& cloud, const ReconstructOptions& options,
                                                           Prepared& prepared) {
  const std::vector<Eigen::Vector3d>& local = cloud.points;
  // Cuts are applied pivot-relative: n . (q + pivot) + d = n . q + (d + n . pivot).
  std::vector<segmentation::HalfSpace> cuts;
  if (options.split == Split::Given) {
    for (segmentation::HalfSpace c : options.cuts) {
      c.offset += c.normal.dot(cloud.pivot);
      cuts.push_back(c);
    }
  } else if (options.split == Split::HalfSpaces) {
    const segmentation::AutoCutResult chosen = segmentation::chooseCuts(local, options.auto_cuts);
    if (!chosen.complete && !options.force)
      throw std::invalid_argument("olsa: automatic cutting gave up: " + chosen.message + " (-force optimizes anyway)");
    cuts = chosen.cuts;
  }
  for (segmentation::HalfSpace c : cuts) {
    c.offset -= c.normal.dot(cloud.pivot);
    prepared.out.cuts.push_back(c);
  }
  std::vector<segmentation::SubDomainSelection> selections;
  if (options.split == Split::Patches) {
    segmentation::PatchOptions patch_options = options.patches;
    if (patch_options.threads == 0) patch_options.threads = options.threads;  // the pipeline's count
    segmentation::PatchResult chosen = segmentation::choosePatches(local, cloud.normals, patch_options);
    if (!chosen.complete && !options.force)
      throw std::invalid_argument("olsa: surface patches: " + chosen.message + " (-force optimizes anyway)");
    selections = std::move(chosen.patches);
    prepared.patches = true;
  } else if (options.split == Split::None) {
    segmentation::SubDomainSelection all;
    all.indices.resize(local.size());
    std::iota(all.indices.begin(), all.indices.end(), std::size_t{0});
    selections.push_back(std::move(all));
  } else {
    selections = segmentation::applyCuts(local, cuts);
    mergeStragglers(local, selections, std::max<std::size_t>(options.auto_cuts.min_points, local.size() / 200));
  }
  return selections;
}

/// An open sheet (the whole cloud is one height field over its least-squares plane, as a single
/// scan is) has one "up": every sub-domain faces it, and the stitching keeps that orientation. A
/// closed model has none (zero). Only given cuts need the check: automatic cutting makes no cut in
/// a cloud that passes it.
Eigen::Vector3d sheetUp(const std::vector<Eigen::Vector3d>& local, std::size_t sub_domains, const ReconstructOptions& options) {
  if (options.split != Split::Given || sub_domains < 2) return Eigen::Vector3d::Zero();
  std::vector<std::size_t> everything(local.size());
  std::iota(everything.begin(), everything.end(), std::size_t{0});
  segmentation::AutoCutOptions single_scan = options.auto_cuts;
  single_scan.max_folded_share = single_scan.scan_folded_share;
  if (!segmentation::isHeightFieldAlong(local, everything, Eigen::Vector3d::Zero(), single_scan)) return Eigen::Vector3d::Zero();
  return geometry::fitLeastSquaresPlane(local).n;  // the frame a single-field run would use
}

/// The projection plane of a sub-domain in pivot-relative coordinates: Split::None the given
/// choice; a cut's piece along the cut's normal; the remainder along its least-squares normal,
/// pointing away from the cloud's centre; on an open sheet every piece faces its up.
PlaneChoice subDomainPlane(const segmentation::SubDomainSelection& selection, const std::vector<Eigen::Vector3d>& subset,
                           const Eigen::Vector3d& centre, const Eigen::Vector3d& sheet_up, const Eigen::Vector3d& pivot,
                           const ReconstructOptions& options) {
  if (options.split == Split::None) {
    PlaneChoice plane = options.plane;
    if (plane.kind == PlaneChoice::Kind::Plane && plane.plane.allFinite()) plane.plane[3] += plane.plane.head<3>().dot(pivot);
    return plane;
  }
  Eigen::Vector3d n;
  if (selection.has_plane) {
    n = selection.normal;
  } else {
    const geometry::ProjectionFrame f = geometry::fitLeastSquaresPlane(subset);
    n = f.n.dot(f.origin - centre) >= 0.0 ? f.n : Eigen::Vector3d(-f.n);
  }
  if (n.dot(sheet_up) < 0.0) n = -n;
  return PlaneChoice::fromNormal(n);
}

/// Step 2: projects every sub-domain; refuses folds unless forced.
void projectSubDomains(const LocalCloud& cloud, const std::vector<segmentation::SubDomainSelection>& selections,
                       const ReconstructOptions& options, Prepared& prepared) {
  const Eigen::Vector3d centre = geometry::centroid(cloud.points);
  const Eigen::Vector3d sheet_up = sheetUp(cloud.points, selections.size(), options);
  prepared.out.open_sheet = sheet_up.squaredNorm() > 0.0;
  for (std::size_t s = 0; s < selections.size(); ++s) {
    const auto& sel = selections[s];
    std::vector<Eigen::Vector3d> subset;
    subset.reserve(sel.indices.size());
    for (const std::size_t i : sel.indices) subset.push_back(cloud.points[i]);
    if (subset.size() < 3) {
      if (options.force) continue;
      throw std::invalid_argument("olsa: sub-domain " + std::to_string(s) + " has only " + std::to_string(subset.size()) +
                                  " points");
    }
    const PlaneChoice plane = subDomainPlane(sel, subset, centre, sheet_up, cloud.pivot, options);
    ShellSummary summary;
    HeightFieldProblem problem;
    segmentation::HeightFieldCheck check;
    if (plane.kind == PlaneChoice::Kind::Automatic) {
      segmentation::AutomaticPlane chosen = segmentation::chooseProjectionPlane(subset);
      summary.plane_name = "automatic: " + chosen.name;
      problem = std::move(chosen.problem);
      check = chosen.check;
    } else {
      summary.plane_name = plane.describe();
      problem = projectHeightField(subset, plane);
      check = segmentation::checkHeightField(problem.domain);
    }
    problem.pivot += cloud.pivot;
    summary.points = subset.size();
    summary.cut = sel.cut;
    summary.normal = problem.local_frame.n;
    summary.folded_share = check.foldedShare();
    if (!options.force) {
      try {
        requireHeightField(problem, check, segmentation::kMaxFoldedShare);
      } catch (const std::invalid_argument& e) {
        if (selections.size() == 1) throw;
        throw std::invalid_argument(std::string(e.what()) + " [sub-domain " + std::to_string(s) + " of " +
                                    std::to_string(selections.size()) + "]");
      }
    }
    prepared.domains.push_back(problem.domain);
    prepared.problems.push_back(std::move(problem));
    prepared.shells.push_back(summary);
  }
}

/// Steps 1 and 2, and what every assemble() (one per level of a hierarchy) needs of the points.
Prepared prepare(const std::vector<Eigen::Vector3d>& points, const ReconstructOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Prepared prepared;
  prepared.out.split = options.split;
  const LocalCloud cloud = localCloud(points, options);
  prepared.out.skipped_points = cloud.skipped;
  projectSubDomains(cloud, selectSubDomains(cloud, options, prepared), options, prepared);
  prepared.trim = options.trim == Trim::Always || (options.trim == Trim::Default && prepared.patches);
  prepared.front_fill = options.front_fill == FrontFill::Always || (options.front_fill == FrontFill::Default && prepared.patches);
  if (prepared.trim)
    for (const auto& d : prepared.domains) prepared.spacings.push_back(stitching::medianSpacing(d.sites));
  if (prepared.domains.size() > 1 && !options.stitch.front.on_surface)
    prepared.cloud = std::make_shared<const CloudIndex>(cloud.points, cloud.pivot);
  prepared.out.seconds_cutting = secondsSince(start);
  return prepared;
}

/// Step 4: removes the hull triangles of every shell that its data does not cover (and their
/// per-triangle errors); counts them in `shells`.
void trimShells(const Prepared& prepared, std::vector<annealing::Result>& results, const ReconstructOptions& options,
                std::vector<ShellSummary>& shells) {
  for (std::size_t s = 0; s < results.size(); ++s) {
    auto& r = results[s];
    const std::vector<char> keep = stitching::keepSupportedTriangles(r.sites, r.triangles, prepared.domains[s].sites,
                                                                    prepared.spacings[s], options.trim_options);
    std::size_t kept = 0;
    const bool errors = r.triangle_errors.size() == r.triangles.size() && r.triangle_points.size() == r.triangles.size();
    for (std::size_t t = 0; t < r.triangles.size(); ++t) {
      if (!keep[t]) continue;
      r.triangles[kept] = r.triangles[t];
      if (errors) {
        r.triangle_errors[kept] = r.triangle_errors[t];
        r.triangle_points[kept] = r.triangle_points[t];
      }
      ++kept;
    }
    shells[s].trimmed_triangles = r.triangles.size() - kept;
    r.triangles.resize(kept);
    if (errors) {
      r.triangle_errors.resize(kept);
      r.triangle_points.resize(kept);
    }
  }
}

/// Step 5: the shells in world coordinates, stitched into one model.
/// Connected components over edges in exactly two triangles, as the stitching counts them
/// (StitchResult::components): fans that touch at a single vertex are two components.
std::size_t edgeComponents(const std::vector<stitching::Triangle>& triangles) {
  mesh::DisjointSets sets(triangles.size());
  for (const auto& [edge, users] : mesh::edgeTriangles(triangles))
    if (users.size() == 2) sets.unite(static_cast<std::size_t>(users[0]), static_cast<std::size_t>(users[1]));
  std::size_t components = 0;
  for (std::size_t t = 0; t < triangles.size(); ++t) components += sets.isRoot(t) ? 1 : 0;
  return components;
}

Model stitchModel(const Prepared& prepared, const std::vector<annealing::Result>& results, const ReconstructOptions& options,
                  std::vector<ShellSummary> summaries) {
  Model out;
  out.shells = std::move(summaries);
  std::vector<std::vector<stitching::Triangle>> shells;
  std::vector<std::int32_t> owner;
  for (std::size_t s = 0; s < results.size(); ++s) {
    const HeightFieldResult shell = toHeightFieldResult(prepared.problems[s], results[s]);
    const auto base = static_cast<std::int32_t>(out.vertices.size());
    ShellSummary& summary = out.shells[s];
    summary.vertices = static_cast<std::int32_t>(shell.vertices.size());
    summary.triangles = shell.triangles.size();
    summary.stats = shell.result.stats;
    summary.frame = shell.frame;
    summary.plane = shell.plane;
    out.vertices.insert(out.vertices.end(), shell.vertices.begin(), shell.vertices.end());
    owner.insert(owner.end(), shell.vertices.size(), static_cast<std::int32_t>(s));
    std::vector<stitching::Triangle> tris;
    tris.reserve(shell.triangles.size());
    for (const auto& t : shell.triangles) tris.push_back({t[0] + base, t[1] + base, t[2] + base});
    shells.push_back(std::move(tris));
  }
  if (shells.size() == 1) {
    // One field: its own counts (the data domain's surface can have islands, holes and fans
    // meeting at a vertex).
    out.triangles = shells[0];
    out.stitch.shell_triangles = out.triangles.size();
    const mesh::EdgeStatistics counts = mesh::edgeStatistics(out.triangles);
    out.stitch.boundary_edges = counts.boundary_edges;
    out.stitch.non_manifold_edges = counts.non_manifold_edges;
    out.stitch.non_manifold_vertices = counts.non_manifold_vertices;
    out.stitch.orientation_conflicts = counts.inconsistent_edges;
    out.stitch.components = edgeComponents(out.triangles);
    return out;
  }
  const BoundaryIndex index(out.vertices, owner, shells);
  stitching::StitchOptions stitch = options.stitch;
  // Patches face their points' oriented normals: the orientation is known, not voted.
  stitch.keep_orientation = stitch.keep_orientation || prepared.out.open_sheet || prepared.patches;
  stitch.front_fill = prepared.front_fill;
  if (const CloudIndex* cloud = prepared.cloud.get()) {
    stitch.front.on_surface = [cloud](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
      return cloud->onSurface(a, b, c);
    };
    stitch.squared_distance_to_data = [cloud](const Eigen::Vector3d& p) { return cloud->squaredDistance(p); };
  }
  out.stitch = stitching::stitchShells(
      out.vertices, shells, [&index](std::int32_t v, std::int32_t s) { return index.nearest(v, s); }, stitch);
  out.triangles = std::move(out.stitch.triangles);
  out.stitch.triangles.clear();
  return out;
}

/// Steps 4 and 5 for one set of shell results (one per sub-domain of `prepared`).
Model assemble(const Prepared& prepared, std::vector<annealing::Result>& results, const ReconstructOptions& options) {
  std::vector<ShellSummary> shells = prepared.shells;
  if (prepared.trim) trimShells(prepared, results, options, shells);
  return stitchModel(prepared, results, options, std::move(shells));
}

/// The annealing options of the sub-domains: a part of a model gets its own floor of steps.
annealing::Options subDomainAnnealing(const Prepared& prepared, const ReconstructOptions& options) {
  annealing::Options a = options.annealing;
  if (prepared.domains.size() > 1) a.min_iterations = options.sub_domain_min_iterations;
  a.domain = shellDomain(a.domain, prepared.domains.size(), prepared.patches);
  return a;
}

/// A budget above the distinct sites of the sub-domains (the distinct points of one field in its
/// projection plane) cannot be met: refused with the largest budget possible.
void requireBudgetFits(const Prepared& prepared, std::int32_t total) {
  std::size_t distinct = 0;
  for (const annealing::SubDomain& d : prepared.domains) {
    std::size_t n = 0;
    if (triangulation::strictConvexHull(d.sites, &n).empty()) return;  // no surface: the optimizer says why
    distinct += n;
  }
  if (total > 0 && static_cast<std::size_t>(total) > distinct)
    throw std::invalid_argument("olsa: vertex budget " + std::to_string(total) + " exceeds the " + std::to_string(distinct) +
                                " distinct points " + (prepared.domains.size() == 1 ? "in the projection plane" : "of the sub-domains") +
                                ": the largest budget possible is " + std::to_string(distinct));
}

/// Each sub-domain's share of `total` vertices (annealing::splitBudget); one field gets them all,
/// so that the optimizer itself says why a budget below its hull corners does not fit.
std::vector<std::int32_t> budgets(const Prepared& prepared, std::int32_t total, const ReconstructOptions& options) {
  requireBudgetFits(prepared, total);
  if (options.split == Split::None) return {total};
  return annealing::splitBudget(prepared.domains, total, options.budget_rule);
}

/// Budgets per level, nested: no sub-domain gets fewer vertices than at the level before; the
/// excess this causes comes off the sub-domains that grew most.
std::vector<std::vector<std::int32_t>> nestedBudgets(const Prepared& prepared, const ReconstructOptions& options) {
  const std::vector<std::int32_t>& levels = options.levels;
  const std::size_t n = prepared.domains.size();
  std::vector<std::vector<std::int32_t>> budget(levels.size());
  for (std::size_t k = 0; k < levels.size(); ++k) {
    budget[k] = budgets(prepared, levels[k], options);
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
  return budget;
}

/// Step 3 for a hierarchy: each sub-domain's own hierarchy over its distinct budgets (seed + i),
/// in parallel; the results of every level, [level][sub-domain].
std::vector<std::vector<annealing::Result>> optimizeLevels(const Prepared& prepared, const ReconstructOptions& options) {
  const std::size_t n = prepared.domains.size();
  const std::vector<std::vector<std::int32_t>> budget = nestedBudgets(prepared, options);
  std::vector<std::vector<std::int32_t>> own(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < budget.size(); ++k)
      if (own[i].empty() || budget[k][i] > own[i].back()) own[i].push_back(budget[k][i]);
  const std::vector<std::vector<annealing::Result>> hierarchies =
      annealing::approximateAllLevels(prepared.domains, subDomainAnnealing(prepared, options), own, options.threads);
  std::vector<std::vector<annealing::Result>> out(budget.size(), std::vector<annealing::Result>(n));
  for (std::size_t k = 0; k < budget.size(); ++k)
    for (std::size_t i = 0; i < n; ++i) {
      const auto at = std::find(own[i].begin(), own[i].end(), budget[k][i]) - own[i].begin();
      out[k][i] = hierarchies[i][static_cast<std::size_t>(at)];
    }
  return out;
}

/// Step 3: every sub-domain optimized, in parallel; [level][sub-domain].
std::vector<std::vector<annealing::Result>> optimize(const Prepared& prepared, const ReconstructOptions& options) {
  const annealing::Options annealing = subDomainAnnealing(prepared, options);
  if (options.max_error)
    return {annealing::approximateAllToError(prepared.domains, annealing, *options.max_error, options.max_error_norm,
                                             options.threads)};
  if (!options.levels.empty()) return optimizeLevels(prepared, options);
  return {annealing::approximateAll(prepared.domains, annealing, budgets(prepared, options.annealing.vertices, options),
                                    options.threads)};
}

/// The steps each sub-domain was asked for (see Reconstruction::requested_iterations).
void setRequestedIterations(const ReconstructOptions& options, Reconstruction& out) {
  out.iterations_automatic = !options.annealing.iterations.has_value();
  if (!out.iterations_automatic)
    out.requested_iterations = *options.annealing.iterations;
  else if (out.finest().shells.size() == 1)
    out.requested_iterations = out.finest().shells[0].stats.requested_iterations;
  else
    out.requested_iterations = -1;
}

/// The pipeline for one split (not Auto).
Reconstruction reconstructSplit(const std::vector<Eigen::Vector3d>& points, const ReconstructOptions& options) {
  Prepared prepared = prepare(points, options);
  const auto optimizing = std::chrono::steady_clock::now();
  std::vector<std::vector<annealing::Result>> results = optimize(prepared, options);
  Reconstruction out = std::move(prepared.out);
  out.seconds_optimizing = secondsSince(optimizing);
  const auto stitching = std::chrono::steady_clock::now();
  for (auto& level : results) out.levels.push_back(assemble(prepared, level, options));
  out.seconds_stitching = secondsSince(stitching);
  if (prepared.domains.size() == 1) out.field = FieldView{prepared.domains[0], results.back()[0]};
  setRequestedIterations(options, out);
  return out;
}

/// Whether chooseCuts would leave the cloud uncut (one height field at a single scan's fold
/// limit), decided on the finite points re-centred as prepare() does.
bool isOneHeightField(const std::vector<Eigen::Vector3d>& points, const segmentation::AutoCutOptions& options) {
  const std::vector<Eigen::Vector3d> local = geometry::recentre(points).points;
  if (local.size() < 3) return true;  // the half-space run refuses it with the usual message
  std::vector<std::size_t> all(local.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  segmentation::AutoCutOptions scan = options;
  scan.max_folded_share = options.scan_folded_share;
  return segmentation::isHeightFieldAlong(local, all, Eigen::Vector3d::Zero(), scan);
}

/// Split::Auto (see Split): one field if the cloud is one; else the surface patches, kept at once
/// if every level is one closed component (nothing can be cleaner, and a tie keeps them); else
/// the half-space cuts too, and the cleaner of the two.
Reconstruction bestSplit(const std::vector<Eigen::Vector3d>& points, const ReconstructOptions& options) {
  std::vector<SplitTrial> trials;
  std::vector<Reconstruction> results;
  auto attempt = [&](Split split, std::optional<double> seconds) {
    ReconstructOptions one = options;
    one.split = split;
    one.annealing.seconds = seconds;
    SplitTrial trial;
    trial.split = split;
    Reconstruction r;
    try {
      r = reconstructSplit(points, one);
    } catch (const std::invalid_argument& e) {
      trial.failed = true;
      trial.message = e.what();
    }
    for (const Model& m : r.levels) {
      trial.components += m.stitch.components;
      trial.small_components += m.stitch.small_components;
      trial.boundary_edges += m.stitch.boundary_edges;
    }
    trials.push_back(trial);
    results.push_back(std::move(r));
  };
  const std::optional<double> budget = options.annealing.seconds;
  if (isOneHeightField(points, options.auto_cuts)) {
    attempt(Split::HalfSpaces, budget);
  } else {
    // A time budget: half for the patches, what they left for the half-space cuts if they run.
    attempt(Split::Patches, budget ? std::optional<double>(*budget / 2.0) : std::nullopt);
    const bool clean = !trials[0].failed && trials[0].components == results[0].levels.size() && trials[0].boundary_edges == 0;
    std::optional<double> rest;
    if (budget) rest = std::max(*budget - results[0].seconds_optimizing, *budget / 4.0);
    if (!clean) attempt(Split::HalfSpaces, rest);
  }
  const std::size_t keep = keptSplit(trials);
  if (keep >= trials.size()) {
    // Every split refused the cloud: each distinct reason, the split it came from named.
    const bool same = trials.size() == 1 || trials[0].message == trials[1].message;
    std::string message = trials[0].message;
    if (!same) message = trials[0].message + " (surface patches); " + trials[1].message + " (half-space cuts)";
    throw std::invalid_argument(message);
  }
  trials[keep].kept = true;
  Reconstruction out = std::move(results[keep]);
  out.trials = std::move(trials);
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
    // Specks (closed pieces of a few triangles beside the body) do not outweigh a webbed model.
    const auto a = std::make_pair(trials[i].components - trials[i].small_components, trials[i].boundary_edges);
    const auto b = std::make_pair(trials[keep].components - trials[keep].small_components, trials[keep].boundary_edges);
    if (a < b || (a == b && trials[i].split == Split::Patches)) keep = i;
  }
  return keep;
}

annealing::DomainMode shellDomain(annealing::DomainMode asked, std::size_t sub_domains, bool patches) {
  if (asked != annealing::DomainMode::Automatic) return asked;
  // Data-domain shells of half-space cuts leave the seams along the cuts open.
  return sub_domains > 1 && !patches ? annealing::DomainMode::Hull : annealing::DomainMode::Data;
}

Reconstruction reconstruct(const std::vector<Eigen::Vector3d>& points, const ReconstructOptions& options) {
  for (std::size_t k = 0; k < options.levels.size(); ++k)
    if (options.levels[k] < 3 || (k > 0 && options.levels[k] <= options.levels[k - 1]))
      throw std::invalid_argument("olsa: levels must be strictly increasing vertex counts >= 3");
  if (options.max_error && !options.levels.empty())
    throw std::invalid_argument("olsa: an error bound chooses the vertex count itself: give no levels with it");
  if (options.annealing.seconds && (options.max_error || !options.levels.empty()))
    throw std::invalid_argument("olsa: a time budget plans the steps of one vertex count: give no levels or error bound with it");
  if (options.split != Split::Auto) return reconstructSplit(points, options);
  return bestSplit(points, options);
}

}  // namespace olsa::surface
