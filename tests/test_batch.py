"""Batch runs: manifest validation, parallel runs on a local Dask cluster, resuming, failures."""

from __future__ import annotations

import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from vesselcgal.batch import SUMMARY_COLUMNS, BatchItem, load_manifest, run_batch
from vesselcgal.cli import main
from vesselcgal.data import build_vessel, write_vessel
from vesselcgal.errors import BadInputError

ROOT = Path(__file__).resolve().parents[1]
#: Six generated vessels (one with a handle, one warped, one lobed); ~1-5 s each at r = 48.
NAMES = ("bowl", "cylinder_cup", "lobed_vase", "mug_handle", "oval_jar", "tapered_tumbler")
OPTS = dict(engine="voxel", resolution=48, epsilon=1e-3)
CLI_OPTS = ["--engine", "voxel", "--resolution", "48", "--epsilon", "1e-3", "--quiet"]
HEADER = ["id", "shell", "inner", "exterior", "weight", "density", "target_volume"]
CORRUPT_PLY = (
    b"ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float x\nproperty float y\n"
    b"property float z\nelement face 2000\nproperty list uchar int vertex_indices\nend_header\n" + bytes(range(150))
)


def write_manifest(path: Path, rows: list[list[str]], header: list[str] = HEADER) -> Path:
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        w.writerows(rows)
    return path


def read_summary(out: Path) -> dict[str, dict]:
    with open(out / "summary.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert [r["id"] for r in rows] == sorted(r["id"] for r in rows)
    return {r["id"]: r for r in rows}


def same_result(a: dict, b: dict) -> bool:
    """Summary rows equal apart from status (skipped) and seconds."""
    for col in SUMMARY_COLUMNS:
        if col in ("status", "seconds"):
            continue
        if col in ("k_mm", "relative_error", "material_volume_cm3", "capacity_ml") and a[col] and b[col]:
            if float(a[col]) != pytest.approx(float(b[col]), rel=1e-9, abs=1e-12):
                return False
        elif a[col] != b[col]:
            return False
    return True


@pytest.fixture(scope="module")
def collection(tmp_path_factory):
    """Input meshes of the six vessels and manifest rows with paths relative to the folder."""
    d = tmp_path_factory.mktemp("collection")
    rows = {}
    for n, name in enumerate(NAMES):
        v = build_vessel(name)
        paths = write_vessel(v, d / "scans" / name)
        rel = {k: str(p.relative_to(d)) for k, p in paths.items()}
        vt = v.info["material_volume_cm3"]
        # One vessel by weight and density (V = w / ρ), the others by volume.
        target = [repr(vt * 2.0), "2.0", ""] if n == 0 else ["", "", repr(vt)]
        rows[name] = [name, rel["S"], rel.get("I", ""), rel["E"], *target]
    (d / "scans" / "corrupt.ply").write_bytes(CORRUPT_PLY)
    return d, rows


@pytest.fixture(scope="module")
def batch_run(collection):
    """The six vessels on a local cluster of two workers (loopback, 2 GB each)."""
    d, rows = collection
    manifest = write_manifest(d / "manifest.csv", list(rows.values()))
    out = d / "out"
    summary = run_batch(load_manifest(manifest), out, workers=2, memory_limit="2GB", progress=False, **OPTS)
    mtimes = {n: (out / n / "report.json").stat().st_mtime_ns for n in NAMES}
    return manifest, out, summary, mtimes


@pytest.mark.slow
def test_batch_all_ok(batch_run, collection):
    manifest, out, summary, _ = batch_run
    assert summary.ok and summary.counts["ok"] == len(NAMES)
    assert sorted(summary.computed) == sorted(NAMES)
    rows = read_summary(out)
    assert list(rows) == sorted(NAMES)
    with open(out / "summary.csv", newline="") as fh:
        assert tuple(next(csv.reader(fh))) == SUMMARY_COLUMNS
    items = {it.id: it for it in load_manifest(manifest)}
    for name, row in rows.items():
        assert row["status"] == "ok" and row["converged"] == "true" and row["error"] == ""
        assert abs(float(row["relative_error"])) <= 1e-3 and int(row["iterations"]) >= 1
        rep = json.loads((out / name / "report.json").read_text())
        assert rep["id"] == name and rep["status"] == "ok" and len(rep["input_sha256"]) == 64
        assert rep["engine"] == "voxel" and rep["resolution"] == 48
        assert rep["inputs"]["shell"] == str(items[name].shell) and Path(rep["inputs"]["shell"]).is_absolute()
        assert float(row["capacity_ml"]) == pytest.approx(rep["capacity_ml"], rel=1e-12)
        assert (out / name / "vessel.ply").stat().st_size > 0
    assert items["bowl"].weight_g is not None and items["bowl"].target_volume_cm3 is None
    png = (out / "summary.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10_000
    assert not [p for p in out.rglob(".*")]  # no temp files left


@pytest.mark.slow
def test_rerun_skips_done_vessels(batch_run):
    manifest, out, first, mtimes = batch_run
    again = run_batch(load_manifest(manifest), out, workers=2, progress=False, **OPTS)
    assert again.computed == [] and again.counts["skipped"] == len(NAMES) and again.ok
    assert {n: (out / n / "report.json").stat().st_mtime_ns for n in NAMES} == mtimes
    rows = read_summary(out)
    assert all(same_result(rows[r["id"]], {k: _cell(v) for k, v in r.items()}) for r in first.rows)


def _cell(v) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    return repr(v) if isinstance(v, float) else str(v)


@pytest.mark.slow
def test_changed_rows_are_computed_again_the_rest_kept(batch_run, collection, tmp_path, capsys):
    d, rows = collection
    _, out0, _, mtimes = batch_run
    out = tmp_path / "out"
    shutil.copytree(out0, out)  # keeps mtimes
    changed = write_manifest(d / "changed.csv", [r for n, r in rows.items() if n != "oval_jar"]
                             + [rows["oval_jar"][:-1] + [repr(float(rows["oval_jar"][-1]) * 1.01)]])
    assert main(["batch", str(changed), "--out", str(out), "--workers", "1", *CLI_OPTS]) == 0
    printed = capsys.readouterr()
    assert "computed again because their inputs or parameters changed: oval_jar; 5 done vessel(s) kept" in printed.out
    assert "force=" not in printed.out + printed.err
    summary = read_summary(out)
    assert summary["oval_jar"]["status"] == "ok"
    assert {summary[n]["status"] for n in NAMES if n != "oval_jar"} == {"skipped"}
    assert {n: (out / n / "report.json").stat().st_mtime_ns for n in NAMES if n != "oval_jar"} == \
        {n: t for n, t in mtimes.items() if n != "oval_jar"}
    rep = json.loads((out / "oval_jar" / "report.json").read_text())
    assert rep["target_volume_cm3"] == pytest.approx(float(rows["oval_jar"][-1]) * 1.01)


def test_every_bad_vessel_is_found_before_anything_runs(collection, tmp_path, capsys):
    """Unreadable meshes and infeasible targets: exit 2 listing each, as a bare `reconstruct` would refuse them."""
    d, rows = collection
    manifest = write_manifest(d / "unrunnable.csv", [
        rows["bowl"],                                                          # line 2: fine
        ["corrupt", "scans/corrupt.ply", "", "", "", "", "50"],               # line 3: unreadable mesh
        rows["cylinder_cup"][:-1] + ["1e6"],                                  # line 4: more than the shell holds
        [*rows["oval_jar"][:4], "", "", repr(float(rows["oval_jar"][-1]))],   # line 5: fine
    ])
    out = tmp_path / "out"
    assert main(["batch", str(manifest), "--out", str(out), *CLI_OPTS]) == 2
    err = capsys.readouterr().err
    assert "2 vessel(s) cannot be reconstructed, nothing was started" in err
    assert "line 3 (corrupt): shell S" in err and "cannot read mesh" in err
    assert "line 4 (cylinder_cup): target 1e+06 cm³ exceeds the volume enclosed by the shell" in err
    assert "line 2" not in err and "line 5" not in err and "Traceback" not in err
    assert not out.exists()


def test_a_vessel_failing_at_run_time_is_an_error_row(collection):
    """What the up-front check cannot see (here: a file that went bad after it) fails that vessel only."""
    from vesselcgal.batch import reconstruct_item

    d, _ = collection
    item = BatchItem(id="corrupt", shell=d / "scans" / "corrupt.ply", target_volume_cm3=50.0)
    res = reconstruct_item(item, item.parameters(**OPTS))
    assert res["status"] == "error" and res["error"].startswith("BadInputError: shell S")


def test_bad_manifest_lists_every_bad_row(collection, tmp_path, capsys):
    d, rows = collection
    good = rows["bowl"]
    bad = [
        good,                                                      # line 2: fine
        ["cup", "scans/nothing_here.ply", "", "", "", "", "100"],  # line 3: missing file
        ["neg", good[1], "", "", "-5", "2.0", ""],                 # line 4: negative weight
        ["Bowl", good[1], "", "", "", "", "100"],                  # line 5: duplicate id (case-insensitive)
        ["none", good[1], "", "", "", "", ""],                     # line 6: no target
        ["both", good[1], "", "", "10", "2", "5"],                 # line 7: both targets
        ["half", good[1], "", "", "10", "", ""],                   # line 8: weight without density
    ]
    manifest = write_manifest(d / "bad.csv", bad)  # beside the scans: relative paths resolve there
    with pytest.raises(BadInputError) as exc:
        load_manifest(manifest)
    msg = str(exc.value)
    assert "6 bad row(s)" in msg and "line 2:" not in msg
    for line, why in [(3, "file not found"), (4, "weight must be a positive number"), (5, "duplicate id 'Bowl'"),
                      (6, "no target"), (7, "not both"), (8, "density missing")]:
        assert f"line {line}: " in msg and why in msg.split(f"line {line}: ")[1].split("\n")[0]
    out = tmp_path / "out"
    assert main(["batch", str(manifest), "--out", str(out), *CLI_OPTS]) == 2
    err = capsys.readouterr().err
    assert "line 3" in err and "line 8" in err
    assert not out.exists()

    unknown = write_manifest(tmp_path / "unknown.csv", [good + ["x"]], HEADER + ["colour"])
    with pytest.raises(BadInputError, match="unknown column.*'colour'"):
        load_manifest(unknown)
    numbers = write_manifest(tmp_path / "numbers.csv", [good + ["abc", "0.7", "+w", "ft"]],
                             HEADER + ["resolution", "epsilon", "up", "units"])
    with pytest.raises(BadInputError) as exc:
        load_manifest(numbers)
    assert all(w in str(exc.value) for w in ("resolution", "epsilon", "up must", "units must"))
    with pytest.raises(BadInputError, match="file not found"):
        load_manifest(tmp_path / "missing.csv")


def test_manifest_paths_and_overrides(collection):
    d, rows = collection
    manifest = write_manifest(d / "overrides.csv", [rows["bowl"] + ["64", "", "-y", "cm"]],
                              HEADER + ["resolution", "epsilon", "up", "units"])
    (item,) = load_manifest(manifest)
    assert isinstance(item, BatchItem) and item.line == 2
    assert item.shell == (d / rows["bowl"][1]).resolve() and item.shell.is_absolute()
    assert (item.resolution, item.epsilon, item.up, item.units) == (64, None, "-y", "cm")
    prm = item.parameters(engine="voxel", resolution=300, epsilon=1e-4)
    assert (prm["resolution"], prm["epsilon"], prm["up"], prm["units"]) == (64, 1e-4, "-y", "cm")


@pytest.mark.slow
def test_killed_batch_resumes_without_recomputing(batch_run, collection, tmp_path):
    d, rows = collection
    _, out0, _, _ = batch_run
    names = ["bowl", "cylinder_cup", "oval_jar"]
    manifest = write_manifest(d / "three.csv", [rows[n] for n in names])
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "vesselcgal", "batch", str(manifest), "--out", str(out), "--workers", "1",
           "--memory-limit", "2GB", *CLI_OPTS]
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    log = open(tmp_path / "killed.log", "wb")
    # Its own session, so that SIGKILL reaches the whole batch: the client, the scheduler and the worker.
    proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env, start_new_session=True)
    try:
        deadline = time.monotonic() + 180
        while not list(out.glob("*/report.json")):
            assert proc.poll() is None, (tmp_path / "killed.log").read_text()
            assert time.monotonic() < deadline, "no vessel finished in 180 s"
            time.sleep(0.05)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)
        log.close()
    assert proc.returncode == -signal.SIGKILL
    time.sleep(0.5)
    done = sorted(p.parent.name for p in out.glob("*/report.json"))
    assert 1 <= len(done) < len(names) and not (out / "summary.csv").exists()
    mtimes = {n: (out / n / "report.json").stat().st_mtime_ns for n in done}

    rerun = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=300)
    assert rerun.returncode == 0, rerun.stderr
    summary = read_summary(out)
    assert list(summary) == sorted(names)
    for n in names:
        assert summary[n]["status"] == ("skipped" if n in done else "ok")
    assert {n: (out / n / "report.json").stat().st_mtime_ns for n in done} == mtimes
    uninterrupted = read_summary(out0)
    for n in names:
        assert same_result(summary[n], uninterrupted[n]), (summary[n], uninterrupted[n])
    assert not [p for p in out.rglob(".*")]  # no temp files of interrupted writes


@pytest.mark.slow
@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT])
def test_signal_shuts_the_cluster_down_cleanly(collection, tmp_path, signum):
    """A progress bar from the start, a line per vessel; SIGTERM (a kill) or SIGINT to the whole process group
    (Ctrl-C) stops the batch with no leaked semaphores, no traceback and no process left; a re-run resumes."""
    import psutil

    d, rows = collection
    names = ["bowl", "cylinder_cup", "oval_jar"]
    manifest = write_manifest(d / f"signal{int(signum)}.csv", [rows[n] for n in names])
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "vesselcgal", "batch", str(manifest), "--out", str(out), "--workers", "1",
           "--memory-limit", "2GB", "--engine", "voxel", "--resolution", "48", "--epsilon", "1e-3"]
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    err_path = tmp_path / "err.log"
    with open(err_path, "wb") as err:
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err, env=env, start_new_session=True)
        try:
            deadline = time.monotonic() + 180
            while "running 1" not in err_path.read_text():  # the bar shows from the start; wait for a vessel to run
                assert proc.poll() is None, err_path.read_text()
                assert time.monotonic() < deadline, err_path.read_text()
                time.sleep(0.1)
            family = [proc.pid] + [c.pid for c in psutil.Process(proc.pid).children(recursive=True)]
            assert len(family) >= 2  # the worker processes
            if signum == signal.SIGINT:
                os.killpg(proc.pid, signum)  # as a Ctrl-C at the terminal: every process of the group
            else:
                os.kill(proc.pid, signum)
            proc.wait(timeout=60)
        finally:
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
    text = err_path.read_text()
    assert proc.returncode == 128 + signum, text
    assert "leaked" not in text and "Traceback" not in text, text
    assert f"interrupted by {signal.Signals(signum).name}" in text and "run the same command again" in text
    assert "vessels: 0/3 done" in text  # the bar before the first vessel finished
    time.sleep(0.5)
    def running(pid: int) -> bool:
        try:
            return psutil.Process(pid).status() != psutil.STATUS_ZOMBIE  # a zombie has ended (its parent is gone)
        except psutil.NoSuchProcess:
            return False

    assert [p for p in family if running(p)] == []
    done = sorted(p.parent.name for p in out.glob("*/report.json"))
    rerun = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=300)
    assert rerun.returncode == 0, rerun.stderr
    for n in done:
        assert f"{n}: skipped, done before (ok; k = " in rerun.stderr
    for n in set(names) - set(done):
        assert f"{n}: ok (k = " in rerun.stderr


#: Small and quick for the CLI runs below (~2-5 s a vessel).
FAST_CLI = ["--engine", "cgal", "--resolution", "32", "--epsilon", "1e-3", "--quiet"]


def run_cli(*args, timeout=300) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.run([sys.executable, "-m", "vesselcgal", *args], capture_output=True, text=True, env=env,
                          timeout=timeout)


def test_a_memory_limit_no_worker_fits_in_is_refused_up_front(collection, tmp_path):
    """`--memory-limit 50MB` hung (workers killed before any vessel ran, forever): now exit 2 at once, naming it."""
    d, rows = collection
    manifest = write_manifest(d / "mem50.csv", [rows[n] for n in ("bowl", "cylinder_cup", "oval_jar")])
    out = tmp_path / "out"
    t = time.monotonic()
    res = run_cli("batch", str(manifest), "--out", str(out), "--workers", "1", "--memory-limit", "50MB", *FAST_CLI,
                  timeout=120)
    assert res.returncode == 2, res.stderr
    assert "memory limit of 50MB per worker (--memory-limit)" in res.stderr and "Traceback" not in res.stderr
    assert time.monotonic() - t < 60 and not out.exists()


@pytest.mark.slow
def test_a_vessel_killed_for_memory_fails_alone_naming_the_limit(collection, tmp_path):
    """Three vessels, one of which (a dense mesh: 300 k faces, ~550 MB at r = 32) exceeds the limit: it fails
    with the limit in its message, the two others are computed, and the batch ends (it hung, blaming the
    vessels queued on the killed worker too)."""
    import trimesh

    d, rows = collection
    dense = tmp_path / "dense"
    dense.mkdir()
    for part in ("S", "I", "E"):
        m = trimesh.load(d / "scans" / "bowl" / f"{part}.ply", process=False)
        m.subdivide().subdivide().export(dense / f"{part}.ply")
    dense_row = ["dense", str(dense / "S.ply"), str(dense / "I.ply"), str(dense / "E.ply"), "", "", rows["oval_jar"][-1]]
    manifest = write_manifest(d / "memkill.csv", [rows["bowl"], dense_row, rows["cylinder_cup"]])
    out = tmp_path / "out"
    res = run_cli("batch", str(manifest), "--out", str(out), "--workers", "1", "--memory-limit", "400MB", *FAST_CLI)
    assert res.returncode == 3, res.stdout + res.stderr
    summary = read_summary(out)
    assert summary["bowl"]["status"] == "ok" and summary["cylinder_cup"]["status"] == "ok", summary
    assert summary["dense"]["status"] == "error"
    why = summary["dense"]["error"]
    assert why.startswith("killed for memory: its worker was killed twice") and "memory limit of 400MB" in why, why
    assert json.loads((out / "dense" / "error.json").read_text())["error"] == why
    assert "WARNING: not ok: dense" in res.stderr


def test_vessel_folders_hold_what_reconstruct_writes(collection, tmp_path):
    """Each vessel's folder: the mesh, the report, the filling curve (report_filling_curve.csv) and, with
    --figures, reconstruct's figures; summary.png draws the capacities, timings.png the seconds."""
    d, rows = collection
    manifest = write_manifest(d / "figures.csv", [rows["cylinder_cup"]])
    out = tmp_path / "out"
    res = run_cli("batch", str(manifest), "--out", str(out), "--workers", "1", "--figures", *FAST_CLI)
    assert res.returncode == 0, res.stderr
    vdir = out / "cylinder_cup"
    rep = json.loads((vdir / "report.json").read_text())
    curve = vdir / "report_filling_curve.csv"
    assert rep["filling_curve_csv"] == str(curve)
    lines = curve.read_text().splitlines()
    assert lines[0] == "height_mm,volume_ml" and len(lines) - 1 == len(rep["capacity"]["filling_curve"]) >= 50
    assert float(lines[-1].split(",")[1]) == pytest.approx(rep["capacity"]["filling_curve"][-1][1], abs=1e-6)
    assert sorted(p.name for p in (vdir / "figures").iterdir()) == [
        "coloured.ply", "convergence.png", "cross_section.png", "filling_curve.png", "thickness_profile.png"]
    assert sorted(Path(p).name for p in rep["figures"]) == sorted(p.name for p in (vdir / "figures").iterdir())
    summary_png, timings_png = (out / "summary.png").read_bytes(), (out / "timings.png").read_bytes()
    assert summary_png[:8] == timings_png[:8] == b"\x89PNG\r\n\x1a\n" and summary_png != timings_png
    assert "summary.png and " in res.stdout and "timings.png" in res.stdout


def test_capacity_plot_and_timings_plot(tmp_path, monkeypatch):
    """summary.png: a bar per vessel (its capacity) and a filling curve per vessel; timings.png the stages."""
    from matplotlib.figure import Figure

    from vesselcgal import batch

    drawn = {}
    monkeypatch.setattr(batch, "_save_png", lambda fig, path: drawn.setdefault(Path(path).name, fig) and Path(path))
    curve = [[10.0 + h, 2.0 * h] for h in range(60)]
    reports = {i: {"status": "ok", "capacity": {"filling_curve": curve, "floor_height_mm": 10.0},
                   "timings_s": {"distance": 1.0, "isosurface": 2.0}} for i in ("a", "b")}
    rows = [{"id": i, "status": "ok", "capacity_ml": 118.0, "iterations": 2} for i in ("a", "b")]
    rows.append({"id": "c", "status": "error", "capacity_ml": None, "iterations": None})
    batch.write_summary_png(rows, reports, tmp_path / "summary.png")
    batch.write_timings_png(rows, reports, tmp_path / "timings.png")
    caps, curves = drawn["summary.png"].axes
    assert isinstance(drawn["summary.png"], Figure)
    assert [round(p.get_width(), 6) for p in caps.patches] == [118.0, 118.0, 0.0]  # c has no capacity: n/a
    top_down = sorted(zip(caps.get_yticks(), (t.get_text() for t in caps.get_yticklabels())), reverse=True)
    assert [label for _, label in top_down] == ["a", "b", "c (error)"]  # the first id on top
    assert len(curves.lines) == 2 and list(curves.lines[0].get_xdata())[:2] == [0.0, 1.0]  # above the floor
    stages, _ = drawn["timings.png"].axes
    assert stages.get_title() == "time per stage" and len(stages.patches) == 4  # 2 stages × 2 vessels


@pytest.mark.slow
def test_not_converged_vessels_are_retried_and_done_ones_get_figures(collection, tmp_path):
    """A re-run skips ok vessels but computes one that did not converge again (it was skipped);
    with --figures the skipped one gets its figures from its files."""
    d, rows = collection
    manifest = write_manifest(d / "retry.csv", [rows["bowl"], rows["cylinder_cup"]])
    out = tmp_path / "out"
    first = run_cli("batch", str(manifest), "--out", str(out), "--workers", "1", *FAST_CLI)
    assert first.returncode == 0, first.stderr
    assert (out / "bowl" / "report_filling_curve.csv").is_file() and not (out / "bowl" / "figures").exists()
    path = out / "cylinder_cup" / "report.json"
    rep = json.loads(path.read_text())
    rep.update(converged=False, status="not_converged")  # as a run that ran out of iterations leaves it
    path.write_text(json.dumps(rep))
    bowl_mtime = (out / "bowl" / "report.json").stat().st_mtime_ns
    again = run_cli("batch", str(manifest), "--out", str(out), "--workers", "1", "--figures",
                    *[a for a in FAST_CLI if a != "--quiet"])
    assert again.returncode == 0, again.stderr
    assert "1 vessel(s) did not converge before, computed again: cylinder_cup" in again.stderr
    assert "cylinder_cup: ok (k = " in again.stderr and "bowl: skipped, done before (ok;" in again.stderr
    summary = read_summary(out)
    assert summary["cylinder_cup"]["status"] == "ok" and summary["bowl"]["status"] == "skipped"
    assert json.loads(path.read_text())["status"] == "ok"
    assert (out / "bowl" / "report.json").stat().st_mtime_ns == bowl_mtime
    for n in ("bowl", "cylinder_cup"):
        assert (out / n / "figures" / "cross_section.png").is_file(), n
    assert "bowl: figures drawn for the vessel done before" in again.stderr
