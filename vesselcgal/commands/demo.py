"""``vesselcgal demo``: generate a sample vessel with known truth and reconstruct it."""

from __future__ import annotations

from pathlib import Path

from .common import add_reconstruction_options
from .reconstruct import add_output_options, reconstruct_to_files


def register(sub) -> None:
    d = sub.add_parser("demo", help="generate a sample vessel and reconstruct it")
    d.add_argument("--vessel", default="mug_handle", help="catalogue vessel to generate (default: mug_handle)")
    d.add_argument("--out-dir", default="demo_out", help="where to write inputs and results (default: demo_out)")
    add_reconstruction_options(d, resolution=150)
    add_output_options(d)
    d.set_defaults(run=run)


def run(args) -> int:
    from ..data import build_vessel, write_vessel

    out_dir = Path(args.out_dir)
    vessel = build_vessel(args.vessel)
    paths = write_vessel(vessel, out_dir / "input")
    args.shell = str(paths["S"])
    args.inner = str(paths["I"]) if "I" in paths else None
    args.exterior = str(paths["E"])
    args.weight = args.density = None
    args.target_volume = vessel.info["material_volume_cm3"]
    print(f"demo vessel {vessel.name}: material {args.target_volume:.3f} cm³, true capacity {vessel.info['capacity_ml']:.2f} ml")
    args.figures = args.figures or str(out_dir / "figures")
    # The demo directory is the demo's own: it is rewritten on every run.
    return reconstruct_to_files(args, out_dir / "reconstruction.ply", out_dir / "report.json", force=True)
