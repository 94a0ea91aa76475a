// pybind11 layer only: array checks, GIL release, exception translation.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <CGAL/assertions_behaviour.h>
#include <CGAL/exceptions.h>
#include <CGAL/version.h>

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>

#include "boolean.h"
#include "distance.h"
#include "extrude.h"
#include "field.h"
#include "flat_vertices.h"
#include "hole_filling.h"
#include "inside.h"
#include "isosurface.h"
#include "measures.h"
#include "self_intersection.h"
#include "topology.h"

namespace py = pybind11;
using namespace vessel;

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using IndexArray = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;
using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
using SlotArray = py::array_t<std::int32_t, py::array::c_style | py::array::forcecast>;
using BoolArray = py::array_t<bool, py::array::c_style | py::array::forcecast>;
// Arrays the core writes into: exactly this dtype and C-contiguous, never a converted copy
// (bound with .noconvert(), so a wrong array raises TypeError instead of losing the writes).
using FloatOut = py::array_t<float, py::array::c_style>;
using BoolOut = py::array_t<bool, py::array::c_style>;

namespace {

PointsView points_view(const DoubleArray& a, const char* name) {
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw std::invalid_argument(std::string(name) + " must have shape (n, 3)");
  return {a.data(), static_cast<std::int64_t>(a.shape(0))};
}

TrianglesView triangles_view(const IndexArray& a, const char* name) {
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw std::invalid_argument(std::string(name) + " must have shape (n, 3)");
  return {a.data(), static_cast<std::int64_t>(a.shape(0))};
}

py::tuple py_unsigned_distance(const DoubleArray& V, const IndexArray& F, const DoubleArray& Q,
                               int threads, bool with_closest) {
  auto pv = points_view(V, "vertices");
  auto tv = triangles_view(F, "faces");
  auto qv = points_view(Q, "queries");
  py::array_t<double> dist(qv.n);
  py::array_t<double> closest;
  if (with_closest) closest = py::array_t<double>({qv.n, static_cast<std::int64_t>(3)});
  double* dptr = dist.mutable_data();
  double* cptr = with_closest ? closest.mutable_data() : nullptr;
  {
    py::gil_scoped_release release;
    unsigned_distance(pv, tv, qv, threads, dptr, cptr);
  }
  if (with_closest) return py::make_tuple(dist, closest);
  return py::make_tuple(dist, py::none());
}

std::vector<bool> face_mask(const std::optional<py::array_t<bool>>& mask, std::int64_t n_faces, const char* name) {
  std::vector<bool> out;
  if (!mask) return out;
  auto t = mask->unchecked<1>();
  if (t.shape(0) != n_faces) throw std::invalid_argument(std::string(name) + " must have one entry per face");
  out.resize(static_cast<std::size_t>(n_faces));
  for (std::int64_t i = 0; i < n_faces; ++i) out[static_cast<std::size_t>(i)] = t(i);
  return out;
}

py::array_t<std::int64_t> py_self_intersections(const DoubleArray& V, const IndexArray& F, std::int64_t limit,
                                                int threads, const std::optional<py::array_t<bool>>& tested,
                                                std::optional<py::array_t<std::uint8_t>> found) {
  auto pv = points_view(V, "vertices");
  auto tv = triangles_view(F, "faces");
  const std::vector<bool> mask = face_mask(tested, tv.n, "tested");
  std::uint8_t* flag = nullptr;
  if (found) {
    if (found->size() < 1 || !found->writeable()) throw std::invalid_argument("found must be a writeable uint8 array");
    flag = found->mutable_data();
  }
  std::vector<std::pair<std::int64_t, std::int64_t>> pairs;
  {
    py::gil_scoped_release release;
    pairs = self_intersecting_pairs(pv, tv, mask, limit, threads, flag);
  }
  py::array_t<std::int64_t> out({static_cast<std::int64_t>(pairs.size()), static_cast<std::int64_t>(2)});
  auto o = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    o(i, 0) = pairs[i].first;
    o(i, 1) = pairs[i].second;
  }
  return out;
}

py::array_t<std::int64_t> index_array(const std::vector<std::int64_t>& x);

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

py::array_t<std::int64_t> index_array(const std::vector<std::int64_t>& x) {
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(x.size()));
  std::copy(x.begin(), x.end(), out.mutable_data());
  return out;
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

py::tuple plain_to_arrays(const PlainMesh& m) {
  py::array_t<double> V({static_cast<std::int64_t>(m.points.size()), static_cast<std::int64_t>(3)});
  py::array_t<std::int64_t> F({static_cast<std::int64_t>(m.triangles.size()), static_cast<std::int64_t>(3)});
  auto v = V.mutable_unchecked<2>();
  auto f = F.mutable_unchecked<2>();
  for (std::size_t i = 0; i < m.points.size(); ++i)
    for (int c = 0; c < 3; ++c) v(i, c) = m.points[i][c];
  for (std::size_t i = 0; i < m.triangles.size(); ++i)
    for (int c = 0; c < 3; ++c) f(i, c) = m.triangles[i][c];
  return py::make_tuple(V, F);
}

py::tuple py_remove_flat_vertices(const DoubleArray& V, const IndexArray& F, const IndexArray& G, double tolerance,
                                  int max_passes, int threads) {
  auto pv = points_view(V, "vertices");
  auto tv = triangles_view(F, "faces");
  if (G.ndim() != 1 || G.shape(0) != tv.n) throw std::invalid_argument("groups must have one entry per face");
  FlatRemoval r;
  {
    py::gil_scoped_release release;
    r = remove_flat_vertices(pv, tv, G.data(), tolerance, max_passes, threads);
  }
  py::tuple arrays = plain_to_arrays(r.mesh);
  return py::make_tuple(arrays[0], arrays[1], index_array(r.groups), index_array(r.mesh.point_source), r.max_error,
                        r.passes);
}

py::array_t<std::int64_t> py_triangulate_loop(const DoubleArray& P) {
  auto pv = points_view(P, "loop");
  std::vector<std::array<std::int64_t, 3>> tris;
  {
    py::gil_scoped_release release;
    tris = triangulate_loop(pv);
  }
  py::array_t<std::int64_t> out({static_cast<std::int64_t>(tris.size()), static_cast<std::int64_t>(3)});
  auto o = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < tris.size(); ++i)
    for (int c = 0; c < 3; ++c) o(i, c) = tris[i][c];
  return out;
}

py::array_t<bool> py_points_inside(const DoubleArray& V, const IndexArray& F, const DoubleArray& Q, int threads) {
  auto pv = points_view(V, "vertices");
  auto tv = triangles_view(F, "faces");
  auto qv = points_view(Q, "queries");
  std::vector<std::uint8_t> flags(static_cast<std::size_t>(qv.n));
  {
    py::gil_scoped_release release;
    points_inside(pv, tv, qv, threads, flags.data());
  }
  py::array_t<bool> out(qv.n);
  auto o = out.mutable_unchecked<1>();
  for (std::int64_t i = 0; i < qv.n; ++i) o(i) = flags[static_cast<std::size_t>(i)] != 0;
  return out;
}

py::tuple py_extrude(const DoubleArray& V, const IndexArray& F, const DoubleArray& offsets) {
  auto pv = points_view(V, "vertices");
  auto tv = triangles_view(F, "faces");
  auto ov = points_view(offsets, "offsets");
  PlainMesh m;
  {
    py::gil_scoped_release release;
    m = extrude_patch(pv, tv, ov);
  }
  return plain_to_arrays(m);
}

py::tuple py_isosurface(const DoubleArray& field, const DoubleArray& origin, double spacing, double facet_size,
                        double facet_distance, double facet_angle, double relative_error) {
  if (field.ndim() != 3) throw std::invalid_argument("field must be a 3-D array");
  if (origin.ndim() != 1 || origin.shape(0) != 3) throw std::invalid_argument("origin must have shape (3,)");
  if (!(spacing > 0)) throw std::invalid_argument("spacing must be > 0");
  GridView g{field.data(), field.shape(0), field.shape(1), field.shape(2), {origin.at(0), origin.at(1), origin.at(2)}, spacing};
  IsosurfaceOptions opt{facet_size, facet_distance, facet_angle, relative_error};
  PlainMesh m;
  {
    py::gil_scoped_release release;
    m = mesh_isosurface(g, opt);
  }
  return plain_to_arrays(m);
}

BlockGridView block_view(const SlotArray& slot, const FloatArray& constant, const FloatArray& values,
                         const DoubleArray& origin, double spacing) {
  if (slot.ndim() != 3) throw std::invalid_argument("slot must be a 3-D array");
  if (constant.ndim() != 3 || constant.shape(0) != slot.shape(0) || constant.shape(1) != slot.shape(1) ||
      constant.shape(2) != slot.shape(2))
    throw std::invalid_argument("constant must have the shape of slot");
  if (values.ndim() != 4 || values.shape(1) != values.shape(2) || values.shape(1) != values.shape(3) || values.shape(1) < 2)
    throw std::invalid_argument("values must have shape (n, B+1, B+1, B+1)");
  if (origin.ndim() != 1 || origin.shape(0) != 3) throw std::invalid_argument("origin must have shape (3,)");
  if (!(spacing > 0)) throw std::invalid_argument("spacing must be > 0");
  const std::int64_t n_slots = values.shape(0);
  const std::int32_t* sp = slot.data();
  for (std::int64_t i = 0; i < slot.size(); ++i)
    if (sp[i] >= n_slots) throw std::invalid_argument("slot index out of range");
  return BlockGridView{sp,
                       constant.data(),
                       values.data(),
                       {slot.shape(0), slot.shape(1), slot.shape(2)},
                       static_cast<int>(values.shape(1) - 1),
                       {origin.at(0), origin.at(1), origin.at(2)},
                       spacing,
                       {0.0, 0.0, 0.0},
                       0.0};
}

py::tuple py_isosurface_blocks(const SlotArray& slot, const FloatArray& constant, const FloatArray& values,
                               const DoubleArray& origin, double spacing, const DoubleArray& centre, double radius,
                               double facet_size, double facet_distance, double facet_angle, double relative_error,
                               bool manifold) {
  BlockGridView g = block_view(slot, constant, values, origin, spacing);
  if (centre.ndim() != 1 || centre.shape(0) != 3) throw std::invalid_argument("centre must have shape (3,)");
  for (int a = 0; a < 3; ++a) g.centre[a] = centre.at(a);
  g.radius = radius;
  IsosurfaceOptions opt{facet_size, facet_distance, facet_angle, relative_error, manifold};
  PlainMesh m;
  {
    py::gil_scoped_release release;
    m = mesh_isosurface_blocks(g, opt);
  }
  return plain_to_arrays(m);
}

py::tuple py_sample_blocks(const SlotArray& slot, const FloatArray& constant, const FloatArray& values,
                           const DoubleArray& origin, double spacing, const DoubleArray& points, int threads) {
  BlockGridView g = block_view(slot, constant, values, origin, spacing);
  auto pv = points_view(points, "points");
  py::array_t<double> vals(pv.n);
  py::array_t<double> grads({pv.n, static_cast<std::int64_t>(3)});
  double* vp = vals.mutable_data();
  double* gp = grads.mutable_data();
  {
    py::gil_scoped_release release;
    sample_blocks(g, pv, threads, vp, gp);
  }
  return py::make_tuple(vals, grads);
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

py::tuple py_difference(const DoubleArray& VA, const IndexArray& FA, const DoubleArray& VB, const IndexArray& FB,
                        const std::optional<py::array_t<bool>>& a_tested, bool local, bool sources, bool a_clean) {
  auto a = points_view(VA, "a vertices");
  auto af = triangles_view(FA, "a faces");
  auto b = points_view(VB, "b vertices");
  auto bf = triangles_view(FB, "b faces");
  const std::vector<bool> mask = face_mask(a_tested, af.n, "a_tested");
  PlainMesh m;
  {
    py::gil_scoped_release release;
    m = mesh_difference(a, af, b, bf, mask, local, a_clean);
  }
  py::tuple arrays = plain_to_arrays(m);
  if (!sources) return arrays;
  return py::make_tuple(arrays[0], arrays[1], index_array(m.point_source), index_array(m.triangle_source));
}

// Rows written in place by block: every slot in range and used once (rows are written by one
// thread each), every block in the lattice of `shape`.
void check_block_rows(const IndexArray& blocks, const IndexArray& slots, py::ssize_t n_slots,
                      const std::int64_t shape[3]) {
  std::vector<char> seen(static_cast<std::size_t>(n_slots), 0);
  for (py::ssize_t i = 0; i < slots.size(); ++i) {
    const std::int64_t s = slots.data()[i], b = blocks.data()[i];
    if (s < 0 || s >= n_slots || seen[static_cast<std::size_t>(s)]++)
      throw std::invalid_argument("slots must be distinct and in range");
    if (b < 0 || b >= shape[0] * shape[1] * shape[2]) throw std::invalid_argument("block out of range");
  }
}

// vesselcgal.errors.NativeError and NativeInputError, set once at import.
py::handle native_error;
py::handle native_input_error;

}  // namespace

PYBIND11_MODULE(_native, m) {
  m.doc() = "vesselcgal compiled core (CGAL " CGAL_VERSION_STR ")";
  // CGAL preconditions would otherwise abort the interpreter; make them throw.
  CGAL::set_error_behaviour(CGAL::THROW_EXCEPTION);
  CGAL::set_warning_behaviour(CGAL::CONTINUE);
  // Every failure of the core reaches Python as vesselcgal.errors.NativeError (a VesselError):
  // NativeInputError (also a ValueError) for an argument the core refuses, NativeError for
  // CGAL's exceptions and preconditions and for an algorithm that found no result.
  {
    py::module_ errors = py::module_::import("vesselcgal.errors");
    native_error = py::object(errors.attr("NativeError")).release();  // held for the interpreter's life
    native_input_error = py::object(errors.attr("NativeInputError")).release();
  }
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const CGAL::Failure_exception& e) {
      py::set_error(native_error, (std::string("CGAL failed: ") + e.what()).c_str());
    } catch (const std::invalid_argument& e) {
      py::set_error(native_input_error, e.what());
    } catch (const std::runtime_error& e) {
      py::set_error(native_error, e.what());
    }
  });

  m.attr("cgal_version") = CGAL_VERSION_STR;
  m.def("unsigned_distance", &py_unsigned_distance, py::arg("vertices"), py::arg("faces"),
        py::arg("queries"), py::arg("threads") = 0, py::arg("with_closest") = false,
        "Exact distance from each query point to a triangle mesh (CGAL AABB tree); returns\n"
        "(distance (n,), closest points (n, 3) or None). Runs without the GIL on `threads`\n"
        "threads (0: all cores).");
  m.def("self_intersections", &py_self_intersections, py::arg("vertices"), py::arg("faces"),
        py::arg("limit") = 0, py::arg("threads") = 0, py::arg("tested") = py::none(), py::arg("found") = py::none(),
        "Pairs (m, 2), sorted, of intersecting face indices (PMP::self_intersections' tests).\n"
        "The mesh must be a valid polygon mesh; at most `limit` pairs (0: all). `tested` (bool per\n"
        "face): only pairs with a marked face are tested (the unmarked ones are known not to cross).\n"
        "`found` (uint8 array): set to 1 as soon as a first pair is found, while the test goes on.");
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
  m.def("remove_flat_vertices", &py_remove_flat_vertices, py::arg("vertices"), py::arg("faces"), py::arg("groups"),
        py::arg("tolerance"), py::arg("max_passes") = 8, py::arg("threads") = 0,
        "(vertices, faces, groups, sources, max_error, passes): the mesh less the vertices it can lose within\n"
        "`tolerance` (each collapsed into a corner of its fan, see flat_vertices.h); `sources`: each kept vertex's\n"
        "index, `max_error`: a bound on the distance between the two surfaces both ways (vesselcgal.proxy).");
  m.def("triangulate_loop", &py_triangulate_loop, py::arg("loop"),
        "Triangles (m, 3) indexing the (n, 3) closed polyline, by PMP::triangulate_hole_polyline.");
  m.def("points_inside", &py_points_inside, py::arg("vertices"), py::arg("faces"), py::arg("queries"),
        py::arg("threads") = 0, "Boolean (n,): query inside or on the closed mesh (Side_of_triangle_mesh).");
  m.def("extrude", &py_extrude, py::arg("vertices"), py::arg("faces"), py::arg("offsets"),
        "Closed solid between an open patch and its copy moved by offsets (V, 3) (PMP::extrude_mesh);\n"
        "returns (vertices, faces), outward oriented.");
  m.def("isosurface", &py_isosurface, py::arg("field"), py::arg("origin"), py::arg("spacing"), py::arg("facet_size"),
        py::arg("facet_distance"), py::arg("facet_angle") = 25.0, py::arg("relative_error") = 1e-6,
        "Closed surface of {field > 0} (trilinear) meshed by CGAL Mesh_3; returns (vertices, faces).");
  m.def("isosurface_blocks", &py_isosurface_blocks, py::arg("slot"), py::arg("constant"), py::arg("values"),
        py::arg("origin"), py::arg("spacing"), py::arg("centre"), py::arg("radius"), py::arg("facet_size"),
        py::arg("facet_distance"), py::arg("facet_angle") = 25.0, py::arg("relative_error") = 1e-6,
        py::arg("manifold") = true,
        "Closed surface of {field > 0} for a block-stored field (see BlockGridView) by CGAL Mesh_3\n"
        "(manifold: Mesh_3's manifold() topology criterion, else non_manifold()).");

  // Rows of per-slot node arrays, checked: every slot in range, shapes (slots, nodes).
  auto check_slots = [](const IndexArray& slots, py::ssize_t n_slots) {
    for (py::ssize_t i = 0; i < slots.size(); ++i)
      if (slots.data()[i] < 0 || slots.data()[i] >= n_slots)
        throw std::invalid_argument("slot " + std::to_string(slots.data()[i]) + " out of range");
  };
  m.def(
      "offset_values",
      [check_slots](const FloatArray& d, const BoolArray& inside, const IndexArray& slots, double k, float outside,
                    int threads) {
        if (d.ndim() != 2 || inside.ndim() != 2 || d.shape(0) != inside.shape(0) || d.shape(1) != inside.shape(1))
          throw std::invalid_argument("distances and inside must be (slots, nodes) alike");
        if (!(k > 0)) throw std::invalid_argument("wall offset k must be > 0");
        check_slots(slots, d.shape(0));
        const std::int64_t rows = slots.size(), nodes = d.shape(1);
        py::array_t<float> g({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(nodes)});
        float* out = g.mutable_data();
        const float* pd = d.data();
        const bool* pi = inside.data();
        const std::int64_t* ps = slots.data();
        {
          py::gil_scoped_release release;
          offset_values(pd, pi, ps, rows, nodes, k, outside, threads, out);
        }
        return g;
      },
      py::arg("distances"), py::arg("inside"), py::arg("slots"), py::arg("k"), py::arg("outside"),
      py::arg("threads") = 0,
      "float32 (len(slots), nodes): (d - k/2) - k/2 where inside, else `outside`, from rows `slots`\n"
      "(the paper's D(k) = |d - k/2| - k/2 where d >= k/2, of the same sign nearer E; see field.h).");
  m.def(
      "cavity_fractions",
      [check_slots](const FloatArray& g, const BoolArray& inside, const IndexArray& slots, const BoolArray& own,
                    double h, int threads) {
        if (g.ndim() != 2 || inside.ndim() != 2 || g.shape(1) != inside.shape(1) || own.size() != g.shape(1) ||
            slots.size() != g.shape(0))
          throw std::invalid_argument("g (rows, nodes), inside (slots, nodes), slots (rows,), own (nodes,)");
        if (!(h > 0)) throw std::invalid_argument("spacing must be > 0");
        check_slots(slots, inside.shape(0));
        py::array_t<double> out(g.shape(0));
        double* po = out.mutable_data();
        const float* pg = g.data();
        const bool *pi = inside.data(), *pown = own.data();
        const std::int64_t* ps = slots.data();
        const std::int64_t rows = g.shape(0), nodes = g.shape(1);
        {
          py::gil_scoped_release release;
          cavity_fractions(pg, pi, ps, rows, nodes, pown, h, threads, po);
        }
        return out;
      },
      py::arg("g"), py::arg("inside"), py::arg("slots"), py::arg("own"), py::arg("spacing"), py::arg("threads") = 0,
      "Per row r: sum over own & inside[slots[r]] nodes of clip(1/2 + g / h, 0, 1) (cell-fraction volume / h^3).");
  m.def("sample_blocks", &py_sample_blocks, py::arg("slot"), py::arg("constant"), py::arg("values"), py::arg("origin"),
        py::arg("spacing"), py::arg("points"), py::arg("threads") = 0,
        "Values (n,) and gradients (n, 3) of a block-stored field (trilinear) at points.");

  py::class_<DistanceTree>(m, "DistanceTree", "CGAL AABB tree of a triangle soup, for repeated distance queries.")
      .def(py::init([](const DoubleArray& V, const IndexArray& F) {
             auto pv = points_view(V, "vertices");
             auto tv = triangles_view(F, "faces");
             py::gil_scoped_release release;
             return new DistanceTree(pv, tv);
           }),
           py::arg("vertices"), py::arg("faces"))
      .def_property_readonly("n_triangles", &DistanceTree::n_triangles)
      .def(
          "distances",
          [](const DistanceTree& t, const DoubleArray& Q, int threads) {
            auto qv = points_view(Q, "queries");
            py::array_t<double> out(qv.n);
            double* o = out.mutable_data();
            {
              py::gil_scoped_release release;
              t.distances(qv, threads, o);
            }
            return out;
          },
          py::arg("queries"), py::arg("threads") = 0, "Exact distance (n,) of each query point to the soup.")
      .def(
          "heights",
          [](const DistanceTree& t, const DoubleArray& Q, const DoubleArray& normals, const DoubleArray& values,
             int threads) {
            auto qv = points_view(Q, "queries");
            auto nv = points_view(normals, "normals");
            if (nv.n != t.n_vertices() || values.ndim() != 1 || values.shape(0) != nv.n)
              throw std::invalid_argument("normals and values must have one entry per vertex of the tree's mesh");
            py::array_t<double> u(qv.n), s(qv.n), l(qv.n), w(qv.n);
            double *pu = u.mutable_data(), *ps = s.mutable_data(), *pl = l.mutable_data(), *pw = w.mutable_data();
            const double *pn = nv.data, *pval = values.data();
            {
              py::gil_scoped_release release;
              t.heights(qv, pn, pval, threads, pu, ps, pl, pw);
            }
            return py::make_tuple(u, s, l, w);
          },
          py::arg("queries"), py::arg("normals"), py::arg("values"), py::arg("threads") = 0,
          "(distance, height, lateral, value) of each query over the surface (see distance.h).")
      .def(
          "heights_nodes",
          [](const DistanceTree& t, const IndexArray& blocks, const IndexArray& slots, const BoolArray& want,
             const IndexArray& shape, const DoubleArray& origin, double h, int block, const DoubleArray& normals,
             const DoubleArray& values, FloatOut distance, FloatOut height, FloatOut lateral, FloatOut value,
             BoolOut done, int threads) {
            const std::int64_t n = slots.size();
            const std::int64_t nodes = static_cast<std::int64_t>(block + 1) * (block + 1) * (block + 1);
            if (blocks.size() != n || want.ndim() != 2 || want.shape(0) != n || want.shape(1) != nodes)
              throw std::invalid_argument("blocks (n,), slots (n,) and want (n, (block+1)^3) must match");
            for (const auto* a : {&distance, &height, &lateral, &value})
              if (a->ndim() != 2 || a->shape(1) != nodes || a->shape(0) != done.shape(0))
                throw std::invalid_argument("outputs must be (slots, (block+1)^3) like done");
            if (done.ndim() != 2 || done.shape(1) != nodes) throw std::invalid_argument("done must be (slots, (block+1)^3)");
            auto nv = points_view(normals, "normals");
            if (nv.n != t.n_vertices() || values.ndim() != 1 || values.shape(0) != nv.n)
              throw std::invalid_argument("normals and values must have one entry per vertex of the tree's mesh");
            if (shape.size() != 3 || origin.size() != 3 || !(h > 0)) throw std::invalid_argument("bad lattice");
            const std::int64_t sh[3] = {shape.at(0), shape.at(1), shape.at(2)};
            check_block_rows(blocks, slots, done.shape(0), sh);
            const double o[3] = {origin.at(0), origin.at(1), origin.at(2)};
            const auto* pw = reinterpret_cast<const std::uint8_t*>(want.data());
            auto* pd = reinterpret_cast<std::uint8_t*>(done.mutable_data());
            float *pu = distance.mutable_data(), *ph = height.mutable_data(), *pl = lateral.mutable_data(),
                  *pv = value.mutable_data();
            const std::int64_t *pb = blocks.data(), *ps = slots.data();
            {
              py::gil_scoped_release release;
              t.heights_nodes(pb, ps, n, pw, sh, o, h, block, nv.data, values.data(), threads, pu, ph, pl, pv, pd);
            }
          },
          py::arg("blocks"), py::arg("slots"), py::arg("want"), py::arg("shape"), py::arg("origin"),
          py::arg("spacing"), py::arg("block"), py::arg("normals"), py::arg("values"), py::arg("distance").noconvert(),
          py::arg("height").noconvert(), py::arg("lateral").noconvert(), py::arg("value").noconvert(),
          py::arg("done").noconvert(), py::arg("threads") = 0,
          "heights() at the wanted nodes of blocks not done yet, in place in rows `slots` (see distance.h).")
      .def(
          "refine_blocks",
          [](const DistanceTree& t, FloatOut values, FloatOut radius, const IndexArray& slots, const IndexArray& blocks,
             const IndexArray& slot_table, const IndexArray& shape, const DoubleArray& origin, double h, int block,
             const DoubleArray& lo, const DoubleArray& hi, int threads) {
            const std::int64_t n = slots.size();
            const std::int64_t nodes = static_cast<std::int64_t>(block + 1) * (block + 1) * (block + 1);
            if (values.ndim() != 2 || values.shape(1) != nodes || radius.ndim() != 2 ||
                radius.shape(0) != values.shape(0) || radius.shape(1) != nodes)
              throw std::invalid_argument("values and radius must have shape (slots, (block+1)^3)");
            if (blocks.size() != n || lo.size() != n || hi.size() != n || origin.size() != 3 || shape.size() != 3)
              throw std::invalid_argument("blocks, lo and hi must have one entry per slot; origin and shape 3");
            const std::int64_t sh[3] = {shape.at(0), shape.at(1), shape.at(2)};
            if (slot_table.size() != sh[0] * sh[1] * sh[2])
              throw std::invalid_argument("slot_table must have one entry per block of the lattice");
            const std::int64_t rows = values.shape(0);
            for (std::int64_t i = 0; i < n; ++i)
              if (slots.data()[i] < 0 || slots.data()[i] >= rows || blocks.data()[i] < 0 ||
                  blocks.data()[i] >= slot_table.size() || slot_table.data()[blocks.data()[i]] != slots.data()[i])
                throw std::invalid_argument("slot " + std::to_string(i) + " does not match slot_table");
            for (std::int64_t i = 0; i < slot_table.size(); ++i)
              if (slot_table.data()[i] >= rows) throw std::invalid_argument("slot_table refers past the rows");
            if (!(h > 0)) throw std::invalid_argument("spacing must be > 0");
            float* v = values.mutable_data();
            float* r = radius.mutable_data();
            const double o[3] = {origin.at(0), origin.at(1), origin.at(2)};
            std::int64_t queries = 0;
            {
              py::gil_scoped_release release;
              t.refine_blocks(v, r, slots.data(), blocks.data(), n, slot_table.data(), sh, o, h, block, lo.data(),
                              hi.data(), threads, &queries);
            }
            return queries;
          },
          py::arg("values").noconvert(), py::arg("radius").noconvert(), py::arg("slots"), py::arg("blocks"),
          py::arg("slot_table"),
          py::arg("shape"), py::arg("origin"), py::arg("spacing"), py::arg("block"), py::arg("lo"), py::arg("hi"),
          py::arg("threads") = 0,
          "Narrow-band refinement of node blocks in place (see vesselcgal.band); returns the number of queries.");

  py::class_<InsideTest>(m, "InsideTest", "Side_of_triangle_mesh of a closed mesh, for repeated queries.")
      .def(py::init([](const DoubleArray& V, const IndexArray& F) {
             auto pv = points_view(V, "vertices");
             auto tv = triangles_view(F, "faces");
             py::gil_scoped_release release;
             return new InsideTest(pv, tv);
           }),
           py::arg("vertices"), py::arg("faces"))
      .def(
          "inside",
          [](const InsideTest& t, const DoubleArray& Q, int threads) {
            auto qv = points_view(Q, "queries");
            py::array_t<bool> out(qv.n);
            static_assert(sizeof(bool) == sizeof(std::uint8_t), "bool is one byte");
            auto* o = reinterpret_cast<std::uint8_t*>(out.mutable_data());
            {
              py::gil_scoped_release release;
              t.inside(qv, threads, o);
            }
            return out;
          },
          py::arg("queries"), py::arg("threads") = 0, "Boolean (n,): query inside or on the mesh.")
      .def(
          "test_nodes",
          [](const InsideTest& t, const IndexArray& blocks, const IndexArray& slots, const BoolArray& need,
             const IndexArray& shape, const DoubleArray& origin, double h, int block,
             BoolOut inside, BoolOut done, int threads) {
            const std::int64_t n = slots.size();
            const std::int64_t nodes = static_cast<std::int64_t>(block + 1) * (block + 1) * (block + 1);
            if (blocks.size() != n || need.ndim() != 2 || need.shape(0) != n || need.shape(1) != nodes)
              throw std::invalid_argument("blocks (n,), slots (n,) and need (n, (block+1)^3) must match");
            if (inside.ndim() != 2 || done.ndim() != 2 || inside.shape(1) != nodes || done.shape(0) != inside.shape(0) ||
                done.shape(1) != nodes)
              throw std::invalid_argument("inside and done must be (slots, (block+1)^3)");
            if (shape.size() != 3 || origin.size() != 3 || !(h > 0)) throw std::invalid_argument("bad lattice");
            const std::int64_t sh[3] = {shape.at(0), shape.at(1), shape.at(2)};
            check_block_rows(blocks, slots, inside.shape(0), sh);
            const double o[3] = {origin.at(0), origin.at(1), origin.at(2)};
            auto* pi = reinterpret_cast<std::uint8_t*>(inside.mutable_data());
            auto* pd = reinterpret_cast<std::uint8_t*>(done.mutable_data());
            const auto* pn = reinterpret_cast<const std::uint8_t*>(need.data());
            const std::int64_t *pb = blocks.data(), *ps = slots.data();
            {
              py::gil_scoped_release release;
              t.test_nodes(pb, ps, n, pn, sh, o, h, block, threads, pi, pd);
            }
          },
          py::arg("blocks"), py::arg("slots"), py::arg("need"), py::arg("shape"), py::arg("origin"),
          py::arg("spacing"), py::arg("block"), py::arg("inside").noconvert(), py::arg("done").noconvert(),
          py::arg("threads") = 0,
          "Test the needed nodes of blocks, writing inside/done rows `slots` in place (see inside.h).");

  m.def("difference", &py_difference, py::arg("a_vertices"), py::arg("a_faces"), py::arg("b_vertices"),
        py::arg("b_faces"), py::arg("a_tested") = py::none(), py::arg("local") = true, py::arg("sources") = false,
        py::arg("a_clean") = false,
        "A minus B for closed meshes (PMP::corefine_and_compute_difference). Its precondition, that\n"
        "neither operand crosses itself, is tested; in A only pairs with an `a_tested` face when given.\n"
        "`local`: for A of 100k faces or more, corefine only where B comes near A (the same\n"
        "triangles, in another order).\n"
        "`sources`: also the A vertex each output vertex is and the A face each output face is\n"
        "copied from (-1: new), both empty when whole meshes were corefined.\n"
        "`a_clean`: A was tested already (by an earlier call): it is not tested again.");
}
