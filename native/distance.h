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
  // distance_out[i] = distance of queries[i] to the soup; thread-safe.
  void distances(PointsView queries, int threads, double* distance_out) const;
  std::int64_t n_triangles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vessel
