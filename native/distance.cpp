#include "distance.h"
#include "distance_tree.h"

#include <boost/variant/get.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace vessel {
namespace {

// A soup of triangles, not a Surface_mesh: the distance surface may be
// non-manifold (e.g. a shell plus hole caps) and that is fine here.
std::vector<Triangle> triangle_soup(PointsView pts, TrianglesView tris,
                                    std::vector<std::array<std::int64_t, 3>>* corners) {
  if (tris.n == 0) throw std::invalid_argument("mesh has no triangles");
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
    if (tri.is_degenerate()) continue;  // adds no surface
    soup.push_back(tri);
    corners->push_back({t[0], t[1], t[2]});
  }
  if (soup.empty()) throw std::invalid_argument("mesh has only degenerate triangles");
  return soup;
}

}  // namespace


DistanceTree::DistanceTree(PointsView pts, TrianglesView tris) : impl_(new Impl) {
  impl_->soup = triangle_soup(pts, tris, &impl_->corners);
  impl_->n_vertices = pts.n;
  impl_->tree.insert(impl_->soup.begin(), impl_->soup.end());
  impl_->tree.build();
  // Must happen before any thread queries: it builds the search structure lazily otherwise.
  impl_->tree.accelerate_distance_queries();
}

DistanceTree::~DistanceTree() = default;

std::int64_t DistanceTree::n_vertices() const { return impl_->n_vertices; }

std::int64_t DistanceTree::n_triangles() const { return static_cast<std::int64_t>(impl_->soup.size()); }

void DistanceTree::distances(PointsView queries, int threads, double* distance_out, double* closest_out) const {
  const Tree& tree = impl_->tree;
  const TriangleIt first = impl_->soup.begin();
  parallel_for(queries.n, threads, 1024, [&](std::int64_t begin, std::int64_t end) {
    for (std::int64_t i = begin; i < end; ++i) {
      const double* q = queries.data + 3 * i;
      Point qp(q[0], q[1], q[2]);
      // tree.closest_point(qp): from the search tree's hint.
      Point c = closest_point(tree, qp, tree.best_hint(qp).first, first);
      distance_out[i] = std::sqrt(CGAL::squared_distance(qp, c));
      if (closest_out) {
        closest_out[3 * i] = c.x();
        closest_out[3 * i + 1] = c.y();
        closest_out[3 * i + 2] = c.z();
      }
    }
  });
}

DistanceTree::Height DistanceTree::height(double x, double y, double z, const double* normals,
                                          const double* values) const {
  const auto& soup = impl_->soup;
  const auto& corners = impl_->corners;
  const Point p(x, y, z);
  // tree.closest_point_and_primitive(p): from the search tree's hint.
  const auto hint = impl_->tree.best_hint(p);
  const auto hit = closest_point_and_primitive(impl_->tree, p, hint.first, hint.second);
  const Point& c = hit.first;
  const std::size_t f = static_cast<std::size_t>(hit.second - soup.begin());
  std::int64_t v = corners[f][0];
  double best = CGAL::squared_distance(c, soup[f].vertex(0));
  for (int j = 1; j < 3; ++j) {
    const double dj = CGAL::squared_distance(c, soup[f].vertex(j));
    if (dj < best) best = dj, v = corners[f][j];
  }
  const double dx = x - c.x(), dy = y - c.y(), dz = z - c.z();
  const double u2 = dx * dx + dy * dy + dz * dz, u = std::sqrt(u2);
  const double* n = normals + 3 * v;
  const double along = dx * n[0] + dy * n[1] + dz * n[2];
  const bool interior = along * along >= 0.99 * u2;
  return {u, interior ? (along >= 0 ? u : -u) : along, interior ? 0.0 : std::sqrt(std::max(u2 - along * along, 0.0)),
          values[v]};
}

void DistanceTree::first_hits(PointsView origins, const double* directions, double max_t, int threads,
                              double* t_out) const {
  const Tree& tree = impl_->tree;
  parallel_for(origins.n, threads, 256, [&](std::int64_t begin, std::int64_t end) {
    for (std::int64_t i = begin; i < end; ++i) {
      const double* o = origins.data + 3 * i;
      const double* d = directions + 3 * i;
      const Point p(o[0], o[1], o[2]);
      double t = max_t;
      if (d[0] != 0.0 || d[1] != 0.0 || d[2] != 0.0) {
        const auto hit = tree.first_intersection(K::Ray_3(p, K::Vector_3(d[0], d[1], d[2])));
        if (hit) {
          // A point, or a segment where the ray runs in a triangle's plane: its nearer end. (CGAL 5.5's
          // result is a boost::variant; CGAL 6 makes it a std::variant.)
          if (const Point* q = boost::get<Point>(&hit->first)) {
            t = std::sqrt(CGAL::squared_distance(p, *q));
          } else if (const K::Segment_3* s = boost::get<K::Segment_3>(&hit->first)) {
            t = std::sqrt(std::min(CGAL::squared_distance(p, s->source()), CGAL::squared_distance(p, s->target())));
          }
        }
      }
      t_out[i] = std::min(t, max_t);
    }
  });
}

void DistanceTree::heights(PointsView queries, const double* normals, const double* values, int threads,
                           double* distance_out, double* height_out, double* lateral_out, double* value_out) const {
  parallel_for(queries.n, threads, 1024, [&](std::int64_t begin, std::int64_t end) {
    for (std::int64_t i = begin; i < end; ++i) {
      const double* q = queries.data + 3 * i;
      const Height r = height(q[0], q[1], q[2], normals, values);
      distance_out[i] = r.distance;
      height_out[i] = r.height;
      lateral_out[i] = r.lateral;
      value_out[i] = r.value;
    }
  });
}

void DistanceTree::heights_nodes(const std::int64_t* blocks, const std::int64_t* slots, std::int64_t n,
                                 const std::uint8_t* want, const std::int64_t shape[3], const double origin[3],
                                 double h, int B, const double* normals, const double* values, int threads,
                                 float* distance, float* height_out, float* lateral, float* value,
                                 std::uint8_t* done) const {
  const int N = B + 1;
  const std::int64_t NNN = static_cast<std::int64_t>(N) * N * N;
  // Blocks handed out in chunks as threads free up: their wanted nodes vary a lot.
  const int n_threads = resolve_threads(threads);
  std::atomic<std::int64_t> next{0};
  const std::int64_t chunk = 8;
  parallel_for(n_threads, n_threads, 1, [&](std::int64_t, std::int64_t) {
    for (std::int64_t r0 = next.fetch_add(chunk); r0 < n; r0 = next.fetch_add(chunk))
    for (std::int64_t r = r0; r < std::min(r0 + chunk, n); ++r) {
      std::int64_t bc[3];
      block_coords(blocks[r], shape, bc);
      const std::int64_t c0 = B * bc[0], c1 = B * bc[1], c2 = B * bc[2];
      const std::uint8_t* wr = want + r * NNN;
      const std::int64_t row = slots[r] * NNN;
      for (int i = 0, j = 0; i < N; ++i)
        for (int a = 0; a < N; ++a)
          for (int b = 0; b < N; ++b, ++j) {
            if (!wr[j] || done[row + j]) continue;
            // (index * h) + origin, as BlockLattice.node_points computes it.
            const Height e = height(static_cast<double>(c0 + i) * h + origin[0],
                                    static_cast<double>(c1 + a) * h + origin[1],
                                    static_cast<double>(c2 + b) * h + origin[2], normals, values);
            distance[row + j] = static_cast<float>(e.distance);
            height_out[row + j] = static_cast<float>(e.height);
            lateral[row + j] = static_cast<float>(e.lateral);
            value[row + j] = static_cast<float>(e.value);
            done[row + j] = 1;
          }
    }
  });
}

void unsigned_distance(PointsView pts, TrianglesView tris, PointsView queries, int threads,
                       double* distance_out, double* closest_out) {
  DistanceTree(pts, tris).distances(queries, threads, distance_out, closest_out);
}

}  // namespace vessel
