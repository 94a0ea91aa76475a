#include "mesh.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>

namespace vessel {

Mesh build_mesh(PointsView pts, TrianglesView tris) {
  Mesh mesh;
  mesh.reserve(static_cast<Mesh::size_type>(pts.n), 0, static_cast<Mesh::size_type>(tris.n));
  std::vector<Mesh::Vertex_index> vid(static_cast<std::size_t>(pts.n));
  for (std::int64_t i = 0; i < pts.n; ++i) {
    const double* p = pts.data + 3 * i;
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw std::invalid_argument("vertex " + std::to_string(i) + " is not finite");
    vid[static_cast<std::size_t>(i)] = mesh.add_vertex(Point(p[0], p[1], p[2]));
  }
  for (std::int64_t f = 0; f < tris.n; ++f) {
    const std::int64_t* t = tris.data + 3 * f;
    for (int c = 0; c < 3; ++c)
      if (t[c] < 0 || t[c] >= pts.n)
        throw std::invalid_argument("triangle " + std::to_string(f) + " references vertex " +
                                    std::to_string(t[c]) + " out of range");
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      throw std::invalid_argument("triangle " + std::to_string(f) + " repeats a vertex");
    auto face = mesh.add_face(vid[t[0]], vid[t[1]], vid[t[2]]);
    // add_face returns null_face() instead of throwing on non-manifold input.
    if (face == Mesh::null_face())
      throw std::invalid_argument("triangle " + std::to_string(f) +
                                  " makes the mesh non-manifold (edge used twice in one direction)");
  }
  return mesh;
}

std::int64_t component_labels(std::int64_t n, const std::int64_t* a, const std::int64_t* b, std::int64_t m,
                              std::int32_t* labels) {
  std::vector<std::int64_t> parent(static_cast<std::size_t>(n));
  for (std::int64_t i = 0; i < n; ++i) parent[static_cast<std::size_t>(i)] = i;
  auto find = [&](std::int64_t x) {
    while (parent[static_cast<std::size_t>(x)] != x)
      x = parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    return x;
  };
  for (std::int64_t i = 0; i < m; ++i) {
    if (a[i] < 0 || a[i] >= n || b[i] < 0 || b[i] >= n) throw std::invalid_argument("pair references a node out of range");
    const std::int64_t r0 = find(a[i]), r1 = find(b[i]);
    // The lower root wins: each root is its component's lowest node.
    if (r0 != r1) parent[static_cast<std::size_t>(std::max(r0, r1))] = std::min(r0, r1);
  }
  std::int64_t count = 0;
  for (std::int64_t i = 0; i < n; ++i) {
    const std::int64_t r = find(i);
    labels[i] = r == i ? static_cast<std::int32_t>(count++) : labels[r];  // r < i is labelled already
  }
  return count;
}

int resolve_threads(int requested) {
  if (requested > 0) return requested;
  unsigned hw = std::thread::hardware_concurrency();
  return static_cast<int>(std::max(1u, hw));
}

PlainMesh to_plain(const Mesh& mesh) {
  PlainMesh out;
  std::vector<std::int64_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), -1);
  for (auto v : mesh.vertices()) {
    index[v.idx()] = static_cast<std::int64_t>(out.points.size());
    const Point& p = mesh.point(v);
    out.points.push_back({p.x(), p.y(), p.z()});
  }
  for (auto f : mesh.faces()) {
    std::array<std::int64_t, 3> t{};
    int c = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (c == 3) throw std::runtime_error("mesh has a non-triangular face");
      t[c++] = index[v.idx()];
    }
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace vessel
