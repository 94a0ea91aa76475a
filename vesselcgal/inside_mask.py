"""Inside/outside classification of grid nodes against a closed mesh (B_inner).

The paper closes the holes of E and voxelises the result. Here the closed mesh
is voxelised exactly by ray parity: along every z column of nodes the crossings
with the triangles are counted, and a node is inside where the count of
crossings below it is odd.
"""

from __future__ import annotations

import numpy as np

from .grid import Grid

# Rays are shifted off the node lattice by this fraction of a cell so that they
# never pass exactly through mesh vertices or edges that lie on grid lines.
_RAY_JITTER = (1.2345e-4, 2.7183e-4)


def parity_inside(vertices: np.ndarray, faces: np.ndarray, grid: Grid) -> np.ndarray:
    """Boolean field of ``grid.shape``: True at nodes inside the closed mesh.

    Parameters
    ----------
    vertices : (V, 3) float
    faces : (F, 3) int
        A closed (watertight) triangle mesh; orientation does not matter.
    """
    h = grid.spacing
    ox, oy, oz = grid.origin
    nx, ny, nz = grid.shape
    tri = np.asarray(vertices, dtype=np.float64)[np.asarray(faces, dtype=np.int64)]
    # Work in continuous index coordinates of x and y (ray (i, j) sits at i + jitter).
    tx = (tri[..., 0] - ox) / h - _RAY_JITTER[0]
    ty = (tri[..., 1] - oy) / h - _RAY_JITTER[1]
    tz = tri[..., 2]
    i0 = np.maximum(np.ceil(tx.min(axis=1)), 0).astype(np.int64)
    i1 = np.minimum(np.floor(tx.max(axis=1)), nx - 1).astype(np.int64)
    j0 = np.maximum(np.ceil(ty.min(axis=1)), 0).astype(np.int64)
    j1 = np.minimum(np.floor(ty.max(axis=1)), ny - 1).astype(np.int64)
    ni = np.maximum(i1 - i0 + 1, 0)
    nj = np.maximum(j1 - j0 + 1, 0)
    count = ni * nj
    toggles = np.zeros((nx, ny, nz + 1), dtype=np.int32)
    total = int(count.sum())
    if total == 0:
        return np.zeros(grid.shape, dtype=bool)
    chunk = 4_000_000
    tri_ids = np.repeat(np.arange(len(tri)), count)
    starts = np.cumsum(count) - count
    local = np.arange(total) - np.repeat(starts, count)
    # Edge functions are evaluated once per undirected edge orientation (from the
    # lower vertex index to the higher), so two triangles sharing an edge agree
    # exactly on which side of it a ray passes: no ray slips between them or is
    # counted twice, also where the surface is seen edge-on (vertical walls).
    f = np.asarray(faces, dtype=np.int64)
    vx = (np.asarray(vertices, dtype=np.float64)[:, 0] - ox) / h - _RAY_JITTER[0]
    vy = (np.asarray(vertices, dtype=np.float64)[:, 1] - oy) / h - _RAY_JITTER[1]
    area2 = (vx[f[:, 1]] - vx[f[:, 0]]) * (vy[f[:, 2]] - vy[f[:, 0]]) - (vx[f[:, 2]] - vx[f[:, 0]]) * (vy[f[:, 1]] - vy[f[:, 0]])
    orient = np.sign(area2)
    for s in range(0, total, chunk):
        t = tri_ids[s : s + chunk]
        loc = local[s : s + chunk]
        ii = i0[t] + loc // nj[t]
        jj = j0[t] + loc % nj[t]
        px = ii.astype(np.float64)
        py = jj.astype(np.float64)
        hit = orient[t] != 0
        for a_col, b_col in ((0, 1), (1, 2), (2, 0)):
            a = f[t, a_col]
            b = f[t, b_col]
            lo = np.minimum(a, b)
            hi = np.maximum(a, b)
            e = (vx[hi] - vx[lo]) * (py - vy[lo]) - (vy[hi] - vy[lo]) * (px - vx[lo])
            side = np.where(e >= 0, 1.0, -1.0) * np.where(a == lo, 1.0, -1.0)
            hit &= side == orient[t]
        ax, ay, bx, by, cx, cy = tx[t, 0], ty[t, 0], tx[t, 1], ty[t, 1], tx[t, 2], ty[t, 2]
        den = np.where(hit, (by - cy) * (ax - cx) + (cx - bx) * (ay - cy), 1.0)
        w0 = ((by - cy) * (px - cx) + (cx - bx) * (py - cy)) / den
        w1 = ((cy - ay) * (px - cx) + (ax - cx) * (py - cy)) / den
        w2 = 1.0 - w0 - w1
        z = w0 * tz[t, 0] + w1 * tz[t, 1] + w2 * tz[t, 2]
        kk = np.ceil((z - oz) / h).astype(np.int64)  # first node above the crossing
        kk = np.clip(kk, 0, nz)
        np.add.at(toggles, (ii[hit], jj[hit], kk[hit]), 1)
    inside = (np.cumsum(toggles[:, :, :nz], axis=2) & 1).astype(bool)
    return inside
