"""Pictures of a reconstruction like the paper's figures, and a mesh coloured by origin.

Colours follow the paper: the reconstructed inner surface is red, the outer
shell S yellow and the scanned inner parts I blue.

* :func:`face_origin` / :func:`color_by_origin` label each face of the result:
  a face whose three vertices are vertices of S (KD-tree, 1e-6 mm) comes from
  S; one whose three vertices (and centroid) lie within 0.25 mm of I is I; everything else
  was reconstructed.
* :func:`write_coloured_mesh` writes it (PLY keeps per-face colours; GLB/glTF
  and OBJ get per-vertex colours on unshared vertices, so the colours do not
  bleed across region borders).
* :func:`write_figures` writes PNGs (headless matplotlib): a cross-section
  through the axis, the solver's convergence and the filling curve.
"""

from __future__ import annotations

import io as _stdio
from pathlib import Path
from typing import Any

import numpy as np
import trimesh
from scipy.spatial import cKDTree

from .capacity import up_axis_rotation
from .errors import BadInputError
from .io import atomic_write_bytes, check_output_format, COLOURED_FORMATS, load_mesh, units_scale, write_mesh
from .surface import exact_distance
from .topology import boundary_loops

__all__ = [
    "RECONSTRUCTED",
    "SHELL",
    "INNER",
    "ORIGIN_COLORS",
    "ORIGIN_NAMES",
    "face_origin",
    "color_by_origin",
    "write_coloured_mesh",
    "plot_cross_section",
    "plot_convergence",
    "plot_filling_curve",
    "write_figures",
    "figure_paths",
]

#: The PNG files :func:`write_figures` writes into its folder (convergence and filling curve when the report has them).
FIGURE_FILES = ("cross_section.png", "convergence.png", "filling_curve.png", "thickness_profile.png")

#: Face labels of :func:`face_origin`.
RECONSTRUCTED, SHELL, INNER = 0, 1, 2
#: RGBA colour per label (red, yellow, blue as in the paper).
ORIGIN_COLORS = np.array([[214, 39, 40, 255], [240, 190, 20, 255], [31, 100, 220, 255]], dtype=np.uint8)
#: Legend text per label.
ORIGIN_NAMES = ("reconstructed inner surface", "outer shell S (scanned)", "scanned inner parts I")
#: Vertices of the result closer than this to a vertex of S are S's, mm.
SHELL_TOL_MM = 1e-6
#: Vertices of the result closer than this to I are I's, mm.
INNER_TOL_MM = 0.25


def _mesh(source: Any, what: str) -> trimesh.Trimesh | None:
    if source is None:
        return None
    return load_mesh(source, what=what)


def face_origin(
    result_mesh: Any,
    shell: Any,
    inner: Any = None,
    *,
    shell_tol: float = SHELL_TOL_MM,
    inner_tol: float = INNER_TOL_MM,
) -> np.ndarray:
    """Where each face of a reconstruction comes from.

    Parameters
    ----------
    result_mesh : path or trimesh.Trimesh
        The reconstructed vessel.
    shell : path or trimesh.Trimesh
        S, in the same frame and units as ``result_mesh``.
    inner : path or trimesh.Trimesh, optional
        I, in the same frame and units.
    shell_tol : float
        A result vertex within this distance of a vertex of S lies on S.
    inner_tol : float
        A result vertex within this distance of the surface I lies on I.

    Returns
    -------
    numpy.ndarray
        (F,) int8 per face of ``result_mesh``: :data:`SHELL` when all three
        vertices lie on S, else :data:`INNER` when all three vertices and the
        centroid lie within ``inner_tol`` of I, else :data:`RECONSTRUCTED`.

    Raises
    ------
    BadInputError
        Unreadable or empty meshes.
    """

    mesh = result_mesh if isinstance(result_mesh, trimesh.Trimesh) else load_mesh(result_mesh, what="result mesh")
    s = _mesh(shell, "shell S")
    i = _mesh(inner, "inner I")
    verts = np.asarray(mesh.vertices, dtype=np.float64)
    faces = np.asarray(mesh.faces, dtype=np.int64)
    d_s, _ = cKDTree(np.asarray(s.vertices)).query(verts, distance_upper_bound=max(shell_tol, 1e-12) * 10)
    on_s = d_s <= shell_tol
    labels = np.full(len(faces), RECONSTRUCTED, dtype=np.int8)
    if i is not None and len(i.faces):
        iv = np.asarray(i.vertices, dtype=np.float64)
        if_ = np.asarray(i.faces, dtype=np.int64)
        rest = np.nonzero(~np.all(on_s[faces], axis=1))[0]
        cand = np.unique(faces[rest])
        on_i = np.zeros(len(verts), dtype=bool)
        if len(cand):
            on_i[cand] = exact_distance(iv, if_, verts[cand]) <= inner_tol
        # The centroid too: a face spanning between two vertices on I's border is not on I.
        maybe = rest[np.all(on_i[faces[rest]], axis=1)]
        if len(maybe):
            cent = verts[faces[maybe]].mean(axis=1)
            labels[maybe[exact_distance(iv, if_, cent) <= inner_tol]] = INNER
    labels[np.all(on_s[faces], axis=1)] = SHELL
    return labels


def color_by_origin(
    result_mesh: Any,
    shell: Any,
    inner: Any = None,
    *,
    shell_tol: float = SHELL_TOL_MM,
    inner_tol: float = INNER_TOL_MM,
) -> trimesh.Trimesh:
    """Copy of the reconstruction with faces coloured by origin (S yellow, I blue, new red).

    Parameters
    ----------
    result_mesh : path or trimesh.Trimesh
        The reconstructed vessel.
    shell : path or trimesh.Trimesh
        S, in the same frame and units as ``result_mesh``.
    inner : path or trimesh.Trimesh, optional
        I, in the same frame and units.
    shell_tol, inner_tol : float
        See :func:`face_origin`.

    Returns
    -------
    trimesh.Trimesh
        Same vertices and faces, ``visual.face_colors`` set (RGBA, see
        :data:`ORIGIN_COLORS`) and ``metadata["origin"]`` holding the labels.
    """
    mesh = result_mesh if isinstance(result_mesh, trimesh.Trimesh) else load_mesh(result_mesh, what="result mesh")
    labels = face_origin(mesh, shell, inner, shell_tol=shell_tol, inner_tol=inner_tol)
    out = trimesh.Trimesh(np.array(mesh.vertices, dtype=np.float64), np.array(mesh.faces, dtype=np.int64), process=False)
    out.visual.face_colors = ORIGIN_COLORS[labels]
    out.metadata["origin"] = labels
    return out


def unshared_face_colours(mesh: trimesh.Trimesh, face_colours: np.ndarray) -> trimesh.Trimesh:
    """``mesh`` with its vertices unshared, three per face, each coloured as its face: what formats that
    store only vertex colours (GLB, glTF, OBJ) need for every face to keep its own colour."""
    flat = trimesh.Trimesh(np.asarray(mesh.vertices)[np.asarray(mesh.faces)].reshape(-1, 3),
                           np.arange(3 * len(mesh.faces)).reshape(-1, 3), process=False)
    flat.visual.vertex_colors = np.repeat(np.asarray(face_colours), 3, axis=0)
    return flat


def write_coloured_mesh(mesh: trimesh.Trimesh, path: str | Path, *, overwrite: bool = True) -> Path:
    """Write a mesh coloured by :func:`color_by_origin`, atomically, by extension.

    PLY (and OFF) keep per-face colours on the shared vertices.  Formats that
    only store vertex colours (GLB, glTF, OBJ) get unshared vertices per face,
    so every face keeps its own colour.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        A mesh with face colours.
    path : str or pathlib.Path
        Output; the format follows the extension, one of :data:`vesselcgal.io.COLOURED_FORMATS`.
    overwrite : bool
        Replace an existing file (else :class:`vesselcgal.errors.OutputExistsError`).

    Returns
    -------
    pathlib.Path
    """

    path = Path(path)
    check_output_format(path, option="coloured mesh", formats=COLOURED_FORMATS, why=" keeps no colours")
    ext = path.suffix.lower().lstrip(".")
    if ext in ("glb", "gltf", "obj"):
        mesh = unshared_face_colours(mesh, mesh.visual.face_colors)
    return write_mesh(mesh, path, overwrite=overwrite)


# --------------------------------------------------------------------------- #
# Figures
# --------------------------------------------------------------------------- #
def _frame(report: dict | None, units: str | None, up: str | None) -> tuple[float, np.ndarray]:
    """Scale to mm and rotation to +z up, from the arguments or the report."""

    rep = report or {}
    return units_scale(units or rep.get("units") or "mm"), up_axis_rotation(up or rep.get("up") or "+z")


def _internal(mesh: trimesh.Trimesh | None, scale: float, rot: np.ndarray) -> trimesh.Trimesh | None:
    if mesh is None:
        return None
    out = trimesh.Trimesh((np.asarray(mesh.vertices) * scale) @ rot.T, np.asarray(mesh.faces), process=False)
    return out


def _mouth_centroid(shell: trimesh.Trimesh) -> np.ndarray:
    """Centroid of S's opening (the highest boundary loop), or of S's bounds without one."""

    try:
        loops = boundary_loops(shell)
    except BadInputError:
        loops = []
    v = np.asarray(shell.vertices)
    if not loops:
        return 0.5 * (v.min(axis=0) + v.max(axis=0))
    loop = max(loops, key=lambda l: float(v[l][:, 2].mean()))
    p = v[loop]
    seg = np.linalg.norm(np.roll(p, -1, axis=0) - p, axis=1)  # length-weighted: robust to uneven sampling
    w = 0.5 * (seg + np.roll(seg, 1))
    return (p * w[:, None]).sum(axis=0) / w.sum()


def _save(fig: Any, path: Path, overwrite: bool = True) -> Path:
    import matplotlib.pyplot as plt  # lazy: matplotlib (0.3 s) only for the figures

    buf = _stdio.BytesIO()
    try:
        fig.savefig(buf, format="png")
    finally:
        plt.close(fig)
    atomic_write_bytes(path, buf.getvalue(), overwrite=overwrite)
    return path


def _pyplot():
    import matplotlib  # lazy: matplotlib (0.3 s) only for the figures

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _axis_section(mesh: trimesh.Trimesh, labels: np.ndarray, origin: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The section by the plane y = origin[1]: segments (n, 2, 2) in (x, z) and each one's face label.

    Raises
    ------
    BadInputError
        When the plane misses the mesh.
    """
    lines, face_index = trimesh.intersections.mesh_plane(mesh, [0.0, 1.0, 0.0], origin, return_faces=True)
    if len(lines) == 0:
        raise BadInputError(f"the plane y = {origin[1]:.3g} mm misses the mesh: nothing to draw")
    return np.asarray(lines)[:, :, [0, 2]], np.asarray(labels)[face_index]


def plot_cross_section(
    mesh: trimesh.Trimesh,
    labels: np.ndarray,
    origin: np.ndarray,
    path: str | Path,
    *,
    fill_plane_mm: float | None = None,
    floor_mm: float | None = None,
    title: str = "Cross-section through the axis (x–z plane)",
    overwrite: bool = True,
) -> Path:
    """Cross-section of a vessel by the plane y = origin[1], segments coloured by origin.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        The vessel, mm, +z up.
    labels : numpy.ndarray
        (F,) face labels (:func:`face_origin`).
    origin : numpy.ndarray
        (3,) a point of the plane (the centroid of the mouth).
    path : str or pathlib.Path
        Output PNG.
    fill_plane_mm, floor_mm : float, optional
        Heights drawn as dashed lines (brim-full fill plane, cavity floor).
    title : str

    Returns
    -------
    pathlib.Path

    Raises
    ------
    BadInputError
        When the plane misses the mesh.
    """
    from matplotlib.collections import LineCollection  # lazy: matplotlib (0.3 s) only for the figures
    from matplotlib.lines import Line2D

    plt = _pyplot()
    origin = np.asarray(origin, dtype=np.float64)
    seg, lab = _axis_section(mesh, labels, origin)
    fig, ax = plt.subplots(figsize=(6.4, 6.4), dpi=130)
    colours = ORIGIN_COLORS[:, :3] / 255.0
    handles = []
    for label in (SHELL, INNER, RECONSTRUCTED):
        sel = lab == label
        if np.any(sel):
            ax.add_collection(LineCollection(seg[sel], colors=[colours[label]], linewidths=2.0))
            handles.append(Line2D([], [], color=colours[label], lw=2.5, label=ORIGIN_NAMES[label]))
    x0, x1 = float(seg[..., 0].min()), float(seg[..., 0].max())
    z0, z1 = float(seg[..., 1].min()), float(seg[..., 1].max())
    pad = 0.05 * max(x1 - x0, z1 - z0)
    for h, text, style in ((fill_plane_mm, "fill plane (brim-full)", "--"), (floor_mm, "cavity floor", ":")):
        if h is not None and np.isfinite(h):
            ax.axhline(h, color="0.35", ls=style, lw=1.0)
            handles.append(Line2D([], [], color="0.35", ls=style, lw=1.0, label=f"{text}, z = {h:.1f} mm"))
    ax.set_xlim(x0 - pad, x1 + pad)
    ax.set_ylim(z0 - pad, z1 + 3 * pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("z (mm, up)")
    ax.set_title(f"{title}\nplane y = {origin[1] + 0.0:.1f} mm through the mouth centroid", fontsize=10)
    ax.grid(True, alpha=0.25)
    ax.legend(handles=handles, loc="upper center", fontsize=8, ncol=2, framealpha=0.9)
    fig.tight_layout()
    return _save(fig, Path(path), overwrite)


def plot_thickness_profile(mesh: trimesh.Trimesh, labels: np.ndarray, origin: np.ndarray, report: dict,
                           path: str | Path, *, z_low: float | None = None, overwrite: bool = True) -> Path:
    """The wall as a pottery drawing: half profile coloured by thickness, and thickness against height.

    Left panel: the section through the axis, the left half as the outline
    (grey), the right half as the section, the outer side black and the inner
    side coloured by the wall's thickness there (its distance, in the section,
    to the outer side). Right panel: the output's wall per height band
    (``geometry.wall_thickness_profile``: median, min to max) and the thickness
    model (the fitted profile, or the one k).

    Parameters
    ----------
    mesh : trimesh.Trimesh
        The vessel, mm, +z up.
    labels : numpy.ndarray
        (F,) face labels (:func:`face_origin`).
    origin : numpy.ndarray
        (3,) the centroid of the mouth (the axis).
    report : dict
        The reconstruction's report.
    path : str or pathlib.Path
    z_low : float, optional
        S's lowest point, which the report's heights are above (default: the section's).

    Raises
    ------
    BadInputError
        When the plane misses the mesh.
    """
    from matplotlib.collections import LineCollection  # lazy: matplotlib (0.3 s) only for the figures

    plt = _pyplot()
    origin = np.asarray(origin, dtype=np.float64)
    seg, lab = _axis_section(mesh, labels, origin)
    right = seg[:, :, 0].mean(axis=1) >= origin[0]
    outer, inner = right & (lab == SHELL), right & (lab != SHELL)
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10.0, 5.6), dpi=120, gridspec_kw={"width_ratios": [1.25, 1.0]})
    ax.add_collection(LineCollection(seg[~right], colors="0.6", linewidths=1.2))
    ax.add_collection(LineCollection(seg[outer], colors="k", linewidths=1.6))
    thickness = np.zeros(0)
    if inner.any() and outer.any():
        # The outer side sampled every 0.2 mm; each inner segment's thickness is its midpoint's distance to it.
        a, b = seg[outer, 0], seg[outer, 1]
        n = np.maximum(1, np.ceil(np.linalg.norm(b - a, axis=1) / 0.2)).astype(int)
        t = np.concatenate([np.linspace(0.0, 1.0, k + 1) for k in n])
        owner = np.repeat(np.arange(len(a)), n + 1)
        samples = a[owner] + t[:, None] * (b - a)[owner]
        thickness, _ = cKDTree(samples).query(seg[inner].mean(axis=1))
        lc = LineCollection(seg[inner], array=thickness, cmap="viridis", linewidths=3.0)
        ax.add_collection(lc)
        fig.colorbar(lc, ax=ax, shrink=0.8, label="wall thickness in the section (mm)")
    ax.axvline(origin[0], color="0.4", ls="-.", lw=0.8)
    x0, x1 = float(seg[..., 0].min()), float(seg[..., 0].max())
    z0, z1 = float(seg[..., 1].min()), float(seg[..., 1].max())
    pad = 0.05 * max(x1 - x0, z1 - z0)
    ax.set_xlim(x0 - pad, x1 + pad)
    ax.set_ylim(z0 - pad, z1 + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("z (mm, up)")
    ax.set_title("Half profile (right: section)", fontsize=10)
    bands = (report.get("geometry") or {}).get("wall_thickness_profile") or []
    z_low = z0 if z_low is None else float(z_low)
    if bands:
        mid = [z_low + 0.5 * (b["from_mm"] + b["to_mm"]) for b in bands]
        ax2.fill_betweenx(mid, [b["min_mm"] for b in bands], [b["max_mm"] for b in bands], color="tab:blue",
                          alpha=0.2, label="output's wall, min to max")
        ax2.plot([b["median_mm"] for b in bands], mid, "o-", color="tab:blue", label="output's wall, median")
    model = report.get("thickness_model") or {}
    if model.get("model") == "fitted" and model.get("profile"):
        prof = model["profile"]
        ax2.plot([p["thickness_mm"] for p in prof], [z_low + p["height_mm"] for p in prof], "s--", color="tab:red",
                 label=f"fitted model k(z), p = {model['p_mm']:.2f} mm")
        for e in model.get("wall_evidence") or []:
            ax2.plot(e["thickness_mm"], z_low + e["height_mm"], "k^", ms=6)
    elif model.get("k_mm") is not None or report.get("k_mm") is not None:
        k = float(model.get("k_mm", report.get("k_mm")))
        ax2.axvline(k, color="tab:red", ls="--", label=f"uniform model, k = {k:.2f} mm")
    ax2.set_ylim(z0 - pad, z1 + pad)
    ax2.set_xlim(left=0.0)
    ax2.set_xlabel("wall thickness (mm, distance to E)")
    ax2.set_ylabel("z (mm, up)")
    ax2.set_title("Wall thickness against height", fontsize=10)
    ax2.grid(True, alpha=0.25)
    ax2.legend(fontsize=8, loc="best")
    fig.suptitle(f"Wall thickness ({model.get('model', 'uniform')} model)", fontsize=11)
    fig.tight_layout()
    return _save(fig, Path(path), overwrite)


def plot_convergence(report: dict, path: str | Path, *, overwrite: bool = True) -> Path:
    """|δ| = |V(k) − V_t| / V_t per full build, log scale, with the tolerance ε.

    Parameters
    ----------
    report : dict
        A reconstruction report (``iterations``, ``epsilon``).
    path : str or pathlib.Path
        Output PNG.

    Returns
    -------
    pathlib.Path

    Raises
    ------
    BadInputError
        When the report has no iterations.
    """
    plt = _pyplot()
    its = report.get("iterations") or []
    if not its:
        raise BadInputError("the report has no solver iterations to plot")
    n = np.arange(1, len(its) + 1)
    delta = np.array([abs(float(it["delta"])) for it in its])
    k = [float(it["k_mm"]) for it in its]
    floor = 1e-12
    fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=130)
    ax.semilogy(n, np.maximum(delta, floor), "o-", color="tab:blue", label="|δ| of each full build")
    eps = report.get("epsilon")
    if eps:
        ax.axhline(float(eps), color="tab:green", ls="--", lw=1.2, label=f"tolerance ε = {float(eps):g}")
    for x, y, kk in zip(n, np.maximum(delta, floor), k):
        ax.annotate(f"k={kk:.3f}", (x, y), textcoords="offset points", xytext=(4, 6), fontsize=7)
    ax.set_xticks(n)
    ax.set_xlabel("iteration (full reconstruction)")
    ax.set_ylabel("|V(k) − V_t| / V_t")
    state = "converged" if report.get("converged") else "NOT converged"
    ax.set_title(f"Solver convergence ({state}; final k = {float(report.get('k_mm', k[-1])):.3f} mm)", fontsize=10)
    ax.grid(True, which="both", alpha=0.25)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return _save(fig, Path(path), overwrite)


def plot_filling_curve(capacity: dict, path: str | Path, *, title: str | None = None, overwrite: bool = True) -> Path:
    """Liquid volume against fill height, with the levels and the brim-full capacity.

    Parameters
    ----------
    capacity : dict
        ``CapacityResult.to_dict()`` (the report's ``capacity``).
    path : str or pathlib.Path
        Output PNG.
    title : str, optional
        Plot title (default: names the floor and fill-plane heights).

    Returns
    -------
    pathlib.Path

    Raises
    ------
    BadInputError
        When there is no filling curve.
    """
    plt = _pyplot()
    curve = np.asarray(capacity.get("filling_curve") or [], dtype=np.float64)
    if curve.ndim != 2 or len(curve) < 2:
        raise BadInputError("no filling curve to plot (the capacity could not be measured)")
    fig, ax = plt.subplots(figsize=(6.4, 4.4), dpi=130)
    ax.plot(curve[:, 0], curve[:, 1], "-", color="tab:blue", lw=2, label="liquid volume")
    lv = capacity.get("levels") or []
    if lv:
        ax.plot([l["height_mm"] for l in lv], [l["ml"] for l in lv], "o", color="tab:orange", label="levels")
        for l in lv:
            ax.annotate(f"{100 * l['fraction']:.0f} %: {l['ml']:.1f} ml", (l["height_mm"], l["ml"]),
                        textcoords="offset points", xytext=(-6, 6), ha="right", fontsize=7)
    cap_ml = float(capacity["capacity_ml"])
    top = float(capacity["fill_plane_height_mm"])
    ax.axhline(cap_ml, color="0.4", ls="--", lw=1, label=f"brim-full {cap_ml:.1f} ml at z = {top:.1f} mm")
    floor = float(capacity.get("floor_height_mm", curve[0, 0]))
    ax.axvline(floor, color="0.4", ls=":", lw=1, label=f"cavity floor z = {floor:.1f} mm")
    ax.set_xlabel("fill height z (mm)")
    ax.set_ylabel("volume (ml)")
    if title is None:
        title = f"Filling curve (floor z = {floor:.1f} mm, brim-full fill plane z = {top:.1f} mm)"
    ax.set_title(title, fontsize=10)
    ax.set_ylim(0, cap_ml * 1.1)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    return _save(fig, Path(path), overwrite)


def write_figures(
    result_mesh: Any,
    report: dict,
    shell: Any,
    inner: Any,
    out_dir: str | Path,
    *,
    units: str | None = None,
    up: str | None = None,
    coloured_mesh: str | None = "coloured.ply",
    overwrite: bool = True,
) -> dict[str, Path]:
    """Write the figures of a reconstruction (PNG) and its mesh coloured by origin.

    Parameters
    ----------
    result_mesh : path or trimesh.Trimesh
        The reconstruction (``Result.mesh``: the caller's frame and units).
    report : dict
        Its report (``Result.report``); ``units`` and ``up`` are read from it.
    shell : path or trimesh.Trimesh
        S, in the same frame and units as the result.
    inner : path or trimesh.Trimesh or None
        I, likewise.
    out_dir : str or pathlib.Path
        Directory (created); existing files of the same names are replaced when ``overwrite``.
    units, up : str, optional
        Override the report's ``units`` and ``up``.
    coloured_mesh : str or None
        File name of the coloured mesh in ``out_dir`` (format by extension), or
        None for none.
    overwrite : bool
        Replace existing files (else :class:`vesselcgal.errors.OutputExistsError`
        at the first one; :func:`figure_paths` lists them all, for a check before
        any work).

    Returns
    -------
    dict of str to pathlib.Path
        ``cross_section``, ``thickness_profile``, ``convergence``, ``filling_curve``
        (when the report has a capacity) and ``coloured_mesh`` (when asked).

    Raises
    ------
    BadInputError
        Unreadable meshes or bad units / up axis.
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    mesh = result_mesh if isinstance(result_mesh, trimesh.Trimesh) else load_mesh(result_mesh, what="result mesh")
    s = _mesh(shell, "shell S")
    i = _mesh(inner, "inner I")
    labels = face_origin(mesh, s, i)
    scale, rot = _frame(report, units, up)
    mesh_z = _internal(mesh, scale, rot)
    s_z = _internal(s, scale, rot)
    out: dict[str, Path] = {}
    if coloured_mesh:
        coloured = trimesh.Trimesh(np.asarray(mesh.vertices), np.asarray(mesh.faces), process=False)
        coloured.visual.face_colors = ORIGIN_COLORS[labels]
        out["coloured_mesh"] = write_coloured_mesh(coloured, out_dir / coloured_mesh, overwrite=overwrite)
    out["cross_section"] = plot_cross_section(
        mesh_z, labels, _mouth_centroid(s_z), out_dir / "cross_section.png",
        fill_plane_mm=report.get("fill_plane_height_mm"), floor_mm=report.get("floor_height_mm"), overwrite=overwrite,
    )
    out["thickness_profile"] = plot_thickness_profile(mesh_z, labels, _mouth_centroid(s_z), report,
                                                      out_dir / "thickness_profile.png",
                                                      z_low=float(np.asarray(s_z.vertices)[:, 2].min()), overwrite=overwrite)
    if report.get("iterations"):
        out["convergence"] = plot_convergence(report, out_dir / "convergence.png", overwrite=overwrite)
    if report.get("capacity"):
        out["filling_curve"] = plot_filling_curve(report["capacity"], out_dir / "filling_curve.png", overwrite=overwrite)
    return out


def figure_paths(out_dir: str | Path, coloured_mesh: str | None = "coloured.ply") -> list[Path]:
    """Every file :func:`write_figures` may write into ``out_dir`` (for a check before any work)."""
    names = list(FIGURE_FILES) + ([coloured_mesh] if coloured_mesh else [])
    return [Path(out_dir) / n for n in names]


# --------------------------------------------------------------------------- #
# The split of one scan
# --------------------------------------------------------------------------- #
#: Pixels of each view of the split's preview (square).
PREVIEW_PIXELS = 420


def _splatted_view(mesh: trimesh.Trimesh, colours: np.ndarray, view: np.ndarray, pixels: int,
                   box: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
    """An orthographic picture of a mesh seen along ``view`` (RGB, pixels × pixels), by points on its faces.

    Points sampled on every face (more on larger faces, a fixed pattern: the
    same picture every time) are kept nearest-first per pixel, shaded by how
    squarely their face looks at the viewer: a z-buffer without a renderer, as
    fast for 1.5 M faces as for 10 k.
    """
    view = np.asarray(view, dtype=np.float64) / np.linalg.norm(view)
    right = np.cross([0.0, 0.0, 1.0], view)
    right = right / np.linalg.norm(right) if np.linalg.norm(right) > 1e-9 else np.array([1.0, 0.0, 0.0])
    up = np.cross(view, right)
    lo, hi = box
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    size = float(max(np.ptp(corners @ np.stack([right, up]).T, axis=0).max(), 1e-9)) * 1.04
    centre = 0.5 * (lo + hi)
    tri = np.asarray(mesh.triangles, dtype=np.float64)
    area = np.asarray(mesh.area_faces)
    pixel_area = (size / pixels) ** 2
    per_face = np.clip(np.ceil(2.5 * area / pixel_area), 1, 256).astype(np.int64)
    face = np.repeat(np.arange(len(tri)), per_face)
    # A low-discrepancy pattern of barycentric points (the same for every run).
    k = np.arange(len(face)) - np.repeat(np.cumsum(per_face) - per_face, per_face)
    a = np.mod(0.5 + k * 0.7548776662, 1.0)
    b = np.mod(0.5 + k * 0.5698402910, 1.0)
    flip = a + b > 1.0
    a, b = np.where(flip, 1.0 - a, a), np.where(flip, 1.0 - b, b)
    t = tri[face]
    pts = t[:, 0] + a[:, None] * (t[:, 1] - t[:, 0]) + b[:, None] * (t[:, 2] - t[:, 0])
    rel = pts - centre
    u = np.floor((rel @ right / size + 0.5) * pixels).astype(np.int64)
    w = np.floor((0.5 - rel @ up / size) * pixels).astype(np.int64)
    depth = rel @ view
    ok = (u >= 0) & (u < pixels) & (w >= 0) & (w < pixels)
    u, w, depth, face = u[ok], w[ok], depth[ok], face[ok]
    pixel = w * pixels + u
    order = np.lexsort((depth, pixel))
    first = order[np.r_[True, pixel[order][1:] != pixel[order][:-1]]]
    shade = 0.35 + 0.65 * np.abs(np.asarray(mesh.face_normals)[face[first]] @ view)
    image = np.ones((pixels * pixels, 3))
    image[pixel[first]] = colours[face[first], :3] / 255.0 * shade[:, None]
    return image.reshape(pixels, pixels, 3)


def plot_split_preview(mesh: trimesh.Trimesh, parts: np.ndarray, path: str | Path, *, part_names: tuple,
                       part_colours: np.ndarray, title: str = "", overwrite: bool = True) -> Path:
    """The labelled scan from the front and the back, and its cross-section through the axis (x–z plane).

    Parameters
    ----------
    mesh : trimesh.Trimesh
        The scan, mm, +z up.
    parts : (F,) int
        Part code per face (an index into ``part_names`` and ``part_colours``).
    path : str or pathlib.Path
        Output PNG.
    part_names : tuple of str
    part_colours : (P, 4) uint8
    title : str

    Returns
    -------
    pathlib.Path
    """
    from matplotlib.collections import LineCollection  # lazy: matplotlib (0.3 s) only for the figures
    from matplotlib.patches import Patch

    plt = _pyplot()
    parts = np.asarray(parts, dtype=np.int64)
    colours = np.asarray(part_colours)[parts]
    v = np.asarray(mesh.vertices)
    box = (v.min(axis=0), v.max(axis=0))
    fig, axes = plt.subplots(1, 3, figsize=(12.0, 4.6), dpi=110)
    for ax, (view, name) in zip(axes[:2], ((np.array([0.0, 1.0, -0.35]), "front (from −y)"),
                                         (np.array([0.0, -1.0, -0.35]), "back (from +y)"))):
        ax.imshow(_splatted_view(mesh, colours, view, PREVIEW_PIXELS, box), interpolation="nearest")
        ax.set_title(name, fontsize=9)
        ax.set_axis_off()
    ax = axes[2]
    centre = 0.5 * (box[0] + box[1])
    lines, face_index = trimesh.intersections.mesh_plane(mesh, [0.0, 1.0, 0.0], centre, return_faces=True)
    if len(lines):
        seg = np.asarray(lines)[:, :, [0, 2]]
        ax.add_collection(LineCollection(seg, colors=np.asarray(part_colours)[parts[face_index], :3] / 255.0,
                                         linewidths=1.6))
        ax.set_xlim(float(seg[..., 0].min()) - 5, float(seg[..., 0].max()) + 5)
        ax.set_ylim(float(seg[..., 1].min()) - 5, float(seg[..., 1].max()) + 5)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("z (mm, up)")
    ax.set_title(f"cross-section y = {centre[1]:.1f} mm", fontsize=9)
    ax.grid(True, alpha=0.25)
    shown = [i for i in range(len(part_names)) if np.any(parts == i)]
    fig.legend(handles=[Patch(color=np.asarray(part_colours)[i, :3] / 255.0,
                              label=f"{part_names[i]} ({int(np.sum(parts == i))} faces)") for i in shown],
               loc="lower center", ncol=len(shown), fontsize=8)
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    return _save(fig, Path(path), overwrite)
