"""Real closed scans with their interior cut away, reconstructed to the scan's material volume."""

import numpy as np
import pytest
import trimesh

import vesselcgal
from vesselcgal.capacity import measure_capacity
from vesselcgal.prepare import cut_interior
from vesselcgal.topology import boundary_loops


@pytest.fixture(scope="module")
def coffee_mug(scans_dir):
    mesh = trimesh.load(scans_dir / "coffeemug_closed_scan.ply", process=False)
    mesh.merge_vertices()
    return mesh


def test_cut_interior_leaves_one_mouth_and_a_band(coffee_mug):
    split = cut_interior(coffee_mug, band_mm=15.0)
    loops = boundary_loops(split.shell)
    assert len(loops) == 1
    assert split.inner is not None and len(split.inner.faces) > 100
    # The band lies below the fill plane, within 15 mm of it.
    z = split.inner.vertices[:, 2]
    assert z.max() <= split.fill_height_mm + 0.05 and z.min() >= split.fill_height_mm - 15.0 - 0.05
    assert len(split.shell.faces) + len(split.cavity_surface.faces) == len(coffee_mug.faces)


def test_coffee_mug_capacity_within_3_percent(coffee_mug):
    split = cut_interior(coffee_mug, band_mm=15.0)
    truth_ml = measure_capacity(coffee_mug).capacity_ml
    material = coffee_mug.volume / 1000.0
    assert material == pytest.approx(179.8, abs=0.1)
    res = vesselcgal.reconstruct(split.shell, split.inner, target_volume_cm3=material, resolution=120)
    rep = res.report
    assert rep["converged"] and abs(rep["relative_error"]) <= 1e-4
    assert rep["capacity_ml"] == pytest.approx(truth_ml, rel=0.03)
    checks = rep["checks"]
    assert checks["closed"] and checks["manifold"] and checks["components"] == 1
    # The scan itself has three crossing triangles: repaired before the build, and reported.
    assert checks["self_intersecting_faces"] == 0 and rep["valid"]
    assert any("shell S: crossed itself at 3 faces" in c for c in rep["cleaning"])


def test_inner_band_of_a_flared_mug_keeps_its_orientation(scans_dir):
    """Regression: the orientation vote measured to the mouth cap, which lies above a
    flared mug's band, and flipped a correct I (room_essentials mug)."""
    from vesselcgal.inputs import prepare_inputs

    mesh = trimesh.load(scans_dir / "room_essentials_mug_closed_scan.ply", process=False)
    mesh.merge_vertices()
    split = cut_interior(mesh)
    inputs = prepare_inputs(split.shell, split.inner, None)
    assert inputs.cleaning == ()
    assert np.allclose(inputs.inner.face_normals, split.inner.face_normals)


CLOSED_SCANS = ["coffeemug_closed_scan.ply", "room_essentials_mug_closed_scan.ply", "yellow_bowl_closed_scan.ply",
                "goblet_cad_closed.ply"]


@pytest.fixture(scope="module")
def closed_scans(scans_dir):
    out = {}
    for name in CLOSED_SCANS:
        mesh = trimesh.load(scans_dir / name, process=False)
        mesh.merge_vertices()
        out[name] = mesh, measure_capacity(mesh).capacity_ml
    return out


_BAND_RUNS: dict = {}


def _band_report(closed_scans, name: str, band_mm: float, noise_mm: float = 0.0) -> dict:
    """The report of a closed scan cut at ``band_mm`` (S and I with ``noise_mm`` of noise) reconstructed to
    the scan's material volume at r = 150."""
    from vesselcgal.data import scan_noise
    from vesselcgal.volume import signed_volume

    mesh, _ = closed_scans[name]
    split = cut_interior(mesh, band_mm=band_mm)
    shell, inner = (m if not noise_mm or m is None else scan_noise(m, noise_mm) for m in (split.shell, split.inner))
    return vesselcgal.reconstruct(shell, inner, target_volume_cm3=signed_volume(mesh) / 1000.0, resolution=150).report


def _band_run(closed_scans, name: str, band_mm: float) -> dict:
    """:func:`_band_report` without noise, made once (the sweep and the noisy runs share it)."""
    if (name, band_mm) not in _BAND_RUNS:
        _BAND_RUNS[(name, band_mm)] = _band_report(closed_scans, name, band_mm)
    return _BAND_RUNS[(name, band_mm)]


@pytest.mark.slow
@pytest.mark.parametrize("band_mm", [3.0, 5.0, 10.0, 20.0, 30.0])
@pytest.mark.parametrize("name", CLOSED_SCANS)
def test_every_closed_scan_cut_at_any_band_gives_a_valid_vessel(name, band_mm, closed_scans):
    """The sweep: interior cut away but a band (ragged, pinched, several pieces), reconstructed to
    the scan's own material volume at r = 150: converged, valid, brim capacity within 1 %."""
    _, truth_ml = closed_scans[name]
    rep = _band_run(closed_scans, name, band_mm)
    assert rep["converged"] and abs(rep["relative_error"]) <= 1e-4
    assert rep["valid"], rep["checks"]
    assert rep["checks"]["self_intersecting_faces"] == 0 and rep["checks"]["components"] == 1
    assert rep["capacity_ml"] == pytest.approx(truth_ml, rel=0.01)


#: Each closed scan with each noise of issue 30, on one band each (5-30 mm; the sweep above cuts every band).
NOISY_BANDS = {0.1: 5.0, 0.05: 20.0, 0.02: 30.0}


@pytest.mark.slow
@pytest.mark.parametrize("noise_mm", sorted(NOISY_BANDS))
@pytest.mark.parametrize("name", CLOSED_SCANS)
def test_every_closed_scan_through_scanner_noise(name, noise_mm, closed_scans):
    """A closed scan cut at a band, then rough by ±0.02, 0.05 or 0.1 mm: valid, and its brim capacity and
    filling curve those of the noise-free cut's run (0.5 %, 0.5 points)."""
    from test_noise import assert_like_noise_free

    band = NOISY_BANDS[noise_mm]
    assert_like_noise_free(_band_report(closed_scans, name, band, noise_mm), _band_run(closed_scans, name, band))
