"""What is computed once per state of a mesh, kept on the mesh: the only code that touches trimesh's cache.

Why the mesh's own cache and not an object the stages pass along: the same mesh
is read by stages that know nothing of each other (cleaning, checks, capping,
the capacity, the writer), and trimesh empties its cache whenever the mesh's
vertices or faces change, so a value kept there can never be read for a state
of the mesh it was not computed for. ``tests/test_memo.py`` pins that behaviour
of trimesh. Keys of this package are prefixed ``vesselcgal_``; trimesh's own
properties (``face_adjacency``) are read and primed through
:func:`trimesh_cached` and :func:`prime_trimesh`.
"""

from __future__ import annotations

from typing import Any, Callable

import trimesh

__all__ = ["cached_on", "cached_value", "forget", "keep_on", "prime_trimesh", "trimesh_cached"]

_PREFIX = "vesselcgal_"


def cached_on(mesh: trimesh.Trimesh, name: str, compute: Callable[[], Any]) -> Any:
    """``compute()``, once per state of ``mesh``.

    ``compute`` must depend on the mesh only; the steps that read the same mesh
    share one computation.
    """
    key = _PREFIX + name
    value = mesh._cache[key]
    if value is None:
        value = compute()
        mesh._cache[key] = value
    return value


def keep_on(mesh: trimesh.Trimesh, name: str, value: Any) -> Any:
    """Keep ``value`` for ``mesh`` under ``name`` in its current state (replacing what :func:`cached_on` kept)."""
    mesh._cache[_PREFIX + name] = value
    return value


def cached_value(mesh: trimesh.Trimesh, name: str) -> Any:
    """What :func:`cached_on` / :func:`keep_on` keep for ``mesh`` under ``name`` in its current state, or None."""
    return mesh._cache[_PREFIX + name]


def trimesh_cached(mesh: trimesh.Trimesh, name: str) -> Any:
    """Trimesh's own cached property ``name`` (e.g. ``vertex_normals``) if it was computed for this state, else None."""
    mesh._cache.verify()  # drops what trimesh kept for an earlier state of the mesh
    return mesh._cache.cache.get(name)


def prime_trimesh(mesh: trimesh.Trimesh, **values: Any) -> None:
    """Give trimesh's cached properties (e.g. ``face_adjacency=...``) values computed here, for this state."""
    mesh._cache.verify()
    for name, value in values.items():
        mesh._cache[name] = value


def forget(mesh: trimesh.Trimesh) -> None:
    """Drop everything kept for ``mesh`` (its topology, its Manifold...), e.g. once the checks are done with it."""
    mesh._cache.clear()
