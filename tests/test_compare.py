"""Comparing two vessels: capacities, filling curves and symmetric surface distances."""

from __future__ import annotations

import json

import manifold3d
import numpy as np
import pytest

from vesselcgal.cli import main
from vesselcgal.compare import compare_vessels, surface_samples
from vesselcgal.volume import from_manifold

SEG = 64


@pytest.fixture(scope="module")
def cup():
    m = manifold3d.Manifold
    outer = m.cylinder(60.0, 30.0, circular_segments=SEG)
    inner = m.cylinder(60.0, 26.0, circular_segments=SEG).translate((0, 0, 4.0))
    return from_manifold(outer - inner)


def shifted(mesh, offset):
    out = mesh.copy()
    out.apply_translation(offset)
    return out


def test_with_itself(cup):
    c = compare_vessels(cup, cup, n_samples=4000)
    for d in (c.a_to_b, c.b_to_a, c.symmetric):
        assert d.max_mm < 1e-9 and d.mean_mm < 1e-9
    assert c.curve_max_abs_diff_ml < 1e-9
    assert c.material_volume_a_cm3 == c.material_volume_b_cm3
    assert all(abs(r["diff_ml"]) < 1e-9 for r in c.levels)
    d = c.to_dict()
    assert d["capacity_diff_ml"] == 0.0 and d["surface_distance"]["symmetric"]["n_points"] == 8000


def test_translated_sideways(cup):
    s = 1.5
    c = compare_vessels(cup, shifted(cup, (s, 0.0, 0.0)), n_samples=4000)
    # The farthest points (the walls facing the shift) are s away, up to the polygon's facets.
    for d in (c.a_to_b, c.b_to_a, c.symmetric):
        assert d.max_mm == pytest.approx(s, rel=2e-2)
        assert d.max_mm <= s + 1e-9
        assert 0.3 * s < d.mean_mm < s
        assert d.p95_mm <= d.max_mm
    # Same capacity and filling curve: a sideways shift changes no height.
    assert c.capacity_b.capacity_ml == pytest.approx(c.capacity_a.capacity_ml, rel=1e-9)
    assert c.curve_max_abs_diff_ml < 1e-6 * c.capacity_a.capacity_ml


def test_translated_up(cup):
    s = 2.0
    c = compare_vessels(cup, shifted(cup, (0.0, 0.0, s)), levels=(0.5,), n_samples=4000)
    assert c.symmetric.max_mm == pytest.approx(s, rel=1e-6)
    d = c.to_dict()
    assert d["fill_plane_diff_mm"] == pytest.approx(s)
    assert d["floor_diff_mm"] == pytest.approx(s)
    assert d["capacity_diff_ml"] == pytest.approx(0.0, abs=1e-6)
    # At a fixed height z, B holds less by the area of the cavity times s.
    area = 0.5 * SEG * 26.0**2 * np.sin(2 * np.pi / SEG)
    assert c.curve_max_abs_diff_ml == pytest.approx(area * s / 1000.0, rel=1e-3)
    lv = c.levels[0]
    assert lv["diff_ml"] == pytest.approx(0.0, abs=1e-6)  # same fraction of each vessel's own height
    assert lv["ml_a"] - lv["ml_b_at_height_a"] == pytest.approx(area * s / 1000.0, rel=1e-3)


def test_sampling_is_deterministic(cup):
    assert np.array_equal(surface_samples(cup, 500, seed=3), surface_samples(cup, 500, seed=3))
    assert not np.array_equal(surface_samples(cup, 500, seed=3), surface_samples(cup, 500, seed=4))


def test_compare_cli(cup, tmp_path, capsys):
    a, b = tmp_path / "a.ply", tmp_path / "b.stl"
    cup.export(a)
    shifted(cup, (1.0, 0.0, 0.0)).export(b)
    js = tmp_path / "c.json"
    assert main(["compare", str(a), str(b), "--json", str(js), "--samples", "2000"]) == 0
    out = capsys.readouterr().out
    assert "capacity" in out and "symmetric" in out
    rep = json.loads(js.read_text())
    assert rep["a"]["capacity_ml"] == pytest.approx(rep["b"]["capacity_ml"])
    assert rep["surface_distance"]["symmetric"]["max_mm"] == pytest.approx(1.0, rel=2e-2)
    assert [lv["fraction"] for lv in rep["filling_curve"]["levels"]] == [0.25, 0.5, 0.75, 0.9]
    # Bad input exits 2: an open mesh, a missing file, bad options.
    open_mesh = tmp_path / "open.ply"
    cup.submesh([np.arange(len(cup.faces) - 5)], append=True).export(open_mesh)
    assert main(["compare", str(a), str(open_mesh)]) == 2
    assert "not closed" in capsys.readouterr().err
    assert main(["compare", str(a), str(tmp_path / "missing.ply")]) == 2
    assert main(["compare", str(a), str(b), "--levels", "0.5,x"]) == 2
    assert main(["compare", str(a), str(b), "--up", "+w"]) == 2
    assert main(["compare", str(a), str(b), "--samples", "3"]) == 2
