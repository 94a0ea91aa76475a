"""CGAL exact-geometry engine (the default), on a narrow band of blocks.

The same stages as the voxel reference, with exact geometry where it decides
the result and no dense r³ array anywhere:

* D_E is the CGAL AABB-tree distance to E, computed only at the nodes of the
  blocks that the zero set can cross (:mod:`vesselcgal.band`), refined lazily
  as k moves; every other block is one constant known from a Lipschitz bound;
* B_inner and the constraint signs come from ``Side_of_triangle_mesh``;
* holes are closed by ``PMP::triangulate_hole_polyline``; I_in / I_out are
  built by ``PMP::extrude_mesh`` and their signed distances taken at the nodes
  that the patch can reach;
* the cavity surface is meshed by CGAL Mesh_3 straight from the block-stored
  field (no marching cubes, no decimation) and subtracted from the capped
  shell by CGAL corefinement, which keeps S's triangles as they are.

The trees (E, B_inner, I) are built once. The surrogate V(k) is the
cell-fraction volume of the same node field: no mesh, milliseconds.
"""

from __future__ import annotations

import dataclasses
import math
import time

import numpy as np
import trimesh

from ..errors import BadInputError
from ..band import BLOCK, LOCAL, NODES, OWN, BandDistance, BlockCentreDistance, BlockLattice, grown
from ..connect import Connected, largest_mesh_part, subtract_cavity
from ..constraints import inner_patch_normals
from ..grid import Grid
from ..inputs import VesselInputs
from ..offset import offset_field
from ..volume import to_manifold
from .voxel import CHIMNEY_CELLS, PAD_CELLS, SHELL_GUARD_CELLS, opening_cap_frames

#: Half-width, in cells, of the band where node distances are exact. A cell
#: crossed by the zero set has its 8 corners within √3 cells of it.
EXACT_BAND_CELLS = 2.0
#: Chimney values are capped here: cavity, and beyond the exact band (see _chimney_values).
CHIMNEY_CAP_CELLS = EXACT_BAND_CELLS + 1.0
#: Mesh_3 facet criteria, in cells: size bound and distance bound.
FACET_SIZE_CELLS = 1.0  # at r = 100; it grows with r (see facet_size_cells)
FACET_DISTANCE_CELLS = 0.2
FACET_ANGLE_DEG = 25.0
#: A later build within this many cells of k of the last Mesh_3 build moves that
#: mesh's vertices onto the new isosurface instead of meshing again.
PROJECT_CELLS = 0.5


def _nearest_coarse() -> tuple[np.ndarray, np.ndarray]:
    near = np.clip(np.round(LOCAL / 4.0).astype(int) * 4, 0, BLOCK)
    flat = np.ravel_multi_index(tuple(near.T), (NODES,) * 3)
    return flat, np.linalg.norm(LOCAL - near, axis=1)


#: For every node of a block, its nearest node of the spacing-4 lattice and the distance in cells.
NEAREST_COARSE, NEAREST_COARSE_CELLS = _nearest_coarse()
#: Distance of each local node from its block's centre, in cells.
LOCAL_CENTRE_CELLS = np.linalg.norm(LOCAL - 0.5 * BLOCK, axis=1)
#: The same for the spacing-2 lattice (each odd coordinate rounded down).
EVEN_MASK = np.all(LOCAL % 2 == 0, axis=1)
NEAREST_EVEN = np.ravel_multi_index(tuple((LOCAL - LOCAL % 2).T), (NODES,) * 3)
NEAREST_EVEN_CELLS = np.linalg.norm(LOCAL % 2, axis=1)
COARSE_MASK = NEAREST_COARSE_CELLS == 0
COARSE_NODES = np.flatnonzero(COARSE_MASK)


def facet_size_cells(resolution: int) -> float:
    """Mesh_3's facet size bound in cells: one cell per 100 of r.

    The distance bound (0.2 cell) keeps the facets on the isosurface at every
    r; the size bound only caps the triangle count, which then stays about that
    of r = 100 instead of growing as r² (docs/ISOSURFACE.md measures the choice).
    """
    return FACET_SIZE_CELLS * max(1.0, resolution / 100.0)


def _native():
    from .._native_loader import load_native

    return load_native()


def default_threads() -> int:
    from .._native_loader import default_threads as threads

    return threads()


def _arrays(mesh: trimesh.Trimesh) -> tuple[np.ndarray, np.ndarray]:
    return np.ascontiguousarray(mesh.vertices, dtype=np.float64), np.ascontiguousarray(mesh.faces, dtype=np.int64)


class _Surface:
    """A mesh with its CGAL distance tree (and inside test when closed), built once."""

    def __init__(self, mesh: trimesh.Trimesh, closed: bool):
        n = _native()
        self.mesh = mesh
        v, f = _arrays(mesh)
        self.tree = n.DistanceTree(v, f)
        self.side = n.InsideTest(v, f) if closed else None

    def distances(self, points: np.ndarray) -> np.ndarray:
        return self.tree.distances(np.ascontiguousarray(points, dtype=np.float64), default_threads())

    def inside(self, points: np.ndarray) -> np.ndarray:
        return self.side.inside(np.ascontiguousarray(points, dtype=np.float64), default_threads())


class InnerPatchField:
    """Signed distances to I_in(k) and I_out(k), k-parametric, at the nodes near I.

    I_in(k) is I swept along its normals by k and I_out(k) against them by
    the local wall thickness minus k (plus 2 cells). For a node p with
    closest point q on I (n(q): the normal of q's triangle's vertex nearest
    to q), the height s = (p - q)·n(q) and the lateral excess l (> 0 beyond
    I's border) do not depend on k, so each solid's
    signed distance is a slab distance in s: computed once per node, then
    evaluated for any k in numpy. Full builds replace it near the solids'
    surfaces by exact distances to the ``PMP::extrude_mesh`` solids.
    """

    def __init__(self, engine: "CgalEngine"):
        self.engine = engine
        inner = engine.inner
        self.surface = _Surface(inner, closed=False)
        self.band = BandDistance(engine.lattice, self.surface.tree, threads=default_threads())
        self._normals = np.ascontiguousarray(engine.inner_normals, dtype=np.float64)
        self._walls = np.ascontiguousarray(engine.inner_wall, dtype=np.float64)
        self.min_wall = float(engine.inner_wall.min())
        # Aligned with ``band``'s slots: distance u to I, height s, lateral excess l
        # and wall at the foot, where ``done``.
        self.u = np.zeros((0, NODES**3), np.float32)
        self.s = np.zeros((0, NODES**3), np.float32)
        self.lateral = np.zeros((0, NODES**3), np.float32)
        self.wall = np.zeros((0, NODES**3), np.float32)
        self.done = np.zeros((0, NODES**3), bool)

    def _grow(self) -> None:
        cap = len(self.band.values)
        if cap > len(self.u):
            for name in ("u", "s", "lateral", "wall", "done"):
                setattr(self, name, grown(getattr(self, name), cap))

    def node_params(
        self, blocks: np.ndarray, d_lo: np.ndarray, d_hi: np.ndarray, k_lo: float, k_hi: float, reach_in: float, reach_out: float
    ):
        """(rows, cols, s, l, wall) of the nodes where I_in or I_out can change the field.

        D_E at the nodes of ``blocks`` lies in [d_lo, d_hi] (exact in the band,
        bounds elsewhere); the result holds for any k in [k_lo, k_hi]. I_in
        (a max) matters only where D(k) <= margin, on I's cavity side: D_E in
        [min wall - m, k + m]; I_out (a min) only where D(k) >= -margin: D_E >= k - m.
        A lower bound of the distance to I (``band``, exact near the larger
        reach) picks the candidates; CGAL closest points then give each its
        exact distance, height and foot, once.
        """
        eng, m = self.engine, self.engine.margin
        # Exact near the two reach levels: the lower bounds below then pick the candidates tightly.
        ub = self.band.ensure(blocks, max(reach_in, reach_out), max(reach_in, reach_out))
        self._grow()
        u_even = self.band.values[ub] - self.band.radius[ub]  # a lower bound of u
        use_in = (d_hi >= self.min_wall - m) & (d_lo <= k_hi + m) & (u_even <= reach_in)
        use_out = (d_hi >= k_lo - m) & (u_even <= reach_out)
        cand = use_in | use_out
        # Two passes. Behind I (its wall side) I_in binds only within the band of I
        # itself; so where the nearest node of the 2-cell lattice lies over I's
        # interior, deeper behind it than that band plus twice the gap, a node
        # that only I_in could need is left out.
        self._compute(eng, blocks, ub, cand & (EVEN_MASK[None, :] | use_out))
        h = eng.h
        s_near, l_near = self.s[ub][:, NEAREST_EVEN], self.lateral[ub][:, NEAREST_EVEN]
        behind = (s_near < -(m + 0.5 * h + 2.0 * NEAREST_EVEN_CELLS.max() * h)) & (l_near == 0)
        behind &= self.done[ub][:, NEAREST_EVEN]
        self._compute(eng, blocks, ub, cand & ~(behind & use_in & ~use_out))
        u, done = self.u[ub], self.done[ub]
        keep = cand & done & ((use_in & (u <= reach_in)) | (use_out & (u <= reach_out)))
        r, c = np.nonzero(keep)
        sl = ub[r]
        return r, c, self.s[sl, c].astype(np.float64), self.lateral[sl, c].astype(np.float64), self.wall[sl, c].astype(np.float64)

    def _compute(self, eng, blocks: np.ndarray, ub: np.ndarray, want: np.ndarray) -> None:
        """Distance, height, lateral excess and wall at the wanted nodes not computed yet."""
        # Native: node positions from the block lattice, results in place.
        lat = eng.lattice
        self.surface.tree.heights_nodes(
            np.ascontiguousarray(blocks, dtype=np.int64), np.ascontiguousarray(ub, dtype=np.int64),
            np.ascontiguousarray(want), np.asarray(lat.shape, dtype=np.int64), np.asarray(eng.grid.origin), eng.h,
            BLOCK, self._normals, self._walls, self.u, self.s, self.lateral, self.wall, self.done, default_threads(),
        )

    @staticmethod
    def slab(s: np.ndarray, lateral: np.ndarray, lo: np.ndarray | float, hi: np.ndarray | float) -> np.ndarray:
        """Signed distance to the sweep of I between heights lo < hi (negative inside)."""
        e = np.maximum(lo - s, s - hi)
        return np.where(lateral > 0, np.sqrt(lateral**2 + np.maximum(e, 0.0) ** 2), e)


def _closed_manifold(mesh: trimesh.Trimesh) -> bool:
    """Every edge in two faces, no two vertices at one point, and manifold3d accepts it.

    CGAL writes a non-manifold Mesh_3 complex out by splitting its
    non-manifold vertices and edges into coincident copies: those are what
    the second test finds.
    """
    from ..checks import edge_use_counts, has_coincident_vertices

    if len(mesh.faces) == 0 or not np.all(edge_use_counts(mesh.faces) == 2):
        return False
    if has_coincident_vertices(mesh.vertices):
        return False
    try:
        to_manifold(mesh)
    except Exception:  # manifold3d refuses: not a 2-manifold
        return False
    return True


def exact_signed_distance(solid: _Surface, points: np.ndarray) -> np.ndarray:
    """Signed distance to a closed solid (negative inside), CGAL AABB tree + Side_of_triangle_mesh."""
    d = solid.distances(points)
    return np.where(solid.inside(points), -d, d)


class CorefinedVessel:
    """A full build: volume and manifold from manifold3d, mesh from CGAL when asked.

    ``mesh()`` runs the CGAL corefinement once, so only the build that is
    output pays for it; the volume of the two booleans agrees to rounding.
    """

    def __init__(self, engine: "CgalEngine", cavity: trimesh.Trimesh, approx: Connected):
        self._engine, self._cavity, self._approx = engine, cavity, approx
        self._exact: Connected | None = None

    @property
    def manifold(self):
        return self._approx.manifold

    @property
    def volume_mm3(self) -> float:
        return self._approx.volume_mm3

    @property
    def dropped_components(self) -> int:
        return (self._exact or self._approx).dropped_components

    @property
    def dropped_volume_mm3(self) -> float:
        return (self._exact or self._approx).dropped_volume_mm3

    def mesh(self) -> trimesh.Trimesh:
        if self._exact is None:
            self._exact = self._engine.corefine(self._cavity)
        return self._exact.mesh()


class CgalEngine:
    """Exact-geometry engine; ``surrogate(k)`` is cheap, ``build(k)`` is the full mesh.

    Parameters
    ----------
    inputs : VesselInputs
    resolution : int
        Cells along the longest side of S's bounding box (the paper's r).
    """

    name = "cgal"

    def __init__(self, inputs: VesselInputs, resolution: int):
        self.timings: dict[str, float] = {}
        t = time.perf_counter()
        inputs = dataclasses.replace(inputs, cap_method="cgal")
        self.inputs = inputs
        self.resolution = int(resolution)
        lo, hi = inputs.shell.bounds
        self.grid = grid = Grid.around(lo, hi, resolution, PAD_CELLS)
        self.lattice = lat = BlockLattice(grid)
        h = self.h = grid.spacing
        self.margin = EXACT_BAND_CELLS * h
        self.distance_surface = _Surface(inputs.distance_surface, closed=False)
        self.band = BandDistance(lat, self.distance_surface.tree, headroom=0.5 * h, threads=default_threads())
        centres = lat.centres()
        #: D_E at block centres, exact near the offset of the k asked (see _block_bounds).
        self.block_d = BlockCentreDistance(lat, self.distance_surface.distances)
        self._tick("distance_field", t)

        t = time.perf_counter()
        self.exterior_hull = _Surface(inputs.exterior_hull, closed=True)
        shell_hull = self.shell_hull_mesh = inputs.shell_hull  # a property that caps anew: once
        self._hull_arrays = _arrays(shell_hull)
        self.shell_hull = to_manifold(shell_hull, what="shell S with its openings capped")
        self.hull_volume = float(self.shell_hull.volume())
        # A block farther from B_inner's boundary than its half-diagonal is all on one side.
        self.block_inside = self.exterior_hull.inside(centres)
        hull_d = BlockCentreDistance(lat, self.exterior_hull.distances)
        hull_d.exact_where(hull_d.lower <= lat.radius + h)
        self.block_mixed = hull_d.exact & (hull_d.upper <= lat.radius)
        caps = _Surface(inputs.opening_caps, closed=False)
        self.block_near_cap = caps.distances(centres) <= lat.radius + 2 * math.sqrt(3.0) * h
        self._node_inside = np.zeros((0, NODES**3), dtype=bool)
        self._node_inside_done = np.zeros((0, NODES**3), dtype=bool)
        #: Per slot: every node with D_E >= this has been tested (inf: none, -inf: uniform block).
        self._inside_floor = np.zeros(0)
        inner_blocks = self.block_inside | self.block_mixed
        if inner_blocks.any():
            # The deepest centre: only blocks whose bound reaches the best lower bound can hold it.
            bd = self.block_d
            bd.exact_where(inner_blocks & (bd.upper >= bd.lower[inner_blocks].max()))
            self.k_max = float(bd.upper[inner_blocks & bd.exact].max() + lat.radius)
        else:
            self.k_max = h
        self._tick("inside_mask", t)

        t = time.perf_counter()
        self._setup_mouth()
        self._tick("openings", t)

        t = time.perf_counter()
        self.inner = inputs.inner
        self.block_inner_d = None
        if self.inner is not None:
            self.inner_normals = inner_patch_normals(self.inner)
            self._inner_arrays = _arrays(self.inner)
            # Exact local wall thickness at I.
            self.inner_wall = self.distance_surface.distances(self.inner.vertices)
            self.inner_field = InnerPatchField(self)
            #: Distance to I at block centres, exact within reach of the k asked (see _block_bounds).
            self.block_inner_d = BlockCentreDistance(lat, self.inner_field.surface.distances)
            # A lower bound of each chimney proxy's distance to I, from its block's centre.
            proxy_blocks = lat.blocks_containing(self.chimney_proxy)
            in_proxy = np.zeros(lat.n_blocks, dtype=bool)
            in_proxy[proxy_blocks] = True
            self.block_inner_d.exact_where(in_proxy)
            centre_gap = np.linalg.norm(self.chimney_proxy - centres[proxy_blocks], axis=1)
            self.chimney_proxy_inner_lower = self.block_inner_d.lower[proxy_blocks] - centre_gap
        self._tick("constraints_setup", t)
        self.connect_method = "cgal-corefinement"
        #: (k, exact) -> (blocks, node values, constant per block, their band slots).
        self._fields: dict[tuple, tuple] = {}
        self._last_mesh3: tuple | None = None
        self._constraint_window: tuple | None = None
        #: Cavity meshes made by Mesh_3, and by moving the last one's vertices.
        self.isosurface_runs = 0
        self.projections = 0
        #: Mesh_3 runs redone with its manifold() criterion (the first output was not a 2-manifold).
        self.manifold_reruns = 0

    def _tick(self, stage: str, t0: float) -> None:
        self.timings[stage] = self.timings.get(stage, 0.0) + time.perf_counter() - t0

    # --- the mouth: chimney above the caps and the guard along S ------------------------------
    def _setup_mouth(self) -> None:
        """Nodes above each opening cap that carry the cavity through it, and the shell guard.

        As in the voxel engine: a chimney node takes the cavity field 1.5 cells
        below the cap (its "proxy" point), so the cavity crosses the cap
        transversally; the guard keeps the cavity a cell off S's own faces.
        """
        inputs, grid, lat, h = self.inputs, self.grid, self.lattice, self.h
        caps = inputs.opening_caps
        cv, cf = _arrays(caps)
        box, sub = grid.sub_box(caps.bounds[0], caps.bounds[1], int(CHIMNEY_CELLS) + 3)
        start = np.array([b.start for b in box])
        normals, centroids = opening_cap_frames(inputs)
        reach = CHIMNEY_CELLS * h
        shell = _Surface(inputs.shell, closed=False)
        shell_hull = _Surface(self.shell_hull_mesh, closed=True)
        if len(centroids) == 1:
            # One cap lies in a slab about its plane: the distance to the slab bounds
            # the distance to the cap from below, so far layers need no query; nor do
            # nodes inside the hull that the slab puts a cell or more off the cap
            # (a chimney node inside the hull is within a cell of the cap).
            n0, c0 = normals[0], centroids[0]
            flat = float(np.abs((cv - c0) @ n0).max())
            x, y, z = ((axis - c0[a]) * n0[a] for a, axis in enumerate(sub.axes()))
            slab = (np.abs(x[:, None, None] + y[None, :, None] + z[None, None, :]) - flat).ravel()
            tol = 1e-9 * h  # the sum's rounding: keep borderline nodes
            rows = np.flatnonzero(slab <= reach + tol)
            pts = sub.node_points(np.stack(np.unravel_index(rows, sub.shape), axis=1))
            inside = shell_hull.inside(pts)
            keep = ~inside | (slab[rows] < h + tol)
            rows, pts, inside = rows[keep], pts[keep], inside[keep]
        else:
            pts = sub.all_points()
            rows = np.arange(len(pts))
            inside = shell_hull.inside(pts)
        d_cap, near_cap = _native().unsigned_distance(cv, cf, pts, default_threads(), True)
        near = d_cap <= reach
        rows, pts, d_cap, near_cap, inside_near = rows[near], pts[near], d_cap[near], near_cap[near], inside[near]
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
        chim = (d_cap < d_shell) & (~inside_near | (d_cap < h))
        rows, near_cap = rows[chim], near_cap[chim]
        if len(rows) == 0:
            raise BadInputError("no grid node lies above the mouth at this resolution; increase --resolution")
        nodes = np.stack(np.unravel_index(rows, sub.shape), axis=1) + start
        p = near_cap
        which = np.argmin(np.linalg.norm(p[:, None, :] - centroids[None, :, :], axis=2), axis=1)
        proxy = p - 1.5 * h * normals[which]
        self.chimney_proxy = proxy
        # Most proxies lie deep in the cavity (a wide mouth's middle), where the exact
        # distance is the AABB tree's slowest query and its value does not matter (see
        # _chimney_values): bound D_E from the proxy's block centre, query it lazily.
        pb = lat.blocks_containing(proxy)
        self.chimney_proxy_lower = self.block_d.lower[pb] - np.linalg.norm(proxy - lat.centres(pb), axis=1)
        self.chimney_proxy_d = np.full(len(proxy), np.nan)
        # A block off B_inner's boundary by more than its half-diagonal is all on one side.
        self.chimney_proxy_inside = self.block_inside[pb].copy()
        mixed = np.flatnonzero(self.block_mixed[pb])
        self.chimney_proxy_inside[mixed] = self.exterior_hull.inside(proxy[mixed])
        self.chimney_pairs = lat.blocks_of_nodes(nodes)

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
        self.guard_values = (d_guard[keep] - SHELL_GUARD_CELLS * h).astype(np.float32)
        self.guard_pairs = lat.blocks_of_nodes(gnodes[keep])
        self.forced_blocks = np.unique(np.concatenate([self.chimney_pairs[0], self.guard_pairs[0]]))

    def _chimney_values(self, k: float) -> np.ndarray:
        """D(k) at the chimney's proxies, capped at CHIMNEY_CAP_CELLS (beyond the exact band).

        A capped value is cavity whatever its size, to Mesh_3 (which reads signs) and
        to the cell fractions; the cap makes the field the same whether a deep proxy's
        distance was queried (for an earlier, larger k) or not.
        """
        cap = CHIMNEY_CAP_CELLS * self.h
        known = np.flatnonzero(self.chimney_proxy_lower <= k + cap)
        need = known[np.isnan(self.chimney_proxy_d[known])]
        if len(need):
            self.chimney_proxy_d[need] = self.distance_surface.distances(self.chimney_proxy[need])
        out = np.full(len(self.chimney_proxy_d), cap)
        out[known] = np.minimum(offset_field(self.chimney_proxy_d[known], k), cap)
        return out

    # --- the cavity field on the active blocks --------------------------------------------------
    def _out_depth(self, k: float, wall: np.ndarray | None = None) -> np.ndarray:
        """Depth of I_out at walls ``wall`` (default: at I's vertices).

        I_out reaches from I to the offset wall, else a floor patch thicker than k floats free.
        """
        return np.maximum((self.inner_wall if wall is None else wall) - k, 0.0) + 2.0 * self.h

    def _inner_reach(self, k: float) -> float:
        """How far from I the constraint solids reach for wall offset k."""
        return max(k, float(self._out_depth(k).max()))

    def active_blocks(self, k: float) -> np.ndarray:
        lat, m = self.lattice, self.margin
        r = lat.radius
        self._block_bounds(k)
        lo, hi = self.block_d.lower, self.block_d.upper
        outside = ~self.block_inside & ~self.block_mixed
        # Exact where the interval does not settle it (_block_bounds), so these are
        # the tests on the exact centre distances.
        near = (hi >= k - r - m) & (lo <= k + r + m)
        near |= self.block_mixed & (hi + r >= k - m)
        if self.inner is not None:
            near |= self.block_inner_d.lower <= r + self._inner_reach(k) + m
        act = near & ~outside
        act[self.forced_blocks] = True
        return np.flatnonzero(act)

    def _block_bounds(self, k: float) -> None:
        """Exact centre distances wherever a block's bounds leave a test for this k open.

        Tests of D_E against k ± (half-diagonal + margin), and of the distance to I
        against the reach of the constraints (all within one cell of these).
        """
        lat, m, h = self.lattice, self.margin, self.h
        r = lat.radius
        bd = self.block_d
        bd.exact_where((bd.upper >= k - r - m - h) & (bd.lower <= k + r + m + h))
        if self.inner is not None:
            bi = self.block_inner_d
            bi.exact_where(bi.lower <= r + self._inner_reach(k) + 2 * m + h)

    def _inside_of(self, blocks: np.ndarray, slots: np.ndarray, k: float) -> None:
        """B_inner at the nodes of ``blocks`` (rows ``slots`` of ``_node_inside``), tested where the node could be cavity."""
        cap = len(self.band.values)
        if len(self._node_inside) < cap:
            n = len(self._inside_floor)
            self._node_inside, self._node_inside_done = grown(self._node_inside, cap), grown(self._node_inside_done, cap)
            self._inside_floor = grown(self._inside_floor, cap)
            self._inside_floor[n:] = np.inf
        # Below k - margin a node is wall whichever side of B_inner it is on
        # (unless I_in reaches there: it carves from the thinnest wall at I on).
        m = self.margin
        floor = np.full(len(blocks), k - 2 * m)
        if self.inner is not None:
            reach = self.lattice.radius + self._inner_reach(k) + 2 * m
            near_i = np.flatnonzero(self.block_inner_d.lower[blocks] <= reach)
            # Walls at I of at least k - 2m put the floor at k - 4m; where a thinner
            # one (e.g. at the rim) is within reach, at the thinnest wall.
            floor[near_i] = k - 4 * m
            thin = self.inner_wall < k - 2 * m
            if thin.any() and len(near_i):
                from scipy.spatial import cKDTree

                gap, _ = cKDTree(self.inner.vertices[thin]).query(
                    self.lattice.centres(blocks[near_i]), k=1, distance_upper_bound=reach
                )
                floor[near_i[np.isfinite(gap)]] = min(k, float(self.inner_wall[thin].min())) - 2 * m
        mixed = self.block_mixed[blocks]
        fresh = ~mixed & (self._inside_floor[slots] > -np.inf)
        self._node_inside[slots[fresh]] = self.block_inside[blocks[fresh]][:, None]
        self._inside_floor[slots[fresh]] = -np.inf
        # Only the mixed blocks whose tested depth does not reach this floor yet.
        todo = np.flatnonzero(mixed & (floor < self._inside_floor[slots]))
        if len(todo):
            st = slots[todo]
            # A node left out of the exact band by its bounds may still be above the floor.
            need = ~self._node_inside_done[st] & (self.band.values[st] + self.band.radius[st] >= floor[todo, None])
            # The coarse lattice first; a node farther from E than from its nearest
            # coarse node is on that node's side (no surface between them). Near
            # the opening caps, which D_E does not see, every node is tested.
            need[:, COARSE_NODES] |= ~self._node_inside_done[st][:, COARSE_NODES]
            self._test_inside(blocks[todo], st, need & COARSE_MASK[None, :])
            lower = self.band.values[st] - self.band.radius[st]
            follows = (lower > NEAREST_COARSE_CELLS[None, :] * self.h) & ~self.block_near_cap[blocks[todo], None]
            follows &= need & ~COARSE_MASK[None, :]
            r, c = np.nonzero(follows)
            self._node_inside[st[r], c] = self._node_inside[st[r], NEAREST_COARSE[c]]
            self._node_inside_done[st[r], c] = True
            self._test_inside(blocks[todo], st, need & ~follows & ~COARSE_MASK[None, :])
            self._inside_floor[st] = floor[todo]
        # Nodes never tested are below every floor asked so far: wall, False is right.

    def _test_inside(self, blocks: np.ndarray, slots: np.ndarray, need: np.ndarray) -> None:
        # Native: node positions from the block lattice, results written in place.
        lat = self.lattice
        self.exterior_hull.side.test_nodes(
            np.ascontiguousarray(blocks, dtype=np.int64), np.ascontiguousarray(slots, dtype=np.int64),
            np.ascontiguousarray(need), np.asarray(lat.shape, dtype=np.int64), np.asarray(self.grid.origin),
            self.h, BLOCK, self._node_inside, self._node_inside_done, default_threads(),
        )

    def _constraint_solids(self, k: float) -> tuple[_Surface, _Surface]:
        n = _native()
        v, f = self._inner_arrays
        solids = []
        for offsets in (self.inner_normals * k, self.inner_normals * -self._out_depth(k)[:, None]):
            sv, sf = n.extrude(v, f, np.ascontiguousarray(offsets, dtype=np.float64))
            solids.append(_Surface(trimesh.Trimesh(sv, sf, process=False), closed=True))
        return solids[0], solids[1]

    def _apply_constraints(self, k, blocks, row_of_block, slots, g, proxy, exact: bool):
        """Eq. 3, D_new = max(min(D(k), D_out), -D_in), at the nodes I can reach."""
        lat, m = self.lattice, self.margin
        win = self._constraint_window
        if win is None or not (win[0] <= k <= win[1]):
            win = self._constraint_window = self._constraint_nodes(k, blocks, slots, g)
        _, _, near_blocks, cols, s_, l_, wall, fixed_blocks, fixed_cols, fixed_values = win
        # Nodes whose sign the constraints decide, far from zero for the whole window.
        rows = row_of_block[fixed_blocks]
        ok = rows >= 0
        g[rows[ok], fixed_cols[ok]] = fixed_values[ok]
        rows = row_of_block[near_blocks]
        ok = rows >= 0
        rows, cols, s_, l_, wall = rows[ok], cols[ok], s_[ok], l_[ok], wall[ok]
        if len(rows) == 0:
            return g, proxy
        sd_in = InnerPatchField.slab(s_, l_, 0.0, k)
        sd_out = InnerPatchField.slab(s_, l_, -self._out_depth(k, wall), 0.0)
        if exact:
            # Near the solids' surfaces, exact distances to the PMP::extrude_mesh solids.
            i_in, i_out = self._constraint_solids(k)
            pts = None
            g_rows = g[rows, cols]
            # Only where the result can be near zero: a max with I_in where D(k) is
            # not already above the band, a min with I_out where it is not below it.
            for sd, solid, matters in ((sd_in, i_in, g_rows <= m), (sd_out, i_out, g_rows >= -m)):
                near = np.flatnonzero((np.abs(sd) <= m) & matters)
                if len(near):
                    if pts is None:
                        pts = lat.node_points(blocks[rows], cols)
                    sd[near] = exact_signed_distance(solid, pts[near])
            # The chimney's proxies too (the surrogate leaves them unconstrained),
            # those the solids can reach: farther than reach + m from I, both
            # solids are beyond the band and leave the proxy's side unchanged.
            reach = self._inner_reach(k) + m
            near = np.flatnonzero(self.chimney_proxy_inner_lower <= reach)
            if len(near):
                pts = self.chimney_proxy[near]
                p_in, p_out = exact_signed_distance(i_in, pts), exact_signed_distance(i_out, pts)
                proxy[near] = np.maximum(np.minimum(proxy[near], p_out), -p_in)
        g[rows, cols] = np.maximum(np.minimum(g[rows, cols], sd_out), -sd_in)
        return g, proxy

    def _constraint_nodes(self, k, blocks, slots, g) -> tuple:
        """The nodes where I_in / I_out matter for every offset within half a cell of k.

        The field and each constraint are 1-Lipschitz in k, so from their
        values at k: a node where neither constraint can bind within the
        window, or whose value they leave beyond the band on the same side, is
        dropped; one whose constrained value can be within the exact band is
        evaluated per k (slab distances); one the constraints push across zero,
        or into the band, but that stays beyond it takes its value at k (only
        its sign and being beyond the band matter).
        """
        lat, m, h = self.lattice, self.margin, self.h
        pad = 0.5 * h
        k_lo, k_hi = k - pad, k + pad
        depth = float(self._out_depth(k_lo).max())
        reach = max(k_hi, depth) + m
        sel = np.flatnonzero(self.block_inner_d.lower[blocks] <= lat.radius + reach)
        # Outside B_inner the field is -h whatever the constraints say.
        st = slots[sel]
        inside = self._node_inside[st]
        v, rad = self.band.values[st], self.band.radius[st]
        d_lo, d_hi = np.where(inside, v - rad, -np.inf), np.where(inside, v + rad, -np.inf)
        r_, c_, s_, l_, w_ = self.inner_field.node_params(blocks[sel], d_lo, d_hi, k_lo, k_hi, k_hi + m, depth + m)
        rows = sel[r_]
        g_k = g[rows, c_].astype(np.float64)
        sd_in = InnerPatchField.slab(s_, l_, 0.0, k)
        sd_out = InnerPatchField.slab(s_, l_, -self._out_depth(k, w_), 0.0)
        value = np.maximum(np.minimum(g_k, sd_out), -sd_in)
        # Each term moves by at most pad over the window.
        inactive = (sd_out - g_k >= 2 * pad) & (g_k + sd_in >= 2 * pad)
        beyond = m + pad
        same = (np.sign(value) == np.sign(g_k)) & (np.abs(g_k) > beyond) & (np.abs(value) > beyond)
        near = (np.abs(value) <= beyond) & ~inactive
        fixed = ~near & ~same & ~inactive
        nb = blocks[rows]
        return (k_lo, k_hi, nb[near], c_[near], s_[near], l_[near], w_[near],
                nb[fixed], c_[fixed], value[fixed].astype(np.float32))

    def field(self, k: float, exact: bool = False) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The cavity field for wall offset k: (active blocks, their node values, constant per block).

        ``exact``: constraint distances near the solids from the extruded
        meshes (full builds) rather than the k-parametric ones (surrogate).

        Positive in the cavity. Node values are (n, NODES³) float32; inactive
        blocks take ``constant`` (+h cavity, -h wall or outside).
        """
        return self._field(k, exact)[:3]

    def _field(self, k: float, exact: bool = False) -> tuple:
        """:meth:`field` and the blocks' band slots (rows of D_E and B_inner), cached for the last few (k, exact)."""
        if (k, exact) in self._fields:
            return self._fields[(k, exact)]
        lat, h, m = self.lattice, self.h, self.margin
        t = time.perf_counter()
        blocks = self.active_blocks(k)
        slots = self.band.ensure(blocks, k - m, k + m)
        self._tick("distance_field", t)
        t = time.perf_counter()
        self._inside_of(blocks, slots, k)
        self._tick("inside_mask", t)
        t = time.perf_counter()
        # Straight from the slot-stored D_E and B_inner. One thread: writing a fresh
        # array is bound by page faults, which a second thread only contends for.
        g = _native().offset_values(self.band.values, self._node_inside, slots, k, -h, 1)
        self._tick("offset", t)
        t = time.perf_counter()
        row_of_block = np.full(lat.n_blocks, -1, dtype=np.int64)
        row_of_block[blocks] = np.arange(len(blocks))
        proxy = self._chimney_values(k)
        if self.inner is not None:
            g, proxy = self._apply_constraints(k, blocks, row_of_block, slots, g, proxy, exact)
        self._tick("constraints", t)
        t = time.perf_counter()
        proxy = np.where(self.chimney_proxy_inside, proxy, -h)
        pb, pl, pr = self.chimney_pairs
        g[row_of_block[pb], pl] = proxy[pr]
        gb, gl, gr = self.guard_pairs
        rows = row_of_block[gb]
        g[rows, gl] = np.minimum(g[rows, gl], self.guard_values[gr])
        constant = np.full(lat.n_blocks, -h, dtype=np.float32)
        deep = ~self.block_mixed & self.block_inside & (self.block_d.lower - lat.radius > k + m)
        constant[deep] = h
        self._tick("cavity_mask", t)
        out = self._fields[(k, exact)] = (blocks, g, constant, slots)
        # A few fields: the projection of a build reads the last exact one and two surrogate ones.
        for key in list(self._fields)[:-4]:
            del self._fields[key]
        return out

    # --- volumes ------------------------------------------------------------------------------
    def surrogate(self, k: float) -> float:
        """Cheap V(k) in mm³: the shell minus the cell-fraction volume of the cavity field."""
        blocks, g, constant, slots = self._field(k)
        t = time.perf_counter()
        h = self.h
        # Inside B_inner only: the chimney above the mouth is not part of the vessel. (Nodes
        # tested later can only turn inside where g was set as outside, -h: fraction 0 either way.)
        frac = _native().cavity_fractions(g, self._node_inside, slots, OWN, h, default_threads())
        deep = constant > 0
        deep[blocks] = False
        cavity = h**3 * (math.fsum(frac) + BLOCK**3 * int(deep.sum()))
        self._tick("surrogate", t)
        return self.hull_volume - cavity

    def build(self, k: float) -> CorefinedVessel:
        """The full vessel for wall offset k: Mesh_3 cavity, CGAL corefinement with the shell."""
        last = self._last_mesh3
        cavity = None
        if last is not None and abs(k - last[0]) <= PROJECT_CELLS * self.h:
            cavity = self.project_cavity(k)
        if cavity is None:
            blocks, g, constant = self.field(k, exact=True)
            t = time.perf_counter()
            cavity = self.mesh_cavity(blocks, g, constant)
            self._tick("isosurface", t)
            self._last_mesh3 = (k, cavity, self._tables(blocks, g, constant))
            self.isosurface_runs += 1
        t = time.perf_counter()
        # V(k) from manifold3d's exact boolean (a fraction of CGAL's time, the same
        # volume); CGAL's corefinement makes the output mesh, for the build kept only.
        result = CorefinedVessel(self, cavity, subtract_cavity(self.shell_hull, cavity))
        self._tick("connect_repair", t)
        return result

    def corefine(self, cavity: trimesh.Trimesh) -> Connected:
        """Capped shell minus cavity by CGAL corefinement, which keeps S's triangles as they are."""
        t = time.perf_counter()
        hv, hf = self._hull_arrays
        try:
            v, f = _native().difference(hv, hf, cavity.vertices, cavity.faces)
            result = largest_mesh_part(trimesh.Trimesh(v, f, process=False), what="CGAL corefinement result")
            self.connect_method = "cgal-corefinement"
        except ValueError:
            # Corefinement's precondition: no self-intersections in either operand.
            # Scans can violate it; manifold3d's booleans are robust to that.
            result = subtract_cavity(self.shell_hull, cavity)
            self.connect_method = "manifold3d-boolean"
        self._tick("connect_repair", t)
        return result

    def _tables(self, blocks: np.ndarray, g: np.ndarray, constant: np.ndarray) -> tuple:
        """A field as the native block view wants it: (slot, constant, values)."""
        lat = self.lattice
        slot = np.full(lat.n_blocks, -1, dtype=np.int32)
        slot[blocks] = np.arange(len(blocks), dtype=np.int32)
        return slot.reshape(lat.shape), constant.reshape(lat.shape), g.reshape(len(blocks), NODES, NODES, NODES)

    def _sample(self, tables: tuple, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return _native().sample_blocks(*tables, np.asarray(self.grid.origin), self.h,
                                       np.ascontiguousarray(points, dtype=np.float64), default_threads())

    def project_cavity(self, k: float) -> trimesh.Trimesh | None:
        """The last Mesh_3 cavity with its vertices moved onto the isosurface of wall offset k.

        For a small change of k the surface moves but its triangulation need
        not change: two secant steps along each vertex normal, with the field
        at k taken as the exact field of the last build plus the change of the
        k-parametric field between the two offsets. None when the moved
        surface would cross itself.
        """
        t = time.perf_counter()
        k1, cavity, exact1 = self._last_mesh3
        model1 = self._tables(*self.field(k1))
        model2 = self._tables(*self.field(k))
        p = np.asarray(cavity.vertices, dtype=np.float64).copy()
        # No vertex needs to move much farther than the offset changed.
        limit = max(2.0 * abs(k - k1), 0.05 * self.h)
        # Along the mesh's vertex normals (smooth across the sharp edges of the
        # cavity, where the field's gradient jumps), a secant step per pass.
        normal = np.asarray(cavity.vertex_normals, dtype=np.float64)
        offset = np.zeros(len(p))
        for _ in range(2):
            q = p + offset[:, None] * normal
            g1, grad = self._sample(exact1, q)
            value = g1 + self._sample(model2, q)[0] - self._sample(model1, q)[0]
            slope = (grad * normal).sum(axis=1)  # the field grows inward: slope < 0
            step = np.where(slope < -0.2, -value / np.minimum(slope, -0.2), 0.0)
            offset = np.clip(offset + step, -limit, limit)
        p = p + offset[:, None] * normal
        self._tick("isosurface", t)
        moved = trimesh.Trimesh(p, cavity.faces, process=False)
        # Where the field has kinks (constraint edges, the mouth) the moved
        # triangles could cross: then mesh again rather than return a bad mesh.
        if len(_native().self_intersections(p, np.asarray(cavity.faces, dtype=np.int64), 1)):
            return None
        self.projections += 1
        return moved

    def mesh_cavity(self, blocks: np.ndarray, g: np.ndarray, constant: np.ndarray) -> trimesh.Trimesh:
        """Closed cavity surface of {g > 0} by CGAL Mesh_3, its parts that reach the mouth only."""
        lat, h = self.lattice, self.h
        pos = np.union1d(blocks, np.flatnonzero(constant > 0))
        corners = lat.corners(pos)
        lo = self.grid.node_points(corners.min(axis=0) - 1)
        hi = self.grid.node_points(corners.max(axis=0) + BLOCK + 1)
        centre = 0.5 * (lo + hi)
        radius = 0.5 * float(np.linalg.norm(hi - lo)) + h
        tables = self._tables(blocks, g, constant)
        args = (np.asarray(self.grid.origin), h, centre, radius, facet_size_cells(self.resolution) * h,
                FACET_DISTANCE_CELLS * h, FACET_ANGLE_DEG, 1e-6)
        # Mesh_3's manifold() criterion costs ~40 % of its time and, on every
        # generated vessel, changes nothing: mesh without it, and again with it
        # only when the result is not a closed 2-manifold.
        v, f = _native().isosurface_blocks(*tables, *args, False)
        cavity = trimesh.Trimesh(v, f, process=False)
        if not _closed_manifold(cavity):
            self.manifold_reruns += 1
            v, f = _native().isosurface_blocks(*tables, *args, True)
            cavity = trimesh.Trimesh(v, f, process=False)
        # Enclosed voids hold no liquid: keep the parts that pass through the mouth.
        parts = cavity.split(only_watertight=False)
        if len(parts) > 1:
            keep = [p for p in parts if not self.exterior_hull.inside(p.vertices).all()]
            if keep:
                cavity = trimesh.util.concatenate(keep) if len(keep) > 1 else keep[0]
        return cavity
