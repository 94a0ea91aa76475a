"""The package's import graph: no cycles, so every module can be read (and imported) on its own.

Every import is counted, also those inside functions: a cycle hidden in a
function is still a cycle (the two modules cannot be understood apart, and the
import order decides what works). ``from . import _native`` (the compiled
module, which imports nothing of ours) is not an edge.
"""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent.parent / "vesselcgal"


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _resolve(module: str, is_package: bool, level: int, name: str | None) -> str:
    base = module.split(".") if is_package else module.split(".")[:-1]
    if level > 1:
        base = base[: len(base) - (level - 1)]
    return ".".join(base + ([name] if name else []))


def import_graph() -> dict[str, set[str]]:
    """Module → the package's modules it imports (at any depth of its code)."""
    modules = {_module_name(p): p for p in PACKAGE.rglob("*.py")}
    graph: dict[str, set[str]] = {m: set() for m in modules}
    for module, path in modules.items():
        is_package = path.name == "__init__.py"
        for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
            targets: list[str] = []
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    origin = _resolve(module, is_package, node.level, node.module)
                else:
                    origin = node.module or ""
                # "from . import x" imports the submodule x if there is one.
                targets = [f"{origin}.{a.name}" if f"{origin}.{a.name}" in modules or a.name == "_native" else origin
                           for a in node.names]
            for target in targets:
                if target.endswith("._native"):
                    continue
                while target and target not in modules:
                    target = target.rpartition(".")[0]
                if target and target != module:
                    graph[module].add(target)
    return graph


def strongly_connected(graph: dict[str, set[str]]) -> list[set[str]]:
    """Tarjan's strongly connected components with more than one module (the cycles)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[set[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = set()
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.add(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(component)

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


def test_the_graph_is_read_from_the_sources():
    graph = import_graph()
    # A few edges every version has: if these are missing the walk above is broken, not the package clean.
    assert "vesselcgal.errors" in graph["vesselcgal.io"]
    assert "vesselcgal.pipeline" in graph["vesselcgal.cli"] or any(
        "vesselcgal.pipeline" in graph[m] for m in graph if m.startswith("vesselcgal.commands"))
    assert "vesselcgal.stages.distance" in graph["vesselcgal.pipeline"] or any(
        "vesselcgal.stages.distance" in graph[m] for m in graph if m.startswith("vesselcgal.engines"))


def test_the_cycle_finder_finds_a_cycle():
    assert strongly_connected({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [{"a", "b", "c"}]


def test_no_import_cycles():
    cycles = strongly_connected(import_graph())
    assert not cycles, "modules importing each other (directly or round about): " + "; ".join(
        " <-> ".join(sorted(c)) for c in cycles)


#: What may be imported inside a function outside the command line: optional, heavy, and needed by a
#: few functions only (matplotlib for the figures, Dask for a batch), and the compiled core's loader.
LAZY_MODULES = {"matplotlib", "dask", "distributed"}


def test_in_function_imports_keep_a_heavy_dependency_off_start_up_and_say_so():
    """Outside the start-up path (``commands/``, ``cli.py`` and the package's ``__init__``, which import
    what they run when they run it, so that parsing and ``--help`` stay fast: see
    vesselcgal/commands/__init__.py), an import inside a function
    is of a heavy optional module, and each function that has such imports says why (``# lazy:``)."""
    bad = []
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE).as_posix()
        if rel.startswith("commands/") or rel in ("cli.py", "__init__.py"):  # the start-up path itself
            continue
        lines = path.read_text().splitlines()
        for fn in ast.walk(ast.parse(path.read_text())):
            if not isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
                continue
            imports = [n for n in ast.walk(fn) if isinstance(n, (ast.Import, ast.ImportFrom))]
            for node in imports:
                if isinstance(node, ast.ImportFrom) and node.level and [a.name for a in node.names] == ["_native"]:
                    continue
                root = (node.module if isinstance(node, ast.ImportFrom) else node.names[0].name) or ""
                if getattr(node, "level", 0) or root.split(".")[0] not in LAZY_MODULES:
                    bad.append(f"{rel}:{node.lineno} {lines[node.lineno - 1].strip()} (import it at module level)")
            if imports and not any("# lazy:" in lines[n.lineno - 1] for n in imports):
                bad.append(f"{rel}:{fn.lineno} {fn.name}: in-function imports without a '# lazy:' reason")
    assert not bad, "\n".join(bad)


def test_the_command_line_starts_without_the_heavy_modules():
    """``vesselcgal --help`` parses without numpy, trimesh, matplotlib, Dask or the CGAL core (what the
    lazy imports of the commands and the package's ``__getattr__`` are for)."""
    import subprocess
    import sys

    code = ("import sys; from vesselcgal.cli import build_parser; build_parser(); "
            "print(sorted(m for m in ('numpy', 'trimesh', 'matplotlib', 'dask', 'vesselcgal._native') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert out == "[]", out
