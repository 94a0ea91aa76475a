"""What a new user hit (issue 28): outputs checked before any work and written all or none,
inputs never outputs, and the units and up-axis doubts raised by every command.

Each case runs the command line in a subprocess, as a user would.
"""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import trimesh

from shapes import cylinder_cup

CUP = cylinder_cup(max_edge=10)
FAST = ["--resolution", "32", "--epsilon", "1e-3", "--quiet"]


def cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "vesselcgal", *map(str, args)], capture_output=True, text=True,
                          timeout=600, cwd=cwd)


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("new_user")
    CUP["shell"].export(d / "S.ply")
    CUP["inner"].export(d / "I.ply")
    truth = CUP["truth"]
    truth.export(d / "truth.ply")
    metres = truth.copy()
    metres.vertices = metres.vertices / 1000.0
    metres.export(d / "truth_m.ply")
    # The mouth turned from +z to -y (a y-up convention read as z-up, upside down).
    side = truth.copy()
    side.vertices = np.asarray(side.vertices) @ np.array([[1.0, 0, 0], [0, 0, -1], [0, 1, 0]]).T
    side.export(d / "truth_side.ply")
    from vesselcgal.data import build_vessel

    mug = build_vessel("mug_handle").truth.copy()
    mug.export(d / "mug.ply")
    mug.vertices = np.asarray(mug.vertices) @ np.array([[1.0, 0, 0], [0, 0, -1], [0, 1, 0]]).T
    mug.export(d / "mug_side.ply")  # a mug on its side holds a little (406 ml upright, ~1 ml so)
    return d


def reconstruct(files, *extra):
    return cli("reconstruct", "--shell", files / "S.ply", "--inner", files / "I.ply",
               "--target-volume", CUP["material_cm3"], *FAST, *extra)


@pytest.fixture()
def readonly_dir(tmp_path):
    """A folder no process may write into, root included (chmod does not stop root: chattr +i does)."""
    d = tmp_path / "readonly"
    d.mkdir()
    if os.geteuid() != 0:
        d.chmod(0o555)
        yield d
        d.chmod(0o755)
        return
    if not shutil.which("chattr") or subprocess.run(["chattr", "+i", str(d)], capture_output=True).returncode != 0:
        pytest.skip("no way to make a folder read-only for root here")
    try:
        yield d
    finally:
        subprocess.run(["chattr", "-i", str(d)], capture_output=True)


# --------------------------------------------------------------------------- #
# Outputs: checked before any work, all or none, never an input
# --------------------------------------------------------------------------- #
def test_unwritable_out_is_refused_before_the_run(files, readonly_dir):
    for out in (readonly_dir / "v.ply", files / "S.ply" / "v.ply", Path("/proc/vesselcgal-test/v.ply")):
        proc = reconstruct(files, "--out", out)
        assert proc.returncode == 2, proc.stderr
        assert "cannot take new files" in proc.stderr and str(out.parent) in proc.stderr, proc.stderr
        assert "internal error" not in proc.stderr and "iteration" not in proc.stderr
    assert list(readonly_dir.iterdir()) == []


def test_unwritable_figures_folder_writes_nothing(files, readonly_dir, tmp_path):
    out = tmp_path / "v.ply"
    proc = reconstruct(files, "--out", out, "--figures", readonly_dir / "figs")
    assert proc.returncode == 2 and "cannot take new files" in proc.stderr, proc.stderr
    assert not out.exists() and not Path(str(out) + ".json").exists()


def test_a_failed_figure_leaves_no_mesh_without_its_report(files, tmp_path, monkeypatch):
    # The plot fails after the mesh is made (as a wrong --up did): every output or none.
    from vesselcgal.cli import main
    import vesselcgal.figures as figures

    def fail(*args, **kwargs):
        raise figures.BadInputError("the plane y = 89.5 mm misses the mesh: nothing to draw")

    monkeypatch.setattr(figures, "plot_cross_section", fail)
    out = tmp_path / "v.ply"
    rc = main(["reconstruct", "--shell", str(files / "S.ply"), "--target-volume", str(CUP["material_cm3"]), *FAST,
               "--out", str(out), "--figures", str(tmp_path / "figs"), "--coloured", str(tmp_path / "c.ply")])
    assert rc == 2
    written = [p for p in tmp_path.rglob("*") if p.is_file()]
    assert written == [], written
    # The corrected run is not refused for files of the failed one.
    monkeypatch.undo()
    rc = main(["reconstruct", "--shell", str(files / "S.ply"), "--target-volume", str(CUP["material_cm3"]), *FAST,
               "--out", str(out), "--figures", str(tmp_path / "figs")])
    assert rc == 0 and out.exists() and (tmp_path / "figs" / "cross_section.png").exists()


@pytest.mark.parametrize("option", ["--out", "--report", "--coloured", "--figures"])
def test_an_input_is_never_an_output_even_with_force(files, tmp_path, option):
    shell = tmp_path / "S.ply"
    shutil.copy(files / "S.ply", shell)
    before = shell.read_bytes()
    link = tmp_path / "link.ply"
    os.link(shell, link)  # a hard link is the same file
    target = {"--figures": None}.get(option, link)
    args = ["--out", tmp_path / "v.ply"] if option != "--out" else []
    if option == "--figures":
        # The figures folder holds coloured.ply: an input of that name is refused too.
        shutil.copy(files / "S.ply", tmp_path / "coloured.ply")
        proc = cli("reconstruct", "--shell", tmp_path / "coloured.ply", "--target-volume", CUP["material_cm3"], *FAST,
                   "--out", tmp_path / "v.ply", "--figures", tmp_path, "--force")
    else:
        proc = cli("reconstruct", "--shell", shell, "--target-volume", CUP["material_cm3"], *FAST, *args,
                   option, target, "--force")
    assert proc.returncode == 2, proc.stderr
    assert "is the input" in proc.stderr and "never overwritten" in proc.stderr, proc.stderr
    assert shell.read_bytes() == before


def test_capacity_json_onto_its_input_is_refused(files, tmp_path):
    mesh = tmp_path / "truth.ply"
    shutil.copy(files / "truth.ply", mesh)
    proc = cli("capacity", mesh, "--json", mesh, "--force")
    assert proc.returncode == 2 and "is the input" in proc.stderr, proc.stderr


def test_demo_that_stops_leaves_nothing(tmp_path):
    # A wrong --up stops the demo before any work; its folder keeps no half demo, so the re-run starts.
    proc = cli("demo", "--out-dir", tmp_path / "d", "--up", "-y", "--resolution", "32", "--quiet")
    assert proc.returncode == 2 and "--trust-up" in proc.stderr, proc.stderr
    assert [p for p in (tmp_path / "d").rglob("*") if p.is_file()] == []


# --------------------------------------------------------------------------- #
# The up axis and the units, in every command
# --------------------------------------------------------------------------- #
def test_reconstruct_refuses_a_mouth_facing_sideways_unless_trusted(files, tmp_path):
    proc = reconstruct(files, "--up", "-y", "--out", tmp_path / "v.ply")
    assert proc.returncode == 2, proc.stderr
    assert "Give --up +z" in proc.stderr and "--trust-up" in proc.stderr
    assert not (tmp_path / "v.ply").exists()
    proc = reconstruct(files, "--up", "-z", "--out", tmp_path / "v.ply")
    assert proc.returncode == 2 and "Give --up +z" in proc.stderr, proc.stderr
    # Trusted: it runs, warns, and a missing capacity says why.
    proc = reconstruct(files, "--up", "-z", "--trust-up", "--out", tmp_path / "v.ply")
    assert proc.returncode in (0, 3), proc.stderr
    assert "warning: the main opening faces +z" in proc.stderr
    rep = json.loads((tmp_path / "v.ply.json").read_text())
    assert rep["warnings"]
    if rep["capacity_ml"] is None:
        assert rep["capacity_missing_reason"] and rep["capacity_missing_reason"] in proc.stdout


def test_capacity_warns_about_metres_and_a_mouth_facing_sideways(files, tmp_path):
    proc = cli("capacity", files / "truth_m.ply", "--json", tmp_path / "m.json")
    assert proc.returncode == 0
    assert "did you mean --units m" in proc.stderr, proc.stderr
    assert any("--units m" in w for w in json.loads((tmp_path / "m.json").read_text())["warnings"])
    # A cup on its side holds nothing: the error names the axis its mouth faces.
    proc = cli("capacity", files / "truth_side.ply", "--json", tmp_path / "side.json")
    assert proc.returncode == 2 and "did you mean --up -y" in proc.stderr, proc.stderr
    # A mug on its side holds a little: a warning, in the JSON too.
    proc = cli("capacity", files / "mug_side.ply", "--json", tmp_path / "side.json")
    assert proc.returncode == 0 and "did you mean --up -y" in proc.stderr, proc.stderr
    assert any("--up -y" in w for w in json.loads((tmp_path / "side.json").read_text())["warnings"])
    # Measured as told, with no doubt raised.
    proc = cli("capacity", files / "truth_side.ply", "--up=-y", "--json", tmp_path / "right.json")
    assert proc.returncode == 0 and "warning" not in proc.stderr, proc.stderr
    right = json.loads((tmp_path / "right.json").read_text())
    assert right["warnings"] == [] and right["capacity_ml"] == pytest.approx(CUP["capacity_ml"], rel=0.01)


def test_density_warns_about_a_density_of_no_material(files, tmp_path):
    weight = CUP["material_cm3"] * 1.9
    proc = cli("density", f"{files / 'truth_m.ply'}:{weight}", "--json", tmp_path / "rho.json")
    assert proc.returncode == 0
    assert "fits no vessel material" in proc.stderr and "did you mean --units m" in proc.stderr, proc.stderr
    assert json.loads((tmp_path / "rho.json").read_text())["warnings"]
    proc = cli("density", f"{files / 'truth.ply'}:{weight}")
    assert "warning" not in proc.stderr and "1.9000" in proc.stdout, proc.stdout + proc.stderr


def test_compare_warns_across_units_and_frames(files, tmp_path):
    proc = cli("compare", files / "truth.ply", files / "truth_m.ply", "--samples", "500", "--json", tmp_path / "c.json")
    assert "size of A" in proc.stderr and "--units" in proc.stderr, proc.stderr
    assert json.loads((tmp_path / "c.json").read_text())["warnings"]
    proc = cli("compare", files / "mug.ply", files / "mug_side.ply", "--samples", "500")
    assert "same frame" in proc.stderr and "did you mean --up -y" in proc.stderr, proc.stderr
    proc = cli("compare", files / "truth.ply", files / "truth_side.ply", "--samples", "500")
    assert proc.returncode == 2 and "did you mean --up -y" in proc.stderr, proc.stderr
    proc = cli("compare", files / "truth.ply", files / "truth.ply", "--samples", "500")
    assert "warning" not in proc.stderr, proc.stderr


def test_check_warns_and_says_a_closed_mesh_is_no_open_shell(files):
    proc = cli("check", files / "truth_side.ply")
    assert proc.returncode == 0 and "did you mean --up -y" in proc.stderr, proc.stderr
    proc = cli("check", "--open", files / "truth.ply")
    assert proc.returncode == 3, proc.stdout
    assert "fails as an open shell: closed" in proc.stdout and "must be open at the mouth" in proc.stdout
    proc = cli("check", "--open", files / "S.ply")
    assert proc.returncode == 0 and "passes as an open shell" in proc.stdout, proc.stdout


# --------------------------------------------------------------------------- #
# The smaller ones
# --------------------------------------------------------------------------- #
def test_closed_pipe_ends_quietly(files):
    # `vesselcgal compare A B | head -1`: the reader goes away (here before the first line, so surely).
    proc = subprocess.run(f"{sys.executable} -m vesselcgal compare {files / 'truth.ply'} {files / 'truth.ply'} "
                          "--samples 500 | true; exit ${PIPESTATUS[0]}", shell=True, executable="/bin/bash",
                          capture_output=True, text=True, timeout=300)
    assert "internal error" not in proc.stderr and "Traceback" not in proc.stderr and "Exception" not in proc.stderr
    assert proc.returncode == 141, proc.stderr


def test_report_fields_always_present_and_max_iterations_on_the_command_line(files, tmp_path):
    out = tmp_path / "v.ply"
    proc = cli("reconstruct", "--shell", files / "S.ply", "--target-volume", CUP["material_cm3"], "--engine", "voxel",
               "--resolution", "32", "--epsilon", "1e-9", "--max-iterations", "4", "--quiet", "--out", out)
    assert proc.returncode == 3, proc.stderr  # four builds cannot reach ε = 1e-9
    rep = json.loads(Path(str(out) + ".json").read_text())
    assert rep["full_builds"] == 4 and not rep["converged"] and "maximum iterations" in rep["solver_reason"]
    assert rep["checks"]["self_intersecting_faces_from_shell"] == 0
    assert rep["checks"]["input_shell_self_intersecting_faces"] == 0
    proc = cli("reconstruct", "--shell", files / "S.ply", "--target-volume", "10", "--max-iterations", "0",
               "--out", tmp_path / "w.ply")
    assert proc.returncode == 2 and "max_iterations" in proc.stderr


def test_python_result_keeps_the_doubts(files):
    import vesselcgal

    mesh = trimesh.load(files / "S.ply", process=False)
    with pytest.raises(vesselcgal.BadInputError, match="--trust-up"):
        vesselcgal.reconstruct(mesh, target_volume_cm3=CUP["material_cm3"], resolution=32, up="+x")


def test_validate_checks_the_scans_first_and_names_the_file(tmp_path):
    """A missing or open --scans file stops validate before any vessel is reconstructed, naming the file."""
    missing = tmp_path / "missing.ply"
    r = cli("validate", "--vessels", "cylinder_cup", "--scans", str(missing))
    assert r.returncode == 2 and str(missing) in r.stderr, r.stderr
    assert "validated cylinder_cup" not in r.stderr and "|" not in r.stdout  # nothing was run
    opened = trimesh.creation.icosphere(subdivisions=2, radius=30.0)
    opened.update_faces(np.arange(len(opened.faces)) > 0)  # one face short of closed
    path = tmp_path / "open.ply"
    opened.export(path)
    r = cli("validate", "--vessels", "cylinder_cup", "--scans", str(path))
    assert r.returncode == 2 and f"closed scan {path}" in r.stderr and "not watertight" in r.stderr, r.stderr
    assert "validated cylinder_cup" not in r.stderr


def test_validate_runs_both_engines_on_a_closed_scan(scans_dir):
    """As the README says: the closed scans are cut open and reconstructed with both engines, each against
    the capacity the closed scan holds."""
    from vesselcgal.validate import validate_closed_scan

    row = validate_closed_scan(scans_dir / "coffeemug_closed_scan.ply", resolution=64)
    for engine in ("cgal", "voxel"):
        r = row[engine]
        assert r["converged"] and r["valid"], (engine, r)
        # At r = 64 (cells of ~2 mm on a ~120 mm mug) the capacity is within 10 % of the truth.
        assert abs(r["capacity_error"]) < 0.10, (engine, r)
