// Self-intersection test of a triangle mesh (CGAL PMP).
#pragma once

#include "mesh.h"

#include <utility>
#include <vector>

namespace vessel {

// Pairs of face indices that intersect (sharing a vertex/edge does not count).
// At most `limit` pairs are returned (limit <= 0: all).
std::vector<std::pair<std::int64_t, std::int64_t>> self_intersecting_pairs(PointsView pts,
                                                                           TrianglesView tris,
                                                                           std::int64_t limit);

}  // namespace vessel
