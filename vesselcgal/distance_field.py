"""Unsigned distance fields of triangle surfaces on the grid (paper §II-B).

Two ways to compute D_E:

* ``voxel_distance`` (reference engine): the surface is voxelised into the nodes
  it passes, a Euclidean distance transform finds the nearest voxelised node,
  and the distance is taken to a surface point stored in that node — the
  paper's voxelised distance field, made sub-voxel accurate by that last step.
* ``exact_distance`` (CGAL engine): point-to-triangle distances from CGAL's
  AABB tree, for any set of query points.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from .grid import Grid

_NEIGHBOURS = np.array(
    [(0, 0, 0)] + [(a, b, c) for a in (-1, 0, 1) for b in (-1, 0, 1) for c in (-1, 0, 1) if (a, b, c) != (0, 0, 0)]
)


def sample_surface(vertices: np.ndarray, faces: np.ndarray, spacing: float) -> np.ndarray:
    """Points (n, 3) covering every triangle with at most ~``spacing`` between them.

    Each triangle gets a lattice a + u (b - a) + v (c - a), u + v <= 1, with a
    the vertex of the largest angle and steps chosen per edge, so that long
    thin triangles are not oversampled; deterministic, no random sampling.
    """
    tri = np.asarray(vertices, dtype=np.float64)[np.asarray(faces, dtype=np.int64)]
    if len(tri) == 0:
        return np.zeros((0, 3))
    opposite = np.linalg.norm(np.roll(tri, -1, axis=1) - np.roll(tri, 1, axis=1), axis=2)  # edge opposite each vertex
    first = np.argmax(opposite, axis=1)
    order = (first[:, None] + np.arange(3)[None, :]) % 3
    tri = np.take_along_axis(tri, order[:, :, None], axis=1)
    ab = tri[:, 1] - tri[:, 0]
    ac = tri[:, 2] - tri[:, 0]
    n1 = np.maximum(1, np.ceil(np.linalg.norm(ab, axis=1) / spacing)).astype(np.int64)
    n2 = np.maximum(1, np.ceil(np.linalg.norm(ac, axis=1) / spacing)).astype(np.int64)
    count = (n1 + 1) * (n2 + 1)
    owner = np.repeat(np.arange(len(tri)), count)
    local = np.arange(int(count.sum())) - np.repeat(np.cumsum(count) - count, count)
    u = (local // (n2[owner] + 1)) / n1[owner]
    v = (local % (n2[owner] + 1)) / n2[owner]
    keep = u + v <= 1.0 + 1e-12
    owner, u, v = owner[keep], u[keep], v[keep]
    return tri[owner, 0] + u[:, None] * ab[owner] + v[:, None] * ac[owner]


def voxel_distance(
    vertices: np.ndarray, faces: np.ndarray, grid: Grid, *, return_nearest: bool = False
) -> np.ndarray | tuple[np.ndarray, np.ndarray]:
    """Distance (mm) from every grid node to a triangle surface, voxel-based.

    Parameters
    ----------
    vertices : (V, 3) float
    faces : (F, 3) int
    grid : Grid
    return_nearest : bool
        Also return the surface point (shape + (3,)) each distance is taken to.

    Returns
    -------
    distance : float64 array of ``grid.shape``
    nearest : float64 array of ``grid.shape + (3,)``, only with ``return_nearest``
    """
    h = grid.spacing
    pts = sample_surface(vertices, faces, 0.5 * h)
    idx = np.rint(grid.to_index_space(pts)).astype(np.int64)
    shape = np.asarray(grid.shape)
    inside = np.all((idx >= 0) & (idx < shape), axis=1)
    pts, idx = pts[inside], idx[inside]
    flat = np.ravel_multi_index(idx.T, grid.shape)
    # Keep, per voxelised node, the sample closest to the node: its representative.
    off = np.linalg.norm(pts - grid.node_points(idx), axis=1)
    order = np.lexsort((off, flat))
    flat, pts = flat[order], pts[order]
    first = np.ones(len(flat), dtype=bool)
    first[1:] = flat[1:] != flat[:-1]
    flat, reps = flat[first], pts[first]
    # Sentinel representative far away, for nodes that hold none.
    reps = np.concatenate([reps, np.full((1, 3), 1e30)])
    rep_of_node = np.full(grid.n_nodes, len(reps) - 1, dtype=np.int64)
    rep_of_node[flat] = np.arange(len(flat))
    surface = np.zeros(grid.shape, dtype=bool)
    surface.flat[flat] = True
    nearest_idx = ndimage.distance_transform_edt(~surface, return_distances=False, return_indices=True)
    del surface
    # Clamp so that the +-1 neighbour offsets below stay inside the grid.
    for a in range(3):
        np.clip(nearest_idx[a], 1, grid.shape[a] - 2, out=nearest_idx[a])
    nearest_flat = np.ravel_multi_index(tuple(nearest_idx), grid.shape).ravel()
    del nearest_idx
    strides = np.array([grid.shape[1] * grid.shape[2], grid.shape[2], 1])
    x, y, z = grid.axes()
    rx, ry, rz = (np.ascontiguousarray(reps[:, a]) for a in range(3))
    best = np.full(grid.shape, np.inf)
    best_rep = np.full(grid.shape, len(reps) - 1, dtype=np.int64) if return_nearest else None
    # The nearest voxelised node need not hold the nearest surface point: look
    # at the representatives of its 26 neighbours too (cuts the error ~3x).
    nearest_flat = nearest_flat.reshape(grid.shape)
    for off in _NEIGHBOURS @ strides:
        rep = rep_of_node[nearest_flat + off]
        d2 = (rx[rep] - x[:, None, None]) ** 2
        d2 += (ry[rep] - y[None, :, None]) ** 2
        d2 += (rz[rep] - z[None, None, :]) ** 2
        better = d2 < best
        np.copyto(best, d2, where=better)
        if best_rep is not None:
            np.copyto(best_rep, rep, where=better)
    dist = np.sqrt(best)
    near_pts = reps[best_rep] if return_nearest else None
    if return_nearest:
        return dist, near_pts
    return dist


def exact_distance(vertices: np.ndarray, faces: np.ndarray, points: np.ndarray, *, threads: int | None = None) -> np.ndarray:
    """Exact distance (n,) from points (n, 3) to a triangle surface (CGAL AABB tree).

    ``threads`` defaults to :func:`vesselcgal._native_loader.default_threads`.
    """
    from ._native_loader import default_threads, load_native

    native = load_native()
    threads = default_threads() if threads is None else threads
    d, _ = native.unsigned_distance(
        np.ascontiguousarray(vertices, dtype=np.float64),
        np.ascontiguousarray(faces, dtype=np.int64),
        np.ascontiguousarray(points, dtype=np.float64),
        threads,
        False,
    )
    return d
