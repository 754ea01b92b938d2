#pragma once
// The vertices along one tile border, decided once for both neighbouring tiles.
//
// A survey is meshed tile by tile; two tiles meet without cracks only if they share their border
// vertices. Those are fitted here, from the data points in a thin strip around the border line
// (of both tiles), as a 1D optimal polyline: heights over the position u along the line, from
// one tile corner to the other (the corners' heights are decided elsewhere and kept exactly).

#include <cstdint>
#include <vector>

namespace olsa::tiling {

/// A data point seen from the border: its position along the border line and its height.
struct BorderSample {
  double u = 0.0;
  double h = 0.0;
};

/// A polyline over the border: knots strictly increasing in u, the ends at the tile corners.
struct BorderPolyline {
  std::vector<double> u;  ///< knot positions, strictly increasing; front/back: the given ends
  std::vector<double> h;  ///< knot heights; front/back: the given end heights
  double error = 0.0;     ///< polylineError(*this, samples) of the samples it was fitted to
};

/// Fits the polyline from (u0, h0) to (u1, h1), with up to `interior_knots` knots between the
/// ends, to the samples with u in [u0, u1] (others are ignored): it approximately minimizes the
/// sum of squared vertical residuals (greedy knot insertion with local moves).
///
/// Knots sit at distinct sample positions strictly inside (u0, u1), neighbours (ends included)
/// at least `min_gap` apart (u_right - u_left >= min_gap); there are min(interior_knots, M), M
/// the most the gap rule admits. Their heights exactly minimize the residuals plus
/// height_prior * sum_k (H_k - d_k)^2, d_k the mean height of the samples at knot k. The error is
/// never above the straight segment's (should the fit be, its knots go onto the segment, or the
/// bare segment is returned). Deterministic, independent of the samples' order; with
/// height_prior == 0 more knots never give a larger error while the gap rule leaves room.
/// Throws std::invalid_argument ("olsa: ...") on non-finite input, u0 >= u1, interior_knots < 0,
/// min_gap < 0 or height_prior < 0.
BorderPolyline fitBorderPolyline(const std::vector<BorderSample>& samples, double u0, double h0, double u1,
                                 double h1, std::int32_t interior_knots, double min_gap, double height_prior);

/// The polyline's height at u (linear between knots; clamped to the end heights outside).
double evaluatePolyline(const BorderPolyline& polyline, double u);

/// Sum over the samples with u in [u.front(), u.back()] of (h - evaluatePolyline(u))^2, in the
/// samples' order.
double polylineError(const BorderPolyline& polyline, const std::vector<BorderSample>& samples);

}  // namespace olsa::tiling
