"""``vesselcgal check``: the validity checks of any mesh."""

from __future__ import annotations

from .common import EXIT_NOT_CONVERGED, EXIT_OK


def register(sub) -> None:
    k = sub.add_parser("check", help="validity checks of any mesh")
    k.add_argument("mesh")
    k.set_defaults(run=run)


def run(args) -> int:
    from ..checks import mesh_checks
    from ..io import load_mesh

    mesh = load_mesh(args.mesh, what="mesh")
    checks = mesh_checks(mesh)
    for key in ("vertices", "faces", "closed", "manifold", "components", "self_intersecting_faces", "volume_mm3", "valid"):
        print(f"{key:24s} {checks[key]}")
    return EXIT_OK if checks["valid"] else EXIT_NOT_CONVERGED
