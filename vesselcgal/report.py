"""The JSON report of a reconstruction: what was asked, what was reached, how long it took."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from ._version import __version__

#: The JSON Schema (draft 2020-12) every report follows; shipped in the package.
SCHEMA_PATH = Path(__file__).parent / "schemas" / "report.schema.json"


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


def failed_checks(report: dict) -> list[str]:
    """What makes a reconstruction not ok, one phrase per failed check (empty when it is ok).

    Says whether self-intersections come from the input shell S: the output
    keeps S's triangles unchanged, so a self-intersecting S shows up in it
    (``checks.self_intersecting_faces_from_shell`` counts those faces,
    ``checks.input_shell_self_intersecting_faces`` S's own).

    Parameters
    ----------
    report : dict
        A reconstruction report (``converged``, ``solver_reason``, ``relative_error``,
        ``epsilon``, ``checks``).

    Returns
    -------
    list of str
        E.g. ``["not converged (max_iterations; δ = +2.1e-03, ε = 1e-04)",
        "3 self-intersecting faces, all from the input shell S"]``.
    """
    out: list[str] = []
    if not report.get("converged", True):
        out.append(f"not converged ({report.get('solver_reason', '?')}; δ = {report.get('relative_error', float('nan')):+.1e}, "
                   f"ε = {report.get('epsilon', float('nan')):g})")
    checks = report.get("checks", {})
    if report.get("valid", True) and checks.get("valid", True):
        return out
    if not checks.get("closed", True):
        out.append(f"not closed ({checks.get('open_edges', '?')} open edges)")
    elif not checks.get("manifold", True):
        out.append(f"not a 2-manifold ({checks.get('manifold_status', 'manifold3d refused it')})")
    if checks.get("components", 1) > 1:
        out.append(f"{checks['components']} separate pieces instead of one")
    n = checks.get("self_intersecting_faces", 0)
    if n > 0:
        from_shell = checks.get("self_intersecting_faces_from_shell")
        shell_own = checks.get("input_shell_self_intersecting_faces", 0)
        text = f"{n} self-intersecting faces"
        if from_shell is not None:
            text += (", all from the input shell S" if from_shell == n else
                     f", {from_shell} of them from the input shell S" if from_shell > 0 else
                     ", none from the input shell S")
        if shell_own and shell_own > 0:
            text += f" (S itself has {shell_own}: repair S; `vesselcgal check --open S` finds them)"
        out.append(text)
    elif n < 0:
        out.append("self-intersections " + checks.get("self_intersections_not_tested", "not tested"))
    if checks.get("closed") and checks.get("manifold") and checks.get("volume_mm3", 1.0) <= 0:
        out.append(f"volume {checks.get('volume_mm3')} mm³ is not positive (inside out?)")
    if not out:
        out.append("result mesh failed its checks")
    return out
