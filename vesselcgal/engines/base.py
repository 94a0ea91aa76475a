"""What an engine is: the interface the orchestration (pipeline, sensitivity, batch) relies on."""

from __future__ import annotations

from typing import Callable, Protocol

import trimesh

from ..grid import Grid


class Build(Protocol):
    """The vessel for one wall offset k: its volume now, its mesh when asked.

    A build may also have ``release()``, which drops what only its mesh needs;
    :func:`vesselcgal.solver.solve_for_target` calls it on the builds it will
    not output (``mesh()`` must still work after it, at a cost).
    """

    #: Material volume V(k), mm³.
    volume_mm3: float
    #: Parts the connection dropped (slivers, voids) and their volume, mm³.
    dropped_components: int
    dropped_volume_mm3: float

    @property
    def manifold(self):
        """The vessel as a ``manifold3d.Manifold``."""

    def mesh(self, keep: bool = True) -> trimesh.Trimesh:
        """The vessel as a closed mesh (may be computed on the first call).

        ``keep=False``: the build hands its mesh over without a copy and forgets it.
        """


class Engine(Protocol):
    """A reconstruction engine with its k-independent work done.

    Attributes
    ----------
    name : str
    cap_method : {"fan", "cgal"}
        How the engine wants holes closed; the orchestration builds the
        :class:`vesselcgal.inputs.CappedSurfaces` with it, once.
    grid : Grid
    k_max : float
        Largest meaningful wall offset (mm): the deepest point of B_inner.
    surrogate : callable or None
        k -> a cheap estimate of V(k) in mm³, or None. With one, the solver
        root-finds on it and needs only 2–5 full builds
        (:func:`vesselcgal.solver.solve_with_surrogate`); without, it runs
        regula falsi on full builds (:func:`vesselcgal.solver.solve_wall_offset`).
    timings : dict of str to float
        Seconds spent per stage so far.
    """

    name: str
    cap_method: str
    grid: Grid
    k_max: float
    surrogate: Callable[[float], float] | None
    timings: dict[str, float]

    def build(self, k: float) -> Build:
        """The full vessel for wall offset k (mm)."""

    def connect_method(self) -> str:
        """How the output mesh was joined: "cgal-corefinement" or "manifold3d-boolean"."""

    def counters(self) -> dict[str, int]:
        """Engine-specific counts for the report (empty when there are none)."""
