"""User-level preparation of scans: turning a complete scan into the method's inputs.

A complete (closed) scan of a vessel, e.g. from CT or a scan of a broken-open
pot, becomes a test case for the reconstruction by cutting its interior away
except a band below the rim: what an optical scanner sees of a narrow vessel.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import breadth_first_order, minimum_spanning_tree
from scipy.spatial import cKDTree

from . import capacity
from .checks import crossing_faces
from .errors import BadInputError
from .io import drop_stray_pieces
from .surface import exact_distance
from .topology import boundary_edges, boundary_loops, capped, edge_topology, loop_length, mesh_part
from .volume import to_manifold


@dataclass(frozen=True)
class ScanSplit:
    """S, I and the removed true cavity surface of a closed scan."""

    shell: trimesh.Trimesh
    inner: trimesh.Trimesh | None
    cavity_surface: trimesh.Trimesh
    fill_height_mm: float


def _largest_component(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    labels = trimesh.graph.connected_component_labels(mesh.face_adjacency, node_count=len(mesh.faces))
    if labels.max() == 0:
        return mesh
    keep = np.argmax(np.bincount(labels))
    out = mesh.submesh([np.nonzero(labels == keep)[0]], append=True)
    out.remove_unreferenced_vertices()
    return out


def cut_interior(closed: trimesh.Trimesh, *, band_mm: float = 15.0) -> ScanSplit:
    """Split a closed vessel mesh into shell S and a known inner band I.

    The cavity faces are those lying on the liquid that the vessel holds when
    brim-full (exact, via the capacity booleans). S keeps everything else (the
    outside, handles, rim); I keeps the cavity faces within ``band_mm`` below
    the fill plane, normals into the cavity.

    Raises
    ------
    BadInputError
        When the mesh is not closed or holds no liquid.
    """

    if band_mm < 0:
        raise BadInputError(f"band_mm must be >= 0, got {band_mm}")
    mesh = closed.copy()
    mesh.merge_vertices()
    if not mesh.is_watertight:
        raise BadInputError("cut_interior needs a closed (watertight) scan")
    fill = capacity.spill_height(mesh)
    liquid = capacity.liquid_below(mesh, fill)
    liquid_mesh = liquid.to_mesh()
    lv = np.array(liquid_mesh.vert_properties[:, :3], dtype=np.float64)
    lf = np.array(liquid_mesh.tri_verts, dtype=np.int64)
    if len(lf) == 0:
        raise BadInputError("the scan holds no liquid: no cavity to cut away")
    # Faces touching the liquid body: sample their corners and centroid.
    tol = 1e-4 * float(np.linalg.norm(mesh.extents))
    tri = mesh.triangles
    probes = np.concatenate([tri.mean(axis=1), tri.reshape(-1, 3)])
    d = exact_distance(lv, lf, probes)
    n = len(tri)
    on_liquid = (d[:n] <= tol) & np.all(d[n:].reshape(n, 3) <= tol, axis=1)
    on_liquid &= tri[:, :, 2].max(axis=1) <= fill + tol
    shell = _largest_component(mesh.submesh([np.nonzero(~on_liquid)[0]], append=True))
    cavity = mesh.submesh([np.nonzero(on_liquid)[0]], append=True)
    inner = None
    if band_mm > 0:
        band = on_liquid & (tri[:, :, 2].min(axis=1) >= fill - band_mm)
        if band.any():
            inner = mesh.submesh([np.nonzero(band)[0]], append=True)
    return ScanSplit(shell, inner, cavity, float(fill))


@dataclass(frozen=True)
class OpenScanSplit:
    """S and I prepared from an optical scan that is open at the mouth and elsewhere."""

    shell: trimesh.Trimesh
    inner: trimesh.Trimesh | None
    notes: tuple


def _pinched_vertices(mesh: trimesh.Trimesh) -> np.ndarray:

    edges = boundary_edges(mesh.faces)
    counts = np.bincount(edges[:, 0], minlength=len(mesh.vertices))
    return np.nonzero(counts > 1)[0]


def pass_heights(vertices: np.ndarray, faces: np.ndarray, source: int) -> np.ndarray:
    """For each vertex, the lowest height a path along the surface from ``source`` must climb to reach it.

    Water poured on a vertex whose pass height is above its own height stays
    there: seen from the vessel's lowest point, those vertices lie in a
    depression, and the deepest depression of a scan is its cavity. The path
    that climbs least runs along the minimum spanning tree of the edges
    weighted by their higher end.

    Parameters
    ----------
    vertices : (V, 3) float
    faces : (F, 3) int
        One connected surface.
    source : int
        The vertex the paths start from.

    Returns
    -------
    (V,) float
        At least each vertex's own z; +inf for a vertex ``source`` does not reach.
    """

    z = np.asarray(vertices, dtype=np.float64)[:, 2]
    f = np.asarray(faces, dtype=np.int64)
    n = len(z)
    # The undirected edges, sorted by (lower, higher) vertex: the native edge sort's unique keys.
    edges = np.stack(np.divmod(edge_topology(f, n).unique_keys, n), axis=1)
    # Weights must be positive: csgraph reads a zero as no edge.
    weight = np.maximum(z[edges[:, 0]], z[edges[:, 1]]) - z.min() + 1.0
    tree = minimum_spanning_tree(coo_matrix((weight, (edges[:, 0], edges[:, 1])), shape=(n, n)).tocsr())
    order, parent = breadth_first_order(tree, int(source), directed=False, return_predecessors=True)
    # The highest point of each vertex's path to the source along the tree, by pointer jumping: each
    # round doubles the stretch of path whose highest point ``top`` holds (log2 of the tree's depth rounds).
    reached = np.zeros(n, dtype=bool)
    reached[order] = True
    up = np.where(reached & (parent >= 0), parent, source).astype(np.int64)
    up[source] = source
    top = z.copy()
    while True:
        top = np.maximum(top, top[up])
        nxt = up[up]
        if np.array_equal(nxt, up):
            break
        up = nxt
    top = np.maximum(top, z[source])
    top[~reached] = np.inf
    return top


@dataclass(frozen=True)
class _RimSplit:
    """The scanned inside of an open scan, found by :func:`_split_at_rim`."""

    inner_faces: np.ndarray  # (F,) bool over the scan's faces
    spill_mm: float  # the rim's lowest point: where a path from the outside climbs over into the cavity
    depth_mm: float  # the cavity's depth below it


def _split_at_rim(mesh: trimesh.Trimesh, loops: list[np.ndarray], large: np.ndarray) -> _RimSplit | None:
    """The faces of a scan's inner wall: those inside the cavity, below the rim (None: no inside was scanned).

    A path along the surface from the vessel's lowest point (its underside,
    always outside) reaches the outer wall climbing no higher than each point,
    but the inner wall only over the rim. The inside is the deepest depression
    of the pass heights (:func:`pass_heights`), accepted when it holds a large
    boundary loop (the lower edge of the scanned inner wall) or is deeper than
    a tenth of the scan's height; puddles (a handle's crook, a groove) are not.
    """
    v = np.asarray(mesh.vertices, dtype=np.float64)
    f = np.asarray(mesh.faces, dtype=np.int64)
    z = v[:, 2]
    climb = pass_heights(v, f, int(np.argmin(z)))
    depth = climb - z
    # A vertex barely below its pass (rounding, a flat rim top) stays outside.
    tol = 1e-6 * float(np.ptp(v, axis=0).max())
    wet = np.all(depth[f] > tol, axis=1)
    if not wet.any():
        return None
    adjacency = mesh.face_adjacency
    joined = wet[adjacency[:, 0]] & wet[adjacency[:, 1]]
    labels = trimesh.graph.connected_component_labels(adjacency[joined], node_count=len(f))
    # The depression that holds the most water (area times depth) is the cavity.
    held = np.bincount(labels[wet], weights=(mesh.area_faces * depth[f].min(axis=1))[wet], minlength=labels.max() + 1)
    cavity = wet & (labels == int(np.argmax(held)))
    cavity_vertices = np.zeros(len(v), dtype=bool)
    cavity_vertices[f[cavity].ravel()] = True
    deepest = float(depth[cavity_vertices].max())
    holds_an_edge = any(cavity_vertices[loops[i]].mean() > 0.5 for i in large)
    if not (holds_an_edge or deepest >= 0.1 * float(np.ptp(z))):
        return None
    spill = float(climb[cavity_vertices].max())
    return _RimSplit(cavity, spill, deepest)


def _outside_and_inside(mesh: trimesh.Trimesh, inner_faces: np.ndarray, notes: list[str]) -> np.ndarray:
    """``inner_faces`` grown until the rest (the outside S) is one piece with simple boundary loops."""

    inner = inner_faces.copy()
    f = np.asarray(mesh.faces, dtype=np.int64)
    moved = 0
    for _ in range(20):
        outside, used = mesh_part(mesh, ~inner)
        # Islands of the outside within the cavity (a bump on the inner wall as high as the rim) belong to I.
        lab = trimesh.graph.connected_component_labels(outside.face_adjacency, node_count=len(outside.faces))
        out_faces = np.nonzero(~inner)[0]
        if lab.max() > 0:
            keep = np.argmax(np.bincount(lab, weights=outside.area_faces))
            inner[out_faces[lab != keep]] = True
            moved += int((lab != keep).sum())
            continue
        pinched = _pinched_vertices(outside)
        if len(pinched) == 0:
            break
        # Where S would touch itself at a vertex along the rim, its faces there go to I.
        global_ids = np.nonzero(used)[0][pinched]
        touch = np.isin(f, global_ids).any(axis=1) & ~inner
        inner |= touch
        moved += int(touch.sum())
    else:
        raise BadInputError("the outside of the scan stays pinched along the rim after repeated repair")
    if moved:
        notes.append(f"moved {moved} faces along the rim from S to I so that S is one piece with simple boundaries")
    return inner


def prepare_open_scan(scan: trimesh.Trimesh, *, min_mouth_fraction: float = 0.2) -> OpenScanSplit:
    """Turn a raw optical scan of a vessel into S (open only at the mouth) and I.

    The steps a user would take by hand, made explicit:

    1. keep the largest connected piece (drop stray scan fragments);
    2. drop the triangles around pinched boundary vertices (two holes touching
       at a vertex) until every boundary is a simple loop;
    3. split the outside from the scanned inside: a path along the surface
       from the vessel's lowest point reaches the inner wall only by climbing
       over the rim (:func:`pass_heights`); the inner wall below the rim's
       lowest point (the level of the liquid when brim-full) is I, the rest
       is S (the outside, the rim top and any inner wall above that level);
       S's boundary along I is the mouth;
    4. a scan without a scanned inside (no such depression, e.g. only the
       outside, cut at the rim): the mouth is the highest boundary loop among
       the large ones (at least ``min_mouth_fraction`` of the longest loop's
       length), and I the faces connected to it whose normal ray hits the
       vessel again (they face the cavity);
    5. every other loop of S (small holes, an open base) is closed by CGAL
       hole filling and becomes wall.

    Raises
    ------
    BadInputError
        When no usable shell remains.
    """

    notes: list[str] = []
    mesh = scan.copy()
    mesh.merge_vertices()
    labels = trimesh.graph.connected_component_labels(mesh.face_adjacency, node_count=len(mesh.faces))
    if labels.max() > 0:
        mesh = _largest_component(mesh)
        notes.append(f"kept the largest of {labels.max() + 1} pieces")
    for _ in range(20):
        pinched = _pinched_vertices(mesh)
        if len(pinched) == 0:
            break
        drop = np.isin(mesh.faces, pinched).any(axis=1)
        mesh = mesh.submesh([np.nonzero(~drop)[0]], append=True)
        mesh = _largest_component(mesh)
        notes.append(f"dropped {int(drop.sum())} triangles around {len(pinched)} pinched boundary vertices")
    else:
        raise BadInputError("scan boundary stays pinched after repeated repair")
    loops = boundary_loops(mesh)
    if not loops:
        raise BadInputError("scan is closed: use cut_interior for complete scans")
    lengths = np.array([loop_length(mesh.vertices, l) for l in loops])
    large = np.nonzero(lengths >= min_mouth_fraction * lengths.max())[0]
    rim = _split_at_rim(mesh, loops, large)
    if rim is None:
        return _split_at_highest_loop(mesh, loops, large, notes)
    inner_faces = _outside_and_inside(mesh, rim.inner_faces, notes)
    outside, in_outside = mesh_part(mesh, ~inner_faces)
    inner, in_inner = mesh_part(mesh, inner_faces)
    notes.append(
        f"split at the rim (its lowest point z = {rim.spill_mm:.1f} mm): I is the scanned inner wall below it, "
        f"{int(inner_faces.sum())} faces reaching {rim.depth_mm:.0f} mm down; S the other {len(outside.faces)}"
    )
    # The mouth is S's boundary along I; every other loop of S is a hole or an open base.
    s_loops = boundary_loops(outside)
    inner_vertex = in_inner[in_outside]  # S's vertices that I's faces use too
    along_inner = [float(inner_vertex[l].mean()) for l in s_loops]
    if max(along_inner) < 0.5:
        raise BadInputError("the scan's outside and inside meet at no loop: cannot tell its mouth")
    mouth = int(np.argmax([loop_length(outside.vertices, l) if a >= 0.5 else -1.0 for l, a in zip(s_loops, along_inner)]))
    return OpenScanSplit(_closed_but_mouth(outside, s_loops, mouth, notes)[1], inner, tuple(notes))


#: Most rounds of dropping the faces that the hole fills cross (a curled or frayed edge).
MAX_FILL_ROUNDS = 6


@dataclass(frozen=True)
class FilledShell:
    """S made from an open scan's outside: its holes closed, the mouths kept (:func:`closed_but_mouths`)."""

    mesh: trimesh.Trimesh  # the outside's faces that stay, in their order: shell's first faces
    shell: trimesh.Trimesh  # S
    index: np.ndarray  # each of mesh's faces, as the caller's index numbered the outside's
    holes_closed: int
    dropped: int  # faces dropped because a fill crossed them, with what they cut off
    rounds: int
    removed_points: np.ndarray  # the vertices of the dropped faces
    mouths: list  # mesh's loops that are mouths


def closed_but_mouths(mesh: trimesh.Trimesh, loops: list[np.ndarray], mouth_ids: list[int],
                      index: np.ndarray | None = None) -> FilledShell:
    """``mesh`` with every loop but the mouths closed by CGAL hole filling.

    A scan's edge that curls back (an open base scanned a little round its
    bottom edge) gets a fill that cuts through the faces next to it; the
    reconstruction's repair of those crossings removes the surface around
    them, by tens of millimetres at a wide base (plasticVase: 42 mm). Instead
    the scan's faces that a fill crosses are dropped (never at the mouth),
    with the pieces they cut off, and the holes filled again, until no fill
    crosses the scan (at most :data:`MAX_FILL_ROUNDS` times): the curl goes,
    the wall above it stays. ``index`` (default: 0, 1, ...) numbers the
    faces; the result says which stay.
    """

    index = np.arange(len(mesh.faces)) if index is None else np.asarray(index)
    at_mouth = np.zeros(len(mesh.vertices), dtype=bool)
    for i in mouth_ids:
        at_mouth[loops[i]] = True
    dropped, rounds, closed, removed = 0, 0, 0, []
    while True:
        others = [l for l in loops if at_mouth[l].mean() < 0.5]
        if not others:
            shell = mesh
            break
        shell, _ = capped(mesh, others, "cgal")
        closed = len(others)
        n = len(mesh.faces)
        try:
            crossing = crossing_faces(shell.vertices, shell.faces, tested=np.arange(len(shell.faces)) >= n)
        except ValueError:
            crossing = np.zeros(0, dtype=np.int64)  # left to the reconstruction's test and repair
        if not (crossing >= n).any() or rounds == MAX_FILL_ROUNDS:
            break
        # The faces a fill crosses are the curled edge: they go, and what they cut off with them.
        drop = np.zeros(n, dtype=bool)
        drop[crossing[crossing < n]] = True
        drop &= ~at_mouth[mesh.faces].any(axis=1)
        for _ in range(20):  # the new edge as simple loops, as in prepare_open_scan
            if not drop.any():
                break
            removed.append(np.asarray(mesh.vertices)[np.unique(mesh.faces[drop])])
            mesh, used = mesh_part(mesh, ~drop)
            index, at_mouth = index[~drop], at_mouth[used]
            dropped += int(drop.sum())
            labels = trimesh.graph.connected_component_labels(mesh.face_adjacency, node_count=len(mesh.faces))
            drop = labels != np.argmax(np.bincount(labels))
            if not drop.any():
                drop = np.isin(mesh.faces, _pinched_vertices(mesh)).any(axis=1)
        rounds += 1
        loops = boundary_loops(mesh)
    points = np.concatenate(removed) if removed else np.zeros((0, 3))
    mouths = [l for l in loops if at_mouth[l].mean() >= 0.5]
    return FilledShell(mesh, shell, index, closed, dropped, rounds, points, mouths)


def fill_notes(filled: FilledShell, notes: list[str]) -> None:
    """What :func:`closed_but_mouths` did, in words, appended to ``notes``."""
    if filled.dropped:
        shift = float(exact_distance(np.asarray(filled.shell.vertices, dtype=np.float64),
                                     np.asarray(filled.shell.faces, dtype=np.int64), filled.removed_points).max())
        notes.append(f"dropped {filled.dropped} faces that the fill of a hole crossed, and what they cut off (a "
                     f"curled edge, e.g. an open base scanned round its bottom edge; {filled.rounds} rounds; the "
                     f"dropped points lay up to {shift:.3g} mm from the filled shell)")
    if filled.holes_closed:
        notes.append(f"closed {filled.holes_closed} holes (open base, scan gaps) by CGAL hole filling")


def _closed_but_mouth(mesh: trimesh.Trimesh, loops: list[np.ndarray], mouth: int,
                      notes: list[str]) -> tuple[trimesh.Trimesh, trimesh.Trimesh]:
    """``mesh`` with every loop but the mouth closed (:func:`closed_but_mouths`): ``(mesh, shell)``, the
    mesh that was filled (the scan's faces, first in ``shell``) and S, stray pieces dropped."""

    filled = closed_but_mouths(mesh, loops, [mouth])
    fill_notes(filled, notes)
    for loop in filled.mouths:
        z = np.asarray(filled.mesh.vertices)[loop][:, 2]
        notes.append(f"the mouth: S's boundary at z {z.min():.1f}–{z.max():.1f} mm")
    return filled.mesh, drop_stray_pieces(filled.shell, what="prepared shell", cleaning=notes)


def _split_at_highest_loop(mesh: trimesh.Trimesh, loops: list[np.ndarray], large: np.ndarray,
                           notes: list[str]) -> OpenScanSplit:
    """S and I of a scan with no scanned inside below the rim: the highest large loop is the mouth."""

    mouth = int(large[np.argmax([mesh.vertices[loops[i]][:, 2].mean() for i in large])])
    mouth_pts = mesh.vertices[loops[mouth]]
    mesh, shell = _closed_but_mouth(mesh, loops, mouth, notes)
    hull = capped(shell, boundary_loops(shell), "cgal")[0]
    solid = to_manifold(hull, what="prepared shell with its mouth capped")
    # Faces that look at the vessel again along their normal face the cavity.
    n_orig = len(mesh.faces)
    centres = shell.triangles_center[:n_orig]
    normals = shell.face_normals[:n_orig]
    reach = float(np.linalg.norm(shell.extents))
    start = centres + 1e-4 * reach * normals
    sees_vessel = np.array(
        [len(solid.ray_cast(tuple(s), tuple(s + reach * n))) > 0 for s, n in zip(start, normals)], dtype=bool
    )
    inner = None
    if sees_vessel.any():
        candidate = np.nonzero(sees_vessel)[0]
        sub = shell.submesh([candidate], append=False, only_watertight=False)[0]
        lab = trimesh.graph.connected_component_labels(sub.face_adjacency, node_count=len(sub.faces))

        near_mouth = cKDTree(mouth_pts).query(sub.vertices)[0] < 1e-9
        touching = np.unique(lab[near_mouth[sub.faces].any(axis=1)])
        if len(touching):
            keep = np.isin(lab, touching)
            inner = sub.submesh([np.nonzero(keep)[0]], append=True)
            notes.append(f"inner patches I: {int(keep.sum())} faces facing the cavity, connected to the mouth")
    return OpenScanSplit(shell, inner, tuple(notes))
