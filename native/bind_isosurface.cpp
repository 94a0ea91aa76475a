// Bindings of isosurface.h (Mesh_3 of a dense or block-stored field, its samples) and field.h
// (the offset values and cell fractions of the block-stored field).
#include "bind_common.h"
#include "bindings.h"

#include <cstdint>
#include <stdexcept>
#include <string>

#include "field.h"
#include "isosurface.h"

using namespace vessel;

namespace {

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

}  // namespace

void vessel::bind_isosurface(py::module_& m) {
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

}
