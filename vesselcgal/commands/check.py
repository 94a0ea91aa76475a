"""``vesselcgal check``: the validity checks of any mesh, closed vessel or open shell S.

Exit status: 0 the mesh passes (a closed, 2-manifold, one-piece, self-intersection-free
solid; with ``--open``, an open shell in one piece without self-intersections);
3 it does not (each failed check is named); 2 unreadable mesh or bad options.
"""

from __future__ import annotations

import sys

from .common import EXIT_NOT_CONVERGED, EXIT_OK

#: The rows printed, in order.
ROWS = ("vertices", "faces", "closed", "open_edges", "manifold", "components", "self_intersecting_faces", "volume_mm3",
        "valid")


def register(sub) -> None:
    k = sub.add_parser(
        "check",
        help="validity checks of any mesh (a reconstruction, a closed scan, or an open shell S with --open)",
        description="Prints vertices, faces, closed, open_edges, manifold (a closed 2-manifold), components, "
        "self_intersecting_faces (found by CGAL on closed and open meshes), volume_mm3 and valid. Exit status: "
        "0 passes, 3 fails (the failed checks are named), 2 unreadable mesh.",
    )
    k.add_argument("mesh")
    k.add_argument("--open", action="store_true",
                   help="the mesh is an open shell S (before reconstructing): pass when it is one piece without "
                   "self-intersections; closed, manifold and volume are not asked for")
    k.add_argument("--units", help="units of the mesh (default: the units a vesselcgal PLY records, else mm)")
    k.add_argument("--up", default="+z", help="up axis of the mesh, for the warning on a mouth facing away from it "
                   "(default +z)")
    k.set_defaults(run=run)


def _note(key: str, checks: dict, open_shell: bool) -> str:
    """Why a value is what it is, for the values that need it."""
    if key == "closed" and checks["closed"] and open_shell:
        return "no boundary: a shell S must be open at the mouth (reconstruct refuses a closed mesh; measure a " \
               "complete vessel with `vesselcgal capacity`)"
    if key == "closed" and not checks["closed"]:
        return f"{checks['open_edges']} edges have one face" + (" (expected of a shell S)" if open_shell else "")
    if key == "manifold" and not checks["manifold"]:
        return "not a closed 2-manifold solid" + (": expected of an open shell" if not checks["closed"] else "")
    if key == "self_intersecting_faces":
        if checks[key] < 0:
            return checks.get("self_intersections_not_tested", "not tested")
        if checks[key] > 0:
            return "faces crossing other faces (CGAL); at most 1000 pairs are counted"
    if key == "volume_mm3" and not checks["closed"]:
        return "an open mesh encloses no volume"
    if key == "components" and checks[key] > 1:
        return "separate pieces"
    return ""


def _warnings(mesh, checks: dict, up: str, units: str, open_shell: bool) -> list[str]:
    """The doubts reconstruct raises about --units and --up, for this mesh as it is given."""
    from ..capacity import measure_capacity, to_z_up, up_axis_rotation
    from ..sanity import closed_mesh_warnings, open_shell_warnings

    rotation = up_axis_rotation(up)
    internal = to_z_up(mesh, up)
    if not checks["closed"]:
        return open_shell_warnings(internal, rotation, up, units)
    if not checks["valid"]:
        from ..sanity import longest_side_mm, size_warning

        w = size_warning(longest_side_mm(internal), units, what="the mesh")
        return [w] if w else []

    def capacity_with(axis: str) -> float:
        return measure_capacity(to_z_up(mesh, axis), n_curve=50).capacity_ml

    return closed_mesh_warnings(internal, rotation, up, units, capacity_ml=lambda: capacity_with(up),
                                capacity_with_up=capacity_with)


def run(args) -> int:
    from ..checks import mesh_checks
    from ..io import load_mesh, mesh_units, units_scale

    units, note = mesh_units(args.mesh, args.units)
    if note:
        print(f"note: {note}", file=sys.stderr)
    mesh = load_mesh(args.mesh, what="mesh")
    mesh.vertices = mesh.vertices * units_scale(units)
    checks = mesh_checks(mesh)
    for w in _warnings(mesh, checks, args.up, units, args.open):
        print(f"warning: {w}", file=sys.stderr)
    failed = []
    if args.open:
        if checks["self_intersecting_faces"] != 0:
            failed.append("self_intersecting_faces")
        if checks["components"] != 1:
            failed.append("components")
        if checks["closed"]:
            failed.append("closed")  # a shell S is open at the mouth: reconstruct refuses a closed one
        checks["valid"] = not failed
    else:
        failed = [k for k in ("closed", "manifold") if not checks[k]]
        failed += [k for k in ("components",) if checks[k] != 1]
        failed += [k for k in ("self_intersecting_faces",) if checks[k] != 0]
        failed += [k for k in ("volume_mm3",) if checks["manifold"] and checks[k] <= 0]
    for key in ROWS:
        why = _note(key, checks, args.open)
        print(f"{key:24s} {checks[key]}" + (f"   ({why})" if why else ""))
    what = "an open shell" if args.open else "a closed solid"
    if checks["valid"]:
        print(f"passes as {what}")
        return EXIT_OK
    print(f"fails as {what}: {', '.join(failed) or 'valid'}")
    if not args.open and not checks["closed"]:
        print("an open mesh is never a valid solid; for a shell S before reconstructing use "
              f"`vesselcgal check --open {args.mesh}`")
    return EXIT_NOT_CONVERGED
