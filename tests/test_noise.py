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


def _noisy(mesh: trimesh.Trimesh | None) -> trimesh.Trimesh | None:
    """Spikes of 0.3 mm, waviness of 0.05 mm over 5 mm and roughness of 0.02 mm, by position."""
    return None if mesh is None else scan_noise(scan_waviness(scan_spikes(mesh, 0.3), 0.05), 0.02)


@pytest.mark.slow
@pytest.mark.parametrize("name", catalogue_names())
def test_every_vessel_through_scanner_noise(name):
    """Every generated vessel, its S, I and E spiked, wavy and rough alike: a valid vessel whose brim
    capacity is the noise-free run's within 0.5 % and whose filling curve is within 0.5 percentage
    points of it at every level (r = 150)."""
    import vesselcgal

    v = build_vessel(name)
    target = v.info["material_volume_cm3"]
    plain = vesselcgal.reconstruct(v.shell, v.inner, v.exterior, target_volume_cm3=target, resolution=150)
    noisy = vesselcgal.reconstruct(_noisy(v.shell), _noisy(v.inner), _noisy(v.exterior), target_volume_cm3=target,
                                   resolution=150)
    rep, ref = noisy.report, plain.report
    assert rep["valid"] and rep["converged"], (rep["checks"], rep["cleaning"])
    assert rep["capacity_ml"] == pytest.approx(ref["capacity_ml"], rel=5e-3)
    levels = [lv["fraction"] for lv in ref["capacity"]["levels"]]
    for a, b in zip(rep["capacity"]["levels"], ref["capacity"]["levels"]):
        assert abs(a["ml"] / rep["capacity_ml"] - b["ml"] / ref["capacity_ml"]) <= 5e-3, levels
