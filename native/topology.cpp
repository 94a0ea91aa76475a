#include "topology.h"

#include <algorithm>
#include <limits>
#include <array>
#include <cmath>
#include <thread>
#include <stdexcept>
#include <string>

namespace vessel {

EdgeSort sort_edges(TrianglesView tris, std::int64_t n_vertices) {
  const std::int64_t F = tris.n, H = 3 * F;
  for (std::int64_t i = 0; i < H; ++i)
    if (tris.data[i] < 0 || tris.data[i] >= n_vertices)
      throw std::invalid_argument("face " + std::to_string(i / 3) + " references vertex " + std::to_string(tris.data[i]) +
                                  " out of range");
  auto ends = [&](std::int64_t h, std::int64_t& lo, std::int64_t& hi) {
    const std::int64_t e = h / F, f = h - e * F;
    const std::int64_t a = tris.data[3 * f + e], b = tris.data[3 * f + (e + 1) % 3];
    lo = std::min(a, b);
    hi = std::max(a, b);
  };
  // A counting sort by the lower vertex (stable: half-edges are placed in their order),
  // then each vertex's few half-edges by the higher one, stably.
  std::vector<std::int64_t> bucket(static_cast<std::size_t>(n_vertices) + 1, 0);
  for (std::int64_t h = 0; h < H; ++h) {
    std::int64_t lo, hi;
    ends(h, lo, hi);
    ++bucket[static_cast<std::size_t>(lo) + 1];
  }
  for (std::int64_t v = 0; v < n_vertices; ++v) bucket[static_cast<std::size_t>(v) + 1] += bucket[static_cast<std::size_t>(v)];
  EdgeSort out;
  out.order.resize(static_cast<std::size_t>(H));
  std::vector<std::int64_t> high(static_cast<std::size_t>(H));
  {
    std::vector<std::int64_t> fill(bucket.begin(), bucket.end() - 1);
    for (std::int64_t h = 0; h < H; ++h) {
      std::int64_t lo, hi;
      ends(h, lo, hi);
      const std::size_t at = static_cast<std::size_t>(fill[static_cast<std::size_t>(lo)]++);
      out.order[at] = h;
      high[at] = hi;
    }
  }
  for (std::int64_t v = 0; v < n_vertices; ++v) {
    const std::int64_t b0 = bucket[static_cast<std::size_t>(v)], b1 = bucket[static_cast<std::size_t>(v) + 1];
    // Insertion sort on (high, order): stable, and a vertex has a handful of edges.
    for (std::int64_t i = b0 + 1; i < b1; ++i) {
      const std::int64_t hh = high[static_cast<std::size_t>(i)], oo = out.order[static_cast<std::size_t>(i)];
      std::int64_t j = i - 1;
      while (j >= b0 && high[static_cast<std::size_t>(j)] > hh) {
        high[static_cast<std::size_t>(j) + 1] = high[static_cast<std::size_t>(j)];
        out.order[static_cast<std::size_t>(j) + 1] = out.order[static_cast<std::size_t>(j)];
        --j;
      }
      high[static_cast<std::size_t>(j) + 1] = hh;
      out.order[static_cast<std::size_t>(j) + 1] = oo;
    }
    for (std::int64_t i = b0; i < b1; ++i)
      if (i == b0 || high[static_cast<std::size_t>(i)] != high[static_cast<std::size_t>(i) - 1]) {
        out.starts.push_back(i);
        out.unique_keys.push_back(v * n_vertices + high[static_cast<std::size_t>(i)]);
      }
  }
  return out;
}

namespace {

// Open addressing on the rounded coordinates (linear probing).
struct RowTable {
  explicit RowTable(std::size_t n) {
    std::size_t cap = 16;
    while (cap < 2 * n + 1) cap <<= 1;
    slot.assign(cap, -1);
    mask = cap - 1;
  }
  std::vector<std::int64_t> slot;
  std::size_t mask = 0;
};

}  // namespace

std::vector<bool> first_unique_faces(TrianglesView tris) {
  auto sorted = [&](std::int64_t f) {
    std::array<std::uint64_t, 3> t{static_cast<std::uint64_t>(tris.data[3 * f]), static_cast<std::uint64_t>(tris.data[3 * f + 1]),
                                   static_cast<std::uint64_t>(tris.data[3 * f + 2])};
    std::sort(t.begin(), t.end());
    return t;
  };
  RowTable table(static_cast<std::size_t>(tris.n));
  std::vector<bool> out(static_cast<std::size_t>(tris.n), false);
  in_order_prefetched(0, tris.n, table.slot.data(), table.mask, sorted, [&](std::int64_t f, const std::array<std::uint64_t, 3>& key) {
    for (std::size_t s = static_cast<std::size_t>(hash3(key)) & table.mask;; s = (s + 1) & table.mask) {
      const std::int64_t at = table.slot[s];
      if (at < 0) {
        table.slot[s] = f;
        out[static_cast<std::size_t>(f)] = true;
        break;
      }
      if (sorted(at) == key) break;
    }
  });
  return out;
}

void weld_rounded(PointsView pts, const bool* referenced, double scale, std::vector<std::int64_t>& group,
                  std::vector<std::int64_t>& first) {
  const std::size_t n = static_cast<std::size_t>(pts.n);
  std::vector<std::array<std::int64_t, 3>> rows(n);
  std::size_t n_ref = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!referenced[i]) continue;
    ++n_ref;
    for (int c = 0; c < 3; ++c) {
      // numpy's round is half to even, as nearbyint in the default rounding mode.
      const double r = std::nearbyint(pts.data[3 * i + c] * scale);
      if (!(std::abs(r) < 9.0e18)) throw std::invalid_argument("a rounded coordinate does not fit in int64");
      rows[i][static_cast<std::size_t>(c)] = static_cast<std::int64_t>(r);
    }
  }
  RowTable table(n_ref);
  group.assign(n, -1);
  first.clear();
  auto bits_of = [&](std::int64_t i) {
    std::array<std::uint64_t, 3> bits{};
    for (int c = 0; c < 3; ++c)
      bits[static_cast<std::size_t>(c)] = static_cast<std::uint64_t>(rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(c)]);
    return bits;
  };
  in_order_prefetched(0, static_cast<std::int64_t>(n), table.slot.data(), table.mask, bits_of,
                      [&](std::int64_t row, const std::array<std::uint64_t, 3>& bits) {
    const std::size_t i = static_cast<std::size_t>(row);
    if (!referenced[i]) return;
    for (std::size_t s = static_cast<std::size_t>(hash3(bits)) & table.mask;; s = (s + 1) & table.mask) {
      const std::int64_t at = table.slot[s];
      if (at < 0) {
        table.slot[s] = static_cast<std::int64_t>(first.size());
        group[i] = static_cast<std::int64_t>(first.size());
        first.push_back(static_cast<std::int64_t>(i));
        break;
      }
      if (rows[static_cast<std::size_t>(first[static_cast<std::size_t>(at)])] == rows[i]) {
        group[i] = at;
        break;
      }
    }
  });
}

namespace {

// Sorts `items` by `less` (a strict total order) in two halves on two threads, then merges them.
template <class T, class Less>
void sort_in_halves(std::vector<T>& items, int threads, Less less) {
  const std::size_t n = items.size(), mid = n / 2;
  if (n < 100000 || resolve_threads(threads) < 2) {
    std::sort(items.begin(), items.end(), less);
    return;
  }
  std::thread other([&] { std::sort(items.begin() + static_cast<std::ptrdiff_t>(mid), items.end(), less); });
  std::sort(items.begin(), items.begin() + static_cast<std::ptrdiff_t>(mid), less);
  other.join();
  std::vector<T> merged(n);
  std::merge(items.begin(), items.begin() + static_cast<std::ptrdiff_t>(mid), items.begin() + static_cast<std::ptrdiff_t>(mid),
             items.end(), merged.begin(), less);
  items.swap(merged);
}

// Rows sorted with their index, contiguously (an index sort reading the rows at random
// was three times slower on a million vertices).
struct PointRow {
  double x, y, z;
  std::int64_t index;
};
struct FaceRow {
  std::int64_t a, b, c, index;
};

}  // namespace

void canonical_order(PointsView pts, TrianglesView tris, int threads, std::vector<std::int64_t>& vertex_order,
                     std::vector<std::int64_t>& faces) {
  const std::int64_t V = pts.n, F = tris.n;
  check_vertex_indices(tris, V);
  std::vector<PointRow> points(static_cast<std::size_t>(V));
  for (std::int64_t i = 0; i < V; ++i)
    points[static_cast<std::size_t>(i)] = {pts.data[3 * i], pts.data[3 * i + 1], pts.data[3 * i + 2], i};
  sort_in_halves(points, threads, [](const PointRow& p, const PointRow& q) {
    if (p.x != q.x) return p.x < q.x;
    if (p.y != q.y) return p.y < q.y;
    if (p.z != q.z) return p.z < q.z;
    return p.index < q.index;
  });
  vertex_order.resize(static_cast<std::size_t>(V));
  std::vector<std::int64_t> rank(static_cast<std::size_t>(V));
  for (std::int64_t i = 0; i < V; ++i) {
    vertex_order[static_cast<std::size_t>(i)] = points[static_cast<std::size_t>(i)].index;
    rank[static_cast<std::size_t>(points[static_cast<std::size_t>(i)].index)] = i;
  }
  std::vector<FaceRow> rows(static_cast<std::size_t>(F));
  for (std::int64_t f = 0; f < F; ++f) {
    const std::int64_t t[3] = {rank[static_cast<std::size_t>(tris.data[3 * f])], rank[static_cast<std::size_t>(tris.data[3 * f + 1])],
                               rank[static_cast<std::size_t>(tris.data[3 * f + 2])]};
    // numpy's argmin: the first lowest corner.
    const int s = (t[1] < t[0] && t[1] <= t[2]) ? 1 : (t[2] < t[0] && t[2] < t[1]) ? 2 : 0;
    rows[static_cast<std::size_t>(f)] = {t[s], t[(s + 1) % 3], t[(s + 2) % 3], f};
  }
  sort_in_halves(rows, threads, [](const FaceRow& p, const FaceRow& q) {
    if (p.a != q.a) return p.a < q.a;
    if (p.b != q.b) return p.b < q.b;
    if (p.c != q.c) return p.c < q.c;
    return p.index < q.index;
  });
  faces.resize(static_cast<std::size_t>(3 * F));
  for (std::int64_t i = 0; i < F; ++i) {
    const FaceRow& r = rows[static_cast<std::size_t>(i)];
    faces[static_cast<std::size_t>(3 * i)] = r.a;
    faces[static_cast<std::size_t>(3 * i + 1)] = r.b;
    faces[static_cast<std::size_t>(3 * i + 2)] = r.c;
  }
}

namespace {

// Morton code of a point quantized to 21 bits per axis within [lo, lo + size].
std::uint64_t morton_code(const double* p, const double* lo, double scale) {
  auto spread = [](std::uint64_t x) {
    x &= 0x1fffff;
    x = (x | x << 32) & 0x1f00000000ffffULL;
    x = (x | x << 16) & 0x1f0000ff0000ffULL;
    x = (x | x << 8) & 0x100f00f00f00f00fULL;
    x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
    x = (x | x << 2) & 0x1249249249249249ULL;
    return x;
  };
  std::uint64_t code = 0;
  for (int a = 0; a < 3; ++a) {
    const double q = std::min(std::max((p[a] - lo[a]) * scale, 0.0), 2097151.0);
    code |= spread(static_cast<std::uint64_t>(q)) << a;
  }
  return code;
}

}  // namespace

void spatial_order(PointsView pts, TrianglesView tris, int threads, std::vector<std::int64_t>& vertex_order,
                   std::vector<std::int64_t>& faces) {
  const std::int64_t V = pts.n, F = tris.n;
  check_vertex_indices(tris, V);
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::numeric_limits<double>::infinity();
    hi[a] = -lo[a];
  }
  for (std::int64_t i = 0; i < V; ++i)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], pts.data[3 * i + a]);
      hi[a] = std::max(hi[a], pts.data[3 * i + a]);
    }
  const double size = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  const double scale = size > 0 ? 2097151.0 / size : 0.0;
  struct Keyed {
    std::uint64_t code;
    std::int64_t index;
  };
  // Faces by the Morton code of their centroid, ties by index (distinct keys: the order does not
  // depend on the thread count).
  std::vector<Keyed> rows(static_cast<std::size_t>(F));
  parallel_for(F, threads, 1 << 16, [&](std::int64_t f0, std::int64_t f1) {
    for (std::int64_t f = f0; f < f1; ++f) {
      double c[3] = {0, 0, 0};
      for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 3; ++a) c[a] += pts.data[3 * tris.data[3 * f + k] + a] / 3.0;
      rows[static_cast<std::size_t>(f)] = {morton_code(c, lo, scale), f};
    }
  });
  sort_in_halves(rows, threads, [](const Keyed& p, const Keyed& q) {
    return p.code != q.code ? p.code < q.code : p.index < q.index;
  });
  // Vertices in the order the sorted faces first use them; unused ones after, as they were.
  std::vector<std::int64_t> rank(static_cast<std::size_t>(V), -1);
  vertex_order.clear();
  vertex_order.reserve(static_cast<std::size_t>(V));
  faces.resize(static_cast<std::size_t>(3 * F));
  for (std::int64_t i = 0; i < F; ++i) {
    const std::int64_t* t = tris.data + 3 * rows[static_cast<std::size_t>(i)].index;
    for (int k = 0; k < 3; ++k) {
      std::int64_t& r = rank[static_cast<std::size_t>(t[k])];
      if (r < 0) {
        r = static_cast<std::int64_t>(vertex_order.size());
        vertex_order.push_back(t[k]);
      }
      faces[static_cast<std::size_t>(3 * i + k)] = r;
    }
  }
  for (std::int64_t v = 0; v < V; ++v)
    if (rank[static_cast<std::size_t>(v)] < 0) vertex_order.push_back(v);
}

}  // namespace vessel
