"""What the README promises, command by command (issue 17).

No output is overwritten without --force (checked before any work, and race-free), report names do not
collide across formats, unsupported formats are refused first, meshes are written in millimetres, `check`
tests open shells, exit-3 messages name the failed check, and `reconstruct(check=True)` raises.
"""

from __future__ import annotations

import json
import multiprocessing
from pathlib import Path

import numpy as np
import pytest
import trimesh

import vesselcgal
from vesselcgal import pipeline
from vesselcgal.cli import main
from vesselcgal.errors import InvalidOutputError, NotConvergedError, OutputExistsError
from vesselcgal.io import atomic_write_bytes, declared_units
from vesselcgal.report import failed_checks
from shapes import cylinder_cup

ROOT = Path(__file__).resolve().parents[1]
FAST = ["--resolution", "40", "--epsilon", "1e-3", "--engine", "voxel", "--quiet"]


@pytest.fixture(scope="module")
def cup(tmp_path_factory):
    d = tmp_path_factory.mktemp("cup")
    c = cylinder_cup(max_edge=8)
    c["shell"].export(d / "S.ply")
    c["inner"].export(d / "I.ply")
    c["truth"].export(d / "truth.ply")
    return d, c


@pytest.fixture(scope="module")
def cut_mug(tmp_path_factory):
    """The coffee mug scan cut open: S keeps three self-intersecting faces of the scan (kept with --no-repair)."""
    from vesselcgal.prepare import cut_interior

    d = tmp_path_factory.mktemp("mug")
    closed = trimesh.load(ROOT / "data" / "scans" / "coffeemug_closed_scan.ply", process=False)
    split = cut_interior(closed, band_mm=15.0)
    split.shell.export(d / "S.ply")
    split.inner.export(d / "I.ply")
    return d, float(abs(closed.volume)) / 1000.0


def reconstruct_args(d: Path, c: dict, out: Path, *more: str) -> list[str]:
    return ["reconstruct", "--shell", str(d / "S.ply"), "--target-volume", str(c["material_cm3"]), *FAST,
            "--out", str(out), *more]


# ----------------------------------------------------------------------------- 1. no overwrite without --force
@pytest.mark.parametrize("which", ["coloured", "figures", "filling_curve"])
def test_reconstruct_keeps_every_existing_output(cup, tmp_path, capsys, which):
    d, c = cup
    out = tmp_path / "v.ply"
    existing = {"coloured": tmp_path / "c.ply", "figures": tmp_path / "figs" / "cross_section.png",
                "filling_curve": tmp_path / "v.ply_filling_curve.csv"}[which]
    existing.parent.mkdir(exist_ok=True)
    existing.write_bytes(b"precious")
    more = ["--coloured", str(tmp_path / "c.ply"), "--figures", str(tmp_path / "figs")]
    assert main(reconstruct_args(d, c, out, *more)) == 2
    err = capsys.readouterr().err
    assert str(existing) in err and "--force" in err and "Traceback" not in err
    assert existing.read_bytes() == b"precious"
    assert not out.exists() and not (tmp_path / "v.ply.json").exists()
    assert main(reconstruct_args(d, c, out, *more, "--force")) == 0
    assert existing.read_bytes() != b"precious"
    assert sorted(p.name for p in (tmp_path / "figs").iterdir()) == [
        "coloured.ply", "convergence.png", "cross_section.png", "filling_curve.png", "thickness_profile.png"]


def test_measuring_commands_keep_existing_outputs(cup, tmp_path, capsys):
    d, c = cup
    truth = str(d / "truth.ply")
    js, curve = tmp_path / "cap.json", tmp_path / "curve.csv"
    assert main(["capacity", truth, "--json", str(js), "--curve", str(curve)]) == 0
    before = js.read_bytes(), curve.read_bytes()
    js.write_bytes(b"mine")
    for args in (["capacity", truth, "--json", str(js)],
                 ["capacity", truth, "--curve", str(curve)],
                 ["density", f"{truth}:300", "--json", str(js)],
                 ["compare", truth, truth, "--samples", "200", "--json", str(js)],
                 ["validate", "--vessels", "cylinder_cup", "--json", str(js)]):
        assert main(args) == 2, args
        err = capsys.readouterr().err
        assert "exists; pass --force" in err, (args, err)
    assert js.read_bytes() == b"mine" and curve.read_bytes() == before[1]
    assert main(["capacity", truth, "--json", str(js), "--curve", str(curve), "--force"]) == 0
    assert js.read_bytes() == before[0]
    assert main(["density", f"{truth}:300", "--json", str(js), "--force"]) == 0
    assert json.loads(js.read_text())["n"] == 1
    assert main(["compare", truth, truth, "--samples", "200", "--json", str(js), "--force"]) == 0
    assert json.loads(js.read_text())["capacity_diff_ml"] == 0.0


def test_demo_keeps_an_earlier_demo_unless_forced(tmp_path, capsys):
    out = tmp_path / "demo_out"
    args = ["demo", "--vessel", "cylinder_cup", "--out-dir", str(out), *FAST]
    assert main(args) == 0
    report = (out / "report.json").read_bytes()
    assert (out / "report_filling_curve.csv").is_file() and (out / "figures" / "cross_section.png").is_file()
    capsys.readouterr()
    assert main(args) == 2  # a second run in the same folder: refused, saying how to replace it
    err = capsys.readouterr().err
    assert "holds an earlier demo" in err and "--force" in err and "--out-dir" in err
    assert (out / "report.json").read_bytes() == report
    assert main([*args, "--force"]) == 0


def _write_new(args: tuple[str, bytes]) -> str:
    path, data = args
    try:
        atomic_write_bytes(Path(path), data, overwrite=False)
        return "wrote"
    except OutputExistsError:
        return "refused"


def test_two_writers_of_one_new_file_one_wins(tmp_path):
    path = tmp_path / "v.ply"
    with multiprocessing.get_context("spawn").Pool(4) as pool:
        results = pool.map(_write_new, [(str(path), bytes([i]) * 100_000) for i in range(8)])
    assert results.count("wrote") == 1 and results.count("refused") == 7
    data = path.read_bytes()
    assert len(data) == 100_000 and len(set(data)) == 1  # one writer's whole file
    assert [p.name for p in tmp_path.iterdir()] == ["v.ply"]  # no temp files left


def test_output_made_by_another_run_meanwhile_is_kept(cup, tmp_path, monkeypatch, capsys):
    """Both runs pass the check before the work; only the first to finish writes."""
    d, c = cup
    out = tmp_path / "v.ply"
    real = pipeline.reconstruct_with

    def other_run_finishes_first(*a, **k):
        res = real(*a, **k)
        out.write_bytes(b"the other run's mesh")
        return res

    monkeypatch.setattr(pipeline, "reconstruct_with", other_run_finishes_first)
    assert main(reconstruct_args(d, c, out)) == 2
    assert "exists; pass --force" in capsys.readouterr().err
    assert out.read_bytes() == b"the other run's mesh"
    assert not (tmp_path / "v.ply.json").exists()
    assert [p.name for p in tmp_path.iterdir()] == ["v.ply"]


# ----------------------------------------------------------------------------- 2. report names
def test_default_report_names_differ_across_formats(cup, tmp_path):
    d, c = cup
    for ext in ("stl", "obj"):
        assert main(reconstruct_args(d, c, tmp_path / f"v.{ext}")) == 0
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == ["v.obj", "v.obj.json", "v.obj_filling_curve.csv", "v.stl", "v.stl.json", "v.stl_filling_curve.csv"]
    rep = json.loads((tmp_path / "v.stl.json").read_text())
    assert rep["filling_curve_csv"] == str(tmp_path / "v.stl_filling_curve.csv")


# ----------------------------------------------------------------------------- 3. check on open shells
def test_check_finds_self_intersections_of_an_open_shell(cut_mug, cup, capsys):
    d, _ = cut_mug
    assert main(["check", str(d / "S.ply")]) == 3
    out = capsys.readouterr().out
    assert "self_intersecting_faces  3 " in out and "self_intersecting_faces  -1" not in out
    assert "edges have one face" in out and "check --open" in out
    assert main(["check", "--open", str(d / "S.ply")]) == 3
    assert "fails as an open shell: self_intersecting_faces" in capsys.readouterr().out
    clean_shell, closed = str(cup[0] / "S.ply"), str(cup[0] / "truth.ply")
    assert main(["check", "--open", clean_shell]) == 0
    assert "passes as an open shell" in capsys.readouterr().out
    assert main(["check", closed]) == 0
    assert main(["check", str(cup[0] / "missing.ply")]) == 2


# ----------------------------------------------------------------------------- 4. exit 3 says what failed
def test_invalid_result_names_the_check_and_its_source(cut_mug, tmp_path, capsys):
    d, material_cm3 = cut_mug
    out = tmp_path / "mug.ply"
    rc = main(["reconstruct", "--shell", str(d / "S.ply"), "--inner", str(d / "I.ply"), "--target-volume",
               str(material_cm3), "--resolution", "40", "--quiet", "--no-repair", "--out", str(out)])
    err = capsys.readouterr().err
    assert rc == 3
    assert "3 self-intersecting faces, all from the input shell S" in err
    checks = json.loads((tmp_path / "mug.ply.json").read_text())["checks"]
    assert checks["self_intersecting_faces"] == checks["self_intersecting_faces_from_shell"] == 3
    assert checks["input_shell_self_intersecting_faces"] == 3


def test_failed_checks_in_words():
    ok = {"converged": True, "valid": True, "checks": {"valid": True}}
    assert failed_checks(ok) == []
    rep = {"converged": False, "solver_reason": "max_iterations", "relative_error": 2e-3, "epsilon": 1e-4,
           "valid": False, "checks": {"closed": True, "manifold": True, "components": 2, "volume_mm3": 5.0,
                                      "self_intersecting_faces": 4, "self_intersecting_faces_from_shell": 0,
                                      "input_shell_self_intersecting_faces": 0, "valid": False}}
    assert failed_checks(rep) == ["not converged (max_iterations; δ = +2.0e-03, ε = 0.0001)",
                                  "2 separate pieces instead of one",
                                  "4 self-intersecting faces, none from the input shell S"]
    rep["checks"].update(closed=False, open_edges=12, self_intersecting_faces=0, components=1)
    assert failed_checks(rep)[1:] == ["not closed (12 open edges)"]


def test_not_converged_message_names_the_reason(cup, tmp_path, capsys):
    d, c = cup
    out = tmp_path / "nc.ply"
    rc = main(["reconstruct", "--shell", str(d / "S.ply"), "--target-volume", str(c["material_cm3"]),
               "--resolution", "24", "--epsilon", "1e-13", "--engine", "voxel", "--quiet", "--out", str(out)])
    assert rc == 3
    err = capsys.readouterr().err
    assert "WARNING: not converged (" in err and "ε = 1e-13" in err and str(out) in err


# ----------------------------------------------------------------------------- 5. unsupported formats
@pytest.mark.parametrize("option, path, needle", [
    ("--out", "v.xyz", "--out {p}: format 'xyz'; use one of .ply, .stl, .obj, .off, .glb, .3mf"),
    ("--out", "v", "--out {p}: no file extension"),
    ("--coloured", "c.stl", "--coloured {p}: format 'stl' keeps no colours; use one of .ply, .glb, .obj"),
])
def test_unsupported_formats_are_refused_before_any_work(cup, tmp_path, capsys, monkeypatch, option, path, needle):
    d, c = cup
    monkeypatch.setattr(pipeline, "reconstruct_with", lambda *a, **k: pytest.fail("reconstructed despite a bad format"))
    target = tmp_path / path
    out = target if option == "--out" else tmp_path / "v.ply"
    more = [] if option == "--out" else [option, str(target)]
    assert main(reconstruct_args(d, c, out, *more)) == 2
    assert needle.format(p=target) in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []


# ----------------------------------------------------------------------------- 6. units of outputs
def test_outputs_are_in_millimetres_and_say_so(cup, tmp_path, capsys):
    d, c = cup
    in_cm = c["shell"].copy()
    in_cm.apply_scale(0.1)
    in_cm.export(tmp_path / "S_cm.ply")
    out = tmp_path / "v.ply"
    assert main(["reconstruct", "--shell", str(tmp_path / "S_cm.ply"), "--units", "cm", "--target-volume",
                 str(c["material_cm3"]), *FAST, "--out", str(out)]) == 0
    rep = json.loads((tmp_path / "v.ply.json").read_text())
    assert rep["units"] == "cm" and rep["output_units"] == "mm"
    assert declared_units(out) == "mm"
    mesh = trimesh.load(out, process=False)
    assert np.allclose(mesh.bounds, c["truth"].bounds, atol=0.5)  # millimetres, not centimetres
    capsys.readouterr()
    js = tmp_path / "cap.json"
    assert main(["capacity", str(out), "--json", str(js)]) == 0  # no --units needed
    assert json.loads(js.read_text())["capacity_ml"] == pytest.approx(rep["capacity_ml"], rel=1e-6)
    assert main(["capacity", str(out), "--units", "cm", "--json", str(js), "--force"]) == 0
    assert "records its units (mm)" in capsys.readouterr().err  # the file's own units win, and it says so
    assert json.loads(js.read_text())["capacity_ml"] == pytest.approx(rep["capacity_ml"], rel=1e-6)
    assert main(["check", str(out)]) == 0
    volume = float(next(l for l in capsys.readouterr().out.splitlines() if l.startswith("volume_mm3")).split()[1])
    assert volume == pytest.approx(1000 * rep["material_volume_cm3"], rel=1e-6)


# ----------------------------------------------------------------------------- 10. the Python API
def test_reconstruct_check_true_raises_with_the_result(cup, cut_mug):
    d, c = cup
    with pytest.raises(NotConvergedError, match=r"not converged \(") as exc:
        vesselcgal.reconstruct(d / "S.ply", target_volume_cm3=c["material_cm3"], resolution=24, epsilon=1e-13,
                               engine="voxel", check=True)
    assert exc.value.result.report["converged"] is False and len(exc.value.result.mesh.faces) > 0
    res = vesselcgal.reconstruct(d / "S.ply", target_volume_cm3=c["material_cm3"], resolution=24, epsilon=1e-13,
                                 engine="voxel")  # the default returns it
    assert res.converged is False
    mug, material_cm3 = cut_mug
    with pytest.raises(InvalidOutputError, match="all from the input shell S") as exc:
        vesselcgal.reconstruct(mug / "S.ply", mug / "I.ply", target_volume_cm3=material_cm3, resolution=40, check=True,
                               repair=False)
    assert exc.value.result.converged and not exc.value.result.valid
