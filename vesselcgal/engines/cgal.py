"""CGAL exact-geometry engine (the default), on a narrow band of blocks.

The same stages as the voxel reference, with exact geometry where it decides
the result and no dense r³ array anywhere (each stage is a module of
:mod:`vesselcgal.stages`):

* D_E: CGAL AABB-tree distances at the nodes of the blocks that the zero set
  can cross (:class:`~vesselcgal.stages.distance.BandDistance`), refined lazily
  as k moves; every other block is one constant known from a Lipschitz bound;
* B_inner: ``Side_of_triangle_mesh`` (:class:`~vesselcgal.stages.inside.BandInside`);
* the mouth: chimney and guard from exact distances (:class:`~vesselcgal.stages.mouth.BandMouth`);
* Eq. 3: I_in / I_out k-parametric at the nodes I can reach, exact near the
  ``PMP::extrude_mesh`` solids for full builds (:class:`~vesselcgal.stages.constraints.BandConstraints`);
* the cavity: CGAL Mesh_3 from the block-stored field, or the last mesh
  projected (:class:`~vesselcgal.stages.isosurface.BandIsosurface`), subtracted
  from the capped shell by CGAL corefinement (:func:`~vesselcgal.stages.connect.corefine`);
* the surrogate V(k): cell fractions of the same node field (:mod:`vesselcgal.stages.surrogate`).
"""

from __future__ import annotations

import time

import numpy as np
import trimesh

from .._native_loader import load_native
from ..blocks import BLOCK, NODES, BlockCentreDistance, BlockLattice
from ..grid import Grid
from ..inputs import CappedSurfaces, VesselInputs
from ..stages.connect import Connected, CorefinedVessel, caps_clean_near_shell, corefine
from ..stages.constraints import BandConstraints
from ..stages.distance import EXACT_BAND_CELLS, BandDistance
from ..stages.inside import BandInside
from ..stages.isosurface import BandIsosurface
from ..stages.mouth import PAD_CELLS, BandMouth, mouth_parts
from ..stages.surrogate import cavity_volume
from ..stages.thickness import ThicknessModel
from ..surface import Surface, build_concurrently, default_threads, mesh_arrays


#: From this many faces of S the hull's caps are tested near S only before the first corefinement
#: (see caps_clean_near_shell); a light hull is tested whole by the corefinement, as before.
LOCAL_CAP_TEST_FROM_FACES = 100_000


class CgalEngine:
    """Exact-geometry engine; ``surrogate(k)`` is cheap, ``build(k)`` is the full mesh.

    Parameters
    ----------
    inputs : VesselInputs
        S, I and E, analysed.
    resolution : int
        The paper's r (cells along the longest side of S's bounding box); blocks are 8³ cells.
    hull : CappedSurfaces
        S and E capped by CGAL hole filling.
    thickness : ThicknessModel, optional
        k(z; p) instead of one k (:mod:`vesselcgal.stages.thickness`): ``build(p)`` and
        ``surrogate(p)`` take its free parameter; the block tests take the model's
        range of k over each block's heights, so they stay exact.
    """

    name = "cgal"
    cap_method = "cgal"

    def __init__(self, inputs: VesselInputs, resolution: int, hull: CappedSurfaces, grid: Grid | None = None,
                 thickness: ThicknessModel | None = None):
        self.timings: dict[str, float] = {}
        t = time.perf_counter()
        self.inputs, self.hull = inputs, hull
        self.thickness = thickness
        self._k_blocks_cache: tuple | None = None
        self.resolution = int(resolution)
        lo, hi = inputs.shell.bounds
        self.grid = grid = grid or Grid.around(lo, hi, resolution, PAD_CELLS)
        self.lattice = lat = BlockLattice(grid)
        h = self.h = grid.spacing
        #: Height of each layer of blocks' first nodes (a thickness model's k depends on height only).
        self._block_z0 = grid.origin[2] + np.arange(lat.shape[2]) * BLOCK * h
        self.margin = EXACT_BAND_CELLS * h
        # The trees the stages below query for the whole run, built once and side by side (each CGAL
        # build is sequential). Not S's tree and its hull's inside test, which serve the mouth's set-up
        # only: memory freed by a worker thread stays with its malloc arena, out of the main thread's reach.
        # Dense surfaces are measured on their proxies, far below a cell off (see vesselcgal.proxy).
        inner_mesh = inputs.inner
        if inner_mesh is not None and (proxy := hull.inner_proxy(inner_mesh, h)) is not None:
            inner_mesh = proxy
        inner = Surface(inner_mesh, closed=False) if inner_mesh is not None else None
        self.distance_surface = hull.field_surface("distance_surface", h)
        self.exterior_hull = hull.field_surface("exterior_hull", h)
        build_concurrently([(self.distance_surface, "tree"), (self.exterior_hull, "tree"),
                            (self.exterior_hull, "side"), (hull.surface("opening_caps"), "tree")]
                           + ([(inner, "tree")] if inner is not None else []))
        self.band = BandDistance(lat, self.distance_surface.tree, headroom=0.5 * h, threads=default_threads())
        #: D_E at block centres, exact near the offset of the k asked (see _exact_bounds).
        self.block_d = BlockCentreDistance(lat, self.distance_surface.distances)
        self._tick("distance_field", t)

        t = time.perf_counter()
        self._hull_arrays = mesh_arrays(hull.shell_hull)
        # The capped hull's own signed volume: its manifold3d solid is made only if a boolean needs it.
        self.hull_volume = float(hull.shell_hull_mm3)
        self.inside = BandInside(lat, self.exterior_hull, hull.surface("opening_caps"), self.band)
        inner_blocks = self.inside.block_inside | self.inside.block_mixed
        if inner_blocks.any():
            # The deepest centre: only blocks whose bound reaches the best lower bound can hold it.
            block_d = self.block_d
            block_d.exact_where(inner_blocks & (block_d.upper >= block_d.lower[inner_blocks].max()))
            self.k_max = float(block_d.upper[inner_blocks & block_d.exact].max() + lat.radius)
        else:
            self.k_max = h
        self._tick("inside_mask", t)

        t = time.perf_counter()
        self.mouth = BandMouth(inputs, hull, grid, lat, self.block_d, self.distance_surface, self.inside)
        self.mouth.thickness = thickness
        self._tick("openings", t)

        t = time.perf_counter()
        self.constraints = None
        if inputs.inner is not None:
            self.constraints = BandConstraints(inner_mesh, lat, self.distance_surface, self.margin, self.mouth.proxy,
                                               surface=inner, thickness=thickness)
        self._tick("constraints_setup", t)
        self._connect_method = "cgal-corefinement"
        #: What every corefinement passes besides the cavity (see _corefine), found once.
        self._corefine_args: tuple | None = None
        self._hull_corefined = False  # an earlier build corefined the hull: its test is not repeated
        #: (k, exact) -> (blocks, node values, constant per block, their band slots).
        self._fields: dict[tuple, tuple] = {}
        self.isosurface = BandIsosurface(lat, resolution, self.field, lambda c: mouth_parts(c, self.exterior_hull))

    def _tick(self, stage: str, t0: float) -> None:
        self.timings[stage] = self.timings.get(stage, 0.0) + time.perf_counter() - t0

    # --- the cavity field on the active blocks --------------------------------------------------
    def block_k(self, k: float):
        """(least, greatest) wall offset over each block's heights: ``(k, k)`` for one k.

        With a thickness model, its range over the block's nodes (exact, see
        :meth:`ThicknessModel.range_over`): a node's field D_E - k lies within the
        block's D_E interval less this one, so every block test stays exact.
        """
        if self.thickness is None:
            return k, k
        if self._k_blocks_cache is None or self._k_blocks_cache[0] != k:
            lat, z0 = self.lattice, self._block_z0
            lo, hi = self.thickness.range_over(k, z0, z0 + BLOCK * self.h)
            column = np.arange(lat.n_blocks) % lat.shape[2]
            self._k_blocks_cache = (k, lo[column], hi[column])
        return self._k_blocks_cache[1], self._k_blocks_cache[2]

    def node_k(self, k: float, blocks: np.ndarray) -> np.ndarray:
        """The thickness model's k at the nodes of ``blocks`` by height: (n, 1, 1, NODES) float32.

        A block's nodes are stored in C order (x, y, z), so viewed as (n, NODES, NODES, NODES) this
        broadcasts over them without a k per node in memory.
        """
        z0 = self._block_z0
        table = self.thickness.at(k, z0[:, None] + np.arange(NODES)[None, :] * self.h).astype(np.float32)
        return table[np.asarray(blocks) % len(z0)][:, None, None, :]

    def active_blocks(self, k: float) -> np.ndarray:
        """Blocks the zero set of the cavity field can cross for wall offset k (plus the mouth's)."""
        lat, m = self.lattice, self.margin
        r = lat.radius
        self._exact_bounds(k)
        lo, hi = self.block_d.lower, self.block_d.upper
        k_lo, k_hi = self.block_k(k)
        mixed = self.inside.block_mixed
        outside = ~self.inside.block_inside & ~mixed
        # Exact where the interval does not settle it (_exact_bounds), so these are
        # the tests on the exact centre distances.
        near = (hi >= k_lo - r - m) & (lo <= k_hi + r + m)
        near |= mixed & (hi + r >= k_lo - m)
        if self.constraints is not None:
            near |= self.constraints.near_blocks(k, hi, None if self.thickness is None else k_lo)
        act = near & ~outside
        act[self.mouth.forced_blocks] = True
        return np.flatnonzero(act)

    def _exact_bounds(self, k: float) -> None:
        """Exact centre distances wherever a block's bounds leave a test for this k open.

        Tests of D_E against k ± (half-diagonal + margin), and of the distance to I
        against the reach of the constraints (all within one cell of these).
        """
        lat, m, h = self.lattice, self.margin, self.h
        r = lat.radius
        block_d = self.block_d
        k_lo, k_hi = self.block_k(k)
        block_d.exact_where((block_d.upper >= k_lo - r - m - h) & (block_d.lower <= k_hi + r + m + h))
        if self.constraints is not None:
            self.constraints.exact_bounds(k)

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
        k_lo, k_hi = self.block_k(k)
        model = self.thickness
        slots = self.band.ensure(blocks, k - m, k + m) if model is None else \
            self.band.ensure(blocks, k_lo[blocks] - m, k_hi[blocks] + m)
        self._tick("distance_field", t)
        t = time.perf_counter()
        # Below k - margin a node is wall whichever side of B_inner it is on (unless I_in reaches there).
        floor = np.full(len(blocks), k - 2 * m) if model is None else k_lo[blocks] - 2 * m
        if self.constraints is not None:
            self.constraints.inside_floor(floor, blocks, k, None if model is None else k_lo[blocks])
        self.inside.ensure(blocks, slots, floor)
        self._tick("inside_mask", t)
        t = time.perf_counter()
        # D(k), made D_new by the constraints and the mouth below; straight from the slot-stored D_E
        # and B_inner. One thread: writing a fresh
        # array is bound by page faults, which a second thread only contends for.
        if model is None:
            d_new = load_native().offset_values(self.band.values, self.inside.node, slots, k, -h, 1)
        else:
            # The same D(k), with k at each node's height (its inside-B_inner select as native's).
            n = len(blocks)
            half = np.float32(0.5) * self.node_k(k, blocks)
            d_new = self.band.values[slots].reshape(n, NODES, NODES, NODES)
            d_new -= half
            d_new -= half
            d_new = d_new.reshape(n, -1)
            d_new[~self.inside.node[slots]] = np.float32(-h)
        self._tick("offset", t)
        t = time.perf_counter()
        row_of_block = np.full(lat.n_blocks, -1, dtype=np.int64)
        row_of_block[blocks] = np.arange(len(blocks))
        proxy = self.mouth.values(k)
        if self.constraints is not None:
            self.constraints.apply(k, blocks, row_of_block, slots, d_new, proxy, self.band, self.inside.node, exact)
        self._tick("constraints", t)
        t = time.perf_counter()
        self.mouth.apply(d_new, proxy, row_of_block)
        constant = np.full(lat.n_blocks, -h, dtype=np.float32)
        inside = self.inside
        deep = ~inside.block_mixed & inside.block_inside & (self.block_d.lower - lat.radius > k_hi + m)
        constant[deep] = h
        self._tick("cavity_mask", t)
        out = self._fields[(k, exact)] = (blocks, d_new, constant, slots)
        # A few fields: the projection of a build reads the last exact one and two surrogate ones.
        for key in list(self._fields)[:-4]:
            del self._fields[key]
        return out

    # --- volumes ------------------------------------------------------------------------------
    def surrogate(self, k: float) -> float:
        """Cheap V(k) in mm³: the shell minus the cell-fraction volume of the cavity field."""
        blocks, d_new, constant, slots = self._field(k)
        t = time.perf_counter()
        cavity = cavity_volume(d_new, self.inside.node, slots, blocks, constant, self.h)
        self._tick("surrogate", t)
        return self.hull_volume - cavity

    def build(self, k: float) -> CorefinedVessel:
        """The full vessel for wall offset k: Mesh_3 cavity, CGAL corefinement with the shell.

        V(k) is the volume of the corefined mesh's largest part, and that mesh
        is the output if this build is (no second boolean, no manifold3d
        conversion of the hull).
        """
        t = time.perf_counter()
        cavity = self.isosurface.cavity(k)
        self._tick("isosurface", t)
        connected, method = self._corefine(cavity)
        return CorefinedVessel(cavity, connected, method, self._corefine, self._note_output_method)

    def _corefine(self, cavity: trimesh.Trimesh) -> tuple[Connected, str]:
        t = time.perf_counter()
        if self._corefine_args is None:
            # S's triangles were tested (load_inputs): only the caps' pairs need testing.
            caps_only = None
            if self.inputs.shell_crossing_free:
                caps_only = np.arange(len(self._hull_arrays[1])) >= len(self.inputs.shell.faces)
            shell = self.inputs.shell
            hv, hf = self._hull_arrays
            # The hull is S's vertices and faces, then the caps' (topology.capped): its results can say which are S's.
            starts_with_shell = (np.array_equal(hv[:len(shell.vertices)], shell.vertices)
                                 and np.array_equal(hf[:len(shell.faces)], shell.faces))
            self._corefine_args = caps_only, shell if starts_with_shell else None
            # The caps tested against the S faces near them (0.09 s): the corefinement need not scan the
            # whole dense hull for the same pairs (the first build's 0.86 -> 0.48 s at 1.6 M faces).
            if caps_only is not None and len(shell.faces) >= LOCAL_CAP_TEST_FROM_FACES:
                self._hull_corefined = caps_clean_near_shell(hv, hf, len(shell.faces))
        caps_only, shell = self._corefine_args
        hv, hf = self._hull_arrays
        result = corefine(hv, hf, lambda: self.hull.shell_solid, cavity, caps_only, shell,
                          hull_clean=self._hull_corefined)
        # The hull passed corefinement's self-intersection test: later builds need not repeat it.
        self._hull_corefined = self._hull_corefined or result[1] == "cgal-corefinement"
        self._tick("connect_repair", t)
        return result

    def _note_output_method(self, method: str) -> None:
        self._connect_method = method

    def connect_method(self) -> str:
        """How the mesh last taken from a build (the output's) was joined."""
        return self._connect_method

    def counters(self) -> dict[str, int]:
        # Full builds are complete meshes; Mesh_3 ran for some, the others moved its vertices.
        iso = self.isosurface
        return {"isosurface_meshings": iso.meshings, "isosurface_projections": iso.projections,
                "isosurface_manifold_reruns": iso.manifold_reruns}
