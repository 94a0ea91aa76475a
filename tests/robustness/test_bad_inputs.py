"""Every kind of bad input: exit status 2, a message naming the problem, nothing written."""

import numpy as np
import pytest
import trimesh

from vesselcgal.cli import main
from shapes import cylinder_cup

CUP = cylinder_cup(max_edge=10)


def write(mesh, path):
    mesh.export(path)
    return str(path)


@pytest.fixture()
def files(tmp_path):
    shell = write(CUP["shell"], tmp_path / "S.ply")
    inner = write(CUP["inner"], tmp_path / "I.ply")
    return tmp_path, shell, inner


def run(tmp_path, *args):
    out = tmp_path / "out" / "v.ply"
    rc = main(["reconstruct", *args, "--resolution", "32", "--epsilon", "1e-3", "--engine", "voxel", "--quiet", "--out", str(out)])
    return rc, out


def expect_bad(capsys, tmp_path, args, needle):
    rc, out = run(tmp_path, *args)
    err = capsys.readouterr().err
    assert rc == 2, err
    assert needle in err
    assert not out.exists() and not out.with_name(out.name + ".json").exists()


def test_corrupt_file(files, capsys):
    tmp_path, shell, _ = files
    bad = tmp_path / "corrupt.ply"
    bad.write_bytes(b"ply\nformat binary_little_endian 1.0\nelement vertex 99\n" + b"\x00" * 17)
    expect_bad(capsys, tmp_path, ["--shell", str(bad), "--target-volume", "10"], "corrupt.ply")


def test_unknown_format(files, capsys):
    tmp_path, _, _ = files
    bad = tmp_path / "mesh.xyz123"
    bad.write_text("hello")
    expect_bad(capsys, tmp_path, ["--shell", str(bad), "--target-volume", "10"], "cannot read mesh")


def test_degenerate_only_mesh(files, capsys):
    tmp_path, _, _ = files
    v = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]], float)
    path = write(trimesh.Trimesh(v, [[0, 1, 2], [1, 2, 3]], process=False), tmp_path / "flat.ply")
    expect_bad(capsys, tmp_path, ["--shell", path, "--target-volume", "10"], "degenerate")


def test_nan_vertices(files, capsys):
    tmp_path, _, _ = files
    m = CUP["shell"].copy()
    v = m.vertices.copy()
    v[3] = np.nan
    path = write(trimesh.Trimesh(v, m.faces, process=False), tmp_path / "nan.ply")
    expect_bad(capsys, tmp_path, ["--shell", path, "--target-volume", "10"], "NaN")


def test_closed_shell(files, capsys):
    tmp_path, _, _ = files
    path = write(CUP["truth"], tmp_path / "closed.ply")
    expect_bad(capsys, tmp_path, ["--shell", path, "--target-volume", "10"], "no opening")


def test_wrong_units_make_an_infeasible_target(files, capsys):
    tmp_path, shell, _ = files
    # A target 10^4 times too large (a weight in the wrong unit, a shell in the wrong unit): named, with a hint.
    rc, _ = run(tmp_path, "--shell", shell, "--target-volume", str(CUP["material_cm3"] * 1e4))
    err = capsys.readouterr().err
    assert rc == 2 and "exceeds the volume enclosed by the shell" in err and "check the target" in err and "--units mm" in err


def test_inner_outside_shell(files, capsys):
    tmp_path, shell, _ = files
    far = CUP["inner"].copy()
    far.apply_translation([400.0, 0, 0])
    path = write(far, tmp_path / "far.ply")
    expect_bad(capsys, tmp_path, ["--shell", shell, "--inner", path, "--target-volume", "100"], "not inside the shell")


def test_exterior_not_on_shell(files, capsys):
    tmp_path, shell, _ = files
    moved = CUP["shell"].copy()
    moved.apply_scale(1.1)
    path = write(moved, tmp_path / "E.ply")
    expect_bad(capsys, tmp_path, ["--shell", shell, "--exterior", path, "--target-volume", "100"], "does not lie on shell")


def test_resolution_out_of_range(files, capsys):
    tmp_path, shell, _ = files
    out = tmp_path / "o.ply"
    assert main(["reconstruct", "--shell", shell, "--target-volume", "100", "--resolution", "5", "--out", str(out)]) == 2
    assert "resolution" in capsys.readouterr().err and not out.exists()


def test_existing_output_is_kept_without_force(files, capsys):
    tmp_path, shell, _ = files
    out = tmp_path / "keep.ply"
    out.write_bytes(b"precious")
    assert main(["reconstruct", "--shell", shell, "--target-volume", "100", "--out", str(out)]) == 2
    assert out.read_bytes() == b"precious"
    assert "--force" in capsys.readouterr().err


def test_soup_input_is_merged_and_reported(tmp_path):
    import vesselcgal

    soup = trimesh.Trimesh(CUP["shell"].triangles.reshape(-1, 3), np.arange(3 * len(CUP["shell"].faces)).reshape(-1, 3), process=False)
    res = vesselcgal.reconstruct(soup, target_volume_cm3=CUP["material_cm3"], resolution=32, epsilon=1e-3, engine="voxel")
    assert any("merged" in c and "duplicate vertices" in c for c in res.report["cleaning"])
