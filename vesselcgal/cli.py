"""Command line: ``vesselcgal reconstruct | demo | capacity | check``.

Exit status: 0 success (converged and valid); 2 bad input (nothing written);
3 not converged or invalid result (best mesh and report still written).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Sequence

from .errors import BadInputError, VesselError

EXIT_OK = 0
EXIT_BAD_INPUT = 2
EXIT_NOT_CONVERGED = 3


def _positive_float(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not v > 0 or v != v or v == float("inf"):
        raise argparse.ArgumentTypeError(f"must be a positive number, got {text!r}")
    return v


def _parser() -> argparse.ArgumentParser:
    from . import __version__

    p = argparse.ArgumentParser(prog="vesselcgal", description="Reconstruct the inner surface of 3D-scanned vessels.")
    p.add_argument("--version", action="version", version=f"vesselcgal {__version__}")
    sub = p.add_subparsers(dest="command", required=True)

    r = sub.add_parser("reconstruct", help="reconstruct a vessel to a target material volume")
    r.add_argument("--shell", required=True, help="outer shell S, open at the mouth (any format trimesh reads)")
    r.add_argument("--inner", help="known inner patches I, normals into the cavity")
    r.add_argument("--exterior", help="exterior E: S without solid parts (default: S)")
    tgt = r.add_argument_group("target (weight and density, or volume)")
    tgt.add_argument("--weight", type=_positive_float, help="weight in g")
    tgt.add_argument("--density", type=_positive_float, help="material density in g/cm³")
    tgt.add_argument("--target-volume", type=_positive_float, help="material volume in cm³")
    _common_options(r)
    r.add_argument("--out", required=True, help="output mesh (format by extension: .ply .stl .obj .off .glb .3mf)")
    r.add_argument("--report", help="report JSON (default: OUT with .json)")
    r.add_argument("--force", action="store_true", help="overwrite existing output files")

    d = sub.add_parser("demo", help="generate a sample vessel and reconstruct it")
    d.add_argument("--vessel", default="mug_handle", help="catalogue vessel to generate (default: mug_handle)")
    d.add_argument("--out-dir", default="demo_out", help="where to write inputs and results (default: demo_out)")
    _common_options(d, resolution=150)

    c = sub.add_parser("capacity", help="filling capacity of a closed vessel mesh")
    c.add_argument("mesh")
    c.add_argument("--up", default="+z")
    c.add_argument("--units", default="mm")
    c.add_argument("--levels", default="0.25,0.5,0.75,1.0", help="fractions of the inner height")
    c.add_argument("--json", help="write the measurements as JSON")
    c.add_argument("--curve", help="write the filling curve as CSV")

    k = sub.add_parser("check", help="validity checks of any mesh")
    k.add_argument("mesh")
    return p


def _common_options(p: argparse.ArgumentParser, resolution: int = 300) -> None:
    p.add_argument("--resolution", type=int, default=resolution, help=f"cells along the longest side (default {resolution})")
    p.add_argument("--epsilon", type=_positive_float, default=1e-4, help="relative volume tolerance (default 1e-4)")
    p.add_argument("--units", default="mm", help="units of the input meshes: mm, cm, m, in (default mm)")
    p.add_argument("--up", default="+z", help="up axis of the inputs (default +z)")
    p.add_argument("--engine", default="voxel", choices=["voxel", "cgal"], help="reconstruction engine")
    p.add_argument("--quiet", action="store_true", help="no progress output")


def _progress(quiet: bool):
    if quiet:
        return None
    count = [0]

    def show(it) -> None:
        count[0] += 1
        print(
            f"  iteration {count[0]:2d}: k = {it.k_mm:8.4f} mm   V(k) = {it.volume_cm3:10.4f} cm³   "
            f"δ = {it.delta:+.2e}   ({it.seconds:.2f} s)",
            file=sys.stderr,
            flush=True,
        )

    return show


def _run_reconstruct(args, out: Path, report_path: Path, force: bool) -> int:
    from .io import write_json, write_mesh
    from .pipeline import reconstruct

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
        on_iteration=_progress(args.quiet),
    )
    write_mesh(result.mesh, out)
    write_json(result.report, report_path)
    rep = result.report
    cap = rep.get("capacity_ml")
    print(
        f"material {rep['material_volume_cm3']:.3f} cm³ (target {rep['target_volume_cm3']:.3f}, δ = {rep['relative_error']:+.1e}), "
        f"k = {rep['k_mm']:.3f} mm, capacity {cap:.2f} ml" if cap is not None else "capacity: n/a",
    )
    print(f"wrote {out} and {report_path}")
    if not rep["converged"] or not rep["valid"]:
        why = [] if rep["converged"] else [f"not converged ({rep['solver_reason']})"]
        why += [] if rep["valid"] else ["result mesh failed its checks"]
        print("WARNING: " + "; ".join(why), file=sys.stderr)
        return EXIT_NOT_CONVERGED
    return EXIT_OK


def _cmd_demo(args) -> int:
    from .data import build_vessel, write_vessel

    out_dir = Path(args.out_dir)
    vessel = build_vessel(args.vessel)
    paths = write_vessel(vessel, out_dir / "input")
    args.shell = str(paths["S"])
    args.inner = str(paths["I"]) if "I" in paths else None
    args.exterior = str(paths["E"])
    args.weight = args.density = None
    args.target_volume = vessel.info["material_volume_cm3"]
    print(f"demo vessel {vessel.name}: material {args.target_volume:.3f} cm³, true capacity {vessel.info['capacity_ml']:.2f} ml")
    return _run_reconstruct(args, out_dir / "reconstruction.ply", out_dir / "report.json", force=True)


def _cmd_capacity(args) -> int:
    from .capacity import measure_capacity, to_z_up
    from .io import load_mesh, units_scale, write_json

    try:
        levels = tuple(float(x) for x in args.levels.split(",") if x.strip())
    except ValueError:
        raise BadInputError(f"--levels must be comma-separated fractions, got {args.levels!r}") from None
    mesh = load_mesh(args.mesh, what="vessel mesh")
    mesh.vertices = mesh.vertices * units_scale(args.units)
    mesh = to_z_up(mesh, args.up)
    res = measure_capacity(mesh, levels=levels)
    print(f"capacity (brim-full, fill plane at {res.fill_plane_height_mm:.2f} mm): {res.capacity_ml:.3f} ml")
    for frac, height, ml in res.levels:
        print(f"  {frac:5.2f} of inner height ({height:8.2f} mm): {ml:10.3f} ml")
    if args.json:
        write_json(res.to_dict(), args.json)
    if args.curve:
        res.write_curve_csv(args.curve)
    return EXIT_OK


def _cmd_check(args) -> int:
    from .checks import mesh_checks
    from .io import load_mesh

    mesh = load_mesh(args.mesh, what="mesh")
    checks = mesh_checks(mesh)
    for key in ("vertices", "faces", "closed", "manifold", "components", "self_intersecting_faces", "volume_mm3", "valid"):
        print(f"{key:24s} {checks[key]}")
    return EXIT_OK if checks["valid"] else EXIT_NOT_CONVERGED


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``vesselcgal`` command; returns the exit status."""
    args = _parser().parse_args(argv)
    try:
        if args.command == "reconstruct":
            out = Path(args.out)
            report = Path(args.report) if args.report else out.with_suffix(".json")
            return _run_reconstruct(args, out, report, args.force)
        if args.command == "demo":
            return _cmd_demo(args)
        if args.command == "capacity":
            return _cmd_capacity(args)
        if args.command == "check":
            return _cmd_check(args)
    except BadInputError as exc:
        print(f"vesselcgal: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except VesselError as exc:
        print(f"vesselcgal: error: {exc}", file=sys.stderr)
        return EXIT_NOT_CONVERGED
    return EXIT_BAD_INPUT


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
