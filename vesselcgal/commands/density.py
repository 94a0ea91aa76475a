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
    d.add_argument("--units", default="mm", help="units of the scans: mm, cm, m, in (default mm)")
    d.add_argument("--json", help="write the densities as JSON")
    d.set_defaults(run=run)


def run(args) -> int:
    from ..density import density_from_scan, parse_scan_weight, summarize_densities
    from ..io import units_scale, write_json

    units_scale(args.units)  # fail on bad units before reading any mesh
    pairs = [parse_scan_weight(text) for text in args.scans]
    summary = summarize_densities(density_from_scan(path, w, units=args.units) for path, w in pairs)
    width = max(12, *(len(m.name) for m in summary.measurements))
    print(f"{'scan':<{width}s} {'weight g':>10s} {'volume cm³':>11s} {'ρ g/cm³':>9s}")
    for m in summary.measurements:
        print(f"{m.name:<{width}s} {m.weight_g:10.3f} {m.volume_cm3:11.3f} {m.density_g_cm3:9.4f}")
    if summary.std_g_cm3 is None:
        print(f"density: {summary.mean_g_cm3:.4f} g/cm³ (one scan: no standard deviation)")
    else:
        print(f"density: {summary.mean_g_cm3:.4f} ± {summary.std_g_cm3:.4f} g/cm³ (mean ± sample std, n = {summary.n})")
    if args.json:
        out = summary.to_dict()
        out["units"] = args.units
        write_json(out, args.json)
    return EXIT_OK
