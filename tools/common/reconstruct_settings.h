#pragma once
// olsa_reconstruct's command line: the option table (with every default, for -h) and its parsing
// into the library's options (surface::ReconstructOptions) plus the tool's own files and flags.
#include "options.h"

#include <olsa/io/cloud_io.h>
#include <olsa/surface/scan_pipeline.h>

#include <Eigen/Core>

#include <string>

namespace olsa::tools {

struct ReconstructSettings {
  std::string input, output, report, svg, plot;  ///< empty report / svg / plot: not written
  bool quiet = false, binary = true;
  bool viewpoint = false;         ///< -viewpoint: project along the .pcd sensor's view direction
  bool estimate_normals = false;  ///< -estimate_normals: patches ignore the cloud's own normals
  bool evaluate = true;           ///< false (-no_evaluate): no 3D distances of the mesh written
  bool attributes = true;         ///< false (-no_attributes): positions only
  bool normals = false;           ///< -normals: vertex normals in .ply and .vtk too (always in .obj)
  /// -cuts as given: "" (one field), a split word (auto, halfspaces, patches) or a cut file.
  std::string cuts;
  io::LoadOptions load;  ///< -classes: the LAS classes to keep
  /// Everything the pipeline needs but the points (and, for -viewpoint, the plane; for a cut
  /// file, the cuts: see completeSettings).
  surface::ReconstructOptions options;
};

/// Declares every option of olsa_reconstruct, with its default (from the library's defaults).
void declareReconstructOptions(Options& options);

/// Parses and range-checks every option value and the combinations; false with a message naming
/// the option. The positional input and output must be set in `s` already.
bool readReconstructSettings(const Options& options, ReconstructSettings& s, std::string& error);

/// What needs the files: the sensor's view direction of a -viewpoint input, the cuts of a cut
/// file. False with a message naming the file.
bool completeSettings(ReconstructSettings& s, std::string& error);

/// How the report names the split's source: "auto", "halfspaces", "patches (the cloud's normals)",
/// "patches (estimated normals)", the cut file, or "none".
std::string cutsSource(const ReconstructSettings& s);

/// How the report names the projection plane of one field: "least-squares", "given" or
/// "viewpoint" (PlaneChoice::describe); with a split, "per sub-domain".
std::string planeSource(const ReconstructSettings& s);

}  // namespace olsa::tools
