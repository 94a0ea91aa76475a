"""Local repairs of scanned input meshes, each reported in words for the report's ``cleaning``.

Real scans come with defects the method's stages cannot take: an inner patch I
with pinched vertices or edges in three faces cannot be extruded into a closed
solid (I_in, I_out), and a shell S that crosses itself passes its crossings into
the output, which must be free of self-intersections. Both repairs are local:
every vertex outside a repaired region keeps its exact coordinates.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from ._native_loader import load_native
from .checks import crossing_faces, edge_use_counts, faces_to_test
from .errors import BadInputError
from .io import without_unreferenced_vertices
from .surface import exact_distance
from .topology import (boundary_loops, cgal_cap_loop, edge_topology, face_edges, faces_meeting_box, grown_by_a_ring,
                       hole_loops)


def split_nonmanifold(mesh: trimesh.Trimesh) -> tuple[trimesh.Trimesh, int, int]:
    """The mesh cut into sheets that are 2-manifolds with boundary.

    Two faces stay joined across an edge only when exactly two faces use it, in
    opposite directions. Everything else is cut: edges in three or more faces,
    edges both faces traverse the same way (a non-orientable seam), and
    vertices where several fans of faces meet (pinched vertices) get one copy
    per fan. Positions are unchanged; only vertices are duplicated.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        Any triangle mesh with shared vertices.

    Returns
    -------
    mesh : trimesh.Trimesh
        The same faces on (possibly) more vertices.
    cut_edges : int
        Undirected edges that were cut (used by != 2 faces or inconsistently).
    split_vertices : int
        Vertices that got more than one copy.
    """
    faces = np.asarray(mesh.faces, dtype=np.int64)
    n_faces = len(faces)
    if n_faces == 0:
        return mesh, 0, 0
    edges = face_edges(faces)[0]  # half-edge h = e * F + f: edge e (0..2) of face f
    topo = edge_topology(faces)
    order, starts, counts = topo.order.astype(np.int64), topo.starts.astype(np.int64), topo.counts
    # Joinable edges: exactly two half-edges, in opposite directions.
    pair = starts[counts == 2]
    h1, h2 = order[pair], order[pair + 1]
    opposite = (edges[h1, 0] == edges[h2, 1]) & (edges[h1, 1] == edges[h2, 0])
    h1, h2 = h1[opposite], h2[opposite]
    cut_edges = int(len(starts) - np.count_nonzero(counts == 1) - len(h1))
    # Corner c = 3 f + j holds vertex faces[f, j]. Half-edge (e, f) runs from corner
    # (f, e) to corner (f, (e + 1) % 3); a joined pair unites the corners of each end.
    f1, e1 = h1 % n_faces, h1 // n_faces
    f2, e2 = h2 % n_faces, h2 // n_faces
    a1, b1 = 3 * f1 + e1, 3 * f1 + (e1 + 1) % 3
    a2, b2 = 3 * f2 + e2, 3 * f2 + (e2 + 1) % 3
    rows = np.concatenate([a1, b1])
    cols = np.concatenate([b2, a2])  # a1 and b2 hold the same vertex, as do b1 and a2
    n_corners = 3 * n_faces
    graph = coo_matrix((np.ones(len(rows), dtype=np.int8), (rows, cols)), shape=(n_corners, n_corners))
    _, label = connected_components(graph, directed=False)
    corner_vertex = faces.ravel()
    # One new vertex per (vertex, fan); numbered in order of first corner for a stable result.
    _, first = np.unique(label, return_index=True)
    renumber = np.empty(len(first), dtype=np.int64)
    renumber[np.argsort(first, kind="stable")] = np.arange(len(first))
    new_corner = renumber[label]
    new_vertex_of = np.empty(len(first), dtype=np.int64)
    new_vertex_of[new_corner] = corner_vertex
    copies = np.bincount(new_vertex_of, minlength=len(mesh.vertices))
    split_vertices = int(np.count_nonzero(copies > 1))
    if split_vertices == 0 and cut_edges == 0:
        return mesh, 0, 0
    out = trimesh.Trimesh(np.asarray(mesh.vertices)[new_vertex_of], new_corner.reshape(-1, 3), process=False)
    return out, cut_edges, split_vertices


def clean_inner_patches(inner: trimesh.Trimesh, cleaning: list[str]) -> trimesh.Trimesh:
    """I as consistently wound, 2-manifold sheets that extrude into closed solids.

    Faces are re-wound per connected piece where their orientation disagrees,
    then the mesh is cut at what no extrusion can close (see
    :func:`split_nonmanifold`); each change is appended to ``cleaning``.
    """
    mesh = inner.copy()
    if not edge_topology(mesh.faces).winding_consistent:  # trimesh's is_winding_consistent, without its hashing
        before = np.asarray(mesh.faces).copy()
        trimesh.repair.fix_winding(mesh)
        changed = int(np.any(np.asarray(mesh.faces) != before, axis=1).sum())
        if changed:
            cleaning.append(f"inner I: re-wound {changed} faces to a consistent orientation")
    mesh, cut_edges, split_vertices = split_nonmanifold(mesh)
    if cut_edges or split_vertices:
        parts = []
        if split_vertices:
            parts.append(f"split {split_vertices} pinched vertices")
        if cut_edges:
            parts.append(f"cut {cut_edges} edges used by three or more faces or wound inconsistently")
        cleaning.append(f"inner I: {' and '.join(parts)} so that every patch extrudes into a closed solid")
    return mesh


@dataclass(frozen=True)
class SelfIntersectionRepair:
    """What :func:`repair_self_intersections` did."""

    mesh: trimesh.Trimesh
    #: Faces that crossed another face in the input.
    intersecting_faces: int
    #: Input faces removed (the crossing ones and the rings around them).
    removed_faces: int
    #: Faces of the patches that fill the removed regions.
    filled_faces: int
    #: Largest distance of a removed input vertex from the repaired surface (mm).
    max_displacement_mm: float
    #: (F,) bool over the input's faces: those removed. The output's faces are the kept input faces in
    #: order, then ``fills``.
    region: np.ndarray | None = None
    #: (n, 3) int: the faces filling the removed regions, in the input's vertex indices.
    fills: np.ndarray | None = None


def _edge_manifold(faces: np.ndarray) -> bool:
    """Every edge in at most two faces, and no directed edge twice (so two faces run it both ways)."""
    edges, _ = face_edges(faces)
    directed = np.sort(edges[:, 0] * (int(faces.max()) + 1) + edges[:, 1])
    return not bool(np.any(directed[1:] == directed[:-1])) and bool(np.all(edge_use_counts(faces) <= 2))


def _around_fills(kept: np.ndarray, fills: np.ndarray, n_vertices: int) -> np.ndarray:
    """The fills and the kept faces sharing a vertex with them: every face that can use a fill's edge.

    Kept faces away from the fills are the input's, which was edge-manifold and
    consistently wound, so these faces decide both for the filled mesh.
    """
    at_fill = np.zeros(n_vertices, dtype=bool)
    at_fill[fills.ravel()] = True
    near = at_fill[kept[:, 0]] | at_fill[kept[:, 1]] | at_fill[kept[:, 2]]
    return np.concatenate([kept[near], fills])


def _fills_join_consistently(around: np.ndarray, fills: np.ndarray, n_vertices: int) -> bool:
    """Whether every fill edge is used by two faces running it both ways (no new boundary, no flipped fill)."""
    topo = edge_topology(around, n_vertices)
    _, fill_keys = face_edges(fills, n_vertices)
    at = np.searchsorted(topo.unique_keys, fill_keys)
    return bool(np.all(topo.counts[at] == 2)) and topo.winding_consistent


def repair_self_intersections(mesh: trimesh.Trimesh, *, what: str, max_rings: int = 6,
                              known_clean: trimesh.Trimesh | None = None,
                              crossing: np.ndarray | None = None) -> SelfIntersectionRepair | None:
    """Remove the faces of a mesh that cross each other and fill the holes left, locally.

    The crossing faces and ``ring`` rings of faces around them are removed; each
    hole this opens is closed by CGAL's hole triangulation
    (``PMP::triangulate_hole_polyline``), and the result is tested again. Rings
    grow from 1 to ``max_rings`` until the mesh has no crossings and its
    boundary is the one it had (openings stay open; faces on the original
    boundary are never removed). Vertices outside the removed regions keep
    their coordinates exactly.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        A mesh with consistently wound faces; may be open.
    what : str
        Name of the mesh, for the error message.
    max_rings : int
        Most rings of faces removed around the crossings.
    known_clean : trimesh.Trimesh, optional
        A mesh already free of crossings (S, for E): pairs of two of its
        triangles are not tested again.
    crossing : (C,) int, optional
        The mesh's crossing faces (:func:`vesselcgal.checks.crossing_faces`), when
        they were found already: the first test is skipped.

    Returns
    -------
    SelfIntersectionRepair or None
        None when the mesh does not intersect itself.

    Raises
    ------
    BadInputError
        Naming ``what``: when CGAL cannot test the mesh, its boundary is pinched,
        or no repair within ``max_rings`` rings leaves it free of crossings.
    """
    vertices = np.asarray(mesh.vertices, dtype=np.float64)
    faces = np.asarray(mesh.faces, dtype=np.int64)
    try:
        if crossing is None:
            crossing = crossing_faces(vertices, faces, tested=faces_to_test(mesh, known_clean))
    except ValueError as exc:  # CGAL's test refuses a mesh that is not edge-manifold
        raise BadInputError(f"{what}: {exc}; repair the mesh (it must be a 2-manifold with boundary)") from None
    if len(crossing) == 0:
        return None
    try:
        original_loops = boundary_loops(mesh)
    except BadInputError as exc:
        raise BadInputError(f"{what}: {exc}") from None
    on_boundary = np.zeros(len(vertices), dtype=bool)
    for loop in original_loops:
        on_boundary[loop] = True
    keep_always = on_boundary[faces].any(axis=1)
    region = np.zeros(len(faces), dtype=bool)
    region[crossing] = True
    last_problem = ""
    for _ring in range(1, max_rings + 1):
        region = grown_by_a_ring(faces, np.flatnonzero(region)) & ~keep_always
        kept = faces[~region]
        # Every step below reads the region and the faces around it, not the whole (dense) mesh.
        try:
            new_loops = hole_loops(faces[region])  # the region touches no boundary (keep_always)
        except BadInputError:
            last_problem = "the removed region pinches the surface"
            continue
        try:
            fills = [cgal_cap_loop(vertices, loop) for loop in new_loops]
        except (ValueError, RuntimeError):
            last_problem = "a hole could not be triangulated"
            continue
        filled = np.concatenate(fills) if fills else np.zeros((0, 3), dtype=np.int64)
        around = _around_fills(kept, filled, len(vertices))
        if not _edge_manifold(around):
            last_problem = "a filled hole reuses an edge of the surface"
            continue
        # Kept faces do not cross each other (every crossing face was removed): test the fills.
        repaired_faces = np.concatenate([kept, filled])
        fills_only = np.arange(len(repaired_faces)) >= len(kept)
        if len(crossing_faces(vertices, repaired_faces, tested=fills_only)):
            last_problem = "the filled holes still cross the surface"
            continue
        if not _fills_join_consistently(around, filled, len(vertices)):
            last_problem = "the filled holes do not join the surface consistently"
            continue
        in_region = np.zeros(len(vertices), dtype=bool)
        in_region[faces[region].ravel()] = True
        used = np.zeros(len(vertices), dtype=bool)
        used[repaired_faces.ravel()] = True
        removed_vertices = np.flatnonzero(in_region & ~used)
        shift = _largest_shift(vertices, repaired_faces, filled, faces[region], removed_vertices)
        out_vertices, out_faces = without_unreferenced_vertices(vertices, repaired_faces)
        repaired = trimesh.Trimesh(out_vertices, out_faces, process=False)
        return SelfIntersectionRepair(
            repaired, int(len(crossing)), int(region.sum()), int(len(filled)), shift, region, filled
        )
    # One ring count for every cluster of crossings fails when at each count some cluster has a problem
    # (a rough dense scan: many clusters): each part of the removed region then grows on its own until
    # its fill passes, the parts that pass are kept.
    parts = _repair_by_parts(vertices, faces, crossing, keep_always, what=what)
    region, filled = parts
    repaired_faces = np.concatenate([faces[~region], filled])
    in_region = np.zeros(len(vertices), dtype=bool)
    in_region[faces[region].ravel()] = True
    used = np.zeros(len(vertices), dtype=bool)
    used[repaired_faces.ravel()] = True
    shift = _largest_shift(vertices, repaired_faces, filled, faces[region], np.flatnonzero(in_region & ~used))
    out_vertices, out_faces = without_unreferenced_vertices(vertices, repaired_faces)
    return SelfIntersectionRepair(trimesh.Trimesh(out_vertices, out_faces, process=False), int(len(crossing)),
                                  int(region.sum()), int(len(filled)), shift, region, filled)


#: The removed regions of a repair may cover at most this share of the mesh's area.
MAX_REPAIRED_SHARE = 0.05


def _vertex_pieces(faces: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The vertex-connected pieces of a set of faces: ``(used vertices (sorted), their piece, each face's piece)``."""
    used, local = np.unique(faces, return_inverse=True)
    local = local.reshape(-1, 3)
    graph = coo_matrix((np.ones(2 * len(local), dtype=np.int8), (np.r_[local[:, 0], local[:, 1]],
                                                                 np.r_[local[:, 1], local[:, 2]])),
                       shape=(len(used), len(used)))
    _, piece = connected_components(graph, directed=False)
    return used, piece, piece[local[:, 0]]


def _part_labels(faces: np.ndarray, region: np.ndarray) -> np.ndarray:
    """(F,) the vertex-connected part of ``region`` each face is in (-1 outside it)."""
    idx = np.flatnonzero(region)
    out = np.full(len(faces), -1, dtype=np.int64)
    out[idx] = _vertex_pieces(faces[idx])[2]
    return out


def _part_fill(vertices: np.ndarray, faces: np.ndarray, part: np.ndarray, kept: np.ndarray) -> np.ndarray | None:
    """The fill of one removed part (its holes triangulated by CGAL), or None when it does not join ``kept``
    as a 2-manifold, consistently wound (the crossings of the fills are tested together, after)."""
    try:
        loops = hole_loops(faces[part])
        fills = [cgal_cap_loop(vertices, loop) for loop in loops]
    except (BadInputError, ValueError, RuntimeError):
        return None
    filled = np.concatenate(fills) if fills else np.zeros((0, 3), dtype=np.int64)
    around = _around_fills(kept, filled, len(vertices))
    if not _edge_manifold(around) or not _fills_join_consistently(around, filled, len(vertices)):
        return None
    return filled


def _repair_by_parts(vertices: np.ndarray, faces: np.ndarray, crossing: np.ndarray, keep_always: np.ndarray, *,
                     what: str, max_rings: int = 40) -> tuple[np.ndarray, np.ndarray]:
    """``(removed faces mask, fills)``: every part of the region around the crossings grown ring by ring on
    its own until its fill joins the surface and crosses nothing; parts that meet merge.

    Raises
    ------
    BadInputError
        When the removed parts would cover more than :data:`MAX_REPAIRED_SHARE` of the mesh's area (the
        share in the message), or a part still fails after ``max_rings`` rings.
    """
    tri = vertices[faces]
    areas = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    total = float(areas.sum())
    done = np.zeros(len(faces), dtype=bool)  # faces of the parts whose fills passed
    done_fills: dict = {}  # a passed part's smallest face -> its fill
    pending = np.zeros(len(faces), dtype=bool)
    pending[crossing] = True
    for _ in range(max_rings):
        pending = grown_by_a_ring(faces, np.flatnonzero(pending)) & ~keep_always
        region = pending | done
        share = float(areas[region].sum()) / total
        if share > MAX_REPAIRED_SHARE:
            raise BadInputError(
                f"{what} crosses itself at {len(crossing)} faces over {100 * share:.1f} % of its area (the repaired "
                f"regions would cover more than {100 * MAX_REPAIRED_SHARE:.0f} %): it is too rough or folded to "
                "repair locally; smooth or re-mesh the scan")
        label = _part_labels(faces, region)
        kept = faces[~region]
        fills, failed = {}, set()
        for p in np.unique(label[pending]):
            filled = _part_fill(vertices, faces, label == p, kept)
            if filled is None:
                failed.add(int(p))
            else:
                fills[int(p)] = filled
        # Parts that passed before and did not grow into a pending one keep their fills.
        for key, filled in done_fills.items():
            if int(label[key]) not in fills and int(label[key]) not in failed:
                fills[int(label[key])] = filled
        order = sorted(fills)
        all_fills = [fills[p] for p in order]
        owner = np.concatenate([np.full(len(f), p) for p, f in zip(order, all_fills)]) if all_fills else np.zeros(0, int)
        filled = np.concatenate(all_fills) if all_fills else np.zeros((0, 3), dtype=np.int64)
        repaired = np.concatenate([kept, filled])
        crossed = crossing_faces(vertices, repaired, tested=np.arange(len(repaired)) >= len(kept))
        failed |= set(int(p) for p in np.unique(owner[crossed[crossed >= len(kept)] - len(kept)]))
        passed = [p for p in order if p not in failed]
        done = np.isin(label, passed)
        done_fills = {int(np.flatnonzero(label == p)[0]): fills[p] for p in passed}
        pending = region & ~done
        if not failed:
            return region, filled
    raise BadInputError(
        f"{what} crosses itself at {len(crossing)} faces and a part of it could not be repaired locally within "
        f"{max_rings} rings of faces; smooth or re-mesh the scan there")


def _largest_shift(vertices: np.ndarray, faces: np.ndarray, fills: np.ndarray, region_faces: np.ndarray,
                   removed: np.ndarray) -> float:
    """Largest exact distance of the ``removed`` vertices from the surface ``faces`` (mm).

    Measured against the faces that can be that close only: each removed
    piece's distance to its fill bounds the answer, so faces whose bounding box
    stays farther from the piece than that bound cannot be nearer (no tree of
    the whole dense mesh). With many pieces, the whole surface is measured.
    """

    if len(removed) == 0:
        return 0.0
    if len(removed) > 10_000:
        return float(np.max(exact_distance(vertices, faces, vertices[removed])))
    # The removed region's pieces (vertex-connected), each with its removed vertices.
    used, label, _ = _vertex_pieces(region_faces)
    piece = label[np.searchsorted(used, removed)]
    points = vertices[removed]
    bound = exact_distance(vertices, fills, points) if len(fills) else np.full(len(removed), np.inf)
    if not np.all(np.isfinite(bound)):
        return float(np.max(exact_distance(vertices, faces, points)))
    near = np.zeros(len(faces), dtype=bool)
    for p in np.unique(piece):
        mine = piece == p
        reach = float(bound[mine].max())
        near |= faces_meeting_box(vertices, faces, points[mine].min(axis=0) - reach, points[mine].max(axis=0) + reach)
    return float(np.max(exact_distance(vertices, faces[near], points)))


def carried_repair(fix: SelfIntersectionRepair, source: trimesh.Trimesh, other: trimesh.Trimesh) -> trimesh.Trimesh:
    """``other`` (E: S without its solid parts) with ``fix`` (the repair of ``source``, S) applied to the faces
    it shares with S, so that E stays on the repaired S.

    E's faces that are S's removed faces go; a region's fill comes in when E had every face of that
    region, else E's opening grows to the region's outline (the region then counts as a cut part,
    capped as wall like the rest of E's openings). E's own faces (not S's) are kept as they are.

    Parameters
    ----------
    fix : SelfIntersectionRepair
        The repair of ``source``.
    source, other : trimesh.Trimesh
        S before its repair, and E.
    """
    sv, sf = np.asarray(source.vertices, dtype=np.float64), np.asarray(source.faces, dtype=np.int64)
    ev, ef = np.asarray(other.vertices, dtype=np.float64), np.asarray(other.faces, dtype=np.int64)
    match = load_native().triangle_matches(ev, ef, sv, sf)  # per E face: the S face it is, or -1
    region = fix.region
    in_e = np.zeros(len(sf), dtype=bool)
    in_e[match[match >= 0]] = True
    # The removed regions' pieces (vertex-connected), and which fill closes which piece.
    region_faces = np.flatnonzero(region)
    used, piece_of_vertex, piece_of_face = _vertex_pieces(sf[region_faces])
    n_pieces = int(piece_of_vertex.max()) + 1 if len(used) else 0
    whole_in_e = np.ones(n_pieces, dtype=bool)
    np.logical_and.at(whole_in_e, piece_of_face, in_e[region_faces])
    fills = fix.fills
    fill_piece = piece_of_vertex[np.searchsorted(used, fills[:, 0])] if len(fills) else np.zeros(0, dtype=np.int64)
    carried = fills[whole_in_e[fill_piece]] if len(fills) else fills
    keep = (match < 0) | ~region[np.maximum(match, 0)]
    # E's kept faces with their own vertices, then the carried fills with S's (the same points where
    # they meet E: welded by their exact coordinates).
    faces = np.concatenate([ef[keep], carried + len(ev)]) if len(carried) else ef[keep]
    vertices = np.concatenate([ev, sv]) if len(carried) else ev
    vertices, faces = _welded_exactly(vertices, faces)
    vertices, faces = without_unreferenced_vertices(vertices, faces)
    return trimesh.Trimesh(vertices, faces, process=False)


def _welded_exactly(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """One vertex for each set of the faces' vertices with equal coordinates (the first of them)."""
    referenced = np.unique(faces)
    rows = np.ascontiguousarray(vertices[referenced]).view(np.dtype((np.void, 24))).ravel()
    _, first, inverse = np.unique(rows, return_index=True, return_inverse=True)
    target = np.arange(len(vertices))
    target[referenced] = referenced[first[inverse.ravel()]]
    return vertices, target[faces]

