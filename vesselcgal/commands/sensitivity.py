"""``vesselcgal sensitivity``: capacity over a range of material densities (paper Fig. 6)."""

from __future__ import annotations

import sys
from pathlib import Path

from ..errors import BadInputError
from ..options import options_from_args
from .common import EXIT_NOT_CONVERGED, EXIT_OK, add_reconstruction_options, iteration_printer, positive_float

#: Files written into ``--out-dir``.
OUTPUTS = ("sensitivity.csv", "sensitivity.png", "sensitivity.json")


def register(sub) -> None:
    s = sub.add_parser(
        "sensitivity",
        help="capacity over a range of densities (the density uncertainty of a capacity)",
        description="Reconstructs the vessel for N densities (the engine is built once) and writes "
        "DIR/sensitivity.csv, DIR/sensitivity.png and DIR/sensitivity.json.",
    )
    s.add_argument("--shell", required=True, help="outer shell S, open at the mouth")
    s.add_argument("--inner", help="known inner patches I, normals into the cavity")
    s.add_argument("--exterior", help="exterior E: S without solid parts (default: S)")
    s.add_argument("--weight", required=True, type=positive_float, help="weight of the vessel in g")
    s.add_argument("--density-range", required=True, metavar="LO:HI:N",
                   help="N densities from LO to HI g/cm³, e.g. 1.7:2.0:5")
    s.add_argument("--porosity", type=float, help="pore fraction φ of the fired body: adds porosity-corrected capacities")
    add_reconstruction_options(s)
    s.add_argument("--out-dir", required=True, help="directory for sensitivity.csv / .png / .json")
    s.add_argument("--force", action="store_true", help="overwrite existing output files")
    s.set_defaults(run=run)


def run(args) -> int:
    from ..io import all_or_none, prepare_outputs, write_json
    from ..sensitivity import density_sensitivity, parse_density_range, plot_sensitivity

    options = options_from_args(args)  # every option checked before any work
    densities = parse_density_range(args.density_range)
    if args.porosity is not None and not (0.0 <= args.porosity < 1.0):
        raise BadInputError(f"--porosity must be a fraction in [0, 1) (e.g. 0.05 for 5 %), got {args.porosity!r}")
    out_dir = Path(args.out_dir)
    if out_dir.exists() and not out_dir.is_dir():
        raise BadInputError(f"--out-dir {out_dir} exists and is not a directory")
    prepare_outputs([out_dir / name for name in OUTPUTS], force=args.force,
                    inputs=[args.shell, args.inner, args.exterior])
    if not args.quiet:
        print(f"sensitivity of {args.shell}: {len(densities)} densities {densities[0]:g}–{densities[-1]:g} g/cm³ "
              f"(engine {args.engine}, r = {args.resolution})", file=sys.stderr)

    def show_row(row) -> None:
        if not args.quiet:
            print(f"  ρ = {row.density_g_cm3:.4f}: capacity {row.capacity_ml:.2f} ml, k = {row.k_mm:.3f} mm "
                  f"({row.full_builds} builds, {row.seconds:.1f} s)", file=sys.stderr, flush=True)

    res = density_sensitivity(
        args.shell,
        args.inner,
        args.exterior,
        weight_g=args.weight,
        densities=densities,
        options=options,
        porosity=args.porosity,
        on_iteration=iteration_printer(args.quiet),
        on_row=show_row,
    )
    out_dir.mkdir(parents=True, exist_ok=True)
    with all_or_none():
        res.write_csv(out_dir / "sensitivity.csv", overwrite=args.force)
        plot_sensitivity(res, out_dir / "sensitivity.png", overwrite=args.force)
        write_json(res.to_dict(), out_dir / "sensitivity.json", overwrite=args.force)

    corr = args.porosity is not None
    head = f"{'ρ g/cm³':>9s} {'V_t cm³':>10s} {'k mm':>8s} {'capacity ml':>12s}"
    head += f" {'corrected ml':>13s}" if corr else ""
    print(head + f" {'converged':>9s}")
    for r in res.rows:
        line = f"{r.density_g_cm3:9.4f} {r.target_volume_cm3:10.3f} {r.k_mm:8.3f} {r.capacity_ml:12.2f}"
        if corr:
            c = r.capacity_porosity_corrected_ml
            line += f" {float('nan') if c is None else c:13.2f}"
        print(line + f" {'yes' if r.converged else 'NO':>9s}")
    d = res.to_dict()
    if d["capacity_range_ml"] is not None:
        lo, hi = d["capacity_range_ml"]
        print(f"capacity {lo:.2f}–{hi:.2f} ml over ρ = {densities[0]:g}–{densities[-1]:g} g/cm³ "
              f"({res.full_builds} full builds, engine built once, {res.total_s:.1f} s)")
    print(f"wrote {', '.join(str(out_dir / n) for n in OUTPUTS)}")
    bad = [r for r in res.rows if not r.converged]
    if bad:
        print(f"WARNING: {len(bad)} of {len(res.rows)} densities did not converge: "
              + "; ".join(f"ρ = {r.density_g_cm3:g} ({r.reason})" for r in bad), file=sys.stderr)
        return EXIT_NOT_CONVERGED
    return EXIT_OK
