#pragma once
// The distance figures both tools report (olsa_evaluate and olsa_reconstruct's -report), from one
// evaluation::Evaluation: both directions, the Hausdorff distance, the two-sided RMS and the
// cloud's median spacing, in units and in % of the cloud's bounding-box diagonal, and the
// mesh -> cloud RMS as a multiple of the spacing. Without an evaluation every value is null.
#include "json.h"

#include <olsa/evaluation/mesh_evaluation.h>

#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace olsa::tools {

struct DistanceFigure {
  const char* key;
  double value;  ///< in units
};

/// Every distance figure, in units, in report order; NaN values without an evaluation.
inline std::vector<DistanceFigure> distanceFigures(const evaluation::Evaluation* ev) {
  const double none = std::numeric_limits<double>::quiet_NaN();
  const auto& c = ev ? ev->cloud_to_mesh : evaluation::DistanceStatistics{};
  const auto& m = ev ? ev->mesh_to_cloud : evaluation::DistanceStatistics{};
  auto of = [&](double x) { return ev ? x : none; };
  return {{"rms_cloud_to_mesh", of(c.rms)},   {"mean_cloud_to_mesh", of(c.mean)}, {"p95_cloud_to_mesh", of(c.p95)},
          {"max_cloud_to_mesh", of(c.max)},   {"rms_mesh_to_cloud", of(m.rms)},   {"mean_mesh_to_cloud", of(m.mean)},
          {"p95_mesh_to_cloud", of(m.p95)},   {"max_mesh_to_cloud", of(m.max)},   {"hausdorff", of(ev ? ev->hausdorff : 0.0)},
          {"two_sided_rms", of(ev ? ev->two_sided_rms : 0.0)}, {"median_spacing", of(ev ? ev->median_spacing : 0.0)}};
}

/// The mesh -> cloud RMS in median spacings (NaN without a spacing).
inline double meshToCloudInSpacings(const evaluation::Evaluation& ev) {
  return ev.median_spacing > 0.0 ? ev.mesh_to_cloud.rms / ev.median_spacing : std::numeric_limits<double>::quiet_NaN();
}

/// Every distance key the helper below writes at the top level, in order.
inline std::vector<std::string> distanceKeys() {
  std::vector<std::string> keys = {"diagonal"};
  for (const auto& f : distanceFigures(nullptr)) keys.push_back(f.key);
  keys.push_back("mesh_to_cloud_rms_in_spacings");
  keys.push_back("percent_of_diagonal");
  return keys;
}

/// diagonal, every figure in units, mesh_to_cloud_rms_in_spacings, and percent_of_diagonal: an
/// object with every figure in % of the diagonal.
inline void addDistances(JsonObject& json, const evaluation::Evaluation* ev) {
  const double none = std::numeric_limits<double>::quiet_NaN();
  json.add("diagonal", ev ? ev->diagonal : none);
  JsonObject percent;
  for (const auto& f : distanceFigures(ev)) {
    json.add(f.key, f.value);
    percent.add(f.key, ev ? evaluation::percentOfDiagonal(f.value, ev->diagonal) : none);
  }
  json.add("mesh_to_cloud_rms_in_spacings", ev ? meshToCloudInSpacings(*ev) : none);
  // Indented one level deeper, without the trailing newline.
  const std::string object = percent.str();
  std::string text;
  for (std::size_t i = 0; i + 1 < object.size(); ++i) text += object[i] == '\n' ? std::string("\n  ") : std::string(1, object[i]);
  json.raw("percent_of_diagonal", text);
}

/// One compact table: both directions side by side, in units and in % of the diagonal, then the
/// two-sided figures and the cloud's scales.
inline void printDistanceTable(const evaluation::Evaluation& ev) {
  const auto pct = [&](double x) { return evaluation::percentOfDiagonal(x, ev.diagonal); };
  const auto& c = ev.cloud_to_mesh;
  const auto& m = ev.mesh_to_cloud;
  const std::string to_mesh = "cloud -> mesh (" + std::to_string(ev.points) + " points)";
  std::printf("  3D distance   %-31s mesh -> cloud (%lld area samples + vertices)\n", to_mesh.c_str(),
              static_cast<long long>(ev.samples));
  std::printf("                %-14s %-14s   %-14s %s\n", "units", "% diagonal", "units", "% diagonal");
  const struct { const char* name; double c, m; } rows[] = {
      {"RMS", c.rms, m.rms}, {"mean", c.mean, m.mean}, {"p95", c.p95, m.p95}, {"max", c.max, m.max}};
  for (const auto& r : rows)
    std::printf("    %-10s  %-14.6g %-14.4g   %-14.6g %.4g\n", r.name, r.c, pct(r.c), r.m, pct(r.m));
  std::printf("  two-sided RMS %.6g (%.4g %%), Hausdorff %.6g (%.4g %%)\n", ev.two_sided_rms, pct(ev.two_sided_rms),
              ev.hausdorff, pct(ev.hausdorff));
  std::printf("  cloud: bounding-box diagonal %.6g, median point spacing %.6g (%.4g %%); mesh -> cloud RMS = %.3g spacings\n",
              ev.diagonal, ev.median_spacing, pct(ev.median_spacing), meshToCloudInSpacings(ev));
}

/// Both directions on one line (olsa_reconstruct's summary).
inline void printDistanceLine(const evaluation::Evaluation& ev) {
  const auto pct = [&](double x) { return evaluation::percentOfDiagonal(x, ev.diagonal); };
  std::printf("  3D distance, mesh as written: cloud -> mesh RMS %.6g (%.4g %%), mesh -> cloud RMS %.6g (%.4g %%) max %.6g "
              "(%.4g %%), two-sided RMS %.6g (%.4g %% of the diagonal); mesh -> cloud RMS = %.3g median spacings\n",
              ev.cloud_to_mesh.rms, pct(ev.cloud_to_mesh.rms), ev.mesh_to_cloud.rms, pct(ev.mesh_to_cloud.rms),
              ev.mesh_to_cloud.max, pct(ev.mesh_to_cloud.max), ev.two_sided_rms, pct(ev.two_sided_rms),
              meshToCloudInSpacings(ev));
}

}  // namespace olsa::tools
