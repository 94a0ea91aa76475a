"""What the web app accepts as an upload: mesh files, recognised by their bytes, never by their names.

A client's file name says nothing about what the file holds (``cup.ply`` may be a JPEG, a
script or empty), and a name is never a path here: an upload is stored under a name the server
makes from its role and the format its content shows (``shell.ply``).
"""

from __future__ import annotations

import io as _stdio
import re
import struct
import zipfile

from ..errors import BadInputError

#: Formats an upload may be in (what :func:`vesselcgal.io.load_mesh` reads through trimesh).
UPLOAD_FORMATS = ("ply", "stl", "obj", "off", "glb", "3mf")

#: Bytes read to recognise a text format.
_SNIFF_BYTES = 4096

_OBJ_LINE = re.compile(rb"^\s*(#.*|v|vn|vt|vp|f|l|o|g|s|usemtl|mtllib)(\s|$)")


def sniff_mesh_format(data: bytes) -> str | None:
    """The mesh format of ``data`` by its content (one of :data:`UPLOAD_FORMATS`), or None.

    PLY, OFF and glTF-binary by their magic numbers; a binary STL by its triangle count matching
    its size; an ASCII STL by ``solid`` … ``facet``; OBJ by every leading line being an OBJ
    statement; 3MF as a zip holding a ``3D/*.model`` part.
    """
    head = data[:_SNIFF_BYTES]
    if head.startswith(b"ply\n") or head.startswith(b"ply\r\n"):
        return "ply"
    if head.startswith(b"glTF") and len(data) >= 12:
        return "glb"
    if re.match(rb"^\s*[CN]?OFF\s", head):
        return "off"
    if head.startswith(b"PK\x03\x04"):
        try:
            with zipfile.ZipFile(_stdio.BytesIO(data)) as z:
                if any(n.lower().startswith("3d/") and n.lower().endswith(".model") for n in z.namelist()):
                    return "3mf"
        except Exception:  # noqa: BLE001 - a damaged or exotic zip is no 3MF we can read
            return None
        return None
    if len(data) >= 84:
        (count,) = struct.unpack_from("<I", data, 80)
        if count > 0 and len(data) == 84 + 50 * count:
            return "stl"
    if re.match(rb"^\s*solid\b", head) and b"facet" in head:
        return "stl"
    lines = [ln for ln in head.splitlines()[:-1] if ln.strip()]  # the last line may be cut by the sniff
    if lines and all(_OBJ_LINE.match(ln) for ln in lines) and any(ln.lstrip().startswith(b"v ") for ln in lines):
        return "obj"
    return None


def checked_upload(data: bytes, role: str) -> str:
    """The format of an uploaded ``role`` file, or a :class:`BadInputError` naming what is wrong with it.

    Parameters
    ----------
    data : bytes
        The upload's content.
    role : str
        What it is for (``shell``, ``inner``, ``exterior``, ``scan``, ``manifest``), named in the message.

    Returns
    -------
    str
        One of :data:`UPLOAD_FORMATS`.
    """
    if not data:
        raise BadInputError(f"{role}: the uploaded file is empty")
    fmt = sniff_mesh_format(data)
    if fmt is None:
        raise BadInputError(f"{role}: the uploaded file is not a mesh (its content is none of "
                            f"{', '.join(f.upper() for f in UPLOAD_FORMATS)})")
    return fmt
