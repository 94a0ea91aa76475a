"""Volume and validity of closed meshes through manifold3d.

manifold3d never raises on bad input: ``Manifold(mesh)`` comes back empty with a
``status()`` saying why, so every conversion here checks that status.
"""

from __future__ import annotations

import manifold3d
import numpy as np
import trimesh

from ._native_loader import default_threads, load_native
from .errors import InvalidOutputError
from .memo import cached_on


def to_manifold(mesh: trimesh.Trimesh, *, what: str = "mesh"):
    """Convert a closed triangle mesh to a ``manifold3d.Manifold``.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        Closed, oriented triangle mesh (vertices (V, 3) float64, faces (F, 3) int).
    what : str
        Name of the mesh, used in the error message.

    Raises
    ------
    InvalidOutputError
        When manifold3d rejects the mesh (not manifold, non-finite vertices, ...).
    """

    verts = np.ascontiguousarray(mesh.vertices, dtype=np.float64)
    tris = np.ascontiguousarray(mesh.faces, dtype=np.uint64)
    m = manifold3d.Manifold(manifold3d.Mesh64(vert_properties=verts, tri_verts=tris))
    status = m.status()
    if status != manifold3d.Error.NoError:
        raise InvalidOutputError(f"{what} is not a closed 2-manifold (manifold3d: {status.name})")
    return m


def mesh_manifold(mesh: trimesh.Trimesh, *, what: str = "mesh"):
    """:func:`to_manifold`, once per state of the mesh.

    The Manifold is kept in the mesh's cache (see
    :func:`vesselcgal.memo.cached_on`): the output mesh is converted once
    for its component count, its checks and its capacity. A rejection is not
    kept; it raises again.
    """

    return cached_on(mesh, "manifold", lambda: to_manifold(mesh, what=what))


def from_manifold(m) -> trimesh.Trimesh:
    """Convert a ``manifold3d.Manifold`` back to a trimesh (float64 vertices)."""
    mesh = m.to_mesh64()
    verts = np.array(mesh.vert_properties[:, :3], dtype=np.float64)
    tris = np.array(mesh.tri_verts, dtype=np.int64)
    return trimesh.Trimesh(verts, tris, process=False)


def manifold_volume(mesh: trimesh.Trimesh, *, what: str = "mesh") -> float:
    """Enclosed volume of a closed mesh in the mesh's units cubed."""
    return float(to_manifold(mesh, what=what).volume())


def signed_volume(mesh: trimesh.Trimesh) -> float:
    """Signed enclosed volume by the divergence theorem (negative when inside out).

    ``trimesh.Trimesh.volume`` also computes a centre of mass, dividing by the
    volume, and warns when a degenerate closed mesh encloses none; this does not.
    """
    return signed_volume_of(mesh.vertices, mesh.faces)


def signed_volume_of(vertices: np.ndarray, faces: np.ndarray) -> float:
    """:func:`signed_volume` of arrays: (V, 3) float vertices, (F, 3) int faces.

    Summed natively in face order, relative to the vertices' mean (no
    cancellation far from the origin) with a compensated sum: no (F, 3, 3)
    temporary, which on a dense scan is most of the cost.
    """

    f = np.asarray(faces, dtype=np.int64)
    if len(f) == 0:
        return 0.0
    return float(load_native().signed_volume(np.asarray(vertices, dtype=np.float64), f))


def face_areas(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(F,) triangle areas, equal to ``trimesh.Trimesh.area_faces`` bit for bit.

    Native, on every thread: the same edge vectors (v1 - v0, v2 - v1), cross
    product and sum of squares in numpy's order, without the (F, 3, 3)
    triangle array and its (F, 2, 3) differences (0.3 s of a 1.9 M-face
    output's report in numpy).
    """

    f = np.asarray(faces, dtype=np.int64)
    if len(f) == 0:
        return np.zeros(0)
    return load_native().face_areas(np.asarray(vertices, dtype=np.float64), f, default_threads())
