"""``vesselcgal capacity``: filling capacity and filling curve of a closed vessel mesh.

Works on reconstructions and on complete (closed) scans alike.  Heights are in
millimetres along the up axis, in the mesh's own frame (``--up`` rotates the
mesh about its origin, so a height is the mesh's coordinate along that axis,
times the ``--units`` scale).
"""

from __future__ import annotations

from pathlib import Path

from ..errors import BadInputError
from .common import EXIT_OK

#: The filling curve has at least this many points.
MIN_CURVE_POINTS = 50


def _numbers(text: str, option: str) -> tuple[float, ...]:
    try:
        return tuple(float(x) for x in text.split(",") if x.strip())
    except ValueError:
        raise BadInputError(f"{option} must be comma-separated numbers, got {text!r}") from None


def register(sub) -> None:
    c = sub.add_parser("capacity", help="filling capacity of a closed vessel mesh")
    c.add_argument("mesh", help="closed vessel mesh: a reconstruction or a complete scan")
    c.add_argument("--up", default="+z", help="up axis of the mesh, e.g. --up=-y (default +z)")
    c.add_argument("--units", help="units of the mesh: mm, cm, m, in (default: the units a vesselcgal PLY records, "
                   "else mm)")
    c.add_argument("--levels", default="0.25,0.5,0.75,1.0", help="fractions of the inner height, floor to fill plane")
    c.add_argument("--heights", help="absolute fill heights in mm along the up axis, e.g. 20,40")
    c.add_argument("--curve-points", type=int, default=64,
                   help=f"points of the filling curve, at least {MIN_CURVE_POINTS} (default 64)")
    c.add_argument("--porosity", type=float,
                   help="pore fraction φ of the fired body, for a reconstruction that targeted the solid volume "
                   "w/ρ_solid: also report C − φ/(1−φ)·V_solid")
    c.add_argument("--json", help="write the measurements as JSON")
    c.add_argument("--curve", help="write the filling curve as CSV (height_mm, volume_ml)")
    c.add_argument("--force", action="store_true", help="overwrite existing --json / --curve files")
    c.set_defaults(run=run)


def run(args) -> int:
    from ..capacity import DEFAULT_REL_TOL, capacity_at, measure_capacity, prepare_vessel, to_z_up, up_axis_rotation
    from ..sanity import closed_mesh_warnings, up_axis_hint
    from ..density import porosity_corrected_capacity
    import sys

    from ..io import all_or_none, in_spatial_order, load_mesh, mesh_units, prepare_outputs, units_scale, write_json

    levels = _numbers(args.levels, "--levels")
    heights = _numbers(args.heights, "--heights") if args.heights else ()
    if args.curve_points < MIN_CURVE_POINTS:
        raise BadInputError(f"--curve-points must be at least {MIN_CURVE_POINTS}, got {args.curve_points}")
    if args.porosity is not None and not (0.0 <= args.porosity < 1.0):
        raise BadInputError(f"--porosity must be a fraction in [0, 1) (e.g. 0.05 for 5 %), got {args.porosity!r}")
    outputs = [p for p in (args.json, args.curve) if p]
    if args.json and args.curve and Path(args.json).resolve() == Path(args.curve).resolve():
        raise BadInputError(f"--json and --curve name the same file {args.json}")
    prepare_outputs(outputs, force=args.force, inputs=[args.mesh])
    units, note = mesh_units(args.mesh, args.units)
    if note:
        print(f"note: {note}", file=sys.stderr)
    scale = units_scale(units)
    # A dense scan in a coherent order (its cuts walk the faces; see io.in_spatial_order): only numbers come out.
    mesh = in_spatial_order(load_mesh(args.mesh, what="vessel mesh"))
    mesh.vertices = mesh.vertices * scale
    mesh_as_given = mesh
    mesh = to_z_up(mesh, args.up)
    try:
        vessel = prepare_vessel(mesh, what=f"vessel mesh ({args.mesh})")
        res = measure_capacity(vessel, levels=levels, n_curve=args.curve_points)
    except BadInputError as exc:
        # Holds nothing standing so: say which way its mouth faces, when not up.
        raise BadInputError(f"{exc}{up_axis_hint(mesh, up_axis_rotation(args.up), args.up)}") from None
    material_cm3 = float(abs(mesh.volume)) / 1000.0
    # The doubts reconstruct raises about --units and --up, for a mesh measured as it is.
    warnings = closed_mesh_warnings(
        mesh, up_axis_rotation(args.up), args.up, units, capacity_ml=res.capacity_ml,
        capacity_with_up=lambda axis: measure_capacity(to_z_up(mesh_as_given, axis), n_curve=MIN_CURVE_POINTS).capacity_ml)
    for w in warnings:
        print(f"warning: {w}", file=sys.stderr)

    # Absolute heights: above the brim-full plane the liquid spills (no level is held there).
    slack = DEFAULT_REL_TOL * vessel.height
    rows = []
    for h in heights:
        if h > res.fill_plane_height_mm + slack:
            raise BadInputError(
                f"--heights: {h:g} mm is above the brim-full fill plane ({res.fill_plane_height_mm:.2f} mm): "
                "the vessel cannot be filled that high; give heights at or below it"
            )
        ml = res.capacity_ml if h >= res.fill_plane_height_mm else capacity_at(vessel, h)
        rows.append({"height_mm": float(h), "ml": float(ml)})

    print(f"capacity (brim-full, fill plane at {res.fill_plane_height_mm:.2f} mm, floor at "
          f"{res.floor_height_mm:.2f} mm): {res.capacity_ml:.3f} ml")
    print(f"material volume of the mesh: {material_cm3:.3f} cm³")
    for frac, height, ml in res.levels:
        print(f"  {frac:5.2f} of inner height ({height:8.2f} mm): {ml:10.3f} ml")
    for r in rows:
        print(f"  fill height {r['height_mm']:8.2f} mm: {r['ml']:10.3f} ml")

    out = res.to_dict()
    out.update(mesh=str(args.mesh), units=units, up=args.up, material_volume_cm3=material_cm3, heights=rows,
               warnings=warnings)
    if args.porosity is not None:
        corrected = porosity_corrected_capacity(res.capacity_ml, material_cm3, args.porosity)
        print(f"porosity φ = {args.porosity:g}: corrected capacity {corrected:.3f} ml "
              f"(raw {res.capacity_ml:.3f} ml − {res.capacity_ml - corrected:.3f} ml of pores)")
        out.update(porosity=float(args.porosity), capacity_raw_ml=float(res.capacity_ml),
                   capacity_porosity_corrected_ml=float(corrected))
    with all_or_none():
        if args.json:
            write_json(out, args.json, overwrite=args.force)
        if args.curve:
            res.write_curve_csv(args.curve, overwrite=args.force)
    return EXIT_OK
