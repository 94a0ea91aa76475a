"""``vesselcgal reconstruct``: one vessel to a target material volume."""

from __future__ import annotations

import sys
from pathlib import Path

from ..errors import BadInputError
from .common import EXIT_NOT_CONVERGED, EXIT_OK, add_reconstruction_options, iteration_printer, positive_float


def register(sub) -> None:
    r = sub.add_parser("reconstruct", help="reconstruct a vessel to a target material volume")
    r.add_argument("--shell", required=True, help="outer shell S, open at the mouth (any format trimesh reads)")
    r.add_argument("--inner", help="known inner patches I, normals into the cavity")
    r.add_argument("--exterior", help="exterior E: S without solid parts (default: S)")
    tgt = r.add_argument_group("target (weight and density, or volume)")
    tgt.add_argument("--weight", type=positive_float, help="weight in g")
    tgt.add_argument("--density", type=positive_float, help="material density in g/cm³")
    tgt.add_argument("--target-volume", type=positive_float, help="material volume in cm³")
    add_reconstruction_options(r)
    r.add_argument("--out", required=True, help="output mesh (format by extension: .ply .stl .obj .off .glb .3mf)")
    r.add_argument("--report", help="report JSON (default: OUT with .json)")
    r.add_argument("--force", action="store_true", help="overwrite existing output files")
    add_output_options(r)
    r.set_defaults(run=run)


def add_output_options(r) -> None:
    """Options for what is written besides the mesh and the report."""
    r.add_argument("--figures", metavar="DIR", help="write PNG figures (cross-section, convergence, filling curve) to DIR")
    r.add_argument("--coloured", metavar="PATH", help="also write a coloured mesh (.ply/.glb): inner red, shell yellow, I blue")
    r.add_argument("--porosity", type=float, default=None, help="pore fraction of the material: also report the corrected capacity")


def run(args) -> int:
    out = Path(args.out)
    report = Path(args.report) if args.report else out.with_suffix(".json")
    return reconstruct_to_files(args, out, report, args.force)


def write_curve(curve: list, path: Path) -> None:
    """Write [[height_mm, ml], ...] as CSV, atomically."""
    from ..io import atomic_write_bytes

    text = "height_mm,volume_ml\n" + "".join(f"{h:.6f},{v:.6f}\n" for h, v in curve)
    atomic_write_bytes(path, text.encode())


def reconstruct_to_files(args, out: Path, report_path: Path, force: bool) -> int:
    """Reconstruct with the options in ``args`` and write the mesh and the report."""
    from ..io import write_json, write_mesh
    from ..pipeline import reconstruct

    porosity = getattr(args, "porosity", None)
    if porosity is not None and not 0 <= porosity < 1:
        raise BadInputError(f"--porosity must be a fraction in [0, 1), got {porosity}")
    for path in (out, report_path):
        if path.exists() and not force:
            raise BadInputError(f"{path} exists; pass --force to overwrite it")
    if not args.quiet:
        print(f"reconstructing {args.shell} (engine {args.engine}, r = {args.resolution})", file=sys.stderr)
    result = reconstruct(
        args.shell,
        args.inner,
        args.exterior,
        target_volume_cm3=args.target_volume,
        weight_g=args.weight,
        density_g_cm3=args.density,
        resolution=args.resolution,
        epsilon=args.epsilon,
        engine=args.engine,
        units=args.units,
        up=args.up,
        on_iteration=iteration_printer(args.quiet),
    )
    for note in result.report.get("cleaning", []):
        print(f"warning: {note}", file=sys.stderr)
    rep = result.report
    if porosity is not None and rep.get("capacity_ml") is not None:
        from ..density import porosity_corrected_capacity

        rep["porosity"] = porosity
        rep["capacity_porosity_corrected_ml"] = porosity_corrected_capacity(rep["capacity_ml"], rep["material_volume_cm3"], porosity)
    write_mesh(result.mesh, out)
    if getattr(args, "coloured", None):
        from ..figures import color_by_origin, write_coloured_mesh

        write_coloured_mesh(color_by_origin(result.mesh, args.shell, args.inner), args.coloured)
    if getattr(args, "figures", None):
        from ..figures import write_figures

        written = write_figures(result.mesh, rep, args.shell, args.inner, args.figures)
        rep["figures"] = [str(p) for p in (written.values() if isinstance(written, dict) else written)]
    if rep.get("capacity") is not None:
        # The filling curve as its own file beside the report, for spreadsheets.
        curve_path = report_path.with_name(report_path.stem + "_filling_curve.csv")
        write_curve(rep["capacity"]["filling_curve"], curve_path)
        rep["filling_curve_csv"] = str(curve_path)
    write_json(rep, report_path)
    cap = rep.get("capacity_ml")
    cap_text = f"capacity {cap:.2f} ml" if cap is not None else "capacity n/a"
    print(
        f"material {rep['material_volume_cm3']:.3f} cm³ (target {rep['target_volume_cm3']:.3f}, "
        f"δ = {rep['relative_error']:+.1e}), k = {rep['k_mm']:.3f} mm, {cap_text}"
    )
    print(f"wrote {out} and {report_path}")
    if "capacity_porosity_corrected_ml" in rep:
        print(f"capacity corrected for porosity {porosity:.3f}: {rep['capacity_porosity_corrected_ml']:.2f} ml")
    if not rep["converged"] or not rep["valid"]:
        why = [] if rep["converged"] else [f"not converged ({rep['solver_reason']})"]
        why += [] if rep["valid"] else ["result mesh failed its checks"]
        print("WARNING: " + "; ".join(why), file=sys.stderr)
        return EXIT_NOT_CONVERGED
    return EXIT_OK
