"""Analytic test shapes shared by the unit tests (millimetres, +z up)."""

from __future__ import annotations

import math

import manifold3d as mf
import numpy as np
import trimesh

from vesselcgal.volume import from_manifold

SEGMENTS = 128


def cylinder_cup(radius: float = 40.0, wall: float = 5.0, height: float = 100.0, floor: float = 5.0, max_edge: float = 4.0):
    """A straight cup: truth solid, shell S (outside + rim), inner band I, cavity faces.

    Returns
    -------
    dict with ``truth``, ``shell``, ``inner`` (band 15 mm below the rim),
    ``capacity_ml`` (polygonal, exact for the mesh), ``material_cm3``.
    """
    outer = mf.Manifold.cylinder(height, radius, radius, SEGMENTS)
    inner = mf.Manifold.cylinder(height, radius - wall, radius - wall, SEGMENTS).translate([0, 0, floor])
    truth = from_manifold(outer - inner)
    v, f = trimesh.remesh.subdivide_to_size(truth.vertices, truth.faces, max_edge=max_edge)
    truth = trimesh.Trimesh(v, f, process=True)
    c = truth.triangles_center
    r = np.linalg.norm(c[:, :2], axis=1)
    n = truth.face_normals
    inner_wall = (r < radius - wall / 2) & (np.abs(n[:, 2]) < 0.1)
    floor_face = (np.abs(c[:, 2] - floor) < 1e-6) & (n[:, 2] > 0.9)
    cavity = inner_wall | floor_face
    shell = truth.submesh([np.nonzero(~cavity)[0]], append=True)
    band = inner_wall & (c[:, 2] > height - 15.0)
    inner_patch = truth.submesh([np.nonzero(band)[0]], append=True)
    r_in = radius - wall
    polygon_area = 0.5 * SEGMENTS * r_in**2 * math.sin(2 * math.pi / SEGMENTS)
    return {
        "truth": truth,
        "shell": shell,
        "inner": inner_patch,
        "cavity_faces": cavity,
        "capacity_ml": polygon_area * (height - floor) / 1000.0,
        "material_cm3": truth.volume / 1000.0,
        "inner_radius": r_in,
        "floor": floor,
        "height": height,
        "polygon_area": polygon_area,
    }


def sphere(radius: float = 20.0, subdivisions: int = 5) -> trimesh.Trimesh:
    return trimesh.creation.icosphere(subdivisions, radius)


def split_faces(mesh: trimesh.Trimesh, levels: int) -> trimesh.Trimesh:
    """``mesh`` with every triangle split in four ``levels`` times: the same surface, scanner-like density."""
    for _ in range(levels):
        mesh = mesh.subdivide()
    return mesh


def shuffled(mesh: trimesh.Trimesh, rng: np.random.Generator) -> trimesh.Trimesh:
    """The same triangles with the vertices and the faces in a random order (as some scan files come)."""
    perm = rng.permutation(len(mesh.vertices))
    faces = np.argsort(perm)[np.asarray(mesh.faces)][rng.permutation(len(mesh.faces))]
    return trimesh.Trimesh(np.asarray(mesh.vertices)[perm], faces, process=False)


def jittered(mesh: trimesh.Trimesh, amplitude: float) -> trimesh.Trimesh:
    """``mesh`` with scanner-like noise (see :func:`vesselcgal.data.scan_noise`)."""
    from vesselcgal.data import scan_noise

    return scan_noise(mesh, amplitude)
