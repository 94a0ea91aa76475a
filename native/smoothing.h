// Bounded Laplacian smoothing of a rough surface, before its simplification into a field proxy
// (vesselcgal.proxy.smoothed_within). Plain arrays, no CGAL type.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "mesh.h"

namespace vessel {

struct Smoothing {
  std::vector<std::array<double, 3>> points;
  double largest_move = 0.0;  // the largest distance of a point from where it was
};

// `steps` Jacobi steps: each vertex not `fixed` moves halfway to the mean of its neighbours (each
// face's edges counted both ways, so an interior edge twice), then back onto the ball of radius
// `bound` around where it was. A vertex with two `line` neighbours (n x 2, -1 for none: a vertex
// on a boundary or where two face groups meet) moves so along its line, to their mean, whatever
// `fixed` says. Every step reads the previous step's points only, so the result does not depend
// on `threads`. Throws std::invalid_argument on a vertex index out of range.
Smoothing smoothed_within(PointsView pts, TrianglesView tris, const bool* fixed, const std::int64_t* line, double bound,
                          int steps, int threads);

}  // namespace vessel
