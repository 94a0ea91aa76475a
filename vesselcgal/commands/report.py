"""``vesselcgal report``: what a reconstruction's report says, and its result page as one HTML file."""

from __future__ import annotations

from pathlib import Path

from ..errors import BadInputError
from .common import EXIT_OK


def register(sub) -> None:
    r = sub.add_parser(
        "report",
        help="summarise a report; --html writes its result page as one self-contained HTML file",
        description="Reads REPORT.json (written by vesselcgal reconstruct or batch) and prints its numbers. With "
        "--html OUT.html it writes the web app's result page as ONE file (the 3D view, the figures and the numbers "
        "embedded; the mesh named in the report is found beside it) that opens offline from disk. Exit status: "
        "0 written, 2 not a report, its mesh missing, or OUT.html exists without --force.",
    )
    r.add_argument("report", help="a report JSON of vesselcgal reconstruct or batch")
    r.add_argument("--html", metavar="OUT.html", help="write the self-contained result page here")
    r.add_argument("--force", action="store_true", help="overwrite an existing OUT.html")
    r.set_defaults(run=run)


def run(args) -> int:
    from ..io import atomic_write_bytes, prepare_outputs  # lazy: numpy, trimesh and three.js only for this command
    from ..web.standalone import read_report, report_html

    report = read_report(args.report)
    if args.html:
        out = Path(args.html)
        if out.suffix.lower() not in (".html", ".htm"):
            raise BadInputError(f"--html {out}: give a file name ending in .html")
        prepare_outputs([out], force=args.force, inputs=[args.report], option_of={str(out): "--html"})
        atomic_write_bytes(out, report_html(args.report).encode("utf-8"), overwrite=args.force)
    cap = report.get("capacity_ml")
    print(f"{args.report}: material {report['material_volume_cm3']:.3f} cm³ (target {report['target_volume_cm3']:.3f}), "
          f"k = {report['k_mm']:.3f} mm, capacity " + (f"{cap:.2f} ml" if cap is not None else "n/a") +
          f", converged {'yes' if report.get('converged') else 'no'}, valid {'yes' if report.get('valid') else 'no'}")
    for level in (report.get("capacity") or {}).get("levels", []):
        print(f"  {level['fraction'] * 100:3.0f} % of the inner height ({level['height_mm']:.1f} mm): {level['ml']:.2f} ml")
    if args.html:
        print(f"wrote {args.html}")
    return EXIT_OK
