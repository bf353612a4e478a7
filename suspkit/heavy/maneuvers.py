"""Seed 003's manoeuvres for the heavy-vehicle model, as :class:`Maneuver` schedules.

- :func:`sine_slalom`: the paper's slalom (section 3.1; spec 8.1 default): open-loop
  sinusoidal road-wheel steer ``delta0 sin(pi V t / d)`` over three cone gaps (four
  cones, d = 40 m), then straight; 8 deg, speed held.
- :func:`crosswind`: the crosswind input the paper announces but does not run
  (spec 8.3): straight running, steer fixed (open loop, as ISO 12021-1), a lateral
  wind rising over ``rise_s`` (1 - cos), held for ``gust_s``, then falling.

Both return a :class:`WindManeuver` (a Maneuver with a wind table); any other
manoeuvre of :mod:`suspkit.dynamics.maneuvers` except the rough road runs too.
ISO signs: steer + = left, wind + = blowing towards the left (from the right).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from suspkit.dynamics.maneuvers import (
    BUILDERS,
    NEEDS_PARAMS,
    Maneuver,
    Steering,
    _duration,
    _held,
    _settings,
    _speed,
    _table,
    build_maneuver,
)
from suspkit.errors import SuspkitInputError

WIND_LIMIT_M_S = 60.0
SAMPLES_PER_GAP = 80


@dataclass(frozen=True)
class WindManeuver(Maneuver):
    """A manoeuvre with a lateral wind ``wind`` (K, 2) [t s, w m/s] (ISO: + blowing
    towards the vehicle's left); empty: still air."""

    wind: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))


def sine_slalom(steering: Steering, *, speed_kmh=60.0, steer_deg=None, hand_wheel_deg=None,
                cone_spacing_m=40.0, cones=4, t_start_s=0.5, settle_s=3.0,
                hold_speed=True) -> WindManeuver:
    """Seed 003's slalom: ``cones`` cones ``cone_spacing_m`` apart passed by an open-loop
    sine of the road-wheel steer, half a period per gap at the held speed, first to the
    left; default 8 deg at the road wheel (the paper's front steer angle)."""
    if steer_deg is None and hand_wheel_deg is None:
        steer_deg = 8.0
    delta = steering.road_wheel_rad(steer_deg, hand_wheel_deg, 0.0)
    if not (math.isfinite(cone_spacing_m) and 5.0 <= cone_spacing_m <= 500.0):
        raise SuspkitInputError(f"cone spacing {cone_spacing_m} m is outside 5..500 m",
                                key="cone_spacing_m")
    if not (isinstance(cones, int) and 2 <= cones <= 50):
        raise SuspkitInputError(f"cones {cones!r} must be a whole number 2..50", key="cones")
    v = _speed(speed_kmh)
    gaps = cones - 1
    run_s = gaps * cone_spacing_m / v
    tau = np.linspace(0.0, run_s, gaps * SAMPLES_PER_GAP + 1)
    end = _duration(t_start_s + run_s + settle_s)
    times = np.concatenate([[0.0], t_start_s + tau, [end]])
    steer = np.concatenate([[0.0], delta * np.sin(np.pi * v * tau / cone_spacing_m), [0.0]])
    t, s = _table(times, steer=steer, speed=_held(v, hold_speed))
    return WindManeuver("sine_slalom", end, v, t, s,
                        description=f"slalom {cones} cones {cone_spacing_m:g} m, "
                                    f"{math.degrees(delta):.1f} deg sine steer at "
                                    f"{speed_kmh:g} km/h", settings=_settings(locals()))


def crosswind(steering: Steering, *, speed_kmh=80.0, wind_m_s=20.0, t_start_s=1.0,
              rise_s=0.5, gust_s=3.0, duration_s=8.0, hold_speed=True) -> WindManeuver:
    """Straight running with the steer fixed at zero into a crosswind of ``wind_m_s``
    (+ from the right, blowing to the left), rising and falling as 1 - cos over
    ``rise_s``, held for ``gust_s``."""
    if not (math.isfinite(wind_m_s) and abs(wind_m_s) <= WIND_LIMIT_M_S):
        raise SuspkitInputError(f"wind {wind_m_s} m/s is outside +-{WIND_LIMIT_M_S:g} m/s",
                                key="wind_m_s")
    if not (math.isfinite(rise_s) and rise_s > 0.0 and math.isfinite(gust_s) and gust_s >= 0.0):
        raise SuspkitInputError("rise_s must be > 0 and gust_s >= 0", key="rise_s")
    v = _speed(speed_kmh)
    end = _duration(duration_s)
    ramp = np.linspace(0.0, 1.0, 21)
    shape = 0.5 * (1.0 - np.cos(np.pi * ramp))
    t1 = t_start_s + rise_s + gust_s
    wt = np.concatenate([[0.0], t_start_s + rise_s * ramp, t1 + rise_s * ramp, [max(end, t1
                                                                                    + rise_s)]])
    wv = np.concatenate([[0.0], wind_m_s * shape, wind_m_s * shape[::-1], [0.0]])
    t, s = _table([0.0, end], speed=_held(v, hold_speed))
    return WindManeuver("crosswind", end, v, t, s, wind=np.column_stack([wt, wv]),
                        description=f"crosswind {wind_m_s:g} m/s at {speed_kmh:g} km/h",
                        settings=_settings(locals()))


HEAVY_BUILDERS = {"sine_slalom": sine_slalom, "crosswind": crosswind}
UNSUPPORTED = ("rough_road",)     # no vertical road input in the 6-DOF model


def build_heavy_maneuver(name: str, steering_ratio: float | None, proxy_row: np.ndarray,
                         **options) -> Maneuver:
    """``name`` from :data:`HEAVY_BUILDERS` or the 14-DOF builders (braking ones get
    ``proxy_row``, a 14-DOF row with this vehicle's mass, shares and wheel radius)."""
    key = name.replace("-", "_").lower()
    if key in UNSUPPORTED:
        raise SuspkitInputError(f"{name!r} needs a road input the 6-DOF heavy-vehicle "
                                "model does not have", key="maneuver")
    if key not in HEAVY_BUILDERS:
        if key not in BUILDERS:
            known = [k.replace("_", "-") for k in (*HEAVY_BUILDERS, *BUILDERS)
                     if k not in UNSUPPORTED]
            raise SuspkitInputError(f"unknown manoeuvre {name!r} (known: {', '.join(known)})",
                                    key="maneuver")
        return build_maneuver(key, steering_ratio, proxy_row if key in NEEDS_PARAMS else None,
                              **options)
    try:
        return HEAVY_BUILDERS[key](Steering(steering_ratio), **options)
    except TypeError as err:
        raise SuspkitInputError(f"option not accepted by {key}: {err}", key="maneuver") from None
