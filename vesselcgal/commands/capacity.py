"""``vesselcgal capacity``: filling capacity and filling curve of a closed vessel mesh."""

from __future__ import annotations

from ..errors import BadInputError
from .common import EXIT_OK


def register(sub) -> None:
    c = sub.add_parser("capacity", help="filling capacity of a closed vessel mesh")
    c.add_argument("mesh")
    c.add_argument("--up", default="+z", help="up axis of the mesh (default +z)")
    c.add_argument("--units", default="mm", help="units of the mesh (default mm)")
    c.add_argument("--levels", default="0.25,0.5,0.75,1.0", help="fractions of the inner height, floor to fill plane")
    c.add_argument("--json", help="write the measurements as JSON")
    c.add_argument("--curve", help="write the filling curve as CSV")
    c.set_defaults(run=run)


def run(args) -> int:
    from ..capacity import measure_capacity, to_z_up
    from ..io import load_mesh, units_scale, write_json

    try:
        levels = tuple(float(x) for x in args.levels.split(",") if x.strip())
    except ValueError:
        raise BadInputError(f"--levels must be comma-separated fractions, got {args.levels!r}") from None
    mesh = load_mesh(args.mesh, what="vessel mesh")
    mesh.vertices = mesh.vertices * units_scale(args.units)
    mesh = to_z_up(mesh, args.up)
    res = measure_capacity(mesh, levels=levels)
    print(f"capacity (brim-full, fill plane at {res.fill_plane_height_mm:.2f} mm): {res.capacity_ml:.3f} ml")
    for frac, height, ml in res.levels:
        print(f"  {frac:5.2f} of inner height ({height:8.2f} mm): {ml:10.3f} ml")
    if args.json:
        write_json(res.to_dict(), args.json)
    if args.curve:
        res.write_curve_csv(args.curve)
    return EXIT_OK
