"""The 14-DOF model's runner for :mod:`suspkit.models`: a vehicle file and a manoeuvre
name in, a :class:`~suspkit.dynamics.results.SimulationResult` out."""

from __future__ import annotations

from suspkit.dynamics.integrate import simulate
from suspkit.dynamics.maneuvers import build_maneuver, with_friction
from suspkit.dynamics.model import ModelOptions
from suspkit.dynamics.params import pack
from suspkit.dynamics.vehicle_params import kinematics_tables, params_from_vehicle


def prepare(vehicle, maneuver: str, inputs: dict, *, mu: float = 1.0,
            options: dict | None = None):
    """(params, maneuver, ModelOptions, kinematics tables or None) of one run."""
    params = params_from_vehicle(vehicle)
    opts = ModelOptions(**(options or {}))
    kin = kinematics_tables(vehicle) if opts.kinematics_table else None
    man = build_maneuver(maneuver, params.steering_ratio, pack(params)[0], **inputs)
    if mu != 1.0:
        man = with_friction(man, mu)
    return params, man, opts, kin


def run_vehicle(vehicle, maneuver: str, inputs: dict, *, mu: float = 1.0,
                options: dict | None = None):
    """One ``simulate`` run; ``meta`` gains the parameter notes and tire source."""
    params, man, opts, kin = prepare(vehicle, maneuver, inputs, mu=mu, options=options)
    result = simulate(params, man, opts, kin=kin)
    result.meta["notes"] = params.meta["notes"]
    result.meta["tire_source"] = params.meta["tire_source"]
    return result
