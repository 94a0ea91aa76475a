"""Validation of the engines against each other and against ground truth.

For a generated vessel both engines reconstruct it from S, I, E and its true
material volume; the row records what the CGAL engine issue asks to hold:
agreement of k (in cells) and of the filling curves between the engines, the
filling curve and inner surface against the truth, validity of the output,
I kept (distance of I's vertices to the output) and S kept exactly.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import trimesh
from scipy.spatial import cKDTree

from .capacity import CapacityResult, capacity_at, measure_capacity
from .data import build_vessel
from .errors import BadInputError
from .io import load_mesh
from .pipeline import reconstruct
from .prepare import cut_interior
from .surface import exact_distance


@dataclass
class EngineRun:
    """One engine's reconstruction of one vessel, with its measurements."""

    engine: str
    seconds: float
    report: dict
    mesh: trimesh.Trimesh
    level_ml: list[float] = field(default_factory=list)


def _kept_distances(result: trimesh.Trimesh, shell: trimesh.Trimesh, inner: trimesh.Trimesh | None) -> tuple[float, float | None]:
    """Largest distance of S's vertices to the output's vertices, and of I's vertices to its surface."""

    s_dist = float(cKDTree(result.vertices).query(shell.vertices)[0].max())
    i_dist = None
    if inner is not None:
        i_dist = float(exact_distance(result.vertices, result.faces, inner.vertices).max())
    return s_dist, i_dist


def inner_surface_distance(result: trimesh.Trimesh, shell: trimesh.Trimesh, inner_truth: trimesh.Trimesh) -> float:
    """Mean distance (mm) of the reconstructed inner surface's vertices to the true one.

    The reconstructed inner surface is every output vertex that is not one of S's.
    """

    d_s, _ = cKDTree(shell.vertices).query(result.vertices)
    pts = result.vertices[d_s > 1e-6]
    return float(exact_distance(inner_truth.vertices, inner_truth.faces, pts).mean())


def run_engine(engine: str, shell, inner, exterior, target_cm3: float, resolution: int, heights: list[float]) -> EngineRun:

    t = time.perf_counter()
    res = reconstruct(shell, inner, exterior, target_volume_cm3=target_cm3, resolution=resolution, engine=engine)
    seconds = time.perf_counter() - t
    levels = [capacity_at(res.mesh, h) for h in heights]
    return EngineRun(engine, seconds, res.report, res.mesh, levels)


def validate_generated(name: str, resolution: int = 150, engines: tuple[str, ...] = ("cgal", "voxel")) -> dict:
    """Both engines on one generated vessel; a JSON-ready row of the validation table."""

    v = build_vessel(name)
    heights = [lv["height_mm"] for lv in v.info["levels"]]
    truth_ml = [lv["ml"] for lv in v.info["levels"]]
    row: dict = {"vessel": name, "resolution": resolution, "uniform_wall": bool(v.info["uniform_wall"])}
    runs = {e: run_engine(e, v.shell, v.inner, v.exterior, v.info["material_volume_cm3"], resolution, heights) for e in engines}
    for e, run in runs.items():
        rep = run.report
        row[e] = {
            "converged": rep["converged"],
            "valid": rep["valid"],
            "k_mm": rep["k_mm"],
            "relative_error": rep["relative_error"],
            "full_builds": rep["full_builds"],
            "seconds": run.seconds,
            "faces": rep["checks"]["faces"],
            "curve_error_max": max(abs(g - t) / t for g, t in zip(run.level_ml, truth_ml)),
            "curve_errors": [(g - t) / t for g, t in zip(run.level_ml, truth_ml)],
            "inner_distance_mean_mm": inner_surface_distance(run.mesh, v.shell, v.inner_truth),
            "checks": {k: rep["checks"][k] for k in ("closed", "manifold", "components", "self_intersecting_faces")},
        }
        s_dist, i_dist = _kept_distances(run.mesh, v.shell, v.inner)
        row[e]["shell_vertex_offset_mm"] = s_dist
        row[e]["inner_vertex_distance_cells"] = None if i_dist is None else i_dist / rep["grid"]["spacing_mm"]
        row[e]["spacing_mm"] = rep["grid"]["spacing_mm"]
    if "cgal" in runs and "voxel" in runs:
        a, b = runs["cgal"], runs["voxel"]
        row["k_difference_cells"] = abs(a.report["k_mm"] - b.report["k_mm"]) / a.report["grid"]["spacing_mm"]
        row["curve_difference_max"] = max(abs(x - y) / y for x, y in zip(a.level_ml, b.level_ml))
    return row


def load_closed_scan(path) -> tuple[trimesh.Trimesh, CapacityResult]:
    """A closed scan and its measured capacity (the truth of :func:`validate_closed_scan`), checked.

    Raises
    ------
    BadInputError
        Naming the file, when it cannot be read or is not a closed solid.
    """

    closed = load_mesh(path, what=f"closed scan {path}")
    try:
        return closed, measure_capacity(closed)
    except BadInputError as exc:
        raise BadInputError(f"closed scan {path}: {exc}") from None


def validate_closed_scan(path, resolution: int = 150, engines: tuple[str, ...] = ("cgal", "voxel"),
                         band_mm: float = 15.0, checked: tuple | None = None) -> dict:
    """A closed scan with its interior cut away, reconstructed to its own material volume by each engine.

    Parameters
    ----------
    path : path-like
        The closed scan (millimetres, +z up).
    resolution : int
    engines : tuple of str
        Engines to run (default both).
    band_mm : float
        Height of the band under the rim kept as the known inside I (:func:`vesselcgal.prepare.cut_interior`).
    checked : tuple, optional
        ``load_closed_scan(path)`` if it was called already (the scans are checked before any work).

    Returns
    -------
    dict
        ``scan``, ``resolution``, ``true_capacity_ml`` and per engine ``converged``, ``valid``,
        ``capacity_ml``, ``capacity_error`` (relative to the truth) and ``seconds``.
    """

    closed, truth = checked or load_closed_scan(path)
    split = cut_interior(closed, band_mm=band_mm)
    row: dict = {"scan": str(getattr(path, "name", path)), "resolution": resolution,
                 "true_capacity_ml": truth.capacity_ml}
    for engine in engines:
        t = time.perf_counter()
        res = reconstruct(split.shell, split.inner, target_volume_cm3=closed.volume / 1000.0, resolution=resolution,
                          engine=engine)
        cap = res.report["capacity_ml"]
        row[engine] = {
            "seconds": time.perf_counter() - t,
            "converged": res.report["converged"],
            "valid": res.report["valid"],
            "capacity_ml": cap,
            "capacity_error": None if cap is None else (cap - truth.capacity_ml) / truth.capacity_ml,
        }
    return row


def markdown_table(rows: list[dict]) -> str:
    """The validation table of generated vessels as markdown."""
    head = (
        "| vessel | k cgal / voxel (mm) | Δk (cells) | curve err cgal / voxel | engines Δcurve | inner dist (mm) | "
        "s cgal / voxel | builds cgal / voxel | faces cgal / voxel | valid |\n|---|---|---|---|---|---|---|---|---|---|\n"
    )
    lines = []
    for r in rows:
        c, v = r.get("cgal"), r.get("voxel")
        if c is None or v is None:
            continue
        lines.append(
            f"| {r['vessel']} | {c['k_mm']:.3f} / {v['k_mm']:.3f} | {r['k_difference_cells']:.2f} | "
            f"{100 * c['curve_error_max']:.2f}% / {100 * v['curve_error_max']:.2f}% | {100 * r['curve_difference_max']:.2f}% | "
            f"{c['inner_distance_mean_mm']:.3f} | {c['seconds']:.1f} / {v['seconds']:.1f} | {c['full_builds']} / {v['full_builds']} | "
            f"{c['faces']} / {v['faces']} | {c['valid']} / {v['valid']} |"
        )
    return head + "\n".join(lines) + "\n"
