// Tests of the exact predicates against an exact rational reference (Boost.Multiprecision).

#include "olsa/geometry/predicates.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <boost/multiprecision/cpp_int.hpp>

namespace {

using boost::multiprecision::cpp_int;
using boost::multiprecision::cpp_rational;
using olsa::geometry::incircle;
using olsa::geometry::orient2d;
using olsa::geometry::Point2;
namespace detail = olsa::geometry::detail;

// ---- exact reference -----------------------------------------------------------------------
//
// Each double is an exact rational m 2^k (frexp: v = f 2^e, f in [0.5, 1), m = f 2^53 integral).
// The fast reference puts all coordinates of one call over their common denominator 2^kmin and
// evaluates the determinant on the numerators (cpp_int); the sign is unchanged by the common
// positive factor. The rational reference (cpp_rational) checks it on a sample.

struct Dyadic {
  std::int64_t mantissa;
  int exponent;
};

Dyadic split(double v) {
  EXPECT_TRUE(std::isfinite(v));
  int e = 0;
  const double f = std::frexp(v, &e);
  return {static_cast<std::int64_t>(std::ldexp(f, 53)), e - 53};
}

cpp_rational toRational(double v) {
  const Dyadic d = split(v);
  const cpp_int m = d.mantissa;
  if (d.exponent >= 0) return cpp_rational(m << d.exponent);
  return cpp_rational(m, cpp_int(1) << -d.exponent);
}

template <std::size_t N>
std::array<cpp_int, N> overCommonDenominator(const std::array<double, N>& values) {
  std::array<Dyadic, N> d{};
  int minExponent = std::numeric_limits<int>::max();
  for (std::size_t i = 0; i < N; ++i) {
    d[i] = split(values[i]);
    if (d[i].mantissa != 0) minExponent = std::min(minExponent, d[i].exponent);
  }
  std::array<cpp_int, N> out;
  for (std::size_t i = 0; i < N; ++i) {
    out[i] = d[i].mantissa;
    if (d[i].mantissa != 0) out[i] <<= (d[i].exponent - minExponent);
  }
  return out;
}

template <class T>
int signOf(const T& r) {
  return (r > 0) - (r < 0);
}

template <class T>
int orientDeterminantSign(const T& ax, const T& ay, const T& bx, const T& by, const T& cx, const T& cy) {
  return signOf(T((ax - cx) * (by - cy) - (ay - cy) * (bx - cx)));
}

template <class T>
int incircleDeterminantSign(const T& ax, const T& ay, const T& bx, const T& by, const T& cx,
                            const T& cy, const T& dx, const T& dy) {
  const T adx = ax - dx, ady = ay - dy, bdx = bx - dx, bdy = by - dy, cdx = cx - dx, cdy = cy - dy;
  const T alift = adx * adx + ady * ady, blift = bdx * bdx + bdy * bdy, clift = cdx * cdx + cdy * cdy;
  return signOf(T(alift * (bdx * cdy - cdx * bdy) + blift * (cdx * ady - adx * cdy) +
                  clift * (adx * bdy - bdx * ady)));
}

int orientReference(const Point2& a, const Point2& b, const Point2& c) {
  const auto v = overCommonDenominator(std::array<double, 6>{a.x, a.y, b.x, b.y, c.x, c.y});
  return orientDeterminantSign(v[0], v[1], v[2], v[3], v[4], v[5]);
}

int incircleReference(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const auto v = overCommonDenominator(std::array<double, 8>{a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y});
  return incircleDeterminantSign(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]);
}

int orientRationalReference(const Point2& a, const Point2& b, const Point2& c) {
  return orientDeterminantSign(toRational(a.x), toRational(a.y), toRational(b.x), toRational(b.y),
                               toRational(c.x), toRational(c.y));
}

int incircleRationalReference(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  return incircleDeterminantSign(toRational(a.x), toRational(a.y), toRational(b.x), toRational(b.y),
                                 toRational(c.x), toRational(c.y), toRational(d.x), toRational(d.y));
}

// Integer reference for small grids (|coordinates| < 2^10: every term fits in int64).
int orientInteger(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by, std::int64_t cx,
                  std::int64_t cy) {
  const std::int64_t det = (ax - cx) * (by - cy) - (ay - cy) * (bx - cx);
  return (det > 0) - (det < 0);
}

int incircleInteger(const std::array<std::int64_t, 8>& v) {
  const std::int64_t adx = v[0] - v[6], ady = v[1] - v[7], bdx = v[2] - v[6], bdy = v[3] - v[7],
                     cdx = v[4] - v[6], cdy = v[5] - v[7];
  const std::int64_t det = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
                           (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                           (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
  return (det > 0) - (det < 0);
}

std::string describe(std::initializer_list<Point2> points) {
  std::string s;
  char buffer[80];
  for (const Point2& p : points) {
    std::snprintf(buffer, sizeof buffer, "(%a, %a) ", p.x, p.y);
    s += buffer;
  }
  return s;
}

// Checks the public predicate and both tiers (where the expansion tier applies) against the
// reference. Returns the reference sign.
int checkOrient(const Point2& a, const Point2& b, const Point2& c) {
  const int expected = orientReference(a, b, c);
  EXPECT_EQ(orient2d(a, b, c), expected) << describe({a, b, c});
  EXPECT_EQ(detail::orient2dBigInt(a, b, c), expected) << describe({a, b, c});
  int sign = 7;
  if (detail::orient2dExpansion(a, b, c, sign)) {
    EXPECT_EQ(sign, expected) << describe({a, b, c});
  }
  return expected;
}

int checkIncircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const int expected = incircleReference(a, b, c, d);
  EXPECT_EQ(incircle(a, b, c, d), expected) << describe({a, b, c, d});
  EXPECT_EQ(detail::incircleBigInt(a, b, c, d), expected) << describe({a, b, c, d});
  int sign = 7;
  if (detail::incircleExpansion(a, b, c, d, sign)) {
    EXPECT_EQ(sign, expected) << describe({a, b, c, d});
  }
  return expected;
}

bool expansionHandlesOrient(const Point2& a, const Point2& b, const Point2& c) {
  int sign = 0;
  return detail::orient2dExpansion(a, b, c, sign);
}

bool expansionHandlesIncircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  int sign = 0;
  return detail::incircleExpansion(a, b, c, d, sign);
}

// ---- generators ----------------------------------------------------------------------------

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine_); }
  Point2 point(double scale) { return {scale * uniform(-1.0, 1.0), scale * uniform(-1.0, 1.0)}; }
  // A double with a random sign, 53 random mantissa bits and a binary exponent in [lo, hi].
  double withExponent(int lo, int hi) {
    const double m = std::ldexp(static_cast<double>(engine_() >> 11) + 0x1p53, -53);  // [1/2, 1)
    const double v = std::ldexp(m, integer(lo, hi));
    return (engine_() & 1u) != 0 ? -v : v;
  }
  // Any finite double, subnormals included, spread over all binades.
  double anyFinite() {
    for (;;) {
      std::uint64_t bits = engine_();
      double v = 0.0;
      std::memcpy(&v, &bits, sizeof v);
      if (std::isfinite(v)) return v;
    }
  }
  // Moves v by k ulps (k may be negative).
  static double nudge(double v, int k) {
    const double toward = k > 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
    for (int i = 0; i < std::abs(k); ++i) v = std::nextafter(v, toward);
    return v;
  }
  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
};

// A point near the segment ab, computed in floating point and moved by a few ulps.
Point2 nearlyOnLine(Random& rng, const Point2& a, const Point2& b) {
  const double t = rng.uniform(-0.5, 1.5);
  Point2 c{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
  c.x = Random::nudge(c.x, rng.integer(-2, 2));
  c.y = Random::nudge(c.y, rng.integer(-2, 2));
  return c;
}

// Four points near a circle of radius ~scale, computed in floating point and moved a few ulps.
std::array<Point2, 4> nearlyCocircular(Random& rng, double scale) {
  const Point2 center = rng.point(scale);
  const double radius = scale * rng.uniform(0.1, 1.0);
  std::array<Point2, 4> p;
  for (Point2& q : p) {
    const double angle = rng.uniform(0.0, 6.283185307179586);
    q = {center.x + radius * std::cos(angle), center.y + radius * std::sin(angle)};
    q.x = Random::nudge(q.x, rng.integer(-1, 1));
    q.y = Random::nudge(q.y, rng.integer(-1, 1));
  }
  return p;
}

// Integer points on the circle x^2 + y^2 = r^2.
std::vector<std::array<int, 2>> latticeCircle(int r) {
  std::vector<std::array<int, 2>> points;
  for (int x = -r; x <= r; ++x) {
    for (int y = -r; y <= r; ++y) {
      if (x * x + y * y == r * r) points.push_back({x, y});
    }
  }
  return points;
}

// Maps integer lattice points exactly: p -> offset + scale * p (scale a power of two, or a
// translation where every sum is exact).
Point2 place(const std::array<int, 2>& p, double scale, const Point2& offset) {
  return {offset.x + scale * p[0], offset.y + scale * p[1]};
}

// ---- random inputs -------------------------------------------------------------------------

TEST(Predicates, Orient2dMatchesReferenceOnRandomDoubles) {
  Random rng(1);
  for (int i = 0; i < 20000; ++i) checkOrient(rng.point(1.0), rng.point(1.0), rng.point(1.0));
  for (int i = 0; i < 20000; ++i) {
    const Point2 a = rng.point(1e3), b = rng.point(1e3);
    checkOrient(a, b, nearlyOnLine(rng, a, b));
  }
}

TEST(Predicates, IncircleMatchesReferenceOnRandomDoubles) {
  Random rng(2);
  for (int i = 0; i < 5000; ++i) {
    checkIncircle(rng.point(1.0), rng.point(1.0), rng.point(1.0), rng.point(1.0));
  }
  for (int i = 0; i < 10000; ++i) {
    const auto p = nearlyCocircular(rng, 1e3);
    checkIncircle(p[0], p[1], p[2], p[3]);
  }
}

TEST(Predicates, Orient2dMatchesReferenceOnRandomExponents) {
  Random rng(3);
  for (int i = 0; i < 10000; ++i) {
    const int lo = rng.integer(-1074, 1023), hi = std::min(1023, lo + rng.integer(0, 120));
    auto v = [&] { return rng.withExponent(lo, hi); };
    const Point2 a{v(), v()}, b{v(), v()};
    checkOrient(a, b, Point2{v(), v()});
    const Point2 c = nearlyOnLine(rng, a, b);
    if (std::isfinite(c.x) && std::isfinite(c.y)) checkOrient(a, b, c);
  }
}

TEST(Predicates, IncircleMatchesReferenceOnRandomExponents) {
  Random rng(4);
  for (int i = 0; i < 4000; ++i) {
    const int lo = rng.integer(-1074, 1023), hi = std::min(1023, lo + rng.integer(0, 120));
    auto v = [&] { return rng.withExponent(lo, hi); };
    checkIncircle({v(), v()}, {v(), v()}, {v(), v()}, {v(), v()});
  }
}

// ---- integer grids -------------------------------------------------------------------------

TEST(Predicates, Orient2dIsExactOnIntegerGridTriples) {
  constexpr int n = 6;
  int zeros = 0;
  for (int i = 0; i < n * n; ++i) {
    for (int j = 0; j < n * n; ++j) {
      for (int k = 0; k < n * n; ++k) {
        const Point2 a{double(i % n), double(i / n)}, b{double(j % n), double(j / n)},
            c{double(k % n), double(k / n)};
        const int expected = orientInteger(i % n, i / n, j % n, j / n, k % n, k / n);
        ASSERT_EQ(orient2d(a, b, c), expected) << describe({a, b, c});
        ASSERT_EQ(detail::orient2dBigInt(a, b, c), expected) << describe({a, b, c});
        int sign = 7;
        ASSERT_TRUE(detail::orient2dExpansion(a, b, c, sign)) << "grid must stay in tier 2";
        ASSERT_EQ(sign, expected);
        zeros += expected == 0;
      }
    }
  }
  EXPECT_GT(zeros, 1000);  // collinear triples and duplicates included
}

TEST(Predicates, IncircleIsExactOnIntegerGridQuadruples) {
  constexpr int n = 4;
  constexpr int m = n * n;
  int zeros = 0;
  for (int q = 0; q < m * m * m * m; ++q) {
    const int id[4] = {q % m, (q / m) % m, (q / (m * m)) % m, q / (m * m * m)};
    std::array<std::int64_t, 8> v{};
    Point2 p[4];
    for (int t = 0; t < 4; ++t) {
      v[2 * t] = id[t] % n;
      v[2 * t + 1] = id[t] / n;
      p[t] = {double(v[2 * t]), double(v[2 * t + 1])};
    }
    const int expected = incircleInteger(v);
    ASSERT_EQ(incircle(p[0], p[1], p[2], p[3]), expected) << describe({p[0], p[1], p[2], p[3]});
    int sign = 7;
    ASSERT_TRUE(detail::incircleExpansion(p[0], p[1], p[2], p[3], sign)) << "grid must stay in tier 2";
    ASSERT_EQ(sign, expected);
    if (q % 16 == 0) {
      ASSERT_EQ(detail::incircleBigInt(p[0], p[1], p[2], p[3]), expected);
    }
    zeros += expected == 0;
  }
  EXPECT_GT(zeros, 10000);  // cocircular quadruples (rectangles, ...) and duplicates included
}

TEST(Predicates, IncircleIsZeroOnCocircularLatticePoints) {
  // Circles with many lattice points (Pythagorean triples), translated and scaled exactly.
  const Point2 offsets[] = {{0, 0}, {7, -3}, {5e6, 5e6}, {-5e5, 5e6}, {1e15, -1e15}};
  const double scales[] = {1.0, 0x1p-10, 0x1p-1000, 0x1p-1068, 0x1p900};
  Random rng(5);
  int checked = 0;
  for (const int r : {5, 25, 65}) {
    const auto circle = latticeCircle(r);
    ASSERT_GE(circle.size(), 12u);
    for (const Point2& offset : offsets) {
      for (const double scale : scales) {
        const bool translated = offset.x != 0 || offset.y != 0;
        if (translated && scale != 1.0 && scale != 0x1p-10) continue;  // keep sums exact
        if (offset.x == 1e15 && scale != 1.0) continue;
        for (int t = 0; t < 1500; ++t) {
          const std::size_t n = circle.size();
          const std::size_t i = std::size_t(rng.integer(0, int(n) - 1)), j = std::size_t(rng.integer(0, int(n) - 1)),
                            k = std::size_t(rng.integer(0, int(n) - 1)), l = std::size_t(rng.integer(0, int(n) - 1));
          const Point2 a = place(circle[i], scale, offset), b = place(circle[j], scale, offset),
                       c = place(circle[k], scale, offset), d = place(circle[l], scale, offset);
          ASSERT_EQ(incircle(a, b, c, d), 0) << describe({a, b, c, d});
          ASSERT_EQ(detail::incircleBigInt(a, b, c, d), 0) << describe({a, b, c, d});
          int sign = 7;
          if (detail::incircleExpansion(a, b, c, d, sign)) {
            ASSERT_EQ(sign, 0);
          }
          // A lattice point just off the circle is strictly inside or outside.
          const Point2 inside = place({circle[l][0] * 9 / 10, circle[l][1] * 9 / 10}, scale, offset);
          if (t % 10 == 0 && orient2d(a, b, c) != 0) checkIncircle(a, b, c, inside);
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 10000);
}

TEST(Predicates, Orient2dIsZeroOnCollinearLatticePoints) {
  Random rng(6);
  const Point2 offsets[] = {{0, 0}, {5e6, 5e6}, {-5e5, 5e6}};
  for (int t = 0; t < 20000; ++t) {
    const int dx = rng.integer(-7, 7), dy = rng.integer(-7, 7);
    const int x0 = rng.integer(-50, 50), y0 = rng.integer(-50, 50);
    std::array<int, 2> p[3];
    for (auto& q : p) {
      const int s = rng.integer(-20, 20);
      q = {x0 + s * dx, y0 + s * dy};
    }
    for (const Point2& offset : offsets) {
      for (const double scale : {1.0, 0.25, 0x1p-1000, 0x1p-1066, 0x1p1000}) {
        if ((offset.x != 0) && scale < 0.25) continue;
        if ((offset.x != 0) && scale > 1.0) continue;
        const Point2 a = place(p[0], scale, offset), b = place(p[1], scale, offset),
                     c = place(p[2], scale, offset);
        ASSERT_EQ(orient2d(a, b, c), 0) << describe({a, b, c});
        ASSERT_EQ(detail::orient2dBigInt(a, b, c), 0) << describe({a, b, c});
      }
    }
  }
}

TEST(Predicates, PredicatesAreExactOnIntegersOfEverySize) {
  // Integer coordinates of 1 to 52 bits: products, lifts and terms are exact or not depending on
  // the size, which steers the expansion tier through each of its single-component shortcuts.
  Random rng(19);
  for (int i = 0; i < 6000; ++i) {
    const int bits = 1 + i % 52;
    const double range = std::ldexp(1.0, bits);
    auto v = [&] { return std::floor(rng.uniform(-range, range)); };
    const Point2 a{v(), v()}, b{v(), v()}, c{v(), v()}, d{v(), v()};
    checkOrient(a, b, c);
    checkIncircle(a, b, c, d);
    EXPECT_TRUE(expansionHandlesIncircle(a, b, c, d));
    // Degenerate: a rectangle (cocircular) and three points on a line.
    const Point2 r[4] = {{a.x, a.y}, {b.x, a.y}, {b.x, b.y}, {a.x, b.y}};
    EXPECT_EQ(checkIncircle(r[0], r[1], r[2], r[3]), 0);
    const double k = std::floor(rng.uniform(-8, 8));
    const Point2 e{a.x + k * (b.x - a.x), a.y + k * (b.y - a.y)};
    if (bits <= 48) {  // |k (b - a)| < 2^52: e is computed exactly
      EXPECT_EQ(checkOrient(a, b, e), 0);
    } else {
      checkOrient(a, b, e);
    }
  }
}

TEST(Predicates, IncircleIsExactNearCirclesAtUtmOffsets) {
  // Differences are exact (lo part zero) but products are not: the general single-component path.
  Random rng(20);
  for (int i = 0; i < 5000; ++i) {
    auto p = nearlyCocircular(rng, 10.0);
    for (Point2& q : p) q = {q.x + 5e5, q.y + 5e6};
    checkIncircle(p[0], p[1], p[2], p[3]);
    EXPECT_TRUE(expansionHandlesIncircle(p[0], p[1], p[2], p[3]));
  }
}

// ---- extreme scales ------------------------------------------------------------------------

TEST(Predicates, Orient2dNearlyCollinearAtExtremeScales) {
  Random rng(7);
  for (const double scale : {1e-300, 1e-200, 1e-150, 0x1p-450, 1.0, 1e150, 0x1p508, 1e200, 1e300}) {
    int nonzero = 0;
    for (int i = 0; i < 2000; ++i) {
      const Point2 a = rng.point(scale), b = rng.point(scale);
      nonzero += checkOrient(a, b, nearlyOnLine(rng, a, b)) != 0;
    }
    EXPECT_GT(nonzero, 100) << scale;
  }
}

TEST(Predicates, IncircleNearlyCocircularAtExtremeScales) {
  Random rng(8);
  for (const double scale : {1e-300, 1e-150, 0x1p-202, 0x1p-125, 1.0, 0x1p200, 0x1p253, 1e150, 1e300}) {
    for (int i = 0; i < 800; ++i) {
      const auto p = nearlyCocircular(rng, scale);
      checkIncircle(p[0], p[1], p[2], p[3]);
    }
  }
}

TEST(Predicates, PredicatesAreExactOnSubnormals) {
  Random rng(9);
  auto subnormal = [&] {
    const auto n = static_cast<double>(rng.engine()() >> (12 + rng.integer(0, 50)));
    const double v = std::ldexp(n, -1074);
    return (rng.engine()() & 1u) != 0 ? -v : v;
  };
  for (int i = 0; i < 5000; ++i) {
    const Point2 a{subnormal(), subnormal()}, b{subnormal(), subnormal()}, c{subnormal(), subnormal()},
        d{subnormal(), subnormal()};
    checkOrient(a, b, c);
    checkOrient(a, b, nearlyOnLine(rng, a, b));
    checkIncircle(a, b, c, d);
  }
  // The smallest subnormals: an integer grid scaled by 2^-1074.
  const double q = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(orient2d({0, 0}, {q, q}, {2 * q, 2 * q}), 0);
  EXPECT_EQ(orient2d({0, 0}, {q, 0}, {0, q}), 1);
  EXPECT_EQ(orient2d({0, 0}, {0, q}, {q, 0}), -1);
  EXPECT_EQ(incircle({q, 0}, {0, q}, {-q, 0}, {0, -q}), 0);
  EXPECT_EQ(incircle({q, 0}, {0, q}, {-q, 0}, {0, 0}), 1);
  EXPECT_EQ(incircle({q, 0}, {0, q}, {-q, 0}, {2 * q, 2 * q}), -1);
}

TEST(Predicates, PredicatesAreExactOnMixedExtremeMagnitudes) {
  Random rng(10);
  auto mixed = [&]() -> double {
    switch (rng.integer(0, 5)) {
      case 0: return rng.withExponent(990, 1023);      // ~1e300 and up to DBL_MAX
      case 1: return rng.withExponent(-1000, -990);    // ~1e-300
      case 2: return std::ldexp(double(rng.integer(-1000, 1000)), -1074);  // subnormal
      case 3: return 0.0;
      case 4: return rng.withExponent(-2, 2);
      default: return rng.anyFinite();
    }
  };
  for (int i = 0; i < 6000; ++i) {
    const Point2 a{mixed(), mixed()}, b{mixed(), mixed()}, c{mixed(), mixed()}, d{mixed(), mixed()};
    checkOrient(a, b, c);
    checkIncircle(a, b, c, d);
  }
  // 1e300 and 1e-300 in one call: exact degeneracies and one-ulp decisions.
  const double big = 1e300, tiny = 1e-300;
  EXPECT_EQ(orient2d({tiny, tiny}, {big, big}, {-big, -big}), 0);
  EXPECT_EQ(checkOrient({tiny, 0}, {big, big}, {-big, -big}), 1);
  EXPECT_EQ(checkOrient({0, tiny}, {big, big}, {-big, -big}), -1);
  EXPECT_EQ(incircle({big, 0}, {0, big}, {-big, 0}, {0, -big}), 0);
  EXPECT_EQ(checkIncircle({big, 0}, {0, big}, {-big, 0}, {tiny, -tiny}), 1);
  EXPECT_EQ(checkIncircle({big, 0}, {0, big}, {-big, 0}, {0, std::nextafter(-big, -2 * big)}), -1);
  const double max = std::numeric_limits<double>::max();
  EXPECT_EQ(checkOrient({-max, -max}, {max, max}, {std::nextafter(max, 0.0), max}), 1);
  EXPECT_EQ(checkIncircle({max, 0}, {0, max}, {-max, 0}, {0, -max}), 0);
}

// ---- UTM-like coordinates ------------------------------------------------------------------

TEST(Predicates, PredicatesAreExactOnUtmLikeCoordinates) {
  Random rng(11);
  int degenerate = 0;
  for (int i = 0; i < 5000; ++i) {
    // Easting/northing in metres with millimetre-ish binary deltas: all differences exact.
    const double e0 = 5e5 + rng.integer(-100000, 100000) * 0.001, n0 = 5e6 + rng.integer(-100000, 100000) * 0.001;
    const double ux = rng.integer(-64, 64) * 0x1p-6, uy = rng.integer(-64, 64) * 0x1p-6;
    const Point2 a{e0, n0}, b{e0 + ux, n0 + uy}, c{e0 + 2 * ux, n0 + 2 * uy}, c2{e0 - 3 * ux, n0 - 3 * uy};
    degenerate += checkOrient(a, b, c) == 0;
    checkOrient(b, c2, a);
    EXPECT_TRUE(expansionHandlesOrient(a, b, c)) << describe({a, b, c});
    // Centimetre deltas (not binary fractions) around 5e5 / 5e6.
    auto cm = [&](double base) { return base + rng.integer(-50000, 50000) * 0.01; };
    const Point2 p{cm(5e5), cm(5e6)}, q{cm(5e5), cm(5e6)}, r{cm(5e5), cm(5e6)}, s{cm(5e5), cm(5e6)};
    checkOrient(p, q, r);
    checkOrient(p, q, nearlyOnLine(rng, p, q));
    checkIncircle(p, q, r, s);
    EXPECT_TRUE(expansionHandlesIncircle(p, q, r, s)) << describe({p, q, r, s});
  }
  EXPECT_GT(degenerate, 4000);
  // Cocircular: a square, a rectangle and a Pythagorean-circle quadruple at a UTM offset.
  const double e = 512345.25, n = 5123456.5;
  const Point2 square[4] = {{e, n}, {e + 0.01, n}, {e + 0.01, n + 0.01}, {e, n + 0.01}};
  EXPECT_EQ(checkIncircle(square[0], square[1], square[2], square[3]), incircleReference(square[0], square[1], square[2], square[3]));
  const Point2 rect[4] = {{e - 3, n - 4}, {e + 3, n - 4}, {e + 3, n + 4}, {e - 3, n + 4}};
  EXPECT_EQ(checkIncircle(rect[0], rect[1], rect[2], rect[3]), 0);
  EXPECT_TRUE(expansionHandlesIncircle(rect[0], rect[1], rect[2], rect[3]));
  EXPECT_EQ(checkIncircle({e + 5, n}, {e + 3, n + 4}, {e - 4, n + 3}, {e, n - 5}), 0);
  EXPECT_EQ(checkIncircle({e + 5, n}, {e + 3, n + 4}, {e - 4, n + 3}, {e + 0.125, n - 5}), -1);
  EXPECT_EQ(checkIncircle({e + 5, n}, {e + 3, n + 4}, {e - 4, n + 3}, {e, n - 4.875}), 1);
  EXPECT_EQ(checkOrient({e, n}, {e + 1, n + 1}, {e + 1e-6, n + 1e-6}), orientReference({e, n}, {e + 1, n + 1}, {e + 1e-6, n + 1e-6}));
}

// ---- the reference itself -----------------------------------------------------------------

TEST(Predicates, CommonDenominatorReferenceMatchesRationalReference) {
  Random rng(18);
  for (int i = 0; i < 300; ++i) {
    auto v = [&] { return (i % 2 == 0) ? rng.anyFinite() : rng.withExponent(-1074, -1000); };
    const Point2 a{v(), v()}, b{v(), v()}, c{v(), v()}, d{v(), v()};
    ASSERT_EQ(orientReference(a, b, c), orientRationalReference(a, b, c)) << describe({a, b, c});
    ASSERT_EQ(incircleReference(a, b, c, d), incircleRationalReference(a, b, c, d))
        << describe({a, b, c, d});
    const Point2 e = nearlyOnLine(rng, Point2{0.5, 0.25}, Point2{0.75, 1.0});
    ASSERT_EQ(orientReference({0.5, 0.25}, {0.75, 1.0}, e), orientRationalReference({0.5, 0.25}, {0.75, 1.0}, e));
  }
  // Known signs.
  EXPECT_EQ(orientReference({0, 0}, {1, 0}, {0, 1}), 1);
  EXPECT_EQ(incircleReference({1, 0}, {0, 1}, {-1, 0}, {0, 0}), 1);
  EXPECT_EQ(incircleReference({1, 0}, {0, 1}, {-1, 0}, {0, -1}), 0);
}

// ---- symmetry ------------------------------------------------------------------------------

TEST(Predicates, Orient2dIsAntisymmetricAndCyclic) {
  Random rng(12);
  for (int i = 0; i < 20000; ++i) {
    const double scale = (i % 3 == 0) ? 1e-300 : (i % 3 == 1 ? 1.0 : 1e300);
    const Point2 a = rng.point(scale), b = rng.point(scale);
    const Point2 c = (i % 2 == 0) ? nearlyOnLine(rng, a, b) : rng.point(scale);
    const int s = orient2d(a, b, c);
    ASSERT_EQ(orient2d(b, a, c), -s) << describe({a, b, c});
    ASSERT_EQ(orient2d(a, c, b), -s) << describe({a, b, c});
    ASSERT_EQ(orient2d(b, c, a), s) << describe({a, b, c});
    ASSERT_EQ(orient2d(c, a, b), s) << describe({a, b, c});
  }
}

TEST(Predicates, IncircleSignFollowsPermutationParity) {
  Random rng(13);
  std::array<int, 4> order{0, 1, 2, 3};
  for (int i = 0; i < 1500; ++i) {
    const double scale = (i % 3 == 0) ? 1e-300 : (i % 3 == 1 ? 1.0 : 1e150);
    std::array<Point2, 4> p = (i % 2 == 0) ? nearlyCocircular(rng, scale)
                                            : std::array<Point2, 4>{rng.point(scale), rng.point(scale), rng.point(scale), rng.point(scale)};
    const int s = incircle(p[0], p[1], p[2], p[3]);
    std::sort(order.begin(), order.end());
    do {
      int inversions = 0;
      for (int x = 0; x < 4; ++x) {
        for (int y = x + 1; y < 4; ++y) inversions += order[x] > order[y];
      }
      const int expected = inversions % 2 == 0 ? s : -s;
      ASSERT_EQ(incircle(p[order[0]], p[order[1]], p[order[2]], p[order[3]]), expected)
          << describe({p[0], p[1], p[2], p[3]});
    } while (std::next_permutation(order.begin(), order.end()));
  }
}

// ---- tiers ---------------------------------------------------------------------------------

TEST(Predicates, ExpansionAndBigIntTiersAgreeWithReference) {
  Random rng(14);
  int orientHandled = 0, incircleHandled = 0;
  for (int i = 0; i < 4000; ++i) {
    const double scale = std::ldexp(1.0, rng.integer(-150, 150));
    const Point2 a = rng.point(scale), b = rng.point(scale);
    const Point2 c = nearlyOnLine(rng, a, b);
    int sign = 7;
    if (detail::orient2dExpansion(a, b, c, sign)) {
      ++orientHandled;
      ASSERT_EQ(sign, detail::orient2dBigInt(a, b, c)) << describe({a, b, c});
      ASSERT_EQ(sign, orientReference(a, b, c)) << describe({a, b, c});
    }
    const auto p = nearlyCocircular(rng, scale);
    if (detail::incircleExpansion(p[0], p[1], p[2], p[3], sign)) {
      ++incircleHandled;
      ASSERT_EQ(sign, detail::incircleBigInt(p[0], p[1], p[2], p[3])) << describe({p[0], p[1], p[2], p[3]});
      ASSERT_EQ(sign, incircleReference(p[0], p[1], p[2], p[3])) << describe({p[0], p[1], p[2], p[3]});
    }
  }
  EXPECT_EQ(orientHandled, 4000);    // |differences| in [2^-180, 2^151]: inside [2^-458, 2^508]
  EXPECT_GT(incircleHandled, 3500);  // inside [2^-202, 2^253] but for tiny lo parts
}

TEST(Predicates, ExpansionTierDeclinesOutsideItsRange) {
  int sign = 7;
  EXPECT_FALSE(detail::orient2dExpansion({0, 0}, {1e-300, 0}, {0, 1e-300}, sign));
  EXPECT_FALSE(detail::orient2dExpansion({0, 0}, {1e300, 0}, {0, 1}, sign));
  EXPECT_FALSE(detail::orient2dExpansion({1, 0}, {1e-300, 0}, {0, 1}, sign));  // 1 - 1e-300: lo part tiny
  EXPECT_FALSE(detail::incircleExpansion({0, 0}, {1e-70, 0}, {0, 1}, {1, 1}, sign));
  EXPECT_FALSE(detail::incircleExpansion({0, 0}, {1e80, 0}, {0, 1}, {1, 1}, sign));
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(detail::orient2dExpansion({nan, 0}, {1, 0}, {0, 1}, sign));
  EXPECT_FALSE(detail::orient2dExpansion({inf, 0}, {1, 0}, {0, 1}, sign));
  EXPECT_FALSE(detail::orient2dExpansion({1e308, 0}, {-1e308, 0}, {0, 1}, sign));  // overflow
  EXPECT_EQ(sign, 7);
  EXPECT_TRUE(detail::orient2dExpansion({0, 0}, {0x1p-458, 0}, {0, 0x1p508}, sign));
  EXPECT_EQ(sign, 1);
  EXPECT_TRUE(detail::incircleExpansion({0x1p-202, 0}, {0, 0x1p253}, {-0x1p253, 0}, {0, 0}, sign));
  EXPECT_EQ(sign, 1);
  EXPECT_TRUE(detail::orient2dExpansion({1, 1}, {1, 1}, {1, 1}, sign));  // all differences zero
  EXPECT_EQ(sign, 0);
}

TEST(Predicates, TiersAreExactNearTheExpansionRangeLimits) {
  Random rng(15);
  for (const int exponent : {-470, -458, -457, -440, 490, 507, 508, 509}) {
    for (int i = 0; i < 400; ++i) {
      const double scale = std::ldexp(1.0, exponent);
      const Point2 a = rng.point(scale), b = rng.point(scale);
      checkOrient(a, b, nearlyOnLine(rng, a, b));
    }
  }
  for (const int exponent : {-215, -202, -201, -190, 240, 252, 253, 254}) {
    for (int i = 0; i < 300; ++i) {
      const auto p = nearlyCocircular(rng, std::ldexp(1.0, exponent));
      checkIncircle(p[0], p[1], p[2], p[3]);
    }
  }
}

TEST(Predicates, FilterIsExactNearItsUnderflowAndLiftThresholds) {
  Random rng(16);
  // orient2d: permanent ~ scale^2 around kOrientMinPermanent = 2^-900.
  for (const int exponent : {-460, -452, -450, -448, -440}) {
    for (int i = 0; i < 1000; ++i) {
      const double scale = std::ldexp(1.0, exponent);
      const Point2 a = rng.point(scale), b = rng.point(scale);
      checkOrient(a, b, nearlyOnLine(rng, a, b));
      checkOrient(a, b, rng.point(scale));
    }
  }
  // incircle: permanent ~ scale^4 around kIncircleMinPermanent = 2^-500, lifts around
  // kIncircleMaxLift = 2^400, and products that underflow next to large lifts.
  for (const int exponent : {-130, -126, -125, -124, -120, 195, 199, 200, 201, 205}) {
    for (int i = 0; i < 500; ++i) {
      const double scale = std::ldexp(1.0, exponent);
      const auto p = nearlyCocircular(rng, scale);
      checkIncircle(p[0], p[1], p[2], p[3]);
      checkIncircle(rng.point(scale), rng.point(scale), rng.point(scale), rng.point(scale));
    }
  }
  for (int i = 0; i < 3000; ++i) {
    // One far point (large lift) with the other three clustered at a tiny scale.
    const double far = std::ldexp(1.0, rng.integer(150, 210)), near = std::ldexp(1.0, rng.integer(-600, -400));
    const Point2 d = rng.point(near);
    checkIncircle({d.x + far, d.y}, {d.x + rng.uniform(-1, 1) * near, d.y + rng.uniform(-1, 1) * near},
                  {d.x + rng.uniform(-1, 1) * near, d.y + rng.uniform(-1, 1) * near}, d);
  }
}

// ---- the semi-static line filter ---------------------------------------------------------

// LineSideFilter certifies a sign only when it is orientReference's, for points in its box: random,
// nearly on the line (a few ulps off), exactly on it (grid nodes), at every scale and at UTM
// offsets. Away from the line it decides almost always.
TEST(Predicates, LineSideFilterCertifiesOnlyExactSignsInsideItsBox) {
  Random rng(41);
  for (const double scale : {1e-300, 1e-150, 1e-8, 1.0, 1e6, 1e150, 1e300}) {
    for (const Point2 offset : {Point2{0.0, 0.0}, Point2{5e5 * scale, 5e6 * scale}}) {
      int decided = 0, random_points = 0;
      for (int i = 0; i < 400; ++i) {
        Point2 a = rng.point(scale), b = rng.point(scale);
        a = {a.x + offset.x, a.y + offset.y};
        b = {b.x + offset.x, b.y + offset.y};
        Point2 lo{std::min(a.x, b.x), std::min(a.y, b.y)}, hi{std::max(a.x, b.x), std::max(a.y, b.y)};
        std::vector<Point2> queries;
        for (int k = 0; k < 4; ++k) {
          const Point2 p = rng.point(scale);
          queries.push_back({p.x + offset.x, p.y + offset.y});
          queries.push_back(nearlyOnLine(rng, a, b));
        }
        for (const Point2& q : queries) {
          lo = {std::min(lo.x, q.x), std::min(lo.y, q.y)};
          hi = {std::max(hi.x, q.x), std::max(hi.y, q.y)};
        }
        const olsa::geometry::LineSideFilter line(a, b, lo, hi);
        for (std::size_t k = 0; k < queries.size(); ++k) {
          const int side = line.side(queries[k]);
          if (side != 0) {
            EXPECT_EQ(side, orientReference(a, b, queries[k])) << describe({a, b, queries[k]});
          }
          if (k % 2 == 0) {
            ++random_points;
            decided += side != 0;
          }
        }
      }
      // Near underflow and overflow the filter never decides (its error model does not hold there).
      if (scale >= 1e-8 && scale <= 1e6) {
        EXPECT_GT(decided, random_points * 95 / 100) << scale;
      }
      if (scale == 1e-300 || scale == 1e300) {
        EXPECT_EQ(decided, 0) << scale;
      }
    }
  }
  // On a grid: exactly collinear nodes are never decided, every other node is, with the right sign.
  const Point2 a{3.0, 1.0}, b{11.0, 7.0}, lo{0.0, 0.0}, hi{16.0, 16.0};
  const olsa::geometry::LineSideFilter line(a, b, lo, hi);
  for (int y = 0; y <= 16; ++y)
    for (int x = 0; x <= 16; ++x) {
      const Point2 p{static_cast<double>(x), static_cast<double>(y)};
      EXPECT_EQ(line.side(p), orientReference(a, b, p)) << x << " " << y;
    }
}

TEST(Predicates, NonFiniteInputReturnsZero) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const double bad : {nan, inf, -inf}) {
    EXPECT_EQ(orient2d({bad, 0}, {1, 0}, {0, 1}), 0);
    EXPECT_EQ(orient2d({0, 0}, {1, bad}, {0, 1}), 0);
    EXPECT_EQ(orient2d({0, 0}, {1, 0}, {bad, bad}), 0);
    EXPECT_EQ(incircle({bad, 0}, {1, 0}, {0, 1}, {0.25, 0.25}), 0);
    EXPECT_EQ(incircle({0, 0}, {1, 0}, {0, 1}, {0.25, bad}), 0);
    EXPECT_EQ(detail::orient2dBigInt({bad, 0}, {1, 0}, {0, 1}), 0);
    EXPECT_EQ(detail::incircleBigInt({0, 0}, {1, 0}, {0, bad}, {0.25, 0.25}), 0);
  }
}

TEST(Predicates, CoincidentPointsAreDegenerate) {
  Random rng(17);
  for (int i = 0; i < 2000; ++i) {
    const double scale = std::ldexp(1.0, rng.integer(-1070, 1020));
    const Point2 a = rng.point(scale), b = rng.point(scale), c = rng.point(scale);
    EXPECT_EQ(orient2d(a, a, b), 0);
    EXPECT_EQ(orient2d(a, b, b), 0);
    EXPECT_EQ(incircle(a, b, c, a), 0);
    EXPECT_EQ(incircle(a, b, b, c), 0);
  }
}

}  // namespace
