"""Argument types, shared options and progress output of the subcommands."""

from __future__ import annotations

import argparse
import sys

from ..options import TARGET_FIELDS, add_cli_options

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


def add_reconstruction_options(p: argparse.ArgumentParser, resolution: int = 300, *, target: bool = False) -> None:
    """The options of every command that reconstructs (declared in :mod:`vesselcgal.options`) and ``--quiet``.

    ``target``: also ``--weight``, ``--density`` and ``--target-volume`` (commands whose target is not their own).
    """
    add_cli_options(p, exclude=() if target else TARGET_FIELDS, resolution=resolution)
    p.add_argument("--quiet", action="store_true", help="no progress output")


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
