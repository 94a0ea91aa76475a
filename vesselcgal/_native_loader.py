"""Import of the compiled CGAL core with an actionable message when it is missing."""

from __future__ import annotations


def load_native():
    """Return the ``vesselcgal._native`` extension module.

    Raises
    ------
    ImportError
        Naming the Debian packages and the build command when the module is absent
        or cannot load its shared libraries.
    """
    try:
        from . import _native
    except ImportError as exc:  # pragma: no cover - exercised only on broken installs
        raise ImportError(
            "vesselcgal's compiled CGAL core (vesselcgal._native) could not be imported "
            f"({exc}). Install the system packages and rebuild: "
            "`apt-get install -y libcgal-dev libeigen3-dev libgmp-dev libmpfr-dev "
            "cmake g++ && pip install .`"
        ) from exc
    return _native
