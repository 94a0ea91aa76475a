"""Wall offset of the exterior's distance field (paper Eq. 2)."""

from __future__ import annotations

import math

import numpy as np

from ..errors import BadInputError
from ..topology import prime_face_adjacency


def offset_field(distance_e: np.ndarray, k: float | np.ndarray) -> np.ndarray:
    """D(k) = |D_E - k/2| - k/2: negative inside a wall of thickness k around E.

    Parameters
    ----------
    distance_e : array of float
        Unsigned distance to the exterior E (mm), any shape.
    k : float or array of float
        Wall offset (mm), > 0: one number (the paper's), or one per point of
        ``distance_e`` (broadcast; a thickness model, :mod:`.thickness`).
    """
    if not np.all(np.asarray(k) > 0):
        raise BadInputError(f"wall offset k must be > 0, got {np.min(k)}")
    half = 0.5 * k
    return np.abs(distance_e - half) - half


def steiner_offset(exterior, target_mm3: float, fixed_mm3: float = 0.0) -> tuple[float, float]:
    """A first guess of the wall offset k and of dV/dk there, from Steiner's formula.

    A wall of thickness k inside a surface of area A and total mean curvature
    M holds about A k - M k² (the parallel-body volume, exact for a sphere up
    to the k³ term). The solid parts outside E's enclosure (a stem, handles)
    add ``fixed_mm3`` whatever k is. The guess lands within a few tenths of a
    cell on the generated vessels, so the solver's first field usually covers
    the root.

    Parameters
    ----------
    exterior : trimesh.Trimesh
        E, outward normals, mm.
    target_mm3 : float
        Target material volume, mm³.
    fixed_mm3 : float
        Material that does not depend on k (hull volume minus B_inner's), mm³.

    Returns
    -------
    k_mm, slope_mm2 : float
        The guess and dV/dk at it (> 0).
    """

    area = float(exterior.area)
    wall = max(float(target_mm3) - float(fixed_mm3), 1e-9 * float(target_mm3))
    prime_face_adjacency(exterior)  # trimesh's adjacency from E's cached edge topology
    adj = np.asarray(exterior.face_adjacency_edges)
    v = np.asarray(exterior.vertices)
    length = np.linalg.norm(v[adj[:, 0]] - v[adj[:, 1]], axis=1)
    # Total mean curvature of a polyhedral surface: half the sum of edge length × signed dihedral angle.
    sign = np.where(np.asarray(exterior.face_adjacency_convex), 1.0, -1.0)
    curvature = 0.5 * float(np.sum(length * np.asarray(exterior.face_adjacency_angles) * sign))
    k = wall / area
    disc = area * area - 4.0 * curvature * wall
    if curvature > 0 and disc > 0:
        k = (area - math.sqrt(disc)) / (2.0 * curvature)
    slope = max(area - 2.0 * curvature * k, 0.2 * area)
    return k, slope
