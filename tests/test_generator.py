"""Tests of the ground-truth vessel generator (vesselcgal.data.vessels)."""

from __future__ import annotations

import dataclasses
import json
import math
import runpy
import sys
from pathlib import Path

import numpy as np
import pytest
import trimesh

from vesselcgal.data import vessels as V

ROOT = Path(__file__).resolve().parents[1]

NAMES = V.catalogue_names()
CAVITY = (V.LABEL_NAMES.index("inner"), V.LABEL_NAMES.index("floor"))
HANDLE = V.LABEL_NAMES.index("handle")
FOOT = V.LABEL_NAMES.index("foot")


@pytest.fixture(scope="module", params=NAMES)
def vessel(request):
    return V.build_vessel(request.param)


def _close_with_cap(open_mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    """Close a mesh with one boundary loop by a fan to the loop centroid."""
    (loop,) = V.boundary_loops(open_mesh)
    verts = np.vstack([open_mesh.vertices, open_mesh.vertices[loop].mean(axis=0)])
    c = len(verts) - 1
    # the loop follows the face winding, so the cap walks its edges backwards
    cap = np.stack([np.roll(loop, -1), loop, np.full(len(loop), c)], axis=1)
    return trimesh.Trimesh(verts, np.vstack([open_mesh.faces, cap]), process=False)


def _inside(mesh: trimesh.Trimesh, points: np.ndarray) -> np.ndarray:
    """Exact inside test of a closed mesh by the generalised winding number."""
    tri = mesh.vertices[mesh.faces]
    out = np.empty(len(points), dtype=bool)
    for i, p in enumerate(points):
        a, b, c = (tri[:, k] - p for k in range(3))
        la, lb, lc = (np.linalg.norm(x, axis=1) for x in (a, b, c))
        det = np.einsum("ij,ij->i", a, np.cross(b, c))
        den = (
            la * lb * lc
            + np.einsum("ij,ij->i", a, b) * lc
            + np.einsum("ij,ij->i", b, c) * la
            + np.einsum("ij,ij->i", c, a) * lb
        )
        w = np.arctan2(det, den).sum() / (2 * np.pi)
        out[i] = w > 0.5
    return out


def _cavity_volume_mm3(v) -> float:
    closed = _close_with_cap(v.inner_truth)
    assert closed.is_watertight and closed.is_winding_consistent
    vol = closed.volume
    # cavity faces point into the cavity, so the closed cavity is inside-out
    assert vol < 0
    return -vol


# ------------------------------------------------------------------ catalogue
def test_catalogue_size_and_flags():
    assert len(NAMES) >= 8
    specs = V.CATALOGUE
    assert any(s.uniform_wall for s in specs.values())
    assert any(s.handles for s in specs.values())
    assert any(s.foot is not None for s in specs.values())
    assert {s.warp for s in specs.values()} >= {"none", "oval", "lobed"}
    assert any(s.noise_mm > 0 for s in specs.values())
    assert all(name == spec.name for name, spec in specs.items())


def test_unknown_name_raises():
    with pytest.raises(V.BadInputError):
        V.build_vessel("no_such_vessel")


def test_narrow_mouth_rejected():
    spec = dataclasses.replace(V.CATALOGUE["cylinder_cup"], name="narrow", inner_profile=((0, 30), (80, 15)))
    with pytest.raises(V.BadInputError):
        V.build_vessel(spec)


# ---------------------------------------------------------------- per vessel
def test_truth_closed_solid(vessel):
    import manifold3d

    t = vessel.truth
    assert t.is_watertight and t.is_winding_consistent
    assert t.body_count == 1
    assert t.volume > 0
    m = manifold3d.Manifold(
        manifold3d.Mesh64(
            vert_properties=np.ascontiguousarray(t.vertices),
            tri_verts=np.ascontiguousarray(t.faces, dtype=np.uint64),
        )
    )
    assert m.status() == manifold3d.Error.NoError
    assert m.volume() / 1000 == pytest.approx(vessel.info["material_volume_cm3"], rel=1e-9)
    assert len(vessel.labels) == len(t.faces)


def test_sizes_in_range(vessel):
    info = vessel.info
    assert 60 <= info["height_mm"] <= 160
    assert info["mouth_min_radius_mm"] >= 20
    w = info["wall_thickness_measured_mm"]
    assert 2.5 <= w["min"] and w["max"] <= 8.0 + 1e-6
    lo, hi = vessel.truth.bounds
    assert lo[2] == pytest.approx(0.0, abs=1e-9)
    assert hi[2] == pytest.approx(info["height_mm"], abs=1e-9)
    if info["uniform_wall"]:
        assert w["max"] / w["min"] < 1.05


def test_triangles_not_degenerate(vessel):
    t = vessel.truth
    assert t.area_faces.min() > 1e-4
    assert t.edges_unique_length.min() > 1e-3
    assert np.median(t.edges_unique_length) > 0.8
    assert t.edges_unique_length.max() < 4.0


def test_split_counts_add_up(vessel):
    t, s, e, it = vessel.truth, vessel.shell, vessel.exterior, vessel.inner_truth
    cavity = np.isin(vessel.labels, CAVITY)
    assert len(s.faces) + len(it.faces) == len(t.faces)
    assert len(it.faces) == cavity.sum()
    foot = vessel.spec.foot
    dropped = np.isin(vessel.labels, (HANDLE,) if foot is not None and foot.recessed else (HANDLE, FOOT)).sum()
    assert len(e.faces) + dropped == len(s.faces)
    if vessel.inner is not None:
        assert 0 < len(vessel.inner.faces) < len(it.faces)
    # every piece is a subset of the truth triangles (same coordinates)
    truth_tris = {tuple(np.round(x, 9).ravel()) for x in t.vertices[t.faces[cavity]]}
    it_tris = {tuple(np.round(x, 9).ravel()) for x in it.vertices[it.faces]}
    assert it_tris == truth_tris


def test_shell_single_mouth_loop(vessel):
    H = vessel.info["fill_plane_height_mm"]
    loops = V.boundary_loops(vessel.shell)
    assert len(loops) == 1
    assert np.allclose(vessel.shell.vertices[loops[0], 2], H, atol=1e-9)
    # trimesh agrees on the loop count
    assert len(vessel.shell.outline().entities) == 1
    e_loops = V.boundary_loops(vessel.exterior)
    spec = vessel.spec
    # A ring foot around a recess stays in E: no hole where it meets the body.
    expected = 1 + 2 * len(spec.handles) + (1 if spec.foot is not None and not spec.foot.recessed else 0)
    assert len(e_loops) == expected
    assert len(e_loops) >= len(loops)
    if spec.handles or (spec.foot is not None and not spec.foot.recessed):
        assert len(e_loops) > len(loops)
    # the inner truth is open exactly at the same rim loop
    (it_loop,) = V.boundary_loops(vessel.inner_truth)
    assert np.allclose(vessel.inner_truth.vertices[it_loop, 2], H, atol=1e-9)


def test_inner_normals_point_into_cavity(vessel):
    inner = vessel.inner
    if inner is None:
        assert vessel.info["inner_band_mm"] == 0 and vessel.info["floor_patch_radius_mm"] == 0
        return
    idx = np.linspace(0, len(inner.faces) - 1, min(40, len(inner.faces))).astype(int)
    c = inner.triangles_center[idx]
    n = inner.face_normals[idx]
    assert not _inside(vessel.truth, c + 0.5 * n).any()
    assert _inside(vessel.truth, c - 0.5 * n).all()
    # the band starts at the rim
    H = vessel.info["fill_plane_height_mm"]
    assert inner.vertices[:, 2].max() == pytest.approx(H, abs=1e-9)


def test_capacity_matches_mesh(vessel):
    info = vessel.info
    mesh_ml = _cavity_volume_mm3(vessel) / 1000
    assert mesh_ml == pytest.approx(info["capacity_ml"], rel=5e-3)
    # a finer tolerance than required: the discretisation error is ~0.02-0.08 %
    assert abs(mesh_ml / info["capacity_ml"] - 1) < 1.5e-3


def test_info_consistent(vessel):
    info = vessel.info
    json.dumps(info)
    H, zf = info["fill_plane_height_mm"], info["floor_height_mm"]
    assert info["inner_height_mm"] == pytest.approx(H - zf)
    it = vessel.inner_truth
    assert it.vertices[:, 2].min() == pytest.approx(zf, abs=1e-9)
    levels = info["levels"]
    assert [lv["fraction"] for lv in levels] == [0.25, 0.5, 0.75, 1.0]
    assert levels[-1]["ml"] == pytest.approx(info["capacity_ml"])
    assert levels[-1]["height_mm"] == pytest.approx(H)
    curve = np.asarray(info["filling_curve"])
    assert len(curve) >= 50
    assert curve[0, 0] == pytest.approx(zf) and curve[0, 1] == pytest.approx(0, abs=1e-12)
    assert curve[-1, 0] == pytest.approx(H) and curve[-1, 1] == pytest.approx(info["capacity_ml"])
    assert np.all(np.diff(curve[:, 1]) > 0)
    for lv in levels:
        assert lv["ml"] == pytest.approx(np.interp(lv["height_mm"], curve[:, 0], curve[:, 1]), rel=2e-2)
    assert info["has_handle"] == bool(vessel.spec.handles)
    assert info["has_foot"] == (vessel.spec.foot is not None)
    assert info["material_volume_cm3"] > 0


def test_handles_stay_out_of_cavity(vessel):
    hmask = vessel.labels == HANDLE
    assert hmask.any() == bool(vessel.spec.handles)
    if not hmask.any():
        return
    from scipy.spatial import cKDTree

    t = vessel.truth
    hv = t.vertices[np.unique(t.faces[hmask])]
    it = vessel.inner_truth
    # exact distances against the cavity faces near the handles only
    d_cent, _ = cKDTree(hv).query(it.triangles_center)
    near = d_cent < 12.0
    if near.any():
        sub = trimesh.Trimesh(it.vertices, it.faces[near], process=False)
        _, dist, _ = trimesh.proximity.closest_point(sub, hv)
        assert dist.min() >= 1.0
    else:
        assert d_cent.min() >= 1.0


def test_noise_keeps_capacity():
    for spec in V.CATALOGUE.values():
        if spec.noise_mm <= 0:
            continue
        noisy = V.build_vessel(spec)
        clean = V.build_vessel(dataclasses.replace(spec, noise_mm=0.0))
        a, b = _cavity_volume_mm3(noisy), _cavity_volume_mm3(clean)
        assert abs(a / b - 1) < 1e-3
        disp = np.linalg.norm(noisy.truth.vertices - clean.truth.vertices, axis=1)
        assert 0 < disp.max() < 3 * spec.noise_mm
        assert np.array_equal(noisy.truth.vertices[:, 2], clean.truth.vertices[:, 2])


# ------------------------------------------------------------- hand checks
def test_cylinder_capacity_by_hand():
    v = V.build_vessel("cylinder_cup")
    r, h = 36.0, 90.0
    assert v.info["capacity_ml"] == pytest.approx(math.pi * r * r * h / 1000, rel=1e-9)
    assert v.info["levels"][1]["ml"] == pytest.approx(math.pi * r * r * h / 2000, rel=1e-9)
    # material: outer cylinder r=40, h=94 minus cavity (exact up to the 192-gon)
    poly = 192 / (2 * math.pi) * math.sin(2 * math.pi / 192)
    material = poly * math.pi * (40.0**2 * 94.0 - r * r * h) / 1000
    assert v.info["material_volume_cm3"] == pytest.approx(material, rel=1e-9)


def test_bowl_capacity_by_hand():
    v = V.build_vessel("bowl")
    r = 55.0
    expected = (2 / 3 * math.pi * r**3 + math.pi * r * r * 12.0) / 1000
    assert v.info["capacity_ml"] == pytest.approx(expected, rel=1e-9)


def test_warp_area_factors():
    oval = V.build_vessel("oval_jar").info["warp"]
    assert oval["area_factor"] == pytest.approx(oval["a"] * oval["b"])
    lobed = V.build_vessel("lobed_vase").info["warp"]
    assert lobed["area_factor"] == pytest.approx(1 + lobed["c"] ** 2 / 2)


# ------------------------------------------------------------- determinism
@pytest.mark.parametrize("name", ["cylinder_cup", "mug_handle", "lobed_vase", "amphora_two_handles"])
def test_deterministic(name):
    a = V.build_vessel(name, cache=False)
    b = V.build_vessel(name, cache=False)
    c = V.build_vessel(name)
    for x in (b, c):
        assert np.array_equal(a.truth.vertices, x.truth.vertices)
        assert np.array_equal(a.truth.faces, x.truth.faces)
        assert np.array_equal(a.labels, x.labels)
        assert np.array_equal(a.shell.vertices, x.shell.vertices)
        assert a.info == x.info


def test_meshes_are_fresh_objects():
    a = V.build_vessel("cylinder_cup")
    a.truth.vertices[0] += 100.0
    b = V.build_vessel("cylinder_cup")
    assert not np.array_equal(a.truth.vertices[0], b.truth.vertices[0])


# ------------------------------------------------------------------- output
def test_write_vessel_roundtrip(tmp_path):
    v = V.build_vessel("mug_handle")
    paths = V.write_vessel(v, tmp_path / "mug")
    assert set(paths) == {"S", "I", "E", "truth", "inner_truth", "info"}
    for key, mesh in (("S", v.shell), ("I", v.inner), ("E", v.exterior), ("truth", v.truth)):
        back = trimesh.load(paths[key], process=False)
        assert len(back.faces) == len(mesh.faces)
        assert np.allclose(back.vertices, mesh.vertices)
    assert json.loads(paths["info"].read_text()) == v.info


def test_write_vessel_without_inner(tmp_path):
    v = V.build_vessel("tapered_tumbler")
    assert v.inner is None
    (tmp_path / "I.ply").write_bytes(b"stale")
    paths = V.write_vessel(v, tmp_path)
    assert "I" not in paths and not (tmp_path / "I.ply").exists()


def test_generate_script(tmp_path):
    argv = sys.argv
    sys.argv = ["generate.py", "--out", str(tmp_path), "--names", "cylinder_cup,bowl"]
    try:
        with pytest.raises(SystemExit) as exc:
            runpy.run_path(str(ROOT / "data" / "generate.py"), run_name="__main__")
    finally:
        sys.argv = argv
    assert exc.value.code in (0, None)
    for name in ("cylinder_cup", "bowl"):
        d = tmp_path / name
        assert {p.name for p in d.iterdir()} >= {"S.ply", "I.ply", "E.ply", "truth.ply", "inner_truth.ply", "truth.json"}
