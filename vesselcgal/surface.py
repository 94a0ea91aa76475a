"""A triangle surface with its CGAL queries (AABB distance tree, inside test), built once.

The primitive below every stage that measures against a mesh: the stages and the
CGAL engine hold :class:`Surface` objects and never touch ``vesselcgal._native``'s
trees directly. Thread counts come from :func:`default_threads` (results do not
depend on them).
"""

from __future__ import annotations

import atexit
import concurrent.futures
import os
import threading
from concurrent.futures import Future, ThreadPoolExecutor

import numpy as np
import trimesh

from ._native_loader import default_threads, load_native

__all__ = ["Surface", "build_concurrently", "default_threads", "exact_distance", "in_background", "mesh_arrays",
           "wait_for_background"]


def mesh_arrays(mesh: trimesh.Trimesh) -> tuple[np.ndarray, np.ndarray]:
    """``(vertices (V, 3) float64, faces (F, 3) int64)``, C-contiguous, as the native core takes them."""
    return np.ascontiguousarray(mesh.vertices, dtype=np.float64), np.ascontiguousarray(mesh.faces, dtype=np.int64)


class Surface:
    """A mesh with its CGAL distance tree, and its inside test when it is closed.

    Each is built on first use, once: a hull asked only whether points are inside
    never pays for a distance tree (a second AABB tree plus its search tree).

    Parameters
    ----------
    mesh : trimesh.Trimesh
    closed : bool
        Whether the mesh bounds a solid: then :meth:`inside` and
        :meth:`signed_distances` are available.
    """

    def __init__(self, mesh: trimesh.Trimesh, closed: bool):
        self.mesh = mesh
        self.closed = bool(closed)
        self._tree = None
        self._side = None

    @property
    def tree(self):
        """The native ``DistanceTree`` (AABB tree of the faces), built on first use."""
        if self._tree is None:
            self._tree = load_native().DistanceTree(*mesh_arrays(self.mesh))
        return self._tree

    @property
    def side(self):
        """The native ``InsideTest`` (``Side_of_triangle_mesh``), built on first use; None if not closed."""
        if self._side is None and self.closed:
            self._side = load_native().InsideTest(*mesh_arrays(self.mesh))
        return self._side

    def distances(self, points: np.ndarray) -> np.ndarray:
        """Exact unsigned distance (n,) of each point (n, 3) to the surface."""
        return self.tree.distances(np.ascontiguousarray(points, dtype=np.float64), default_threads())

    def first_hits(self, origins: np.ndarray, directions: np.ndarray, max_t: float) -> np.ndarray:
        """Distance (n,) along each ray (origins, unit directions: (n, 3)) to its first hit, at most ``max_t``."""
        return self.tree.first_hits(np.ascontiguousarray(origins, dtype=np.float64),
                                    np.ascontiguousarray(directions, dtype=np.float64), float(max_t), default_threads())

    def inside(self, points: np.ndarray) -> np.ndarray:
        """Boolean (n,): each point inside or on the closed surface (``Side_of_triangle_mesh``)."""
        return self.side.inside(np.ascontiguousarray(points, dtype=np.float64), default_threads())

    def signed_distances(self, points: np.ndarray) -> np.ndarray:
        """Signed distance (n,) to the closed solid, negative inside."""
        d = self.distances(points)
        return np.where(self.inside(points), -d, d)


def build_concurrently(parts) -> None:
    """Build the trees of several surfaces at once, on the native core's threads.

    ``parts``: ``(surface, "tree" | "side")`` pairs, each distinct (a closed surface's
    ``"side"`` is its inside test). CGAL builds each one sequentially, with the GIL
    released, so independent builds share the cores; the trees are the same. Meant for
    trees kept for the whole run: what a worker thread allocates stays in its malloc
    arena once freed, out of the main thread's reach (a short-lived tree built here
    raised the peak memory of a 475k-face run by ~180 MB).
    """

    parts = [(s, what) for s, what in parts if getattr(s, "_" + what) is None and (what == "tree" or s.closed)]
    workers = min(len(parts), default_threads() or os.cpu_count() or 1)
    if workers <= 1:
        for s, what in parts:
            getattr(s, what)
        return
    # Largest first, so that the last one to start is a small one.
    parts.sort(key=lambda p: -len(p[0].mesh.faces))
    with ThreadPoolExecutor(max_workers=workers) as pool:
        for future in [pool.submit(getattr, s, what) for s, what in parts]:
            future.result()


def in_background(native_call, *args):
    """``native_call(*args)`` started on a thread of its own; returns its ``concurrent.futures.Future``.

    For a native function that releases the GIL (the exact tests and queries of
    ``vesselcgal._native``): it runs while the main thread goes on with work that
    does not need its result (reading and cleaning the other inputs). The result
    does not depend on the overlap.
    """

    future: Future = Future()

    def run():
        try:
            future.set_result(native_call(*args))
        except BaseException as exc:  # handed to whoever asks for the result
            future.set_exception(exc)
        finally:
            with _RUNNING_LOCK:
                _RUNNING.discard(future)

    with _RUNNING_LOCK:
        if not _RUNNING and not _AT_EXIT_REGISTERED:
            atexit.register(wait_for_background)
            _AT_EXIT_REGISTERED.append(True)
        _RUNNING.add(future)
    # A daemon thread, not an executor's: an interrupted process (a batch worker on SIGINT)
    # is not held by it. Still, a native call must never outlive the interpreter: a thread
    # that comes back from C++ into a finalising interpreter is unwound from under its
    # std::threads (std::terminate, "terminate called without an active exception"), so
    # the process waits for it at exit (wait_for_background) and error paths wait for it.
    threading.Thread(target=run, name="vesselcgal-background", daemon=True).start()
    return future


_RUNNING: set = set()
_RUNNING_LOCK = threading.Lock()
_AT_EXIT_REGISTERED: list = []


def wait_for_background(*futures) -> None:
    """Wait until the given :func:`in_background` calls (default: all still running) have ended.

    Their results and exceptions are left in their futures. Called on error paths,
    so that no native work goes on after the error is raised, and at exit.
    """

    if not futures:
        with _RUNNING_LOCK:
            futures = tuple(_RUNNING)
    pending = [f for f in futures if f is not None]
    if pending:
        concurrent.futures.wait(pending)


def exact_distance(vertices: np.ndarray, faces: np.ndarray, points: np.ndarray, *, threads: int | None = None) -> np.ndarray:
    """Exact distance (n,) from points (n, 3) to a triangle surface (CGAL AABB tree).

    ``threads`` defaults to :func:`vesselcgal.surface.default_threads`.
    """
    threads = default_threads() if threads is None else threads
    d, _ = load_native().unsigned_distance(
        np.ascontiguousarray(vertices, dtype=np.float64),
        np.ascontiguousarray(faces, dtype=np.int64),
        np.ascontiguousarray(points, dtype=np.float64),
        threads,
        False,
    )
    return d
