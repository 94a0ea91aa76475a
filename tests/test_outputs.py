"""Output files: every format by extension, watertight when read back; report additions."""

import json

import pytest
import trimesh

import vesselcgal
from vesselcgal.cli import main
from vesselcgal.io import write_mesh
from shapes import cylinder_cup


@pytest.fixture(scope="module")
def result():
    cup = cylinder_cup(max_edge=8)
    return vesselcgal.reconstruct(cup["shell"], cup["inner"], target_volume_cm3=cup["material_cm3"], resolution=48,
                                  epsilon=1e-3, engine="voxel")


@pytest.mark.parametrize("ext", ["ply", "stl", "obj", "off", "3mf", "glb"])
def test_every_format_round_trips_watertight(result, tmp_path, ext):
    path = write_mesh(result.mesh, tmp_path / f"vessel.{ext}")
    back = trimesh.load(path, force="mesh", process=False)
    back.merge_vertices()
    assert back.is_watertight
    assert back.volume == pytest.approx(result.mesh.volume, rel=1e-5)
    if ext in ("ply", "stl", "glb", "3mf"):
        head = path.read_bytes()[:200]
        assert b"ascii" not in head


def test_report_has_geometry_and_filling_curve_file(tmp_path):
    cup = cylinder_cup(max_edge=8)
    cup["shell"].export(tmp_path / "S.ply")
    out = tmp_path / "v.ply"
    assert main(["reconstruct", "--shell", str(tmp_path / "S.ply"), "--target-volume", str(cup["material_cm3"]),
                 "--resolution", "48", "--epsilon", "1e-3", "--engine", "voxel", "--porosity", "0.05",
                 "--out", str(out), "--quiet"]) == 0
    rep = json.loads(out.with_name(out.name + ".json").read_text())
    geo = rep["geometry"]
    assert geo["shell_area_mm2"] < geo["surface_area_mm2"]
    wall = geo["wall_thickness_mm"]
    assert 0 < wall["min"] <= wall["median"] <= wall["max"]
    assert abs(wall["median"] - rep["k_mm"]) < 0.2 * rep["k_mm"]
    curve = (tmp_path / "v.ply_filling_curve.csv").read_text().splitlines()
    assert curve[0] == "height_mm,volume_ml" and len(curve) >= 51
    assert rep["fill_plane_height_mm"] == pytest.approx(100.0)
    assert rep["capacity_porosity_corrected_ml"] < rep["capacity_ml"]
