// The mesh types every capability shares: array views in, CGAL Surface_mesh inside,
// PlainMesh (plain arrays) out; and the deterministic parallel_for.
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <thread>
#include <vector>

namespace vessel {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

// Row-major (n, 3) views of the numpy arrays handed in by the binding layer.
struct PointsView {
  const double* data;
  std::int64_t n;
};
struct TrianglesView {
  const std::int64_t* data;
  std::int64_t n;
};

// Builds a Surface_mesh from vertex and triangle arrays. Throws
// std::invalid_argument naming the first bad triangle (index out of range,
// repeated vertex, or a face that would make the mesh non-manifold).
Mesh build_mesh(PointsView pts, TrianglesView tris);

// A mesh as plain arrays, for the binding layer to hand back as numpy arrays.
struct PlainMesh {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::int64_t, 3>> triangles;
  // Where a point / triangle came from when the producer says (an input's index, -1: new); else empty.
  std::vector<std::int64_t> point_source, triangle_source;
};

// The Surface_mesh's vertices and triangles, in its index order.
PlainMesh to_plain(const Mesh& mesh);

// Connected components of nodes 0..n-1 joined by the pairs (a[i], b[i]): the count, and each
// node's label, components numbered in the order of their lowest node (scipy's
// connected_components numbers them so). Throws std::invalid_argument on a node out of range.
std::int64_t component_labels(std::int64_t n, const std::int64_t* a, const std::int64_t* b, std::int64_t m,
                              std::int32_t* labels);

// Number of worker threads to use: requested if > 0, else hardware concurrency.
int resolve_threads(int requested);

// Runs body(begin, end) over [0, n) split into contiguous ranges, one per
// thread (at most one per `grain` items); rethrows the first worker exception.
// Each index is handled by exactly one range, so results do not depend on the
// thread count.
template <class Body>
void parallel_for(std::int64_t n, int threads, std::int64_t grain, Body body) {
  const int n_threads = std::max(1, std::min<int>(resolve_threads(threads), static_cast<int>(n / grain + 1)));
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n_threads));
  auto work = [&](int tid) {
    try {
      body(n * tid / n_threads, n * (tid + 1) / n_threads);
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

// Throws std::invalid_argument unless every corner of `tris` is a vertex index in [0, n_vertices).
inline void check_vertex_indices(TrianglesView tris, std::int64_t n_vertices) {
  for (std::int64_t i = 0; i < 3 * tris.n; ++i)
    if (tris.data[i] < 0 || tris.data[i] >= n_vertices)
      throw std::invalid_argument("triangle references a vertex out of range");
}

// Exact-coordinate keys, for welding and matching points by position.
inline std::uint64_t mix(std::uint64_t h) {
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  return h ^ (h >> 33);
}

// Coordinates as bit patterns, -0.0 read as 0.0 (the same point).
inline std::array<std::uint64_t, 3> coordinate_bits(const double* p) {
  std::array<std::uint64_t, 3> out{};
  for (int c = 0; c < 3; ++c) {
    const double x = p[c] == 0.0 ? 0.0 : p[c];
    std::memcpy(&out[static_cast<std::size_t>(c)], &x, sizeof x);
  }
  return out;
}

inline std::uint64_t hash3(const std::array<std::uint64_t, 3>& t) {
  return mix(t[0] ^ mix(t[1] ^ mix(t[2] + 0x9E3779B97F4A7C15ull)));
}

// Calls body(i, key_of(i)) for i in [i0, i1), in order, with the slot of an open-addressing
// table (`slots`, capacity mask + 1) at which each key's probe starts prefetched a batch
// ahead: the tables of a dense mesh are far larger than the caches, and one miss per
// lookup was most of the time of these passes. The order, so the result, is unchanged.
template <class KeyOf, class Body>
void in_order_prefetched(std::int64_t i0, std::int64_t i1, const std::int64_t* slots, std::size_t mask, KeyOf key_of,
                         Body body) {
  constexpr std::int64_t batch = 16;
  std::array<std::array<std::uint64_t, 3>, batch> keys;
  for (std::int64_t b = i0; b < i1; b += batch) {
    const std::int64_t n = std::min(batch, i1 - b);
    for (std::int64_t j = 0; j < n; ++j) {
      keys[static_cast<std::size_t>(j)] = key_of(b + j);
      __builtin_prefetch(slots + (static_cast<std::size_t>(hash3(keys[static_cast<std::size_t>(j)])) & mask));
    }
    for (std::int64_t j = 0; j < n; ++j) body(b + j, keys[static_cast<std::size_t>(j)]);
  }
}

// Coordinates of block `id` (a flat C-order index) in a lattice of shape[0] x shape[1] x shape[2] blocks.
inline void block_coords(std::int64_t id, const std::int64_t shape[3], std::int64_t out[3]) {
  out[0] = id / (shape[1] * shape[2]);
  out[1] = (id / shape[2]) % shape[1];
  out[2] = id % shape[2];
}

}  // namespace vessel
