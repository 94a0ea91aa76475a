// Joining the cavity to the shell with CGAL corefinement, then repair checks.
#pragma once

#include "mesh.h"

namespace vessel {

// Closed mesh A minus closed mesh B (PMP::corefine_and_compute_difference).
// Its precondition is tested: neither operand crosses itself (in A, only pairs
// with an `a_tested` face when the mask is not empty; std::invalid_argument).
// `local` (and A of 100k faces or more): corefine only the part of A near B (two rings of faces around B's
// faces) and copy the rest, kept or dropped by parts (the same triangles as
// corefining whole meshes, in another order); whole meshes when a side test
// is degenerate. Throws std::runtime_error when CGAL reports a non-manifold result.
PlainMesh mesh_difference(PointsView a_pts, TrianglesView a_tris, PointsView b_pts, TrianglesView b_tris,
                          const std::vector<bool>& a_tested, bool local, bool a_clean = false);

}  // namespace vessel
