"""CGAL's exact self-intersection test on face arrays: which faces cross another.

Below the checks and the topology (both use it), so that neither imports the other's module.
"""

from __future__ import annotations

import numpy as np

from ._native_loader import default_threads, load_native

__all__ = ["crossing_faces"]


def crossing_faces(vertices: np.ndarray, faces: np.ndarray, *, limit: int = 0,
                   tested: np.ndarray | None = None, found: np.ndarray | None = None) -> np.ndarray:
    """Indices of the faces in CGAL's self-intersecting pairs (of at most ``limit`` pairs; 0: all).

    ``tested``: a bool per face; pairs of two unmarked faces are not tested (they
    are known not to cross, e.g. triangles of an already tested S), which makes
    a check of a dense mesh cost its marked faces only.
    ``found``: a (1,) uint8 array set to 1 as soon as a first crossing is found,
    while the test goes on (another thread may read it).

    Raises
    ------
    NativeInputError
        When the faces are not a polygon mesh (an index out of range, a repeated
        vertex, an edge used twice in one direction).
    """
    mask = None if tested is None else np.ascontiguousarray(tested, dtype=bool)
    pairs = load_native().self_intersections(np.asarray(vertices, dtype=np.float64),
                                             np.asarray(faces, dtype=np.int64), limit, default_threads(), mask, found)
    return np.unique(pairs) if len(pairs) else np.zeros(0, dtype=np.int64)
