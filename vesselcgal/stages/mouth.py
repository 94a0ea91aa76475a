"""The mouth (paper §II-F): how the cavity reaches through S's openings, and its constants.

Above each opening cap of S a short "chimney" of nodes carries the cavity field
of the layer just below the cap (its *proxy* point, :data:`CHIMNEY_PROXY_CELLS`
under the cap), so the cavity solid crosses the cap transversally and the
boolean difference cuts the mouth open exactly where the cavity meets it. The
*shell guard* keeps the cavity :data:`SHELL_GUARD_CELLS` off S's own faces at
the mouth, so that it leaves a sliver of cap rather than cut S's rim. Cavity
parts that do not reach the mouth are enclosed voids and hold no liquid: they
are dropped.

:class:`VoxelMouth` builds all this on the dense grid, :class:`BandMouth` on the
block lattice with exact CGAL distances; both use the same rules and constants.
"""

from __future__ import annotations

import numpy as np
import trimesh
from scipy import ndimage

from .._native_loader import load_native
from ..blocks import BLOCK, LOCAL, LOCAL_CENTRE_CELLS, BlockCentreDistance, BlockLattice
from ..errors import BadInputError
from ..grid import Grid
from ..inputs import CappedSurfaces, VesselInputs
from ..memo import cached_value
from ..proxy import worth_a_proxy
from ..surface import Surface, default_threads, mesh_arrays
from ..topology import faces_meeting_box
from .distance import EXACT_BAND_CELLS, voxel_distance
from .inside import BandInside, parity_inside
from .offset import offset_field
from .thickness import k_at

#: Padding of the grid around S, in cells (room for the chimney and closure).
PAD_CELLS = 6
#: Height of the chimney above the opening caps, in cells.
CHIMNEY_CELLS = 3.0
#: Depth below the cap, in cells, of the point whose field a chimney node carries.
CHIMNEY_PROXY_CELLS = 1.5
#: Clearance of the cavity from S's faces around the mouth, in cells.
SHELL_GUARD_CELLS = 1.0
#: Band engine: chimney values are capped here, cavity and beyond the exact band (see BandMouth.values).
CHIMNEY_CAP_CELLS = EXACT_BAND_CELLS + 1.0
#: Sub-box margin around the caps, in cells, that holds every chimney and guard node.
_BOX_CELLS = int(CHIMNEY_CELLS) + 3

_NO_NODE = "no grid node lies above the mouth at this resolution; increase --resolution"


def opening_cap_frames(inputs: VesselInputs) -> tuple[np.ndarray, np.ndarray]:
    """Unit outward normal and centroid of each opening of S, (n, 3) each."""
    normals, centroids = [], []
    v = inputs.shell.vertices
    for loop in inputs.shell_loops:
        p = v[loop]
        c = p.mean(axis=0)
        # Loops run against the outward cap orientation (see topology.cap_loop).
        n = -np.cross(p - c, np.roll(p, -1, axis=0) - c).sum(axis=0)
        normals.append(n / np.linalg.norm(n))
        centroids.append(c)
    return np.asarray(normals), np.asarray(centroids)


def chimney_proxies(near_cap: np.ndarray, inputs: VesselInputs, h: float) -> np.ndarray:
    """The proxy (n, 3) of each chimney node: below its nearest cap point, against the nearest opening's normal.

    Taken along the opening's normal rather than towards the cap point, so that
    it is well defined for a node lying on the cap itself.
    """
    normals, centroids = opening_cap_frames(inputs)
    which = np.argmin(np.linalg.norm(near_cap[:, None, :] - centroids[None, :, :], axis=2), axis=1)
    return near_cap - CHIMNEY_PROXY_CELLS * h * normals[which]


def near_shell_margin(block_radius: float, h: float) -> float:
    """How far beyond the sub-box S's faces are kept for :class:`BandMouth`, mm.

    The stage asks S's distance at the sub-box's nodes and at the centres of
    the blocks that meet it (at most ``block_radius`` outside), and only
    compares it with at most ``block_radius`` plus the chimney's reach
    (:data:`CHIMNEY_CELLS`, beyond the guard's two cells). A distance below
    ``margin - block_radius`` is exact on the faces kept (its nearest point
    lies within the margin); those above it are not smaller than it. Two
    cells more than that need.
    """
    return 2.0 * block_radius + (CHIMNEY_CELLS + 2.0) * h


def near_shell_faces(shell: trimesh.Trimesh, lo: np.ndarray, hi: np.ndarray,
                     exterior: tuple | None = None) -> trimesh.Trimesh:
    """The faces of ``shell`` whose bounding boxes meet the box ``[lo, hi]`` (the vertex array shared).

    Every point of S within the box lies on one of them, so a point's distance
    to them is its distance to S wherever the nearest point of S is in the box.

    ``exterior``: ``(the S triangle each face of E is, E's proxy, its bound)``
    (see :func:`exterior_proxy`). Where every face of E is one of S's, S is E
    plus the triangles of S that E lacks (a handle), and E's proxy is E within
    its bound: E's proxy faces meeting the box grown by ten bounds and
    S's own faces there that E lacks serve instead (on a 1.9 M-face shell 232 k
    exact faces, whose distances took 0.6 s).
    """

    v = np.asarray(shell.vertices, dtype=np.float64)
    f = np.asarray(shell.faces, dtype=np.int64)
    near = faces_meeting_box(v, f, lo, hi)
    if exterior is not None:
        e_to_s, proxy, bound = exterior
        if len(e_to_s) and int(e_to_s.min()) >= 0:
            in_e = np.zeros(len(f), dtype=bool)
            in_e[e_to_s] = True
            pv, pf = np.asarray(proxy.vertices), np.asarray(proxy.faces)
            grow = 10.0 * bound  # a margin of ten bounds (the strict proxy's 2.5 tolerances)
            pf = pf[faces_meeting_box(pv, pf, lo - grow, hi + grow)]
            own = f[near & ~in_e]
            return trimesh.Trimesh(np.concatenate([pv, v]), np.concatenate([pf, own + len(pv)]), process=False)
    return trimesh.Trimesh(v, f[near], process=False)


def exterior_proxy(inputs: VesselInputs, hull: CappedSurfaces, h: float) -> tuple | None:
    """``(the S triangle each face of E is, E's own faces' proxy, its bound)`` for :func:`near_shell_faces`, or None.

    None unless E's proxy was made already (for the fields) and E's faces were
    matched against this S (by the self-intersection test of E).
    """

    proxy = hull.field_proxy("exterior", h, make=False)
    found = cached_value(inputs.exterior, "triangles_also_in") if inputs.exterior is not None else None
    if proxy is None or found is None or found[0] is not inputs.shell:
        return None
    return found[2], proxy.mesh, hull.field_proxy_bound("exterior", h)


def cap_side_inside(points: np.ndarray, near_cap: np.ndarray, normal: np.ndarray) -> np.ndarray:
    """Inside S's hull, for points nearer the opening's cap than S: on the cap's inner side at the nearest point.

    The segment from such a point to its nearest cap point meets neither S nor
    the cap, so the point is inside the hull exactly where the cap's inner
    side faces it. At a face's interior the segment lies along the face's
    normal, at an edge or corner within the normals of the faces there: with
    every cap face's normal less than 90 degrees from the opening's (see
    ``_cap_faces_up``), the sign against the opening's normal tells the side.
    Points on the cap count as inside, as ``Side_of_triangle_mesh`` counts them.
    """
    return np.einsum("ij,j->i", points - near_cap, normal) <= 0.0


def _cap_faces_up(cap_vertices: np.ndarray, cap_faces: np.ndarray, normal: np.ndarray) -> bool:
    """Whether every face of the cap turns less than 90 degrees from the opening's outward normal."""
    t = cap_vertices[cap_faces]
    n = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
    return bool(np.all(n @ normal > 0.0))


def _dense_own_hull(hull: CappedSurfaces) -> bool:
    """Whether S's hull is dense and not E's: its field proxy would be made for the mouth alone."""

    return worth_a_proxy(hull.shell_hull) and not hull.shell_hull_is_exterior_hull


class VoxelMouth:
    """Chimney and shell guard on the dense grid: flat node indices into it.

    Attributes
    ----------
    chimney_index : (n,) int
        Flat indices of the chimney nodes.
    chimney_sample : (3, n) float
        Their proxies in index space (for ``ndimage.map_coordinates``).
    guard_index, guard_values : (m,) int, (m,) float
        Nodes near S and the bound the cavity field takes there (distance to S minus the clearance).
    """

    def __init__(self, inputs: VesselInputs, hull: CappedSurfaces, grid: Grid):
        h = grid.spacing
        caps = hull.opening_caps
        box, sub = grid.sub_box(caps.bounds[0], caps.bounds[1], _BOX_CELLS)
        d_cap, near_cap = voxel_distance(caps.vertices, caps.faces, sub, return_nearest=True)
        d_shell = voxel_distance(inputs.shell.vertices, inputs.shell.faces, sub)
        inside_s = parity_inside(hull.shell_hull.vertices, hull.shell_hull.faces, sub)
        # It starts one cell below the cap: right under the cap the fields of E and
        # of I_in's top face cancel out (both ~ the distance to the cap) and voxel
        # noise would leave chips of wall there.
        chimney_sub = (d_cap < d_shell) & (d_cap <= CHIMNEY_CELLS * h) & (~inside_s | (d_cap < h))
        chimney = np.zeros(grid.shape, dtype=bool)
        chimney[box] = chimney_sub
        self.chimney_index = np.nonzero(chimney.ravel())[0]
        self.chimney_sample = grid.to_index_space(chimney_proxies(near_cap[chimney_sub], inputs, h)).T.copy()
        guard = d_shell - SHELL_GUARD_CELLS * h
        near = guard < h
        self.guard_index = np.ravel_multi_index(tuple((np.argwhere(near) + [b.start for b in box]).T), grid.shape)
        self.guard_values = guard[near]
        if len(self.chimney_index) == 0:
            raise BadInputError(_NO_NODE)

    def apply(self, field: np.ndarray, inside_e: np.ndarray, h: float) -> np.ndarray:
        """The cavity field: ``field`` inside B_inner (else -h), the chimney and the guard set, voids dropped."""
        chimney_values = ndimage.map_coordinates(field, self.chimney_sample, order=1, mode="nearest")
        g = np.where(inside_e, field, -h)
        g.ravel()[self.chimney_index] = chimney_values
        flat = g.ravel()
        flat[self.guard_index] = np.minimum(flat[self.guard_index], self.guard_values)
        # Keep only cavity parts that reach the mouth: enclosed voids hold no liquid.
        labels, n = ndimage.label(g > 0, structure=np.ones((3, 3, 3), dtype=bool))
        if n > 1:
            keep = np.unique(labels.ravel()[self.chimney_index])
            keep = keep[keep > 0]
            g[~np.isin(labels, keep)] = np.minimum(g[~np.isin(labels, keep)], -h)
        return g


def mouth_parts(cavity: trimesh.Trimesh, exterior_hull: Surface) -> trimesh.Trimesh:
    """The parts of a cavity mesh that pass through the mouth (enclosed voids hold no liquid)."""
    parts = cavity.split(only_watertight=False)
    if len(parts) > 1:
        keep = [p for p in parts if not exterior_hull.inside(p.vertices).all()]
        if keep:
            cavity = trimesh.util.concatenate(keep) if len(keep) > 1 else keep[0]
    return cavity


class BandMouth:
    """Chimney and shell guard on the block lattice, with exact CGAL distances.

    Attributes
    ----------
    proxy : (n, 3) float
        The chimney nodes' proxies.
    proxy_inside : (n,) bool
        Whether each proxy is in B_inner (outside it the chimney node is wall).
    chimney_pairs, guard_pairs : (blocks, local nodes, rows)
        Where the chimney's and the guard's values go in the block storage.
    guard_values : (m,) float32
    forced_blocks : (b,) int
        Blocks that hold chimney or guard nodes: always active.
    """

    def __init__(self, inputs: VesselInputs, hull: CappedSurfaces, grid: Grid, lattice: BlockLattice,
                 block_d: BlockCentreDistance, distance_surface: Surface, inside: BandInside):
        """The chimney's nodes (nearer the caps than S, in the sub-box about them), their proxies in the
        cavity, and the guard along S: everything of the mouth that does not depend on k, once."""
        lat, h = lattice, grid.spacing
        self.h, self.distance_surface = h, distance_surface
        #: The thickness model (None: one k), set by the engine: k at the proxies' heights.
        self.thickness = None
        caps = hull.opening_caps
        cv, cf = mesh_arrays(caps)
        box, sub = grid.sub_box(caps.bounds[0], caps.bounds[1], _BOX_CELLS)
        start = np.array([b.start for b in box])
        normals, centroids = opening_cap_frames(inputs)
        reach = CHIMNEY_CELLS * h
        # S's own distance and inside tests. Where S is dense they would need a proxy of S's hull made for
        # this stage alone (E's, which the fields measure, is another mesh), slower than all the rest of it:
        # with one opening, S's faces near the sub-box serve instead, exactly (see near_shell_faces), and a
        # node's side of the cap is read at its nearest cap point (see cap_side_inside).
        near_shell = len(centroids) == 1 and _dense_own_hull(hull) and _cap_faces_up(cv, cf, normals[0])
        if near_shell:
            lo = np.asarray(sub.origin) - near_shell_margin(lat.radius, h)
            hi = np.asarray(sub.origin) + (np.asarray(sub.shape) - 1) * h + near_shell_margin(lat.radius, h)
            shell, shell_hull = Surface(near_shell_faces(inputs.shell, lo, hi, exterior_proxy(inputs, hull, h)),
                                        closed=False), None
        else:
            # On their proxies where S is dense (see vesselcgal.proxy).
            shell = hull.field_proxy("shell", h) or Surface(inputs.shell, closed=False)
            shell_hull = hull.field_proxy("shell_hull", h) or Surface(hull.shell_hull, closed=True)
        rows, pts, in_hull = _nodes_near_the_caps(sub, cv, normals, centroids, reach, h, shell_hull)
        d_cap, near_cap = load_native().unsigned_distance(cv, cf, pts, default_threads(), True)
        near = d_cap <= reach
        rows, pts, d_cap, near_cap = rows[near], pts[near], d_cap[near], near_cap[near]
        if shell_hull is not None:
            in_hull = in_hull[near]
        # The shell's distance only decides where it may be below the cap's: bound it
        # from below by the distance at the node's block centre first.
        b_lo = start // BLOCK
        b_hi = np.minimum((start + np.asarray(sub.shape) - 1) // BLOCK, np.asarray(lat.shape) - 1)
        ranges = [np.arange(a, b + 1) for a, b in zip(b_lo, b_hi)]
        sub_blocks = np.ravel_multi_index(tuple(g.ravel() for g in np.meshgrid(*ranges, indexing="ij")), lat.shape)
        d_blk = np.full(lat.n_blocks, np.nan)
        d_blk[sub_blocks] = shell.distances(lat.centres(sub_blocks))
        node_idx = np.stack(np.unravel_index(rows, sub.shape), axis=1) + start
        blk = np.ravel_multi_index(tuple(np.minimum(node_idx // BLOCK, np.asarray(lat.shape) - 1).T), lat.shape)
        d_shell = d_blk[blk] - np.linalg.norm(pts - lat.centres(blk), axis=1)
        close = np.flatnonzero(d_shell <= d_cap)
        d_shell[close] = shell.distances(pts[close])
        if shell_hull is None:
            in_hull = cap_side_inside(pts, near_cap, normals[0])
        chim = (d_cap < d_shell) & (~in_hull | (d_cap < h))
        rows, near_cap = rows[chim], near_cap[chim]
        if len(rows) == 0:
            raise BadInputError(_NO_NODE)
        nodes = np.stack(np.unravel_index(rows, sub.shape), axis=1) + start
        proxy = self.proxy = chimney_proxies(near_cap, inputs, h)
        # Most proxies lie deep in the cavity (a wide mouth's middle), where the exact
        # distance is the AABB tree's slowest query and its value does not matter (see
        # values()): bound D_E from the proxy's block centre, query it lazily.
        proxy_blocks = self.proxy_blocks = lat.blocks_containing(proxy)
        self._proxy_lower = block_d.lower[proxy_blocks] - np.linalg.norm(proxy - lat.centres(proxy_blocks), axis=1)
        self._proxy_d = np.full(len(proxy), np.nan)
        self.proxy_inside = inside.points_inside(proxy, proxy_blocks)
        self.chimney_pairs = lat.blocks_of_nodes(nodes)

        self.guard_values, self.guard_pairs = _guard(grid, lat, sub, start, sub_blocks, d_blk, shell)
        self.forced_blocks = np.unique(np.concatenate([self.chimney_pairs[0], self.guard_pairs[0]]))

    def values(self, k: float) -> np.ndarray:
        """D(k) at the chimney's proxies, capped at CHIMNEY_CAP_CELLS (beyond the exact band).

        A capped value is cavity whatever its size, to Mesh_3 (which reads signs) and
        to the cell fractions; the cap makes the field the same whether a deep proxy's
        distance was queried (for an earlier, larger k) or not.
        """
        cap = CHIMNEY_CAP_CELLS * self.h
        # k at each proxy: one number, or the thickness model's at the proxy's height.
        kp = k_at(self.thickness, k, self.proxy[:, 2])
        known = np.flatnonzero(self._proxy_lower <= kp + cap)
        need = known[np.isnan(self._proxy_d[known])]
        if len(need):
            self._proxy_d[need] = self.distance_surface.distances(self.proxy[need])
        out = np.full(len(self._proxy_d), cap)
        out[known] = np.minimum(offset_field(self._proxy_d[known], kp if self.thickness is None else kp[known]), cap)
        return out

    def apply(self, g: np.ndarray, proxy_values: np.ndarray, row_of_block: np.ndarray) -> None:
        """Write the chimney (wall where its proxy is outside B_inner) and the guard into ``g``, in place."""
        proxy_values = np.where(self.proxy_inside, proxy_values, -self.h)
        blocks, local_nodes, proxy_rows = self.chimney_pairs
        g[row_of_block[blocks], local_nodes] = proxy_values[proxy_rows]
        blocks, local_nodes, guard_rows = self.guard_pairs
        rows = row_of_block[blocks]
        g[rows, local_nodes] = np.minimum(g[rows, local_nodes], self.guard_values[guard_rows])


def _nodes_near_the_caps(sub: Grid, cv: np.ndarray, normals: np.ndarray, centroids: np.ndarray, reach: float, h: float,
                         shell_hull: Surface | None) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """``(rows, points, inside the hull)`` of the sub-box's nodes that may be within ``reach`` of a cap.

    ``inside the hull`` is None without ``shell_hull`` (S is dense: the caller reads the side of the cap).
    """
    in_hull = None
    if len(centroids) == 1:
        # One cap lies in a slab about its plane: the distance to the slab bounds
        # the distance to the cap from below, so far layers need no query; nor do
        # nodes inside the hull that the slab puts a cell or more off the cap
        # (a chimney node inside the hull is within a cell of the cap).
        n0, c0 = normals[0], centroids[0]
        flat = float(np.abs((cv - c0) @ n0).max())
        x, y, z = ((axis - c0[a]) * n0[a] for a, axis in enumerate(sub.axes()))
        along = (x[:, None, None] + y[None, :, None] + z[None, None, :]).ravel()
        slab = np.abs(along) - flat
        tol = 1e-9 * h  # the sum's rounding: keep borderline nodes
        rows = np.flatnonzero(slab <= reach + tol)
        if shell_hull is not None:
            pts = sub.node_points(np.stack(np.unravel_index(rows, sub.shape), axis=1))
            in_hull = shell_hull.inside(pts)
            keep = ~in_hull | (slab[rows] < h + tol)
            rows, pts, in_hull = rows[keep], pts[keep], in_hull[keep]
        else:
            # A cell or more below the slab: inside by the cap's side (every cap point is less
            # far along the normal) and a cell or more off the cap, so never chimney.
            rows = rows[(along[rows] >= 0.0) | (slab[rows] < h + tol)]
            pts = sub.node_points(np.stack(np.unravel_index(rows, sub.shape), axis=1))
    else:
        pts = sub.all_points()
        rows = np.arange(len(pts))
        in_hull = shell_hull.inside(pts)
    return rows, pts, in_hull


def _guard(grid: Grid, lat: BlockLattice, sub: Grid, start: np.ndarray, sub_blocks: np.ndarray, d_blk: np.ndarray,
           shell: Surface) -> tuple[np.ndarray, tuple]:
    """``(values, pairs)`` of the guard: the sub-box's nodes within two cells of S, kept wall there."""
    h = grid.spacing
    # Guard: nodes of the sub-box within two cells of S (blocks near S first).
    guard_reach = (SHELL_GUARD_CELLS + 1.0) * h
    cand = sub_blocks[d_blk[sub_blocks] <= lat.radius + guard_reach]
    # Only the nodes the block-centre distance does not already put beyond reach.
    b, c = np.nonzero(d_blk[cand][:, None] - LOCAL_CENTRE_CELLS[None, :] * h < guard_reach + 1e-9 * h)
    gnodes = lat.corners(cand[b]) + LOCAL[c]
    inbox = np.all((gnodes >= start) & (gnodes < start + np.asarray(sub.shape)), axis=1)
    # Unique nodes by flat index (np.unique on rows is slow).
    big = np.asarray(lat.shape) * BLOCK + 1
    flat = np.unique(np.ravel_multi_index(tuple(gnodes[inbox].T), tuple(big)))
    gnodes = np.stack(np.unravel_index(flat, tuple(big)), axis=1)
    d_guard = shell.distances(grid.node_points(gnodes))
    keep = d_guard < guard_reach
    guard_values = (d_guard[keep] - SHELL_GUARD_CELLS * h).astype(np.float32)
    guard_pairs = lat.blocks_of_nodes(gnodes[keep])
    return guard_values, guard_pairs
