"""``vesselcgal serve``: the local web app (drop a scan into a page, get its capacity; a JSON API under it)."""

from __future__ import annotations

import sys
import threading

from ..errors import BadInputError
from .common import EXIT_OK, positive_float

def register(sub) -> None:
    s = sub.add_parser(
        "serve",
        help="start the local web app (a page to drop a scan into, and its JSON API)",
        description="Serves the page at http://HOST:PORT/ and its API under /api (OpenAPI at /docs). Loopback by "
        "default: only this computer reaches it; --host 0.0.0.0 opens it to the network (the page says so). Runs "
        "are computed one at a time, each in its own process, and kept in --workdir (default: a temporary folder "
        "removed when the server stops). Stop with Ctrl-C.",
    )
    s.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1: this computer only)")
    s.add_argument("--port", type=int, default=8000, help="port (default 8000)")
    s.add_argument("--open", action="store_true", help="open the page in the default browser once the server is up")
    s.add_argument("--max-upload-mb", type=positive_float, default=200.0,
                   help="largest upload per request, in MB (default 200)")
    s.add_argument("--workdir", help="folder where runs are kept (default: a temporary one); a server started again "
                   "on the same folder shows its earlier runs")
    s.set_defaults(run=run)


def run(args) -> int:
    import shutil  # lazy: the web stack loads only for this command
    import tempfile
    import webbrowser
    from pathlib import Path

    import uvicorn

    from ..web.app import LOOPBACK_HOSTS, create_app

    if not 0 < args.port < 65536:
        raise BadInputError(f"--port must be between 1 and 65535, got {args.port}")
    made = args.workdir is None
    workdir = Path(tempfile.mkdtemp(prefix="vesselcgal-serve-")) if made else Path(args.workdir)
    if workdir.exists() and not workdir.is_dir():
        raise BadInputError(f"--workdir {workdir} exists and is not a folder")
    try:  # the runs' folder must take files: said now, not at the first upload
        workdir.mkdir(parents=True, exist_ok=True)
        tempfile.TemporaryFile(dir=workdir).close()
    except OSError as exc:
        raise BadInputError(f"--workdir {workdir}: cannot write there ({exc.strerror})") from None
    try:
        app = create_app(workdir, max_upload_mb=args.max_upload_mb, host=args.host)
        url = f"http://{'[' + args.host + ']' if ':' in args.host else args.host}:{args.port}/"
        where = "this computer only" if args.host in LOOPBACK_HOSTS else f"THE NETWORK (every computer that reaches {args.host})"
        print(f"vesselcgal serve: {url} (reachable from {where}); runs in {workdir}; Ctrl-C stops", file=sys.stderr)
        if args.open:
            threading.Timer(1.0, webbrowser.open, args=(url,)).start()
        config = uvicorn.Config(app, host=args.host, port=args.port, log_level="warning")
        server = uvicorn.Server(config)
        try:
            server.run()
        except SystemExit:  # uvicorn's way of saying it could not bind
            pass
        if not server.started:
            raise BadInputError(f"cannot listen on {args.host}:{args.port} (in use, or not an address of this "
                                "computer); choose another --port or --host")
    finally:
        if made:
            shutil.rmtree(workdir, ignore_errors=True)
    return EXIT_OK
