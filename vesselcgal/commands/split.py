"""``vesselcgal split``: one scanned mesh of a vessel into S, I and E, with every decision written down."""

from __future__ import annotations

import sys
from pathlib import Path

from ..errors import BadInputError
from ..formats import MESH_FORMATS
from .common import EXIT_OK

#: What ``split`` writes into its folder besides S, I and E.
LABELLED, PREVIEW, DECISIONS = "labelled.ply", "preview.png", "split.json"


def register(sub) -> None:
    s = sub.add_parser(
        "split",
        help="split one scanned mesh into S, I and E",
        description="Reads ONE mesh of a vessel as a scanner delivers it (open at the mouth, maybe open at the base, "
        "with holes, stray pieces and mixed-up normals; or closed) and writes into OUT: S, I (when something inside "
        "was scanned) and E in the scan's format (or --format), labelled.ply (face property 'part': "
        "0 outside, 1 inside, 2 handle, 3 foot, 4 dropped; and colours), preview.png and split.json with every "
        "decision. A labelled.ply corrected by hand (the 'part' property or the colours) is taken as given, here "
        "and by reconstruct --scan. Exit status 2: no vessel in the scan, several vessels, or an unreadable file "
        "(nothing written).",
    )
    s.add_argument("scan", help="the scanned mesh (any format trimesh reads)")
    s.add_argument("--out", required=True, help="output folder")
    add_split_options(s)
    s.add_argument("--format", choices=MESH_FORMATS, help="format of S, I and E (default: the scan's, else ply)")
    s.add_argument("--force", action="store_true", help="overwrite existing output files")
    s.add_argument("--quiet", action="store_true", help="no summary")
    s.set_defaults(run=run)


def add_split_options(p, *, frame: bool = True) -> None:
    """The overrides of the split's decisions (shared with ``reconstruct --scan``)."""
    if frame:
        p.add_argument("--units", help="units of the scan: mm, cm, m, in (default: those a vesselcgal PLY "
                       "records, else mm)")
        p.add_argument("--up", default="+z", help="up axis of the scan, e.g. --up=-y (default +z)")
    p.add_argument("--mouth", type=float, metavar="Z", help="height of the mouth (mm along the up axis): the "
                   "cavity's faces below it are I (default: the rim's lowest point)")
    p.add_argument("--keep-solid-parts", action="store_true", help="E is S: find no handle or foot")
    p.add_argument("--solid-below", type=float, metavar="Z", help="everything of S below this height (mm along "
                   "the up axis) is a foot or stem, not in E (instead of the automatic search)")


def split_kwargs(args) -> dict:
    """The keyword arguments of :func:`vesselcgal.split.split_file` from parsed options."""
    if args.keep_solid_parts and args.solid_below is not None:
        raise BadInputError("--keep-solid-parts and --solid-below contradict each other: give one")
    return {"mouth_mm": args.mouth, "keep_solid_parts": args.keep_solid_parts, "solid_below_mm": args.solid_below}


def planned_outputs(out: Path, fmt: str) -> list[Path]:
    """Every file ``split`` may write (I only when something inside was scanned)."""
    if out.exists() and not out.is_dir():
        raise BadInputError(f"--out {out} exists and is not a folder")
    return [out / f"S.{fmt}", out / f"I.{fmt}", out / f"E.{fmt}", out / LABELLED, out / PREVIEW, out / DECISIONS]


def output_format(scan: str, given: str | None) -> str:
    ext = Path(scan).suffix.lower().lstrip(".")
    return given or (ext if ext in MESH_FORMATS else "ply")


def run(args) -> int:
    from ..figures import plot_split_preview
    from ..io import all_or_none, atomic_write_bytes, prepare_outputs, write_json, write_mesh
    from ..split import PART_COLOURS, PART_NAMES, labelled_ply_bytes, split_file

    out = Path(args.out)
    fmt = output_format(args.scan, args.format)
    kwargs = split_kwargs(args)
    outputs = planned_outputs(out, fmt)
    prepare_outputs(outputs, force=args.force, inputs=[args.scan])
    result, frame = split_file(args.scan, units=args.units, up=args.up, **kwargs)
    decisions = dict(result.decisions)
    decisions.update({"scan": str(args.scan), "units": frame.units, "up": frame.up})
    units = frame.units if fmt == "ply" else None
    written = []
    with all_or_none():
        out.mkdir(parents=True, exist_ok=True)
        for name, mesh in (("S", result.shell), ("I", result.inner), ("E", result.exterior)):
            if mesh is not None:
                written.append(write_mesh(frame.to_input(mesh), out / f"{name}.{fmt}", overwrite=args.force,
                                          units=units))
        atomic_write_bytes(out / LABELLED, labelled_ply_bytes(frame.to_input(result.scan), result.parts,
                                                              frame.units), overwrite=args.force)
        plot_split_preview(result.scan, result.parts, out / PREVIEW, part_names=PART_NAMES,
                           part_colours=PART_COLOURS, title=f"{Path(args.scan).name}: the split",
                           overwrite=args.force)
        decisions["files"] = [str(p) for p in written] + [str(out / n) for n in (LABELLED, PREVIEW, DECISIONS)]
        write_json(decisions, out / DECISIONS, overwrite=args.force)
    if not args.quiet:
        print(summary(decisions), file=sys.stderr)
    print(f"wrote {', '.join(Path(p).name for p in decisions['files'])} to {out}")
    return EXIT_OK


def summary(decisions: dict) -> str:
    """A few lines saying what the split decided."""
    counts = decisions["faces_per_part"]
    lines = [f"faces: {', '.join(f'{n} {c}' for n, c in counts.items() if c)}"]
    for m in decisions.get("mouths", []):
        lines.append(f"mouth: a loop of {m['length_mm']:.0f} mm at z {m['z_min_mm']:.1f}–{m['z_max_mm']:.1f} mm")
    holes = decisions.get("holes_filled", [])
    if holes:
        lines.append(f"holes filled: {len(holes)} ({sum(h['area_mm2'] for h in holes):.0f} mm², the largest "
                     f"{holes[0]['area_mm2']:.0f} mm²)")
    if decisions.get("pieces_dropped"):
        lines.append(f"pieces dropped: {len(decisions['pieces_dropped'])}")
    for part in decisions.get("solid_parts", []):
        lines.append(f"{part['kind']}: {part['why']}")
    if decisions.get("complete"):
        lines.append("complete scan: closed and its inside reaches the floor; vesselcgal capacity measures it as is")
    return "\n".join(lines)
