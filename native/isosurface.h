// Zero isosurface of a sampled field, triangulated by CGAL Mesh_3 (no marching cubes).
#pragma once

#include "mesh.h"

namespace vessel {

struct GridView {
  const double* values;  // C order, shape nx * ny * nz; positive inside the solid
  std::int64_t nx, ny, nz;
  double origin[3];
  double spacing;
};

struct IsosurfaceOptions {
  double facet_size;      // upper bound on the Delaunay ball radius of a facet (mm)
  double facet_distance;  // upper bound on the facet-to-surface distance (mm)
  double facet_angle;     // lower bound on facet angles (degrees)
  double relative_error;  // precision of the surface intersection search, relative to the domain
  bool manifold = true;   // Mesh_3's manifold() topology criterion (about twice the time)
};

// A field stored by blocks of B^3 cells: blocks with slot >= 0 keep their
// (B+1)^3 node values (C order) at values + slot * (B+1)^3, the others are the
// constant constant[block] (their sign is all that matters there).
struct BlockGridView {
  const std::int32_t* slot;  // (nbx, nby, nbz), C order
  const float* constant;     // (nbx, nby, nbz)
  const float* values;       // (n_slots, B+1, B+1, B+1)
  std::int64_t nb[3];
  int block;
  double origin[3];
  double spacing;
  double centre[3];  // a ball holding the positive part
  double radius;
};

// Values and gradients of the block-stored field (trilinear in each cell) at points;
// outside the blocks the value is -1 and the gradient 0.
void sample_blocks(const BlockGridView& grid, PointsView points, int threads, double* values, double* gradients);

// The closed surface of {field > 0} for a block-stored field (trilinear in each
// cell), meshed by Mesh_3; outside the blocks the field counts as negative.
PlainMesh mesh_isosurface_blocks(const BlockGridView& grid, const IsosurfaceOptions& opt);

// The closed surface of {field > 0}, oriented outward. The field is read by
// trilinear interpolation; outside the grid it counts as negative.
PlainMesh mesh_isosurface(const GridView& grid, const IsosurfaceOptions& opt);

}  // namespace vessel
