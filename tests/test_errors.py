"""The error family is closed: every exported error is raised somewhere, and the engines raise nothing else."""

import re
from pathlib import Path

import numpy as np
import pytest

import vesselcgal
from vesselcgal import errors
from vesselcgal.errors import BadInputError, VesselError

PACKAGE = Path(vesselcgal.__file__).parent
NATIVE = PACKAGE.parent / "native" / "bindings.cpp"


def _python_sources() -> str:
    return "\n".join(p.read_text() for p in PACKAGE.rglob("*.py") if p.name != "errors.py")


def test_every_exported_error_is_a_vessel_error_and_raised_somewhere():
    source = _python_sources()
    translator = NATIVE.read_text()
    for name in errors.__all__:
        cls = getattr(errors, name)
        assert issubclass(cls, VesselError), name
        subclasses = [n for n in errors.__all__ if issubclass(getattr(errors, n), cls)]
        raised = any(re.search(rf"raise {n}\(|\b{n}\(", source) for n in subclasses if n != "VesselError")
        # The two native errors are raised by the exception translator.
        raised |= any(f'errors.attr("{n}")' in translator for n in subclasses)
        assert raised or name == "VesselError", f"{name} is exported but never raised"


def test_package_exports_the_family():
    for name in errors.__all__:
        if name != "ResultError":  # the base of NotConvergedError / InvalidOutputError
            assert name in vesselcgal.__all__, name


def test_no_bare_builtin_errors_raised_by_the_package():
    # Internal parse helpers turn their ValueError into problem strings (batch); nothing else raises a builtin.
    offenders = []
    for p in PACKAGE.rglob("*.py"):
        for i, line in enumerate(p.read_text().splitlines(), 1):
            if re.search(r"raise (RuntimeError|ValueError|Exception)\(", line) and p.name != "batch.py":
                offenders.append(f"{p.name}:{i}: {line.strip()}")
    assert not offenders, offenders


def test_thread_count_from_the_environment_is_checked(monkeypatch):
    from vesselcgal.surface import default_threads

    monkeypatch.setenv("VESSELCGAL_THREADS", "two")
    with pytest.raises(BadInputError, match="VESSELCGAL_THREADS"):
        default_threads()
    monkeypatch.setenv("VESSELCGAL_THREADS", "-1")
    with pytest.raises(BadInputError, match=">= 0"):
        default_threads()


def test_offset_of_a_non_positive_wall_is_refused():
    from vesselcgal.stages.offset import offset_field

    with pytest.raises(BadInputError, match="k must be > 0"):
        offset_field(np.ones(3), 0.0)


def test_engine_refuses_surfaces_capped_for_the_other_engine():
    from vesselcgal.data import build_vessel
    from vesselcgal.engines import make_engine
    from vesselcgal.inputs import capped_surfaces
    from vesselcgal.pipeline import load_inputs

    v = build_vessel("cylinder_cup")
    inputs, _ = load_inputs(v.shell, v.inner, v.exterior)
    with pytest.raises(BadInputError, match="capped by 'cgal'"):
        make_engine("cgal", inputs, 32, capped_surfaces(inputs, "fan"))


def test_every_option_problem_is_named_at_once():
    from vesselcgal.options import ReconstructOptions

    with pytest.raises(BadInputError) as info:
        ReconstructOptions(engine="marching", resolution=8, epsilon=0.7, max_iterations=0)
    message = str(info.value)
    for option in ("engine", "resolution", "epsilon", "max_iterations"):
        assert option in message
