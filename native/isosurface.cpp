#include "isosurface.h"

#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Random.h>
#include <CGAL/facets_in_complex_3_to_triangle_mesh.h>
#include <CGAL/make_mesh_3.h>

#include <cmath>
#include <stdexcept>

namespace vessel {

namespace {

// Trilinear interpolation in one cell; at(a, b, c) reads the corner at offset (a, b, c) in {0, 1}^3.
template <class At>
double trilinear(const At& at, double fx, double fy, double fz) {
  const double c00 = at(0, 0, 0) * (1 - fx) + at(1, 0, 0) * fx;
  const double c10 = at(0, 1, 0) * (1 - fx) + at(1, 1, 0) * fx;
  const double c01 = at(0, 0, 1) * (1 - fx) + at(1, 0, 1) * fx;
  const double c11 = at(0, 1, 1) * (1 - fx) + at(1, 1, 1) * fx;
  const double c0 = c00 * (1 - fy) + c10 * fy;
  const double c1 = c01 * (1 - fy) + c11 * fy;
  return c0 * (1 - fz) + c1 * fz;
}

// Trilinear interpolation of the grid; Mesh_3's implicit domain is {f < 0}.
struct NegatedTrilinear {
  const GridView* g;
  double operator()(const Point& p) const {
    const double x = (p.x() - g->origin[0]) / g->spacing;
    const double y = (p.y() - g->origin[1]) / g->spacing;
    const double z = (p.z() - g->origin[2]) / g->spacing;
    if (!(x >= 0 && y >= 0 && z >= 0 && x <= g->nx - 1 && y <= g->ny - 1 && z <= g->nz - 1)) return 1.0;
    std::int64_t i = std::min<std::int64_t>(static_cast<std::int64_t>(x), g->nx - 2);
    std::int64_t j = std::min<std::int64_t>(static_cast<std::int64_t>(y), g->ny - 2);
    std::int64_t k = std::min<std::int64_t>(static_cast<std::int64_t>(z), g->nz - 2);
    const double fx = x - i, fy = y - j, fz = z - k;
    auto at = [&](int a, int b, int c) { return g->values[((i + a) * g->ny + j + b) * g->nz + k + c]; };
    return -trilinear(at, fx, fy, fz);
  }
};

// The same interpolation on a block-stored field.
struct NegatedBlockTrilinear {
  const BlockGridView* g;
  double operator()(const Point& p) const {
    const int B = g->block;
    const double x = (p.x() - g->origin[0]) / g->spacing;
    const double y = (p.y() - g->origin[1]) / g->spacing;
    const double z = (p.z() - g->origin[2]) / g->spacing;
    if (!(x >= 0 && y >= 0 && z >= 0)) return 1.0;
    const std::int64_t bi = static_cast<std::int64_t>(x) / B, bj = static_cast<std::int64_t>(y) / B,
                       bk = static_cast<std::int64_t>(z) / B;
    if (bi >= g->nb[0] || bj >= g->nb[1] || bk >= g->nb[2]) return 1.0;
    const std::int64_t b = (bi * g->nb[1] + bj) * g->nb[2] + bk;
    const std::int32_t s = g->slot[b];
    if (s < 0) return -static_cast<double>(g->constant[b]);
    // Local cell and fractions inside the block.
    const double lx = x - bi * B, ly = y - bj * B, lz = z - bk * B;
    const int i = std::min(static_cast<int>(lx), B - 1), j = std::min(static_cast<int>(ly), B - 1),
              k = std::min(static_cast<int>(lz), B - 1);
    const double fx = lx - i, fy = ly - j, fz = lz - k;
    const int n = B + 1;
    const float* v = g->values + static_cast<std::int64_t>(s) * n * n * n;
    auto at = [&](int a, int b2, int c) { return static_cast<double>(v[((i + a) * n + j + b2) * n + k + c]); };
    return -trilinear(at, fx, fy, fz);
  }
};

using Domain = CGAL::Labeled_mesh_domain_3<K>;
using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr>;
using Criteria = CGAL::Mesh_criteria_3<Tr>;

}  // namespace

template <class Function>
PlainMesh mesh_implicit(const Function& f, const Point& centre, double r2, const IsosurfaceOptions& opt) {
  if (!(opt.facet_size > 0 && opt.facet_distance > 0)) throw std::invalid_argument("facet size and distance must be > 0");
  // A fixed seed: the same field always gives the same mesh (reproducible output).
  CGAL::Random rng(20260101);
  Domain domain = Domain::create_implicit_mesh_domain(
      CGAL::parameters::function = f, CGAL::parameters::bounding_object = K::Sphere_3(centre, r2),
      CGAL::parameters::relative_error_bound = opt.relative_error, CGAL::parameters::p_rng = &rng);
  Criteria criteria(CGAL::parameters::facet_angle = opt.facet_angle, CGAL::parameters::facet_size = opt.facet_size,
                    CGAL::parameters::facet_distance = opt.facet_distance);
  C3t3 c3t3 = opt.manifold ? CGAL::make_mesh_3<C3t3>(domain, criteria, CGAL::parameters::no_perturb(),
                                                      CGAL::parameters::no_exude(), CGAL::parameters::manifold())
                           : CGAL::make_mesh_3<C3t3>(domain, criteria, CGAL::parameters::no_perturb(),
                                                      CGAL::parameters::no_exude(), CGAL::parameters::non_manifold());
  Mesh surface;
  CGAL::facets_in_complex_3_to_triangle_mesh(c3t3, surface);
  if (surface.number_of_faces() == 0) throw std::runtime_error("Mesh_3 found no isosurface (the field has no positive part?)");
  if (CGAL::is_closed(surface) && !CGAL::Polygon_mesh_processing::is_outward_oriented(surface))
    CGAL::Polygon_mesh_processing::reverse_face_orientations(surface);
  return to_plain(surface);
}

PlainMesh mesh_isosurface(const GridView& grid, const IsosurfaceOptions& opt) {
  if (grid.nx < 2 || grid.ny < 2 || grid.nz < 2) throw std::invalid_argument("grid must have >= 2 nodes per axis");
  const double ext[3] = {(grid.nx - 1) * grid.spacing, (grid.ny - 1) * grid.spacing, (grid.nz - 1) * grid.spacing};
  const Point centre(grid.origin[0] + 0.5 * ext[0], grid.origin[1] + 0.5 * ext[1], grid.origin[2] + 0.5 * ext[2]);
  const double r2 = 0.25 * (ext[0] * ext[0] + ext[1] * ext[1] + ext[2] * ext[2]) * 1.0001;
  return mesh_implicit(NegatedTrilinear{&grid}, centre, r2, opt);
}

void sample_blocks(const BlockGridView& g, PointsView points, int threads, double* values, double* gradients) {
  const int B = g.block, n = B + 1;
  parallel_for(points.n, threads, 4096, [&](std::int64_t begin, std::int64_t end) {
    for (std::int64_t q = begin; q < end; ++q) {
      const double* p = points.data + 3 * q;
      double* grad = gradients + 3 * q;
      grad[0] = grad[1] = grad[2] = 0.0;
      values[q] = -1.0;
      const double x = (p[0] - g.origin[0]) / g.spacing, y = (p[1] - g.origin[1]) / g.spacing,
                   z = (p[2] - g.origin[2]) / g.spacing;
      if (!(x >= 0 && y >= 0 && z >= 0)) continue;
      const std::int64_t bi = static_cast<std::int64_t>(x) / B, bj = static_cast<std::int64_t>(y) / B,
                         bk = static_cast<std::int64_t>(z) / B;
      if (bi >= g.nb[0] || bj >= g.nb[1] || bk >= g.nb[2]) continue;
      const std::int64_t b = (bi * g.nb[1] + bj) * g.nb[2] + bk;
      const std::int32_t s = g.slot[b];
      if (s < 0) {
        values[q] = g.constant[b];
        continue;
      }
      const double lx = x - bi * B, ly = y - bj * B, lz = z - bk * B;
      const int i = std::min(static_cast<int>(lx), B - 1), j = std::min(static_cast<int>(ly), B - 1),
                k = std::min(static_cast<int>(lz), B - 1);
      const double fx = lx - i, fy = ly - j, fz = lz - k;
      const float* v = g.values + static_cast<std::int64_t>(s) * n * n * n;
      auto at = [&](int a, int b2, int c) { return static_cast<double>(v[((i + a) * n + j + b2) * n + k + c]); };
      values[q] = trilinear(at, fx, fy, fz);
      // d/dx of the trilinear form: the difference of the two x-faces, interpolated in y, z.
      auto face = [&](int axis, int side) {
        auto at2 = [&](int a, int b2, int c) {
          const int o[3] = {a, b2, c};
          int t[3] = {o[0], o[1], o[2]};
          t[axis] = side;
          return at(t[0], t[1], t[2]);
        };
        const double f[3] = {fx, fy, fz};
        double w[3] = {f[0], f[1], f[2]};
        w[axis] = 0.0;
        return trilinear(at2, w[0], w[1], w[2]);
      };
      for (int a = 0; a < 3; ++a) grad[a] = (face(a, 1) - face(a, 0)) / g.spacing;
    }
  });
}

PlainMesh mesh_isosurface_blocks(const BlockGridView& grid, const IsosurfaceOptions& opt) {
  if (grid.block < 1 || grid.nb[0] < 1 || grid.nb[1] < 1 || grid.nb[2] < 1) throw std::invalid_argument("empty block grid");
  if (!(grid.radius > 0)) throw std::invalid_argument("bounding radius must be > 0");
  const Point centre(grid.centre[0], grid.centre[1], grid.centre[2]);
  return mesh_implicit(NegatedBlockTrilinear{&grid}, centre, grid.radius * grid.radius, opt);
}

}  // namespace vessel
