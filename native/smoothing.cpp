// Bounded Laplacian smoothing (see smoothing.h).
#include "smoothing.h"

#include <cmath>

namespace vessel {

Smoothing smoothed_within(PointsView pts, TrianglesView tris, const bool* fixed, const std::int64_t* line, double bound,
                          int steps, int threads) {
  check_vertex_indices(tris, pts.n);
  for (std::int64_t i = 0; i < 2 * pts.n; ++i)
    if (line[i] < -1 || line[i] >= pts.n) throw std::invalid_argument("line neighbour out of range");
  const std::int64_t n = pts.n;
  // Neighbour lists (CSR) from the half-edges, both ways: a -> b adds b to a's list and a to b's.
  std::vector<std::int64_t> start(static_cast<std::size_t>(n + 1), 0);
  const std::int64_t* f = tris.data;
  for (std::int64_t t = 0; t < tris.n; ++t)
    for (int c = 0; c < 3; ++c) {
      ++start[static_cast<std::size_t>(f[3 * t + c] + 1)];
      ++start[static_cast<std::size_t>(f[3 * t + (c + 1) % 3] + 1)];
    }
  for (std::int64_t i = 0; i < n; ++i) start[static_cast<std::size_t>(i + 1)] += start[static_cast<std::size_t>(i)];
  std::vector<std::int64_t> fill(start.begin(), start.end() - 1);
  std::vector<std::int64_t> nbr(static_cast<std::size_t>(start.back()));
  for (std::int64_t t = 0; t < tris.n; ++t)
    for (int c = 0; c < 3; ++c) {
      const std::int64_t a = f[3 * t + c], b = f[3 * t + (c + 1) % 3];
      nbr[static_cast<std::size_t>(fill[static_cast<std::size_t>(a)]++)] = b;
      nbr[static_cast<std::size_t>(fill[static_cast<std::size_t>(b)]++)] = a;
    }
  const auto* p0 = reinterpret_cast<const std::array<double, 3>*>(pts.data);
  std::vector<std::array<double, 3>> x(p0, p0 + n), next(static_cast<std::size_t>(n));
  for (int s = 0; s < steps; ++s) {
    parallel_for(n, threads, 4096, [&](std::int64_t i0, std::int64_t i1) {
      for (std::int64_t i = i0; i < i1; ++i) {
        const auto iu = static_cast<std::size_t>(i);
        const std::int64_t b = start[iu], e = start[iu + 1];
        const std::int64_t l0 = line[2 * i], l1 = line[2 * i + 1];
        const bool on_line = l0 >= 0 && l1 >= 0;
        if (!on_line && (fixed[i] || b == e)) {
          next[iu] = x[iu];
          continue;
        }
        std::array<double, 3> mean{0.0, 0.0, 0.0};
        double count = 2.0;
        if (on_line) {
          for (int c = 0; c < 3; ++c)
            mean[c] = x[static_cast<std::size_t>(l0)][c] + x[static_cast<std::size_t>(l1)][c];
        } else {
          for (std::int64_t k = b; k < e; ++k)
            for (int c = 0; c < 3; ++c) mean[c] += x[static_cast<std::size_t>(nbr[static_cast<std::size_t>(k)])][c];
          count = static_cast<double>(e - b);
        }
        std::array<double, 3> d;
        double len2 = 0.0;
        for (int c = 0; c < 3; ++c) {
          const double y = 0.5 * (x[iu][c] + mean[c] / count);
          d[c] = y - p0[i][c];
          len2 += d[c] * d[c];
        }
        const double len = std::sqrt(len2);
        const double scale = len > bound ? bound / len : 1.0;
        for (int c = 0; c < 3; ++c) next[iu][c] = p0[i][c] + d[c] * scale;
      }
    });
    x.swap(next);
  }
  Smoothing out;
  for (std::int64_t i = 0; i < n; ++i) {
    double len2 = 0.0;
    for (int c = 0; c < 3; ++c) len2 += (x[static_cast<std::size_t>(i)][c] - p0[i][c]) * (x[static_cast<std::size_t>(i)][c] - p0[i][c]);
    out.largest_move = std::max(out.largest_move, std::sqrt(len2));
  }
  out.points = std::move(x);
  return out;
}

}  // namespace vessel
