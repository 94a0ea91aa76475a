// Zero isosurface of a sampled field, triangulated by CGAL Mesh_3 (no marching cubes).
#pragma once

#include "extrude.h"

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
};

// The closed surface of {field > 0}, oriented outward. The field is read by
// trilinear interpolation; outside the grid it counts as negative.
PlainMesh mesh_isosurface(const GridView& grid, const IsosurfaceOptions& opt);

}  // namespace vessel
