"""One exception family for every failure a user can act on.

Each message names the input at fault and, where there is one, the fix.
"""

from __future__ import annotations

__all__ = [
    "VesselError",
    "BadInputError",
    "OutputExistsError",
    "InfeasibleTargetError",
    "ResultError",
    "NotConvergedError",
    "InvalidOutputError",
    "NativeError",
    "NativeInputError",
]


class VesselError(Exception):
    """Base class of all vesselcgal errors."""


class BadInputError(VesselError, ValueError):
    """An input mesh, file or parameter is unusable (CLI exit status 2)."""


class OutputExistsError(BadInputError):
    """An output file exists and overwriting was not allowed (``--force``)."""


class InfeasibleTargetError(BadInputError):
    """The target volume cannot be reached by any wall offset."""


class ResultError(VesselError):
    """A reconstruction finished but is not usable as it is; ``result`` holds it.

    Raised by ``reconstruct(..., check=True)``.  The best mesh and its report
    are kept in :attr:`result` (a ``vesselcgal.Result``), so nothing computed
    is lost.
    """

    def __init__(self, message: str, result: object = None) -> None:
        super().__init__(message)
        self.result = result


class NotConvergedError(ResultError):
    """The wall-offset solver stopped before reaching the tolerance."""


class InvalidOutputError(ResultError):
    """The reconstructed mesh failed a validity check."""


class NativeError(VesselError, RuntimeError):
    """The compiled CGAL core reported a failure (a CGAL exception or precondition, or no result).

    Raised by the exception translator in native/bindings.cpp, never from Python.
    """


class NativeInputError(NativeError, ValueError):
    """The compiled core refused an argument (e.g. a mesh that is not a 2-manifold).

    Raised by the exception translator in native/bindings.cpp for ``std::invalid_argument``.
    """
