"""Native flat-vertex removal (the dense proxies' simplification): a strict bound, closed 2-manifolds, groups kept."""

import manifold3d
import numpy as np
import pytest
import trimesh

from shapes import jittered, sphere, split_faces
from vesselcgal._native_loader import load_native
from vesselcgal.surface import exact_distance


def remove(mesh, tolerance, groups=None, threads=0, flips_between_stages=True):
    g = np.zeros(len(mesh.faces), dtype=np.int64) if groups is None else np.asarray(groups, dtype=np.int64)
    v, f, out_groups, sources, bound, passes = load_native().remove_flat_vertices(
        np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.int64), g, tolerance, 8, threads,
        flips_between_stages)
    return trimesh.Trimesh(v, f, process=False), out_groups, sources, bound


def surface_samples(mesh, per_face=4, seed=0):
    """Points on every face (its corners' barycentric mixes, fixed seed)."""
    rng = np.random.default_rng(seed)
    w = rng.dirichlet(np.ones(3), size=(len(mesh.faces), per_face))
    return np.einsum("fkc,fcd->fkd", w, mesh.triangles).reshape(-1, 3)


def assert_closed_manifold(mesh):
    assert mesh.is_watertight and mesh.is_winding_consistent
    solid = manifold3d.Manifold(manifold3d.Mesh64(vert_properties=np.asarray(mesh.vertices, dtype=np.float64),
                                                  tri_verts=np.asarray(mesh.faces, dtype=np.uint64)))
    assert solid.status() == manifold3d.Error.NoError


def assert_within(a, b, bound):
    """Every point of either surface (vertices and samples) within ``bound`` of the other."""
    for p, q in ((a, b), (b, a)):
        pts = np.r_[np.asarray(p.vertices), surface_samples(p)]
        assert exact_distance(q.vertices, q.faces, pts).max() <= bound * (1 + 1e-9) + 1e-12


def test_a_split_box_goes_back_to_few_faces_with_its_volume():
    box = split_faces(trimesh.creation.box(extents=(30.0, 20.0, 10.0)), 4)  # 3072 faces, flat sides
    out, _, sources, bound = remove(box, 1e-3)
    assert len(out.faces) < 0.05 * len(box.faces)
    assert_closed_manifold(out)
    assert out.volume == pytest.approx(box.volume, rel=1e-12)
    # Vertices are kept where they are: each output vertex is the input vertex it names.
    np.testing.assert_array_equal(out.vertices, np.asarray(box.vertices)[sources])
    assert bound < 1e-9  # flat sides: only rounding
    assert_within(out, box, 1e-9)


@pytest.mark.parametrize("flips_between_stages", [True, False])
def test_a_curved_surface_stays_within_its_bound_both_ways(flips_between_stages):
    """Within the bound both ways, a closed 2-manifold, with edge flips after each stage or after the last only
    (as the rough proxies take it)."""
    ball = split_faces(sphere(20.0, 3), 2)  # 20 k faces of a sphere (split faces are flat in their parents)
    tol = 0.05
    out, _, _, bound = remove(ball, tol, flips_between_stages=flips_between_stages)
    assert 0.0 < bound <= tol
    assert len(out.faces) < 0.5 * len(ball.faces)
    assert_closed_manifold(out)
    assert_within(out, ball, bound)


def test_noise_above_the_tolerance_keeps_the_surface():
    rough = jittered(sphere(20.0, 4), 0.05)
    out, _, _, bound = remove(rough, 1e-3)
    assert len(out.faces) > 0.95 * len(rough.faces)
    assert bound <= 1e-3
    assert_closed_manifold(out)
    assert_within(out, rough, bound)


def test_groups_stay_apart_and_their_line_moves_within_the_bound():
    """Two groups on a split box (its top and the rest): each output face lies on faces of its own group."""
    box = split_faces(trimesh.creation.box(extents=(30.0, 20.0, 10.0)), 3)
    groups = (box.triangles_center[:, 2] > 4.999).astype(np.int64)
    tol = 1e-3
    out, out_groups, _, bound = remove(box, tol, groups)
    assert_closed_manifold(out)
    assert len(out.faces) < 0.1 * len(box.faces)
    for g in (0, 1):
        part = out.faces[out_groups == g]
        exact = box.faces[groups == g]
        pts = surface_samples(trimesh.Trimesh(out.vertices, part, process=False))
        assert exact_distance(box.vertices, exact, pts).max() <= bound + 1e-9
    assert out.area_faces[out_groups == 1].sum() == pytest.approx(30.0 * 20.0, rel=1e-9)


def test_dense_meshes_in_slabs_give_the_same_result_on_any_thread_count():
    """From 200 k faces the first passes run in slabs of space, on every core: a curved surface with a curved
    group line (its top cap), on one thread and on two, gives the same mesh, within the bound, a closed 2-manifold."""
    ball = split_faces(sphere(20.0, 3), 4)  # 327 k faces
    groups = (ball.triangles_center[:, 2] > 12.0).astype(np.int64)
    one = remove(ball, 0.02, groups, threads=1)
    two = remove(ball, 0.02, groups, threads=2)
    np.testing.assert_array_equal(one[0].faces, two[0].faces)
    np.testing.assert_array_equal(one[1], two[1])
    np.testing.assert_array_equal(one[2], two[2])
    assert one[3] == two[3] and 0.0 < one[3] <= 0.02
    out, out_groups, _, bound = one
    assert len(out.faces) < 0.1 * len(ball.faces)
    assert_closed_manifold(out)
    assert_within(out, ball, bound)
    # The group line (a circle) moved along itself within the bound: each group's faces on its own.
    for g in (0, 1):
        pts = surface_samples(trimesh.Trimesh(out.vertices, out.faces[out_groups == g], process=False))
        assert exact_distance(ball.vertices, ball.faces[groups == g], pts).max() <= bound * (1 + 1e-9)


def test_a_valence_three_vertex_goes_unless_its_filling_is_a_face_already():
    """A tetrahedron's vertex has three faces; its filling would be the face behind it: nothing goes. The centre
    of a split triangle (three faces, flat) goes."""
    tet = trimesh.Trimesh([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
                          process=False)
    out, _, _, _ = remove(tet, 10.0)
    assert len(out.faces) == 4
    assert_closed_manifold(out)
    # A flat-bottomed pyramid whose base is split at its centre into three: the centre vertex goes.
    base = [[0, 0, 0], [2, 0, 0], [0, 2, 0]]
    pyramid = trimesh.Trimesh(base + [[0.6, 0.6, 0.0], [0.6, 0.6, 1.0]],
                              [[0, 3, 1], [1, 3, 2], [2, 3, 0], [0, 1, 4], [1, 2, 4], [2, 0, 4]], process=False)
    assert pyramid.is_watertight and pyramid.volume > 0
    out, _, sources, bound = remove(pyramid, 1e-6)
    assert len(out.faces) == 4 and 3 not in sources
    assert_closed_manifold(out)
    assert out.volume == pytest.approx(pyramid.volume, rel=1e-12)


def test_open_boundaries_and_bad_indices():
    plane = split_faces(trimesh.creation.box(extents=(10.0, 10.0, 1.0)), 2)
    top = plane.submesh([plane.triangles_center[:, 2] > 0.49], append=True)  # an open square, split
    out, _, _, _ = remove(top, 1e-3)
    # The boundary's vertices stay (an open edge has one face); the inside goes.
    from vesselcgal.topology import boundary_loops

    loop = boundary_loops(top)[0]
    assert len(boundary_loops(out)[0]) == len(loop)
    assert len(out.faces) < len(top.faces)
    with pytest.raises(ValueError, match="out of range"):
        load_native().remove_flat_vertices(np.zeros((3, 3)), np.array([[0, 1, 5]]), np.zeros(1, dtype=np.int64), 1.0)
    with pytest.raises(ValueError, match="one entry per face"):
        load_native().remove_flat_vertices(np.zeros((3, 3)), np.array([[0, 1, 2]]), np.zeros(2, dtype=np.int64), 1.0)
