// Bindings of hole_filling.h: a closed polyline triangulated.
#include "bind_common.h"
#include "bindings.h"

#include <array>
#include <cstdint>
#include <vector>

#include "hole_filling.h"

using namespace vessel;

namespace {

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

}  // namespace

void vessel::bind_hole_filling(py::module_& m) {
  m.def("triangulate_loop", &py_triangulate_loop, py::arg("loop"),
        "Triangles (m, 3) indexing the (n, 3) closed polyline, by PMP::triangulate_hole_polyline.");
}
