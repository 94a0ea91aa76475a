// Bindings of distance.h: one-off distances and the AABB tree for repeated queries (heights, the band).
#include "bind_common.h"
#include "bindings.h"

#include <cstdint>
#include <stdexcept>
#include <string>

#include "distance.h"

using namespace vessel;

namespace {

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

}  // namespace

void vessel::bind_distance(py::module_& m) {
  m.def("unsigned_distance", &py_unsigned_distance, py::arg("vertices"), py::arg("faces"),
        py::arg("queries"), py::arg("threads") = 0, py::arg("with_closest") = false,
        "Exact distance from each query point to a triangle mesh (CGAL AABB tree); returns\n"
        "(distance (n,), closest points (n, 3) or None). Runs without the GIL on `threads`\n"
        "threads (0: all cores).");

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
          "first_hits",
          [](const DistanceTree& t, const DoubleArray& origins, const DoubleArray& directions, double max_t,
             int threads) {
            auto ov = points_view(origins, "origins");
            auto dv = points_view(directions, "directions");
            if (dv.n != ov.n) throw std::invalid_argument("one direction per origin");
            if (!(max_t >= 0)) throw std::invalid_argument("max_t must be >= 0");
            py::array_t<double> out(ov.n);
            double* o = out.mutable_data();
            {
              py::gil_scoped_release release;
              t.first_hits(ov, dv.data, max_t, threads, o);
            }
            return out;
          },
          py::arg("origins"), py::arg("directions"), py::arg("max_t"), py::arg("threads") = 0,
          "Distance (n,) along each ray to its first hit of the soup, at most max_t (see distance.h).")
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
}
