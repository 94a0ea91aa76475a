"""Field proxies of dense surfaces (vesselcgal.proxy): within a hundredth of a cell, S's groups kept apart."""

import numpy as np
import pytest
import trimesh

from vesselcgal.data import build_vessel
from shapes import split_faces
from vesselcgal.pipeline import check_inputs
from vesselcgal.proxy import PROXY_TOLERANCE_CELLS, simplified_groups
from vesselcgal.surface import exact_distance
from vesselcgal.topology import boundary_loops


@pytest.fixture(scope="module")
def dense_hull():
    v = build_vessel("mug_handle")
    s, i, e = (split_faces(m, 1) for m in (v.shell, v.inner, v.exterior))
    checked = check_inputs(s, i, e, target_volume_cm3=v.info["material_volume_cm3"], resolution=300)
    return checked.hull, checked.inputs


def test_dense_surfaces_get_proxies_far_below_a_cell(dense_hull):
    hull, inputs = dense_hull
    h = 0.4
    tol = PROXY_TOLERANCE_CELLS * h
    for name, exact in (("exterior_hull", hull.exterior_hull), ("shell_hull", hull.shell_hull)):
        proxy = hull.field_proxy(name, h)
        assert proxy is not None, name
        p = proxy.mesh
        assert len(p.faces) < 0.5 * len(exact.faces)
        assert p.is_watertight and p.is_winding_consistent
        # Its vertices are original ones or midpoints of its long edges (split for the inside tests, at
        # most 10 cells), on it; every original vertex is within about two tolerances of it.
        on_exact = exact_distance(exact.vertices, exact.faces, p.vertices)
        assert on_exact.max() < tol and np.mean(on_exact == 0.0) > 0.5
        assert p.edges_unique_length.max() <= 10 * h + 1e-9
        off = exact_distance(p.vertices, p.faces, exact.vertices)
        assert off.max() < 2.5 * tol and np.quantile(off, 0.99) < tol, name
        assert p.volume == pytest.approx(exact.volume, rel=1e-4)
    # The same proxy object for every stage that asks.
    assert hull.field_proxy("exterior_hull", h) is hull.field_proxy("exterior_hull", h)
    assert hull.field_surface("exterior_hull") is hull.field_proxy("exterior_hull", h)


def test_distance_surface_proxy_keeps_the_mouth_open(dense_hull):
    """D_E's surface is E plus the caps of removed parts: its proxy stays open where S's openings are."""
    hull, inputs = dense_hull
    h = 0.4
    ds = hull.field_proxy("distance_surface", h).mesh
    ds.remove_unreferenced_vertices()
    loops = boundary_loops(ds)
    assert len(loops) == len(inputs.shell_loops) == 1
    rim = np.asarray(inputs.exterior.vertices)[inputs.exterior_loops[0]]
    # The proxy's rim is a subset of E's rim vertices, and E's rim lies on it.
    d = exact_distance(hull.exterior_hull.vertices, hull.exterior_hull.faces, ds.vertices[loops[0]])
    assert d.max() == 0.0
    from scipy.spatial import cKDTree

    assert cKDTree(rim).query(ds.vertices[loops[0]])[0].max() < 1e-9
    shell = hull.field_proxy("shell", h).mesh
    shell.remove_unreferenced_vertices()
    assert len(boundary_loops(shell)) == 1


def test_inner_patches_get_a_proxy_from_ten_thousand_faces(dense_hull):
    """I split once (15.9 k faces) is simplified for the constraint fields; its boundary stays on I's."""
    hull, inputs = dense_hull
    inner = inputs.inner
    proxy = hull.inner_proxy(inner, 0.4)
    assert proxy is not None and len(proxy.faces) < 0.5 * len(inner.faces)
    assert exact_distance(inner.vertices, inner.faces, proxy.vertices).max() == 0.0
    assert len(boundary_loops(proxy)) == len(boundary_loops(inner))


def test_a_flat_patch_simplifies_although_its_cap_lies_on_it():
    """A planar loop's fan lies on a flat patch, face against face: raised, it lets the patch simplify."""
    from vesselcgal.proxy import open_surface_proxy

    # A flat floor (a disc in z = 0) and a cylinder wall (open at both ends), split to scanner density.
    floor = trimesh.creation.cylinder(radius=20.0, height=1.0, sections=64)
    floor = trimesh.Trimesh(floor.vertices, floor.faces[floor.triangles_center[:, 2] < -0.49], process=False)
    floor.remove_unreferenced_vertices()
    floor.vertices[:, 2] = 0.0
    floor = split_faces(floor, 4)
    assert len(floor.faces) > 10_000
    tol = 0.002
    made = open_surface_proxy(floor, tol / PROXY_TOLERANCE_CELLS)
    assert made is not None and made.smoothed_mm == 0.0
    proxy = made.mesh
    # Before the fan was raised manifold3d kept nearly every face of such a floor.
    assert proxy is not None and len(proxy.faces) < 0.05 * len(floor.faces)
    assert exact_distance(proxy.vertices, proxy.faces, floor.vertices).max() < tol
    assert exact_distance(floor.vertices, floor.faces, proxy.vertices).max() == 0.0
    assert len(boundary_loops(proxy)) == 1
    assert np.allclose(proxy.face_normals, floor.face_normals[0])  # its orientation is the patch's


def test_light_surfaces_are_measured_exactly():
    v = build_vessel("mug_handle")
    checked = check_inputs(v.shell, v.inner, v.exterior, target_volume_cm3=v.info["material_volume_cm3"], resolution=300)
    hull = checked.hull
    assert hull.inner_proxy(checked.inputs.inner, 0.4) is None  # 4 k faces
    for name in ("exterior_hull", "distance_surface", "shell_hull", "shell"):
        assert hull.field_proxy(name, 0.4) is None
    assert hull.field_surface("exterior_hull", 0.4) is hull.surface("exterior_hull")


def test_a_rough_surface_that_hardly_simplifies_keeps_its_exact_form():
    """Noise far above the tolerance: no proxy is worth having (simplify returns nearly every face)."""
    rng = np.random.default_rng(7)
    sphere = trimesh.creation.icosphere(6, 40.0)  # 82k faces
    sphere.vertices += rng.normal(scale=0.05, size=sphere.vertices.shape)
    proxy, groups = simplified_groups(sphere, np.zeros(len(sphere.faces), np.int64), 0.002)
    assert len(proxy.faces) > 0.5 * len(sphere.faces)
    assert set(np.unique(groups)) == {0}


def test_flat_edges_tell_a_noisy_scan_from_a_subdivided_one(monkeypatch):
    """A scan whose noise is far above the tolerance is never simplified as it is (it goes to the rough
    proxy); a subdivided one is."""
    import vesselcgal.proxy as proxy_module
    from vesselcgal.proxy import PROXY_MIN_FLAT_EDGES, closed_surface_proxy, flat_edge_fraction

    once = split_faces(trimesh.creation.icosphere(5, 40.0), 1)  # 82 k faces
    # Half its edges lie inside the original faces, in their planes; the other half bend with the sphere.
    assert 0.45 < flat_edge_fraction(once, 0.002) < 0.55
    twice = split_faces(trimesh.creation.icosphere(4, 40.0), 2)  # 82 k faces, three quarters of the edges flat
    assert 0.7 < flat_edge_fraction(twice, 0.002) < 0.8
    rough = twice.copy()
    rough.vertices += np.random.default_rng(7).normal(scale=0.02, size=rough.vertices.shape)
    assert flat_edge_fraction(rough, 0.002) < 0.5 * PROXY_MIN_FLAT_EDGES
    asked = []
    real = proxy_module.simplified_groups
    monkeypatch.setattr(proxy_module, "simplified_groups", lambda *a: asked.append(1) or real(*a))
    groups = np.zeros(len(twice.faces), np.int64)
    spacing = 0.002 / proxy_module.PROXY_TOLERANCE_CELLS
    monkeypatch.setattr(proxy_module, "rough_proxy", lambda *a: asked.append("rough"))
    assert closed_surface_proxy(rough, groups, spacing) is None and asked == ["rough"]
    made = closed_surface_proxy(twice, groups, spacing)
    assert asked == ["rough", 1] and made is not None and len(made.mesh.faces) < 0.1 * len(twice.faces)
    assert made.smoothed_mm == 0.0 and made.bound_mm == proxy_module.FLAT_REMOVAL_SHARE * 0.002


def test_proxies_are_within_a_strict_bound_with_every_face_on_its_own_group(dense_hull):
    """The simplification's bound is strict (FLAT_REMOVAL_SHARE of the tolerance, both ways), every proxy face
    lies on faces of its own group, and the proxy is a closed 2-manifold of a fraction of the faces."""
    import vesselcgal.proxy as proxy_mod

    hull, _ = dense_hull
    tol = PROXY_TOLERANCE_CELLS * 0.4
    mesh, groups = hull.exterior_hull, hull.exterior_hull_groups
    proxy, proxy_groups = simplified_groups(mesh, groups, tol)
    assert len(proxy.faces) < 0.25 * len(mesh.faces)  # the light hull it was split from has 25 k
    assert proxy.is_watertight and proxy.is_winding_consistent
    bound = proxy_mod.FLAT_REMOVAL_SHARE * tol
    assert exact_distance(mesh.vertices, mesh.faces, proxy.vertices).max() == 0.0
    assert exact_distance(proxy.vertices, proxy.faces, mesh.vertices).max() <= bound
    for g in np.unique(groups):
        part = proxy.faces[proxy_groups == g]
        centres = proxy.vertices[part].mean(axis=1)
        assert exact_distance(mesh.vertices, mesh.faces[groups == g], centres).max() <= bound, g
    assert proxy.volume == pytest.approx(mesh.volume, rel=1e-6)


@pytest.mark.slow
def test_a_rough_dense_surface_gets_a_proxy_within_its_stated_bound():
    """mug_handle split twice with ±0.05 mm of noise (r = 300: 0.12 cell) hardly simplifies within the strict
    tolerance: its capped E is smoothed (each vertex within the budget) and simplified, and the proxy is
    within the bound it states both ways (every proxy vertex near the surface, every surface vertex near the
    proxy), a closed 2-manifold of at most half the faces, its volume the surface's within the bound."""
    import vesselcgal.proxy as proxy_mod
    from vesselcgal.data import scan_noise

    v = build_vessel("mug_handle")
    s, i, e = (scan_noise(split_faces(m, 2), 0.05) for m in (v.shell, v.inner, v.exterior))
    checked = check_inputs(s, i, e, target_volume_cm3=v.info["material_volume_cm3"], resolution=300)
    hull, h = checked.hull, checked.grid.spacing
    made = proxy_mod.closed_surface_proxy(hull.exterior_hull, hull.exterior_hull_groups, h)
    assert made is not None and 0.0 < made.smoothed_mm <= proxy_mod.ROUGH_BUDGETS_CELLS[-1] * h * (1 + 1e-12)
    # At most the largest budget's: its smoothing and the simplification's share of it.
    assert made.bound_mm <= proxy_mod.ROUGH_BUDGETS_CELLS[-1] * (1 + proxy_mod.ROUGH_FLAT_REMOVAL_SHARE) * h
    exact, proxy = hull.exterior_hull, made.mesh
    assert len(proxy.faces) <= 0.5 * len(exact.faces)
    assert proxy.is_watertight and proxy.is_winding_consistent
    assert exact_distance(exact.vertices, exact.faces, proxy.vertices).max() <= made.bound_mm
    assert exact_distance(proxy.vertices, proxy.faces, exact.vertices).max() <= made.bound_mm
    assert abs(proxy.volume - exact.volume) <= made.bound_mm * exact.area
    # The report states it: the fields measured the proxy, within its bound.
    assert hull.field_proxy("exterior_hull", h) is not None
    assert hull.field_proxy_bound("exterior_hull", h) == made.bound_mm
    assert hull.proxy_report()["bound_mm"] >= made.bound_mm and hull.proxy_report()["smoothed_mm"]



def test_a_rough_rim_smooths_along_itself():
    """A rough tube's open ends (boundaries) and the line where its halves (two groups) meet smooth along
    themselves, each vertex within the budget: a scan's rim is as rough as its faces. The tube's wall,
    split fine and roughened by ±0.1 mm along its normals."""
    from vesselcgal.data import scan_noise
    from vesselcgal.proxy import smoothed_within

    tube = trimesh.creation.cylinder(radius=40.0, height=60.0, sections=128)
    tube = trimesh.Trimesh(tube.vertices, tube.faces[np.abs(tube.face_normals[:, 2]) < 0.5], process=False)
    tube.remove_unreferenced_vertices()
    for _ in range(3):
        tube = tube.subdivide()
    rough = scan_noise(tube, 0.1)
    groups = (rough.triangles_center[:, 2] < 0.0).astype(np.int64)
    budget = 0.2
    smooth, moved = smoothed_within(rough, groups, budget)
    v0, v1 = np.asarray(rough.vertices), np.asarray(smooth.vertices)
    assert moved <= budget + 1e-12 and np.linalg.norm(v1 - v0, axis=1).max() <= budget + 1e-12

    def spread(v):  # how far the radii of a circle's points spread (their standard deviation)
        return float(np.std(np.linalg.norm(v[:, :2], axis=1)))

    loops = boundary_loops(rough)
    assert len(loops) == 2
    for loop in loops:
        assert spread(v1[loop]) <= 0.3 * spread(v0[loop]), (spread(v0[loop]), spread(v1[loop]))
    on_line = np.flatnonzero(np.abs(tube.vertices[:, 2]) < 1e-9)
    assert len(on_line) >= 128
    assert spread(v1[on_line]) <= 0.3 * spread(v0[on_line]), (spread(v0[on_line]), spread(v1[on_line]))


def test_inner_patches_at_a_moved_rim_count_as_inside_within_the_bound():
    """I meets S at the mouth, where a rough proxy's rim moved within its bound: I's vertices outside the
    proxied hull by less than the bound count as inside it; farther, I is reported outside S."""
    from vesselcgal.errors import BadInputError
    from vesselcgal.inputs import orient_inner_patches
    from vesselcgal.surface import Surface

    ball = trimesh.creation.icosphere(subdivisions=4, radius=50.0)
    hull = Surface(ball, closed=True)
    cap = ball.triangles_center[:, 2] > 0.0
    inner = trimesh.Trimesh(ball.vertices * (50.05 / 50.0), ball.faces[cap], process=False)  # 0.05 mm outside
    inner.remove_unreferenced_vertices()
    wall = Surface(trimesh.creation.icosphere(subdivisions=4, radius=60.0), closed=False)
    assert len(orient_inner_patches(inner, wall, hull, 1.0, [], bound=0.1).faces) == len(inner.faces)
    with pytest.raises(BadInputError, match="not inside the shell"):
        orient_inner_patches(inner, wall, hull, 1.0, [], bound=0.0)
