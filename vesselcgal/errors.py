"""One exception family for every failure a user can act on.

Each message names the input at fault and, where there is one, the fix.
"""

from __future__ import annotations


class VesselError(Exception):
    """Base class of all vesselcgal errors."""


class BadInputError(VesselError, ValueError):
    """An input mesh, file or parameter is unusable (CLI exit status 2)."""


class InfeasibleTargetError(BadInputError):
    """The target volume cannot be reached by any wall offset."""


class NotConvergedError(VesselError):
    """The wall-offset solver stopped before reaching the tolerance."""


class InvalidOutputError(VesselError):
    """The reconstructed mesh failed a validity check."""


class NativeError(VesselError, RuntimeError):
    """The compiled CGAL core reported a failure (a CGAL exception or precondition, or no result)."""


class NativeInputError(NativeError, ValueError):
    """The compiled core refused an argument (e.g. a mesh that is not a 2-manifold)."""
