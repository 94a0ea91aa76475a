"""Voxel reference engine, faithful to the paper (numpy / scipy / scikit-image).

Per wall offset k: D(k) from the voxelised distance field of E (Eq. 2), the
constraints I_in / I_out extruded, voxelised and merged (Eq. 3), the chimney
and guard of the mouth, marching cubes of the cavity, and the shell minus the
cavity as the vessel (§II-F). Every stage is a module of :mod:`vesselcgal.stages`.
"""

from __future__ import annotations

import time

import numpy as np
from scipy import ndimage

from ..grid import Grid
from ..inputs import CappedSurfaces, VesselInputs
from ..stages.connect import Connected, subtract_cavity
from ..stages.constraints import (MAX_SWEEP_FACTOR, apply_constraints, extrude_patch, inner_patch_normals, out_depth,
                                 signed_distance_in_box, sweep_walls)
from ..stages.distance import voxel_distance
from ..stages.inside import parity_inside
from ..stages.isosurface import marching_cubes_surface
from ..stages.mouth import PAD_CELLS, VoxelMouth
from ..stages.offset import offset_field
from ..stages.thickness import ThicknessModel, k_at


class VoxelEngine:
    """Everything that does not depend on k, computed once; ``build(k)`` per iteration.

    Parameters
    ----------
    inputs : VesselInputs
    resolution : int
        Cells along the longest side of S's bounding box (the paper's r).
    hull : CappedSurfaces
        S and E capped by fans.
    thickness : ThicknessModel, optional
        k(z; p) instead of one k (:mod:`vesselcgal.stages.thickness`); ``build(p)`` then takes its free parameter.
    """

    name = "voxel"
    cap_method = "fan"
    #: No cheap V(k): the solver runs on full builds.
    surrogate = None

    def __init__(self, inputs: VesselInputs, resolution: int, hull: CappedSurfaces, grid: Grid | None = None,
                 thickness: ThicknessModel | None = None):
        self.timings: dict[str, float] = {}
        t = time.perf_counter()
        self.inputs = inputs
        self.thickness = thickness
        lo, hi = inputs.shell.bounds
        self.grid = grid = grid or Grid.around(lo, hi, resolution, PAD_CELLS)
        self.h = h = grid.spacing
        dist_surface = hull.distance_surface
        self.distance_e = voxel_distance(dist_surface.vertices, dist_surface.faces, grid)
        self._tick("distance_field", t)

        t = time.perf_counter()
        self.inside_e = parity_inside(hull.exterior_hull.vertices, hull.exterior_hull.faces, grid)
        self.shell_solid = hull.shell_solid
        self._tick("inside_mask", t)

        t = time.perf_counter()
        self.mouth = VoxelMouth(inputs, hull, grid)
        self.k_max = float(self.distance_e[self.inside_e].max()) if self.inside_e.any() else h
        self._tick("openings", t)

        t = time.perf_counter()
        self.inner = inputs.inner
        if self.inner is not None:
            self.inner_normals = inner_patch_normals(self.inner)
            # Local wall thickness at I: its distance to E, read off the field; and as I_out's sweep meets
            # it, by sphere tracing the field against the normals to E.
            v = np.asarray(self.inner.vertices, dtype=np.float64)
            wall = ndimage.map_coordinates(self.distance_e, grid.to_index_space(v).T, order=1, mode="nearest")
            self.inner_wall = sweep_walls(wall, _traced(self.distance_e, grid, v, -self.inner_normals,
                                                        MAX_SWEEP_FACTOR * wall))
        self._tick("constraints_setup", t)

    def _tick(self, stage: str, t0: float) -> None:
        self.timings[stage] = self.timings.get(stage, 0.0) + time.perf_counter() - t0

    def _constraint(self, offsets: np.ndarray):
        """Signed distance, on its sub-box, of I extruded by ``offsets`` (V, 3), each along or against its normal."""
        depth = np.linalg.norm(offsets, axis=1) * np.sign((offsets * self.inner_normals).sum(axis=1))
        solid = extrude_patch(self.inner.vertices, self.inner.faces, self.inner_normals, depth)
        return signed_distance_in_box(solid, self.grid)

    def cavity_field(self, k: float) -> np.ndarray:
        """The field whose positive part is the cavity solid, incl. the chimney."""
        t = time.perf_counter()
        # One k (the paper's), or k per height of the nodes (broadcast along z).
        field = offset_field(self.distance_e, k if self.thickness is None else self.thickness.at(k, self.grid.axes()[2]))
        self._tick("offset", t)
        t = time.perf_counter()
        if self.inner is not None:
            # I_in: along the normals by k (paper); I_out: against them to the offset wall. k at I's vertices.
            kv = k_at(self.thickness, k, np.asarray(self.inner.vertices)[:, 2])
            d_in = self._constraint(self.inner_normals * (kv if self.thickness is None else kv[:, None]))
            d_out = self._constraint(self.inner_normals * -out_depth(self.inner_wall, kv, self.h)[:, None])
            field = apply_constraints(field, d_out, d_in)
        self._tick("constraints", t)
        t = time.perf_counter()
        g = self.mouth.apply(field, self.inside_e, self.h)
        self._tick("cavity_mask", t)
        return g

    def build(self, k: float) -> Connected:
        """The closed vessel for wall offset k (mm)."""
        g = self.cavity_field(k)
        t = time.perf_counter()
        cavity = marching_cubes_surface(g, self.grid)
        self._tick("isosurface", t)
        t = time.perf_counter()
        result = subtract_cavity(self.shell_solid, cavity)
        self._tick("connect_repair", t)
        return result

    def connect_method(self) -> str:
        return "manifold3d-boolean"

    def counters(self) -> dict[str, int]:
        return {}


#: Steps of :func:`_traced`'s sphere tracing.
SPHERE_TRACING_STEPS = 48


def _traced(distance: np.ndarray, grid: Grid, origins: np.ndarray, directions: np.ndarray, max_t: np.ndarray) -> np.ndarray:
    """Distance (n,) along each ray to where the unsigned distance field falls to a cell, at most ``max_t``.

    Sphere tracing: each step advances by the field's value. Interpolated
    between nodes the field reads up to half a cell on the surface itself, so
    a ray stops within a cell of it (past it only by the field's own error):
    short of the hit by at most a cell, which I_out's two cells beyond the
    offset wall cover.
    """
    h = grid.spacing
    t = np.zeros(len(origins))
    going = max_t > 0
    for _ in range(SPHERE_TRACING_STEPS):
        if not going.any():
            break
        p = origins[going] + t[going, None] * directions[going]
        d = ndimage.map_coordinates(distance, grid.to_index_space(p).T, order=1, mode="nearest")
        hit = d <= h
        idx = np.flatnonzero(going)
        t[idx[~hit]] += d[~hit]
        going[idx[hit]] = False
        going &= t < max_t
    return np.minimum(t, max_t)
