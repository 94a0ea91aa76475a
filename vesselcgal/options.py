"""The options of a reconstruction, each declared once: its default, its check, its help, its flag, its column.

:class:`ReconstructOptions` is the one value :func:`vesselcgal.reconstruct`,
:func:`vesselcgal.pipeline.check_inputs`, the density sensitivity, the batch
rows and the command line pass along. Each field's metadata gives the help
text, the command-line flag (``cli``) and the batch manifest's column
(``manifest``); :func:`add_cli_options` makes the flags from it and
``tests/test_options.py`` holds the three together, so an option added here
reaches the command line and the manifest, and one added there fails the test.
"""

from __future__ import annotations

import argparse
import math
import numbers
from dataclasses import MISSING, asdict, dataclass, field, fields, replace
from typing import Any

from .errors import BadInputError

__all__ = ["ENGINES", "RESOLUTION_MAX", "RESOLUTION_MIN", "TARGET_FIELDS", "THICKNESS_MODELS", "UNITS_TO_MM",
           "UP_AXES", "ReconstructOptions", "add_cli_options", "normalised_up", "option_fields", "options_from_args",
           "parse_wall_thickness"]

#: The engines: the paper-faithful voxel reference and the CGAL engine (the default).
ENGINES = ("voxel", "cgal")
#: Cells along the longest side: fewer cannot resolve a wall; more outgrow any machine's memory.
RESOLUTION_MIN, RESOLUTION_MAX = 16, 1200
#: Millimetres per unit of the input meshes.
UNITS_TO_MM = {"mm": 1.0, "cm": 10.0, "m": 1000.0, "in": 25.4}
#: The axes a vessel may stand on (its mouth facing that way).
UP_AXES = ("+z", "-z", "+x", "-x", "+y", "-y")
#: The fields that give the target V_t (a volume, or weight and density).
TARGET_FIELDS = ("target_volume_cm3", "weight_g", "density_g_cm3")
#: The wall-thickness models (see vesselcgal.stages.thickness): the paper's one offset, and a fitted profile.
THICKNESS_MODELS = ("uniform", "fitted")
#: The measurements the fitted model takes (mm).
MEASUREMENT_FIELDS = ("base_thickness_mm", "wall_thickness", "inner_depth_mm")


def parse_wall_thickness(value: Any) -> tuple[tuple[float, float], ...]:
    """Wall measurements as ((height_mm, thickness_mm), ...) sorted by height.

    ``value``: ``"Z:MM[,Z:MM...]"`` (``;`` also separates, for a CSV cell), or pairs.

    Raises
    ------
    BadInputError
        Naming the piece that is not a height >= 0 and a thickness > 0.
    """
    if value is None:
        return ()
    pieces = str(value).replace(";", ",").split(",") if isinstance(value, str) else [
        f"{p[0]}:{p[1]}" if isinstance(p, (tuple, list)) and len(p) == 2 else repr(p) for p in value]
    out = []
    for piece in (p for p in pieces if p.strip()):
        z, sep, t = piece.partition(":")
        zf, tf = (_number(z), _number(t)) if sep else (None, None)
        if zf is None or tf is None or zf < 0 or tf <= 0:
            raise BadInputError(f"wall thickness (--wall-thickness) must be HEIGHT:MM pairs, e.g. 20:4.5,60:3.8 "
                                f"(mm; the height above the vessel's lowest point >= 0, the thickness > 0); "
                                f"got {piece.strip()!r}")
        out.append((zf, tf))
    return tuple(sorted(out))


def normalised_up(up: Any) -> str:
    """``up`` as one of :data:`UP_AXES` (case-insensitive, a missing sign is ``+``).

    Raises
    ------
    BadInputError
        When ``up`` names no axis.
    """
    key = up.strip().lower() if isinstance(up, str) else None
    if key is not None and len(key) == 1:
        key = "+" + key
    if key not in UP_AXES:
        raise BadInputError(f"up axis must be one of {', '.join(UP_AXES)}; got {up!r}")
    return key


def _option(default: Any, help: str, *, cli: str | None = None, manifest: str | None = None) -> Any:
    return field(default=default, metadata={"help": help, "cli": cli, "manifest": manifest})


def _number(value: Any) -> float | None:
    """``value`` as a finite float, or None (also for booleans, which are no numbers of grams)."""
    if isinstance(value, bool):
        return None
    try:
        v = float(value)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def _whole(value: Any) -> bool:
    """Whether ``value`` is a whole number (numpy's too), not a boolean."""
    return isinstance(value, numbers.Integral) and not isinstance(value, bool)


@dataclass(frozen=True)
class ReconstructOptions:
    """Everything a reconstruction is asked, checked when made (the message names the option and the fix).

    Attributes
    ----------
    target_volume_cm3, weight_g, density_g_cm3 : float, optional
        V_t directly, or weight / density (Eq. 1 of the paper); one or the other.
    resolution : int
        r, cells along the longest side of S's bounding box (16-1200).
    epsilon : float
        ε, the relative volume tolerance, in (0, 0.5).
    engine : {"cgal", "voxel"}
    units : {"mm", "cm", "m", "in"}
        Units of the input meshes.
    up : str
        The axis the vessel stands on, e.g. "+z" or "-y".
    repair : bool
        Whether S's and E's self-crossing faces are repaired before the build.
    max_iterations : int
        Most full builds of the solver.
    trust_up : bool
        Go on although the main opening faces more than 75° away from ``up``.
    thickness_model : {"uniform", "fitted"}, optional
        The wall-thickness model (:mod:`vesselcgal.stages.thickness`); default
        ``uniform`` (the paper's one offset k), ``fitted`` when a measurement is given.
    base_thickness_mm, inner_depth_mm : float, optional
        The floor's thickness at the centre along up; the depth from the rim plane to the floor (mm).
    wall_thickness : tuple of (height_mm, thickness_mm), optional
        The wall's thickness at heights above the vessel's lowest point (also ``"Z:MM,Z:MM"``).
    """

    target_volume_cm3: float | None = _option(None, "material volume in cm³", cli="--target-volume",
                                              manifest="target_volume")
    weight_g: float | None = _option(None, "weight in g", cli="--weight", manifest="weight")
    density_g_cm3: float | None = _option(None, "material density in g/cm³", cli="--density", manifest="density")
    resolution: int = _option(300, "cells along the longest side", cli="--resolution", manifest="resolution")
    epsilon: float = _option(1e-4, "relative volume tolerance", cli="--epsilon", manifest="epsilon")
    engine: str = _option("cgal", "reconstruction engine", cli="--engine")
    units: str = _option("mm", "units of the input meshes: mm, cm, m, in", cli="--units", manifest="units")
    up: str = _option("+z", "up axis of the inputs", cli="--up", manifest="up")
    repair: bool = _option(True, "keep S's and E's self-crossing faces as scanned (they pass into the output, which "
                           "is then invalid) instead of repairing them locally", cli="--no-repair")
    max_iterations: int = _option(30, "most full builds the solver may make (the cgal engine needs 2-3, at most 5)",
                                  cli="--max-iterations")
    trust_up: bool = _option(False, "go on although the main opening faces more than 75° away from --up (by default "
                             "that stops with exit 2: no capacity would be meaningful)", cli="--trust-up")
    thickness_model: str | None = _option(None, "wall-thickness model: uniform (the paper's one offset) or fitted (a "
                                          "profile fitted to the rim, the scanned inside and the measurements); "
                                          "uniform unless a measurement is given", cli="--thickness-model",
                                          manifest="thickness_model")
    base_thickness_mm: float | None = _option(None, "measured thickness of the floor at the centre, along the up "
                                              "axis, in mm", cli="--base-thickness", manifest="base_thickness")
    wall_thickness: tuple | None = _option(None, "measured wall thickness HEIGHT:MM[,HEIGHT:MM...] in mm, the height "
                                           "above the vessel's lowest point", cli="--wall-thickness",
                                           manifest="wall_thickness")
    inner_depth_mm: float | None = _option(None, "measured depth from the rim plane to the floor at the centre, in "
                                           "mm", cli="--inner-depth", manifest="inner_depth")

    def __post_init__(self) -> None:
        problems = self.problems()
        if problems:
            raise BadInputError("; ".join(problems))
        object.__setattr__(self, "up", normalised_up(self.up))
        object.__setattr__(self, "resolution", int(self.resolution))
        object.__setattr__(self, "epsilon", float(self.epsilon))
        object.__setattr__(self, "max_iterations", int(self.max_iterations))
        object.__setattr__(self, "wall_thickness", parse_wall_thickness(self.wall_thickness) or None)
        for name in ("base_thickness_mm", "inner_depth_mm"):
            if getattr(self, name) is not None:
                object.__setattr__(self, name, float(getattr(self, name)))

    def problems(self) -> list[str]:
        """What is wrong with these options, one sentence each naming the option and the fix (empty: nothing)."""
        out = []
        if self.engine not in ENGINES:
            out.append(f"engine (--engine) must be one of {', '.join(ENGINES)}, got {self.engine!r}")
        if not (_whole(self.resolution) and RESOLUTION_MIN <= self.resolution <= RESOLUTION_MAX):
            out.append(f"resolution (--resolution) must be a whole number of cells from {RESOLUTION_MIN} to "
                       f"{RESOLUTION_MAX}, got {self.resolution!r}")
        eps = _number(self.epsilon)
        if eps is None or not 0 < eps < 0.5:
            out.append(f"epsilon (--epsilon) must be a relative tolerance in (0, 0.5), e.g. 1e-4, got {self.epsilon!r}")
        if self.units not in UNITS_TO_MM:
            out.append(f"unknown units {self.units!r} (--units); use one of {', '.join(UNITS_TO_MM)}")
        try:
            normalised_up(self.up)
        except BadInputError as exc:
            out.append(f"{exc} (--up)")
        if not (_whole(self.max_iterations) and self.max_iterations >= 1):
            out.append(f"max_iterations (--max-iterations) must be at least 1, got {self.max_iterations!r}")
        for name in ("repair", "trust_up"):
            if not isinstance(getattr(self, name), bool):
                out.append(f"{name} must be True or False, got {getattr(self, name)!r}")
        out += self._target_problems()
        out += self._thickness_problems()
        return out

    def _thickness_problems(self) -> list[str]:
        out = []
        if self.thickness_model not in (None, *THICKNESS_MODELS):
            out.append(f"thickness model (--thickness-model) must be one of {', '.join(THICKNESS_MODELS)}, got "
                       f"{self.thickness_model!r}")
        for name, flag in (("base_thickness_mm", "--base-thickness"), ("inner_depth_mm", "--inner-depth")):
            value = getattr(self, name)
            if value is not None and not ((_number(value) or 0.0) > 0):
                out.append(f"{name} ({flag}) must be a positive number of mm, got {value!r}")
        try:
            parse_wall_thickness(self.wall_thickness)
        except BadInputError as exc:
            out.append(str(exc))
        if self.thickness_model == "uniform" and self.has_measurements:
            out.append("the uniform thickness model (--thickness-model uniform) uses no measurement: drop "
                       "--base-thickness / --wall-thickness / --inner-depth, or use --thickness-model fitted")
        return out

    @property
    def has_measurements(self) -> bool:
        """Whether a wall or floor measurement was given."""
        return any(getattr(self, name) not in (None, (), "") for name in MEASUREMENT_FIELDS)

    @property
    def thickness_model_name(self) -> str:
        """The model run: the one asked, else ``fitted`` with a measurement and ``uniform`` without."""
        if self.thickness_model is not None:
            return self.thickness_model
        return "fitted" if self.has_measurements else "uniform"

    def _target_problems(self) -> list[str]:
        given = {"target_volume_cm3": self.target_volume_cm3, "weight_g": self.weight_g,
                 "density_g_cm3": self.density_g_cm3}
        if self.target_volume_cm3 is not None and (self.weight_g is not None or self.density_g_cm3 is not None):
            return ["give either a target volume or weight and density, not both"]
        what = {"target_volume_cm3": "target volume must be a positive number of cm³",
                "weight_g": "weight must be a positive number of grams",
                "density_g_cm3": "density must be a positive number of g/cm³"}
        out = []
        for name, value in given.items():
            if value is not None and not ((_number(value) or 0.0) > 0):
                out.append(f"{what[name]}, got {value!r}")
        return out

    @property
    def has_target(self) -> bool:
        """Whether a target was given (a volume, or weight and density)."""
        return self.target_volume_cm3 is not None or (self.weight_g is not None and self.density_g_cm3 is not None)

    @property
    def target_cm3(self) -> float:
        """V_t = w / ρ (Eq. 1), or the given volume.

        Raises
        ------
        BadInputError
            When no target (or only a weight or only a density) was given.
        """
        if self.target_volume_cm3 is not None:
            return float(self.target_volume_cm3)
        if self.weight_g is None or self.density_g_cm3 is None:
            raise BadInputError("give a target volume (cm³) or both weight (g) and density (g/cm³)")
        v = float(self.weight_g) / float(self.density_g_cm3)
        if not (math.isfinite(v) and v > 0):
            raise BadInputError(f"target volume must be a positive number of cm³, got {v!r}")
        return v

    @property
    def mm_per_unit(self) -> float:
        """Millimetres per unit of the inputs."""
        return UNITS_TO_MM[self.units]

    def replace(self, **changes: Any) -> "ReconstructOptions":
        """These options with ``changes`` (checked again)."""
        return replace(self, **changes)

    def as_dict(self) -> dict:
        """JSON-ready, every field."""
        return asdict(self)

    @classmethod
    def defaults(cls) -> dict:
        """Each field's default."""
        return {f.name: f.default for f in fields(cls) if f.default is not MISSING}


def options_with(options: ReconstructOptions | None = None, **changes: Any) -> ReconstructOptions:
    """``options`` (default: the defaults) with ``changes`` (fields of :class:`ReconstructOptions`): how every
    entry point that takes both combines them."""
    base = options or ReconstructOptions()
    return base.replace(**changes) if changes else base


def option_fields(where: str) -> dict[str, Any]:
    """Field name → its flag (``where="cli"``) or manifest column (``where="manifest"``), where it has one."""
    return {f.name: f.metadata[where] for f in fields(ReconstructOptions) if f.metadata.get(where)}


def add_cli_options(p: argparse.ArgumentParser, *, exclude: tuple[str, ...] = (), **defaults: Any) -> None:
    """The flags of :class:`ReconstructOptions` (those it has), with its defaults and help.

    Parameters
    ----------
    p : argparse.ArgumentParser
    exclude : tuple of str
        Fields the command sets otherwise (e.g. sensitivity's density range).
    **defaults
        Other defaults for this command (e.g. ``resolution=150``).
    """
    target = None
    for f in fields(ReconstructOptions):
        flag = f.metadata["cli"]
        if not flag or f.name in exclude:
            continue
        default = defaults.get(f.name, f.default)
        helptext = f.metadata["help"]
        if isinstance(f.default, bool):
            # A flag that turns the default off (--no-repair) or on (--trust-up).
            p.add_argument(flag, dest=f.name, action="store_false" if default else "store_true", help=helptext)
            continue
        if f.name in TARGET_FIELDS:
            target = target or p.add_argument_group("target (weight and density, or volume)")
            target.add_argument(flag, dest=f.name, type=_positive_float, default=None, help=helptext)
            continue
        kind = {"resolution": int, "max_iterations": int, "epsilon": _positive_float,
                "base_thickness_mm": _positive_float, "inner_depth_mm": _positive_float}.get(f.name, str)
        extra = {"choices": list(ENGINES)} if f.name == "engine" else {}
        if f.name == "thickness_model":
            extra = {"choices": list(THICKNESS_MODELS)}
        p.add_argument(flag, dest=f.name, type=kind, default=default, help=helptext + ("" if default is None else f" (default {default})"), **extra)


def options_from_args(args: argparse.Namespace, **changes: Any) -> ReconstructOptions:
    """The :class:`ReconstructOptions` of parsed flags (those :func:`add_cli_options` made), with ``changes``."""
    given = {f.name: getattr(args, f.name) for f in fields(ReconstructOptions) if hasattr(args, f.name)}
    given.update(changes)
    return ReconstructOptions(**given)


def _positive_float(text: str) -> float:
    """argparse type: a finite number > 0."""
    v = _number(text)
    if v is None or not v > 0:
        raise argparse.ArgumentTypeError(f"must be a positive number, got {text!r}")
    return v
