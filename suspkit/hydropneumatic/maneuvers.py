"""Seed 004's manoeuvres for the hydro-pneumatic truck, as the
:class:`suspkit.dynamics.maneuvers.Maneuver` schedules the 14-DOF models share:
braking in a turn and split-mu braking are the library's
(:func:`suspkit.dynamics.maneuvers.braking_in_turn`, ``split_mu_braking``) with
seed 004's values and the truck's brake torque split (:func:`braking`); the steady
turn and the ride (its high-passed roads) are the truck's own.

The seed prints only the conditions (spec 7): 28 m/s initial speed, dry mu 0.9, wet
0.5, split mu 0.9 left / 0.5 right, 0.3 Hz high-passed roads at 30-110 km/h. The
steer amplitudes, brake levels and timings exist only in its figures; the values
chosen here are documented per builder and in docs/dynamics.md. Brake torques follow
eq. (5), split front / rear by the static axle loads, left = right. Steer ISO
(+ left); the seed's right-hand turns are negative.
"""

from __future__ import annotations

import math
from dataclasses import replace
from functools import partial

import numpy as np
from scipy.signal import butter, sosfiltfilt

from suspkit.dynamics.maneuvers import (
    STEER_RAMP_S,
    Maneuver,
    _table,
    build_maneuver,
    check_duration_s,
    check_road_wheel_deg,
    check_speed_kmh,
    check_speed_m_s,
    iso8608_profile,
)
from suspkit.errors import SuspkitInputError
from suspkit.struts.truck import TruckParams

HIGH_PASS_HZ = 0.3            # seed 004 3.3: road profiles high-passed at 0.3 Hz
ROAD_CLASSES = {"smooth": "A", "medium-rough": "B", "rough": "C"}   # assumption (spec 7.5)


def _axle_torques(truck: TruckParams, decel_g: float) -> np.ndarray:
    """Per-wheel brake torque (N m) for ``decel_g`` of the sprung mass (the mass the
    seed's (1a) moves), split by the static axle loads."""
    if not math.isfinite(decel_g) or not 0.0 < decel_g <= 1.0:
        raise SuspkitInputError(f"deceleration {decel_g} g is outside 0..1 g", key="decel_g")
    g = truck.gravity_m_s2
    front = truck.front_axle_mass_kg * g + 2 * truck.static_strut_loads_N()[0]
    rear = truck.rear_axle_mass_kg * g + 2 * truck.static_strut_loads_N()[2]
    total = decel_g * g * truck.sprung_mass_kg * truck.rolling_radius_m
    share = np.array([front, front, rear, rear]) / (2 * (front + rear))
    return total * share


#: seed 004's values of the library's braking manoeuvres (spec 7.3, 7.4): 28 m/s
#: (100.8 km/h), a -1 deg road-wheel ramp-step (a right turn of 0.27 g) then 0.3 g on
#: dry road (mu 0.9), or 0.5 g on split mu 0.9 left / 0.5 right; eq. (5)'s
#: flat-topped brake pulse over 4 s, no speed hold, no drive torque
SEED004_OPTIONS = {
    "braking_in_turn": {"speed_kmh": 100.8, "steer_deg": -1.0, "decel_g": 0.3,
                        "t_brake_s": 2.0, "brake_s": 4.0, "duration_s": 5.0, "mu": 0.9,
                        "brake_pulse": "seed004", "hold_speed": False},
    "split_mu": {"speed_kmh": 100.8, "decel_g": 0.5, "mu_left": 0.9, "mu_right": 0.5,
                 "t_brake_s": 0.5, "brake_s": 4.0, "duration_s": 4.0,
                 "brake_pulse": "seed004"},
}
#: the truck's runs of them: 5 ms steps at most, stopped at 0.5 m/s
BRAKING_RUN = {"stop_speed_m_s": 0.5, "max_step_s": 0.005}


def braking(name: str, truck: TruckParams, **options) -> Maneuver:
    """The library's braking manoeuvre ``name`` (``braking_in_turn`` or ``split_mu``,
    :mod:`suspkit.dynamics.maneuvers`) for ``truck``: seed 004's values
    (:data:`SEED004_OPTIONS`) under the given ``options`` (speed in km/h, steer at the
    road wheel in deg, + = left), the brake torque split by the static axle loads
    (:func:`_axle_torques`)."""
    key = name.replace("-", "_")
    options = {**SEED004_OPTIONS[key], **options}
    man = build_maneuver(key, None, brakes=partial(_axle_torques, truck), **options)
    if key == "split_mu":                 # the truck's runs name their friction pair
        pair = f" {options['mu_left']:g}/{options['mu_right']:g}"
        man = replace(man, description=man.description + pair)
    return replace(man, **BRAKING_RUN)


def steady_turn(truck: TruckParams, *, speed_m_s=12.0, steer_deg=-4.0, duration_s=6.0,
                hold_speed=True) -> Maneuver:
    """Seed 004 7.1 (Fig. 6): constant road-wheel steer (ramped in over 0.5 s), the
    speed held by the rear drive torque (or coasting, as the seed's model)."""
    check_speed_m_s(speed_m_s)
    delta = math.radians(check_road_wheel_deg(steer_deg, "steer_deg"))
    t, s = _table([0.0, 0.2, 0.2 + STEER_RAMP_S, check_duration_s(duration_s)],
                  steer=[0.0, 0.0, delta, delta],
                  speed=speed_m_s if hold_speed else math.nan)
    return Maneuver("steady_turn", duration_s, speed_m_s, t, s, max_step_s=0.01,
                    description=f"steady turn {steer_deg:g} deg at {speed_m_s:g} m/s",
                    settings={"speed_m_s": speed_m_s, "steer_deg": steer_deg})


def ride_road(road: str, speed_kmh: float, length_m: float, *, track_m: float,
              seed: int = 0, spacing_m: float = 0.05) -> np.ndarray:
    """(K, 3) [distance m, z_left m, z_right m] road for the ride runs: ISO 8608 class
    of ``road`` (smooth A, medium-rough B, rough C, or a class letter), the two tracks
    ``track_m`` apart with an isotropic surface's coherence
    (:func:`suspkit.dynamics.maneuvers.iso8608_profile`), high-passed at 0.3 Hz at
    ``speed_kmh`` (2nd-order Butterworth, zero phase) as the seed's measured roads."""
    road_class = ROAD_CLASSES.get(road, road)
    profile = iso8608_profile(road_class, length_m, track_m=track_m, seed=seed,
                              spacing_m=spacing_m)
    cutoff = HIGH_PASS_HZ / (speed_kmh / 3.6)           # cycles per m
    sos = butter(2, cutoff, btype="highpass", fs=1.0 / spacing_m, output="sos")
    profile[:, 1:] = sosfiltfilt(sos, profile[:, 1:], axis=0)
    return profile


def ride(truck: TruckParams, *, road="smooth", speed_kmh=50.0, duration_s=10.0,
         seed=0) -> Maneuver:
    """Seed 004 7.5 (Figs 13-16, Table 2): straight run at held ``speed_kmh`` over
    :func:`ride_road` with the front track's spacing (the rear tires see the front
    tracks (l_f + l_r) / u later)."""
    v = check_speed_kmh(speed_kmh)
    t, s = _table([0.0, check_duration_s(duration_s)], speed=v)
    lead = truck.cg_to_front_axle_m + 5.0
    return Maneuver("rough_road", duration_s, v, t, s,
                    road=ride_road(road, speed_kmh, v * duration_s + lead + 20.0,
                                   track_m=2.0 * truck.front_half_track_m, seed=seed),
                    max_step_s=0.002, description=f"ride, {road} road at {speed_kmh:g} km/h",
                    settings={"road": road, "speed_kmh": speed_kmh, "seed": seed})


BUILDERS = {"braking-in-turn": partial(braking, "braking_in_turn"),
            "split-mu": partial(braking, "split_mu"),
            "steady-turn": steady_turn, "ride": ride}
