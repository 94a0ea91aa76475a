"""Sphinx configuration of vesselcgal's documentation (``./run docs`` builds it into docs/_build/html)."""

from __future__ import annotations

import os
import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent
sys.path.insert(0, str(DOCS / "_ext"))
os.environ.setdefault("MPLBACKEND", "Agg")

import vesselcgal  # noqa: E402

project = "vesselcgal"
author = "the vesselcgal developers"
copyright = "2026, the vesselcgal developers (MIT licence)"
release = version = vesselcgal.__version__

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.intersphinx",
    "numpydoc",
    "sphinxarg.ext",
    "sphinx_gallery.gen_gallery",
    "vessel_docs",
]
source_suffix = {".md": "markdown", ".rst": "restructuredtext"}
root_doc = "index"
exclude_patterns = ["_build", "_generated", "**/GALLERY_HEADER.rst", "tutorial_src", "method_src", "BENCHMARK.md"]
myst_enable_extensions = ["colon_fence", "deflist"]
myst_heading_anchors = 3
suppress_warnings = ["myst.xref_missing"]

html_theme = "furo"
html_title = f"vesselcgal {release}"
html_static_path: list[str] = []

autodoc_member_order = "bysource"
autodoc_typehints = "none"
numpydoc_show_class_members = False
numpydoc_validation_checks: set[str] = set()
numpydoc_xref_param_type = False
intersphinx_mapping: dict = {}

# The tutorial, the method's figures and the gallery are scripts run at every build, so that no picture
# or number on these pages can drift from the code (low resolutions keep the build short).
sphinx_gallery_conf = {
    "examples_dirs": ["../examples", "tutorial_src", "method_src"],
    "gallery_dirs": ["gallery", "tutorial", "method"],
    "filename_pattern": r"/(plot_|tutorial_|method_)",
    "download_all_examples": False,
    "remove_config_comments": True,
    "within_subsection_order": "FileNameSortKey",
    "abort_on_example_error": True,
    "only_warn_on_example_error": False,
    "show_memory": False,
    "image_scrapers": ("matplotlib",),
    "reset_modules": ("matplotlib",),
    "first_notebook_cell": None,
    "plot_gallery": "True",
}
