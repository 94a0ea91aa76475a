// Bindings of the plain face-array work: measures.h (volumes, areas, heights), topology.h (edge sort,
// orders, unique faces, welding), mesh.h's component_labels and self_intersection.h's triangles_also_in
// (the faces two meshes share).
#include "bind_common.h"
#include "bindings.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "measures.h"
#include "self_intersection.h"
#include "topology.h"

using namespace vessel;

namespace {

// triangles_also_in on the arrays (views checked, the GIL released): shared by the two bindings below.
std::vector<std::int64_t> triangle_matches_of(const DoubleArray& Vm, const IndexArray& Fm, const DoubleArray& Vs,
                                              const IndexArray& Fs) {
  auto mv = points_view(Vm, "vertices");
  auto mf = triangles_view(Fm, "faces");
  auto sv = points_view(Vs, "other_vertices");
  auto sf = triangles_view(Fs, "other_faces");
  py::gil_scoped_release release;
  return triangles_also_in(mv, mf, sv, sf);
}

py::array_t<bool> py_triangles_also_in(const DoubleArray& Vm, const IndexArray& Fm, const DoubleArray& Vs,
                                       const IndexArray& Fs) {
  const std::vector<std::int64_t> in = triangle_matches_of(Vm, Fm, Vs, Fs);
  py::array_t<bool> out(static_cast<py::ssize_t>(in.size()));
  auto o = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < in.size(); ++i) o(static_cast<py::ssize_t>(i)) = in[i] >= 0;
  return out;
}

py::array_t<std::int64_t> py_triangle_matches(const DoubleArray& Vm, const IndexArray& Fm, const DoubleArray& Vs,
                                              const IndexArray& Fs) {
  return index_array(triangle_matches_of(Vm, Fm, Vs, Fs));
}

double py_signed_volume(const DoubleArray& V, const IndexArray& F) {
  auto pv = points_view(V, "vertices");
  auto tv = triangles_view(F, "faces");
  py::gil_scoped_release release;
  return signed_volume(pv, tv);
}

py::array_t<double> py_face_areas(const DoubleArray& V, const IndexArray& F, int threads) {
  auto pv = points_view(V, "vertices");
  auto tv = triangles_view(F, "faces");
  py::array_t<double> out(static_cast<py::ssize_t>(tv.n));
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    face_areas(pv, tv, threads, o);
  }
  return out;
}

py::array_t<bool> py_surely_nondegenerate(const DoubleArray& V, const IndexArray& F, double height, double merge) {
  auto pv = points_view(V, "vertices");
  auto tv = triangles_view(F, "faces");
  py::array_t<bool> out(static_cast<py::ssize_t>(tv.n));
  bool* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    surely_nondegenerate(pv, tv, height, merge, o);
  }
  return out;
}

py::tuple py_edge_sort(const IndexArray& F, std::int64_t n_vertices) {
  auto tv = triangles_view(F, "faces");
  if (n_vertices < 0 || (n_vertices > 0 && n_vertices > (std::int64_t(1) << 62) / n_vertices))
    throw std::invalid_argument("n_vertices squared must fit in int64");
  EdgeSort sorted;
  {
    py::gil_scoped_release release;
    sorted = sort_edges(tv, n_vertices);
  }
  const std::size_t H = sorted.order.size(), E = sorted.starts.size();
  if (H >= (std::size_t(1) << 31))
    return py::make_tuple(index_array(sorted.order), index_array(sorted.starts), index_array(sorted.unique_keys));
  // The narrowest integers that hold them, and each key's count, filled off the GIL: the
  // conversions in numpy took as long as the sort on a 2 M-face mesh.
  py::array_t<std::int32_t> order(static_cast<py::ssize_t>(H)), starts(static_cast<py::ssize_t>(E)),
      counts(static_cast<py::ssize_t>(E));
  {
    std::int32_t *o = order.mutable_data(), *st = starts.mutable_data(), *c = counts.mutable_data();
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < H; ++i) o[i] = static_cast<std::int32_t>(sorted.order[i]);
    for (std::size_t i = 0; i < E; ++i) {
      st[i] = static_cast<std::int32_t>(sorted.starts[i]);
      c[i] = static_cast<std::int32_t>((i + 1 < E ? sorted.starts[i + 1] : static_cast<std::int64_t>(H)) - sorted.starts[i]);
    }
  }
  return py::make_tuple(order, starts, index_array(sorted.unique_keys), counts);
}

// (vertex order, faces renumbered) of one of topology.h's orders, the GIL released while it runs.
template <class Order>
py::tuple order_and_faces(const DoubleArray& V, const IndexArray& F, int threads, Order order) {
  auto pv = points_view(V, "vertices");
  auto tv = triangles_view(F, "faces");
  std::vector<std::int64_t> vertex_order, faces;
  {
    py::gil_scoped_release release;
    order(pv, tv, threads, vertex_order, faces);
  }
  py::array_t<std::int64_t> f({static_cast<py::ssize_t>(tv.n), static_cast<py::ssize_t>(3)});
  std::copy(faces.begin(), faces.end(), f.mutable_data());
  return py::make_tuple(index_array(vertex_order), f);
}

py::tuple py_canonical_order(const DoubleArray& V, const IndexArray& F, int threads) {
  return order_and_faces(V, F, threads, canonical_order);
}

py::tuple py_spatial_order(const DoubleArray& V, const IndexArray& F, int threads) {
  return order_and_faces(V, F, threads, spatial_order);
}

py::array_t<bool> py_first_unique_faces(const IndexArray& F) {
  auto tv = triangles_view(F, "faces");
  std::vector<bool> first;
  {
    py::gil_scoped_release release;
    first = first_unique_faces(tv);
  }
  py::array_t<bool> out(static_cast<py::ssize_t>(first.size()));
  bool* o = out.mutable_data();
  for (std::size_t i = 0; i < first.size(); ++i) o[i] = first[i];
  return out;
}

py::tuple py_weld_rounded(const DoubleArray& V, const BoolArray& referenced, double scale) {
  auto pv = points_view(V, "vertices");
  if (referenced.ndim() != 1 || referenced.shape(0) != pv.n)
    throw std::invalid_argument("referenced must have one entry per vertex");
  std::vector<std::int64_t> group, first;
  {
    py::gil_scoped_release release;
    weld_rounded(pv, referenced.data(), scale, group, first);
  }
  return py::make_tuple(index_array(group), index_array(first));
}

py::tuple py_component_labels(std::int64_t n, const IndexArray& a, const IndexArray& b) {
  if (a.ndim() != 1 || b.ndim() != 1 || a.shape(0) != b.shape(0))
    throw std::invalid_argument("a and b must be 1-D arrays of one length");
  if (n < 0 || n >= (std::int64_t(1) << 31)) throw std::invalid_argument("n must be in [0, 2**31)");
  py::array_t<std::int32_t> labels(static_cast<py::ssize_t>(n));
  std::int64_t count = 0;
  const std::int64_t *pa = a.data(), *pb = b.data(), m = a.shape(0);
  std::int32_t* pl = labels.mutable_data();
  {
    py::gil_scoped_release release;
    count = component_labels(n, pa, pb, m, pl);
  }
  return py::make_tuple(count, labels);
}

py::array_t<double> py_component_volumes(const DoubleArray& V, const IndexArray& F,
                                         const py::array_t<std::int32_t, py::array::c_style | py::array::forcecast>& labels,
                                         std::int64_t count) {
  auto pv = points_view(V, "vertices");
  auto tv = triangles_view(F, "faces");
  if (labels.ndim() != 1 || labels.shape(0) != tv.n) throw std::invalid_argument("labels must be one per face");
  if (count < 0) throw std::invalid_argument("count must be non-negative");
  py::array_t<double> volumes(static_cast<py::ssize_t>(count));
  const std::int32_t* pl = labels.data();
  double* out = volumes.mutable_data();
  {
    py::gil_scoped_release release;
    component_volumes(pv, tv, pl, count, out);
  }
  return volumes;
}

}  // namespace

void vessel::bind_mesh(py::module_& m) {
  m.def("component_labels", &py_component_labels, py::arg("n"), py::arg("a"), py::arg("b"),
        "(count, labels (n,) int32): connected components of n nodes joined by the pairs (a[i], b[i]),\n"
        "numbered in the order of their lowest node (as scipy's connected_components).");
  m.def("component_volumes", &py_component_volumes, py::arg("vertices"), py::arg("faces"), py::arg("labels"),
        py::arg("count"),
        "(count,) signed volume of each labelled closed face set (divergence theorem, compensated sum in face\n"
        "order: deterministic).");
  m.def("triangles_also_in", &py_triangles_also_in, py::arg("vertices"), py::arg("faces"),
        py::arg("other_vertices"), py::arg("other_faces"),
        "Bool per face: the triangle is also one of the other mesh's, by exact vertex coordinates.");
  m.def("triangle_matches", &py_triangle_matches, py::arg("vertices"), py::arg("faces"),
        py::arg("other_vertices"), py::arg("other_faces"),
        "Int64 per face: the other mesh's triangle with the same corners (exact coordinates), or -1.");
  m.def("signed_volume", &py_signed_volume, py::arg("vertices"), py::arg("faces"),
        "Signed enclosed volume of the triangles (divergence theorem, compensated sum; negative: inside out).");
  m.def("face_areas", &py_face_areas, py::arg("vertices"), py::arg("faces"), py::arg("threads") = 0,
        "(F,) triangle areas, trimesh's area_faces bit for bit (the same products in the same order).");
  m.def("surely_nondegenerate", &py_surely_nondegenerate, py::arg("vertices"), py::arg("faces"), py::arg("height"),
        py::arg("merge"),
        "Bool per face: both heights surely above `height` and both edges from vertex 0 above 2 * `merge`\n"
        "(a factor 2 to spare); unmarked faces need the exact test.");
  m.def("edge_sort", &py_edge_sort, py::arg("faces"), py::arg("n_vertices"),
        "(order, starts, unique_keys[, counts]): half-edges h = e * F + f sorted stably by their undirected\n"
        "edge's key min * n_vertices + max, where each distinct key starts, and the keys (linear time);\n"
        "below 2^31 half-edges order, starts and each key's count as int32, else the first three as int64.");
  m.def("canonical_order", &py_canonical_order, py::arg("vertices"), py::arg("faces"), py::arg("threads") = 0,
        "(vertex_order, faces) int64: the vertices by (x, y, z) as numpy's stable lexsort, and the faces\n"
        "renumbered, rotated to start at their lowest vertex and sorted by rows, stably (vesselcgal.io).");
  m.def("spatial_order", &py_spatial_order, py::arg("vertices"), py::arg("faces"), py::arg("threads") = 0,
        "(vertex_order, faces) int64: the faces by the Morton code of their centroid (ties by index), renumbered\n"
        "to the vertices in the order those faces first use them, unused vertices last (vesselcgal.io).");
  m.def("first_unique_faces", &py_first_unique_faces, py::arg("faces"),
        "Bool per face: no earlier face has the same three vertices (trimesh's unique_faces), by hashing.");
  m.def("weld_rounded", &py_weld_rounded, py::arg("vertices"), py::arg("referenced"), py::arg("scale"),
        "(group, first) int64: the referenced vertices grouped by round(v * scale) (numpy's rounding),\n"
        "groups numbered by first occurrence (-1: unreferenced), and each group's first vertex.");
}
