#include "topology.h"

#include <algorithm>
#include <cmath>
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

}  // namespace vessel
