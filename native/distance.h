// Exact unsigned point-to-triangle-mesh distances with CGAL's AABB tree.
#pragma once

#include "mesh_io.h"

#include <memory>

namespace vessel {

// Distance from each query point to the closest point of the triangle soup
// (pts, tris); optionally also the closest points (n, 3). Triangles need not
// form a manifold. Queries are split over `threads` worker threads.
void unsigned_distance(PointsView pts, TrianglesView tris, PointsView queries, int threads,
                       double* distance_out, double* closest_out);

// An AABB tree over a triangle soup, built once and queried many times (the
// distance surface E is asked again for every band of k).
class DistanceTree {
 public:
  DistanceTree(PointsView pts, TrianglesView tris);
  ~DistanceTree();
  DistanceTree(const DistanceTree&) = delete;
  DistanceTree& operator=(const DistanceTree&) = delete;
  // distance_out[i] = distance of queries[i] to the soup, closest_out (n, 3) the
  // closest points when not null; thread-safe.
  void distances(PointsView queries, int threads, double* distance_out, double* closest_out = nullptr) const;
  std::int64_t n_triangles() const;

  // Narrow-band refinement of blocks of (B+1)^3 grid nodes (values, radius: (n, (B+1)^3), C order;
  // block i's first node at origin + h * corners[i]). A node is exact where radius == 0. The others
  // are decided coarse to fine (lattices of B/2, ..., 1 cells): the node's interval from the corners
  // of its coarser cell, [max(v - r) - d, min(v + r) + d] (distances are 1-Lipschitz), decides:
  // exact distance when it meets [lo[i], hi[i]], else its midpoint and half-width. Nodes of the
  // coarsest lattice with radius != 0 are always made exact.
  void refine_blocks(float* values, float* radius, const std::int64_t* corners, std::int64_t n, const double origin[3],
                     double h, int B, const double* lo, const double* hi, int threads,
                     std::int64_t* queries) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vessel
