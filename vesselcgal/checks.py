"""Validity checks of a result mesh: closed, 2-manifold, one component, no self-intersections."""

from __future__ import annotations

import numpy as np
import trimesh

from .topology import face_edges


def edge_use_counts(faces: np.ndarray) -> np.ndarray:
    """How many faces use each undirected edge."""
    _, counts = np.unique(face_edges(faces)[1], return_counts=True)
    return counts


def has_coincident_vertices(vertices: np.ndarray) -> bool:
    """Whether two vertices sit at exactly the same point."""
    v = np.asarray(vertices)
    if len(v) < 2:
        return False
    order = np.lexsort(v.T[::-1])
    s = v[order]
    return bool(np.any(np.all(s[1:] == s[:-1], axis=1)))


def mesh_checks(mesh: trimesh.Trimesh, *, self_intersection_limit: int = 1000) -> dict:
    """The checks reported for every output mesh.

    Returns
    -------
    dict
        ``closed`` (every edge has two faces), ``manifold`` (manifold3d accepts
        it), ``self_intersecting_faces`` (pairs found by CGAL, capped at the
        limit), ``components`` (face-connected parts), ``volume_mm3``,
        ``faces``, ``vertices``, and ``valid`` (all of them good, volume > 0).
    """
    import manifold3d

    from ._native_loader import load_native
    from .volume import to_manifold

    faces = np.asarray(mesh.faces, dtype=np.int64)
    verts = np.asarray(mesh.vertices, dtype=np.float64)
    out: dict = {"faces": int(len(faces)), "vertices": int(len(verts))}
    if len(faces) == 0:
        out.update(closed=False, manifold=False, self_intersecting_faces=0, components=0, volume_mm3=0.0, valid=False)
        return out
    counts = edge_use_counts(faces)
    out["closed"] = bool(np.all(counts == 2))
    try:
        m = to_manifold(mesh)
        out["manifold"] = True
        out["volume_mm3"] = float(m.volume())
        out["manifold_status"] = manifold3d.Error.NoError.name
    except Exception as exc:  # manifold3d refuses: not a closed 2-manifold
        out["manifold"] = False
        out["volume_mm3"] = float(mesh.volume) if out["closed"] else 0.0
        out["manifold_status"] = str(exc)
    out["components"] = int(len(trimesh.graph.connected_components(mesh.face_adjacency, nodes=np.arange(len(faces)))))
    if out["manifold"]:
        pairs = load_native().self_intersections(verts, faces, self_intersection_limit)
        out["self_intersecting_faces"] = int(len(np.unique(pairs))) if len(pairs) else 0
    else:
        out["self_intersecting_faces"] = -1  # not testable on a non-manifold mesh
    out["valid"] = bool(
        out["closed"] and out["manifold"] and out["components"] == 1 and out["self_intersecting_faces"] == 0 and out["volume_mm3"] > 0
    )
    return out
