"""Run the hydro-pneumatic truck on a named manoeuvre: the entry point for
``suspkit simulate`` (model ``hydropneumatic-14dof``) and the Python API."""

from __future__ import annotations

from dataclasses import fields
from pathlib import Path

from suspkit.dynamics.maneuvers import check_speed_kmh, with_friction
from suspkit.dynamics.results import SimulationResult
from suspkit.errors import SuspkitInputError
from suspkit.hydropneumatic import maneuvers as hm
from suspkit.hydropneumatic.simulate import HydroOptions, simulate, simulate_fixed
from suspkit.hydropneumatic.truck import TruckParams, load_truck
from suspkit.struts.circuit import CONFIGURATIONS

MANEUVERS = tuple(hm.BUILDERS)
OPTIONS = {"configuration": None, **{f.name: f.default for f in fields(HydroOptions)}}
NOTES = ("Seed 004 (Cao, Rakheja & Su) 14-DOF solid-axle truck; manoeuvre amplitudes and "
         "the vehicle are the spec's choices (docs/dynamics.md), not the paper's data")


def run(truck: TruckParams | str | Path, maneuver: str, inputs: dict | None = None, *,
        mu: float = 1.0, options: dict | None = None) -> SimulationResult:
    """``maneuver`` (braking-in-turn, split-mu, steady-turn, ride) with the builder's
    keyword ``inputs`` (``speed_kmh`` is accepted for the m/s builders); ``mu`` scales
    every tire's road friction (the builders' own mu: dry 0.9); ``options``:
    ``configuration`` (overrides the file's) and the :class:`HydroOptions` fields."""
    truck = truck if isinstance(truck, TruckParams) else load_truck(truck)
    options = dict(options or {})
    unknown = set(options) - set(OPTIONS)
    if unknown:
        raise SuspkitInputError(f"unknown option(s) {sorted(unknown)} (known: "
                                f"{', '.join(OPTIONS)})", key="model")
    config = options.pop("configuration", None)
    if config is not None:
        if config not in CONFIGURATIONS:
            raise SuspkitInputError(f"unknown circuit configuration {config!r} (known: "
                                    f"{', '.join(CONFIGURATIONS)})", key="configuration")
        truck = truck.with_configuration(config)
        truck.build_circuit()
    key = maneuver.replace("_", "-").lower()
    if key == "rough-road":
        key = "ride"
    if key not in hm.BUILDERS:
        raise SuspkitInputError(f"manoeuvre {maneuver!r} is not offered by "
                                f"hydropneumatic-14dof (known: {', '.join(MANEUVERS)})",
                                key="maneuver")
    given = {k: v for k, v in (inputs or {}).items() if v is not None}
    if key != "ride" and "speed_kmh" in given:
        given["speed_m_s"] = check_speed_kmh(given.pop("speed_kmh"))
    if key == "ride" and "road_class" in given:
        given["road"] = given.pop("road_class")
    try:
        m = hm.BUILDERS[key](truck, **given)
    except TypeError as err:
        raise SuspkitInputError(f"option not accepted by {key}: {err}", key="maneuver") from None
    if mu != 1.0:
        m = with_friction(m, mu)
    opts = HydroOptions(**options)
    result = simulate_fixed(truck, m, opts)[0] if key == "ride" else simulate(truck, m, opts)
    result.meta["notes"] = NOTES
    result.meta["tire_source"] = ("spec fixture tires: MF shape of suspkit's default set with "
                                  "C_s = 10 Fz, C_alpha = 6 Fz / rad, peak mu Fz")
    return result
