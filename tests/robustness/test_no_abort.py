"""A bad input never aborts the process (issue 28, item 1).

While S's exact crossing test runs on a native thread, I and E are read; a bad I or E
used to unwind the error past that thread, and the interpreter's exit then killed it
inside C++ ("terminate called without an active exception", SIGABRT, exit 134). Each
case runs in a subprocess of its own, through the command line and through Python.
"""

import subprocess
import sys
import textwrap

import numpy as np
import pytest
import trimesh

from shapes import cylinder_cup

CUP = cylinder_cup(max_edge=10)  # 24 k faces: S's crossing test is still running when I or E fails


def bad_files(tmp_path):
    """One file of each kind of bad mesh, by name."""
    nan = CUP["inner"].copy()
    v = nan.vertices.copy()
    v[0] = np.nan
    trimesh.Trimesh(v, nan.faces, process=False).export(tmp_path / "nan.ply")
    (tmp_path / "truncated.ply").write_bytes(b"ply\nformat binary_little_endian 1.0\nelement vertex 99\n" + b"\0" * 17)
    (tmp_path / "empty.ply").write_bytes(b"")
    (tmp_path / "text.ply").write_text("this is not a mesh\n")
    return {"missing": str(tmp_path / "missing.ply"), "truncated": str(tmp_path / "truncated.ply"),
            "empty": str(tmp_path / "empty.ply"), "not a mesh": str(tmp_path / "text.ply"),
            "NaN": str(tmp_path / "nan.ply")}


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    d = tmp_path_factory.mktemp("no_abort")
    CUP["shell"].export(d / "S.ply")
    return d, str(d / "S.ply"), bad_files(d)


def assert_clean_exit(proc, expected: int):
    err = proc.stderr
    assert "terminate called" not in err and "core dumped" not in err, err
    assert proc.returncode == expected, (proc.returncode, err)
    assert "Traceback" not in err, err


def cli(*args):
    return subprocess.run([sys.executable, "-m", "vesselcgal", *args], capture_output=True, text=True, timeout=300)


@pytest.mark.parametrize("role", ["--inner", "--exterior"])
@pytest.mark.parametrize("kind", ["missing", "truncated", "empty", "not a mesh", "NaN"])
def test_reconstruct_with_a_bad_inner_or_exterior_exits_2(inputs, role, kind):
    d, shell, bad = inputs
    out = d / f"out_{role[2:]}_{kind.replace(' ', '_')}.ply"
    proc = cli("reconstruct", "--shell", shell, role, bad[kind], "--target-volume", str(CUP["material_cm3"]),
               "--resolution", "32", "--quiet", "--out", str(out))
    assert_clean_exit(proc, 2)
    assert "error:" in proc.stderr and ("inner I" in proc.stderr or "exterior E" in proc.stderr)
    assert not out.exists()


@pytest.mark.parametrize("role", ["--inner", "--exterior"])
def test_voxel_engine_and_sensitivity_exit_2(inputs, role):
    d, shell, bad = inputs
    proc = cli("reconstruct", "--shell", shell, role, bad["missing"], "--target-volume", "10", "--engine", "voxel",
               "--resolution", "32", "--quiet", "--out", str(d / "voxel.ply"))
    assert_clean_exit(proc, 2)
    proc = cli("sensitivity", "--shell", shell, role, bad["truncated"], "--weight", "20", "--density-range", "1.8:2.0:2",
               "--resolution", "32", "--quiet", "--out-dir", str(d / f"sens_{role[2:]}"))
    assert_clean_exit(proc, 2)


def test_python_api_catches_the_error_and_exits_normally(inputs):
    d, shell, bad = inputs
    script = textwrap.dedent(f"""
        import vesselcgal
        from vesselcgal.sensitivity import density_sensitivity
        caught = 0
        for path in {list(bad.values())!r}:
            for kw in ("inner", "exterior"):
                try:
                    vesselcgal.reconstruct({shell!r}, **{{kw: path}}, target_volume_cm3=10, resolution=32)
                except vesselcgal.BadInputError:
                    caught += 1
        try:
            density_sensitivity({shell!r}, {bad['missing']!r}, weight_g=20, densities=[1.9], resolution=32)
        except vesselcgal.BadInputError:
            caught += 1
        print("caught", caught)
    """)
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300)
    assert_clean_exit(proc, 0)
    assert f"caught {2 * len(bad) + 1}" in proc.stdout
