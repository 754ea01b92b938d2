#include <olsa/surface/float32_rounding.h>

#include <olsa/geometry/predicates.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace olsa::surface {
namespace {

using geometry::Point2;
using Triangle = std::array<std::int32_t, 3>;

/// The vertices as a float32 file stores them. Through a float array, as the writers do: GCC 12
/// at -O2 vectorizes double(float(x)), double(float(y)) of a Vector3d into a plain copy.
std::vector<Eigen::Vector3d> roundedToFloat(const std::vector<Eigen::Vector3d>& vertices) {
  std::vector<float> stored(3 * vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) stored[3 * i + static_cast<std::size_t>(k)] = static_cast<float>(vertices[i][k]);
  std::vector<Eigen::Vector3d> rounded(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i)
    rounded[i] = Eigen::Vector3f(stored[3 * i], stored[3 * i + 1], stored[3 * i + 2]).cast<double>();
  return rounded;
}

/// The largest coordinate magnitude exceeds 100 times the extent.
bool largeOffset(const std::vector<Eigen::Vector3d>& vertices) {
  if (vertices.empty()) return false;
  Eigen::Vector3d lo = vertices.front(), hi = vertices.front();
  double max_abs = 0.0;
  for (const auto& p : vertices) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    max_abs = std::max(max_abs, p.cwiseAbs().maxCoeff());
  }
  return max_abs > 100.0 * (hi - lo).norm();
}

/// Exactly collinear in 3D: collinear in each coordinate plane (olsa_evaluate's degenerate triangle).
bool collinear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return geometry::orient2d({a.x(), a.y()}, {b.x(), b.y()}, {c.x(), c.y()}) == 0 &&
         geometry::orient2d({a.y(), a.z()}, {b.y(), b.z()}, {c.y(), c.z()}) == 0 &&
         geometry::orient2d({a.z(), a.x()}, {b.z(), b.x()}, {c.z(), c.x()}) == 0;
}

/// Orientation of a triangle's corners in a frame's (s, t) plane.
int frameOrientation(const geometry::ProjectionFrame& frame, const std::array<Eigen::Vector3d, 3>& corners) {
  Point2 site[3];
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d l = frame.toLocal(corners[k]);
    site[k] = {l.x(), l.y()};
  }
  return geometry::orient2d(site[0], site[1], site[2]);
}

/// The frame of each vertex (its index into `frames`, -1 for none); throws on overlapping ranges.
std::vector<std::int32_t> frameOfVertex(std::size_t vertex_count, const std::vector<VertexFrame>& frames) {
  std::vector<std::int32_t> owner(vertex_count, -1);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    if (frames[f].first > vertex_count || frames[f].count > vertex_count - frames[f].first)
      throw std::invalid_argument("olsa: frame " + std::to_string(f) + " exceeds the " + std::to_string(vertex_count) + " vertices");
    for (std::size_t v = frames[f].first; v < frames[f].first + frames[f].count; ++v) {
      if (owner[v] >= 0) throw std::invalid_argument("olsa: frames " + std::to_string(owner[v]) + " and " + std::to_string(f) + " overlap");
      owner[v] = static_cast<std::int32_t>(f);
    }
  }
  return owner;
}

/// One triangle, double against rounded corners: counts it in `out` if rounding breaks it.
void compareTriangle(const std::array<Eigen::Vector3d, 3>& exact, const std::array<Eigen::Vector3d, 3>& rounded,
                     const geometry::ProjectionFrame* frame, Float32Rounding& out) {
  if (collinear(exact[0], exact[1], exact[2])) return;  // degenerate already: not rounding's doing
  if (collinear(rounded[0], rounded[1], rounded[2])) {
    ++out.flattened;
    return;
  }
  const Eigen::Vector3d n_exact = (exact[1] - exact[0]).cross(exact[2] - exact[0]);
  const Eigen::Vector3d n_rounded = (rounded[1] - rounded[0]).cross(rounded[2] - rounded[0]);
  if (n_exact.dot(n_rounded) <= 0.0) {
    ++out.folded;
    return;
  }
  if (!frame) return;
  const int before = frameOrientation(*frame, exact), after = frameOrientation(*frame, rounded);
  if (before != 0 && after == 0) ++out.flattened;
  else if (before * after < 0) ++out.folded;
}

}  // namespace

Float32Rounding checkFloat32Rounding(const std::vector<Eigen::Vector3d>& vertices, const std::vector<Triangle>& triangles,
                                     const std::vector<VertexFrame>& frames) {
  Float32Rounding out;
  out.large_offset = largeOffset(vertices);
  const std::vector<std::int32_t> owner = frameOfVertex(vertices.size(), frames);
  const std::vector<Eigen::Vector3d> rounded = roundedToFloat(vertices);
  for (const Triangle& t : triangles) {
    for (const std::int32_t v : t)
      if (v < 0 || static_cast<std::size_t>(v) >= vertices.size())
        throw std::invalid_argument("olsa: triangle vertex " + std::to_string(v) + " out of range");
    const std::int32_t f = owner[t[0]];
    const bool framed = f >= 0 && owner[t[1]] == f && owner[t[2]] == f;
    compareTriangle({vertices[t[0]], vertices[t[1]], vertices[t[2]]}, {rounded[t[0]], rounded[t[1]], rounded[t[2]]},
                    framed ? &frames[static_cast<std::size_t>(f)].frame : nullptr, out);
  }
  return out;
}

std::vector<VertexFrame> orientationFrames(const Reconstruction& r, const Model& model) {
  std::vector<VertexFrame> frames;
  if (model.shells.size() > 1 && !r.open_sheet) return frames;
  std::size_t first = 0;
  for (const ShellSummary& shell : model.shells) {
    const auto count = static_cast<std::size_t>(std::max(shell.vertices, 0));
    frames.push_back({first, count, shell.frame});
    first += count;
  }
  return frames;
}

bool needsFloat64(const std::vector<Eigen::Vector3d>& vertices, const std::vector<Triangle>& triangles,
                  const std::vector<VertexFrame>& frames) {
  return checkFloat32Rounding(vertices, triangles, frames).needsFloat64();
}

bool needsFloat64(const Reconstruction& r, const Model& model) {
  return needsFloat64(model.vertices, model.triangles, orientationFrames(r, model));
}

}  // namespace olsa::surface
