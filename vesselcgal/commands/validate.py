"""``vesselcgal validate``: both engines on the generated vessels (and real scans), as a table."""

from __future__ import annotations

import sys

from .common import EXIT_NOT_CONVERGED, EXIT_OK


def register(sub) -> None:
    v = sub.add_parser("validate", help="validate the engines on generated vessels and real closed scans")
    v.add_argument("--resolution", type=int, default=150, help="resolution of every reconstruction (default 150)")
    v.add_argument("--vessels", help="comma-separated catalogue names (default: all)")
    v.add_argument("--scans", nargs="*", default=[], help="closed scans to cut open and reconstruct")
    v.add_argument("--json", help="write every row as JSON")
    v.add_argument("--force", action="store_true", help="overwrite an existing --json file")
    v.set_defaults(run=run)


def run(args) -> int:
    from ..data import catalogue_names
    from ..errors import BadInputError
    from ..io import refuse_existing, write_json
    from ..validate import markdown_table, validate_closed_scan, validate_generated

    refuse_existing([args.json] if args.json else [], force=args.force)
    names = [n.strip() for n in args.vessels.split(",") if n.strip()] if args.vessels else catalogue_names()
    unknown = [n for n in names if n not in catalogue_names()]
    if unknown:
        raise BadInputError(f"--vessels: unknown vessel(s) {', '.join(unknown)}; known: {', '.join(catalogue_names())}")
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
        write_json({"generated": rows, "scans": scan_rows}, args.json, overwrite=args.force)
    ok = all(r[e]["converged"] and r[e]["valid"] for r in rows for e in ("cgal", "voxel"))
    return EXIT_OK if ok else EXIT_NOT_CONVERGED
