"""The command line: outputs, report, exit codes."""

import json
import subprocess
import sys

import pytest

from vesselcgal.cli import main
from shapes import cylinder_cup


@pytest.fixture(scope="module")
def cup_files(tmp_path_factory):
    d = tmp_path_factory.mktemp("cup")
    cup = cylinder_cup(max_edge=8)
    cup["shell"].export(d / "S.ply")
    cup["inner"].export(d / "I.stl")
    return d, cup


def test_reconstruct_writes_mesh_and_report(cup_files, tmp_path):
    d, cup = cup_files
    out = tmp_path / "cup.ply"
    rc = main(["reconstruct", "--shell", str(d / "S.ply"), "--inner", str(d / "I.stl"), "--target-volume",
               str(cup["material_cm3"]), "--resolution", "60", "--out", str(out), "--quiet"])
    assert rc == 0
    rep = json.loads(out.with_name(out.name + ".json").read_text())
    assert rep["converged"] and rep["valid"] and rep["engine"] == "cgal"  # the default
    assert out.stat().st_size > 0
    # Existing output is not overwritten without --force.
    rc = main(["reconstruct", "--shell", str(d / "S.ply"), "--target-volume", "100", "--out", str(out), "--quiet"])
    assert rc == 2


def test_bad_input_exits_2_and_writes_nothing(cup_files, tmp_path, capsys):
    d, cup = cup_files
    out = tmp_path / "x.ply"
    assert main(["reconstruct", "--shell", str(d / "missing.ply"), "--target-volume", "10", "--out", str(out)]) == 2
    assert "file not found" in capsys.readouterr().err
    assert main(["reconstruct", "--shell", str(d / "S.ply"), "--target-volume", "1e6", "--out", str(out)]) == 2
    assert "exceeds the volume enclosed" in capsys.readouterr().err
    assert main(["reconstruct", "--shell", str(d / "S.ply"), "--weight", "100", "--out", str(out)]) == 2
    assert not out.exists() and not out.with_name(out.name + ".json").exists()
    with pytest.raises(SystemExit) as exc:
        main(["reconstruct", "--shell", str(d / "S.ply"), "--target-volume", "-3", "--out", str(out)])
    assert exc.value.code == 2


def test_not_converged_exits_3_and_still_writes(cup_files, tmp_path):
    d, cup = cup_files
    out = tmp_path / "nc.ply"
    # ε far below what a 24-cell grid can resolve in 30 iterations.
    rc = main(["reconstruct", "--shell", str(d / "S.ply"), "--target-volume", str(cup["material_cm3"]),
               "--resolution", "24", "--epsilon", "1e-13", "--out", str(out), "--quiet"])
    assert rc == 3
    rep = json.loads(out.with_name(out.name + ".json").read_text())
    assert rep["converged"] is False and out.exists()


def test_python_m_entry_point_and_check(cup_files):
    d, _ = cup_files
    proc = subprocess.run([sys.executable, "-m", "vesselcgal", "check", str(d / "S.ply")], capture_output=True, text=True)
    assert proc.returncode == 3  # an open shell is not a valid solid
    assert "closed" in proc.stdout and "False" in proc.stdout
