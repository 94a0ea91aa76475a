"""Wall offset of the exterior's distance field (paper Eq. 2)."""

from __future__ import annotations

import numpy as np


def offset_field(distance_e: np.ndarray, k: float) -> np.ndarray:
    """D(k) = |D_E - k/2| - k/2: negative inside a wall of thickness k around E.

    Parameters
    ----------
    distance_e : array of float
        Unsigned distance to the exterior E (mm), any shape.
    k : float
        Wall offset (mm), > 0.
    """
    if not k > 0:
        raise ValueError(f"wall offset k must be > 0, got {k}")
    half = 0.5 * k
    return np.abs(distance_e - half) - half
