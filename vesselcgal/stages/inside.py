"""B_inner, the inside of E with its holes closed (paper §II-C): which nodes can be cavity.

The paper closes the holes of E and voxelises the result. Two ways here:

* :func:`parity_inside` (voxel engine): the closed mesh is voxelised exactly by
  ray parity: along every z column of nodes the crossings with the triangles
  are counted, and a node is inside where the count of crossings below it is odd.
* :class:`BandInside` (CGAL engine): ``Side_of_triangle_mesh`` per block centre,
  then per node only in blocks that B_inner's boundary crosses, and there only
  down to the depth where a node could still be cavity.
"""

from __future__ import annotations

import math

import numpy as np

from ..blocks import COARSE_MASK, COARSE_NODES, NEAREST_COARSE, NEAREST_COARSE_CELLS, NODES, BLOCK, BlockCentreDistance, BlockLattice, grown
from ..grid import Grid
from ..surface import Surface, default_threads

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


class BandInside:
    """B_inner on the block lattice: a side per block, per node where the boundary passes.

    A block farther from B_inner's boundary than its half-diagonal is all on
    one side (``block_inside``); the others (``block_mixed``) have their nodes
    tested on demand by :meth:`ensure`, in the rows of the D_E band's slots.

    Parameters
    ----------
    lattice : BlockLattice
    exterior_hull : Surface
        E with every hole closed (closed).
    opening_caps : Surface
        The caps of S's openings, which D_E does not see: nodes near them are all tested.
    band : BandDistance
        The D_E band whose slots (rows) the node arrays share.
    """

    def __init__(self, lattice: BlockLattice, exterior_hull: Surface, opening_caps: Surface, band) -> None:
        self.lattice, self.hull, self.band = lattice, exterior_hull, band
        h = lattice.h
        centres = lattice.centres()
        self.block_inside = exterior_hull.inside(centres)
        hull_d = BlockCentreDistance(lattice, exterior_hull.distances)
        hull_d.exact_where(hull_d.lower <= lattice.radius + h)
        self.block_mixed = hull_d.exact & (hull_d.upper <= lattice.radius)
        self.block_near_cap = opening_caps.distances(centres) <= lattice.radius + 2 * math.sqrt(3.0) * h
        #: Per slot and node: inside B_inner, and whether that was decided.
        self.node = np.zeros((0, NODES**3), dtype=bool)
        self.node_done = np.zeros((0, NODES**3), dtype=bool)
        #: Per slot: every node with D_E >= this has been tested (inf: none, -inf: uniform block).
        self._floor = np.zeros(0)

    def points_inside(self, points: np.ndarray, blocks: np.ndarray) -> np.ndarray:
        """B_inner at points lying in ``blocks``: the block's side, tested where the block is mixed."""
        out = self.block_inside[blocks].copy()
        mixed = np.flatnonzero(self.block_mixed[blocks])
        out[mixed] = self.hull.inside(points[mixed])
        return out

    def ensure(self, blocks: np.ndarray, slots: np.ndarray, floor: np.ndarray) -> None:
        """B_inner at the nodes of ``blocks`` (rows ``slots``) whose D_E may be above ``floor`` (per block).

        Below its floor a node is wall whichever side it is on: it is left
        untested, False, which is right for it.
        """
        cap = len(self.band.values)
        if len(self.node) < cap:
            n = len(self._floor)
            self.node, self.node_done = grown(self.node, cap), grown(self.node_done, cap)
            self._floor = grown(self._floor, cap)
            self._floor[n:] = np.inf
        mixed = self.block_mixed[blocks]
        fresh = ~mixed & (self._floor[slots] > -np.inf)
        self.node[slots[fresh]] = self.block_inside[blocks[fresh]][:, None]
        self._floor[slots[fresh]] = -np.inf
        # Only the mixed blocks whose tested depth does not reach this floor yet.
        todo = np.flatnonzero(mixed & (floor < self._floor[slots]))
        if len(todo) == 0:
            return
        st = slots[todo]
        values, radius = self.band.values, self.band.radius
        # A node left out of the exact band by its bounds may still be above the floor.
        need = ~self.node_done[st] & (values[st] + radius[st] >= floor[todo, None])
        # The coarse lattice first; a node farther from E than from its nearest
        # coarse node is on that node's side (no surface between them). Near
        # the opening caps, which D_E does not see, every node is tested.
        need[:, COARSE_NODES] |= ~self.node_done[st][:, COARSE_NODES]
        self._test(blocks[todo], st, need & COARSE_MASK[None, :])
        lower = values[st] - radius[st]
        follows = (lower > NEAREST_COARSE_CELLS[None, :] * self.lattice.h) & ~self.block_near_cap[blocks[todo], None]
        follows &= need & ~COARSE_MASK[None, :]
        r, c = np.nonzero(follows)
        self.node[st[r], c] = self.node[st[r], NEAREST_COARSE[c]]
        self.node_done[st[r], c] = True
        self._test(blocks[todo], st, need & ~follows & ~COARSE_MASK[None, :])
        self._floor[st] = floor[todo]

    def _test(self, blocks: np.ndarray, slots: np.ndarray, need: np.ndarray) -> None:
        # Native: node positions from the block lattice, results written in place.
        lat = self.lattice
        self.hull.side.test_nodes(
            np.ascontiguousarray(blocks, dtype=np.int64), np.ascontiguousarray(slots, dtype=np.int64),
            np.ascontiguousarray(need), np.asarray(lat.shape, dtype=np.int64), np.asarray(lat.grid.origin),
            lat.h, BLOCK, self.node, self.node_done, default_threads(),
        )
