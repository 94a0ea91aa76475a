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


def scan_noise(mesh: trimesh.Trimesh, amplitude: float) -> trimesh.Trimesh:
    """``mesh`` with every vertex moved by up to ``amplitude`` (mesh units) per axis, by its position."""
    v = np.ascontiguousarray(mesh.vertices, dtype=np.float64)
    b = (v + 0.0).view(np.uint64).reshape(-1, 3)  # + 0.0: -0.0 and 0.0 alike
    h = (b[:, 0] * np.uint64(0x9E3779B97F4A7C15)) ^ (b[:, 1] * np.uint64(0xC2B2AE3D27D4EB4F)) ^ (b[:, 2] * np.uint64(0x165667B19E3779F9))
    out = v.copy()
    for k in range(3):
        # splitmix64's finaliser: one independent 53-bit fraction per axis.
        h = h ^ (h >> np.uint64(29))
        h = h * np.uint64(0xBF58476D1CE4E5B9)
        h = h ^ (h >> np.uint64(32))
        out[:, k] += ((h >> np.uint64(11)).astype(np.float64) / float(1 << 53) * 2.0 - 1.0) * amplitude
    return trimesh.Trimesh(out, np.asarray(mesh.faces), process=False)
