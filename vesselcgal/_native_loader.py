"""Import of the compiled CGAL core with an actionable message when it is missing."""

from __future__ import annotations

import os

from .errors import BadInputError


def load_native():
    """Return the ``vesselcgal._native`` extension module.

    Raises
    ------
    ImportError
        Naming the Debian packages and the build command when the module is absent
        or cannot load its shared libraries.
    """
    try:
        from . import _native  # lazy: here the missing module gets its actionable message
    except ImportError as exc:  # pragma: no cover - exercised only on broken installs
        raise ImportError(
            "vesselcgal's compiled CGAL core (vesselcgal._native) could not be imported "
            f"({exc}). Install the system packages and rebuild: "
            "`apt-get install -y libcgal-dev libeigen3-dev libgmp-dev libmpfr-dev "
            "cmake g++ && pip install .`"
        ) from exc
    return _native


def default_threads() -> int:
    """Worker threads for the native core: ``VESSELCGAL_THREADS`` if set, else 0 (all cores).

    Results do not depend on it (each query is computed by exactly one thread);
    it exists to bound CPU use, e.g. one thread per Dask worker.
    """

    value = os.environ.get("VESSELCGAL_THREADS", "").strip()
    if not value:
        return 0
    try:
        n = int(value)
    except ValueError:
        raise BadInputError(f"VESSELCGAL_THREADS must be a whole number, got {value!r}") from None
    if n < 0:
        raise BadInputError(f"VESSELCGAL_THREADS must be >= 0, got {n}")
    return n
