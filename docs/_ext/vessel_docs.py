"""Sphinx directives whose content the code makes at build time, so the reference cannot drift from it.

- ``vessel-errors``: every error class of :mod:`vesselcgal.errors`, its exit status and a message
  produced by really making that error happen;
- ``vessel-report-schema``: the report's fields from the JSON Schema shipped in the package;
- ``vessel-architecture``: a picture of the stages and the engines that compose them, from the sources'
  imports.
"""

from __future__ import annotations

import ast
import inspect
import json
import tempfile
from pathlib import Path

import numpy as np
from docutils import nodes
from sphinx.util.docutils import SphinxDirective

ROOT = Path(__file__).resolve().parents[2]


def _table(headers: list[str], rows: list[list[tuple[str, bool]]], widths: list[int]) -> nodes.table:
    """A docutils table (any source format): each cell is (text, literal)."""
    table = nodes.table()
    group = nodes.tgroup(cols=len(headers))
    table += group
    for w in widths:
        group += nodes.colspec(colwidth=w)
    head = nodes.thead()
    group += head
    row = nodes.row()
    for h in headers:
        row += nodes.entry("", nodes.paragraph(text=h))
    head += row
    body = nodes.tbody()
    group += body
    for cells in rows:
        row = nodes.row()
        for text, literal in cells:
            para = nodes.paragraph()
            para += nodes.literal(text=text) if literal else nodes.Text(text)
            row += nodes.entry("", para)
        body += row
    return table


# ----------------------------------------------------------------------------- errors
def _caught(fn):
    try:
        fn()
    except Exception as exc:  # noqa: BLE001 - the point is the message
        return exc
    raise AssertionError(f"{fn} raised nothing")


def _example_errors() -> list[Exception]:
    """One real instance of each error class: the calls a user would make, with what is wrong in them."""
    import vesselcgal
    from vesselcgal import _native
    from vesselcgal.data import build_vessel
    from vesselcgal.io import refuse_existing
    from vesselcgal.options import ReconstructOptions

    cup = build_vessel("cylinder_cup")
    examples = [
        _caught(lambda: ReconstructOptions(target_volume_cm3=100, resolution=8)),
        _caught(lambda: vesselcgal.reconstruct(cup.shell, target_volume_cm3=5e4, resolution=40)),
        _caught(lambda: vesselcgal.reconstruct("scans/cup_S.ply", target_volume_cm3=100)),
    ]
    import trimesh

    from vesselcgal.prepare import cut_interior

    mug = cut_interior(trimesh.load(ROOT / "data" / "scans" / "coffeemug_closed_scan.ply", process=False), band_mm=15)
    examples.append(_caught(lambda: vesselcgal.reconstruct(  # S's own crossing faces kept (repair=False)
        mug.shell, mug.inner, target_volume_cm3=179.8, resolution=40, engine="voxel", epsilon=1e-3,
        repair=False, check=True)))
    with tempfile.NamedTemporaryFile(suffix=".ply") as existing:
        examples.append(_caught(lambda: refuse_existing([existing.name], force=False)))
    examples.append(_caught(lambda: vesselcgal.reconstruct(
        cup.shell, cup.inner, cup.exterior, target_volume_cm3=cup.info["material_volume_cm3"], resolution=40,
        engine="voxel", max_iterations=1, epsilon=1e-6, check=True)))
    examples.append(_caught(lambda: _native.signed_volume(np.zeros((3, 3)), np.array([[0, 1, 5]]))))
    examples.append(_caught(lambda: _native.triangulate_loop(np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0.0]]))))
    return examples


def _exit_status(cls) -> str:
    from vesselcgal.errors import BadInputError, VesselError

    if issubclass(cls, BadInputError):
        return "2"
    if issubclass(cls, VesselError):
        return "3"
    return "1"


class ErrorsDirective(SphinxDirective):
    """A table: error class, what it means, exit status, a real message."""

    def run(self):
        from vesselcgal import errors

        classes = [c for _, c in inspect.getmembers(errors, inspect.isclass)
                   if issubclass(c, errors.VesselError) and c.__module__ == errors.__name__]
        examples = _example_errors()
        rows = []
        for cls in sorted(classes, key=lambda c: (len(c.__mro__), c.__name__)):
            bases = ", ".join(b.__name__ for b in cls.__bases__)
            doc = (inspect.getdoc(cls) or "").split("\n\n")[0].replace("\n", " ").replace("``", "")
            found = [e for e in examples if type(e) is cls]
            subclasses = [c.__name__ for c in classes if c is not cls and issubclass(c, cls)]
            if found:
                message = (str(found[0]).replace("\n", " "), True)
            else:
                message = (f"a base class: see {', '.join(subclasses)}", False)
            rows.append([(cls.__name__, True), (f"{doc} ({bases})", False), (_exit_status(cls), False), message])
        return [_table(["class", "meaning (base classes)", "exit", "example message"], rows, [18, 32, 6, 44])]


# ----------------------------------------------------------------------------- report schema
def _schema_rows(props: dict, defs: dict, prefix: str = "") -> list[tuple[str, str, str]]:
    """(field, type, meaning) of every property, nested objects and array items included (``a.b``, ``a[].c``)."""
    rows = []
    for name, spec in props.items():
        if "$ref" in spec:
            spec = defs[spec["$ref"].split("/")[-1]]
        kind = spec.get("type") or ("enum: " + ", ".join(map(str, spec["enum"])) if "enum" in spec else
                                     f"const {spec['const']}" if "const" in spec else "")
        if isinstance(kind, list):
            kind = " or ".join(kind)
        rows.append((prefix + name, str(kind), spec.get("description", "")))
        if spec.get("type") == "object" and "properties" in spec:
            rows += _schema_rows(spec["properties"], defs, prefix + name + ".")
        items = spec.get("items") if spec.get("type") == "array" else None
        if isinstance(items, dict):
            if "$ref" in items:
                items = defs[items["$ref"].split("/")[-1]]
            if "properties" in items:
                rows += _schema_rows(items["properties"], defs, prefix + name + "[].")
    return rows


class ReportSchemaDirective(SphinxDirective):
    def run(self):
        from vesselcgal.report import SCHEMA_PATH

        schema = json.loads(Path(SCHEMA_PATH).read_text(encoding="utf-8"))
        required = set(schema["required"])
        rows = [[(name, True), ((kind or "object") + (" (always)" if name in required else ""), False), (text or "—", False)]
                for name, kind, text in _schema_rows(schema["properties"], schema.get("$defs", {}))]
        return [_table(["field", "type", "meaning"], rows, [30, 18, 52])]


# ----------------------------------------------------------------------------- architecture picture
def _imports(path: Path) -> set[str]:
    out = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom) and node.level:
            base = path.parent.relative_to(ROOT / "vesselcgal").parts
            up = base[: len(base) - (node.level - 1)] if node.level > 1 else base
            mod = ".".join([*up, *(node.module.split(".") if node.module else [])])
            for a in node.names:
                out.add(f"{mod}.{a.name}" if node.module is None else mod)
    return out


def architecture_png(path: Path) -> None:
    """The stages (one module each) and the engines that compose them, arrows from the sources' imports."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    stages = sorted(p.stem for p in (ROOT / "vesselcgal" / "stages").glob("*.py") if p.stem != "__init__")
    engines = ["voxel", "cgal"]
    fig, ax = plt.subplots(figsize=(10, 5.2))
    ax.set_axis_off()
    xs = np.linspace(0.06, 0.94, len(stages))
    for x, s in zip(xs, stages):
        ax.text(x, 0.55, s, ha="center", va="center", fontsize=9, rotation=30,
                bbox=dict(boxstyle="round", fc="#fbe3b8", ec="#8a3b12"))
    ex = {"voxel": 0.3, "cgal": 0.7}
    for e in engines:
        ax.text(ex[e], 0.15, f"engines/{e}.py", ha="center", va="center", fontsize=11,
                bbox=dict(boxstyle="round", fc="#cfe0f7", ec="#1f64dc"))
        used = _imports(ROOT / "vesselcgal" / "engines" / f"{e}.py")
        for x, s in zip(xs, stages):
            if f"stages.{s}" in used:
                ax.annotate("", xy=(x, 0.49), xytext=(ex[e], 0.2),
                            arrowprops=dict(arrowstyle="->", color="#1f64dc" if e == "voxel" else "#d62728", alpha=0.6))
    ax.text(0.5, 0.93, "pipeline.py: check_inputs → make_engine → solver.solve_for_target → checks, capacity, report",
            ha="center", fontsize=10, bbox=dict(boxstyle="round", fc="#eeeeee", ec="#555555"))
    ax.text(0.5, 0.78, "vesselcgal/stages/: one module per paper stage, shared by both engines", ha="center",
            fontsize=10, style="italic")
    ax.text(0.5, 0.02, "arrows: the stages each engine imports (blue voxel, red cgal); native/ holds one C++ file "
            "per CGAL capability", ha="center", fontsize=8.5)
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


class ArchitectureDirective(SphinxDirective):
    def run(self):
        out = Path(self.env.srcdir) / "_generated"
        out.mkdir(exist_ok=True)
        architecture_png(out / "architecture.png")
        image = nodes.image(uri="/_generated/architecture.png", alt="the stages and the engines")
        return [image]


def setup(app):
    app.add_directive("vessel-errors", ErrorsDirective)
    app.add_directive("vessel-report-schema", ReportSchemaDirective)
    app.add_directive("vessel-architecture", ArchitectureDirective)
    return {"parallel_read_safe": True, "version": "1"}
