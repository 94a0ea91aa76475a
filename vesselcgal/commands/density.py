"""``vesselcgal density``: material density ρ = w / V from complete scans of weighed vessels."""

from __future__ import annotations

from .common import EXIT_OK


def register(sub) -> None:
    d = sub.add_parser(
        "density",
        help="material density from complete (closed) scans of weighed vessels",
        description="ρ = w / V per scan (V: exact volume of the closed scan), with mean and sample std.",
    )
    d.add_argument("scans", nargs="+", metavar="SCAN:WEIGHT_G", help="closed scan and its weight in g, e.g. mug.ply:412.5")
    d.add_argument("--units", help="units of the scans: mm, cm, m, in (default: the units a vesselcgal PLY records, else mm)")
    d.add_argument("--json", help="write the densities as JSON")
    d.add_argument("--force", action="store_true", help="overwrite an existing --json file")
    d.set_defaults(run=run)


def run(args) -> int:
    from ..density import density_from_scan, parse_scan_weight, summarize_densities
    import sys

    from ..io import mesh_units, prepare_outputs, units_scale, write_json
    from ..sanity import density_warning

    if args.units is not None:
        units_scale(args.units)  # fail on bad units before reading any mesh
    pairs = [parse_scan_weight(text) for text in args.scans]
    prepare_outputs([args.json] if args.json else [], force=args.force, inputs=[path for path, _ in pairs])
    units = {}
    for path, _ in pairs:
        units[path], note = mesh_units(path, args.units)
        if note:
            print(f"note: {note}", file=sys.stderr)
    summary = summarize_densities(density_from_scan(path, w, units=units[path]) for path, w in pairs)
    width = max(12, *(len(m.name) for m in summary.measurements))
    print(f"{'scan':<{width}s} {'weight g':>10s} {'volume cm³':>11s} {'ρ g/cm³':>9s}")
    for m in summary.measurements:
        print(f"{m.name:<{width}s} {m.weight_g:10.3f} {m.volume_cm3:11.3f} {m.density_g_cm3:9.4f}")
    warnings = [w for (path, _), m in zip(pairs, summary.measurements)
                if (w := density_warning(m.name, m.density_g_cm3, units[path]))]
    for w in warnings:
        print(f"warning: {w}", file=sys.stderr)
    if summary.std_g_cm3 is None:
        print(f"density: {summary.mean_g_cm3:.4f} g/cm³ (one scan: no standard deviation)")
    else:
        print(f"density: {summary.mean_g_cm3:.4f} ± {summary.std_g_cm3:.4f} g/cm³ (mean ± sample std, n = {summary.n})")
    if args.json:
        out = summary.to_dict()
        out["units"] = sorted(set(units.values()))[0] if len(set(units.values())) == 1 else units
        out["warnings"] = warnings
        write_json(out, args.json, overwrite=args.force)
    return EXIT_OK
