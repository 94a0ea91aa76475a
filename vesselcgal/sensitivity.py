"""Capacity against material density: the density uncertainty of a capacity (paper Fig. 6).

The density ρ of the ware is rarely known better than a few per cent, and the
target volume ``V_t = w / ρ`` moves with it: a lower density means more
material, a thicker wall and a smaller capacity.  :func:`density_sensitivity`
reconstructs one vessel for N densities and measures each capacity.

Everything that does not depend on the wall offset k is done once: the inputs
are prepared and the engine (distance field of E, inside mask, mouth chimney,
constraint set-up) is built a single time; only the solver runs per density.
Each solve is warm-started from the V(k) samples of the densities before it
(interpolated, or scaled from the nearest one), which usually saves the
bracketing builds; with the CGAL engine the surrogate is shifted by the bias
V(k) − S(k) measured at the nearest earlier full build.  The brim-full fill
plane found for one density is re-validated for the next by two cuts instead
of being searched again (the rim, where the liquid spills, is part of S and
hardly moves with k).  No filling curve and no self-intersection check are
computed per density: only the capacity.
"""

from __future__ import annotations

import csv
import io as _stdio
import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np

from . import capacity as cap
from .density import porosity_corrected_capacity
from .engines import make_engine
from .errors import BadInputError, InfeasibleTargetError, InvalidOutputError
from .io import atomic_write_bytes
from .options import ReconstructOptions, options_with
from .pipeline import check_inputs
from .solver import Iteration, first_guess, solve_for_target

__all__ = [
    "SensitivityRow",
    "SensitivityResult",
    "parse_density_range",
    "density_sensitivity",
    "plot_sensitivity",
]

#: Columns of ``sensitivity.csv``, in order.
CSV_COLUMNS = (
    "density",
    "target_volume_cm3",
    "k_mm",
    "capacity_ml",
    "converged",
    "material_volume_cm3",
    "relative_error",
    "fill_plane_height_mm",
    "full_builds",
    "seconds",
    "capacity_porosity_corrected_ml",
)


@dataclass(frozen=True)
class SensitivityRow:
    """The reconstruction at one density.

    Attributes
    ----------
    density_g_cm3 : float
        ρ, g/cm³.
    target_volume_cm3 : float
        ``V_t = w / ρ``, cm³.
    k_mm : float
        Wall offset reached (NaN when the target is infeasible), mm.
    capacity_ml : float
        Brim-full capacity of the reconstruction (NaN when unavailable), ml.
    converged : bool
        Whether ``|V(k) − V_t| / V_t <= ε`` was reached.
    material_volume_cm3 : float
        V(k) of the returned mesh, cm³.
    relative_error : float
        ``(V(k) − V_t) / V_t``.
    fill_plane_height_mm : float
        Height of the brim-full fill plane (internal frame: mm, +z up).
    full_builds : int
        Full reconstructions done for this density.
    seconds : float
        Wall time for this density (solve and capacity), s.
    reason : str
        Solver's stopping reason, or why the row failed.
    capacity_porosity_corrected_ml : float or None
        Capacity corrected for the porosity (see :func:`vesselcgal.density.porosity_corrected_capacity`).
    """

    density_g_cm3: float
    target_volume_cm3: float
    k_mm: float
    capacity_ml: float
    converged: bool
    material_volume_cm3: float
    relative_error: float
    fill_plane_height_mm: float
    full_builds: int
    seconds: float
    reason: str
    capacity_porosity_corrected_ml: float | None = None

    def to_dict(self) -> dict:
        """JSON-ready row (NaN becomes None)."""

        def num(x: float | None) -> float | None:
            return None if x is None or not math.isfinite(float(x)) else float(x)

        return {
            "density_g_cm3": float(self.density_g_cm3),
            "target_volume_cm3": float(self.target_volume_cm3),
            "k_mm": num(self.k_mm),
            "capacity_ml": num(self.capacity_ml),
            "converged": bool(self.converged),
            "material_volume_cm3": num(self.material_volume_cm3),
            "relative_error": num(self.relative_error),
            "fill_plane_height_mm": num(self.fill_plane_height_mm),
            "full_builds": int(self.full_builds),
            "seconds": float(self.seconds),
            "reason": self.reason,
            "capacity_porosity_corrected_ml": num(self.capacity_porosity_corrected_ml),
        }


@dataclass(frozen=True)
class SensitivityResult:
    """Capacities over a range of densities.

    Attributes
    ----------
    weight_g : float
        Weight of the vessel, g.
    rows : tuple of SensitivityRow
        One per density, in increasing density.
    engine : str
    resolution : int
    epsilon : float
    porosity : float or None
    engine_builds : int
        How many times the k-independent engine was built (1).
    setup_s : float
        Time to prepare the inputs and build the engine, s.
    total_s : float
        Total wall time, s.
    timings : dict
        Seconds per stage (``setup``, ``solve``, ``capacity``, ``engine.*``)
        and the number of full ``spill_searches``.
    """

    weight_g: float
    rows: tuple[SensitivityRow, ...]
    engine: str
    resolution: int
    epsilon: float
    porosity: float | None
    engine_builds: int
    setup_s: float
    total_s: float
    timings: dict = field(default_factory=dict, repr=False)

    @property
    def full_builds(self) -> int:
        """Full reconstructions over all densities."""
        return sum(r.full_builds for r in self.rows)

    def to_dict(self) -> dict:
        """JSON-ready summary with every row."""
        caps = np.array([r.capacity_ml for r in self.rows], dtype=np.float64)
        ok = caps[np.isfinite(caps)]
        return {
            "weight_g": float(self.weight_g),
            "engine": self.engine,
            "resolution": int(self.resolution),
            "epsilon": float(self.epsilon),
            "porosity": self.porosity,
            "engine_builds": int(self.engine_builds),
            "full_builds": int(self.full_builds),
            "setup_s": float(self.setup_s),
            "total_s": float(self.total_s),
            "capacity_range_ml": [float(ok.min()), float(ok.max())] if len(ok) else None,
            "rows": [r.to_dict() for r in self.rows],
            "timings_s": {k: float(v) for k, v in sorted(self.timings.items())},
        }

    def write_csv(self, path: str | Path, *, overwrite: bool = True) -> Path:
        """Write the rows as CSV (columns :data:`CSV_COLUMNS`), atomically.

        Parameters
        ----------
        path : str or pathlib.Path
            Output file; overwritten.

        Returns
        -------
        pathlib.Path
        """
        buf = _stdio.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(CSV_COLUMNS)

        def num(x: float | None, fmt: str) -> str:
            return "" if x is None or not math.isfinite(float(x)) else format(float(x), fmt)

        for r in self.rows:
            w.writerow(
                [
                    num(r.density_g_cm3, ".6f"),
                    num(r.target_volume_cm3, ".6f"),
                    num(r.k_mm, ".6f"),
                    num(r.capacity_ml, ".6f"),
                    str(bool(r.converged)).lower(),
                    num(r.material_volume_cm3, ".6f"),
                    num(r.relative_error, ".3e"),
                    num(r.fill_plane_height_mm, ".6f"),
                    str(r.full_builds),
                    num(r.seconds, ".3f"),
                    num(r.capacity_porosity_corrected_ml, ".6f"),
                ]
            )
        path = Path(path)
        atomic_write_bytes(path, buf.getvalue().encode(), overwrite=overwrite)
        return path


def parse_density_range(text: str) -> np.ndarray:
    """Densities from ``LO:HI:N`` (N evenly spaced values, both ends included).

    Parameters
    ----------
    text : str
        E.g. ``"1.7:2.0:5"``; ``"1.8:1.8:1"`` is one density.

    Returns
    -------
    numpy.ndarray
        (N,) increasing densities, g/cm³.

    Raises
    ------
    BadInputError
        Malformed text, non-positive bounds, LO > HI, or N < 1 (N < 2 with LO != HI).
    """
    parts = str(text).split(":")
    if len(parts) != 3:
        raise BadInputError(f"--density-range must be LO:HI:N (e.g. 1.7:2.0:5), got {text!r}")
    try:
        lo, hi = float(parts[0]), float(parts[1])
        n = int(parts[2])
    except ValueError:
        raise BadInputError(f"--density-range must be LO:HI:N with numbers LO, HI and an integer N, got {text!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and 0 < lo <= hi):
        raise BadInputError(f"--density-range needs 0 < LO <= HI g/cm³, got {text!r}")
    if n < 1 or (n < 2 and lo != hi) or n > 1000:
        raise BadInputError(f"--density-range needs 2 <= N <= 1000 densities (N = 1 only with LO = HI), got {text!r}")
    return np.linspace(lo, hi, n)


def _k_guess(history: list[tuple[float, float]], vt: float, fallback: float) -> float:
    """First k for target ``vt`` (cm³) from the (k, V) samples of earlier solves.

    A secant through the two samples whose volumes are nearest the target
    (interpolation when they bracket it); with one sample, V is taken as
    proportional to k (thin walls).
    """
    if not history:
        return fallback
    samples = sorted(dict(history).items(), key=lambda kv: abs(kv[1] - vt))
    k0, v0 = samples[0]
    for k1, v1 in samples[1:]:
        if k1 != k0 and v1 != v0:
            slope = (v1 - v0) / (k1 - k0)
            if slope > 0:
                return float(k0 + (vt - v0) / slope)
            break
    return float(k0 * vt / v0) if v0 > 0 else fallback


def _brim_full(vessel: Any, previous: tuple[float, float] | None) -> tuple[float, float, bool]:
    """Fill-plane height (mm) and capacity (ml) of a prepared vessel; whether it was reused.

    The previous density's fill plane is kept when it still holds about the
    same liquid and a plane one bisection tolerance higher spills it: then the
    spill height lies within the tolerance of :func:`capacity.spill_height`.
    """

    if previous is not None:
        h, c_prev = previous
        tol = cap.DEFAULT_REL_TOL * vessel.height
        if vessel.z_min < h <= vessel.z_max:
            c = cap.capacity_at(vessel, h)
            # No liquid is held above the top of the vessel: there the check is free.
            if c > 0.5 * c_prev and (h + tol > vessel.z_max or cap.capacity_at(vessel, h + tol) < 0.5 * c):
                return h, c, True
    h = cap.spill_height(vessel)
    return h, cap.capacity_at(vessel, h), False


class _DensitySweep:
    """One engine, one density after the other: what each solve learns speeds up the next.

    The full builds of earlier densities give the next one its first k (``history``) and
    the surrogate's bias V(k) − S(k) (``biases``); the previous brim-full level its
    fill plane (:func:`_brim_full`).
    """

    def __init__(self, eng, checked, options: ReconstructOptions, porosity: float | None,
                 on_iteration: Callable[[Iteration], None] | None):
        self.eng, self.checked, self.options = eng, checked, options
        self.porosity, self.on_iteration = porosity, on_iteration
        self.h = eng.grid.spacing
        self.history: list[tuple[float, float]] = []
        self.biases: dict[float, float] = {}  # V(k) − S(k) at the full builds of earlier densities
        self.previous_fill: tuple[float, float] | None = None
        self.timings = {"solve": 0.0, "capacity": 0.0}
        self.spill_searches = 0

    def bias_at(self, k: float) -> float:
        """The surrogate's bias measured at the full build nearest k (it is not smooth in k)."""
        if not self.biases:
            return 0.0
        return min(self.biases.items(), key=lambda kb: abs(kb[0] - k))[1]

    def row(self, rho: float, vt: float) -> SensitivityRow:
        """Solve for V_t = w / ρ and measure the capacity: one row (a failed solve is a row with its reason)."""
        t_row = time.perf_counter()
        nan = float("nan")
        hull_cm3 = self.checked.hull_cm3
        if vt >= hull_cm3:
            return SensitivityRow(rho, vt, nan, nan, False, nan, nan, nan, 0, 0.0,
                                  f"target exceeds the shell's enclosed volume {hull_cm3:.4g} cm³")
        eng, options = self.eng, self.options
        cold, slope = first_guess(self.checked.hull, self.checked.inputs.exterior, vt, self.h, eng.k_max,
                                  self.checked.thickness)
        k_start = min(max(_k_guess(self.history, vt, cold), 0.5 * self.h), eng.k_max)
        try:
            # The surrogate shifted by the bias V(k) − S(k) measured at the previous
            # densities: the first full build then lands near V_t.
            solve, builds, raw = solve_for_target(eng, vt, epsilon=options.epsilon, k_start=k_start, slope=slope,
                                                  max_iterations=options.max_iterations,
                                                  on_iteration=self.on_iteration, bias=self.bias_at)
        except InfeasibleTargetError as exc:
            self.timings["solve"] += time.perf_counter() - t_row
            return SensitivityRow(rho, vt, nan, nan, False, nan, nan, nan, 0, time.perf_counter() - t_row,
                                  f"infeasible: {exc}")
        for k, built in builds.items():
            self.history.append((k, built.volume_mm3 / 1000.0))
            if k in raw:
                self.biases[k] = built.volume_mm3 / 1000.0 - raw[k]
        best = builds[solve.k_mm]
        builds.clear()
        t_cap = time.perf_counter()
        self.timings["solve"] += t_cap - t_row
        vol, fill_h, capacity, reason = self._measured(best, rho, vt, solve.reason)
        self.timings["capacity"] += time.perf_counter() - t_cap
        rel = (vol - vt) / vt
        return SensitivityRow(
            density_g_cm3=rho,
            target_volume_cm3=vt,
            k_mm=float(solve.k_mm),
            capacity_ml=float(capacity),
            converged=bool(solve.converged and abs(rel) <= float(options.epsilon)),
            material_volume_cm3=vol,
            relative_error=rel,
            fill_plane_height_mm=float(fill_h),
            full_builds=len(solve.iterations),
            seconds=time.perf_counter() - t_row,
            reason=reason,
            capacity_porosity_corrected_ml=self._corrected(capacity, vol),
        )

    def _measured(self, best, rho: float, vt: float, reason: str) -> tuple[float, float, float, str]:
        """(material cm³, fill plane mm, capacity ml, reason) of the chosen build."""
        nan = float("nan")
        vol = best.volume_mm3 / 1000.0
        try:
            solid = best.manifold
            # manifold3d's volume of the output, as reconstruct reports it (the build's agrees to rounding).
            vol = float(solid.volume()) / 1000.0
            vessel = cap.prepare_vessel(solid, what=f"reconstruction at ρ = {rho:g}")
            fill_h, capacity, reused = _brim_full(vessel, self.previous_fill)
            self.spill_searches += not reused
            self.previous_fill = (fill_h, capacity)
        except (BadInputError, InvalidOutputError) as exc:
            fill_h, capacity, reason = nan, nan, f"{reason}; capacity: {exc}"
        return vol, fill_h, capacity, reason

    def _corrected(self, capacity: float, vol: float) -> float | None:
        if self.porosity is None or not math.isfinite(capacity):
            return None
        try:
            return porosity_corrected_capacity(capacity, vol, self.porosity)
        except BadInputError:
            return float("nan")


def density_sensitivity(
    shell: Any,
    inner: Any = None,
    exterior: Any = None,
    *,
    weight_g: float,
    densities: Sequence[float],
    options: ReconstructOptions | None = None,
    porosity: float | None = None,
    on_iteration: Callable[[Iteration], None] | None = None,
    on_row: Callable[[SensitivityRow], None] | None = None,
    **option_values: Any,
) -> SensitivityResult:
    """Reconstruct a vessel for several densities and measure each capacity.

    Parameters
    ----------
    shell, inner, exterior : path or trimesh.Trimesh
        S, I (optional) and E (optional, default S), as for :func:`vesselcgal.reconstruct`.
    weight_g : float
        Weight of the vessel, g.
    densities : sequence of float
        Densities to try, g/cm³ (any order; solved and returned in increasing order).
    options : ReconstructOptions, optional
        Resolution, ε, engine, units, up, repair, ``max_iterations`` (per density), ``trust_up``;
        its target fields are set here, one density after the other.
    porosity : float, optional
        Pore fraction φ; adds ``capacity_porosity_corrected_ml`` to each row.
    on_iteration : callable, optional
        Called with each solver iteration.
    on_row : callable, optional
        Called with each finished row.
    **option_values
        Fields of :class:`~vesselcgal.options.ReconstructOptions` (``resolution=``...), over ``options``.

    Returns
    -------
    SensitivityResult

    Raises
    ------
    BadInputError
        Unusable inputs or parameters (nothing is computed).
    InfeasibleTargetError
        When no density gives a reachable target volume.
    """
    t_start = time.perf_counter()
    rhos = sorted(float(d) for d in densities)
    if not rhos:
        raise BadInputError("give at least one density")
    options = options_with(options, **option_values)
    # Every density checked (the weight and each density by the options' rules); the inputs once, as
    # reconstruct checks them, for the smallest target: the feasibility of the others is per row.
    per_density = [options.replace(target_volume_cm3=None, weight_g=weight_g, density_g_cm3=rho) for rho in rhos]
    targets = [o.target_cm3 for o in per_density]
    if porosity is not None and not (0.0 <= float(porosity) < 1.0):
        raise BadInputError(f"porosity must be a volume fraction in [0, 1) (e.g. 0.05 for 5 %), got {porosity!r}")
    try:
        checked = check_inputs(shell, inner, exterior, per_density[-1])
    except InfeasibleTargetError as exc:
        raise InfeasibleTargetError(
            f"every target volume ({min(targets):.4g} to {max(targets):.4g} cm³) is too large: {exc}; are the "
            f"units {options.units}, the weight and the densities right?") from None
    inputs, hull, hull_cm3 = checked.inputs, checked.hull, checked.hull_cm3
    engine, epsilon, max_iterations = options.engine, options.epsilon, options.max_iterations
    eng = make_engine(engine, inputs, options.resolution, hull, grid=checked.grid, thickness=checked.thickness)
    h = eng.grid.spacing
    setup_s = time.perf_counter() - t_start

    sweep = _DensitySweep(eng, checked, options, porosity, on_iteration)
    rows: list[SensitivityRow] = []
    for rho, vt in zip(rhos, targets):
        rows.append(sweep.row(rho, vt))
        if on_row is not None:
            on_row(rows[-1])
    timings = {"setup": setup_s, **sweep.timings}
    spill_searches = sweep.spill_searches
    timings["spill_searches"] = float(spill_searches)
    for k, v in eng.timings.items():
        timings[f"engine.{k}"] = v
    return SensitivityResult(
        weight_g=float(weight_g),
        rows=tuple(rows),
        engine=engine,
        resolution=options.resolution,
        epsilon=float(epsilon),
        porosity=None if porosity is None else float(porosity),
        engine_builds=1,
        setup_s=setup_s,
        total_s=time.perf_counter() - t_start,
        timings=timings,
    )


def plot_sensitivity(result: SensitivityResult, path: str | Path, *, title: str | None = None,
                     overwrite: bool = True) -> Path:
    """Plot capacity against density (PNG, headless).

    Parameters
    ----------
    result : SensitivityResult
    path : str or pathlib.Path
        Output PNG; overwritten.
    title : str, optional
        Plot title (default: names the weight, engine and resolution).

    Returns
    -------
    pathlib.Path
    """
    import matplotlib  # lazy: matplotlib (0.3 s) only for the figures

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rho = np.array([r.density_g_cm3 for r in result.rows])
    cap_ml = np.array([r.capacity_ml for r in result.rows])
    conv = np.array([r.converged for r in result.rows])
    fig, ax = plt.subplots(figsize=(7.0, 4.6), dpi=120)
    try:
        ok = np.isfinite(cap_ml)
        ax.plot(rho[ok], cap_ml[ok], "-", color="tab:blue", lw=1.5, zorder=1)
        ax.plot(rho[ok & conv], cap_ml[ok & conv], "o", color="tab:blue", label="capacity (converged)", zorder=2)
        if np.any(ok & ~conv):
            ax.plot(rho[ok & ~conv], cap_ml[ok & ~conv], "x", color="tab:red", ms=8, mew=2,
                    label="capacity (not converged)", zorder=3)
        corr = np.array([np.nan if r.capacity_porosity_corrected_ml is None else r.capacity_porosity_corrected_ml
                         for r in result.rows], dtype=float)
        if np.any(np.isfinite(corr)):
            ax.plot(rho, corr, "s--", color="tab:orange", ms=4,
                    label=f"porosity-corrected (φ = {result.porosity:g})")
        for x, y in zip(rho[ok], cap_ml[ok]):
            ax.annotate(f"{y:.1f}", (x, y), textcoords="offset points", xytext=(0, 7), ha="center", fontsize=8)
        ax.set_xlabel("material density ρ (g/cm³)")
        ax.set_ylabel("brim-full capacity (ml)")
        if title is None:
            title = (f"Capacity vs density (w = {result.weight_g:g} g, {result.engine} engine, "
                     f"r = {result.resolution})")
        ax.set_title(title, fontsize=10)
        if np.any(ok):
            lo, hi = float(np.nanmin(cap_ml[ok])), float(np.nanmax(cap_ml[ok]))
            pad = max(0.08 * (hi - lo), 0.01 * max(abs(hi), 1.0))
            ax.set_ylim(lo - pad, hi + 2 * pad)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
        # Target volume along the top axis.
        sec = ax.secondary_xaxis("top", functions=(lambda r: result.weight_g / np.maximum(r, 1e-9),
                                                   lambda v: result.weight_g / np.maximum(v, 1e-9)))
        sec.set_xlabel("target material volume w/ρ (cm³)", fontsize=9)
        fig.tight_layout()
        buf = _stdio.BytesIO()
        fig.savefig(buf, format="png")
    finally:
        plt.close(fig)
    path = Path(path)
    atomic_write_bytes(path, buf.getvalue(), overwrite=overwrite)
    return path
