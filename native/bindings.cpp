// The module: CGAL's error behaviour, the exception translator, and one bind_<topic>(m) per
// capability (bind_<topic>.cpp; pybind11 only there and here, never in the algorithm files).
#include <pybind11/pybind11.h>

#include <CGAL/assertions.h>  // in header-only CGAL, also the definitions of set_error_behaviour
#include <CGAL/assertions_behaviour.h>
#include <CGAL/exceptions.h>
#include <CGAL/version.h>

#include <stdexcept>
#include <string>

#include "bindings.h"

namespace py = pybind11;

namespace {

// vesselcgal.errors.NativeError and NativeInputError, set once at import.
py::handle native_error;
py::handle native_input_error;

}  // namespace

PYBIND11_MODULE(_native, m) {
  m.doc() = "vesselcgal compiled core (CGAL " CGAL_VERSION_STR ")";
  // CGAL preconditions would otherwise abort the interpreter; make them throw.
  CGAL::set_error_behaviour(CGAL::THROW_EXCEPTION);
  CGAL::set_warning_behaviour(CGAL::CONTINUE);
  // Every failure of the core reaches Python as vesselcgal.errors.NativeError (a VesselError):
  // NativeInputError (also a ValueError) for an argument the core refuses, NativeError for
  // CGAL's exceptions and preconditions and for an algorithm that found no result.
  {
    py::module_ errors = py::module_::import("vesselcgal.errors");
    native_error = py::object(errors.attr("NativeError")).release();  // held for the interpreter's life
    native_input_error = py::object(errors.attr("NativeInputError")).release();
  }
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const CGAL::Failure_exception& e) {
      py::set_error(native_error, (std::string("CGAL failed: ") + e.what()).c_str());
    } catch (const std::invalid_argument& e) {
      py::set_error(native_input_error, e.what());
    } catch (const std::runtime_error& e) {
      py::set_error(native_error, e.what());
    }
  });

  m.attr("cgal_version") = CGAL_VERSION_STR;
  vessel::bind_distance(m);
  vessel::bind_self_intersection(m);
  vessel::bind_mesh(m);
  vessel::bind_flat_vertices(m);
  vessel::bind_hole_filling(m);
  vessel::bind_inside(m);
  vessel::bind_extrude(m);
  vessel::bind_isosurface(m);
  vessel::bind_boolean(m);
}
