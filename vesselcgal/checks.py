"""Validity checks of a result mesh: closed, 2-manifold, one component, no self-intersections."""

from __future__ import annotations

import manifold3d
import numpy as np
import trimesh

from ._native_loader import load_native
from .crossings import crossing_faces
from .memo import cached_value, keep_on
from .surface import in_background, wait_for_background
from .topology import edge_topology, mesh_topology
from .volume import mesh_manifold

__all__ = ["crossing_faces", "edge_use_counts", "faces_to_test", "has_coincident_vertices", "mesh_checks",
           "self_intersecting_faces"]


def edge_use_counts(faces: np.ndarray) -> np.ndarray:
    """How many faces use each undirected edge (in the order of their sorted vertex pairs)."""
    return edge_topology(faces).counts


def has_coincident_vertices(vertices: np.ndarray) -> bool:
    """Whether two vertices sit at exactly the same point."""
    v = np.asarray(vertices)
    if len(v) < 2:
        return False
    order = np.lexsort(v.T[::-1])
    s = v[order]
    return bool(np.any(np.all(s[1:] == s[:-1], axis=1)))


def faces_to_test(mesh: trimesh.Trimesh, known_clean: trimesh.Trimesh | None) -> np.ndarray | None:
    """The ``tested`` mask for :func:`crossing_faces`: every face that is not a triangle of ``known_clean``.

    ``known_clean`` is a mesh already found free of crossings (None: test every face).
    """
    if known_clean is None:
        return None
    # (S, vertex is S's, face is S's), recorded by the corefinement (vesselcgal.stages.connect.corefine).
    provenance = cached_value(mesh, "shell_provenance")
    if provenance is not None and provenance[0] is known_clean:
        # S's triangles as the corefinement copied them: no search by coordinates.
        return ~provenance[2]

    # Kept on the mesh: when every triangle is one of known_clean's, its vertices are too
    # (vesselcgal.inputs.prepare_inputs then needs no search of E's vertices among S's).
    # Computed against another mesh (S before its repair) it is computed again.
    found = cached_value(mesh, "triangles_also_in")
    if found is None or found[0] is not known_clean:
        # (known_clean, whether each face is one of its triangles, which one or -1).
        matches = load_native().triangle_matches(
            np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.int64),
            np.asarray(known_clean.vertices, dtype=np.float64), np.asarray(known_clean.faces, dtype=np.int64))
        found = keep_on(mesh, "triangles_also_in", (known_clean, matches >= 0, matches))
    return ~found[1]


def self_intersecting_faces(vertices: np.ndarray, faces: np.ndarray, *, limit: int = 1000,
                            tested: np.ndarray | None = None) -> tuple[int, str | None]:
    """Number of faces in CGAL's self-intersecting pairs, for closed and open meshes alike.

    CGAL's test needs a polygon mesh: every edge used by at most two faces, in
    opposite directions.  Open boundaries are fine; inconsistently wound faces
    are re-wound on a copy first (an intersection does not depend on the
    orientation).

    Parameters
    ----------
    vertices : (V, 3) float
    faces : (F, 3) int
    limit : int
        Stop after this many intersecting pairs (0: all).
    tested : (F,) bool, optional
        Only pairs with a marked face are tested (see :func:`crossing_faces`).

    Returns
    -------
    count : int
        Faces taking part in an intersection (of at most ``limit`` pairs), or -1
        when the mesh cannot be tested.
    reason : str or None
        Why it could not be tested (None when it was).
    """
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    try:
        crossing = crossing_faces(v, f, limit=limit, tested=tested)
    except ValueError:
        over_used = int(np.sum(edge_use_counts(f) > 2))
        if over_used:
            return -1, f"not tested: {over_used} edges are shared by more than two faces (not a 2-manifold surface)"
        rewound = trimesh.Trimesh(v, f, process=False)
        trimesh.repair.fix_winding(rewound)
        try:
            crossing = crossing_faces(v, rewound.faces, limit=limit, tested=tested)
        except ValueError as exc:
            return -1, f"not tested: CGAL cannot build a surface from this mesh ({exc})"
    return int(len(crossing)), None


def mesh_checks(mesh: trimesh.Trimesh, *, self_intersection_limit: int = 1000,
                known_clean: trimesh.Trimesh | None = None) -> dict:
    """The checks reported for every output mesh.

    ``known_clean``: a mesh already found free of crossings (the tested S);
    pairs of two of its triangles in ``mesh`` are not tested again.

    Returns
    -------
    dict
        ``closed`` (every edge has two faces), ``open_edges`` (edges with one
        face), ``manifold`` (manifold3d accepts it as a closed 2-manifold),
        ``self_intersecting_faces`` (faces in the pairs found by CGAL, capped
        at the limit; tested on open meshes too, -1 only when the mesh cannot be
        tested, with the reason in ``self_intersections_not_tested``),
        ``components`` (face-connected parts), ``volume_mm3``, ``faces``,
        ``vertices``, and ``valid`` (all of them good, volume > 0).
    """

    faces = np.asarray(mesh.faces, dtype=np.int64)
    verts = np.asarray(mesh.vertices, dtype=np.float64)
    out: dict = {"faces": int(len(faces)), "vertices": int(len(verts))}
    if len(faces) == 0:
        out.update(closed=False, open_edges=0, manifold=False, self_intersecting_faces=0, components=0, volume_mm3=0.0,
                   valid=False)
        return out

    # The exact crossing test (native, off the GIL) runs on a second thread while manifold3d
    # converts the mesh (the two took 0.25 s and 1.2 s one after the other at 2 M faces).
    # Only arrays cross to the thread (trimesh's caches are not for two threads at once).
    tested = faces_to_test(mesh, known_clean)
    crossing_test = in_background(lambda: self_intersecting_faces(verts, faces, limit=self_intersection_limit,
                                                                  tested=tested))
    try:
        topo = mesh_topology(mesh)
    except BaseException:
        wait_for_background(crossing_test)  # no native work outlives the error
        raise
    counts = topo.counts
    out["closed"] = bool(np.all(counts == 2))
    out["open_edges"] = int(np.sum(counts == 1))
    try:
        m = mesh_manifold(mesh)
        out["manifold"] = True
        out["volume_mm3"] = float(m.volume())
        out["manifold_status"] = manifold3d.Error.NoError.name
    except Exception as exc:  # manifold3d refuses: not a closed 2-manifold
        out["manifold"] = False
        out["volume_mm3"] = float(mesh.volume) if out["closed"] else 0.0
        out["manifold_status"] = str(exc)
    out["components"] = topo.face_components[0]
    out["self_intersecting_faces"], reason = crossing_test.result()
    if reason:
        out["self_intersections_not_tested"] = reason
    out["valid"] = bool(
        out["closed"] and out["manifold"] and out["components"] == 1 and out["self_intersecting_faces"] == 0 and out["volume_mm3"] > 0
    )
    return out
