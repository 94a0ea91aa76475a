"""One reconstruction as ONE self-contained HTML file: the web app's result page with everything inside.

For archives and a publication's supplementary material: the 3D view (three.js and the mesh,
embedded), the figures (embedded PNG), the numbers and the report; it opens from disk with no
server and no network. Made by ``vesselcgal report REPORT.json --html OUT.html``.
"""

from __future__ import annotations

import base64
import html
import json
from pathlib import Path

import numpy as np
import trimesh

from ..errors import BadInputError
from ..figures import FIGURE_FILES
from ..io import load_mesh
from .preview import ROLE_COLOURS, glb_bytes

STATIC = Path(__file__).parent / "static"


def read_report(path: str | Path) -> dict:
    """A report written by ``vesselcgal reconstruct`` (or a batch), or a :class:`BadInputError` saying why not."""
    path = Path(path)
    if not path.is_file():
        raise BadInputError(f"report {path}: file not found")
    try:
        report = json.loads(path.read_text(encoding="utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise BadInputError(f"report {path}: not a JSON file ({exc})") from None
    if not isinstance(report, dict) or "material_volume_cm3" not in report or "iterations" not in report:
        raise BadInputError(f"report {path}: not a vesselcgal reconstruction report")
    return report


def _found(name: str | None, report_path: Path) -> Path | None:
    """A file the report names: from the report's folder (a relative name; an absolute one as named), else by
    its name beside the report. Never from the current folder: that may hold another run's files."""
    if not name:
        return None
    p = Path(name)
    for candidate in ((p,) if p.is_absolute() else ()) + (report_path.parent / p, report_path.parent / p.name):
        if candidate.is_file():
            return candidate
    return None


def mesh_path(report: dict, report_path: Path) -> Path:
    """The result mesh of a report: its ``mesh_file``, else the report's name without ``.json`` (``v.ply.json``
    → ``v.ply``), else ``vessel.ply`` beside it."""
    for name in (report.get("mesh_file"), report_path.name[:-5] if report_path.name.endswith(".json") else None,
                 "vessel.ply"):
        found = _found(name, report_path)
        if found is not None and found.resolve() != report_path.resolve():
            return found
    raise BadInputError(f"report {report_path}: its mesh was not found beside it (looked for "
                        f"{report.get('mesh_file') or report_path.name[:-5]}); keep the mesh with its report")


def _figures(report: dict, report_path: Path) -> dict[str, Path]:
    """The report's figures that exist, by file name."""
    out: dict[str, Path] = {}
    for name in report.get("figures", []):
        found = _found(name, report_path)
        if found is not None:
            out[Path(name).name] = found
    return out


def _view_glb(mesh_file: Path, figures: dict[str, Path]) -> bytes:
    """The result coloured by origin when its coloured mesh was written (``coloured.ply``), else plain."""
    coloured = figures.get("coloured.ply")
    if coloured is not None:
        loaded = trimesh.load(coloured, force="mesh", process=False)
        colours = np.asarray(loaded.visual.face_colors)
        if len(colours) == len(loaded.faces):
            return glb_bytes(loaded, colours)
    mesh = load_mesh(mesh_file, what="result mesh")
    return glb_bytes(mesh, np.tile(ROLE_COLOURS["scan"], (len(mesh.faces), 1)))


def _data_url(path: Path, kind: str) -> str:
    return f"data:{kind};base64,{base64.b64encode(path.read_bytes()).decode('ascii')}"


def _script_text(text: str) -> str:
    """JavaScript safe inside a <script> element (no early end tag)."""
    return text.replace("</", "<\\/")


def _json_text(obj) -> str:
    """JSON safe inside a <script> element: no ``<`` at all (no end tag, no ``<!--``), the same data."""
    return json.dumps(obj).replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")


def report_html(report_path: str | Path) -> str:
    """The self-contained result page of a report (found with its mesh and figures beside it).

    Raises
    ------
    BadInputError
        Not a report, or its mesh is not found.
    """
    report_path = Path(report_path)
    report = read_report(report_path)
    figures = _figures(report, report_path)
    glb = _view_glb(mesh_path(report, report_path), figures)
    urls: dict[str, str] = {}
    for name in FIGURE_FILES:
        if name in figures:
            urls[name] = _data_url(figures[name], "image/png")
    curve = _found(report.get("filling_curve_csv"), report_path)
    if curve is not None:
        urls[curve.name] = _data_url(curve, "text/csv")
    urls[report_path.name] = "data:application/json;base64," + base64.b64encode(report_path.read_bytes()).decode()
    urls["view.glb"] = "data:model/gltf-binary;base64," + base64.b64encode(glb).decode()
    data = {"report": report, "urls": urls}  # the mesh once: view.glb's data: URL
    title = f"vesselcgal — {report_path.name}"
    capacity = report.get("capacity_ml")
    subtitle = (f"capacity {capacity:.2f} ml, " if capacity is not None else "") + \
        f"material {report['material_volume_cm3']:.3f} cm³, k = {report['k_mm']:.3f} mm"
    return f"""<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{html.escape(title)}</title>
<style>{(STATIC / "style.css").read_text(encoding="utf-8")}</style>
<script>{_script_text((STATIC / "vessel_ui.js").read_text(encoding="utf-8"))}</script>
</head>
<body>
<header><h1>vesselcgal</h1><p>{html.escape(report_path.name)}: {html.escape(subtitle)} (vesselcgal {html.escape(str(report.get("version", "")))})</p></header>
<main><div id="result" data-testid="result"></div></main>
<footer><p>Written by <code>vesselcgal report --html</code>; this one file holds the page, the 3D view and the figures.</p></footer>
<script id="vessel-data" type="application/json">{_json_text(data)}</script>
<script>
const data = JSON.parse(document.getElementById("vessel-data").textContent);
VesselUI.renderResult(document.getElementById("result"), data.report, {{
  files: Object.keys(data.urls), url: (name) => data.urls[name], bundle: null,
  mesh: () => Promise.resolve(VesselUI.base64Bytes(data.urls["view.glb"].split(",")[1])),
}});
</script>
</body>
</html>
"""
