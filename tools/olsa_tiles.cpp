// olsa_tiles: a survey too big for one field, meshed as a grid of tiles whose meshes join without
// a crack.
//
//   olsa_tiles input... output_dir [options]      (-h lists every option and its default)
//
// The inputs (cloud files, or directories: every cloud file in them) are cut on a grid of
// -tile_size tiles, whatever files the points come in. The vertices on each border between two
// tiles are decided once from the points on both sides of it (tiling::decideBorders); every tile
// is then annealed with them fixed (tiling::approximateSurvey), on -threads threads. Writes
// output_dir/tile_<column>_<row>.ply per tile, output_dir/index.json (the grid, every tile's file,
// bounds, counts and errors, the seams' check) and with -merged one mesh of all tiles. The points
// are read tile by tile: a tile's points are the files whose bounds meet it, read again.
// Exit status 0 only when every file was written; on failure none of them is left.

#include <olsa/io/cloud_io.h>
#include <olsa/io/mesh_io.h>
#include <olsa/tiling/survey_budget.h>
#include <olsa/tiling/tiled_survey.h>

#include "json.h"
#include "load_points.h"
#include "options.h"
#include "output_transaction.h"
#include "tile_ranks.h"

#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using pcl::console::print_error;
using pcl::console::print_highlight;
using pcl::console::print_info;
using pcl::console::print_value;
namespace tiling = olsa::tiling;

constexpr double kAutomaticPointsPerTile = 250000.0;

struct Settings {
  std::vector<std::string> inputs;  // files, directories expanded
  std::string output_dir, merged;
  double tile_width = 0.0, tile_height = 0.0;  // 0: automatic
  std::int32_t grid_columns = 0, grid_rows = 0;  // -grid: the bounding box cut into these
  bool origin_given = false;
  double origin_x = 0.0, origin_y = 0.0;
  std::int32_t vertices_per_tile = 1000;
  double vertex_density = 0.0;  // > 0: vertices per unit area instead
  std::int32_t total_vertices = 0;  // > 0: the merged mesh's, split by need instead
  std::optional<double> max_error;  // each tile what it needs instead
  olsa::annealing::ErrorNorm max_error_norm = olsa::annealing::ErrorNorm::Rms;
  std::size_t min_points = 100;
  tiling::BorderOptions border;
  unsigned threads = 0;
  bool binary = true, quiet = false;
  olsa::io::LoadOptions load;
  olsa::annealing::Options annealing;
};

void declareOptions(olsa::tools::Options& o) {
  o.flag("-h", "print this help and exit");
  o.value("-tile_size", "S|SX,SY",
          "tile width (and height) in the units of the points (default: automatic, a round size giving about 250000 points a tile)");
  o.value("-grid", "CxR", "instead: the points' bounding box cut into C x R equal tiles, e.g. 2x2 (default: off)");
  o.value("-origin", "X,Y", "the grid's lower left corner (default: the points' lower left corner rounded down to a multiple of the tile size)");
  o.value("-vertices_per_tile", "N", "exact vertex count of every tile's mesh, its border vertices included (default 1000)");
  o.value("-vertex_density", "D", "instead: vertices per unit area, each tile ceil(D * its area) (default: off)");
  o.value("-vertices", "N",
          "instead: exact vertex count of the merged mesh, split over the tiles by need (the error of a greedy start at "
          "twice a tile's mean share) (default: off)");
  o.value("-max_error", "e",
          "instead: every tile the fewest vertices whose vertical error is at most e, so the survey's is too (default: off)");
  o.value("-max_error_norm", "rms|max", "the error -max_error bounds: RMS or largest |residual| (default rms)");
  o.value("-border_density", "F",
          "vertices inside each tile side: F * sqrt(mean budget of its two tiles) - 1, at most a quarter of half a budget (default 0.5)");
  o.value("-min_points", "N", "a tile with fewer points is left out, a hole in the survey (default 100)");
  o.value("-iterations", "K", "annealing steps per tile (default: automatic, from its vertex count, as olsa_reconstruct)");
  o.value("-quality", "fast|default|best", "preset of the automatic step count, as olsa_reconstruct (default default)");
  o.value("-seed", "S", "random seed; tile i is annealed with S + i, so the meshes do not depend on -threads (default 1)");
  o.value("-threads", "N", "tiles annealed at once, 0 = all cores (default 0)");
  olsa::tools::declareClassesOption(o);
  o.value("-merged", "file", "also write all tiles as one mesh, border vertices shared (.ply, .obj, .vtk, .stl, .off) (default: none)");
  o.flag("-ascii", "write ASCII PLY or STL (default: binary little-endian)");
  o.flag("-quiet", "print nothing but errors (default: print every stage and a summary)");
}

bool isCloudFile(const std::filesystem::path& p) {
  const std::string ext = olsa::io::extensionOf(p.string());
  return ext == ".pcd" || ext == ".ply" || ext == ".las" || ext == ".xyz" || ext == ".txt" || ext == ".csv" || ext == ".pts";
}

/// Files as given; a directory gives its cloud files, sorted by name.
bool expandInputs(const std::vector<std::string>& given, std::vector<std::string>& files, std::string& error) {
  for (const std::string& g : given) {
    std::error_code ec;
    if (!std::filesystem::is_directory(g, ec)) {
      files.push_back(g);
      continue;
    }
    std::vector<std::string> inside;
    for (const auto& entry : std::filesystem::directory_iterator(g, ec))
      if (entry.is_regular_file() && isCloudFile(entry.path())) inside.push_back(entry.path().string());
    if (ec) {
      error = g + ": cannot list the directory: " + ec.message();
      return false;
    }
    if (inside.empty()) {
      error = g + ": no cloud file (.pcd, .ply, .las, .xyz, .txt, .csv, .pts) in the directory";
      return false;
    }
    std::sort(inside.begin(), inside.end());
    files.insert(files.end(), inside.begin(), inside.end());
  }
  return true;
}

bool readPositiveInt(const olsa::tools::Options& o, const std::string& name, std::int64_t least, std::int64_t& out,
                     std::string& error) {
  if (!o.has(name)) return true;
  if (!olsa::tools::Options::parseInteger(o.valueOf(name), out) || out < least) {
    error = name + " needs a whole number >= " + std::to_string(least) + ", got '" + o.valueOf(name) + "'";
    return false;
  }
  return true;
}

bool readSizes(const olsa::tools::Options& o, Settings& s, std::string& error) {
  if (o.has("-tile_size")) {
    std::vector<double> v;
    const std::string& text = o.valueOf("-tile_size");
    if (olsa::tools::Options::parseDoubleList(text, 1, v)) v.push_back(v[0]);
    else if (!olsa::tools::Options::parseDoubleList(text, 2, v)) v.clear();
    if (v.size() != 2 || !(v[0] > 0.0) || !(v[1] > 0.0)) {
      error = "-tile_size needs one or two sizes > 0 (S or SX,SY), got '" + text + "'";
      return false;
    }
    s.tile_width = v[0];
    s.tile_height = v[1];
  }
  if (o.has("-grid")) {
    const std::string& text = o.valueOf("-grid");
    const std::size_t x = text.find('x');
    std::int64_t c = 0, r = 0;
    if (x == std::string::npos || !olsa::tools::Options::parseInteger(text.substr(0, x), c) ||
        !olsa::tools::Options::parseInteger(text.substr(x + 1), r) || c < 1 || r < 1 || c * r > 1000000) {
      error = "-grid needs CxR, whole numbers >= 1 (at most a million tiles), e.g. 2x2, got '" + text + "'";
      return false;
    }
    if (o.has("-tile_size") || o.has("-origin")) {
      error = "-grid excludes -tile_size and -origin";
      return false;
    }
    s.grid_columns = static_cast<std::int32_t>(c);
    s.grid_rows = static_cast<std::int32_t>(r);
  }
  if (o.has("-origin")) {
    std::vector<double> v;
    if (!olsa::tools::Options::parseDoubleList(o.valueOf("-origin"), 2, v)) {
      error = "-origin needs X,Y, got '" + o.valueOf("-origin") + "'";
      return false;
    }
    s.origin_given = true;
    s.origin_x = v[0];
    s.origin_y = v[1];
  }
  return true;
}

bool readBudgetAndRun(const olsa::tools::Options& o, Settings& s, std::string& error) {
  std::int64_t value = s.vertices_per_tile;
  if (!readPositiveInt(o, "-vertices_per_tile", 4, value, error)) return false;
  s.vertices_per_tile = static_cast<std::int32_t>(std::min<std::int64_t>(value, 1 << 30));
  if (static_cast<int>(o.has("-vertices_per_tile")) + static_cast<int>(o.has("-vertex_density")) + static_cast<int>(o.has("-vertices")) +
          static_cast<int>(o.has("-max_error")) > 1) {
    error = "-vertices_per_tile, -vertex_density, -vertices and -max_error exclude each other";
    return false;
  }
  if (o.has("-max_error")) {
    double e = 0.0;
    if (!olsa::tools::Options::parseDouble(o.valueOf("-max_error"), e) || !(e > 0.0)) {
      error = "-max_error needs a number > 0, got '" + o.valueOf("-max_error") + "'";
      return false;
    }
    s.max_error = e;
  }
  if (o.has("-max_error_norm")) {
    const auto norm = olsa::annealing::parseErrorNorm(o.valueOf("-max_error_norm"));
    if (!norm || !o.has("-max_error")) {
      error = "-max_error_norm needs rms or max, with -max_error; got '" + o.valueOf("-max_error_norm") + "'";
      return false;
    }
    s.max_error_norm = *norm;
  }
  if (o.has("-vertices")) {
    if (!readPositiveInt(o, "-vertices", 4, value, error)) return false;
    s.total_vertices = static_cast<std::int32_t>(std::min<std::int64_t>(value, 1 << 30));
  }
  if (o.has("-vertex_density")) {
    if (!olsa::tools::Options::parseDouble(o.valueOf("-vertex_density"), s.vertex_density) || !(s.vertex_density > 0.0)) {
      error = "-vertex_density needs a number > 0, got '" + o.valueOf("-vertex_density") + "'";
      return false;
    }
  }
  if (o.has("-border_density") &&
      (!olsa::tools::Options::parseDouble(o.valueOf("-border_density"), s.border.knots_per_sqrt_vertex) ||
       !(s.border.knots_per_sqrt_vertex >= 0.0))) {
    error = "-border_density needs a number >= 0, got '" + o.valueOf("-border_density") + "'";
    return false;
  }
  value = static_cast<std::int64_t>(s.min_points);
  if (!readPositiveInt(o, "-min_points", 3, value, error)) return false;
  s.min_points = static_cast<std::size_t>(value);
  value = 0;
  if (!readPositiveInt(o, "-threads", 0, value, error)) return false;
  s.threads = static_cast<unsigned>(std::min<std::int64_t>(value, 1024));
  if (o.has("-iterations")) {
    if (!readPositiveInt(o, "-iterations", 0, value, error)) return false;
    s.annealing.iterations = value;
  }
  if (o.has("-quality")) {
    const auto q = olsa::annealing::parseQuality(o.valueOf("-quality"));
    if (!q) {
      error = "-quality needs fast, default or best, got '" + o.valueOf("-quality") + "'";
      return false;
    }
    s.annealing.quality = *q;
  }
  value = 1;
  if (!readPositiveInt(o, "-seed", 0, value, error)) return false;
  s.annealing.seed = static_cast<std::uint64_t>(value);
  return true;
}

bool readSettings(const olsa::tools::Options& o, Settings& s, std::string& error) {
  const std::vector<std::string>& args = o.positional();
  s.output_dir = args.back();
  if (!expandInputs(std::vector<std::string>(args.begin(), args.end() - 1), s.inputs, error)) return false;
  if (!readSizes(o, s, error) || !readBudgetAndRun(o, s, error)) return false;
  for (const std::string& input : s.inputs)
    if (!olsa::tools::readClassesOption(o, input, s.load, error)) return false;
  if (o.has("-merged")) {
    s.merged = o.valueOf("-merged");
    if (!olsa::io::checkMeshExtension(s.merged, &error)) return false;
  }
  s.binary = !o.has("-ascii");
  s.quiet = o.has("-quiet");
  return true;
}

/// A file's points' extent (world coordinates) and count, from a first read.
struct FileBounds {
  double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x, hi_x = -lo_x, hi_y = -lo_x;
  std::size_t points = 0;
};

/// The bounds of the files f with f % size == rank (the others' stay empty); false with a message
/// when one cannot be read.
bool readBounds(const Settings& s, const olsa::tools::TileRanks& ranks, std::vector<FileBounds>& bounds, std::string& error) {
  bounds.assign(s.inputs.size(), FileBounds());
  for (std::size_t f = static_cast<std::size_t>(ranks.rank()); f < s.inputs.size(); f += static_cast<std::size_t>(ranks.size())) {
    std::vector<Eigen::Vector3d> points;
    olsa::io::LoadReport report;
    if (!olsa::io::loadPointsWithAttributes(s.inputs[f], points, nullptr, s.load, &report, &error)) return false;
    FileBounds& b = bounds[f];
    for (const Eigen::Vector3d& p : points) {
      b.lo_x = std::min(b.lo_x, p.x());
      b.hi_x = std::max(b.hi_x, p.x());
      b.lo_y = std::min(b.lo_y, p.y());
      b.hi_y = std::max(b.hi_y, p.y());
    }
    b.points = points.size();
    if (!s.quiet) {
      print_highlight("Loading ");
      print_value("%s ", s.inputs[f].c_str());
      print_info("[done : ");
      print_value("%zu", b.points);
      print_info(" points (%s), bounds only]\n", report.format.c_str());
    }
  }
  return true;
}

/// Every process's file bounds on every process.
void combineBounds(const olsa::tools::TileRanks& ranks, std::vector<FileBounds>& bounds) {
  std::vector<double> low, points;
  for (const FileBounds& b : bounds) {
    low.insert(low.end(), {b.lo_x, b.lo_y, -b.hi_x, -b.hi_y});
    points.push_back(static_cast<double>(b.points));
  }
  ranks.minimum(low);
  ranks.sum(points);
  for (std::size_t f = 0; f < bounds.size(); ++f)
    bounds[f] = {low[4 * f], low[4 * f + 1], -low[4 * f + 2], -low[4 * f + 3], static_cast<std::size_t>(points[f])};
}

/// A round size (1, 2, 2.5 or 5 times a power of ten) near `size`.
double roundSize(double size) {
  const double decade = std::pow(10.0, std::floor(std::log10(size)));
  double best = decade;
  for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (std::fabs(std::log(m * decade / size)) < std::fabs(std::log(best / size))) best = m * decade;
  return best;
}

/// -grid: the bounding box itself cut into C x R tiles, their size rounded up until C of them
/// reach its far side.
bool boxGrid(Settings& s, const FileBounds& all, tiling::TileGrid& grid, std::string& error) {
  const double width = all.hi_x - all.lo_x, height = all.hi_y - all.lo_y;
  if (!(width > 0.0) || !(height > 0.0)) {
    error = "-grid needs points spread in x and in y, got a bounding box of " + std::to_string(width) + " x " + std::to_string(height);
    return false;
  }
  s.origin_x = all.lo_x;
  s.origin_y = all.lo_y;
  grid.columns = s.grid_columns;
  grid.rows = s.grid_rows;
  grid.tile_width = width / s.grid_columns;
  grid.tile_height = height / s.grid_rows;
  const double inf = std::numeric_limits<double>::infinity();
  while (grid.lineX(grid.columns) < all.hi_x - s.origin_x) grid.tile_width = std::nextafter(grid.tile_width, inf);
  while (grid.lineY(grid.rows) < all.hi_y - s.origin_y) grid.tile_height = std::nextafter(grid.tile_height, inf);
  s.tile_width = grid.tile_width;
  s.tile_height = grid.tile_height;
  return true;
}

/// The grid covering every point: the tile size (given or automatic), the origin (given or the
/// lower left corner rounded down to it) and enough columns and rows.
bool chooseGrid(Settings& s, const std::vector<FileBounds>& files, tiling::TileGrid& grid, std::string& error) {
  FileBounds all;
  for (const FileBounds& f : files) {
    if (f.points == 0) continue;
    all.lo_x = std::min(all.lo_x, f.lo_x);
    all.hi_x = std::max(all.hi_x, f.hi_x);
    all.lo_y = std::min(all.lo_y, f.lo_y);
    all.hi_y = std::max(all.hi_y, f.hi_y);
    all.points += f.points;
  }
  if (all.points == 0) {
    error = "no point in the input";
    return false;
  }
  if (s.grid_columns > 0) return boxGrid(s, all, grid, error);
  if (s.tile_width == 0.0) {
    const double area = std::max((all.hi_x - all.lo_x) * (all.hi_y - all.lo_y), 1e-300);
    s.tile_width = s.tile_height = roundSize(std::sqrt(area * kAutomaticPointsPerTile / static_cast<double>(all.points)));
  }
  if (!s.origin_given) {
    s.origin_x = std::floor(all.lo_x / s.tile_width) * s.tile_width;
    s.origin_y = std::floor(all.lo_y / s.tile_height) * s.tile_height;
  }
  if (all.lo_x < s.origin_x || all.lo_y < s.origin_y) {
    char origin[80];
    std::snprintf(origin, sizeof origin, "%.17g,%.17g", s.origin_x, s.origin_y);
    error = std::string("the points reach below the grid's origin -origin ") + origin;
    return false;
  }
  grid.tile_width = s.tile_width;
  grid.tile_height = s.tile_height;
  auto count = [](double extent, double size) {
    const double n = std::max(1.0, std::ceil(extent / size));
    return n > 1e6 ? -1 : static_cast<std::int32_t>(n);
  };
  grid.columns = count(all.hi_x - s.origin_x, s.tile_width);
  grid.rows = count(all.hi_y - s.origin_y, s.tile_height);
  if (grid.columns < 0 || grid.rows < 0 || static_cast<double>(grid.columns) * grid.rows > 1e6) {
    error = "more than a million tiles: choose a larger -tile_size";
    return false;
  }
  while (grid.lineX(grid.columns) < all.hi_x - s.origin_x) ++grid.columns;  // the last column closes
  while (grid.lineY(grid.rows) < all.hi_y - s.origin_y) ++grid.rows;
  return true;
}

/// Tile t's points in the survey frame: those of every file whose bounds meet the tile.
class TileReader {
 public:
  TileReader(const Settings& s, const std::vector<FileBounds>& bounds, const tiling::TileGrid& grid)
      : s_(s), bounds_(bounds), grid_(grid) {}

  tiling::TilePoints operator()(std::int32_t t) const {
    tiling::TilePoints out;
    std::vector<Eigen::Vector3d> points;
    for (std::size_t f = 0; f < s_.inputs.size(); ++f) {
      if (!holdsPointsOf(bounds_[f], t)) continue;
      std::string error;
      {
        // One reader at a time: the readers are not known to be thread-safe, and the disk is one.
        const std::lock_guard<std::mutex> lock(mutex_);
        if (!olsa::io::loadPointsWithAttributes(s_.inputs[f], points, nullptr, s_.load, nullptr, &error))
          throw std::runtime_error(error);
      }
      for (const Eigen::Vector3d& p : points) {
        const olsa::geometry::Point2 site{p.x() - s_.origin_x, p.y() - s_.origin_y};
        if (grid_.tileOf(site) != t) continue;
        out.sites.push_back(site);
        out.heights.push_back(p.z());
      }
    }
    return out;
  }

 private:
  /// Whether a file's points can fall in tile t: t lies between the tiles of its bounds' corners,
  /// binned as its points are (so a file that only touches t's far side is not read for it).
  bool holdsPointsOf(const FileBounds& b, std::int32_t t) const {
    if (b.points == 0) return false;
    const std::int32_t lo = grid_.tileOf({b.lo_x - s_.origin_x, b.lo_y - s_.origin_y});
    const std::int32_t hi = grid_.tileOf({b.hi_x - s_.origin_x, b.hi_y - s_.origin_y});
    if (lo < 0 || hi < 0) return true;  // not on the grid: read it, the points decide
    const std::int32_t c = grid_.column(t), r = grid_.row(t);
    return grid_.column(lo) <= c && c <= grid_.column(hi) && grid_.row(lo) <= r && r <= grid_.row(hi);
  }

  const Settings& s_;
  const std::vector<FileBounds>& bounds_;
  const tiling::TileGrid& grid_;
  mutable std::mutex mutex_;
};

std::vector<std::int32_t> tileBudgets(const Settings& s, const tiling::TileGrid& grid) {
  std::int32_t each = s.vertices_per_tile;
  if (s.vertex_density > 0.0)
    each = static_cast<std::int32_t>(std::min(std::ceil(s.vertex_density * grid.tile_width * grid.tile_height), 1e9));
  return std::vector<std::int32_t>(static_cast<std::size_t>(grid.tiles()), std::max(each, 4));
}

std::string tileFileName(const tiling::TileGrid& grid, std::int32_t t) {
  return "tile_" + std::to_string(grid.column(t)) + "_" + std::to_string(grid.row(t)) + ".ply";
}

/// A mesh in world coordinates (float64: survey coordinates do not fit float32).
pcl::PolygonMesh worldMesh(const Settings& s, const std::vector<olsa::geometry::Point2>& sites, const std::vector<double>& heights,
                           const std::vector<std::array<std::int32_t, 3>>& triangles) {
  std::vector<Eigen::Vector3d> vertices;
  vertices.reserve(sites.size());
  for (std::size_t v = 0; v < sites.size(); ++v) vertices.emplace_back(sites[v].x + s.origin_x, sites[v].y + s.origin_y, heights[v]);
  return olsa::io::makeMesh(vertices, triangles, true);
}

bool writeMesh(olsa::tools::OutputTransaction& files, const std::string& path, const pcl::PolygonMesh& mesh, bool binary,
               std::string& error) {
  return files.write(path, [&](const std::string& p, std::string& e) { return olsa::io::saveMesh(p, mesh, binary, &e); }, error);
}

std::string tileJson(const Settings& s, const tiling::TileGrid& grid, const tiling::TileResult& r, std::int32_t t) {
  olsa::tools::JsonObject o;
  o.add("column", grid.column(t)).add("row", grid.row(t));
  o.add("bounds", std::vector<double>{s.origin_x + grid.lineX(grid.column(t)), s.origin_y + grid.lineY(grid.row(t)),
                                      s.origin_x + grid.lineX(grid.column(t) + 1), s.origin_y + grid.lineY(grid.row(t) + 1)});
  o.add("points", static_cast<std::uint64_t>(r.points));
  o.add("meshed", r.meshed);
  if (r.meshed) {
    const auto& st = r.result.stats;
    o.add("file", tileFileName(grid, t));
    o.add("vertices", static_cast<std::uint64_t>(st.vertices));
    o.add("outline_vertices", r.outline_vertices);
    o.add("triangles", static_cast<std::uint64_t>(st.triangles));
    o.add("initial_rms", st.initial_rms).add("final_rms", st.final_rms).add("final_max", st.final_max);
    o.add("iterations", st.iterations).add("seconds", st.seconds);
  }
  std::string text = o.str();
  return text.substr(0, text.size() - 1);  // without the trailing newline
}

/// The merged mesh's vertex count from the tiles' counts (no mesh needed).
std::size_t mergedVertexCount(const std::vector<tiling::TileResult>& tiles) {
  std::size_t n = 0;
  for (const tiling::TileResult& t : tiles)
    if (t.meshed) n += t.result.stats.vertices - static_cast<std::size_t>(t.owned_below);
  return n;
}

/// A count, or null when it was not measured.
double countOrNull(const tiling::SeamReport* seams, std::size_t tiling::SeamReport::*count) {
  return seams ? static_cast<double>(seams->*count) : std::numeric_limits<double>::quiet_NaN();
}

std::string indexJson(const Settings& s, const tiling::TileGrid& grid, const tiling::SurveyResult& r,
                      const tiling::SeamReport* seams, double seconds) {
  olsa::tools::JsonObject o;
  o.add("inputs", s.inputs);
  o.add("origin", std::vector<double>{s.origin_x, s.origin_y});
  o.add("tile_size", std::vector<double>{grid.tile_width, grid.tile_height});
  o.add("columns", grid.columns).add("rows", grid.rows);
  o.add("spacing", r.spacing);
  std::uint64_t points = 0, vertices = 0, meshed = 0;
  std::string tiles = "[";
  for (std::int32_t t = 0; t < grid.tiles(); ++t) {
    const tiling::TileResult& tr = r.tiles[t];
    tiles += (t ? ",\n" : "\n") + tileJson(s, grid, tr, t);
    points += tr.points;
    if (tr.meshed) {
      vertices += tr.result.stats.vertices;
      ++meshed;
    }
  }
  o.raw("tiles", tiles + "]");
  o.add("points", points).add("meshed_tiles", meshed).add("tile_vertices", vertices);
  o.add("merged", s.merged.empty() ? std::string() : s.merged);
  o.add("merged_vertices", static_cast<std::uint64_t>(mergedVertexCount(r.tiles)));
  o.add("max_error", s.max_error ? *s.max_error : std::numeric_limits<double>::quiet_NaN());
  o.add("max_error_norm", std::string(s.max_error ? olsa::annealing::toString(s.max_error_norm) : ""));
  // The seams as checked on the merged mesh (null when rank 0 did not gather the meshes).
  o.add("seam_edges_open", countOrNull(seams, &tiling::SeamReport::open_edges));
  o.add("seam_edges_non_manifold", countOrNull(seams, &tiling::SeamReport::non_manifold_edges));
  o.add("outer_edges", countOrNull(seams, &tiling::SeamReport::outer_edges));
  o.add("seconds", seconds);
  return o.str();
}

/// The files this process writes: its tiles' meshes; the lead's also the index and the merged mesh.
bool planOutputs(const Settings& s, const tiling::TileGrid& grid, const std::vector<std::int32_t>& mine, bool lead,
                 olsa::tools::OutputTransaction& files, std::string& error) {
  for (const std::string& input : s.inputs) files.protect("input", input);
  const std::filesystem::path dir(s.output_dir);
  for (const std::int32_t t : mine)
    if (!files.plan("tile mesh", (dir / tileFileName(grid, t)).string(), error)) return false;
  if (!lead) return true;
  if (!files.plan("index", (dir / "index.json").string(), error)) return false;
  return s.merged.empty() || files.plan("-merged", s.merged, error);
}

void printSummary(const Settings& s, const tiling::TileGrid& grid, const tiling::SurveyResult& r,
                  const tiling::SeamReport* seams, double seconds) {
  if (s.quiet) return;
  std::size_t meshed = 0, points = 0, vertices = 0;
  double sse = 0.0;
  for (const tiling::TileResult& t : r.tiles) {
    points += t.points;
    if (!t.meshed) continue;
    ++meshed;
    vertices += t.result.stats.vertices;
    sse += t.result.stats.final_error;
  }
  print_info("olsa_tiles: %zu points in %d x %d tiles of %g x %g (%zu meshed) -> %zu tile vertices, %zu merged\n", points,
             grid.columns, grid.rows, grid.tile_width, grid.tile_height, meshed, vertices, mergedVertexCount(r.tiles));
  print_info("  vertical RMS over all tiles %g\n", std::sqrt(sse / static_cast<double>(std::max<std::size_t>(points, 1))));
  if (seams)
    print_info("  seams: %zu open edges, %zu non-manifold, %zu on the outer boundary\n", seams->open_edges,
               seams->non_manifold_edges, seams->outer_edges);
  else
    print_info("  seams: not checked (the meshes stay on their ranks; -merged gathers and checks them)\n");
  print_info("  time %.2f s; index: %s\n", seconds, (std::filesystem::path(s.output_dir) / "index.json").string().c_str());
}

/// This process's tiles' meshes (each process writes its own).
bool writeTiles(const Settings& s, const tiling::TileGrid& grid, const std::vector<std::int32_t>& mine,
                const std::vector<tiling::TileResult>& results, olsa::tools::OutputTransaction& files, std::string& error) {
  const std::filesystem::path dir(s.output_dir);
  for (std::size_t k = 0; k < mine.size(); ++k) {
    const tiling::TileResult& tr = results[k];
    if (!tr.meshed) continue;
    const pcl::PolygonMesh mesh = worldMesh(s, tr.result.sites, tr.result.heights, tr.result.triangles);
    if (!writeMesh(files, (dir / tileFileName(grid, mine[k])).string(), mesh, s.binary, error)) return false;
  }
  return true;
}

/// The lead's files: the merged mesh (-merged) and the index.
bool writeIndexAndMerged(const Settings& s, const tiling::TileGrid& grid, const tiling::SurveyResult& r,
                         const tiling::MergedMesh& merged, const tiling::SeamReport* seams, double seconds,
                         olsa::tools::OutputTransaction& files, std::string& error) {
  if (!s.merged.empty() && !writeMesh(files, s.merged, worldMesh(s, merged.sites, merged.heights, merged.triangles), s.binary, error))
    return false;
  const std::string index = indexJson(s, grid, r, seams, seconds);
  const std::filesystem::path dir(s.output_dir);
  return files.write((dir / "index.json").string(),
                     [&](const std::string& p, std::string& e) { return olsa::io::writeFileAtomically(p, index, &e); }, error);
}

/// The output directory, created if missing, and removed again (when still empty) unless kept.
class OutputDirectory {
 public:
  explicit OutputDirectory(const std::string& path) : path_(path) {
    std::error_code ec;
    created_ = !std::filesystem::exists(path_, ec) && std::filesystem::create_directory(path_, ec);
  }
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;
  ~OutputDirectory() {
    std::error_code ec;
    if (created_ && !kept_ && std::filesystem::is_empty(path_, ec)) std::filesystem::remove(path_, ec);
  }
  void keep() { kept_ = true; }

 private:
  std::string path_;
  bool created_ = false, kept_ = false;
};

/// Results of the tiles `tiles` as one array of doubles (exact for the counts and indices); the
/// meshes themselves only with `geometry`.
std::vector<double> packResults(const std::vector<std::int32_t>& tiles, const std::vector<tiling::TileResult>& results,
                                bool geometry) {
  std::vector<double> out;
  for (std::size_t k = 0; k < tiles.size(); ++k) {
    const tiling::TileResult& r = results[k];
    const olsa::annealing::Statistics& st = r.result.stats;
    const bool with = geometry && r.meshed;
    out.insert(out.end(), {static_cast<double>(tiles[k]), r.meshed ? 1.0 : 0.0, static_cast<double>(r.points),
                           static_cast<double>(r.outline_vertices), static_cast<double>(r.owned_below),
                           static_cast<double>(st.vertices), static_cast<double>(st.triangles), with ? 1.0 : 0.0,
                           st.initial_error, st.final_error, st.initial_rms, st.final_rms, st.final_max,
                           static_cast<double>(st.iterations), st.seconds});
    if (!with) continue;
    for (std::size_t v = 0; v < r.result.sites.size(); ++v)
      out.insert(out.end(), {r.result.sites[v].x, r.result.sites[v].y, r.result.heights[v]});
    for (const auto& t : r.result.triangles) out.insert(out.end(), {double(t[0]), double(t[1]), double(t[2])});
  }
  return out;
}

/// packResults' arrays of every process, as one result per tile of the grid.
std::vector<tiling::TileResult> unpackResults(const std::vector<double>& all, std::int32_t tiles) {
  std::vector<tiling::TileResult> out(static_cast<std::size_t>(tiles));
  for (std::size_t at = 0; at < all.size();) {
    tiling::TileResult& r = out.at(static_cast<std::size_t>(all[at]));
    r.meshed = all[at + 1] != 0.0;
    r.points = static_cast<std::size_t>(all[at + 2]);
    r.outline_vertices = static_cast<std::int32_t>(all[at + 3]);
    r.owned_below = static_cast<std::int32_t>(all[at + 4]);
    olsa::annealing::Statistics& st = r.result.stats;
    st.vertices = static_cast<std::size_t>(all[at + 5]);
    st.triangles = static_cast<std::size_t>(all[at + 6]);
    const bool with = all[at + 7] != 0.0;
    st.initial_error = all[at + 8];
    st.final_error = all[at + 9];
    st.initial_rms = all[at + 10];
    st.final_rms = all[at + 11];
    st.final_max = all[at + 12];
    st.iterations = static_cast<std::int64_t>(all[at + 13]);
    st.seconds = all[at + 14];
    at += 15;
    if (!with) continue;
    for (std::size_t v = 0; v < st.vertices; ++v, at += 3) {
      r.result.sites.push_back({all[at], all[at + 1]});
      r.result.heights.push_back(all[at + 2]);
    }
    for (std::size_t t = 0; t < st.triangles; ++t, at += 3)
      r.result.triangles.push_back({static_cast<std::int32_t>(all[at]), static_cast<std::int32_t>(all[at + 1]),
                                    static_cast<std::int32_t>(all[at + 2])});
  }
  return out;
}

/// The ranks whose tiles border tile t's 3 x 3 neighbourhood needs: the owners of those tiles.
std::vector<int> ranksNear(const olsa::tools::TileRanks& ranks, const tiling::TileGrid& grid, std::int32_t t) {
  std::vector<int> out;
  for (std::int32_t r = grid.row(t) - 1; r <= grid.row(t) + 1; ++r)
    for (std::int32_t c = grid.column(t) - 1; c <= grid.column(t) + 1; ++c) {
      if (c < 0 || r < 0 || c >= grid.columns || r >= grid.rows) continue;
      const int owner = ranks.ownerOf(grid.index(c, r), grid.tiles());
      if (std::find(out.begin(), out.end(), owner) == out.end()) out.push_back(owner);
    }
  return out;
}

/// Every process's summary combined: the counts, complexities and height sums summed; the strip
/// points sent to the ranks whose tiles are next to theirs (a border needs only the strips of the
/// tiles around it), so a rank holds the strips near its tiles, not the survey's.
void combineSummaries(const olsa::tools::TileRanks& ranks, const tiling::TileGrid& grid, tiling::SurveySummary& summary) {
  std::vector<double> points(summary.points.begin(), summary.points.end());
  ranks.sum(points);
  for (std::size_t t = 0; t < points.size(); ++t) summary.points[t] = static_cast<std::size_t>(points[t]);
  ranks.sum(summary.complexity);  // each tile's on the rank that read it, 0 elsewhere
  ranks.sum(summary.height_sums);
  std::vector<std::vector<double>> outgoing(static_cast<std::size_t>(ranks.size()));
  for (const tiling::StripPoint& p : summary.strips)
    for (const int r : ranksNear(ranks, grid, grid.tileOf(p.site))) outgoing[r].insert(outgoing[r].end(), {p.site.x, p.site.y, p.height});
  summary.strips.clear();
  summary.strips.shrink_to_fit();
  const std::vector<double> strips = ranks.exchange(outgoing);
  for (std::size_t i = 0; i + 2 < strips.size(); i += 3) summary.strips.push_back({{strips[i], strips[i + 1]}, strips[i + 2]});
}

tiling::SurveyOptions surveyOptions(const Settings& s) {
  tiling::SurveyOptions options;
  options.tile = s.annealing;
  options.max_error = s.max_error;
  options.max_error_norm = s.max_error_norm;
  options.min_points = s.min_points;
  options.border = s.border;
  options.threads = s.threads;
  return options;
}

/// Fails on every process (the lead prints the message) unless every process succeeded.
bool agreed(const olsa::tools::TileRanks& ranks, bool ok, std::string& error) {
  if (ranks.allSucceeded(ok, error)) return true;
  if (ranks.rank() == 0) print_error("olsa_tiles: %s\n", error.c_str());
  return false;
}

/// This process's tiles (`mine`), annealed: their results, and the borders.
bool meshTiles(const Settings& s, const olsa::tools::TileRanks& ranks, const std::vector<FileBounds>& bounds,
               const tiling::TileGrid& grid, const std::vector<std::int32_t>& mine, tiling::SurveyResult& result,
               std::vector<tiling::TileResult>& results) {
  tiling::SurveyOptions options = surveyOptions(s);
  if (s.total_vertices > 0) options.complexity_vertices = tiling::complexityVertices(s.total_vertices, grid.tiles());
  if (s.max_error) options.complexity_vertices = tiling::kErrorComplexityVertices;
  std::vector<std::int32_t> budgets = tileBudgets(s, grid);
  const TileReader reader(s, bounds, grid);
  const tiling::TileLoader load = [&reader](std::int32_t t) { return reader(t); };
  std::string error;
  tiling::SurveySummary summary;
  bool ok = true;
  try {
    summary = tiling::summarizeTiles(grid, load, mine, options);
  } catch (const std::exception& e) {
    ok = false;
    error = e.what();
  }
  if (!agreed(ranks, ok, error)) return false;
  combineSummaries(ranks, grid, summary);
  const std::vector<std::size_t> points = summary.points;
  const std::vector<char> meshed = tiling::meshedTiles(summary, options);
  try {
    if (s.total_vertices > 0) budgets = tiling::splitSurveyTotal(summary, s.total_vertices, options);
    if (s.max_error) budgets = tiling::estimateBudgets(summary, options);
    result.borders = tiling::decideSurveyBorders(grid, std::move(summary), budgets, options, result.spacing, mine);
    if (s.total_vertices > 0) budgets = tiling::budgetsForMergedCount(result.borders, budgets, meshed);
    results = tiling::annealTiles(grid, result.borders, load, budgets, points, mine, options);
  } catch (const std::exception& e) {
    ok = false;
    error = e.what();
  }
  return agreed(ranks, ok, error);
}

/// Undoes this process's files once every process knows a step failed, and waits for all to
/// have done so (the lead then removes the directory it made, if empty).
int failWritten(const olsa::tools::TileRanks& ranks, olsa::tools::OutputTransaction& files) {
  files.rollback();
  ranks.barrier();
  return 1;
}

int run(Settings& s, const olsa::tools::TileRanks& ranks) {
  const bool lead = ranks.rank() == 0;
  if (!lead) s.quiet = true;
  pcl::console::TicToc total, tt;
  total.tic();
  std::vector<FileBounds> bounds;
  std::string error;
  if (!agreed(ranks, readBounds(s, ranks, bounds, error), error)) return 1;
  combineBounds(ranks, bounds);
  tiling::TileGrid grid;
  if (!agreed(ranks, chooseGrid(s, bounds, grid, error), error)) return 1;
  std::vector<std::int32_t> mine;
  for (std::int32_t t = ranks.firstTile(ranks.rank(), grid.tiles()); t < ranks.firstTile(ranks.rank() + 1, grid.tiles()); ++t)
    mine.push_back(t);
  // Every process writes its own tiles; the lead makes the directory first, and writes the index
  // and the merged mesh. One transaction over all processes: each commits only once all succeeded.
  std::unique_ptr<OutputDirectory> directory;  // declared first: removed after the files
  if (lead) directory = std::make_unique<OutputDirectory>(s.output_dir);
  ranks.barrier();
  olsa::tools::OutputTransaction files;  // removes everything it wrote unless committed
  if (!agreed(ranks, planOutputs(s, grid, mine, lead, files, error), error)) return 1;
  if (!s.quiet) {
    print_highlight("Tiling ");
    print_info("%zu files on a grid of %d x %d tiles of %g x %g from (%.17g, %.17g); %s, %d threads each\n", s.inputs.size(),
               grid.columns, grid.rows, grid.tile_width, grid.tile_height, s.origin_x, s.origin_y, ranks.describe().c_str(),
               static_cast<int>(s.threads));
  }
  tt.tic();
  tiling::SurveyResult result;
  std::vector<tiling::TileResult> results;
  if (!meshTiles(s, ranks, bounds, grid, mine, result, results)) return 1;
  if (!agreed(ranks, writeTiles(s, grid, mine, results, files, error), error)) return failWritten(ranks, files);
  // The lead gathers every tile's figures, and the meshes where it can hold them: one process,
  // or -merged, which needs them all.
  const bool geometry = ranks.size() == 1 || !s.merged.empty();
  result.tiles = unpackResults(ranks.gatherToFirst(packResults(mine, results, geometry)), grid.tiles());
  results.clear();
  bool ok = true;
  if (lead) {
    if (!s.quiet) {
      print_highlight("Optimizing ");
      print_info("[done, ");
      print_value("%g", tt.toc());
      print_info(" ms : borders decided once, every tile annealed with them fixed]\n");
    }
    tiling::MergedMesh merged;
    tiling::SeamReport seams;
    if (geometry) {
      merged = tiling::mergeTiles(result.tiles);
      seams = tiling::checkSeams(merged, grid);
    }
    const double seconds = total.toc() / 1000.0;
    ok = writeIndexAndMerged(s, grid, result, merged, geometry ? &seams : nullptr, seconds, files, error);
    if (ok) printSummary(s, grid, result, geometry ? &seams : nullptr, seconds);
  }
  if (!ranks.allSucceeded(ok, error)) {
    if (lead) print_error("Error saving %s\n", error.c_str());
    return failWritten(ranks, files);
  }
  files.commit();
  if (lead) directory->keep();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  olsa::tools::TileRanks ranks(argc, argv);  // MPI_Init in olsa_tiles_mpi
  olsa::tools::Options options;
  declareOptions(options);
  std::string error;
  if (!options.parse(argc, argv, error)) {
    print_error("%s: %s\n", argv[0], error.c_str());
    return 1;
  }
  if (options.has("-h")) {
    if (ranks.rank() != 0) return 0;
    print_info("A survey as a grid of tiles: one mesh per tile, their border vertices decided once from\n"
               "the points on both sides, so the meshes join without a crack.\n\n");
    print_info("Usage: %s input... output_dir [options]\n  (inputs: cloud files .{pcd,ply,las,xyz,txt,csv,pts} or directories of them)\n\n",
               argv[0]);
    print_info("Options:\n%s", options.help().c_str());
    return 0;
  }
  if (options.positional().size() < 2) {
    print_error("%s: expected at least one input and an output directory, got %zu arguments (see -h)\n", argv[0],
                options.positional().size());
    return 1;
  }
  Settings s;
  if (!readSettings(options, s, error)) {
    print_error("%s: %s\n", argv[0], error.c_str());
    return 1;
  }
  try {
    return run(s, ranks);
  } catch (const std::exception& e) {
    print_error("%s: %s\n", argv[0], e.what());
    return 1;
  }
}
