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

// Removes vertices whose fan is a graph over a plane (one face group, or two meeting along a
// line through the vertex, which then may only slide along it) by collapsing each into one of its
// ring's corners, where the corner's new fan tiles the same polygon in that plane, no filling edge
// is an edge already, and the two graphs' height difference (largest at the vertex or where an
// old edge crosses a new one), plus a group line's move, stays within what is left of
// `tolerance`: a face's bound is the bound of the faces it replaced plus that difference, so each
// point of the output lies within `max_error` <= `tolerance` of the input and back. Passes over
// the vertices, each tested on its fan as it stands, until a pass removes under 1 % of them or
// `max_passes` ran, first within a quarter of the tolerance, then within all of it; a dense
// mesh's first passes run in slabs of space on up to `threads` threads (the result does not
// depend on their number); edge flips improve the shapes after each stage (`flips_between_stages`)
// or after the last only. Vertices are never moved; boundary and non-manifold vertices are kept.
FlatRemoval remove_flat_vertices(PointsView pts, TrianglesView tris, const std::int64_t* groups, double tolerance,
                                 int max_passes, int threads, bool flips_between_stages = true);

}  // namespace vessel
