// What every bind_<topic>.cpp shares: the numpy array types of the arguments, the checked
// views of (n, 3) arrays and face masks, the check of rows written in place by block, and the
// conversions of the core's results back to numpy arrays.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "mesh.h"

namespace py = pybind11;

namespace vessel {

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using IndexArray = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;
using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
using SlotArray = py::array_t<std::int32_t, py::array::c_style | py::array::forcecast>;
using BoolArray = py::array_t<bool, py::array::c_style | py::array::forcecast>;
// Arrays the core writes into: exactly this dtype and C-contiguous, never a converted copy
// (bound with .noconvert(), so a wrong array raises TypeError instead of losing the writes).
using FloatOut = py::array_t<float, py::array::c_style>;
using BoolOut = py::array_t<bool, py::array::c_style>;

inline PointsView points_view(const DoubleArray& a, const char* name) {
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw std::invalid_argument(std::string(name) + " must have shape (n, 3)");
  return {a.data(), static_cast<std::int64_t>(a.shape(0))};
}

inline TrianglesView triangles_view(const IndexArray& a, const char* name) {
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw std::invalid_argument(std::string(name) + " must have shape (n, 3)");
  return {a.data(), static_cast<std::int64_t>(a.shape(0))};
}

// One bool per face of an optional mask; empty when none is given.
inline std::vector<bool> face_mask(const std::optional<py::array_t<bool>>& mask, std::int64_t n_faces,
                                   const char* name) {
  std::vector<bool> out;
  if (!mask) return out;
  auto t = mask->unchecked<1>();
  if (t.shape(0) != n_faces) throw std::invalid_argument(std::string(name) + " must have one entry per face");
  out.resize(static_cast<std::size_t>(n_faces));
  for (std::int64_t i = 0; i < n_faces; ++i) out[static_cast<std::size_t>(i)] = t(i);
  return out;
}

inline py::array_t<std::int64_t> index_array(const std::vector<std::int64_t>& x) {
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(x.size()));
  std::copy(x.begin(), x.end(), out.mutable_data());
  return out;
}

inline py::tuple plain_to_arrays(const PlainMesh& m) {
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

// Rows written in place by block: every slot in range and used once (rows are written by one
// thread each), every block in the lattice of `shape`.
inline void check_block_rows(const IndexArray& blocks, const IndexArray& slots, py::ssize_t n_slots,
                             const std::int64_t shape[3]) {
  std::vector<char> seen(static_cast<std::size_t>(n_slots), 0);
  for (py::ssize_t i = 0; i < slots.size(); ++i) {
    const std::int64_t s = slots.data()[i], b = blocks.data()[i];
    if (s < 0 || s >= n_slots || seen[static_cast<std::size_t>(s)]++)
      throw std::invalid_argument("slots must be distinct and in range");
    if (b < 0 || b >= shape[0] * shape[1] * shape[2]) throw std::invalid_argument("block out of range");
  }
}

}  // namespace vessel
