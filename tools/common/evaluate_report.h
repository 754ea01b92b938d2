#pragma once
// olsa_evaluate's options (the evaluation's: -plane, -samples, -seed) and its -report: one JSON
// object with both directions of the 3D distance, the vertical residuals and the validity counts.
// Shared by the tool and the Python binding, so both name and report the same things.
#include "options.h"

#include <olsa/evaluation/mesh_evaluation.h>
#include <olsa/io/cloud_io.h>

#include <cstddef>
#include <string>

namespace olsa::tools {

struct EvaluateSettings {
  std::string cloud, mesh, report;  ///< the input files; empty report: not written
  bool quiet = false;
  olsa::evaluation::Options evaluation;
  io::LoadOptions load;  ///< -classes
};

/// What one run loaded and how long each stage took.
struct EvaluateRun {
  std::size_t skipped_points = 0;  ///< non-finite points the loader dropped
  bool cloud_has_normals = false;
  double load_cloud_ms = 0.0, load_mesh_ms = 0.0, evaluate_ms = 0.0;
};

/// Declares olsa_evaluate's options (-h, -classes, -plane, -samples, -seed, -report, -quiet) with their defaults.
void declareEvaluateOptions(Options& options);

/// Parses and range-checks the given values; false with a message naming the option.
bool readEvaluateSettings(const Options& options, EvaluateSettings& s, std::string& error);

/// How the report names the plane of the vertical residuals: the plane choice, or "none".
std::string evaluatePlaneSource(const olsa::evaluation::Evaluation& ev);

/// The report text (ends with a newline).
std::string buildEvaluateReport(const EvaluateSettings& s, const olsa::evaluation::Evaluation& ev, const EvaluateRun& run);

}  // namespace olsa::tools
