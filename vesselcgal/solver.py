"""Root finding on the wall offset k (paper §II-G, Eq. 4).

V(k) grows with k. The solver brackets the target, then refines by the
Illinois variant of regula falsi, stopping at |δ| ≤ ε. It reports failure to
converge on the paper's two rules: too many iterations, or no progress
between the last two iterations.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Callable

from .errors import InfeasibleTargetError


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
    iters: list[Iteration] = []
    values: dict[float, float] = {}

    def f(k: float) -> float:
        t0 = time.perf_counter()
        v = volume_of(k)
        it = Iteration(k, v, (v - target_cm3) / target_cm3, time.perf_counter() - t0)
        iters.append(it)
        values[k] = v - target_cm3
        if on_iteration is not None:
            on_iteration(it)
        return v - target_cm3

    def done(reason: str, k: float, ok: bool) -> SolveResult:
        return SolveResult(k, ok, reason, iters)

    def close(fk: float) -> bool:
        return abs(fk) / target_cm3 <= epsilon

    a = min(max(k_start, k_min), k_max)
    fa = f(a)
    if close(fa):
        return done("tolerance reached", a, True)
    # Second guess: walls are thin, so V is roughly proportional to k.
    v_a = fa + target_cm3
    b = a * target_cm3 / v_a if v_a > 0 else 2 * a
    b = min(max(b, a / 4, k_min), min(4 * a, k_max))
    if b == a:
        b = min(k_max, a * 1.5) if fa < 0 else max(k_min, a / 1.5)
    fb = f(b)
    if close(fb):
        return done("tolerance reached", b, True)
    # Secant extrapolation until the target is bracketed.
    while fa * fb > 0:
        if len(iters) >= max_iterations:
            return done("maximum iterations without a bracket", b if abs(fb) < abs(fa) else a, False)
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
        a, fa, b, fb = b, fb, c, f(c)
        if close(fb):
            return done("tolerance reached", b, True)
    # Illinois regula falsi on the bracket [lo, hi].
    lo, flo, hi, fhi = (a, fa, b, fb) if fa < 0 else (b, fb, a, fa)
    side = 0
    prev = fb
    while len(iters) < max_iterations:
        c = (lo * fhi - hi * flo) / (fhi - flo)
        if not (min(lo, hi) < c < max(lo, hi)):
            c = 0.5 * (lo + hi)
        fc = f(c)
        if close(fc):
            return done("tolerance reached", c, True)
        if abs(fc - prev) <= 1e-12 * target_cm3 or abs(hi - lo) <= 1e-12 * max(abs(hi), 1.0):
            best = min(values, key=lambda k: abs(values[k]))
            return done("no progress between the last two iterations", best, False)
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
    best = min(values, key=lambda k: abs(values[k]))
    return done("maximum iterations reached", best, False)


def relative_error(volume: float, target: float) -> float:
    return (volume - target) / target if target else math.inf


@dataclass
class SurrogateSolveResult(SolveResult):
    surrogate_evaluations: int = 0


def solve_with_surrogate(
    volume_of: Callable[[float], float],
    surrogate_of: Callable[[float], float],
    target_cm3: float,
    *,
    epsilon: float,
    k_min: float,
    k_max: float,
    k_start: float,
    max_full_builds: int = 5,
    on_iteration: Callable[[Iteration], None] | None = None,
) -> SurrogateSolveResult:
    """Root-find on a cheap surrogate of V(k), correcting its bias with few full builds.

    Each round solves ``S(k) = V_t - b`` on the surrogate (b: the last measured
    bias V(k) - S(k)), then builds the full mesh at that k. When the bias
    changes with k, the last two full builds give a secant step instead.

    Returns
    -------
    SurrogateSolveResult
        ``iterations`` lists the full builds only.
    """
    full: list[Iteration] = []
    count = [0]

    def surrogate(k: float) -> float:
        count[0] += 1
        return surrogate_of(k)

    bias = 0.0
    k = k_start
    pairs: list[tuple[float, float]] = []
    reason = "maximum full builds reached"
    while len(full) < max_full_builds:
        goal = target_cm3 - bias
        if len(pairs) >= 2 and pairs[-1][0] != pairs[-2][0]:
            (k0, v0), (k1, v1) = pairs[-2], pairs[-1]
            slope = (v1 - v0) / (k1 - k0)
            k = k1 + (target_cm3 - v1) / slope if slope > 0 else k1
            k = min(max(k, k_min), k_max)
        else:
            sub = solve_wall_offset(surrogate, goal, epsilon=epsilon / 10, k_min=k_min, k_max=k_max, k_start=k, max_iterations=40)
            k = sub.k_mm
        t0 = time.perf_counter()
        v = volume_of(k)
        it = Iteration(k, v, (v - target_cm3) / target_cm3, time.perf_counter() - t0)
        full.append(it)
        if on_iteration is not None:
            on_iteration(it)
        if abs(it.delta) <= epsilon:
            return SurrogateSolveResult(k, True, "tolerance reached", full, count[0])
        pairs.append((k, v))
        if len(pairs) == 1:
            bias = v - surrogate(k)
    best = min(full, key=lambda i: abs(i.delta))
    return SurrogateSolveResult(best.k_mm, False, reason, full, count[0])
