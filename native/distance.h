// Exact unsigned point-to-triangle-mesh distances with CGAL's AABB tree.
#pragma once

#include "mesh.h"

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
  std::int64_t n_vertices() const;
  // Distance along each ray (origin, non-zero direction) to its first hit of the surface, up
  // to max_t (max_t where it hits nothing before, or the direction is zero); thread-safe.
  void first_hits(PointsView origins, const double* directions, double max_t, int threads, double* t_out) const;

  // Height of each query over the surface, for a patch swept along its normals.
  // With q the closest point and v the vertex of q's triangle nearest to q:
  // distance_out = |p - q|; along = (p - q) . normals[v]; when p lies over the
  // triangle's interior (along^2 >= 0.99 |p - q|^2) height_out = sign(along) |p - q| and
  // lateral_out = 0, else height_out = along and lateral_out = the rest of |p - q|
  // (> 0: beyond the patch's border); value_out = values[v]. normals, values: per vertex.
  void heights(PointsView queries, const double* normals, const double* values, int threads, double* distance_out,
               double* height_out, double* lateral_out, double* value_out) const;
  // The same at the nodes of blocks (as in refine_blocks' lattice): node j of block blocks[r] where
  // want[r][j] and not done[slots[r]][j]; results in row slots[r] of the (slots, (B+1)^3)
  // arrays, done set. Slots must be distinct (rows are written by one thread each).
  void heights_nodes(const std::int64_t* blocks, const std::int64_t* slots, std::int64_t n, const std::uint8_t* want,
                     const std::int64_t shape[3], const double origin[3], double h, int B, const double* normals,
                     const double* values, int threads, float* distance, float* height, float* lateral, float* value,
                     std::uint8_t* done) const;

  // Narrow-band refinement of blocks of (B+1)^3 grid nodes. values, radius: (slots, (B+1)^3), C order;
  // block blocks[i] (a flat index into the block lattice of `shape`, its first node at
  // origin + h * B * coords) is stored in row slots[i]; slot_table maps every block of the lattice
  // to its row (-1: none). A node is exact where radius == 0. The others are decided coarse to fine
  // (lattices of B/2, ..., 1 cells) from intervals of their coarser neighbours (distances are
  // 1-Lipschitz, |x|^2 - D^2 is convex, and a decided node's closest point q gives D(p) <= |p - q|): exact distance when the interval meets [lo[i], hi[i]], else
  // its midpoint and half-width; the block's centre, made exact first, bounds every node (coarsest
  // lattice included). Face nodes a neighbouring block holds exactly are copied, not queried again.
  void refine_blocks(float* values, float* radius, const std::int64_t* slots, const std::int64_t* blocks,
                     std::int64_t n, const std::int64_t* slot_table, const std::int64_t shape[3],
                     const double origin[3], double h, int B, const double* lo, const double* hi, int threads,
                     std::int64_t* queries) const;

 private:
  struct Height {
    double distance, height, lateral, value;
  };
  Height height(double x, double y, double z, const double* normals, const double* values) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vessel
