"""Boundary loops of open meshes and their closing caps.

The shell S is open at the mouth; the exterior E has extra holes where solid
parts were cut away. Both need their loops found, matched and capped.
"""

from __future__ import annotations

import numpy as np
import trimesh

from .errors import BadInputError


def face_edges(faces: np.ndarray, n_vertices: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The faces' directed edges (3F, 2) and one integer per undirected edge (3F,).

    The integers sort like the sorted vertex pairs; unique on them is several
    times faster than row-wise unique on the pairs. They are comparable between
    two face sets only when both pass the same ``n_vertices`` (default: one more
    than the largest index used).
    """
    faces = np.asarray(faces, dtype=np.int64)
    edges = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    key = np.sort(edges, axis=1)
    n = n_vertices if n_vertices is not None else (int(faces.max()) + 1 if len(faces) else 1)
    return edges, key[:, 0] * n + key[:, 1]


def boundary_edges(faces: np.ndarray) -> np.ndarray:
    """Directed edges (m, 2) used by exactly one face, in the faces' orientation."""
    edges, ids = face_edges(faces)
    _, inverse, counts = np.unique(ids, return_inverse=True, return_counts=True)
    return edges[counts[inverse.ravel()] == 1]


def boundary_loops(mesh: trimesh.Trimesh) -> list[np.ndarray]:
    """Ordered vertex loops of the mesh boundary, following face orientation.

    Returns
    -------
    list of (n,) int arrays
        One array of vertex indices per loop, sorted by descending loop length.

    Raises
    ------
    BadInputError
        When a boundary vertex has more than one outgoing boundary edge
        (a pinched, non-manifold boundary).
    """
    edges = boundary_edges(mesh.faces)
    if len(edges) == 0:
        return []
    nxt: dict[int, int] = {}
    for a, b in edges.tolist():
        if a in nxt:
            raise BadInputError(
                f"mesh boundary is pinched at vertex {a} (two boundary loops touch); "
                "merge duplicate vertices or repair the mesh"
            )
        nxt[a] = b
    loops: list[np.ndarray] = []
    seen: set[int] = set()
    for start in sorted(nxt):
        if start in seen:
            continue
        loop = [start]
        seen.add(start)
        v = nxt[start]
        while v != start:
            if v in seen or v not in nxt:
                raise BadInputError("mesh boundary does not form closed loops")
            loop.append(v)
            seen.add(v)
            v = nxt[v]
        loops.append(np.asarray(loop, dtype=np.int64))
    loops.sort(key=lambda l: (-len(l), int(l.min())))
    return loops


def loop_length(vertices: np.ndarray, loop: np.ndarray) -> float:
    p = vertices[loop]
    return float(np.linalg.norm(p - np.roll(p, -1, axis=0), axis=1).sum())


def cap_loop(vertices: np.ndarray, loop: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Fan triangulation closing one boundary loop from its centroid.

    The loop follows the orientation of the faces around it, so the fan is built
    against it: the capped mesh is then consistently oriented. Good for the
    star-shaped, nearly planar loops of mouths and cut-away handles.

    Returns
    -------
    centroid : (3,) float
        The added vertex.
    tris : (n, 3) int
        Triangles, with index ``-1`` standing for the new centroid vertex.
    """
    p = vertices[loop]
    # Length-weighted centroid: robust to uneven vertex spacing along the loop.
    seg = np.linalg.norm(p - np.roll(p, -1, axis=0), axis=1)
    w = 0.5 * (seg + np.roll(seg, 1))
    centroid = (p * w[:, None]).sum(axis=0) / w.sum()
    a = loop
    b = np.roll(loop, -1)
    tris = np.stack([b, a, np.full_like(a, -1)], axis=1)
    return centroid, tris


def cgal_cap_loop(vertices: np.ndarray, loop: np.ndarray) -> np.ndarray:
    """Triangles (n, 3) of mesh vertex indices closing a loop, by CGAL's hole filling.

    ``PMP::triangulate_hole_polyline`` (Liepa's minimal-area triangulation, as
    in Zou et al.) handles non-planar, non-star-shaped loops that fans cannot;
    it adds no vertices, so the cap meets the loop exactly.
    """
    from ._native_loader import load_native

    local = load_native().triangulate_loop(np.ascontiguousarray(vertices[loop], dtype=np.float64))
    tris = loop[local]
    # The loop runs along the faces' boundary edges; the cap must use each edge
    # the other way round. Find a cap triangle holding a loop edge and orient by it.
    nxt = {int(a): int(b) for a, b in zip(loop, np.roll(loop, -1))}
    for t in tris:
        for a, b in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
            if nxt.get(int(a)) == int(b):
                return tris[:, ::-1].copy()
            if nxt.get(int(b)) == int(a):
                return tris
    raise BadInputError("CGAL hole filling returned a cap that does not follow its loop")


def _reuses_mesh_edge(tris: np.ndarray, loop: np.ndarray, mesh_edges: np.ndarray, n_vertices: int) -> bool:
    """Whether a cap uses, besides the loop's own edges, an edge the mesh already has."""
    loop_edges = np.sort(np.stack([loop, np.roll(loop, -1)], axis=1), axis=1)
    loop_keys = loop_edges[:, 0] * n_vertices + loop_edges[:, 1]
    chords = np.setdiff1d(face_edges(tris, n_vertices)[1], loop_keys)
    return bool(np.isin(chords, mesh_edges).any())


def capped(mesh: trimesh.Trimesh, loops: list[np.ndarray], method: str = "fan",
           cgal_caps: dict | None = None) -> tuple[trimesh.Trimesh, np.ndarray]:
    """The mesh with the given loops closed, by fans (``"fan"``) or CGAL (``"cgal"``).

    ``cgal_caps``: a dict kept by the caller to triangulate each loop of this
    mesh once across several calls (CGAL's hole triangulation is cubic in the
    loop's length); a loop's cap depends on the mesh and the loop only.

    Returns
    -------
    mesh : trimesh.Trimesh
        Original vertices and faces first, then one centroid and fan per loop.
    cap_face_loop : (n_cap_faces,) int
        For each added face, the index of the loop it closes.
    """
    verts = [np.asarray(mesh.vertices, dtype=np.float64)]
    faces = [np.asarray(mesh.faces, dtype=np.int64)]
    owner = []
    n = len(mesh.vertices)
    mesh_edges = None
    for li, loop in enumerate(loops):
        tris = None
        if method == "cgal":
            key = (id(mesh), np.asarray(loop, dtype=np.int64).tobytes())
            if cgal_caps is not None and key in cgal_caps:
                tris = cgal_caps[key]
            else:
                if mesh_edges is None:
                    mesh_edges = np.unique(face_edges(faces[0], len(verts[0]))[1])
                tris = cgal_cap_loop(verts[0], loop)
                # A cap triangle across the loop can reuse an edge the mesh already has
                # between two loop vertices (a chord of a ragged scan boundary): the capped
                # mesh would not be a 2-manifold. A fan from a new vertex cannot.
                if _reuses_mesh_edge(tris, loop, mesh_edges, len(verts[0])):
                    tris = None
                if cgal_caps is not None:
                    cgal_caps[key] = tris
        if tris is None:
            c, tris = cap_loop(verts[0], loop)
            tris = np.where(tris < 0, n, tris)
            verts.append(c[None, :])
            n += 1
        faces.append(tris)
        owner.append(np.full(len(tris), li))
    out = trimesh.Trimesh(np.concatenate(verts), np.concatenate(faces), process=False)
    return out, (np.concatenate(owner) if owner else np.zeros(0, dtype=np.int64))


def cap_faces_mesh(mesh: trimesh.Trimesh, loops: list[np.ndarray], method: str = "fan",
                   cgal_caps: dict | None = None) -> trimesh.Trimesh:
    """Only the cap triangles of ``capped`` (an open mesh, one disk per loop)."""
    full, owner = capped(mesh, loops, method, cgal_caps)
    n_orig = len(mesh.faces)
    caps = trimesh.Trimesh(full.vertices, full.faces[n_orig:], process=False)
    caps.remove_unreferenced_vertices()
    return caps


def match_loops(
    loops_e: list[np.ndarray], vertices_e: np.ndarray, loops_s: list[np.ndarray], vertices_s: np.ndarray, tol: float
) -> list[bool]:
    """Which loops of E are openings of S (same vertex positions within ``tol``)."""
    if not loops_s:
        return [False] * len(loops_e)
    from scipy.spatial import cKDTree

    s_pts = np.concatenate([vertices_s[l] for l in loops_s])
    tree = cKDTree(s_pts)
    result = []
    for loop in loops_e:
        d, _ = tree.query(vertices_e[loop])
        result.append(bool(np.mean(d <= tol) > 0.9))
    return result
