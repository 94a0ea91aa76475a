"""Issue 31: one scan in. `split` turns one scanned mesh into S, I and E; `reconstruct --scan` goes on from there.

Round trips: a vessel whose S, I and E are known (every generated vessel of the catalogue, every closed
real scan cut open by ``prepare.cut_interior``) is glued into one mesh, roughened as scans are (base cut
off, holes punched, a stray fragment, faces wound the wrong way, shuffled face order), split, and each
face's label compared with the one it came with.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
import trimesh
from scipy.spatial import cKDTree

import vesselcgal
from vesselcgal import prepare, split as sp
from vesselcgal.cli import main
from vesselcgal.data import vessels
from vesselcgal.errors import BadInputError
from vesselcgal.io import load_mesh
from vesselcgal.topology import boundary_loops

CLOSED_SCANS = ["coffeemug_closed_scan", "room_essentials_mug_closed_scan", "yellow_bowl_closed_scan",
                "goblet_cad_closed"]
#: Handles of the closed real scans (looked at): the two mugs have one each.
SCAN_HANDLES = {"coffeemug_closed_scan": 1, "room_essentials_mug_closed_scan": 1, "yellow_bowl_closed_scan": 0,
                "goblet_cad_closed": 0}


def _glued(shell: trimesh.Trimesh, inner: trimesh.Trimesh | None, shell_codes: np.ndarray):
    """S and I as one mesh (as a scanner delivers them) and each face's true part."""
    meshes, codes = [shell], [shell_codes]
    if inner is not None:
        meshes.append(inner)
        codes.append(np.full(len(inner.faces), sp.INSIDE))
    return trimesh.util.concatenate(meshes), np.concatenate(codes)


def _recessed(v) -> bool:
    return v.spec.foot is not None and v.spec.foot.recessed


def _generated(name: str):
    v = vessels.build_vessel(name)
    labels = v.labels[~np.isin(v.labels, (vessels.INNER, vessels.FLOOR))]
    # A ring foot around a recess stays in E (the generator's E keeps it too): outside, not a solid part.
    foot = sp.OUTSIDE if _recessed(v) else sp.FOOT
    codes = np.select([labels == vessels.HANDLE, labels == vessels.FOOT], [sp.HANDLE, foot], sp.OUTSIDE)
    scan, truth = _glued(v.shell, v.inner, codes)
    return v, scan, truth


def roughened(scan: trimesh.Trimesh, truth: np.ndarray, seed: int = 0):
    """The scan as a scanner might deliver it: its base cut off (the lowest 1.5 % of its height), three
    holes punched in the outer wall, a stray fragment beside it, a tenth of its faces wound the wrong way
    and its faces shuffled. Returns the mesh and the true part of each of its faces."""
    rng = np.random.default_rng(seed)
    v = np.asarray(scan.vertices)
    f = np.asarray(scan.faces)
    centres = v[f].mean(axis=1)
    z0, height = v[:, 2].min(), np.ptp(v[:, 2])
    keep = centres[:, 2] > z0 + 0.015 * height
    outside = np.nonzero(keep & (truth == sp.OUTSIDE) & (centres[:, 2] > z0 + 0.2 * height)
                         & (centres[:, 2] < z0 + 0.8 * height))[0]
    for centre in centres[rng.choice(outside, 3, replace=False)]:
        keep &= np.linalg.norm(centres - centre, axis=1) > 0.02 * height
    f, truth = f[keep], truth[keep]
    flip = rng.random(len(f)) < 0.1
    f = np.where(flip[:, None], f[:, ::-1], f)
    stray = trimesh.creation.icosphere(subdivisions=1, radius=0.01 * height)
    stray.vertices += v.max(axis=0) + 0.05 * height
    mesh = trimesh.util.concatenate([trimesh.Trimesh(v, f, process=False), stray])
    truth = np.concatenate([truth, np.full(len(stray.faces), sp.DROPPED)])
    order = rng.permutation(len(mesh.faces))
    return trimesh.Trimesh(mesh.vertices, np.asarray(mesh.faces)[order], process=False), truth[order]


def _labels_right(result: sp.ScanSplit, scan: trimesh.Trimesh, truth: np.ndarray) -> tuple[float, float]:
    """Shares of the scan's faces whose S/I label (inside or not), and whose part, the split got right.
    Faces the split dropped count as wrong unless they were stray."""
    distance, index = cKDTree(result.scan.triangles_center).query(np.asarray(scan.triangles_center))
    found = distance < 1e-6
    got = np.where(found, result.parts[index], sp.DROPPED)
    inside_right = (got == sp.INSIDE) == (truth == sp.INSIDE)
    return float(inside_right.mean()), float((got == truth).mean())


CATALOGUE = vessels.catalogue_names()


#: A ring foot around a recess whose base the roughening cuts off leaves two bottom loops; filling each on its
#: own closes the recess into a pocket that the pass heights call inside (a known limit of the split, #32's note).
_RING_CUT = pytest.mark.xfail(strict=True, reason="split: a recessed ring foot cut open at its base")


@pytest.mark.parametrize("name,rough", [
    pytest.param(n, r, id=f"{n}-{'roughened' if r else 'glued'}",
                 marks=[_RING_CUT] if r and _recessed(vessels.build_vessel(n)) else [])
    for n in CATALOGUE for r in (False, True)])
def test_round_trip_of_every_generated_vessel(name, rough):
    """≥ 98 % of the faces' S/I labels right, every handle found, E's area within 5 % of the generator's."""
    v, scan, truth = _generated(name)
    if rough:
        scan, truth = roughened(scan, truth)
    result = sp.split_scan(scan)
    inside_right, part_right = _labels_right(result, scan, truth)
    assert inside_right >= 0.98, inside_right
    assert part_right >= 0.97, part_right
    assert result.decisions["handles"] == len(v.spec.handles), result.decisions["solid_parts"]
    assert result.decisions["foot"] == (v.spec.foot is not None), result.decisions["solid_parts"]
    assert abs(result.exterior.area / v.exterior.area - 1.0) <= 0.05, (result.exterior.area, v.exterior.area)
    # S is open at its mouth only (every hole and the cut-off base closed), at the rim.
    loops = boundary_loops(result.shell)
    assert len(loops) == 1
    mouth_z = np.asarray(result.shell.vertices)[loops[0]][:, 2]
    assert abs(mouth_z.max() - v.info["height_mm"]) <= 2.0, (mouth_z.max(), v.info["height_mm"])
    if rough:
        assert len(result.decisions["holes_filled"]) == 4, result.decisions["holes_filled"]  # the base and 3 holes
        assert len(result.decisions["pieces_dropped"]) == 1


@pytest.fixture(scope="module")
def cut_open(scans_dir):
    out = {}
    for name in CLOSED_SCANS:
        closed = load_mesh(scans_dir / f"{name}.ply", what=name)
        cut = prepare.cut_interior(closed)
        out[name] = (closed, cut) + _glued(cut.shell, cut.inner, np.full(len(cut.shell.faces), sp.OUTSIDE))
    return out


@pytest.mark.parametrize("rough", [False, True], ids=["glued", "roughened"])
@pytest.mark.parametrize("name", CLOSED_SCANS)
def test_round_trip_of_every_closed_scan_cut_open(name, rough, cut_open):
    """A real scan cut open (S and its inner band I glued): ≥ 98 % of the S/I labels right, its handle found."""
    _, _, scan, truth = cut_open[name]
    if rough:
        scan, truth = roughened(scan, truth, seed=1)
    result = sp.split_scan(scan)
    inside_right, _ = _labels_right(result, scan, truth)
    assert inside_right >= 0.98, inside_right
    assert result.decisions["handles"] == SCAN_HANDLES[name], result.decisions["solid_parts"]
    if name.startswith("yellow_bowl") and not rough:  # its ring foot is found, and kept in E: the recess's
        # ceiling would be apart from E without it (cut off its base, the recess is cut off from the outside:
        # dropped, and the section no longer jumps)
        assert result.decisions["foot"] and result.decisions["foot_in_E"]


@pytest.mark.parametrize("name", CLOSED_SCANS)
def test_a_complete_scan_is_recognised(name, cut_open):
    """A closed scan whose inside reaches the floor: split says so, and its inside is the whole cavity."""
    closed, cut, _, _ = cut_open[name]
    result = sp.split_scan(closed)
    assert result.complete
    assert "complete" in " ".join(result.decisions["notes"])
    # Its inside is the cavity's surface: the liquid's faces that cut_interior found, within a few faces.
    assert abs(result.inner.area / cut.cavity_surface.area - 1.0) < 0.03, (result.inner.area, cut.cavity_surface.area)


def test_handle_faces_are_the_handle():
    """The faces labelled handle on the generated mug lie on its handle: 95 % of the generator's handle area
    is found and 95 % of what is found is the generator's."""
    v, scan, truth = _generated("mug_handle")
    result = sp.split_scan(scan)
    _, index = cKDTree(result.scan.triangles_center).query(np.asarray(scan.triangles_center))
    got = result.parts[index] == sp.HANDLE
    want = truth == sp.HANDLE
    area = np.asarray(scan.area_faces)
    assert area[got & want].sum() >= 0.95 * area[want].sum()
    assert area[got & want].sum() >= 0.95 * area[got].sum()


# --------------------------------------------------------------------------- the real open scans
OPEN_SCANS = ["seaVase_open_scan", "blackVase_open_scan", "plasticVase_open_scan"]


@pytest.mark.parametrize("name", OPEN_SCANS)
def test_open_scan_splits_at_its_rim_and_keeps_its_outside(name, scans_dir):
    """The mouth at the rim (plasticVase's scan runs over it and down the inside: no boundary loop is the
    mouth there), the whole outer surface kept, I below the mouth."""
    scan = load_mesh(scans_dir / f"{name}.ply", what=name)
    result = sp.split_scan(scan)
    pieces = trimesh.graph.connected_component_labels(scan.face_adjacency, node_count=len(scan.faces))
    biggest = np.argmax(np.bincount(pieces, weights=scan.area_faces))
    vessel = scan.vertices[np.unique(scan.faces[pieces == biggest])]
    lo, hi = vessel.min(axis=0), vessel.max(axis=0)
    height = hi[2] - lo[2]
    assert np.allclose(result.shell.bounds, [lo, hi], atol=0.005 * height), (result.shell.bounds, lo, hi)
    loops = boundary_loops(result.shell)
    assert len(loops) == 1
    mouth = np.asarray(result.shell.vertices)[loops[0]]
    assert hi[2] - mouth[:, 2].max() <= 0.05 * height
    assert result.inner is not None and result.inner.bounds[1, 2] <= mouth[:, 2].max() + 1e-9
    assert result.inner.bounds[0, 2] < mouth[:, 2].min() - 0.1 * height
    assert not result.complete
    if name.startswith("seaVase"):  # a jug: one handle
        assert result.decisions["handles"] == 1
    else:
        assert result.decisions["handles"] == 0


def _envelope_below(shell: trimesh.Trimesh, height_mm: float) -> float:
    """cm³ inside S (its mouth capped by a fan) below a height: an independent bound on what it holds."""
    from vesselcgal.topology import capped

    from vesselcgal.volume import to_manifold

    hull = capped(shell, boundary_loops(shell), "fan")[0]
    below = to_manifold(hull, what="the capped shell").trim_by_plane((0.0, 0.0, -1.0), -float(height_mm))
    return float(below.volume()) / 1000.0


@pytest.mark.slow
@pytest.mark.parametrize("name", OPEN_SCANS)
def test_open_scan_reconstructs_from_the_scan_alone(name, scans_dir):
    """reconstruct(scan=...) of a real open scan, at the material of a 4 mm wall: a valid vessel whose
    capacity lies between the envelope below the fill plane less the material and the envelope itself."""
    path = scans_dir / f"{name}.ply"
    result, _ = sp.split_file(path)
    engine_target = _four_mm_target(result)
    res = vesselcgal.reconstruct(scan=path, target_volume_cm3=engine_target, resolution=150)
    rep = res.report
    assert rep["converged"] and rep["valid"], rep["checks"]
    assert rep["split"]["faces_per_part"] == result.decisions["faces_per_part"]
    envelope = _envelope_below(result.shell, rep["fill_plane_height_mm"])
    assert envelope - engine_target <= rep["capacity_ml"] <= envelope, (rep["capacity_ml"], envelope, engine_target)


def _four_mm_target(result: sp.ScanSplit) -> float:
    from vesselcgal.engines import make_engine
    from vesselcgal.pipeline import load_inputs

    inputs, _ = load_inputs(result.shell, result.inner, result.exterior)
    return make_engine("cgal", inputs, 150).build(4.0).volume_mm3 / 1000.0


@pytest.mark.slow
@pytest.mark.parametrize("name", ["mug_handle", "goblet_stem", "amphora_two_handles"])
def test_reconstruct_from_the_scan_matches_the_s_i_e_route(name):
    """The capacity from --scan (split, then reconstruct) is that of the generator's S, I and E within 0.5 %."""
    v, scan, _ = _generated(name)
    target = v.info["material_volume_cm3"]
    by_parts = vesselcgal.reconstruct(v.shell, v.inner, v.exterior, target_volume_cm3=target, resolution=150)
    by_scan = vesselcgal.reconstruct(scan=scan, target_volume_cm3=target, resolution=150)
    assert by_scan.report["valid"] and by_scan.report["converged"]
    a, b = by_scan.report["capacity_ml"], by_parts.report["capacity_ml"]
    assert abs(a / b - 1.0) <= 0.005, (a, b)


@pytest.mark.slow
@pytest.mark.parametrize("wall", [None, 4.0], ids=["scan-material", "wall-4mm"])
def test_reconstruct_from_a_cut_open_scan_matches_the_s_i_route(cut_open, wall):
    """A real mug cut open, glued and reconstructed with --scan: the capacity of the S/I route within 0.5 %,
    at the scan's own material and at a 4 mm wall's (the mug's shallow foot ring around a recess stays in
    E: taken out, the floor was computed from the fill at the ring's top and the cavity leaked, 0.06 ml)."""
    closed, cut, scan, _ = cut_open["coffeemug_closed_scan"]
    if wall is None:
        target = 179.8
    else:
        from vesselcgal.engines import make_engine
        from vesselcgal.pipeline import load_inputs

        target = make_engine("cgal", load_inputs(cut.shell, cut.inner, None)[0], 150).build(wall).volume_mm3 / 1e3
    by_parts = vesselcgal.reconstruct(cut.shell, cut.inner, target_volume_cm3=target, resolution=150)
    by_scan = vesselcgal.reconstruct(scan=scan, target_volume_cm3=target, resolution=150)
    assert by_scan.report["valid"]
    a, b = by_scan.report["capacity_ml"], by_parts.report["capacity_ml"]
    assert abs(a / b - 1.0) <= 0.005, (a, b)


# --------------------------------------------------------------------------- the command line
def test_split_command_writes_every_file(tmp_path, capsys):
    v, scan, _ = _generated("mug_handle")
    path = tmp_path / "mug.stl"
    scan.export(path)
    out = tmp_path / "split"
    assert main(["split", str(path), "--out", str(out)]) == 0
    names = sorted(p.name for p in out.iterdir())
    assert names == ["E.stl", "I.stl", "S.stl", "labelled.ply", "preview.png", "split.json"]
    decisions = json.loads((out / "split.json").read_text())
    assert decisions["handles"] == 1 and decisions["faces_per_part"]["handle"] > 0
    assert set(decisions["seconds"]) >= {"inside and outside", "holes", "solid parts"}
    assert decisions["mouths"] and decisions["mouths"][0]["z_max_mm"] == pytest.approx(v.info["height_mm"], abs=1.0)
    # Again without --force: refused before any work, nothing changed.
    before = (out / "split.json").read_bytes()
    assert main(["split", str(path), "--out", str(out)]) == 2
    assert (out / "split.json").read_bytes() == before
    # Byte-identical on a second run.
    assert main(["split", str(path), "--out", str(tmp_path / "again")]) == 0
    for name in names:
        assert (tmp_path / "again" / name).read_bytes() == (out / name).read_bytes() or name == "split.json", name


def test_labelled_scan_round_trips_and_hand_corrections_are_taken(tmp_path):
    """labelled.ply read back gives the same parts; a face relabelled by hand (here: the handle called
    outside) is taken as given by split and by reconstruct --scan; colours alone are read too."""
    _, scan, _ = _generated("mug_handle")
    result = sp.split_scan(scan)
    path = tmp_path / "labelled.ply"
    path.write_bytes(sp.labelled_ply_bytes(result.scan, result.parts, "mm"))
    mesh, parts = sp.read_labelled(path)
    assert np.array_equal(parts, result.parts) and len(mesh.faces) == len(result.scan.faces)
    again, _ = sp.split_file(path)
    assert again.decisions["from_labels"] and again.exterior.area == pytest.approx(result.exterior.area, rel=1e-9)
    corrected = np.where(result.parts == sp.HANDLE, sp.OUTSIDE, result.parts)
    path.write_bytes(sp.labelled_ply_bytes(result.scan, corrected, "mm"))
    fixed, _ = sp.split_file(path)
    assert fixed.exterior.area == pytest.approx(fixed.shell.area, rel=1e-9)  # E is S: no handle
    # An editor that keeps only the face colours.
    coloured = trimesh.Trimesh(result.scan.vertices, result.scan.faces, process=False)
    coloured.visual.face_colors = sp.PART_COLOURS[result.parts]
    coloured.export(tmp_path / "colours.ply")
    _, from_colours = sp.read_labelled(tmp_path / "colours.ply")
    assert np.array_equal(from_colours, result.parts)


def test_reconstruct_scan_on_the_command_line(tmp_path):
    _, scan, _ = _generated("cylinder_cup")
    path = tmp_path / "cup.ply"
    scan.export(path)
    out = tmp_path / "v.ply"
    assert main(["reconstruct", "--scan", str(path), "--target-volume", "250", "--resolution", "80", "--out",
                 str(out), "--quiet"]) in (0, 3)
    report = json.loads((tmp_path / "v.ply.json").read_text())
    assert report["split"]["faces_per_part"]["inside"] > 0
    assert main(["reconstruct", "--scan", str(path), "--shell", str(path), "--target-volume", "250",
                 "--out", str(tmp_path / "w.ply")]) == 2
    assert main(["reconstruct", "--target-volume", "250", "--out", str(tmp_path / "w.ply")]) == 2
    assert not (tmp_path / "w.ply").exists()


def test_overrides(tmp_path):
    """--keep-solid-parts: E is S; --solid-below: a foot where the user says; --mouth: I below that height."""
    v, scan, _ = _generated("goblet_stem")
    kept = sp.split_scan(scan, keep_solid_parts=True)
    assert kept.exterior.area == pytest.approx(kept.shell.area, rel=1e-9)
    below = sp.split_scan(scan, solid_below_mm=20.0)
    foot_z = np.asarray(below.scan.triangles_center)[below.parts == sp.FOOT][:, 2]
    assert len(foot_z) and foot_z.max() < 21.0
    lowered = sp.split_scan(scan, mouth_mm=v.info["height_mm"] - 5.0)
    assert lowered.inner.bounds[1, 2] < v.info["height_mm"] - 4.0
    path = tmp_path / "g.ply"
    scan.export(path)
    assert main(["split", str(path), "--out", str(tmp_path / "o"), "--keep-solid-parts", "--solid-below", "3"]) == 2


def _sphere_scan():
    return trimesh.creation.icosphere(subdivisions=3, radius=40.0)


def test_bad_scans_are_clear_errors(tmp_path, capsys):
    """No vessel (closed, no cavity), several vessels, too sparse, a missing file: exit 2, one line, no files."""
    _, scan, _ = _generated("cylinder_cup")
    twin = scan.copy()
    twin.vertices += [200.0, 0.0, 0.0]
    upside_down = scan.copy()
    upside_down.vertices = np.asarray(upside_down.vertices) * [1.0, 1.0, -1.0]
    upside_down.faces = np.asarray(upside_down.faces)[:, ::-1]
    sheet = trimesh.creation.box(extents=(100, 100, 1))
    sheet = sheet.submesh([np.nonzero(sheet.face_normals[:, 2] > 0.5)[0]], append=True)
    for _ in range(4):
        sheet = sheet.subdivide()
    cases = {
        "ball.ply": (_sphere_scan(), "no vessel"),
        "sheet.ply": (sheet, "no vessel"),
        "upside_down.ply": (upside_down, "--up"),
        "two.ply": (trimesh.util.concatenate([scan, twin]), "several vessels"),
        "sparse.ply": (trimesh.creation.box(extents=(10, 10, 10)), "too few"),
    }
    for name, (mesh, words) in cases.items():
        path = tmp_path / name
        mesh.export(path)
        with pytest.raises(BadInputError, match=words):
            sp.split_scan(load_mesh(path, what="scan"))
        capsys.readouterr()
        assert main(["split", str(path), "--out", str(tmp_path / f"out_{name}")]) == 2
        err = capsys.readouterr().err
        assert words in err and "Traceback" not in err
        assert not (tmp_path / f"out_{name}").exists() or not any((tmp_path / f"out_{name}").iterdir())
    assert main(["split", str(tmp_path / "nope.ply"), "--out", str(tmp_path / "x")]) == 2
    assert "file not found" in capsys.readouterr().err


@pytest.mark.slow
def test_batch_manifest_takes_a_scan_column(tmp_path):
    """A manifest row with ``scan`` (and no shell) is split and reconstructed; the report says how; a row
    with both a scan and a shell is refused before anything runs."""
    import csv

    from vesselcgal.batch import load_manifest, run_batch

    v, scan, _ = _generated("cylinder_cup")
    scan.export(tmp_path / "cup_scan.ply")
    manifest = tmp_path / "m.csv"
    with open(manifest, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["id", "scan", "target_volume"])
        w.writerow(["cup", "cup_scan.ply", f"{v.info['material_volume_cm3']:.4f}"])
    items = load_manifest(manifest)
    assert items[0].scan == (tmp_path / "cup_scan.ply").resolve() and items[0].shell is None
    summary = run_batch(items, tmp_path / "out", workers=1, progress=False, engine="voxel", resolution=48,
                        epsilon=1e-3)
    assert summary.rows[0]["status"] == "ok", summary.rows
    report = json.loads((tmp_path / "out" / "cup" / "report.json").read_text())
    assert report["split"]["faces_per_part"]["inside"] > 0 and report["inputs"]["scan"].endswith("cup_scan.ply")
    with open(manifest, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["id", "shell", "scan", "target_volume"])
        w.writerow(["cup", "cup_scan.ply", "cup_scan.ply", "100"])
    with pytest.raises(BadInputError, match="not both"):
        load_manifest(manifest)


def test_a_scan_in_its_own_frame(tmp_path):
    """A scan whose up axis is -y, in centimetres: split with --up -y --units cm finds the same parts as the
    upright one in millimetres, and writes S, I and E in the scan's own frame (its coordinates, its units)."""
    _, scan, _ = _generated("mug_handle")
    upright = sp.split_scan(scan)
    lying = scan.copy()
    # +z up becomes -y up: (x, y, z) -> (x, -z, y), in cm.
    v = np.asarray(lying.vertices)
    lying.vertices = np.stack([v[:, 0], -v[:, 2], v[:, 1]], axis=1) / 10.0
    path = tmp_path / "lying.ply"
    lying.export(path)
    assert main(["split", str(path), "--out", str(tmp_path / "o"), "--quiet"]) == 2  # upright it faces sideways
    assert main(["split", str(path), "--out", str(tmp_path / "o"), "--up=-y", "--units", "cm", "--quiet"]) == 0
    decisions = json.loads((tmp_path / "o" / "split.json").read_text())
    assert decisions["faces_per_part"] == upright.decisions["faces_per_part"]
    shell = trimesh.load(tmp_path / "o" / "S.ply", process=False)
    expected = np.asarray(upright.shell.vertices)
    expected = np.stack([expected[:, 0], -expected[:, 2], expected[:, 1]], axis=1) / 10.0
    assert np.allclose(np.sort(shell.vertices, axis=0), np.sort(expected, axis=0), atol=1e-9)
