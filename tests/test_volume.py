"""vesselcgal.volume: array helpers equal to the library routines they replace."""

import numpy as np
import trimesh

from vesselcgal.volume import face_areas


def test_face_areas_equal_trimesh_bit_for_bit():
    m = trimesh.creation.icosphere(4, 10.0)
    v = np.asarray(m.vertices) * [1.0, 2.5, 0.7] + np.random.default_rng(2).normal(scale=0.3, size=m.vertices.shape)
    mesh = trimesh.Trimesh(v + [1e3, -2e2, 5.0], m.faces, process=False)
    assert np.array_equal(face_areas(mesh.vertices, mesh.faces), mesh.area_faces)
