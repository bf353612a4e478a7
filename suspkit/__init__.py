"""suspkit: suspension kinematics and vehicle design.

The public API, in one namespace (imported on first use, so ``import
suspkit`` stays fast)::

    import suspkit as sk
    corner = sk.load_corner("hardpoints/ecoprt_front.toml")
    bump = sk.bump_sweep(corner, travel_mm)          # SweepTable, mm / deg
    point = sk.design_point(corner)                  # DesignPoint
    car = sk.load_vehicle("hardpoints/ecoprt.toml")
    d = sk.design(car)                               # VehicleDesign
    sim = sk.Simulation(car, sk.maneuvers.step_steer(speed_kmh=50, steer_deg=2))
    res = sim.run(); res.to_csv("timeseries.csv"); res.plot("plots/")
"""

from __future__ import annotations

import importlib
import sys
import types

# public name -> module that defines it
_EXPORTS = {
    "load_corner": "suspkit.hardpoints", "Corner": "suspkit.hardpoints",
    "load_vehicle": "suspkit.vehicle", "Vehicle": "suspkit.vehicle",
    "bump_sweep": "suspkit.sweep", "roll_sweep": "suspkit.sweep",
    "steer_sweep": "suspkit.sweep", "grid_sweep": "suspkit.sweep",
    "design_point": "suspkit.sweep", "DesignPoint": "suspkit.point",
    "VehicleDesign": "suspkit.design.results",
    "design_points": "suspkit.design.kinematics",
    "Quantity": "suspkit.fields", "field": "suspkit.fields",
    "Simulation": "suspkit.simulation",
    "SimulationResult": "suspkit.dynamics.results",
    "ModelOptions": "suspkit.dynamics.model",
    "SuspkitInputError": "suspkit.errors",
}
# modules
_MODULES = {"maneuvers", "units", "fields", "models"}

__all__ = sorted([*_EXPORTS, *_MODULES, "design"])


class _Design:
    """``sk.design``: called, :func:`suspkit.vehicle_design.design` (the design chain
    with the axles' compliance steer, the layer above ``suspkit.design`` and
    ``suspkit.loads``); its attributes are the package ``suspkit.design``'s
    (``sk.design.results`` ..., and ``import suspkit.design.chain as chain``)."""

    def __init__(self, package: types.ModuleType):
        self._package = package

    def __call__(self, vehicle, targets=None, *, size=True, points=None):
        from suspkit.vehicle_design import design

        return design(vehicle, targets, size=size, points=points)

    def __getattr__(self, name: str):
        return getattr(self._package, name)

    def __repr__(self) -> str:
        return "<suspkit.design: call it for a vehicle's design>"


class _Suspkit(types.ModuleType):
    """The package whose ``design`` is :class:`_Design`, also once ``suspkit.design`` is
    imported: the import system binds a subpackage on its parent, kept here."""

    @property
    def design(self) -> _Design:
        package = self.__dict__.get("_design_package")
        if package is None:
            package = importlib.import_module("suspkit.design")
        return _Design(self.__dict__.get("_design_package", package))

    @design.setter
    def design(self, package):
        self.__dict__["_design_package"] = package


def __getattr__(name: str):
    if name in _MODULES:
        return importlib.import_module(f"suspkit.{name}")
    if name in _EXPORTS:
        return getattr(importlib.import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module 'suspkit' has no attribute {name!r}")


def __dir__() -> list[str]:
    return __all__


sys.modules[__name__].__class__ = _Suspkit
