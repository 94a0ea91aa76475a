#include "measures.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace vessel {

namespace {

void check_indices(PointsView pts, TrianglesView tris) {
  for (std::int64_t i = 0; i < 3 * tris.n; ++i)
    if (tris.data[i] < 0 || tris.data[i] >= pts.n)
      throw std::invalid_argument("triangle " + std::to_string(i / 3) + " references vertex " +
                                  std::to_string(tris.data[i]) + " out of range");
}

// Neumaier's compensated sum: the same terms in the same order give the same bits.
struct CompensatedSum {
  double sum = 0.0, compensation = 0.0;
  void add(double term) {
    const double next = sum + term;
    compensation += std::abs(sum) >= std::abs(term) ? (sum - next) + term : (term - next) + sum;
    sum = next;
  }
  double value() const { return sum + compensation; }
};

// The vertices' mean: volumes are summed relative to it (no cancellation far from the origin).
std::array<double, 3> vertex_mean(PointsView pts) {
  std::array<double, 3> mean{0.0, 0.0, 0.0};
  for (std::int64_t i = 0; i < pts.n; ++i)
    for (int c = 0; c < 3; ++c) mean[static_cast<std::size_t>(c)] += pts.data[3 * i + c];
  if (pts.n > 0)
    for (double& m : mean) m /= static_cast<double>(pts.n);
  return mean;
}

// Six times the signed volume of the tetrahedron (mean, t0, t1, t2).
double tetra_term(PointsView pts, const std::int64_t* t, const std::array<double, 3>& mean) {
  double p[3][3];
  for (int k = 0; k < 3; ++k)
    for (int c = 0; c < 3; ++c) p[k][c] = pts.data[3 * t[k] + c] - mean[static_cast<std::size_t>(c)];
  return p[0][0] * (p[1][1] * p[2][2] - p[1][2] * p[2][1]) + p[0][1] * (p[1][2] * p[2][0] - p[1][0] * p[2][2]) +
         p[0][2] * (p[1][0] * p[2][1] - p[1][1] * p[2][0]);
}

}  // namespace

double signed_volume(PointsView pts, TrianglesView tris) {
  check_indices(pts, tris);
  if (tris.n == 0) return 0.0;
  const auto mean = vertex_mean(pts);
  CompensatedSum total;
  for (std::int64_t f = 0; f < tris.n; ++f) total.add(tetra_term(pts, tris.data + 3 * f, mean));
  return total.value() / 6.0;
}

void component_volumes(PointsView pts, TrianglesView tris, const std::int32_t* labels, std::int64_t count,
                       double* volumes) {
  check_indices(pts, tris);
  for (std::int64_t f = 0; f < tris.n; ++f)
    if (labels[f] < 0 || labels[f] >= count) throw std::invalid_argument("label out of range");
  const auto mean = vertex_mean(pts);
  std::vector<CompensatedSum> part(static_cast<std::size_t>(count));
  for (std::int64_t f = 0; f < tris.n; ++f) part[static_cast<std::size_t>(labels[f])].add(tetra_term(pts, tris.data + 3 * f, mean));
  for (std::int64_t c = 0; c < count; ++c) volumes[c] = part[static_cast<std::size_t>(c)].value() / 6.0;
}

void face_areas(PointsView pts, TrianglesView tris, int threads, double* out) {
  check_indices(pts, tris);
  parallel_for(tris.n, threads, 1 << 16, [&](std::int64_t f0, std::int64_t f1) {
    for (std::int64_t f = f0; f < f1; ++f) {
      const double* a = pts.data + 3 * tris.data[3 * f];
      const double* b = pts.data + 3 * tris.data[3 * f + 1];
      const double* c = pts.data + 3 * tris.data[3 * f + 2];
      const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const double w[3] = {c[0] - b[0], c[1] - b[1], c[2] - b[2]};
      const double x = u[1] * w[2] - u[2] * w[1], y = u[2] * w[0] - u[0] * w[2], z = u[0] * w[1] - u[1] * w[0];
      out[f] = std::sqrt((x * x + y * y) + z * z) / 2.0;
    }
  });
}

void surely_nondegenerate(PointsView pts, TrianglesView tris, double height, double merge, bool* out) {
  check_indices(pts, tris);
  for (std::int64_t f = 0; f < tris.n; ++f) {
    const std::int64_t* t = tris.data + 3 * f;
    const double* p0 = pts.data + 3 * t[0];
    const double* p1 = pts.data + 3 * t[1];
    const double* p2 = pts.data + 3 * t[2];
    const double a[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
    const double b[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
    const double cx = a[1] * b[2] - a[2] * b[1], cy = a[2] * b[0] - a[0] * b[2], cz = a[0] * b[1] - a[1] * b[0];
    const double twice_area = std::sqrt(cx * cx + cy * cy + cz * cz);
    const double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    const double lb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    // Heights are 2A / |a| and 2A / |b|; a factor 2 and the cross product's rounding
    // (relative to |a||b|) cover every difference from trimesh's arithmetic.
    out[f] = std::min(la, lb) > 2.0 * merge && twice_area > 2.0 * height * std::max(la, lb) + 1e-12 * la * lb;
  }
}

}  // namespace vessel
