"""The vehicle models: the :class:`VehicleModel` protocol every model implements and the
registry of model objects a name picks (``model = "..."`` in a vehicle file,
``suspkit simulate --model``, ``sk.Simulation(..., model=...)``).

A model object says what it is and what applies to it (``name``, ``description``, its
``options`` and their defaults, the ``maneuvers`` it runs, whether it runs a ``batch``,
whether its ``setup`` takes a vehicle's design)
and does the model's part of a simulation; the harness around it is one for all
(:class:`suspkit.simulation.Simulation`, :mod:`suspkit.dynamics.harness`). Importing the
registry loads no compiled code: a model's kernels load on its first run.

Adding a model: one module implementing :class:`VehicleModel` (its compiled kernels
beside it) and one line in :data:`MODELS`; docs/architecture.md says how.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Protocol, runtime_checkable

from suspkit.dynamics.vehicle_model import GhikeShim14Dof
from suspkit.errors import SuspkitInputError
from suspkit.heavy.vehicle_model import MODELS as HEAVY_MODELS
from suspkit.hydropneumatic.vehicle_model import Hydropneumatic14Dof


@runtime_checkable
class VehicleModel(Protocol):
    """One vehicle model (module doc). ``setup`` turns what ``read`` returned (or a
    :class:`~suspkit.design.results.VehicleDesign`) into a
    :class:`~suspkit.dynamics.harness.ModelSetup` (the model's parameters; SI);
    ``model_options`` the option names and values given into the model's typed
    options (others raise :class:`~suspkit.errors.SuspkitInputError`); ``spec`` a
    manoeuvre name and its options into a checked manoeuvre, ``maneuver`` that into the
    input schedule for this setup; ``run`` one run, ``vary`` / ``run_batch`` a batch
    over one parameter field (a model without a batch raises in ``vary``); the
    results are :class:`~suspkit.dynamics.results.SimulationResult` for every model,
    the signals named by ``signal_names``, the state ``state_size`` long."""

    name: str
    description: str
    options: Mapping[str, object]
    batch: str | None
    takes_design: bool

    @property
    def maneuvers(self) -> tuple[str, ...]: ...

    def read(self, path: str | Path) -> object: ...

    def model_options(self, given: Mapping | None = None) -> object: ...

    def setup(self, source, options) -> object: ...

    def spec(self, name: str, inputs: Mapping) -> object: ...

    def maneuver(self, spec, setup, options) -> object: ...

    def run(self, setup, maneuver, options, **solver) -> object: ...

    def vary(self, setup, field: str, values) -> object: ...

    def run_batch(self, setup, maneuver, options, base, **solver) -> list: ...

    def state_size(self, setup) -> int: ...

    def signal_names(self, setup) -> tuple[str, ...]: ...


#: every model, the default first
MODELS: tuple[VehicleModel, ...] = (GhikeShim14Dof(), *HEAVY_MODELS, Hydropneumatic14Dof())
DEFAULT_MODEL = MODELS[0].name
REGISTRY: dict[str, VehicleModel] = {m.name: m for m in MODELS}


def register(model: VehicleModel) -> None:
    """Add (or replace) a model object under its ``name``."""
    if not isinstance(model, VehicleModel):
        raise TypeError(f"{model!r} does not implement VehicleModel")
    REGISTRY[model.name] = model


def get(model: str | VehicleModel) -> VehicleModel:
    """The model object of a name (or the object itself)."""
    if not isinstance(model, str):
        return model
    if model not in REGISTRY:
        raise SuspkitInputError(f"unknown model {model!r} (known: {', '.join(REGISTRY)})",
                                key="model")
    return REGISTRY[model]


def resolve(source, requested: str | VehicleModel | None = None) -> VehicleModel:
    """The model to run ``source`` with: ``requested``, else the vehicle's ``model``
    (a :class:`~suspkit.vehicle.Vehicle`'s or its design's), else :data:`DEFAULT_MODEL`."""
    vehicle = getattr(source, "inputs", source)
    name = requested or getattr(vehicle, "model", None) or DEFAULT_MODEL
    try:
        return get(name)
    except SuspkitInputError as err:
        where = None if requested else getattr(vehicle, "source", None)
        raise SuspkitInputError(str(err).removeprefix("model: "), source=where,
                                key="model") from None


def resolve_file(path, requested: str | None = None) -> VehicleModel:
    """The model of the file ``path``: ``requested``, else the file's top-level ``model``
    (read before the file is loaded, since the model reads it), else the default; an
    unknown name is an error naming the file and key."""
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
