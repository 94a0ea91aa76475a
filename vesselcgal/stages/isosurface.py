"""The cavity surface: the zero isosurface of the cavity field (paper §II-E).

* :func:`marching_cubes_surface` (voxel engine): marching cubes on the dense grid.
* :class:`BandIsosurface` (CGAL engine): CGAL Mesh_3 straight from the
  block-stored field (no marching cubes, no decimation), and for a small change
  of k the last Mesh_3 surface with its vertices projected onto the new
  isosurface instead of meshing again.
"""

from __future__ import annotations

from typing import Callable, NamedTuple

import numpy as np
import trimesh
from skimage.measure import marching_cubes

from .._native_loader import load_native
from ..blocks import BLOCK, NODES, BlockLattice
from ..checks import edge_use_counts, has_coincident_vertices
from ..errors import InvalidOutputError
from ..grid import Grid
from ..surface import default_threads
from ..volume import to_manifold

#: Mesh_3 facet criteria, in cells: size bound (at r = 100; it grows with r, see
#: facet_size_cells), distance bound and angle bound.
FACET_SIZE_CELLS = 1.0
FACET_DISTANCE_CELLS = 0.2
FACET_ANGLE_DEG = 25.0
#: A later build within this many cells of k of the last Mesh_3 build moves that
#: mesh's vertices onto the new isosurface instead of meshing again.
PROJECT_CELLS = 0.5


def marching_cubes_surface(field: np.ndarray, grid: Grid) -> trimesh.Trimesh:
    """Closed, outward-oriented surface of ``{field > 0}``.

    The field must be negative on the grid's outer layer so that the surface
    closes; exact zeros are nudged so that no degenerate triangles appear.
    """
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


def facet_size_cells(resolution: int) -> float:
    """Mesh_3's facet size bound in cells: one cell per 100 of r.

    The distance bound (0.2 cell) keeps the facets on the isosurface at every
    r; the size bound only caps the triangle count, which then stays about that
    of r = 100 instead of growing as r² (docs/ISOSURFACE.md measures the choice).
    """
    return FACET_SIZE_CELLS * max(1.0, resolution / 100.0)


def closed_manifold(mesh: trimesh.Trimesh) -> bool:
    """Every edge in two faces, no two vertices at one point, and manifold3d accepts it.

    CGAL writes a non-manifold Mesh_3 complex out by splitting its
    non-manifold vertices and edges into coincident copies: those are what
    the second test finds.
    """

    if len(mesh.faces) == 0 or not np.all(edge_use_counts(mesh.faces) == 2):
        return False
    if has_coincident_vertices(mesh.vertices):
        return False
    try:
        to_manifold(mesh)
    except InvalidOutputError:  # manifold3d refuses: not a 2-manifold
        return False
    return True


class BlockField(NamedTuple):
    """A block-stored field as the native block view takes it.

    ``slot`` (lattice shape) int32: row of ``values`` per block, -1 for a
    constant block; ``constant`` (lattice shape) float32; ``values`` (n, NODES, NODES, NODES) float32.
    """

    slot: np.ndarray
    constant: np.ndarray
    values: np.ndarray


def block_field(lattice: BlockLattice, blocks: np.ndarray, g: np.ndarray, constant: np.ndarray) -> BlockField:
    """The field with node values ``g`` on ``blocks`` and ``constant`` per block elsewhere."""
    slot = np.full(lattice.n_blocks, -1, dtype=np.int32)
    slot[blocks] = np.arange(len(blocks), dtype=np.int32)
    return BlockField(slot.reshape(lattice.shape), constant.reshape(lattice.shape),
                      g.reshape(len(blocks), NODES, NODES, NODES))


class BandIsosurface:
    """Closed cavity surfaces of a block-stored field, by Mesh_3 or by projecting the last one.

    Parameters
    ----------
    lattice : BlockLattice
    resolution : int
        The paper's r (sets the facet size bound).
    field : callable
        ``field(k, exact)`` -> (active blocks, node values, constant per block)
        of the cavity field (positive in the cavity) for wall offset k.
    keep_parts : callable
        Cavity mesh -> the parts of it to keep (those through the mouth).
    """

    def __init__(self, lattice: BlockLattice, resolution: int, field: Callable, keep_parts: Callable):
        self.lattice, self.grid, self.h = lattice, lattice.grid, lattice.h
        self.resolution = int(resolution)
        self._field, self._keep_parts = field, keep_parts
        self._last: tuple[float, trimesh.Trimesh, BlockField] | None = None
        #: Cavity meshes made by Mesh_3, and by moving the last one's vertices.
        self.meshings = 0
        self.projections = 0
        #: Mesh_3 runs redone with its manifold() criterion (the first output was not a 2-manifold).
        self.manifold_reruns = 0

    def cavity(self, k: float) -> trimesh.Trimesh:
        """The closed cavity surface for wall offset k (projected when the last Mesh_3 k is near)."""
        if self._last is not None and abs(k - self._last[0]) <= PROJECT_CELLS * self.h:
            moved = self.project(k)
            if moved is not None:
                return moved
        blocks, g, constant = self._field(k, True)
        cavity = self.mesh(blocks, g, constant)
        self._last = (k, cavity, block_field(self.lattice, blocks, g, constant))
        self.meshings += 1
        return cavity

    def _sample(self, field: BlockField, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return load_native().sample_blocks(*field, np.asarray(self.grid.origin), self.h,
                                      np.ascontiguousarray(points, dtype=np.float64), default_threads())

    def project(self, k: float) -> trimesh.Trimesh | None:
        """The last Mesh_3 cavity with its vertices moved onto the isosurface of wall offset k.

        For a small change of k the surface moves but its triangulation need
        not change: two secant steps along each vertex normal, with the field
        at k taken as the exact field of the last build plus the change of the
        k-parametric field between the two offsets. None when the moved
        surface would cross itself.
        """
        k1, cavity, exact1 = self._last
        model1 = block_field(self.lattice, *self._field(k1, False))
        model2 = block_field(self.lattice, *self._field(k, False))
        p = np.asarray(cavity.vertices, dtype=np.float64).copy()
        # No vertex needs to move much farther than the offset changed.
        limit = max(2.0 * abs(k - k1), 0.05 * self.h)
        # Along the mesh's vertex normals (smooth across the sharp edges of the
        # cavity, where the field's gradient jumps), a secant step per pass.
        normal = np.asarray(cavity.vertex_normals, dtype=np.float64)
        offset = np.zeros(len(p))
        for _ in range(2):
            q = p + offset[:, None] * normal
            g1, grad = self._sample(exact1, q)
            value = g1 + self._sample(model2, q)[0] - self._sample(model1, q)[0]
            slope = (grad * normal).sum(axis=1)  # the field grows inward: slope < 0
            step = np.where(slope < -0.2, -value / np.minimum(slope, -0.2), 0.0)
            offset = np.clip(offset + step, -limit, limit)
        p = p + offset[:, None] * normal
        moved = trimesh.Trimesh(p, cavity.faces, process=False)
        # Where the field has kinks (constraint edges, the mouth) the moved
        # triangles could cross: then mesh again rather than return a bad mesh.
        if len(load_native().self_intersections(p, np.asarray(cavity.faces, dtype=np.int64), 1)):
            return None
        self.projections += 1
        return moved

    def mesh(self, blocks: np.ndarray, g: np.ndarray, constant: np.ndarray) -> trimesh.Trimesh:
        """Closed cavity surface of {g > 0} by CGAL Mesh_3, its parts that reach the mouth only."""
        lat, h = self.lattice, self.h
        pos = np.union1d(blocks, np.flatnonzero(constant > 0))
        corners = lat.corners(pos)
        lo = self.grid.node_points(corners.min(axis=0) - 1)
        hi = self.grid.node_points(corners.max(axis=0) + BLOCK + 1)
        centre = 0.5 * (lo + hi)
        radius = 0.5 * float(np.linalg.norm(hi - lo)) + h
        field = block_field(lat, blocks, g, constant)
        args = (np.asarray(self.grid.origin), h, centre, radius, facet_size_cells(self.resolution) * h,
                FACET_DISTANCE_CELLS * h, FACET_ANGLE_DEG, 1e-6)
        # Mesh_3's manifold() criterion costs ~40 % of its time and, on every
        # generated vessel, changes nothing: mesh without it, and again with it
        # only when the result is not a closed 2-manifold.
        v, f = load_native().isosurface_blocks(*field, *args, False)
        cavity = trimesh.Trimesh(v, f, process=False)
        if not closed_manifold(cavity):
            self.manifold_reruns += 1
            v, f = load_native().isosurface_blocks(*field, *args, True)
            cavity = trimesh.Trimesh(v, f, process=False)
        return self._keep_parts(cavity)
