"""Synthetic ground-truth vessels for tests and benchmarks (see :mod:`.vessels`)."""

from .noise import scan_noise, scan_spikes, scan_waviness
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
    "scan_spikes",
    "scan_waviness",
    "write_vessel",
]
