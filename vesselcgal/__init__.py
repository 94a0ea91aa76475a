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

def __getattr__(name: str):
    # lazy: `vesselcgal --help`, a bad argument and `import vesselcgal.errors` need neither numpy, trimesh
    # nor the CGAL core (0.1 s instead of 0.75 s); ``vesselcgal.reconstruct`` loads them on first use.
    if name in ("reconstruct", "Result"):
        from . import pipeline  # lazy: see above

        return getattr(pipeline, name)
    raise AttributeError(f"module 'vesselcgal' has no attribute {name!r}")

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
