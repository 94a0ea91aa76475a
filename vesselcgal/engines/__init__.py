"""Reconstruction engines: ``voxel`` (paper-faithful reference) and ``cgal`` (default).

Each engine is a short composition of the stages in :mod:`vesselcgal.stages`
behind the :class:`~vesselcgal.engines.base.Engine` interface.
"""

from __future__ import annotations

from typing import Literal

from ..errors import BadInputError
from ..grid import Grid
from ..inputs import capped_surfaces
from ..options import ENGINES
from . import cgal, voxel
from .base import Build, Engine

EngineName = Literal["voxel", "cgal"]
#: How each engine closes holes (see vesselcgal.topology.capped).
CAP_METHODS = {"voxel": "fan", "cgal": "cgal"}

__all__ = ["Build", "Engine", "EngineName", "ENGINES", "CAP_METHODS", "make_engine"]


def make_engine(name: str, inputs, resolution: int, hull=None, grid: Grid | None = None, thickness=None) -> Engine:
    """The engine ``name`` with its k-independent work done.

    Parameters
    ----------
    name : {"voxel", "cgal"}
    inputs : VesselInputs
    resolution : int
        The paper's r.
    hull : CappedSurfaces, optional
        Built with ``CAP_METHODS[name]``; built here when not given.
    grid : Grid, optional
        The run's grid (:attr:`vesselcgal.pipeline.CheckedInputs.grid`), made for ``resolution``
        on S's bounds; made here when not given.
    thickness : ThicknessModel, optional
        A wall-thickness model (:mod:`vesselcgal.stages.thickness`); None: the paper's one k.
    """
    if hull is None:
        hull = capped_surfaces(inputs, CAP_METHODS[name])
    elif hull.cap_method != CAP_METHODS[name]:
        raise BadInputError(f"the {name} engine needs surfaces capped by {CAP_METHODS[name]!r}, got "
                            f"{hull.cap_method!r}: build them with capped_surfaces(inputs, {CAP_METHODS[name]!r})")
    if name == "voxel":
        return voxel.VoxelEngine(inputs, resolution, hull, grid, thickness)
    return cgal.CgalEngine(inputs, resolution, hull, grid, thickness)
