"""``vesselcgal compare``: two closed vessels side by side (volumes, capacities, curves, surfaces)."""

from __future__ import annotations

from ..errors import BadInputError
from .common import EXIT_OK


def register(sub) -> None:
    c = sub.add_parser(
        "compare",
        help="compare two closed vessels: material volume, capacity, filling curve, surface distance",
        description="A is the reference (e.g. the complete scan), B the other (e.g. a reconstruction).",
    )
    c.add_argument("a", metavar="A", help="reference vessel (closed mesh)")
    c.add_argument("b", metavar="B", help="vessel compared with A (closed mesh, same frame)")
    c.add_argument("--up", default="+z", help="up axis of both meshes, e.g. --up=-y (default +z)")
    c.add_argument("--units", help="units of both meshes: mm, cm, m, in (default: the units a vesselcgal PLY records, "
                   "else mm; a mesh that records its units is read in those)")
    c.add_argument("--levels", default="0.25,0.5,0.75,0.9", help="fractions of the inner height to compare")
    c.add_argument("--samples", type=int, default=20000, help="surface samples per mesh, at least 100 (default 20000)")
    c.add_argument("--json", help="write the comparison as JSON")
    c.add_argument("--force", action="store_true", help="overwrite an existing --json file")
    c.set_defaults(run=run)


def run(args) -> int:
    from ..compare import compare_vessels
    import sys

    from ..io import load_mesh, mesh_units, prepare_outputs, units_scale, write_json

    try:
        levels = tuple(float(x) for x in args.levels.split(",") if x.strip())
    except ValueError:
        raise BadInputError(f"--levels must be comma-separated fractions, got {args.levels!r}") from None
    if args.samples < 100:
        raise BadInputError(f"--samples must be at least 100, got {args.samples}")
    prepare_outputs([args.json] if args.json else [], force=args.force, inputs=[args.a, args.b])
    (units_a, note_a), (units_b, note_b) = mesh_units(args.a, args.units), mesh_units(args.b, args.units)
    for note in (note_a, note_b):
        if note:
            print(f"note: {note}", file=sys.stderr)
    a, b, units = args.a, args.b, units_a
    if units_a != units_b:
        # Each mesh in its own units: both brought to millimetres here.
        a, b = (load_mesh(m, what=w) for m, w in ((args.a, "mesh A"), (args.b, "mesh B")))
        a.vertices, b.vertices, units = a.vertices * units_scale(units_a), b.vertices * units_scale(units_b), "mm"
    res = compare_vessels(a, b, units=units, up=args.up, levels=levels, n_samples=args.samples,
                          names=(str(args.a), str(args.b)))
    ca, cb = res.capacity_a, res.capacity_b
    for w in res.warnings:
        print(f"warning: {w}", file=sys.stderr)

    def row(name: str, a: float, b: float, unit: str, fmt: str = ".3f") -> None:
        print(f"{name:30s} {a:12{fmt}} {b:12{fmt}} {b - a:+12{fmt}}  {unit}")

    print(f"A: {res.name_a}\nB: {res.name_b}")
    print(f"{'':30s} {'A':>12s} {'B':>12s} {'B − A':>12s}")
    row("material volume", res.material_volume_a_cm3, res.material_volume_b_cm3, "cm³")
    row("capacity (brim-full)", ca.capacity_ml, cb.capacity_ml, "ml")
    row("fill plane height", ca.fill_plane_height_mm, cb.fill_plane_height_mm, "mm")
    row("floor height", ca.floor_height_mm, cb.floor_height_mm, "mm")
    for lv in res.levels:
        row(f"volume at {100 * lv['fraction']:.0f} % of inner height", lv["ml_a"], lv["ml_b"], "ml")
    print(f"filling curve: max |V_B(z) − V_A(z)| = {res.curve_max_abs_diff_ml:.3f} ml "
          f"at z = {res.curve_max_diff_height_mm:.2f} mm")
    print(f"{'surface distance (mm)':30s} {'mean':>12s} {'95 %':>12s} {'max':>12s}")
    for name, d in (("A → B", res.a_to_b), ("B → A", res.b_to_a), ("symmetric", res.symmetric)):
        print(f"{name:30s} {d.mean_mm:12.4f} {d.p95_mm:12.4f} {d.max_mm:12.4f}")
    if args.json:
        out = res.to_dict()
        out["units"], out["up"] = ({"a": units_a, "b": units_b} if units_a != units_b else units_a), args.up
        write_json(out, args.json, overwrite=args.force)
    return EXIT_OK
