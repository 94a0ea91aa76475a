"""Known inner surface patches as constraints (paper §II-D, Eq. 3).

I is solidified twice: ``I_in`` extruded along its normals (into the cavity)
and ``I_out`` against them (into the wall). Their signed distance fields carve
the cavity out of the wall (``-D_in``) and merge the wall up to I (``D_out``):
``D_new = max(min(D(k), D_out), -D_in)``.
"""

from __future__ import annotations

import numpy as np
import trimesh

from .volume import signed_volume
from .distance_field import voxel_distance
from .grid import Grid
from .inside_mask import parity_inside
from .topology import boundary_edges


def extrude_patch(vertices: np.ndarray, faces: np.ndarray, normals: np.ndarray, depth: np.ndarray) -> trimesh.Trimesh:
    """Closed solid swept by an open patch moved ``depth`` along ``normals``.

    Parameters
    ----------
    vertices : (V, 3) float
    faces : (F, 3) int
    normals : (V, 3) float
        Unit direction of extrusion per vertex.
    depth : (V,) float or float
        Extrusion distance per vertex (mm); negative moves against the normals.

    Returns
    -------
    trimesh.Trimesh
        Closed, outward-oriented solid: the patch, its moved copy and the side
        band along the patch boundary.
    """
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    depth = np.broadcast_to(np.asarray(depth, dtype=np.float64), (len(v),))
    moved = v + normals * depth[:, None]
    n = len(v)
    edges = boundary_edges(f)  # oriented as in the patch
    a, b = edges[:, 0], edges[:, 1]
    side = np.concatenate([np.stack([a, b, b + n], axis=1), np.stack([a, b + n, a + n], axis=1)])
    tris = np.concatenate([f[:, ::-1], f + n, side])
    solid = trimesh.Trimesh(np.concatenate([v, moved]), tris, process=False)
    if signed_volume(solid) < 0:
        solid.invert()
    return solid


def signed_distance_in_box(solid: trimesh.Trimesh, grid: Grid, margin_cells: int = 3) -> tuple[tuple[slice, ...], np.ndarray]:
    """Signed distance (negative inside) of a closed solid, on the sub-box it can affect.

    Returns
    -------
    box : tuple of slices
        Where in the full grid the values belong; outside it the solid is far.
    sdf : float array
        Signed distance on that sub-box.
    """
    box, sub = grid.sub_box(solid.bounds[0], solid.bounds[1], margin_cells)
    dist = voxel_distance(solid.vertices, solid.faces, sub)
    inside = parity_inside(solid.vertices, solid.faces, sub)
    return box, np.where(inside, -dist, dist)


def apply_constraints(
    offset: np.ndarray,
    d_out: tuple[tuple[slice, ...], np.ndarray] | None,
    d_in: tuple[tuple[slice, ...], np.ndarray] | None,
) -> np.ndarray:
    """Eq. 3 on the grid: ``max(min(D(k), D_out), -D_in)``, fields given on sub-boxes.

    Outside a sub-box its solid is farther than the box margin, where min/max
    with it would not change D(k) near the zero set.
    """
    out = offset.copy()
    if d_out is not None:
        box, sdf = d_out
        np.minimum(out[box], sdf, out=out[box])
    if d_in is not None:
        box, sdf = d_in
        np.maximum(out[box], -sdf, out=out[box])
    return out


def inner_patch_normals(inner: trimesh.Trimesh) -> np.ndarray:
    """Unit vertex normals of I (area-weighted from its faces), pointing into the cavity."""
    n = np.asarray(inner.vertex_normals, dtype=np.float64)
    norm = np.linalg.norm(n, axis=1, keepdims=True)
    return n / np.where(norm > 0, norm, 1.0)
