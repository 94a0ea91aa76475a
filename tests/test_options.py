"""The options are declared once (vesselcgal.options): the command line, the manifest and the Python API agree."""

from __future__ import annotations

import inspect
from dataclasses import fields

import pytest

from vesselcgal.errors import BadInputError
from vesselcgal.options import RESOLUTION_MAX, RESOLUTION_MIN, ReconstructOptions, option_fields

RECONSTRUCTING_COMMANDS = ("reconstruct", "demo", "sensitivity", "batch")
# Options a command sets in its own way (sensitivity: a weight and a density range; demo: the vessel's
# own material volume; batch: per row, in the manifest).
SET_OTHERWISE = {
    "reconstruct": set(),
    "demo": {"target_volume_cm3", "weight_g", "density_g_cm3"},
    "sensitivity": {"target_volume_cm3", "weight_g", "density_g_cm3"},
    "batch": {"target_volume_cm3", "weight_g", "density_g_cm3"},
}


def _subparser(name: str):
    from vesselcgal.cli import build_parser

    parser = build_parser()
    sub = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction")
    return sub.choices[name]


@pytest.mark.parametrize("command", RECONSTRUCTING_COMMANDS)
def test_every_option_is_on_the_command_line_under_its_declared_flag(command):
    parser = _subparser(command)
    by_dest = {a.dest: a for a in parser._actions}
    declared = option_fields("cli")
    for name, flag in declared.items():
        if name in SET_OTHERWISE[command]:
            continue
        assert name in by_dest, f"{command}: {name} ({flag}) is not an option"
        assert flag in by_dest[name].option_strings, (command, name, by_dest[name].option_strings)
    # Every field has a flag: one added without is caught here.
    assert set(declared) == {f.name for f in fields(ReconstructOptions)}


@pytest.mark.parametrize("command", ["reconstruct", "batch"])
def test_the_command_line_defaults_are_the_declared_ones(command):
    from vesselcgal.cli import build_parser

    args = {"reconstruct": ["reconstruct", "--shell", "S.ply", "--out", "v.ply"],
            "batch": ["batch", "m.csv", "--out", "o"]}[command]
    ns = build_parser().parse_args(args)
    defaults = ReconstructOptions.defaults()
    for name in option_fields("cli"):
        if name in SET_OTHERWISE[command]:
            continue
        assert getattr(ns, name) == defaults[name], (command, name)


def test_the_manifest_columns_are_the_declared_ones():
    from vesselcgal.batch import MANIFEST_COLUMNS

    files = {"id", "shell", "inner", "exterior", "scan"}
    assert set(MANIFEST_COLUMNS) - files == set(option_fields("manifest").values())


def test_reconstruct_takes_every_option_by_its_name():
    import vesselcgal

    params = inspect.signature(vesselcgal.reconstruct).parameters
    for f in fields(ReconstructOptions):
        assert f.name in params, f.name
        assert params[f.name].default == f.default, f.name


def test_a_bad_option_is_refused_naming_it_and_its_flag():
    with pytest.raises(BadInputError, match=r"resolution \(--resolution\).*16 to 1200.*got 8"):
        ReconstructOptions(resolution=8)
    with pytest.raises(BadInputError, match=r"epsilon \(--epsilon\)"):
        ReconstructOptions(epsilon=0.7)
    with pytest.raises(BadInputError, match=r"--max-iterations"):
        ReconstructOptions(max_iterations=0)
    with pytest.raises(BadInputError, match=r"--engine"):
        ReconstructOptions(engine="marching")
    with pytest.raises(BadInputError, match=r"--units"):
        ReconstructOptions(units="furlong")
    with pytest.raises(BadInputError, match=r"--up"):
        ReconstructOptions(up="sideways")
    with pytest.raises(BadInputError, match="not both"):
        ReconstructOptions(target_volume_cm3=10, weight_g=20, density_g_cm3=2)
    with pytest.raises(BadInputError, match="weight must be a positive number"):
        ReconstructOptions(weight_g=float("nan"), density_g_cm3=2)
    # Several at once, in one message.
    with pytest.raises(BadInputError) as info:
        ReconstructOptions(resolution=True, epsilon="x")
    assert "--resolution" in str(info.value) and "--epsilon" in str(info.value)


def test_the_bounds_and_the_target():
    assert ReconstructOptions(resolution=RESOLUTION_MIN).resolution == RESOLUTION_MIN
    assert ReconstructOptions(resolution=RESOLUTION_MAX).resolution == RESOLUTION_MAX
    import numpy as np

    assert ReconstructOptions(resolution=np.int64(100)).resolution == 100
    opts = ReconstructOptions(weight_g=300.0, density_g_cm3=2.0, up="Y")
    assert opts.target_cm3 == 150.0 and opts.up == "+y"
    assert not ReconstructOptions().has_target
    with pytest.raises(BadInputError, match="give a target volume"):
        ReconstructOptions(weight_g=3.0).target_cm3
    assert opts.replace(resolution=50).resolution == 50 and opts.replace(resolution=50).target_cm3 == 150.0
    with pytest.raises(BadInputError):
        opts.replace(resolution=5)


def test_the_grid_refuses_what_the_options_refuse():
    import numpy as np

    from vesselcgal.grid import Grid

    with pytest.raises(BadInputError, match=str(RESOLUTION_MIN)):
        Grid.around(np.zeros(3), np.ones(3), RESOLUTION_MIN - 1, 2)
