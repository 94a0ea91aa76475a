import math

import numpy as np

import pytest

from vesselcgal.errors import InfeasibleTargetError
from vesselcgal.solver import solve_wall_offset


def shell_volume(k: float) -> float:
    """Material of a hollow ball of radius 50 mm with wall k, in cm³ (smooth, monotone)."""
    return 4.0 / 3.0 * math.pi * (50.0**3 - (50.0 - k) ** 3) / 1000.0


@pytest.mark.parametrize("k_true", [0.8, 3.0, 12.0])
def test_converges_to_tolerance_in_few_iterations(k_true):
    target = shell_volume(k_true)
    res = solve_wall_offset(shell_volume, target, epsilon=1e-4, k_min=0.1, k_max=49.0, k_start=5.0)
    assert res.converged
    assert abs(shell_volume(res.k_mm) - target) / target <= 1e-4
    assert len(res.iterations) <= 8
    assert [it.k_mm for it in res.iterations][-1] == res.k_mm


def test_infeasible_target_names_the_bound():
    with pytest.raises(InfeasibleTargetError, match="above the largest"):
        solve_wall_offset(shell_volume, shell_volume(49.0) * 1.5, epsilon=1e-4, k_min=0.1, k_max=49.0, k_start=5.0)


def test_reports_no_progress_on_a_jump():
    # V jumps over the target: no k meets it; the solver must stop and say so.
    def jumpy(k: float) -> float:
        return 10.0 if k < 2.0 else 20.0

    res = solve_wall_offset(jumpy, 15.0, epsilon=1e-4, k_min=0.1, k_max=10.0, k_start=1.0, max_iterations=60)
    assert not res.converged
    assert res.reason in ("no progress between the last two iterations", "maximum iterations reached")


def test_reports_max_iterations():
    res = solve_wall_offset(shell_volume, shell_volume(3.0), epsilon=1e-15, k_min=0.1, k_max=49.0, k_start=5.0, max_iterations=4)
    assert not res.converged and len(res.iterations) == 4


def test_nlopt_root_stops_at_the_tolerance_and_reports_its_code():
    from vesselcgal.solver import bracket_root, nlopt_root

    f = lambda k: k**3 + k - 10.0  # noqa: E731  root at k = 2
    lo, flo, hi, fhi = bracket_root(f, 0.5, k_min=0.01, k_max=50.0, slope=1.0)
    assert lo <= 2.0 <= hi and flo <= 0 <= fhi
    k, fk, code = nlopt_root(f, lo, hi, 0.5 * (lo + hi), tol=1e-6)
    assert abs(fk) <= 1e-6 and k == pytest.approx(2.0, abs=1e-6)
    assert code == "STOPVAL_REACHED"


def test_bracket_root_names_an_unreachable_target():
    from vesselcgal.errors import InfeasibleTargetError
    from vesselcgal.solver import bracket_root

    with pytest.raises(InfeasibleTargetError, match="above the largest"):
        bracket_root(lambda k: k - 100.0, 1.0, k_min=0.1, k_max=5.0, slope=1.0)


def test_steiner_offset_guesses_the_wall_of_a_spherical_shell():
    import trimesh

    from vesselcgal.stages.offset import steiner_offset

    R, k = 30.0, 3.0
    sphere = trimesh.creation.icosphere(subdivisions=5, radius=R)
    shell = 4.0 / 3.0 * np.pi * (R**3 - (R - k) ** 3)
    guess, slope = steiner_offset(sphere, shell)
    # Exact up to the k³ term (4π/3 k³ ≈ 0.4 % of the shell here) and the mesh's facets.
    assert abs(guess - k) < 0.02 * k
    assert slope == pytest.approx(4 * np.pi * (R - k) ** 2, rel=0.03)
    # A fixed part (a solid stem) is not offset.
    g2, _ = steiner_offset(sphere, shell + 5000.0, fixed_mm3=5000.0)
    assert g2 == pytest.approx(guess)
    # A thin plate: its edges hold little curvature, so about V/A.
    plate = trimesh.creation.box((100.0, 100.0, 1e-3))
    g3, s3 = steiner_offset(plate, 1000.0)
    assert g3 == pytest.approx(1000.0 / plate.area, rel=5e-3)


def test_surrogate_solve_corrects_a_bias_and_reuses_known_surrogate_values():
    from vesselcgal.solver import _cached_bracket, solve_with_surrogate

    # A biased surrogate of a spherical shell: the second round's goal moved by
    # the bias is bracketed by values of the first round, not by new steps.
    calls: list[float] = []

    def surrogate(k: float) -> float:
        calls.append(k)
        return shell_volume(k) * 0.99

    target = shell_volume(3.0)
    res = solve_with_surrogate(shell_volume, surrogate, target, epsilon=1e-6, k_min=0.1, k_max=49.0, k_start=2.0)
    assert res.converged and abs(res.k_mm - 3.0) < 1e-4
    assert res.surrogate_evaluations == len(set(calls))
    assert _cached_bracket({1.0: 1.0, 2.0: 5.0, 3.0: 9.0, 4.0: 20.0}, 7.0) == (2.0, -2.0, 3.0, 2.0)
    assert _cached_bracket({1.0: 1.0, 2.0: 5.0}, 7.0) is None


def test_surrogate_whose_bias_changes_with_k_finishes_on_full_builds():
    """Regression (plasticVase, a 10 mm wall): the full V(k) flattens where the cavity pinches off into
    voids it fills, the surrogate does not; its bias varies faster than the rounds follow and their
    secant wanders. The full builds bracket the target; regula falsi with bisection on them converges."""
    import math

    from vesselcgal.solver import solve_with_surrogate

    def full(k: float) -> float:  # the shape measured on plasticVase at r = 150: flat past k = 8
        return 3800.0 - 1650.0 * math.exp(-(k - 4.6) / 1.2)

    def surrogate(k: float) -> float:  # ~110 cm³ low around k = 9, as measured
        return full(k) - 110.0 * math.exp(-((k - 9.0) / 0.8) ** 2)

    target = full(8.5)
    opts = dict(epsilon=1e-4, k_min=0.5, k_max=40.0, k_start=9.0, max_full_builds=5)
    stuck = solve_with_surrogate(full, surrogate, target, max_bracketed_builds=0, **opts)
    assert not stuck.converged and stuck.reason == "maximum full builds reached"
    res = solve_with_surrogate(full, surrogate, target, **opts)
    assert res.converged and res.reason == "tolerance reached (bracketed full builds)", res.iterations
    assert abs(full(res.k_mm) - target) <= 1e-4 * target and abs(res.k_mm - 8.5) < 0.05
    assert len(res.iterations) <= 5 + 12


def test_target_in_a_jump_of_the_volume_is_named():
    """plasticVase: past k = 7.33 mm a large void closes off from the mouth and is filled, so V(k)
    jumps by ~400 cm³; a target inside the jump is reached by no k, and the reason says so."""
    from vesselcgal.solver import solve_with_surrogate

    def full(k: float) -> float:
        return 1000.0 + 300.0 * k + (400.0 if k > 7.33 else 0.0)

    def surrogate(k: float) -> float:
        return 1000.0 + 300.0 * k + 400.0 * min(1.0, max(0.0, k - 7.0))

    target = full(7.33) + 150.0
    res = solve_with_surrogate(full, surrogate, target, epsilon=1e-4, k_min=0.3, k_max=40.0, k_start=5.0)
    assert not res.converged
    assert res.reason.startswith("no wall offset reaches the target: V(k) jumps from")
    assert "k = 7.33" in res.reason
