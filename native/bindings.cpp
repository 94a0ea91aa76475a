// pybind11 layer only: array checks, GIL release, exception translation.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <CGAL/assertions_behaviour.h>
#include <CGAL/exceptions.h>
#include <CGAL/version.h>

#include <stdexcept>
#include <string>

#include "distance.h"
#include "self_intersection.h"

namespace py = pybind11;
using namespace vessel;

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using IndexArray = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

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

py::array_t<std::int64_t> py_self_intersections(const DoubleArray& V, const IndexArray& F,
                                                std::int64_t limit) {
  auto pv = points_view(V, "vertices");
  auto tv = triangles_view(F, "faces");
  std::vector<std::pair<std::int64_t, std::int64_t>> pairs;
  {
    py::gil_scoped_release release;
    pairs = self_intersecting_pairs(pv, tv, limit);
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

PYBIND11_MODULE(_native, m) {
  m.doc() = "vesselcgal compiled core (CGAL " CGAL_VERSION_STR ")";
  // CGAL preconditions would otherwise abort the interpreter; make them throw.
  CGAL::set_error_behaviour(CGAL::THROW_EXCEPTION);
  CGAL::set_warning_behaviour(CGAL::CONTINUE);
  py::register_exception<CGAL::Failure_exception>(m, "CGALFailure", PyExc_RuntimeError);

  m.attr("cgal_version") = CGAL_VERSION_STR;
  m.def("unsigned_distance", &py_unsigned_distance, py::arg("vertices"), py::arg("faces"),
        py::arg("queries"), py::arg("threads") = 0, py::arg("with_closest") = false,
        "Exact distance from each query point to a triangle mesh (CGAL AABB tree); returns\n"
        "(distance (n,), closest points (n, 3) or None). Runs without the GIL on `threads`\n"
        "threads (0: all cores).");
  m.def("self_intersections", &py_self_intersections, py::arg("vertices"), py::arg("faces"),
        py::arg("limit") = 0,
        "Pairs (m, 2) of intersecting face indices (CGAL PMP::self_intersections).\n"
        "The mesh must be a valid polygon mesh; at most `limit` pairs (0: all).");
}
