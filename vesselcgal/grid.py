"""The regular grid on which the voxel stages work.

Axis order is (x, y, z) everywhere: ``field[i, j, k]`` is the value at node
``origin + spacing * (i, j, k)``. Nodes play the role of the paper's voxels.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import BadInputError
from .options import RESOLUTION_MIN


_NODE_SHIFT = np.array([0.1234567, 0.2345678, 0.3456789])


@dataclass(frozen=True)
class Grid:
    """Axis-aligned grid of cubic cells.

    Attributes
    ----------
    origin : (3,) float
        Position of node (0, 0, 0) in millimetres.
    spacing : float
        Cell edge length in millimetres (the paper's voxel size).
    shape : (3,) int
        Number of nodes along x, y, z.
    resolution : int, optional
        The paper's r it was made for (cells along the longest side), when made by :meth:`around`.
    """

    origin: tuple[float, float, float]
    spacing: float
    shape: tuple[int, int, int]
    resolution: int | None = None

    @classmethod
    def around(cls, lo: np.ndarray, hi: np.ndarray, resolution: int, pad_cells: int) -> "Grid":
        """Grid with ``resolution`` cells along the longest side of [lo, hi], padded.

        Raises
        ------
        BadInputError
            When ``resolution`` is below :data:`vesselcgal.options.RESOLUTION_MIN` or the box is degenerate
            (the options refuse the rest, with the flag to change).
        """
        if int(resolution) != resolution or resolution < RESOLUTION_MIN:
            raise BadInputError(f"resolution must be a whole number of cells from {RESOLUTION_MIN}, got {resolution!r}")
        lo = np.asarray(lo, dtype=np.float64)
        hi = np.asarray(hi, dtype=np.float64)
        extent = hi - lo
        if not np.all(np.isfinite(extent)) or extent.max() <= 0:
            raise BadInputError("the shell's bounding box is empty or not finite")
        h = float(extent.max() / resolution)
        cells = np.ceil(extent / h).astype(int)
        shape = tuple(int(c) + 2 + 2 * pad_cells for c in cells)
        # Shifted off-centre by a fraction of a cell so that nodes never sit
        # exactly on the axis-aligned planes of CAD or generated geometry.
        origin = lo - pad_cells * h - 0.5 * (cells * h - extent) - _NODE_SHIFT * h
        return cls(tuple(float(v) for v in origin), h, shape, int(resolution))  # type: ignore[arg-type]

    @property
    def n_nodes(self) -> int:
        return int(np.prod(self.shape))

    def axes(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Node coordinates along each axis."""
        return tuple(self.origin[a] + self.spacing * np.arange(self.shape[a]) for a in range(3))  # type: ignore[return-value]

    def node_points(self, index: np.ndarray) -> np.ndarray:
        """Positions (n, 3) of nodes given as integer indices (n, 3)."""
        return np.asarray(self.origin) + self.spacing * np.asarray(index, dtype=np.float64)

    def to_index_space(self, points: np.ndarray) -> np.ndarray:
        """Continuous node coordinates (n, 3) of points (n, 3)."""
        return (np.asarray(points, dtype=np.float64) - np.asarray(self.origin)) / self.spacing

    def all_points(self) -> np.ndarray:
        """Positions of every node, (n_nodes, 3), in C order of the field."""
        x, y, z = self.axes()
        X, Y, Z = np.meshgrid(x, y, z, indexing="ij")
        return np.stack([X.ravel(), Y.ravel(), Z.ravel()], axis=1)

    def sub_box(self, lo: np.ndarray, hi: np.ndarray, margin_cells: int) -> tuple[tuple[slice, ...], "Grid"]:
        """The part of this grid covering [lo, hi] plus a margin, and its slices."""
        a = np.floor(self.to_index_space(np.asarray(lo)[None])[0]).astype(int) - margin_cells
        b = np.ceil(self.to_index_space(np.asarray(hi)[None])[0]).astype(int) + margin_cells + 1
        a = np.clip(a, 0, np.asarray(self.shape))
        b = np.clip(b, 0, np.asarray(self.shape))
        box = tuple(slice(int(i), int(j)) for i, j in zip(a, b))
        origin = tuple(float(o) for o in self.node_points(a[None])[0])
        return box, Grid(origin, self.spacing, tuple(int(n) for n in b - a))  # type: ignore[arg-type]

    def memory_estimate_bytes(self, arrays_per_node: float = 40.0) -> int:
        """Rough peak memory of the voxel engine on this grid."""
        return int(self.n_nodes * arrays_per_node)
