"""The narrow band of blocks: exact where it decides, honest bounds elsewhere."""

import numpy as np
import pytest
import trimesh

from vesselcgal._native_loader import load_native
from vesselcgal.blocks import BLOCK, LOCAL, NODES, OWN, BlockCentreDistance, BlockLattice
from vesselcgal.stages.distance import BandDistance
from vesselcgal.grid import Grid


@pytest.fixture(scope="module")
def sphere_setup():
    sphere = trimesh.creation.icosphere(subdivisions=4, radius=20.0)
    grid = Grid.around(sphere.bounds[0], sphere.bounds[1], 60, 6)
    lat = BlockLattice(grid)
    tree = load_native().DistanceTree(np.asarray(sphere.vertices, float), np.asarray(sphere.faces, np.int64))
    return sphere, grid, lat, tree


def test_band_is_exact_inside_and_bounded_outside(sphere_setup):
    sphere, grid, lat, tree = sphere_setup
    band = BandDistance(lat, tree, threads=2)
    lo, hi = 3.0, 4.0
    blocks = np.arange(lat.n_blocks)
    slots = band.ensure(blocks, lo, hi)
    pts = lat.points(blocks)
    truth = tree.distances(pts, 2).reshape(len(blocks), -1)
    vals, rad = band.values[slots], band.radius[slots]
    in_band = (truth >= lo) & (truth <= hi)
    assert in_band.sum() > 1000
    assert np.all(rad[in_band] == 0)
    assert np.allclose(vals[rad == 0], truth[rad == 0], atol=1e-4)
    # Left-out nodes: outside the band, and inside their stated uncertainty.
    out = rad > 0
    assert not np.any(in_band & out)
    assert np.all(np.abs(vals[out] - truth[out]) <= rad[out] + 1e-4)
    # Fewer queries than nodes: the coarse lattices prune the rest.
    assert band.queries < 0.5 * len(blocks) * NODES**3
    # Widening the band later makes the newly needed nodes exact too.
    band.ensure(blocks, 2.0, 4.0)
    vals, rad = band.values[slots], band.radius[slots]
    need = (truth >= 2.0) & (truth <= 4.0)
    assert np.all(rad[need] == 0) and np.allclose(vals[need], truth[need], atol=1e-4)


def test_shared_nodes_map_to_every_block_that_holds_them(sphere_setup):
    _, grid, lat, _ = sphere_setup
    nodes = np.array([[BLOCK, BLOCK, BLOCK], [BLOCK + 3, 2, 5]])
    blocks, local, rows = lat.blocks_of_nodes(nodes)
    assert np.bincount(rows).tolist() == [8, 1]
    for b, l, r in zip(blocks, local, rows):
        assert np.array_equal(lat.corners([b])[0] + LOCAL[l], nodes[r])
    assert OWN.sum() == BLOCK**3


def test_mesh3_on_a_block_field_meshes_the_sphere(sphere_setup):
    _, grid, lat, _ = sphere_setup
    # Analytic field of a ball of radius 15 mm, positive inside, kept on the blocks near its surface.
    centres = lat.centres()
    near = np.flatnonzero(np.abs(np.linalg.norm(centres, axis=1) - 15.0) <= lat.radius + grid.spacing)
    values = (15.0 - np.linalg.norm(lat.points(near), axis=1)).astype(np.float32).reshape(len(near), NODES, NODES, NODES)
    slot = np.full(lat.n_blocks, -1, np.int32)
    slot[near] = np.arange(len(near), dtype=np.int32)
    constant = np.where(np.linalg.norm(centres, axis=1) < 15.0, 1.0, -1.0).astype(np.float32)
    h = grid.spacing
    v, f = load_native().isosurface_blocks(slot.reshape(lat.shape), constant.reshape(lat.shape), values,
                                           np.asarray(grid.origin), h, np.zeros(3), 20.0, h, 0.1 * h)
    mesh = trimesh.Trimesh(v, f, process=False)
    assert mesh.is_watertight
    assert mesh.volume == pytest.approx(4 / 3 * np.pi * 15.0**3, rel=5e-3)
    assert np.allclose(np.linalg.norm(mesh.vertices, axis=1), 15.0, atol=0.05 * h + 1e-3)


def test_isosurface_blocks_rejects_bad_slots(sphere_setup):
    _, grid, lat, _ = sphere_setup
    slot = np.full(lat.shape, 5, np.int32)
    with pytest.raises(ValueError, match="slot index out of range"):
        load_native().isosurface_blocks(slot, np.zeros(lat.shape, np.float32), np.zeros((1, NODES, NODES, NODES), np.float32),
                                        np.zeros(3), 1.0, np.zeros(3), 10.0, 1.0, 0.1)


def test_band_in_two_batches_matches_one_and_reuses_shared_face_nodes(sphere_setup):
    _, _, lat, tree = sphere_setup
    blocks = np.arange(lat.n_blocks)
    one = BandDistance(lat, tree, threads=2)
    one_slots = one.ensure(blocks, 3.0, 4.0)
    two = BandDistance(lat, tree, threads=1)
    half = blocks[::2]
    two.ensure(half, 3.0, 4.0)
    queries_first = two.queries
    two_slots = two.ensure(blocks, 3.0, 4.0)
    exact_one, exact_two = one.radius[one_slots] == 0, two.radius[two_slots] == 0
    # Every node needed is exact either way, with the same value.
    both = exact_one & exact_two
    assert np.array_equal(one.values[one_slots][both], two.values[two_slots][both])
    truth = tree.distances(lat.points(blocks), 2).reshape(len(blocks), -1)
    need = (truth >= 3.0) & (truth <= 4.0)
    assert np.all(exact_two[need])
    # The second batch borders the first on every face: its face nodes come from there.
    independent = BandDistance(lat, tree, threads=2)
    independent.ensure(blocks[1::2], 3.0, 4.0)
    assert two.queries - queries_first < independent.queries


def test_offset_values_and_cavity_fractions_match_numpy():
    rng = np.random.default_rng(3)
    d = rng.uniform(0, 10, size=(50, NODES**3)).astype(np.float32)
    inside = rng.random((50, NODES**3)) < 0.7
    slots = np.array([7, 3, 3, 49, 0], dtype=np.int64)  # rows by slot, in any order
    k, h = 4.0, 0.5
    n = load_native()
    g = n.offset_values(d, inside, slots, k, -h, 2)
    assert g.dtype == np.float32 and g.shape == (5, NODES**3)
    assert np.array_equal(g, np.where(inside, (d - k / 2) - k / 2, -h).astype(np.float32)[slots])
    # The paper's D(k) to the bit from the middle of the wall on; its sign nearer E.
    far = (d[slots] >= k / 2) & inside[slots]
    assert np.array_equal(g[far], (np.abs(d - k / 2) - k / 2)[slots][far])
    assert np.all(np.sign(g[inside[slots]]) == np.sign(np.abs(d - k / 2) - k / 2)[slots][inside[slots]])
    frac = n.cavity_fractions(g, inside, slots, OWN, h, 2)
    expect = (np.clip(0.5 + g.astype(np.float64) / h, 0, 1) * (inside[slots] & OWN[None, :])).sum(axis=1)
    assert np.allclose(frac, expect, rtol=1e-12)
    assert np.array_equal(frac, n.cavity_fractions(g, inside, slots, OWN, h, 1))  # independent of threads
    with pytest.raises(ValueError):
        n.offset_values(d, inside[:, :10], slots, k, -h, 2)
    with pytest.raises(ValueError):
        n.offset_values(d, inside, np.array([50]), k, -h, 2)


def test_heights_over_a_patch_interior_and_beyond_its_border():
    # A flat 10 x 10 mm patch at z = 0 with normals +z; per-vertex values 0..3.
    v = np.array([[0, 0, 0], [10, 0, 0], [10, 10, 0], [0, 10, 0]], float)
    f = np.array([[0, 1, 2], [0, 2, 3]], np.int64)
    tree = load_native().DistanceTree(v, f)
    normals = np.tile([0.0, 0.0, 1.0], (4, 1))
    q = np.array([[5, 5, 2.0], [5, 5, -3.0], [13, 5, 4.0], [1, 1, 1.0]])
    u, s, lateral, value = tree.heights(q, normals, np.arange(4.0), 2)
    assert np.allclose(u, [2, 3, 5, 1])
    assert np.allclose(s, [2, -3, 4, 1])
    assert np.allclose(lateral, [0, 0, 3, 0])
    assert value[3] == 0.0  # the vertex of the closest triangle nearest the foot (0, 0)
    with pytest.raises(ValueError):
        tree.heights(q, normals[:3], np.arange(3.0), 2)


def test_inside_test_nodes_matches_point_queries(sphere_setup):
    sphere, grid, lat, _ = sphere_setup
    side = load_native().InsideTest(np.asarray(sphere.vertices, float), np.asarray(sphere.faces, np.int64))
    rng = np.random.default_rng(5)
    blocks = rng.choice(lat.n_blocks, size=20, replace=False)
    slots = np.arange(20)[::-1].copy()
    need = rng.random((20, NODES**3)) < 0.5
    inside = np.zeros((25, NODES**3), bool)
    done = np.zeros((25, NODES**3), bool)
    side.test_nodes(blocks, slots, need, np.asarray(lat.shape), np.asarray(grid.origin), lat.h, BLOCK, inside, done, 2)
    r, c = np.nonzero(need)
    expect = side.inside(lat.node_points(blocks[r], c), 1)
    assert np.array_equal(inside[slots[r], c], expect) and expect.any() and not expect.all()
    assert np.array_equal(done[slots], need)
    with pytest.raises(ValueError):  # a slot twice would race
        side.test_nodes(blocks[:2], np.array([1, 1]), need[:2], np.asarray(lat.shape), np.asarray(grid.origin),
                        lat.h, BLOCK, inside, done, 2)


def test_heights_at_block_nodes_match_point_queries(sphere_setup):
    sphere, grid, lat, _ = sphere_setup
    # The upper half of the sphere as a patch, normals outward, a value per vertex.
    cap = sphere.submesh([np.flatnonzero(sphere.triangles_center[:, 2] > 0)], append=True)
    tree = load_native().DistanceTree(np.asarray(cap.vertices, float), np.asarray(cap.faces, np.int64))
    normals = np.ascontiguousarray(cap.vertex_normals, dtype=float)
    values = np.arange(len(cap.vertices), dtype=float)
    rng = np.random.default_rng(8)
    blocks = rng.choice(lat.n_blocks, size=20, replace=False)
    slots = np.arange(20)[::-1].copy()
    want = rng.random((20, NODES**3)) < 0.5
    out = [np.zeros((25, NODES**3), np.float32) for _ in range(4)]
    done = np.zeros((25, NODES**3), bool)
    done[slots[0], :10] = True  # done nodes are left as they are
    args = (np.asarray(lat.shape), np.asarray(grid.origin), lat.h, BLOCK, normals, values)
    tree.heights_nodes(blocks, slots, want, *args, *out, done, 2)
    want[0, :10] = False
    r, c = np.nonzero(want)
    expect = tree.heights(lat.node_points(blocks[r], c), normals, values, 1)
    for got, e in zip(out, expect):
        assert np.array_equal(got[slots[r], c], e.astype(np.float32))
    assert np.all(out[0][slots[0], :10] == 0) and done[slots][want].all()
    assert (out[2][slots[r], c] > 0).any() and (out[2][slots[r], c] == 0).any()  # beyond the border, and over it
    with pytest.raises(ValueError):  # a slot twice would race
        tree.heights_nodes(blocks[:2], np.array([1, 1]), want[:2], *args, *out, done, 2)


def test_closed_manifold_check_before_skipping_mesh3s_manifold_criterion():
    from vesselcgal.stages.isosurface import closed_manifold as _closed_manifold

    box = trimesh.creation.box()
    assert _closed_manifold(box)
    assert not _closed_manifold(trimesh.Trimesh(box.vertices, box.faces[:-1], process=False))  # open
    # Two boxes meeting at a corner, written as CGAL writes a non-manifold vertex: two coincident copies.
    other = trimesh.creation.box()
    other.vertices += box.vertices.max(0) - other.vertices.min(0)
    assert not _closed_manifold(trimesh.util.concatenate([box, other]))


def test_block_centre_distances_are_bounded_then_exact_where_asked(sphere_setup):
    sphere, grid, lat, tree = sphere_setup
    truth = tree.distances(lat.centres(), 2)
    queried = []

    def distances(points):
        queried.append(len(points))
        return tree.distances(points, 2)

    bd = BlockCentreDistance(lat, distances)
    # One query per 2x2x2 group, and bounds that hold the truth.
    assert queried == [int(np.prod([-(-n // 2) for n in lat.shape]))]
    assert np.all(bd.lower <= truth + 1e-9) and np.all(truth <= bd.upper + 1e-9)
    assert np.allclose(bd.upper - bd.lower, 2 * lat.radius)
    near = bd.lower <= 1.0
    bd.exact_where(near)
    assert queried[1] == near.sum() and np.array_equal(bd.exact, near)
    assert np.array_equal(bd.lower[near], truth[near]) and np.array_equal(bd.upper[near], truth[near])
    bd.exact_where(near)  # nothing new to ask
    assert len(queried) == 2
