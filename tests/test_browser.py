"""The web app's page in a real browser: Debian's Chromium, headless, driven by Playwright.

WebGL in headless Chromium needs SwiftShader (``--enable-unsafe-swiftshader --use-angle=swiftshader``):
without it the canvas stays blank, so the tests read the drawn pixels back. Every request the page
makes is routed through the test, which fails on any host but the server's (nothing leaves loopback).
"""

from __future__ import annotations

import io
import os
import subprocess
import sys
import time
from pathlib import Path
from urllib.parse import urlparse

import numpy as np
import pytest
from PIL import Image

from webserver import RESOLUTION, Server, generated_vessel

pytestmark = pytest.mark.slow

CHROMIUM = "/usr/bin/chromium"
ARGS = ["--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader"]
#: Where a screenshot of the finished run is written when set (the README's picture).
SCREENSHOT = os.environ.get("VESSELCGAL_WEB_SCREENSHOT")


@pytest.fixture(scope="module")
def browser():
    if not Path(CHROMIUM).exists():
        pytest.fail(f"{CHROMIUM} not found: the browser tests need Debian's chromium (./run setup installs it)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=ARGS)
        yield b
        b.close()


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    s = Server(tmp_path_factory.mktemp("browser_server") / "runs")
    yield s
    s.stop()


@pytest.fixture(scope="module")
def vessel(tmp_path_factory):
    return generated_vessel(tmp_path_factory.mktemp("browser_vessel"))


class Page:
    """A page with every request checked: the server's host, or the page's own data: and blob: URLs."""

    def __init__(self, browser, allowed_host: str | None) -> None:
        self.context = browser.new_context(viewport={"width": 1280, "height": 1000})
        self.page = self.context.new_page()
        self.outside: list[str] = []
        self.errors: list[str] = []
        self.page.on("pageerror", lambda exc: self.errors.append(str(exc)))

        def route(r):
            url = urlparse(r.request.url)
            if url.scheme in ("data", "blob") or (url.scheme == "file" and allowed_host is None) or \
                    (url.scheme == "http" and url.netloc == allowed_host):
                r.continue_()
            else:
                self.outside.append(r.request.url)
                r.abort()

        self.context.route("**/*", route)

    def close(self) -> None:
        self.context.close()


def drawn_colours(png: bytes) -> tuple[int, float]:
    """Distinct colours of a screenshot, and the share of its pixels that are not the background."""
    img = np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).reshape(-1, 3)
    background = np.array([0xF4, 0xF1, 0xEA])
    return len(np.unique(img // 8, axis=0)), float(np.mean(np.abs(img.astype(int) - background).sum(axis=1) > 24))


def test_drop_run_and_read_the_result_in_the_page(browser, server, vessel):
    paths, truth = vessel
    host = urlparse(server.url).netloc
    p = Page(browser, host)
    page = p.page
    try:
        page.goto(server.url + "/")
        t0 = time.perf_counter()
        page.set_input_files("[data-testid=file-input]", [str(paths["S"]), str(paths["I"]), str(paths["E"])])
        assert page.locator("[data-testid=role-0]").input_value() == "shell"
        assert page.locator("[data-testid=role-1]").input_value() == "inner"
        assert page.locator("[data-testid=role-2]").input_value() == "exterior"
        page.wait_for_selector("[data-testid=preview][data-drawn]", timeout=60_000)
        colours, share = drawn_colours(page.locator("[data-testid=preview] canvas").screenshot())
        assert share > 0.03 and colours > 20, (colours, share)  # the shell drawn, shaded: not a blank canvas

        page.fill("[data-testid=volume]", str(truth["material_volume_cm3"]))
        page.fill("[data-testid=resolution]", str(RESOLUTION))
        page.click("[data-testid=run]")
        page.wait_for_selector("[data-testid=status][data-status=done]", timeout=300_000)
        page.wait_for_selector("[data-testid=result-view][data-drawn]", timeout=60_000)
        seconds = time.perf_counter() - t0
        print(f"\nfrom dropping {paths['S'].parent.name} (r = {RESOLUTION}) to its capacity on the page: {seconds:.1f} s")

        run_id = page.url.rstrip("/").split("/")[-1]
        report = server.client.get(f"/api/runs/{run_id}").json()["report"]
        shown = page.locator("[data-testid=value-capacity]").inner_text()
        assert shown == f"{report['capacity_ml']:.2f} ml"
        assert page.locator("[data-testid=value-k]").inner_text() == f"{report['k_mm']:.3f} mm"
        assert page.locator("[data-testid=value-material]").inner_text() == f"{report['material_volume_cm3']:.3f} cm³"
        assert report["capacity_ml"] == pytest.approx(truth["capacity_ml"], rel=0.01)
        levels = page.locator("[data-testid=levels] tr").count()
        assert levels == 1 + len(report["capacity"]["levels"])
        assert page.locator("[data-testid=iterations] tr").count() == 1 + len(report["iterations"])
        colours, share = drawn_colours(page.locator("[data-testid=result-view] canvas").screenshot())
        assert share > 0.03 and colours > 20, (colours, share)
        # Every figure loads (an image that failed has no natural width).
        for img in page.locator(".figures img").all():
            assert img.evaluate("i => i.complete && i.naturalWidth > 0")
        links = page.locator("[data-testid=downloads] a")
        names = [links.nth(i).inner_text() for i in range(links.count())]
        assert {"vessel.ply", "vessel.stl", "vessel.3mf", "vessel.glb", "report.json"} <= set(names)
        if SCREENSHOT:
            page.screenshot(path=SCREENSHOT, full_page=True)
        # The run's own page, opened again, shows the same result.
        page.goto(f"{server.url}/runs/{run_id}")
        page.wait_for_selector("[data-testid=result-view][data-drawn]", timeout=60_000)
        assert page.locator("[data-testid=value-capacity]").inner_text() == shown
        # The API's page (OpenAPI, Swagger UI) is served from the package too.
        page.goto(f"{server.url}/docs")
        page.wait_for_selector(".swagger-ui .opblock", timeout=30_000)
        assert not p.outside, f"requests that left loopback: {p.outside}"
        assert not p.errors, p.errors
    finally:
        p.close()


def test_a_corrupt_upload_shows_its_message_and_the_server_answers_next(browser, server, tmp_path):
    bad = tmp_path / "broken.ply"
    bad.write_bytes(b"ply\nformat ascii 1.0\nelement vertex 3\nend_header\n1 2\n")
    p = Page(browser, urlparse(server.url).netloc)
    try:
        p.page.goto(server.url + "/")
        # Dropped on the drop zone, as a user drags a file from the desktop.
        dt = p.page.evaluate_handle("""(text) => {
            const dt = new DataTransfer();
            dt.items.add(new File([text], "broken.ply"));
            return dt;
        }""", bad.read_text())
        p.page.dispatch_event("[data-testid=drop]", "drop", {"dataTransfer": dt})
        assert p.page.locator("[data-testid=role-0]").input_value() == "scan"
        msg = p.page.locator("[data-testid=preview-message].error")
        msg.wait_for(timeout=30_000)
        assert "broken.ply" in msg.inner_text() and "cannot read mesh" in msg.inner_text()
        p.page.fill("[data-testid=volume]", "100")
        p.page.click("[data-testid=run]")
        run_msg = p.page.locator("[data-testid=run-message].error")
        run_msg.wait_for(timeout=30_000)
        assert "broken.ply" in run_msg.inner_text()
        assert server.client.get("/api/info").status_code == 200
        assert not p.outside and not p.errors, (p.outside, p.errors)
    finally:
        p.close()


def test_a_server_on_the_network_says_so(browser, tmp_path):
    s = Server(tmp_path / "runs", "--host", "0.0.0.0")
    p = Page(browser, urlparse(s.url).netloc)
    try:
        p.page.goto(s.url + "/")
        notice = p.page.locator("[data-testid=network-notice]")
        notice.wait_for(state="visible", timeout=10_000)
        assert "network" in notice.inner_text()
    finally:
        p.close()
        s.stop()


def test_the_html_report_opens_offline_from_disk(browser, server, vessel, tmp_path):
    paths, truth = vessel
    out = tmp_path / "cup"
    res = subprocess.run([sys.executable, "-m", "vesselcgal", "reconstruct", "--shell", str(paths["S"]), "--inner",
                          str(paths["I"]), "--exterior", str(paths["E"]), "--target-volume",
                          str(truth["material_volume_cm3"]), "--resolution", str(RESOLUTION), "--out",
                          str(out / "cup.ply"), "--figures", str(out / "figures"), "--quiet"],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    html = tmp_path / "elsewhere" / "cup.html"
    html.parent.mkdir()
    res = subprocess.run([sys.executable, "-m", "vesselcgal", "report", str(out / "cup.ply.json"), "--html", str(html)],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    (out / "cup.ply").rename(out / "moved.ply")  # the page holds the mesh itself: no file beside it is needed
    p = Page(browser, None)  # file: only; no server at all
    try:
        p.page.goto(html.as_uri())
        p.page.wait_for_selector("[data-testid=result-view][data-drawn]", timeout=60_000)
        import json

        report = json.loads((out / "cup.ply.json").read_text())
        assert p.page.locator("[data-testid=value-capacity]").inner_text() == f"{report['capacity_ml']:.2f} ml"
        colours, share = drawn_colours(p.page.locator("[data-testid=result-view] canvas").screenshot())
        assert share > 0.03 and colours > 20
        for img in p.page.locator(".figures img").all():
            assert img.evaluate("i => i.complete && i.naturalWidth > 0")
        assert not p.outside and not p.errors, (p.outside, p.errors)
    finally:
        p.close()


def test_a_collection_fills_its_table_in_the_page(browser, server, vessel, tmp_path):
    paths, truth = vessel
    manifest = tmp_path / "cups.csv"
    manifest.write_text("id,shell,inner,exterior,target_volume\n"
                        f"cup,S.ply,I.ply,E.ply,{truth['material_volume_cm3']}\n")
    p = Page(browser, urlparse(server.url).netloc)
    try:
        p.page.goto(server.url + "/")
        p.page.set_input_files("[data-testid=manifest]", str(manifest))
        p.page.set_input_files("[data-testid=manifest-files]", [str(paths[k]) for k in "SIE"])
        p.page.fill("#batch-form input[name=resolution]", str(RESOLUTION))
        p.page.click("[data-testid=batch-run]")
        p.page.wait_for_selector("[data-testid=status][data-status=done]", timeout=300_000)
        row = p.page.locator("[data-testid=vessel-cup]")
        row.wait_for(timeout=30_000)
        cells = row.locator("td")
        assert cells.nth(1).inner_text() == "ok"
        assert float(cells.nth(2).inner_text()) == pytest.approx(truth["capacity_ml"], rel=0.01)
        p.page.wait_for_function("() => { const i = document.querySelector('[data-testid=vessel-cup] img');"
                                 " return i && i.complete && i.naturalWidth > 0; }", timeout=30_000)
        assert not p.outside and not p.errors, (p.outside, p.errors)
    finally:
        p.close()
