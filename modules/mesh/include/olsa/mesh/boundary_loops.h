#pragma once
// The boundary loops of a triangle set.

#include <olsa/mesh/edge_table.h>

#include <cstdint>
#include <vector>

namespace olsa::mesh {

/// The boundary loops of a triangle set: each loop follows the boundary edges (edges in exactly
/// one triangle, see edge_table.h) in the direction they have in their triangle, so a
/// counter-clockwise disk gives a counter-clockwise loop. At a vertex where several loops touch,
/// a loop goes on along the boundary edge met first when turning around the vertex through the
/// triangles of the edge it arrived by, so touching loops stay apart; where that turn meets a
/// non-manifold edge, any unused boundary edge leaving the vertex. Where the boundary cannot be
/// followed (inconsistent orientation), the loop is an open chain.
std::vector<std::vector<std::int32_t>> boundaryLoops(const std::vector<Triangle>& triangles);

}  // namespace olsa::mesh
