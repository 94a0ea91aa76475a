"""The documentation builds from the sources with no warning, and has every page the issue asks for.

The build runs the tutorial, the method's figures and the gallery (sphinx-gallery), so a change that
breaks an example or a docstring's markup fails here, as ``./run docs`` would.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PAGES = ["index", "getting-started", "tutorial/index", "tutorial/tutorial_real_scan", "gallery/index",
         "how-to/collections", "how-to/density", "how-to/compare", "how-to/replica", "how-to/resolution",
         "method", "method/method_stages", "method-details", "validation", "reference/cli", "reference/api",
         "reference/report", "reference/errors", "developer", "guide/web-app", "guide/python"]
GALLERY = ["plot_generated_vessel", "plot_real_scan", "plot_collection", "plot_filling_curve",
           "plot_density_sensitivity", "plot_resolution"]

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    out = tmp_path_factory.mktemp("docs_html")
    doctrees = tmp_path_factory.mktemp("doctrees")
    res = subprocess.run([sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html", "-d", str(doctrees),
                          str(ROOT / "docs"), str(out)], capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 0, "docs build failed (warnings are errors):\n" + "\n".join(
        ln for ln in res.stderr.splitlines() if "distributed." not in ln)[-4000:]
    return out


def _text(site: Path, page: str) -> str:
    import html

    page_html = (site / f"{page}.html").read_text(encoding="utf-8")
    return " ".join(html.unescape(re.sub(r"<[^>]+>", " ", page_html)).split())


def test_every_page_exists_with_content(site):
    for page in PAGES + [f"gallery/{g}" for g in GALLERY]:
        assert (site / f"{page}.html").exists(), page
        assert len(_text(site, page).split()) > 150, f"{page} has almost no text"


def test_the_tutorial_shows_the_numbers_and_pictures_the_code_made(site):
    text = _text(site, "tutorial/tutorial_real_scan")
    assert re.search(r"brim-full: reconstructed \d+\.\d ml, scan \d+\.\d ml", text)
    assert re.search(r"25%: uniform [+-]\d+\.\d+ %, measured [+-]\d+\.\d+ %", text)
    assert "converged: True, valid: True" in text
    images = re.findall(r'src="([^"]+\.png)"', (site / "tutorial/tutorial_real_scan.html").read_text())
    assert len(images) >= 2 and all((site / "tutorial" / i).exists() for i in images)


def test_the_reference_is_generated_from_the_code(site):
    from vesselcgal.cli import COMMANDS
    from vesselcgal.errors import VesselError
    import vesselcgal.errors as errors

    cli = _text(site, "reference/cli")
    for name in COMMANDS:  # each command's section, with its options' help
        assert re.search(rf"\b{name}\b", cli), name
    assert "--max-upload-mb" in cli and "--thickness-model" in cli
    api = _text(site, "reference/api")
    for name in ("reconstruct", "split_scan", "measure_capacity", "run_batch", "create_app"):
        assert name in api, name
    page = _text(site, "reference/errors")
    for cls in vars(errors).values():
        if isinstance(cls, type) and issubclass(cls, VesselError):
            assert cls.__name__ in page
    assert "got 8" in page  # a message the build produced by making the error happen
    report = _text(site, "reference/report")
    assert "capacity_ml" in report and "thickness_model" in report
