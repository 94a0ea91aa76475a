// Exact unsigned point-to-triangle-mesh distances with CGAL's AABB tree.
#pragma once

#include "mesh_io.h"

namespace vessel {

// Distance from each query point to the closest point of the triangle soup
// (pts, tris); optionally also the closest points (n, 3). Triangles need not
// form a manifold. Queries are split over `threads` worker threads.
void unsigned_distance(PointsView pts, TrianglesView tris, PointsView queries, int threads,
                       double* distance_out, double* closest_out);

}  // namespace vessel
