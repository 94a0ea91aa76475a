// Solidifying an open patch (PMP::extrude_mesh): I_in and I_out of the paper.
#pragma once

#include "mesh_io.h"

#include <array>
#include <vector>

namespace vessel {

struct PlainMesh {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::int64_t, 3>> triangles;
};

// The closed solid between the patch and its copy moved by offsets[v] (V, 3).
PlainMesh extrude_patch(PointsView pts, TrianglesView tris, PointsView offsets);

PlainMesh to_plain(const Mesh& mesh);

}  // namespace vessel
