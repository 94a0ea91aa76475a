"""What vesselcgal.memo relies on in trimesh: a value kept on a mesh is gone once its vertices or faces change."""

from __future__ import annotations

import numpy as np
import trimesh

from vesselcgal.memo import cached_on, cached_value, forget, keep_on, prime_trimesh, trimesh_cached


def _box() -> trimesh.Trimesh:
    return trimesh.creation.box()


def test_cached_on_computes_once_per_state():
    mesh = _box()
    calls = []
    assert cached_on(mesh, "x", lambda: calls.append(1) or 41) == 41
    assert cached_on(mesh, "x", lambda: calls.append(1) or 42) == 41
    assert calls == [1]
    assert cached_value(mesh, "x") == 41


def test_a_change_of_vertices_drops_what_was_kept():
    mesh = _box()
    keep_on(mesh, "x", "old")
    mesh.vertices = mesh.vertices * 2.0
    assert cached_value(mesh, "x") is None
    keep_on(mesh, "x", "old")
    mesh.vertices[0] += 0.5  # in place, too: trimesh hashes the array
    assert cached_value(mesh, "x") is None


def test_a_change_of_faces_drops_what_was_kept():
    mesh = _box()
    keep_on(mesh, "x", "old")
    mesh.faces = mesh.faces[:, ::-1]
    assert cached_value(mesh, "x") is None
    keep_on(mesh, "x", "old")
    mesh.update_faces(np.arange(len(mesh.faces)) > 0)
    assert cached_value(mesh, "x") is None


def test_a_copy_starts_without_what_was_kept_or_keeps_it_for_the_same_state():
    mesh = _box()
    keep_on(mesh, "x", "kept")
    other = trimesh.Trimesh(mesh.vertices.copy(), mesh.faces.copy(), process=False)
    assert cached_value(other, "x") is None


def test_forget_drops_everything():
    mesh = _box()
    keep_on(mesh, "x", 1)
    _ = mesh.face_adjacency
    forget(mesh)
    assert cached_value(mesh, "x") is None
    assert trimesh_cached(mesh, "face_adjacency") is None


def test_trimesh_properties_are_read_and_primed_for_the_current_state():
    mesh = _box()
    assert trimesh_cached(mesh, "face_adjacency") is None
    truth = mesh.face_adjacency.copy()
    assert np.array_equal(trimesh_cached(mesh, "face_adjacency"), truth)
    mesh.vertices = mesh.vertices + 1.0
    assert trimesh_cached(mesh, "face_adjacency") is None  # computed for the old state: not returned
    primed = np.array([[0, 1]])
    prime_trimesh(mesh, face_adjacency=primed)
    assert np.array_equal(mesh.face_adjacency, primed)  # trimesh's own property reads the primed value
