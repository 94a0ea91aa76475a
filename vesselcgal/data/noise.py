"""Scanner-like noise for generated vessels: every vertex moved as a function of its position.

A real scan's surface is rough at the scale of its triangles; a generated
vessel's is not. :func:`scan_noise` moves each vertex by up to ``amplitude``
per axis, by a hash of its exact coordinates, so that S and an E cut from it
(which share vertex positions) are moved alike and stay one surface, and the
same input gives the same noise on every machine (integer arithmetic only).
"""

from __future__ import annotations

import numpy as np
import trimesh


def _position_fractions(v: np.ndarray, n: int) -> np.ndarray:
    """(V, n) fractions in [0, 1), each a hash of the vertex's exact coordinates (the same on every machine)."""
    b = (v + 0.0).view(np.uint64).reshape(-1, 3)  # + 0.0: -0.0 and 0.0 alike
    h = (b[:, 0] * np.uint64(0x9E3779B97F4A7C15)) ^ (b[:, 1] * np.uint64(0xC2B2AE3D27D4EB4F)) ^ (b[:, 2] * np.uint64(0x165667B19E3779F9))
    out = np.empty((len(v), n))
    for k in range(n):
        # splitmix64's finaliser: one independent 53-bit fraction per column.
        h = h ^ (h >> np.uint64(29))
        h = h * np.uint64(0xBF58476D1CE4E5B9)
        h = h ^ (h >> np.uint64(32))
        out[:, k] = (h >> np.uint64(11)).astype(np.float64) / float(1 << 53)
    return out


def scan_noise(mesh: trimesh.Trimesh, amplitude: float) -> trimesh.Trimesh:
    """``mesh`` with every vertex moved by up to ``amplitude`` (mesh units) per axis, by its position."""
    v = np.ascontiguousarray(mesh.vertices, dtype=np.float64)
    out = v + (_position_fractions(v, 3) * 2.0 - 1.0) * amplitude
    return trimesh.Trimesh(out, np.asarray(mesh.faces), process=False)


#: Directions and phases of the waves of :func:`scan_waviness` (fixed: the same field on every call).
_WAVES = np.array([[0.58, 0.41, 0.70, 0.3], [-0.66, 0.74, 0.12, 1.9], [0.21, -0.35, 0.91, 4.1],
                   [0.80, 0.15, -0.58, 2.7], [-0.12, -0.88, 0.46, 5.3], [0.47, 0.62, -0.63, 0.9]])


def scan_waviness(mesh: trimesh.Trimesh, amplitude: float, wavelength: float = 5.0) -> trimesh.Trimesh:
    """``mesh`` moved by a smooth field of up to ``amplitude`` per axis that varies over ``wavelength``.

    A scanner's registration and calibration errors are correlated over millimetres, unlike
    :func:`scan_noise`'s per-vertex roughness: each axis's displacement is a sum of plane
    waves of that wavelength in fixed directions, a function of the position alone (S and an
    E cut from it move alike).
    """
    v = np.ascontiguousarray(mesh.vertices, dtype=np.float64)
    d = _WAVES[:, :3] / np.linalg.norm(_WAVES[:, :3], axis=1)[:, None]
    phase = 2.0 * np.pi * (v @ d.T) / wavelength + _WAVES[:, 3]  # (V, 6)
    waves = np.sin(phase)
    # Two waves per axis, their sum at most 2: scaled to at most ``amplitude``.
    out = v + 0.5 * amplitude * (waves[:, 0::2] + waves[:, 1::2])
    return trimesh.Trimesh(out, np.asarray(mesh.faces), process=False)


def scan_spikes(mesh: trimesh.Trimesh, height: float, fraction: float = 1e-3) -> trimesh.Trimesh:
    """``mesh`` with about ``fraction`` of its vertices, chosen by position, moved by ``height`` in a direction
    also given by the position: the isolated outliers a scanner leaves (a glint, a speck of dust)."""
    v = np.ascontiguousarray(mesh.vertices, dtype=np.float64)
    f = _position_fractions(v, 4)
    chosen = f[:, 0] < fraction
    # A direction uniform on the sphere from two fractions.
    z = 2.0 * f[chosen, 1] - 1.0
    a = 2.0 * np.pi * f[chosen, 2]
    r = np.sqrt(1.0 - z * z)
    out = v.copy()
    out[chosen] += height * np.stack([r * np.cos(a), r * np.sin(a), z], axis=1)
    return trimesh.Trimesh(out, np.asarray(mesh.faces), process=False)
