import numpy as np
import pytest

from vesselcgal._native_loader import load_native
from shapes import shuffled, sphere

native = load_native()


def test_exact_distance_to_sphere_matches_analytic():
    m = sphere(10.0, 5)
    q = np.random.default_rng(1).uniform(-15, 15, (20000, 3))
    d, closest = native.unsigned_distance(m.vertices, m.faces, q, 0, True)
    r = np.linalg.norm(q, axis=1)
    # Polygonal sphere: facets sag at most ~3e-3 mm below the true sphere.
    assert np.abs(d - np.abs(r - 10.0)).max() < 5e-3
    assert np.allclose(np.linalg.norm(q - closest, axis=1), d)


def test_distance_is_identical_for_any_thread_count():
    m = sphere(10.0, 4)
    q = np.random.default_rng(2).uniform(-12, 12, (5000, 3))
    d1, _ = native.unsigned_distance(m.vertices, m.faces, q, 1, False)
    d2, _ = native.unsigned_distance(m.vertices, m.faces, q, 2, False)
    assert np.array_equal(d1, d2)


def test_invalid_input_raises_value_error():
    m = sphere(10.0, 2)
    q = np.zeros((3, 3))
    with pytest.raises(ValueError, match="out of range"):
        native.unsigned_distance(m.vertices, m.faces + 10_000, q)
    bad = m.vertices.copy()
    bad[0, 0] = np.nan
    with pytest.raises(ValueError, match="not finite"):
        native.unsigned_distance(bad, m.faces, q)
    with pytest.raises(ValueError, match="shape"):
        native.unsigned_distance(m.vertices, m.faces, np.zeros((3, 2)))
    with pytest.raises(ValueError, match="no triangles"):
        native.unsigned_distance(m.vertices, np.zeros((0, 3), dtype=np.int64), q)


def test_self_intersections_found_and_absent():
    m = sphere(10.0, 3)
    assert len(native.self_intersections(m.vertices, m.faces)) == 0
    # Two triangles piercing each other (separate components of one mesh).
    v = np.array([[0, 0, 0], [2, 0, 0], [0, 2, 0], [0.5, 0.5, -1], [0.5, 0.5, 1], [1.5, 1.5, 0.0]], float)
    f = np.array([[0, 1, 2], [3, 4, 5]])
    pairs = native.self_intersections(v, f)
    assert pairs.tolist() == [[0, 1]] or pairs.tolist() == [[1, 0]]


def test_non_manifold_mesh_is_refused_with_a_message():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    f = np.array([[0, 1, 2], [0, 1, 3]])  # edge 0->1 used twice in one direction
    with pytest.raises(ValueError, match="non-manifold"):
        native.self_intersections(v, f)


def test_write_in_place_arguments_refuse_a_converted_copy():
    """heights_nodes / refine_blocks / test_nodes write into their arrays: a wrong one must raise, not be copied."""
    from vesselcgal.blocks import BLOCK, NODES, BlockLattice
    from vesselcgal.grid import Grid
    from vesselcgal.stages.distance import BandDistance

    native = load_native()
    s = sphere(10.0, subdivisions=2)
    v, f = np.asarray(s.vertices, dtype=np.float64), np.asarray(s.faces, dtype=np.int64)
    tree, side = native.DistanceTree(v, f), native.InsideTest(v, f)
    lat = BlockLattice(Grid.around(v.min(axis=0), v.max(axis=0), 32, 2))
    n = NODES**3
    blocks, slots = np.array([0], dtype=np.int64), np.array([0], dtype=np.int64)
    shape, origin = np.asarray(lat.shape, dtype=np.int64), np.asarray(lat.grid.origin)
    good_f, good_b = np.zeros((1, n), np.float32), np.zeros((1, n), bool)
    strided_f = np.zeros((1, 2 * n), np.float32)[:, ::2]  # right dtype, not contiguous
    want = np.ones((1, n), bool)

    def heights(out):
        tree.heights_nodes(blocks, slots, want, shape, origin, lat.h, BLOCK, np.ones_like(v) / np.sqrt(3.0),
                           np.ones(len(v)), out, good_f.copy(), good_f.copy(), good_f.copy(), good_b.copy(), 1)

    def inside(out):
        side.test_nodes(blocks, slots, want, shape, origin, lat.h, BLOCK, out, good_b.copy(), 1)

    def refine(out):
        slot_table = np.full(lat.n_blocks, -1, dtype=np.int64)
        slot_table[0] = 0
        tree.refine_blocks(out, good_f.copy(), slots, blocks, slot_table, shape, origin, lat.h, BLOCK,
                           np.array([0.0]), np.array([1.0]), 1)

    for call, good, bad in ((heights, good_f, (strided_f, np.zeros((1, n), np.float64))),
                            (inside, good_b, (good_b[:, ::-1], np.zeros((1, n), np.uint8))),
                            (refine, good_f, (strided_f, np.zeros((1, n), np.float64)))):
        call(good.copy())  # the right array is taken as it is
        for wrong in bad:
            with pytest.raises(TypeError):
                call(wrong)
    # And a well-formed call writes in place.
    band = BandDistance(lat, tree, threads=1)
    band.ensure(np.array([0], dtype=np.int64), -np.inf, np.inf)
    assert np.all(band.radius[0] == 0) and np.all(np.isfinite(band.values[0]))


def _two_spheres_crossing():
    """Two overlapping spheres in one mesh: faces of each cross faces of the other."""
    a, b = sphere(10.0, 2), sphere(10.0, 2)
    v = np.vstack([a.vertices, b.vertices + [12.0, 0.0, 0.0]])
    f = np.vstack([a.faces, b.faces + len(a.vertices)])
    return v, f, len(a.faces)


def test_self_intersections_tested_mask_skips_only_unmarked_pairs():
    v, f, n_a = _two_spheres_crossing()
    full = native.self_intersections(v, f)
    assert len(full) > 0 and np.all(full[:, 0] < n_a) and np.all(full[:, 1] >= n_a)
    # Marking the second sphere keeps every crossing pair (each has a face there) ...
    second = np.arange(len(f)) >= n_a
    assert native.self_intersections(v, f, 0, 0, second).tolist() == full.tolist()
    # ... marking only the faces of a few pairs finds exactly the pairs that contain them.
    few = np.zeros(len(f), bool)
    few[full[:3, 1]] = True
    sub = native.self_intersections(v, f, 0, 0, few)
    assert sub.tolist() == [p for p in full.tolist() if few[p[0]] or few[p[1]]]
    # Unmarked pairs are not tested at all.
    assert len(native.self_intersections(v, f, 0, 0, np.zeros(len(f), bool))) == 0


def test_self_intersections_do_not_depend_on_threads_and_limit_is_a_prefix():
    v, f, _ = _two_spheres_crossing()
    one, two = native.self_intersections(v, f, 0, 1), native.self_intersections(v, f, 0, 2)
    assert one.tolist() == two.tolist()
    assert native.self_intersections(v, f, 5, 2).tolist() == one[:5].tolist()


def test_self_intersections_of_flat_neighbours_and_folds():
    """Coplanar neighbours (a split square) do not cross; a face folded onto its neighbour does."""
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 0]], float)
    fan = np.array([[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]])
    assert len(native.self_intersections(v, fan)) == 0
    # (1, 0, 5) shares edge 0-1 with (0, 1, 4), in the same plane with its apex on the same side: folded over.
    folded = np.vstack([v, [[0.5, 0.25, 0.0]]])
    f = np.array([[0, 1, 4], [1, 0, 5]])
    assert native.self_intersections(folded, f).tolist() == [[0, 1]]


def test_triangles_also_in_matches_by_coordinates():
    m = sphere(10.0, 2)
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    # The same triangles with vertices renumbered and two faces re-wound, plus one new face.
    perm = np.random.default_rng(1).permutation(len(v))
    inv = np.argsort(perm)
    v2, f2 = v[perm], inv[f]
    f2[:2] = f2[:2, ::-1]
    f2 = np.vstack([f2, [[f2[5, 0], f2[9, 1], f2[20, 2]]]])
    shared = native.triangles_also_in(v2, f2, v, f)
    assert shared[:-1].all() and not shared[-1]


def test_triangle_matches_names_the_first_face_with_the_same_corners():
    """Against a brute-force search by coordinates, with S holding a point twice and a triangle twice."""
    m = sphere(10.0, 2)
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    # S: a copy of vertex 7 (faces 3 and 11 use the copy), and face 30 again at the end, re-wound.
    sv = np.vstack([v, v[7]])
    sf = f.copy()
    for g in (3, 11):
        sf[g][sf[g] == 7] = len(v)
    sf = np.vstack([sf, f[30, ::-1]])
    rng = np.random.default_rng(2)
    perm = rng.permutation(len(v))
    mv, mf = v[perm], np.argsort(perm)[f][rng.permutation(len(f))]
    mv[mv == 0.0] = -0.0  # the same points
    mf = np.vstack([mf, [[0, 1, 2]], [[0, 0, 1]]])  # not triangles of S
    got = native.triangle_matches(mv, mf, sv, sf)
    keys = [frozenset(map(tuple, sv[t])) for t in sf]
    for face, match in zip(mf, got):
        key = frozenset(map(tuple, mv[face]))
        first = next((g for g, k in enumerate(keys) if k == key), -1)
        assert match == first


@pytest.mark.parametrize("offset, pmp_pairs", [((3.3, 1.7, 0.0), 89), ((2.5, 0.0, 0.0), 264), ((2.5, 2.5, 0.0), 240),
                                               ((0.0, 0.0, 0.0), 298)])
def test_self_intersections_of_coplanar_overlaps_match_pmp(offset, pmp_pairs):
    """Two split sheets overlapping in one plane: the pairs CGAL's PMP::self_intersections finds (5.5.1)."""
    import trimesh

    g = trimesh.creation.box((10, 10, 1)).subdivide().subdivide()
    top = g.vertices[:, 2] > 0.4
    sheet = trimesh.Trimesh(g.vertices, g.faces[top[g.faces].all(axis=1)], process=False)
    sheet.remove_unreferenced_vertices()
    v = np.vstack([sheet.vertices, sheet.vertices + offset])
    f = np.vstack([sheet.faces, sheet.faces[:, ::-1] + len(sheet.vertices)]).astype(np.int64)
    assert len(native.self_intersections(v, f)) == pmp_pairs


def test_self_intersections_of_a_crumpled_sphere_match_pmp():
    import trimesh

    s = trimesh.creation.icosphere(4, 10.0)
    v = s.vertices + np.random.default_rng(3).normal(scale=0.6, size=s.vertices.shape)
    assert len(native.self_intersections(np.asarray(v), np.asarray(s.faces, np.int64), 0, 2)) == 6003


def test_self_intersections_of_a_large_crumpled_sphere_match_pmp_on_any_thread_count():
    """82k faces: the spatially split box intersection finds PMP's 12752 pairs, the same on one and two threads."""
    import trimesh

    s = trimesh.creation.icosphere(6, 10.0)
    v = np.asarray(s.vertices + np.random.default_rng(5).normal(scale=0.08, size=s.vertices.shape))
    f = np.asarray(s.faces, np.int64)
    two = native.self_intersections(v, f, 0, 2)
    assert len(two) == 12752
    assert two.tolist() == native.self_intersections(v, f, 0, 1).tolist()
    assert native.self_intersections(v, f, 1000, 2).tolist() == native.self_intersections(v, f, 1000, 1).tolist()


def test_self_intersections_of_few_marked_faces_among_many_find_the_same_pairs():
    """327k faces, 1/40 of them marked: the grid over the marked faces finds exactly the box intersection's pairs."""
    import trimesh

    s = trimesh.creation.icosphere(7, 10.0)
    v = np.asarray(s.vertices + np.random.default_rng(7).normal(scale=0.04, size=s.vertices.shape))
    f = np.asarray(s.faces, np.int64)
    full = native.self_intersections(v, f, 0, 2)
    marked = np.zeros(len(f), bool)
    marked[np.random.default_rng(8).choice(len(f), len(f) // 40, replace=False)] = True
    want = [p for p in full.tolist() if marked[p[0]] or marked[p[1]]]
    assert len(want) > 100
    assert native.self_intersections(v, f, 0, 2, marked).tolist() == want
    assert native.self_intersections(v, f, 0, 1, marked).tolist() == want
    # A limit that stops the search: the box intersection's first pairs, as before.
    assert len(native.self_intersections(v, f, 10, 2, marked)) == 10


def test_component_labels_match_scipy():
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    rng = np.random.default_rng(4)
    n = 5000
    a, b = rng.integers(0, n, 3500), rng.integers(0, n, 3500)
    count, labels = native.component_labels(n, a, b)
    want = connected_components(coo_matrix((np.ones(len(a), bool), (a, b)), shape=(n, n)), directed=False)
    assert count == want[0] and labels.tolist() == want[1].tolist()
    with pytest.raises(ValueError):
        native.component_labels(3, np.array([0]), np.array([3]))


def test_self_intersections_of_a_dense_mesh_by_grid_are_the_box_intersections():
    """327k faces with crossings and a few huge triangles through them: the grid (no limit) finds
    exactly the pairs of CGAL's box intersection (run when a limit is set), on one and two threads."""
    import trimesh

    s = trimesh.creation.icosphere(7, 10.0)
    rng = np.random.default_rng(9)
    v = np.asarray(s.vertices + rng.normal(scale=0.03, size=s.vertices.shape))
    n = len(v)
    big = np.array([[-12, -12, 0.5], [12, -11, 0], [0, 13, -0.5], [-11, 0.3, -9], [11, 0, 9], [0, -10, 10]], float)
    v = np.vstack([v, big])
    f = np.vstack([np.asarray(s.faces, np.int64), [[n, n + 1, n + 2], [n + 3, n + 4, n + 5]]])
    grid = native.self_intersections(v, f, 0, 2)
    boxes = native.self_intersections(v, f, 10**12, 2)
    assert len(grid) > 1000
    assert grid.tolist() == boxes.tolist()
    assert native.self_intersections(v, f, 0, 1).tolist() == grid.tolist()
    assert np.isin(len(f) - 2, grid) and np.isin(len(f) - 1, grid)  # the huge triangles cross the sphere


def test_self_intersections_of_a_fan_winding_twice_around_its_vertex():
    """A flat fan whose ring goes twice around its centre: every face is counter-clockwise, the
    edges close up, yet the faces overlap (PMP: a shared vertex, the opposite side meets the other
    face). The embedded-fan shortcut must not take it; one winding is a clean fan."""
    def fan(angles, radii):
        ring = np.c_[radii * np.cos(angles), radii * np.sin(angles), np.zeros(len(angles))]
        v = np.vstack([[0.0, 0.0, 0.0], ring])
        n = len(angles)
        f = np.array([[0, 1 + i, 1 + (i + 1) % n] for i in range(n)], dtype=np.int64)
        return v, f

    once = fan(np.arange(6) * (2 * np.pi / 6), np.ones(6))
    assert len(native.self_intersections(*once)) == 0
    twice = fan(np.arange(10) * (4 * np.pi / 10) + 0.1, np.r_[np.ones(5), 2 * np.ones(5)])
    pairs = native.self_intersections(*twice)
    assert len(pairs) > 0 and np.all(np.diff(np.sort(pairs, axis=1), axis=1) > 1)  # non-neighbours cross


def test_spatial_order_renumbers_the_same_triangles_coherently():
    import trimesh

    from vesselcgal.io import in_spatial_order, order_is_coherent

    s = trimesh.creation.icosphere(7, 10.0)  # 327 k faces, in trimesh's coherent order
    assert order_is_coherent(s.vertices, s.faces) and in_spatial_order(s) is s
    rng = np.random.default_rng(3)
    mixed = shuffled(s, rng)
    assert not order_is_coherent(mixed.vertices, mixed.faces)
    ordered = in_spatial_order(mixed)
    assert order_is_coherent(ordered.vertices, ordered.faces)
    assert len(ordered.vertices) == len(s.vertices) and len(ordered.faces) == len(s.faces)

    # The same triangles, each with its orientation: the same written (canonical) form.
    from vesselcgal.io import canonical_order_arrays

    (o1, f1), (o2, f2) = canonical_order_arrays(mixed.vertices, mixed.faces), canonical_order_arrays(ordered.vertices, ordered.faces)
    assert np.array_equal(np.asarray(mixed.vertices)[o1], np.asarray(ordered.vertices)[o2]) and np.array_equal(f1, f2)
    # A light mesh is kept as it is, whatever its order.
    light = trimesh.creation.icosphere(3, 10.0)
    light_shuffled = trimesh.Trimesh(light.vertices, np.asarray(light.faces)[rng.permutation(len(light.faces))], process=False)
    assert in_spatial_order(light_shuffled) is light_shuffled
