#include <olsa/io/mesh_io.h>
#include <olsa/io/svg.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace olsa::io {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// --- Text helpers ---------------------------------------------------------------------------------

std::string escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // XML 1.0 forbids most control characters, even escaped.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t') {
          out += '?';
        } else {
          out += c;
        }
    }
  }
  return out;
}

// Appends printf-style text (short fragments only).
__attribute__((format(printf, 2, 3))) void put(std::string& out, const char* format, ...) {
  char buffer[512];
  va_list args;
  va_start(args, format);
  const int n = std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  if (n > 0) out.append(buffer, std::min(static_cast<std::size_t>(n), sizeof buffer - 1));
}

/// The XML declaration, the <svg> element of the given size and a white background.
void openSvg(std::string& out, double width, double height) {
  put(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
  put(out, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" ",
      width, height, width, height);
  out += "font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"13\">\n";
  put(out, "<rect width=\"%.0f\" height=\"%.0f\" fill=\"white\"/>\n", width, height);
}

// A number for a tick label: 3 significant digits, no trailing zeros.
std::string label(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

// "10^k" as SVG text content with a superscript.
std::string decadeLabel(int k) {
  if (k == 0) return "1";
  if (k == 1) return "10";
  std::string s = "10<tspan dy=\"-6\" font-size=\"10\">" + std::to_string(k) + "</tspan>";
  return s;
}

// --- Colours ----------------------------------------------------------------------------------------

struct Rgb {
  double r, g, b;
};

// viridis (matplotlib), its 10 standard stops at 0, 1/9, ..., 1.
constexpr Rgb kViridis[] = {{0x44, 0x01, 0x54}, {0x48, 0x28, 0x78}, {0x3e, 0x4a, 0x89}, {0x31, 0x68, 0x8e},
                            {0x26, 0x82, 0x8e}, {0x1f, 0x9e, 0x89}, {0x35, 0xb7, 0x79}, {0x6d, 0xcd, 0x59},
                            {0xb4, 0xde, 0x2c}, {0xfd, 0xe7, 0x25}};
constexpr int kStops = static_cast<int>(sizeof kViridis / sizeof kViridis[0]);

std::string viridis(double u) {
  if (!(u >= 0.0)) u = 0.0;
  if (u > 1.0) u = 1.0;
  const double x = u * (kStops - 1);
  const int i = std::min(static_cast<int>(x), kStops - 2);
  const double f = x - i;
  const Rgb& a = kViridis[i];
  const Rgb& b = kViridis[i + 1];
  auto mix = [f](double p, double q) { return static_cast<int>(std::lround(p + (q - p) * f)); };
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b));
  return buffer;
}

const char* kNoPointsColour = "#d9d9d9";

// The colour scale shared by all panels: maps an error to [0, 1].
struct Scale {
  bool log = true;
  double lo = 0.0, hi = 0.0;  // in scale units (log10 when log)
  bool empty = true;
  bool clamped = false;       // errors below lo exist (drawn with the lowest colour)

  double toUnit(double e) const {
    const double v = log ? std::log10(e) : e;
    if (!(hi > lo)) return 0.5;
    return (v - lo) / (hi - lo);
  }
};

Scale makeScale(const std::vector<SvgPanel>& panels, bool log) {
  Scale s;
  s.log = log;
  std::vector<double> values;
  for (const SvgPanel& p : panels) {
    for (const double e : p.triangle_error) {
      if (std::isfinite(e) && (log ? e > 0.0 : e >= 0.0)) values.push_back(e);
    }
  }
  if (values.empty()) return s;
  s.empty = false;
  std::sort(values.begin(), values.end());
  const double hi = values.back();
  if (log) {
    // A few nearly exact triangles (e.g. three points and three vertices) would stretch the scale
    // over many decades: the bottom is the 2nd percentile, at most 4 decades below the top; smaller
    // errors (and exact zeros) get the lowest colour, and the bar says "<=".
    const double p2 = values[values.size() / 50];
    s.hi = std::log10(hi);
    s.lo = std::max(std::log10(p2), s.hi - 4.0);
    s.clamped = values.front() < std::pow(10.0, s.lo);
  } else {
    s.lo = 0.0;
    s.hi = hi;
  }
  return s;
}

// --- Layout -----------------------------------------------------------------------------------------

struct Box {
  double min_x = 0, min_y = 0, max_x = 1, max_y = 1;
};

Box boundsOf(const SvgPanel& p) {
  Box b;
  double inf = std::numeric_limits<double>::infinity();
  b.min_x = b.min_y = inf;
  b.max_x = b.max_y = -inf;
  auto grow = [&b](const Point2& q) {
    if (!std::isfinite(q.x) || !std::isfinite(q.y)) return;
    b.min_x = std::min(b.min_x, q.x);
    b.max_x = std::max(b.max_x, q.x);
    b.min_y = std::min(b.min_y, q.y);
    b.max_y = std::max(b.max_y, q.y);
  };
  for (const Point2& q : p.sites) grow(q);
  for (const Point2& q : p.points) grow(q);
  for (const auto& t : p.removed)
    for (const Point2& q : t) grow(q);
  if (!(b.max_x >= b.min_x)) return Box{};
  if (b.max_x == b.min_x) {
    b.min_x -= 0.5;
    b.max_x += 0.5;
  }
  if (b.max_y == b.min_y) {
    b.min_y -= 0.5;
    b.max_y += 0.5;
  }
  return b;
}

}  // namespace

namespace {

void checkPanels(const std::vector<SvgPanel>& panels) {
  for (const SvgPanel& p : panels) {
    if (!p.triangle_error.empty() && p.triangle_error.size() != p.triangles.size()) {
      throw std::invalid_argument("olsa: triangle_error must have one value per triangle");
    }
    for (const auto& t : p.triangles) {
      for (const std::int32_t v : t) {
        if (v < 0 || static_cast<std::size_t>(v) >= p.sites.size()) {
          throw std::invalid_argument("olsa: triangle vertex index out of range");
        }
      }
    }
  }
}

// The page: a grid of square panels, each with a title line, and the colour bar on the right.
struct PanelGrid {
  std::size_t columns = 1, rows = 1;
  double size = 720.0, margin = 16.0, panel_title = 22.0, header = 10.0, bar_width = 180.0;
  double cell_w = 0.0, cell_h = 0.0, width = 0.0, height = 0.0;
};

PanelGrid panelGrid(std::size_t panel_count, const SvgOptions& options) {
  PanelGrid g;
  const std::size_t n = std::max<std::size_t>(panel_count, 1);
  g.columns = options.columns > 0 ? static_cast<std::size_t>(options.columns)
                                  : static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  g.rows = (n + g.columns - 1) / g.columns;
  g.size = options.panel_size > 50.0 ? options.panel_size : 720.0;
  g.header = options.title.empty() ? 10.0 : 36.0;
  g.cell_w = g.size + 2 * g.margin;
  g.cell_h = g.size + 2 * g.margin + g.panel_title;
  g.width = static_cast<double>(g.columns) * g.cell_w + g.bar_width;
  g.height = std::max(g.header + static_cast<double>(g.rows) * g.cell_h, g.header + (options.surface_legend ? 480.0 : 360.0));
  return g;
}

std::string triangleFill(double e, const Scale& scale) {
  if (!std::isfinite(e) || scale.empty) return kNoPointsColour;
  if (scale.log && e <= 0.0) return viridis(0.0);
  return viridis(scale.toUnit(e));
}

// Panel k: its title, the triangles filled by error, the points, the vertices.
void drawPanel(std::string& out, const SvgPanel& p, std::size_t k, const PanelGrid& g, const Scale& scale,
               const SvgOptions& options) {
  const double size = g.size, margin = g.margin, panel_title = g.panel_title;
  const double ox = static_cast<double>(k % g.columns) * g.cell_w + margin;
  const double oy = g.header + static_cast<double>(k / g.columns) * g.cell_h;
  const Box b = boundsOf(p);
  const double extent = std::max(b.max_x - b.min_x, b.max_y - b.min_y);
  const double s = size / extent;
  const double px0 = ox + (size - (b.max_x - b.min_x) * s) / 2;
  const double py0 = oy + panel_title + margin + (size - (b.max_y - b.min_y) * s) / 2;
  auto X = [&](const Point2& q) { return px0 + (q.x - b.min_x) * s; };
  auto Y = [&](const Point2& q) { return py0 + (b.max_y - q.y) * s; };  // t up

  put(out, "<g class=\"panel\" id=\"panel%zu\">\n", k);
  if (!p.title.empty()) {
    put(out, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"14\">", ox, oy + panel_title - 4);
    out += escape(p.title) + "</text>\n";
  }
  // Removed triangles (not output): hatched, grey outlines, under the others.
  if (!p.removed.empty()) {
    out += "<g class=\"removed\" fill=\"url(#removed-hatch)\" stroke=\"#8c8c8c\" stroke-width=\"0.4\" "
           "stroke-linejoin=\"round\">\n";
    for (const auto& r : p.removed)
      put(out, "<polygon class=\"removed\" points=\"%.2f,%.2f %.2f,%.2f %.2f,%.2f\"/>\n", X(r[0]), Y(r[0]), X(r[1]), Y(r[1]),
          X(r[2]), Y(r[2]));
    out += "</g>\n";
  }
  // Triangles, filled by error, thin dark edges.
  out += "<g class=\"triangles\" stroke=\"#202020\" stroke-width=\"0.4\" stroke-linejoin=\"round\">\n";
  for (std::size_t t = 0; t < p.triangles.size(); ++t) {
    const std::string fill = triangleFill(p.triangle_error.empty() ? kNaN : p.triangle_error[t], scale);
    const Point2& a = p.sites[static_cast<std::size_t>(p.triangles[t][0])];
    const Point2& c = p.sites[static_cast<std::size_t>(p.triangles[t][1])];
    const Point2& d = p.sites[static_cast<std::size_t>(p.triangles[t][2])];
    put(out, "<polygon points=\"%.2f,%.2f %.2f,%.2f %.2f,%.2f\" fill=\"%s\"/>\n", X(a), Y(a), X(c), Y(c), X(d), Y(d),
        fill.c_str());
  }
  out += "</g>\n";
  // Points: one path of zero-length round-capped strokes (a few bytes per dot).
  if (!p.points.empty()) {
    const std::size_t limit = std::max<std::size_t>(options.max_points, 1);
    const std::size_t stride = (p.points.size() + limit - 1) / limit;
    out += "<path class=\"points\" fill=\"none\" stroke=\"#ff3030\" stroke-opacity=\"0.8\" stroke-width=\"1.6\" "
           "stroke-linecap=\"round\" d=\"";
    for (std::size_t i = 0; i < p.points.size(); i += stride) {
      const Point2& q = p.points[i];
      if (!std::isfinite(q.x) || !std::isfinite(q.y)) continue;
      put(out, "M%.1f %.1fh0", X(q), Y(q));
    }
    out += "\"/>\n";
  }
  // Vertices on top, so they show where points are dense.
  out += "<path class=\"vertices\" fill=\"none\" stroke=\"black\" stroke-width=\"3\" stroke-linecap=\"round\" d=\"";
  for (const Point2& q : p.sites) put(out, "M%.1f %.1fh0", X(q), Y(q));
  out += "\"/>\n</g>\n";
}

// Colour bar on the right, spanning the scale, and the swatch of triangles without points.
void drawColourBar(std::string& out, const PanelGrid& g, const Scale& scale, const SvgOptions& options) {
  const double bx = static_cast<double>(g.columns) * g.cell_w + 10.0, by = g.header + 40.0, bh = 280.0, bw = 20.0;
  out += "<g class=\"colorbar\">\n<defs><linearGradient id=\"viridis\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">\n";
  for (int i = 0; i <= 20; ++i) {
    const double u = i / 20.0;
    put(out, "<stop offset=\"%.2f\" stop-color=\"%s\"/>\n", u, viridis(u).c_str());
  }
  out += "</linearGradient></defs>\n";
  put(out, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"12\">", bx, by - 22);
  out += escape(options.error_label) + "</text>\n";
  put(out, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\">(%s scale)</text>\n", bx, by - 8,
      options.log_scale ? "log" : "linear");
  put(out, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"url(#viridis)\" stroke=\"black\" "
           "stroke-width=\"0.5\"/>\n",
      bx, by, bw, bh);
  auto tick = [&](double u, const std::string& text) {
    const double y = by + bh * (1.0 - u);
    put(out, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\"/>\n", bx + bw, y, bx + bw + 5, y);
    put(out, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\">", bx + bw + 8, y + 4);
    out += text + "</text>\n";
  };
  if (scale.empty) {
    tick(0.5, "no data");
  } else if (!(scale.hi > scale.lo)) {
    tick(0.5, escape(label(scale.log ? std::pow(10.0, scale.lo) : scale.lo)));
  } else if (scale.log) {
    tick(0.0, (scale.clamped ? "&#8804; " : "") + escape(label(std::pow(10.0, scale.lo))));
    tick(1.0, escape(label(std::pow(10.0, scale.hi))));
    for (int d = static_cast<int>(std::ceil(scale.lo)); d <= static_cast<int>(std::floor(scale.hi)); ++d) {
      const double u = (d - scale.lo) / (scale.hi - scale.lo);
      if (u > 0.06 && u < 0.94) tick(u, decadeLabel(d));
    }
  } else {
    for (int i = 0; i <= 4; ++i) tick(i / 4.0, escape(label(scale.lo + (scale.hi - scale.lo) * i / 4.0)));
  }
  put(out, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"12\" fill=\"%s\" stroke=\"black\" stroke-width=\"0.5\"/>\n",
      bx, by + bh + 16, bw, kNoPointsColour);
  put(out, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\">no points</text>\n", bx + bw + 8, by + bh + 26);
  out += "</g>\n";
}

double triangleArea(const Point2& a, const Point2& b, const Point2& c) {
  return 0.5 * std::fabs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

// The hatch of removed triangles: light grey diagonal lines on a near-white ground.
void defineRemovedHatch(std::string& out) {
  out += "<defs><pattern id=\"removed-hatch\" width=\"6\" height=\"6\" patternUnits=\"userSpaceOnUse\" "
         "patternTransform=\"rotate(45)\"><rect width=\"6\" height=\"6\" fill=\"#f7f7f7\"/>"
         "<line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"6\" stroke=\"#bdbdbd\" stroke-width=\"1.5\"/></pattern></defs>\n";
}

// Under the colour bar: a swatch, the count and the area share of the kept and of the removed
// triangles over all panels.
void drawSurfaceLegend(std::string& out, const PanelGrid& g, const std::vector<SvgPanel>& panels) {
  std::size_t kept = 0, removed = 0;
  double kept_area = 0.0, removed_area = 0.0;
  for (const SvgPanel& p : panels) {
    kept += p.triangles.size();
    removed += p.removed.size();
    for (const auto& t : p.triangles)
      kept_area += triangleArea(p.sites[static_cast<std::size_t>(t[0])], p.sites[static_cast<std::size_t>(t[1])],
                                p.sites[static_cast<std::size_t>(t[2])]);
    for (const auto& t : p.removed) removed_area += triangleArea(t[0], t[1], t[2]);
  }
  const double total = kept_area + removed_area;
  const double share = total > 0.0 ? 100.0 / total : 0.0;
  const double bx = static_cast<double>(g.columns) * g.cell_w + 10.0, by = g.header + 40.0 + 280.0 + 56.0, bw = 20.0;
  out += "<g class=\"surface-legend\">\n";
  put(out, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"12\">data domain triangles</text>\n", bx, by);
  put(out, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"12\" fill=\"url(#viridis)\" stroke=\"black\" "
           "stroke-width=\"0.5\"/>\n", bx, by + 12, bw);
  put(out, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\">kept (output): %zu</text>\n", bx + bw + 8, by + 22, kept);
  put(out, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\">area %.3g (%.1f %%)</text>\n", bx + bw + 8, by + 36, kept_area,
      kept_area * share);
  put(out, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"12\" fill=\"url(#removed-hatch)\" stroke=\"#8c8c8c\" "
           "stroke-width=\"0.5\"/>\n", bx, by + 50, bw);
  put(out, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\">removed: %zu</text>\n", bx + bw + 8, by + 60, removed);
  put(out, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\">area %.3g (%.1f %%)</text>\n", bx + bw + 8, by + 74, removed_area,
      removed_area * share);
  out += "</g>\n";
}

}  // namespace

std::string triangulationSvg(const std::vector<SvgPanel>& panels, const SvgOptions& options) {
  checkPanels(panels);
  const Scale scale = makeScale(panels, options.log_scale);
  const PanelGrid grid = panelGrid(panels.size(), options);
  std::string out;
  out.reserve(1 << 20);
  openSvg(out, grid.width, grid.height);
  if (!options.title.empty()) {
    put(out, "<text class=\"title\" x=\"%.1f\" y=\"24\" font-size=\"16\" font-weight=\"bold\">", grid.margin);
    out += escape(options.title) + "</text>\n";
  }
  const bool hatch = options.surface_legend ||
                     std::any_of(panels.begin(), panels.end(), [](const SvgPanel& p) { return !p.removed.empty(); });
  if (hatch) defineRemovedHatch(out);
  for (std::size_t k = 0; k < panels.size(); ++k) drawPanel(out, panels[k], k, grid, scale, options);
  drawColourBar(out, grid, scale, options);
  if (options.surface_legend) drawSurfaceLegend(out, grid, panels);
  out += "</svg>\n";
  return out;
}

bool writeTriangulationSvg(const std::string& path, const std::vector<SvgPanel>& panels, const SvgOptions& options,
                           std::string* error) {
  std::string data;
  try {
    data = triangulationSvg(panels, options);
  } catch (const std::exception& e) {
    if (error) *error = path + ": " + e.what();
    return false;
  }
  return writeFileAtomically(path, data, error);
}

// --- Error plot ----------------------------------------------------------------------------------------

namespace {

// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `target` ticks over `span`.
double niceStep(double span, int target) {
  if (!(span > 0.0)) return 1.0;
  const double raw = span / target;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

const char* kSeriesColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

}  // namespace

namespace {

// The plot area (left, top, pw x ph inside a width x height page), a log y axis over decades
// d0..d1 and a linear x axis over indices 0..xmax.
struct PlotFrame {
  double width = 720.0, height = 480.0, left = 80.0, top = 20.0, pw = 0.0, ph = 0.0;
  int d0 = 0, d1 = 1;
  double xmax = 1.0;
  double X(double i) const { return left + i / xmax * pw; }
  double Y(double v) const { return top + (static_cast<double>(d1) - std::log10(v)) / static_cast<double>(d1 - d0) * ph; }
};

// The values to draw per series: (index, value > 0), relative to the first value if asked.
// Sets the frame's decades and index range, and `empty` when there is nothing to draw.
std::vector<std::vector<std::pair<double, double>>> collectCurves(const std::vector<PlotSeries>& series,
                                                                  const PlotOptions& options, PlotFrame& f,
                                                                  bool& empty) {
  std::vector<std::vector<std::pair<double, double>>> curves;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::size_t max_index = 1;
  for (const PlotSeries& s : series) {
    curves.emplace_back();
    const double base = options.relative && !s.values.empty() ? s.values.front() : 1.0;
    for (std::size_t i = 0; i < s.values.size(); ++i) {
      const double v = s.values[i] / base;
      if (!std::isfinite(v) || !(v > 0.0)) continue;
      curves.back().emplace_back(static_cast<double>(i), v);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      max_index = std::max(max_index, i);
    }
  }
  empty = !(hi >= lo);
  if (!empty) {
    f.d0 = static_cast<int>(std::floor(std::log10(lo)));
    f.d1 = static_cast<int>(std::ceil(std::log10(hi)));
    if (f.d1 <= f.d0) f.d1 = f.d0 + 1;  // at least one decade
  }
  f.xmax = static_cast<double>(max_index);
  return curves;
}

// Decade grid lines and labels, minor ticks at 2..9.
void drawYAxis(std::string& out, const PlotFrame& f) {
  const double left = f.left;
  out += "<g class=\"yaxis\">\n";
  for (int d = f.d0; d <= f.d1; ++d) {
    const double y = f.Y(std::pow(10.0, d));
    put(out, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#d0d0d0\"/>\n", left, y, left + f.pw, y);
    put(out, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\"/>\n", left - 6, y, left, y);
    put(out, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">", left - 9, y + 5);
    out += decadeLabel(d) + "</text>\n";
    if (d < f.d1) {
      for (int m = 2; m <= 9; ++m) {
        const double ym = f.Y(m * std::pow(10.0, d));
        put(out, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\"/>\n", left - 3, ym, left, ym);
        if (f.d1 - f.d0 <= 2 && (m == 2 || m == 5)) {  // few decades: label 2 and 5 as well
          put(out, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\" font-size=\"11\">", left - 9, ym + 4);
          out += escape(label(m * std::pow(10.0, d))) + "</text>\n";
        }
      }
    }
  }
  out += "</g>\n";
}

// Index ticks, the frame around the plot area and the two axis labels.
void drawXAxisAndFrame(std::string& out, const PlotFrame& f, const PlotOptions& options) {
  const double left = f.left, top = f.top, pw = f.pw, ph = f.ph;
  out += "<g class=\"xaxis\">\n";
  const double step = std::max(1.0, niceStep(f.xmax, 8));
  for (double i = 0.0; i <= f.xmax + 1e-9; i += step) {
    const double x = f.X(i);
    put(out, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\"/>\n", x, top + ph, x, top + ph + 6);
    put(out, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">", x, top + ph + 20);
    out += escape(label(i)) + "</text>\n";
  }
  out += "</g>\n";
  put(out, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" stroke=\"black\"/>\n", left, top, pw,
      ph);
  put(out, "<text class=\"xlabel\" x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">", left + pw / 2, f.height - 12);
  out += escape(options.x_label) + "</text>\n";
  put(out, "<text class=\"ylabel\" x=\"0\" y=\"0\" text-anchor=\"middle\" transform=\"translate(18 %.1f) rotate(-90)\">",
      top + ph / 2);
  out += escape(options.y_label) + " (log scale)</text>\n";
}

// Series k: its polyline, dots when there are few values, and its legend entry.
void drawSeries(std::string& out, const PlotFrame& f, const std::vector<std::pair<double, double>>& curve,
                const std::vector<PlotSeries>& series, std::size_t k) {
  const char* colour = kSeriesColours[k % (sizeof kSeriesColours / sizeof kSeriesColours[0])];
  if (curve.empty()) return;
  put(out, "<polyline class=\"series\" fill=\"none\" stroke=\"%s\" stroke-width=\"2\" points=\"", colour);
  for (const auto& [i, v] : curve) put(out, "%.2f,%.2f ", f.X(i), f.Y(v));
  out += "\"/>\n";
  if (curve.size() <= 200) {
    put(out, "<g fill=\"%s\">", colour);
    for (const auto& [i, v] : curve) put(out, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"2.5\"/>", f.X(i), f.Y(v));
    out += "</g>\n";
  }
  if (series.size() > 1 || !series[k].label.empty()) {
    const double ly = f.top + 18.0 + 18.0 * static_cast<double>(k);
    put(out, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"2\"/>\n",
        f.left + f.pw - 190, ly - 4, f.left + f.pw - 165, ly - 4, colour);
    put(out, "<text x=\"%.1f\" y=\"%.1f\">", f.left + f.pw - 160, ly);
    out += escape(series[k].label) + "</text>\n";
  }
}

}  // namespace

std::string errorPlotSvg(const std::vector<PlotSeries>& series, const PlotOptions& options) {
  PlotFrame f;
  f.width = options.width > 200.0 ? options.width : 720.0;
  f.height = options.height > 150.0 ? options.height : 480.0;
  const double right = 24.0, bottom = 56.0;
  f.top = options.title.empty() ? 20.0 : 44.0;
  f.pw = f.width - f.left - right;
  f.ph = f.height - f.top - bottom;
  bool empty = true;
  const auto curves = collectCurves(series, options, f, empty);

  std::string out;
  openSvg(out, f.width, f.height);
  if (!options.title.empty()) {
    put(out, "<text class=\"title\" x=\"16\" y=\"26\" font-size=\"14\" font-weight=\"bold\">");
    out += escape(options.title) + "</text>\n";
  }
  drawYAxis(out, f);
  drawXAxisAndFrame(out, f, options);
  if (empty) {
    put(out, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">no positive values to plot</text>\n", f.left + f.pw / 2,
        f.top + f.ph / 2);
  }
  for (std::size_t k = 0; k < curves.size(); ++k) drawSeries(out, f, curves[k], series, k);
  out += "</svg>\n";
  return out;
}

bool writeErrorPlotSvg(const std::string& path, const std::vector<PlotSeries>& series, const PlotOptions& options,
                       std::string* error) {
  return writeFileAtomically(path, errorPlotSvg(series, options), error);
}

}  // namespace olsa::io
