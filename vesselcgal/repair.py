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
from scipy.sparse import coo_matrix, diags
from scipy.sparse.csgraph import connected_components
from scipy.sparse.linalg import spsolve

from ._native_loader import load_native
from .checks import crossing_faces, edge_use_counts, faces_to_test
from .errors import BadInputError
from .io import without_unreferenced_vertices
from .surface import exact_distance
from .volume import face_areas
from .topology import (FaceCells, boundary_loops, cgal_cap_loop, edge_topology, face_edges, grown_by_a_ring,
                       hole_loops, label_members)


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
    #: (n, 3) int: the faces filling the removed regions, in the input's vertex indices; index
    #: ``len(input vertices) + j`` is the moved vertex ``moved_vertices[j]``.
    fills: np.ndarray | None = None
    #: (m, 3) float: the positions of the vertices a smoothed region moved, and (m,) int: the input
    #: vertex each replaced.
    moved_vertices: np.ndarray | None = None
    moved_from: np.ndarray | None = None
    #: Each repaired region (a vertex-connected piece of the removed faces), largest displacement first.
    regions: tuple = ()


@dataclass(frozen=True)
class RepairedRegion:
    """One region of a :class:`SelfIntersectionRepair`."""

    #: Input faces removed in it.
    faces: int
    #: Their area (mm²).
    area_mm2: float
    #: Largest distance of one of its removed input vertices from the repaired surface (mm).
    max_displacement_mm: float
    #: How it was re-surfaced: "filled" (its hole triangulated) or "smoothed" (its own triangles,
    #: their inner vertices moved).
    patch: str
    #: Centre of its removed vertices' bounding box (mm), to find it in the scan.
    centre_mm: tuple

    def to_dict(self) -> dict:
        return {"faces": self.faces, "area_mm2": self.area_mm2, "max_displacement_mm": self.max_displacement_mm,
                "patch": self.patch, "centre_mm": list(self.centre_mm)}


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
    boundary are never removed). Where that fails, or the crossings lie in more
    than :data:`RING_REPAIR_MAX_CLUSTERS` clusters (a rough scan), each part of
    the region grows on its own and takes the first patch of
    :data:`PATCH_LADDER` that crosses nothing (:func:`_repair_by_parts`): its
    own triangles smoothed over their outline, or its hole refilled. Vertices
    outside the repaired regions keep their coordinates exactly.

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
        the repaired regions would cover more than :data:`MAX_REPAIRED_SHARE` of
        its area, or a part still crosses after 40 rings.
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
    cells = FaceCells(vertices, faces)  # the kept faces near the fills, for their tests
    # One ring count for all the crossings must pass at every cluster of them at once: with many
    # clusters (a rough scan's) some fails at every count (the 76 of a 1.9 M-face mug with ±0.05 mm
    # noise, up to 6 rings, 1.0 s for nothing): those go to the part-wise repair at once.
    clusters = int(_vertex_pieces(faces[crossing])[1].max()) + 1
    for _ring in range(1, max_rings + 1 if clusters <= RING_REPAIR_MAX_CLUSTERS else 1):
        region = grown_by_a_ring(faces, np.flatnonzero(region)) & ~keep_always
        kept = faces[~region]
        # Every step below reads the region and the faces around it, not the whole (dense) mesh.
        try:
            new_loops = hole_loops(faces[region])  # the region touches no boundary (keep_always)
        except BadInputError:
            continue  # the removed region pinches the surface
        try:
            fills = [cgal_cap_loop(vertices, loop) for loop in new_loops]
        except (ValueError, RuntimeError):
            continue  # a hole could not be triangulated
        filled = np.concatenate(fills) if fills else np.zeros((0, 3), dtype=np.int64)
        around = _around_fills(kept, filled, len(vertices))
        if not _edge_manifold(around):
            continue  # a filled hole reuses an edge of the surface
        # Kept faces do not cross each other (every crossing face was removed): test the fills.
        if len(_crossing_fills(vertices, faces, ~region, filled, cells)):
            continue  # the filled holes still cross the surface
        if not _fills_join_consistently(around, filled, len(vertices)):
            continue  # the filled holes do not join the surface consistently
        return _finished(vertices, faces, len(crossing), region, filled, cells=cells)
    # One ring count for every cluster of crossings fails when at each count some cluster has a problem
    # (a rough dense scan: many clusters): each part of the removed region then grows on its own until
    # its patch (its triangles smoothed, or its hole filled) passes; the parts that pass are kept.
    region, filled, moved, moved_from, smoothed = _repair_by_parts(vertices, faces, crossing, keep_always, cells,
                                                                   what=what)
    return _finished(vertices, faces, len(crossing), region, filled, moved, moved_from, smoothed, cells=cells)


def _crossing_fills(vertices: np.ndarray, faces: np.ndarray, kept: np.ndarray, fills: np.ndarray,
                    cells: FaceCells, marked: np.ndarray | None = None) -> np.ndarray:
    """Indices into ``fills`` of the fill faces that cross a kept face (``kept``: mask over ``faces``) or
    another fill, in pairs with a ``marked`` fill (a mask over ``fills``; all by default). Only the kept
    faces and the other fills near the marked fills are tested against them (none farther can cross)."""
    if marked is None:
        marked = np.ones(len(fills), dtype=bool)
    if not marked.any():
        return np.zeros(0, dtype=np.int64)
    corners = vertices[fills]
    lo, hi = corners.min(axis=1), corners.max(axis=1)
    grid = cells.cells_near(lo[marked], hi[marked])
    near = kept & cells.faces_near(grid)
    fill_idx = np.flatnonzero(marked | cells.boxes_near(grid, lo, hi))
    n_near = int(near.sum())
    tested = np.concatenate([faces[near], fills[fill_idx]])
    used, local = np.unique(tested, return_inverse=True)  # the test copies the vertices it is given
    is_marked = np.r_[np.zeros(n_near, dtype=bool), marked[fill_idx]]
    crossed = crossing_faces(vertices[used], local.reshape(-1, 3), tested=is_marked)
    return fill_idx[crossed[crossed >= n_near] - n_near]


def _finished(vertices: np.ndarray, faces: np.ndarray, n_crossing: int, region: np.ndarray, filled: np.ndarray,
              moved: np.ndarray | None = None, moved_from: np.ndarray | None = None,
              smoothed: np.ndarray | None = None, *, cells: FaceCells) -> SelfIntersectionRepair:
    """The repair that removes ``region`` and adds ``filled`` (whose indices from ``len(vertices)`` on are
    the ``moved`` vertices), with each region's faces, area, largest displacement and patch."""
    n = len(vertices)
    moved = np.zeros((0, 3)) if moved is None else moved
    moved_from = np.zeros(0, dtype=np.int64) if moved_from is None else moved_from
    smoothed = np.zeros(len(faces), dtype=bool) if smoothed is None else smoothed
    everything = np.concatenate([vertices, moved])
    repaired_faces = np.concatenate([faces[~region], filled])
    in_region = np.zeros(n, dtype=bool)
    in_region[faces[region].ravel()] = True
    referenced = np.zeros(len(everything), dtype=bool)
    referenced[repaired_faces.ravel()] = True
    removed = np.flatnonzero(in_region & ~referenced[:n])
    shift = _shifts(everything, faces, region, filled, removed, cells)
    region_idx = np.flatnonzero(region)
    used, piece, face_piece = _vertex_pieces(faces[region_idx])
    areas = face_areas(vertices, faces[region_idx])
    removed_piece = piece[np.searchsorted(used, removed)]
    regions = []
    for p in range(int(piece.max()) + 1 if len(used) else 0):
        mine = face_piece == p
        points = vertices[used[piece == p]]
        here = shift[removed_piece == p]
        regions.append(RepairedRegion(
            int(mine.sum()), float(areas[mine].sum()), float(here.max()) if len(here) else 0.0,
            "smoothed" if bool(smoothed[region_idx[mine]].any()) else "filled",
            tuple(float(c) for c in 0.5 * (points.min(axis=0) + points.max(axis=0)))))
    regions.sort(key=lambda r: (-r.max_displacement_mm, -r.faces))
    out_vertices, out_faces = without_unreferenced_vertices(everything, repaired_faces)
    return SelfIntersectionRepair(
        trimesh.Trimesh(out_vertices, out_faces, process=False), int(n_crossing), int(region.sum()), int(len(filled)),
        float(shift.max()) if len(shift) else 0.0, region, filled, moved, moved_from, tuple(regions))


#: Crossings in more vertex-connected clusters than this go to the part-wise repair directly.
RING_REPAIR_MAX_CLUSTERS = 16

#: The removed regions of a repair may cover at most this share of the mesh's area. A tenth: a CAD
#: goblet of slivers split to 107 k faces with ±0.1 mm of noise crosses itself at 9359 faces (1.5 % of
#: its area) and its repair needs 6.1 % (90 regions, 0.41 mm; capacity 0.38 % below the noise-free);
#: a surface folded all over (noise of its edge length) needs 88 %.
MAX_REPAIRED_SHARE = 0.10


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
    """The fill of one removed part (``part``: its faces, indices or mask; its holes triangulated by CGAL), or
    None when it does not join ``kept`` as a 2-manifold, consistently wound (the crossings of the fills are
    tested together, after)."""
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


def _part_smoothed(vertices: np.ndarray, faces: np.ndarray, part: np.ndarray, fixed: np.ndarray,
                   iterations: int | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """One removed part (``part``: its faces, indices or mask) re-surfaced over its outline: ``(faces,
    positions, moved vertices)`` or None.

    The part's own triangles are kept, and each vertex not on a kept face (``fixed``) is
    moved to the harmonic interpolation of the fixed ones (uniform weights: every free
    vertex at the mean of its neighbours). A fold of noise flattens out while the
    connectivity, and so the 2-manifold and its winding, stay as they were; the
    triangles the hole filling cannot place (a loop whose minimal-area cap reuses an
    edge of the surface or is pinched) are no problem here. ``iterations``: so many
    Jacobi steps towards it from the scanned positions (each free vertex to its
    neighbours' mean: the noise goes first, the shape last), or None: the membrane
    itself. The returned faces number the j-th moved vertex ``len(vertices) + j``,
    at ``positions[j]``, in place of input vertex ``moved[j]``.
    """
    part_faces = faces[part]
    used, local = np.unique(part_faces, return_inverse=True)
    local = local.reshape(-1, 3)
    free = ~fixed[used]
    if not free.any() or free.all():
        return None
    edges = np.unique(np.sort(np.concatenate([local[:, [0, 1]], local[:, [1, 2]], local[:, [2, 0]]]), axis=1), axis=0)
    n = len(used)
    adjacency = coo_matrix((np.ones(2 * len(edges)), (np.r_[edges[:, 0], edges[:, 1]], np.r_[edges[:, 1], edges[:, 0]])),
                           shape=(n, n)).tocsr()
    fi, bi = np.flatnonzero(free), np.flatnonzero(~free)
    if iterations is None:
        laplacian = (diags(np.asarray(adjacency.sum(axis=1)).ravel()) - adjacency).tocsr()
        rhs = adjacency[fi][:, bi] @ vertices[used[bi]]
        positions = np.asarray(spsolve(laplacian[fi][:, fi].tocsc(), rhs), dtype=np.float64).reshape(-1, 3)
    else:
        x = vertices[used].copy()
        step = adjacency[fi]
        degree = np.asarray(step.sum(axis=1)).ravel()[:, None]
        for _ in range(iterations):
            x[fi] = (step @ x) / degree
        positions = x[fi]
    if not np.all(np.isfinite(positions)):
        return None
    index = used.copy()
    index[fi] = len(vertices) + np.arange(len(fi))
    return index[local], positions, used[fi]


def _assembled(n_vertices: int, candidates: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(faces, new positions, owner part per face)`` of the parts' candidates, their moved vertices
    numbered after the input's (``n_vertices + j``) in the parts' order."""
    faces, positions, owner, offset = [], [], [], 0
    for p in sorted(candidates):
        f, pos = candidates[p][:2]
        f = np.where(f >= n_vertices, f + offset, f)
        faces.append(f)
        positions.append(pos)
        owner.append(np.full(len(f), p, dtype=np.int64))
        offset += len(pos)
    if not faces:
        return np.zeros((0, 3), dtype=np.int64), np.zeros((0, 3)), np.zeros(0, dtype=np.int64)
    return np.concatenate(faces), np.concatenate(positions), np.concatenate(owner)


#: The patches tried on a part of a repair, in order: its triangles smoothed by so many Jacobi steps
#: (:func:`_part_smoothed`), "fill": its holes filled (:func:`_part_fill`), None: the harmonic membrane
#: over its outline.
PATCH_LADDER = (4, 16, "fill", 64, None)


def _repair_by_parts(vertices: np.ndarray, faces: np.ndarray, crossing: np.ndarray, keep_always: np.ndarray,
                     cells: FaceCells, *, what: str, max_rings: int = 40) -> tuple[np.ndarray, ...]:
    """``(removed faces mask, fills, moved vertices' positions, the input vertex each moved one replaced,
    smoothed faces mask)``: every part of the region around the crossings grown ring by ring on its own
    until its patch joins the surface and crosses nothing; parts that meet merge.

    A part's patch is the first of :data:`PATCH_LADDER` that can be built and crosses nothing: its
    own triangles smoothed over its outline (:func:`_part_smoothed`) or its holes' fill
    (:func:`_part_fill`). The fills number the moved vertices ``len(vertices) + j``.

    Raises
    ------
    BadInputError
        When the removed parts would cover more than :data:`MAX_REPAIRED_SHARE` of the mesh's area (the
        share in the message), or a part still fails after ``max_rings`` rings.
    """
    areas = face_areas(vertices, faces)
    total = float(areas.sum())
    n = len(vertices)
    done = np.zeros(len(faces), dtype=bool)  # faces of the parts whose patches passed
    done_patches: dict = {}  # a passed part's smallest face -> its patch
    pending = np.zeros(len(faces), dtype=bool)
    pending[crossing] = True

    def crossed_parts(region: np.ndarray, patches: dict, marking: set) -> set:
        # The parts whose patches cross, in pairs with a patch of the parts ``marking``.
        filled, moved, owner = _assembled(n, patches)
        crossed = _crossing_fills(np.concatenate([vertices, moved]), faces, ~region, filled, cells,
                                  np.isin(owner, list(marking)))
        return set(int(p) for p in np.unique(owner[crossed]))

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
        # Each part's faces, ascending (a part's mask over the dense mesh, once per patch tried, cost more).
        in_region = np.flatnonzero(region)
        parts = label[in_region]
        members = [in_region[m] for m in label_members(parts, int(parts.max()) + 1 if len(parts) else 0)]
        kept = faces[~region]
        fixed = np.zeros(n, dtype=bool)
        fixed[kept.ravel()] = True
        patches, failed, stage = {}, set(), {}

        def next_patch(p: int) -> None:
            # The part's next patch on the ladder that can be built, or the part fails.
            while stage[p] < len(PATCH_LADDER):
                kind = PATCH_LADDER[stage[p]]
                stage[p] += 1
                if kind == "fill":
                    fill = _part_fill(vertices, faces, members[p], kept)
                    patch = None if fill is None else (fill, np.zeros((0, 3)), np.zeros(0, dtype=np.int64))
                else:
                    patch = _part_smoothed(vertices, faces, members[p], fixed, kind)
                if patch is not None:
                    patches[p] = patch
                    return
            patches.pop(p, None)
            failed.add(p)

        for p in np.unique(label[pending]):
            stage[int(p)] = 0
            next_patch(int(p))
        # Parts that passed before and did not grow into a pending one keep their patches.
        for key, patch in done_patches.items():
            if int(label[key]) not in patches and int(label[key]) not in failed:
                patches[int(label[key])] = patch
        # Crossing patches of this round's parts: the next patch, tested again. Only pairs with a changed
        # patch are tested: the patches kept from before crossed nothing, and the faces kept around
        # them only grew fewer; after a retry, those of the parts that crossed (the others may be
        # clear now, or still cross). The same parts cross as in a test of every patch.
        marking = set(stage)
        while True:
            crossed = crossed_parts(region, patches, marking)
            retried = [p for p in sorted(crossed) if p in stage and stage[p] < len(PATCH_LADDER)]
            if not retried:
                break
            for p in retried:
                next_patch(p)
            marking = crossed
        failed |= crossed
        passed = {p: patches[p] for p in sorted(patches) if p not in failed}
        done = np.zeros(len(faces), dtype=bool)
        for p in passed:
            done[members[p]] = True
        done_patches = {int(members[p][0]): patch for p, patch in passed.items()}
        pending = region & ~done
        if not failed:
            filled, moved, _ = _assembled(n, passed)
            moved_from = np.concatenate([patch[2] for _, patch in sorted(passed.items())]) if passed else np.zeros(0, int)
            smoothed = np.zeros(len(faces), dtype=bool)
            for p, patch in passed.items():
                if len(patch[1]):
                    smoothed[members[p]] = True
            return region, filled, moved, moved_from, smoothed
    raise BadInputError(
        f"{what} crosses itself at {len(crossing)} faces and a part of it could not be repaired locally within "
        f"{max_rings} rings of faces; smooth or re-mesh the scan there")


def _shifts(vertices: np.ndarray, faces: np.ndarray, region: np.ndarray, fills: np.ndarray, removed: np.ndarray,
            cells: FaceCells) -> np.ndarray:
    """(R,) exact distance of each of the ``removed`` vertices from the repaired surface (mm): the kept
    ``faces`` (not in ``region``) and the ``fills`` (whose indices may reach into ``vertices`` past the
    input's: the moved ones).

    Measured against the faces that can be that close only: each removed
    vertex's distance to the fills bounds its answer, so kept faces whose boxes
    stay farther from its piece than the piece's largest bound cannot be nearer
    (no tree of the whole dense mesh).
    """

    if len(removed) == 0:
        return np.zeros(0)
    points = vertices[removed]
    kept = ~region
    if len(fills) == 0:
        return exact_distance(vertices, faces[kept], points)
    # The removed region's pieces (vertex-connected), each with its removed vertices.
    used, label, _ = _vertex_pieces(faces[region])
    piece = label[np.searchsorted(used, removed)]
    bound = exact_distance(vertices, fills, points)
    order = np.argsort(piece, kind="stable")
    starts = np.flatnonzero(np.r_[True, piece[order][1:] != piece[order][:-1]])
    lo = np.minimum.reduceat(points[order], starts) - np.maximum.reduceat(bound[order], starts)[:, None]
    hi = np.maximum.reduceat(points[order], starts) + np.maximum.reduceat(bound[order], starts)[:, None]
    near = kept & cells.near(lo, hi)
    return exact_distance(vertices, np.concatenate([faces[near], fills]), points)


def carried_repair(fix: SelfIntersectionRepair, source: trimesh.Trimesh, other: trimesh.Trimesh) -> trimesh.Trimesh:
    """``other`` (E: S without its solid parts) with ``fix`` (the repair of ``source``, S) applied to the faces
    it shares with S, so that E stays on the repaired S.

    A smoothed region (its triangles kept, inner vertices moved) moves E's vertices that are S's
    moved ones, wherever E has them. Of a filled region, E's faces that are S's removed faces go; the
    fill comes in when E had every face of that region, else E's opening grows to the region's
    outline (the region then counts as a cut part, capped as wall like the rest of E's openings).
    E's own faces (not S's) are kept as they are but for moved vertices.

    Parameters
    ----------
    fix : SelfIntersectionRepair
        The repair of ``source``.
    source, other : trimesh.Trimesh
        S before its repair, and E.
    """
    sv, sf = np.asarray(source.vertices, dtype=np.float64), np.asarray(source.faces, dtype=np.int64)
    ev, ef = np.asarray(other.vertices, dtype=np.float64), np.asarray(other.faces, dtype=np.int64)
    moved = np.zeros((0, 3)) if fix.moved_vertices is None else fix.moved_vertices
    moved_from = np.zeros(0, dtype=np.int64) if fix.moved_from is None else fix.moved_from
    if fix.regions and all(r.patch == "smoothed" for r in fix.regions):
        # Every region smoothed: S kept its faces, so E keeps its own and takes the moved positions.
        return trimesh.Trimesh(_moved_alike(ev, sv[moved_from], moved), ef, process=False)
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
    # A smoothed region keeps its triangles and moves their inner vertices: E, whole or cut through
    # it, keeps its faces there and takes the moved positions (its vertices are S's, by coordinates).
    smoothed = np.zeros(n_pieces, dtype=bool)
    smoothed[piece_of_vertex[np.searchsorted(used, moved_from)]] = True
    removed = region.copy()
    removed[region_faces[smoothed[piece_of_face]]] = False
    ev = _moved_alike(ev, sv[moved_from], moved)
    # A filled region's fill comes in when E had all of it; fills of smoothed regions (whose
    # corners may all be moved vertices: their piece is that of the vertices they replaced) stay out.
    original = np.concatenate([np.arange(len(sv)), moved_from])
    fill_piece = piece_of_vertex[np.searchsorted(used, original[fills[:, 0]])] if len(fills) else np.zeros(0, int)
    carried = fills[whole_in_e[fill_piece] & ~smoothed[fill_piece]] if len(fills) else fills
    keep = (match < 0) | ~removed[np.maximum(match, 0)]
    # E's kept faces with their own vertices, then the carried fills with S's (the same points where
    # they meet E: welded by their exact coordinates).
    faces = np.concatenate([ef[keep], carried + len(ev)]) if len(carried) else ef[keep]
    vertices = np.concatenate([ev, sv]) if len(carried) else ev
    vertices, faces = _welded_exactly(vertices, faces)
    vertices, faces = without_unreferenced_vertices(vertices, faces)
    return trimesh.Trimesh(vertices, faces, process=False)


def repaired_face_index(fix: SelfIntersectionRepair, source: trimesh.Trimesh) -> np.ndarray:
    """(F,) each face of ``source`` (the mesh ``fix`` repaired) as a face of ``fix.mesh``, or -1 where it went.

    A kept face is where the kept faces come, in order; a smoothed region's face is its own
    triangle among the fills (with its moved corners); a filled region's faces went.
    """
    faces = np.asarray(source.faces, dtype=np.int64)
    region = fix.region
    out = np.full(len(faces), -1, dtype=np.int64)
    kept = ~region
    n_kept = int(kept.sum())
    out[kept] = np.arange(n_kept)
    if fix.fills is not None and len(fix.fills):
        moved_from = np.zeros(0, dtype=np.int64) if fix.moved_from is None else fix.moved_from
        original = np.concatenate([np.arange(len(source.vertices)), moved_from])  # a fill corner's input vertex
        removed = np.flatnonzero(region)
        at = {tuple(t): int(f) for t, f in zip(faces[removed].tolist(), removed)}
        for j, t in enumerate(original[fix.fills].tolist()):
            f = at.get(tuple(t))
            if f is not None:
                out[f] = n_kept + j
    return out


def _moved_alike(vertices: np.ndarray, before: np.ndarray, after: np.ndarray) -> np.ndarray:
    """``vertices`` with each one exactly at a point of ``before`` moved to the matching point of ``after``."""
    if len(before) == 0:
        return vertices
    void = np.dtype((np.void, 24))
    keys = np.ascontiguousarray(before).view(void).ravel()
    order = np.argsort(keys)
    rows = np.ascontiguousarray(vertices).view(void).ravel()
    at = np.minimum(np.searchsorted(keys[order], rows), len(keys) - 1)
    hit = keys[order][at] == rows
    out = vertices.copy()
    out[hit] = after[order[at[hit]]]
    return out


def _welded_exactly(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """One vertex for each set of the faces' vertices with equal coordinates (the first of them)."""
    referenced = np.unique(faces)
    rows = np.ascontiguousarray(vertices[referenced]).view(np.dtype((np.void, 24))).ravel()
    _, first, inverse = np.unique(rows, return_index=True, return_inverse=True)
    target = np.arange(len(vertices))
    target[referenced] = referenced[first[inverse.ravel()]]
    return vertices, target[faces]

