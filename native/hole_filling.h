// Triangulation of boundary loops (PMP::triangulate_hole_polyline, Liepa / Zou et al.).
#pragma once

#include "mesh.h"

#include <array>
#include <vector>

namespace vessel {

// Triangles (indices into the loop) closing a closed polyline of `n` points.
// Throws std::runtime_error when CGAL finds no triangulation.
std::vector<std::array<std::int64_t, 3>> triangulate_loop(PointsView loop);

}  // namespace vessel
