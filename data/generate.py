"""Write the ground-truth catalogue vessels to disk.

Usage::

    python data/generate.py [--out data/generated] [--names cylinder_cup,bowl]

Each vessel goes to ``OUT/<name>/`` as ``S.ply``, ``I.ply`` (if the vessel has
known inner patches), ``E.ply``, ``truth.ply``, ``inner_truth.ply`` and
``truth.json``.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main(argv: list[str] | None = None) -> int:
    """Generate the requested catalogue vessels; return the exit status."""
    if str(ROOT) not in sys.path:  # run as a script from a checkout
        sys.path.insert(0, str(ROOT))
    from vesselcgal.data import vessels
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "data" / "generated", help="output directory")
    parser.add_argument("--names", default="", help="comma-separated vessel names (default: all)")
    args = parser.parse_args(argv)
    names = [n.strip() for n in args.names.split(",") if n.strip()] or vessels.catalogue_names()
    unknown = [n for n in names if n not in vessels.CATALOGUE]
    if unknown:
        print(f"unknown vessel(s): {', '.join(unknown)}; choose from {', '.join(vessels.catalogue_names())}",
              file=sys.stderr)
        return 2
    print(f"{'name':22s} {'H mm':>6s} {'cap ml':>8s} {'mat cm3':>8s} {'truth':>6s} {'S':>6s} {'I':>5s} {'E':>6s}")
    for name in names:
        v = vessels.build_vessel(name)
        vessels.write_vessel(v, args.out / name)
        info = v.info
        n_i = 0 if v.inner is None else len(v.inner.faces)
        print(f"{name:22s} {info['height_mm']:6.1f} {info['capacity_ml']:8.2f} "
              f"{info['material_volume_cm3']:8.2f} {len(v.truth.faces):6d} {len(v.shell.faces):6d} "
              f"{n_i:5d} {len(v.exterior.faces):6d}")
    print(f"wrote {len(names)} vessel(s) to {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
