// Bindings of boolean.h: the corefined difference of two closed meshes.
#include "bind_common.h"
#include "bindings.h"

#include <optional>
#include <vector>

#include "boolean.h"

using namespace vessel;

namespace {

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

}  // namespace

void vessel::bind_boolean(py::module_& m) {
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
