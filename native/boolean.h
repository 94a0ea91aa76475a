// Joining the cavity to the shell with CGAL corefinement, then repair checks.
#pragma once

#include "mesh.h"

namespace vessel {

// Closed mesh A minus closed mesh B (PMP::corefine_and_compute_difference).
// Throws std::runtime_error when CGAL reports a non-manifold result.
PlainMesh mesh_difference(PointsView a_pts, TrianglesView a_tris, PointsView b_pts, TrianglesView b_tris);

}  // namespace vessel
