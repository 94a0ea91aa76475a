"""CGAL exact-geometry engine (the default).

The same stages as the voxel reference, with exact geometry where it decides
the result:

* distances to E, to the constraint solids and to the mouth caps are CGAL
  AABB-tree point-to-triangle distances, computed in the narrow band around
  the zero set of each k (the voxel field only selects that band and is kept
  where nothing is decided: far from any surface);
* B_inner and the constraint signs come from ``Side_of_triangle_mesh``;
* holes are closed by ``PMP::triangulate_hole_polyline`` and I_in / I_out are
  built by ``PMP::extrude_mesh``;
* the cavity surface is meshed by CGAL Mesh_3 from the field (no marching
  cubes, no decimation) and subtracted from the capped shell by CGAL
  corefinement, which keeps S's triangles as they are.

Marching cubes of the same field serves as the cheap surrogate V(k) on which
the solver works between full builds.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np
import trimesh

from ..connect import Connected, largest_mesh_part, subtract_cavity
from ..distance_field import exact_distance, voxel_distance
from ..grid import Grid
from ..inputs import VesselInputs
from ..isosurface import marching_cubes_surface
from ..volume import to_manifold
from .voxel import VoxelEngine

#: Half-width, in cells, of the band around D_E = k where distances are exact.
#: Trilinear interpolation reads the 8 corners of a cell (<= 1.74 cells from
#: the zero set) and the voxel field is off by < 0.4 cell.
EXACT_BAND_CELLS = 2.5
#: Mesh_3 facet criteria, in cells: size bound and distance bound.
FACET_SIZE_CELLS = 1.0
FACET_DISTANCE_CELLS = 0.1
FACET_ANGLE_DEG = 25.0


def _native():
    from .._native_loader import load_native

    return load_native()


def default_threads() -> int:
    from .._native_loader import default_threads as threads

    return threads()


class CgalEngine(VoxelEngine):
    """Exact-geometry engine; ``surrogate(k)`` is cheap, ``build(k)`` is the full mesh."""

    name = "cgal"

    def __init__(self, inputs: VesselInputs, resolution: int):
        inputs = dataclasses.replace(inputs, cap_method="cgal")
        self._exact = None
        # The surrogate reads the constraint solids through the (fast) voxel
        # distance; its bias against the full build is corrected by the solver.
        self._surrogate_mode = False
        super().__init__(inputs, resolution)
        t = time.perf_counter()
        self._exact = np.zeros(self.grid.shape, dtype=bool)
        surf = inputs.distance_surface
        self._dist_vertices = np.ascontiguousarray(surf.vertices, dtype=np.float64)
        self._dist_faces = np.ascontiguousarray(surf.faces, dtype=np.int64)
        if self.inner is not None:
            # Exact local wall thickness at I.
            self.inner_wall = exact_distance(self._dist_vertices, self._dist_faces, self.inner.vertices)
        shell_hull = self.inputs.shell_hull
        self._hull_vertices = np.ascontiguousarray(shell_hull.vertices, dtype=np.float64)
        self._hull_faces = np.ascontiguousarray(shell_hull.faces, dtype=np.int64)
        self._tick("constraints_setup", t)

    # --- exact geometry in place of voxels -------------------------------------------------
    def _inside(self, mesh, grid: Grid) -> np.ndarray:
        flags = _native().points_inside(
            np.ascontiguousarray(mesh.vertices, dtype=np.float64),
            np.ascontiguousarray(mesh.faces, dtype=np.int64),
            grid.all_points(),
            default_threads(),
        )
        return flags.reshape(grid.shape)

    def _surface_distance(self, mesh, grid: Grid, return_nearest: bool = False):
        """Distance to a surface on a (sub-)grid, exact within a few cells of it."""
        approx, nearest = voxel_distance(mesh.vertices, mesh.faces, grid, return_nearest=True)
        near = approx <= 2 * EXACT_BAND_CELLS * self.grid.spacing
        d, closest = _native().unsigned_distance(
            np.ascontiguousarray(mesh.vertices, dtype=np.float64),
            np.ascontiguousarray(mesh.faces, dtype=np.int64),
            grid.all_points()[near.ravel()],
            default_threads(),
            True,
        )
        approx[near] = d
        nearest[near] = closest
        return (approx, nearest) if return_nearest else approx

    def _extrude(self, offsets: np.ndarray) -> trimesh.Trimesh:
        v, f = _native().extrude(
            np.ascontiguousarray(self.inner.vertices, dtype=np.float64),
            np.ascontiguousarray(self.inner.faces, dtype=np.int64),
            np.ascontiguousarray(offsets, dtype=np.float64),
        )
        return trimesh.Trimesh(v, f, process=False)

    def _signed_distance(self, solid: trimesh.Trimesh):
        """Signed distance of a constraint solid on its sub-box, exact near its surface."""
        if self._surrogate_mode:
            return super()._signed_distance(solid)
        box, sub = self.grid.sub_box(solid.bounds[0], solid.bounds[1], 3)
        approx = voxel_distance(solid.vertices, solid.faces, sub)
        inside = self._inside(solid, sub)
        near = approx <= EXACT_BAND_CELLS * self.grid.spacing
        pts = sub.all_points()[near.ravel()]
        approx[near] = exact_distance(solid.vertices, solid.faces, pts)
        return box, np.where(inside, -approx, approx)

    def _refine_distance(self, k: float) -> None:
        """Exact D_E at the inside nodes within the band around D_E = k (cached)."""
        if self._exact is None:
            return
        h = self.grid.spacing
        need = self.inside_e & ~self._exact & (np.abs(self.distance_e - k) <= EXACT_BAND_CELLS * h)
        idx = np.flatnonzero(need)
        if len(idx):
            pts = self.grid.node_points(np.stack(np.unravel_index(idx, self.grid.shape), axis=1))
            self.distance_e.ravel()[idx] = exact_distance(self._dist_vertices, self._dist_faces, pts)
            self._exact.ravel()[idx] = True

    # --- volumes ------------------------------------------------------------------------------
    def surrogate(self, k: float) -> float:
        """Cheap V(k) in mm³: marching cubes of the same field and an exact boolean."""
        self._surrogate_mode = True
        try:
            g = self.cavity_field(k)
        finally:
            self._surrogate_mode = False
        t = time.perf_counter()
        cavity = marching_cubes_surface(g, self.grid)
        result = self.shell_hull - to_manifold(cavity, what="cavity isosurface")
        self._tick("surrogate", t)
        return float(result.volume())

    def build(self, k: float) -> Connected:
        """The full vessel for wall offset k: Mesh_3 cavity, CGAL corefinement with the shell."""
        g = self.cavity_field(k)
        t = time.perf_counter()
        cavity = self.mesh_cavity(g)
        self._tick("isosurface", t)
        t = time.perf_counter()
        try:
            v, f = _native().difference(self._hull_vertices, self._hull_faces, cavity.vertices, cavity.faces)
            # Kept as CGAL built it: S's vertices and triangles stay exactly as given.
            result = largest_mesh_part(trimesh.Trimesh(v, f, process=False), what="CGAL corefinement result")
            self.connect_method = "cgal-corefinement"
        except ValueError:
            # Corefinement's precondition: no self-intersections in either operand.
            # Scans can violate it; manifold3d's booleans are robust to that.
            result = subtract_cavity(self.shell_hull, cavity)
            self.connect_method = "manifold3d-boolean"
        self._tick("connect_repair", t)
        return result

    def mesh_cavity(self, g: np.ndarray) -> trimesh.Trimesh:
        """Closed cavity surface of {g > 0} by CGAL Mesh_3, on the sub-grid that holds it."""
        h = self.grid.spacing
        pos = np.argwhere(g > 0)
        lo = np.maximum(pos.min(axis=0) - 2, 0)
        hi = np.minimum(pos.max(axis=0) + 3, np.asarray(self.grid.shape))
        sub = np.ascontiguousarray(g[lo[0] : hi[0], lo[1] : hi[1], lo[2] : hi[2]], dtype=np.float64)
        origin = np.asarray(self.grid.origin) + h * lo
        v, f = _native().isosurface(sub, origin, h, FACET_SIZE_CELLS * h, FACET_DISTANCE_CELLS * h, FACET_ANGLE_DEG, 1e-6)
        return trimesh.Trimesh(v, f, process=False)

