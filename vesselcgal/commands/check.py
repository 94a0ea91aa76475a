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
    k.set_defaults(run=run)


def _note(key: str, checks: dict, open_shell: bool) -> str:
    """Why a value is what it is, for the values that need it."""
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


def run(args) -> int:
    from ..checks import mesh_checks
    from ..io import load_mesh, mesh_units, units_scale

    units, note = mesh_units(args.mesh, args.units)
    if note:
        print(f"note: {note}", file=sys.stderr)
    mesh = load_mesh(args.mesh, what="mesh")
    mesh.vertices = mesh.vertices * units_scale(units)
    checks = mesh_checks(mesh)
    failed = []
    if args.open:
        if checks["self_intersecting_faces"] != 0:
            failed.append("self_intersecting_faces")
        if checks["components"] != 1:
            failed.append("components")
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
