"""Noise-free reconstructions of the generated vessels at r = 150, each made once per test session.

The behaviour freeze (``test_output_hashes``) and the noise tests (``test_noise``) compare against
the same runs; the results are only read.
"""

from __future__ import annotations

from functools import lru_cache

RESOLUTION = 150


@lru_cache(maxsize=None)
def catalogue_run(name: str, engine: str = "cgal"):
    """``vesselcgal.reconstruct`` of the generated vessel ``name`` (S, I, E) to its material volume at r = 150."""
    import vesselcgal
    from vesselcgal.data import build_vessel

    v = build_vessel(name)
    return vesselcgal.reconstruct(v.shell, v.inner, v.exterior, target_volume_cm3=v.info["material_volume_cm3"],
                                  resolution=RESOLUTION, engine=engine)
