"""Voxel reference engine, faithful to the paper (numpy / scipy / scikit-image).

Per wall offset k: D(k) from the voxelised distance field of E (Eq. 2), the
constraints I_in / I_out extruded, voxelised and merged (Eq. 3), marching cubes
of the cavity, and the shell minus the cavity as the vessel (§II-F).

How the cavity reaches through the mouth: above each opening cap of S a short
"chimney" of nodes carries the cavity field of the layer just below the cap, so
the cavity solid crosses the cap transversally and the boolean difference cuts
the mouth open exactly where the cavity meets it.
"""

from __future__ import annotations

import time

import numpy as np
from scipy import ndimage

from ..errors import BadInputError
from ..connect import Connected, subtract_cavity
from ..constraints import apply_constraints, extrude_patch, inner_patch_normals, signed_distance_in_box
from ..distance_field import voxel_distance
from ..grid import Grid
from ..inside_mask import parity_inside
from ..inputs import VesselInputs
from ..isosurface import marching_cubes_surface
from ..offset import offset_field
from ..volume import to_manifold

#: Padding of the grid around S, in cells (room for the chimney and closure).
PAD_CELLS = 6
#: Height of the chimney above the opening caps, in cells.
CHIMNEY_CELLS = 3.0
#: Clearance of the cavity from S's faces around the mouth, in cells.
SHELL_GUARD_CELLS = 1.0


def opening_cap_frames(inputs: VesselInputs) -> tuple[np.ndarray, np.ndarray]:
    """Unit outward normal and centroid of each opening of S, (n, 3) each."""
    normals, centroids = [], []
    v = inputs.shell.vertices
    for loop in inputs.shell_loops:
        p = v[loop]
        c = p.mean(axis=0)
        # Loops run against the outward cap orientation (see topology.cap_loop).
        n = -np.cross(p - c, np.roll(p, -1, axis=0) - c).sum(axis=0)
        normals.append(n / np.linalg.norm(n))
        centroids.append(c)
    return np.asarray(normals), np.asarray(centroids)


class VoxelEngine:
    """Everything that does not depend on k, computed once; ``build(k)`` per iteration.

    Parameters
    ----------
    inputs : VesselInputs
    resolution : int
        Cells along the longest side of S's bounding box (the paper's r).
    """

    name = "voxel"

    def __init__(self, inputs: VesselInputs, resolution: int):
        self.timings: dict[str, float] = {}
        t = time.perf_counter()
        self.inputs = inputs
        lo, hi = inputs.shell.bounds
        self.grid = grid = Grid.around(lo, hi, resolution, PAD_CELLS)
        h = grid.spacing
        dist_surface = inputs.distance_surface
        self.distance_e = voxel_distance(dist_surface.vertices, dist_surface.faces, grid)
        self._tick("distance_field", t)

        t = time.perf_counter()
        ext_hull = inputs.exterior_hull
        shell_hull = inputs.shell_hull
        self.inside_e = self._inside(ext_hull, grid)
        self.shell_hull = to_manifold(shell_hull, what="shell S with its openings capped")
        self._tick("inside_mask", t)

        t = time.perf_counter()
        # The chimney: nodes within a few cells above an opening cap and closer to
        # the cap than to S itself. Only the caps' neighbourhood matters.
        caps = inputs.opening_caps
        box, sub = grid.sub_box(caps.bounds[0], caps.bounds[1], int(CHIMNEY_CELLS) + 3)
        d_cap, near_cap = self._surface_distance(caps, sub, return_nearest=True)
        d_shell = self._surface_distance(inputs.shell, sub)
        inside_s = self._inside(shell_hull, sub)
        # It starts one cell below the cap: right under the cap the fields of E and
        # of I_in's top face cancel out (both ~ the distance to the cap) and voxel
        # noise would leave chips of wall there.
        chimney_sub = (d_cap < d_shell) & (d_cap <= CHIMNEY_CELLS * h) & (~inside_s | (d_cap < h))
        chimney = np.zeros(grid.shape, dtype=bool)
        chimney[box] = chimney_sub
        self.chimney_index = np.nonzero(chimney.ravel())[0]
        # Where the chimney samples the cavity: 1.5 cells below the cap, against
        # the outward normal of the nearest opening's cap (robust on the cap itself),
        # below the chimney's own lowest nodes.
        p = near_cap[chimney_sub]
        normals, centroids = opening_cap_frames(inputs)
        which = np.argmin(np.linalg.norm(p[:, None, :] - centroids[None, :, :], axis=2), axis=1)
        self.chimney_sample = grid.to_index_space(p - 1.5 * h * normals[which]).T.copy()
        # The shell guard: the cavity stays SHELL_GUARD_CELLS off S's own faces at
        # the mouth, so that it leaves a sliver of cap rather than cut S's rim.
        guard = d_shell - SHELL_GUARD_CELLS * h
        near = guard < h
        self.guard_index = np.ravel_multi_index(tuple((np.argwhere(near) + [b.start for b in box]).T), grid.shape)
        self.guard_values = guard[near]
        del d_cap, near_cap, d_shell, inside_s
        if len(self.chimney_index) == 0:
            raise BadInputError("no grid node lies above the mouth at this resolution; increase --resolution")
        self.k_max = float(self.distance_e[self.inside_e].max()) if self.inside_e.any() else h
        self._tick("openings", t)

        t = time.perf_counter()
        self.inner = inputs.inner
        if self.inner is not None:
            self.inner_normals = inner_patch_normals(self.inner)
            # Local wall thickness at I: its distance to E, read off the field.
            coords = grid.to_index_space(self.inner.vertices).T
            self.inner_wall = ndimage.map_coordinates(self.distance_e, coords, order=1, mode="nearest")
        self._tick("constraints_setup", t)

    # Hooks where the CGAL engine substitutes exact geometry for voxels.
    def _inside(self, mesh, grid: Grid) -> np.ndarray:
        return parity_inside(mesh.vertices, mesh.faces, grid)

    def _surface_distance(self, mesh, grid: Grid, return_nearest: bool = False):
        return voxel_distance(mesh.vertices, mesh.faces, grid, return_nearest=return_nearest)

    def _extrude(self, offsets: np.ndarray):
        depth = np.linalg.norm(offsets, axis=1) * np.sign((offsets * self.inner_normals).sum(axis=1))
        return extrude_patch(self.inner.vertices, self.inner.faces, self.inner_normals, depth)

    def _signed_distance(self, solid):
        return signed_distance_in_box(solid, self.grid)

    def _refine_distance(self, k: float) -> None:
        """Nothing to refine: the voxel field is used as it is."""

    def _tick(self, stage: str, t0: float) -> None:
        self.timings[stage] = self.timings.get(stage, 0.0) + time.perf_counter() - t0

    def cavity_field(self, k: float) -> np.ndarray:
        """The field whose positive part is the cavity solid, incl. the chimney."""
        h = self.grid.spacing
        t = time.perf_counter()
        self._refine_distance(k)
        self._tick("distance_field", t)
        t = time.perf_counter()
        field = offset_field(self.distance_e, k)
        self._tick("offset", t)
        t = time.perf_counter()
        if self.inner is not None:
            # I_in: along the normals by k (paper); I_out: against them until it
            # reaches the offset wall, else a floor patch thicker than k floats free.
            i_in = self._extrude(self.inner_normals * k)
            out_depth = np.maximum(self.inner_wall - k, 0.0) + 2.0 * h
            i_out = self._extrude(self.inner_normals * -out_depth[:, None])
            field = apply_constraints(field, self._signed_distance(i_out), self._signed_distance(i_in))
        self._tick("constraints", t)
        t = time.perf_counter()
        chimney_values = ndimage.map_coordinates(field, self.chimney_sample, order=1, mode="nearest")
        g = np.where(self.inside_e, field, -h)
        g.ravel()[self.chimney_index] = chimney_values
        flat = g.ravel()
        flat[self.guard_index] = np.minimum(flat[self.guard_index], self.guard_values)
        # Keep only cavity parts that reach the mouth: enclosed voids hold no liquid.
        labels, n = ndimage.label(g > 0, structure=np.ones((3, 3, 3), dtype=bool))
        if n > 1:
            keep = np.unique(labels.ravel()[self.chimney_index])
            keep = keep[keep > 0]
            g[~np.isin(labels, keep)] = np.minimum(g[~np.isin(labels, keep)], -h)
        self._tick("cavity_mask", t)
        return g

    def build(self, k: float) -> Connected:
        """The closed vessel for wall offset k (mm)."""
        g = self.cavity_field(k)
        t = time.perf_counter()
        cavity = marching_cubes_surface(g, self.grid)
        self._tick("isosurface", t)
        t = time.perf_counter()
        result = subtract_cavity(self.shell_hull, cavity)
        self._tick("connect_repair", t)
        return result
