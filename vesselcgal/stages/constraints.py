"""Known inner surface patches as constraints (paper §II-D, Eq. 3).

I is solidified twice: ``I_in`` extruded along its normals (into the cavity)
and ``I_out`` against them (into the wall). Their signed distance fields carve
the cavity out of the wall (``-D_in``) and merge the wall up to I (``D_out``):
``D_new = max(min(D(k), D_out), -D_in)``. I_out reaches from I to the offset
wall (:func:`out_depth`), else a floor patch thicker than k would float free.

The voxel engine voxelises the two solids (:func:`extrude_patch`,
:func:`signed_distance_in_box`, :func:`apply_constraints`). The CGAL engine
(:class:`BandConstraints`) evaluates them k-parametrically at the band nodes I
can reach (:class:`InnerPatchField`) and, for full builds, exactly near the
solids' surfaces from ``PMP::extrude_mesh``.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import trimesh
from scipy.spatial import cKDTree

from .._native_loader import load_native
from ..blocks import BLOCK, EVEN_MASK, NEAREST_EVEN, NEAREST_EVEN_CELLS, NODES, BlockCentreDistance, BlockLattice, grown
from ..grid import Grid
from ..surface import Surface, default_threads, mesh_arrays
from ..topology import boundary_edges
from ..volume import signed_volume
from .distance import BandDistance, voxel_distance
from .inside import parity_inside
from .thickness import ThicknessModel, k_at


def extrude_patch(vertices: np.ndarray, faces: np.ndarray, normals: np.ndarray, depth: np.ndarray) -> trimesh.Trimesh:
    """Closed solid swept by an open patch moved ``depth`` along ``normals``.

    Parameters
    ----------
    vertices : (V, 3) float
    faces : (F, 3) int
    normals : (V, 3) float
        Unit direction of extrusion per vertex.
    depth : (V,) float or float
        Extrusion distance per vertex (mm); negative moves against the normals.

    Returns
    -------
    trimesh.Trimesh
        Closed, outward-oriented solid: the patch, its moved copy and the side
        band along the patch boundary.
    """
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    depth = np.broadcast_to(np.asarray(depth, dtype=np.float64), (len(v),))
    moved = v + normals * depth[:, None]
    n = len(v)
    edges = boundary_edges(f)  # oriented as in the patch
    a, b = edges[:, 0], edges[:, 1]
    side = np.concatenate([np.stack([a, b, b + n], axis=1), np.stack([a, b + n, a + n], axis=1)])
    tris = np.concatenate([f[:, ::-1], f + n, side])
    solid = trimesh.Trimesh(np.concatenate([v, moved]), tris, process=False)
    if signed_volume(solid) < 0:
        solid.invert()
    return solid


def signed_distance_in_box(solid: trimesh.Trimesh, grid: Grid, margin_cells: int = 3) -> tuple[tuple[slice, ...], np.ndarray]:
    """Signed distance (negative inside) of a closed solid, on the sub-box it can affect.

    Returns
    -------
    box : tuple of slices
        Where in the full grid the values belong; outside it the solid is far.
    sdf : float array
        Signed distance on that sub-box.
    """
    box, sub = grid.sub_box(solid.bounds[0], solid.bounds[1], margin_cells)
    dist = voxel_distance(solid.vertices, solid.faces, sub)
    inside = parity_inside(solid.vertices, solid.faces, sub)
    return box, np.where(inside, -dist, dist)


def apply_constraints(
    offset: np.ndarray,
    d_out: tuple[tuple[slice, ...], np.ndarray] | None,
    d_in: tuple[tuple[slice, ...], np.ndarray] | None,
) -> np.ndarray:
    """Eq. 3 on the grid: ``max(min(D(k), D_out), -D_in)``, fields given on sub-boxes.

    Outside a sub-box its solid is farther than the box margin, where min/max
    with it would not change D(k) near the zero set.
    """
    out = offset.copy()
    if d_out is not None:
        box, sdf = d_out
        np.minimum(out[box], sdf, out=out[box])
    if d_in is not None:
        box, sdf = d_in
        np.maximum(out[box], -sdf, out=out[box])
    return out


def inner_patch_normals(inner: trimesh.Trimesh) -> np.ndarray:
    """Unit vertex normals of I (area-weighted from its faces), pointing into the cavity."""
    n = np.asarray(inner.vertex_normals, dtype=np.float64)
    norm = np.linalg.norm(n, axis=1, keepdims=True)
    return n / np.where(norm > 0, norm, 1.0)


def out_depth(wall: np.ndarray, k: float | np.ndarray, h: float) -> np.ndarray:
    """Depth of I_out at local wall thicknesses ``wall``: to the offset wall, plus two cells.

    I_out reaches from I to the offset wall, else a floor patch thicker than k floats free.
    ``wall``: as the sweep sees it (:func:`sweep_walls`).
    """
    return np.maximum(wall - k, 0.0) + 2.0 * h


#: How many times its distance to E a wall may count as thick along I_out's sweep (see :func:`sweep_walls`).
MAX_SWEEP_FACTOR = 2.0


def sweep_walls(walls: np.ndarray, ray_walls: np.ndarray) -> np.ndarray:
    """The wall thickness at I's vertices as I_out's sweep meets it: how far it runs to E.

    I_out moves each vertex against its normal, while the wall's thickness is
    its distance to E, along another way where the normal is not square to
    the wall; a depth of that thickness less k then stops short of the offset
    wall (at a vase's thick, curling rim, walls up to 19 mm, it left a ring
    of void inside the wall). The distance along the sweep to E's first hit
    (``ray_walls``) reaches it: at that depth less k, the sweep's end is
    within k of the hit, so of E. It lies between the thickness and
    :data:`MAX_SWEEP_FACTOR` times it (a sweep that grazes the wall, or leaves
    through the mouth, is not followed farther).

    Parameters
    ----------
    walls : (V,) float
        Distance of each vertex of I to E (mm).
    ray_walls : (V,) float
        Distance from each vertex of I against its normal to where it meets E (mm; any larger number where it
        does not).
    """
    walls = np.asarray(walls, dtype=np.float64)
    return np.clip(np.asarray(ray_walls, dtype=np.float64), walls, MAX_SWEEP_FACTOR * walls)


class InnerPatchField:
    """Signed distances to I_in(k) and I_out(k), k-parametric, at the nodes near I.

    I_in(k) is I swept along its normals by k and I_out(k) against them by
    :func:`out_depth`. For a node p with closest point q on I (n(q): the
    normal of q's triangle's vertex nearest to q), the height s = (p - q)·n(q)
    and the lateral excess l (> 0 beyond I's border) do not depend on k, so
    each solid's signed distance is a slab distance in s: computed once per
    node, then evaluated for any k in numpy. Full builds replace it near the
    solids' surfaces by exact distances to the ``PMP::extrude_mesh`` solids.

    Parameters
    ----------
    lattice : BlockLattice
    surface : Surface
        I with its distance tree.
    normals, walls : (V, 3), (V,) arrays
        I's vertex normals and the wall thickness at its vertices as I_out's
        sweep meets it (:func:`sweep_walls`).
    min_wall : float, optional
        The thinnest wall at I (its distance to E; default: the least of ``walls``),
        where I_in can start to matter.
    margin : float
        Half-width of the exact band (mm).
    """

    def __init__(self, lattice: BlockLattice, surface: Surface, normals: np.ndarray, walls: np.ndarray, margin: float,
                 min_wall: float | None = None):
        self.lattice, self.surface, self.margin = lattice, surface, margin
        self.band = BandDistance(lattice, surface.tree, threads=default_threads())
        self._normals = np.ascontiguousarray(normals, dtype=np.float64)
        self._walls = np.ascontiguousarray(walls, dtype=np.float64)
        self.min_wall = float(walls.min()) if min_wall is None else float(min_wall)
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
            self.u, self.s, self.lateral = grown(self.u, cap), grown(self.s, cap), grown(self.lateral, cap)
            self.wall, self.done = grown(self.wall, cap), grown(self.done, cap)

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
        m, h = self.margin, self.lattice.h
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
        self._compute(blocks, ub, cand & (EVEN_MASK[None, :] | use_out))
        s_near, l_near = self.s[ub][:, NEAREST_EVEN], self.lateral[ub][:, NEAREST_EVEN]
        behind = (s_near < -(m + 0.5 * h + 2.0 * NEAREST_EVEN_CELLS.max() * h)) & (l_near == 0)
        behind &= self.done[ub][:, NEAREST_EVEN]
        self._compute(blocks, ub, cand & ~(behind & use_in & ~use_out))
        u, done = self.u[ub], self.done[ub]
        keep = cand & done & ((use_in & (u <= reach_in)) | (use_out & (u <= reach_out)))
        r, c = np.nonzero(keep)
        sl = ub[r]
        return r, c, self.s[sl, c].astype(np.float64), self.lateral[sl, c].astype(np.float64), self.wall[sl, c].astype(np.float64)

    def _compute(self, blocks: np.ndarray, ub: np.ndarray, want: np.ndarray) -> None:
        """Distance, height, lateral excess and wall at the wanted nodes not computed yet."""
        # Native: node positions from the block lattice, results in place.
        lat = self.lattice
        self.surface.tree.heights_nodes(
            np.ascontiguousarray(blocks, dtype=np.int64), np.ascontiguousarray(ub, dtype=np.int64),
            np.ascontiguousarray(want), np.asarray(lat.shape, dtype=np.int64), np.asarray(lat.grid.origin), lat.h,
            BLOCK, self._normals, self._walls, self.u, self.s, self.lateral, self.wall, self.done, default_threads(),
        )

    @staticmethod
    def slab(s: np.ndarray, lateral: np.ndarray, lo: np.ndarray | float, hi: np.ndarray | float) -> np.ndarray:
        """Signed distance to the sweep of I between heights lo < hi (negative inside)."""
        e = np.maximum(lo - s, s - hi)
        return np.where(lateral > 0, np.sqrt(lateral**2 + np.maximum(e, 0.0) ** 2), e)


class ConstraintWindow(NamedTuple):
    """The nodes where I_in / I_out matter, valid for every offset in [k_lo, k_hi].

    ``near_*``: evaluated per k (slab distances, exact ones for full builds);
    ``fixed_*``: beyond the band whatever k in the window, set to ``fixed_values``.
    """

    k_lo: float
    k_hi: float
    near_blocks: np.ndarray
    near_cols: np.ndarray
    near_s: np.ndarray
    near_lateral: np.ndarray
    near_wall: np.ndarray
    fixed_blocks: np.ndarray
    fixed_cols: np.ndarray
    fixed_values: np.ndarray
    #: Heights of the near nodes (a thickness model's k is taken there), None for one k.
    near_z: np.ndarray | None = None


class BandConstraints:
    """Eq. 3 on the block band: I_in and I_out at the nodes I can reach.

    Parameters
    ----------
    inner : trimesh.Trimesh
        I, normals into the cavity.
    lattice : BlockLattice
    distance_surface : Surface
        D_E's surface: the local wall thickness at I is the distance to it.
    margin : float
        Half-width of the exact band (mm).
    proxy : (n, 3) float
        The mouth's chimney proxies, which the constraints also reach.
    surface : Surface, optional
        I's own (open) surface, when the caller already holds its tree.
    thickness : ThicknessModel, optional
        k(z; p) instead of one k: the methods' ``k`` is then its free parameter p, and
        every bound below takes the model's range (k moves by at most |Δp|, so the
        windows in p hold as they did in k).
    """

    def __init__(self, inner: trimesh.Trimesh, lattice: BlockLattice, distance_surface: Surface, margin: float,
                 proxy: np.ndarray, surface: Surface | None = None, thickness: ThicknessModel | None = None):
        self.inner, self.lattice, self.margin, self.h = inner, lattice, margin, lattice.h
        self.thickness = thickness
        self._vertex_z = np.asarray(inner.vertices, dtype=np.float64)[:, 2]
        self.normals = inner_patch_normals(inner)
        self._arrays = mesh_arrays(inner)
        # Exact local wall thickness at I, and as I_out's sweep meets it.
        self.wall = distance_surface.distances(inner.vertices)
        along = distance_surface.first_hits(inner.vertices, -self.normals, MAX_SWEEP_FACTOR * float(self.wall.max()))
        self.sweep_wall = sweep_walls(self.wall, along)
        surface = Surface(inner, closed=False) if surface is None else surface
        self.field = InnerPatchField(lattice, surface, self.normals, self.sweep_wall, margin, min_wall=self.wall.min())
        #: Distance to I at block centres, exact within reach of the k asked (see exact_bounds).
        self.block_d = BlockCentreDistance(lattice, self.field.surface.distances)
        # A lower bound of each chimney proxy's distance to I, from its block's centre.
        proxy_blocks = lattice.blocks_containing(proxy)
        in_proxy = np.zeros(lattice.n_blocks, dtype=bool)
        in_proxy[proxy_blocks] = True
        self.block_d.exact_where(in_proxy)
        centre_gap = np.linalg.norm(proxy - lattice.centres(proxy_blocks), axis=1)
        self.proxy = proxy
        self.proxy_lower = self.block_d.lower[proxy_blocks] - centre_gap
        self._window: ConstraintWindow | None = None

    def out_depth(self, k: float | np.ndarray, wall: np.ndarray | None = None) -> np.ndarray:
        """:func:`out_depth` at sweep walls ``wall`` (default: at I's vertices, :func:`sweep_walls`)."""
        return out_depth(self.sweep_wall if wall is None else wall, k, self.h)

    def k_extremes(self, k: float) -> tuple[float, float]:
        """Least and greatest k anywhere (``(k, k)`` for one k)."""
        return (k, k) if self.thickness is None else self.thickness.extremes(k)

    def vertex_k(self, k: float):
        """k at I's vertices (a number for one k)."""
        return k_at(self.thickness, k, self._vertex_z)

    def reach(self, k: float) -> float:
        """How far from I the constraint solids reach for wall offset k (a bound, under a model)."""
        if self.thickness is None:
            return max(k, float(self.out_depth(k).max()))
        lo, hi = self.k_extremes(k)
        return max(hi, float(self.out_depth(lo).max()))

    def _node_k(self, k: float, z: np.ndarray | None):
        return k if self.thickness is None else self.thickness.at(k, z)

    def near_blocks(self, k: float, d_upper: np.ndarray, k_low: float | np.ndarray | None = None) -> np.ndarray:
        """Blocks whose nodes the constraints can reach, within the band (mask over the lattice).

        ``d_upper``: upper bounds of D_E at the blocks' centres. I_in reaches k
        from I; I_out, deeper, matters only where D(k) is at least -margin (a
        block of wall deeper than that stays wall under its min). ``k_low``: the
        least k over each block (a model's; default k).
        """
        r, m, lower = self.lattice.radius, self.margin, self.block_d.lower
        k_lo, k_hi = self.k_extremes(k)
        k_low = k if k_low is None else k_low
        near_in = lower <= r + k_hi + m
        near_out = (lower <= r + float(self.out_depth(k_lo).max()) + m) & (d_upper + r >= k_low - m)
        return near_in | near_out

    def exact_bounds(self, k: float) -> None:
        """Exact distances to I at the block centres where the bounds leave :meth:`near_blocks` open."""
        bi = self.block_d
        bi.exact_where(bi.lower <= self.lattice.radius + self.reach(k) + 2 * self.margin + self.h)

    def inside_floor(self, floor: np.ndarray, blocks: np.ndarray, k: float,
                     k_low: float | np.ndarray | None = None) -> None:
        """Lower ``floor`` (per block, D_E below which B_inner needs no test) where I_in carves, in place.

        I_in carves from the thinnest wall at I on: walls at I of at least k - 2m put
        the floor at k - 4m; where a thinner one (e.g. at the rim) is within reach,
        at the thinnest wall. ``k_low``: the least k over each of ``blocks`` (a model's; default k).
        """
        m = self.margin
        # I_in's reach: I_out only adds wall, which needs no side of B_inner.
        reach = self.lattice.radius + self.k_extremes(k)[1] + 2 * m
        near_i = np.flatnonzero(self.block_d.lower[blocks] <= reach)
        low = k if k_low is None else np.broadcast_to(k_low, floor.shape)[near_i]
        floor[near_i] = low - 4 * m
        thin = self.wall < self.vertex_k(k) - 2 * m
        if thin.any() and len(near_i):

            gap, _ = cKDTree(self.inner.vertices[thin]).query(
                self.lattice.centres(blocks[near_i]), k=1, distance_upper_bound=reach
            )
            hit = np.isfinite(gap)
            floor[near_i[hit]] = np.minimum(low if np.ndim(low) == 0 else low[hit], float(self.wall[thin].min())) - 2 * m

    def solids(self, k: float) -> tuple[Surface, Surface]:
        """I_in(k) and I_out(k) as closed ``PMP::extrude_mesh`` solids."""
        v, f = self._arrays
        solids = []
        kv = self.vertex_k(k)
        along = self.normals * (kv if self.thickness is None else kv[:, None])
        for offsets in (along, self.normals * -self.out_depth(kv)[:, None]):
            sv, sf = load_native().extrude(v, f, np.ascontiguousarray(offsets, dtype=np.float64))
            solids.append(Surface(trimesh.Trimesh(sv, sf, process=False), closed=True))
        return solids[0], solids[1]

    def apply(self, k: float, blocks: np.ndarray, row_of_block: np.ndarray, slots: np.ndarray, g: np.ndarray,
              proxy: np.ndarray, d_band: BandDistance, inside: np.ndarray, exact: bool) -> None:
        """Eq. 3, D_new = max(min(D(k), D_out), -D_in), on ``g`` and the chimney's ``proxy`` values, in place.

        ``d_band`` and ``inside``: D_E and B_inner by slot. ``exact``: exact
        distances to the extruded solids near their surfaces (full builds).
        """
        lat, m = self.lattice, self.margin
        win = self._window
        if win is None or not (win.k_lo <= k <= win.k_hi):
            win = self._window = self._nodes(k, blocks, slots, g, d_band, inside)
        # Nodes whose sign the constraints decide, far from zero for the whole window.
        rows = row_of_block[win.fixed_blocks]
        ok = rows >= 0
        g[rows[ok], win.fixed_cols[ok]] = win.fixed_values[ok]
        rows = row_of_block[win.near_blocks]
        ok = rows >= 0
        rows, cols, s_, l_, wall = rows[ok], win.near_cols[ok], win.near_s[ok], win.near_lateral[ok], win.near_wall[ok]
        if len(rows) == 0:
            return
        kn = self._node_k(k, None if win.near_z is None else win.near_z[ok])
        sd_in = InnerPatchField.slab(s_, l_, 0.0, kn)
        sd_out = InnerPatchField.slab(s_, l_, -self.out_depth(kn, wall), 0.0)
        if exact:
            # Near the solids' surfaces, exact distances to the PMP::extrude_mesh solids.
            i_in, i_out = self.solids(k)
            pts = None
            g_rows = g[rows, cols]
            # Only where the result can be near zero: a max with I_in where D(k) is
            # not already above the band, a min with I_out where it is not below it.
            for sd, solid, matters in ((sd_in, i_in, g_rows <= m), (sd_out, i_out, g_rows >= -m)):
                near = np.flatnonzero((np.abs(sd) <= m) & matters)
                if len(near):
                    if pts is None:
                        pts = lat.node_points(blocks[rows], cols)
                    sd[near] = solid.signed_distances(pts[near])
            # The chimney's proxies too (the surrogate leaves them unconstrained),
            # those the solids can reach: farther than reach + m from I, both
            # solids are beyond the band and leave the proxy's side unchanged.
            near = np.flatnonzero(self.proxy_lower <= self.reach(k) + m)
            if len(near):
                pts = self.proxy[near]
                p_in, p_out = i_in.signed_distances(pts), i_out.signed_distances(pts)
                proxy[near] = np.maximum(np.minimum(proxy[near], p_out), -p_in)
        g[rows, cols] = np.maximum(np.minimum(g[rows, cols], sd_out), -sd_in)

    def _nodes(self, k: float, blocks: np.ndarray, slots: np.ndarray, g: np.ndarray, d_band: BandDistance,
               inside: np.ndarray) -> ConstraintWindow:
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
        # Under a model, the least and greatest k anywhere over the window (bounds, as the tests below need).
        kk_lo, kk_hi = self.k_extremes(k_lo)[0], self.k_extremes(k_hi)[1]
        depth = float(self.out_depth(kk_lo).max())
        reach = max(kk_hi, depth) + m
        sel = np.flatnonzero(self.block_d.lower[blocks] <= lat.radius + reach)
        # Outside B_inner the field is -h whatever the constraints say.
        st = slots[sel]
        node_inside = inside[st]
        v, rad = d_band.values[st], d_band.radius[st]
        d_lo, d_hi = np.where(node_inside, v - rad, -np.inf), np.where(node_inside, v + rad, -np.inf)
        r_, c_, s_, l_, w_ = self.field.node_params(blocks[sel], d_lo, d_hi, kk_lo, kk_hi, kk_hi + m, depth + m)
        rows = sel[r_]
        g_k = g[rows, c_].astype(np.float64)
        z_ = None if self.thickness is None else lat.node_points(blocks[rows], c_)[:, 2]
        kn = self._node_k(k, z_)
        sd_in = InnerPatchField.slab(s_, l_, 0.0, kn)
        sd_out = InnerPatchField.slab(s_, l_, -self.out_depth(kn, w_), 0.0)
        value = np.maximum(np.minimum(g_k, sd_out), -sd_in)
        # Each term moves by at most pad over the window.
        inactive = (sd_out - g_k >= 2 * pad) & (g_k + sd_in >= 2 * pad)
        beyond = m + pad
        same = (np.sign(value) == np.sign(g_k)) & (np.abs(g_k) > beyond) & (np.abs(value) > beyond)
        near = (np.abs(value) <= beyond) & ~inactive
        fixed = ~near & ~same & ~inactive
        nb = blocks[rows]
        return ConstraintWindow(k_lo, k_hi, nb[near], c_[near], s_[near], l_[near], w_[near],
                                nb[fixed], c_[fixed], value[fixed].astype(np.float32),
                                None if z_ is None else z_[near])
