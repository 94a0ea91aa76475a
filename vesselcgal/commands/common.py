"""Argument types, shared options and progress output of the subcommands."""

from __future__ import annotations

import argparse
import sys

EXIT_OK = 0
EXIT_BAD_INPUT = 2
EXIT_NOT_CONVERGED = 3
EXIT_INTERNAL = 1


def positive_float(text: str) -> float:
    """argparse type: a finite number > 0."""
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not v > 0 or v != v or v == float("inf"):
        raise argparse.ArgumentTypeError(f"must be a positive number, got {text!r}")
    return v


def add_reconstruction_options(p: argparse.ArgumentParser, resolution: int = 300) -> None:
    """Options shared by every command that reconstructs."""
    p.add_argument("--resolution", type=int, default=resolution, help=f"cells along the longest side (default {resolution})")
    p.add_argument("--epsilon", type=positive_float, default=1e-4, help="relative volume tolerance (default 1e-4)")
    p.add_argument("--units", default="mm", help="units of the input meshes: mm, cm, m, in (default mm)")
    p.add_argument("--up", default="+z", help="up axis of the inputs (default +z)")
    p.add_argument("--engine", default="cgal", choices=["cgal", "voxel"], help="reconstruction engine (default cgal)")
    p.add_argument("--quiet", action="store_true", help="no progress output")
    p.add_argument("--max-iterations", type=int, default=30, help="most full builds the solver may make (default 30; "
                   "the cgal engine needs 2-3, at most 5)")
    p.add_argument("--trust-up", action="store_true", help="go on although the main opening faces more than 75° away "
                   "from --up (by default that stops with exit 2: no capacity would be meaningful)")


def iteration_printer(quiet: bool):
    """A callback printing one line per solver iteration to stderr (None when quiet)."""
    if quiet:
        return None
    count = [0]

    def show(it) -> None:
        count[0] += 1
        print(
            f"  iteration {count[0]:2d}: k = {it.k_mm:8.4f} mm   V(k) = {it.volume_cm3:10.4f} cm³   "
            f"δ = {it.delta:+.2e}   ({it.seconds:.2f} s)",
            file=sys.stderr,
            flush=True,
        )

    return show
