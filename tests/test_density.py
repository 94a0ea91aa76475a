"""Material density from complete scans, and the porosity correction."""

from __future__ import annotations

import json

import numpy as np
import pytest
import trimesh

from vesselcgal.cli import main
from vesselcgal.density import (
    closed_volume_cm3,
    density_from_scan,
    measure_densities,
    parse_scan_weight,
    porosity_corrected_capacity,
)
from vesselcgal.errors import BadInputError
from vesselcgal.volume import manifold_volume


@pytest.fixture(scope="module")
def mug(scans_dir):
    return scans_dir / "coffeemug_closed_scan.ply"


def test_coffee_mug_density(mug):
    w = 1.5 * 179.8
    m = density_from_scan(mug, w)
    v = manifold_volume(trimesh.load(mug, force="mesh")) / 1000.0
    assert m.volume_cm3 == pytest.approx(v, rel=1e-9)
    assert m.density_g_cm3 == pytest.approx(w / v, rel=1e-3)
    assert m.density_g_cm3 == pytest.approx(1.5, rel=1e-3)


def test_mean_and_sample_std(mug, scans_dir):
    bowl = scans_dir / "yellow_bowl_closed_scan.ply"
    s = measure_densities([(mug, 1.5 * 179.8), (mug, 1.6 * 179.8), (bowl, 1.9 * 79.6)])
    rho = np.array([m.density_g_cm3 for m in s.measurements])
    assert s.n == 3
    assert s.mean_g_cm3 == pytest.approx(rho.mean())
    assert s.std_g_cm3 == pytest.approx(np.std(rho, ddof=1))
    assert rho == pytest.approx([1.5, 1.6, 1.9], rel=1e-3)
    one = measure_densities([(mug, 300.0)])
    assert one.std_g_cm3 is None and one.to_dict()["std_g_cm3"] is None


def test_units_and_inside_out():
    box = trimesh.creation.box(extents=(2.0, 3.0, 4.0))  # cm -> 24 cm³
    assert closed_volume_cm3(box, units="cm") == pytest.approx(24.0)
    flipped = box.copy()
    flipped.invert()
    assert closed_volume_cm3(flipped, units="cm") == pytest.approx(24.0)
    assert density_from_scan(box, 48.0, units="cm").density_g_cm3 == pytest.approx(2.0)


def test_open_scan_is_refused():
    box = trimesh.creation.box(extents=(20.0, 20.0, 20.0))
    open_box = trimesh.Trimesh(box.vertices, box.faces[1:], process=False)
    with pytest.raises(BadInputError, match="not closed.*boundary edges"):
        density_from_scan(open_box, 10.0)
    with pytest.raises(BadInputError, match="weight"):
        density_from_scan(box, -1.0)
    with pytest.raises(BadInputError):
        measure_densities([])


def test_parse_scan_weight():
    assert parse_scan_weight("a/b.ply:412.5") == ("a/b.ply", 412.5)
    assert parse_scan_weight("C:/x/mug.ply:10") == ("C:/x/mug.ply", 10.0)
    for bad in ("mug.ply", ":10", "mug.ply:x", "mug.ply:-3", "mug.ply:nan"):
        with pytest.raises(BadInputError):
            parse_scan_weight(bad)


def test_porosity_formula():
    # V_solid = 50, φ = 0.2: V_bulk = 62.5, pores 12.5 cm³ come out of the cavity.
    assert porosity_corrected_capacity(100.0, 50.0, 0.2) == pytest.approx(87.5)
    assert porosity_corrected_capacity(100.0, 50.0, 0.0) == 100.0
    c, v, phi = 400.0, 120.0, 0.07
    v_bulk = v / (1 - phi)
    assert porosity_corrected_capacity(c, v, phi) == pytest.approx(c - (v_bulk - v))
    assert porosity_corrected_capacity(c, v, phi) == pytest.approx(c - phi * v_bulk)
    for bad in (-0.1, 1.0, 1.5, float("nan")):
        with pytest.raises(BadInputError, match="porosity"):
            porosity_corrected_capacity(c, v, bad)
    with pytest.raises(BadInputError, match="too large"):
        porosity_corrected_capacity(10.0, 100.0, 0.5)


def test_density_cli(mug, scans_dir, tmp_path, capsys):
    js = tmp_path / "d.json"
    bowl = scans_dir / "yellow_bowl_closed_scan.ply"
    assert main(["density", f"{mug}:{1.5 * 179.8}", f"{bowl}:{1.6 * 79.6}", "--json", str(js)]) == 0
    out = capsys.readouterr().out
    assert "±" in out
    rep = json.loads(js.read_text())
    assert rep["n"] == 2 and len(rep["scans"]) == 2
    assert rep["mean_g_cm3"] == pytest.approx(1.55, rel=2e-3)
    assert rep["std_g_cm3"] == pytest.approx(np.std([1.5, 1.6], ddof=1), rel=2e-2)
    # Bad input: exit 2 with a message naming the problem.
    assert main(["density", str(mug)]) == 2
    assert "SCAN:WEIGHT_G" in capsys.readouterr().err
    assert main(["density", f"{scans_dir / 'seaVase_open_scan.ply'}:500"]) == 2
    assert "not closed" in capsys.readouterr().err
    assert main(["density", f"{mug}:300", "--units", "furlong"]) == 2
    assert main(["density", f"{tmp_path / 'missing.ply'}:300"]) == 2
