// Removal of flat vertices: a cheap first simplification of a dense surface before
// manifold3d's (whose construction alone costs about 1.5 us of CPU per input triangle).
#pragma once

#include "mesh.h"

namespace vessel {

struct FlatRemoval {
  PlainMesh mesh;                   // point_source: each kept vertex's input index
  std::vector<std::int64_t> groups;  // each output face's group
  double max_error = 0.0;           // a bound on how far any point of the output lies from the input and back
  std::int64_t passes = 0;
};

// Removes vertices whose faces all lie within a slab thinner than what is left of `tolerance`
// (perpendicular to their area-weighted normal), have one group, close into one fan that is
// embedded in the slab's plane, and whose hole can be re-triangulated in that plane without an
// edge the mesh already has; passes over the vertices, each tested on its fan as it stands (in
// ranges of indices on up to `threads` threads), until a pass removes under 1 % of them or
// `max_passes` ran, first within a quarter of the tolerance, then within all of it. Inside a removed vertex's fan the old and
// the new triangles are graphs over the same plane polygon, so each point of either lies within
// the slab's thickness of the other: a face's bound is the bound of the faces it replaced plus
// that thickness, and none exceeds `tolerance`. Vertices are never moved; boundary and
// non-manifold vertices are kept.
FlatRemoval remove_flat_vertices(PointsView pts, TrianglesView tris, const std::int64_t* groups, double tolerance,
                                 int max_passes, int threads);

}  // namespace vessel
