"""vesselcgal: reconstruct the missing inner surface of 3D-scanned vessels.

The output is one closed, manifold, self-intersection-free mesh whose material
volume equals a target (weight / density), after Stanko et al., "Inner Surface
Reconstruction of 3D Scanned Vessels".
"""

from __future__ import annotations

from ._version import __version__

from .errors import (
    BadInputError,
    InfeasibleTargetError,
    InvalidOutputError,
    NativeError,
    NativeInputError,
    NotConvergedError,
    OutputExistsError,
    VesselError,
)
from .pipeline import Result, reconstruct

__all__ = [
    "__version__",
    "reconstruct",
    "Result",
    "VesselError",
    "BadInputError",
    "InfeasibleTargetError",
    "NotConvergedError",
    "InvalidOutputError",
    "NativeError",
    "NativeInputError",
    "OutputExistsError",
]
