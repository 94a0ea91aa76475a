"""Subcommands of the ``vesselcgal`` command line, one module each.

Each module has ``register(subparsers)``, which adds its parser and sets
``run=<function(args) -> exit status>`` as its default. ``run`` imports what it
runs (lazily, each time with this reason): parsing the command line, ``--help``
and a refused argument load neither numpy, trimesh nor the CGAL core (0.1 s
instead of 0.75 s to the message).
"""
