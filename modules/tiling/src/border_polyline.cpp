#include <olsa/tiling/border_polyline.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace olsa::tiling {

namespace {

using Index = std::int32_t;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// A move must lower the local objective by this much (relative to the points' sum of squared
/// heights, the scale of its rounding) to count.
constexpr double kMoveTolerance = 1e-13;
/// Improvement passes after each insertion (each pass visits the knots whose neighbours moved).
constexpr int kMaxPassesPerInsertion = 8;
/// A move looks this many candidates either way (a knot at the window's edge looks again in
/// the next pass), so that its cost does not grow with the interval.
constexpr std::int32_t kMoveWindow = 64;

[[noreturn]] void reject(const std::string& what) { throw std::invalid_argument("olsa: fitBorderPolyline: " + what); }

void validate(const std::vector<BorderSample>& samples, double u0, double h0, double u1, double h1,
              std::int32_t interior_knots, double min_gap, double height_prior) {
  if (!std::isfinite(u0) || !std::isfinite(u1) || !std::isfinite(h0) || !std::isfinite(h1))
    reject("non-finite end position or height");
  if (!(u0 < u1)) reject("the ends need u0 < u1");
  if (!std::isfinite(u1 - u0) || !std::isfinite(h1 - h0)) reject("the ends are too far apart to represent");
  if (interior_knots < 0) reject("negative interior_knots");
  if (!std::isfinite(min_gap) || min_gap < 0.0) reject("min_gap must be finite and >= 0");
  if (!std::isfinite(height_prior) || height_prior < 0.0) reject("height_prior must be finite and >= 0");
  for (const BorderSample& s : samples)
    if (!std::isfinite(s.u) || !std::isfinite(s.h)) reject("non-finite sample");
}

/// A sample relative to the first end (x = u - u0, y = h - h0), so that survey coordinates
/// (u ~ 5e5, h ~ 1e3) keep their small differences.
struct Point {
  double x = 0.0;
  double y = 0.0;
  double u = 0.0;  ///< the original position, which a knot on this point takes
};

/// A position a knot may take: distinct, strictly inside the ends; its samples are
/// points[first, last).
struct Candidate {
  double x = 0.0;
  double u = 0.0;
  double mean_y = 0.0;  ///< d_k of the height prior
  Index first = 0;
  Index last = 0;
};

/// A knot of the working polyline (the ends included, with candidate -1); its interval to the
/// next knot holds points[begin, next.begin).
struct Knot {
  double x = 0.0;
  double u = 0.0;
  Index candidate = -1;
  Index begin = 0;
};

/// Candidate indices [lo, hi] (empty when lo > hi).
struct Range {
  Index lo = 0;
  Index hi = -1;
};

/// The best height of a knot at one candidate with both neighbours fixed, and the objective of
/// the two intervals (plus its prior term) then.
struct LocalFit {
  double height = 0.0;
  double objective = kInfinity;
};

/// Sums over the points of an interval side in coordinates local to its fixed knot: e the
/// height above the knot, s the distance from it.
struct Moments {
  double ee = 0.0;
  double es = 0.0;
  double ss = 0.0;
  void add(double e, double s) {
    ee += e * e;
    es += e * s;
    ss += s * s;
  }
};

/// Height-independent sums over a set of points: d the distance from a reference knot, y the
/// height (relative to h0). They give the Moments for any knot height, and the hat weights'
/// share of the normal equations.
struct Sums {
  double count = 0.0;
  double y = 0.0;
  double yy = 0.0;
  double d = 0.0;
  double dd = 0.0;
  double yd = 0.0;
  void add(double height, double distance) {
    count += 1.0;
    y += height;
    yy += height * height;
    d += distance;
    dd += distance * distance;
    yd += height * distance;
  }
  void remove(double height, double distance) {
    count -= 1.0;
    y -= height;
    yy -= height * height;
    d -= distance;
    dd -= distance * distance;
    yd -= height * distance;
  }
  /// The same points, distances from the other knot of an interval of this width.
  Sums flipped(double width) const {
    return Sums{count, y, yy, count * width - d, count * width * width - 2.0 * width * d + dd, width * y - yd};
  }
  /// The moments of the heights above a knot at height h.
  Moments above(double h) const { return Moments{yy - 2.0 * h * y + count * h * h, yd - h * d, dd}; }
};

/// How many knots fit, under the gap rule, on ranges of candidates: the earliest-first chain
/// (each next candidate the first far enough) is a longest one, and so is the latest-first.
class GapChains {
 public:
  GapChains() = default;
  GapChains(const std::vector<Candidate>& candidates, double min_gap) {
    const auto n = static_cast<Index>(candidates.size());
    next_.assign(candidates.size(), n);
    previous_.assign(candidates.size(), -1);
    for (Index i = 0, j = 0; i < n; ++i) {
      j = std::max(j, i + 1);
      while (j < n && candidates[j].u - candidates[i].u < min_gap) ++j;
      next_[i] = j;
    }
    for (Index i = n - 1, j = n - 2; i >= 0; --i) {
      j = std::min(j, i - 1);
      while (j >= 0 && candidates[i].u - candidates[j].u < min_gap) --j;
      previous_[i] = j;
    }
    // The earliest-first chain over all candidates, counted up to each.
    on_chain_before_.assign(candidates.size() + 1, 0);
    for (Index i = 0, chain = 0; i < n; ++i) {
      const bool on_chain = i == chain;
      if (on_chain) chain = next_[i];
      on_chain_before_[i + 1] = on_chain_before_[i] + (on_chain ? 1 : 0);
    }
  }

  /// A lower bound of count(r), in O(1): the knots of the chain over all candidates in r.
  Index atLeast(const Range& r) const { return r.lo > r.hi ? 0 : on_chain_before_[r.hi + 1] - on_chain_before_[r.lo]; }

  /// The most knots pairwise far enough apart within the range.
  Index count(const Range& r) const {
    Index found = 0;
    for (Index at = r.lo; at <= r.hi; at = next_[at]) ++found;
    return found;
  }

  /// For each candidate c of the range, how many knots the range still holds beside a knot at
  /// c: the earliest-first chain from r.lo counts those before, the latest-first chain from
  /// r.hi those after.
  void countBeside(const Range& r, std::vector<Index>& beside) {
    const auto size = static_cast<std::size_t>(std::max<Index>(0, r.hi - r.lo + 1));
    before_.assign(size, 0);
    after_.assign(size, 0);
    beside.assign(size, 0);
    for (Index c = r.lo, chain = r.lo, found = 0; c <= r.hi; ++c) {
      if (c == chain) {
        ++found;
        chain = next_[c];
      }
      before_[c - r.lo] = found;  // the most within [r.lo, c]
    }
    for (Index c = r.hi, chain = r.hi, found = 0; c >= r.lo; --c) {
      if (c == chain) {
        ++found;
        chain = previous_[c];
      }
      after_[c - r.lo] = found;  // the most within [c, r.hi]
    }
    for (Index c = r.lo; c <= r.hi; ++c) {
      const Index left = previous_[c] >= r.lo ? before_[previous_[c] - r.lo] : 0;
      const Index right = next_[c] <= r.hi ? after_[next_[c] - r.lo] : 0;
      beside[c - r.lo] = left + right;
    }
  }

 private:
  std::vector<Index> next_;      ///< first candidate far enough after each
  std::vector<Index> previous_;  ///< last candidate far enough before each
  std::vector<Index> on_chain_before_;  ///< of the chain over all candidates: how many before each
  std::vector<Index> before_;    ///< buffers of countBeside
  std::vector<Index> after_;
};

/// Solves the symmetric tridiagonal system (diagonal, off[i] coupling i and i + 1) in place
/// into rhs (Thomas; the system is positive definite: every knot sits on a sample).
void solveTridiagonal(std::vector<double>& diagonal, const std::vector<double>& off, std::vector<double>& rhs) {
  const std::size_t n = diagonal.size();
  for (std::size_t i = 1; i < n; ++i) {
    const double factor = off[i - 1] / diagonal[i - 1];
    diagonal[i] -= factor * off[i - 1];
    rhs[i] -= factor * rhs[i - 1];
  }
  for (std::size_t i = n; i-- > 0;) {
    if (i + 1 < n) rhs[i] -= off[i] * rhs[i + 1];
    rhs[i] /= diagonal[i];
  }
}

/// The best knot to insert into an interval: where, how much it lowers the objective, and its
/// best height there.
struct Insertion {
  Index candidate = -1;
  double drop = -kInfinity;
  double height = 0.0;
};

/// An interval of the working polyline (knot k to knot k + 1).
struct Interval {
  Sums from_left;   ///< its points, distances from its left knot
  Sums from_right;  ///< its points, distances from its right knot
  Range range;             ///< the candidates a knot inside may take
  Index capacity = -1;     ///< how many knots still fit inside (-1: not counted yet)
  Insertion best;          ///< the best insertion
  Insertion best_keeping;  ///< the best one that leaves capacity - 1 knots room beside it
  bool keeping_known = false;  ///< whether best_keeping was evaluated (needed only when tight)
  bool evaluated = false;      ///< whether the insertions were evaluated since it was made
  std::int64_t round = -1;     ///< the insertion round they were last evaluated in
  double straight = 0.0;       ///< the straight piece's residual when they were evaluated
};

/// The fit itself: the points, the candidates, the working polyline and reused buffers.
class BorderFitter {
 public:
  BorderFitter(const std::vector<BorderSample>& samples, double u0, double h0, double u1, double h1,
               double min_gap, double height_prior)
      : u0_(u0), u1_(u1), length_(u1 - u0), min_gap_(min_gap), prior_(height_prior) {
    collectPoints(samples, h0);
    collectCandidates();
    chains_ = GapChains(candidates_, min_gap_);
    knots_ = {Knot{0.0, u0_, -1, 0}, Knot{length_, u1_, -1, static_cast<Index>(points_.size())}};
    heights_ = {0.0, h1 - h0};
    intervals_.assign(1, Interval{});
    setUpInterval(0);
  }

  /// Inserts knots one by one up to min(interior_knots, what the gap rule admits), each
  /// followed by moves of the knots around it. The fit for k knots passes through the fit for
  /// fewer, which is what makes more knots never worse (without a prior).
  void fit(std::int32_t interior_knots) {
    target_ = std::min(interior_knots, capacityOf(0));
    while (interiorCount() < target_) {
      const Index inserted = insertBestKnot();
      if (inserted < 0) break;  // not expected: the capacity bookkeeping keeps the target reachable
      solveHeights();
      improveAround(inserted);
    }
  }

  /// Interior knot positions (original u) and heights relative to h0.
  std::vector<double> interiorPositions() const {
    std::vector<double> u;
    for (std::size_t k = 1; k + 1 < knots_.size(); ++k) u.push_back(knots_[k].u);
    return u;
  }
  std::vector<double> interiorHeights() const {
    return std::vector<double>(heights_.begin() + 1, heights_.end() - 1);
  }

 private:
  Index interiorCount() const { return static_cast<Index>(knots_.size()) - 2; }
  Index intervalCount() const { return static_cast<Index>(intervals_.size()); }

  void collectPoints(const std::vector<BorderSample>& samples, double h0) {
    for (const BorderSample& s : samples)
      if (s.u >= u0_ && s.u <= u1_) points_.push_back(Point{s.u - u0_, s.h - h0, s.u});
    // A total order, so the fit does not depend on the samples' order.
    std::sort(points_.begin(), points_.end(),
              [](const Point& a, const Point& b) { return std::tie(a.x, a.u, a.y) < std::tie(b.x, b.u, b.y); });
  }

  /// One candidate per distinct x strictly inside the ends (in u as well as in x).
  void collectCandidates() {
    const auto n = static_cast<Index>(points_.size());
    for (Index first = 0, last = 0; first < n; first = last) {
      double sum = 0.0;
      for (last = first; last < n && points_[last].x == points_[first].x; ++last) sum += points_[last].y;
      const Point& p = points_[first];
      if (p.x > 0.0 && p.x < length_ && p.u > u0_ && p.u < u1_)
        candidates_.push_back(Candidate{p.x, p.u, sum / (last - first), first, last});
    }
  }

  Knot knotAt(Index c) const {
    const Candidate& cand = candidates_[c];
    return Knot{cand.x, cand.u, c, cand.first};
  }

  /// The gap rule between two neighbouring knot positions.
  bool farEnough(double left_x, double left_u, double right_x, double right_u) const {
    return right_x > left_x && right_u - left_u >= min_gap_;
  }

  /// The candidates a knot between `left` and `right` may take.
  Range admissibleBetween(const Knot& left, const Knot& right) const {
    const auto first = std::partition_point(candidates_.begin(), candidates_.end(), [&](const Candidate& c) {
      return !farEnough(left.x, left.u, c.x, c.u);
    });
    const auto end = std::partition_point(first, candidates_.end(), [&](const Candidate& c) {
      return farEnough(c.x, c.u, right.x, right.u);
    });
    return Range{static_cast<Index>(first - candidates_.begin()), static_cast<Index>(end - candidates_.begin()) - 1};
  }

  /// How many knots still fit inside interval k (counted when first needed).
  Index capacityOf(Index k) {
    Interval& interval = intervals_[k];
    if (interval.capacity < 0) interval.capacity = chains_.count(interval.range);
    return interval.capacity;
  }

  /// Whether the target needs every knot that still fits (then no step may cost room). The
  /// cheap lower bound of the room usually settles it.
  bool tight() {
    const Index needed = target_ - interiorCount();
    Index room = 0;
    for (const Interval& interval : intervals_) room += chains_.atLeast(interval.range);
    if (room > needed) return false;
    room = 0;
    for (Index k = 0; k < intervalCount(); ++k) room += capacityOf(k);
    return room <= needed;
  }

  /// Sums interval k's points afresh (for an interval an insertion made).
  void setUpInterval(Index k) {
    Interval& interval = intervals_[k];
    const Knot& a = knots_[k];
    const Knot& b = knots_[k + 1];
    interval = Interval{};
    for (Index p = a.begin; p < b.begin; ++p) {
      interval.from_left.add(points_[p].y, points_[p].x - a.x);
      interval.from_right.add(points_[p].y, b.x - points_[p].x);
    }
    interval.range = admissibleBetween(a, b);
  }

  /// Fills local_ for the candidates r (between knots `left` and `right`, those two fixed):
  /// the best height at each and the objective of the points in between (plus its prior).
  /// Returns the residual sum of squares of the straight piece from `left` to `right`.
  double fitLocally(Index left, Index right, const Range& r) {
    const Knot& a = knots_[left];
    const Knot& b = knots_[right];
    const double ha = heights_[left];
    const double hb = heights_[right];
    const auto size = static_cast<std::size_t>(std::max<Index>(0, r.hi - r.lo + 1));
    right_side_.resize(size);
    local_.resize(size);
    // Points right of each candidate, swept from the right knot.
    Moments side;
    Index p = b.begin;
    for (Index c = r.hi; c >= r.lo; --c) {
      for (; p > candidates_[c].last; --p) side.add(points_[p - 1].y - hb, b.x - points_[p - 1].x);
      right_side_[c - r.lo] = side;
    }
    side = Moments{};
    p = a.begin;
    for (Index c = r.lo; c <= r.hi; ++c) {
      for (; p < candidates_[c].last; ++p) side.add(points_[p].y - ha, points_[p].x - a.x);
      local_[c - r.lo] = bestHeight(side, right_side_[c - r.lo], candidates_[c].x - a.x, b.x - candidates_[c].x, ha,
                                    hb, candidates_[c].mean_y);
    }
    for (; p < b.begin; ++p) side.add(points_[p].y - ha, points_[p].x - a.x);
    const double width = b.x - a.x;
    const double g = hb - ha;
    return side.ee - 2.0 * g * side.es / width + g * g * side.ss / (width * width);
  }

  /// Minimizes over z: left side (e - (z - ha) s / wl)^2 + right side (f - (z - hb) r / wr)^2
  /// + prior (z - d)^2, a quadratic in z.
  LocalFit bestHeight(const Moments& l, const Moments& r, double wl, double wr, double ha, double hb,
                      double d) const {
    const double inverse = 1.0 / (wl * wr);
    const double il = wr * inverse;  // 1 / wl
    const double ir = wl * inverse;  // 1 / wr
    const double alpha = l.ss * il * il;
    const double beta = l.es * il;
    const double gamma = r.ss * ir * ir;
    const double delta = r.es * ir;
    const double z = (beta + delta + alpha * ha + gamma * hb + prior_ * d) / (alpha + gamma + prior_);
    const double g = z - ha;
    const double q = z - hb;
    const double objective = l.ee + r.ee - 2.0 * g * beta + g * g * alpha - 2.0 * q * delta + q * q * gamma +
                             prior_ * (z - d) * (z - d);
    return LocalFit{z, objective};
  }

  /// Evaluates the insertions into interval k with the current heights; also those that keep
  /// the capacity if `keeping`.
  void evaluateInsertions(Index k, bool keeping) {
    Interval& interval = intervals_[k];
    const Range r = interval.range;
    interval.best = Insertion{};
    interval.best_keeping = Insertion{};
    interval.keeping_known = keeping;
    interval.evaluated = true;
    interval.round = round_;
    interval.straight = straightResidual(k);
    if (r.lo > r.hi) return;
    const double straight = fitLocally(k, k + 1, r);
    if (keeping) chains_.countBeside(r, beside_);
    for (Index c = r.lo; c <= r.hi; ++c) {
      const LocalFit& fit = local_[c - r.lo];
      const double drop = straight - fit.objective;
      if (drop > interval.best.drop) interval.best = Insertion{c, drop, fit.height};
      if (keeping && drop > interval.best_keeping.drop && beside_[c - r.lo] + 1 >= capacityOf(k))
        interval.best_keeping = Insertion{c, drop, fit.height};
    }
  }

  /// The residual sum of squares of interval k's straight piece, from its sums.
  double straightResidual(Index k) const {
    const double width = knots_[k + 1].x - knots_[k].x;
    const double g = heights_[k + 1] - heights_[k];
    const Moments m = intervals_[k].from_left.above(heights_[k]);
    return m.ee - 2.0 * g * m.es / width + g * g * m.ss / (width * width);
  }

  /// How interval k ranks for the next insertion: unknown ones first, then by the drop, as
  /// evaluated this round or else estimated: the share of the straight piece's residual it
  /// removed when last evaluated, of that residual now (which follows moved knots and heights).
  double rank(Index k, bool tight) const {
    const Interval& interval = intervals_[k];
    if (!interval.evaluated || (tight && !interval.keeping_known)) return kInfinity;
    const Insertion& insertion = tight ? interval.best_keeping : interval.best;
    if (insertion.candidate < 0) return -kInfinity;
    if (interval.round == round_ || !(interval.straight > 0.0)) return insertion.drop;
    return straightResidual(k) * (insertion.drop / interval.straight);
  }

  /// Inserts the knot that lowers the objective most (keeping the target reachable); returns
  /// its index, or -1 if no interval takes one. Lazily: the top-ranked interval is evaluated
  /// with the heights of now until the top one is up to date.
  Index insertBestKnot() {
    const bool tight = this->tight();
    ++round_;
    for (;;) {
      Index chosen = -1;
      double top = -kInfinity;
      for (Index k = 0; k < intervalCount(); ++k)
        if (const double estimate = rank(k, tight); estimate > top) {
          top = estimate;
          chosen = k;
        }
      if (chosen < 0) return -1;
      if (intervals_[chosen].round != round_) {
        evaluateInsertions(chosen, tight);
        continue;
      }
      const Insertion insertion = tight ? intervals_[chosen].best_keeping : intervals_[chosen].best;
      const Index at = chosen + 1;
      knots_.insert(knots_.begin() + at, knotAt(insertion.candidate));
      heights_.insert(heights_.begin() + at, insertion.height);
      intervals_.insert(intervals_.begin() + at, Interval{});
      setUpInterval(chosen);
      setUpInterval(at);
      return at;
    }
  }

  /// Moves the points [from, to) from the right sums to the left ones (both about knot k's
  /// neighbours: left from knot k - 1, right from knot k + 1).
  void shiftLeft(Index k, Index from, Index to, Sums& left, Sums& right) const {
    const double xa = knots_[k - 1].x;
    const double xb = knots_[k + 1].x;
    for (Index p = from; p < to; ++p) {
      left.add(points_[p].y, points_[p].x - xa);
      right.remove(points_[p].y, xb - points_[p].x);
    }
  }
  /// Moves the points [from, to) from the left sums to the right ones.
  void shiftRight(Index k, Index from, Index to, Sums& left, Sums& right) const {
    const double xa = knots_[k - 1].x;
    const double xb = knots_[k + 1].x;
    for (Index p = to; p-- > from;) {
      left.remove(points_[p].y, points_[p].x - xa);
      right.add(points_[p].y, xb - points_[p].x);
    }
  }

  /// Fills local_ for the candidates w around knot k (its neighbours fixed), from the sums of
  /// its two intervals with the points between the knot and each candidate moved across.
  void fitAround(Index k, const Range& w) {
    const Knot& a = knots_[k - 1];
    const Knot& b = knots_[k + 1];
    const double ha = heights_[k - 1];
    const double hb = heights_[k + 1];
    local_.resize(static_cast<std::size_t>(w.hi - w.lo + 1));
    auto evaluate = [&](Index c, const Sums& left, const Sums& right) {
      const Candidate& cand = candidates_[c];
      local_[c - w.lo] = bestHeight(left.above(ha), right.above(hb), cand.x - a.x, b.x - cand.x, ha, hb, cand.mean_y);
    };
    Sums left = intervals_[k - 1].from_left;
    Sums right = intervals_[k].from_right;
    for (Index c = knots_[k].candidate, p = knots_[k].begin; c <= w.hi; p = candidates_[c++].last) {
      shiftLeft(k, p, candidates_[c].last, left, right);
      evaluate(c, left, right);
    }
    left = intervals_[k - 1].from_left;
    right = intervals_[k].from_right;
    for (Index c = knots_[k].candidate - 1, p = knots_[k].begin; c >= w.lo; p = candidates_[c--].last) {
      shiftRight(k, candidates_[c].last, p, left, right);
      evaluate(c, left, right);
    }
  }

  /// Puts knot k at candidate c, updating its two intervals' sums by the points that change
  /// sides (an exact recount happens whenever a knot is inserted next to them).
  void placeKnot(Index k, Index c) {
    Sums left = intervals_[k - 1].from_left;
    Sums right = intervals_[k].from_right;
    const Index from = knots_[k].begin;
    const Index to = candidates_[c].first;
    if (to > from) shiftLeft(k, from, to, left, right);
    else shiftRight(k, to, from, left, right);
    knots_[k] = knotAt(c);
    for (const Index i : {k - 1, k}) {
      Interval& interval = intervals_[i];
      interval.range = admissibleBetween(knots_[i], knots_[i + 1]);
      interval.capacity = -1;
      if (interval.best.candidate < 0) interval.evaluated = false;  // it may take one now
    }
    intervals_[k - 1].from_left = left;
    intervals_[k - 1].from_right = left.flipped(knots_[k].x - knots_[k - 1].x);
    intervals_[k].from_right = right;
    intervals_[k].from_left = right.flipped(knots_[k + 1].x - knots_[k].x);
  }

  /// Moves knot k to the best candidate near it between its neighbours if that lowers the
  /// objective (and keeps the target reachable); returns whether it moved.
  bool moveKnot(Index k) {
    const Index current = knots_[k].candidate;
    const Range r = admissibleBetween(knots_[k - 1], knots_[k + 1]);
    const Range w{std::max(r.lo, current - kMoveWindow), std::min(r.hi, current + kMoveWindow)};
    fitAround(k, w);
    // Tight: the move must not cost room the target needs.
    const bool tight = this->tight();
    if (tight) chains_.countBeside(r, beside_);
    const Index room = tight ? capacityOf(k - 1) + capacityOf(k) : 0;
    Index best = current;
    for (Index c = w.lo; c <= w.hi; ++c) {
      if (local_[c - w.lo].objective >= local_[best - w.lo].objective) continue;
      if (tight && beside_[c - r.lo] < room) continue;
      best = c;
    }
    if (best == current) return false;
    const double scale = intervals_[k - 1].from_left.yy + intervals_[k].from_right.yy;
    if (local_[best - w.lo].objective >= local_[current - w.lo].objective - kMoveTolerance * scale) return false;
    heights_[k] = local_[best - w.lo].height;
    placeKnot(k, best);
    return true;
  }

  /// Passes over the knots whose neighbourhood changed, starting around knot `inserted`, each
  /// followed by an exact height solve.
  void improveAround(Index inserted) {
    const auto n = static_cast<Index>(knots_.size());
    dirty_.assign(knots_.size(), 0);
    for (Index k = std::max<Index>(1, inserted - 1); k <= std::min(n - 2, inserted + 1); ++k) dirty_[k] = 1;
    for (int pass = 0; pass < kMaxPassesPerInsertion; ++pass) {
      bool moved = false;
      for (Index k = 1; k + 1 < n; ++k) {
        if (!dirty_[k]) continue;
        dirty_[k] = 0;
        const Index from = knots_[k].candidate;
        if (!moveKnot(k)) continue;
        moved = true;
        if (std::abs(knots_[k].candidate - from) == kMoveWindow) dirty_[k] = 1;  // it may go on
        if (k > 1) dirty_[k - 1] = 1;
        if (k + 2 < n) dirty_[k + 1] = 1;
      }
      if (!moved) return;
      solveHeights();
    }
  }

  /// The interior heights minimizing residuals plus prior for the current positions (the end
  /// heights fixed): a tridiagonal system, unknown i for knot i + 1.
  void solveHeights() {
    const auto n = static_cast<std::size_t>(interiorCount());
    if (n == 0) return;
    diagonal_.assign(n, prior_);
    off_.assign(n, 0.0);
    rhs_.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) rhs_[i] = prior_ * candidates_[knots_[i + 1].candidate].mean_y;
    for (std::size_t k = 0; k <= n; ++k) addInterval(k, n);
    solveTridiagonal(diagonal_, off_, rhs_);
    std::copy(rhs_.begin(), rhs_.end(), heights_.begin() + 1);
  }

  /// Interval k's share of the normal equations: its points' hat weights (1 - t, t) times each
  /// other and the heights (unknown i is knot i + 1; the fixed ends go to the right-hand side).
  void addInterval(std::size_t k, std::size_t n) {
    const Interval& interval = intervals_[k];
    const double width = knots_[k + 1].x - knots_[k].x;
    const double square = width * width;
    const double left_left = interval.from_right.dd / square;
    const double right_right = interval.from_left.dd / square;
    const double left_right = (width * interval.from_left.d - interval.from_left.dd) / square;
    const bool left_free = k >= 1;
    const bool right_free = k + 1 <= n;
    if (left_free) {
      diagonal_[k - 1] += left_left;
      rhs_[k - 1] += interval.from_right.yd / width;
    }
    if (right_free) {
      diagonal_[k] += right_right;
      rhs_[k] += interval.from_left.yd / width;
    }
    if (left_free && right_free) off_[k - 1] += left_right;
    else if (right_free) rhs_[k] -= left_right * heights_[k];  // the fixed start
    else rhs_[k - 1] -= left_right * heights_[k + 1];           // the fixed end
  }

  double u0_;
  double u1_;
  double length_;
  double min_gap_;
  double prior_;
  Index target_ = 0;
  std::int64_t round_ = 0;  ///< insertions so far
  std::vector<Point> points_;
  std::vector<Candidate> candidates_;
  GapChains chains_;
  std::vector<Knot> knots_;
  std::vector<double> heights_;  ///< of knots_, relative to h0
  std::vector<Interval> intervals_;
  // Reused buffers.
  std::vector<Moments> right_side_;
  std::vector<LocalFit> local_;
  std::vector<Index> beside_;
  std::vector<char> dirty_;
  std::vector<double> diagonal_;
  std::vector<double> off_;
  std::vector<double> rhs_;
};

BorderPolyline straightSegment(double u0, double h0, double u1, double h1) {
  BorderPolyline line;
  line.u = {u0, u1};
  line.h = {h0, h1};
  return line;
}

/// The knots moved onto the straight segment (the fallback when the fit does not beat it).
BorderPolyline knotsOnSegment(const BorderPolyline& fitted) {
  BorderPolyline line = fitted;
  const double u0 = fitted.u.front();
  const double h0 = fitted.h.front();
  const double slope = (fitted.h.back() - h0) / (fitted.u.back() - u0);
  for (std::size_t k = 1; k + 1 < line.u.size(); ++k) line.h[k] = h0 + slope * (line.u[k] - u0);
  return line;
}

}  // namespace

BorderPolyline fitBorderPolyline(const std::vector<BorderSample>& samples, double u0, double h0, double u1,
                                 double h1, std::int32_t interior_knots, double min_gap, double height_prior) {
  validate(samples, u0, h0, u1, h1, interior_knots, min_gap, height_prior);
  BorderFitter fitter(samples, u0, h0, u1, h1, min_gap, height_prior);
  fitter.fit(interior_knots);

  BorderPolyline fitted;
  fitted.u.push_back(u0);
  fitted.h.push_back(h0);
  const std::vector<double> positions = fitter.interiorPositions();
  const std::vector<double> heights = fitter.interiorHeights();
  for (std::size_t k = 0; k < positions.size(); ++k) {
    fitted.u.push_back(positions[k]);
    fitted.h.push_back(h0 + heights[k]);
  }
  fitted.u.push_back(u1);
  fitted.h.push_back(h1);
  fitted.error = polylineError(fitted, samples);

  // Never worse than the straight segment (the prior or rounding could make it so).
  BorderPolyline line = straightSegment(u0, h0, u1, h1);
  line.error = polylineError(line, samples);
  if (fitted.error <= line.error) return fitted;
  BorderPolyline on_line = knotsOnSegment(fitted);
  on_line.error = polylineError(on_line, samples);
  return on_line.error <= line.error ? on_line : line;
}

double evaluatePolyline(const BorderPolyline& polyline, double u) {
  const std::vector<double>& us = polyline.u;
  const std::vector<double>& hs = polyline.h;
  if (us.empty()) return 0.0;
  if (u <= us.front()) return hs.front();
  if (u >= us.back()) return hs.back();
  const auto right = static_cast<std::size_t>(std::upper_bound(us.begin(), us.end(), u) - us.begin());
  const std::size_t left = right - 1;
  const double t = (u - us[left]) / (us[right] - us[left]);
  return hs[left] + (hs[right] - hs[left]) * t;
}

double polylineError(const BorderPolyline& polyline, const std::vector<BorderSample>& samples) {
  if (polyline.u.empty()) return 0.0;
  double error = 0.0;
  for (const BorderSample& s : samples) {
    if (s.u < polyline.u.front() || s.u > polyline.u.back()) continue;
    const double r = s.h - evaluatePolyline(polyline, s.u);
    error += r * r;
  }
  return error;
}

}  // namespace olsa::tiling
