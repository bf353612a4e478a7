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
    "Simulation": "suspkit.dynamics.simulation",
    "SimulationResult": "suspkit.dynamics.results",
    "ModelOptions": "suspkit.dynamics.model",
    "SuspkitInputError": "suspkit.errors",
}
# modules; ``design`` is the package suspkit.design, which called runs the chain
_MODULES = {"maneuvers", "units", "fields", "design"}

__all__ = sorted([*_EXPORTS, *_MODULES])


def __getattr__(name: str):
    if name in _MODULES:
        return importlib.import_module(f"suspkit.{name}")
    if name in _EXPORTS:
        return getattr(importlib.import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module 'suspkit' has no attribute {name!r}")


def __dir__() -> list[str]:
    return __all__
