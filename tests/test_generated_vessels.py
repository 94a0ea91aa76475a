"""End to end on every generated vessel (voxel reference engine, r = 100)."""

import hashlib

import numpy as np
import pytest

import vesselcgal
from vesselcgal.capacity import capacity_at
from vesselcgal.data import build_vessel, catalogue_names
from vesselcgal.report import strip_timings

RESOLUTION = 100


@pytest.fixture(scope="module")
def results():
    return {}


def reconstruct(name, results):
    if name not in results:
        v = build_vessel(name)
        results[name] = (v, vesselcgal.reconstruct(v.shell, v.inner, v.exterior,
                                                   target_volume_cm3=v.info["material_volume_cm3"],
                                                   resolution=RESOLUTION, engine="voxel"))
    return results[name]


@pytest.mark.parametrize("name", catalogue_names())
def test_vessel_converges_to_a_valid_mesh(name, results):
    v, res = reconstruct(name, results)
    rep = res.report
    assert rep["converged"], rep["solver_reason"]
    assert abs(rep["relative_error"]) <= rep["epsilon"]
    checks = rep["checks"]
    assert checks["closed"] and checks["manifold"]
    assert checks["components"] == 1
    assert checks["self_intersecting_faces"] == 0
    assert rep["valid"]
    assert len(rep["iterations"]) <= 8
    # Brim-full capacity is fixed once V_t is met (hull minus material): it must agree closely.
    assert rep["capacity_ml"] == pytest.approx(v.info["capacity_ml"], rel=0.005)


@pytest.mark.parametrize("name", [n for n in catalogue_names() if build_vessel(n).info["uniform_wall"]])
def test_filling_curve_of_uniform_wall_vessels_within_2_percent(name, results):
    v, res = reconstruct(name, results)
    for level in v.info["levels"]:
        got = capacity_at(res.mesh, level["height_mm"])
        assert got == pytest.approx(level["ml"], rel=0.02), level


def test_inner_patches_are_kept(results):
    # The reconstructed inner surface passes through the known inner band.
    from vesselcgal.surface import exact_distance

    v, res = reconstruct("cylinder_cup", results)
    d = exact_distance(res.mesh.vertices, res.mesh.faces, v.inner.vertices)
    h = res.report["grid"]["spacing_mm"]
    assert np.median(d) < 0.25 * h and np.percentile(d, 95) < 0.5 * h


def test_output_is_byte_identical_across_runs(tmp_path, results):
    v, first = reconstruct("mug_handle", results)
    again = vesselcgal.reconstruct(v.shell, v.inner, v.exterior, target_volume_cm3=v.info["material_volume_cm3"],
                                   resolution=RESOLUTION, engine="voxel")
    from vesselcgal.io import write_mesh

    a = write_mesh(first.mesh, tmp_path / "a.ply").read_bytes()
    b = write_mesh(again.mesh, tmp_path / "b.ply").read_bytes()
    assert hashlib.sha256(a).hexdigest() == hashlib.sha256(b).hexdigest()
    assert strip_timings(first.report) == strip_timings(again.report)
