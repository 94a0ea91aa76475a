"""Reading input meshes and writing outputs (formats through trimesh), atomically."""

from __future__ import annotations

import contextlib
import contextvars
import json
import os
import tempfile
from pathlib import Path
from typing import Any, Iterable, Sequence

import numpy as np
import trimesh
from trimesh.constants import tol
from trimesh.triangles import nondegenerate

from ._native_loader import default_threads, load_native
from .errors import BadInputError, OutputExistsError
from .formats import COLOURED_FORMATS, MESH_FORMATS  # noqa: F401  (re-exported)
from .memo import cached_value, keep_on, trimesh_cached
from .options import UNITS_TO_MM  # noqa: F401  (re-exported)
from .topology import mesh_part, mesh_topology, stable_argsort

#: Millimetres per unit of each accepted ``--units`` value.



def units_scale(units: str) -> float:
    """Millimetres per input unit; raises BadInputError for unknown units."""
    try:
        return UNITS_TO_MM[units]
    except KeyError:
        raise BadInputError(f"unknown units {units!r}; use one of {', '.join(UNITS_TO_MM)}") from None


def load_mesh(source: Any, *, what: str, cleaning: list[str] | None = None) -> trimesh.Trimesh:
    """A triangle mesh from a path or a trimesh object, checked for basic sanity.

    Duplicate vertices are merged (scans often come as triangle soups) and
    degenerate triangles dropped; each such change is appended to ``cleaning``.

    Raises
    ------
    BadInputError
        Unreadable file, no triangles, or non-finite coordinates; the message
        names ``what`` (e.g. "shell S") and the file.
    """
    if isinstance(source, trimesh.Trimesh):
        mesh = source  # only its vertices and faces are read
        name = what
    else:
        path = Path(source)
        name = f"{what} ({path})"
        if not path.is_file():
            raise BadInputError(f"{name}: file not found")
        try:
            loaded = trimesh.load(path, force="mesh", process=False)
        except Exception as exc:  # trimesh raises many types for corrupt files
            raise BadInputError(f"{name}: cannot read mesh: {exc}") from exc
        if not isinstance(loaded, trimesh.Trimesh):
            raise BadInputError(f"{name}: file holds no triangle mesh")
        mesh = loaded
    # Read only: every cleaning step below makes new arrays, the caller's mesh is never written to.
    verts = np.asarray(mesh.vertices, dtype=np.float64)
    faces = np.asarray(mesh.faces, dtype=np.int64)
    if len(faces) == 0 or len(verts) == 0:
        raise BadInputError(f"{name}: mesh is empty (no triangles)")
    if not np.all(np.isfinite(verts)):
        bad = int(np.sum(~np.all(np.isfinite(verts), axis=1)))
        raise BadInputError(f"{name}: {bad} vertices have NaN or infinite coordinates")
    if faces.min() < 0 or faces.max() >= len(verts):
        raise BadInputError(f"{name}: faces reference vertices that do not exist")
    # trimesh's merge_vertices(digits_vertex=9), update_faces(nondegenerate_faces(height=1e-12)),
    # update_faces(unique_faces()) and remove_unreferenced_vertices(), in this order, on plain
    # arrays: one Trimesh at the end, no intermediate cache hashing.
    keep, inverse = merged_vertices(verts, faces, digits=9)
    merged = len(verts) - len(keep)
    verts, faces = verts[keep], inverse[faces]
    n_faces = len(faces)
    faces = faces[nondegenerate_faces(verts, faces, height=1e-12)]
    faces = faces[unique_faces(faces)]
    if len(faces):
        verts, faces = without_unreferenced_vertices(verts, faces)
    mesh = trimesh.Trimesh(verts, faces, process=False)
    if len(mesh.faces) == 0:
        raise BadInputError(f"{name}: every triangle is degenerate")
    notes = []
    if merged:
        notes.append(f"{what}: merged {merged} duplicate vertices")
    if n_faces - len(mesh.faces):
        notes.append(f"{what}: dropped {n_faces - len(mesh.faces)} degenerate or repeated triangles")
    if cleaning is not None:
        cleaning.extend(notes)
    return mesh


def merge_vertices(mesh: trimesh.Trimesh, *, digits: int) -> None:
    """``mesh.merge_vertices(digits_vertex=digits)`` for a mesh without normals or texture (see :func:`merged_vertices`).

    Meshes with vertex normals or texture coordinates (which trimesh's merge
    also compares) are left to trimesh.
    """
    if (mesh.visual.kind is not None or trimesh_cached(mesh, "vertex_normals") is not None
            or len(mesh.vertices) == 0 or len(mesh.faces) == 0):
        mesh.merge_vertices(digits_vertex=digits)
        return
    keep, inverse = merged_vertices(np.asarray(mesh.vertices), np.asarray(mesh.faces), digits=digits)
    mesh.update_vertices(mask=keep, inverse=inverse)


def merged_vertices(vertices: np.ndarray, faces: np.ndarray, *, digits: int) -> tuple[np.ndarray, np.ndarray]:
    """The vertices kept by trimesh's ``merge_vertices(digits_vertex=digits)`` and where each one goes.

    The same grouping (referenced vertices equal once rounded to ``digits``
    decimals), the same kept vertex (the first of each group) and order (of
    first occurrence) as trimesh's, which sorts the rows as opaque byte
    strings, much slower. Unreferenced vertices are dropped, as trimesh does.

    Returns
    -------
    keep : (K,) int
        Indices of the kept vertices, in their new order.
    inverse : (V,) int
        New index of every old vertex (0 for unreferenced ones): the merged
        faces are ``inverse[faces]``.
    """

    vertices = np.asarray(vertices, dtype=np.float64)
    faces = np.asarray(faces)
    referenced = np.zeros(len(vertices), dtype=bool)
    referenced[faces] = True
    try:
        # A hash of the rounded rows, natively: groups numbered by first occurrence directly.
        group, first = load_native().weld_rounded(vertices, referenced, float(10**digits))
    except ValueError:  # a coordinate beyond int64 once scaled: numpy's rows, as trimesh
        return _merged_vertices_by_sort(vertices, referenced, digits)
    group[group < 0] = 0
    return first, group


def _merged_vertices_by_sort(vertices: np.ndarray, referenced: np.ndarray, digits: int) -> tuple[np.ndarray, np.ndarray]:
    """:func:`merged_vertices` by a lexsort of the rounded rows."""
    rows = (vertices * (10**digits)).round().astype(np.int64)[referenced]
    order = np.lexsort(rows.T[::-1])  # stable: each group's first row is its first occurrence
    s = rows[order]
    new = np.r_[True, np.any(s[1:] != s[:-1], axis=1)]
    first = order[new]  # per group, in sorted order
    rank = np.empty(len(first), dtype=np.int64)
    rank[np.argsort(first)] = np.arange(len(first))  # groups numbered by first occurrence
    inverse_ref = np.empty(len(rows), dtype=np.int64)
    inverse_ref[order] = rank[np.cumsum(new) - 1]
    inverse = np.zeros(len(vertices), dtype=np.int64)
    inverse[referenced] = inverse_ref
    return np.flatnonzero(referenced)[np.sort(first)], inverse


def without_unreferenced_vertices(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``trimesh.Trimesh.remove_unreferenced_vertices()`` on arrays: the used vertices, in order, and the faces on them."""
    referenced = np.zeros(len(vertices), dtype=bool)
    referenced[faces] = True
    if referenced.all():
        return vertices, faces
    inverse = np.zeros(len(vertices), dtype=np.int64)
    inverse[referenced] = np.arange(np.count_nonzero(referenced))
    return vertices[referenced], inverse[faces]


def nondegenerate_faces(vertices: np.ndarray, faces: np.ndarray, *, height: float) -> np.ndarray:
    """``trimesh.Trimesh.nondegenerate_faces(height)``: (F,) bool, both heights of each triangle above ``height``.

    A column-wise estimate settles the faces far from either threshold; the
    others (degenerate or nearly so) get trimesh's own per-face computation,
    so the mask is trimesh's exactly.
    """

    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    # Heights 2A / |a| and 2A / |b| (native, one pass); a factor 2 and the cross product's
    # rounding (relative to |a||b|) cover every difference from trimesh's arithmetic.
    sure = load_native().surely_nondegenerate(v, f, float(height), float(tol.merge))
    out = sure.copy()
    doubt = np.flatnonzero(~sure)
    if len(doubt):
        out[doubt] = nondegenerate(v[f[doubt]], height=height)
    return out


def unique_faces(faces: np.ndarray) -> np.ndarray:
    """``trimesh.Trimesh.unique_faces()``: (F,) bool, the first face of each set of faces on the same vertices."""

    # A hash of each face's sorted corners, natively: the first of each set in one pass.
    return load_native().first_unique_faces(np.ascontiguousarray(faces, dtype=np.int64))


def _unique_faces_by_sort(faces: np.ndarray) -> np.ndarray:
    """:func:`unique_faces` by sorting the faces' keys (what the native hash replaces; the tests compare)."""

    f = np.sort(np.asarray(faces, dtype=np.int64), axis=1)
    mask = np.zeros(len(f), dtype=bool)
    if len(f) == 0:
        return mask
    n = int(f.max()) + 1
    if n**3 > 2**63 - 1:  # no int64 key: trimesh's row unique
        mask[trimesh.grouping.unique_rows(f)[0]] = True
        return mask
    order, keys = stable_argsort((f[:, 0] * n + f[:, 1]) * n + f[:, 2])
    mask[order[np.r_[True, keys[1:] != keys[:-1]]]] = True
    return mask


def drop_stray_pieces(mesh: trimesh.Trimesh, *, what: str, cleaning: list[str], min_area_fraction: float = 0.01) -> trimesh.Trimesh:
    """The mesh without connected pieces smaller than a fraction of the largest one's area.

    Raises
    ------
    BadInputError
        When two or more large pieces remain (the mesh is not one shell).
    """

    n, labels = mesh_topology(mesh).face_components
    if n <= 1:
        return mesh
    areas = np.bincount(labels, weights=mesh.area_faces, minlength=n)
    big = areas >= min_area_fraction * areas.max()
    if big.sum() > 1:
        raise BadInputError(
            f"{what} consists of {int(big.sum())} separate large pieces (areas "
            f"{', '.join(f'{a:.0f}' for a in sorted(areas[big], reverse=True)[:4])} mm²); it must be one shell"
        )
    keep = big[labels]
    out = mesh_part(mesh, keep)[0]  # only the vertices its faces use
    cleaning.append(f"{what}: dropped {n - 1} stray pieces ({int((~keep).sum())} triangles, {areas[~big].sum():.1f} mm²)")
    return out


def _current_umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


_UMASK = _current_umask()


def _publish_new(tmp: str, path: Path) -> None:
    """Give the finished temporary file ``tmp`` the name ``path``, failing if ``path`` exists.

    The existence test and the naming are one step (a hard link, or an
    exclusive create where the file system has no hard links), so of two
    processes writing the same new path exactly one succeeds.
    """
    try:
        os.link(tmp, path)
    except FileExistsError:
        raise OutputExistsError(f"{path} exists; pass --force to overwrite it") from None
    except OSError:  # no hard links here (some network and FAT file systems): claim the name, then replace it
        try:
            os.close(os.open(path, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o666 & ~_UMASK))
        except FileExistsError:
            raise OutputExistsError(f"{path} exists; pass --force to overwrite it") from None
        os.replace(tmp, path)


class _StagedOutputs:
    """Files written inside :func:`all_or_none`: finished as temporary files, named at the end."""

    def __init__(self) -> None:
        self.pending: list[tuple[str, Path, bool]] = []  # (temporary file, final path, overwrite)


#: The :class:`_StagedOutputs` of the innermost :func:`all_or_none` of this thread / task, if any.
_STAGED: contextvars.ContextVar[_StagedOutputs | None] = contextvars.ContextVar("vesselcgal_staged", default=None)


@contextlib.contextmanager
def all_or_none():
    """Every file written in this block appears together at its end, or none does.

    Inside the block :func:`atomic_write_bytes` (so every writer of this module)
    writes each file whole under a temporary name beside its target; when the
    block ends without an exception the files get their names, else the
    temporary files are removed and no output appears. Should naming one fail
    (another run created it meanwhile), the ones named before are removed
    again, so a run never leaves some of its outputs without the others.
    """
    if _STAGED.get() is not None:  # nested: the outer block decides
        yield
        return
    staged = _StagedOutputs()
    token = _STAGED.set(staged)
    published: list[Path] = []
    try:
        yield
        _STAGED.reset(token)
        token = None
        for tmp, path, overwrite in staged.pending:
            _publish(tmp, path, overwrite)
            published.append(path)
    except BaseException:
        for path in published:
            with contextlib.suppress(OSError):
                os.unlink(path)
        raise
    finally:
        if token is not None:
            _STAGED.reset(token)
        for tmp, _path, _overwrite in staged.pending:
            if os.path.lexists(tmp):
                with contextlib.suppress(OSError):
                    os.unlink(tmp)


def _publish(tmp: str, path: Path, overwrite: bool) -> None:
    if overwrite:
        os.replace(tmp, path)
    else:
        _publish_new(tmp, path)


def atomic_write_bytes(path: Path, data: bytes, *, overwrite: bool = True) -> None:
    """Write ``data`` to ``path`` atomically: readers see the old file or the whole new one.

    Inside :func:`all_or_none` the file is only finished under a temporary name
    and gets its own at the block's end, with the block's other files.

    Parameters
    ----------
    path : pathlib.Path
    data : bytes
    overwrite : bool
        Replace an existing file; when False an existing ``path`` raises
        :class:`OutputExistsError` and is left as it was (race-free: see
        :func:`_publish_new`).
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    staged = _STAGED.get()
    try:
        # mkstemp makes files private (0600); outputs get the usual permissions.
        os.chmod(tmp, 0o666 & ~_UMASK)
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        if staged is not None:
            if not overwrite and os.path.lexists(path):  # fail early; naming it at the end checks again
                raise OutputExistsError(f"{path} exists; pass --force to overwrite it")
            staged.pending.append((tmp, path, overwrite))
            tmp = None
        else:
            _publish(tmp, path, overwrite)
    finally:
        if tmp is not None and os.path.lexists(tmp):
            os.unlink(tmp)


def _same_file(a: Path, b: Path) -> bool:
    """``a`` and ``b`` name one file: the same path, a symbolic link to it or a hard link of it."""
    try:
        return os.path.samefile(a, b)
    except OSError:
        return a.resolve() == b.resolve()


def refuse_inputs_as_outputs(outputs: Iterable[str | os.PathLike], inputs: Iterable[str | os.PathLike | None],
                             *, option_of: dict | None = None) -> None:
    """Before any work: fail if an output names an input (also through a link), ``--force`` or not.

    Raises
    ------
    BadInputError
        Naming the output and the input it would replace.
    """
    ins = [Path(p) for p in inputs if isinstance(p, (str, os.PathLike))]
    for out in outputs:
        out = Path(out)
        for src in ins:
            if _same_file(out, src):
                what = (option_of or {}).get(str(out), "an output")
                raise BadInputError(f"{what} {out} is the input {src}; an input is never overwritten, "
                                    "give the output another name")


def check_writable(paths: Iterable[str | os.PathLike]) -> None:
    """Before any work: every output's folder can be made and takes a new file.

    Missing folders are made for the test and removed again; a temporary file
    is created and removed in each folder, so a read-only
    folder, a path under a file (``S.ply/v.ply``) or a pseudo file system is
    found before the run instead of after it. An output that is a folder is
    refused too.

    Raises
    ------
    BadInputError
        Naming the output and its folder and why it cannot be written.
    """
    checked: set[Path] = set()
    for out in paths:
        out = Path(out)
        if out.is_dir():
            raise BadInputError(f"output {out} is a folder; give a file name")
        if out.exists() and not os.access(out, os.W_OK) and os.geteuid() != 0:
            raise BadInputError(f"output {out} exists and cannot be replaced: it is read-only")
        folder = out.parent
        if folder in checked:
            continue
        made: list[Path] = []  # the folders made for the test, removed again: nothing is left before the run
        try:
            missing = [p for p in (folder, *folder.parents) if not p.exists()]
            for p in reversed(missing):
                p.mkdir()
                made.append(p)
            fd, probe = tempfile.mkstemp(prefix=".vesselcgal-write-test.", dir=folder)
            os.close(fd)
            os.unlink(probe)
        except OSError as exc:
            reason = exc.strerror or type(exc).__name__
            raise BadInputError(f"cannot write {out}: the folder {folder} cannot take new files ({reason}); "
                                "nothing was written") from None
        finally:
            for p in reversed(made):
                with contextlib.suppress(OSError):
                    p.rmdir()
        checked.add(folder)


def prepare_outputs(outputs: Iterable[str | os.PathLike], *, force: bool,
                    inputs: Iterable[str | os.PathLike | None] = (), option_of: dict | None = None) -> None:
    """Every check of a command's outputs before any work: not an input, not existing (unless
    ``force``), writable. See :func:`refuse_inputs_as_outputs`, :func:`refuse_existing`,
    :func:`check_writable`.
    """
    outputs = [Path(p) for p in outputs]
    refuse_inputs_as_outputs(outputs, inputs, option_of=option_of)
    refuse_existing(outputs, force=force)
    check_writable(outputs)


def refuse_existing(paths: Iterable[str | os.PathLike], *, force: bool) -> None:
    """Before any work: fail if an output exists and overwriting is not allowed.

    Parameters
    ----------
    paths : iterable of path-like
        Every file the command is going to write.
    force : bool
        ``--force``: existing outputs may be replaced.

    Raises
    ------
    OutputExistsError
        Listing every existing output at once.
    """
    if force:
        return
    existing = sorted({str(p) for p in paths if Path(p).exists()})
    if existing:
        what = existing[0] + " exists" if len(existing) == 1 else ", ".join(existing) + " exist"
        raise OutputExistsError(f"{what}; pass --force to overwrite {'it' if len(existing) == 1 else 'them'} "
                                "(nothing was written)")


def check_output_format(path: str | os.PathLike, *, option: str, formats: Sequence[str] = MESH_FORMATS,
                        why: str = "") -> None:
    """Fail, before any work, when ``path``'s extension is not one of ``formats``.

    Raises
    ------
    BadInputError
        Naming the option, the extension and the supported ones.
    """
    ext = Path(path).suffix.lower().lstrip(".")
    if ext not in formats:
        got = f"format {ext!r}" if ext else "no file extension"
        raise BadInputError(f"{option} {path}: {got}{why}; use one of {', '.join('.' + f for f in formats)}")


#: The PLY header comment that records the units of a mesh this package wrote.
_PLY_UNITS_COMMENT = "comment units "


def declared_units(path: str | os.PathLike) -> str | None:
    """The units a PLY file records in its header (``comment units mm``), else None.

    vesselcgal writes its meshes in millimetres and says so in the PLY header,
    so that measuring them needs no ``--units``.
    """
    path = Path(path)
    if path.suffix.lower() != ".ply" or not path.is_file():
        return None
    with open(path, "rb") as fh:
        head = fh.read(4096)
    if not head.startswith(b"ply"):
        return None
    for line in head.split(b"end_header")[0].decode("ascii", "replace").splitlines():
        if line.startswith(_PLY_UNITS_COMMENT):
            units = line[len(_PLY_UNITS_COMMENT):].strip()
            return units if units in UNITS_TO_MM else None
    return None


def mesh_units(path: str | os.PathLike, given: str | None, *, option: str = "--units") -> tuple[str, str | None]:
    """The units to read a mesh in: those it records, else ``given``, else millimetres.

    Returns
    -------
    units : str
    note : str or None
        Set when ``given`` differs from the units the file records (the
        file's own units are used; the note says so).
    """
    if given is not None:
        units_scale(given)
    declared = declared_units(path) if not hasattr(path, "vertices") else None
    if declared is None:
        return (given or "mm"), None
    note = None
    if given is not None and given != declared:
        note = f"{path} records its units ({declared}); {option} {given} applies only to meshes that do not"
    return declared, note


def canonical_order(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    """The same mesh with vertices sorted by (x, y, z) and faces sorted, orientation kept.

    Boolean and meshing libraries may emit equal geometry in an order that
    depends on memory addresses (e.g. with the thread count); sorting makes the
    written file depend on the geometry alone.
    """

    v = np.asarray(mesh.vertices, dtype=np.float64)
    # vesselcgal.reconstruct sorts its output while it checks it (see keep_written_order).
    order, f = cached_value(mesh, "written_order") or canonical_order_arrays(v, np.asarray(mesh.faces))
    return trimesh.Trimesh(v[order], f, process=False)


def canonical_order_arrays(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(vertex order, faces renumbered and sorted)`` of :func:`canonical_order`, on plain arrays.

    numpy's stable lexsorts of the vertices and of the rotated faces, natively
    (a 2 M-face output: 0.66 -> 0.2 s), off the GIL.
    """

    v = np.ascontiguousarray(vertices, dtype=np.float64)
    f = np.ascontiguousarray(faces, dtype=np.int64)
    if len(f) == 0:
        return np.lexsort((v[:, 2], v[:, 1], v[:, 0])) if len(v) else np.zeros(0, dtype=np.int64), f
    return load_native().canonical_order(v, f, default_threads())


#: Meshes with more faces are put in a spatially coherent order when their own is not (see
#: :func:`in_spatial_order`); lighter ones are kept as they are (their outputs as stored).
SPATIAL_ORDER_MIN_FACES = 100_000
#: An order is coherent when the median step between consecutive faces (and vertices) is at
#: most this many median edge lengths: a scanner's or a subdivision's order steps about one
#: edge, a shuffled one about half the object.
COHERENT_STEP_EDGES = 16.0


def order_is_coherent(vertices: np.ndarray, faces: np.ndarray, *, sample: int = 2048) -> bool:
    """Whether consecutive faces and consecutive vertices lie near each other (a sample of them).

    Compares the median distance between the first corners of faces ``f`` and
    ``f + 1``, and between vertices ``i`` and ``i + 1``, with the median edge
    length of the sampled faces (see :data:`COHERENT_STEP_EDGES`).
    """
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    if len(f) < 2 or len(v) < 2:
        return True
    i = np.unique(np.linspace(0, len(f) - 2, sample).astype(np.int64))
    j = np.unique(np.linspace(0, len(v) - 2, sample).astype(np.int64))
    edge = float(np.median(np.linalg.norm(v[f[i, 0]] - v[f[i, 1]], axis=1)))
    face_step = float(np.median(np.linalg.norm(v[f[i, 0]] - v[f[i + 1, 0]], axis=1)))
    vertex_step = float(np.median(np.linalg.norm(v[j] - v[j + 1], axis=1)))
    return max(face_step, vertex_step) <= COHERENT_STEP_EDGES * edge


def in_spatial_order(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    """``mesh`` with its faces in Morton order and its vertices in the order they first use them.

    The same surface (vertices and triangles as they were, renumbered). Only a
    dense mesh (more than :data:`SPATIAL_ORDER_MIN_FACES` faces) whose order is
    not coherent already (:func:`order_is_coherent`) is reordered; any other is
    returned as it is. A file keeps whatever order its writer left, and scans
    often come shuffled (3 of the 7 bundled scans): manifold3d's conversions,
    the trees and the crossing tests then walk memory at random (a shuffled
    1.9 M-face vessel took 41 s against 18 s in order). The output is written in
    its own canonical order either way (:func:`canonical_order`).
    """

    v = np.ascontiguousarray(mesh.vertices, dtype=np.float64)
    f = np.ascontiguousarray(mesh.faces, dtype=np.int64)
    if len(f) <= SPATIAL_ORDER_MIN_FACES or order_is_coherent(v, f):
        return mesh
    vertex_order, faces = load_native().spatial_order(v, f, default_threads())
    return trimesh.Trimesh(v[vertex_order], faces, process=False)


def keep_written_order(mesh: trimesh.Trimesh, order: tuple[np.ndarray, np.ndarray]) -> None:
    """Keep ``canonical_order_arrays(mesh)`` on the mesh for :func:`write_mesh` (until the mesh changes)."""

    keep_on(mesh, "written_order", order)


def binary_ply_double(mesh: trimesh.Trimesh, units: str | None = None, *, comment: str | None = None,
                      face_uchar: dict[str, np.ndarray] | None = None) -> bytes:
    """Binary little-endian PLY with float64 vertices (and the units in a comment, if given).

    trimesh's PLY writer stores float32 coordinates; a measuring tool keeps
    the vertices it computed (a volume to 1e-4 and S's vertices exactly).
    ``comment``: one more header comment; ``face_uchar``: per-face uchar
    properties after the vertex indices, by name (e.g. a split's ``part`` and
    colours), in the faces' order as given.
    """
    v = np.ascontiguousarray(mesh.vertices, dtype="<f8")
    f = np.asarray(mesh.faces, dtype="<i4")
    extra = dict(face_uchar or {})
    units_line = f"{_PLY_UNITS_COMMENT}{units}\n" if units else ""
    comment_line = f"comment {comment}\n" if comment else ""
    header = (
        f"ply\nformat binary_little_endian 1.0\ncomment vesselcgal\n{comment_line}{units_line}"
        f"element vertex {len(v)}\nproperty double x\nproperty double y\nproperty double z\n"
        f"element face {len(f)}\nproperty list uchar int vertex_indices\n"
        + "".join(f"property uchar {name}\n" for name in extra) + "end_header\n"
    ).encode()
    faces = np.zeros(len(f), dtype=[("n", "u1"), ("idx", "<i4", (3,))] + [(name, "u1") for name in extra])
    faces["n"] = 3
    faces["idx"] = f
    for name, values in extra.items():
        faces[name] = values
    return header + v.tobytes() + faces.tobytes()


def write_mesh(mesh: trimesh.Trimesh, path: str | os.PathLike, *, overwrite: bool = True, units: str | None = None,
               **export_kwargs: Any) -> Path:
    """Write a mesh by file extension (binary where the format allows), atomically.

    Vertices and faces are written in :func:`canonical_order`; PLY keeps float64
    coordinates (unless colours or other attributes ask for trimesh's writer).

    Parameters
    ----------
    mesh : trimesh.Trimesh
    path : path-like
        Output; the extension (one of :data:`MESH_FORMATS`) chooses the format.
    overwrite : bool
        Replace an existing file (else :class:`OutputExistsError`).
    units : str, optional
        Units of the coordinates, recorded in a plain PLY's header
        (``comment units mm``; :func:`declared_units` reads it back).
    """
    path = Path(path)
    check_output_format(path, option="output")
    ext = path.suffix.lower().lstrip(".")
    plain = not export_kwargs and mesh.visual.kind is None
    if ext == "ply" and plain:
        atomic_write_bytes(path, binary_ply_double(canonical_order(mesh), units), overwrite=overwrite)
        return path
    if plain:
        mesh = canonical_order(mesh)
    if ext in ("ply", "stl"):
        export_kwargs.setdefault("encoding", "binary") if ext == "ply" else None
    try:
        data = mesh.export(file_type=ext, **export_kwargs)
    except Exception as exc:
        raise BadInputError(f"output {path}: cannot write format {ext!r}: {exc}") from exc
    if isinstance(data, str):
        data = data.encode()
    atomic_write_bytes(path, data, overwrite=overwrite)
    return path


def write_json(obj: Any, path: str | os.PathLike, *, overwrite: bool = True) -> Path:
    """Write JSON (sorted keys, stable formatting) atomically (``overwrite``: see :func:`atomic_write_bytes`)."""
    path = Path(path)
    atomic_write_bytes(path, (json.dumps(obj, indent=2, sort_keys=True) + "\n").encode(), overwrite=overwrite)
    return path


def write_filling_curve(curve: list, path: str | os.PathLike, *, overwrite: bool = True) -> None:
    """Write a filling curve ``[[height_mm, ml], ...]`` as CSV (``height_mm,volume_ml``), atomically."""
    text = "height_mm,volume_ml\n" + "".join(f"{h:.6f},{v:.6f}\n" for h, v in curve)
    atomic_write_bytes(Path(path), text.encode(), overwrite=overwrite)
