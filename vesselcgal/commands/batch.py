"""``vesselcgal batch``: a whole collection from a CSV manifest, in parallel on Dask, resumable."""

from __future__ import annotations

import argparse
import sys

from .common import EXIT_NOT_CONVERGED, EXIT_OK, add_reconstruction_options


def _positive_int(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None
    if v < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {text!r}")
    return v


def register(sub) -> None:
    b = sub.add_parser(
        "batch",
        help="reconstruct every vessel of a CSV manifest (parallel, resumable)",
        description=(
            "One manifest row per vessel: id, shell, inner, exterior, weight and density or target_volume, "
            "optional resolution, epsilon, up, units (empty cells take the options below). Relative paths "
            "resolve against the manifest's folder. Writes OUT/<id>/vessel.ply, OUT/<id>/report.json, "
            "OUT/<id>/report_filling_curve.csv (and OUT/<id>/figures/ with --figures), OUT/summary.csv, "
            "OUT/summary.png (capacities and filling curves) and OUT/timings.png; a re-run skips vessels already "
            "done with the same inputs and parameters, retries those that failed or did not converge and computes "
            "the changed ones again (it says which). Every vessel's inputs are checked first. Exit status: 0 all ok, 3 any vessel not ok, 2 bad manifest, options or inputs (nothing "
            "started), 130 / 143 stopped by SIGINT / SIGTERM (finished vessels kept; re-run to resume)."
        ),
    )
    b.add_argument("manifest", help="CSV manifest, one row per vessel")
    b.add_argument("--out", required=True, help="output folder")
    b.add_argument("--workers", type=_positive_int, help="local worker processes (default: number of cores)")
    b.add_argument("--scheduler", help="address of an existing Dask scheduler, e.g. tcp://host:8786 "
                                       "(workers must see the input files at the same paths)")
    b.add_argument("--memory-limit", default="auto",
                   help="memory limit per local worker, e.g. 4GB (default auto: RAM / workers; 0: none); a vessel "
                        "that exceeds it fails, naming it")
    b.add_argument("--figures", action="store_true",
                   help="also write each vessel's figures (as reconstruct --figures) into OUT/<id>/figures/")
    add_reconstruction_options(b)
    b.add_argument("--force", action="store_true",
                   help="recompute every vessel, also those already done with the same inputs and parameters")
    b.set_defaults(run=run)


def run(args) -> int:
    from ..batch import BatchInterrupted, load_manifest, run_batch
    from ..options import options_from_args

    items = load_manifest(args.manifest)
    try:
        summary = run_batch(
            items,
            args.out,
            workers=args.workers,
            scheduler=args.scheduler,
            memory_limit=args.memory_limit,
            options=options_from_args(args),
            force=args.force,
            progress=not args.quiet,
            figures=args.figures,
        )
    except BatchInterrupted as exc:
        print(f"vesselcgal: {exc}", file=sys.stderr)
        return 128 + exc.signum  # the shell's convention for "stopped by a signal"
    counts = ", ".join(f"{n} {s}" for s, n in summary.counts.items() if n)
    if summary.changed:
        print(f"computed again because their inputs or parameters changed: {', '.join(summary.changed)}; "
              f"{summary.counts['skipped']} done vessel(s) kept")
    plots = [str(p) for p in (summary.png_path, summary.timings_path) if p]
    print(f"{len(summary.rows)} vessels ({counts}) in {summary.wall_s:.1f} s; wrote {summary.csv_path}"
          + (f", {' and '.join(plots)}" if plots else ""))
    if not summary.ok:
        print(f"WARNING: not ok: {', '.join(summary.not_ok)}", file=sys.stderr)
        return EXIT_NOT_CONVERGED
    return EXIT_OK
