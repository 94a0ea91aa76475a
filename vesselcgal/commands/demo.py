"""``vesselcgal demo``: generate a sample vessel with known truth and reconstruct it."""

from __future__ import annotations

from pathlib import Path

from .common import add_reconstruction_options
from .reconstruct import add_output_options, planned_outputs, reconstruct_to_files

#: The demo's resolution: seconds on a laptop, close to the truth.
DEMO_RESOLUTION = 150
#: Files of the generated vessel in ``OUT_DIR/input/`` (I only for vessels with inner patches).
INPUT_FILES = ("S.ply", "I.ply", "E.ply", "truth.ply", "inner_truth.ply", "truth.json")


def register(sub) -> None:
    d = sub.add_parser(
        "demo",
        help="generate a sample vessel and reconstruct it",
        description="Writes OUT_DIR/input/ (the generated S, I, E and their truth), OUT_DIR/reconstruction.ply, "
        "OUT_DIR/report.json, OUT_DIR/report_filling_curve.csv and OUT_DIR/figures/. An earlier demo in OUT_DIR "
        "is kept (exit 2) unless --force.",
    )
    d.add_argument("--vessel", default="mug_handle", help="catalogue vessel to generate (default: mug_handle)")
    d.add_argument("--out-dir", default="demo_out", help="where to write inputs and results (default: demo_out)")
    add_reconstruction_options(d, resolution=DEMO_RESOLUTION)
    add_output_options(d)
    d.add_argument("--force", action="store_true", help="replace the outputs of an earlier demo in OUT_DIR")
    d.set_defaults(run=run)


def run(args) -> int:
    from ..data import build_vessel
    from ..errors import OutputExistsError
    from ..io import prepare_outputs, refuse_existing

    out_dir = Path(args.out_dir)
    mesh, report = out_dir / "reconstruction.ply", out_dir / "report.json"
    args.figures = args.figures or str(out_dir / "figures")
    outputs = [out_dir / "input" / n for n in INPUT_FILES] + planned_outputs(args, mesh, report)
    try:
        refuse_existing(outputs, force=args.force)
    except OutputExistsError:
        found = sorted(str(p.relative_to(out_dir)) if p.is_relative_to(out_dir) else str(p)
                       for p in outputs if p.exists())
        raise OutputExistsError(
            f"{out_dir} holds an earlier demo ({', '.join(found[:4])}{', ...' if len(found) > 4 else ''}); "
            f"pass --force to replace it, or --out-dir DIR to write a new one (nothing was written)"
        ) from None
    prepare_outputs(outputs, force=True)  # existing ones were refused above: the folders must take files
    vessel = build_vessel(args.vessel)
    written = [p for p in outputs[:len(INPUT_FILES)] if not p.exists()]
    try:
        return _reconstruct_demo(args, vessel, out_dir, mesh, report)
    except BaseException:
        # All or none: a demo that stops leaves no inputs without their reconstruction.
        for p in written:
            p.unlink(missing_ok=True)
        raise


def _reconstruct_demo(args, vessel, out_dir: Path, mesh: Path, report: Path) -> int:
    from ..data import write_vessel

    paths = write_vessel(vessel, out_dir / "input")
    args.shell = str(paths["S"])
    args.inner = str(paths["I"]) if "I" in paths else None
    args.exterior = str(paths["E"])
    args.weight_g = args.density_g_cm3 = None
    args.target_volume_cm3 = vessel.info["material_volume_cm3"]
    print(f"demo vessel {vessel.name}: material {args.target_volume_cm3:.3f} cm³, true capacity "
          f"{vessel.info['capacity_ml']:.2f} ml")
    return reconstruct_to_files(args, mesh, report, force=args.force)
