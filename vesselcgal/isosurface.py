"""Zero isosurface of the cavity field (paper §II-E), by marching cubes."""

from __future__ import annotations

import numpy as np
import trimesh

from .grid import Grid


def marching_cubes_surface(field: np.ndarray, grid: Grid) -> trimesh.Trimesh:
    """Closed, outward-oriented surface of ``{field > 0}``.

    The field must be negative on the grid's outer layer so that the surface
    closes; exact zeros are nudged so that no degenerate triangles appear.
    """
    from skimage.measure import marching_cubes

    f = np.asarray(field, dtype=np.float64)
    tiny = 1e-7 * grid.spacing
    f = np.where(np.abs(f) < tiny, -tiny, f)
    f[0, :, :] = f[-1, :, :] = -grid.spacing
    f[:, 0, :] = f[:, -1, :] = -grid.spacing
    f[:, :, 0] = f[:, :, -1] = -grid.spacing
    verts, faces, _, _ = marching_cubes(f, level=0.0, spacing=(grid.spacing,) * 3, allow_degenerate=False)
    verts = verts.astype(np.float64) + np.asarray(grid.origin)
    mesh = trimesh.Trimesh(verts, faces.astype(np.int64), process=False)
    if mesh.volume < 0:
        mesh.invert()
    return mesh
