"""Distance field, inside mask, offset (Eq. 2) and constraints (Eq. 3) on analytic shapes."""

import numpy as np
import pytest
import trimesh

from vesselcgal.stages.constraints import apply_constraints, extrude_patch, signed_distance_in_box
from vesselcgal.stages.distance import exact_distance, sample_surface, voxel_distance
from vesselcgal.grid import Grid
from vesselcgal.stages.inside import parity_inside
from vesselcgal.stages.offset import offset_field
from shapes import sphere


@pytest.fixture(scope="module")
def ball():
    m = sphere(20.0, 5)
    g = Grid.around(m.bounds[0], m.bounds[1], 64, 4)
    r = np.linalg.norm(g.all_points(), axis=1).reshape(g.shape)
    return m, g, r


def test_voxel_distance_is_subvoxel_accurate(ball):
    m, g, r = ball
    d = voxel_distance(m.vertices, m.faces, g)
    err = np.abs(d - np.abs(r - 20.0)) / g.spacing
    assert err.mean() < 0.05
    assert err.max() < 0.5


def test_exact_distance_agrees_with_voxel_distance(ball):
    m, g, r = ball
    pts = g.all_points()[::97]
    d = exact_distance(m.vertices, m.faces, pts)
    assert np.abs(d - np.abs(np.linalg.norm(pts, axis=1) - 20.0)).max() < 0.01


def test_sample_surface_covers_long_thin_triangles():
    v = np.array([[0, 0, 0], [100, 0, 0], [0, 2, 0]], float)
    pts = sample_surface(v, np.array([[0, 1, 2]]), 0.5)
    # Every point of the triangle is within the spacing of a sample, without oversampling.
    probe = np.array([[50, 0.9, 0], [99, 0.01, 0], [1, 1.9, 0]])
    dmin = np.linalg.norm(probe[:, None] - pts[None], axis=2).min(axis=1)
    assert dmin.max() < 0.5
    assert len(pts) < 2000


def test_parity_inside_matches_the_ball(ball):
    m, g, r = ball
    inside = parity_inside(m.vertices, m.faces, g)
    wrong = inside != (r < 20.0)
    # Only nodes within the facets' sag (~6e-3 mm at r = 20) may differ.
    assert np.all(np.abs(r[wrong] - 20.0) < 1e-2)


def test_offset_field_is_eq2():
    d = np.array([0.0, 1.0, 2.0, 3.0, 5.0])
    out = offset_field(d, 2.0)
    assert np.allclose(out, np.abs(d - 1.0) - 1.0)
    assert np.all(out[1:2] < 0) and out[3] > 0
    with pytest.raises(ValueError):
        offset_field(d, 0.0)


def test_extrude_patch_makes_closed_prism():
    patch = trimesh.creation.box([10, 10, 1])
    top = patch.submesh([np.nonzero(patch.face_normals[:, 2] > 0.9)[0]], append=True)
    solid = extrude_patch(top.vertices, top.faces, np.tile([0, 0, 1.0], (len(top.vertices), 1)), 3.0)
    assert solid.is_watertight
    assert solid.volume == pytest.approx(300.0)
    solid_down = extrude_patch(top.vertices, top.faces, np.tile([0, 0, 1.0], (len(top.vertices), 1)), -2.0)
    assert solid_down.volume == pytest.approx(200.0)


def test_signed_distance_and_eq3():
    box = trimesh.creation.box([10, 10, 10])
    g = Grid.around(np.array([-10, -10, -10.0]), np.array([10, 10, 10.0]), 40, 2)
    sub, sdf = signed_distance_in_box(box, g)
    pts = g.all_points().reshape(g.shape + (3,))[sub]
    inside = np.all(np.abs(pts) < 5, axis=-1)
    assert np.all(sdf[inside] < 0) and np.all(sdf[~inside] >= 0)
    d = np.full(g.shape, 1.0)
    carved = apply_constraints(d, None, (sub, sdf))
    assert np.all(carved[sub][inside] > 0)
    merged = apply_constraints(d, (sub, sdf), None)
    assert np.all(merged[sub][inside] < 0)
    assert np.all(merged[sub][~inside] <= 1.0)


def test_parity_agrees_with_cgal_on_edge_on_walls(scans_dir):
    """Regression: rays along z grazing the near-vertical band of a scanned mug's I_in
    were counted inconsistently, carving holes through the wall (room_essentials mug)."""
    from vesselcgal._native_loader import load_native
    from vesselcgal.stages.constraints import inner_patch_normals
    from vesselcgal.prepare import cut_interior

    mesh = trimesh.load(scans_dir / "room_essentials_mug_closed_scan.ply", process=False)
    mesh.merge_vertices()
    band = cut_interior(mesh).inner
    solid = extrude_patch(band.vertices, band.faces, inner_patch_normals(band), 5.85)
    g = Grid.around(solid.bounds[0] - 3, solid.bounds[1] + 3, 100, 2)
    ours = parity_inside(solid.vertices, solid.faces, g)
    cgal = load_native().points_inside(solid.vertices, solid.faces, g.all_points()).reshape(g.shape)
    assert ours.sum() > 1000
    assert np.array_equal(ours, cgal)
