"""Capacity over a range of densities: one engine build, warm-started solves."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest

from vesselcgal.cli import main
from vesselcgal.data import build_vessel, write_vessel
from vesselcgal.engines import voxel
from vesselcgal.errors import BadInputError
from vesselcgal.sensitivity import _k_guess, parse_density_range

RHO = (1.8, 2.0, 2.2)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    """One CLI run (voxel, r = 48, N = 3) with the engine constructions counted."""
    d = tmp_path_factory.mktemp("sens")
    v = build_vessel("cylinder_cup")
    paths = write_vessel(v, d / "in")
    weight = 2.0 * v.info["material_volume_cm3"]
    built = []
    original = voxel.VoxelEngine.__init__

    def counting(self, *a, **k):
        built.append(1)
        original(self, *a, **k)

    args = ["sensitivity", "--shell", str(paths["S"]), "--inner", str(paths["I"]), "--exterior", str(paths["E"]),
            "--weight", str(weight), "--density-range", f"{RHO[0]}:{RHO[-1]}:{len(RHO)}", "--porosity", "0.05",
            "--resolution", "48", "--engine", "voxel", "--out-dir", str(d / "out"), "--quiet"]
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(voxel.VoxelEngine, "__init__", counting)
        rc = main(args)
    return {"rc": rc, "dir": d / "out", "built": len(built), "weight": weight, "info": v.info, "args": args}


def test_writes_csv_png_json(run):
    assert run["rc"] == 0
    with (run["dir"] / "sensitivity.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    assert [float(r["density"]) for r in rows] == pytest.approx(RHO)
    for col in ("density", "target_volume_cm3", "k_mm", "capacity_ml", "converged"):
        assert col in rows[0]
    assert all(r["converged"] == "true" for r in rows)
    assert [float(r["target_volume_cm3"]) for r in rows] == pytest.approx([run["weight"] / r for r in RHO])
    png = (run["dir"] / "sensitivity.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10_000
    rep = json.loads((run["dir"] / "sensitivity.json").read_text())
    assert rep["engine_builds"] == 1 and len(rep["rows"]) == len(RHO)


def test_lower_density_gives_thicker_wall_and_smaller_capacity(run):
    with (run["dir"] / "sensitivity.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    k = np.array([float(r["k_mm"]) for r in rows])
    cap = np.array([float(r["capacity_ml"]) for r in rows])
    assert np.all(np.diff(k) < 0)  # increasing density: thinner wall
    assert np.all(np.diff(cap) > 0)  # ... and a larger capacity
    # The true density (2.0) gives the true capacity (voxel engine at r = 48).
    assert cap[1] == pytest.approx(run["info"]["capacity_ml"], rel=5e-3)
    corr = np.array([float(r["capacity_porosity_corrected_ml"]) for r in rows])
    vol = np.array([float(r["material_volume_cm3"]) for r in rows])
    assert corr == pytest.approx(cap - 0.05 / 0.95 * vol)


def test_engine_built_once_and_warm_start_saves_builds(run):
    assert run["built"] == 1
    rep = json.loads((run["dir"] / "sensitivity.json").read_text())
    builds = [r["full_builds"] for r in rep["rows"]]
    # A cold solve needs >= 3 builds here; warm-started ones fewer.
    assert sum(builds[1:]) < builds[0] * (len(builds) - 1)


def test_existing_outputs_need_force(run, capsys):
    assert main(run["args"]) == 2
    assert "--force" in capsys.readouterr().err


def test_bad_input_exits_2(run, tmp_path, capsys):
    base = run["args"][:]
    i = base.index("--out-dir")
    base[i + 1] = str(tmp_path / "o")
    j = base.index("--density-range")
    for bad in ("2.0:1.0:3", "1:2", "a:b:3", "1.0:2.0:1", "0:2:3"):
        args = base[:]
        args[j + 1] = bad
        assert main(args) == 2
        assert "--density-range" in capsys.readouterr().err
    args = base[:]
    args[j + 1] = "0.001:0.002:2"  # every target far beyond the shell's volume
    assert main(args) == 2
    assert "exceeds the volume enclosed by the shell" in capsys.readouterr().err
    args = base[:]
    args[base.index("--porosity") + 1] = "1.2"
    assert main(args) == 2
    assert not (tmp_path / "o").exists()


def test_parse_density_range_and_k_guess():
    assert parse_density_range("1.7:2.0:4") == pytest.approx([1.7, 1.8, 1.9, 2.0])
    assert parse_density_range("1.8:1.8:1") == pytest.approx([1.8])
    with pytest.raises(BadInputError):
        parse_density_range("1.8:1.9:1")
    # Secant through the two samples nearest the target; proportional scaling from one.
    assert _k_guess([(2.0, 100.0), (4.0, 200.0), (3.0, 150.0)], 175.0, 1.0) == pytest.approx(3.5)
    assert _k_guess([(2.0, 100.0)], 110.0, 1.0) == pytest.approx(2.2)
    assert _k_guess([], 110.0, 1.0) == 1.0


def test_cgal_engine_surrogate_path(monkeypatch):
    """The default engine: surrogate-corrected solves, engine built once (r = 40, N = 2)."""
    from vesselcgal.engines import cgal
    from vesselcgal.sensitivity import density_sensitivity

    v = build_vessel("cylinder_cup")
    built = []
    original = cgal.CgalEngine.__init__

    def counting(self, *a, **k):
        built.append(1)
        original(self, *a, **k)

    monkeypatch.setattr(cgal.CgalEngine, "__init__", counting)
    w = 2.0 * v.info["material_volume_cm3"]
    res = density_sensitivity(v.shell, v.inner, v.exterior, weight_g=w, densities=[2.1, 1.9],
                              resolution=40, engine="cgal")
    assert len(built) == 1
    assert [r.density_g_cm3 for r in res.rows] == [1.9, 2.1]  # solved in increasing density
    assert all(r.converged for r in res.rows)
    assert res.rows[0].capacity_ml < res.rows[1].capacity_ml
    assert res.rows[0].target_volume_cm3 == pytest.approx(w / 1.9)


def test_one_orchestration_with_reconstruct():
    """Sensitivity checks and orients its inputs as reconstruct does (check_inputs): on inner patches
    wound the wrong way round, which both flip, one density gives reconstruct's k and capacity; and a bad
    option is refused by the same rule, naming its flag."""
    import trimesh

    import vesselcgal
    from vesselcgal.sensitivity import density_sensitivity

    v = build_vessel("mug_handle")
    flipped = trimesh.Trimesh(v.inner.vertices, v.inner.faces[:, ::-1], process=False)  # normals out of the cavity
    w, rho = 2.0 * v.info["material_volume_cm3"], 2.0
    common = dict(resolution=48, engine="voxel", epsilon=1e-3)
    res = density_sensitivity(v.shell, flipped, v.exterior, weight_g=w, densities=[rho], **common)
    one = vesselcgal.reconstruct(v.shell, flipped, v.exterior, weight_g=w, density_g_cm3=rho, **common)
    assert any("flipped" in c for c in one.report["cleaning"])
    (row,) = res.rows
    assert row.k_mm == pytest.approx(one.report["k_mm"], rel=1e-9)
    assert row.capacity_ml == pytest.approx(one.report["capacity_ml"], rel=1e-6)
    with pytest.raises(BadInputError, match=r"--resolution"):
        density_sensitivity(v.shell, v.inner, v.exterior, weight_g=w, densities=[rho], resolution=8)
