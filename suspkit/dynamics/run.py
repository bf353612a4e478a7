"""The 14-DOF model's runner for :mod:`suspkit.models`: a vehicle file and a manoeuvre
name in, a :class:`~suspkit.dynamics.results.SimulationResult` out, through the public
:class:`~suspkit.dynamics.simulation.Simulation`."""

from __future__ import annotations

from suspkit.dynamics.maneuvers import ManeuverSpec
from suspkit.dynamics.simulation import Simulation


def run_vehicle(vehicle, maneuver: str, inputs: dict, *, mu: float = 1.0,
                options: dict | None = None):
    """One run; ``meta`` has the parameter notes and tire source."""
    spec = ManeuverSpec.of(maneuver, **inputs)
    if mu != 1.0:
        spec = spec.with_friction(mu)
    return Simulation(vehicle, spec, **(options or {})).run()
