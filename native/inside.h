// Inside / outside of a closed triangle mesh (CGAL Side_of_triangle_mesh).
#pragma once

#include "mesh.h"

#include <memory>

namespace vessel {

// out[i] = 1 where queries[i] is inside or on the closed mesh, else 0.
// Throws std::invalid_argument when the mesh is not closed.
void points_inside(PointsView pts, TrianglesView tris, PointsView queries, int threads, std::uint8_t* out);

// The same test with its mesh and AABB tree built once (B_inner is asked per band).
class InsideTest {
 public:
  InsideTest(PointsView pts, TrianglesView tris);
  ~InsideTest();
  InsideTest(const InsideTest&) = delete;
  InsideTest& operator=(const InsideTest&) = delete;
  void inside(PointsView queries, int threads, std::uint8_t* out) const;
  // Grid nodes by block: for row r (block blocks[r] of a lattice of `shape` blocks of B cells,
  // its first node at origin + h * B * coords) and every node j of its (B+1)^3 with need[r][j],
  // inside[slots[r]][j] = the test and done[slots[r]][j] = 1. Slots must be distinct.
  void test_nodes(const std::int64_t* blocks, const std::int64_t* slots, std::int64_t n, const std::uint8_t* need,
                  const std::int64_t shape[3], const double origin[3], double h, int B, int threads,
                  std::uint8_t* inside, std::uint8_t* done) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vessel
