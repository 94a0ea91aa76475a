"""Command line: ``vesselcgal reconstruct | demo | capacity | check | ...``.

Exit status: 0 success (converged and valid); 2 bad input (nothing written);
3 not converged or invalid result (best mesh and report still written);
1 an internal error (a bug), reported in one line.
"""

from __future__ import annotations

import argparse
import os
import importlib
import sys
from typing import Sequence

from .commands.common import EXIT_BAD_INPUT, EXIT_INTERNAL, EXIT_NOT_CONVERGED
from .errors import BadInputError, VesselError

#: Exit status after the reader of stdout closed the pipe: 128 + SIGPIPE, as a shell reports for Unix tools.
EXIT_BROKEN_PIPE = 141

#: Subcommand modules in ``vesselcgal.commands``, in the order ``--help`` lists them.
COMMANDS = (
    "reconstruct",
    "split",
    "demo",
    "capacity",
    "check",
    "density",
    "sensitivity",
    "compare",
    "batch",
    "validate",
    "report",
    "serve",
)


def build_parser() -> argparse.ArgumentParser:
    from ._version import __version__

    p = argparse.ArgumentParser(prog="vesselcgal", description="Reconstruct the inner surface of 3D-scanned vessels.")
    p.add_argument("--version", action="version", version=f"vesselcgal {__version__}")
    sub = p.add_subparsers(dest="command", required=True)
    for name in COMMANDS:
        importlib.import_module(f".commands.{name}", __package__).register(sub)
    return p


def _join_signed_axis(argv: list[str]) -> list[str]:
    """``--up -y`` as ``--up=-y``: argparse would read ``-y`` as an option."""
    out: list[str] = []
    i = 0
    while i < len(argv):
        if argv[i] == "--up" and i + 1 < len(argv) and argv[i + 1] in ("-x", "-y", "-z"):
            out.append(f"--up={argv[i + 1]}")
            i += 2
            continue
        out.append(argv[i])
        i += 1
    return out


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``vesselcgal`` command; returns the exit status."""
    from .memory import keep_freed_memory

    argv = _join_signed_axis(list(sys.argv[1:] if argv is None else argv))
    args = build_parser().parse_args(argv)
    # One process, one job: freed memory is better kept for the next stage than handed back (see memory.py).
    # Not in the batch's Dask workers, whose memory limit reads the resident size.
    if args.command != "batch":
        keep_freed_memory()
    try:
        return int(args.run(args))
    except BadInputError as exc:
        print(f"vesselcgal: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except VesselError as exc:
        print(f"vesselcgal: error: {exc}", file=sys.stderr)
        return EXIT_NOT_CONVERGED
    except BrokenPipeError:
        # The reader went away (`vesselcgal compare ... | head -1`): stop quietly, as Unix tools do.
        # stdout is pointed at /dev/null so that the interpreter's last flush does not complain.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
        return EXIT_BROKEN_PIPE
    except KeyboardInterrupt:
        print("vesselcgal: interrupted; outputs are written whole or not at all", file=sys.stderr)
        return 130
    except Exception as exc:  # a bug: say so in one line instead of a traceback
        print(
            f"vesselcgal: internal error ({type(exc).__name__}: {exc}); this is a bug, please report it "
            "with the command and its inputs (set VESSELCGAL_TRACEBACK=1 for the traceback)",
            file=sys.stderr,
        )
        if os.environ.get("VESSELCGAL_TRACEBACK"):
            raise
        return EXIT_INTERNAL


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
