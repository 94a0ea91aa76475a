"""Composition of the stages: inputs → engine → solver → checks → capacity → report."""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any, Callable, Literal

import numpy as np
import trimesh

from .volume import signed_volume
from .errors import BadInputError, InfeasibleTargetError, InvalidOutputError, NotConvergedError
from .io import drop_stray_pieces, load_mesh, units_scale
from .offset import steiner_offset
from .sanity import input_warnings, units_hint
from .solver import Iteration, solve_wall_offset, solve_with_surrogate

EngineName = Literal["voxel", "cgal"]
ENGINES = ("voxel", "cgal")


@dataclass(frozen=True)
class Result:
    """A finished reconstruction.

    Attributes
    ----------
    mesh : trimesh.Trimesh
        The closed vessel, in the input's units and orientation.
    report : dict
        The JSON report (see README for its keys).
    """

    mesh: trimesh.Trimesh
    report: dict

    @property
    def converged(self) -> bool:
        return bool(self.report["converged"])

    @property
    def valid(self) -> bool:
        return bool(self.report["valid"])


def target_volume(target_volume_cm3: float | None, weight_g: float | None, density_g_cm3: float | None) -> float:
    """V_t = w / ρ (Eq. 1), or the given volume; validated."""
    if target_volume_cm3 is not None:
        if weight_g is not None or density_g_cm3 is not None:
            raise BadInputError("give either a target volume or weight and density, not both")
        v = float(target_volume_cm3)
    else:
        if weight_g is None or density_g_cm3 is None:
            raise BadInputError("give a target volume (cm³) or both weight (g) and density (g/cm³)")
        w, rho = float(weight_g), float(density_g_cm3)
        if not (np.isfinite(w) and w > 0):
            raise BadInputError(f"weight must be a positive number of grams, got {weight_g!r}")
        if not (np.isfinite(rho) and rho > 0):
            raise BadInputError(f"density must be a positive number of g/cm³, got {density_g_cm3!r}")
        v = w / rho
    if not (np.isfinite(v) and v > 0):
        raise BadInputError(f"target volume must be a positive number of cm³, got {v!r}")
    return v


#: Peak bytes per grid node of the dense engines (measured ~60-100; kept on the safe side).
#: Peak bytes per grid node: the voxel engine holds dense r³ arrays; the CGAL
#: engine only its band of blocks (measured: ~750 MB at r = 300, see benchmarks).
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


def check_memory_budget(bounds: np.ndarray, resolution: int, engine: str = "voxel", *,
                        memory_bytes: int | None = None) -> None:
    """Refuse, before any work, a resolution whose grid would not fit in memory.

    ``memory_bytes``: the memory the reconstruction may use (default: what the machine has available).
    """
    from .engines.voxel import PAD_CELLS
    from .grid import Grid

    grid = Grid.around(bounds[0], bounds[1], resolution, PAD_CELLS)
    need = grid.n_nodes * BYTES_PER_NODE[engine]
    have = available_memory_bytes() if memory_bytes is None else int(memory_bytes)
    if need > 0.8 * have:
        raise BadInputError(
            f"resolution {resolution} needs a {grid.shape[0]}×{grid.shape[1]}×{grid.shape[2]} grid, about "
            f"{need / 1e9:.1f} GB, more than the {0.8 * have / 1e9:.1f} GB available; use a lower --resolution"
        )


def check_options(engine: str, resolution: Any, epsilon: Any) -> None:
    """Validate the options shared by every reconstruction; raises BadInputError naming the bad one."""
    if engine not in ENGINES:
        raise BadInputError(f"engine must be one of {ENGINES}, got {engine!r}")
    if not (isinstance(resolution, (int, np.integer)) and 16 <= resolution <= 1200):
        raise BadInputError(f"resolution must be an integer between 16 and 1200, got {resolution!r}")
    if not (0 < float(epsilon) < 0.5):
        raise BadInputError(f"epsilon must be in (0, 0.5), got {epsilon!r}")


def consistent_winding(mesh: trimesh.Trimesh, what: str, cleaning: list[str]) -> trimesh.Trimesh:
    """The mesh with consistently wound faces, outward when it can be capped into a solid."""
    if not mesh.is_winding_consistent:
        before = np.asarray(mesh.faces).copy()
        trimesh.repair.fix_winding(mesh)
        changed = int(np.any(np.asarray(mesh.faces) != before, axis=1).sum())
        cleaning.append(f"{what}: re-wound {changed} faces to a consistent orientation")
    try:
        from .topology import boundary_loops, capped

        hull = capped(mesh, boundary_loops(mesh))[0]
        if hull.is_watertight and signed_volume(hull) < 0:
            mesh.invert()
            cleaning.append(f"{what}: was inside out (normals pointing inwards); flipped")
    except BadInputError:
        pass  # a broken boundary is reported, with its name, by prepare_inputs
    return mesh


def without_self_intersections(mesh: trimesh.Trimesh, what: str, cleaning: list[str]) -> trimesh.Trimesh:
    """The mesh with its crossing faces repaired locally (S's crossings would pass into the output)."""
    from .repair import repair_self_intersections

    try:
        fix = repair_self_intersections(mesh, what=what)
    except BadInputError as exc:
        raise BadInputError(str(exc) if str(exc).startswith(what) else f"{what}: {exc}") from None
    except ValueError as exc:  # the native test refuses a mesh that is not edge-manifold
        raise BadInputError(f"{what}: {exc}; repair the mesh (it must be a 2-manifold with boundary)") from None
    if fix is None:
        return mesh
    cleaning.append(
        f"{what}: crossed itself at {fix.intersecting_faces} faces; removed {fix.removed_faces} faces around "
        f"the crossings and refilled the holes with {fix.filled_faces} (largest displacement "
        f"{fix.max_displacement_mm:.3g} mm; every other vertex unchanged)"
    )
    return fix.mesh


def load_inputs(shell: Any, inner: Any, exterior: Any, *, units: str = "mm", up: str = "+z", repair: bool = True):
    """S, I, E read, cleaned, brought to millimetres with +z up and analysed.

    Returns
    -------
    inputs : VesselInputs
    cleaning : list of str
        Every change made to the inputs, for the report.
    """
    from .capacity import up_axis_rotation
    from .inputs import prepare_inputs

    scale = units_scale(units)
    rotation = up_axis_rotation(up)
    cleaning: list[str] = []

    def to_internal(source: Any, what: str) -> trimesh.Trimesh | None:
        if source is None:
            return None
        m = load_mesh(source, what=what, cleaning=cleaning)
        m.vertices = (np.asarray(m.vertices) * scale) @ rotation.T
        return m

    s_mesh = consistent_winding(drop_stray_pieces(to_internal(shell, "shell S"), what="shell S", cleaning=cleaning), "shell S", cleaning)
    if repair:
        s_mesh = without_self_intersections(s_mesh, "shell S", cleaning)
    i_mesh = to_internal(inner, "inner I")
    e_mesh = to_internal(exterior, "exterior E")
    if e_mesh is not None:
        e_mesh = consistent_winding(drop_stray_pieces(e_mesh, what="exterior E", cleaning=cleaning), "exterior E", cleaning)
        if repair:
            e_mesh = without_self_intersections(e_mesh, "exterior E", cleaning)
    inputs = prepare_inputs(s_mesh, i_mesh, e_mesh)
    cleaning.extend(inputs.cleaning)
    return inputs, cleaning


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
    hull_cm3 : float
        Volume enclosed by the capped shell (V_t is below it).
    """

    inputs: Any
    cleaning: list
    target_cm3: float
    hull_cm3: float


def check_inputs(
    shell: Any,
    inner: Any = None,
    exterior: Any = None,
    *,
    target_volume_cm3: float | None = None,
    weight_g: float | None = None,
    density_g_cm3: float | None = None,
    resolution: int = 300,
    epsilon: float = 1e-4,
    engine: str = "cgal",
    units: str = "mm",
    up: str = "+z",
    memory_bytes: int | None = None,
    repair: bool = True,
) -> CheckedInputs:
    """Every check :func:`reconstruct` makes before any work (no field, no mesh is built).

    Options, the target, the meshes (read, cleaned, analysed), the target
    against the volume the shell encloses and the grid against the memory.
    ``vesselcgal batch`` runs it on every row before it starts.

    Parameters
    ----------
    shell, inner, exterior, target_volume_cm3, weight_g, density_g_cm3, resolution, epsilon, engine, units, up
        As for :func:`reconstruct`.
    memory_bytes : int, optional
        Memory the reconstruction may use (default: what the machine has available).
    repair : bool
        Whether self-crossing faces of S and E are repaired (see :func:`reconstruct`).

    Returns
    -------
    CheckedInputs

    Raises
    ------
    BadInputError, InfeasibleTargetError
        Naming the input at fault.
    """
    check_options(engine, resolution, epsilon)
    vt = target_volume(target_volume_cm3, weight_g, density_g_cm3)
    units_scale(units)
    inputs, cleaning = load_inputs(shell, inner, exterior, units=units, up=up, repair=repair)
    hull_cm3 = signed_volume(inputs.shell_hull) / 1000.0
    if vt >= hull_cm3:
        size_mm = float(np.ptp(np.asarray(inputs.shell.vertices), axis=0).max())
        raise InfeasibleTargetError(
            f"target {vt:.4g} cm³ exceeds the volume enclosed by the shell, {hull_cm3:.4g} cm³ "
            f"(by {vt - hull_cm3:.4g} cm³).{units_hint(size_mm, units, vt, hull_cm3)}"
        )
    check_memory_budget(inputs.shell.bounds, int(resolution), engine, memory_bytes=memory_bytes)
    return CheckedInputs(inputs, cleaning, vt, hull_cm3)


def make_engine(engine: str, inputs, resolution: int):
    """The engine named ``engine`` with its k-independent work done."""
    if engine == "voxel":
        from .engines.voxel import VoxelEngine

        return VoxelEngine(inputs, resolution)
    from .engines.cgal import CgalEngine

    return CgalEngine(inputs, resolution)


def result_geometry(mesh: trimesh.Trimesh, inputs) -> dict:
    """Surface areas and wall thickness statistics of a finished vessel (mm, mm²).

    The reconstructed inner surface is every output face with a vertex that is
    not one of S's; its wall thickness at a vertex is the distance to E.
    """
    from scipy.spatial import cKDTree

    from .distance_field import exact_distance

    d_shell, _ = cKDTree(inputs.shell.vertices).query(mesh.vertices)
    new_vertex = d_shell > 1e-9
    inner_faces = new_vertex[mesh.faces].any(axis=1)
    area = mesh.area_faces
    surface = inputs.distance_surface
    pts = mesh.vertices[new_vertex]
    wall = exact_distance(surface.vertices, surface.faces, pts) if len(pts) else np.zeros(0)
    return {
        "surface_area_mm2": float(area.sum()),
        "shell_area_mm2": float(inputs.shell.area),
        "inner_surface_area_mm2": float(area[inner_faces].sum()),
        "wall_thickness_mm": {
            "min": float(wall.min()) if len(wall) else None,
            "median": float(np.median(wall)) if len(wall) else None,
            "max": float(wall.max()) if len(wall) else None,
        },
    }


def intersecting_faces_from_shell(mesh: trimesh.Trimesh, shell: trimesh.Trimesh, *, limit: int = 1000) -> int:
    """How many of ``mesh``'s self-intersecting faces are triangles of the shell S (all three corners S's vertices).

    The output keeps S's triangles unchanged, so these are S's own defects, not the reconstruction's.
    """
    from scipy.spatial import cKDTree

    from ._native_loader import load_native

    pairs = load_native().self_intersections(np.asarray(mesh.vertices, dtype=np.float64),
                                             np.asarray(mesh.faces, dtype=np.int64), limit)
    faces = np.unique(pairs)
    if len(faces) == 0:
        return 0
    corners = np.asarray(mesh.vertices)[np.asarray(mesh.faces)[faces]].reshape(-1, 3)
    dist, _ = cKDTree(np.asarray(shell.vertices)).query(corners)
    return int(np.all((dist <= 1e-9).reshape(-1, 3), axis=1).sum())


def reconstruct(
    shell: Any,
    inner: Any = None,
    exterior: Any = None,
    *,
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
        engine solves on its surrogate and needs 2–3 full builds (at most 5).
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
    from . import capacity as capacity_mod
    from .checks import mesh_checks, self_intersecting_faces

    t_start = time.perf_counter()
    if max_iterations < 1:
        raise BadInputError(f"max_iterations must be at least 1, got {max_iterations!r}")
    scale = units_scale(units)
    rotation = capacity_mod.up_axis_rotation(up)

    timings: dict[str, float] = {}
    t = time.perf_counter()
    checked = check_inputs(
        shell, inner, exterior, target_volume_cm3=target_volume_cm3, weight_g=weight_g, density_g_cm3=density_g_cm3,
        resolution=resolution, epsilon=epsilon, engine=engine, units=units, up=up, repair=repair,
    )
    inputs, cleaning, vt, hull_cm3 = checked.inputs, checked.cleaning, checked.target_cm3, checked.hull_cm3
    warnings = input_warnings(inputs, rotation, up, units)
    size_mm = float(np.ptp(np.asarray(inputs.shell.vertices), axis=0).max())
    timings["load"] = time.perf_counter() - t

    eng = make_engine(engine, inputs, int(resolution))
    h = eng.grid.spacing
    builds: dict[float, Any] = {}

    def volume_of(k: float) -> float:
        built = eng.build(k)
        builds[k] = built
        return built.volume_mm3 / 1000.0

    # Steiner's parallel-body formula for the first k and dV/dk (the solid parts outside E's enclosure are fixed).
    fixed = hull_cm3 * 1000.0 - float(signed_volume(inputs.exterior_hull))
    k_guess, slope = steiner_offset(inputs.exterior, vt * 1000.0, max(fixed, 0.0))
    k_start = min(max(k_guess, 1.5 * h), 0.5 * eng.k_max)
    bounds = dict(epsilon=float(epsilon), k_min=0.5 * h, k_max=eng.k_max, k_start=k_start, on_iteration=on_iteration)
    try:
        if hasattr(eng, "surrogate"):
            # dV/dk: the inner surface's area, from the same formula.
            solve = solve_with_surrogate(volume_of, lambda k: eng.surrogate(k) / 1000.0, vt, slope=slope / 1000.0, **bounds)
        else:
            solve = solve_wall_offset(volume_of, vt, max_iterations=max_iterations, **bounds)
    except InfeasibleTargetError as exc:
        raise InfeasibleTargetError(f"{exc}.{units_hint(size_mm, units, vt, hull_cm3)}".replace("..", ".")) from None
    best = builds[solve.k_mm]
    mesh = best.mesh()  # the CGAL engine's corefinement runs here, for this build only
    timings.update(eng.timings)

    t = time.perf_counter()
    checks = mesh_checks(mesh)
    # A self-intersecting input shell makes the output self-intersect too: say whose fault it is.
    # The CGAL corefinement keeps all of S's surface in the output, so a clean output has a clean S.
    if checks.get("self_intersecting_faces") == 0 and getattr(eng, "connect_method", "") == "cgal-corefinement":
        checks["input_shell_self_intersecting_faces"] = 0
    else:
        checks["input_shell_self_intersecting_faces"] = self_intersecting_faces(inputs.shell.vertices, inputs.shell.faces)[0]
    if checks.get("self_intersecting_faces", 0) > 0:
        checks["self_intersecting_faces_from_shell"] = intersecting_faces_from_shell(mesh, inputs.shell)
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
    geometry = result_geometry(mesh, inputs)
    timings["geometry"] = time.perf_counter() - t
    from .report import build_report

    report = build_report(
        engine=engine,
        resolution=int(resolution),
        epsilon=float(epsilon),
        target_cm3=vt,
        # The output mesh's own volume (the solver's came from the same solid).
        material_cm3=(checks["volume_mm3"] if checks.get("manifold") else best.volume_mm3) / 1000.0,
        solve=solve,
        checks=checks,
        capacity=capacity,
        timings=timings,
        total_s=time.perf_counter() - t_start,
        units=units,
        up=up,
        cleaning=cleaning,
        dropped_components=best.dropped_components,
        surrogate_evaluations=getattr(solve, "surrogate_evaluations", 0),
        nlopt_result=getattr(solve, "nlopt_result", ""),
        connect_method=getattr(eng, "connect_method", "manifold3d-boolean"),
        geometry=geometry,
        grid={"spacing_mm": h, "shape": list(eng.grid.shape)},
    )
    report["warnings"] = warnings
    if hasattr(eng, "isosurface_runs"):
        # Full builds are complete meshes; Mesh_3 ran for some, the others moved its vertices.
        report["isosurface_meshings"] = int(eng.isosurface_runs)
        report["isosurface_projections"] = int(eng.projections)
        report["isosurface_manifold_reruns"] = int(eng.manifold_reruns)
    # Back to the caller's frame and units.
    out = mesh.copy()
    out.vertices = (np.asarray(out.vertices) @ rotation) / scale
    result = Result(out, report)
    if check:
        from .report import failed_checks

        failed = failed_checks(report)
        if not report["converged"]:
            raise NotConvergedError("reconstruction " + "; ".join(failed), result)
        if not report["valid"]:
            raise InvalidOutputError("reconstruction is invalid: " + "; ".join(failed), result)
    return result
