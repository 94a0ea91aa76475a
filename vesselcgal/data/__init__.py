"""Synthetic ground-truth vessels for tests and benchmarks (see :mod:`.vessels`)."""

from .noise import scan_noise
from .vessels import (
    CATALOGUE,
    LABEL_NAMES,
    FootSpec,
    GeneratedVessel,
    HandleSpec,
    VesselSpec,
    boundary_loops,
    build_vessel,
    catalogue_names,
    write_vessel,
)

__all__ = [
    "CATALOGUE",
    "LABEL_NAMES",
    "FootSpec",
    "GeneratedVessel",
    "HandleSpec",
    "VesselSpec",
    "boundary_loops",
    "build_vessel",
    "catalogue_names",
    "scan_noise",
    "write_vessel",
]
