// Inside / outside of a closed triangle mesh (CGAL Side_of_triangle_mesh).
#pragma once

#include "mesh_io.h"

namespace vessel {

// out[i] = 1 where queries[i] is inside or on the closed mesh, else 0.
// Throws std::invalid_argument when the mesh is not closed.
void points_inside(PointsView pts, TrianglesView tris, PointsView queries, int threads, std::uint8_t* out);

}  // namespace vessel
