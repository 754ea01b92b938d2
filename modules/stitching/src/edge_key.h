#pragma once
// Edges of a triangle set as 64-bit keys (private to the stitching module): a directed edge a -> b,
// and an undirected one (its smaller vertex first).
#include <cstdint>
#include <utility>

namespace olsa::stitching::detail {

inline std::uint64_t directedKey(std::int32_t a, std::int32_t b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}
inline std::uint64_t edgeKey(std::int32_t a, std::int32_t b) { return a < b ? directedKey(a, b) : directedKey(b, a); }

}  // namespace olsa::stitching::detail
