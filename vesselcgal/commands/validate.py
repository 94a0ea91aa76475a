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
    v.add_argument("--models", default="uniform,fitted,base",
                   help="thickness models to compare: uniform (the paper's), fitted (from the scan alone), base "
                        "(fitted, the true base thickness given); default all three")
    v.add_argument("--band", type=float, default=15.0, help="mm of each closed scan's inside kept as I (default 15)")
    v.add_argument("--force", action="store_true", help="overwrite an existing --json file")
    v.set_defaults(run=run)


def run(args) -> int:
    from ..data import catalogue_names
    from ..errors import BadInputError
    from ..io import prepare_outputs, write_json
    from ..validate import (MODELS, load_closed_scan, markdown_table, thickness_table, validate_closed_scan,
                            validate_generated)

    prepare_outputs([args.json] if args.json else [], force=args.force, inputs=args.scans,
                    option_of={args.json: "--json"} if args.json else {})
    names = [n.strip() for n in args.vessels.split(",") if n.strip()] if args.vessels else catalogue_names()
    unknown = [n for n in names if n not in catalogue_names()]
    if unknown:
        raise BadInputError(f"--vessels: unknown vessel(s) {', '.join(unknown)}; known: {', '.join(catalogue_names())}")
    models = tuple(m.strip() for m in args.models.split(",") if m.strip())
    bad = [m for m in models if m not in MODELS] or ([] if "uniform" in models else ["(uniform is needed)"])
    if bad:
        raise BadInputError(f"--models: unknown or missing {', '.join(bad)}; choose from {', '.join(MODELS)}, "
                            f"uniform included")
    if not args.band > 0:
        raise BadInputError(f"--band must be a positive number of mm, got {args.band!r}")
    scans = {p: load_closed_scan(p) for p in args.scans}  # every scan checked before any work
    rows = []
    for name in names:
        rows.append(validate_generated(name, args.resolution, models=models))
        print(f"validated {name}", file=sys.stderr, flush=True)
    print(markdown_table(rows))
    scan_rows = []
    for p, checked in scans.items():
        s = validate_closed_scan(p, args.resolution, checked=checked, band_mm=args.band, models=models)
        scan_rows.append(s)
        for e in ("cgal", "voxel"):
            r = s[e]
            got = "n/a" if r["capacity_ml"] is None else f"{r['capacity_ml']:.2f} ml ({100 * r['capacity_error']:+.2f}%)"
            print(f"{s['scan']} ({e}): capacity {got} vs closed scan {s['true_capacity_ml']:.2f} ml, "
                  f"{r['seconds']:.1f} s" + ("" if r["converged"] and r["valid"] else " NOT OK"))
    if len(models) > 1:
        print("Thickness models (CGAL engine):\n" + thickness_table(rows, scan_rows))
    if args.json:
        write_json({"generated": rows, "scans": scan_rows}, args.json, overwrite=args.force)
    ok = all(r[e]["converged"] and r[e]["valid"] for r in rows + scan_rows for e in ("cgal", "voxel"))
    return EXIT_OK if ok else EXIT_NOT_CONVERGED
