"""Seed 004's manoeuvres for the hydro-pneumatic truck, as the
:class:`suspkit.dynamics.maneuvers.Maneuver` schedules the 14-DOF models share.

The seed prints only the conditions (spec 7): 28 m/s initial speed, dry mu 0.9, wet
0.5, split mu 0.9 left / 0.5 right, 0.3 Hz high-passed roads at 30-110 km/h. The
steer amplitudes, brake levels and timings exist only in its figures; the values
chosen here are documented per builder and in docs/dynamics.md. Brake torques follow
eq. (5), split front / rear by the static axle loads, left = right. Steer ISO
(+ left); the seed's right-hand turns are negative.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.signal import butter, sosfiltfilt

from suspkit.dynamics.maneuvers import (
    MAX_DURATION_S,
    Maneuver,
    _table,
    check_duration_s,
    check_road_wheel_deg,
    check_speed_kmh,
    check_speed_m_s,
    iso8608_profile,
)
from suspkit.errors import SuspkitInputError
from suspkit.struts.truck import TruckParams
from suspkit.validation import check_number

HIGH_PASS_HZ = 0.3            # seed 004 3.3: road profiles high-passed at 0.3 Hz
ROAD_CLASSES = {"smooth": "A", "medium-rough": "B", "rough": "C"}   # assumption (spec 7.5)
STEER_RAMP_S = 0.5
BRAKE_EDGE_EXPONENT = 20.0    # b3 of eq. (5): flat-topped pulse, 0.3 s edges at b7 = 4 s


def brake_pulse(t_s, b1, b2=0.0, b3=BRAKE_EDGE_EXPONENT, b4=2.0, b5=None, b6=1.0, b7=4.0,
                b8=0.0):
    """Eq. (5): b1 {exp(-|b5 (t - b7/2)|^b3) - b2 exp(-|b6 (t - b8/2)|^b4)}, a flat-topped
    pulse of height b1 (N m) from 0 to b7 s (b5 = 2 / b7 by default) with a fade dip of
    relative depth b2 centred at b8 / 2 (absolute bases: spec 5, reconstructed)."""
    t = np.asarray(t_s, dtype=float)
    b5 = 2.0 / b7 if b5 is None else b5
    return b1 * (np.exp(-np.abs(b5 * (t - b7 / 2.0)) ** b3)
                 - b2 * np.exp(-np.abs(b6 * (t - b8 / 2.0)) ** b4))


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


def _braking(name, truck, *, speed_m_s, steer_deg, decel_g, mu, t_brake_s, brake_s,
             duration_s, description) -> Maneuver:
    check_speed_m_s(speed_m_s)
    check_road_wheel_deg(steer_deg, "steer_deg")
    check_duration_s(duration_s)
    for key, value in (("t_brake_s", t_brake_s), ("brake_s", brake_s)):
        check_number(value, key=key, low=0.0, high=MAX_DURATION_S, unit=" s")
    for value in np.atleast_1d(mu):
        check_number(float(value), key="mu", low=0.05, high=2.0)
    times = np.unique(np.concatenate([
        [0.0, 0.2, 0.2 + STEER_RAMP_S], t_brake_s + np.linspace(0.0, brake_s, 161),
        [duration_s]]))
    steer = np.interp(times, [0.0, 0.2, 0.2 + STEER_RAMP_S], [0.0, 0.0, math.radians(steer_deg)])
    level = brake_pulse(times - t_brake_s, 1.0, b7=brake_s) * (times >= t_brake_s)
    torque = np.outer(level, _axle_torques(truck, decel_g))
    t, s = _table(times, steer=steer, brake=torque, mu=np.broadcast_to(mu, (times.size, 4)))
    return Maneuver(name, duration_s, speed_m_s, t, s, stop_speed_m_s=0.5,
                    max_step_s=0.005, description=description,
                    settings={"speed_m_s": speed_m_s, "steer_deg": steer_deg,
                              "decel_g": decel_g, "t_brake_s": t_brake_s})


def braking_in_turn(truck: TruckParams, *, mu=0.9, speed_m_s=28.0, steer_deg=-1.0,
                    decel_g=0.3, t_brake_s=2.0, brake_s=4.0, duration_s=5.0) -> Maneuver:
    """Seed 004 7.3 (Figs 3, 8-10, 17): a steer ramp-step to ``steer_deg`` (road wheel,
    0.5 s from 0.2 s; -1 deg: a right turn of 0.27 g at 28 m/s) then an eq. (5)
    brake pulse from ``t_brake_s`` for ``decel_g`` on road friction ``mu`` (dry 0.9,
    wet 0.5), no drive torque."""
    return _braking("braking_in_turn", truck, speed_m_s=speed_m_s, steer_deg=steer_deg,
                    decel_g=decel_g, mu=np.full(4, mu), t_brake_s=t_brake_s, brake_s=brake_s,
                    duration_s=duration_s, description=f"braking in a turn, mu {mu:g}")


def split_mu_braking(truck: TruckParams, *, mu_left=0.9, mu_right=0.5, speed_m_s=28.0,
                     decel_g=0.5, t_brake_s=0.5, brake_s=4.0, duration_s=4.0) -> Maneuver:
    """Seed 004 7.4 (Figs 4, 11, 12, 18): straight-line braking with the left tires on
    ``mu_left`` and the right on ``mu_right``, steering fixed, open loop."""
    return _braking("split_mu", truck, speed_m_s=speed_m_s, steer_deg=0.0, decel_g=decel_g,
                    mu=np.array([mu_left, mu_right, mu_left, mu_right]), t_brake_s=t_brake_s,
                    brake_s=brake_s, duration_s=duration_s,
                    description=f"split-mu braking {mu_left:g}/{mu_right:g}")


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


BUILDERS = {"braking-in-turn": braking_in_turn, "split-mu": split_mu_braking,
            "steady-turn": steady_turn, "ride": ride}
