// Inside / outside of a closed triangle mesh (CGAL Side_of_triangle_mesh).
#pragma once

#include "mesh_io.h"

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

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vessel
