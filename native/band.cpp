// The narrow band of D_E (vesselcgal.stages.distance.BandDistance): exact distances at
// the nodes of blocks, coarse to fine, each node only where its coarser parent does
// not already prove it outside the band [lo, hi]. Deterministic: blocks in eight
// colours, face nodes copied from the colours before, one thread per block.
#include "distance_tree.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace vessel {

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
std::int64_t refine_block(const Tree& tree, TriangleIt first, float* v, float* r, const std::int64_t c0[3], const double origin[3],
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
    // As tree.closest_point(q, hint), the hint from the search tree when no neighbour has one.
    const Point c = closest_point(tree, q, from >= 0 && has_closest[from] ? closest[from] : tree.best_hint(q).first, first);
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
              refine_block(tree, impl_->soup.begin(), v, r, c0, origin, h, B, lo[b], hi[b], closest, has_closest);
        }
    });
  }
  if (queries)
    for (auto c : counts) *queries += c;
}

}  // namespace vessel
