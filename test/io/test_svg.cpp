// The SVG writers: per-triangle errors, panels, colour bar, the error plot, atomic writes.
#include <olsa/io/svg.h>

#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

namespace olsa::io {
namespace {

using testing::listDir;
using testing::readFile;
using testing::scratchDir;

std::size_t countOf(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + what.size())) ++n;
  return n;
}

// The unit square split into two triangles, heights 0 at the vertices.
struct Square {
  std::vector<Point2> sites{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  std::vector<double> heights{0, 0, 0, 0};
  std::vector<std::array<std::int32_t, 3>> triangles{{0, 1, 2}, {0, 2, 3}};
};

TEST(Svg, PanelsShareOneColourBarAndEscapeText) {
  const Square sq;
  SvgPanel a;
  a.title = "left <A&B>";
  a.sites = sq.sites;
  a.triangles = sq.triangles;
  a.triangle_error = {1e-3, 1e-1};
  a.points = {{0.5, 0.25}, {0.25, 0.5}};
  SvgPanel b = a;
  b.title = "right";
  b.triangle_error = {std::nan(""), 1.0};
  SvgOptions options;
  options.title = "two \"panels\"";
  const std::string svg = triangulationSvg({a, b}, options);
  EXPECT_EQ(countOf(svg, "<polygon "), 4u);
  EXPECT_EQ(countOf(svg, "class=\"panel\""), 2u);
  EXPECT_EQ(countOf(svg, "class=\"colorbar\""), 1u);
  EXPECT_NE(svg.find("left &lt;A&amp;B&gt;"), std::string::npos);
  EXPECT_NE(svg.find("two &quot;panels&quot;"), std::string::npos);
  EXPECT_NE(svg.find("#d9d9d9"), std::string::npos) << "the NaN triangle is grey";
  EXPECT_NE(svg.find("#fde725"), std::string::npos) << "the largest error gets the top of viridis";
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.rfind("</svg>\n"), svg.size() - 7);
}

TEST(Svg, RemovedTrianglesAreHatchedAndCountedInTheLegend) {
  // The square's triangle (0, 1, 2) kept; a removed triangle of three times its area beside it.
  const Square sq;
  SvgPanel p;
  p.sites = sq.sites;
  p.triangles = {sq.triangles[0]};
  p.triangle_error = {1e-2};
  p.removed = {{Point2{1, 0}, Point2{4, 0}, Point2{1, 1}}};
  SvgOptions options;
  options.surface_legend = true;
  const std::string svg = triangulationSvg({p}, options);
  EXPECT_EQ(countOf(svg, "<polygon points="), 1u) << "kept: coloured as before";
  EXPECT_EQ(countOf(svg, "<polygon class=\"removed\""), 1u);
  EXPECT_LT(svg.find("class=\"removed\""), svg.find("class=\"triangles\"")) << "removed ones are drawn under the kept";
  EXPECT_EQ(countOf(svg, "<pattern id=\"removed-hatch\""), 1u);
  EXPECT_NE(svg.find("kept (output): 1<"), std::string::npos);
  EXPECT_NE(svg.find("removed: 1<"), std::string::npos);
  EXPECT_NE(svg.find("area 0.5 (25.0 %)"), std::string::npos);
  EXPECT_NE(svg.find("area 1.5 (75.0 %)"), std::string::npos);
  // Without removed triangles and without the legend the picture is the one of before.
  SvgPanel all = p;
  all.removed.clear();
  const std::string plain = triangulationSvg({all}, SvgOptions{});
  EXPECT_EQ(plain.find("removed"), std::string::npos);
  EXPECT_EQ(plain.find("surface-legend"), std::string::npos);
}

TEST(Svg, PointsAreSubsampled) {
  const Square sq;
  SvgPanel p;
  p.sites = sq.sites;
  p.triangles = sq.triangles;
  for (int i = 0; i < 100000; ++i) p.points.push_back({(i % 317) / 317.0, (i % 311) / 311.0});
  SvgOptions options;
  options.max_points = 1000;
  const std::string svg = triangulationSvg({p}, options);
  const std::size_t dots = countOf(svg, "h0") - sq.sites.size();
  EXPECT_LE(dots, 1000u);
  EXPECT_GE(dots, 900u);
}

TEST(Svg, BadIndicesAreRejected) {
  SvgPanel p;
  p.sites = {{0, 0}, {1, 0}, {0, 1}};
  p.triangles = {{0, 1, 3}};
  EXPECT_THROW(triangulationSvg({p}, SvgOptions{}), std::invalid_argument);
  p.triangles = {{0, 1, 2}};
  p.triangle_error = {1.0, 2.0};
  EXPECT_THROW(triangulationSvg({p}, SvgOptions{}), std::invalid_argument);
  std::string error;
  EXPECT_FALSE(writeTriangulationSvg(scratchDir() + "/x.svg", {p}, SvgOptions{}, &error));
  EXPECT_NE(error.find("one value per triangle"), std::string::npos) << error;
}

TEST(Svg, ErrorPlotHasDecadesAndSkipsNonPositiveValues) {
  PlotOptions options;
  options.title = "E per level";
  const std::string svg = errorPlotSvg({PlotSeries{"", {10.0, 5.0, 1.0, 0.05, 0.0, -1.0}}}, options);
  // Relative values 1 .. 0.005: decades 10^-3 .. 1.
  for (const char* tick : {">-3</tspan>", ">-2</tspan>", ">-1</tspan>", ">1</text>"}) {
    EXPECT_NE(svg.find(tick), std::string::npos) << tick;
  }
  EXPECT_EQ(countOf(svg, "<circle "), 4u) << "0 and -1 cannot be drawn on a log axis";
  EXPECT_NE(svg.find("log scale"), std::string::npos);
  EXPECT_NE(svg.find("temperature level"), std::string::npos);
  // Nothing positive: still a valid document with a message.
  const std::string empty = errorPlotSvg({PlotSeries{"", {0.0, 0.0}}}, options);
  EXPECT_NE(empty.find("no positive values"), std::string::npos);
  // Several series get a legend.
  const std::string two = errorPlotSvg({PlotSeries{"a", {1, 0.5}}, PlotSeries{"b", {2, 0.1}}}, options);
  EXPECT_EQ(countOf(two, "<polyline"), 2u);
  EXPECT_NE(two.find(">b</text>"), std::string::npos);
}

TEST(Svg, WritesAtomicallyAndFailsCleanly) {
  const std::string dir = scratchDir();
  std::string error;
  ASSERT_TRUE(writeErrorPlotSvg(dir + "/p.svg", {PlotSeries{"", {1, 0.5}}}, PlotOptions{}, &error)) << error;
  EXPECT_EQ(readFile(dir + "/p.svg").rfind("<?xml", 0), 0u);
  EXPECT_FALSE(writeErrorPlotSvg(dir + "/no/such/dir/p.svg", {PlotSeries{"", {1}}}, PlotOptions{}, &error));
  EXPECT_NE(error.find("no/such/dir/p.svg"), std::string::npos) << error;
  EXPECT_EQ(listDir(dir), std::vector<std::string>{"p.svg"});
}

}  // namespace
}  // namespace olsa::io
