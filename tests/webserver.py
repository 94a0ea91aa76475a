"""A real ``vesselcgal serve`` in a child process, for the web app's API and browser tests."""

from __future__ import annotations

import json
import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx

from vesselcgal.data import vessels, write_vessel

#: The generated vessel the web tests upload (a straight cup: its capacity is known exactly).
VESSEL = "cylinder_cup"
#: The resolution of the web tests' runs (a result in seconds).
RESOLUTION = 60


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Server:
    """``vesselcgal serve`` on a free loopback port, its runs in ``workdir``."""

    def __init__(self, workdir: Path, *extra: str) -> None:
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.workdir = workdir
        self.log = open(workdir.parent / f"serve-{self.port}.log", "w")
        self.proc = subprocess.Popen([sys.executable, "-m", "vesselcgal", "serve", "--port", str(self.port),
                                      "--workdir", str(workdir), *extra],
                                     stdout=self.log, stderr=subprocess.STDOUT, env=dict(os.environ))
        deadline = time.monotonic() + 60
        while True:
            try:
                httpx.get(self.url + "/api/info", timeout=2).raise_for_status()
                break
            except httpx.HTTPError:
                if self.proc.poll() is not None or time.monotonic() > deadline:
                    raise RuntimeError("vesselcgal serve did not start: "
                                       + (workdir.parent / f"serve-{self.port}.log").read_text())
                time.sleep(0.2)
        self.client = httpx.Client(base_url=self.url, timeout=60)

    def wait(self, run_id: str, timeout: float = 300) -> dict:
        """A run's state once it is done or failed."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            run = self.client.get(f"/api/runs/{run_id}").json()
            if run["status"] in ("done", "failed"):
                return run
            time.sleep(0.3)
        raise TimeoutError(f"run {run_id} did not finish in {timeout} s")

    def stop(self) -> None:
        self.client.close()
        self.proc.terminate()
        try:
            self.proc.wait(20)
        except subprocess.TimeoutExpired:
            self.proc.kill()
        self.log.close()


def generated_vessel(directory: Path) -> tuple[dict[str, Path], dict]:
    """The test vessel's S, I and E files and its truth (capacity, material volume)."""
    vessel = vessels.build_vessel(VESSEL)
    paths = write_vessel(vessel, directory)
    return paths, json.loads(paths["info"].read_text())
