"""The output formats, by file extension (a light module: the command-line parsers list them)."""

from __future__ import annotations

#: Mesh formats (by extension) that outputs can be written in.
MESH_FORMATS: tuple[str, ...] = ("ply", "stl", "obj", "off", "glb", "3mf")
#: Of those, the formats that keep colours (STL, OFF and 3MF as trimesh writes them do not).
COLOURED_FORMATS: tuple[str, ...] = ("ply", "glb", "obj")
