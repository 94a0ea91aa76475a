// Plain arrays <-> CGAL Surface_mesh, shared by every capability.
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdint>
#include <vector>

namespace vessel {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

// Row-major (n, 3) views of the numpy arrays handed in by the binding layer.
struct PointsView {
  const double* data;
  std::int64_t n;
};
struct TrianglesView {
  const std::int64_t* data;
  std::int64_t n;
};

// Builds a Surface_mesh from vertex and triangle arrays. Throws
// std::invalid_argument naming the first bad triangle (index out of range,
// repeated vertex, or a face that would make the mesh non-manifold).
Mesh build_mesh(PointsView pts, TrianglesView tris);

// Number of worker threads to use: requested if > 0, else hardware concurrency.
int resolve_threads(int requested);

}  // namespace vessel
