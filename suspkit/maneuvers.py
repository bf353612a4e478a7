"""Standard manoeuvres in physical inputs, for :class:`suspkit.Simulation`.

Each function takes the manoeuvre's options as keywords (speed in km/h,
steer in deg at the road wheel ``steer_deg`` or the hand wheel
``hand_wheel_deg``, + = left, steer rate in deg/s, deceleration in g,
durations in s; defaults and profiles as
:mod:`suspkit.dynamics.maneuvers` documents them) and returns a
:class:`~suspkit.dynamics.maneuvers.ManeuverSpec`, which knows no vehicle:
the simulation resolves it against the one it runs (its steering ratio, its
masses and rolling radii for the brake torques)::

    import suspkit as sk
    sim = sk.Simulation(sk.load_vehicle("hardpoints/ghike_shim.toml"),
                        sk.maneuvers.step_steer(speed_kmh=80, steer_deg=2.0))
"""

from __future__ import annotations

import inspect

from suspkit.dynamics.maneuvers import BUILDERS, ManeuverSpec, physical_options

__all__ = ["ManeuverSpec", "by_name", *BUILDERS]


def by_name(name: str, **options) -> ManeuverSpec:
    """The manoeuvre ``name`` (``step-steer`` or ``step_steer``) with its options."""
    return ManeuverSpec.of(name, **options)


def _public(name: str):
    def make(**options) -> ManeuverSpec:
        return ManeuverSpec.of(name, **options)

    make.__name__ = make.__qualname__ = name
    make.__doc__ = BUILDERS[name].__doc__
    make.__signature__ = inspect.Signature(physical_options(name),
                                           return_annotation=ManeuverSpec)
    return make


step_steer = _public("step_steer")
ramp_steer = _public("ramp_steer")
j_turn = _public("j_turn")
fishhook = _public("fishhook")
sine_with_dwell = _public("sine_with_dwell")
double_lane_change = _public("double_lane_change")
slalom = _public("slalom")
constant_radius = _public("constant_radius")
braking_in_turn = _public("braking_in_turn")
split_mu = _public("split_mu")
rough_road = _public("rough_road")
straight = _public("straight")
sine_slalom = _public("sine_slalom")
crosswind = _public("crosswind")
