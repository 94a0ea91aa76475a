#include "inside.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <stdexcept>
#include <vector>

namespace vessel {

void points_inside(PointsView pts, TrianglesView tris, PointsView queries, int threads, std::uint8_t* out) {
  Mesh mesh = build_mesh(pts, tris);
  if (!CGAL::is_closed(mesh)) throw std::invalid_argument("inside test needs a closed mesh (it has boundary edges)");
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  Tree tree(faces(mesh).first, faces(mesh).second, mesh);
  tree.build();
  // Built before the threads start; the functor only reads it afterwards.
  CGAL::Side_of_triangle_mesh<Mesh, K> side(tree);
  parallel_for(queries.n, threads, 4096, [&](std::int64_t begin, std::int64_t end) {
    for (std::int64_t i = begin; i < end; ++i) {
      const double* q = queries.data + 3 * i;
      out[i] = side(Point(q[0], q[1], q[2])) != CGAL::ON_UNBOUNDED_SIDE ? 1 : 0;
    }
  });
}

}  // namespace vessel
