"""Validation of the engines against each other and against ground truth.

For a generated vessel both engines reconstruct it from S, I, E and its true
material volume; the row records what the CGAL engine issue asks to hold:
agreement of k (in cells) and of the filling curves between the engines, the
filling curve and inner surface against the truth, validity of the output,
I kept (distance of I's vertices to the output) and S kept exactly.

The thickness models (:mod:`vesselcgal.stages.thickness`) side by side:
``uniform`` (the paper's), ``fitted`` (from the scan alone) and ``base``
(fitted, with the true base thickness given as a user would measure it);
:func:`thickness_table` prints their filling-curve errors.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import trimesh
from scipy.spatial import cKDTree

from .capacity import CapacityResult, capacity_at, liquid_below, measure_capacity
from .data import build_vessel
from .errors import BadInputError
from .io import load_mesh
from .pipeline import reconstruct
from .prepare import cut_interior
from .stages.thickness import vertical_crossings
from .surface import exact_distance

#: The thickness models validated: the paper's, fitted from the scan, fitted with the base thickness given.
MODELS = ("uniform", "fitted", "base")
#: Engines each model is validated on (the base-given runs on the CGAL engine only: the fitted ones compare both).
MODEL_ENGINES = {"uniform": ("cgal", "voxel"), "fitted": ("cgal", "voxel"), "base": ("cgal",)}


def model_options(model: str, base_thickness_mm: float | None) -> dict:
    """The reconstruction keywords of a validated model."""
    if model not in MODELS:
        raise BadInputError(f"unknown thickness model {model!r} to validate; known: {', '.join(MODELS)}")
    if model == "uniform":
        return {}
    if model == "fitted":
        return {"thickness_model": "fitted"}
    return {"thickness_model": "fitted", "base_thickness_mm": base_thickness_mm}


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


def run_engine(engine: str, shell, inner, exterior, target_cm3: float, resolution: int, heights: list[float],
               **options) -> EngineRun:

    t = time.perf_counter()
    res = reconstruct(shell, inner, exterior, target_volume_cm3=target_cm3, resolution=resolution, engine=engine,
                      **options)
    seconds = time.perf_counter() - t
    levels = [capacity_at(res.mesh, h) for h in heights]
    return EngineRun(engine, seconds, res.report, res.mesh, levels)


def validate_generated(name: str, resolution: int = 150, engines: tuple[str, ...] = ("cgal", "voxel"),
                       models: tuple[str, ...] = ("uniform",)) -> dict:
    """Both engines on one generated vessel; a JSON-ready row of the validation table.

    ``row[engine]`` and the engine comparison are the uniform model's; with more ``models``,
    ``row["models"][model]`` holds each one's engine rows (``MODEL_ENGINES``) and comparison.
    """

    v = build_vessel(name)
    heights = [lv["height_mm"] for lv in v.info["levels"]]
    truth_ml = [lv["ml"] for lv in v.info["levels"]]
    row: dict = {"vessel": name, "resolution": resolution, "uniform_wall": bool(v.info["uniform_wall"])}
    row.update(_model_row(v, resolution, engines if "uniform" in models else (), heights, truth_ml, {}))
    others = [m for m in models if m != "uniform"]
    if others:
        row["models"] = {"uniform": {k: row[k] for k in (*engines, "k_difference_cells", "curve_difference_max")
                                     if k in row}}
        for model in others:
            options = model_options(model, v.info["base_thickness_mm"])
            row["models"][model] = _model_row(v, resolution, [e for e in engines if e in MODEL_ENGINES[model]],
                                              heights, truth_ml, options)
    return row


def _model_row(v, resolution: int, engines, heights: list[float], truth_ml: list[float], options: dict) -> dict:
    """Each engine's measurements for one model (and, with both, how they agree)."""
    row: dict = {}
    runs = {e: run_engine(e, v.shell, v.inner, v.exterior, v.info["material_volume_cm3"], resolution, heights,
                          **options) for e in engines}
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
            "thickness_model": rep.get("thickness_model"),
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


def closed_base_thickness(closed: trimesh.Trimesh, truth: CapacityResult) -> tuple[float, float]:
    """The base thickness a user would measure on a closed scan, and the inner depth.

    On the vertical line through the liquid's centre (brim-full): the underside
    is the lowest crossing of the mesh, the floor the next one; the depth is the
    rim plane (the mesh's top) less the floor.
    """
    liquid = liquid_below(closed, truth.fill_plane_height_mm).to_mesh()
    lv = np.asarray(liquid.vert_properties[:, :3], dtype=np.float64)
    lf = np.asarray(liquid.tri_verts, dtype=np.int64)
    centre = trimesh.Trimesh(lv, lf, process=False).center_mass[:2]
    z = vertical_crossings(np.asarray(closed.vertices), np.asarray(closed.faces), centre)
    if len(z) < 2:
        raise BadInputError("closed scan: the vertical line through its cavity's centre crosses it fewer than twice")
    return float(z[1] - z[0]), float(closed.vertices[:, 2].max() - z[1])


def validate_closed_scan(path, resolution: int = 150, engines: tuple[str, ...] = ("cgal", "voxel"),
                         band_mm: float = 15.0, checked: tuple | None = None,
                         models: tuple[str, ...] = ("uniform",)) -> dict:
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
    models : tuple of str
        Thickness models (:data:`MODELS`); each beyond ``uniform`` runs on the engines of :data:`MODEL_ENGINES`.

    Returns
    -------
    dict
        ``scan``, ``resolution``, ``true_capacity_ml``, ``true_levels_ml`` (25/50/75/100 % of the inner
        height), ``base_thickness_mm`` and per engine ``converged``, ``valid``, ``capacity_ml``,
        ``capacity_error`` (relative to the truth), ``curve_errors`` and ``seconds`` (the uniform
        model's); with more ``models``, ``models[model][engine]`` likewise.
    """

    closed, truth = checked or load_closed_scan(path)
    split = cut_interior(closed, band_mm=band_mm)
    floor, fill = truth.floor_height_mm, truth.fill_plane_height_mm
    heights = [floor + f * (fill - floor) for f in (0.25, 0.5, 0.75, 1.0)]
    truth_ml = [capacity_at(closed, z) for z in heights]
    base, depth = closed_base_thickness(closed, truth)
    row: dict = {"scan": str(getattr(path, "name", path)), "resolution": resolution, "band_mm": band_mm,
                 "true_capacity_ml": truth.capacity_ml, "true_levels_ml": truth_ml, "base_thickness_mm": base,
                 "inner_depth_mm": depth}
    per_model: dict = {}
    for model in models:
        options = model_options(model, base)
        out: dict = {}
        for engine in (engines if model == "uniform" else [e for e in engines if e in MODEL_ENGINES[model]]):
            t = time.perf_counter()
            try:
                res = reconstruct(split.shell, split.inner, target_volume_cm3=closed.volume / 1000.0,
                                  resolution=resolution, engine=engine, **options)
            except BadInputError as exc:
                if model == "uniform":
                    raise
                # A fitted model the scan's evidence makes infeasible is a result of the comparison, not its end.
                out[engine] = {"error": str(exc), "converged": False, "valid": False}
                continue
            cap = res.report["capacity_ml"]
            levels = [capacity_at(res.mesh, z) for z in heights]
            out[engine] = {
                "seconds": time.perf_counter() - t,
                "converged": res.report["converged"],
                "valid": res.report["valid"],
                "capacity_ml": cap,
                "capacity_error": None if cap is None else (cap - truth.capacity_ml) / truth.capacity_ml,
                "curve_errors": [(g - t_) / t_ for g, t_ in zip(levels, truth_ml)],
                "curve_error_max": max(abs(g - t_) / t_ for g, t_ in zip(levels, truth_ml)),
            }
        per_model[model] = out
        if model == "uniform":
            row.update(out)
    if [m for m in models if m != "uniform"]:
        row["models"] = per_model
    return row


def thickness_table(rows: list[dict], scan_rows: list[dict] = ()) -> str:
    """The thickness models side by side (CGAL engine): filling-curve error vs truth at 25/50/75/100 %
    of the inner height, the largest of them, and the inner surface's mean distance to the truth."""
    head = ("| vessel | uniform: curve err 25/50/75/100 % (max) | fitted, scan alone | fitted, base given | "
            "inner dist (mm) u / f / b | fitted Δk cells, Δcurve (cgal vs voxel) |\n|---|---|---|---|---|---|\n")

    def cell(r: dict | None) -> str:
        if not r:
            return "n/a"
        if "error" in r:
            return "error: " + r["error"].split(":")[0][:60]
        errs = " / ".join(f"{100 * e:+.2f}" for e in r["curve_errors"])
        return f"{errs} (**{100 * r['curve_error_max']:.2f}**)" + ("" if r["converged"] and r["valid"] else " NOT OK")

    lines = []
    for r in list(rows) + list(scan_rows):
        m = r.get("models", {})
        get = lambda model: (m.get(model) or {}).get("cgal") or (r.get("cgal") if model == "uniform" else None)  # noqa: E731
        dist = " / ".join("n/a" if not get(x) or "inner_distance_mean_mm" not in get(x) else
                          f"{get(x)['inner_distance_mean_mm']:.3f}" for x in MODELS)
        fit = m.get("fitted") or {}
        agree = (f"{fit['k_difference_cells']:.2f}, {100 * fit['curve_difference_max']:.2f} %"
                 if "k_difference_cells" in fit else "n/a")
        name = r.get("vessel") or f"{r['scan']} (cut {r['band_mm']:g} mm)"
        lines.append(f"| {name} | {cell(get('uniform'))} | {cell(get('fitted'))} | {cell(get('base'))} | {dist} | {agree} |")
    return head + "\n".join(lines) + "\n"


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
