"""The regular grid on which the voxel stages work.

Axis order is (x, y, z) everywhere: ``field[i, j, k]`` is the value at node
``origin + spacing * (i, j, k)``. Nodes play the role of the paper's voxels.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import BadInputError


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
    """

    origin: tuple[float, float, float]
    spacing: float
    shape: tuple[int, int, int]

    @classmethod
    def around(cls, lo: np.ndarray, hi: np.ndarray, resolution: int, pad_cells: int) -> "Grid":
        """Grid with ``resolution`` cells along the longest side of [lo, hi], padded.

        Raises
        ------
        BadInputError
            When ``resolution`` is below 16 or the box is degenerate.
        """
        if int(resolution) != resolution or resolution < 16:
            raise BadInputError(f"resolution must be an integer >= 16, got {resolution!r}")
        lo = np.asarray(lo, dtype=np.float64)
        hi = np.asarray(hi, dtype=np.float64)
        extent = hi - lo
        if not np.all(np.isfinite(extent)) or extent.max() <= 0:
            raise BadInputError("the shell's bounding box is empty or not finite")
        h = float(extent.max() / resolution)
        cells = np.ceil(extent / h).astype(int)
        shape = tuple(int(c) + 1 + 2 * pad_cells for c in cells)
        origin = lo - pad_cells * h - 0.5 * (cells * h - extent)
        return cls(tuple(float(v) for v in origin), h, shape)  # type: ignore[arg-type]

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

    def memory_estimate_bytes(self, arrays_per_node: float = 40.0) -> int:
        """Rough peak memory of the voxel engine on this grid."""
        return int(self.n_nodes * arrays_per_node)
