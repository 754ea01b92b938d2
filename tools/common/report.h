#pragma once
// The -report of olsa_reconstruct: one JSON object with every key for every mode (one field or a
// split, one vertex count, a hierarchy or an error bound). A key that has no single value in a
// mode (e.g. the projection plane of a split into several sub-domains) is written as null or [].
#include "reconstruct_settings.h"

#include <olsa/evaluation/mesh_evaluation.h>
#include <olsa/surface/scan_pipeline.h>

#include <cstddef>
#include <string>
#include <vector>

namespace olsa::tools {

/// What the report describes besides the reconstruction itself.
struct ReportRun {
  std::string output;               ///< the finest mesh's path
  std::size_t loaded_points = 0;    ///< finite points the loader kept
  std::size_t load_skipped = 0;     ///< non-finite points the loader dropped
  std::size_t class_skipped = 0;    ///< LAS points of classes not asked for (-classes)
  /// What the finest mesh's vertices carry: "colors", "intensities", "normals".
  std::vector<std::string> vertex_attributes;
  double load_ms = 0.0, save_ms = 0.0;
  bool float64 = false;             ///< the finest mesh was written with float64 coordinates
  /// The finest mesh as written against the loaded points (olsa_evaluate's figures), or null:
  /// the distance keys are then null.
  const evaluation::Evaluation* evaluation = nullptr;
  double evaluate_ms = 0.0;
};

/// A model as olsa_reconstruct writes it (float32 coordinates unless `float64`) against `points`,
/// with olsa_evaluate's defaults but no vertical residuals (the optimizer's statistics give those):
/// the report's distances. Throws std::invalid_argument when the evaluation refuses the mesh.
evaluation::Evaluation evaluateWritten(const std::vector<Eigen::Vector3d>& points, const surface::Model& model, bool float64);

/// The report text (ends with a newline).
std::string buildReport(const ReconstructSettings& settings, const surface::Reconstruction& result, const ReportRun& run);

/// Every top-level key buildReport writes, in order.
const std::vector<std::string>& reportKeys();

/// The report's name of a split: "one field", "given cuts", else surface::toString.
std::string reportSplitName(surface::Split split);

}  // namespace olsa::tools
