#pragma once
// Pictures as SVG (no dependency): the triangulation in the projection plane coloured by the
// error of each triangle, and the error per temperature level of the annealing (the paper's
// Figure 2). The writers take plain data (no PCL types) and write atomically (writeFileAtomically).
//
// Colours: the viridis colour map (perceptually uniform; sRGB-linear interpolation between its 10
// standard stops), on a log10 scale of the per-triangle RMS residual by default. Triangles without
// any point (error NaN) are drawn light grey. All panels of one picture share one scale and one
// colour bar, so several sub-domains can be compared side by side. Removed triangles (the data
// domain's triangles that are not surface) are hatched grey, outlined, with no error colour.

#include <olsa/geometry/predicates.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace olsa::io {

using geometry::Point2;

/// One triangulation to draw (e.g. one sub-domain), in its projection-plane coordinates (s, t);
/// t points up in the picture.
struct SvgPanel {
  std::string title;                                   ///< drawn above the panel
  std::vector<Point2> sites;                           ///< vertex sites
  std::vector<std::array<std::int32_t, 3>> triangles;  ///< vertex indices into sites
  std::vector<double> triangle_error;                  ///< one per triangle (NaN: no points); may be empty
  std::vector<Point2> points;                          ///< data sites, drawn as dots (subsampled)
  /// Triangles of the triangulation that are not output (the data domain's removed region), by
  /// their corners: drawn grey hatched under the others, without an error colour.
  std::vector<std::array<Point2, 3>> removed;
};

struct SvgOptions {
  std::string title;                                   ///< picture title (top line)
  std::string error_label = "triangle RMS residual";   ///< colour bar caption
  bool log_scale = true;                               ///< log10 colour scale (else linear)
  std::size_t max_points = 20000;                      ///< dots per panel at most (evenly subsampled)
  double panel_size = 720.0;                           ///< longer side of a panel, in px
  int columns = 0;                                     ///< panels per row; 0: automatic
  /// A legend of the kept (output, coloured) and the removed (hatched) triangles with their counts
  /// and areas, under the colour bar: for the data domain.
  bool surface_legend = false;
};

/// The SVG document (a string) for `panels`. Throws std::invalid_argument on an index out of range
/// or a triangle_error of the wrong size.
std::string triangulationSvg(const std::vector<SvgPanel>& panels, const SvgOptions& options);

/// triangulationSvg written atomically to `path`. Returns false with a one-line message on failure.
bool writeTriangulationSvg(const std::string& path, const std::vector<SvgPanel>& panels, const SvgOptions& options,
                           std::string* error = nullptr);

/// One curve of the error plot.
struct PlotSeries {
  std::string label;           ///< legend entry (no legend when there is a single unnamed series)
  std::vector<double> values;  ///< E at the start, then after each temperature level
};

struct PlotOptions {
  std::string title;
  std::string x_label = "temperature level";
  std::string y_label = "E / E0";
  bool relative = true;  ///< divide every series by its first value
  double width = 720.0, height = 480.0;
};

/// The error plot: values against their index, log-scale y axis with decade ticks. Non-positive
/// and non-finite values are left out of the curves.
std::string errorPlotSvg(const std::vector<PlotSeries>& series, const PlotOptions& options);

/// errorPlotSvg written atomically to `path`. Returns false with a one-line message on failure.
bool writeErrorPlotSvg(const std::string& path, const std::vector<PlotSeries>& series, const PlotOptions& options,
                       std::string* error = nullptr);

}  // namespace olsa::io
