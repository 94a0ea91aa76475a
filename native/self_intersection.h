// Self-intersection test of a triangle mesh: CGAL box intersection + CGAL's exact predicates.
#pragma once

#include "mesh.h"

#include <utility>
#include <vector>

namespace vessel {

// Pairs of face indices that intersect (sharing a vertex or an edge does not
// count; a degenerate face is reported as the pair (f, f)), with the same
// tests as PMP::self_intersections, on the index arrays directly.
//
// `tested` (size tris.n, or empty: every face) marks the faces to test: pairs of
// two unmarked faces are skipped, so a region known not to cross itself (S's
// triangles, already tested) costs only its boxes. At most `limit` pairs
// (<= 0: all), sorted. The pair tests run on `threads` threads; the result
// does not depend on their number.
// `found`, when given, is set to 1 as soon as a first crossing pair is found, while the
// test goes on: a caller on another thread may read it to stop work that assumed none.
// Throws std::invalid_argument on an index out of range, a repeated vertex or a
// directed edge used twice (as building a Surface_mesh would).
std::vector<std::pair<std::int64_t, std::int64_t>> self_intersecting_pairs(PointsView pts, TrianglesView tris,
                                                                           const std::vector<bool>& tested,
                                                                           std::int64_t limit, int threads,
                                                                           std::uint8_t* found = nullptr);

// For each triangle of mesh M: the triangle of mesh S with the same corners, by exact
// vertex coordinates (any rotation of its corners, either orientation), or -1 (the first
// such triangle of S, should S repeat one).
std::vector<std::int64_t> triangles_also_in(PointsView m_pts, TrianglesView m_tris, PointsView s_pts, TrianglesView s_tris);

}  // namespace vessel
