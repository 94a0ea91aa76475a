"""The cheap V(k): the CGAL engine's surrogate for the solver (paper §II-G, accelerated).

The material volume of a build is the capped shell's volume minus the cavity's.
The surrogate takes the cavity's volume from the same block-stored node field
that Mesh_3 meshes, as cell fractions — no mesh, milliseconds — so the solver
can root-find on it and correct its small bias with two or three full builds
(:func:`vesselcgal.solver.solve_with_surrogate`).
"""

from __future__ import annotations

import math

import numpy as np

from .._native_loader import load_native
from ..blocks import BLOCK, OWN
from ..surface import default_threads


def cavity_volume(g: np.ndarray, inside: np.ndarray, slots: np.ndarray, blocks: np.ndarray, constant: np.ndarray,
                  h: float) -> float:
    """Cell-fraction volume (mm³) of the cavity {g > 0} within B_inner.

    Parameters
    ----------
    g : (n, NODES³) float32
        Node values of the active ``blocks``.
    inside : (slots, NODES³) bool
        B_inner by band slot; rows ``slots`` belong to ``blocks``.
    blocks : (n,) int
    constant : (n_blocks,) float32
        Value of every block; an inactive one with a positive constant is all cavity.
    h : float
        Cell size (mm).
    """
    # Inside B_inner only: the chimney above the mouth is not part of the vessel. (Nodes
    # tested later can only turn inside where g was set as outside, -h: fraction 0 either way.)
    frac = load_native().cavity_fractions(g, inside, slots, OWN, h, default_threads())
    deep = constant > 0
    deep[blocks] = False
    return h**3 * (math.fsum(frac) + BLOCK**3 * int(deep.sum()))
