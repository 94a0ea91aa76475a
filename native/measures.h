// Plain-array measures of triangle meshes that numpy computes with large temporaries:
// one pass over the faces, no per-face temporaries (a dense scan's (F, 3, 3) triangle array is
// 140 MB of fresh memory per numpy call).
#pragma once

#include "mesh.h"

namespace vessel {

// Signed enclosed volume (divergence theorem) relative to the vertices' mean, summed
// in face order with Neumaier's compensation: deterministic and accurate to rounding.
// Throws std::invalid_argument on an index out of range.
double signed_volume(PointsView pts, TrianglesView tris);

// Signed volume of each labelled face set (divergence theorem; labels in [0, count)), written to
// volumes[count]: tetrahedra to the vertices' mean (no cancellation far from the origin), summed
// per label in face order with Neumaier's compensation, so deterministic and accurate to
// rounding. Throws std::invalid_argument on an index or label out of range.
void component_volumes(PointsView pts, TrianglesView tris, const std::int32_t* labels, std::int64_t count,
                       double* volumes);

// Per face: the triangle's area, |(v1 - v0) x (v2 - v1)| / 2, with numpy's operations in numpy's
// order (trimesh.Trimesh.area_faces bit for bit), on every thread.
void face_areas(PointsView pts, TrianglesView tris, int threads, double* out);

// Per face: whether both heights of the triangle (2A / |v1 - v0|, 2A / |v2 - v0|) are
// surely above `height` and both edges longer than 2 * `merge`, with a factor 2 to spare
// (the estimate numpy would make; faces not marked need the exact test).
void surely_nondegenerate(PointsView pts, TrianglesView tris, double height, double merge, bool* out);

}  // namespace vessel
