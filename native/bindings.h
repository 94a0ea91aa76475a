// The module's parts, one per capability: each bind_<topic>.cpp registers its functions and
// classes on the module. Called by PYBIND11_MODULE (bindings.cpp) in this order.
#pragma once

#include <pybind11/pybind11.h>

namespace vessel {

void bind_distance(pybind11::module_& m);           // unsigned_distance, DistanceTree
void bind_self_intersection(pybind11::module_& m);  // self_intersections
void bind_mesh(pybind11::module_& m);               // measures.h, topology.h: plain face arrays
void bind_flat_vertices(pybind11::module_& m);      // remove_flat_vertices, smoothed_within
void bind_hole_filling(pybind11::module_& m);       // triangulate_loop
void bind_inside(pybind11::module_& m);             // points_inside, InsideTest
void bind_extrude(pybind11::module_& m);            // extrude
void bind_isosurface(pybind11::module_& m);         // isosurface(_blocks), sample_blocks, field.h
void bind_boolean(pybind11::module_& m);            // difference

}  // namespace vessel
