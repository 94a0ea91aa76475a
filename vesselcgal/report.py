"""The JSON report of a reconstruction: what was asked, what was reached, how long it took."""

from __future__ import annotations

from typing import Any

from . import __version__


def build_report(
    *,
    engine: str,
    resolution: int,
    epsilon: float,
    target_cm3: float,
    material_cm3: float,
    solve: Any,
    checks: dict,
    capacity: dict | None,
    timings: dict[str, float],
    total_s: float,
    units: str,
    up: str,
    cleaning: list[str],
    dropped_components: int,
    grid: dict,
    surrogate_evaluations: int = 0,
    nlopt_result: str = "",
    connect_method: str = "manifold3d-boolean",
    geometry: dict | None = None,
) -> dict:
    """Assemble the report dictionary (JSON-ready, stable keys)."""
    rel = (material_cm3 - target_cm3) / target_cm3
    report: dict[str, Any] = {
        "version": __version__,
        "engine": engine,
        "resolution": int(resolution),
        "epsilon": float(epsilon),
        "units": units,
        "up": up,
        "target_volume_cm3": float(target_cm3),
        "material_volume_cm3": float(material_cm3),
        "relative_error": float(rel),
        "converged": bool(solve.converged and abs(rel) <= epsilon),
        "solver_reason": solve.reason,
        "iterations": [it.to_dict() for it in solve.iterations],
        "full_builds": len(solve.iterations),
        "surrogate_evaluations": int(surrogate_evaluations),
        "nlopt_result": nlopt_result,
        "connect_method": connect_method,
        "k_mm": float(solve.k_mm),
        "valid": bool(checks.get("valid", False)),
        "checks": checks,
        "cleaning": list(cleaning),
        "dropped_components": int(dropped_components),
        "grid": grid,
        "geometry": geometry or {},
        "timings_s": {k: float(v) for k, v in sorted(timings.items())},
        "total_s": float(total_s),
    }
    if capacity is not None:
        report["capacity_ml"] = capacity["capacity_ml"]
        report["fill_plane_height_mm"] = capacity["fill_plane_height_mm"]
        report["floor_height_mm"] = capacity["floor_height_mm"]
        report["capacity"] = capacity
    else:
        report["capacity_ml"] = None
    return report


def strip_timings(report: dict) -> dict:
    """The report without the run-to-run varying parts (for reproducibility checks)."""
    out = {k: v for k, v in report.items() if k not in ("timings_s", "total_s")}
    out["iterations"] = [{k: v for k, v in it.items() if k != "seconds"} for it in report["iterations"]]
    return out
