"""``vesselcgal capacity`` on generated vessels with known capacities and filling curves."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest

from vesselcgal.cli import main
from vesselcgal.data import build_vessel
from shapes import shuffled

VESSELS = ("cylinder_cup", "bowl", "mug_handle", "goblet_stem")


@pytest.fixture(scope="module")
def truths(tmp_path_factory):
    d = tmp_path_factory.mktemp("truths")
    out = {}
    for name in VESSELS:
        v = build_vessel(name)
        path = d / f"{name}.ply"
        v.truth.export(path)
        out[name] = (path, v.info)
    return out


@pytest.mark.parametrize("name", VESSELS)
def test_capacity_and_curve_match_the_truth(truths, name, tmp_path):
    path, info = truths[name]
    fracs = ",".join(str(l["fraction"]) for l in info["levels"])
    heights = [info["floor_height_mm"] + 0.3 * info["inner_height_mm"], info["fill_plane_height_mm"]]
    js, curve = tmp_path / "cap.json", tmp_path / "curve.csv"
    rc = main(["capacity", str(path), "--levels", fracs, "--heights", ",".join(f"{h:.6f}" for h in heights),
               "--json", str(js), "--curve", str(curve)])
    assert rc == 0
    rep = json.loads(js.read_text())
    cap = info["capacity_ml"]
    for key in ("capacity_ml", "fill_plane_height_mm", "floor_height_mm", "levels"):
        assert key in rep
    assert rep["capacity_ml"] == pytest.approx(cap, rel=5e-3)
    assert rep["fill_plane_height_mm"] == pytest.approx(info["fill_plane_height_mm"], abs=0.05)
    assert rep["floor_height_mm"] == pytest.approx(info["floor_height_mm"], abs=0.05)
    for got, want in zip(rep["levels"], info["levels"]):
        assert got["fraction"] == pytest.approx(want["fraction"])
        assert got["height_mm"] == pytest.approx(want["height_mm"], abs=0.05)
        assert got["ml"] == pytest.approx(want["ml"], abs=5e-3 * cap)
    # Filling curve: >= 50 points, within 0.5 % of the capacity of the analytic curve everywhere.
    with curve.open() as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) >= 50
    h = np.array([float(r["height_mm"]) for r in rows])
    ml = np.array([float(r["volume_ml"]) for r in rows])
    truth = np.array(info["filling_curve"])
    assert np.all(np.diff(ml) >= 0)
    assert np.max(np.abs(np.interp(truth[:, 0], h, ml) - truth[:, 1])) <= 5e-3 * cap
    # Absolute heights.
    want_h = np.interp(heights, truth[:, 0], truth[:, 1])
    got_h = [r["ml"] for r in rep["heights"]]
    assert got_h == pytest.approx(list(want_h), abs=5e-3 * cap)
    assert len(rep["filling_curve"]) >= 50


def test_up_axis_units_and_porosity(truths, tmp_path):
    path, info = truths["cylinder_cup"]
    import trimesh

    m = trimesh.load(path, force="mesh")
    # -y up, in centimetres: the same vessel.
    m.vertices = np.column_stack([m.vertices[:, 0], -m.vertices[:, 2], m.vertices[:, 1]]) / 10.0
    rotated = tmp_path / "rot.ply"
    m.export(rotated)
    js = tmp_path / "cap.json"
    assert main(["capacity", str(rotated), "--up=-y", "--units", "cm", "--porosity", "0.1", "--json", str(js)]) == 0
    rep = json.loads(js.read_text())
    assert rep["capacity_ml"] == pytest.approx(info["capacity_ml"], rel=5e-3)
    v = info["material_volume_cm3"]
    assert rep["material_volume_cm3"] == pytest.approx(v, rel=1e-6)
    assert rep["capacity_raw_ml"] == rep["capacity_ml"]
    assert rep["capacity_porosity_corrected_ml"] == pytest.approx(rep["capacity_ml"] - 0.1 / 0.9 * v, rel=1e-6)


def test_bad_input_exits_2(truths, tmp_path, capsys):
    path, info = truths["cylinder_cup"]
    assert main(["capacity", str(path), "--curve-points", "49"]) == 2
    assert "at least 50" in capsys.readouterr().err
    assert main(["capacity", str(path), "--heights", str(info["height_mm"] + 5)]) == 2
    assert "above the brim-full" in capsys.readouterr().err
    assert main(["capacity", str(path), "--heights", "a,b"]) == 2
    assert main(["capacity", str(path), "--porosity", "1.5"]) == 2
    assert main(["capacity", str(tmp_path / "missing.ply")]) == 2
    shell = tmp_path / "S.ply"
    build_vessel("cylinder_cup").shell.export(shell)
    assert main(["capacity", str(shell)]) == 2
    assert "not watertight" in capsys.readouterr().err


def test_a_shuffled_dense_vessel_measures_as_in_order(truths, tmp_path):
    """The cylinder cup's truth split to over 100 k faces and written with vertices and faces shuffled:
    put in order on loading (vesselcgal.io.in_spatial_order), the same capacity and levels."""
    import trimesh

    path, info = truths["cylinder_cup"]
    mesh = trimesh.load(path, process=False)
    while len(mesh.faces) <= 100_000:
        mesh = mesh.subdivide()
    reports = []
    for name, m in (("ordered", mesh), ("shuffled", shuffled(mesh, np.random.default_rng(4)))):
        p, js = tmp_path / f"{name}.ply", tmp_path / f"{name}.json"
        m.export(p)
        assert main(["capacity", str(p), "--json", str(js)]) == 0
        reports.append(json.loads(js.read_text()))
    ordered, mixed = reports
    assert mixed["capacity_ml"] == pytest.approx(ordered["capacity_ml"], rel=1e-9)
    assert mixed["capacity_ml"] == pytest.approx(info["capacity_ml"], rel=5e-3)
    for a, b in zip(ordered["levels"], mixed["levels"]):
        assert b["ml"] == pytest.approx(a["ml"], rel=1e-9)
