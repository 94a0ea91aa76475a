"""Root finding on the wall offset k (paper §II-G, Eq. 4).

V(k) grows with k. The solver brackets the target, then refines by the
Illinois variant of regula falsi, stopping at |δ| ≤ ε. It reports failure to
converge on the paper's two rules: too many iterations, or no progress
between the last two iterations. An engine with a surrogate V(k) is solved on
it instead, with a few full builds to correct its bias.

:func:`solve_for_target` is the one place that runs either on an engine, for
``reconstruct``, ``density_sensitivity`` and (through ``reconstruct``) batch;
:func:`first_guess` its one first k (Steiner's formula).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Callable, NamedTuple

import nlopt
import numpy as np

from .errors import InfeasibleTargetError
from .stages.offset import steiner_offset
from .volume import face_areas

if TYPE_CHECKING:
    from .engines.base import Build, Engine
    from .inputs import CappedSurfaces

#: Most full builds of a surrogate solve (it needs 2–3).
MAX_SURROGATE_BUILDS = 5


@dataclass
class Iteration:
    k_mm: float
    volume_cm3: float
    delta: float
    seconds: float

    def to_dict(self) -> dict:
        return {"k_mm": self.k_mm, "volume_cm3": self.volume_cm3, "delta": self.delta, "seconds": self.seconds}


@dataclass
class SolveResult:
    k_mm: float
    converged: bool
    reason: str
    iterations: list[Iteration] = field(default_factory=list)
    #: Surrogate evaluations (0 when solved on full builds only).
    surrogate_evaluations: int = 0
    #: nlopt's result code of the last surrogate solve (e.g. "STOPVAL_REACHED"), or "".
    nlopt_result: str = ""


def solve_wall_offset(
    volume_of: Callable[[float], float],
    target_cm3: float,
    *,
    epsilon: float,
    k_min: float,
    k_max: float,
    k_start: float,
    max_iterations: int = 30,
    on_iteration: Callable[[Iteration], None] | None = None,
) -> SolveResult:
    """Find k with |V(k) − V_t| / V_t ≤ ε.

    Parameters
    ----------
    volume_of : callable
        k (mm) → V(k) (cm³), a full reconstruction.
    target_cm3 : float
        V_t.
    epsilon : float
        Relative tolerance ε of Eq. 4.
    k_min, k_max : float
        Admissible offsets; V(k_min) < V_t < V(k_max) is required.
    k_start : float
        First guess.

    Raises
    ------
    InfeasibleTargetError
        When V_t lies outside [V(k_min), V(k_max)].
    """
    ev = _Evaluations(volume_of, target_cm3, epsilon, on_iteration)
    a = min(max(k_start, k_min), k_max)
    fa = ev(a)
    if ev.close(fa):
        return ev.result("tolerance reached", a, True)
    # Second guess: walls are thin, so V is roughly proportional to k.
    v_a = fa + target_cm3
    b = a * target_cm3 / v_a if v_a > 0 else 2 * a
    b = min(max(b, a / 4, k_min), min(4 * a, k_max))
    if b == a:
        b = min(k_max, a * 1.5) if fa < 0 else max(k_min, a / 1.5)
    fb = ev(b)
    if ev.close(fb):
        return ev.result("tolerance reached", b, True)
    bracket = _bracketed(ev, a, fa, b, fb, k_min, k_max, max_iterations)
    if isinstance(bracket, SolveResult):
        return bracket
    return _illinois(ev, *bracket, max_iterations)


class _Evaluations:
    """V(k) − V_t at each k tried, in order: the solver's iterations, each reported as it finishes."""

    def __init__(self, volume_of: Callable[[float], float], target_cm3: float, epsilon: float,
                 on_iteration: Callable[[Iteration], None] | None):
        self.volume_of, self.target_cm3, self.epsilon, self.on_iteration = volume_of, target_cm3, epsilon, on_iteration
        self.iters: list[Iteration] = []
        self.values: dict[float, float] = {}

    def __call__(self, k: float) -> float:
        t0 = time.perf_counter()
        v = self.volume_of(k)
        it = Iteration(k, v, (v - self.target_cm3) / self.target_cm3, time.perf_counter() - t0)
        self.iters.append(it)
        self.values[k] = v - self.target_cm3
        if self.on_iteration is not None:
            self.on_iteration(it)
        return v - self.target_cm3

    def close(self, fk: float) -> bool:
        return abs(fk) / self.target_cm3 <= self.epsilon

    def result(self, reason: str, k: float, ok: bool) -> SolveResult:
        return SolveResult(k, ok, reason, self.iters)

    def best(self) -> float:
        """The k tried whose V(k) came closest to V_t."""
        return min(self.values, key=lambda k: abs(self.values[k]))


def _bracketed(ev: _Evaluations, a: float, fa: float, b: float, fb: float, k_min: float, k_max: float,
               max_iterations: int) -> tuple[float, float, float, float] | SolveResult:
    """Secant extrapolation from (a, b) until V_t is bracketed: ``(a, fa, b, fb)``, or the result when
    the tolerance was reached or the iterations ran out first.

    Raises
    ------
    InfeasibleTargetError
        When the step is stopped at k_min or k_max on the side V_t is not.
    """
    target_cm3 = ev.target_cm3
    while fa * fb > 0:
        if len(ev.iters) >= max_iterations:
            return ev.result("maximum iterations without a bracket", b if abs(fb) < abs(fa) else a, False)
        slope = (fb - fa) / (b - a) if b != a else 0.0
        if slope > 0:
            c = b - fb / slope
            step = c - b
            limit = 2.0 * abs(b - a) + 1e-12
            c = b + max(-limit, min(limit, step)) * 1.1
        else:
            c = b * 2 if fb < 0 else b / 2
        c = min(max(c, k_min), k_max)
        if c == b:
            side = "below the smallest" if fb > 0 else "above the largest"
            raise InfeasibleTargetError(
                f"target volume {target_cm3:.4g} cm³ is {side} material volume reachable "
                f"(V({c:.4g} mm) = {fb + target_cm3:.4g} cm³)"
            )
        a, fa, b, fb = b, fb, c, ev(c)
        if ev.close(fb):
            return ev.result("tolerance reached", b, True)
    return a, fa, b, fb


def _illinois(ev: _Evaluations, a: float, fa: float, b: float, fb: float, max_iterations: int) -> SolveResult:
    """Illinois regula falsi on the bracket of V_t between a and b."""
    target_cm3 = ev.target_cm3
    lo, flo, hi, fhi = (a, fa, b, fb) if fa < 0 else (b, fb, a, fa)
    side = 0
    prev = fb
    while len(ev.iters) < max_iterations:
        c = (lo * fhi - hi * flo) / (fhi - flo)
        if not (min(lo, hi) < c < max(lo, hi)):
            c = 0.5 * (lo + hi)
        fc = ev(c)
        if ev.close(fc):
            return ev.result("tolerance reached", c, True)
        if abs(fc - prev) <= 1e-12 * target_cm3 or abs(hi - lo) <= 1e-12 * max(abs(hi), 1.0):
            return ev.result("no progress between the last two iterations", ev.best(), False)
        prev = fc
        if fc < 0:
            lo, flo = c, fc
            if side == -1:
                fhi *= 0.5
            side = -1
        else:
            hi, fhi = c, fc
            if side == 1:
                flo *= 0.5
            side = 1
    return ev.result("maximum iterations reached", ev.best(), False)


def relative_error(volume: float, target: float) -> float:
    return (volume - target) / target if target else math.inf


@dataclass
class SurrogateSolveResult(SolveResult):
    """A :func:`solve_with_surrogate` result (its ``iterations`` are the full builds only)."""


def bracket_root(
    f: Callable[[float], float], k0: float, *, k_min: float, k_max: float, slope: float, max_steps: int = 12
) -> tuple[float, float, float, float]:
    """Bracket a root of an increasing f: (k_lo, f_lo, k_hi, f_hi) with f_lo <= 0 <= f_hi.

    Newton-like steps from k0 with the given slope (df/dk > 0), then secants.

    Raises
    ------
    InfeasibleTargetError
        When f keeps its sign up to k_min or k_max.
    """
    a, fa = k0, f(k0)
    if fa == 0.0:
        return a, fa, a, fa
    b = a - 1.1 * fa / slope
    for _ in range(max_steps):
        b = min(max(b, k_min), k_max)
        fb = f(b)
        if fa * fb <= 0:
            return (a, fa, b, fb) if a < b else (b, fb, a, fa)
        if b in (k_min, k_max):
            side = "below the smallest" if fb > 0 else "above the largest"
            raise InfeasibleTargetError(f"target volume is {side} material volume reachable (k = {b:.4g} mm)")
        s = (fb - fa) / (b - a) if b != a else 0.0
        step = -fb / s if s > 0 else -fb / slope
        a, fa = b, fb
        # Overshoot a little so that the next sample lands across the root.
        b = a + 1.3 * step
    raise InfeasibleTargetError("could not bracket the target volume on the wall offset")


def _cached_bracket(cache: dict[float, float], goal: float) -> tuple[float, float, float, float] | None:
    """The tightest (k_lo, f_lo, k_hi, f_hi) around ``goal`` among known values of an increasing function."""
    below = [(k, v - goal) for k, v in cache.items() if v - goal < 0]
    above = [(k, v - goal) for k, v in cache.items() if v - goal > 0]
    if not below or not above:
        return None
    (lo, flo), (hi, fhi) = max(below), min(above)
    return (lo, flo, hi, fhi) if lo < hi else None


def nlopt_root(
    f: Callable[[float], float], lo: float, hi: float, k0: float, tol: float, max_evaluations: int = 60
) -> tuple[float, float, str]:
    """Root of f in [lo, hi] by nlopt (LN_BOBYQA on f²), stopping once |f| <= tol.

    Returns the best k seen, its f, and nlopt's result code.
    """

    best = [k0, math.inf]

    def objective(x, grad):
        v = f(float(x[0]))
        if abs(v) < abs(best[1]):
            best[0], best[1] = float(x[0]), v
        return v * v

    opt = nlopt.opt(nlopt.LN_BOBYQA, 1)
    opt.set_lower_bounds([lo])
    opt.set_upper_bounds([hi])
    opt.set_min_objective(objective)
    opt.set_stopval(tol * tol)
    opt.set_xtol_abs(1e-12 * max(abs(hi), 1.0))
    opt.set_maxeval(max_evaluations)
    opt.set_initial_step([max(0.25 * (hi - lo), 1e-9)])
    names = ("SUCCESS", "STOPVAL_REACHED", "FTOL_REACHED", "XTOL_REACHED", "MAXEVAL_REACHED", "MAXTIME_REACHED",
             "FAILURE", "INVALID_ARGS", "OUT_OF_MEMORY", "ROUNDOFF_LIMITED", "FORCED_STOP")
    codes = {getattr(nlopt, n): n for n in names}
    try:
        opt.optimize([min(max(k0, lo), hi)])
        code = codes.get(opt.last_optimize_result(), str(opt.last_optimize_result()))
    except nlopt.RoundoffLimited:
        code = "ROUNDOFF_LIMITED"
    return best[0], best[1], code


def solve_with_surrogate(
    volume_of: Callable[[float], float],
    surrogate_of: Callable[[float], float],
    target_cm3: float,
    *,
    epsilon: float,
    k_min: float,
    k_max: float,
    k_start: float,
    slope: float | None = None,
    max_full_builds: int = 5,
    max_bracketed_builds: int = 12,
    on_iteration: Callable[[Iteration], None] | None = None,
) -> SurrogateSolveResult:
    """Root-find on a cheap surrogate S(k) of V(k), correcting its bias with few full builds.

    The surrogate's root is bracketed and then found by nlopt (to ε/10); the
    full mesh is built there. Its bias b = V(k) − S(k) shifts the goal of the
    next surrogate solve; after two full builds their secant takes over.

    Parameters
    ----------
    volume_of, surrogate_of : callable
        k (mm) → V(k) (cm³): the full build and the surrogate.
    slope : float, optional
        A guess of dV/dk (cm³/mm) for the first bracketing steps.
    max_full_builds : int
        Full builds guided by the surrogate.
    max_bracketed_builds : int
        Further full builds, on full builds alone, once they bracket the target.

    Returns
    -------
    SurrogateSolveResult
        ``iterations`` lists the full builds only.
    """
    full: list[Iteration] = []
    cache: dict[float, float] = {}

    def surrogate(k: float) -> float:
        if k not in cache:
            cache[k] = surrogate_of(k)
        return cache[k]

    pairs: list[tuple[float, float]] = []

    def full_build(k: float) -> Iteration:
        """One full build at k, recorded (iterations, (k, V) pairs) and reported."""
        t0 = time.perf_counter()
        v = volume_of(k)
        it = Iteration(k, v, (v - target_cm3) / target_cm3, time.perf_counter() - t0)
        full.append(it)
        pairs.append((k, v))
        if on_iteration is not None:
            on_iteration(it)
        return it

    if slope is None or not slope > 0:
        slope = target_cm3 / max(k_start, 1e-9)
    bias = 0.0
    k = k_start
    code = ""
    tol = epsilon * target_cm3
    while len(full) < max_full_builds:
        goal = target_cm3 - bias
        if len(pairs) >= 2 and pairs[-1][0] != pairs[-2][0]:
            (k0, v0), (k1, v1) = pairs[-2], pairs[-1]
            s = (v1 - v0) / (k1 - k0)
            k = k1 + (target_cm3 - v1) / s if s > 0 else k1
            k = min(max(k, k_min), k_max)
        else:
            g = lambda x: surrogate(x) - goal  # noqa: E731
            # A later round's goal moved by the bias only: the surrogate values
            # already known often bracket it, sparing the bracketing steps.
            lo, flo, hi, fhi = _cached_bracket(cache, goal) or bracket_root(g, k, k_min=k_min, k_max=k_max, slope=slope)
            if lo == hi:
                k = lo
            else:
                # Start from the secant point of the bracket: nlopt then needs few samples.
                k0 = lo - flo * (hi - lo) / (fhi - flo)
                # The first round only needs to be as close as the surrogate's bias
                # (about a percent); the corrected rounds go to ε/10.
                k, _, code = nlopt_root(g, lo, hi, k0, tol / 10 if full else max(tol / 10, 1e-3 * target_cm3))
        it = full_build(k)
        if abs(it.delta) <= epsilon:
            return SurrogateSolveResult(k, True, "tolerance reached", full, len(cache), code)
        if len(pairs) == 1:
            bias = it.volume_cm3 - surrogate(k)
    # The surrogate's bias can vary with k faster than its rounds can follow (a cavity that pinches
    # off into enclosed voids, which the full build fills and the cell fractions do not).
    return _finish_on_full_builds(full_build, pairs, full, target_cm3, epsilon=epsilon, k_min=k_min,
                                  max_builds=max_bracketed_builds, surrogate_evaluations=len(cache), code=code)


def _finish_on_full_builds(full_build: Callable[[float], Iteration], pairs: list[tuple[float, float]],
                           full: list[Iteration], target_cm3: float, *, epsilon: float, k_min: float, max_builds: int,
                           surrogate_evaluations: int, code: str) -> SurrogateSolveResult:
    """When full builds bracket the target, finish on them alone: regula falsi, bisecting whenever a step
    fails to halve the bracket, so each two builds at least halve it (``pairs``: the (k, V) of each build)."""
    tol = epsilon * target_cm3
    width = None
    for _ in range(max_builds):
        bracket = _full_build_bracket(pairs, target_cm3)
        if bracket is None:
            break
        (ka, va), (kb, vb) = bracket
        if kb - ka <= JUMP_WIDTH * k_min and (vb - va) > 10 * tol:
            # V(k) is not continuous here: a part of the cavity pinches off from the mouth
            # (and is filled) as k grows past ka. No offset gives a volume in the gap.
            best = min(full, key=lambda i: abs(i.delta))
            reason = (f"no wall offset reaches the target: V(k) jumps from {va:.5g} to {vb:.5g} cm³ at "
                      f"k = {ka:.4g} mm, where part of the cavity closes off from the mouth")
            return SurrogateSolveResult(best.k_mm, False, reason, full, surrogate_evaluations, code)
        k = ka + (target_cm3 - va) * (kb - ka) / (vb - va)
        if width is not None and kb - ka > 0.5 * width:
            k = 0.5 * (ka + kb)
        width = kb - ka
        if abs(full_build(k).delta) <= epsilon:
            return SurrogateSolveResult(k, True, "tolerance reached (bracketed full builds)", full, surrogate_evaluations, code)
    best = min(full, key=lambda i: abs(i.delta))
    return SurrogateSolveResult(best.k_mm, False, "maximum full builds reached", full, surrogate_evaluations, code)


#: A bracket narrower than this fraction of k_min (half a cell) with a volume gap left is a jump of V(k).
JUMP_WIDTH = 1e-3


def _full_build_bracket(pairs: list[tuple[float, float]], target: float):
    """The tightest ((k_lo, V_lo), (k_hi, V_hi)) of full builds around the target, or None."""
    below = [p for p in pairs if p[1] < target]
    above = [p for p in pairs if p[1] > target]
    if not below or not above:
        return None
    lo = max(below)
    hi = min(above)
    return (lo, hi) if lo[0] < hi[0] else None


def first_guess(hull: "CappedSurfaces", exterior, target_cm3: float, h: float, k_max: float,
                thickness=None) -> tuple[float, float]:
    """The first wall offset k (mm) and dV/dk there (cm³/mm), from Steiner's parallel-body formula.

    The solid parts outside E's enclosure (hull minus B_inner) are fixed; k is
    kept within [1.5 h, k_max / 2]. Their volume is taken with fan caps for
    every engine: with the CGAL engine's own caps it differs by ~1e-3 (E's
    holes where solid parts were removed are capped differently), which moves
    the guess by ~1e-4 mm and changes the solver's path, so the outputs of
    vessels with such holes would no longer be byte-identical to the earlier
    releases'.

    Area and mean curvature of a dense E are those of its field proxy (within
    0.005 cell) when the engine made one: measured on every edge of the scan
    they cost more than a second, for a guess the solver refines anyway.
    """

    proxy = hull.field_proxy("exterior", h, make=False)
    if proxy is not None:
        exterior = proxy.mesh
    fixed = hull.fan_hull_mm3[0] - hull.fan_hull_mm3[1]
    k_guess, slope = steiner_offset(exterior, target_cm3 * 1000.0, max(fixed, 0.0))
    if thickness is not None:
        # A thickness model: the free parameter whose mean k over E is that guess (V is about linear in it).
        tri = np.asarray(exterior.vertices)[np.asarray(exterior.faces)]
        k_guess, share = thickness.start(k_guess, tri[:, :, 2].mean(axis=1), face_areas(exterior.vertices, exterior.faces))
        slope *= max(share, 0.05)
    return min(max(k_guess, 1.5 * h), 0.5 * k_max), slope / 1000.0


class TargetSolve(NamedTuple):
    """A :func:`solve_for_target` outcome: the solver's result, every full build and surrogate value (cm³)."""

    result: SolveResult
    builds: dict
    surrogate_cm3: dict


def solve_for_target(
    engine: "Engine",
    target_cm3: float,
    *,
    epsilon: float,
    k_start: float,
    slope: float | None = None,
    max_iterations: int = 30,
    on_iteration: Callable[[Iteration], None] | None = None,
    bias: Callable[[float], float] | None = None,
) -> TargetSolve:
    """The wall offset whose build has volume ``target_cm3``, on any engine.

    With ``engine.surrogate``: :func:`solve_with_surrogate`, at most
    ``min(max_iterations, MAX_SURROGATE_BUILDS)`` surrogate-guided full builds,
    then (when those bracket the target) full builds alone up to ``max_iterations``; without:
    :func:`solve_wall_offset`, at most ``max_iterations``.

    Parameters
    ----------
    engine : Engine
    target_cm3 : float
    epsilon : float
        Relative tolerance ε.
    k_start : float
        First k (mm), e.g. from :func:`first_guess`.
    slope : float, optional
        A guess of dV/dk (cm³/mm) for the surrogate's bracketing.
    max_iterations : int
        Most full builds.
    on_iteration : callable, optional
        Called with each full build's :class:`Iteration`.
    bias : callable, optional
        k -> a shift (cm³) added to the surrogate (e.g. V − S measured earlier).

    Raises
    ------
    InfeasibleTargetError
        When no k in (0, k_max] brackets the target.
    """
    builds: dict[float, "Build"] = {}
    raw: dict[float, float] = {}
    surrogate = engine.surrogate

    def volume_of(k: float) -> float:
        if k not in builds:
            builds[k] = engine.build(k)
            if surrogate is not None:
                _release_all_but_best(builds, target_cm3)
        return builds[k].volume_mm3 / 1000.0

    h = engine.grid.spacing
    bounds = dict(epsilon=float(epsilon), k_min=0.5 * h, k_max=engine.k_max, k_start=k_start, on_iteration=on_iteration)
    if surrogate is None:
        result = solve_wall_offset(volume_of, target_cm3, max_iterations=max_iterations, **bounds)
    else:

        def surrogate_of(k: float) -> float:
            if k not in raw:
                raw[k] = surrogate(k) / 1000.0
            return raw[k] + (bias(k) if bias is not None else 0.0)

        guided = min(int(max_iterations), MAX_SURROGATE_BUILDS)
        result = solve_with_surrogate(volume_of, surrogate_of, target_cm3, slope=slope, max_full_builds=guided,
                                      max_bracketed_builds=max(0, int(max_iterations) - guided), **bounds)
    return TargetSolve(result, builds, raw)


def _release_all_but_best(builds: dict, target_cm3: float) -> None:
    """Let every build but the one :func:`solve_with_surrogate` would output now drop its mesh.

    That solver outputs the build that reached the tolerance (closer than any
    before it) or else the one with the smallest |δ|, the first of equals:
    the same δ and order are used here, so the build it returns still holds
    its mesh. Builds without ``release`` (the voxel engine's) are left alone.
    """
    def delta(b) -> float:
        return abs((b.volume_mm3 / 1000.0 - target_cm3) / target_cm3)

    best = min(builds.values(), key=delta)
    for b in builds.values():
        if b is not best and hasattr(b, "release"):
            b.release()
