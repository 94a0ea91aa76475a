"""The local web app (``vesselcgal serve``): a page to drop a scan into and get its capacity, and its JSON API.

Routes (OpenAPI at ``/docs``):

- ``GET /``, ``GET /runs/{id}``: the page (one HTML file; its scripts, styles and three.js are in
  the package, served from ``/static``: nothing is fetched from the internet);
- ``POST /api/preview``: one uploaded mesh as coloured GLB for the page's 3D view;
- ``POST /api/runs``: a reconstruction (files ``shell``, ``inner``, ``exterior`` or ``scan``; the
  options by their Python names, e.g. ``weight_g``, ``density_g_cm3``, ``resolution``) → ``{"id"}``;
- ``POST /api/batches``: a collection (a manifest and its files, or a manifest's path on this
  machine) → ``{"id"}``;
- ``GET /api/runs``, ``GET /api/runs/{id}`` (status, iterations so far, the report once done, the
  error if failed; a batch's vessels), ``GET /api/runs/{id}/files``, ``GET
  /api/runs/{id}/files/{name}``, ``GET /api/runs/{id}/bundle.zip``.

Bad input is a 4xx answer ``{"error": "..."}`` with the command line's message. Uploads are limited
in size (``max_upload_mb``) and must be meshes by their content; their names are never used as paths.
"""

from __future__ import annotations

import contextlib
import csv
import io as _stdio
import json
import multiprocessing
import shutil
import tempfile
import threading
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures import TimeoutError as FutureTimeout
from concurrent.futures.process import BrokenProcessPool
from dataclasses import fields
from pathlib import Path
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.openapi.docs import get_swagger_ui_html
from fastapi.responses import FileResponse, HTMLResponse, JSONResponse, Response
from fastapi.staticfiles import StaticFiles
from starlette.concurrency import run_in_threadpool
from starlette.datastructures import UploadFile
from starlette.exceptions import HTTPException as StarletteHTTPException

from .._version import __version__
from ..batch import load_manifest
from ..errors import BadInputError
from ..options import ReconstructOptions, option_fields
from . import preview
from .runs import MESH_FILE, REPORT_FILE, VIEW_FILE, RunQueue, scrub_paths
from .uploads import checked_upload

STATIC = Path(__file__).parent / "static"

#: Default upload limit per request, MB.
DEFAULT_MAX_UPLOAD_MB = 200
#: Input roles of a reconstruction's files.
INPUT_ROLES = ("shell", "inner", "exterior", "scan")
#: Options a run takes from the form: every field of ReconstructOptions that has a command-line flag.
RUN_OPTIONS = option_fields("cli")
#: Longest a reader may take over one upload before the checker is restarted and the upload refused, s.
CHECK_TIMEOUT_S = 600
#: Host names of a loopback server (a request naming another host is refused: DNS rebinding).
LOOPBACK_HOSTS = ("127.0.0.1", "localhost", "::1")
#: Option fields that are numbers (the others are text, e.g. wall_thickness "40:4.5").
NUMBER_FIELDS = tuple(f.name for f in fields(ReconstructOptions)
                      if any(t in str(f.type) for t in ("float", "int")) and f.name != "wall_thickness")


class Checker:
    """A process of its own that reads uploads (a reader's crash takes it down, not the server); made again
    after a crash."""

    def __init__(self) -> None:
        self._ctx = multiprocessing.get_context("spawn")
        self._lock = threading.Lock()
        self._pool = ProcessPoolExecutor(max_workers=1, mp_context=self._ctx)

    def call(self, fn, role: str, *args: Any) -> Any:
        """``fn(*args)`` in the checker process; a crash or a hang is a :class:`BadInputError` naming ``role``."""
        for attempt in (0, 1):
            with self._lock:
                pool = self._pool
            try:
                return pool.submit(fn, *args).result(timeout=CHECK_TIMEOUT_S)
            except (BrokenProcessPool, FutureTimeout) as exc:
                self._replace(pool)
                if isinstance(exc, FutureTimeout):
                    raise BadInputError(f"{role}: reading the file took longer than {CHECK_TIMEOUT_S} s") from None
                if attempt:
                    raise BadInputError(f"{role}: reading the file crashed the reader (a corrupt or unsupported "
                                        "mesh)") from None
        raise AssertionError("unreachable")

    def _replace(self, pool: ProcessPoolExecutor) -> None:
        with self._lock:
            if self._pool is pool:
                for proc in list(getattr(pool, "_processes", {}).values()):  # a hung reader: end it
                    proc.kill()
                pool.shutdown(wait=False, cancel_futures=True)
                self._pool = ProcessPoolExecutor(max_workers=1, mp_context=self._ctx)

    def close(self) -> None:
        self._pool.shutdown(wait=False, cancel_futures=True)


class UploadLimit:
    """ASGI middleware around the app: a request body over ``max_bytes`` is answered 413 before it is read
    whole; on loopback only this computer's names are served (a page elsewhere whose name resolves to
    127.0.0.1 is refused: DNS rebinding); a form posted by another site's page is refused (CSRF).

    Pure ASGI (not Starlette's BaseHTTPMiddleware, which would wrap the size error of a chunked body in a
    task group's exception group, past the app's handler for it)."""

    class _TooLarge(Exception):
        pass

    def __init__(self, app, max_bytes: int, *, loopback: bool = True) -> None:
        self.app, self.max_bytes, self.loopback = app, max_bytes, loopback

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        headers = dict(scope.get("headers") or [])
        refused = self._refused(scope["method"], headers.get(b"host", b"").decode("latin-1"),
                                headers.get(b"origin", b"").decode("latin-1"))
        if refused:
            return await self._answer(send, 403, refused)
        length = headers.get(b"content-length")
        if length is not None and length.isdigit() and int(length) > self.max_bytes:
            return await self._refuse(send)
        seen = 0
        started = False

        async def limited_receive():
            nonlocal seen
            message = await receive()
            if message["type"] == "http.request":
                seen += len(message.get("body", b""))
                if seen > self.max_bytes:
                    raise UploadLimit._TooLarge()
            return message

        async def tracking_send(message):
            nonlocal started
            if message["type"] == "http.response.start":
                started = True
            await send(message)

        try:
            await self.app(scope, limited_receive, tracking_send)
        except UploadLimit._TooLarge:
            if not started:
                await self._refuse(send)

    @staticmethod
    def message(max_bytes: int) -> str:
        return f"the upload is larger than the server's limit of {max_bytes / 1e6:g} MB (vesselcgal serve --max-upload-mb)"

    def _refused(self, method: str, host: str, origin: str) -> str | None:
        name = host.rsplit(":", 1)[0].strip("[]") if not host.startswith("[") else host[1:].split("]")[0]
        if self.loopback and name not in LOOPBACK_HOSTS:
            return f"this server answers to this computer's own names only, not {name or 'no host'!r}"
        if method not in ("GET", "HEAD") and origin not in ("", "null") and origin.split("://", 1)[-1] != host:
            return "a page of another site may not start runs here"
        return None

    async def _refuse(self, send) -> None:
        await self._answer(send, 413, self.message(self.max_bytes))

    async def _answer(self, send, status: int, message: str) -> None:
        body = json.dumps({"error": message}).encode()
        await send({"type": "http.response.start", "status": status,
                    "headers": [(b"content-type", b"application/json"), (b"content-length", str(len(body)).encode())]})
        await send({"type": "http.response.body", "body": body})


async def _client_named(checker: Checker, fn, path: Path, upload: Any, role: str, *args: Any) -> Any:
    """``fn(path, role, *args)`` in the checker, off the event loop (the server answers meanwhile); its
    message names the client's file, not the server's path."""
    name = Path(getattr(upload, "filename", "") or path.name).name
    try:
        return await run_in_threadpool(checker.call, fn, role, str(path), role, *args)
    except BadInputError as exc:
        raise BadInputError(str(exc).replace(f" ({path})", f" ({name})").replace(str(path), name)) from None


def _error(status: int, message: str) -> JSONResponse:
    return JSONResponse({"error": message}, status_code=status)


def form_options(form: dict[str, str]) -> ReconstructOptions:
    """The run's options from form fields named as :class:`ReconstructOptions`' fields (``weight_g``...).

    Empty fields take the defaults (those of the command line); an unknown
    field or a bad value is a :class:`BadInputError` naming it, as the command line's.
    """
    known = {f.name: f for f in fields(ReconstructOptions)}
    values: dict[str, Any] = {}
    for name, text in form.items():
        if name not in known:
            raise BadInputError(f"unknown field {name!r}; the options are: {', '.join(RUN_OPTIONS)}")
        text = text.strip()
        if not text:
            continue
        default = known[name].default
        if isinstance(default, bool):
            if text.lower() not in ("true", "false", "1", "0", "on", "off", "yes", "no"):
                raise BadInputError(f"{name} must be true or false, got {text!r}")
            values[name] = text.lower() in ("true", "1", "on", "yes")
            continue
        values[name] = _number_or_text(text) if name in NUMBER_FIELDS else text
    return ReconstructOptions(**values)


def _number_or_text(text: str) -> Any:
    """A number field's value: an int or a float, or the text itself (the options' check names it)."""
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def options_argv(options: ReconstructOptions) -> list[str]:
    """The command-line flags that give ``options`` (every field with a flag, that differs from its default)."""
    argv: list[str] = []
    defaults = ReconstructOptions.defaults()
    for name, flag in RUN_OPTIONS.items():
        value = getattr(options, name)
        if value is None or value == defaults.get(name):
            continue
        if isinstance(value, bool):
            argv.append(flag)  # a flag that turns its default over
        elif name == "wall_thickness":
            argv += [flag, ",".join(f"{z:g}:{t:g}" for z, t in value)]
        else:
            argv.append(f"{flag}={value}")
    return argv


def create_app(workdir: str | Path | None = None, *, max_upload_mb: float = DEFAULT_MAX_UPLOAD_MB,
               host: str = "127.0.0.1") -> Any:
    """The web app as an ASGI application (what ``vesselcgal serve`` runs with uvicorn).

    Parameters
    ----------
    workdir : path, optional
        Where runs are kept (a run's folder, its inputs and outputs); runs found there are shown.
        Default: a new temporary folder.
    max_upload_mb : float
        Largest request body, MB (an upload over it is refused with 413).
    host : str
        The address the server listens on; the page says when it is not loopback.
    """
    workdir = Path(workdir) if workdir is not None else Path(tempfile.mkdtemp(prefix="vesselcgal-serve-"))
    max_bytes = int(max_upload_mb * 1e6)
    runs = RunQueue(workdir)
    checker = Checker()
    loopback = host in LOOPBACK_HOSTS
    @contextlib.asynccontextmanager
    async def lifespan(_app):
        yield
        runs.close()
        checker.close()

    # /docs is served below with Swagger UI from the package (FastAPI's own page loads it from a CDN).
    app = FastAPI(title="vesselcgal", version=__version__, lifespan=lifespan, docs_url=None, redoc_url=None,
                  description="Reconstruct the inner surface of 3D-scanned vessels to a target material volume, "
                              "and measure their capacity.")
    app.state.runs, app.state.checker, app.state.workdir = runs, checker, workdir

    @app.exception_handler(BadInputError)
    async def _bad_input(_: Request, exc: BadInputError) -> JSONResponse:
        return _error(400, scrub_paths(str(exc), workdir))

    @app.exception_handler(UploadLimit._TooLarge)
    async def _too_large(_: Request, exc: Exception) -> JSONResponse:  # a chunked body over the limit
        return _error(413, UploadLimit.message(max_bytes))

    @app.exception_handler(StarletteHTTPException)
    async def _http(_: Request, exc: StarletteHTTPException) -> JSONResponse:  # the framework's 404, 405, bad forms
        return _error(exc.status_code, str(exc.detail))

    @app.exception_handler(Exception)
    async def _internal(_: Request, exc: Exception) -> JSONResponse:  # a bug: one line, as the command line says it
        return _error(500, f"internal error ({type(exc).__name__}); this is a bug, please report it")

    app.mount("/static", StaticFiles(directory=STATIC), name="static")

    @app.get("/docs", include_in_schema=False)
    def api_docs() -> HTMLResponse:
        return get_swagger_ui_html(openapi_url="/openapi.json", title="vesselcgal API",
                                   swagger_js_url="/static/swagger/swagger-ui-bundle.js",
                                   swagger_css_url="/static/swagger/swagger-ui.css", swagger_favicon_url="")

    def page() -> HTMLResponse:
        return HTMLResponse((STATIC / "index.html").read_text(encoding="utf-8"))

    @app.get("/", include_in_schema=False)
    def index() -> HTMLResponse:
        return page()

    @app.get("/runs/{run_id}", include_in_schema=False)
    def run_page(run_id: str) -> HTMLResponse:
        return page()

    @app.get("/api/info")
    def info() -> dict:
        """The server: its version, whether it is reachable from the network, its upload limit, the options."""
        return {"version": __version__, "host": host, "network": not loopback, "max_upload_mb": max_upload_mb,
                "options": {k: v for k, v in ReconstructOptions.defaults().items() if k in RUN_OPTIONS},
                "workdir": str(workdir) if loopback else None}

    async def read_upload(upload: Any, role: str) -> tuple[bytes, str]:
        if not isinstance(upload, UploadFile):
            raise BadInputError(f"{role} must be a file upload")
        data = await upload.read()
        return data, checked_upload(data, role)

    @app.post("/api/preview")
    async def make_preview(request: Request) -> Response:
        """One uploaded mesh (field ``file``, its ``role``: shell, inner, exterior or scan) as GLB, coloured."""
        form = await request.form()
        role = str(form.get("role") or "scan")
        if role not in INPUT_ROLES:
            raise BadInputError(f"role must be one of {', '.join(INPUT_ROLES)}, got {role!r}")
        data, fmt = await read_upload(form.get("file"), role)
        units, up = str(form.get("units") or "mm"), str(form.get("up") or "+z")
        ReconstructOptions(units=units, up=up, target_volume_cm3=1.0)  # the frame checked as a run checks it
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / f"{role}.{fmt}"
            path.write_bytes(data)
            glb, view_up = await _client_named(checker, preview.preview_glb, path, form.get("file"), role, units, up)
        return Response(glb, media_type="model/gltf-binary", headers={"X-Up": view_up})

    @app.post("/api/runs")
    async def create_run(request: Request) -> dict:
        """Start a reconstruction: files ``shell`` (with ``inner``, ``exterior``) or ``scan``, and the options."""
        form = await request.form()
        files = {k: v for k, v in form.multi_items() if isinstance(v, UploadFile)}
        texts = {k: str(v) for k, v in form.multi_items() if not isinstance(v, UploadFile)}
        unknown = sorted(set(files) - set(INPUT_ROLES))
        if unknown:
            raise BadInputError(f"unknown file field(s) {', '.join(unknown)}; give shell, inner, exterior or scan")
        if "scan" in files and any(r in files for r in ("shell", "inner", "exterior")):
            raise BadInputError("scan replaces shell, inner and exterior: give one or the others")
        if "scan" not in files and "shell" not in files:
            raise BadInputError("give the file shell (the outer shell S, with inner and exterior if known) or scan")
        options = form_options(texts)
        options.target_cm3  # noqa: B018 - no target is said before anything is stored
        run = runs.prepare("reconstruct", label=Path(getattr(files.get("scan") or files.get("shell"), "filename", "")
                                                    or "").name)
        try:
            inputs = runs.run_dir(run.id) / "inputs"
            argv = ["reconstruct"]
            for role in INPUT_ROLES:
                if role in files:
                    data, fmt = await read_upload(files[role], role)
                    path = inputs / f"{role}.{fmt}"
                    await run_in_threadpool(path.write_bytes, data)
                    await _client_named(checker, preview.check_mesh, path, files[role], role)
                    argv += [f"--{role}", str(path)]
        except BaseException:
            shutil.rmtree(runs.run_dir(run.id), ignore_errors=True)  # a refused request leaves nothing behind
            raise
        out = runs.run_dir(run.id) / "outputs"
        argv += options_argv(options)
        argv += ["--out", str(out / MESH_FILE), "--report", str(out / REPORT_FILE), "--figures", str(out),
                 "--coloured", str(out / VIEW_FILE), "--quiet"]
        runs.submit(run, argv)
        return {"id": run.id}

    @app.post("/api/batches")
    async def create_batch(request: Request) -> dict:
        """Start a collection: a ``manifest`` (CSV) with its mesh ``files`` (matched by name), or a
        ``manifest_path`` on this machine (loopback servers only); fields ``resolution`` and the other options."""
        form = await request.form()
        texts = {k: str(v) for k, v in form.multi_items() if not isinstance(v, UploadFile)}
        manifest_path = texts.pop("manifest_path", "").strip()
        options = form_options(texts)
        run = runs.prepare("batch")
        try:
            inputs = runs.run_dir(run.id) / "inputs"
            if manifest_path:
                if not loopback:
                    raise BadInputError("manifest_path is for a server on this machine only; upload the manifest "
                                        "and its files instead")
                manifest = Path(manifest_path).expanduser()
                if not manifest.is_file():
                    raise BadInputError(f"manifest {manifest}: file not found")
                run.label = manifest.name
            else:
                upload = form.get("manifest")
                if not isinstance(upload, UploadFile):
                    raise BadInputError("give the manifest (a CSV file) with its mesh files, or manifest_path")
                meshes = [v for k, v in form.multi_items() if k == "files" and isinstance(v, UploadFile)]
                manifest = inputs / "manifest.csv"
                manifest.write_text(await _rewritten_manifest(await upload.read(), meshes, inputs), encoding="utf-8")
                run.label = Path(upload.filename or "manifest.csv").name
            await run_in_threadpool(load_manifest, manifest)  # a bad manifest is said now, not in the run
        except BaseException:
            shutil.rmtree(runs.run_dir(run.id), ignore_errors=True)
            raise
        out = runs.run_dir(run.id) / "outputs"
        argv = ["batch", str(manifest), "--out", str(out), "--figures", "--workers", "1", "--force"]
        argv += options_argv(options)
        runs.submit(run, argv)
        return {"id": run.id}

    def known_run(run_id: str):
        run = runs.get(run_id)
        if run is None:
            raise _NotFound(f"no run {run_id!r} on this server")
        return run

    @app.exception_handler(_NotFound)
    async def _not_found(_: Request, exc: _NotFound) -> JSONResponse:
        return _error(404, str(exc))

    @app.get("/api/runs")
    def list_runs() -> list[dict]:
        """Every run on this server, newest first (on a network, none: a run is seen by its address only)."""
        return [r.public() for r in runs.all()] if loopback else []

    @app.get("/api/runs/{run_id}")
    def get_run(run_id: str) -> dict:
        """A run: ``status`` (queued, running, done, failed), ``iterations`` so far, ``report`` once done,
        ``error`` if failed; a batch's ``vessels``."""
        run = known_run(run_id)
        out = run.public()
        report = runs.run_dir(run_id) / "outputs" / REPORT_FILE
        out["report"] = json.loads(report.read_text(encoding="utf-8")) if run.kind == "reconstruct" and \
            run.status == "done" and report.exists() else None
        if run.kind == "batch":
            out["vessels"] = _batch_vessels(runs.run_dir(run_id), run.argv[1])
        out["files"] = runs.files(run_id)
        return json.loads(scrub_paths(json.dumps(out, ensure_ascii=False), workdir))  # no server path leaves the server

    @app.get("/api/runs/{run_id}/files")
    def run_files(run_id: str) -> list[str]:
        """The names of a run's output files."""
        known_run(run_id)
        return runs.files(run_id)

    @app.get("/api/runs/{run_id}/files/{name:path}")
    def run_file(run_id: str, name: str) -> FileResponse:
        """One output file of a run, by a name of ``/files``."""
        known_run(run_id)
        path = runs.file_path(run_id, name)
        if path is None:
            raise _NotFound(f"run {run_id} has no file {name!r}")
        return FileResponse(path, filename=Path(name).name)

    @app.get("/api/runs/{run_id}/bundle.zip")
    def run_bundle(run_id: str) -> FileResponse:
        """Every output of a run as one zip."""
        known_run(run_id)
        return FileResponse(runs.bundle(run_id), filename=f"vesselcgal-{run_id}.zip", media_type="application/zip")

    return UploadLimit(app, max_bytes, loopback=loopback)


class _NotFound(Exception):
    pass


def _batch_vessels(run_dir: Path, manifest: str) -> list[dict]:
    """A batch's vessels as far as they are: from the manifest's ids and what each one's folder holds."""
    try:
        items = load_manifest(manifest)
    except BadInputError:
        return []
    out_dir = run_dir / "outputs"
    vessels = []
    for it in items:
        vdir = out_dir / it.id
        row: dict[str, Any] = {"id": it.id, "status": "pending", "capacity_ml": None, "thumbnail": None}
        if (vdir / "report.json").exists():
            rep = json.loads((vdir / "report.json").read_text(encoding="utf-8"))
            row["status"] = "ok" if rep.get("converged") and rep.get("valid") else "not ok"
            row["capacity_ml"] = rep.get("capacity_ml")
            if (vdir / "figures" / "cross_section.png").exists():
                row["thumbnail"] = f"{it.id}/figures/cross_section.png"
        elif (vdir / "error.json").exists():
            row["status"] = "failed"
            row["error"] = json.loads((vdir / "error.json").read_text(encoding="utf-8")).get("error")
        vessels.append(row)
    return vessels


async def _rewritten_manifest(text: bytes, meshes: list, inputs: Path) -> str:
    """The uploaded manifest with each path cell replaced by the uploaded file of that base name (stored
    under a name the server makes); a cell naming no uploaded file is a :class:`BadInputError`."""
    try:
        rows = list(csv.reader(_stdio.StringIO(text.decode("utf-8-sig"))))
    except (UnicodeDecodeError, csv.Error) as exc:
        raise BadInputError(f"manifest: not a UTF-8 CSV file ({exc})") from None
    if not rows:
        raise BadInputError("manifest: the file is empty")
    header = [h.strip().lower() for h in rows[0]]  # as load_manifest reads it
    path_columns = [i for i, h in enumerate(header) if h in INPUT_ROLES]
    by_name: dict[str, Any] = {}
    for m in meshes:
        by_name[Path(m.filename or "").name] = m
    stored: dict[str, str] = {}
    for row in rows[1:]:
        for i in path_columns:
            if i >= len(row) or not row[i].strip():
                continue
            name = Path(row[i].strip().replace("\\", "/")).name
            if name not in stored:
                upload = by_name.get(name)
                if upload is None:
                    raise BadInputError(f"manifest names {row[i].strip()!r}, which is not among the uploaded files")
                data = await upload.read()
                fmt = checked_upload(data, name)
                path = inputs / f"mesh{len(stored) + 1}.{fmt}"
                path.write_bytes(data)
                stored[name] = path.name
            row[i] = stored[name]
    buf = _stdio.StringIO()
    csv.writer(buf, lineterminator="\n").writerows(rows)
    return buf.getvalue()
