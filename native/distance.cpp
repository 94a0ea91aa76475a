#include "distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <algorithm>
#include <array>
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

struct DistanceTree::Impl {
  std::vector<Triangle> soup;
  // The mesh's vertex indices of each soup triangle (degenerate ones are left out).
  std::vector<std::array<std::int64_t, 3>> corners;
  std::int64_t n_vertices = 0;
  Tree tree;
};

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

DistanceTree::Height DistanceTree::height(double x, double y, double z, const double* normals,
                                          const double* values) const {
  const auto& soup = impl_->soup;
  const auto& corners = impl_->corners;
  const Point p(x, y, z);
  const auto hit = impl_->tree.closest_point_and_primitive(p);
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

namespace {

// Bounds on a node's distance from already decided nodes, each `d` away and each
// known within [v - r, v + r]: D is 1-Lipschitz, and |x|^2 - D(x)^2 is convex for
// the distance to any set, so at their mean point D(p)^2 >= mean D(c)^2 - d^2.
// The second bound is far tighter below where D is large against d (the cavity side).
struct NeighbourBounds {
  double lower = 0.0, upper = 1e300, sum_sq = 0.0;
  int n = 0;
  void add(float v, float r) {
    const double low = std::max(static_cast<double>(v) - r, 0.0);
    lower = std::max(lower, low);
    upper = std::min(upper, static_cast<double>(v) + r);
    sum_sq += low * low;
    ++n;
  }
  double low(double d) const { return std::max(lower - d, std::sqrt(std::max(sum_sq / n - d * d, 0.0))); }
  double high(double d) const { return upper + d; }
};

// One block of refine_blocks: v, r its node values and radii; c0 its first node's index.
template <class Tree>
std::int64_t refine_block(const Tree& tree, float* v, float* r, const std::int64_t c0[3], const double origin[3],
                          double h, int B, double lo, double hi, std::vector<Point>& closest,
                          std::vector<char>& has_closest) {
  const int N = B + 1;
  std::int64_t count = 0;
  // Closest points of the nodes decided so far: a finer node starts its AABB
  // search from a coarser neighbour's, a far tighter first sphere than the
  // tree's own hint (a sampled vertex).
  auto node_point = [&](int i, int j, int k) {
    return Point(origin[0] + h * (c0[0] + i), origin[1] + h * (c0[1] + j), origin[2] + h * (c0[2] + k));
  };
  auto exact = [&](int i, int j, int k, int from) {
    const Point q = node_point(i, j, k);
    ++count;
    const Point c = from >= 0 && has_closest[from] ? tree.closest_point(q, closest[from]) : tree.closest_point(q);
    const int idx = (i * N + j) * N + k;
    closest[idx] = c;
    has_closest[idx] = 1;
    return static_cast<float>(std::sqrt(CGAL::squared_distance(q, c)));
  };
  std::fill(has_closest.begin(), has_closest.end(), 0);
  const int top = B / 2;
  // The block centre first: exact, it bounds every node of the block (D is
  // 1-Lipschitz), so coarse nodes whose interval from it misses the band are
  // left out like any other (far corners of a block the band only grazes).
  const int centre = (top * N + top) * N + top;
  if (r[centre] != 0.0f) {
    v[centre] = exact(top, top, top, -1);
    r[centre] = 0.0f;
  }
  const double vc = v[centre];
  auto from_centre = [&](int i, int j, int k, double& lower, double& upper) {
    const double di = i - top, dj = j - top, dk = k - top;
    const double d = h * std::sqrt(di * di + dj * dj + dk * dk);
    lower = std::max(lower, vc - d);
    upper = std::min(upper, vc + d);
  };
  // A decided node's closest point q_c lies on the surface, so |p - q_c| >= D(p): an
  // upper bound far tighter than D(c) + |p - c| where p - c runs along the surface
  // (the wall side of the band, near E, is mostly decided by it).
  auto via_closest = [&](const Point& p, int cidx, double& upper) {
    if (has_closest[cidx]) upper = std::min(upper, std::sqrt(CGAL::squared_distance(p, closest[cidx])) * (1.0 + 1e-6));
  };
  // A node left out by an earlier pass keeps its interval (it only tightens the new one).
  auto own = [&](int idx, double& lower, double& upper) {
    lower = std::max(lower, static_cast<double>(v[idx]) - r[idx]);
    upper = std::min(upper, (static_cast<double>(v[idx]) + r[idx]) * (1.0 + 1e-6));
  };
  auto decide = [&](int i, int j, int k, int idx, double lower, double upper, int hint) {
    lower *= 1.0 - 1e-6;  // float32 storage of the values bounding it
    if (upper >= lo && lower <= hi) {
      v[idx] = exact(i, j, k, hint);
      r[idx] = 0.0f;
    } else {
      v[idx] = static_cast<float>(0.5 * (lower + upper));
      // Kept > 0: a left-out node stays marked as not exact.
      r[idx] = static_cast<float>(std::max(0.5 * (upper - lower), 1e-6 * h));
    }
  };
  for (int i = 0; i < N; i += top)
    for (int j = 0; j < N; j += top)
      for (int k = 0; k < N; k += top) {
        const int idx = (i * N + j) * N + k;
        if (r[idx] == 0.0f) continue;
        double lower = 0.0, upper = 1e300;
        own(idx, lower, upper);
        from_centre(i, j, k, lower, upper);
        via_closest(node_point(i, j, k), centre, upper);
        decide(i, j, k, idx, lower, upper, centre);
      }
  // Each finer lattice in three passes: edge midpoints from their 2 neighbours
  // on the coarser lattice, then face centres from 4 edge midpoints, then cell
  // centres from 6 face centres; every neighbour is `step` away.
  for (int step = top / 2; step >= 1; step /= 2) {
    const double d = step * h;
    for (int odd_axes = 1; odd_axes <= 3; ++odd_axes)
      for (int i = 0; i < N; i += step)
        for (int j = 0; j < N; j += step)
          for (int k = 0; k < N; k += step) {
            const int odd[3] = {(i % (2 * step)) != 0, (j % (2 * step)) != 0, (k % (2 * step)) != 0};
            if (odd[0] + odd[1] + odd[2] != odd_axes) continue;
            const int idx = (i * N + j) * N + k;
            if (r[idx] == 0.0f) continue;
            NeighbourBounds near;
            const Point p = node_point(i, j, k);
            double cp_upper = 1e300;
            int hint = -1;
            for (int axis = 0; axis < 3; ++axis) {
              if (!odd[axis]) continue;
              for (int sign = -1; sign <= 1; sign += 2) {
                int c[3] = {i, j, k};
                c[axis] += sign * step;
                const int cidx = (c[0] * N + c[1]) * N + c[2];
                if (hint < 0 && has_closest[cidx]) hint = cidx;
                near.add(v[cidx], r[cidx]);
                via_closest(p, cidx, cp_upper);
              }
            }
            double lower = near.low(d), upper = near.high(d);
            if (odd_axes > 1) {
              // The same bounds from the coarser lattice's corners, which are
              // exact more often than the neighbours just decided.
              const double dc = d * std::sqrt(static_cast<double>(odd_axes));
              NeighbourBounds corners;
              for (int a = -odd[0]; a <= odd[0]; a += 2)
                for (int bb = -odd[1]; bb <= odd[1]; bb += 2)
                  for (int cc = -odd[2]; cc <= odd[2]; cc += 2) {
                    const int cidx = ((i + a * step) * N + (j + bb * step)) * N + (k + cc * step);
                    corners.add(v[cidx], r[cidx]);
                    via_closest(p, cidx, cp_upper);
                  }
              lower = std::max(lower, corners.low(dc));
              upper = std::min(upper, corners.high(dc));
            }
            own(idx, lower, upper);
            from_centre(i, j, k, lower, upper);
            via_closest(p, centre, cp_upper);
            decide(i, j, k, idx, lower, std::min(upper, cp_upper), hint >= 0 ? hint : centre);
          }
  }
  return count;
}

// Copies into block (bc) the face nodes that a neighbouring block holds exactly.
void copy_exact_face_nodes(float* values, float* radius, float* v, float* r, const std::int64_t bc[3],
                           const std::int64_t* slot_table, const std::int64_t shape[3], int B, std::int64_t NNN) {
  const int N = B + 1;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j)
      for (int k = 0; k < N; ++k) {
        if (i % B && j % B && k % B) continue;  // not on a face
        const int idx = (i * N + j) * N + k;
        if (r[idx] == 0.0f) continue;
        const int loc[3] = {i, j, k};
        bool found = false;
        for (int di = (i == 0 ? -1 : 0); di <= (i == B ? 1 : 0) && !found; ++di)
          for (int dj = (j == 0 ? -1 : 0); dj <= (j == B ? 1 : 0) && !found; ++dj)
            for (int dk = (k == 0 ? -1 : 0); dk <= (k == B ? 1 : 0) && !found; ++dk) {
              const int d[3] = {di, dj, dk};
              if (!di && !dj && !dk) continue;
              std::int64_t nb[3];
              bool inside = true;
              for (int a = 0; a < 3; ++a) {
                nb[a] = bc[a] + d[a];
                inside &= nb[a] >= 0 && nb[a] < shape[a];
              }
              if (!inside) continue;
              const std::int64_t ns = slot_table[(nb[0] * shape[1] + nb[1]) * shape[2] + nb[2]];
              if (ns < 0) continue;
              const int nidx = ((loc[0] - d[0] * B) * N + (loc[1] - d[1] * B)) * N + (loc[2] - d[2] * B);
              if (radius[ns * NNN + nidx] == 0.0f) {
                v[idx] = values[ns * NNN + nidx];
                r[idx] = 0.0f;
                found = true;
              }
            }
      }
}

}  // namespace

void DistanceTree::refine_blocks(float* values, float* radius, const std::int64_t* slots, const std::int64_t* blocks,
                                 std::int64_t n, const std::int64_t* slot_table, const std::int64_t shape[3],
                                 const double origin[3], double h, int B, const double* lo, const double* hi,
                                 int threads, std::int64_t* queries) const {
  if (B < 2 || (B & (B - 1)) != 0) throw std::invalid_argument("block size must be a power of two >= 2");
  const int N = B + 1;
  const std::int64_t NNN = static_cast<std::int64_t>(N) * N * N;
  const Tree& tree = impl_->tree;
  // Blocks in 8 colours by the parity of their coordinates: two blocks of one
  // colour share no node, so a colour's blocks are refined in parallel while
  // reading exact face nodes from the colours before it. The result does not
  // depend on the thread count or schedule.
  std::vector<std::vector<std::int64_t>> colours(8);
  for (std::int64_t b = 0; b < n; ++b) {
    std::int64_t bc[3];
    block_coords(blocks[b], shape, bc);
    colours[static_cast<std::size_t>(((bc[0] & 1) << 2) | ((bc[1] & 1) << 1) | (bc[2] & 1))].push_back(b);
  }
  const int n_threads = resolve_threads(threads);
  std::vector<std::int64_t> counts(static_cast<std::size_t>(n_threads), 0);
  for (const auto& group : colours) {
    if (group.empty()) continue;
    const std::int64_t size = static_cast<std::int64_t>(group.size()), chunk = 4;
    std::atomic<std::int64_t> next{0};
    // One range per thread; blocks are handed out in chunks as threads free up.
    parallel_for(n_threads, n_threads, 1, [&](std::int64_t tid, std::int64_t) {
      std::vector<Point> closest(static_cast<std::size_t>(NNN));
      std::vector<char> has_closest(closest.size(), 0);
      for (std::int64_t g0 = next.fetch_add(chunk); g0 < size; g0 = next.fetch_add(chunk))
        for (std::int64_t gi = g0; gi < std::min(g0 + chunk, size); ++gi) {
          const std::int64_t b = group[static_cast<std::size_t>(gi)];
          float* v = values + slots[b] * NNN;
          float* r = radius + slots[b] * NNN;
          std::int64_t bc[3];
          block_coords(blocks[b], shape, bc);
          const std::int64_t c0[3] = {bc[0] * B, bc[1] * B, bc[2] * B};
          copy_exact_face_nodes(values, radius, v, r, bc, slot_table, shape, B, NNN);
          counts[static_cast<std::size_t>(tid)] +=
              refine_block(tree, v, r, c0, origin, h, B, lo[b], hi[b], closest, has_closest);
        }
    });
  }
  if (queries)
    for (auto c : counts) *queries += c;
}

void unsigned_distance(PointsView pts, TrianglesView tris, PointsView queries, int threads,
                       double* distance_out, double* closest_out) {
  DistanceTree(pts, tris).distances(queries, threads, distance_out, closest_out);
}

}  // namespace vessel
