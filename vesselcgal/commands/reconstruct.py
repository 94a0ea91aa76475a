"""``vesselcgal reconstruct``: one vessel to a target material volume."""

from __future__ import annotations

import os
import sys
from pathlib import Path

from ..errors import BadInputError
from ..formats import COLOURED_FORMATS, MESH_FORMATS
from ..options import options_from_args
from .common import EXIT_NOT_CONVERGED, EXIT_OK, add_reconstruction_options, iteration_printer
from .split import add_split_options, split_kwargs


def register(sub) -> None:
    r = sub.add_parser(
        "reconstruct",
        help="reconstruct a vessel to a target material volume",
        description="Writes OUT (in millimetres, whatever --units), the report (default OUT.json, e.g. v.ply.json) "
        "and the filling curve beside the report (<report without .json>_filling_curve.csv). Exit status: 0 converged "
        "and valid; 3 not converged or invalid (the outputs are written, the message says which check failed); "
        "2 bad input or an existing output without --force (nothing written).",
    )
    r.add_argument("--shell", help="outer shell S, open at the mouth (any format trimesh reads)")
    r.add_argument("--inner", help="known inner patches I, normals into the cavity")
    r.add_argument("--exterior", help="exterior E: S without solid parts (default: S)")
    r.add_argument("--scan", help="instead of --shell/--inner/--exterior: ONE scanned mesh, split into S, I and E "
                   "first (as vesselcgal split does; a labelled PLY's 'part' is taken as given)")
    add_split_options(r, frame=False)
    add_reconstruction_options(r, target=True)
    r.add_argument("--out", required=True, help=f"output mesh, in mm (format by extension: {extensions(MESH_FORMATS)})")
    r.add_argument("--report", help="report JSON (default: OUT.json, e.g. vessel.ply.json)")
    r.add_argument("--force", action="store_true", help="overwrite existing output files")
    add_output_options(r)
    r.set_defaults(run=run)


def add_output_options(r) -> None:
    """Options for what is written besides the mesh and the report."""
    r.add_argument("--figures", metavar="DIR", help="write PNG figures (cross-section, convergence, filling curve, thickness profile) "
                   "and coloured.ply to DIR")
    r.add_argument("--coloured", metavar="PATH", help="also write a coloured mesh "
                   f"({extensions(COLOURED_FORMATS)}): inner red, shell yellow, I blue")
    r.add_argument("--porosity", type=float, default=None, help="pore fraction of the material: also report the corrected capacity")


def extensions(formats) -> str:
    return " ".join("." + f for f in formats)


def default_report_path(out: Path) -> Path:
    """The report beside the mesh, its whole name plus ``.json`` (``v.ply`` → ``v.ply.json``).

    Keeping the mesh's extension in the name means outputs of other formats
    (``v.stl``, ``v.obj``) never share a report.
    """
    return out.with_name(out.name + ".json")


def filling_curve_path(report_path: Path) -> Path:
    """The filling-curve CSV written beside the report (``v.ply.json`` → ``v.ply_filling_curve.csv``)."""
    return report_path.with_name(report_path.stem + "_filling_curve.csv")


def run(args) -> int:
    out = Path(args.out)
    report = Path(args.report) if args.report else default_report_path(out)
    return reconstruct_to_files(args, out, report, args.force)


def planned_outputs(args, out: Path, report_path: Path) -> list[Path]:
    """Every file a reconstruction with these options writes; checked before any work.

    Raises
    ------
    BadInputError
        An unsupported format (``--out v.xyz``, ``--coloured c.stl``) or one
        file named for two outputs.
    """
    from ..figures import figure_paths
    from ..io import check_output_format

    check_output_format(out, option="--out")
    paths = [out, report_path, filling_curve_path(report_path)]
    coloured = getattr(args, "coloured", None)
    if coloured:
        ext = Path(coloured).suffix.lower().lstrip(".")
        check_output_format(coloured, option="--coloured", formats=COLOURED_FORMATS,
                            why=" keeps no colours" if ext in MESH_FORMATS else "")
        paths.append(Path(coloured))
    if getattr(args, "figures", None):
        fig_dir = Path(args.figures)
        if fig_dir.exists() and not fig_dir.is_dir():
            raise BadInputError(f"--figures {fig_dir} exists and is not a directory")
        paths += figure_paths(fig_dir)
    seen: dict[Path, Path] = {}
    for p in paths:
        key = p.resolve()
        if key in seen:
            raise BadInputError(f"{p} is named for two outputs; give each output its own file")
        seen[key] = p
    return paths


def _in_mm(source, what: str, scale: float):
    """A mesh (path or object) in millimetres; unchanged when it already is."""
    if source is None or scale == 1.0:
        return source
    from ..io import load_mesh

    m = load_mesh(source, what=what)
    m.vertices = m.vertices * scale
    return m


def reconstruct_to_files(args, out: Path, report_path: Path, force: bool, on_iteration=None) -> int:
    """Reconstruct with the options in ``args`` and write the mesh, the report and the other outputs.

    ``on_iteration`` (default: a line per iteration on stderr unless ``--quiet``) is called with
    each full build's :class:`vesselcgal.solver.Iteration` (the web app's live progress).

    Every output is checked before any work (format, existence without
    ``force``), and written without replacing an existing file unless
    ``force`` (race-free: of two runs with the same outputs only one writes).
    Meshes are written in millimetres.
    """
    from ..io import all_or_none, prepare_outputs
    from ..pipeline import reconstruct_with
    from ..report import failed_checks

    options = options_from_args(args)  # every option checked before any work
    options.target_cm3  # noqa: B018  (and the target given: said before anything else)
    porosity = getattr(args, "porosity", None)
    if porosity is not None and not 0 <= porosity < 1:
        raise BadInputError(f"--porosity must be a fraction in [0, 1), got {porosity}")
    scale = options.mm_per_unit
    outputs = planned_outputs(args, out, report_path)
    option_of = {str(out): "--out", str(report_path): "--report"}
    if getattr(args, "coloured", None):
        option_of[str(Path(args.coloured))] = "--coloured"
    # Inputs are never outputs, existing outputs only with --force, and every folder must take files: all before any work.
    scan = getattr(args, "scan", None)
    if scan is not None and (args.shell or args.inner or args.exterior):
        raise BadInputError("--scan replaces --shell, --inner and --exterior: give one or the others")
    if scan is None and not args.shell:
        raise BadInputError("give --shell (the outer shell S, with --inner and --exterior if known) or --scan")
    splitting = split_kwargs(args) if scan is not None else None
    prepare_outputs(outputs, force=force, inputs=[args.shell, args.inner, args.exterior, scan], option_of=option_of)
    decisions = None
    if scan is not None:
        from ..pipeline import split_inputs
        from .split import summary

        args.shell, args.inner, args.exterior, decisions = split_inputs(scan, options, splitting)
        if not args.quiet:
            print(f"split {scan}:\n  " + summary(decisions).replace("\n", "\n  "), file=sys.stderr)
    if not args.quiet:
        print(f"reconstructing {scan or args.shell} (engine {args.engine}, r = {args.resolution})", file=sys.stderr)
    result = reconstruct_with(args.shell, args.inner, args.exterior, options, on_iteration=on_iteration or iteration_printer(args.quiet))
    if decisions is not None:
        result.report["split"] = decisions
    for note in result.report.get("cleaning", []):
        print(f"repaired: {note}", file=sys.stderr)
    for note in result.report.get("warnings", []):
        print(f"warning: {note}", file=sys.stderr)
    rep = result.report
    if porosity is not None and rep.get("capacity_ml") is not None:
        from ..density import porosity_corrected_capacity

        rep["porosity"] = porosity
        rep["capacity_porosity_corrected_ml"] = porosity_corrected_capacity(rep["capacity_ml"], rep["material_volume_cm3"], porosity)
    # Files are in millimetres whatever the input units (PLY says so in its header), so measuring them needs no --units.
    mesh_mm = result.mesh.copy()
    mesh_mm.vertices = mesh_mm.vertices * scale
    rep["output_units"] = "mm"
    # The mesh by its path from the report's folder, so that the report finds it (vesselcgal report --html).
    rep["mesh_file"] = os.path.relpath(out.resolve(), report_path.resolve().parent)
    # Every output appears at the end, together, or none does (a failed figure leaves no mesh without its report).
    with all_or_none():
        _write_outputs(args, rep, mesh_mm, out, report_path, scale, force)
    cap = rep.get("capacity_ml")
    cap_text = (f"capacity {cap:.2f} ml" if cap is not None else
                f"capacity n/a ({rep.get('capacity_missing_reason', 'not measured')})")
    print(
        f"material {rep['material_volume_cm3']:.3f} cm³ (target {rep['target_volume_cm3']:.3f}, "
        f"δ = {rep['relative_error']:+.1e}), k = {rep['k_mm']:.3f} mm, {cap_text}"
    )
    print(f"wrote {out} and {report_path}")
    if "capacity_porosity_corrected_ml" in rep:
        print(f"capacity corrected for porosity {porosity:.3f}: {rep['capacity_porosity_corrected_ml']:.2f} ml")
    if not rep["converged"] or not rep["valid"]:
        print("WARNING: " + "; ".join(failed_checks(rep)) + f" (the mesh and the report are written: {out}, {report_path})",
              file=sys.stderr)
        return EXIT_NOT_CONVERGED
    return EXIT_OK


def _write_outputs(args, rep: dict, mesh_mm, out: Path, report_path: Path, scale: float, force: bool) -> None:
    """The mesh, the coloured mesh, the figures, the filling curve and the report (last)."""
    from ..io import write_filling_curve, write_json, write_mesh

    # The mesh first: if another run wrote the same --out meanwhile, stop before the rest is made.
    write_mesh(mesh_mm, out, overwrite=force, units="mm")
    shell_mm = inner_mm = None
    if getattr(args, "coloured", None) or getattr(args, "figures", None):
        shell_mm, inner_mm = _in_mm(args.shell, "shell S", scale), _in_mm(args.inner, "inner I", scale)
    if getattr(args, "coloured", None):
        from ..figures import color_by_origin, write_coloured_mesh

        write_coloured_mesh(color_by_origin(mesh_mm, shell_mm, inner_mm), args.coloured, overwrite=force)
    if getattr(args, "figures", None):
        from ..figures import write_figures

        written = write_figures(mesh_mm, rep, shell_mm, inner_mm, args.figures, units="mm", overwrite=force)
        rep["figures"] = [str(p) for p in (written.values() if isinstance(written, dict) else written)]
    if rep.get("capacity") is not None:
        # The filling curve as its own file beside the report, for spreadsheets.
        curve_path = filling_curve_path(report_path)
        write_filling_curve(rep["capacity"]["filling_curve"], curve_path, overwrite=force)
        rep["filling_curve_csv"] = str(curve_path)
    write_json(rep, report_path, overwrite=force)
