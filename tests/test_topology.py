import numpy as np
import pytest
import trimesh

from vesselcgal.errors import BadInputError
from vesselcgal.inputs import prepare_inputs
from vesselcgal.topology import boundary_loops, capped
from shapes import cylinder_cup


@pytest.fixture(scope="module")
def cup():
    return cylinder_cup(max_edge=8)


def test_shell_has_one_mouth_loop_and_caps_watertight(cup):
    loops = boundary_loops(cup["shell"])
    assert len(loops) == 1
    z = cup["shell"].vertices[loops[0]][:, 2]
    assert np.allclose(z, 100.0)
    hull, owner = capped(cup["shell"], loops)
    assert hull.is_watertight and hull.is_winding_consistent
    assert hull.volume == pytest.approx(np.pi * 40**2 * 100 * 0.9996, rel=1e-3)


def test_prepare_inputs_matches_openings(cup):
    inp = prepare_inputs(cup["shell"], cup["inner"], None)
    assert inp.exterior_opening == (True,)
    assert inp.opening_min_height == pytest.approx(100.0)


def test_closed_shell_is_refused(cup):
    with pytest.raises(BadInputError, match="no opening"):
        prepare_inputs(cup["truth"], None, None)


def test_inside_out_shell_is_refused(cup):
    flipped = cup["shell"].copy()
    flipped.invert()
    with pytest.raises(BadInputError, match="inside out"):
        prepare_inputs(flipped, None, None)


def test_exterior_off_the_shell_is_refused(cup):
    moved = cup["shell"].copy()
    moved.apply_translation([5.0, 0, 0])
    with pytest.raises(BadInputError, match="does not lie on shell"):
        prepare_inputs(cup["shell"], None, moved)


def test_flipped_inner_patch_is_turned_into_the_cavity(cup):
    good = prepare_inputs(cup["shell"], cup["inner"], None)
    assert good.cleaning == ()
    flipped = cup["inner"].copy()
    flipped.invert()
    fixed = prepare_inputs(cup["shell"], flipped, None)
    assert any("flipped 1 of 1 inner patches" in c for c in fixed.cleaning)
    assert np.allclose(fixed.inner.face_normals, good.inner.face_normals)


def test_inner_outside_the_shell_is_refused(cup):
    far = cup["inner"].copy()
    far.apply_translation([500.0, 0, 0])
    with pytest.raises(BadInputError, match="not inside the shell"):
        prepare_inputs(cup["shell"], far, None)


def _manifold3d_accepts(mesh) -> bool:
    from vesselcgal.errors import InvalidOutputError
    from vesselcgal.volume import to_manifold

    try:
        to_manifold(mesh)
    except InvalidOutputError:
        return False
    return True


def test_fan_hull_manifold_is_manifold3d_on_good_and_broken_shells(cup):
    """True only where manifold3d accepts the fan-capped hull; False cases fall back to manifold3d."""
    import trimesh

    from vesselcgal.topology import fan_hull_manifold

    shell = cup["shell"]
    f = np.asarray(shell.faces)
    cases = {"shell": shell, "inside out": trimesh.Trimesh(shell.vertices, f[:, ::-1], process=False)}
    flipped = f.copy()
    low = int(np.argmin(shell.triangles_center[:, 2]))  # far from the rim
    flipped[low] = flipped[low, ::-1]  # one face against its neighbours
    cases["one face flipped"] = trimesh.Trimesh(shell.vertices, flipped, process=False)
    # A fin: an extra face on an edge that already has two (three faces on one edge).
    a, b = f[low, 0], f[low, 1]
    fin = np.vstack([shell.vertices, shell.vertices[a] + [0.0, 0.0, 3.0]])
    cases["fin"] = trimesh.Trimesh(fin, np.vstack([f, [b, a, len(fin) - 1]]), process=False)
    verdicts = {}
    for name, mesh in cases.items():
        try:
            loops = boundary_loops(mesh)
        except BadInputError:
            verdicts[name] = None
            continue
        hull = capped(mesh, loops)[0]
        verdicts[name] = fan_hull_manifold(mesh, hull)
        if verdicts[name]:
            assert _manifold3d_accepts(hull), name
    assert verdicts["shell"] and verdicts["inside out"]
    assert not verdicts["one face flipped"] and not _manifold3d_accepts(
        capped(cases["one face flipped"], boundary_loops(cases["one face flipped"]))[0])
    assert not verdicts["fin"]


def test_halfedge_vertices_are_the_face_corners(cup):
    from vesselcgal.topology import mesh_topology

    topo = mesh_topology(cup["shell"])
    f = np.asarray(cup["shell"].faces)
    h = np.arange(3 * len(f))
    start, end = topo.halfedge_vertices(h)
    face, corner = h % len(f), h // len(f)
    assert np.array_equal(start, f[face, corner]) and np.array_equal(end, f[face, (corner + 1) % 3])
    assert topo.winding_consistent == cup["shell"].is_winding_consistent


def test_rows_found_is_exact(cup):
    from vesselcgal.inputs import _rows_found

    v = np.asarray(cup["shell"].vertices)
    part = v[::7][::-1].copy()
    assert _rows_found(part, v).all()
    assert len(_rows_found(np.zeros((0, 3)), v)) == 0
    moved = part.copy()
    moved[3, 1] = np.nextafter(moved[3, 1], np.inf)
    assert _rows_found(moved, v).tolist() == [i != 3 for i in range(len(part))]
    signed_zero = np.array([[0.0, -0.0, 1.0]])
    assert _rows_found(signed_zero, np.array([[0.0, 0.0, 1.0], [2.0, 2.0, 2.0]])).all()


def test_farthest_from_points_is_the_whole_pools(cup):
    """Measured on the pool near the points, the farthest distance is the whole pool's, near or far."""
    from scipy.spatial import cKDTree

    from vesselcgal.inputs import _farthest_from_points

    pool = np.asarray(cup["shell"].vertices)
    rng = np.random.default_rng(2)
    for spread in (0.01, 0.5, 40.0):
        points = pool[rng.choice(len(pool), 30)] + rng.normal(scale=spread, size=(30, 3))
        want = float(np.max(cKDTree(pool).query(points)[0]))
        assert _farthest_from_points(points, pool, 0.1) == want


@pytest.mark.parametrize("method", ["fan", "cgal"])
def test_opening_caps_are_cap_faces_mesh(cup, method):
    from vesselcgal.inputs import capped_surfaces
    from vesselcgal.topology import cap_faces_mesh

    inp = prepare_inputs(cup["shell"], cup["inner"], None)
    got = capped_surfaces(inp, method).opening_caps
    want = cap_faces_mesh(inp.shell, list(inp.shell_loops), method)
    assert np.array_equal(got.vertices, want.vertices) and np.array_equal(got.faces, want.faces)


def test_edge_topology_is_the_stable_sort_of_the_edge_keys():
    """The native linear-time sort gives numpy's stable argsort of face_edges' keys, on a scan and on a soup."""
    from pathlib import Path

    from vesselcgal.io import _merged_vertices_by_sort, merged_vertices
    from vesselcgal.topology import edge_topology, face_edges, stable_argsort

    scan = trimesh.load(Path(__file__).parents[1] / "data" / "scans" / "coffeemug_closed_scan.ply", process=False)
    rng = np.random.default_rng(4)
    soup = rng.integers(0, 60, size=(500, 3))  # repeated corners, edges of many faces
    for faces, n in ((np.asarray(scan.faces), len(scan.vertices)), (soup, 70)):
        topo = edge_topology(faces, n)
        order, keys = stable_argsort(face_edges(faces, n)[1])
        first = np.r_[True, keys[1:] != keys[:-1]]
        assert np.array_equal(topo.order, order) and np.array_equal(topo.unique_keys, keys[first])
        assert np.array_equal(topo.starts, np.flatnonzero(first))
        assert np.array_equal(topo.counts, np.diff(np.r_[np.flatnonzero(first), len(keys)]))
    with pytest.raises(ValueError, match="out of range"):
        edge_topology(soup, 10)
    # The native weld groups as the lexsort of the rounded rows does, at any rounding.
    v = np.asarray(scan.vertices)
    v = np.vstack([v, v[::7] + 2e-4, v[::5]])
    faces = rng.integers(0, len(v), size=(20000, 3))
    for digits in (9, 3):
        referenced = np.zeros(len(v), dtype=bool)
        referenced[faces] = True
        got, want = merged_vertices(v, faces, digits=digits), _merged_vertices_by_sort(v, referenced, digits)
        assert np.array_equal(got[0], want[0]) and np.array_equal(got[1], want[1])


@pytest.mark.parametrize("method", ["fan", "cgal"])
def test_caps_close_manifold_agrees_with_manifold3d(cup, method):
    """The caps' edge test proves the capped hull valid without its manifold3d conversion; broken caps fail it."""
    import trimesh

    from vesselcgal.errors import InvalidOutputError
    from vesselcgal.inputs import capped_surfaces
    from vesselcgal.topology import caps_close_manifold
    from vesselcgal.volume import to_manifold

    inp = prepare_inputs(cup["shell"], cup["inner"], None)
    surfaces = capped_surfaces(inp, method)
    hull = surfaces.shell_hull
    assert caps_close_manifold(inp.shell, hull)
    assert "shell" not in surfaces._solid  # proved valid: not converted
    to_manifold(hull)
    n = len(inp.shell.faces)
    flipped = np.array(hull.faces)
    flipped[n] = flipped[n, ::-1]
    dropped = np.delete(np.array(hull.faces), n, axis=0)
    doubled = np.vstack([hull.faces, hull.faces[n:n + 1]])
    for faces in (flipped, dropped, doubled):
        broken = trimesh.Trimesh(hull.vertices, faces, process=False)
        assert not caps_close_manifold(inp.shell, broken)
        with pytest.raises(InvalidOutputError):
            to_manifold(broken)


def test_exterior_found_among_the_shell_by_its_triangles(monkeypatch):
    """E's self-intersection check finds its triangles among S's; that answers whether E lies on S too."""
    import vesselcgal.inputs as inputs_mod
    from vesselcgal.data import build_vessel
    from vesselcgal.pipeline import load_inputs

    def no_search(*_):
        raise AssertionError("E's vertices were searched among S's again")

    monkeypatch.setattr(inputs_mod, "_rows_found", no_search)
    v = build_vessel("mug_handle")
    inputs, _ = load_inputs(v.shell, v.inner, v.exterior)
    assert inputs.exterior is not inputs.shell and inputs_mod._triangles_of(inputs.exterior, inputs.shell)
    assert sum(inputs.exterior_opening) == 1 and len(inputs.exterior_loops) > 1


def test_a_cgal_cap_that_would_cross_a_ragged_rim_is_patched_by_local_fans():
    """CGAL's minimal-area cap of a noisy rim can cut through the faces beside it; the capped shell must not
    cross itself, and only the cap triangles near the crossing are replaced (no fan of slivers across the mouth)."""
    from vesselcgal.checks import crossing_faces
    from vesselcgal.data import build_vessel
    from vesselcgal.repair import repair_self_intersections
    from vesselcgal.topology import boundary_loops, cap_crossings, capped, cgal_cap_loop
    from shapes import jittered

    shell = jittered(build_vessel("bowl").shell.subdivide(), 0.12)
    fix = repair_self_intersections(shell, what="shell S")
    shell = fix.mesh if fix is not None else shell
    loops = boundary_loops(shell)
    v = np.asarray(shell.vertices)
    cgal = cgal_cap_loop(v, loops[0])
    assert len(cap_crossings(v, np.asarray(shell.faces), cgal)) > 0  # the case is real
    hull, owner = capped(shell, loops, "cgal")
    cap = np.arange(len(hull.faces)) >= len(shell.faces)
    assert len(crossing_faces(hull.vertices, hull.faces, tested=cap)) == 0
    assert hull.is_watertight and hull.is_winding_consistent
    # Most of CGAL's cap is kept; a few new vertices (the local fans' centres) close the rest.
    kept = {tuple(t) for t in np.sort(cgal, axis=1)}
    assert sum(tuple(t) in kept for t in np.sort(hull.faces[cap], axis=1)) > 0.9 * len(cgal)
    assert 0 < len(hull.vertices) - len(shell.vertices) < 10
    assert hull.volume == pytest.approx(capped(shell, loops, "fan")[0].volume, rel=1e-3)


def test_mesh_part_has_the_arrays_of_trimesh_submesh_and_keeps_s_provenance():
    from vesselcgal.stages.connect import mesh_part as part_with_provenance
    from vesselcgal.stages.connect import shell_provenance
    from vesselcgal.memo import cached_on
    from vesselcgal.topology import mesh_part

    a = trimesh.creation.icosphere(2, 10.0)
    b = trimesh.creation.icosphere(1, 3.0)
    b.apply_translation((30.0, 0.0, 0.0))
    both = trimesh.util.concatenate([b, a])  # the small one first: the kept part's vertices are renumbered
    keep = np.arange(len(both.faces)) >= len(b.faces)
    expected = both.submesh([np.flatnonzero(keep)], append=True)
    part, used = mesh_part(both, keep)
    np.testing.assert_array_equal(part.vertices, expected.vertices)
    np.testing.assert_array_equal(part.faces, expected.faces)
    assert used.sum() == len(a.vertices) and not used[: len(b.vertices)].any()
    # S's provenance (here: the big sphere's faces with an even index and their vertices) follows the part.
    face_is = np.arange(len(both.faces)) % 2 == 0
    vertex_is = np.zeros(len(both.vertices), dtype=bool)
    vertex_is[both.faces[face_is].ravel()] = True
    cached_on(both, "shell_provenance", lambda: (a, vertex_is, face_is))
    kept = part_with_provenance(both, keep)
    shell, v_is, f_is = shell_provenance(kept)
    assert shell is a
    np.testing.assert_array_equal(f_is, face_is[keep])
    np.testing.assert_array_equal(v_is, vertex_is[used])


def test_the_fan_a_cgal_cap_falls_back_to_is_split_along_its_spokes(monkeypatch):
    """Where CGAL's cap of a ragged rim cannot be patched, the fan from the centroid closes the loop, in
    pieces along its spokes: the same surface (area, enclosed volume) as the one fan, closed and wound
    alike, its triangles a fraction of the spokes' length."""
    import vesselcgal.topology as topology
    from shapes import jittered

    tube = trimesh.creation.cylinder(radius=40.0, height=30.0, sections=768)
    open_tube = trimesh.Trimesh(tube.vertices, tube.faces[tube.face_normals[:, 2] < 0.9])
    open_tube.merge_vertices()
    open_tube.remove_unreferenced_vertices()
    shell = jittered(open_tube, 0.05)
    loops = topology.boundary_loops(shell)
    monkeypatch.setattr(topology, "_uncrossed_cap", lambda *a, **k: (None, np.zeros((0, 3))))
    split, owner = topology.capped(shell, loops, "cgal")
    fan, _ = topology.capped(shell, loops, "fan")
    assert split.is_watertight and split.is_winding_consistent
    assert split.volume == pytest.approx(fan.volume, rel=1e-12)
    assert split.area == pytest.approx(fan.area, rel=1e-12)
    cap = split.faces[len(shell.faces):]
    edges = np.linalg.norm(split.vertices[cap] - split.vertices[np.roll(cap, 1, axis=1)], axis=2).max(axis=1)
    assert len(cap) > 8 * len(loops[0]) and edges.max() < 40.0 / 6
    # A short spoke stays whole: the fan itself.
    ring = np.arange(8)
    pts = np.c_[np.cos(ring * np.pi / 4), np.sin(ring * np.pi / 4), np.zeros(8)]
    centre, tris = topology.cap_loop(pts, ring)
    points, whole = topology.split_fan(pts, ring, centre)
    np.testing.assert_array_equal(whole, tris)
    np.testing.assert_array_equal(points, centre[None])
