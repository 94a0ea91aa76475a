#include "boolean.h"

#include "box_grid.h"
#include "self_intersection.h"

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Side_of_triangle_mesh.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <unordered_map>
#include <numeric>
#include <stdexcept>

namespace vessel {

namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

PlainMesh full_difference(PointsView a_pts, TrianglesView a_tris, Mesh& b) {
  Mesh a = build_mesh(a_pts, a_tris);
  if (!CGAL::is_closed(a)) throw std::invalid_argument("difference needs two closed meshes");
  Mesh out;
  if (!PMP::corefine_and_compute_difference(a, b, out))
    throw std::runtime_error("CGAL corefinement could not build a manifold difference");
  return to_plain(out);
}

// Faces of A whose boxes meet a box of B's faces (closed boxes, as CGAL's box
// intersection: a grid over B's few boxes, A's many faces scanned once).
std::vector<char> faces_near(PointsView a_pts, TrianglesView a_tris, const Mesh& b) {
  std::vector<CGAL::Bbox_3> b_boxes;
  b_boxes.reserve(b.number_of_faces());
  for (auto f : b.faces()) {
    CGAL::Bbox_3 box;
    for (auto v : CGAL::vertices_around_face(b.halfedge(f), b)) box += b.point(v).bbox();
    b_boxes.push_back(box);
  }
  const BoxGrid grid(std::move(b_boxes));
  std::vector<char> near(static_cast<std::size_t>(a_tris.n), 0);
  parallel_for(a_tris.n, 0, 65536, [&](std::int64_t f0, std::int64_t f1) {
    for (std::int64_t f = f0; f < f1; ++f) {
      const double* p[3];
      for (int c = 0; c < 3; ++c) p[c] = a_pts.data + 3 * a_tris.data[3 * f + c];
      const CGAL::Bbox_3 box(std::min({p[0][0], p[1][0], p[2][0]}), std::min({p[0][1], p[1][1], p[2][1]}),
                             std::min({p[0][2], p[1][2], p[2][2]}), std::max({p[0][0], p[1][0], p[2][0]}),
                             std::max({p[0][1], p[1][1], p[2][1]}), std::max({p[0][2], p[1][2], p[2][2]}));
      grid.for_each_meeting(box, [&](std::int64_t) { near[static_cast<std::size_t>(f)] = 1; });
    }
  });
  return near;
}

// Parity of the crossings of the upward vertical ray from q with A's triangles
// (exact orientations); -1 when the ray meets an edge, a vertex or a vertical
// face, or q lies on A (the caller tries another point).
int upward_ray_parity(PointsView a_pts, TrianglesView a_tris, const Point& q) {
  int crossings = 0;
  const K::Point_2 q2(q.x(), q.y());
  for (std::int64_t f = 0; f < a_tris.n; ++f) {
    const double* p[3];
    for (int c = 0; c < 3; ++c) p[c] = a_pts.data + 3 * a_tris.data[3 * f + c];
    const double x0 = std::min({p[0][0], p[1][0], p[2][0]}), x1 = std::max({p[0][0], p[1][0], p[2][0]});
    const double y0 = std::min({p[0][1], p[1][1], p[2][1]}), y1 = std::max({p[0][1], p[1][1], p[2][1]});
    if (q.x() < x0 || q.x() > x1 || q.y() < y0 || q.y() > y1) continue;
    if (std::max({p[0][2], p[1][2], p[2][2]}) < q.z()) continue;
    const K::Point_2 a(p[0][0], p[0][1]), b(p[1][0], p[1][1]), c(p[2][0], p[2][1]);
    const CGAL::Orientation turn = CGAL::orientation(a, b, c);
    const CGAL::Orientation o0 = CGAL::orientation(a, b, q2), o1 = CGAL::orientation(b, c, q2),
                            o2 = CGAL::orientation(c, a, q2);
    if (turn == CGAL::COLLINEAR) {
      if (o0 == CGAL::COLLINEAR || o1 == CGAL::COLLINEAR || o2 == CGAL::COLLINEAR) return -1;
      continue;  // a vertical face the line misses
    }
    if (o0 == -turn || o1 == -turn || o2 == -turn) continue;  // outside the projection
    if (o0 == CGAL::COLLINEAR || o1 == CGAL::COLLINEAR || o2 == CGAL::COLLINEAR) return -1;
    const CGAL::Orientation side =
        CGAL::orientation(Point(p[0][0], p[0][1], p[0][2]), Point(p[1][0], p[1][1], p[1][2]), Point(p[2][0], p[2][1], p[2][2]), q);
    if (side == CGAL::COPLANAR) return -1;
    // q below the face's plane: the upward ray crosses it.
    if (side == -turn) ++crossings;
  }
  return crossings & 1;
}

Point centroid(const Mesh& m, Mesh::Face_index f) {
  double s[3] = {0, 0, 0};
  for (auto v : CGAL::vertices_around_face(m.halfedge(f), m)) {
    const Point& p = m.point(v);
    s[0] += p.x();
    s[1] += p.y();
    s[2] += p.z();
  }
  return Point(s[0] / 3, s[1] / 3, s[2] / 3);
}

struct CoordinateHash {
  std::size_t operator()(const std::array<std::uint64_t, 3>& t) const { return static_cast<std::size_t>(hash3(t)); }
};

// A minus B corefined only where B's faces come near A (two rings of faces
// around them): the rest of A is copied as it is, each of its vertex-connected
// parts kept or dropped whole by an inside test of B. False when a test is
// degenerate; the caller then corefines whole meshes.
bool local_difference(PointsView a_pts, TrianglesView a_tris, const Mesh& b_original, PlainMesh& out) {
  std::vector<char> in_patch = faces_near(a_pts, a_tris, b_original);
  if (std::find(in_patch.begin(), in_patch.end(), 1) == in_patch.end()) return false;
  for (int ring = 0; ring < 2; ++ring) {
    std::vector<char> marked(static_cast<std::size_t>(a_pts.n), 0);
    for (std::int64_t f = 0; f < a_tris.n; ++f)
      if (in_patch[static_cast<std::size_t>(f)])
        for (int c = 0; c < 3; ++c) marked[static_cast<std::size_t>(a_tris.data[3 * f + c])] = 1;
    for (std::int64_t f = 0; f < a_tris.n; ++f)
      for (int c = 0; c < 3; ++c)
        if (marked[static_cast<std::size_t>(a_tris.data[3 * f + c])]) in_patch[static_cast<std::size_t>(f)] = 1;
  }
  // The patch as a mesh of its own; its rim keeps A's vertices.
  Mesh patch;
  std::vector<std::int64_t> local(static_cast<std::size_t>(a_pts.n), -1);
  std::vector<std::int64_t> global;
  for (std::int64_t f = 0; f < a_tris.n; ++f) {
    if (!in_patch[static_cast<std::size_t>(f)]) continue;
    Mesh::Vertex_index vs[3];
    for (int c = 0; c < 3; ++c) {
      const std::int64_t g = a_tris.data[3 * f + c];
      if (local[static_cast<std::size_t>(g)] < 0) {
        const double* p = a_pts.data + 3 * g;
        local[static_cast<std::size_t>(g)] = static_cast<std::int64_t>(patch.add_vertex(Point(p[0], p[1], p[2])).idx());
        global.push_back(g);
      }
      vs[c] = Mesh::Vertex_index(static_cast<Mesh::size_type>(local[static_cast<std::size_t>(g)]));
    }
    if (patch.add_face(vs[0], vs[1], vs[2]) == Mesh::null_face()) return false;
  }
  const std::size_t n_patch_original = patch.number_of_vertices();
  Mesh b = b_original;  // corefined in place; the original answers the inside tests
  auto patch_ecm = patch.add_property_map<Mesh::Edge_index, bool>("e:constrained", false).first;
  auto b_ecm = b.add_property_map<Mesh::Edge_index, bool>("e:constrained", false).first;
  PMP::corefine(patch, b, CGAL::parameters::edge_is_constrained_map(patch_ecm),
                CGAL::parameters::edge_is_constrained_map(b_ecm));

  // Which side each part lies on: parts of the patch against B, parts of B against A.
  CGAL::Side_of_triangle_mesh<Mesh, K> inside_b(b_original);
  auto keep_parts = [](Mesh& m, decltype(patch_ecm) ecm, auto keep_point) -> std::vector<char> {
    auto fcc = m.add_property_map<Mesh::Face_index, std::size_t>("f:part", 0).first;
    const std::size_t n = PMP::connected_components(m, fcc, CGAL::parameters::edge_is_constrained_map(ecm));
    std::vector<int> decided(n, -1);
    for (auto f : m.faces()) {
      const std::size_t c = fcc[f];
      if (decided[c] >= 0) continue;
      decided[c] = keep_point(centroid(m, f));  // -1: degenerate, another face of the part decides
    }
    std::vector<char> keep(m.number_of_faces() + m.number_of_removed_faces(), 0);
    for (auto f : m.faces()) {
      if (decided[fcc[f]] < 0) throw std::runtime_error("undecided");
      keep[f.idx()] = static_cast<char>(decided[fcc[f]]);
    }
    return keep;
  };
  std::vector<char> keep_patch, keep_b;
  try {
    keep_patch = keep_parts(patch, patch_ecm, [&](const Point& p) {
      const auto s = inside_b(p);
      return s == CGAL::ON_BOUNDARY ? -1 : (s == CGAL::ON_UNBOUNDED_SIDE ? 1 : 0);
    });
    keep_b = keep_parts(b, b_ecm, [&](const Point& p) { return upward_ray_parity(a_pts, a_tris, p); });
  } catch (const std::runtime_error&) {
    return false;
  }

  // The rest of A, by vertex-connected parts (a vertex off the patch is off B's surface,
  // so faces sharing it are on one side of B): union-find over its vertices.
  std::vector<std::int64_t> parent(static_cast<std::size_t>(a_pts.n));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::int64_t x) {
    while (parent[static_cast<std::size_t>(x)] != x) x = parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    return x;
  };
  for (std::int64_t f = 0; f < a_tris.n; ++f) {
    if (in_patch[static_cast<std::size_t>(f)]) continue;
    const std::int64_t* t = a_tris.data + 3 * f;
    for (int c = 1; c < 3; ++c) {
      const std::int64_t r0 = find(t[0]), r1 = find(t[c]);
      if (r0 != r1) parent[static_cast<std::size_t>(std::max(r0, r1))] = std::min(r0, r1);
    }
  }
  std::vector<int> root_keep(static_cast<std::size_t>(a_pts.n), -1);
  std::vector<char> keep_rest(static_cast<std::size_t>(a_tris.n), 0);
  for (std::int64_t f = 0; f < a_tris.n; ++f) {
    if (in_patch[static_cast<std::size_t>(f)]) continue;
    const std::int64_t* t = a_tris.data + 3 * f;
    const std::int64_t r = find(t[0]);
    int& k = root_keep[static_cast<std::size_t>(r)];
    if (k < 0) {
      // A vertex of the part that is not on the patch: strictly on one side of B.
      const double* p = a_pts.data + 3 * t[0];
      const auto s = inside_b(Point(p[0], p[1], p[2]));
      if (s == CGAL::ON_BOUNDARY) return false;
      k = s == CGAL::ON_UNBOUNDED_SIDE ? 1 : 0;
    }
    keep_rest[static_cast<std::size_t>(f)] = static_cast<char>(k);
  }

  // Assemble: A's vertices keep their indices; new vertices of the patch and
  // B's kept vertices follow, welded by exact coordinates (corefinement puts
  // the same intersection point into both meshes).
  out.points.assign(static_cast<std::size_t>(a_pts.n), {});
  for (std::int64_t i = 0; i < a_pts.n; ++i)
    out.points[static_cast<std::size_t>(i)] = {a_pts.data[3 * i], a_pts.data[3 * i + 1], a_pts.data[3 * i + 2]};
  std::unordered_map<std::array<std::uint64_t, 3>, std::int64_t, CoordinateHash> new_point;
  auto index_of_new = [&](const Point& p) {
    const double xyz[3] = {p.x(), p.y(), p.z()};
    auto it = new_point.emplace(coordinate_bits(xyz), static_cast<std::int64_t>(out.points.size()));
    if (it.second) out.points.push_back({p.x(), p.y(), p.z()});
    return it.first->second;
  };
  std::vector<std::int64_t> patch_index(patch.number_of_vertices() + patch.number_of_removed_vertices(), -1);
  for (auto v : patch.vertices())
    patch_index[v.idx()] = v.idx() < n_patch_original ? global[v.idx()] : index_of_new(patch.point(v));
  for (std::int64_t f = 0; f < a_tris.n; ++f)
    if (keep_rest[static_cast<std::size_t>(f)]) {
      out.triangles.push_back({a_tris.data[3 * f], a_tris.data[3 * f + 1], a_tris.data[3 * f + 2]});
      out.triangle_source.push_back(f);
    }
  for (auto f : patch.faces()) {
    if (!keep_patch[f.idx()]) continue;
    std::array<std::int64_t, 3> t{};
    int c = 0;
    for (auto v : CGAL::vertices_around_face(patch.halfedge(f), patch)) t[c++] = patch_index[v.idx()];
    out.triangles.push_back(t);
  }
  for (auto f : b.faces()) {
    if (!keep_b[f.idx()]) continue;
    std::array<std::int64_t, 3> t{};
    int c = 0;
    for (auto v : CGAL::vertices_around_face(b.halfedge(f), b)) t[c++] = index_of_new(b.point(v));
    out.triangles.push_back({t[0], t[2], t[1]});  // B's side of the wall faces away from the material
  }
  out.triangle_source.resize(out.triangles.size(), -1);  // the patch's and B's faces are new
  // A's vertices that no kept face uses (inside B) are dropped; the others keep their order.
  std::vector<std::int64_t> renumber(out.points.size(), -1);
  for (const auto& t : out.triangles)
    for (std::int64_t v : t) renumber[static_cast<std::size_t>(v)] = 0;
  std::int64_t next = 0;
  for (std::size_t i = 0; i < renumber.size(); ++i)
    if (renumber[i] == 0) {
      out.points[static_cast<std::size_t>(next)] = out.points[i];
      out.point_source.push_back(i < static_cast<std::size_t>(a_pts.n) ? static_cast<std::int64_t>(i) : -1);
      renumber[i] = next++;
    }
  out.points.resize(static_cast<std::size_t>(next));
  for (auto& t : out.triangles)
    for (std::int64_t& v : t) v = renumber[static_cast<std::size_t>(v)];
  return true;
}

}  // namespace

PlainMesh mesh_difference(PointsView a_pts, TrianglesView a_tris, PointsView b_pts, TrianglesView b_tris,
                          const std::vector<bool>& a_tested, bool local, bool a_clean) {
  Mesh b = build_mesh(b_pts, b_tris);
  if (!CGAL::is_closed(b)) throw std::invalid_argument("difference needs two closed meshes");
  // Corefinement's precondition: neither operand self-intersects.
  // `a_clean`: the caller tested this A already (the solver's builds share one capped shell).
  if (!a_clean && !self_intersecting_pairs(a_pts, a_tris, a_tested, 1, 0).empty())
    throw std::invalid_argument("first operand of the difference self-intersects");
  if (!self_intersecting_pairs(b_pts, b_tris, {}, 1, 0).empty())
    throw std::invalid_argument("second operand of the difference self-intersects");
  PlainMesh out;
  // Whole meshes are cheap below a scan's density (and keep the light outputs' face order).
  constexpr std::int64_t kLocalFromFaces = 100000;
  if (local && a_tris.n >= kLocalFromFaces && local_difference(a_pts, a_tris, b, out)) return out;
  return full_difference(a_pts, a_tris, b);
}

}  // namespace vessel
