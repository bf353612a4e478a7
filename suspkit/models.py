"""Vehicle-dynamics model registry: a model name (``model = "..."`` in a vehicle file,
``suspkit simulate --model``) -> the function that runs it on a vehicle file.

Every model registers one entry: its runner as ``"module:function"`` (imported only
when a run asks for it, so that reading the registry loads no numba code), the model
options it takes and, for a model with a file layout of its own, the loader of that
file (default :func:`suspkit.vehicle.load_vehicle`). A runner is called as
``runner(vehicle, maneuver, inputs, mu=..., options=...)`` (``vehicle``: what the
loader returned) and returns a
:class:`suspkit.dynamics.results.SimulationResult` whose ``meta`` has ``notes`` and
``tire_source``; ``inputs`` are the manoeuvre's keyword options (``speed_kmh`` ...),
``options`` the model's (names in ``entry.options``).
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from suspkit.errors import SuspkitInputError

DEFAULT_MODEL = "ghike-shim-14dof"
VEHICLE_LOADER = "suspkit.vehicle:load_vehicle"


def _function(target: str) -> Callable:
    module, _, function = target.partition(":")
    return getattr(importlib.import_module(module), function)


@dataclass(frozen=True)
class ModelEntry:
    """One registered model: ``runner`` "module:function"; ``options`` the option names
    (with their defaults) the runner takes; ``fixed`` options the name itself sets (one
    runner can serve several names, e.g. M1 and M2); ``loader`` "module:function" that
    reads the model's file."""

    name: str
    description: str
    runner: str
    options: dict
    fixed: dict
    loader: str = VEHICLE_LOADER

    def read(self, path):
        """The model's input read from the file ``path`` (its loader)."""
        return _function(self.loader)(path)

    def run(self, vehicle, maneuver: str, inputs: dict, *, mu: float = 1.0,
            options: dict | None = None):
        """Run ``maneuver`` on ``vehicle``; ``options`` other than this model's raise."""
        given = dict(options or {})
        unknown = [k for k in given if k not in self.options]
        if unknown:
            raise SuspkitInputError(f"option {', '.join(unknown)} does not apply to model "
                                    f"{self.name!r} (its options: "
                                    f"{', '.join(self.options) or 'none'})", key="model")
        return _function(self.runner)(vehicle, maneuver, inputs, mu=mu,
                                      options={**self.options, **given, **self.fixed})


REGISTRY: dict[str, ModelEntry] = {}


def register(name: str, runner: str, description: str, *, options: dict | None = None,
             fixed: dict | None = None, loader: str = VEHICLE_LOADER) -> None:
    """Add (or replace) the model ``name``."""
    REGISTRY[name] = ModelEntry(name, description, runner, dict(options or {}),
                                dict(fixed or {}), loader)


def get(name: str) -> ModelEntry:
    if name not in REGISTRY:
        raise SuspkitInputError(f"unknown model {name!r} (known: {', '.join(REGISTRY)})",
                                key="model")
    return REGISTRY[name]


def resolve(vehicle, requested: str | None = None) -> ModelEntry:
    """The model to run: ``requested`` (e.g. ``--model``), else the vehicle file's
    ``model``, else :data:`DEFAULT_MODEL`."""
    name = requested or getattr(vehicle, "model", None) or DEFAULT_MODEL
    try:
        return get(name)
    except SuspkitInputError as err:
        source = None if requested else getattr(vehicle, "source", None)
        raise SuspkitInputError(str(err).removeprefix("model: "), source=source,
                                key="model") from None


def resolve_file(path, requested: str | None = None) -> ModelEntry:
    """The model of the file ``path``: ``requested``, else the file's top-level ``model``
    (read before the file is loaded, since the model's loader reads it), else the
    default; an unknown name is an error naming the file and key."""
    from suspkit.hardpoints import read_toml

    if requested:
        return get(requested)
    name = read_toml(Path(path)).get("model") or DEFAULT_MODEL
    if not isinstance(name, str):
        raise SuspkitInputError("must be a model name (a string)", source=str(path),
                                key="model")
    try:
        return get(name)
    except SuspkitInputError as err:
        raise SuspkitInputError(str(err).removeprefix("model: "), source=str(path),
                                key="model") from None


def simulate_vehicle(vehicle, maneuver: str, *, model: str | None = None, mu: float = 1.0,
                     options: dict | None = None, **inputs):
    """Run ``maneuver`` (manoeuvre keyword options as ``inputs``) with the vehicle's model
    (or ``model``); returns the model's SimulationResult."""
    return resolve(vehicle, model).run(vehicle, maneuver, inputs, mu=mu, options=options)


register(DEFAULT_MODEL, "suspkit.dynamics.run:run_vehicle",
         "Ghike & Shim 14-DOF roll model (seed 000), from the design chain",
         options={"variant": "1", "gyroscopic": False, "relaxation": False,
                  "kinematics_table": False, "tire_camber": False})
_HEAVY_OPTIONS = {"partners": True, "coriolis_exact": False, "pitch_gravity": "printed",
                  "slip_reference": "G"}
register("heavy-6dof-m1", "suspkit.heavy.run:run_vehicle",
         "Abbassi et al. 6-DOF heavy vehicle (seed 003), M1: sprung, unsprung and "
         "whole-vehicle CGs", options=_HEAVY_OPTIONS, fixed={"form": "M1"})
register("heavy-6dof-m2", "suspkit.heavy.run:run_vehicle",
         "Abbassi et al. 6-DOF heavy vehicle (seed 003), M2: one CG, the whole vehicle "
         "one rigid body on the springs (spec reading R2)", options=_HEAVY_OPTIONS,
         fixed={"form": "M2", "m2_reading": "rigid"})
register("heavy-6dof-m2-literal", "suspkit.heavy.run:run_vehicle",
         "Abbassi et al. 6-DOF heavy vehicle (seed 003), M2 as eq 9 prints it (spec "
         "reading R1: M_s with h_p -> h)", options=_HEAVY_OPTIONS,
         fixed={"form": "M2", "m2_reading": "literal"})
register("hydropneumatic-14dof", "suspkit.hydropneumatic.run:run",
         "Cao, Rakheja & Su 14-DOF two-axle truck on hydro-pneumatic struts and circuits "
         "(seed 004; U1, U1bar, C1-C3, C1r)",
         options={"configuration": None, "inertia_groups": "as_printed",
                  "axle_roll_center_moment": True, "differential_lateral": True,
                  "roll_axis_slip": False},
         loader="suspkit.hydropneumatic.truck:load_truck")
