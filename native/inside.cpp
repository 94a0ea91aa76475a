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

void InsideTest::test_nodes(const std::int64_t* blocks, const std::int64_t* slots, std::int64_t n,
                            const std::uint8_t* need, const std::int64_t shape[3], const double origin[3], double h,
                            int B, int threads, std::uint8_t* inside, std::uint8_t* done) const {
  const auto& side = *impl_->side;
  const int N = B + 1;
  const std::int64_t NNN = static_cast<std::int64_t>(N) * N * N;
  parallel_for(n, threads, 64, [&](std::int64_t begin, std::int64_t end) {
    for (std::int64_t r = begin; r < end; ++r) {
      std::int64_t bc[3];
      block_coords(blocks[r], shape, bc);
      const std::int64_t c0 = B * bc[0], c1 = B * bc[1], c2 = B * bc[2];
      const std::uint8_t* nr = need + r * NNN;
      std::uint8_t* ir = inside + slots[r] * NNN;
      std::uint8_t* dr = done + slots[r] * NNN;
      for (int i = 0, j = 0; i < N; ++i)
        for (int a = 0; a < N; ++a)
          for (int b = 0; b < N; ++b, ++j) {
            if (!nr[j]) continue;
            // (index * h) + origin, as BlockLattice.node_points computes it.
            const Point p(static_cast<double>(c0 + i) * h + origin[0], static_cast<double>(c1 + a) * h + origin[1],
                          static_cast<double>(c2 + b) * h + origin[2]);
            ir[j] = side(p) != CGAL::ON_UNBOUNDED_SIDE ? 1 : 0;
            dr[j] = 1;
          }
    }
  });
}

void points_inside(PointsView pts, TrianglesView tris, PointsView queries, int threads, std::uint8_t* out) {
  InsideTest(pts, tris).inside(queries, threads, out);
}

}  // namespace vessel
