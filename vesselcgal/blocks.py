"""The block lattice: the grid tiled by blocks of 8³ cells, the CGAL engine's storage unit.

The CGAL engine never holds a dense r³ array. The grid is tiled by blocks of
``BLOCK`` cells per side; a block is *active* when the zero set of the cavity
field can pass through it, and only active blocks keep their (BLOCK+1)³ node
values. Every other block is one constant whose sign is known from a
Lipschitz bound: a distance field changes by at most the distance moved, so
the exact distance d at a block's centre bounds every node of the block to
[d - ρ, d + ρ], ρ being the block's half-diagonal.

The band algorithm that fills the blocks with exact distances is
:class:`vesselcgal.stages.distance.BandDistance`; this module holds the lattice,
its per-node constants and the per-block distance bounds only.
"""

from __future__ import annotations

import math

import numpy as np

from .grid import Grid

#: Cells per block side.
BLOCK = 8
#: Nodes per block side (shared with the neighbouring blocks).
NODES = BLOCK + 1


def _local_offsets() -> np.ndarray:
    i = np.arange(NODES)
    return np.stack(np.meshgrid(i, i, i, indexing="ij"), axis=-1).reshape(-1, 3)


#: Local (i, j, k) of the nodes of a block, in C order of its (NODES,)*3 array.
LOCAL = _local_offsets()

#: Nodes a block owns for volume sums (its far faces belong to the next block).
OWN = np.all(LOCAL < BLOCK, axis=1)
_LOCAL_F = LOCAL.astype(np.float64)


def _nearest_coarse() -> tuple[np.ndarray, np.ndarray]:
    near = np.clip(np.round(LOCAL / 4.0).astype(int) * 4, 0, BLOCK)
    flat = np.ravel_multi_index(tuple(near.T), (NODES,) * 3)
    return flat, np.linalg.norm(LOCAL - near, axis=1)


#: For every node of a block, its nearest node of the spacing-4 lattice and the distance in cells.
NEAREST_COARSE, NEAREST_COARSE_CELLS = _nearest_coarse()
#: Nodes of the spacing-4 lattice.
COARSE_MASK = NEAREST_COARSE_CELLS == 0
COARSE_NODES = np.flatnonzero(COARSE_MASK)
#: The same for the spacing-2 lattice (each odd coordinate rounded down).
EVEN_MASK = np.all(LOCAL % 2 == 0, axis=1)
NEAREST_EVEN = np.ravel_multi_index(tuple((LOCAL - LOCAL % 2).T), (NODES,) * 3)
NEAREST_EVEN_CELLS = np.linalg.norm(LOCAL % 2, axis=1)
#: Distance of each local node from its block's centre, in cells.
LOCAL_CENTRE_CELLS = np.linalg.norm(LOCAL - 0.5 * BLOCK, axis=1)


class BlockLattice:
    """The block tiling of a grid.

    Parameters
    ----------
    grid : Grid
        The node grid; blocks may reach past its last nodes (those points are
        just further out, which is harmless).
    """

    def __init__(self, grid: Grid):
        self.grid = grid
        self.h = grid.spacing
        self.shape = tuple(int(math.ceil((n - 1) / BLOCK)) for n in grid.shape)
        self.n_blocks = int(np.prod(self.shape))
        #: Half-diagonal of a block (mm): the Lipschitz radius around its centre.
        self.radius = math.sqrt(3.0) * 0.5 * BLOCK * self.h
        self._corner_table: np.ndarray | None = None

    def corners(self, blocks: np.ndarray) -> np.ndarray:
        """Node index (n, 3) of each block's first node."""
        return np.stack(np.unravel_index(np.asarray(blocks, dtype=np.int64), self.shape), axis=1) * BLOCK

    def centres(self, blocks: np.ndarray | None = None) -> np.ndarray:
        """Centre points (n, 3) of the given blocks (all when None)."""
        if blocks is None:
            blocks = np.arange(self.n_blocks)
        return self.grid.node_points(self.corners(blocks) + 0.5 * BLOCK)

    def blocks_containing(self, points: np.ndarray) -> np.ndarray:
        """The block holding each point (n, 3); points off the lattice take the nearest block."""
        g = self.grid
        cell = np.floor((np.asarray(points) - np.asarray(g.origin)) / (g.spacing * BLOCK)).astype(np.int64)
        cell = np.clip(cell, 0, np.asarray(self.shape) - 1)
        return np.ravel_multi_index(tuple(cell.T), self.shape)

    def points(self, blocks: np.ndarray) -> np.ndarray:
        """Positions (n * NODES³, 3) of every node of each block."""
        idx = self.corners(blocks)[:, None, :] + LOCAL[None, :, :]
        return self.grid.node_points(idx.reshape(-1, 3))

    def node_points(self, blocks: np.ndarray, local: np.ndarray) -> np.ndarray:
        """Positions (n, 3) of node ``local[i]`` (flat local index) of block ``blocks[i]``."""
        # Gathers from per-block and per-node tables: unravel_index and stacking cost more.
        if self._corner_table is None:
            self._corner_table = self.corners(np.arange(self.n_blocks)).astype(np.float64)
        out = self._corner_table[np.asarray(blocks, dtype=np.int64)]
        out += _LOCAL_F[np.asarray(local, dtype=np.int64)]
        out *= self.h
        out += np.asarray(self.grid.origin)
        return out

    def blocks_of_nodes(self, nodes: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Every (block, flat local index, node row) holding the given nodes (n, 3).

        A node on a block face is shared by up to eight blocks; values written
        there must be written in all of them.
        """
        nodes = np.asarray(nodes, dtype=np.int64)
        _, sy, sz = self.shape
        base, rem = np.divmod(nodes, BLOCK)
        # A shift by one block is only another holder where the node sits on that
        # block's face (remainder 0), so shifts look at those nodes only.
        face = rem == 0
        on_face = np.flatnonzero(face.any(axis=1))
        rows, blocks, locals_ = [], [], []
        for d in np.ndindex(2, 2, 2):
            if not any(d):  # the block the node's index falls in, when the lattice has it
                r = np.flatnonzero(np.all(base < self.shape, axis=1))
                b, loc = base[r], rem[r]
            else:  # the block one back along each shifted axis, where the node is on that face
                shift = np.asarray(d) == 1
                b, loc = base[on_face] - d, rem[on_face] + np.multiply(d, BLOCK)
                ok = np.all(face[on_face] | ~shift, axis=1) & np.all((b >= 0) & (b < self.shape), axis=1)
                r, b, loc = on_face[ok], b[ok], loc[ok]
            rows.append(r)
            blocks.append((b[:, 0] * sy + b[:, 1]) * sz + b[:, 2])
            locals_.append((loc[:, 0] * NODES + loc[:, 1]) * NODES + loc[:, 2])
        return np.concatenate(blocks), np.concatenate(locals_), np.concatenate(rows)


class BlockCentreDistance:
    """A surface's distance at every block centre: exact where asked, bounded elsewhere.

    The centres of 2×2×2 groups of blocks are queried first. A block's centre
    is one block half-diagonal from its group's, so the distance there is known
    to within that (it is 1-Lipschitz). Decisions its interval settles need no
    query of its own; :meth:`exact_where` queries the others. Deep points (the
    middle of a cavity) are the AABB tree's slowest queries, and the groups
    spare most of them.

    Parameters
    ----------
    lattice : BlockLattice
    distances : callable
        Points (n, 3) -> exact distances (n,).
    """

    def __init__(self, lattice: BlockLattice, distances) -> None:
        self._distances = distances
        self._centres = lattice.centres
        coords = np.stack(np.unravel_index(np.arange(lattice.n_blocks), lattice.shape), axis=1)
        gshape = tuple(-(-n // 2) for n in lattice.shape)
        group = np.ravel_multi_index(tuple((coords // 2).T), gshape)
        # A group's centre is the shared corner of its 2x2x2 blocks (outside the grid for a
        # group cut by the lattice's edge, which is harmless).
        g_corner = np.stack(np.unravel_index(np.arange(int(np.prod(gshape))), gshape), axis=1) * 2 * BLOCK + BLOCK
        d_group = distances(lattice.grid.node_points(g_corner))
        self.lower = d_group[group] - lattice.radius
        self.upper = d_group[group] + lattice.radius
        self.exact = np.zeros(lattice.n_blocks, dtype=bool)

    def exact_where(self, mask: np.ndarray) -> None:
        """Query the centres of the blocks in ``mask`` not known exactly yet."""
        todo = np.flatnonzero(mask & ~self.exact)
        if len(todo):
            d = self._distances(self._centres(todo))
            self.lower[todo] = self.upper[todo] = d
            self.exact[todo] = True


def grown(array: np.ndarray, rows: int) -> np.ndarray:
    """``array`` with zero rows appended up to ``rows``.

    The new rows are freshly zeroed pages, touched only when written: spare
    rows of per-slot storage cost nothing until a slot uses them.
    """
    out = np.zeros((rows, *array.shape[1:]), array.dtype)
    out[: len(array)] = array
    return out
