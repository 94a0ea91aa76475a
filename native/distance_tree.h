// The AABB tree behind DistanceTree, shared by distance.cpp (queries) and
// band.cpp (the narrow-band refinement); not part of the binding layer's API.
#pragma once

#include "distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <array>
#include <vector>

namespace vessel {

using Triangle = K::Triangle_3;
using TriangleIt = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, TriangleIt>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

struct DistanceTree::Impl {
  std::vector<Triangle> soup;
  // The mesh's vertex indices of each soup triangle (degenerate ones are left out).
  std::vector<std::array<std::int64_t, 3>> corners;
  std::int64_t n_vertices = 0;
  Tree tree;
};

}  // namespace vessel
