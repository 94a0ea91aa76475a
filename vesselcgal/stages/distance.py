"""D_E, the distance to the exterior E (paper §II-B): dense on the grid, or exact on the block band.

Three ways to compute it:

* ``voxel_distance`` (voxel engine): the surface is voxelised into the nodes
  it passes, a Euclidean distance transform finds the nearest voxelised node,
  and the distance is taken to a surface point stored in that node — the
  paper's voxelised distance field, made sub-voxel accurate by that last step.
* ``exact_distance`` (:mod:`vesselcgal.surface`): point-to-triangle distances
  from CGAL's AABB tree, for any set of query points.
* :class:`BandDistance` (CGAL engine): exact distances at the nodes of the
  active blocks of :mod:`vesselcgal.blocks`, computed coarse to fine (native
  ``refine_blocks``, native/band.cpp) only where they can decide the field.
  Inside an active block the exact distances are computed first on a lattice
  of spacing 4h, then on the spacing-2h lattice and last on every node, each
  only when its parent on the coarser lattice (with the parent's own
  uncertainty) does not already prove it to lie outside the band of interest.
  A node left out keeps its parent's value and the radius of its uncertainty,
  so memory and work are O(band), not O(r³).
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from ..blocks import BLOCK, NODES, BlockLattice, grown
from ..grid import Grid
from ..surface import exact_distance  # noqa: F401  (D_E at any points: the primitive, re-exported)

#: Half-width, in cells, of the band where node distances are exact (the CGAL
#: engine's margin). A cell crossed by the zero set has its 8 corners within √3 cells of it.
EXACT_BAND_CELLS = 2.0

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


class BandDistance:
    """Exact distances to a surface at the nodes of active blocks, computed lazily.

    Parameters
    ----------
    lattice : BlockLattice
    tree : vesselcgal._native.DistanceTree
        The surface's CGAL AABB tree; its ``refine_blocks`` does the
        coarse-to-fine decisions and the exact queries, threaded.
    headroom : float
        Extra width (mm) on each side when a band is widened: the solver's
        next few k then need no new pass over the blocks.
    threads : int
        Worker threads (0: all cores).
    """

    def __init__(self, lattice: BlockLattice, tree, headroom: float = 0.0, threads: int = 0):
        self.lattice = lattice
        self.tree = tree
        self.headroom = float(headroom)
        self.threads = int(threads)
        self.slot = np.full(lattice.n_blocks, -1, dtype=np.int64)
        self.values = np.zeros((0, NODES**3), dtype=np.float32)
        #: Uncertainty of each value: 0 where exact, else D lies in [value - radius, value + radius].
        self.radius = np.zeros((0, NODES**3), dtype=np.float32)
        #: Per slot, the distance interval in which every node is exact.
        self.covered = np.zeros((0, 2), dtype=np.float64)
        self.block_of_slot = np.zeros(0, dtype=np.int64)
        self.n_slots = 0
        self.queries = 0

    def _grow(self, n_new: int) -> None:
        n = len(self.values)
        if self.n_slots + n_new <= n:
            return
        # Room for the band to widen as k moves (a copy of every array per growth).
        cap = max(int(1.25 * (self.n_slots + n_new)), 2 * n, 64)
        self.values, self.radius = grown(self.values, cap), grown(self.radius, cap)
        self.covered, self.block_of_slot = grown(self.covered, cap), grown(self.block_of_slot, cap)

    @property
    def exact(self) -> np.ndarray:
        return self.radius == 0

    def ensure(self, blocks: np.ndarray, lo: float | np.ndarray, hi: float | np.ndarray) -> np.ndarray:
        """Make every node of ``blocks`` exact where its distance may lie in [lo, hi]; return their slots.

        ``lo`` and ``hi``: one interval, or one per block (a thickness model's k varies with height).
        """
        blocks = np.asarray(blocks, dtype=np.int64)
        lo = np.broadcast_to(np.asarray(lo, dtype=np.float64), blocks.shape)
        hi = np.broadcast_to(np.asarray(hi, dtype=np.float64), blocks.shape)
        is_new = self.slot[blocks] < 0
        new = blocks[is_new]
        if len(new):
            n0 = self.n_slots
            self._grow(len(new))
            slots = np.arange(n0, n0 + len(new))
            self.slot[new] = slots
            self.block_of_slot[slots] = new
            self.n_slots = n0 + len(new)
            self.radius[slots] = np.inf
            self.covered[slots] = (np.inf, -np.inf)
            # With the headroom too: the solver's next k is usually a fraction of a cell away.
            pad = self.headroom
            self._refine(slots, lo[is_new] - pad, hi[is_new] + pad)
        slots = self.slot[blocks]
        cov = self.covered[slots]
        stale = (cov[:, 0] > lo) | (cov[:, 1] < hi)
        if stale.any():
            s = slots[stale]
            pad = self.headroom
            self._refine(s, np.minimum(cov[stale, 0], lo[stale] - pad), np.maximum(cov[stale, 1], hi[stale] + pad))
        return slots

    def _refine(self, slots: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> None:
        # In place on the whole slot arrays: the native side reads neighbouring blocks' face nodes.
        slots = np.ascontiguousarray(slots, dtype=np.int64)
        self.queries += self.tree.refine_blocks(
            self.values, self.radius, slots, np.ascontiguousarray(self.block_of_slot[slots]), self.slot,
            np.asarray(self.lattice.shape, dtype=np.int64), np.asarray(self.lattice.grid.origin, dtype=np.float64),
            self.lattice.h, BLOCK, np.ascontiguousarray(lo, dtype=np.float64),
            np.ascontiguousarray(hi, dtype=np.float64), self.threads,
        )
        self.covered[slots, 0] = lo
        self.covered[slots, 1] = hi
