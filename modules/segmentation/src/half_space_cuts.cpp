#include <olsa/segmentation/half_space_cuts.h>

#include <Eigen/Geometry>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace olsa::segmentation {

HalfSpace HalfSpace::fromPlane(double a, double b, double c, double d) {
  const Eigen::Vector3d n(a, b, c);
  const double length = n.norm();
  if (!std::isfinite(length) || !std::isfinite(d) || length == 0.0)
    throw std::invalid_argument("olsa: a cut plane needs a finite, non-zero normal");
  return {n / length, d / length};
}

HalfSpace HalfSpace::fromPointNormal(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  if (!point.allFinite()) throw std::invalid_argument("olsa: a cut plane's point must be finite");
  return fromPlane(normal.x(), normal.y(), normal.z(), -normal.dot(point));
}

std::vector<HalfSpace> parseCuts(const std::string& text) {
  std::vector<HalfSpace> cuts;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream fields(line);
    std::vector<double> v;
    std::string token;
    while (fields >> token) {
      std::size_t used = 0;
      double x = 0.0;
      try {
        x = std::stod(token, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != token.size() || !std::isfinite(x))
        throw std::invalid_argument("olsa: cut file line " + std::to_string(number) + ": '" + token + "' is not a finite number");
      v.push_back(x);
    }
    if (v.empty()) continue;
    try {
      if (v.size() == 4) {
        cuts.push_back(HalfSpace::fromPlane(v[0], v[1], v[2], v[3]));
      } else if (v.size() == 6) {
        cuts.push_back(HalfSpace::fromPointNormal({v[0], v[1], v[2]}, {v[3], v[4], v[5]}));
      } else {
        throw std::invalid_argument("expected 4 numbers (a b c d) or 6 (point, normal), got " + std::to_string(v.size()));
      }
    } catch (const std::invalid_argument& e) {
      std::string what = e.what();
      if (what.rfind("olsa: ", 0) == 0) what = what.substr(6);
      throw std::invalid_argument("olsa: cut file line " + std::to_string(number) + ": " + what);
    }
  }
  return cuts;
}

std::vector<SubDomainSelection> applyCuts(const std::vector<Eigen::Vector3d>& points, const std::vector<HalfSpace>& cuts) {
  std::vector<SubDomainSelection> out;
  std::vector<std::size_t> rest(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) rest[i] = i;
  for (std::size_t c = 0; c < cuts.size(); ++c) {
    SubDomainSelection selected;
    selected.has_plane = true;
    selected.normal = cuts[c].normal;
    selected.cut = static_cast<int>(c);
    std::vector<std::size_t> remaining;
    for (const std::size_t i : rest) (cuts[c].contains(points[i]) ? selected.indices : remaining).push_back(i);
    rest.swap(remaining);
    if (!selected.indices.empty()) out.push_back(std::move(selected));
  }
  if (!rest.empty()) {
    SubDomainSelection remainder;
    remainder.indices = std::move(rest);
    out.push_back(std::move(remainder));
  }
  return out;
}

}  // namespace olsa::segmentation
