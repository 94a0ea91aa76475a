// Edge topology and vertex welding of plain face arrays, in linear time: what numpy
// does with sorts of 3F-long keys (a dense scan's 6 M half-edges) and row lexsorts.
#pragma once

#include "mesh.h"

namespace vessel {

// Half-edge h = e * F + f is edge e (0..2) of face f, from faces[f][e] to faces[f][(e + 1) % 3];
// its key is min * n_vertices + max of its two vertices.
struct EdgeSort {
  std::vector<std::int64_t> order;        // half-edges sorted by key, ties in half-edge order (a stable sort)
  std::vector<std::int64_t> starts;       // position in `order` of each distinct key's first half-edge
  std::vector<std::int64_t> unique_keys;  // the distinct keys, ascending
};

// Throws std::invalid_argument on a vertex index outside [0, n_vertices).
EdgeSort sort_edges(TrianglesView tris, std::int64_t n_vertices);

// numpy's round(v * scale) as int64 per coordinate, grouped: `group[i]` is the group of
// vertex i among the `referenced` ones (-1 for the others), groups numbered in the order of
// their first vertex; `first` lists each group's first vertex. Throws std::invalid_argument
// when a rounded coordinate does not fit in int64 or is not finite.
void weld_rounded(PointsView pts, const bool* referenced, double scale, std::vector<std::int64_t>& group,
                  std::vector<std::int64_t>& first);

// Per face: whether no earlier face uses the same three vertices (in any order), by hashing:
// trimesh's unique_faces, the first face of each set, in linear time.
std::vector<bool> first_unique_faces(TrianglesView tris);

// The written order of a mesh: `vertex_order` lists the vertices by (x, y, z), ties by index
// (numpy's stable lexsort); `faces` are renumbered to that order, each rotated to start at its
// lowest vertex (orientation kept), and sorted by (a, b, c), ties by index. Two halves are
// sorted on two threads and merged; the keys with their index are distinct, so the result
// does not depend on the thread count.
void canonical_order(PointsView pts, TrianglesView tris, int threads, std::vector<std::int64_t>& vertex_order,
                     std::vector<std::int64_t>& faces);

// A spatially coherent order of a mesh: faces by the Morton code of their centroid (ties by
// index), `faces` renumbered to `vertex_order`, the vertices in the order those faces first use
// them (unused ones last, in their order). A file's order is whatever its writer left (a
// shuffled 1.9 M-face vessel took 41 s against 18 s in order): manifold3d's conversions, the
// trees and the crossing tests walk memory in face order.
void spatial_order(PointsView pts, TrianglesView tris, int threads, std::vector<std::int64_t>& vertex_order,
                   std::vector<std::int64_t>& faces);

}  // namespace vessel
