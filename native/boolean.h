// Joining the cavity to the shell with CGAL corefinement, then repair checks.
#pragma once

#include "mesh.h"

namespace vessel {

// Closed mesh A minus closed mesh B (PMP::corefine_and_compute_difference).
// Its precondition is tested: neither operand crosses itself (in A, only pairs
// with an `a_tested` face when the mask is not empty; std::invalid_argument).
// Throws std::runtime_error when CGAL reports a non-manifold result.
PlainMesh mesh_difference(PointsView a_pts, TrianglesView a_tris, PointsView b_pts, TrianglesView b_tris,
                          const std::vector<bool>& a_tested);

}  // namespace vessel
