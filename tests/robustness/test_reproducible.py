"""Identical input and options give a byte-identical mesh and the same report, whatever the thread count."""

import hashlib
import os
import subprocess
import sys

import pytest

from vesselcgal.data import build_vessel, write_vessel


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    d = tmp_path_factory.mktemp("repro")
    v = build_vessel("mug_handle")
    return write_vessel(v, d), v.info["material_volume_cm3"], d


def run(paths, target, out, threads):
    env = dict(os.environ, VESSELCGAL_THREADS=str(threads))
    cmd = [sys.executable, "-m", "vesselcgal", "reconstruct", "--shell", str(paths["S"]), "--inner", str(paths["I"]),
           "--exterior", str(paths["E"]), "--target-volume", repr(target), "--resolution", "70", "--engine", "cgal",
           "--out", str(out), "--quiet"]
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    return hashlib.sha256(out.read_bytes()).hexdigest()


def test_same_bytes_for_one_and_two_threads(inputs):
    import json

    from vesselcgal.report import strip_timings

    paths, target, d = inputs
    a = run(paths, target, d / "one.ply", 1)
    b = run(paths, target, d / "two.ply", 2)
    c = run(paths, target, d / "again.ply", 2)
    reports = [strip_timings(json.loads((d / f"{n}.ply.json").read_text())) for n in ("one", "two", "again")]
    for r in reports:
        r.pop("filling_curve_csv")  # named after the output
        assert r.pop("mesh_file").endswith(".ply")  # likewise
    assert reports[0] == reports[1] == reports[2]
    assert a == b == c


def test_inputs_are_never_modified(inputs):
    paths, target, d = inputs
    before = {k: hashlib.sha256(p.read_bytes()).hexdigest() for k, p in paths.items()}
    run(paths, target, d / "x.ply", 2)
    after = {k: hashlib.sha256(p.read_bytes()).hexdigest() for k, p in paths.items()}
    assert before == after
