cmake_minimum_required(VERSION 3.18)
project(vesselcgal_native LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Python REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
# Debian 12: apt-get install libcgal-dev libeigen3-dev  (CGAL 5.5, header-only)
find_package(CGAL REQUIRED)
find_package(Eigen3 3.1.0 REQUIRED)
include(CGAL_Eigen3_support)

# One translation unit per CGAL capability, so a change recompiles only that one
# (each pulls in heavy headers: ~35-66 s and up to ~3.5 GB per file).
pybind11_add_module(_native MODULE
  native/bindings.cpp
  native/bind_distance.cpp
  native/bind_self_intersection.cpp
  native/bind_mesh.cpp
  native/bind_flat_vertices.cpp
  native/bind_hole_filling.cpp
  native/bind_inside.cpp
  native/bind_extrude.cpp
  native/bind_isosurface.cpp
  native/bind_boolean.cpp
  native/mesh.cpp
  native/distance.cpp
  native/band.cpp
  native/self_intersection.cpp
  native/hole_filling.cpp
  native/inside.cpp
  native/extrude.cpp
  native/isosurface.cpp
  native/boolean.cpp
  native/field.cpp
  native/measures.cpp
  native/topology.cpp
  native/flat_vertices.cpp
  native/smoothing.cpp
)
target_include_directories(_native PRIVATE native)
target_link_libraries(_native PRIVATE CGAL::CGAL CGAL::Eigen3_support Threads::Threads)
target_compile_definitions(_native PRIVATE CGAL_DISABLE_ROUNDING_MATH_CHECK VERSION_INFO="${SKBUILD_PROJECT_VERSION}")
install(TARGETS _native DESTINATION vesselcgal)
