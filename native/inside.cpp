#include "inside.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <stdexcept>
#include <vector>

namespace vessel {
namespace {
using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
}  // namespace

struct InsideTest::Impl {
  Mesh mesh;
  std::unique_ptr<Tree> tree;
  std::unique_ptr<CGAL::Side_of_triangle_mesh<Mesh, K>> side;
};

InsideTest::InsideTest(PointsView pts, TrianglesView tris) : impl_(new Impl) {
  impl_->mesh = build_mesh(pts, tris);
  if (!CGAL::is_closed(impl_->mesh))
    throw std::invalid_argument("inside test needs a closed mesh (it has boundary edges)");
  Mesh& mesh = impl_->mesh;
  impl_->tree.reset(new Tree(faces(mesh).first, faces(mesh).second, mesh));
  impl_->tree->build();
  // Built before the threads start; the functor only reads it afterwards.
  impl_->side.reset(new CGAL::Side_of_triangle_mesh<Mesh, K>(*impl_->tree));
}

InsideTest::~InsideTest() = default;

void InsideTest::inside(PointsView queries, int threads, std::uint8_t* out) const {
  const auto& side = *impl_->side;
  parallel_for(queries.n, threads, 4096, [&](std::int64_t begin, std::int64_t end) {
    for (std::int64_t i = begin; i < end; ++i) {
      const double* q = queries.data + 3 * i;
      out[i] = side(Point(q[0], q[1], q[2])) != CGAL::ON_UNBOUNDED_SIDE ? 1 : 0;
    }
  });
}

void points_inside(PointsView pts, TrianglesView tris, PointsView queries, int threads, std::uint8_t* out) {
  InsideTest(pts, tris).inside(queries, threads, out);
}

}  // namespace vessel
