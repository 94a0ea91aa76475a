"""Subcommands of the ``vesselcgal`` command line, one module each.

Each module has ``register(subparsers)``, which adds its parser and sets
``run=<function(args) -> exit status>`` as its default.
"""
