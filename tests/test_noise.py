"""Scanner-like noise (vesselcgal.data.noise): roughness, waviness and spikes, and every vessel through them."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from vesselcgal.data import build_vessel, catalogue_names, scan_noise, scan_spikes, scan_waviness

NOISES = {
    "rough": lambda m: scan_noise(m, 0.05),
    "wavy": lambda m: scan_waviness(m, 0.05),
    "spiked": lambda m: scan_spikes(m, 0.3),
}


@pytest.mark.parametrize("kind", sorted(NOISES))
def test_noise_is_a_function_of_the_position(kind):
    """S and an E cut from it (the same positions) move alike, and again on every call."""
    v = build_vessel("mug_handle")
    shell, exterior = NOISES[kind](v.shell), NOISES[kind](v.exterior)
    again = NOISES[kind](v.shell)
    assert np.array_equal(shell.vertices, again.vertices)
    moved = {tuple(p): tuple(q) for p, q in zip(np.asarray(v.shell.vertices), np.asarray(shell.vertices))}
    for p, q in zip(np.asarray(v.exterior.vertices), np.asarray(exterior.vertices)):
        assert moved[tuple(p)] == tuple(q)
    assert np.array_equal(shell.faces, v.shell.faces)


def test_waviness_is_bounded_and_smooth_and_roughness_is_not():
    """Waviness: at most its amplitude per axis, and along an edge of length l it changes by at most
    amplitude · 2π · l / wavelength per axis (correlated over millimetres); roughness changes by up to
    twice its amplitude between neighbours."""
    mesh = build_vessel("bowl").shell.subdivide()
    v = np.asarray(mesh.vertices)
    edges = mesh.edges_unique
    length = np.linalg.norm(v[edges[:, 0]] - v[edges[:, 1]], axis=1)
    wavy = np.asarray(scan_waviness(mesh, 0.05, wavelength=5.0).vertices) - v
    assert np.abs(wavy).max() <= 0.05 + 1e-12 and np.abs(wavy).max() > 0.03
    change = np.abs(wavy[edges[:, 0]] - wavy[edges[:, 1]]).max(axis=1)
    assert np.all(change <= 0.05 * 2 * np.pi * length / 5.0 + 1e-12)
    rough = np.asarray(scan_noise(mesh, 0.05).vertices) - v
    assert np.abs(rough).max() <= 0.05 and np.abs(rough[edges[:, 0]] - rough[edges[:, 1]]).max() > 0.08


def test_spikes_are_isolated_and_of_their_height():
    mesh = build_vessel("cylinder_cup").shell.subdivide().subdivide()
    v = np.asarray(mesh.vertices)
    moved = np.linalg.norm(np.asarray(scan_spikes(mesh, 0.3, fraction=1e-3).vertices) - v, axis=1)
    spikes = np.flatnonzero(moved > 0)
    assert np.allclose(moved[spikes], 0.3)
    assert 0.5e-3 * len(v) < len(spikes) < 2e-3 * len(v)
    # Isolated: hardly two spikes on one edge.
    edges = mesh.edges_unique
    both = np.count_nonzero((moved[edges[:, 0]] > 0) & (moved[edges[:, 1]] > 0))
    assert both <= max(2, len(spikes) // 100)


#: The noise of the issue-30 targets, each on S, I and E alike (by position): roughness of a
#: structured-light scanner's ±0.05 and 0.1 mm, and its ±0.02 mm with waviness and spikes.
SCANNER_NOISES = {
    "rough0.02+wavy+spiked": lambda m: scan_noise(scan_waviness(scan_spikes(m, 0.3), 0.05), 0.02),
    "rough0.05": lambda m: scan_noise(m, 0.05),
    "rough0.1": lambda m: scan_noise(m, 0.1),
}


def assert_like_noise_free(rep: dict, ref: dict) -> None:
    """A valid, converged vessel whose brim capacity is the noise-free run's within 0.5 % and whose filling
    curve is within 0.5 percentage points of it at every level; a repair of crossing inputs is reported
    region by region, each within the repair's largest displacement."""
    assert rep["valid"] and rep["converged"], (rep["checks"], rep["cleaning"])
    assert rep["capacity_ml"] == pytest.approx(ref["capacity_ml"], rel=5e-3)
    for a, b in zip(rep["capacity"]["levels"], ref["capacity"]["levels"]):
        assert abs(a["ml"] / rep["capacity_ml"] - b["ml"] / ref["capacity_ml"]) <= 5e-3, (a, b)
    for fix in rep.get("input_repairs", []):
        assert fix["regions"] and fix["crossing_faces"] > 0
        assert max(r["max_displacement_mm"] for r in fix["regions"]) == fix["max_displacement_mm"]
        assert any(c.startswith(fix["mesh"] + ": crossed itself") for c in rep["cleaning"])


@pytest.mark.slow
@pytest.mark.parametrize("noise", sorted(SCANNER_NOISES))
@pytest.mark.parametrize("name", catalogue_names())
def test_every_vessel_through_scanner_noise(name, noise):
    """Every generated vessel, its S, I and E moved alike by each noise, against the noise-free run (r = 150)."""
    import vesselcgal
    from catalogue_runs import catalogue_run

    v = build_vessel(name)
    move = SCANNER_NOISES[noise]
    noisy = vesselcgal.reconstruct(*(None if m is None else move(m) for m in (v.shell, v.inner, v.exterior)),
                                   target_volume_cm3=v.info["material_volume_cm3"], resolution=150)
    assert_like_noise_free(noisy.report, catalogue_run(name).report)
