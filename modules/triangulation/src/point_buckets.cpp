#include "point_buckets.h"

#include "hilbert.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace olsa::triangulation {

void PointBuckets::assign(const Triangulation& tri, const std::vector<BucketPoint>& points) {
  buckets_.assign(tri.triangleSlots(), {});
  saved_count_ = 0;
  saved_stamp_.assign(tri.triangleSlots(), 0);
  point_count_ = points.size();
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!std::isfinite(points[i].s) || !std::isfinite(points[i].t))
      throw std::invalid_argument("olsa: point " + std::to_string(i) + " is not finite");
  // Locate in Hilbert order so each walk starts next to its point; buckets keep input order.
  const HilbertFrame frame(points);
  std::vector<std::uint64_t> keyed(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) keyed[i] = frame.key(points[i].site(), static_cast<std::uint32_t>(i));
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::int32_t> owner(points.size(), kNone);
  std::int32_t hint = kNone;
  for (const std::uint64_t key : keyed) {
    const std::size_t i = key & 0xFFFFFFFFu;
    const std::int32_t t = tri.locateOwner(points[i].site(), hint);
    if (t == kNone)
      throw std::invalid_argument("olsa: point " + std::to_string(i) + " lies outside the triangulated domain");
    owner[i] = hint = t;
  }
  for (std::size_t i = 0; i < points.size(); ++i) buckets_[owner[i]].push_back(points[i]);
}

void PointBuckets::prefetch(std::int32_t t) const {
  if (static_cast<std::size_t>(t) >= buckets_.size()) return;
  const auto& bucket = buckets_[t];
  const char* bytes = reinterpret_cast<const char*>(bucket.data());
  const std::size_t size = bucket.size() * sizeof(BucketPoint);
  for (std::size_t offset = 0; offset < size; offset += 64) __builtin_prefetch(bytes + offset);
}

void PointBuckets::update(Triangulation& tri) {
  if (tri.touchedTriangles().empty()) return;
  const auto& touched = tri.touchedTriangles();
  const auto slots = static_cast<std::size_t>(tri.triangleSlots());
  if (buckets_.size() < slots) buckets_.resize(slots);
  if (saved_stamp_.size() < buckets_.size()) saved_stamp_.resize(buckets_.size(), 0);
  pool_.clear();
  candidates_.clear();
  // 0. The touched buckets lie anywhere in memory (a step goes to a random place): ask for all of
  //    their cache lines at once, so the misses overlap instead of stalling one by one.
  for (const std::int32_t t : touched) prefetch(t);
  poolTouched(tri);
  buildRegion(tri);
  distributePool(tri);
  tri.markTouched();
  if (!tri.inStep()) commit();
}

// 1. Pool the points of every touched slot; the first time a slot is touched in this step its
//    bucket is swapped out intact, for rollback().
void PointBuckets::poolTouched(const Triangulation& tri) {
  const auto& touched = tri.touchedTriangles();
  const auto slots = static_cast<std::size_t>(tri.triangleSlots());
  for (const std::int32_t t : touched) {
    auto& bucket = buckets_[t];
    if (saved_stamp_[t] != step_epoch_) {
      saved_stamp_[t] = step_epoch_;
      if (saved_buckets_.size() <= saved_count_) {
        saved_buckets_.emplace_back();
        saved_slots_.emplace_back();
      }
      std::swap(saved_buckets_[saved_count_], bucket);
      saved_slots_[saved_count_] = t;
      const auto& original = saved_buckets_[saved_count_];
      pool_.insert(pool_.end(), original.begin(), original.end());
      ++saved_count_;
    } else {
      pool_.insert(pool_.end(), bucket.begin(), bucket.end());
    }
    bucket.clear();
    if (static_cast<std::size_t>(t) < slots && tri.triangleAlive(t)) candidates_.push_back(t);
  }
}

// 2. The touched triangles alive now, copied into a compact array with local adjacency: the region
//    over which distributePool() walks.
void PointBuckets::buildRegion(const Triangulation& tri) {
  const auto slots = static_cast<std::size_t>(tri.triangleSlots());
  if (region_stamp_.size() < slots) {
    region_stamp_.resize(slots, 0);
    region_index_.resize(slots, -1);
  }
  if (++region_epoch_ == 0) {
    std::fill(region_stamp_.begin(), region_stamp_.end(), 0u);
    region_epoch_ = 1;
  }
  region_.clear();
  for (const std::int32_t t : candidates_) {
    region_stamp_[t] = region_epoch_;
    region_index_[t] = static_cast<std::int32_t>(region_.size());
    RegionTriangle r;
    r.slot = t;
    for (std::int32_t i = 0; i < 3; ++i) r.corner[i] = tri.site(tri.origin(3 * t + i));
    region_.push_back(r);
  }
  for (RegionTriangle& r : region_) {
    for (std::int32_t i = 0; i < 3; ++i) {
      const std::int32_t f = tri.twin(3 * r.slot + i);
      const std::int32_t n = f == kNone ? kNone : f / 3;
      r.neighbour[i] = (n != kNone && region_stamp_[n] == region_epoch_) ? region_index_[n] : -1;
    }
  }
}

// 3. Distributes the pooled points over the region. Points come in runs from the same old triangle,
//    so a walk from the last owner ends after a step or two. The inline filter decides almost every
//    edge test; exact ties go to the triangulation's perturbed rule.
void PointBuckets::distributePool(const Triangulation& tri) {
  auto inside = [&](const RegionTriangle& r, const Point2& site, std::int32_t& exit_edge) {
    // All three filters first (no data-dependent branch between them): the common case is a
    // point decisively inside.
    const int s0 = geometry::orient2dFilter(r.corner[0], r.corner[1], site);
    const int s1 = geometry::orient2dFilter(r.corner[1], r.corner[2], site);
    const int s2 = geometry::orient2dFilter(r.corner[2], r.corner[0], site);
    if (s0 + s1 + s2 == 3) return true;  // all +1
    const int sides[3] = {s0, s1, s2};
    for (std::int32_t i = 0; i < 3; ++i) {
      const int side = sides[i] != 0 ? sides[i] : (tri.ownsPointAcross(3 * r.slot + i, site) ? 1 : -1);
      if (side < 0) {
        exit_edge = i;
        return false;
      }
    }
    return true;
  };
  std::int32_t current = 0;
  const auto region_size = static_cast<std::int32_t>(region_.size());
  for (const BucketPoint& p : pool_) {
    const Point2 site = p.site();
    std::int32_t owner = kNone;
    // Walk inside the region; the region need not be convex, so a walk that would leave it
    // falls back to scanning the region's few triangles.
    for (std::int32_t step = 0; step <= region_size; ++step) {
      std::int32_t exit_edge = -1;
      if (inside(region_[current], site, exit_edge)) {
        owner = region_[current].slot;
        break;
      }
      const std::int32_t n = region_[current].neighbour[exit_edge];
      if (n < 0) break;
      current = n;
    }
    for (std::int32_t k = 0; owner == kNone && k < region_size; ++k) {
      std::int32_t exit_edge = -1;
      if (inside(region_[k], site, exit_edge)) {
        owner = region_[k].slot;
        current = k;
      }
    }
    if (owner == kNone) throw std::logic_error("olsa: internal error: a bucketed point left its region");
    buckets_[owner].push_back(p);
  }
}

void PointBuckets::commit() {
  // The swapped-out vectors are reused by later steps; one that held a huge bucket (greedy
  // insertion's first triangles) would otherwise keep its capacity for ever.
  const std::size_t keep = 256 + 4 * point_count_ / std::max<std::size_t>(1, buckets_.size());
  for (std::size_t k = 0; k < saved_count_; ++k)
    if (saved_buckets_[k].capacity() > keep) std::vector<BucketPoint>().swap(saved_buckets_[k]);
  saved_count_ = 0;
  if (pool_.capacity() > 4 * keep) std::vector<BucketPoint>().swap(pool_);
  if (++step_epoch_ == 0) {
    std::fill(saved_stamp_.begin(), saved_stamp_.end(), 0u);
    step_epoch_ = 1;
  }
}

void PointBuckets::rollback() {
  for (std::size_t k = saved_count_; k-- > 0;) std::swap(buckets_[saved_slots_[k]], saved_buckets_[k]);
  commit();
}

void PointBuckets::compact() {
  for (auto& bucket : buckets_) bucket.shrink_to_fit();
  saved_buckets_.clear();
  saved_buckets_.shrink_to_fit();
  saved_slots_.clear();
  saved_slots_.shrink_to_fit();
  saved_count_ = 0;
  pool_.clear();
  pool_.shrink_to_fit();
}

void PointBuckets::trim() {
  for (auto& bucket : buckets_)
    if (bucket.capacity() > 2 * bucket.size() + 16) bucket.shrink_to_fit();
}

bool PointBuckets::matchesBruteForce(const Triangulation& tri, std::string* why) const {
  std::ostringstream msg;
  std::size_t total = 0;
  for (std::size_t t = 0; t < buckets_.size(); ++t) {
    const auto slot = static_cast<std::int32_t>(t);
    const bool alive = slot < tri.triangleSlots() && tri.triangleAlive(slot);
    if (!alive && !buckets_[t].empty()) {
      msg << "dead slot " << t << " holds " << buckets_[t].size() << " points";
      if (why) *why = msg.str();
      return false;
    }
    for (const BucketPoint& p : buckets_[t]) {
      const std::size_t position = total;
      ++total;
      std::int32_t owners = 0, owner = kNone;
      for (std::int32_t s = 0; s < tri.triangleSlots(); ++s)
        if (tri.triangleAlive(s) && tri.ownsPoint(s, p.site())) {
          ++owners;
          owner = s;
        }
      if (owners != 1 || owner != slot) {
        msg << "point (" << p.s << ", " << p.t << ") at position " << position << " is stored in triangle " << t << " but owned by " << owners
            << " triangles (last " << owner << ")";
        if (why) *why = msg.str();
        return false;
      }
    }
  }
  if (total != point_count_) {
    msg << total << " points stored, " << point_count_ << " assigned";
    if (why) *why = msg.str();
    return false;
  }
  return true;
}

}  // namespace olsa::triangulation
