"""``vesselcgal validate``: both engines on the generated vessels (and real scans), as a table."""

from __future__ import annotations

import sys

from .common import EXIT_NOT_CONVERGED, EXIT_OK


def register(sub) -> None:
    v = sub.add_parser("validate", help="validate the engines on generated vessels and real closed scans")
    v.add_argument("--resolution", type=int, default=150)
    v.add_argument("--vessels", help="comma-separated catalogue names (default: all)")
    v.add_argument("--scans", nargs="*", default=[], help="closed scans to cut open and reconstruct")
    v.add_argument("--json", help="write every row as JSON")
    v.set_defaults(run=run)


def run(args) -> int:
    from ..data import catalogue_names
    from ..io import write_json
    from ..validate import markdown_table, validate_closed_scan, validate_generated

    names = args.vessels.split(",") if args.vessels else catalogue_names()
    rows = []
    for name in names:
        rows.append(validate_generated(name, args.resolution))
        print(f"validated {name}", file=sys.stderr, flush=True)
    print(markdown_table(rows))
    scan_rows = [validate_closed_scan(p, args.resolution) for p in args.scans]
    for s in scan_rows:
        print(f"{s['scan']}: capacity {s['capacity_ml']:.2f} ml vs closed scan {s['true_capacity_ml']:.2f} ml "
              f"({100 * s['capacity_error']:+.2f}%), {s['seconds']:.1f} s")
    if args.json:
        write_json({"generated": rows, "scans": scan_rows}, args.json)
    ok = all(r[e]["converged"] and r[e]["valid"] for r in rows for e in ("cgal", "voxel"))
    return EXIT_OK if ok else EXIT_NOT_CONVERGED
