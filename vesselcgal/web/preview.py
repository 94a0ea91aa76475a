"""What the page shows of an upload before any run: the mesh read as a run reads it, its parts coloured.

These run in the web app's checker process (:class:`vesselcgal.web.app.Checker`), so that a file
that crashes a reader takes down that process, not the server.
"""

from __future__ import annotations

import io as _stdio
from pathlib import Path

import numpy as np
import trimesh

from ..figures import INNER, ORIGIN_COLORS, SHELL, unshared_face_colours
from ..io import load_mesh
from ..split import PART_COLOURS, split_file

#: Colour of each role of an uploaded file in the preview (RGBA; S yellow and I blue as in the paper).
ROLE_COLOURS = {
    "shell": tuple(int(c) for c in ORIGIN_COLORS[SHELL]),
    "inner": tuple(int(c) for c in ORIGIN_COLORS[INNER]),
    "exterior": (120, 160, 110, 255),
    "scan": (200, 184, 154, 255),
}


def glb_bytes(mesh: trimesh.Trimesh, face_colours: np.ndarray) -> bytes:
    """``mesh`` as GLB with one colour per face (vertices unshared: glTF keeps colours per vertex)."""
    buf = _stdio.BytesIO()
    unshared_face_colours(mesh, np.asarray(face_colours, dtype=np.uint8)).export(buf, file_type="glb")
    return buf.getvalue()


def check_mesh(path: str, role: str) -> None:
    """Read an uploaded mesh as a run reads it: the :class:`BadInputError` a run would raise, or nothing."""
    load_mesh(Path(path), what=_what(role))


def preview_glb(path: str, role: str, units: str = "mm", up: str = "+z") -> tuple[bytes, str]:
    """The upload as GLB for the page's 3D view, and its up axis.

    A scan is split as a run splits it and coloured by part (outside yellow, inside blue, a handle
    green, a foot purple, dropped pieces grey; millimetres, +z up); another file keeps its frame
    (``up``) and takes its role's colour.
    """
    if role == "scan":
        parts, _ = split_file(Path(path), units=units, up=up)
        return glb_bytes(parts.scan, PART_COLOURS[np.asarray(parts.parts)]), "+z"
    mesh = load_mesh(Path(path), what=_what(role))
    return glb_bytes(mesh, np.tile(ROLE_COLOURS.get(role, ROLE_COLOURS["scan"]), (len(mesh.faces), 1))), up


def _what(role: str) -> str:
    return {"shell": "shell S", "inner": "inner I", "exterior": "exterior E"}.get(role, role)
