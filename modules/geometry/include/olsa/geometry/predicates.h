#pragma once
// Exact orientation and in-circle predicates on doubles.
//
// Each predicate returns the exact sign of its determinant for every finite input:
//   1. an inline floating-point filter (Shewchuk's static error bound) decides almost every call;
//   2. otherwise an exact evaluation by floating-point expansion arithmetic, used when every
//      intermediate product is known to stay clear of underflow and overflow;
//   3. otherwise an exact evaluation in big-integer arithmetic (coordinates at 1e-300 or 1e+300).
// Grid scans make exact zeros (collinear and cocircular sites) the normal case, so (2) is fast too.
//
// Precondition: every coordinate is finite. NaN or infinite input is a caller error: callers must
// filter such points out; the predicates then return 0 (never a meaningful orientation).
//
// The filter below assumes IEEE binary64 round-to-nearest evaluated as written. It must not be
// compiled with floating-point contraction into FMA (-ffp-contract=fast on an FMA-capable target)
// or with -ffast-math; see predicates.cpp.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace olsa::geometry {

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

inline bool operator==(const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; }
inline bool operator!=(const Point2& a, const Point2& b) { return !(a == b); }
/// A hash of a point's coordinates for unordered containers: equal points (-0 and +0 alike)
/// hash alike.
struct Point2Hash {
  std::size_t operator()(const Point2& p) const {
    const double x = p.x + 0.0, y = p.y + 0.0;  // -0 becomes +0
    std::uint64_t a, b;
    std::memcpy(&a, &x, sizeof a);
    std::memcpy(&b, &y, sizeof b);
    return static_cast<std::size_t>(a * 0x9E3779B97F4A7C15ull ^ (b + 0x632BE59BD9B4E019ull + (a << 6) + (a >> 2)));
  }
};
/// Lexicographic order (x, then y): the order in which duplicates become neighbours.
inline bool lexLess(const Point2& a, const Point2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

namespace detail {
constexpr double kEpsilon = 1.1102230246251565e-16;  // 2^-53, half an ulp of 1
constexpr double kOrientBound = (3.0 + 16.0 * kEpsilon) * kEpsilon;
constexpr double kIncircleBound = (10.0 + 96.0 * kEpsilon) * kEpsilon;
// Below these magnitudes (and, for incircle, above kIncircleMaxLift), underflow in the filter could
// exceed the slack of its error bound (see predicates.cpp for the derivation); such calls go to the
// exact paths. Overflow needs no test: it makes the permanent infinite or NaN, and then neither
// comparison succeeds.
constexpr double kOrientMinPermanent = 0x1p-900;
constexpr double kIncircleMinPermanent = 0x1p-500;
constexpr double kIncircleMaxLift = 0x1p400;

// Exact fallbacks: tier 2 (expansion arithmetic) when it is valid, else tier 3 (big integers).
int orient2dExact(const Point2& a, const Point2& b, const Point2& c);
int incircleExact(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

// The tiers on their own, exposed for tests and benchmarks (the predicates above never need them).
// The expansion tier returns false, leaving `sign` untouched, when some coordinate difference lies
// outside the range where expansion arithmetic is exact (see predicates.cpp); otherwise it stores
// the exact sign. The big-integer tier is exact for all finite input and returns 0 for NaN/Inf.
bool orient2dExpansion(const Point2& a, const Point2& b, const Point2& c, int& sign);
bool incircleExpansion(const Point2& a, const Point2& b, const Point2& c, const Point2& d, int& sign);
int orient2dBigInt(const Point2& a, const Point2& b, const Point2& c);
int incircleBigInt(const Point2& a, const Point2& b, const Point2& c, const Point2& d);
}  // namespace detail

/// Sign of det[[ax-cx, ay-cy], [bx-cx, by-cy]]: +1 when a, b, c turn counter-clockwise,
/// -1 when clockwise, 0 when collinear (or when two of them coincide).
inline int orient2d(const Point2& a, const Point2& b, const Point2& c);

/// The floating-point filter of orient2d alone: +1 or -1 when it can certify the sign, 0 when it
/// cannot (then call orient2d). For hot loops that have a cheaper tie-break of their own.
inline int orient2dFilter(const Point2& a, const Point2& b, const Point2& c) {
  const double left = (a.x - c.x) * (b.y - c.y);
  const double right = (a.y - c.y) * (b.x - c.x);
  const double det = left - right;
  const double permanent = std::fabs(left) + std::fabs(right);
  const double bound = detail::kOrientBound * permanent;
  if (permanent >= detail::kOrientMinPermanent) {  // false for NaN too
    if (det > bound) return 1;
    if (-det > bound) return -1;
  }
  return 0;
}

inline int orient2d(const Point2& a, const Point2& b, const Point2& c) {
  const int filtered = orient2dFilter(a, b, c);
  return filtered != 0 ? filtered : detail::orient2dExact(a, b, c);
}

/// For a, b, c counter-clockwise: +1 when d lies strictly inside their circumcircle, -1 when
/// strictly outside, 0 when the four are cocircular. (The sign flips for clockwise a, b, c.)
inline int incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double adx = a.x - d.x, ady = a.y - d.y;
  const double bdx = b.x - d.x, bdy = b.y - d.y;
  const double cdx = c.x - d.x, cdy = c.y - d.y;
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double alift = adx * adx + ady * ady;
  const double blift = bdx * bdx + bdy * bdy;
  const double clift = cdx * cdx + cdy * cdy;
  const double det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * alift +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * blift +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * clift;
  const double bound = detail::kIncircleBound * permanent;
  if (permanent >= detail::kIncircleMinPermanent && alift <= detail::kIncircleMaxLift &&
      blift <= detail::kIncircleMaxLift && clift <= detail::kIncircleMaxLift) {
    if (det > bound) return 1;
    if (-det > bound) return -1;
  }
  return detail::incircleExact(a, b, c, d);
}

/// orient2d(a, b, p)'s filter for many points p inside one known box: the line's differences and
/// the error bound are computed once for the whole box (a semi-static filter), so a query costs
/// two subtractions, two products and a comparison. side() is +1 or -1 when it can certify the
/// sign, 0 when it cannot (then call orient2d or a tie-break). Valid only for p inside the box.
class LineSideFilter {
 public:
  LineSideFilter() = default;
  /// `lo`, `hi`: corners of a box holding a, b and every point that will be asked.
  LineSideFilter(const Point2& a, const Point2& b, const Point2& lo, const Point2& hi)
      : ax_(a.x), ay_(a.y), dx_(b.x - a.x), dy_(b.y - a.y) {
    // With q = p - a rounded and d = b - a rounded, dx qy - dy qx carries at most three roundings
    // per product and one for the difference: |error| <= (3u + O(u^2)) (|dx| |qy| + |dy| |qx|),
    // and |qx| <= wx, |qy| <= wy over the box (the 4u below leaves room for the roundings of wx,
    // wy and the bound itself). Near underflow the relative model fails, and near overflow a
    // product could: never decide there.
    const double wx = std::fmax(std::fabs(hi.x - a.x), std::fabs(lo.x - a.x));
    const double wy = std::fmax(std::fabs(hi.y - a.y), std::fabs(lo.y - a.y));
    const double permanent = std::fabs(dx_) * wy + std::fabs(dy_) * wx;
    const bool in_range = permanent >= detail::kOrientMinPermanent && permanent <= 0x1p1000;  // false for NaN
    bound_ = in_range ? 4.0 * detail::kEpsilon * permanent : HUGE_VAL;
  }
  int side(const Point2& p) const {
    const double det = dx_ * (p.y - ay_) - dy_ * (p.x - ax_);
    return (det > bound_) - (det < -bound_);
  }

 private:
  double ax_ = 0.0, ay_ = 0.0, dx_ = 0.0, dy_ = 0.0, bound_ = HUGE_VAL;
};

}  // namespace olsa::geometry
