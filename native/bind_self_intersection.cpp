// Bindings of self_intersection.h: the pairs of crossing faces.
#include "bind_common.h"
#include "bindings.h"

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "self_intersection.h"

using namespace vessel;

namespace {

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

}  // namespace

void vessel::bind_self_intersection(py::module_& m) {
  m.def("self_intersections", &py_self_intersections, py::arg("vertices"), py::arg("faces"),
        py::arg("limit") = 0, py::arg("threads") = 0, py::arg("tested") = py::none(), py::arg("found") = py::none(),
        "Pairs (m, 2), sorted, of intersecting face indices (PMP::self_intersections' tests).\n"
        "The mesh must be a valid polygon mesh; at most `limit` pairs (0: all). `tested` (bool per\n"
        "face): only pairs with a marked face are tested (the unmarked ones are known not to cross).\n"
        "`found` (uint8 array): set to 1 as soon as a first pair is found, while the test goes on.");
}
