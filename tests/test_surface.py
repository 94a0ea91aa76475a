"""vesselcgal.surface: one tree per surface, built on first use, shared; exact distances."""

import numpy as np
import pytest
import trimesh

from shapes import sphere
from vesselcgal.surface import Surface, build_concurrently


def brute_force_distance(tris: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Distance from each point (n, 3) to the nearest of the triangles (m, 3, 3), by numpy.

    Per triangle: the distance to its plane where the foot lies inside it, else to its nearest edge.
    """
    a, b, c = (tris[:, i][None] for i in range(3))
    p = q[:, None, :]
    n = np.cross(b - a, c - a)
    n = n / np.linalg.norm(n, axis=2, keepdims=True)
    h = np.einsum("...k,...k->...", p - a, n)
    foot = p - h[..., None] * n
    inside = np.ones(h.shape, dtype=bool)
    best = np.full(h.shape, np.inf)
    for s, e in ((a, b), (b, c), (c, a)):
        inside &= np.einsum("...k,...k->...", np.cross(e - s, foot - s), n) >= 0
        t = np.clip(np.einsum("...k,...k->...", p - s, e - s) / np.einsum("...k,...k->...", e - s, e - s), 0, 1)
        best = np.minimum(best, np.linalg.norm(p - (s + (e - s) * t[..., None]), axis=2))
    return np.where(inside, np.abs(h), best).min(axis=1)


def test_distances_match_brute_force_on_a_dense_noisy_mesh():
    # Small, skewed, slanted triangles: the search skips most of them by its lower bound.
    m = sphere(10.0, 3)
    rng = np.random.default_rng(3)
    m = trimesh.Trimesh(m.vertices + rng.normal(0, 0.3, m.vertices.shape), m.faces, process=False)
    q = np.concatenate([rng.uniform(-14, 14, (1500, 3)), m.vertices[:300] + 1e-9, m.triangles_center[:300]])
    d = Surface(m, closed=False).distances(q)
    assert np.abs(d - brute_force_distance(m.triangles, q)).max() < 1e-9


def test_trees_are_built_on_first_use_and_once():
    s = Surface(sphere(10.0, 2), closed=True)
    assert s._tree is None and s._side is None
    q = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 20.0]])
    assert s.inside(q).tolist() == [True, False]
    assert s._tree is None  # an inside test needs no distance tree
    tree = s.tree
    assert s.tree is tree
    assert np.allclose(s.signed_distances(q), [-10.0, 10.0], atol=0.3)  # facets sag
    assert Surface(sphere(10.0, 2), closed=False).side is None


def test_concurrent_builds_give_the_same_trees():
    meshes = [sphere(10.0, 4), sphere(5.0, 3), sphere(20.0, 2)]
    q = np.random.default_rng(4).uniform(-25, 25, (3000, 3))
    seq = [Surface(m, closed=True) for m in meshes]
    par = [Surface(m, closed=True) for m in meshes]
    build_concurrently([(s, what) for s in par for what in ("tree", "side")])
    assert all(s._tree is not None and s._side is not None for s in par)
    for a, b in zip(seq, par):
        assert np.array_equal(a.distances(q), b.distances(q))
        assert np.array_equal(a.inside(q), b.inside(q))


def test_open_surface_has_no_inside_test_and_build_skips_it():
    s = Surface(sphere(10.0, 2), closed=False)
    build_concurrently([(s, "side"), (s, "tree")])
    assert s._side is None and s._tree is not None


def test_capped_surfaces_share_one_surface_per_mesh():
    from vesselcgal.data import build_vessel
    from vesselcgal.inputs import capped_surfaces, prepare_inputs

    v = build_vessel("cylinder_cup")
    inputs = prepare_inputs(v.shell, v.inner, v.exterior)
    hull = capped_surfaces(inputs, "cgal")
    assert hull.surface("distance_surface") is hull.surface("distance_surface")
    assert hull.surface("exterior_hull").closed and not hull.surface("opening_caps").closed
    with pytest.raises(KeyError, match="no capped surface"):
        hull.surface("shell")
