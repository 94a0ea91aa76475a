"""vesselcgal.volume: array helpers equal to the library routines they replace."""

import numpy as np
import trimesh

from vesselcgal.volume import face_areas


def test_face_areas_equal_trimesh_bit_for_bit():
    m = trimesh.creation.icosphere(4, 10.0)
    v = np.asarray(m.vertices) * [1.0, 2.5, 0.7] + np.random.default_rng(2).normal(scale=0.3, size=m.vertices.shape)
    mesh = trimesh.Trimesh(v + [1e3, -2e2, 5.0], m.faces, process=False)
    assert np.array_equal(face_areas(mesh.vertices, mesh.faces), mesh.area_faces)


def test_signed_volume_is_trimesh_volume_and_signed():
    import pytest

    from vesselcgal.volume import signed_volume, signed_volume_of

    m = trimesh.creation.icosphere(4, 10.0)
    v = np.asarray(m.vertices) * [1.0, 2.5, 0.7] + np.random.default_rng(3).normal(scale=0.2, size=m.vertices.shape)
    mesh = trimesh.Trimesh(v + [1e4, -2e3, 5.0], m.faces, process=False)  # far from the origin
    assert signed_volume(mesh) == pytest.approx(mesh.volume, rel=1e-12)
    assert signed_volume_of(mesh.vertices, np.asarray(mesh.faces)[:, ::-1]) == pytest.approx(-mesh.volume, rel=1e-12)
    assert signed_volume_of(mesh.vertices, np.zeros((0, 3), dtype=np.int64)) == 0.0
    with pytest.raises(ValueError, match="out of range"):
        signed_volume_of(mesh.vertices, np.array([[0, 1, len(mesh.vertices)]]))
