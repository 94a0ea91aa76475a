import numpy as np
import pytest

from vesselcgal._native_loader import load_native
from shapes import sphere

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
