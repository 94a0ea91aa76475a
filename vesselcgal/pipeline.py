"""Composition of the stages: inputs → engine → solver → checks → capacity → report.

The one orchestration of a reconstruction: its options as one value
(:class:`vesselcgal.options.ReconstructOptions`, checked when made),
:func:`check_inputs` (the inputs, their capped surfaces and the grid built
once, the feasibility of the target; also for sensitivity and batch), then
:func:`vesselcgal.solver.solve_for_target` on the engine.
"""

from __future__ import annotations

import gc
import time
from dataclasses import dataclass, replace
from typing import Any, Callable

import numpy as np
import trimesh
from scipy.spatial import cKDTree

from . import capacity as capacity_mod
from .capacity import up_axis_rotation
from .checks import crossing_faces, mesh_checks, self_intersecting_faces
from .engines import CAP_METHODS, ENGINES, EngineName, make_engine
from .errors import BadInputError, InfeasibleTargetError, InvalidOutputError, NotConvergedError
from .grid import Grid
from .inputs import capped_surfaces, orient_inner, prepare_inputs, triangles_all_of
from .io import canonical_order_arrays, drop_stray_pieces, in_spatial_order, keep_written_order, load_mesh, units_scale
from .memo import cached_value, forget, keep_on
from .options import ReconstructOptions, options_with
from .repair import carried_repair, repair_self_intersections, repaired_face_index
from .report import build_report, failed_checks
from .sanity import check_up_axis, enclosed_volume_warning, input_warnings, longest_side_mm, repair_warnings, units_hint
from .solver import Iteration, first_guess, solve_for_target
from .split import split_file
from .stages.connect import shell_provenance
from .stages.mouth import PAD_CELLS
from .stages.thickness import model_for, thickness_report, wall_profile
from .surface import default_threads, in_background, wait_for_background
from .topology import fan_hull_closed, fan_hull_volume, mesh_topology
from .volume import face_areas

__all__ = ["Result", "reconstruct", "reconstruct_with", "check_inputs", "ReconstructOptions", "make_engine", "ENGINES",
           "EngineName"]


@dataclass(frozen=True)
class Result:
    """A finished reconstruction.

    Attributes
    ----------
    mesh : trimesh.Trimesh
        The closed vessel, in the input's units and orientation.
    report : dict
        The JSON report: every field in ``vesselcgal/schemas/report.schema.json`` (:data:`vesselcgal.report.SCHEMA_PATH`).
    """

    mesh: trimesh.Trimesh
    report: dict

    @property
    def converged(self) -> bool:
        return bool(self.report["converged"])

    @property
    def valid(self) -> bool:
        return bool(self.report["valid"])


#: Peak bytes per grid node, on the safe side of what was measured: the voxel engine
#: holds dense r³ arrays (~60-100 B a node); the CGAL engine only its band of blocks
#: (~750 MB at r = 300, see benchmarks).
BYTES_PER_NODE = {"voxel": 120, "cgal": 24}


def available_memory_bytes() -> int:
    """MemAvailable from /proc/meminfo (Linux), else a generous 16 GiB."""
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return 16 * 1024**3


def check_memory_budget(grid: Grid, engine: str = "cgal", *, memory_bytes: int | None = None) -> None:
    """Refuse, before any work, a resolution whose grid would not fit in memory.

    ``memory_bytes``: the memory the reconstruction may use (default: what the machine has available).
    """
    resolution = grid.resolution
    need = grid.n_nodes * BYTES_PER_NODE[engine]
    have = available_memory_bytes() if memory_bytes is None else int(memory_bytes)
    if need > 0.8 * have:
        raise BadInputError(
            f"resolution {resolution} needs a {grid.shape[0]}×{grid.shape[1]}×{grid.shape[2]} grid, about "
            f"{need / 1e9:.1f} GB, more than the {0.8 * have / 1e9:.1f} GB available; use a lower --resolution"
        )


def consistent_winding(mesh: trimesh.Trimesh, what: str, cleaning: list[str]) -> trimesh.Trimesh:
    """The mesh with consistently wound faces, outward when it can be capped into a solid."""

    # The edge topology and the capped hull's volume are kept on the mesh for the later steps.
    if not mesh_topology(mesh).winding_consistent:
        before = np.asarray(mesh.faces).copy()
        trimesh.repair.fix_winding(mesh)
        changed = int(np.any(np.asarray(mesh.faces) != before, axis=1).sum())
        cleaning.append(f"{what}: re-wound {changed} faces to a consistent orientation")
    try:
        if fan_hull_closed(mesh) and fan_hull_volume(mesh) < 0:
            mesh.invert()
            cleaning.append(f"{what}: was inside out (normals pointing inwards); flipped")
    except BadInputError:
        pass  # a broken boundary is reported, with its name, by prepare_inputs
    return mesh


def without_self_intersections(mesh: trimesh.Trimesh, what: str, cleaning: list[str],
                               known_clean: trimesh.Trimesh | None = None,
                               crossing: np.ndarray | None = None, repairs: list | None = None,
                               fixes: list | None = None) -> trimesh.Trimesh:
    """The mesh with its crossing faces repaired locally (S's crossings would pass into the output).

    ``known_clean``: a mesh already free of crossings whose triangles need no new test.
    ``crossing``: the mesh's crossing faces, when they were found already.
    ``repairs``: gets ``(what, crossing faces, largest displacement mm)`` of a repair (see
    :func:`vesselcgal.sanity.repair_warnings`); ``fixes`` the repair itself.
    """

    fix = repair_self_intersections(mesh, what=what, known_clean=known_clean, crossing=crossing)
    if fix is None:
        return mesh
    if repairs is not None:
        repairs.append((what, fix.intersecting_faces, fix.max_displacement_mm,
                        tuple(region.to_dict() for region in fix.regions)))
    if fixes is not None:
        fixes.append(fix)
    cleaning.append(repair_summary(what, fix))
    return fix.mesh


def repair_summary(what: str, fix) -> str:
    """The cleaning line of a repair of crossing faces: what it removed and how each region was re-surfaced."""
    regions = fix.regions
    smoothed = [r for r in regions if r.patch == "smoothed"]
    filled = len(regions) - len(smoothed)
    how = [f"smoothed the triangles of {len(smoothed)} over their outlines"] if smoothed else []
    how += [f"refilled the holes of {filled} with {fix.filled_faces - sum(r.faces for r in smoothed)} faces"] if filled else []
    how = " and ".join(how)
    listed = "; ".join(f"{r.faces} faces, {r.area_mm2:.3g} mm², {r.max_displacement_mm:.3g} mm at "
                       f"({', '.join(f'{c:.1f}' for c in r.centre_mm)})" for r in regions[:REGIONS_LISTED])
    more = f"; {len(regions) - REGIONS_LISTED} more, each moved less" if len(regions) > REGIONS_LISTED else ""
    return (f"{what}: crossed itself at {fix.intersecting_faces} faces; took out {fix.removed_faces} faces around "
            f"the crossings in {len(regions)} region{'s' if len(regions) != 1 else ''}, {how} (largest displacement "
            f"{fix.max_displacement_mm:.3g} mm; every other vertex unchanged). Regions (faces, area, largest "
            f"displacement, centre): {listed}{more}")


#: The regions of a repair named one by one in its cleaning line (the largest displacements; the
#: report's ``input_repairs`` has them all).
REGIONS_LISTED = 5


def carried_exterior(fix, scanned: trimesh.Trimesh, exterior: trimesh.Trimesh, cleaning: list[str]) -> trimesh.Trimesh:
    """E with S's repair ``fix`` carried over (:func:`vesselcgal.repair.carried_repair`), reported in ``cleaning``.

    Where E keeps its faces (S's repair smoothed, or lay in its solid parts), so does its edge
    topology; where its triangles were also matched against S before the repair (E's test on the
    way, see :func:`check_inputs`), the match is carried too: each of E's triangles is the repaired
    S's that its S triangle became.
    """
    carried = carried_repair(fix, scanned, exterior)
    same_faces = len(carried.faces) == len(exterior.faces) and np.array_equal(carried.faces, exterior.faces)
    if same_faces and np.array_equal(carried.vertices, exterior.vertices):
        carried = exterior  # S's repair lay in its solid parts only
    else:
        cleaning.append(f"exterior E: took shell S's repair of the faces they share ({len(exterior.faces)} -> "
                        f"{len(carried.faces)} faces), so that E stays on S")
    topology = cached_value(exterior, "edge_topology")
    if same_faces and topology is not None and carried is not exterior and len(carried.vertices) == len(exterior.vertices):
        keep_on(carried, "edge_topology", topology)  # its faces': E's, unchanged
    found = cached_value(exterior, "triangles_also_in")
    if same_faces and found is not None and found[0] is scanned:
        index = repaired_face_index(fix, scanned)
        matches = np.where(found[2] >= 0, index[np.maximum(found[2], 0)], -1)
        keep_on(carried, "triangles_also_in", (fix.mesh, matches >= 0, matches))
    return carried


def load_inputs(shell: Any, inner: Any, exterior: Any, *, units: str = "mm", up: str = "+z", repair: bool = True,
                orient: bool = True):
    """S, I, E read, cleaned, brought to millimetres with +z up and analysed.

    ``orient=False``: I's patches are left as wound, for the caller to orient
    with :func:`vesselcgal.inputs.orient_inner` on the surfaces it builds.

    Returns
    -------
    inputs : VesselInputs
    cleaning : list of str
        Every change made to the inputs, for the report.
    """
    read = read_inputs(shell, inner, exterior, units=units, up=up, repair=repair)
    return read.finish(read.shell_crossing(), orient=orient)


@dataclass
class ReadInputs:
    """S, I and E read and cleaned, S's crossing test running on a second thread (:func:`read_inputs`).

    :meth:`finish` repairs S and E and analyses them, given S's crossing faces:
    those the test found (:meth:`shell_crossing`), or none, to go on while the
    test runs (see :func:`check_inputs`); a finish on none is the finish on what
    the test finds when it finds nothing.
    """

    shell: trimesh.Trimesh
    inner: trimesh.Trimesh | None
    exterior: trimesh.Trimesh | None
    cleaning: list
    repair: bool
    shell_test: Any  # concurrent.futures.Future of crossing_faces(S), None without repair
    shell_crossing_seen: np.ndarray | None = None  # (1,) uint8: the test has found a crossing already

    def shell_crosses_itself_already(self) -> bool:
        """Whether S's test, still running or not, has found a crossing (a finish on none is then in vain)."""
        return self.shell_crossing_seen is not None and bool(self.shell_crossing_seen[0])

    def shell_crossing(self) -> np.ndarray | None:
        """S's crossing faces (waits for the test); None when CGAL could not test S (the repair says why)."""
        if self.shell_test is None:
            return None
        try:
            return self.shell_test.result()
        except ValueError:  # CGAL cannot test S: the repair tests it again and says why, naming S
            return None

    def finish(self, crossing: np.ndarray | None, *, orient: bool = True, proceed: Callable[[], None] = lambda: None):
        """``(inputs, cleaning)``: S repaired at ``crossing`` and E where it crosses, then analysed.

        ``proceed()`` is called between steps (it may raise to stop a finish that is in vain).
        """

        cleaning = list(self.cleaning)
        repairs: list = []
        s_mesh, e_mesh = self.shell, self.exterior
        if self.repair:
            scanned, fixes = s_mesh, []
            s_mesh = without_self_intersections(s_mesh, "shell S", cleaning, crossing=crossing, repairs=repairs,
                                                fixes=fixes)
            proceed()
            if e_mesh is not None:
                if fixes:
                    # E is S without solid parts: the faces it shares with S get S's repair, so E stays on S.
                    e_mesh = carried_exterior(fixes[0], scanned, e_mesh, cleaning)
                # E's own crossings (its triangles that are not S's) are repaired on their own; E without
                # triangles of its own (carried, see carried_exterior) has none.
                if not triangles_all_of(e_mesh, s_mesh):
                    e_mesh = without_self_intersections(e_mesh, "exterior E", cleaning, known_clean=s_mesh,
                                                        repairs=repairs)
            proceed()
        inputs = replace(prepare_inputs(s_mesh, self.inner, e_mesh, orient=orient), shell_crossing_free=self.repair,
                         repairs=tuple(repairs))
        cleaning.extend(inputs.cleaning)
        return inputs, cleaning


class _InVain(Exception):
    """A finish that assumed S free of crossings learns that it is not (see :func:`check_inputs`)."""


def read_inputs(shell: Any, inner: Any, exterior: Any, *, units: str = "mm", up: str = "+z",
                repair: bool = True) -> ReadInputs:
    """S, I, E read, cleaned and brought to millimetres with +z up; S's crossing test started (see :class:`ReadInputs`)."""

    scale = units_scale(units)
    rotation = up_axis_rotation(up)
    cleaning: list[str] = []

    def to_internal(source: Any, what: str, notes: list[str]) -> trimesh.Trimesh | None:
        if source is None:
            return None
        # A dense scan in a coherent order (see in_spatial_order): every later stage walks its faces.
        m = in_spatial_order(load_mesh(source, what=what, cleaning=notes))
        m.vertices = (np.asarray(m.vertices) * scale) @ rotation.T
        return m

    def cleaned(source: Any, what: str, notes: list[str]) -> trimesh.Trimesh | None:
        m = to_internal(source, what, notes)
        return None if m is None else consistent_winding(drop_stray_pieces(m, what=what, cleaning=notes), what, notes)

    # I and E are read and cleaned on a second thread while S is (most of that work is numpy
    # and native code off the GIL): on a dense scan the main thread had a core to itself here.
    # Each keeps its own notes, reported in the order S, I, E whatever the timing, and a bad
    # S is reported before a bad I or E, as when they were read one after the other.
    i_notes: list[str] = []
    e_notes: list[str] = []
    others = in_background(lambda: (to_internal(inner, "inner I", i_notes), cleaned(exterior, "exterior E", e_notes)))
    s_test = None
    try:
        s_mesh = cleaned(shell, "shell S", cleaning)
        # S's exact crossing test (native, off the GIL) runs on a second thread while the rest goes on;
        # it raises a flag at its first crossing.
        seen = np.zeros(1, dtype=np.uint8)
        s_test = in_background(lambda: crossing_faces(np.asarray(s_mesh.vertices, dtype=np.float64),
                                                      np.asarray(s_mesh.faces, dtype=np.int64), found=seen)) if repair else None
        i_mesh, e_mesh = others.result()
    except BaseException:
        # A bad S, I or E: no native work may go on after the error (see surface.in_background).
        wait_for_background(others, s_test)
        raise
    cleaning.extend(i_notes + e_notes)
    return ReadInputs(s_mesh, i_mesh, e_mesh, cleaning, repair, s_test, seen if repair else None)


@dataclass(frozen=True)
class CheckedInputs:
    """Inputs that passed every check :func:`reconstruct` makes before any work.

    Attributes
    ----------
    inputs : VesselInputs
        S, I, E cleaned, in millimetres with +z up.
    cleaning : list of str
        Every change made to the inputs.
    target_cm3 : float
        V_t.
    hull : CappedSurfaces
        S and E capped the way the engine caps them, built once: the
        feasibility check, the first guess of k and the engine use these.
    grid : Grid
        The run's grid (r cells along S's longest side), made once: the memory
        check, I's orientation and the engine use it.
    options : ReconstructOptions
        What was checked.
    thickness : ThicknessModel or None
        The fitted wall-thickness model (:mod:`vesselcgal.stages.thickness`), None for the paper's one k.
    """

    inputs: Any
    cleaning: list
    target_cm3: float
    hull: Any
    grid: Grid
    options: ReconstructOptions
    thickness: Any = None

    @property
    def hull_cm3(self) -> float:
        """Volume enclosed by the capped shell (V_t is below it)."""
        return self.hull.shell_hull_mm3 / 1000.0


def check_inputs(
    shell: Any,
    inner: Any = None,
    exterior: Any = None,
    options: ReconstructOptions | None = None,
    *,
    memory_bytes: int | None = None,
    **option_values: Any,
) -> CheckedInputs:
    """Every check :func:`reconstruct` makes before any work (no field, no mesh is built).

    The options, the meshes (read, cleaned, analysed), the mouth against the up
    axis, the target against the volume the shell encloses and the grid against
    the memory. ``vesselcgal batch`` runs it on every row before it starts,
    the density sensitivity once for all its densities.

    Parameters
    ----------
    shell, inner, exterior
        As for :func:`reconstruct`.
    options : ReconstructOptions, optional
        What the reconstruction is asked (default: the defaults, with ``option_values``).
    memory_bytes : int, optional
        Memory the reconstruction may use (default: what the machine has available).
    **option_values
        Fields of :class:`~vesselcgal.options.ReconstructOptions` (``target_volume_cm3=``,
        ``resolution=``...), over ``options``.

    Returns
    -------
    CheckedInputs

    Raises
    ------
    BadInputError, InfeasibleTargetError
        Naming the input or the option at fault.
    """
    options = options_with(options, **option_values)
    vt = options.target_cm3
    engine, resolution, units, up, repair = options.engine, options.resolution, options.units, options.up, options.repair

    read = read_inputs(shell, inner, exterior, units=units, up=up, repair=repair)

    def finish(crossing, proceed=lambda: None):
        inputs, cleaning = read.finish(crossing, orient=False, proceed=proceed)
        proceed()
        hull = capped_surfaces(inputs, CAP_METHODS[engine])
        proceed()
        # The run's one grid, on S as repaired; I is oriented on the surfaces the engine measures
        # (on this grid's proxies where dense): their trees serve both.
        grid = Grid.around(*inputs.shell.bounds, resolution, PAD_CELLS)
        inputs, flips = orient_inner(inputs, hull, grid.spacing if engine == "cgal" else None)
        return inputs, cleaning + flips, hull, grid

    if read.shell_test is None:
        inputs, cleaning, hull, grid = finish(None)
    else:
        # While S's crossing test runs (1.5 s on both cores for 1.9 M faces), the rest goes on as if it
        # finds nothing, which it does for most inputs: E's test, the caps, E's proxy and I's
        # orientation fill the cores the test leaves idle (a 1.9 M-face vessel: 6.2 -> 5.3 s). The
        # test raises a flag at its first crossing, which stops that between steps; then, or should
        # CGAL fail to test S, all of it is done again on the repaired S, as if in order. So is an
        # error raised meanwhile, which the crossings may have caused.
        def proceed():
            if read.shell_crosses_itself_already():
                raise _InVain

        try:
            inputs, cleaning, hull, grid = finish(np.zeros(0, dtype=np.int64), proceed)
            failed = None
        except (BadInputError, InvalidOutputError, _InVain) as exc:
            failed = exc
        except BaseException:
            wait_for_background(read.shell_test)  # no native work outlives the error
            raise
        crossing = read.shell_crossing()
        if crossing is None or len(crossing):
            inputs, cleaning, hull, grid = finish(crossing)
        elif failed is not None:
            raise failed

    check_up_axis(inputs, up_axis_rotation(up), up, trust_up=options.trust_up)
    hull_cm3 = hull.shell_hull_mm3 / 1000.0
    if vt >= hull_cm3:
        raise InfeasibleTargetError(
            f"target {vt:.4g} cm³ exceeds the volume enclosed by the shell, {hull_cm3:.4g} cm³ "
            f"(by {vt - hull_cm3:.4g} cm³).{units_hint(longest_side_mm(inputs.shell), units, vt, hull_cm3)}"
        )
    check_memory_budget(grid, engine, memory_bytes=memory_bytes)
    # The thickness model's evidence and the user's measurements, checked against each other here.
    thickness = model_for(options, inputs, hull, grid.spacing)
    return CheckedInputs(inputs, cleaning, vt, hull, grid, options, thickness)


def result_geometry_in_background(mesh: trimesh.Trimesh, inputs, hull):
    """Surface areas and wall thickness statistics of a finished vessel (mm, mm²), computed on a
    second thread: the ``concurrent.futures.Future`` of their dict.

    The reconstructed inner surface is every output face with a vertex that is
    not one of S's; its wall thickness at a vertex is the distance to E. What
    reads the mesh's cache is read here; the thread gets arrays and the distance
    surface (whose tree no other stage builds meanwhile).
    """

    provenance = shell_provenance(mesh)
    # The corefinement copied S's vertices and marked them; every other vertex is new (it
    # reuses S's vertex where it meets one): no search, no tree of S's vertices.
    known_new = ~provenance[1] if provenance is not None and provenance[0] is inputs.shell else None
    v, f = np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.int64)
    sv, sf = np.asarray(inputs.shell.vertices, dtype=np.float64), np.asarray(inputs.shell.faces, dtype=np.int64)
    # The engine's tree of D_E's surface (built once; its proxy where E is dense, see CappedSurfaces.field_surface).
    wall_surface = hull.field_surface("distance_surface")
    return in_background(lambda: _geometry(v, f, sv, sf, known_new, wall_surface))


def _geometry(v: np.ndarray, f: np.ndarray, sv: np.ndarray, sf: np.ndarray, new_vertex: np.ndarray | None,
              wall_surface) -> dict:

    if new_vertex is None:
        # Only whether a vertex lies within 1e-9 of S's matters: a bounded search (exact
        # below its bound, inf beyond) prunes nearly everything; threads do not change it.
        tree = cKDTree(sv, balanced_tree=False, compact_nodes=False)
        d_shell, _ = tree.query(v, distance_upper_bound=1e-6, workers=default_threads() or -1)
        new_vertex = d_shell > 1e-9
    inner_faces = new_vertex[f].any(axis=1)
    area = face_areas(v, f)
    pts = v[new_vertex]
    wall = wall_surface.distances(pts) if len(pts) else np.zeros(0)
    return {
        "surface_area_mm2": float(area.sum()),
        "shell_area_mm2": float(face_areas(sv, sf).sum()),  # trimesh's area, no (F, 3, 3) copy
        "inner_surface_area_mm2": float(area[inner_faces].sum()),
        "wall_thickness_mm": {
            "min": float(wall.min()) if len(wall) else None,
            "median": float(np.median(wall)) if len(wall) else None,
            "max": float(wall.max()) if len(wall) else None,
        },
        # Per height band (above S's lowest point, mm): how the wall runs from the floor to the rim.
        "wall_thickness_profile": wall_profile(pts, wall, float(sv[:, 2].min())),
    }


def intersecting_faces_from_shell(mesh: trimesh.Trimesh, shell: trimesh.Trimesh, *, limit: int = 1000) -> int:
    """How many of ``mesh``'s self-intersecting faces are triangles of the shell S (all three corners S's vertices).

    The output keeps S's triangles unchanged, so these are S's own defects, not the reconstruction's.
    """

    faces = crossing_faces(mesh.vertices, mesh.faces, limit=limit)
    if len(faces) == 0:
        return 0
    corners = np.asarray(mesh.vertices)[np.asarray(mesh.faces)[faces]].reshape(-1, 3)
    dist, _ = cKDTree(np.asarray(shell.vertices)).query(corners)
    return int(np.all((dist <= 1e-9).reshape(-1, 3), axis=1).sum())


def reconstruct(
    shell: Any = None,
    inner: Any = None,
    exterior: Any = None,
    *,
    scan: Any = None,
    target_volume_cm3: float | None = None,
    weight_g: float | None = None,
    density_g_cm3: float | None = None,
    resolution: int = 300,
    epsilon: float = 1e-4,
    engine: EngineName = "cgal",
    units: str = "mm",
    up: str = "+z",
    max_iterations: int = 30,
    on_iteration: Callable[[Iteration], None] | None = None,
    check: bool = False,
    repair: bool = True,
    trust_up: bool = False,
    thickness_model: str | None = None,
    base_thickness_mm: float | None = None,
    wall_thickness: Any = None,
    inner_depth_mm: float | None = None,
) -> Result:
    """Reconstruct the inner surface of a vessel so that its material volume is V_t.

    Parameters
    ----------
    shell : path or trimesh.Trimesh
        S, the outer shell, open at the mouth.
    inner : path or trimesh.Trimesh, optional
        I, known inner patches with normals into the cavity.
    exterior : path or trimesh.Trimesh, optional
        E, S without solid parts (handles, foot); defaults to S.
    scan : path or trimesh.Trimesh, optional
        Instead of S, I and E: one scanned mesh, split into them first
        (:func:`vesselcgal.split.split_file`; a labelled PLY's ``part`` is taken
        as given); the report's ``split`` holds the split's decisions.
    target_volume_cm3 : float, optional
        V_t directly; otherwise ``weight_g / density_g_cm3``.
    resolution : int
        r, cells along the longest side of S's bounding box.
    epsilon : float
        Relative volume tolerance ε.
    engine : {"voxel", "cgal"}
    units : {"mm", "cm", "m", "in"}
        Units of the input meshes; ``Result.mesh`` keeps them (the command line
        writes millimetres).
    up : str
        Up axis of the inputs, e.g. "+z" or "-y".
    max_iterations : int
        Most full builds of the voxel engine's solver (regula falsi). The cgal
        engine solves on its surrogate and needs 2–3 full builds, at most
        ``min(max_iterations, 5)``.
    on_iteration : callable, optional
        Called with each full build's :class:`vesselcgal.solver.Iteration`
        (``k_mm``, ``volume_cm3``, ``delta``, ``seconds``) as it finishes.
    check : bool
        False (default): a result that did not converge or failed its validity
        checks is returned, with ``converged`` / ``valid`` False in its report.
        True: raise instead (the result is kept in the exception's ``result``).
    repair : bool
        True (default): faces of S (and E) that cross each other are removed with
        a few rings around them and the holes refilled (CGAL hole filling) before
        the build; every other vertex stays exact and ``cleaning`` says what
        changed. False: S is kept as scanned and its crossings pass into the output.
    trust_up : bool
        False (default): a main opening facing more than 75° away from ``up``
        (a vessel lying on its side or upside down) is a :class:`BadInputError`,
        since no capacity would be meaningful; True goes on (with a warning).
    thickness_model : {"uniform", "fitted"}, optional
        The wall-thickness model (:mod:`vesselcgal.stages.thickness`): ``uniform``, the
        paper's one offset k (the default), or ``fitted``, a thickness along the height
        fitted to the rim, I and the measurements below (the default when one is given),
        with one free parameter solved for V_t. The report's ``thickness_model`` has it.
    base_thickness_mm : float, optional
        Measured thickness of the floor at the centre, along the up axis (mm).
    wall_thickness : str or sequence of (height_mm, thickness_mm), optional
        Measured wall thickness at heights above the vessel's lowest point (mm), e.g. ``"20:4.5,60:3.8"``.
    inner_depth_mm : float, optional
        Measured depth from the rim plane to the floor at the centre (mm).

    Returns
    -------
    Result

    Raises
    ------
    BadInputError, InfeasibleTargetError
        Unusable inputs; nothing is computed.
    NotConvergedError
        Only with ``check=True``: the solver did not reach ε.
    InvalidOutputError
        Only with ``check=True``: the mesh failed a validity check (closed,
        manifold, one piece, no self-intersections); the message names it.
    """
    options = ReconstructOptions(
        target_volume_cm3=target_volume_cm3, weight_g=weight_g, density_g_cm3=density_g_cm3, resolution=resolution,
        epsilon=epsilon, engine=engine, units=units, up=up, repair=repair, max_iterations=max_iterations,
        trust_up=trust_up, thickness_model=thickness_model, base_thickness_mm=base_thickness_mm,
        wall_thickness=wall_thickness, inner_depth_mm=inner_depth_mm)
    return reconstruct_with(shell, inner, exterior, options, on_iteration=on_iteration, check=check, scan=scan)


def split_inputs(scan: Any, options: ReconstructOptions, split_options: dict | None = None) -> tuple:
    """S, I and E of one scan in the options' frame (units, up axis), and the split's decisions.

    Raises
    ------
    BadInputError
        The scan holds no vessel, several, or is unreadable.
    """
    parts, frame = split_file(scan, units=options.units, up=options.up, **(split_options or {}))
    decisions = dict(parts.decisions, units=frame.units, up=frame.up)
    if not isinstance(scan, trimesh.Trimesh):
        decisions["scan"] = str(scan)
    return frame.to_input(parts.shell), frame.to_input(parts.inner), frame.to_input(parts.exterior), decisions


def reconstruct_with(shell: Any, inner: Any, exterior: Any, options: ReconstructOptions, *,
                     on_iteration: Callable[[Iteration], None] | None = None, check: bool = False,
                     scan: Any = None, split_options: dict | None = None) -> Result:
    """:func:`reconstruct` with its options as one value (what the command line and the batch pass).

    ``scan`` (with ``split_options``, the keywords of :func:`vesselcgal.split.split_file`) instead of
    ``shell``, ``inner`` and ``exterior``: see :func:`split_inputs`.
    """

    if scan is not None:
        if shell is not None or inner is not None or exterior is not None:
            raise BadInputError("give either one scan or the shell S (with I and E), not both")
        shell, inner, exterior, decisions = split_inputs(scan, options, split_options)
        result = reconstruct_with(shell, inner, exterior, options, on_iteration=on_iteration, check=check)
        result.report["split"] = decisions
        return result
    if shell is None:
        raise BadInputError("no input: give the shell S (and I, E) or one scan")
    t_start = time.perf_counter()
    engine, resolution, epsilon, units, up = options.engine, options.resolution, options.epsilon, options.units, options.up
    scale = options.mm_per_unit
    rotation = capacity_mod.up_axis_rotation(up)

    timings: dict[str, float] = {}
    t = time.perf_counter()
    checked = check_inputs(shell, inner, exterior, options)
    inputs, vt, hull_cm3 = checked.inputs, checked.target_cm3, checked.hull_cm3
    warnings = input_warnings(inputs, rotation, up, units)
    timings["load"] = time.perf_counter() - t

    eng = make_engine(engine, inputs, resolution, checked.hull, grid=checked.grid, thickness=checked.thickness)
    h = eng.grid.spacing

    warnings += repair_warnings(inputs.repairs, h)  # a repair that moved S by more than a few cells
    # Steiner's parallel-body formula for the first k and dV/dk (the solid parts outside E's enclosure are fixed).
    k_start, slope = first_guess(checked.hull, inputs.exterior, vt, h, eng.k_max, checked.thickness)
    try:
        solve, builds, _ = solve_for_target(eng, vt, epsilon=epsilon, k_start=k_start, slope=slope,
                                            max_iterations=options.max_iterations, on_iteration=on_iteration)
    except InfeasibleTargetError as exc:
        hint = units_hint(longest_side_mm(inputs.shell), units, vt, hull_cm3)
        if checked.thickness is not None:
            hint += (" With the fitted thickness model the evidence fixes part of the wall (see the report's "
                     "thickness_model): the measurements and the target disagree, or use --thickness-model uniform.")
        raise InfeasibleTargetError(f"{exc}.{hint}".replace("..", ".")) from None
    best = builds[solve.k_mm]
    mesh = best.mesh(keep=False)  # the CGAL engine's corefinement runs here, for this build only
    timings.update(eng.timings)
    built = {"volume_mm3": best.volume_mm3, "dropped_components": best.dropped_components,
             "connect_method": eng.connect_method(), "counters": eng.counters(), "grid_shape": list(eng.grid.shape),
             "spacing_mm": h}
    # The engine's fields, trees and builds are done with: free them before the checks
    # (on a dense scan they are most of the peak memory).
    del eng, builds, best
    gc.collect()

    # The output in the caller's frame and units, and its written order (native, off the GIL) on a
    # second thread while the checks and the capacity run; so are the areas and wall thickness.
    if scale == 1.0 and np.array_equal(rotation, np.eye(3)):
        out = mesh  # millimetres, +z up: the same mesh (a copy took 0.2 s at 2 M faces); only read from here on
    else:
        out = mesh.copy()
        out.vertices = (np.asarray(out.vertices) @ rotation) / scale
    written_order = in_background(canonical_order_arrays, np.asarray(out.vertices), np.asarray(out.faces))
    geometry_future = result_geometry_in_background(mesh, inputs, checked.hull)
    try:
        return _checked_result(mesh, out, inputs, checked, solve, built, written_order, geometry_future, timings,
                               t_start=t_start, engine=engine, resolution=resolution, epsilon=epsilon, units=units,
                               up=up, warnings=warnings, check=check)
    except BaseException:
        wait_for_background(written_order, geometry_future)  # no native work outlives the error
        raise


def _checked_result(mesh, out, inputs, checked, solve, built, written_order, geometry_future, timings, *, t_start,
                    engine, resolution, epsilon, units, up, warnings, check) -> "Result":
    """The output's checks, capacity and report: the end of :func:`reconstruct`."""

    vt, cleaning = checked.target_cm3, checked.cleaning
    h = built["spacing_mm"]
    t = time.perf_counter()
    # The output keeps S's triangles: when S was tested, only the others are.
    checks = mesh_checks(mesh, known_clean=inputs.shell if inputs.shell_crossing_free else None)
    # A self-intersecting input shell makes the output self-intersect too: say whose fault it is.
    # The CGAL corefinement keeps all of S's surface in the output, so a clean output has a clean S.
    if checks.get("self_intersecting_faces") == 0 and built["connect_method"] == "cgal-corefinement":
        checks["input_shell_self_intersecting_faces"] = 0
    else:
        checks["input_shell_self_intersecting_faces"] = self_intersecting_faces(inputs.shell.vertices, inputs.shell.faces)[0]
    n_crossing = checks.get("self_intersecting_faces", 0)
    # Always present (0 when none cross; -1 like its total when CGAL could not test the mesh).
    checks["self_intersecting_faces_from_shell"] = (intersecting_faces_from_shell(mesh, inputs.shell)
                                                    if n_crossing > 0 else int(n_crossing))
    timings["checks"] = time.perf_counter() - t
    t = time.perf_counter()
    capacity = None
    try:
        # Brim-full at the spill level of the finished vessel: the rim's lowest
        # point, which may lie above S's cut boundary when S keeps the rim top.
        capacity = capacity_mod.measure_capacity(mesh, spill_hint_mm=inputs.opening_min_height).to_dict()
    except BadInputError as exc:
        checks["capacity_error"] = str(exc)
    timings["capacity"] = time.perf_counter() - t
    t = time.perf_counter()
    geometry = geometry_future.result()
    timings["geometry"] = time.perf_counter() - t

    report = build_report(
        engine=engine,
        resolution=int(resolution),
        epsilon=float(epsilon),
        target_cm3=vt,
        # The output mesh's own volume (the solver's came from the same solid).
        material_cm3=(checks["volume_mm3"] if checks.get("manifold") else built["volume_mm3"]) / 1000.0,
        solve=solve,
        checks=checks,
        capacity=capacity,
        timings=timings,
        total_s=time.perf_counter() - t_start,
        units=units,
        up=up,
        cleaning=cleaning,
        dropped_components=built["dropped_components"],
        surrogate_evaluations=solve.surrogate_evaluations,
        nlopt_result=solve.nlopt_result,
        connect_method=built["connect_method"],
        geometry=geometry,
        grid={"spacing_mm": h, "shape": built["grid_shape"]},
    )

    # The capacity and the material lie in the volume the feasibility check used.
    enclosed = enclosed_volume_warning(report["capacity_ml"], report["material_volume_cm3"], checked.hull_cm3)
    report["warnings"] = warnings + ([enclosed] if enclosed else [])
    if capacity is None:  # a missing capacity always says why
        report["capacity_missing_reason"] = checks.get("capacity_error") or "the capacity could not be measured"
    report.update({key: int(n) for key, n in built["counters"].items()})
    report["thickness_model"] = thickness_report(checked.thickness, solve.k_mm, float(inputs.shell.vertices[:, 2].min()),
                                                 checked.options)
    proxies = checked.hull.proxy_report()
    if proxies:  # dense inputs only: the fields measured simplified surfaces (see vesselcgal.proxy)
        report["field_proxies"] = proxies
    if inputs.repairs:  # inputs that crossed themselves: each repair with every region (see vesselcgal.repair)
        report["input_repairs"] = [{"mesh": what, "crossing_faces": int(crossing), "max_displacement_mm": float(shift),
                                    "regions": list(regions)} for what, crossing, shift, regions in inputs.repairs]
    if out is mesh:
        forget(out)  # the output's edge topology and Manifold were for the checks
    keep_written_order(out, written_order.result())
    result = Result(out, report)
    if check:

        failed = failed_checks(report)
        if not report["converged"]:
            raise NotConvergedError("reconstruction " + "; ".join(failed), result)
        if not report["valid"]:
            raise InvalidOutputError("reconstruction is invalid: " + "; ".join(failed), result)
    return result
