"""The web app's JSON API against a real ``vesselcgal serve`` (uvicorn, a child process per run).

What a lab scripting it relies on: a run from uploaded files to the report and the files; bad input
as 4xx with the command line's message; uploads limited in size and kind; client file names never
paths; a failing run never takes the server down; two runs queued, not mixed; runs kept in the
workdir across a restart; the self-contained HTML report.
"""

from __future__ import annotations

import io
import json
import os
import signal
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import pytest

from webserver import RESOLUTION, Server, generated_vessel

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def vessel(tmp_path_factory):
    return generated_vessel(tmp_path_factory.mktemp("web_vessel"))


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    base = tmp_path_factory.mktemp("web_server")
    s = Server(base / "runs", "--max-upload-mb", "8")
    yield s
    s.stop()


def _files(paths, roles=("shell", "inner", "exterior")):
    key = {"shell": "S", "inner": "I", "exterior": "E"}
    return {role: (f"{key[role]}.ply", paths[key[role]].read_bytes(), "application/octet-stream") for role in roles}


@pytest.fixture(scope="module")
def finished(server, vessel):
    """One run of the generated cup, uploaded as S, I and E with its true material volume."""
    paths, truth = vessel
    r = server.client.post("/api/runs", files=_files(paths),
                           data={"target_volume_cm3": str(truth["material_volume_cm3"]), "resolution": str(RESOLUTION)})
    assert r.status_code == 200, r.text
    return server.wait(r.json()["id"]), truth


def test_a_run_reaches_the_target_and_its_capacity_matches_the_truth(finished):
    run, truth = finished
    assert run["status"] == "done", run
    rep = run["report"]
    assert rep["converged"] and rep["valid"]
    assert abs(rep["material_volume_cm3"] - truth["material_volume_cm3"]) <= 1e-4 * truth["material_volume_cm3"]
    # An independent bound: the cup's capacity is πr²h exactly (the generator's truth).
    assert rep["capacity_ml"] == pytest.approx(truth["capacity_ml"], rel=0.01)
    assert rep["resolution"] == RESOLUTION
    assert run["iterations"] and all({"k_mm", "volume_cm3", "delta"} <= set(it) for it in run["iterations"])
    assert run["iterations"] == rep["iterations"]
    # No server path in what the API shows.
    assert "/runs/" not in json.dumps(rep["figures"]) and all("/" not in f for f in rep["figures"])


def test_a_run_offers_every_output_one_by_one_and_as_a_zip(server, finished):
    run, _ = finished
    rid = run["id"]
    files = server.client.get(f"/api/runs/{rid}/files").json()
    for name in ("vessel.ply", "vessel.stl", "vessel.3mf", "vessel.glb", "report.json", "report_filling_curve.csv",
                 "cross_section.png", "filling_curve.png", "view.glb"):
        assert name in files
    ply = server.client.get(f"/api/runs/{rid}/files/vessel.ply")
    assert ply.status_code == 200 and ply.content.startswith(b"ply")
    report = server.client.get(f"/api/runs/{rid}/files/report.json").json()
    assert report["capacity_ml"] == run["report"]["capacity_ml"]
    z = zipfile.ZipFile(io.BytesIO(server.client.get(f"/api/runs/{rid}/bundle.zip").content))
    assert sorted(n.split("/", 1)[1] for n in z.namelist()) == files
    # Names are looked up among the run's files, never joined into a path.
    for name in ("../run.json", "..%2Frun.json", "/etc/passwd", "inputs/shell.ply"):
        assert server.client.get(f"/api/runs/{rid}/files/{name}").status_code == 404
    assert server.client.get("/api/runs/nosuchrun").status_code == 404
    assert "error" in server.client.get("/api/runs/nosuchrun").json()


@pytest.mark.parametrize("content, needle", [
    (b"", "empty"),
    (b"\x89PNG\r\n\x1a\n" + b"\0" * 200, "not a mesh"),
    (b"#!/bin/sh\nrm -rf /\n", "not a mesh"),
    (b"ply\nformat ascii 1.0\nelement vertex 3\nend_header\n1 2\n", "cannot read mesh"),
])
def test_bad_uploads_are_4xx_naming_the_problem_and_the_server_goes_on(server, vessel, content, needle):
    paths, truth = vessel
    r = server.client.post("/api/runs", files={"shell": ("cup.ply", content, "application/octet-stream")},
                           data={"target_volume_cm3": "100"})
    assert 400 <= r.status_code < 500
    assert needle in r.json()["error"]
    assert "/tmp" not in r.json()["error"]  # the client's name, not the server's path
    assert server.client.get("/api/info").status_code == 200


def test_bad_options_are_the_command_lines_messages(server, vessel):
    paths, _ = vessel
    cases = [({"weight_g": "abc", "density_g_cm3": "2"}, "weight"),
             ({}, "target"),
             ({"target_volume_cm3": "100", "units": "furlong"}, "units"),
             ({"target_volume_cm3": "100", "resolution": "5"}, "resolution"),
             ({"target_volume_cm3": "100", "colour": "red"}, "unknown field")]
    for data, needle in cases:
        r = server.client.post("/api/runs", files=_files(paths, ("shell",)), data=data)
        assert r.status_code == 400, (data, r.text)
        assert needle in r.json()["error"], (data, r.json())
    r = server.client.post("/api/runs", data={"target_volume_cm3": "100"})
    assert r.status_code == 400 and "shell" in r.json()["error"]


def test_an_upload_over_the_limit_is_refused_before_it_is_read(server):
    big = b"ply\n" + b"\0" * (9 * 1000 * 1000)
    r = server.client.post("/api/runs", files={"shell": ("big.ply", big, "application/octet-stream")},
                           data={"target_volume_cm3": "100"})
    assert r.status_code == 413 and "8 MB" in r.json()["error"]
    assert server.client.get("/api/info").status_code == 200


def test_a_chunked_upload_over_the_limit_is_413_too(server):
    def chunks():
        for _ in range(10):
            yield b"\0" * (1000 * 1000)

    r = server.client.post("/api/runs", content=chunks(),
                           headers={"content-type": "multipart/form-data; boundary=x"})
    assert r.status_code == 413 and "8 MB" in r.json()["error"]


def test_another_sites_page_or_host_name_is_refused(server, vessel):
    paths, truth = vessel
    r = server.client.post("/api/runs", files=_files(paths, ("shell",)), data={"target_volume_cm3": "100"},
                           headers={"origin": "http://evil.example"})
    assert r.status_code == 403 and "another site" in r.json()["error"]
    r = server.client.get("/api/runs", headers={"host": "evil.example"})  # DNS rebinding
    assert r.status_code == 403
    assert server.client.get("/api/runs", headers={"origin": "http://evil.example"}).status_code == 200  # reads: CORS


def test_form_values_are_read_as_the_options_are_typed(server, vessel):
    paths, _ = vessel
    r = server.client.post("/api/runs", files=_files(paths, ("shell",)),
                           data={"target_volume_cm3": "100", "wall_thickness": "4.5"})
    assert r.status_code == 400 and "wall" in r.json()["error"].lower()
    r = server.client.post("/api/nosuchthing")
    assert r.status_code in (404, 405) and "error" in r.json()


def test_a_manifest_may_name_only_uploaded_files_whatever_its_header_case(server, vessel):
    bad = [("manifest", ("m.csv", b"id,SHELL,Target_Volume\nx,/etc/hostname,10\n", "text/csv"))]
    r = server.client.post("/api/batches", files=bad)
    assert r.status_code == 400 and "hostname" in r.json()["error"]
    before = {p.name for p in server.workdir.iterdir()}
    assert not any((server.workdir / n / "inputs" / "manifest.csv").exists() and
                   b"hostname" in (server.workdir / n / "inputs" / "manifest.csv").read_bytes() for n in before)


def test_a_client_file_name_never_becomes_a_path(server, vessel, tmp_path):
    paths, truth = vessel
    evil = "../../../../" + str(tmp_path / "escaped.ply").lstrip("/")
    r = server.client.post("/api/runs", files={"shell": (evil, paths["S"].read_bytes(), "application/octet-stream")},
                           data={"target_volume_cm3": "1e9", "resolution": str(RESOLUTION)})
    assert r.status_code == 200
    run = server.wait(r.json()["id"])
    assert not (tmp_path / "escaped.ply").exists()
    stored = sorted(p.name for p in (server.workdir / run["id"] / "inputs").iterdir())
    assert stored == ["shell.ply"]
    # An infeasible target fails the run with the command line's message; the server goes on.
    assert run["status"] == "failed" and "target" in run["error"] and "/inputs/" not in run["error"]
    assert server.client.get("/api/info").status_code == 200


def _spawned_children(pid: int) -> list[int]:
    """The server's child processes started by multiprocessing (a run's process and the upload checker)."""
    out = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
            cmdline = (stat.parent / "cmdline").read_bytes()
        except OSError:
            continue
        if int(fields[1]) == pid and b"multiprocessing" in cmdline:
            out.append(int(stat.parent.name))
    return out


def test_a_run_whose_process_dies_fails_and_the_server_goes_on(server, vessel):
    paths, truth = vessel
    r = server.client.post("/api/runs", files=_files(paths), data={
        "target_volume_cm3": str(truth["material_volume_cm3"]), "resolution": "400"})
    rid = r.json()["id"]
    deadline = time.monotonic() + 60
    while server.client.get(f"/api/runs/{rid}").json()["status"] != "running":
        assert time.monotonic() < deadline
        time.sleep(0.1)
    time.sleep(1.0)
    for pid in _spawned_children(server.proc.pid):  # as the kernel's out-of-memory killer would
        os.kill(pid, signal.SIGKILL)
    run = server.wait(rid)
    assert run["status"] == "failed" and "ended without a result" in run["error"]
    # The server goes on: an upload is read (by a new checker) and the next run is computed.
    r = server.client.post("/api/runs", files=_files(paths), data={
        "target_volume_cm3": str(truth["material_volume_cm3"]), "resolution": str(RESOLUTION)})
    assert r.status_code == 200, r.text
    assert server.wait(r.json()["id"])["status"] == "done"


def test_two_runs_at_once_are_queued_not_mixed(server, vessel):
    paths, truth = vessel
    ids = []
    for scale in (1.0, 1.02):
        r = server.client.post("/api/runs", files=_files(paths), data={
            "target_volume_cm3": str(truth["material_volume_cm3"] * scale), "resolution": str(RESOLUTION)})
        ids.append(r.json()["id"])
    both_running = False
    while True:
        states = [server.client.get(f"/api/runs/{i}").json() for i in ids]
        statuses = [s["status"] for s in states]
        both_running |= statuses.count("running") > 1
        if all(s in ("done", "failed") for s in statuses):
            break
        time.sleep(0.2)
    assert not both_running
    assert statuses == ["done", "done"]
    volumes = [s["report"]["material_volume_cm3"] for s in states]
    assert volumes[1] / volumes[0] == pytest.approx(1.02, rel=3e-4)  # each its own target


def test_the_api_is_documented_by_openapi(server):
    spec = server.client.get("/openapi.json").json()
    for path in ("/api/runs", "/api/runs/{run_id}", "/api/runs/{run_id}/files", "/api/runs/{run_id}/files/{name}",
                 "/api/runs/{run_id}/bundle.zip", "/api/batches", "/api/preview"):
        assert path in spec["paths"], path
    page = server.client.get("/docs")
    assert page.status_code == 200 and "/static/swagger/swagger-ui-bundle.js" in page.text
    assert "cdn." not in page.text and "https://" not in page.text.replace("https://fastapi", "")


def test_a_restarted_server_shows_the_runs_it_finished(server, finished, tmp_path):
    run, _ = finished
    again = Server(server.workdir)
    try:
        shown = again.client.get(f"/api/runs/{run['id']}").json()
        assert shown["status"] == "done" and shown["report"]["capacity_ml"] == run["report"]["capacity_ml"]
    finally:
        again.stop()


def test_preview_of_a_scan_colours_its_parts(server, vessel, tmp_path):
    import trimesh

    paths, _ = vessel
    r = server.client.post("/api/preview", files={"file": ("S.ply", paths["S"].read_bytes())}, data={"role": "shell"})
    assert r.status_code == 200 and r.content[:4] == b"glTF"
    # A whole scan (S and I in one mesh) is split, as `vesselcgal split` splits it: two colours at least.
    scan = trimesh.util.concatenate([trimesh.load(paths["S"], process=False), trimesh.load(paths["I"], process=False)])
    buf = io.BytesIO()
    scan.export(buf, file_type="ply")
    r = server.client.post("/api/preview", files={"file": ("scan.ply", buf.getvalue())}, data={"role": "scan"})
    assert r.status_code == 200, r.text
    glb = trimesh.load(io.BytesIO(r.content), file_type="glb", force="mesh")
    assert len({tuple(c) for c in glb.visual.vertex_colors[:, :3]}) >= 2


def test_a_collection_runs_as_a_batch_and_fills_its_table(server, vessel):
    paths, truth = vessel
    manifest = "id,shell,inner,exterior,target_volume\n" \
               f"cupA,in/S.ply,in/I.ply,in/E.ply,{truth['material_volume_cm3']}\n" \
               f"cupB,S.ply,,,{truth['material_volume_cm3']}\n"
    files = [("manifest", ("cups.csv", manifest.encode(), "text/csv"))]
    files += [("files", (f"{k}.ply", paths[k].read_bytes(), "application/octet-stream")) for k in "SIE"]
    r = server.client.post("/api/batches", files=files, data={"resolution": str(RESOLUTION)})
    assert r.status_code == 200, r.text
    run = server.wait(r.json()["id"], timeout=600)
    assert run["status"] == "done", run
    rows = {v["id"]: v for v in run["vessels"]}
    assert rows["cupA"]["status"] == "ok"
    assert rows["cupA"]["capacity_ml"] == pytest.approx(truth["capacity_ml"], rel=0.01)
    assert rows["cupA"]["thumbnail"] in run["files"]
    assert "summary.png" in run["files"] and "summary.csv" in run["files"]
    # A manifest naming a file that was not uploaded is said at once.
    bad = [("manifest", ("m.csv", b"id,shell,target_volume\nx,missing.ply,10\n", "text/csv"))]
    r = server.client.post("/api/batches", files=bad)
    assert r.status_code == 400 and "missing.ply" in r.json()["error"]


def test_report_html_is_one_file_with_the_page_the_mesh_and_the_figures(server, finished, tmp_path):
    run, _ = finished
    rid = run["id"]
    folder = tmp_path / "result"
    folder.mkdir()
    z = zipfile.ZipFile(io.BytesIO(server.client.get(f"/api/runs/{rid}/bundle.zip").content))
    z.extractall(folder)
    report = folder / rid / "report.json"
    out = tmp_path / "page.html"
    res = subprocess.run([sys.executable, "-m", "vesselcgal", "report", str(report), "--html", str(out)],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    page = out.read_text()
    assert "data:image/png;base64," in page and "VesselUI" in page and '"capacity_ml"' in page
    assert "<script src=" not in page and "<link" not in page  # nothing loaded from elsewhere
    # Not a report, or its mesh gone: exit 2 with the reason, nothing written.
    (folder / rid / "vessel.ply").unlink()
    res = subprocess.run([sys.executable, "-m", "vesselcgal", "report", str(report), "--html", str(tmp_path / "b.html")],
                         capture_output=True, text=True)
    assert res.returncode == 2 and "mesh" in res.stderr and not (tmp_path / "b.html").exists()
    res = subprocess.run([sys.executable, "-m", "vesselcgal", "report", str(out)], capture_output=True, text=True)
    assert res.returncode == 2 and "not a JSON" in res.stderr


def test_serve_refuses_a_bad_port_and_a_port_in_use(server):
    res = subprocess.run([sys.executable, "-m", "vesselcgal", "serve", "--port", "0"], capture_output=True, text=True)
    assert res.returncode == 2 and "--port" in res.stderr
    res = subprocess.run([sys.executable, "-m", "vesselcgal", "serve", "--workdir", f"{sys.executable}/runs"],
                         capture_output=True, text=True, timeout=60)  # a folder under a file
    assert res.returncode == 2 and "--workdir" in res.stderr and "Traceback" not in res.stderr
    res = subprocess.run([sys.executable, "-m", "vesselcgal", "serve", "--port", str(server.port)],
                         capture_output=True, text=True, timeout=60)
    assert res.returncode == 2 and "cannot listen" in res.stderr
