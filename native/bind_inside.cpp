// Bindings of inside.h: Side_of_triangle_mesh, one-off and for repeated queries (node blocks).
#include "bind_common.h"
#include "bindings.h"

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "inside.h"

using namespace vessel;

namespace {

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

}  // namespace

void vessel::bind_inside(py::module_& m) {
  m.def("points_inside", &py_points_inside, py::arg("vertices"), py::arg("faces"), py::arg("queries"),
        py::arg("threads") = 0, "Boolean (n,): query inside or on the closed mesh (Side_of_triangle_mesh).");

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
}
