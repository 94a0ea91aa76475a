"""A mesh's edges, its boundary loops and their closing caps.

The shell S is open at the mouth; the exterior E has extra holes where solid
parts were cut away. Both need their loops found, matched and capped, which
starts from the edge topology: each undirected edge with the faces that use it
(:class:`EdgeTopology`, one linear-time sort, kept per state of the mesh by
:mod:`vesselcgal.memo`). The sorts it is built on (:func:`stable_argsort`,
:func:`contains_sorted`) are here because nothing else uses them.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Any, Callable

import numpy as np
import trimesh
from scipy.spatial import cKDTree

from ._native_loader import load_native
from .crossings import crossing_faces
from .errors import BadInputError
from .memo import cached_on, cached_value, keep_on, prime_trimesh, trimesh_cached  # noqa: F401  (cached_value, keep_on: re-exported)
from .volume import signed_volume


def face_edges(faces: np.ndarray, n_vertices: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The faces' directed edges (3F, 2) and one integer per undirected edge (3F,).

    Row ``e * F + f`` is edge ``e`` (0..2) of face ``f``. The integers sort like
    the sorted vertex pairs; unique on them is several times faster than
    row-wise unique on the pairs. They are comparable between two face sets
    only when both pass the same ``n_vertices`` (default: one more than the
    largest index used).
    """
    faces = np.asarray(faces, dtype=np.int64)
    n_faces = len(faces)
    n = n_vertices if n_vertices is not None else (int(faces.max()) + 1 if n_faces else 1)
    # Filled column by column, and the key in place: each (3F,) temporary costs page faults.
    edges = np.empty((3 * n_faces, 2), dtype=np.int64)
    for e in range(3):
        edges[e * n_faces:(e + 1) * n_faces, 0] = faces[:, e]
        edges[e * n_faces:(e + 1) * n_faces, 1] = faces[:, (e + 1) % 3]
    key = np.minimum(edges[:, 0], edges[:, 1])
    key *= n
    key += np.maximum(edges[:, 0], edges[:, 1])
    return edges, key


def contains_sorted(haystack: np.ndarray, values: np.ndarray) -> np.ndarray:
    """``np.isin(values, haystack)`` for a sorted, unique ``haystack``, without sorting it again."""
    values = np.asarray(values)
    if len(haystack) == 0:
        return np.zeros(values.shape, dtype=bool)
    i = np.minimum(np.searchsorted(haystack, values), len(haystack) - 1)
    return haystack[i] == values


def stable_argsort(keys: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``np.argsort(keys, kind="stable")`` and the sorted keys, for non-negative int64 keys.

    Sorting the keys with the index packed into their low digits is one plain
    sort (several times faster than numpy's stable argsort) and gives the same
    order; when that would overflow int64, the argsort is used.
    """
    m = len(keys)
    if m == 0:
        return np.zeros(0, dtype=np.int64), keys
    top = int(keys.max()) + 1
    if top * m <= 2**63 - 1:  # Python ints: exact
        packed = np.sort(keys * m + np.arange(m, dtype=np.int64))
        return packed % m, packed // m
    order = np.argsort(keys, kind="stable")
    return order, keys[order]


@dataclass(frozen=True, eq=False)
class EdgeTopology:
    """The undirected edges of a face set and which faces use them, from one sort.

    Half-edge ``h = e * F + f`` is edge ``e`` (0..2) of face ``f``, from vertex
    ``faces[f, e]`` to ``faces[f, (e + 1) % 3]`` (the rows of :func:`face_edges`).
    Only the sort's result is kept (it lives as long as the mesh it is cached
    on, see :func:`mesh_topology`); the rest is derived on demand.

    Attributes
    ----------
    faces : (F, 3) int
        The faces (not a copy).
    order : (3F,) int
        Half-edges sorted by their undirected edge's key; ties in half-edge order.
    starts : (E,) int
        Position in ``order`` of each undirected edge's first half-edge.
    counts : (E,) int
        Faces using each undirected edge, in key order (``np.unique``'s counts).
    unique_keys : (E,) int64
        The undirected edges' keys, sorted (``np.unique`` of :func:`face_edges`' keys).
    n_vertices : int
        The keys' base (see :func:`face_edges`).
    """

    faces: np.ndarray
    order: np.ndarray
    starts: np.ndarray
    counts: np.ndarray
    unique_keys: np.ndarray
    n_vertices: int

    @property
    def n_faces(self) -> int:
        return len(self.faces)

    def halfedge_vertices(self, h: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Start and end vertex of each half-edge ``h``."""
        h = np.asarray(h, dtype=np.int64)
        n = self.n_faces
        if 4 * len(h) < n:
            # A few half-edges (a boundary's): faces[f, e] and faces[f, (e + 1) % 3] directly,
            # without the copy of every face the flat look-ups below need.
            e, f = np.divmod(h, n)
            flat = self.faces.ravel()
            return flat[3 * f + e], flat[3 * f + (e + 1) % 3]
        # Half-edge e * F + f starts at faces[f, e], the same entry of the faces' columns laid end to end,
        # and ends where half-edge ((e + 1) % 3) * F + f starts: flat look-ups, no division.
        columns = self.faces.T.ravel()
        after = h + n
        after[after >= 3 * n] -= 3 * n
        return columns[h], columns[after]

    @property
    def boundary_edges(self) -> np.ndarray:
        """(m, 2) directed edges used by exactly one face, in half-edge order."""
        h = np.sort(self.order[self.starts[self.counts == 1]])
        return np.stack(self.halfedge_vertices(h), axis=1)

    def pairs(self) -> tuple[np.ndarray, np.ndarray]:
        """The two half-edges (h1, h2) of every undirected edge used by exactly two faces, in key order."""
        first = self.starts[self.counts == 2]
        return self.order[first].astype(np.int64), self.order[first + 1].astype(np.int64)

    @property
    def closed(self) -> bool:
        """Every edge in exactly two faces (``trimesh.Trimesh.is_watertight``)."""
        return bool(len(self.counts)) and bool(np.all(self.counts == 2))

    @cached_property
    def winding_consistent(self) -> bool:
        """Every edge of two faces run both ways (``trimesh.Trimesh.is_winding_consistent``)."""
        if self.n_faces == 0:
            return False
        h1, h2 = self.pairs()
        n = self.n_faces
        columns = self.faces.T.ravel()  # see halfedge_vertices: h1's end and h2's start from one copy
        h1 += n
        h1[h1 >= 3 * n] -= 3 * n
        return bool(np.all(columns[h1] == columns[h2]))

    def face_adjacency(self) -> np.ndarray:
        """(m, 2) pairs of distinct faces sharing an edge of two faces, each pair sorted, in key order.

        The pairs of ``trimesh.Trimesh.face_adjacency`` (see :func:`prime_face_adjacency` for its order).
        """
        h1, h2 = self.pairs()
        f1, f2 = h1 % self.n_faces, h2 % self.n_faces
        keep = f1 != f2
        f1, f2 = f1[keep], f2[keep]
        return np.stack([np.minimum(f1, f2), np.maximum(f1, f2)], axis=1)

    @cached_property
    def face_components(self) -> tuple[int, np.ndarray]:
        """The number of face-connected components and each face's label (numbered by lowest face)."""

        # The faces of each edge of two faces joined, as scipy's connected_components on the face
        # adjacency would (the same labels), by a union-find without the sparse graph.
        n = self.n_faces
        h1, h2 = self.pairs()
        count, labels = load_native().component_labels(n, h1 % n, h2 % n)
        return int(count), labels


def edge_topology(faces: np.ndarray, n_vertices: int | None = None) -> EdgeTopology:
    """The :class:`EdgeTopology` of a face set (``n_vertices``: see :func:`face_edges`)."""

    faces = np.ascontiguousarray(faces, dtype=np.int64)
    n = n_vertices if n_vertices is not None else (int(faces.max()) + 1 if len(faces) else 1)
    # The stable sort of face_edges' keys, natively in linear time (a counting sort by the
    # lower vertex): the same order as np.argsort(keys, kind="stable").
    # Kept with the mesh: the narrowest integers that hold them (int32 below 2^31 half-edges, from the native side).
    sorted_edges = load_native().edge_sort(faces, int(n))
    if len(sorted_edges) == 4:
        order, starts, unique_keys, counts = sorted_edges
    else:
        order, starts, unique_keys = sorted_edges
        counts = np.diff(np.r_[starts, len(order)])
    return EdgeTopology(faces, order, starts, counts, unique_keys, int(n))


def label_members(labels: np.ndarray, n: int) -> list:
    """For each label 0..n-1, the indices carrying it, ascending (``np.nonzero(labels == l)[0]``, from one sort)."""
    order = np.argsort(labels, kind="stable")
    return np.split(order, np.cumsum(np.bincount(labels, minlength=n))[:-1])


def mesh_part(mesh: trimesh.Trimesh, keep: np.ndarray) -> tuple[trimesh.Trimesh, np.ndarray]:
    """The faces ``keep`` (bool mask) of ``mesh`` with the vertices they use, both in their order, and
    which vertices those are (bool mask): the arrays of trimesh's ``submesh(..., append=True)``
    without its face normals and visuals (a 0.8 M-face mesh: 0.3 s less).
    """
    faces = np.asarray(mesh.faces)[keep]
    used = np.zeros(len(mesh.vertices), dtype=bool)
    used[faces.ravel()] = True
    index = np.cumsum(used, dtype=np.int64) - 1
    return trimesh.Trimesh(np.asarray(mesh.vertices)[used], index[faces], process=False), used


def mesh_topology(mesh: trimesh.Trimesh) -> EdgeTopology:
    """The :class:`EdgeTopology` of a mesh's faces, computed once per state of the mesh."""
    def compute() -> EdgeTopology:
        faces = np.asarray(mesh.faces, dtype=np.int64)
        return edge_topology(faces, max(len(mesh.vertices), int(faces.max()) + 1 if len(faces) else 1))

    return cached_on(mesh, "edge_topology", compute)


def prime_face_adjacency(mesh: trimesh.Trimesh) -> None:
    """Fill trimesh's ``face_adjacency`` and ``face_adjacency_edges`` of a mesh from its cached topology.

    The same arrays trimesh computes (the same pairs, rows and dtype; its
    order: shared edges by their larger, then smaller vertex), without its
    row hashing and second sort; its properties built on them
    (``face_adjacency_angles``, ``..._convex``) then read these.
    """
    if trimesh_cached(mesh, "face_adjacency") is not None and trimesh_cached(mesh, "face_adjacency_edges") is not None:
        return
    topo = mesh_topology(mesh)
    n = topo.n_faces
    h1, h2 = topo.pairs()
    lo, hi = np.divmod(topo.unique_keys[topo.counts == 2], topo.n_vertices)
    order = np.argsort(hi * topo.n_vertices + lo)  # one key per edge: any sort gives this order
    f1, f2, lo, hi = h1[order] % n, h2[order] % n, lo[order], hi[order]
    keep = f1 != f2
    f1, f2 = f1[keep], f2[keep]
    prime_trimesh(mesh, face_adjacency=np.stack([np.minimum(f1, f2), np.maximum(f1, f2)], axis=1),
                  face_adjacency_edges=np.stack([lo[keep], hi[keep]], axis=1))


def boundary_edges(faces: np.ndarray) -> np.ndarray:
    """Directed edges (m, 2) used by exactly one face, in the faces' orientation."""
    return edge_topology(faces).boundary_edges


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
    return loops_of_edges(mesh_topology(mesh).boundary_edges)


def loops_of_edges(edges: np.ndarray) -> list[np.ndarray]:
    """The loops (see :func:`boundary_loops`) that directed boundary edges (m, 2) form.

    Raises
    ------
    BadInputError
        As :func:`boundary_loops`.
    """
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


def faces_meeting_box(vertices: np.ndarray, faces: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """(F,) bool: the faces whose bounding boxes meet the box ``[lo, hi]``.

    A face's box misses it exactly when its three corners lie beyond one side:
    one bit per side and vertex, and an AND over each face's corners (a byte per
    vertex, no (F, 3, 3) triangle array).
    """
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    code = np.zeros(len(v), dtype=np.uint8)
    for axis in range(3):
        code |= (v[:, axis] < lo[axis]).astype(np.uint8) << np.uint8(2 * axis)
        code |= (v[:, axis] > hi[axis]).astype(np.uint8) << np.uint8(2 * axis + 1)
    return (code[f[:, 0]] & code[f[:, 1]] & code[f[:, 2]]) == 0


class FaceCells:
    """A mesh's faces binned by the cell of a coarse grid their bounding boxes start in: the faces near a
    few boxes at one lookup per face, where :func:`faces_meeting_box` reads every vertex once per box.

    A dense mesh's faces are far smaller than the cells, so such a face's box spans at most two cells
    per axis; the few larger faces are always near.

    Parameters
    ----------
    vertices : (V, 3) float
    faces : (F, 3) int
    cells : int
        Cells along the longest side of the vertices' bounds.
    """

    def __init__(self, vertices: np.ndarray, faces: np.ndarray, cells: int = 128):
        v = np.asarray(vertices, dtype=np.float64)
        f = np.asarray(faces, dtype=np.int64)
        self.origin = v.min(axis=0) if len(v) else np.zeros(3)
        extent = float(np.max(v.max(axis=0) - self.origin)) if len(v) else 1.0
        self.size = max(extent / cells, 1e-12)
        self.shape = tuple(int(x) + 2 for x in np.floor((v.max(axis=0) - self.origin) / self.size)) if len(v) \
            else (1, 1, 1)
        # Each vertex's cell, then each face's first and last cell per axis (integers: no float gathers).
        at = self._cell(v).astype(np.int32)
        first, last = at[f[:, 0]], at[f[:, 0]]
        for j in (1, 2):
            corner = at[f[:, j]]
            first, last = np.minimum(first, corner), np.maximum(last, corner)
        self.start = np.ravel_multi_index(tuple(first.T), self.shape)
        self.large = np.any(last - first > 1, axis=1)

    def indices_near_box(self, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
        """The faces (sorted indices) whose bounding boxes may meet the box ``[lo, hi]`` (and some more),
        looked up in the few cells it covers: for many small boxes (the holes of a dense scan) instead of
        one pass over every face per box."""
        if not hasattr(self, "_order"):
            small = np.flatnonzero(~self.large)  # the large faces are always near: listed once, apart
            self._order = small[np.argsort(self.start[small], kind="stable")]
            self._sorted = self.start[self._order]
            self._large = np.flatnonzero(self.large)
        a = np.maximum(self._cell(np.atleast_2d(lo))[0] - 1, 0)  # a face starting a cell below reaches in
        b = self._cell(np.atleast_2d(hi))[0]
        if int(np.prod(b - a + 1)) > 4096:
            return np.flatnonzero(self.faces_near(self.cells_near(lo, hi)))
        grid = np.meshgrid(*[np.arange(a[j], b[j] + 1) for j in range(3)], indexing="ij")
        flat = np.ravel_multi_index(tuple(g.ravel() for g in grid), self.shape)
        first = np.searchsorted(self._sorted, flat, side="left")
        last = np.searchsorted(self._sorted, flat, side="right")
        parts = [self._order[i:j] for i, j in zip(first.tolist(), last.tolist()) if j > i] + [self._large]
        return np.sort(np.concatenate(parts))  # each face once: in one cell's run or among the large

    def _cell(self, points: np.ndarray) -> np.ndarray:
        return np.clip(np.floor((points - self.origin) / self.size).astype(np.int64), 0, np.asarray(self.shape) - 1)

    def near(self, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
        """(F,) bool: every face whose bounding box meets one of the boxes ``[lo[i], hi[i]]`` ((B, 3) each),
        and some more (those in the same cells)."""
        return self.faces_near(self.cells_near(lo, hi))

    def faces_near(self, cells_near: np.ndarray) -> np.ndarray:
        """(F,) bool: every face that meets the boxes :meth:`cells_near` marked (and some more)."""
        return cells_near.ravel()[self.start] | self.large

    def boxes_near(self, cells_near: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
        """(Q,) bool: each box ``[lo[q], hi[q]]`` (not a face's) that meets the boxes :meth:`cells_near` marked,
        as :meth:`near` tells of the faces (and some more)."""
        a, b = self._cell(np.atleast_2d(lo)), self._cell(np.atleast_2d(hi))
        return cells_near[tuple(a.T)] | np.any(b - a > 1, axis=1)

    def cells_near(self, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
        """The cells (a bool grid) where a box starting there and at most two cells long per axis may meet
        one of the boxes ``[lo[i], hi[i]]``."""
        marked = np.zeros(self.shape, dtype=bool)
        a, b = self._cell(np.atleast_2d(lo)), self._cell(np.atleast_2d(hi))
        small = np.all(b - a <= 1, axis=1)
        for corner in range(8):  # boxes of at most two cells per axis: their corners' cells are all of theirs
            pick = [b[small, j] if corner >> j & 1 else a[small, j] for j in range(3)]
            marked[tuple(pick)] = True
        for lo_cell, hi_cell in zip(a[~small], b[~small]):
            marked[lo_cell[0]:hi_cell[0] + 1, lo_cell[1]:hi_cell[1] + 1, lo_cell[2]:hi_cell[2] + 1] = True
        # A face starting in cell c reaches c + 1 at most on each axis: it is near where c or a cell
        # up to one above it on each axis is marked.
        for axis in range(3):
            head = [slice(None)] * 3
            tail = [slice(None)] * 3
            head[axis], tail[axis] = slice(0, -1), slice(1, None)
            marked[tuple(head)] |= marked[tuple(tail)]
        return marked


def grown_by_a_ring(faces: np.ndarray, region: np.ndarray) -> np.ndarray:
    """(F,) bool: the faces ``region`` (indices) plus every face sharing a vertex with them."""
    touched = np.zeros(int(faces.max()) + 1, dtype=bool)
    touched[faces[region].ravel()] = True
    grown = np.zeros(len(faces), dtype=bool)
    grown[region] = True
    for j in range(3):  # column by column: no (F, 3) temporary
        grown |= touched[faces[:, j]]
    return grown


def hole_loops(region_faces: np.ndarray) -> list[np.ndarray]:
    """The loops of the holes that removing ``region_faces`` opens, as :func:`boundary_loops` of what is left.

    For a region that touches no boundary of its mesh: its own boundary edges, run
    the other way, are the holes' edges as the remaining faces run them, so the
    loops come from the region's faces only.

    Raises
    ------
    BadInputError
        When a hole is pinched (two loops share a vertex).
    """
    return loops_of_edges(edge_topology(region_faces).boundary_edges[:, ::-1])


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


#: A fan's spokes are split into pieces about this many loop edges long (see :func:`split_fan`).
SPOKE_PIECE_EDGES = 16
#: At most this many pieces per spoke.
MAX_SPOKE_PIECES = 8


def split_fan(vertices: np.ndarray, loop: np.ndarray, centroid: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """:func:`cap_loop`'s fan with its spokes split into pieces: the same surface, in shorter triangles.

    A dense loop's fan is one long sliver per loop edge, all meeting at the
    centroid: every triangle's box holds the middle of the cap, so a distance
    query there tests them all (a ragged 1536-edge rim's cap took 0.57 s for
    the mouth's 147 k nodes, 0.20 s split into 8). Each spoke is cut at the
    same fractions of its length, so the pieces of neighbouring fan triangles
    meet edge to edge; a loop's fan whose spokes are shorter than
    :data:`SPOKE_PIECE_EDGES` loop edges stays one piece.

    Returns
    -------
    points : (m, 3) float
        The centroid, then the spokes' inner points.
    tris : (T, 3) int
        Triangles wound as :func:`cap_loop`'s, index ``-1 - i`` standing for ``points[i]``.
    """
    p = vertices[loop]
    edge = float(np.linalg.norm(p - np.roll(p, -1, axis=0), axis=1).mean())
    spoke = float(np.linalg.norm(p - centroid, axis=1).mean())
    pieces = int(np.clip(np.ceil(spoke / max(SPOKE_PIECE_EDGES * edge, 1e-300)), 1, MAX_SPOKE_PIECES))
    n = len(loop)
    a = np.asarray(loop, dtype=np.int64)
    b = np.roll(a, -1)
    if pieces == 1:
        return centroid[None, :].copy(), np.stack([b, a, np.full_like(a, -1)], axis=1)
    t = np.arange(1, pieces) / pieces  # the cuts, from the centroid out
    points = np.concatenate([centroid[None, :], (centroid + t[:, None, None] * (p - centroid)[None]).reshape(-1, 3)])
    # ring[j][i]: loop vertex i's spoke point at cut j (0: the centroid, pieces: the loop vertex itself).
    ring = [np.full(n, -1, dtype=np.int64)] + [-2 - (j * n + np.arange(n)) for j in range(pieces - 1)] + [a]
    nxt = np.roll(np.arange(n), -1)
    tris = [np.stack([ring[1][nxt], ring[1], ring[0]], axis=1)]
    for j in range(1, pieces):
        outer, inner = ring[j + 1], ring[j]
        tris.append(np.stack([outer[nxt], outer, inner], axis=1))
        tris.append(np.stack([outer[nxt], inner, inner[nxt]], axis=1))
    return points, np.concatenate(tris)


def cgal_cap_loop(vertices: np.ndarray, loop: np.ndarray) -> np.ndarray:
    """Triangles (n, 3) of mesh vertex indices closing a loop, by CGAL's hole filling.

    ``PMP::triangulate_hole_polyline`` (Liepa's minimal-area triangulation, as
    in Zou et al.) handles non-planar, non-star-shaped loops that fans cannot;
    it adds no vertices, so the cap meets the loop exactly.
    """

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


def _uncrossed_cap(vertices: np.ndarray, mesh_faces: np.ndarray, tris: np.ndarray,
                   rounds: int = 3, cells: "FaceCells | None" = None) -> tuple[np.ndarray | None, np.ndarray]:
    """A cap that does not cross the mesh: ``tris`` with its crossing triangles replaced by fans.

    The crossing cap triangles and, each round, one more ring of cap triangles
    around them are removed; each hole this leaves in the cap is closed by a
    fan from its centroid (new vertices -1, -2, ... in the returned triangles,
    at ``centres``). A fan across the whole loop instead would be one triangle
    per loop edge, all meeting at one point: long slivers, whose boxes make an
    inside test of a dense rim many times slower. None when no round gives a
    cap free of crossings (the caller fans the loop).

    Returns
    -------
    tris : (T, 3) int or None
    centres : (m, 3) float
    """
    crossing = cap_crossings(vertices, mesh_faces, tris, cells=cells)
    if crossing is None:
        return None, np.zeros((0, 3))
    if len(crossing) == 0:
        return tris, np.zeros((0, 3))
    region = np.zeros(len(tris), dtype=bool)
    region[crossing] = True
    for _ in range(rounds):
        region = grown_by_a_ring(tris, np.flatnonzero(region))
        try:
            # Each removed piece's outline, as the cap around it runs it: a fan cap_loop builds
            # against it is wound as the triangles it replaces.
            holes = hole_loops(tris[region])
        except BadInputError:
            continue  # a removed piece pinched at a vertex: take one more ring
        kept = [tris[~region]]
        centres = []
        for hole in holes:
            c, fan = cap_loop(vertices, hole)
            centres.append(c)
            kept.append(np.where(fan < 0, -len(centres), fan))
        patched = np.concatenate(kept)
        points = np.concatenate([vertices, np.asarray(centres)])
        on_points = np.where(patched < 0, len(vertices) - 1 - patched, patched)
        left = cap_crossings(points, mesh_faces, on_points, cells=cells)
        if left is not None and len(left) == 0:
            return patched, np.asarray(centres)
    return None, np.zeros((0, 3))


def cap_crossings(vertices: np.ndarray, mesh_faces: np.ndarray, tris: np.ndarray, *,
                  limit: int = 0, cells: FaceCells | None = None) -> np.ndarray | None:
    """The cap triangles (indices into ``tris``) that cross the mesh's faces or each other; None: not testable.

    Only the mesh faces whose bounding box meets the cap's can cross it: those
    and the cap are tested (CGAL's exact test), not the whole (dense) mesh.
    ``limit``: stop after this many crossing pairs (0: all).
    """
    corners = vertices[np.unique(tris)]
    lo, hi = corners.min(axis=0), corners.max(axis=0)
    if cells is None:
        near = mesh_faces[faces_meeting_box(vertices, mesh_faces, lo, hi)]
    else:  # the cells' lookup, then the exact box test on what it found
        candidates = mesh_faces[cells.indices_near_box(lo, hi)]
        near = candidates[faces_meeting_box(vertices, candidates, lo, hi)]
    tested = np.r_[np.zeros(len(near), dtype=bool), np.ones(len(tris), dtype=bool)]
    try:
        found = crossing_faces(vertices, np.concatenate([near, tris]), limit=limit, tested=tested)
    except ValueError:  # not a polygon mesh together (e.g. a cap edge twice): not a cap to keep
        return None
    return found[found >= len(near)] - len(near)


def _reuses_mesh_edge(tris: np.ndarray, loop: np.ndarray, mesh_edges: EdgeTopology) -> bool:
    """Whether a cap uses, besides the loop's own edges, an edge the mesh already has."""
    n_vertices = mesh_edges.n_vertices
    loop_edges = np.sort(np.stack([loop, np.roll(loop, -1)], axis=1), axis=1)
    loop_keys = loop_edges[:, 0] * n_vertices + loop_edges[:, 1]
    chords = np.setdiff1d(face_edges(tris, n_vertices)[1], loop_keys)
    return bool(contains_sorted(mesh_edges.unique_keys, chords).any())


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
    # Many holes (a ragged scan): each cap's crossing test looks up its neighbourhood in cells, not every face.
    cells = FaceCells(verts[0], faces[0]) if method == "cgal" and len(loops) > 4 else None
    for li, loop in enumerate(loops):
        tris, centres = None, np.zeros((0, 3))
        if method == "cgal":
            key = (id(mesh), np.asarray(loop, dtype=np.int64).tobytes())
            if cgal_caps is not None and key in cgal_caps:
                tris, centres = cgal_caps[key]
            else:
                tris = cgal_cap_loop(verts[0], loop)
                # A cap triangle across the loop can reuse an edge the mesh already has
                # between two loop vertices (a chord of a ragged scan boundary): the capped
                # mesh would not be a 2-manifold. A fan from a new vertex cannot.
                if _reuses_mesh_edge(tris, loop, mesh_topology(mesh)):
                    tris = None
                else:
                    # Across a ragged rim, CGAL's minimal-area cap can cut through the faces next
                    # to it: the capped mesh would cross itself, which corefinement does not take
                    # and the output would inherit. Those cap triangles are replaced by fans.
                    tris, centres = _uncrossed_cap(verts[0], faces[0], tris, cells=cells)
                if cgal_caps is not None:
                    cgal_caps[key] = (tris, centres)
        if tris is None:
            c, tris = cap_loop(verts[0], loop)
            centres = c[None, :]
            if method == "cgal":
                # The fan the CGAL cap falls back to (a ragged rim), in shorter pieces for the fields' trees.
                centres, tris = split_fan(verts[0], loop, c)
        if len(centres):
            # New vertices -1, -2, ... become n, n + 1, ...
            tris = np.where(tris < 0, n - 1 - tris, tris)
            verts.append(centres)
            n += len(centres)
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


def fan_hull_volume(mesh: trimesh.Trimesh) -> float:
    """Signed volume of ``capped(mesh, boundary_loops(mesh))[0]``, once per state of the mesh (see :func:`cached_on`).

    Raises
    ------
    BadInputError
        As :func:`boundary_loops`.
    """
    return cached_on(mesh, "fan_hull_volume", lambda: float(signed_volume(capped(mesh, boundary_loops(mesh))[0])))


def fan_hull_closed(mesh: trimesh.Trimesh) -> bool:
    """Whether ``capped(mesh, boundary_loops(mesh))[0]`` is closed (every edge in two faces), from the mesh's edges.

    Once :func:`boundary_loops` has found loops, every edge of one face lies on
    exactly one loop and gets its second face from the loop's fan, whose
    spokes meet a new vertex and lie in two fan triangles each: the capped
    mesh is closed exactly when no edge of the mesh has more than two faces.

    Raises
    ------
    BadInputError
        As :func:`boundary_loops`.
    """
    boundary_loops(mesh)
    counts = mesh_topology(mesh).counts
    return bool(len(counts)) and bool(np.all(counts <= 2))


def fan_hull_manifold(mesh: trimesh.Trimesh, hull: trimesh.Trimesh) -> bool:
    """Whether manifold3d surely accepts ``hull = capped(mesh, boundary_loops(mesh))[0]``, from the mesh's edges.

    manifold3d 3.x's ``Manifold(mesh)`` fails only for indices out of range,
    for a half-edge that cannot be paired with exactly one opposite half-edge
    (``NotManifold``, after dropping triangles with a repeated vertex) and for
    non-finite vertices. The fan-capped hull is closed exactly when
    :func:`fan_hull_closed` says so; its edges then each have two faces, and
    these run it both ways when the mesh's own two-face edges do (the fans run
    each loop edge against the mesh and each spoke both ways). So True means
    the conversion would succeed; False only that it has to be tried.
    """
    try:
        if not fan_hull_closed(mesh):
            return False
    except BadInputError:
        return False
    topo = mesh_topology(mesh)
    f = topo.faces
    repeated = (f[:, 0] == f[:, 1]) | (f[:, 1] == f[:, 2]) | (f[:, 2] == f[:, 0])
    return (topo.winding_consistent and not bool(repeated.any())
            and bool(np.isfinite(np.asarray(hull.vertices)).all()))


def caps_close_manifold(mesh: trimesh.Trimesh, hull: trimesh.Trimesh) -> bool:
    """Whether ``hull`` (the mesh's faces, then caps of its loops) is closed and consistently wound, from the caps' edges.

    For a mesh that :func:`fan_hull_manifold` accepts (its edges have at most
    two faces, run both ways when they have two, no face repeats a vertex),
    the hull is a closed 2-manifold for manifold3d exactly when the caps pair
    with it: each cap edge in one or two cap faces; those in one are the mesh's
    boundary edges, run the other way; those in two run both ways and are no
    edge of the mesh; no cap face repeats a vertex; the added vertices are
    finite. The caps are a few faces, so this costs nothing beside the
    conversion (over a second for a 2 M-face hull). False only means that
    the conversion has to be tried.
    """
    n_mesh_vertices, n_mesh_faces = len(mesh.vertices), len(mesh.faces)
    n = len(hull.vertices)
    caps = np.asarray(hull.faces, dtype=np.int64)[n_mesh_faces:]
    if len(caps) == 0 or not np.isfinite(np.asarray(hull.vertices)[n_mesh_vertices:]).all():
        return False
    if np.any((caps[:, 0] == caps[:, 1]) | (caps[:, 1] == caps[:, 2]) | (caps[:, 2] == caps[:, 0])):
        return False
    topo = edge_topology(caps, n)
    if np.any(topo.counts > 2) or (np.any(topo.counts == 2) and not topo.winding_consistent):
        return False
    # The caps' open edges, reversed, are the mesh's open edges.
    cap_open = topo.boundary_edges
    mesh_open = mesh_topology(mesh).boundary_edges
    if len(cap_open) != len(mesh_open):
        return False
    if not np.array_equal(np.sort(cap_open[:, 1] * n + cap_open[:, 0]), np.sort(mesh_open[:, 0] * n + mesh_open[:, 1])):
        return False
    # Chords between two of the mesh's vertices must not be edges of the mesh.
    a, b = np.divmod(topo.unique_keys[topo.counts == 2], n)
    on_mesh = (a < n_mesh_vertices) & (b < n_mesh_vertices)
    chords = a[on_mesh] * mesh_topology(mesh).n_vertices + b[on_mesh]
    return not bool(contains_sorted(mesh_topology(mesh).unique_keys, chords).any())


def match_loops(
    loops_e: list[np.ndarray], vertices_e: np.ndarray, loops_s: list[np.ndarray], vertices_s: np.ndarray, tol: float
) -> list[bool]:
    """Which loops of E are openings of S (same vertex positions within ``tol``)."""
    if not loops_s:
        return [False] * len(loops_e)

    s_pts = np.concatenate([vertices_s[l] for l in loops_s])
    tree = cKDTree(s_pts)
    result = []
    for loop in loops_e:
        d, _ = tree.query(vertices_e[loop])
        result.append(bool(np.mean(d <= tol) > 0.9))
    return result
