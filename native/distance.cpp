#include "distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace vessel {
namespace {

using Triangle = K::Triangle_3;
using TriangleIt = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, TriangleIt>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

}  // namespace

void unsigned_distance(PointsView pts, TrianglesView tris, PointsView queries, int threads,
                       double* distance_out, double* closest_out) {
  if (tris.n == 0) throw std::invalid_argument("mesh has no triangles");
  // A soup of triangles, not a Surface_mesh: the distance surface may be
  // non-manifold (e.g. a shell plus hole caps) and that is fine here.
  std::vector<Triangle> soup;
  soup.reserve(static_cast<std::size_t>(tris.n));
  for (std::int64_t f = 0; f < tris.n; ++f) {
    const std::int64_t* t = tris.data + 3 * f;
    Point p[3];
    for (int c = 0; c < 3; ++c) {
      if (t[c] < 0 || t[c] >= pts.n)
        throw std::invalid_argument("triangle " + std::to_string(f) + " references vertex " +
                                    std::to_string(t[c]) + " out of range");
      const double* v = pts.data + 3 * t[c];
      if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
        throw std::invalid_argument("vertex " + std::to_string(t[c]) + " is not finite");
      p[c] = Point(v[0], v[1], v[2]);
    }
    Triangle tri(p[0], p[1], p[2]);
    if (!tri.is_degenerate()) soup.push_back(tri);  // degenerate ones add no surface
  }
  if (soup.empty()) throw std::invalid_argument("mesh has only degenerate triangles");

  Tree tree(soup.begin(), soup.end());
  tree.build();
  // Must happen before the threads start: it builds the search structure lazily otherwise.
  tree.accelerate_distance_queries();

  const int n_threads = std::max(1, std::min<int>(resolve_threads(threads),
                                                  static_cast<int>(queries.n / 1024 + 1)));
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n_threads));
  auto work = [&](int tid) {
    try {
      const std::int64_t begin = queries.n * tid / n_threads;
      const std::int64_t end = queries.n * (tid + 1) / n_threads;
      for (std::int64_t i = begin; i < end; ++i) {
        const double* q = queries.data + 3 * i;
        Point qp(q[0], q[1], q[2]);
        Point c = tree.closest_point(qp);
        distance_out[i] = std::sqrt(CGAL::squared_distance(qp, c));
        if (closest_out) {
          closest_out[3 * i] = c.x();
          closest_out[3 * i + 1] = c.y();
          closest_out[3 * i + 2] = c.z();
        }
      }
    } catch (...) {
      errors[static_cast<std::size_t>(tid)] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < n_threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (auto& th : pool) th.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace vessel
