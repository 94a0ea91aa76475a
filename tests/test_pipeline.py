"""End to end on the analytic cylinder cup (voxel engine), and API validation."""

import numpy as np
import pytest

import vesselcgal
from vesselcgal.errors import BadInputError, InfeasibleTargetError
from shapes import cylinder_cup


@pytest.fixture(scope="module")
def cup():
    return cylinder_cup(max_edge=8)


@pytest.fixture(scope="module", params=["voxel", "cgal"])
def cup_result(request, cup):
    return vesselcgal.reconstruct(cup["shell"], cup["inner"], target_volume_cm3=cup["material_cm3"], resolution=80,
                                  engine=request.param)


def test_cup_converges_valid_and_capacity_is_analytic(cup, cup_result):
    rep = cup_result.report
    assert rep["converged"] and rep["valid"]
    assert abs(rep["relative_error"]) <= 1e-4
    assert rep["checks"]["components"] == 1 and rep["checks"]["self_intersecting_faces"] == 0
    # True wall is 5 mm; the offset lands within a cell of it.
    assert abs(rep["k_mm"] - 5.0) < rep["grid"]["spacing_mm"]
    assert rep["capacity_ml"] == pytest.approx(cup["capacity_ml"], rel=0.01)
    # Filling curve at 25/50/75 % of the true inner height, from the true floor.
    for frac in (0.25, 0.5, 0.75, 1.0):
        z = cup["floor"] + frac * (cup["height"] - cup["floor"])
        got = vesselcgal.capacity.capacity_at(cup_result.mesh, z)
        want = cup["polygon_area"] * (z - cup["floor"]) / 1000.0
        assert got == pytest.approx(want, rel=0.02), frac


def test_shell_vertices_survive_in_the_result(cup, cup_result):
    from scipy.spatial import cKDTree

    d, _ = cKDTree(cup_result.mesh.vertices).query(cup["shell"].vertices)
    below_rim = cup["shell"].vertices[:, 2] < 99.0
    assert np.max(d[below_rim]) < 1e-6


def test_report_has_every_key(cup_result):
    keys = {
        "engine", "resolution", "epsilon", "target_volume_cm3", "material_volume_cm3", "relative_error",
        "converged", "iterations", "k_mm", "capacity_ml", "valid", "checks", "timings_s", "total_s", "version",
    }
    assert keys <= set(cup_result.report)
    for it in cup_result.report["iterations"]:
        assert set(it) == {"k_mm", "volume_cm3", "delta", "seconds"}
    assert {"closed", "manifold", "self_intersecting_faces", "components"} <= set(cup_result.report["checks"])


def test_weight_and_density_give_the_same_target(cup):
    res = vesselcgal.reconstruct(cup["shell"], weight_g=cup["material_cm3"] * 2.0, density_g_cm3=2.0, resolution=40, epsilon=1e-3,
                                 engine="voxel")
    assert res.report["target_volume_cm3"] == pytest.approx(cup["material_cm3"])


def test_invalid_arguments(cup):
    s = cup["shell"]
    with pytest.raises(BadInputError, match="not both"):
        vesselcgal.reconstruct(s, target_volume_cm3=1.0, weight_g=1.0, density_g_cm3=1.0)
    with pytest.raises(BadInputError, match="weight"):
        vesselcgal.reconstruct(s, weight_g=-1.0, density_g_cm3=2.0)
    with pytest.raises(BadInputError, match="engine"):
        vesselcgal.reconstruct(s, target_volume_cm3=10.0, engine="magic")
    with pytest.raises(BadInputError, match="resolution"):
        vesselcgal.reconstruct(s, target_volume_cm3=10.0, resolution=3)
    with pytest.raises(BadInputError, match="units"):
        vesselcgal.reconstruct(s, target_volume_cm3=10.0, units="furlong")
    with pytest.raises(InfeasibleTargetError, match="exceeds the volume enclosed by the shell"):
        vesselcgal.reconstruct(s, target_volume_cm3=600.0)


def test_units_and_up_axis_round_trip(cup):
    # The same cup in centimetres, lying along +y: same material, same capacity.
    s = cup["shell"].copy()
    s.vertices = s.vertices[:, [1, 2, 0]] / 10.0  # z -> y
    res = vesselcgal.reconstruct(s, target_volume_cm3=cup["material_cm3"], resolution=40, epsilon=1e-3, units="cm", up="+y",
                                 engine="voxel")
    assert res.converged
    assert res.report["capacity_ml"] == pytest.approx(cup["capacity_ml"], rel=0.03)
    assert np.allclose(res.mesh.bounds, s.bounds, atol=0.05)


def test_resolution_beyond_memory_is_refused_before_work(cup, monkeypatch):
    import vesselcgal.pipeline as pipeline

    monkeypatch.setattr(pipeline, "available_memory_bytes", lambda: 10**8)
    with pytest.raises(BadInputError, match="GB available; use a lower --resolution"):
        vesselcgal.reconstruct(cup["shell"], target_volume_cm3=100.0, resolution=300)


def test_inside_out_and_inconsistent_shells_are_repaired_and_reported(cup):
    s = cup["shell"].copy()
    s.invert()
    res = vesselcgal.reconstruct(s, target_volume_cm3=cup["material_cm3"], resolution=40, epsilon=1e-3, engine="voxel")
    assert res.converged and any("inside out" in c for c in res.report["cleaning"])
    t = cup["shell"].copy()
    f = t.faces.copy()
    f[::7] = f[::7, ::-1]
    t = type(t)(t.vertices, f, process=False)
    res = vesselcgal.reconstruct(t, target_volume_cm3=cup["material_cm3"], resolution=40, epsilon=1e-3, engine="voxel")
    assert res.converged and any("re-wound" in c for c in res.report["cleaning"])
