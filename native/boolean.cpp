#include "boolean.h"

#include "self_intersection.h"

#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>

#include <stdexcept>

namespace vessel {

namespace PMP = CGAL::Polygon_mesh_processing;

PlainMesh mesh_difference(PointsView a_pts, TrianglesView a_tris, PointsView b_pts, TrianglesView b_tris,
                          const std::vector<bool>& a_tested) {
  Mesh a = build_mesh(a_pts, a_tris);
  Mesh b = build_mesh(b_pts, b_tris);
  if (!CGAL::is_closed(a) || !CGAL::is_closed(b)) throw std::invalid_argument("difference needs two closed meshes");
  // Corefinement's precondition: neither operand self-intersects.
  if (!self_intersecting_pairs(a_pts, a_tris, a_tested, 1, 0).empty())
    throw std::invalid_argument("first operand of the difference self-intersects");
  if (!self_intersecting_pairs(b_pts, b_tris, {}, 1, 0).empty())
    throw std::invalid_argument("second operand of the difference self-intersects");
  Mesh out;
  if (!PMP::corefine_and_compute_difference(a, b, out))
    throw std::runtime_error("CGAL corefinement could not build a manifold difference");
  return to_plain(out);
}

}  // namespace vessel
