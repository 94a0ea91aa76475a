// Bindings of extrude.h: the solid between a patch and its moved copy.
#include "bind_common.h"
#include "bindings.h"

#include "extrude.h"

using namespace vessel;

namespace {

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

}  // namespace

void vessel::bind_extrude(py::module_& m) {
  m.def("extrude", &py_extrude, py::arg("vertices"), py::arg("faces"), py::arg("offsets"),
        "Closed solid between an open patch and its copy moved by offsets (V, 3) (PMP::extrude_mesh);\n"
        "returns (vertices, faces), outward oriented.");
}
