"""Field proxies: dense surfaces simplified within a tolerance far below a grid cell.

A scanner-density surface (a million triangles or more, each a fraction of a
cell) costs the fields its full density in every AABB tree and every query,
and the grid cannot see the difference. The fields (D_E, B_inner, the mouth)
therefore measure to a proxy of each capped surface: the same surface
simplified by manifold3d so that no point of it moves by ``tolerance`` or more
(its vertices are a subset of the original ones). The output keeps S exact:
the cavity is subtracted from the exact capped shell.

A surface is proxied only when it has more than :data:`PROXY_MIN_FACES`
faces and the proxy has at most half as many; lighter inputs are measured
exactly, as before.
"""

from __future__ import annotations

import numpy as np
import trimesh

#: Surfaces with fewer faces are measured exactly: a proxy would not pay for its simplification.
PROXY_MIN_FACES = 60_000
#: The proxy's tolerance in grid cells, far below what the grid resolves. manifold3d's bound is
#: approximate: on a 1.6 M-face hull the farthest original vertex lay 2.1 tolerances off the
#: proxy (99 % within one), so the proxy stays within about 0.01 cell.
PROXY_TOLERANCE_CELLS = 0.005
#: A proxy is used only if it has at most this fraction of the faces.
PROXY_MAX_FRACTION = 0.5


def simplified_groups(mesh: trimesh.Trimesh, groups: np.ndarray, tolerance: float):
    """A closed mesh simplified within ``tolerance``, each face with its group.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        Closed, oriented 2-manifold.
    groups : (F,) int
        A small label per face (e.g. surface / hole cap / opening cap). Faces of
        different groups are never merged: each proxy face lies on faces of its
        own group.
    tolerance : float
        No point of the surface moves by this much or more (mesh units).

    Returns
    -------
    (trimesh.Trimesh, (P,) int) or None
        The proxy and its faces' groups; None when manifold3d rejects the mesh.
    """
    import manifold3d

    verts = np.ascontiguousarray(mesh.vertices, dtype=np.float64)
    tris = np.ascontiguousarray(mesh.faces, dtype=np.uint64)
    # manifold3d keeps faces of different face ids apart (it treats each id as one
    # polygon of the solid) and reports the id of every output triangle.
    solid = manifold3d.Manifold(manifold3d.Mesh64(vert_properties=verts, tri_verts=tris,
                                                  face_id=np.ascontiguousarray(groups, dtype=np.uint64)))
    if solid.status() != manifold3d.Error.NoError:
        return None
    out = solid.simplify(float(tolerance)).to_mesh64()
    proxy = trimesh.Trimesh(np.array(out.vert_properties[:, :3], dtype=np.float64),
                            np.array(out.tri_verts, dtype=np.int64), process=False)
    return proxy, np.asarray(out.face_id, dtype=np.int64)


def closed_surface_proxy(mesh: trimesh.Trimesh, groups: np.ndarray, tolerance: float):
    """:func:`simplified_groups` of a closed surface where it pays, else None (measure the surface exactly).

    None for a surface of at most :data:`PROXY_MIN_FACES` faces, one manifold3d
    rejects, or one that keeps more than :data:`PROXY_MAX_FRACTION` of its faces.
    """
    if not worth_a_proxy(mesh):
        return None
    made = simplified_groups(mesh, groups, tolerance)
    return made if made is not None and _pays(len(made[0].faces), len(mesh.faces)) else None


def open_surface_proxy(mesh: trimesh.Trimesh, tolerance: float) -> trimesh.Trimesh | None:
    """The proxy of an open surface (I): its boundary loops capped by fans, simplified, the caps dropped.

    The caps only make the surface closed for manifold3d; they are a group of
    their own, so the proxy's faces lie on the surface and its boundary on the
    surface's boundary. Its orientation is the surface's. None, as for
    :func:`closed_surface_proxy`, where it would not pay, and when the capped
    surface is not a closed 2-manifold (then it is measured exactly).
    """
    from .errors import BadInputError
    from .topology import boundary_loops, capped

    if not worth_a_proxy(mesh):
        return None
    try:
        loops = boundary_loops(mesh)
    except BadInputError:
        return None
    closed, owner = capped(mesh, loops, "fan")
    groups = np.r_[np.zeros(len(mesh.faces), dtype=np.int64), np.full(len(owner), 2, dtype=np.int64)]
    made = simplified_groups(closed, groups, tolerance)
    if made is None:
        return None
    proxy, proxy_groups = made
    part = sub_mesh(proxy, proxy_groups == 0)
    part.remove_unreferenced_vertices()  # the extrusion takes its vertices as they are
    return part if _pays(len(part.faces), len(mesh.faces)) else None


def _pays(proxy_faces: int, exact_faces: int) -> bool:
    """Whether a proxy is simple enough to replace the surface (a rough scan hardly simplifies)."""
    return proxy_faces <= PROXY_MAX_FRACTION * exact_faces


def worth_a_proxy(mesh: trimesh.Trimesh) -> bool:
    """Whether ``mesh`` is dense enough for its proxy to pay (see :data:`PROXY_MIN_FACES`)."""
    return len(mesh.faces) > PROXY_MIN_FACES


def sub_mesh(mesh: trimesh.Trimesh, keep: np.ndarray) -> trimesh.Trimesh:
    """The faces ``keep`` (bool mask) of ``mesh``, its vertex array shared (unreferenced ones stay)."""
    return trimesh.Trimesh(mesh.vertices, np.asarray(mesh.faces)[keep], process=False)
