#include "hole_filling.h"

#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>

#include <stdexcept>
#include <string>

namespace vessel {

namespace PMP = CGAL::Polygon_mesh_processing;

std::vector<std::array<std::int64_t, 3>> triangulate_loop(PointsView loop) {
  if (loop.n < 3) throw std::invalid_argument("a loop needs at least 3 points, got " + std::to_string(loop.n));
  std::vector<Point> pts;
  pts.reserve(static_cast<std::size_t>(loop.n));
  for (std::int64_t i = 0; i < loop.n; ++i) {
    const double* p = loop.data + 3 * i;
    pts.emplace_back(p[0], p[1], p[2]);
  }
  std::vector<CGAL::Triple<int, int, int>> tris;
  // The Delaunay-restricted search is tried first by CGAL and falls back to the
  // full cubic search over the polyline: a valid triangulation of any simple loop.
  PMP::triangulate_hole_polyline(pts, std::back_inserter(tris),
                                 CGAL::parameters::use_delaunay_triangulation(true));
  if (tris.empty())
    throw std::runtime_error("CGAL found no triangulation for a loop of " + std::to_string(loop.n) + " points");
  std::vector<std::array<std::int64_t, 3>> out;
  out.reserve(tris.size());
  for (const auto& t : tris) out.push_back({t.first, t.second, t.third});
  return out;
}

}  // namespace vessel
