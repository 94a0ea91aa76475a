"""Whole collections: one manifest row per vessel, run in parallel on Dask, resumable.

A manifest is a CSV file with a header row and one row per vessel::

    id,shell,inner,exterior,weight,density,target_volume,resolution,epsilon,up,units
    cup01,scans/cup01_S.ply,scans/cup01_I.ply,,412,1.83,,,,,
    jar07,scans/jar07_S.ply,,scans/jar07_E.ply,,,225.1,200,,-y,cm

``id`` and ``shell`` are required (or, instead of ``shell``, ``inner`` and ``exterior``,
a ``scan``: one scanned mesh, split into S, I and E as ``vesselcgal split`` does), and either ``target_volume`` (cm³) or both
``weight`` (g) and ``density`` (g/cm³); the other cells may be empty (the batch
defaults apply).  Relative paths resolve against the manifest's folder.

Each vessel is one Dask task.  Its outputs ``OUT/<id>/vessel.ply``,
``OUT/<id>/report_filling_curve.csv`` (named as ``vesselcgal reconstruct``
names the curve beside ``report.json``), ``OUT/<id>/figures/`` (with
``figures=True``) and ``OUT/<id>/report.json`` are written atomically by the
submitting process, the report last: a vessel counts as done once its report
exists and records the same ``input_sha256`` (SHA-256 over the input files'
bytes and the row's effective parameters).  A re-run skips done vessels and
computes the others (those not done, failed, not converged, or made from other
inputs or parameters, which are replaced), so a batch may be killed at any
moment and re-run; SIGINT and SIGTERM shut the local cluster down first.
Before anything runs, every vessel to compute is checked as ``vesselcgal
reconstruct`` checks its inputs, and a memory limit below what a worker holds
before any vessel is refused.  A vessel that fails (also one whose worker is
killed for memory twice: the message names the limit) records
``OUT/<id>/error.json`` and is retried on the next run.  At the end,
``OUT/summary.csv``, ``OUT/summary.png`` (capacity per vessel and every filling
curve) and ``OUT/timings.png`` (seconds per stage, iterations) describe the
whole collection.

Workers read the input files by (absolute) path: on a remote cluster
(``scheduler=``) the inputs must be visible to the workers at the same paths;
the outputs are written only where the batch is started.
"""

from __future__ import annotations

import contextlib
import csv
import hashlib
import io as _stdio
import json
import logging
import math
import os
import re
import signal
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterator, Sequence

from tqdm import tqdm

from .errors import BadInputError, VesselError
from .figures import figure_paths, write_figures
from .io import (UNITS_TO_MM, atomic_write_bytes, check_writable, load_mesh, write_filling_curve, write_json,
                 write_mesh)
from .options import TARGET_FIELDS, ReconstructOptions, option_fields, options_with
from .pipeline import check_inputs, reconstruct_with, split_inputs

__all__ = [
    "MANIFEST_COLUMNS",
    "SUMMARY_COLUMNS",
    "BatchItem",
    "BatchSummary",
    "load_manifest",
    "input_sha256",
    "run_batch",
    "check_items",
    "default_workers",
    "BatchInterrupted",
]

#: Columns a manifest may have (case-insensitive); ``id`` and ``shell`` are required. The files, then the
#: options a row may set (declared in :class:`vesselcgal.options.ReconstructOptions`).
MANIFEST_COLUMNS: tuple[str, ...] = ("id", "shell", "inner", "exterior", "scan", *option_fields("manifest").values())

#: Columns of ``summary.csv``, in order.
SUMMARY_COLUMNS: tuple[str, ...] = (
    "id",
    "status",
    "converged",
    "iterations",
    "k_mm",
    "relative_error",
    "material_volume_cm3",
    "capacity_ml",
    "seconds",
    "error",
)

#: Statuses a summary row can have.
STATUSES: tuple[str, ...] = ("ok", "not_converged", "invalid", "error", "skipped")

MESH_NAME = "vessel.ply"
REPORT_NAME = "report.json"
#: The filling curve beside the report, named as ``vesselcgal reconstruct`` names it (report minus .json).
CURVE_NAME = "report_filling_curve.csv"
ERROR_NAME = "error.json"
#: Folder of a vessel's figures with ``figures=True`` (as ``vesselcgal demo`` writes them).
FIGURES_DIR = "figures"
SUMMARY_CSV, SUMMARY_PNG, TIMINGS_PNG = "summary.csv", "summary.png", "timings.png"
_RESERVED_IDS = {SUMMARY_CSV, SUMMARY_PNG, TIMINGS_PNG}
_ID_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]{0,99}$")
_UP_VALUES = {f"{s}{a}" for s in ("+", "-", "") for a in "xyz"}


@dataclass(frozen=True)
class BatchItem:
    """One vessel of a batch: a validated manifest row.

    Attributes
    ----------
    id : str
        Unique name; also the name of its output folder.
    shell, inner, exterior : Path or None
        Absolute paths of S, I (optional) and E (optional).
    scan : Path or None
        Instead of them: one scanned mesh, split into S, I and E first.
    weight_g, density_g_cm3, target_volume_cm3 : float or None
        Either ``target_volume_cm3`` or both ``weight_g`` and ``density_g_cm3``.
    resolution, epsilon, up, units : optional
        Per-vessel overrides of the batch defaults (None: use the default).
    thickness_model, base_thickness_mm, wall_thickness, inner_depth_mm : optional
        The vessel's wall-thickness model and measurements (see :mod:`vesselcgal.stages.thickness`).
    line : int
        Line of the manifest the row came from (0 when built in code).
    """

    id: str
    shell: Path | None
    inner: Path | None = None
    exterior: Path | None = None
    weight_g: float | None = None
    density_g_cm3: float | None = None
    target_volume_cm3: float | None = None
    resolution: int | None = None
    epsilon: float | None = None
    up: str | None = None
    units: str | None = None
    scan: Path | None = None
    thickness_model: str | None = None
    base_thickness_mm: float | None = None
    wall_thickness: str | None = None
    inner_depth_mm: float | None = None
    line: int = 0

    def parameters(self, defaults: ReconstructOptions | None = None, **option_values: Any) -> dict:
        """The effective reconstruction options of this vessel: the row's cells over ``defaults``.

        Parameters
        ----------
        defaults : ReconstructOptions, optional
            The batch's options (default: the defaults, with ``option_values``).

        Returns
        -------
        dict
            ``ReconstructOptions.as_dict()`` (JSON-ready; ``ReconstructOptions(**it)`` gives them back).
        """
        defaults = options_with(defaults, **option_values)
        row = {name: getattr(self, name) for name in option_fields("manifest") if getattr(self, name) is not None}
        return defaults.replace(**{**dict.fromkeys(TARGET_FIELDS), **row}).as_dict()


@dataclass
class BatchSummary:
    """What a batch run did.

    Attributes
    ----------
    rows : list of dict
        One per vessel, sorted by id, keys :data:`SUMMARY_COLUMNS` (None for n/a).
    out_dir : Path
    csv_path, png_path, timings_path : Path or None
        ``summary.csv``, ``summary.png`` (capacities and filling curves) and ``timings.png``
        (seconds per stage, iterations).
    wall_s : float
        Wall time of the run.
    computed : list of str
        Ids computed in this run (the others were skipped).
    changed : list of str
        Ids whose earlier outputs were made from other inputs or parameters:
        computed again in this run, their outputs replaced.
    """

    rows: list[dict]
    out_dir: Path
    csv_path: Path
    png_path: Path | None
    wall_s: float
    timings_path: Path | None = None
    computed: list[str] = field(default_factory=list)
    changed: list[str] = field(default_factory=list)
    _not_ok: set[str] = field(default_factory=set, repr=False)

    @property
    def counts(self) -> dict[str, int]:
        """Number of rows per status."""
        out = {s: 0 for s in STATUSES}
        for r in self.rows:
            out[r["status"]] += 1
        return out

    @property
    def ok(self) -> bool:
        """True if every vessel (computed now or before) converged to a valid mesh."""
        return not self._not_ok

    @property
    def not_ok(self) -> list[str]:
        """Ids of the vessels that are not ok (not converged, invalid or failed), sorted."""
        return sorted(self._not_ok)


# ----------------------------------------------------------------------------- manifest
def _positive(text: str, what: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise ValueError(f"{what} is not a number: {text!r}") from None
    if not (math.isfinite(v) and v > 0):
        raise ValueError(f"{what} must be a positive number, got {text!r}")
    return v


def _integer_text(text: str) -> int | str:
    """``text`` as an int when it is a whole number ("300", "3e2"), else the text itself."""
    try:
        r = float(text)
    except ValueError:
        return text
    return int(r) if r.is_integer() else text


def _float_text(text: str) -> float | str:
    """``text`` as a float, else the text itself."""
    try:
        return float(text)
    except ValueError:
        return text


def _parse_row(row: dict[str, str], base: Path) -> tuple[dict[str, Any], list[str]]:
    """Field values and the list of problems of one manifest row."""
    errs: list[str] = []
    vals: dict[str, Any] = {}
    rid = row.get("id", "")
    if not rid:
        errs.append("id is empty")
    elif not _ID_RE.match(rid) or rid.lower() in _RESERVED_IDS:
        errs.append(f"id {rid!r} is not a usable folder name (letters, digits, '.', '_', '-'; at most 100)")
    vals["id"] = rid
    scanned = bool(row.get("scan", ""))
    if scanned and any(row.get(c, "") for c in ("shell", "inner", "exterior")):
        errs.append("give a scan or shell (with inner and exterior), not both")
    for col in ("shell", "inner", "exterior", "scan"):
        text = row.get(col, "")
        if not text:
            if col == "shell" and not scanned:
                errs.append("shell is empty (give shell, or scan)")
            vals[col] = None
            continue
        p = Path(os.path.expanduser(text))
        p = (p if p.is_absolute() else base / p).resolve()
        if not p.is_file():
            errs.append(f"{col} file not found: {p}")
        vals[col] = p
    for col, key in (("weight", "weight_g"), ("density", "density_g_cm3"), ("target_volume", "target_volume_cm3")):
        text = row.get(col, "")
        vals[key] = None
        if text:
            try:
                vals[key] = _positive(text, col)
            except ValueError as exc:
                errs.append(str(exc))
    have_w, have_d, have_v = (bool(row.get(c)) for c in ("weight", "density", "target_volume"))
    if have_v and (have_w or have_d):
        errs.append("give either target_volume or weight and density, not both")
    elif not have_v and not (have_w or have_d):
        errs.append("no target: give target_volume (cm³) or weight (g) and density (g/cm³)")
    elif not have_v and have_w != have_d:
        errs.append("weight and density must be given together" + (" (density missing)" if have_w else " (weight missing)"))
    # Resolution and epsilon by the same rules as every reconstruction (vesselcgal.options).
    for col, number in (("resolution", _integer_text), ("epsilon", _float_text)):
        text = row.get(col, "")
        vals[col] = None
        if text:
            value = number(text)
            try:
                ReconstructOptions(**{col: value})
                vals[col] = value
            except BadInputError as exc:
                errs.append(f"{str(exc).split(', got ')[0].replace(f' (--{col})', '')}, got {text!r}")
    text = row.get("up", "")
    vals["up"] = None
    if text:
        if text.lower() not in _UP_VALUES:
            errs.append(f"up must be one of +x -x +y -y +z -z, got {text!r}")
        vals["up"] = text
    text = row.get("units", "")
    vals["units"] = None
    if text:
        if text not in UNITS_TO_MM:
            errs.append(f"units must be one of {', '.join(UNITS_TO_MM)}, got {text!r}")
        vals["units"] = text
    # The wall-thickness model and the measurements, checked together as a reconstruction checks them.
    thickness: dict[str, Any] = {}
    for col, key in (("base_thickness", "base_thickness_mm"), ("inner_depth", "inner_depth_mm")):
        text = row.get(col, "")
        if text:
            try:
                thickness[key] = _positive(text, col)
            except ValueError as exc:
                errs.append(str(exc))
    for col in ("thickness_model", "wall_thickness"):
        if row.get(col, ""):
            thickness[col] = row[col]
    try:
        ReconstructOptions(**thickness)
    except BadInputError as exc:
        errs.append(str(exc))
    for key in ("thickness_model", "base_thickness_mm", "wall_thickness", "inner_depth_mm"):
        vals[key] = thickness.get(key)
    return vals, errs


def load_manifest(path: str | os.PathLike) -> list[BatchItem]:
    """Read and validate a batch manifest.

    Every row is checked before anything is returned, and all problems are
    reported together.

    Parameters
    ----------
    path : str or path-like
        The CSV file (UTF-8, a BOM is accepted; header names are case-insensitive).

    Returns
    -------
    list of BatchItem
        In manifest order; paths are absolute.

    Raises
    ------
    BadInputError
        The file is missing or unreadable, the header lacks ``id``/``shell`` or
        has unknown columns, or any row is bad (missing file, bad number, both or
        neither targets, duplicate id, ...): one error listing every bad line
        with its number and reason.
    """
    path = Path(path)
    if not path.is_file():
        raise BadInputError(f"manifest {path}: file not found")
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as exc:
        raise BadInputError(f"manifest {path}: cannot read it: {exc}") from exc
    base = path.resolve().parent
    reader = csv.reader(_stdio.StringIO(text, newline=""))
    try:
        header = next(reader)
    except StopIteration:
        raise BadInputError(f"manifest {path}: empty file (expected a header row)") from None
    except csv.Error as exc:
        raise BadInputError(f"manifest {path}: line 1: {exc}") from exc
    cols = [c.strip().lower() for c in header]
    problems: list[str] = []
    unknown = [c for c in cols if c not in MANIFEST_COLUMNS]
    if unknown:
        problems.append(f"line 1: unknown column(s) {', '.join(repr(c) for c in unknown)}; "
                        f"known: {', '.join(MANIFEST_COLUMNS)}")
    repeated = sorted({c for c in cols if cols.count(c) > 1})
    if repeated:
        problems.append(f"line 1: repeated column(s) {', '.join(repr(c) for c in repeated)}")
    missing = [c for c in ("id", "shell") if c not in cols and not (c == "shell" and "scan" in cols)]
    if missing:
        problems.append(f"line 1: missing required column(s) {', '.join(missing)}")
    if not any(c in cols for c in ("target_volume", "weight")):
        problems.append("line 1: no target column (target_volume, or weight and density)")
    if problems:
        raise BadInputError(f"manifest {path}: bad header:\n  " + "\n  ".join(problems))

    items: list[BatchItem] = []
    seen: dict[str, int] = {}
    try:
        for cells in reader:
            line = reader.line_num
            if not any(c.strip() for c in cells):
                continue  # blank line
            errs: list[str] = []
            if len(cells) > len(cols):
                errs.append(f"{len(cells)} cells but {len(cols)} columns")
            row = {c: (cells[i].strip() if i < len(cells) else "") for i, c in enumerate(cols)}
            vals, more = _parse_row(row, base)
            errs += more
            rid = vals["id"]
            if rid:
                key = rid.lower()  # output folders must differ on case-insensitive file systems too
                if key in seen:
                    errs.append(f"duplicate id {rid!r} (first on line {seen[key]})")
                else:
                    seen[key] = line
            if errs:
                problems.append(f"line {line}: " + "; ".join(errs))
                continue
            items.append(BatchItem(line=line, **vals))
    except csv.Error as exc:
        problems.append(f"line {reader.line_num}: {exc}")
    if problems:
        raise BadInputError(
            f"manifest {path}: {len(problems)} bad row(s), nothing was started:\n  " + "\n  ".join(problems)
        )
    if not items:
        raise BadInputError(f"manifest {path}: no vessel rows")
    return items


# ----------------------------------------------------------------------------- hashing
def input_sha256(item: BatchItem, parameters: dict) -> str:
    """SHA-256 over the input files' bytes and the effective parameters of a vessel.

    Parameters
    ----------
    item : BatchItem
    parameters : dict
        From :meth:`BatchItem.parameters`.

    Returns
    -------
    str
        Hex digest; equal digests mean the same computation.
    """
    h = hashlib.sha256(b"vesselcgal-batch-v1\0")
    # A scan's role is hashed only when there is one: the digests of S/I/E rows stay what they were.
    for role in ("shell", "inner", "exterior") + (("scan",) if item.scan is not None else ()):
        p = getattr(item, role)
        h.update(role.encode() + b"\0")
        if p is None:
            h.update(b"-\0")
            continue
        h.update(str(os.path.getsize(p)).encode() + b"\0")
        with open(p, "rb") as fh:
            for chunk in iter(lambda: fh.read(1 << 20), b""):
                h.update(chunk)
    h.update(json.dumps(parameters, sort_keys=True).encode())
    return h.hexdigest()


# ----------------------------------------------------------------------------- one vessel
def _status_of(report: dict) -> str:
    if not report.get("converged"):
        return "not_converged"
    if not report.get("valid"):
        return "invalid"
    return "ok"


def reconstruct_item(item: BatchItem, parameters: dict) -> dict:
    """Reconstruct one vessel (runs on a Dask worker); never raises for a vessel's own failure.

    Parameters
    ----------
    item : BatchItem
    parameters : dict
        Effective parameters (:meth:`BatchItem.parameters`).

    Returns
    -------
    dict
        ``status`` (ok / not_converged / invalid / error), ``seconds``, and either
        ``mesh`` (trimesh.Trimesh) and ``report`` (dict), or ``error`` ("Type: message").
    """
    t = time.perf_counter()
    try:
        res = reconstruct_with(item.shell, item.inner, item.exterior, ReconstructOptions(**parameters), scan=item.scan)
    except Exception as exc:  # one vessel's failure must not stop the batch
        return {"status": "error", "error": f"{type(exc).__name__}: {exc}", "seconds": time.perf_counter() - t}
    return {"status": _status_of(res.report), "mesh": res.mesh, "report": res.report,
            "seconds": time.perf_counter() - t}


def _summary_row(rid: str, status: str, report: dict | None, seconds: float | None, error: str | None) -> dict:
    rep = report or {}
    return {
        "id": rid,
        "status": status,
        "converged": rep.get("converged"),
        "iterations": len(rep["iterations"]) if "iterations" in rep else None,
        "k_mm": rep.get("k_mm"),
        "relative_error": rep.get("relative_error"),
        "material_volume_cm3": rep.get("material_volume_cm3"),
        "capacity_ml": rep.get("capacity_ml"),
        "seconds": seconds,
        "error": error,
    }


def _load_done_report(vdir: Path, digest: str) -> tuple[dict | None, bool]:
    """(report, stale): the stored report if it is complete and for these inputs."""
    rpath = vdir / REPORT_NAME
    if not rpath.is_file():
        return None, False
    try:
        rep = json.loads(rpath.read_text())
    except (OSError, ValueError):
        return None, False  # unreadable: ours and incomplete, recompute
    if not isinstance(rep, dict) or rep.get("input_sha256") != digest:
        return None, True
    if not (vdir / MESH_NAME).is_file():
        return None, False
    return rep, False


def _remove_temp_files(vdir: Path) -> None:
    """Leftovers of atomic writes interrupted by a kill (``.vessel.ply.XXXX`` etc.)."""
    if not vdir.is_dir():
        return
    for name in (MESH_NAME, REPORT_NAME, CURVE_NAME, ERROR_NAME):
        for tmp in vdir.glob(f".{name}.*"):
            tmp.unlink(missing_ok=True)
    if (vdir / FIGURES_DIR).is_dir():
        for tmp in (vdir / FIGURES_DIR).glob(".*"):
            tmp.unlink(missing_ok=True)


def _write_extras(item: BatchItem, parameters: dict, mesh_mm, report: dict, vdir: Path, *, figures: bool,
                  say: Callable[[str], None]) -> None:
    """What ``vesselcgal reconstruct`` writes besides the mesh and the report: the filling curve and, with
    ``figures``, the figures; recorded in ``report`` (which the caller writes last).

    Leftovers of an earlier computation of this vessel that this one does not make are removed, so the
    folder never mixes two computations.  A figure that cannot be drawn does not fail the vessel: the
    report says why (``figures_error``) and a line is printed.
    """

    curve = vdir / CURVE_NAME
    if report.get("capacity") is not None:
        write_filling_curve(report["capacity"]["filling_curve"], curve)
        report["filling_curve_csv"] = str(curve)
    else:
        curve.unlink(missing_ok=True)
    if not figures:
        for p in figure_paths(vdir / FIGURES_DIR):
            p.unlink(missing_ok=True)
        return
    try:
        report["figures"] = _draw_figures(item, parameters, mesh_mm, report, vdir)
    except VesselError as exc:
        report["figures_error"] = str(exc)
        say(f"{item.id}: no figures: {exc}")


def _draw_figures(item: BatchItem, parameters: dict, mesh_mm, report: dict, vdir: Path) -> list[str]:
    """Write ``vdir/figures/`` as ``vesselcgal reconstruct --figures`` does; the paths written."""

    scale = UNITS_TO_MM[parameters["units"]]

    def in_mm(path: Path | None, what: str):
        if path is None:
            return None
        m = load_mesh(path, what=what)
        m.vertices = m.vertices * scale
        return m

    if item.scan is not None:  # the split again (it is deterministic) for the figures' S and I
        shell, inner, _, _ = split_inputs(item.scan, ReconstructOptions(**parameters))
        shell_mm, inner_mm = (None if m is None else in_mm(m, what) for m, what in ((shell, "shell S"),
                                                                                    (inner, "inner I")))
    else:
        shell_mm, inner_mm = in_mm(item.shell, "shell S"), in_mm(item.inner, "inner I")
    written = write_figures(mesh_mm, report, shell_mm, inner_mm, vdir / FIGURES_DIR, units="mm", overwrite=True)
    for p in set(figure_paths(vdir / FIGURES_DIR)) - set(written.values()):
        p.unlink(missing_ok=True)  # e.g. a filling curve of an earlier computation that had a capacity
    return [str(p) for p in written.values()]


def _has_figures(vdir: Path, report: dict) -> bool:
    """Whether a done vessel's folder holds every figure its report allows (as :func:`write_figures` draws them)."""
    names = ["coloured.ply", "cross_section.png"]
    names += ["convergence.png"] if report.get("iterations") else []
    names += ["filling_curve.png"] if report.get("capacity") else []
    return all((vdir / FIGURES_DIR / n).is_file() for n in names)


def _draw_done_figures(item: BatchItem, parameters: dict, report: dict, vdir: Path,
                       say: Callable[[str], None]) -> None:
    """Figures for a vessel done before without them, from its mesh and report (the report is left as it is)."""

    try:
        _draw_figures(item, parameters, load_mesh(vdir / MESH_NAME, what="vessel"), report, vdir)
    except VesselError as exc:
        say(f"{item.id}: no figures: {exc}")
        return
    say(f"{item.id}: figures drawn for the vessel done before")


# ----------------------------------------------------------------------------- outputs
def _csv_cell(v: Any) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v) if math.isfinite(v) else ""
    return str(v)


def write_summary_csv(rows: Sequence[dict], path: str | os.PathLike) -> Path:
    """Write the summary rows (sorted by id) as CSV, atomically."""
    buf = _stdio.StringIO(newline="")
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(SUMMARY_COLUMNS)
    for r in sorted(rows, key=lambda r: r["id"]):
        w.writerow([_csv_cell(r[c]) for c in SUMMARY_COLUMNS])
    path = Path(path)
    atomic_write_bytes(path, buf.getvalue().encode())
    return path


def _status_counts(rows: Sequence[dict]) -> str:
    counts: dict[str, int] = {}
    for r in rows:
        counts[r["status"]] = counts.get(r["status"], 0) + 1
    return f"{len(rows)} vessels: " + ", ".join(f"{n} {s}" for s, n in sorted(counts.items()))


def _save_png(fig: Any, path: str | os.PathLike) -> Path:
    buf = _stdio.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    path = Path(path)
    atomic_write_bytes(path, buf.getvalue())
    return path


def write_summary_png(rows: Sequence[dict], reports: dict[str, dict], path: str | os.PathLike) -> Path:
    """Draw the batch's capacities as a PNG, atomically: brim-full capacity per vessel and every filling curve.

    Parameters
    ----------
    rows : sequence of dict
        Summary rows (the capacities; vessels without one are named "n/a").
    reports : dict of str to dict
        Per-vessel reports by id, for the filling curves (vessels without a report are left out).
    path : path-like
    """
    from matplotlib import colormaps  # lazy: matplotlib (0.3 s) only for the figures
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    ordered = sorted(rows, key=lambda r: r["id"])
    fig = Figure(figsize=(14, max(4.8, 1.2 + 0.22 * len(ordered))), layout="constrained")
    FigureCanvasAgg(fig)
    ax_c, ax_f = fig.subplots(1, 2, width_ratios=[1, 1.4])
    colours = colormaps["tab10" if len(ordered) <= 10 else "tab20"]
    status_colour = {"ok": "tab:blue", "skipped": "tab:blue", "not_converged": "tab:orange", "invalid": "tab:red"}
    ys = list(range(len(ordered)))[::-1]  # the first id on top
    # A skipped vessel is shown with the outcome it had when it was done.
    was = [(reports.get(r["id"]) or {}).get("status") if r["status"] == "skipped" else r["status"] for r in ordered]
    was = [w or r["status"] for w, r in zip(was, ordered)]
    caps = [r["capacity_ml"] for r in ordered]
    ax_c.barh(ys, [0.0 if c is None else float(c) for c in caps], height=0.7,
              color=[status_colour.get(w, "0.6") for w in was])
    for y, r, c in zip(ys, ordered, caps):
        ax_c.annotate("n/a" if c is None else f"{float(c):.1f}", (0.0 if c is None else float(c), y),
                      xytext=(3, 0), textcoords="offset points", va="center", fontsize=7)
    ax_c.set_yticks(ys, [r["id"] + ("" if w in ("ok", "skipped") else f" ({w})") for r, w in zip(ordered, was)],
                    fontsize=7)
    ax_c.set_xlim(0, 1.15 * max([float(c) for c in caps if c is not None], default=1.0))
    ax_c.set_xlabel("brim-full capacity (ml)")
    ax_c.set_title("capacity per vessel")
    ax_c.grid(True, axis="x", alpha=0.3)
    drawn = 0
    for n, r in enumerate(ordered):
        cap = (reports.get(r["id"]) or {}).get("capacity") or {}
        curve = cap.get("filling_curve") or []
        if len(curve) < 2:
            continue
        floor = float(cap.get("floor_height_mm", curve[0][0]))
        ax_f.plot([h - floor for h, _ in curve], [v for _, v in curve], "-", lw=1.4, color=colours(n % colours.N),
                  label=r["id"])
        drawn += 1
    if drawn:
        if drawn <= 30:
            ax_f.legend(fontsize=6, loc="upper left", ncols=1 + drawn // 16)
    else:
        ax_f.text(0.5, 0.5, "no filling curve", ha="center", va="center", transform=ax_f.transAxes)
    ax_f.set_xlabel("fill height above the cavity floor (mm)")
    ax_f.set_ylabel("volume (ml)")
    ax_f.set_title("filling curves")
    ax_f.grid(True, alpha=0.3)
    fig.suptitle(_status_counts(rows), fontsize=10)
    return _save_png(fig, path)


def write_timings_png(rows: Sequence[dict], reports: dict[str, dict], path: str | os.PathLike) -> Path:
    """Draw the batch's timings as a PNG, atomically: seconds per stage per vessel and the iterations.

    Parameters
    ----------
    rows : sequence of dict
        Summary rows.
    reports : dict of str to dict
        Per-vessel reports by id (vessels without a report are left out).
    path : path-like
    """
    from matplotlib import colormaps  # lazy: matplotlib (0.3 s) only for the figures
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.ticker import MaxNLocator

    ids = sorted(reports)
    stages = sorted({s for i in ids for s in reports[i].get("timings_s", {})})
    fig = Figure(figsize=(12, 4.8), layout="constrained")
    FigureCanvasAgg(fig)
    ax_t, ax_i = fig.subplots(1, 2, width_ratios=[2.2, 1])
    if ids:
        bottom = [0.0] * len(ids)
        colours = colormaps["tab20"]
        for n, s in enumerate(stages):
            vals = [float(reports[i].get("timings_s", {}).get(s, 0.0)) for i in ids]
            ax_t.bar(range(len(ids)), vals, bottom=bottom, label=s, width=0.8, color=colours(n % 20))
            bottom = [b + v for b, v in zip(bottom, vals)]
        ax_t.set_xticks(range(len(ids)), ids, rotation=60, ha="right", fontsize=7)
        ax_t.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.0, 1.0), title="stage", title_fontsize=7)
    else:
        ax_t.text(0.5, 0.5, "no finished vessel", ha="center", va="center", transform=ax_t.transAxes)
    ax_t.set_ylabel("time (s)")
    ax_t.set_title("time per stage")
    its = [r["iterations"] for r in rows if r["iterations"] is not None]
    if its:
        lo, hi = min(its), max(its)
        ax_i.hist(its, bins=[b - 0.5 for b in range(lo, hi + 2)], edgecolor="black")
    ax_i.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax_i.yaxis.set_major_locator(MaxNLocator(integer=True))
    ax_i.set_xlabel("full solver iterations")
    ax_i.set_ylabel("vessels")
    ax_i.set_title("iterations")
    fig.suptitle(_status_counts(rows), fontsize=10)
    return _save_png(fig, path)


# ----------------------------------------------------------------------------- running
def default_workers() -> int:
    """Number of cores available to this process."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def _row_text(row: dict) -> str:
    """One vessel's outcome in a line: status, k, δ, capacity (or the error) and seconds."""
    if row["status"] == "error":
        what = row["error"]
    else:
        cap, k, rel = row["capacity_ml"], row["k_mm"], row["relative_error"]
        what = ", ".join(t for t in (
            f"k = {k:.3f} mm" if k is not None else "",
            f"δ = {rel:+.1e}" if rel is not None else "",
            f"capacity {'n/a' if cap is None else f'{cap:.2f} ml'}",
        ) if t)
    seconds = row["seconds"]
    return what + (f"; {seconds:.1f} s" if isinstance(seconds, (int, float)) and math.isfinite(seconds) else "")


class _Progress:
    """The batch's progress on stderr: a tqdm bar (vessels done of those to compute, running, failed,
    elapsed and the estimate left) and one line per vessel, skipped ones included.

    Disabled (``enabled=False``), every method does nothing.
    """

    def __init__(self, total: int, enabled: bool) -> None:
        self.enabled = enabled
        self.running = 0
        self.failed = 0
        self.bar = None
        if enabled:
            self.bar = tqdm(total=total, unit="vessel", desc="vessels", file=sys.stderr, dynamic_ncols=True,
                            bar_format="{desc}: {n_fmt}/{total_fmt} done |{bar:20}| [{elapsed}<{remaining}]{postfix}")

    def line(self, text: str) -> None:
        if self.bar is not None:
            self.bar.write(text, file=sys.stderr)

    def stage(self, text: str) -> None:
        """What the batch is doing before any vessel runs (checking inputs, starting the cluster)."""
        if self.bar is not None:
            self.bar.set_postfix_str(text)

    def set_running(self, n: int) -> None:
        self.running = n
        if self.bar is not None:
            self.bar.set_postfix_str(f"running {n}, failed {self.failed}")

    def done(self, row: dict) -> None:
        if row["status"] == "error":
            self.failed += 1
        self.running = max(0, self.running - 1)
        if self.bar is not None:
            self.bar.write(f"{row['id']}: {row['status']} ({_row_text(row)})", file=sys.stderr)
            self.bar.set_postfix_str(f"running {self.running}, failed {self.failed}", refresh=False)
            self.bar.update(1)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


class BatchInterrupted(VesselError):
    """A batch stopped by SIGINT or SIGTERM after shutting its cluster down; finished vessels are kept.

    Attributes
    ----------
    signum : int
        The signal received.
    finished : list of str
        Ids finished (and written) in this run before the signal.
    """

    def __init__(self, signum: int, finished: list[str]) -> None:
        name = signal.Signals(signum).name
        super().__init__(f"interrupted by {name}: {len(finished)} vessel(s) finished in this run are kept; "
                         "run the same command again to compute the rest")
        self.signum = signum
        self.finished = finished


@contextlib.contextmanager
def _signals_interrupt() -> Iterator[list[int]]:
    """SIGINT and SIGTERM raise KeyboardInterrupt here (in the main thread), so the cluster is shut down cleanly.

    Yields the list of signals received.  A second signal during the shutdown
    takes its default action (a hard stop).
    """
    received: list[int] = []
    if threading.current_thread() is not threading.main_thread():
        yield received
        return
    watched = (signal.SIGINT, signal.SIGTERM)

    def handler(signum: int, frame: Any) -> None:
        received.append(signum)
        for s in watched:
            signal.signal(s, signal.SIG_DFL)
        raise KeyboardInterrupt

    previous = {s: signal.signal(s, handler) for s in watched}
    try:
        yield received
    finally:
        for s, h in previous.items():
            signal.signal(s, h)


def _parse_memory_limit(memory_limit: str | int | float | None) -> str | int | None:
    if memory_limit is None or memory_limit == "auto":
        return memory_limit
    from dask.utils import parse_bytes  # lazy: Dask and distributed (0.35 s) only for a batch

    try:
        n = parse_bytes(memory_limit) if isinstance(memory_limit, str) else int(memory_limit)
    except (ValueError, TypeError):
        raise BadInputError(f"memory limit must be like '4GB', '1500MiB' or 'auto', got {memory_limit!r}") from None
    if n < 0:
        raise BadInputError(f"memory limit must not be negative, got {memory_limit!r}")
    return n


def _checked_run(items: Sequence[BatchItem], out_dir, workers, scheduler, memory_limit) -> tuple[Path, Any]:
    """The batch's own arguments checked before any work: ``(output folder, parsed memory limit)``."""
    if workers is not None and (not isinstance(workers, int) or workers < 1):
        raise BadInputError(f"workers must be a positive integer, got {workers!r}")
    mem = _parse_memory_limit(memory_limit)
    if not scheduler and isinstance(mem, int) and 0 < mem < WORKER_BASE_BYTES:
        raise BadInputError(
            f"the memory limit of {_memory_text(memory_limit)} per worker (--memory-limit) is less than a worker "
            f"holds before any vessel (about {WORKER_BASE_BYTES / 1e6:.0f} MB: Python, numpy, trimesh, the CGAL "
            "core and Dask), so no vessel could run; give a larger limit (e.g. 2GB) or 'auto'"
        )
    ids = [it.id for it in items]
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise BadInputError(f"duplicate vessel ids: {', '.join(dup)}")
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise BadInputError(f"output {out} exists and is not a folder")
    check_writable([out / SUMMARY_CSV])  # before any work: the folder can be made and takes files
    return out, mem


def _done_and_pending(items: Sequence[BatchItem], out: Path, digests: dict[str, str], force: bool):
    """``(rows, reports, pending, changed, retried)``: the vessels done before with the same inputs and
    parameters (their summary rows and reports) and those to compute (changed: made from other inputs or
    parameters; retried: did not converge)."""
    rows: dict[str, dict] = {}
    reports: dict[str, dict] = {}
    pending: list[BatchItem] = []
    changed: list[str] = []
    retried: list[str] = []
    for it in items:
        rep, is_stale = _load_done_report(out / it.id, digests[it.id])
        if rep is not None and not force and _status_of(rep) != "not_converged":
            rows[it.id] = _summary_row(it.id, "skipped", rep, rep.get("seconds"), None)
            reports[it.id] = rep
            continue
        if rep is not None and not force:
            retried.append(it.id)  # did not converge: tried again, like a failed one (its outputs are kept till then)
        if is_stale:
            changed.append(it.id)  # made from other inputs or parameters: computed again, its outputs replaced
        pending.append(it)
    return rows, reports, pending, changed, retried


def _finisher(out: Path, digests: dict, params: dict, rows: dict, reports: dict, not_ok: set, computed: list, *,
              figures: bool, ui: "_Progress") -> Callable[[BatchItem, dict], None]:
    """What is done as each vessel's task completes: its files written (the report last, it marks the
    vessel done; an error.json for a failure), its summary row recorded in ``rows``."""

    def finish(it: BatchItem, res: dict) -> None:
        vdir = out / it.id
        seconds = float(res["seconds"])
        if res["status"] == "error":
            write_json({"id": it.id, "status": "error", "error": res["error"], "input_sha256": digests[it.id],
                        "seconds": seconds}, vdir / ERROR_NAME)
            row = _summary_row(it.id, "error", None, seconds, res["error"])
        else:
            rep = dict(res["report"])
            rep.update(
                id=it.id,
                status=res["status"],
                input_sha256=digests[it.id],
                seconds=seconds,
                inputs={r: (None if getattr(it, r) is None else str(getattr(it, r)))
                        for r in ("shell", "inner", "exterior", "scan")},
                parameters=params[it.id],
                output_units="mm",
                mesh_file=MESH_NAME,
            )
            # In millimetres whatever the row's units (the PLY header says so), like `vesselcgal reconstruct`.
            mesh_mm = res["mesh"].copy()
            mesh_mm.vertices = mesh_mm.vertices * UNITS_TO_MM[params[it.id]["units"]]
            write_mesh(mesh_mm, vdir / MESH_NAME, units="mm")
            _write_extras(it, params[it.id], mesh_mm, rep, vdir, figures=figures, say=ui.line)
            write_json(rep, vdir / REPORT_NAME)  # last: the report marks the vessel done
            (vdir / ERROR_NAME).unlink(missing_ok=True)
            reports[it.id] = rep
            row = _summary_row(it.id, res["status"], rep, seconds, None)
        if row["status"] != "ok":
            not_ok.add(it.id)
        rows[it.id] = row
        computed.append(it.id)
        ui.done(row)

    return finish


def run_batch(
    items: Sequence[BatchItem],
    out_dir: str | os.PathLike,
    *,
    workers: int | None = None,
    scheduler: str | None = None,
    memory_limit: str | int | None = "auto",
    options: ReconstructOptions | None = None,
    force: bool = False,
    progress: bool = True,
    figures: bool = False,
    **option_values: Any,
) -> BatchSummary:
    """Reconstruct every vessel of a batch on Dask, skipping those already done.

    Parameters
    ----------
    items : sequence of BatchItem
        From :func:`load_manifest` (ids must be unique).
    out_dir : path-like
        Output folder: ``<id>/vessel.ply``, ``<id>/report.json`` and ``<id>/report_filling_curve.csv``
        (what ``vesselcgal reconstruct`` writes; or ``<id>/error.json``), ``summary.csv``,
        ``summary.png`` (capacities, filling curves) and ``timings.png``.
    workers : int, optional
        Worker processes of the local cluster (default: the number of cores, at most
        the number of vessels to compute); ignored with ``scheduler``.
    scheduler : str, optional
        Address of an existing Dask scheduler (``tcp://host:port``) instead of a local cluster.
    memory_limit : str or int or None
        Memory limit per local worker (``"4GB"``, bytes, ``"auto"`` = RAM / workers, None or 0 = none).
        A limit below what a worker holds before any vessel (:data:`WORKER_BASE_BYTES`) is refused,
        and the grid check counts only the rest of it.  A worker exceeding it is restarted and its
        vessel tried once more, then recorded as an error naming the limit; the other vessels go on.
    options : ReconstructOptions, optional
        Every vessel's options; a row's cells (resolution, epsilon, up, units and its target)
        replace theirs.
    force : bool
        Recompute every vessel, even those done with the same inputs and parameters.
        (Without it, done vessels are kept and those whose inputs or parameters
        changed are computed again; :attr:`BatchSummary.changed` lists them.)
    progress : bool
        Show a progress bar on stderr (vessels done, running, failed, elapsed, estimate)
        and a line per vessel, skipped ones included.
    figures : bool
        Also write each vessel's figures into ``<id>/figures/`` (those of ``vesselcgal
        reconstruct --figures``); done vessels that lack them get them too.
    **option_values
        Fields of :class:`~vesselcgal.options.ReconstructOptions` (``engine=``, ``resolution=``...)
        over ``options``.

    Returns
    -------
    BatchSummary

    Raises
    ------
    BadInputError
        Bad options, duplicate ids, a vessel whose inputs a reconstruction would
        refuse (every such vessel listed, see :func:`check_items`), or an
        unreachable scheduler; nothing is computed then.
    BatchInterrupted
        SIGINT or SIGTERM arrived (in the main thread): the cluster was shut
        down, the vessels finished so far are kept; a re-run resumes.
    """
    t0 = time.perf_counter()
    options = options_with(options, **option_values)
    out, mem = _checked_run(items, out_dir, workers, scheduler, memory_limit)

    params = {it.id: it.parameters(options) for it in items}
    digests = {it.id: input_sha256(it, params[it.id]) for it in items}
    rows, reports, pending, changed, retried = _done_and_pending(items, out, digests, force)

    ui = _Progress(len(pending), progress)  # closed by the `finally` below
    for rid in sorted(rows):
        was = reports[rid].get("status") or _status_of(reports[rid])
        ui.line(f"{rid}: skipped, done before ({was}; {_row_text(rows[rid])})")
    if retried:
        ui.line(f"{len(retried)} vessel(s) did not converge before, computed again: {_shown(retried)}")
    if changed and not force:
        ui.line(f"{len(changed)} vessel(s) changed inputs or parameters since their outputs were made, "
                f"computed again: {_shown(changed)}")

    # OUT is created by the first write (after the cluster is reached), so a failed start leaves nothing.
    not_ok = {i for i, r in rows.items() if not (reports[i].get("converged") and reports[i].get("valid"))}
    computed: list[str] = []

    finish = _finisher(out, digests, params, rows, reports, not_ok, computed, figures=figures, ui=ui)

    with _signals_interrupt() as received:
        try:
            if pending:
                ui.stage(f"checking the inputs of {len(pending)} vessel(s)")
                # A local worker's grid must fit in its limit less what the worker holds before any vessel.
                budget = mem - WORKER_BASE_BYTES if not scheduler and isinstance(mem, int) and mem > 0 else None
                check_items(pending, params, memory_bytes=budget)
                for it in pending:
                    _remove_temp_files(out / it.id)
                tasks = [(it, params[it.id], f"vessel-{it.id}-{digests[it.id][:16]}") for it in pending]
                _run_on_dask(tasks, finish, workers=workers, scheduler=scheduler, memory_limit=mem,
                             limit_text=_memory_text(memory_limit) if mem else None,
                             on_stage=ui.stage, on_running=ui.set_running)
        except KeyboardInterrupt:
            if not received:
                raise  # not one of our signals (e.g. raised by code)
            ui.close()  # before the caller prints the message
            raise BatchInterrupted(received[0], list(computed)) from None
        finally:
            ui.close()

    if figures:
        # Done vessels of an earlier run without figures get theirs now, from their files.
        for it in items:
            if rows[it.id]["status"] == "skipped" and not _has_figures(out / it.id, reports[it.id]):
                _draw_done_figures(it, params[it.id], reports[it.id], out / it.id, say=ui.line)
    ordered = [rows[i] for i in sorted(rows)]
    csv_path = write_summary_csv(ordered, out / SUMMARY_CSV)
    png_path = write_summary_png(ordered, reports, out / SUMMARY_PNG)
    timings_path = write_timings_png(ordered, reports, out / TIMINGS_PNG)
    return BatchSummary(rows=ordered, out_dir=out, csv_path=csv_path, png_path=png_path, timings_path=timings_path,
                        wall_s=time.perf_counter() - t0, computed=computed, changed=sorted(changed), _not_ok=not_ok)


def _shown(ids: Sequence[str], limit: int = 10) -> str:
    return ", ".join(ids[:limit]) + (f" and {len(ids) - limit} more" if len(ids) > limit else "")


def check_items(items: Sequence[BatchItem], parameters: dict[str, dict], *, memory_bytes: int | None = None) -> None:
    """Every check a reconstruction makes before any work, on every vessel; all problems in one error.

    The same :func:`vesselcgal.pipeline.check_inputs` that ``vesselcgal reconstruct``
    runs: each mesh is read and analysed, the target compared with the volume
    the shell encloses, the grid with the memory (no field is computed).

    Parameters
    ----------
    items : sequence of BatchItem
    parameters : dict of str to dict
        Effective parameters by id (:meth:`BatchItem.parameters`).
    memory_bytes : int, optional
        Memory a worker may use (default: what this machine has available).

    Raises
    ------
    BadInputError
        Listing each bad vessel with its manifest line and the reason.
    """
    problems = []
    for it in items:
        prm = parameters[it.id]
        try:
            options = ReconstructOptions(**prm)
            shell, inner, exterior = it.shell, it.inner, it.exterior
            if it.scan is not None:  # split as the run will (the split's own errors are the row's)
                shell, inner, exterior, _ = split_inputs(it.scan, options)
            check_inputs(shell, inner, exterior, options, memory_bytes=memory_bytes)
        except BadInputError as exc:
            where = f"line {it.line} ({it.id})" if it.line else it.id
            problems.append(f"{where}: {exc}")
    if problems:
        raise BadInputError(f"{len(problems)} vessel(s) cannot be reconstructed, nothing was started:\n  "
                            + "\n  ".join(problems))


def _run_on_dask(
    tasks: Sequence[tuple[BatchItem, dict, str]],
    finish: Callable[[BatchItem, dict], None],
    *,
    workers: int | None,
    scheduler: str | None,
    memory_limit: str | int | None,
    limit_text: str | None = None,
    on_stage: Callable[[str], None] = lambda text: None,
    on_running: Callable[[int], None] = lambda n: None,
) -> None:
    """Submit one task per (item, parameters, key) and call ``finish(item, result)`` as each completes.

    The key holds the input hash, so the same computation submitted twice to a
    shared scheduler runs once, and different inputs never collide.  No more
    tasks are submitted than the cluster has threads: a task queued on a
    worker would be blamed for that worker's death too (Dask counts every task
    assigned to a dying worker), so a vessel that kills its worker fails alone.
    A worker killed for its memory fails the vessel it ran with the limit in
    the message; workers killed again and again while running none of the
    vessels (a limit below what an idle worker uses) fail the vessels left,
    so the batch ends instead of waiting for a worker that never lives.
    ``on_running(n)`` is told, about once a second, how many of the tasks are
    being computed.  Leaving the function by an exception (KeyboardInterrupt
    on a signal) closes the client and the local cluster.
    """
    from distributed import Client, KilledWorker  # lazy: Dask and distributed (0.35 s) only for a batch

    # The limit as the user gave it, for the messages (none on a shared cluster: its workers have their own).
    limit_text = None if scheduler else (limit_text or _memory_text(memory_limit))
    with contextlib.ExitStack() as stack:
        if scheduler:
            on_stage(f"connecting to {scheduler}")
            try:
                client = stack.enter_context(Client(scheduler, timeout="20s", set_as_default=False))
            except (OSError, TimeoutError) as exc:
                raise BadInputError(f"cannot connect to the Dask scheduler at {scheduler}: {exc}") from exc
        else:
            n = min(workers or default_workers(), len(tasks))
            on_stage(f"starting a local cluster of {n} worker(s)")
            cluster = stack.enter_context(_local_cluster(n, memory_limit, limit_text))
            client = stack.enter_context(Client(cluster, set_as_default=False))
        submitted: set = set()  # keys of our tasks
        killed = _WorkerDeaths(client, submitted)
        waiting = list(tasks)
        futures: dict = {}  # key -> (future, item)
        next_poll = 0.0
        slots = 1
        idle_since = None
        while waiting or futures:
            if time.monotonic() >= next_poll:
                try:
                    threads = client.nthreads()
                    slots = max(1, sum(threads.values()))
                    # Tasks assigned to a worker beyond its threads are queued there, not running.
                    on_running(sum(min(threads.get(w, 1), sum(k in futures for k in keys))
                                   for w, keys in client.processing().items()))
                    killed.update()
                except (OSError, TimeoutError):
                    pass  # a count missed is no reason to stop
                next_poll = time.monotonic() + 1.0
                # Only on our own cluster (a shared one's workers also run others' tasks), and only when it
                # lasts: the removal of a worker that ran a vessel may be logged a moment after its kill.
                if scheduler or killed.idle < IDLE_KILLS_TO_GIVE_UP:
                    idle_since = None
                elif idle_since is None:
                    idle_since = time.monotonic()
                if idle_since is not None and time.monotonic() - idle_since >= 3.0:
                    # No vessel can run where even an idle worker is killed: fail the rest, end the batch.
                    why = killed.idle_message(limit_text)
                    for f, it in list(futures.values()):
                        f.cancel()
                        finish(it, {"status": "error", "error": why, "seconds": float("nan")})
                    for it, _, _ in waiting:
                        finish(it, {"status": "error", "error": why, "seconds": float("nan")})
                    return
            while waiting and len(futures) < slots:
                it, prm, key = waiting.pop(0)
                f = client.submit(reconstruct_item, it, prm, key=key, retries=0)
                futures[f.key] = (f, it)
                submitted.add(f.key)
            done = [f for f, _ in futures.values() if f.done()]
            if not done:
                time.sleep(0.1)
                continue
            for fut in done:
                it = futures.pop(fut.key)[1]
                try:
                    res = fut.result()
                except KilledWorker as exc:
                    with contextlib.suppress(OSError, TimeoutError):
                        killed.update()
                    res = {"status": "error", "error": killed.task_message(exc, limit_text), "seconds": float("nan")}
                except Exception as exc:  # the task could not run
                    res = {"status": "error", "error": f"{type(exc).__name__}: {exc}", "seconds": float("nan")}
                finish(it, res)
                fut.release()


def _local_cluster(n: int, memory_limit: str | int | None, limit_text: str | None):
    """A local Dask cluster of ``n`` single-threaded worker processes (loopback only, quiet, the cores shared)."""
    import dask  # lazy: Dask and distributed (0.35 s) only for a batch
    from distributed import LocalCluster

    # A vessel that kills its worker (memory limit) is tried once more, then reported.
    with dask.config.set({"distributed.scheduler.allowed-failures": ALLOWED_FAILURES}), \
            _children_ignore_sigint():
        try:
            return LocalCluster(
                n_workers=n,
                threads_per_worker=1,
                processes=True,
                memory_limit=memory_limit,
                dashboard_address=None,
                # The workers' own logs are no news to the user: every failure that matters
                # reaches the batch as a task's exception and is reported per vessel.  At ERROR a
                # shutdown on a signal could print a heartbeat's traceback (the scheduler closed
                # first), so only CRITICAL passes.
                silence_logs=logging.CRITICAL,
                host="127.0.0.1",
                # Share the cores between the workers' native threads (results do not
                # depend on the thread count, only the CPU contention does).
                env={"VESSELCGAL_THREADS": str(max(1, (os.cpu_count() or 1) // n))},
            )
        except (RuntimeError, OSError, TimeoutError) as exc:
            if limit_text is None:
                raise
            # A worker killed while it starts (its nanny kills it above the limit) fails the start.
            raise BadInputError(f"the local Dask workers could not start within the memory limit of "
                                f"{limit_text} per worker (--memory-limit): {exc}; give a larger limit") from exc


#: Times a vessel may kill its worker (memory limit) before it is reported: it is tried once more.
ALLOWED_FAILURES = 1
#: Workers killed for memory while running no vessel, after which the vessels left are failed.
IDLE_KILLS_TO_GIVE_UP = 3
#: What a Dask worker holds before any vessel: Python, numpy, trimesh, manifold3d, the CGAL core and
#: distributed (148 MB measured with this package loaded; 71 MB without it).  A smaller memory
#: limit cannot run a single vessel; the grid check counts the rest of the limit as the vessel's.
WORKER_BASE_BYTES = 160 * 10**6


def _memory_text(memory_limit: str | int | None) -> str | None:
    """The limit as the user wrote it ('50MB'), or in MB; None when there is none."""
    if memory_limit is None or memory_limit == 0:
        return None
    if memory_limit == "auto":
        return "auto (RAM / workers)"
    return f"{memory_limit / 1e6:.0f} MB" if isinstance(memory_limit, int) else str(memory_limit)


class _WorkerDeaths:
    """The workers' deaths the scheduler logged: which were for memory, and which ran none of our tasks.

    The nanny logs each kill for memory (topic ``worker-restart-memory``: worker, pid, rss); the
    scheduler each unexpected removal of a worker with the tasks it was processing (topic ``all``).
    """

    def __init__(self, client, ours: set) -> None:
        self.client = client
        self.ours = ours  # keys of our tasks (the caller adds to it)
        self.memory: list[dict] = []  # nanny events, oldest first
        self.with_task = 0  # unexpected removals of workers that were processing one of ours
        self._seen_removals = 0

    def update(self) -> None:
        """Read the events logged so far."""
        self.memory = [e for _, e in self.client.get_events("worker-restart-memory")]
        removals = [e for _, e in self.client.get_events("all") if e.get("action") == "remove-worker"]
        for e in removals[self._seen_removals:]:
            if not e.get("expected") and set(e.get("processing-tasks", ())) & self.ours:
                self.with_task += 1
        self._seen_removals = len(removals)

    @property
    def idle(self) -> int:
        """Kills for memory of workers that were running none of our tasks."""
        return max(0, len(self.memory) - self.with_task)

    def _terminate_percent(self) -> str:
        import dask  # lazy: Dask and distributed (0.35 s) only for a batch

        fraction = dask.config.get("distributed.worker.memory.terminate", 0.95)
        return f"{100 * float(fraction):.0f} %" if fraction else "all"

    def task_message(self, exc: Exception, limit_text: str | None) -> str:
        """Why a task failed with KilledWorker, naming the memory limit when it was the memory."""
        address = getattr(getattr(exc, "last_worker", None), "address", None)
        tries = {1: "once", 2: "twice"}.get(ALLOWED_FAILURES + 1, f"{ALLOWED_FAILURES + 1} times")
        for attempt in range(2):  # the nanny's event may reach the scheduler just after the removal
            hits = [e for e in self.memory if e.get("worker") == address]
            if hits or attempt:
                break
            time.sleep(0.5)
            with contextlib.suppress(OSError, TimeoutError):
                self.update()
        if hits:
            return (f"killed for memory: its worker was killed {tries} while reconstructing it, at "
                    f"{hits[-1]['rss'] / 1e6:.0f} MB, above {self._terminate_percent()} of the memory limit of "
                    f"{limit_text or 'the workers'} per worker (--memory-limit); give a larger --memory-limit, "
                    "fewer --workers or a lower resolution")
        limit = f"; the memory limit is {limit_text} per worker (--memory-limit)" if limit_text else ""
        return f"its worker died {tries} while reconstructing it (KilledWorker){limit}"

    def idle_message(self, limit_text: str | None) -> str:
        rss = max(e["rss"] for e in self.memory)
        return (f"not run: the workers were killed for memory {self.idle} times before any vessel ran on them, "
                f"at up to {rss / 1e6:.0f} MB, above {self._terminate_percent()} of the memory limit of "
                f"{limit_text or 'the workers'} per worker (--memory-limit); give a larger --memory-limit")


@contextlib.contextmanager
def _children_ignore_sigint() -> Iterator[None]:
    """Worker processes started here ignore SIGINT (they inherit SIG_IGN), so a Ctrl-C at the terminal,
    which reaches the whole process group, stops only the batch, which then closes the cluster itself.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
