"""Local repairs of scanned inputs: inner patches cut into extrudable sheets, self-crossing shells mended."""

import numpy as np
import pytest
import trimesh

from vesselcgal._native_loader import load_native
from vesselcgal.checks import crossing_faces, edge_use_counts
from vesselcgal.errors import BadInputError, NativeError, NativeInputError, VesselError
from vesselcgal.prepare import cut_interior
from vesselcgal.repair import clean_inner_patches, repair_self_intersections, split_nonmanifold
from vesselcgal.topology import boundary_loops
from shapes import jittered

native = load_native()


def _bowtie() -> trimesh.Trimesh:
    """Two triangles fans touching at one vertex (0): a pinched vertex."""
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [-1, 0, 0], [-1, -1, 0]], dtype=float)
    f = np.array([[0, 1, 2], [0, 3, 4]])
    return trimesh.Trimesh(v, f, process=False)


def _extrudes_closed(mesh: trimesh.Trimesh) -> bool:
    offsets = np.tile([0.0, 0.0, 0.5], (len(mesh.vertices), 1))
    sv, sf = native.extrude(mesh.vertices, mesh.faces, offsets)
    native.InsideTest(sv, sf)  # refuses a solid that is not a closed 2-manifold
    return bool(np.all(edge_use_counts(sf) == 2))


def test_pinched_vertex_gets_one_copy_per_fan():
    out, cut, split = split_nonmanifold(_bowtie())
    assert (cut, split) == (0, 1)
    assert len(out.vertices) == 6 and len(out.faces) == 2
    assert np.array_equal(out.triangles, _bowtie().triangles)  # positions unchanged
    assert _extrudes_closed(out)
    with pytest.raises(NativeInputError, match="non-manifold"):
        _extrudes_closed(_bowtie())


def test_edge_in_three_faces_is_cut_and_clean_mesh_is_left_alone():
    v = np.array([[0, 0, 0], [1, 0, 0], [0.5, 1, 0], [0.5, -1, 0], [0.5, 0, 1]], dtype=float)
    f = np.array([[0, 1, 2], [1, 0, 3], [1, 0, 4]])  # edge 0-1 in three faces
    out, cut, split = split_nonmanifold(trimesh.Trimesh(v, f, process=False))
    assert cut == 1
    assert np.all(edge_use_counts(out.faces) <= 2)
    sphere = trimesh.creation.icosphere(2)
    same, cut, split = split_nonmanifold(sphere)
    assert (cut, split) == (0, 0) and same is sphere


def test_ragged_inner_band_of_a_real_scan_is_cleaned_and_reported(scans_dir):
    """Regression: room_essentials mug cut at 5 mm has a band with pinched vertices whose extrusion
    was not a closed solid ('triangle 485 makes the mesh non-manifold')."""
    mesh = trimesh.load(scans_dir / "room_essentials_mug_closed_scan.ply", process=False)
    mesh.merge_vertices()
    inner = cut_interior(mesh, band_mm=5.0).inner
    notes: list[str] = []
    cleaned = clean_inner_patches(inner, notes)
    assert notes and "pinched" in notes[0]
    assert np.isclose(cleaned.area, inner.area)
    assert _extrudes_closed(cleaned)


def test_self_crossing_scan_is_repaired_locally(scans_dir):
    """coffeemug's scan has three crossing triangles; they would pass into the output."""
    mesh = trimesh.load(scans_dir / "coffeemug_closed_scan.ply", process=False)
    mesh.merge_vertices()
    shell = cut_interior(mesh, band_mm=10.0).shell
    assert len(native.self_intersections(shell.vertices, shell.faces, 0)) > 0
    fix = repair_self_intersections(shell, what="shell S")
    assert fix is not None and fix.intersecting_faces == 3
    out = fix.mesh
    assert len(native.self_intersections(out.vertices, out.faces, 0)) == 0
    assert len(boundary_loops(out)) == len(boundary_loops(shell)) and out.is_winding_consistent
    # Every vertex outside the repaired region is exactly where it was.
    kept = set(map(tuple, out.vertices))
    moved = sum(tuple(p) not in kept for p in shell.vertices)
    assert moved <= fix.removed_faces
    assert len(out.vertices) >= len(shell.vertices) - moved
    assert 0 < fix.max_displacement_mm < 0.5
    assert repair_self_intersections(out, what="shell S") is None


def _vessel_parts(scans_dir, source: str):
    """(S, I, E) and V_t of a real scan cut 10 mm below its rim (its S crosses itself) or a generated vessel."""
    from vesselcgal.data import build_vessel

    if source.endswith(".ply"):
        mesh = trimesh.load(scans_dir / source, process=False)
        mesh.merge_vertices()
        split = cut_interior(mesh, band_mm=10.0)
        return (split.shell, split.inner, None), mesh.volume / 1000.0
    v = build_vessel(source)
    return (v.shell, v.inner, v.exterior), v.info["material_volume_cm3"]


@pytest.mark.parametrize("source", ["coffeemug_closed_scan.ply", "mug_handle"])
def test_shell_tested_alongside_the_load_gives_the_plain_load(scans_dir, source, monkeypatch):
    """load_inputs tests S on a second thread while I and E load: the same S, E and cleaning as
    with the test run first, for a crossing S (the coffee mug's scan, repaired) and a clean one."""
    from concurrent.futures import Future

    import vesselcgal.pipeline as pipeline_module
    import vesselcgal.surface as surface_module
    from vesselcgal.pipeline import load_inputs

    parts, _ = _vessel_parts(scans_dir, source)
    threaded, cleaning = load_inputs(*parts)

    def at_once(call, *args):
        done: Future = Future()
        done.set_result(call(*args))
        return done

    monkeypatch.setattr(surface_module, "in_background", at_once)
    monkeypatch.setattr(pipeline_module, "in_background", at_once)  # read_inputs starts S's test with it
    plain, plain_cleaning = load_inputs(*parts)
    assert np.array_equal(threaded.shell.vertices, plain.shell.vertices)
    assert np.array_equal(threaded.shell.faces, plain.shell.faces)
    assert np.array_equal(threaded.exterior.faces, plain.exterior.faces)
    assert cleaning == plain_cleaning
    assert any("crossed itself" in c for c in cleaning) == source.endswith(".ply")


@pytest.mark.parametrize("source", ["coffeemug_closed_scan.ply", "mug_handle"])
def test_checks_going_on_while_the_shell_is_tested_give_the_inputs_in_order(scans_dir, source, monkeypatch):
    """check_inputs caps, proxies and orients as if S were free of crossings while its test runs: for a
    crossing S (the coffee mug's scan) that work is done again on the repaired S, and either way the
    inputs, the caps and the cleaning are those of doing it in order."""
    import vesselcgal.pipeline as pipeline
    from vesselcgal.inputs import capped_surfaces, orient_inner

    parts, target = _vessel_parts(scans_dir, source)
    finishes = []
    original = pipeline.ReadInputs.finish

    def counted(self, crossing, **kwargs):
        finishes.append(None if crossing is None else len(crossing))
        return original(self, crossing, **kwargs)

    monkeypatch.setattr(pipeline.ReadInputs, "finish", counted)
    checked = pipeline.check_inputs(*parts, target_volume_cm3=0.5 * target, resolution=120)
    crossing = source.endswith(".ply")
    assert finishes == ([0, 3] if crossing else [0])
    monkeypatch.setattr(pipeline.ReadInputs, "finish", original)
    inputs, cleaning = pipeline.load_inputs(*parts, orient=False)
    hull = capped_surfaces(inputs, "cgal")
    from vesselcgal.grid import Grid
    from vesselcgal.stages.mouth import PAD_CELLS

    inputs, flips = orient_inner(inputs, hull, Grid.around(*inputs.shell.bounds, 120, PAD_CELLS).spacing)
    for name in ("shell", "inner", "exterior"):
        a, b = getattr(checked.inputs, name), getattr(inputs, name)
        assert np.array_equal(a.vertices, b.vertices) and np.array_equal(a.faces, b.faces), name
    assert np.array_equal(checked.hull.shell_hull.faces, hull.shell_hull.faces)
    assert checked.cleaning == cleaning + flips
    assert any("crossed itself" in c for c in checked.cleaning) == crossing


def test_the_crossing_test_raises_its_flag_at_a_first_crossing():
    """The flag a caller on another thread reads: 1 for a crossing mesh, 0 for a clean one."""
    clean = trimesh.creation.icosphere(3)
    flag = np.zeros(1, dtype=np.uint8)
    assert len(native.self_intersections(clean.vertices, clean.faces, 0, 2, None, flag)) == 0 and flag[0] == 0
    crossing = trimesh.util.concatenate([clean, clean.copy().apply_translation([0.5, 0, 0])])
    assert len(native.self_intersections(crossing.vertices, crossing.faces, 0, 2, None, flag)) > 0 and flag[0] == 1


def test_a_shell_cgal_cannot_test_is_named_when_tested_alongside(monkeypatch):
    """CGAL refuses to test S on the second thread (as for a mesh it cannot build): the repair
    tests it again and the error names S."""
    import vesselcgal.repair as repair_module
    from vesselcgal.data import build_vessel
    from vesselcgal.errors import BadInputError
    from vesselcgal.pipeline import load_inputs

    def refuses(*args, **kwargs):
        raise ValueError("an edge is used twice in one direction")

    monkeypatch.setattr("vesselcgal.checks.crossing_faces", refuses)
    monkeypatch.setattr("vesselcgal.pipeline.crossing_faces", refuses)  # S's test, on the second thread
    monkeypatch.setattr(repair_module, "crossing_faces", refuses)
    v = build_vessel("mug_handle")
    with pytest.raises(BadInputError, match="shell S: an edge is used twice"):
        load_inputs(v.shell, v.inner, v.exterior)


def test_native_failures_are_vessel_errors():
    with pytest.raises(NativeInputError, match="out of range") as info:
        native.self_intersections(np.zeros((3, 3)), np.array([[0, 1, 5]]), 0)
    assert isinstance(info.value, VesselError) and isinstance(info.value, ValueError)
    with pytest.raises(NativeError, match="no triangulation"):
        native.triangulate_loop(np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0]], dtype=float))


def test_local_repair_of_a_noisy_dense_shell_measures_as_the_whole_mesh_would():
    """The repair reads only the faces around its holes; the result is checked here on the whole mesh."""
    from vesselcgal.data import build_vessel
    from vesselcgal.surface import exact_distance

    shell = build_vessel("mug_handle").shell.subdivide()
    noisy = jittered(shell, 0.06)
    fix = repair_self_intersections(noisy, what="shell S")
    assert fix is not None and fix.intersecting_faces > 0
    out = fix.mesh
    assert len(native.self_intersections(out.vertices, out.faces, 0)) == 0
    assert len(boundary_loops(out)) == len(boundary_loops(noisy)) and out.is_winding_consistent
    assert np.all(edge_use_counts(out.faces) <= 2)
    assert len(out.faces) == len(noisy.faces) - fix.removed_faces + fix.filled_faces
    # The displacement, from the faces near each hole, is the exact distance to the whole repaired surface.
    kept = {tuple(p) for p in out.vertices}
    removed = np.array([p for p in noisy.vertices if tuple(p) not in kept])
    assert len(removed) > 0
    assert fix.max_displacement_mm == exact_distance(out.vertices, out.faces, removed).max()


def _folded_at_the_handle():
    """mug_handle with S folded where the handle meets the wall: a vertex on E's cut outline moved past a
    handle vertex, so S crosses itself between wall and handle faces while E (no handle) does not."""
    from scipy.spatial import cKDTree

    from vesselcgal.checks import crossing_faces
    from vesselcgal.data import build_vessel
    from vesselcgal.topology import boundary_loops

    v = build_vessel("mug_handle")
    sv0, ev0 = np.asarray(v.shell.vertices), np.asarray(v.exterior.vertices)
    d, e_of_s = cKDTree(ev0).query(sv0)
    on_e = d == 0
    loops = boundary_loops(v.exterior)
    mouth = int(np.argmax([ev0[loop][:, 2].mean() for loop in loops]))
    cut = np.concatenate([loop for i, loop in enumerate(loops) if i != mouth])
    for vertex in np.flatnonzero(on_e & np.isin(e_of_s, cut))[::7]:
        for handle_vertex in (u for u in v.shell.vertex_neighbors[vertex] if not on_e[u]):
            sv, ev = sv0.copy(), ev0.copy()
            sv[vertex] = ev[e_of_s[vertex]] = sv0[vertex] + 2.5 * (sv0[handle_vertex] - sv0[vertex])
            if len(crossing_faces(sv, np.asarray(v.shell.faces))) and not len(crossing_faces(ev, np.asarray(v.exterior.faces))):
                return v, trimesh.Trimesh(sv, v.shell.faces, process=False), trimesh.Trimesh(ev, v.exterior.faces,
                                                                                              process=False)
    pytest.fail("no fold between wall and handle found")


def test_exterior_takes_the_shells_repair():
    """E is S without solid parts: where S's repair removes faces E shares (here a crossing between the
    wall and the handle, which E alone does not have), E takes the same repair and stays on S (it was
    'exterior E does not lie on shell S ... 4.73 mm'); the capacity is the unfolded mug's within 0.1 %."""
    import vesselcgal

    v, shell, exterior = _folded_at_the_handle()
    target = v.info["material_volume_cm3"]
    res = vesselcgal.reconstruct(shell, v.inner, exterior, target_volume_cm3=target, resolution=64)
    plain = vesselcgal.reconstruct(v.shell, v.inner, v.exterior, target_volume_cm3=target, resolution=64)
    assert res.report["valid"] and res.report["converged"], res.report["checks"]
    assert any(c.startswith("shell S: crossed itself") for c in res.report["cleaning"])
    assert any(c.startswith("exterior E: took shell S's repair") for c in res.report["cleaning"])
    assert res.report["capacity_ml"] == pytest.approx(plain.report["capacity_ml"], rel=1e-3)


def test_carried_repair_keeps_e_on_s_and_its_own_faces():
    """The carried E: every triangle one of the repaired S's, and no face of S's solid parts added."""
    from vesselcgal._native_loader import load_native
    from vesselcgal.repair import carried_repair

    v, shell, exterior = _folded_at_the_handle()
    fix = repair_self_intersections(shell, what="shell S")
    carried = carried_repair(fix, shell, exterior)
    on_s = load_native().triangles_also_in(np.asarray(carried.vertices, float), np.asarray(carried.faces, np.int64),
                                           np.asarray(fix.mesh.vertices, float), np.asarray(fix.mesh.faces, np.int64))
    assert on_s.all()
    assert len(carried.faces) < len(exterior.faces)  # the region E shared went, its fill (handle side) did not come
    assert len(crossing_faces(np.asarray(carried.vertices), np.asarray(carried.faces))) == 0


@pytest.mark.slow
def test_noisy_dense_mug_with_its_exterior():
    """The issue's case: mug_handle split once (119 k faces) with ±0.05 mm of scanner-like noise, E given.
    S crosses itself at 4 faces; E took S's repair (it was 'a vertex of E is 0.328 mm from S's vertices')
    and the capacity is the noise-free one's within 0.5 %."""
    import vesselcgal
    from vesselcgal.data import build_vessel, scan_noise

    v = build_vessel("mug_handle")
    shell, inner, exterior = (scan_noise(m.subdivide(), 0.05) for m in (v.shell, v.inner, v.exterior))
    res = vesselcgal.reconstruct(shell, inner, exterior, target_volume_cm3=v.info["material_volume_cm3"],
                                 resolution=150)
    assert res.report["valid"] and res.report["converged"]
    assert any(c.startswith("exterior E: took shell S's repair") for c in res.report["cleaning"])
    assert res.report["capacity_ml"] == pytest.approx(v.info["capacity_ml"], rel=5e-3)


@pytest.mark.slow
def test_a_rough_dense_shell_is_repaired_part_by_part():
    """mug_handle split twice (475 k faces) with ±0.05 mm of noise crosses itself at 220 faces in many
    places; one ring count for all of them failed at every count ('the removed region pinches the
    surface'). Each part now grows on its own: no crossing is left, every output vertex is an input
    vertex or one a smoothed region moved, each region is reported (its faces add up to those taken
    out, its displacement bounds its moved vertices') and the parts cover a small share of the surface."""
    from vesselcgal.data import build_vessel, scan_noise

    shell = scan_noise(build_vessel("mug_handle").shell.subdivide().subdivide(), 0.05)
    fix = repair_self_intersections(shell, what="shell S")
    assert fix is not None and fix.intersecting_faces > 100
    out = fix.mesh
    assert len(crossing_faces(np.asarray(out.vertices), np.asarray(out.faces))) == 0
    inputs = {tuple(p) for p in np.asarray(shell.vertices)}
    moved = {tuple(p) for p in fix.moved_vertices}
    assert all(tuple(p) in inputs or tuple(p) in moved for p in np.asarray(out.vertices))
    # A moved vertex replaced one inside a removed region, and stays within its region's displacement.
    in_region = np.unique(np.asarray(shell.faces)[fix.region])
    assert np.all(np.isin(fix.moved_from, in_region))
    step = np.linalg.norm(fix.moved_vertices - np.asarray(shell.vertices)[fix.moved_from], axis=1)
    assert fix.regions and sum(r.faces for r in fix.regions) == fix.removed_faces
    assert fix.max_displacement_mm == max(r.max_displacement_mm for r in fix.regions)
    assert step.max() < 10 * fix.max_displacement_mm
    assert fix.removed_faces < 0.01 * len(shell.faces) and fix.max_displacement_mm < 1.0
    assert len(boundary_loops(out)) == len(boundary_loops(shell))


@pytest.mark.slow
def test_retried_patches_tested_against_their_surroundings_give_the_test_of_every_patch(monkeypatch):
    """After a part's patch is retried only the pairs with changed patches are tested, near them: the same
    repair, bit for bit, as testing every patch against every kept face near any, each time."""
    import vesselcgal.repair as repair_mod
    from vesselcgal.data import build_vessel, scan_noise

    shell = scan_noise(build_vessel("mug_handle").shell.subdivide().subdivide(), 0.05)
    marked_tests = []
    real = repair_mod._crossing_fills

    def spy(vertices, faces, kept, fills, cells, marked=None):
        marked_tests.append(marked is not None and not marked.all())
        return real(vertices, faces, kept, fills, cells, marked)

    monkeypatch.setattr(repair_mod, "_crossing_fills", spy)
    fix = repair_self_intersections(shell, what="shell S")
    assert sum(marked_tests) >= 2  # retries tested their parts alone
    monkeypatch.setattr(repair_mod, "_crossing_fills", lambda *a: real(*a[:5]))
    every = repair_self_intersections(shell, what="shell S")
    np.testing.assert_array_equal(fix.mesh.vertices, every.mesh.vertices)
    np.testing.assert_array_equal(fix.mesh.faces, every.mesh.faces)
    assert fix.regions == every.regions


def test_a_shell_folded_all_over_is_refused_with_its_share():
    """Crossings over a large share of the surface are no local repair: exit 2 naming the share."""
    from vesselcgal.data import scan_noise

    sphere = trimesh.creation.icosphere(subdivisions=3, radius=10.0)
    sphere.update_faces(sphere.triangles_center[:, 2] < 7.0)  # open at the top: a shell
    rough = scan_noise(sphere, 1.5)  # noise of about the edge length
    with pytest.raises(BadInputError, match=r"% of its area"):
        repair_self_intersections(rough, what="shell S")


@pytest.mark.slow
def test_a_carried_exterior_keeps_its_match_against_the_repaired_shell(monkeypatch):
    """E of a noisy dense mug keeps its faces through S's repair (its regions smoothed): the match of E's
    triangles against S, made by E's test while S's ran, is carried to the repaired S (the one
    ``triangle_matches`` makes afresh), and E, all S's triangles, is not tested again."""
    import vesselcgal.pipeline as pipeline
    from vesselcgal._native_loader import load_native
    from vesselcgal.data import build_vessel, scan_noise
    from vesselcgal.memo import cached_value

    v = build_vessel("mug_handle")
    shell, inner, exterior = (scan_noise(m.subdivide().subdivide(), 0.05) for m in (v.shell, v.inner, v.exterior))
    read = pipeline.read_inputs(shell, inner, exterior)
    try:
        read.finish(np.zeros(0, dtype=np.int64))  # as check_inputs goes on while S's test runs: E tested against S
    except BadInputError:
        pass
    crossing = read.shell_crossing()
    assert len(crossing)
    tested, carried = [], []
    real_test, real_carry = pipeline.without_self_intersections, pipeline.carried_exterior
    monkeypatch.setattr(pipeline, "without_self_intersections",
                        lambda mesh, what, *a, **k: tested.append(what) or real_test(mesh, what, *a, **k))
    monkeypatch.setattr(pipeline, "carried_exterior",
                        lambda fix, *a: carried.append((fix, real_carry(fix, *a))) or carried[-1][1])
    read.finish(crossing)
    (fix, e_mesh), = carried
    assert all(r.patch == "smoothed" for r in fix.regions) and len(e_mesh.faces) == len(exterior.faces)
    assert tested == ["shell S"]
    found = cached_value(e_mesh, "triangles_also_in")
    assert found[0] is fix.mesh
    fresh = load_native().triangle_matches(np.asarray(e_mesh.vertices, dtype=np.float64),
                                           np.asarray(e_mesh.faces, dtype=np.int64),
                                           np.asarray(fix.mesh.vertices, dtype=np.float64),
                                           np.asarray(fix.mesh.faces, dtype=np.int64))
    np.testing.assert_array_equal(found[2], fresh)
