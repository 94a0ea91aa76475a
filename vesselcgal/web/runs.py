"""The web app's runs: each in a folder of its own, one at a time, each in a child process.

A run is what ``vesselcgal reconstruct`` (or ``vesselcgal batch``) does, made by the same code
from the same options: its inputs in ``<run>/inputs/``, its outputs in ``<run>/outputs/`` and its
state in ``<run>/run.json`` (rewritten at every change, so a server started again on the same
``--workdir`` shows the runs it finished before). The child process is the wall that keeps the
server up whatever a run does (a bad mesh, an exhausted memory, a crash in native code), and the
one queue is what keeps two runs from sharing the machine's cores and memory.
"""

from __future__ import annotations

import json
import multiprocessing
import os
import queue
import re
import secrets
import sys
import tempfile
import threading
import time
import traceback
import zipfile
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from ..cli import build_parser
from ..commands.common import EXIT_OK
from ..commands.reconstruct import reconstruct_to_files
from ..errors import BadInputError, VesselError
from ..io import load_mesh, write_mesh
from ..memory import keep_freed_memory

#: States a run passes through.
STATUSES = ("queued", "running", "done", "failed")

#: The coloured result the page shows in 3D (faces coloured by origin, as the paper's figures).
VIEW_FILE = "view.glb"
#: Formats the result mesh is offered in besides PLY.
EXTRA_FORMATS = ("stl", "3mf", "glb")
REPORT_FILE = "report.json"
MESH_FILE = "vessel.ply"


@dataclass
class Run:
    """One job of the web app and what is known of it so far (what ``GET /api/runs/{id}`` answers)."""

    id: str
    kind: str  # "reconstruct" or "batch"
    status: str = "queued"
    created: float = field(default_factory=time.time)
    iterations: list[dict] = field(default_factory=list)
    error: str | None = None
    warning: str | None = None
    exit_status: int | None = None
    seconds: float | None = None
    label: str = ""
    argv: list[str] = field(default_factory=list)

    def public(self) -> dict:
        """The run as the API shows it (no server paths)."""
        return {k: v for k, v in asdict(self).items() if k != "argv"}


def scrub_paths(text: str, workdir: str | Path) -> str:
    """``text`` without the server's folders: ``<workdir>/<run>/outputs/x.png`` → ``x.png`` (what a client
    sees of a path: the name it downloads the file by)."""
    return re.sub(re.escape(str(workdir)) + r"/[0-9a-f]+/(?:inputs/|outputs/)?", "", text)


def new_run_id() -> str:
    """A run's name: random, so that one run's address does not lead to another's."""
    return secrets.token_hex(6)


def _child(kind: str, argv: list[str], run_dir: str, conn) -> None:
    """A run in its own process: the command line's code with its checks; progress and the end go to ``conn``."""
    outputs = Path(run_dir) / "outputs"
    log = open(Path(run_dir) / "log.txt", "w", encoding="utf-8")
    sys.stdout = sys.stderr = log  # what the command prints goes to the run's log, not the server's terminal
    try:
        args = build_parser().parse_args(argv)
        if kind == "reconstruct":
            keep_freed_memory()
            def sent(it) -> None:
                conn.send(("iteration", it.to_dict()))

            status = reconstruct_to_files(args, Path(args.out), Path(args.report), False, on_iteration=sent)
            _extra_formats(outputs)
            report = outputs / REPORT_FILE  # its paths as the names the files are downloaded by
            report.write_text(scrub_paths(report.read_text(encoding="utf-8"), Path(run_dir).parent), encoding="utf-8")
        else:
            status = args.run(args)
        conn.send(("end", int(status), None if status == EXIT_OK else _last_warning(run_dir)))
    except BadInputError as exc:
        conn.send(("end", 2, str(exc)))
    except VesselError as exc:
        conn.send(("end", 3, str(exc)))
    except SystemExit as exc:  # argparse: the options the server made are the command line's
        conn.send(("end", 2, f"bad options ({exc})"))
    except BaseException as exc:  # noqa: BLE001 - a bug: said in one line, as the command line says it
        traceback.print_exc()
        conn.send(("end", 1, f"internal error ({type(exc).__name__}: {exc}); this is a bug, please report it"))
    finally:
        log.flush()
        conn.close()


def _last_warning(run_dir: str) -> str | None:
    """The command line's WARNING line (why a finished run is not ok), from the run's log."""
    lines = (Path(run_dir) / "log.txt").read_text(encoding="utf-8", errors="replace").splitlines()
    found = [ln[len("WARNING: "):] for ln in lines if ln.startswith("WARNING: ")]
    return found[-1] if found else None


def _extra_formats(outputs: Path) -> None:
    """The result mesh also as STL, 3MF and GLB (for slicers and viewers), written from the PLY."""
    ply = outputs / MESH_FILE
    if not ply.exists():
        return
    mesh = load_mesh(ply, what="result")
    for ext in EXTRA_FORMATS:
        write_mesh(mesh, outputs / f"vessel.{ext}", overwrite=True, units="mm")


def _stop(proc, *, grace_s: float) -> None:
    """Wait ``grace_s`` for a run's process to end, then SIGTERM it (a batch shuts its Dask workers down on
    it), then SIGKILL."""
    proc.join(grace_s)
    if proc.is_alive():
        proc.terminate()
        proc.join(10)
    if proc.is_alive():
        proc.kill()
        proc.join(5)


class RunQueue:
    """The runs of one server: kept in ``workdir``, computed one after the other by one worker thread.

    Parameters
    ----------
    workdir : Path
        Where each run's folder is made (runs found there are loaded: a server restarted on the
        same folder keeps what it finished).
    """

    def __init__(self, workdir: Path) -> None:
        self.workdir = Path(workdir).resolve()
        self.workdir.mkdir(parents=True, exist_ok=True)
        self._runs: dict[str, Run] = {}
        self._lock = threading.Lock()
        self._queue: queue.Queue[str | None] = queue.Queue()
        self._current: Any = None
        self._closing = False
        self._load_existing()
        self._worker = threading.Thread(target=self._work, name="vesselcgal-runs", daemon=True)
        self._worker.start()

    # ------------------------------------------------------------------ state
    def run_dir(self, run_id: str) -> Path:
        return self.workdir / run_id

    def _load_existing(self) -> None:
        for state in sorted(self.workdir.glob("*/run.json")):
            try:
                run = Run(**json.loads(state.read_text(encoding="utf-8")))
            except (ValueError, TypeError):
                continue
            if run.status in ("queued", "running"):  # the server stopped under it
                run.status, run.error = "failed", "the server stopped before this run finished"
            self._runs[run.id] = run

    def _save(self, run: Run) -> None:
        path = self.run_dir(run.id) / "run.json"
        tmp = path.with_suffix(".tmp")
        tmp.write_text(json.dumps(asdict(run), indent=1), encoding="utf-8")
        os.replace(tmp, path)

    def get(self, run_id: str) -> Run | None:
        with self._lock:
            return self._runs.get(run_id)

    def all(self) -> list[Run]:
        with self._lock:
            return sorted(self._runs.values(), key=lambda r: r.created, reverse=True)

    def _update(self, run: Run, **changes: Any) -> None:
        with self._lock:
            for k, v in changes.items():
                setattr(run, k, v)
            self._save(run)

    # ------------------------------------------------------------------ submit / work
    def prepare(self, kind: str, label: str = "") -> Run:
        """A new run's folder (``inputs/`` and ``outputs/``), not yet queued."""
        run = Run(id=new_run_id(), kind=kind, label=label)
        (self.run_dir(run.id) / "inputs").mkdir(parents=True)
        (self.run_dir(run.id) / "outputs").mkdir()
        return run

    def submit(self, run: Run, argv: list[str]) -> Run:
        """Queue ``run`` to execute the command line ``argv`` (its paths inside the run's folder)."""
        run.argv = list(argv)
        with self._lock:
            self._runs[run.id] = run
            self._save(run)
        self._queue.put(run.id)
        return run

    def _work(self) -> None:
        ctx = multiprocessing.get_context("spawn")  # a fresh interpreter: no server threads or sockets inherited
        while True:
            run_id = self._queue.get()
            if run_id is None or self._closing:
                return
            run = self.get(run_id)
            if run is None:
                continue
            t0 = time.perf_counter()
            try:
                self._update(run, status="running")
                self._execute(ctx, run)
            except Exception as exc:  # noqa: BLE001 - the queue goes on whatever one run does
                try:
                    self._update(run, status="failed", error=f"the run could not be completed: {exc}")
                except Exception:  # noqa: BLE001 - its folder is gone: the run is gone with it
                    pass
            run.seconds = time.perf_counter() - t0
            try:
                self._update(run)
            except Exception:  # noqa: BLE001
                pass

    def _execute(self, ctx, run: Run) -> None:
        parent, child = ctx.Pipe(duplex=False)
        # Not a daemon: a batch's child starts Dask's worker processes (a daemon may have no children).
        proc = ctx.Process(target=_child, args=(run.kind, run.argv, str(self.run_dir(run.id)), child), daemon=False)
        with self._lock:
            if self._closing:
                return
            proc.start()
            self._current = proc
        child.close()
        end = None
        try:
            while True:
                try:
                    msg = parent.recv()
                except (EOFError, OSError):
                    break
                if msg[0] == "iteration":
                    self._update(run, iterations=run.iterations + [msg[1]])
                elif msg[0] == "end":
                    end = msg
        finally:
            _stop(proc, grace_s=30 if end is not None else 0)  # never two runs at once, never a run left over
            self._current = None
            parent.close()
        if end is None:
            self._update(run, status="failed", exit_status=proc.exitcode,
                         error=f"the run's process ended without a result (exit code {proc.exitcode}: killed, "
                               "out of memory, or a crash); the server goes on")
            return
        _, status, message = end
        if message:  # the command line's message, without the server's folders
            message = scrub_paths(message, self.workdir)
        finished = status in (0, 3) and (run.kind == "batch" or
                                         (self.run_dir(run.id) / "outputs" / REPORT_FILE).exists())
        if finished:  # 3: written, but not converged or not valid; the warning says which check failed
            self._update(run, status="done", exit_status=status, warning=message if status == 3 else None)
        else:
            self._update(run, status="failed", exit_status=status, error=message or f"exit status {status}")

    def close(self) -> None:
        """Stop: no run starts any more, the running one's process is ended (a restart finds its run failed)."""
        with self._lock:
            self._closing = True
            proc = self._current
        while True:  # queued runs stay queued in their run.json (a restart says they did not finish)
            try:
                self._queue.get_nowait()
            except queue.Empty:
                break
        self._queue.put(None)
        if proc is not None:
            _stop(proc, grace_s=0)
        self._worker.join(timeout=15)

    # ------------------------------------------------------------------ files
    def files(self, run_id: str) -> list[str]:
        """The names of a run's output files (paths inside ``outputs/``, ``/`` between folders: a batch's
        vessels have a folder each); what ``/files/{name}`` serves."""
        out = self.run_dir(run_id) / "outputs"
        if not out.is_dir():
            return []
        names = (p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file())
        return sorted(n for n in names if not any(part.startswith(".") or part.endswith(".tmp")
                                                  for part in n.split("/")))

    def file_path(self, run_id: str, name: str) -> Path | None:
        """A run's output by name, only if it is one of :meth:`files` (a name is never a path)."""
        if name not in self.files(run_id):
            return None
        return self.run_dir(run_id) / "outputs" / name

    def bundle(self, run_id: str) -> Path:
        """Every output of a run as one zip (made again at each call: a batch's grows as it runs)."""
        path = self.run_dir(run_id) / "bundle.zip"
        fd, tmp = tempfile.mkstemp(dir=self.run_dir(run_id), suffix=".ziptmp")
        os.close(fd)
        with zipfile.ZipFile(tmp, "w", compression=zipfile.ZIP_DEFLATED) as z:
            for name in self.files(run_id):
                z.write(self.run_dir(run_id) / "outputs" / name, arcname=f"{run_id}/{name}")
        os.replace(tmp, path)
        return path
