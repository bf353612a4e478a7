"""The one manoeuvre library: input schedules for the vehicle models
(:mod:`suspkit.models`; each model says which of them it runs).

A :class:`Maneuver` is a piecewise-linear time table of the inputs (road-wheel
steer, drive and brake torque per wheel, road friction scale per wheel, target
speed or NaN for speed free), optional closed loops (a pure-pursuit driver on a
reference path or circle, a proportional speed hold on the wheel torques) and an
optional road profile. Steering is given either at the road wheel
(``steer_deg``) or at the hand wheel (``hand_wheel_deg``, divided by the
steering ratio). ISO signs: positive steer = left.

Seed 003's two (the heavy-vehicle paper's): :func:`sine_slalom`, the open-loop
sinusoidal road-wheel steer through four cones, and :func:`crosswind`, straight
running into a lateral wind (a :class:`WindManeuver`: a model without a wind input
does not offer it). ISO signs: wind + = blowing towards the left (from the right).

Profiles where the seeds leave a gap are documented in each builder and in
docs/dynamics.md.
"""

from __future__ import annotations

import inspect
import math
from dataclasses import dataclass, field, replace
from functools import partial

import numpy as np

from suspkit.dynamics import model as mdl
from suspkit.dynamics import params as P
from suspkit.errors import SuspkitInputError
from suspkit.units import M_S_PER_KMH
from suspkit.validation import check_number

ROAD_WHEEL_LIMIT_DEG = 45.0   # largest road-wheel steer amplitude accepted
SPEED_RANGE_KMH = (5.0, 250.0)   # a manoeuvre's speed (km/h; the README's range)
MAX_DURATION_S = 600.0           # the README's cap on a manoeuvre's simulated time
STEP_RISE_S = 0.2          # step steer: rise time of the ramp to the step (ISO 7401 range)
# Driver paths are tables, linearly interpolated: each vertex is a kink in the steer the
# driver computes, and an adaptive solver shortens its steps at every kink. At 25 mm the
# kinks are small enough for LSODA to step over them (a 10 s lane change at 80 km/h:
# 1300 steps instead of 3700 at 250 mm) and the table is within 3e-6 m of the curve.
PATH_SPACING_M = 0.025
ISO8608_CLASSES = "ABCDEFGH"
ROAD_BAND_CYCLES_PER_M = (0.011, 2.83)   # ISO 8608's band of spatial frequencies


@dataclass(frozen=True)
class Maneuver:
    """Inputs of one run. ``schedule`` (K, N_INPUT) at ``schedule_t`` (K,) s (columns:
    :data:`suspkit.dynamics.model.STEER_COL` ...; steer in rad, + = left). ``driver``
    0 (none), ``DRIVER_PATH`` (pure pursuit on ``path`` (K, 2) [X m, Y m] in the ground
    frame) or ``DRIVER_CIRCLE`` (a left circle of ``radius_m`` through the origin);
    ``road`` (K, 3) [distance m, z_left m, z_right m] (+ = up; empty: flat)."""

    name: str
    duration_s: float
    speed_m_s: float
    schedule_t: np.ndarray
    schedule: np.ndarray
    driver: int = 0                       # mdl.DRIVER_PATH / DRIVER_CIRCLE
    path: np.ndarray = field(default_factory=lambda: np.zeros((2, 2)))
    radius_m: float = 0.0
    preview_s: float = 0.6
    lookahead_min_m: float = 4.0
    steer_max_deg: float = 30.0
    speed_tau_s: float = 0.3
    stop_speed_m_s: float = 1.0
    roll_limit_deg: float = 45.0
    road: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    max_step_s: float = 0.01
    initial_roll_rate_rad_s: float = 0.0
    description: str = ""
    settings: dict = field(default_factory=dict)

    def controller(self) -> np.ndarray:
        ctrl = np.zeros(mdl.N_CTRL)
        ctrl[mdl.SPEED_TAU] = self.speed_tau_s
        ctrl[mdl.DRIVER_ON] = self.driver
        ctrl[mdl.PREVIEW_S] = self.preview_s
        ctrl[mdl.LOOKAHEAD_MIN] = self.lookahead_min_m
        ctrl[mdl.STEER_MAX] = math.radians(self.steer_max_deg)
        ctrl[mdl.STOP_SPEED] = self.stop_speed_m_s
        ctrl[mdl.ROLL_LIMIT] = math.radians(self.roll_limit_deg)
        ctrl[mdl.RADIUS] = self.radius_m
        return ctrl


@dataclass(frozen=True)
class Steering:
    """Converts the user's steer amplitude (deg, at the road wheel or the hand wheel,
    + = left) to a road-wheel angle in rad; ``steering_ratio`` is hand-wheel / road-wheel
    angle, None when the vehicle file gives none."""

    steering_ratio: float | None

    def road_wheel_rad(self, steer_deg: float | None, hand_wheel_deg: float | None,
                       default_hand_wheel_deg: float) -> float:
        if steer_deg is not None and hand_wheel_deg is not None:
            raise SuspkitInputError("give the steer at the road wheel or at the hand wheel, "
                                    "not both", key="steer")
        if steer_deg is not None:
            value = steer_deg
        else:
            hand = default_hand_wheel_deg if hand_wheel_deg is None else hand_wheel_deg
            value = hand / self.ratio()
        return math.radians(check_road_wheel_deg(value))

    def ratio(self) -> float:
        if self.steering_ratio is None or not math.isfinite(self.steering_ratio):
            raise SuspkitInputError("no [steering] ratio in the vehicle file: give the steer "
                                    "at the road wheel (steer_deg)", key="steering.ratio")
        return self.steering_ratio


def _table(times, **columns) -> tuple[np.ndarray, np.ndarray]:
    """(t, schedule) from knot times and per-column knot values (scalars broadcast);
    unspecified columns: no torque, friction scale 1, speed free."""
    t = np.asarray(times, dtype=float)
    sched = np.zeros((t.size, mdl.N_INPUT))
    sched[:, mdl.MU_COL:mdl.MU_COL + 4] = 1.0
    sched[:, mdl.SPEED_COL] = np.nan
    slots = {"steer": [mdl.STEER_COL], "speed": [mdl.SPEED_COL],
             "mu": list(range(mdl.MU_COL, mdl.MU_COL + 4)),
             "brake": list(range(mdl.BRAKE_COL, mdl.BRAKE_COL + 4)),
             "drive": list(range(mdl.DRIVE_COL, mdl.DRIVE_COL + 4))}
    for name, value in columns.items():
        cols = slots[name]
        arr = np.asarray(value, dtype=float)
        if arr.ndim == 1 and len(cols) == 1:
            arr = arr[:, None]
        sched[:, cols] = np.broadcast_to(arr, (t.size, len(cols)))
    return t, sched


def check_speed_kmh(speed_kmh: float) -> float:
    """A manoeuvre's speed (km/h, :data:`SPEED_RANGE_KMH`) checked, in m/s."""
    low, high = SPEED_RANGE_KMH
    return check_number(speed_kmh, key="speed_kmh", low=low, high=high,
                        unit=" km/h") * M_S_PER_KMH


def check_speed_m_s(speed_m_s: float) -> float:
    """A speed given in m/s (the seed-004 builders) checked against the same range."""
    low, high = SPEED_RANGE_KMH
    return check_number(speed_m_s, key="speed_m_s", low=low * M_S_PER_KMH,
                        high=high * M_S_PER_KMH, unit=" m/s")


def check_duration_s(value: float) -> float:
    """A manoeuvre's simulated time (s): > 0 and at most :data:`MAX_DURATION_S`."""
    return check_number(value, key="duration_s", low=0.0, high=MAX_DURATION_S, positive=True,
                        unit=" s")


def check_road_wheel_deg(value: float, key: str = "steer") -> float:
    """A road-wheel steer amplitude (deg) within +-:data:`ROAD_WHEEL_LIMIT_DEG`."""
    return check_number(value, key=key, low=-ROAD_WHEEL_LIMIT_DEG, high=ROAD_WHEEL_LIMIT_DEG,
                        unit=" deg at the road wheel")


_speed = check_speed_kmh
_duration = check_duration_s


def _held(speed: float, hold: bool) -> float:
    return speed if hold else math.nan


def step_steer(steering: Steering, *, speed_kmh=50.0, steer_deg=None, hand_wheel_deg=None,
               t_start_s=0.5, duration_s=4.5, hold_speed=True) -> Maneuver:
    """Step at ``t_start_s`` reached over 0.2 s (ISO 7401 allows 0.15-0.3 s), held.
    Default 60 deg at the hand wheel (seed 000 Figs 7, 9, 11)."""
    delta = steering.road_wheel_rad(steer_deg, hand_wheel_deg, 60.0)
    v = _speed(speed_kmh)
    t, s = _table([0.0, t_start_s, t_start_s + STEP_RISE_S, _duration(duration_s)],
                  steer=[0.0, 0.0, delta, delta], speed=_held(v, hold_speed))
    return Maneuver("step_steer", duration_s, v, t, s,
                    description=f"step steer {math.degrees(delta):.2f} deg road wheel at "
                                f"{speed_kmh:g} km/h", settings=_settings(locals()))


def ramp_steer(steering: Steering, *, speed_kmh=50.0, rate_deg_s=3.0, hand_wheel_rate=False,
               t_start_s=0.5, duration_s=6.0, hold_speed=True) -> Maneuver:
    """Steer ramp from ``t_start_s`` at ``rate_deg_s`` (road wheel, or hand wheel with
    ``hand_wheel_rate``), speed held; seed 000: 3 deg/s at the road wheel, 50 km/h.
    Also the slowly-increasing-steer steady-state test (ISO 4138) at a low rate."""
    rate = check_number(rate_deg_s, key="rate_deg_s") / (
        steering.ratio() if hand_wheel_rate else 1.0)
    check_number(rate, key="rate_deg_s", low=-100.0, high=100.0, unit=" deg/s at the road wheel")
    if rate == 0.0:
        raise SuspkitInputError("must not be 0 (a ramp needs a rate)", key="rate_deg_s")
    v = _speed(speed_kmh)
    end = _duration(duration_s)
    t, s = _table([0.0, t_start_s, end], steer=np.radians([0.0, 0.0, rate * (end - t_start_s)]),
                  speed=_held(v, hold_speed))
    return Maneuver("ramp_steer", end, v, t, s,
                    description=f"ramp steer {rate:g} deg/s road wheel at {speed_kmh:g} km/h",
                    settings=_settings(locals()))


def j_turn(steering: Steering, *, speed_kmh=50.0, steer_deg=None, hand_wheel_deg=None,
           rate_deg_s=1000.0, t_start_s=0.2, duration_s=2.5, hold_speed=False) -> Maneuver:
    """NHTSA J-turn: hand wheel to the amplitude at ``rate_deg_s`` (1000 deg/s), held,
    throttle off. Default -180 deg (right turn, as seed 000 Fig 5 reads)."""
    delta = steering.road_wheel_rad(steer_deg, hand_wheel_deg, -180.0)
    rise = abs(math.degrees(delta)) * steering.ratio() / _hand_wheel_rate(rate_deg_s)
    v = _speed(speed_kmh)
    t, s = _table([0.0, t_start_s, t_start_s + rise, _duration(duration_s)],
                  steer=[0.0, 0.0, delta, delta], speed=_held(v, hold_speed))
    return Maneuver("j_turn", duration_s, v, t, s, max_step_s=0.005,
                    description=f"J-turn {math.degrees(delta):.2f} deg road wheel",
                    settings=_settings(locals()))


def fishhook(steering: Steering, *, speed_kmh=60.0, steer_deg=None, hand_wheel_deg=None,
             rate_deg_s=720.0, dwell_s=0.25, t_start_s=0.2, duration_s=4.0,
             hold_speed=False) -> Maneuver:
    """NHTSA fishhook: +A at 720 deg/s, fixed dwell (NHTSA times it from the roll rate),
    -A at 720 deg/s, held 3 s, coasting. Default A = 270 deg hand wheel."""
    delta = steering.road_wheel_rad(steer_deg, hand_wheel_deg, 270.0)
    rise = abs(math.degrees(delta)) * steering.ratio() / _hand_wheel_rate(rate_deg_s)
    t1 = t_start_s + rise
    t2 = t1 + dwell_s
    t3 = t2 + 2 * rise
    v = _speed(speed_kmh)
    t, s = _table([0.0, t_start_s, t1, t2, t3, max(_duration(duration_s), t3 + 0.01)],
                  steer=[0.0, 0.0, delta, delta, -delta, -delta], speed=_held(v, hold_speed))
    return Maneuver("fishhook", float(t[-1]), v, t, s, max_step_s=0.005,
                    description="NHTSA fishhook", settings=_settings(locals()))


def sine_with_dwell(steering: Steering, *, speed_kmh=80.0, steer_deg=None, hand_wheel_deg=None,
                    frequency_hz=0.7, dwell_s=0.5, t_start_s=0.5, duration_s=4.0,
                    hold_speed=False) -> Maneuver:
    """FMVSS 126 sine with dwell: 0.7 Hz sine, 500 ms dwell at its second peak, coasting.
    Default amplitude 180 deg hand wheel."""
    delta = steering.road_wheel_rad(steer_deg, hand_wheel_deg, 180.0)
    period = 1.0 / frequency_hz
    tau = np.linspace(0.0, 0.75 * period, 61)
    tail = np.linspace(0.75 * period, period, 21)
    times = np.concatenate([[0.0], t_start_s + tau, t_start_s + tail[1:] + dwell_s])
    values = np.concatenate([[0.0], np.sin(2 * np.pi * frequency_hz * tau),
                             np.sin(2 * np.pi * frequency_hz * tail[1:])]) * delta
    end = max(_duration(duration_s), times[-1] + 0.01)
    v = _speed(speed_kmh)
    t, s = _table(np.append(times, end), steer=np.append(values, 0.0),
                  speed=_held(v, hold_speed))
    return Maneuver("sine_with_dwell", end, v, t, s, max_step_s=0.005,
                    description="sine with dwell (FMVSS 126)", settings=_settings(locals()))


def _path_stations(x0_m: float, x1_m: float) -> np.ndarray:
    """Path table abscissae from ``x0_m`` to ``x1_m`` every :data:`PATH_SPACING_M`."""
    return np.linspace(x0_m, x1_m, int(round((x1_m - x0_m) / PATH_SPACING_M)) + 1)


def iso3888_path(offset_m: float = 3.5) -> np.ndarray:
    """Center line of the ISO 3888-1 double lane change: sections of 15, 30, 25, 25, 15
    and 30 m (entry lane, offset, side lane, return, exit lane, run-out), cosine
    transitions between the lane centers, lateral offset ``offset_m`` (left)."""
    x = _path_stations(-50.0, 260.0)
    y = np.zeros_like(x)
    def blend(x0, x1, y0, y1):
        sel = (x >= x0) & (x <= x1)
        y[sel] = y0 + (y1 - y0) * 0.5 * (1 - np.cos(np.pi * (x[sel] - x0) / (x1 - x0)))
    blend(15.0, 45.0, 0.0, offset_m)
    y[(x > 45.0) & (x < 70.0)] = offset_m
    blend(70.0, 95.0, offset_m, 0.0)
    return np.column_stack([x, y])


def double_lane_change(steering: Steering, *, speed_kmh=80.0, duration_s=10.0,
                       offset_m=3.5, hold_speed=True) -> Maneuver:
    """ISO 3888-1 double lane change driven by the pure-pursuit driver, speed held."""
    v = _speed(speed_kmh)
    t, s = _table([0.0, _duration(duration_s)], speed=_held(v, hold_speed))
    return Maneuver("double_lane_change", duration_s, v, t, s, driver=mdl.DRIVER_PATH,
                    path=iso3888_path(offset_m), description="ISO 3888-1 double lane change",
                    settings=_settings(locals()))


def slalom(steering: Steering, *, speed_kmh=60.0, cone_spacing_m=40.0, amplitude_m=1.75,
           cones=4, duration_s=12.0, hold_speed=True) -> Maneuver:
    """Slalom through ``cones`` cones ``cone_spacing_m`` apart starting 20 m in, the
    path a sine of ``amplitude_m`` (seed 003: 4 cones, 40 m, 3.5 m peak to peak, 60 km/h)."""
    v = _speed(speed_kmh)
    x = _path_stations(-50.0, 20.0 + cone_spacing_m * (cones + 2) + 300.0)
    phase = np.clip((x - 20.0) / cone_spacing_m, 0.0, cones + 1)
    y = amplitude_m * np.sin(np.pi * phase)
    t, s = _table([0.0, _duration(duration_s)], speed=_held(v, hold_speed))
    return Maneuver("slalom", duration_s, v, t, s, driver=mdl.DRIVER_PATH,
                    path=np.column_stack([x, y]), description="slalom",
                    settings=_settings(locals()))


def constant_radius(steering: Steering, *, radius_m=40.0, speed_kmh=20.0, final_speed_kmh=60.0,
                    duration_s=40.0) -> Maneuver:
    """ISO 4138 constant radius: the driver holds a circle of ``radius_m`` (left) while
    the speed rises slowly from ``speed_kmh`` to ``final_speed_kmh``."""
    check_number(radius_m, key="radius_m", low=5.0, high=1e5, unit=" m")
    v0, v1 = _speed(speed_kmh), _speed(final_speed_kmh)
    t, s = _table([0.0, 2.0, _duration(duration_s)], speed=[v0, v0, v1])
    return Maneuver("constant_radius", duration_s, v0, t, s, driver=mdl.DRIVER_CIRCLE,
                    radius_m=radius_m, preview_s=0.5, lookahead_min_m=3.0,
                    description=f"constant radius {radius_m:g} m", settings=_settings(locals()))


def _brake_torques(params_row: np.ndarray, decel_g: float) -> np.ndarray:
    """Per-wheel brake torque (N m) for ``decel_g`` split by the axles' brake shares,
    at the static loaded radius."""
    force = decel_g * params_row[P.G] * mdl.total_mass_kg(params_row)
    out = np.empty(4)
    for i in range(4):
        base = P.FRONT if i < 2 else P.REAR
        out[i] = 0.5 * force * params_row[base + P.BRAKE] * (params_row[base + P.R0]
                                                             - params_row[base + P.XTI])
    return out


#: the brake application of the braking manoeuvres: ``ramp`` (a linear rise over
#: ``brake_rise_s``, then held) or ``seed004`` (seed 004's eq. (5) flat-topped pulse
#: over ``brake_s``, sampled at :data:`PULSE_SAMPLES` times)
BRAKE_PULSES = ("ramp", "seed004")
PULSE_SAMPLES = 161
PULSE_EDGE_EXPONENT = 20.0    # b3 of eq. (5): flat-topped pulse, 0.3 s edges at b7 = 4 s
STEER_RAMP_S = 0.5            # braking in a turn: the steer's ramp, from 0.2 s


def brake_pulse(t_s, b1, b2=0.0, b3=PULSE_EDGE_EXPONENT, b4=2.0, b5=None, b6=1.0, b7=4.0,
                b8=0.0):
    """Seed 004's eq. (5): b1 {exp(-|b5 (t - b7/2)|^b3) - b2 exp(-|b6 (t - b8/2)|^b4)}, a
    flat-topped pulse of height b1 (N m) from 0 to b7 s (b5 = 2 / b7 by default) with a
    fade dip of relative depth b2 centred at b8 / 2 (absolute bases: spec 5,
    reconstructed)."""
    t = np.asarray(t_s, dtype=float)
    b5 = 2.0 / b7 if b5 is None else b5
    return b1 * (np.exp(-np.abs(b5 * (t - b7 / 2.0)) ** b3)
                 - b2 * np.exp(-np.abs(b6 * (t - b8 / 2.0)) ** b4))


def _pulse(brake_pulse: str) -> str:
    if brake_pulse not in BRAKE_PULSES:
        raise SuspkitInputError(f"brake pulse {brake_pulse!r} is not one of "
                                f"{', '.join(BRAKE_PULSES)}", key="brake_pulse")
    return brake_pulse


def _mu_column(mu) -> np.ndarray:
    """Road friction per wheel [fl, fr, rl, rr] (a scalar: every wheel), checked."""
    mu = np.broadcast_to(np.asarray(mu, dtype=float), (4,))
    for value in mu:
        check_number(float(value), key="mu", low=0.05, high=2.0)
    return mu


def _pulse_table(times_before, steer_knots, t_brake_s, brake_s, duration_s, torque, mu,
                 speed_m_s, hold_speed):
    """The ``seed004`` pulse's table: the knots ``times_before`` with the pulse's
    samples from ``t_brake_s`` and the end; steer interpolated on ``steer_knots``
    (values at ``times_before``), the eq. (5) pulse times ``torque`` (4,), friction
    ``mu`` (4,), the speed held to the brakes or free."""
    check_number(brake_s, key="brake_s", low=0.0, high=MAX_DURATION_S, unit=" s")
    times = np.unique(np.concatenate([times_before, t_brake_s + np.linspace(
        0.0, brake_s, PULSE_SAMPLES), [duration_s]]))
    level = brake_pulse(times - t_brake_s, 1.0, b7=brake_s) * (times >= t_brake_s)
    speed = np.where(times < t_brake_s, speed_m_s, np.nan) if hold_speed else np.nan
    return _table(times, steer=np.interp(times, times_before, steer_knots),
                  brake=np.outer(level, torque), mu=np.broadcast_to(mu, (times.size, 4)),
                  speed=speed)


#: the options added for seed 004's truck, left out of a run's settings at their defaults
#: (the 14-DOF runs' settings as before)
_PULSE_OPTIONS = {"brake_pulse": "ramp", "brake_s": 4.0, "hold_speed": True}


def _brake_settings(local_vars: dict) -> dict:
    drop = ["brakes", "params_row", "mu", "dur", "description", "name", "value",
            *(k for k, v in _PULSE_OPTIONS.items() if local_vars.get(k) == v)]
    out = _settings(local_vars, drop=tuple(drop))
    if np.ndim(local_vars.get("mu")) == 0 and local_vars.get("mu") is not None:
        out["mu"] = float(local_vars["mu"])
    return out


def braking_in_turn(steering: Steering, brakes, *, speed_kmh=80.0, steer_deg=None,
                    hand_wheel_deg=None, decel_g=0.4, t_brake_s=2.0, brake_rise_s=0.2,
                    duration_s=5.0, brake_pulse="ramp", brake_s=4.0, hold_speed=True,
                    mu=None) -> Maneuver:
    """Steady turn (steer ramped in over 0.5 s from 0.2 s, speed held), then brakes
    applied at ``t_brake_s`` for ``decel_g``, speed free (seed 004). Default 40 deg
    hand wheel. ``brakes`` (the vehicle's): per-wheel torque (N m, [fl, fr, rl, rr])
    for a deceleration in g (its torque split). ``brake_pulse`` ``ramp``: a linear rise
    over ``brake_rise_s``, held; ``seed004``: eq. (5)'s flat-topped pulse over
    ``brake_s`` (:func:`brake_pulse`), with the speed held to the brakes
    (``hold_speed``) or free from the start. ``mu``: the road friction of every tire
    (None: the tires' own)."""
    delta = steering.road_wheel_rad(steer_deg, hand_wheel_deg, 40.0)
    v = _speed(speed_kmh)
    torque = brakes(_decel(decel_g))
    dur = _duration(duration_s)
    check_number(t_brake_s, key="t_brake_s", low=0.0, high=MAX_DURATION_S, unit=" s")
    friction = {} if mu is None else {"mu": _mu_column(mu)}
    description = "braking in a turn" + ("" if mu is None else f", mu {mu:g}")
    if _pulse(brake_pulse) == "seed004":
        t, s = _pulse_table([0.0, 0.2, 0.2 + STEER_RAMP_S], [0.0, 0.0, delta], t_brake_s,
                            brake_s, dur, torque, friction.get("mu", 1.0), v, hold_speed)
    else:
        t, s = _table([0.0, 0.2, 0.2 + STEER_RAMP_S, t_brake_s, t_brake_s + brake_rise_s, dur],
                      steer=[0.0, 0.0, delta, delta, delta, delta],
                      speed=[v, v, v, v, np.nan, np.nan] if hold_speed else np.nan,
                      brake=np.outer([0, 0, 0, 0, 1, 1], torque), **friction)
    return Maneuver("braking_in_turn", duration_s, v, t, s, description=description,
                    settings=_brake_settings(locals()))


def split_mu_braking(steering: Steering, brakes, *, speed_kmh=100.0, decel_g=0.5,
                     mu_left=0.9, mu_right=0.5, t_brake_s=0.5, brake_rise_s=0.2,
                     duration_s=4.0, brake_pulse="ramp", brake_s=4.0) -> Maneuver:
    """Straight-line braking with the left tires on ``mu_left`` and the right on
    ``mu_right`` (seed 004: 0.9 / 0.5), steering fixed straight, speed free;
    ``brakes``, ``brake_pulse`` and ``brake_s`` as :func:`braking_in_turn` takes them."""
    mu = np.array([mu_left, mu_right, mu_left, mu_right])
    for name, value in (("mu_left", mu_left), ("mu_right", mu_right)):
        check_number(value, key=name, low=0.05, high=2.0)
    v = _speed(speed_kmh)
    torque = brakes(_decel(decel_g))
    dur = _duration(duration_s)
    check_number(t_brake_s, key="t_brake_s", low=0.0, high=MAX_DURATION_S, unit=" s")
    if _pulse(brake_pulse) == "seed004":
        t, s = _pulse_table([0.0, 0.2, 0.2 + STEER_RAMP_S], [0.0, 0.0, 0.0], t_brake_s,
                            brake_s, dur, torque, mu, v, False)   # braking in a turn's knots
    else:
        t, s = _table([0.0, t_brake_s, t_brake_s + brake_rise_s, dur],
                      brake=np.outer([0, 0, 1, 1], torque), mu=np.tile(mu, (4, 1)))
    return Maneuver("split_mu", duration_s, v, t, s, description="split-mu braking",
                    settings=_brake_settings(locals()))


def _hand_wheel_rate(rate_deg_s: float) -> float:
    return check_number(rate_deg_s, key="rate_deg_s", low=0.0, high=5000.0, positive=True,
                        unit=" deg/s at the hand wheel")


def _decel(decel_g: float) -> float:
    return check_number(decel_g, key="decel_g", low=0.0, high=1.5, positive=True, unit=" g")


def iso8608_profile(road_class: str, length_m: float, *, track_m: float | None, seed: int = 0,
                    spacing_m: float = 0.05) -> np.ndarray:
    """(K, 3) [distance m, z_left m, z_right m]: two wheel tracks ``track_m`` apart on an
    isotropic random surface with the ISO 8608 displacement PSD
    ``Gd(n) = Gd(n0) (n / n0)^-2``, n0 = 0.1 cycle/m, Gd(n0) = 16e-6 m^3 for class A
    times 4 per class (the class's geometric mean), built as a sum of cosines with
    random phases over ISO 8608's band 0.011..2.83 cycle/m. The right track has the
    left's waves, each shifted in phase by arccos of the coherence of an isotropic
    surface with this PSD, ``x K1(x)`` with ``x = 2 pi n track_m`` (Dodds & Robson,
    J. Sound Vib. 31, 1973; K1 the modified Bessel function): both tracks have the
    class's PSD exactly and share the long waves, so the road's cross-slope stays
    that of a road (two independent tracks tilted a class-H road by tens of degrees).
    ``track_m`` None: two independent tracks (each its own random phases)."""
    from scipy.special import k1

    road_class = road_class.upper()
    if len(road_class) != 1 or road_class not in ISO8608_CLASSES:
        raise SuspkitInputError(f"road class {road_class!r} is not one of A..H",
                                key="road_class")
    gd0 = 16e-6 * 4.0 ** ISO8608_CLASSES.index(road_class)
    rng = np.random.default_rng(seed)
    dn = 0.01
    n = np.arange(ROAD_BAND_CYCLES_PER_M[0], ROAD_BAND_CYCLES_PER_M[1], dn)
    amp = np.sqrt(2.0 * gd0 * (n / 0.1) ** -2 * dn)
    s = np.arange(-10.0, length_m + 10.0, spacing_m)
    phase = rng.uniform(0, 2 * np.pi, n.size)
    if track_m is None:
        right = rng.uniform(0, 2 * np.pi, n.size)
    else:
        x = 2.0 * np.pi * n * track_m
        shift = np.arccos(np.clip(x * k1(x), -1.0, 1.0)) * rng.choice([-1.0, 1.0], n.size)
        right = phase + shift
    tracks = [_cosine_sum(s, n, amp, phase), _cosine_sum(s, n, amp, right)]
    ramp = np.clip(s / 10.0, 0.0, 1.0)            # fade in over the first 10 m
    return np.column_stack([s, tracks[0] * ramp, tracks[1] * ramp])


def _cosine_sum(s: np.ndarray, n: np.ndarray, amp: np.ndarray, phase: np.ndarray,
                rows: int = 4096) -> np.ndarray:
    """``sum_j amp_j cos(2 pi n_j s + phase_j)`` at every ``s``, in blocks of ``rows``
    stations: memory stays at rows x n.size however long the road (a 600 s run at
    250 km/h would otherwise need gigabytes)."""
    out = np.empty(s.size)
    for start in range(0, s.size, rows):
        block = s[start:start + rows]
        out[start:start + rows] = np.cos(2 * np.pi * np.outer(block, n) + phase) @ amp
    return out


def rough_road(steering: Steering, params_row: np.ndarray, *, speed_kmh=50.0, road_class="C",
               duration_s=10.0, seed=0) -> Maneuver:
    """Straight run at held speed over an ISO 8608 random road (ride metrics), its
    two tracks the vehicle's mean track apart."""
    v = _speed(speed_kmh)
    dur = _duration(duration_s)
    track_m = 0.5 * (params_row[P.FRONT + P.TRACK] + params_row[P.REAR + P.TRACK])
    t, s = _table([0.0, dur], speed=v)
    return Maneuver("rough_road", dur, v, t, s,
                    road=iso8608_profile(road_class, v * dur + 20.0, track_m=track_m, seed=seed),
                    max_step_s=0.002, description=f"ISO 8608 class {road_class} road",
                    settings=_settings(locals(), drop=("params_row",)))


def straight(steering: Steering, *, speed_kmh=50.0, duration_s=2.0,
             initial_roll_rate_deg_s=0.0) -> Maneuver:
    """Straight running at held speed (at rest with ``speed_kmh`` 0 is not allowed;
    use :func:`at_rest`), optionally released with a roll rate (free roll test)."""
    v = _speed(speed_kmh)
    t, s = _table([0.0, _duration(duration_s)], speed=v)
    return Maneuver("straight", duration_s, v, t, s, description="straight running",
                    initial_roll_rate_rad_s=math.radians(initial_roll_rate_deg_s),
                    settings=_settings(locals()))


def at_rest(duration_s: float = 2.0) -> Maneuver:
    """Standing still on a flat road, no inputs (static equilibrium check)."""
    t, s = _table([0.0, _duration(duration_s)])
    return Maneuver("at_rest", duration_s, 0.0, t, s, stop_speed_m_s=-1.0,
                    description="at rest")


WIND_LIMIT_M_S = 60.0
SAMPLES_PER_GAP = 80        # sine slalom: steer table rows per cone gap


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


def _settings(local_vars: dict, drop=()) -> dict:
    return {k: v for k, v in local_vars.items()
            if k not in ("steering", "t", "s", *drop) and isinstance(v, int | float | str | bool)}


BUILDERS = {
    "step_steer": step_steer, "ramp_steer": ramp_steer, "j_turn": j_turn,
    "fishhook": fishhook, "sine_with_dwell": sine_with_dwell,
    "double_lane_change": double_lane_change, "slalom": slalom,
    "constant_radius": constant_radius, "braking_in_turn": braking_in_turn,
    "split_mu": split_mu_braking, "rough_road": rough_road, "straight": straight,
    "sine_slalom": sine_slalom, "crosswind": crosswind,
}
NEEDS_PARAMS = ("braking_in_turn", "split_mu", "rough_road")
NEEDS_BRAKES = ("braking_in_turn", "split_mu")     # their vehicle argument: its brakes


def _key(name: str) -> str:
    """The builder key of a manoeuvre name (``-`` or ``_``); unknown names raise."""
    key = name.replace("-", "_").lower()
    if key not in BUILDERS:
        raise SuspkitInputError(f"unknown manoeuvre {name!r} (known: "
                                f"{', '.join(k.replace('_', '-') for k in BUILDERS)})",
                                key="maneuver")
    return key


def physical_options(name: str) -> list[inspect.Parameter]:
    """The keyword options (physical inputs, with their defaults) of manoeuvre ``name``."""
    return [p for p in inspect.signature(BUILDERS[_key(name)]).parameters.values()
            if p.kind is inspect.Parameter.KEYWORD_ONLY]


@dataclass(frozen=True)
class ManeuverSpec:
    """A manoeuvre in physical inputs only (speed in km/h, steer in deg at the road
    or the hand wheel, deceleration in g, durations in s; the options of
    :data:`BUILDERS`), independent of the vehicle; ``friction_scale`` scales every
    tire's road friction. :meth:`build` makes the input schedule for one vehicle
    (its steering ratio, and its masses and rolling radii for brake torques)."""

    name: str
    options: tuple[tuple[str, float | str | bool], ...] = ()
    friction_scale: float = 1.0

    @classmethod
    def of(cls, name: str, **options) -> ManeuverSpec:
        """The manoeuvre ``name`` (``-`` or ``_``) with keyword options; an unknown
        name or option raises :class:`SuspkitInputError` here, a bad value at
        :meth:`build`."""
        key = _key(name)
        known = {p.name for p in physical_options(key)}
        for option in options:
            if option not in known:
                raise SuspkitInputError(f"option not accepted by {key}: {option!r} (its "
                                        f"options: {', '.join(sorted(known))})",
                                        key="maneuver")
        return cls(key, tuple(options.items()))

    def with_friction(self, scale: float) -> ManeuverSpec:
        """The same manoeuvre on a road whose friction is ``scale`` times the tires'."""
        return replace(self, friction_scale=float(scale))

    def build(self, params: P.VehicleParams) -> Maneuver:
        """The input schedule of this manoeuvre for the 14-DOF vehicle ``params``."""
        row = P.pack(params)[0] if self.name in NEEDS_PARAMS else None
        return self.build_for(params.steering_ratio, row)

    def build_for(self, steering_ratio: float | None,
                  params_row: np.ndarray | None = None) -> Maneuver:
        """The input schedule for a vehicle of ``steering_ratio`` (hand-wheel / road-wheel
        angle; None: none) whose masses, shares and rolling radii a packed 14-DOF row
        ``params_row`` gives (the braking manoeuvres and the rough road need it)."""
        row = params_row if self.name in NEEDS_PARAMS else None
        man = build_maneuver(self.name, steering_ratio, row, **dict(self.options))
        return man if self.friction_scale == 1.0 else with_friction(man, self.friction_scale)


def build_maneuver(name: str, steering_ratio: float | None, params_row: np.ndarray | None = None,
                   brakes=None, **options) -> Maneuver:
    """The manoeuvre ``name`` (``-`` or ``_``) with keyword options for a vehicle of
    ``steering_ratio`` (the braking manoeuvres need its packed ``params_row`` or its
    ``brakes``: per-wheel torque N m for a deceleration in g, as seed 004's truck
    splits it; the public road is :class:`ManeuverSpec`); unknown names or options
    raise :class:`SuspkitInputError`."""
    key = _key(name)
    builder = BUILDERS[key]
    vehicle = params_row
    if key in NEEDS_BRAKES:
        vehicle = brakes if brakes is not None else partial(_brake_torques, params_row)
    args = (Steering(steering_ratio),) + ((vehicle,) if key in NEEDS_PARAMS else ())
    try:
        return builder(*args, **options)
    except TypeError as err:
        raise SuspkitInputError(f"option not accepted by {key}: {err}", key="maneuver") from None


def with_friction(maneuver: Maneuver, mu_scale: float) -> Maneuver:
    """The same manoeuvre on a road whose friction scales every tire's by ``mu_scale``."""
    check_number(mu_scale, key="mu", low=0.05, high=2.0)
    sched = maneuver.schedule.copy()
    sched[:, mdl.MU_COL:mdl.MU_COL + 4] *= mu_scale
    return replace(maneuver, schedule=sched, settings={**maneuver.settings, "mu": mu_scale})
