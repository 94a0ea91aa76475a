// Bindings of flat_vertices.h and smoothing.h: the field proxies' simplification and, for a rough
// surface, the smoothing before it.
#include "bind_common.h"
#include "bindings.h"

#include <stdexcept>

#include "flat_vertices.h"
#include "smoothing.h"

using namespace vessel;

namespace {

py::tuple py_remove_flat_vertices(const DoubleArray& V, const IndexArray& F, const IndexArray& G, double tolerance,
                                  int max_passes, int threads, bool flips_between_stages) {
  auto pv = points_view(V, "vertices");
  auto tv = triangles_view(F, "faces");
  if (G.ndim() != 1 || G.shape(0) != tv.n) throw std::invalid_argument("groups must have one entry per face");
  FlatRemoval r;
  {
    py::gil_scoped_release release;
    r = remove_flat_vertices(pv, tv, G.data(), tolerance, max_passes, threads, flips_between_stages);
  }
  py::tuple arrays = plain_to_arrays(r.mesh);
  return py::make_tuple(arrays[0], arrays[1], index_array(r.groups), index_array(r.mesh.point_source), r.max_error,
                        r.passes);
}

py::tuple py_smoothed_within(const DoubleArray& V, const IndexArray& F, const BoolArray& fixed, const IndexArray& line,
                             double bound, int steps, int threads) {
  auto pv = points_view(V, "vertices");
  auto tv = triangles_view(F, "faces");
  if (fixed.ndim() != 1 || fixed.shape(0) != pv.n) throw std::invalid_argument("fixed must have one entry per vertex");
  if (line.ndim() != 2 || line.shape(0) != pv.n || line.shape(1) != 2)
    throw std::invalid_argument("line must be (vertices, 2)");
  if (!(bound >= 0.0) || steps < 0) throw std::invalid_argument("bound and steps must not be negative");
  Smoothing r;
  {
    py::gil_scoped_release release;
    r = smoothed_within(pv, tv, fixed.data(), line.data(), bound, steps, threads);
  }
  py::array_t<double> out({static_cast<py::ssize_t>(r.points.size()), static_cast<py::ssize_t>(3)});
  std::copy(&r.points.data()[0][0], &r.points.data()[0][0] + 3 * r.points.size(), out.mutable_data());
  return py::make_tuple(out, r.largest_move);
}

}  // namespace

void vessel::bind_flat_vertices(py::module_& m) {
  m.def("remove_flat_vertices", &py_remove_flat_vertices, py::arg("vertices"), py::arg("faces"), py::arg("groups"),
        py::arg("tolerance"), py::arg("max_passes") = 8, py::arg("threads") = 0, py::arg("flips_between_stages") = true,
        "(vertices, faces, groups, sources, max_error, passes): the mesh less the vertices it can lose within\n"
        "`tolerance` (each collapsed into a corner of its fan, see flat_vertices.h); `sources`: each kept vertex's\n"
        "index, `max_error`: a bound on the distance between the two surfaces both ways (vesselcgal.proxy).");
  m.def("smoothed_within", &py_smoothed_within, py::arg("vertices"), py::arg("faces"), py::arg("fixed"),
        py::arg("line"), py::arg("bound"), py::arg("steps"), py::arg("threads") = 0,
        "(points, largest_move): `steps` Laplacian steps, each free vertex halfway to its neighbours' mean (a\n"
        "vertex with two `line` neighbours: theirs) and back within `bound` of where it was (smoothing.h;\n"
        "vesselcgal.proxy.smoothed_within).");
}
