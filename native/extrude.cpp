#include "extrude.h"

#include <CGAL/Polygon_mesh_processing/extrude.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>

#include <stdexcept>
#include <unordered_map>

namespace vessel {

namespace PMP = CGAL::Polygon_mesh_processing;

PlainMesh extrude_patch(PointsView pts, TrianglesView tris, PointsView offsets) {
  if (offsets.n != pts.n) throw std::invalid_argument("offsets must have one row per vertex");
  Mesh patch = build_mesh(pts, tris);
  Mesh solid;
  // extrude_mesh copies the patch twice; the functors place each copy. The
  // input vertex of each copy tells which offset to apply.
  auto vpm_in = patch.points();
  auto bottom = [&](Mesh::Vertex_index v_in, Mesh::Vertex_index v_out) { solid.point(v_out) = patch.point(v_in); };
  auto top = [&](Mesh::Vertex_index v_in, Mesh::Vertex_index v_out) {
    const double* o = offsets.data + 3 * static_cast<std::int64_t>(v_in.idx());
    const Point& p = patch.point(v_in);
    solid.point(v_out) = Point(p.x() + o[0], p.y() + o[1], p.z() + o[2]);
  };
  (void)vpm_in;
  PMP::extrude_mesh(patch, solid, bottom, top);
  if (!PMP::is_outward_oriented(solid)) PMP::reverse_face_orientations(solid);
  return to_plain(solid);
}

}  // namespace vessel
