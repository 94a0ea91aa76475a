"""The input cleaning of ``vesselcgal.io.load_mesh`` against trimesh's own steps."""

import numpy as np
import pytest
import trimesh

from vesselcgal.io import load_mesh, merged_vertices, without_unreferenced_vertices
from shapes import cylinder_cup


def _trimesh_cleaning(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    """What load_mesh promises, done by trimesh's own methods."""
    out = trimesh.Trimesh(np.array(mesh.vertices, dtype=np.float64), np.array(mesh.faces, dtype=np.int64),
                          process=False)
    out.merge_vertices(digits_vertex=9)
    out.update_faces(out.nondegenerate_faces(height=1e-12))
    out.update_faces(out.unique_faces())
    out.remove_unreferenced_vertices()
    return out


def _messy(mesh: trimesh.Trimesh, seed: int = 0) -> trimesh.Trimesh:
    """A soup with near-duplicate and unused vertices, degenerate and repeated faces."""
    rng = np.random.default_rng(seed)
    v = np.asarray(mesh.vertices)[np.asarray(mesh.faces)].reshape(-1, 3)
    v = v + rng.choice([0.0, 2e-10, -3e-10], size=v.shape)  # equal once rounded to 9 decimals, mostly
    f = np.arange(len(v)).reshape(-1, 3)
    extra = f[rng.integers(0, len(f), 40)].copy()
    extra[:10, 2] = extra[:10, 1]  # a repeated corner
    f = np.vstack([f, extra, extra[::-1, ::-1], f[:5, [1, 2, 0]]])
    v = np.vstack([v, [[1e3, 1e3, 1e3], [v[0, 0], v[0, 1], v[0, 2] + 1e-13]]])  # unused vertices
    return trimesh.Trimesh(v, f[rng.permutation(len(f))], process=False)


@pytest.mark.parametrize("seed", [0, 1])
def test_load_mesh_cleans_like_trimesh(seed):
    cup = cylinder_cup(max_edge=10)
    for mesh in (cup["shell"], _messy(cup["shell"], seed), _messy(cup["inner"], seed)):
        before = np.array(mesh.vertices), np.array(mesh.faces)
        cleaning: list[str] = []
        got = load_mesh(mesh, what="shell S", cleaning=cleaning)
        want = _trimesh_cleaning(mesh)
        assert got.vertices.dtype == np.float64 and got.faces.dtype == np.int64
        assert np.array_equal(got.vertices, want.vertices) and np.array_equal(got.faces, want.faces)
        # The caller's mesh is read, never written.
        assert np.array_equal(before[0], mesh.vertices) and np.array_equal(before[1], mesh.faces)
        if mesh is not cup["shell"]:
            assert any("merged" in c for c in cleaning) and any("dropped" in c for c in cleaning)


def test_merged_vertices_and_unreferenced_match_trimesh():
    mesh = _messy(cylinder_cup(max_edge=10)["shell"], 2)
    keep, inverse = merged_vertices(mesh.vertices, mesh.faces, digits=9)
    want = mesh.copy()
    want.merge_vertices(digits_vertex=9)
    assert np.array_equal(np.asarray(mesh.vertices)[keep], want.vertices)
    assert np.array_equal(inverse[mesh.faces], want.faces)
    v = np.vstack([want.vertices, [[5.0, 5.0, 5.0]]])[::-1].copy()
    f = (len(v) - 1 - np.asarray(want.faces))[:-3]
    ref = trimesh.Trimesh(v, f, process=False)
    ref.remove_unreferenced_vertices()
    got_v, got_f = without_unreferenced_vertices(v, f)
    assert np.array_equal(got_v, ref.vertices) and np.array_equal(got_f, ref.faces)


def test_unique_faces_keep_the_first_of_each_set_like_trimesh():
    from vesselcgal.io import _unique_faces_by_sort, unique_faces

    rng = np.random.default_rng(5)
    f = rng.integers(0, 40, size=(3000, 3))  # many repeats, in every corner order, and repeated corners
    f = np.vstack([f, f[:500, [2, 0, 1]], f[:300, ::-1]])[rng.permutation(3800)]
    want = np.zeros(len(f), dtype=bool)
    want[trimesh.Trimesh(rng.normal(size=(40, 3)), f, process=False).unique_faces()] = True
    assert np.array_equal(unique_faces(f), want) and np.array_equal(_unique_faces_by_sort(f), want)


def test_canonical_order_is_numpys_stable_lexsorts():
    """The native canonical order is the numpy one it replaced, ties (equal points, repeated faces, -0.0) included."""
    from vesselcgal.io import canonical_order

    base = trimesh.creation.icosphere(4)
    v = np.vstack([base.vertices, base.vertices[:50]])  # coincident points: ties by index
    v[0], v[1] = 0.0, -0.0
    f = np.vstack([base.faces, base.faces[:20], len(base.vertices) + np.arange(3)[None]])
    mesh = trimesh.Trimesh(v, f, process=False)
    order = np.lexsort((v[:, 2], v[:, 1], v[:, 0]))
    rank = np.empty(len(v), dtype=np.int64)
    rank[order] = np.arange(len(v))
    g = rank[f]
    g = np.take_along_axis(g, (np.argmin(g, axis=1)[:, None] + np.arange(3)[None, :]) % 3, axis=1)
    g = g[np.lexsort((g[:, 2], g[:, 1], g[:, 0]))]
    out = canonical_order(mesh)
    assert np.array_equal(out.vertices, v[order]) and np.array_equal(out.faces, g)
    # The same on two threads as on one (the halves are merged).
    from vesselcgal._native_loader import load_native

    big = trimesh.creation.icosphere(7)
    one = load_native().canonical_order(np.asarray(big.vertices), np.asarray(big.faces, dtype=np.int64), 1)
    two = load_native().canonical_order(np.asarray(big.vertices), np.asarray(big.faces, dtype=np.int64), 2)
    assert all(np.array_equal(a, b) for a, b in zip(one, two))
