// Solidifying an open patch (PMP::extrude_mesh): I_in and I_out of the paper.
#pragma once

#include "mesh.h"

#include <array>
#include <vector>

namespace vessel {

// The closed solid between the patch and its copy moved by offsets[v] (V, 3).
PlainMesh extrude_patch(PointsView pts, TrianglesView tris, PointsView offsets);

}  // namespace vessel
