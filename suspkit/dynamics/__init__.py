"""The 14-DOF vehicle model (seed 000) and the harness every model runs in
(:mod:`suspkit.dynamics.harness`): its parameters from the vehicle's design
(:func:`params_from_vehicle`, :func:`params_from_design`, :func:`kinematics_tables`);
the one simulation over every model is :class:`suspkit.Simulation`
(:mod:`suspkit.simulation`). Imported on first use (numba loads with it)."""

from __future__ import annotations

import importlib

_EXPORTS = {
    "SimulationResult": "suspkit.dynamics.results",
    "ModelOptions": "suspkit.dynamics.model",
    "ManeuverSpec": "suspkit.dynamics.maneuvers",
    "VehicleParams": "suspkit.dynamics.params", "AxleParams": "suspkit.dynamics.params",
    "params_from_vehicle": "suspkit.dynamics.vehicle_params",
    "params_from_design": "suspkit.dynamics.vehicle_params",
    "kinematics_tables": "suspkit.dynamics.vehicle_params",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str):
    if name in _EXPORTS:
        return getattr(importlib.import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module 'suspkit.dynamics' has no attribute {name!r}")


def __dir__() -> list[str]:
    return __all__
