// Exact fallbacks of orient2d and incircle (see predicates.h).
//
// Notation: u = 2^-53 (half an ulp of 1). Every operation is IEEE binary64, round to nearest even.
//
// ===== Why the inline filter in predicates.h is sound =========================================
//
// Rounding error. Without underflow or overflow each operation satisfies
//     exact = computed * (1 + d),  |d| <= u,
// so a value obtained through k roundings differs from its exact counterpart by at most
// g_k = (1+u)^k - 1 = ku + k(k-1)/2 u^2 + ... times its computed magnitude.
//
// orient2d: L^ = fl(fl(ax-cx) * fl(by-cy)) carries 3 roundings, as does R^, so the exact
// D = L - R satisfies |D - (L^ - R^)| <= g_3 Q with Q = |L^| + |R^|. The filter accepts
// det^ = fl(L^ - R^) > fl(B * fl(Q)); since L^ - R^ >= (1-u) det^, fl(Q) >= Q/(1+u) and
// fl(B fl(Q)) >= B fl(Q)/(1+u), acceptance implies L^ - R^ > B Q (1-u)/(1+u)^2, and the sign is
// right as soon as B >= g_3 (1+u)^2/(1-u) = 3u + 12u^2 + O(u^3). kOrientBound = 3u + 16u^2
// (Shewchuk's ccwerrboundA) therefore has a slack of more than 3u^2 Q.
//
// incircle: with p^ = fl(bdx^ cdy^), q^ = fl(cdx^ bdy^), X^ = fl(p^ - q^), M = |p^| + |q^|,
// A^ = fl(fl(adx^2) + fl(ady^2)) and T^ = fl(A^ X^):
//     |p - p^| <= g_3 |p^|,  |X - X^| <= (g_3 + u) M,  |X^| <= (1+u) M,  |A - A^| <= g_4 A^,
//     |T - T^| <= [g_4 (1+u) + (1+g_4)(g_3+u) + u(1+u)] A^ M = (9u + 30u^2 + O(u^3)) A^ M.
// The first of the two outer additions adds u(1+u)^2 (A^M for two terms), so before the final
// rounding the error is <= (10u + 32u^2) Q with Q = sum over the three terms of A^ M. The computed
// permanent takes 4 roundings (fl(Q) >= Q/(1+u)^4), the bound one more and det^ one more, so
// the filter is right when B >= (10u + 32u^2)(1+u)^5/(1-u) = 10u + 92u^2 + O(u^3).
// kIncircleBound = 10u + 96u^2 (Shewchuk's iccerrboundA) leaves a slack of more than 3u^2 Q.
//
// Underflow. With gradual underflow, a sum or difference whose result is subnormal is exact, and a
// product gains an absolute error of at most 2^-1075 on top of the relative one. The slack above
// must absorb these absolute errors:
//   orient2d: two products, so at most 2^-1074 in all (times 1 + O(u)). With the permanent
//     >= kOrientMinPermanent = 2^-900 the slack is >= 3u^2 2^-900 > 2^-1005, and the bound
//     itself (~3u 2^-900) is a normal number. Any threshold above ~2^-960 would do.
//   incircle: an underflow error in one of the six cross products is multiplied by a lift
//     (<= kIncircleMaxLift = 2^400), one in one of the six squares by a cross difference
//     (|X^| <= 2 * 2^400, because |bdx cdy| <= sqrt(blift clift)), so all of them, with the three
//     degree-4 products and the matching effect on the computed permanent, stay below 2^-668.
//     With the permanent >= kIncircleMinPermanent = 2^-500 the slack is >= 3u^2 2^-500 > 2^-605.
//   Without the lift cap a huge lift could magnify an underflowed cross product past any slack,
//   so kIncircleMaxLift is essential; kIncircleMinPermanent has a lot of margin.
// Overflow. An overflowed intermediate is +-Inf, or NaN (Inf - Inf, 0 * Inf). Rounding is
// monotonic, so the computed permanent is >= |det^| and >= every |product| it sums: whenever
// anything overflowed the permanent is Inf or NaN, the bound is Inf or NaN and neither
// "det > bound" nor "-det > bound" holds; the call goes to the exact path. NaN input does the same.
//
// Contraction. The analysis assumes each operation is rounded as written. Fusing a*b+c into an
// FMA (GCC's default -ffp-contract=fast on FMA-capable targets such as -march=haswell or AArch64)
// changes which values are rounded; the inline filter should be compiled with -ffp-contract=off.
// The code in this file does not depend on it: no expression here multiplies and adds, and every
// product that feeds a sum is also an operand of std::fma, so GCC cannot fuse it away (checked in
// the object code with -march=haswell: one vmulsd per vfmsub, and the tests pass in that build).
//
// ===== Tier 2: floating-point expansions ========================================================
//
// An expansion is an array e[0..n) of nonzero doubles, nonoverlapping and in increasing order of
// magnitude, whose exact sum is the value represented; n == 0 is zero. Its sign is the sign of
// e[n-1], because the lower components sum to less than the lowest set bit of e[n-1].
// two_sum / two_diff are exact for any finite operands whose sum does not overflow (underflow is
// harmless). two_product via fma is exact when the product does not overflow and its error term
// is representable, i.e. when the lowest set bit of the exact product a*b is >= 2^-1074.
//
// Valid range. Coordinate differences are formed exactly by two_diff (hi + lo). Let every nonzero
// component x of every difference satisfy lo_k <= |x| <= hi_k. A double x >= lo_k has its lowest
// set bit at or above lo_k 2^-52, so every intermediate of degree j (a product of j difference
// components, or a two_sum / two_product output built from such products; degrees add under
// multiplication) is an integer multiple of (lo_k 2^-52)^j, rounding included. For the degree-k determinant (orient2d: k = 2, incircle: k = 4) we require
// the grid quantum to stay above the normal range, with a bit of margin:
//     lo_k^k 2^-53k >= 2^-1022   =>   log2 lo_2 >= -511 + 53 = -458,  log2 lo_4 >= -255.5 + 53.
// Overflow: each intermediate is bounded (up to a factor 1 + 2^-40) by the sum of the absolute
// values of all monomials of the determinant, expanded over the components: orient2d
// <= 2 (hi (1+u))^2, incircle <= 3 * 2 (hi (1+u))^2 * 2 (hi (1+u))^2 = 12 hi^4 (1+u)^4; two_sum's
// internal values are at most twice that, and everything must stay below 2^1023:
//     8 hi_2^2 <= 2^1019.x   =>   hi_2 = 2^508;     32 hi_4^4 <= 2^1023   =>   hi_4 = 2^253.
// So orient2d uses [2^-458, 2^508] and incircle [2^-202, 2^253]. Grid data (small integers, lo = 0)
// and UTM-like data (5e6 + deltas: the differences are exact by Sterbenz, lo = 0) lie well inside.
//
// ===== Tier 3: big integers =====================================================================
//
// Every finite nonzero double is m 2^e with an odd integer m < 2^53, e >= -1074 and |m 2^e| < 2^1024.
// The inputs of one call are rescaled to their smallest e, becoming integers below 2^2098 (66
// limbs of 32 bits); differences need 2099 bits, degree-2 terms 4199 bits (132 limbs), degree-4
// terms 8398 bits and the incircle determinant 8400 bits (263 limbs). The determinant is then
// evaluated exactly in sign-magnitude arithmetic. The sign is unchanged by the common positive
// scale factor because both determinants are homogeneous.

#include "olsa/geometry/predicates.h"

#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace olsa::geometry::detail {
namespace {

// ----------------------------------------------------------------------------------------------
// Tier 2: expansion arithmetic
// ----------------------------------------------------------------------------------------------

constexpr double kOrientExpansionMin = 0x1p-458;
constexpr double kOrientExpansionMax = 0x1p508;
constexpr double kIncircleExpansionMin = 0x1p-202;
constexpr double kIncircleExpansionMax = 0x1p253;

// x + y == a + b exactly, x = fl(a + b).
inline void twoSum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bVirtual = x - a;
  const double aVirtual = x - bVirtual;
  const double bRoundoff = b - bVirtual;
  const double aRoundoff = a - aVirtual;
  y = aRoundoff + bRoundoff;
}

// x + y == a - b exactly, x = fl(a - b).
inline void twoDiff(double a, double b, double& x, double& y) {
  x = a - b;
  const double bVirtual = a - x;
  const double aVirtual = x + bVirtual;
  const double bRoundoff = bVirtual - b;
  const double aRoundoff = a - aVirtual;
  y = aRoundoff + bRoundoff;
}

// x + y == a * b exactly, x = fl(a * b) (within the range conditions above).
inline void twoProduct(double a, double b, double& x, double& y) {
  x = a * b;
  y = std::fma(a, b, -x);
}

inline int signOf(const double* e, int n) {
  if (n == 0) return 0;
  return e[n - 1] > 0.0 ? 1 : -1;
}

// True when x is zero or lies in [lo, hi] in magnitude; false for NaN and Inf.
inline bool zeroOrInRange(double x, double lo, double hi) {
  const double m = std::fabs(x);
  return x == 0.0 || (m >= lo && m <= hi);
}

// True when x is zero or a normal float (at most 24 significant bits, 2^-126 <= |x| < 2^128):
// the product of two such doubles is exact in double (48 bits, far from underflow and overflow),
// no fma needed. Read off the bits, not as double(float(x)) == x: GCC 12's SLP vectorizer was
// seen to drop such a round trip at -O2 (the stored value kept all 53 bits), and a test that the
// optimizer may fold to "true" would make the products below inexact.
inline bool fitsFloat(double x) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &x, sizeof bits);
  const auto biased_exponent = static_cast<int>((bits >> 52) & 0x7FF);
  if (biased_exponent == 0) return (bits << 1) == 0;  // +-0 fits; double subnormals do not
  if (biased_exponent < 1023 - 126 || biased_exponent > 1023 + 127) return false;
  return (bits & ((std::uint64_t{1} << 29) - 1)) == 0;  // the 29 low mantissa bits a float lacks
}

// The expansion x + y (|y| <= ulp(x)/2, as produced by two_sum / two_product), zero-eliminated.
inline int pairExpansion(double x, double y, double* h) {
  int n = 0;
  if (y != 0.0) h[n++] = y;
  if (x != 0.0) h[n++] = x;
  return n;
}

// h = e + b, zero-eliminated; at most n + 1 components (Shewchuk's grow expansion).
inline int growExpansion(const double* e, int n, double b, double* h) {
  double q = b;
  int k = 0;
  for (int i = 0; i < n; ++i) {
    double sum = 0.0, t = 0.0;
    twoSum(q, e[i], sum, t);
    if (t != 0.0) h[k++] = t;
    q = sum;
  }
  if (q != 0.0) h[k++] = q;
  return k;
}

// h = e * b, zero-eliminated; at most 2n components.
int scaleExpansion(const double* e, int n, double b, double* h) {
  if (n == 0 || b == 0.0) return 0;
  int k = 0;
  double q = 0.0, t = 0.0;
  twoProduct(e[0], b, q, t);
  if (t != 0.0) h[k++] = t;
  for (int i = 1; i < n; ++i) {
    double p1 = 0.0, p0 = 0.0, s = 0.0;
    twoProduct(e[i], b, p1, p0);
    twoSum(q, p0, s, t);
    if (t != 0.0) h[k++] = t;
    twoSum(p1, s, q, t);
    if (t != 0.0) h[k++] = t;
  }
  if (q != 0.0) h[k++] = q;
  return k;
}

// h = e + f (or e - f), zero-eliminated; at most n + m components. Merges the components by
// magnitude and sums them from the smallest up (Shewchuk's fast expansion sum; two_sum is used
// throughout, which yields the same values as fast_two_sum where the latter applies).
int sumExpansions(const double* e, int n, const double* f, int m, bool subtract, double* h) {
  if (m == 0) {
    for (int i = 0; i < n; ++i) h[i] = e[i];
    return n;
  }
  if (n == 0) {
    for (int j = 0; j < m; ++j) h[j] = subtract ? -f[j] : f[j];
    return m;
  }
  int i = 0, j = 0, k = 0;
  auto next = [&]() -> double {
    if (j >= m || (i < n && std::fabs(e[i]) < std::fabs(f[j]))) return e[i++];
    const double g = f[j++];
    return subtract ? -g : g;
  };
  double q = next();
  while (i < n || j < m) {
    const double g = next();
    double sum = 0.0, t = 0.0;
    twoSum(q, g, sum, t);
    if (t != 0.0) h[k++] = t;
    q = sum;
  }
  if (q != 0.0) h[k++] = q;
  return k;
}

// h = e * f where f has at most 2 components (a coordinate difference); at most 4n components.
template <int kMaxN>
int multiplyByDifference(const double* e, int n, const double* f, int m, double* h) {
  assert(n <= kMaxN && m <= 2);
  if (m == 0 || n == 0) return 0;
  if (m == 1) return scaleExpansion(e, n, f[0], h);
  double low[2 * kMaxN];
  double high[2 * kMaxN];
  const int nl = scaleExpansion(e, n, f[0], low);
  const int nh = scaleExpansion(e, n, f[1], high);
  return sumExpansions(low, nl, high, nh, false, h);
}

// h = e * f for short expansions (kMaxN >= n, kMaxM >= m); at most 2 n m components.
template <int kMaxN, int kMaxM>
int multiplyExpansions(const double* e, int n, const double* f, int m, double* h) {
  assert(n <= kMaxN && m <= kMaxM);
  double scaled[2 * kMaxN];
  double acc[2][2 * kMaxN * kMaxM];
  int na = 0, cur = 0;
  for (int j = 0; j < m; ++j) {
    const int ns = scaleExpansion(e, n, f[j], scaled);
    double* out = (j + 1 == m) ? h : acc[1 - cur];
    na = sumExpansions(acc[cur], na, scaled, ns, false, out);
    cur = 1 - cur;
  }
  return na;
}

// Renormalises e in place into an equivalent nonoverlapping expansion with (usually far) fewer
// components: a top-down pass that accumulates from the largest component, then a bottom-up pass.
int compress(double* e, int n) {
  if (n <= 1) return n;
  int bottom = n - 1;
  double q = e[n - 1];
  for (int i = n - 2; i >= 0; --i) {
    double sum = 0.0, low = 0.0;
    twoSum(q, e[i], sum, low);
    if (low != 0.0) {
      e[bottom--] = sum;
      q = low;
    } else {
      q = sum;
    }
  }
  int top = 0;
  for (int i = bottom + 1; i < n; ++i) {
    double sum = 0.0, low = 0.0;
    twoSum(e[i], q, sum, low);
    if (low != 0.0) e[top++] = low;
    q = sum;
  }
  if (q != 0.0) e[top++] = q;
  return top;
}

// h = px * qy - qx * py (degree 2), at most 16 components, compressed.
int crossExpansion(const double* px, int npx, const double* py, int npy, const double* qx, int nqx,
                   const double* qy, int nqy, double* h) {
  double left[8], right[8];
  const int nl = multiplyByDifference<2>(qy, nqy, px, npx, left);
  const int nr = multiplyByDifference<2>(py, npy, qx, nqx, right);
  const int nh = sumExpansions(left, nl, right, nr, true, h);
  return compress(h, nh);
}

// h = (dx^2 + dy^2) * cross, computed as dx (dx cross) + dy (dy cross); at most 512 components.
int liftedTerm(const double* dx, int ndx, const double* dy, int ndy, const double* cross, int nc,
               double* h) {
  double once[64], twice[2][256];
  int n[2] = {0, 0};
  const double* d[2] = {dx, dy};
  const int nd[2] = {ndx, ndy};
  for (int k = 0; k < 2; ++k) {
    int n1 = multiplyByDifference<16>(cross, nc, d[k], nd[k], once);
    n1 = compress(once, n1);
    n[k] = multiplyByDifference<64>(once, n1, d[k], nd[k], twice[k]);
  }
  const int nh = sumExpansions(twice[0], n[0], twice[1], n[1], false, h);
  return compress(h, nh);
}

// ----------------------------------------------------------------------------------------------
// Tier 3: big integers
// ----------------------------------------------------------------------------------------------

// Sign-magnitude integer with N little-endian 32-bit limbs; limb[size-1] != 0 unless size == 0.
template <int N>
struct BigInt {
  int size = 0;
  bool negative = false;
  std::uint32_t limb[N];
};

template <int N>
void trim(BigInt<N>& r) {
  while (r.size > 0 && r.limb[r.size - 1] == 0) --r.size;
  if (r.size == 0) r.negative = false;
}

template <int NA, int NB>
int compareMagnitude(const BigInt<NA>& a, const BigInt<NB>& b) {
  if (a.size != b.size) return a.size < b.size ? -1 : 1;
  for (int i = a.size - 1; i >= 0; --i) {
    if (a.limb[i] != b.limb[i]) return a.limb[i] < b.limb[i] ? -1 : 1;
  }
  return 0;
}

// |r| = |a| + |b|.
template <int NA, int NB, int NR>
void addMagnitude(const BigInt<NA>& a, const BigInt<NB>& b, BigInt<NR>& r) {
  const int n = a.size > b.size ? a.size : b.size;
  assert(n + 1 <= NR);
  std::uint64_t carry = 0;
  for (int i = 0; i < n; ++i) {
    const std::uint64_t s = std::uint64_t{i < a.size ? a.limb[i] : 0u} +
                            std::uint64_t{i < b.size ? b.limb[i] : 0u} + carry;
    r.limb[i] = static_cast<std::uint32_t>(s);
    carry = s >> 32;
  }
  r.size = n;
  if (carry != 0) r.limb[r.size++] = static_cast<std::uint32_t>(carry);
}

// |r| = |a| - |b|, requires |a| >= |b|.
template <int NA, int NB, int NR>
void subtractMagnitude(const BigInt<NA>& a, const BigInt<NB>& b, BigInt<NR>& r) {
  assert(a.size <= NR);
  std::uint64_t borrow = 0;
  for (int i = 0; i < a.size; ++i) {
    const std::uint64_t d =
        std::uint64_t{a.limb[i]} - std::uint64_t{i < b.size ? b.limb[i] : 0u} - borrow;
    r.limb[i] = static_cast<std::uint32_t>(d);
    borrow = d >> 63;
  }
  assert(borrow == 0);
  r.size = a.size;
  trim(r);
}

// r = a + b, or a - b when `subtract`; r must not alias a or b.
template <int NA, int NB, int NR>
void addSigned(const BigInt<NA>& a, const BigInt<NB>& b, bool subtract, BigInt<NR>& r) {
  const bool bNegative = (b.negative != subtract) && b.size != 0;
  if (a.negative == bNegative) {
    addMagnitude(a, b, r);
    r.negative = a.negative;
  } else if (compareMagnitude(a, b) >= 0) {
    subtractMagnitude(a, b, r);
    r.negative = a.negative;
  } else {
    subtractMagnitude(b, a, r);
    r.negative = bNegative;
  }
  trim(r);
}

// r = a * b (schoolbook); r must not alias a or b.
template <int NA, int NB, int NR>
void multiply(const BigInt<NA>& a, const BigInt<NB>& b, BigInt<NR>& r) {
  if (a.size == 0 || b.size == 0) {
    r.size = 0;
    r.negative = false;
    return;
  }
  const int n = a.size + b.size;
  assert(n <= NR);
  for (int i = 0; i < n; ++i) r.limb[i] = 0;
  for (int i = 0; i < a.size; ++i) {
    const std::uint64_t ai = a.limb[i];
    std::uint64_t carry = 0;
    if (ai == 0) continue;  // r.limb[i + b.size] is still 0; rescaled inputs often end in 0 limbs
    for (int j = 0; j < b.size; ++j) {
      // <= (2^32-1)^2 + 2 (2^32-1) = 2^64 - 1: no overflow.
      const std::uint64_t t = ai * b.limb[j] + r.limb[i + j] + carry;
      r.limb[i + j] = static_cast<std::uint32_t>(t);
      carry = t >> 32;
    }
    r.limb[i + b.size] = static_cast<std::uint32_t>(carry);
  }
  r.size = n;
  r.negative = a.negative != b.negative;
  trim(r);
}

template <int N>
int signOf(const BigInt<N>& a) {
  if (a.size == 0) return 0;
  return a.negative ? -1 : 1;
}

// v = (negative ? -1 : 1) * mantissa * 2^exponent, mantissa odd (or 0 for v == 0).
struct Dyadic {
  std::uint64_t mantissa = 0;
  int exponent = 0;
  bool negative = false;
};

Dyadic decompose(double v) {
  std::uint64_t bits = 0;
  static_assert(sizeof bits == sizeof v, "binary64 expected");
  std::memcpy(&bits, &v, sizeof bits);
  Dyadic d;
  const int biased = static_cast<int>((bits >> 52) & 0x7ffu);
  d.mantissa = bits & ((std::uint64_t{1} << 52) - 1);
  if (biased == 0) {
    d.exponent = -1074;  // zero or subnormal
  } else {
    d.mantissa |= std::uint64_t{1} << 52;
    d.exponent = biased - 1075;
  }
  if (d.mantissa == 0) return Dyadic{};
  d.negative = (bits >> 63) != 0;
  while ((d.mantissa & 1u) == 0) {
    d.mantissa >>= 1;
    ++d.exponent;
  }
  return d;
}

// Coordinates rescaled by 2^-minExponent: < 2^2098, 66 limbs (plus room for a carry).
using Coordinate = BigInt<68>;
using Degree2 = BigInt<136>;  // < 2^4199: 132 limbs; a product writes a.size + b.size <= 132
using Degree4 = BigInt<272>;  // < 2^8400: 263 limbs; a product writes <= 264

void toBigInt(const Dyadic& d, int minExponent, Coordinate& r) {
  r.size = 0;
  r.negative = false;
  if (d.mantissa == 0) return;
  const int shift = d.exponent - minExponent;
  assert(shift >= 0 && shift <= 2098);
  const int whole = shift / 32;
  const int bit = shift % 32;
  for (int i = 0; i < whole; ++i) r.limb[i] = 0;
  const std::uint64_t low = d.mantissa << bit;                            // bits 0..63
  const std::uint64_t high = bit == 0 ? 0 : d.mantissa >> (64 - bit);  // bits 64..84
  r.limb[whole] = static_cast<std::uint32_t>(low);
  r.limb[whole + 1] = static_cast<std::uint32_t>(low >> 32);
  r.limb[whole + 2] = static_cast<std::uint32_t>(high);
  r.size = whole + 3;
  r.negative = d.negative;
  trim(r);
}

// Converts the n values to integers sharing the smallest exponent. Returns false when all are 0.
template <int N>
bool toCommonScale(const double (&v)[N], Coordinate (&out)[N]) {
  Dyadic d[N];
  int minExponent = 0;
  bool any = false;
  for (int i = 0; i < N; ++i) {
    d[i] = decompose(v[i]);
    if (d[i].mantissa != 0 && (!any || d[i].exponent < minExponent)) {
      minExponent = d[i].exponent;
      any = true;
    }
  }
  if (!any) return false;
  for (int i = 0; i < N; ++i) toBigInt(d[i], minExponent, out[i]);
  return true;
}

// r = px * qy - qx * py.
void crossBigInt(const Coordinate& px, const Coordinate& py, const Coordinate& qx,
                 const Coordinate& qy, Degree2& r) {
  Degree2 left, right;
  multiply(px, qy, left);
  multiply(qx, py, right);
  addSigned(left, right, true, r);
}

}  // namespace

// ----------------------------------------------------------------------------------------------
// Tier entry points
// ----------------------------------------------------------------------------------------------

bool orient2dExpansion(const Point2& a, const Point2& b, const Point2& c, int& sign) {
  double acx = 0, acxLo = 0, acy = 0, acyLo = 0, bcx = 0, bcxLo = 0, bcy = 0, bcyLo = 0;
  twoDiff(a.x, c.x, acx, acxLo);
  twoDiff(a.y, c.y, acy, acyLo);
  twoDiff(b.x, c.x, bcx, bcxLo);
  twoDiff(b.y, c.y, bcy, bcyLo);
  constexpr double lo = kOrientExpansionMin, hi = kOrientExpansionMax;
  if (!(zeroOrInRange(acx, lo, hi) && zeroOrInRange(acy, lo, hi) && zeroOrInRange(bcx, lo, hi) &&
        zeroOrInRange(bcy, lo, hi) && zeroOrInRange(acxLo, lo, hi) && zeroOrInRange(acyLo, lo, hi) &&
        zeroOrInRange(bcxLo, lo, hi) && zeroOrInRange(bcyLo, lo, hi))) {
    return false;
  }
  if (acxLo == 0.0 && acyLo == 0.0 && bcxLo == 0.0 && bcyLo == 0.0) {
    // Exact differences (grid, UTM): det = (l1 + l0) - (r1 + r0).
    if (fitsFloat(acx) && fitsFloat(acy) && fitsFloat(bcx) && fitsFloat(bcy)) {
      const double left = acx * bcy, right = acy * bcx;  // both exact
      sign = (left > right) - (left < right);
      return true;
    }
    double l1 = 0, l0 = 0, r1 = 0, r0 = 0;
    twoProduct(acx, bcy, l1, l0);
    twoProduct(acy, bcx, r1, r0);
    if (l0 == 0.0 && r0 == 0.0) {  // both products exact
      sign = (l1 > r1) - (l1 < r1);
      return true;
    }
    double left[2], right[2], det[4];
    const int nl = pairExpansion(l1, l0, left);
    const int nr = pairExpansion(r1, r0, right);
    const int n = sumExpansions(left, nl, right, nr, true, det);
    sign = signOf(det, n);
    return true;
  }
  double ex[4][2];
  const int n0 = pairExpansion(acx, acxLo, ex[0]), n1 = pairExpansion(acy, acyLo, ex[1]);
  const int n2 = pairExpansion(bcx, bcxLo, ex[2]), n3 = pairExpansion(bcy, bcyLo, ex[3]);
  double det[16];
  const int n = crossExpansion(ex[0], n0, ex[1], n1, ex[2], n2, ex[3], n3, det);
  sign = signOf(det, n);
  return true;
}

namespace {

// incircle when every coordinate difference is a single double (grid and UTM-like data).
// d*[i] are the differences of point i (a, b, c) to d; term i is lift_i * cross_i.
int incircleSingleComponent(const double (&dx)[3], const double (&dy)[3]) {
  double p1[3], p0[3], q1[3], q0[3], s1[3], s0[3], t1[3], t0[3];
  bool exactProducts = true;
  if (fitsFloat(dx[0]) && fitsFloat(dx[1]) && fitsFloat(dx[2]) && fitsFloat(dy[0]) &&
      fitsFloat(dy[1]) && fitsFloat(dy[2])) {
    for (int i = 0; i < 3; ++i) {  // all twelve products are exact
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      p1[i] = dx[j] * dy[k];
      q1[i] = dx[k] * dy[j];
      s1[i] = dx[i] * dx[i];
      t1[i] = dy[i] * dy[i];
      p0[i] = q0[i] = s0[i] = t0[i] = 0.0;
    }
  } else {
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      twoProduct(dx[j], dy[k], p1[i], p0[i]);  // cross_i = dx_j dy_k - dx_k dy_j
      twoProduct(dx[k], dy[j], q1[i], q0[i]);
      twoProduct(dx[i], dx[i], s1[i], s0[i]);  // lift_i = dx_i^2 + dy_i^2
      twoProduct(dy[i], dy[i], t1[i], t0[i]);
      exactProducts = exactProducts && p0[i] == 0.0 && q0[i] == 0.0 && s0[i] == 0.0 && t0[i] == 0.0;
    }
  }
  if (exactProducts) {
    // Small integers: cross_i and lift_i are usually single doubles, and so are the terms.
    double c1[3], c0[3], l1[3], l0[3], u1[3], u0[3];
    bool single = true;
    for (int i = 0; i < 3; ++i) {
      twoDiff(p1[i], q1[i], c1[i], c0[i]);
      twoSum(s1[i], t1[i], l1[i], l0[i]);
      single = single && c0[i] == 0.0 && l0[i] == 0.0;
    }
    if (single) {
      bool exactTerms = true;
      for (int i = 0; i < 3; ++i) {
        twoProduct(l1[i], c1[i], u1[i], u0[i]);
        exactTerms = exactTerms && u0[i] == 0.0;
      }
      double h[6], g[6];
      if (exactTerms) {
        int n = u1[0] != 0.0 ? 1 : 0;
        h[0] = u1[0];
        n = growExpansion(h, n, u1[1], g);
        n = growExpansion(g, n, u1[2], h);
        return signOf(h, n);
      }
      double e[3][2];
      int ne[3];
      for (int i = 0; i < 3; ++i) ne[i] = pairExpansion(u1[i], u0[i], e[i]);
      int n = sumExpansions(e[0], ne[0], e[1], ne[1], false, g);
      n = sumExpansions(g, n, e[2], ne[2], false, h);
      return signOf(h, n);
    }
  }
  // General single-component case: cross_i and lift_i have at most 4 components, term_i 32.
  double term[3][32];
  int nt[3];
  for (int i = 0; i < 3; ++i) {
    double p[2], q[2], sx[2], sy[2], cross[4], lift[4];
    const int np = pairExpansion(p1[i], p0[i], p), nq = pairExpansion(q1[i], q0[i], q);
    const int nsx = pairExpansion(s1[i], s0[i], sx), nsy = pairExpansion(t1[i], t0[i], sy);
    const int nc = sumExpansions(p, np, q, nq, true, cross);
    const int nl = sumExpansions(sx, nsx, sy, nsy, false, lift);
    nt[i] = multiplyExpansions<4, 4>(cross, nc, lift, nl, term[i]);
  }
  double sumAB[64], det[96];
  const int nab = sumExpansions(term[0], nt[0], term[1], nt[1], false, sumAB);
  const int n = sumExpansions(sumAB, nab, term[2], nt[2], false, det);
  return signOf(det, n);
}

}  // namespace

bool incircleExpansion(const Point2& a, const Point2& b, const Point2& c, const Point2& d,
                       int& sign) {
  const double px[3] = {a.x, b.x, c.x}, py[3] = {a.y, b.y, c.y};
  double dx[3], dxLo[3], dy[3], dyLo[3];
  constexpr double lo = kIncircleExpansionMin, hi = kIncircleExpansionMax;
  bool inRange = true, single = true;
  for (int i = 0; i < 3; ++i) {
    twoDiff(px[i], d.x, dx[i], dxLo[i]);
    twoDiff(py[i], d.y, dy[i], dyLo[i]);
    inRange = inRange && zeroOrInRange(dx[i], lo, hi) && zeroOrInRange(dy[i], lo, hi) &&
              zeroOrInRange(dxLo[i], lo, hi) && zeroOrInRange(dyLo[i], lo, hi);
    single = single && dxLo[i] == 0.0 && dyLo[i] == 0.0;
  }
  if (!inRange) return false;
  if (single) {
    sign = incircleSingleComponent(dx, dy);
    return true;
  }
  // det = alift (bdx cdy - cdx bdy) + blift (cdx ady - adx cdy) + clift (adx bdy - bdx ady)
  double ex[3][2], ey[3][2];
  int nx[3], ny[3];
  for (int i = 0; i < 3; ++i) {
    nx[i] = pairExpansion(dx[i], dxLo[i], ex[i]);
    ny[i] = pairExpansion(dy[i], dyLo[i], ey[i]);
  }
  double cross[16];
  double term[512], sumAB[1024], det[1536];
  int nc = crossExpansion(ex[1], nx[1], ey[1], ny[1], ex[2], nx[2], ey[2], ny[2], cross);
  const int na = liftedTerm(ex[0], nx[0], ey[0], ny[0], cross, nc, sumAB);  // sumAB holds A for now
  nc = crossExpansion(ex[2], nx[2], ey[2], ny[2], ex[0], nx[0], ey[0], ny[0], cross);
  const int nb = liftedTerm(ex[1], nx[1], ey[1], ny[1], cross, nc, term);
  const int nab = sumExpansions(sumAB, na, term, nb, false, det);  // det holds A + B for now
  nc = crossExpansion(ex[0], nx[0], ey[0], ny[0], ex[1], nx[1], ey[1], ny[1], cross);
  const int ncc = liftedTerm(ex[2], nx[2], ey[2], ny[2], cross, nc, term);
  // A + B has at most 1024 components: move it to sumAB before writing the total into det.
  for (int i = 0; i < nab; ++i) sumAB[i] = det[i];
  const int n = sumExpansions(sumAB, nab, term, ncc, false, det);
  sign = signOf(det, n);
  return true;
}

int orient2dBigInt(const Point2& a, const Point2& b, const Point2& c) {
  const double v[6] = {a.x, a.y, b.x, b.y, c.x, c.y};
  for (const double x : v) {
    if (!std::isfinite(x)) return 0;  // precondition violation: callers filter NaN/Inf
  }
  Coordinate p[6];
  if (!toCommonScale(v, p)) return 0;
  Coordinate acx, acy, bcx, bcy;
  addSigned(p[0], p[4], true, acx);
  addSigned(p[1], p[5], true, acy);
  addSigned(p[2], p[4], true, bcx);
  addSigned(p[3], p[5], true, bcy);
  Degree2 det;
  crossBigInt(acx, acy, bcx, bcy, det);
  return signOf(det);
}

int incircleBigInt(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double v[8] = {a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y};
  for (const double x : v) {
    if (!std::isfinite(x)) return 0;  // precondition violation: callers filter NaN/Inf
  }
  Coordinate p[8];
  if (!toCommonScale(v, p)) return 0;
  Coordinate delta[6];  // adx, ady, bdx, bdy, cdx, cdy
  for (int i = 0; i < 6; ++i) addSigned(p[i], p[6 + (i % 2)], true, delta[i]);
  const Coordinate &adx = delta[0], &ady = delta[1], &bdx = delta[2], &bdy = delta[3],
                   &cdx = delta[4], &cdy = delta[5];
  Degree2 cross[3];
  crossBigInt(bdx, bdy, cdx, cdy, cross[0]);
  crossBigInt(cdx, cdy, adx, ady, cross[1]);
  crossBigInt(adx, ady, bdx, bdy, cross[2]);
  Degree4 total, partial, term;
  total.size = 0;
  for (int i = 0; i < 3; ++i) {
    Degree2 sx, sy, lift;
    multiply(delta[2 * i], delta[2 * i], sx);
    multiply(delta[2 * i + 1], delta[2 * i + 1], sy);
    addSigned(sx, sy, false, lift);
    multiply(lift, cross[i], term);
    addSigned(total, term, false, partial);
    total = partial;
  }
  return signOf(total);
}

int orient2dExact(const Point2& a, const Point2& b, const Point2& c) {
  int sign = 0;
  if (orient2dExpansion(a, b, c, sign)) return sign;
  return orient2dBigInt(a, b, c);
}

int incircleExact(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  int sign = 0;
  if (incircleExpansion(a, b, c, d, sign)) return sign;
  return incircleBigInt(a, b, c, d);
}

}  // namespace olsa::geometry::detail
