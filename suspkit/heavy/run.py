"""The heavy-vehicle model's runner for :mod:`suspkit.models` (names heavy-6dof-m1,
heavy-6dof-m2, heavy-6dof-m2-literal)."""

from __future__ import annotations

from suspkit.dynamics.maneuvers import with_friction
from suspkit.heavy.maneuvers import build_heavy_maneuver
from suspkit.heavy.model import proxy_row
from suspkit.heavy.params import heavy_params_from_vehicle
from suspkit.heavy.simulate import HeavyOptions, simulate_heavy


def run_vehicle(vehicle, maneuver: str, inputs: dict, *, mu: float = 1.0,
                options: dict | None = None):
    """One :func:`simulate_heavy` run of ``maneuver`` on the vehicle file's truck."""
    params = heavy_params_from_vehicle(vehicle)
    opts = HeavyOptions(**(options or {}))
    man = build_heavy_maneuver(maneuver, params.steering_ratio, proxy_row(opts.packed(params)),
                               **inputs)
    if mu != 1.0:
        man = with_friction(man, mu)
    result = simulate_heavy(params, man, opts)
    form = opts.form if opts.form == "M1" else f"M2 {opts.m2_reading}"
    result.meta["description"] = f"{man.description}, {form}"
    result.meta["notes"] = params.meta["notes"]
    result.meta["tire_source"] = params.meta["tire_source"]
    result.meta["warnings"] = params.meta.get("warnings", [])
    return result
