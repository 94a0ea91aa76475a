#include "distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace vessel {
namespace {

using Triangle = K::Triangle_3;
using TriangleIt = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, TriangleIt>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

// A soup of triangles, not a Surface_mesh: the distance surface may be
// non-manifold (e.g. a shell plus hole caps) and that is fine here.
std::vector<Triangle> triangle_soup(PointsView pts, TrianglesView tris) {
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
    if (!tri.is_degenerate()) soup.push_back(tri);  // degenerate ones add no surface
  }
  if (soup.empty()) throw std::invalid_argument("mesh has only degenerate triangles");
  return soup;
}

}  // namespace

struct DistanceTree::Impl {
  std::vector<Triangle> soup;
  Tree tree;
};

DistanceTree::DistanceTree(PointsView pts, TrianglesView tris) : impl_(new Impl) {
  impl_->soup = triangle_soup(pts, tris);
  impl_->tree.insert(impl_->soup.begin(), impl_->soup.end());
  impl_->tree.build();
  // Must happen before any thread queries: it builds the search structure lazily otherwise.
  impl_->tree.accelerate_distance_queries();
}

DistanceTree::~DistanceTree() = default;

std::int64_t DistanceTree::n_triangles() const { return static_cast<std::int64_t>(impl_->soup.size()); }

void DistanceTree::distances(PointsView queries, int threads, double* distance_out, double* closest_out) const {
  const Tree& tree = impl_->tree;
  parallel_for(queries.n, threads, 1024, [&](std::int64_t begin, std::int64_t end) {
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
  });
}

void DistanceTree::refine_blocks(float* values, float* radius, const std::int64_t* corners, std::int64_t n,
                                 const double origin[3], double h, int B, const double* lo, const double* hi,
                                 int threads, std::int64_t* queries) const {
  if (B < 2 || (B & (B - 1)) != 0) throw std::invalid_argument("block size must be a power of two >= 2");
  const int N = B + 1;
  const Tree& tree = impl_->tree;
  std::vector<std::int64_t> counts(static_cast<std::size_t>(resolve_threads(threads)) + 1, 0);
  std::atomic<int> next_slot{0};
  parallel_for(n, threads, 16, [&](std::int64_t begin, std::int64_t end) {
    const int slot = next_slot++;
    std::int64_t count = 0;
    for (std::int64_t b = begin; b < end; ++b) {
      float* v = values + b * N * N * N;
      float* r = radius + b * N * N * N;
      const std::int64_t* c0 = corners + 3 * b;
      auto exact = [&](int i, int j, int k) {
        Point q(origin[0] + h * (c0[0] + i), origin[1] + h * (c0[1] + j), origin[2] + h * (c0[2] + k));
        ++count;
        return static_cast<float>(std::sqrt(CGAL::squared_distance(q, tree.closest_point(q))));
      };
      for (int step = B / 2; step >= 1; step /= 2) {
        for (int i = 0; i < N; i += step)
          for (int j = 0; j < N; j += step)
            for (int k = 0; k < N; k += step) {
              const int idx = (i * N + j) * N + k;
              if (r[idx] == 0.0f) continue;
              const bool coarsest = step == B / 2;
              const int oi = (i % (2 * step)) != 0, oj = (j % (2 * step)) != 0, ok = (k % (2 * step)) != 0;
              if (coarsest || !(oi || oj || ok)) {
                if (coarsest && (i % step == 0) && (j % step == 0) && (k % step == 0)) {
                  v[idx] = exact(i, j, k);
                  r[idx] = 0.0f;
                }
                continue;  // belongs to a coarser lattice, already decided there
              }
              double lower = -1e300, upper = 1e300;
              for (int a = -oi; a <= oi; a += 2)
                for (int bb = -oj; bb <= oj; bb += 2)
                  for (int cc = -ok; cc <= ok; cc += 2) {
                    const int ci = i + a * step, cj = j + bb * step, ck = k + cc * step;
                    const int cidx = (ci * N + cj) * N + ck;
                    lower = std::max(lower, static_cast<double>(v[cidx]) - r[cidx]);
                    upper = std::min(upper, static_cast<double>(v[cidx]) + r[cidx]);
                  }
              const double d = step * h * std::sqrt(static_cast<double>(oi + oj + ok));
              lower -= d;
              upper += d;
              if (upper >= lo[b] && lower <= hi[b]) {
                v[idx] = exact(i, j, k);
                r[idx] = 0.0f;
              } else {
                v[idx] = static_cast<float>(0.5 * (lower + upper));
                // Kept > 0: a left-out node stays marked as not exact.
                r[idx] = static_cast<float>(std::max(0.5 * (upper - lower), 1e-6 * h));
              }
            }
      }
    }
    counts[static_cast<std::size_t>(slot)] += count;
  });
  if (queries)
    for (auto c : counts) *queries += c;
}

void unsigned_distance(PointsView pts, TrianglesView tris, PointsView queries, int threads,
                       double* distance_out, double* closest_out) {
  DistanceTree(pts, tris).distances(queries, threads, distance_out, closest_out);
}

}  // namespace vessel
