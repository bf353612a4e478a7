"""Simulation results: a table of named, unit-suffixed signals and a summary.

Signals (``suspkit.dynamics.model.SIGNAL_NAMES``) plus ``time_s``: body states
in frame 1 (``u_m_s`` ...), rates in deg/s, cardan angles in deg (ISO: roll > 0
= left side up), CG accelerations in g in the yawed road frame (gravity
excluded), per-wheel (``fl fr rl rr``) travel (+ bump), tire forces in tire
axes, slip angle (ISO) and ratio, wheel speed and torque, the link jacking
force of eq. (22), the steer at the road wheel and the hand wheel.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from suspkit.dynamics import model as mdl
from suspkit.dynamics.params import GRAVITY_M_S2
from suspkit.table import SweepTable

STEADY_WINDOW_S = 0.5


@dataclass
class SimulationResult:
    """One run: ``table`` (SweepTable "simulate") and the events."""

    table: SweepTable
    first_lift_off_s: float | None
    first_lift_off_wheel: str | None
    rollover_s: float | None
    meta: dict = field(default_factory=dict)

    @classmethod
    def from_signals(cls, time_s, signals, *, params, maneuver, options, first_lift_off_s,
                     first_lift_off_wheel, rollover_s, solver, signal_names=mdl.SIGNAL_NAMES,
                     frame="ISO 8855 body frame at the sprung CG") -> SimulationResult:
        """``signals`` (K, len(signal_names)); ``frame`` says where the body signals are
        taken (the heavy-vehicle model's: at the ground point below the vehicle's CG)."""
        columns = {"time_s": np.asarray(time_s)}
        columns.update({name: signals[:, k] for k, name in enumerate(signal_names)})
        meta = {"vehicle": params.name, "maneuver": maneuver.name,
                "description": maneuver.description, "settings": maneuver.settings,
                "model": dict(options.__dict__), "solver": solver,
                "frame": f"{frame}; angles deg; accelerations g"}
        return cls(SweepTable("simulate", columns, meta), first_lift_off_s,
                   first_lift_off_wheel, rollover_s, meta)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.table[name]

    def steady(self, name: str) -> float:
        """Mean of a signal over the last 0.5 s of the run."""
        t = self.table["time_s"]
        return float(np.mean(self.table[name][t >= t[-1] - STEADY_WINDOW_S]))

    def summary(self) -> dict:
        """Headline numbers (``summary.json``). ``steady_*`` are the means over the
        last 0.5 s and are null after a rollover; ``max_*`` are signed peaks."""
        roll = self.table["roll_deg"]
        rolled = self.rollover_s is not None
        out = {
            "vehicle": self.meta["vehicle"], "maneuver": self.meta["maneuver"],
            "duration_s": float(self.table["time_s"][-1]),
            "max_roll_deg": _signed_peak(roll),
            "steady_roll_deg": None if rolled else self.steady("roll_deg"),
            "steady_lateral_accel_g": None if rolled else self.steady("ay_g"),
            "steady_yaw_rate_deg_s": None if rolled else self.steady("yaw_rate_deg_s"),
            "max_lateral_accel_g": _signed_peak(self.table["ay_g"]),
            "max_yaw_rate_deg_s": _signed_peak(self.table["yaw_rate_deg_s"]),
            "min_longitudinal_accel_g": float(np.min(self.table["ax_g"])),
            "first_lift_off_s": self.first_lift_off_s,
            "first_lift_off_wheel": self.first_lift_off_wheel,
            "rollover": rolled, "rollover_s": self.rollover_s,
            "min_fz_N": {c: float(np.min(self.table[f"fz_{c}_N"])) for c in mdl.CORNERS},
            "max_fz_N": {c: float(np.max(self.table[f"fz_{c}_N"])) for c in mdl.CORNERS},
        }
        if self.meta["maneuver"] == "rough_road":
            out["ride"] = self.ride_metrics()
        return _finite_or_null(out)

    def ride_metrics(self, skip_s: float = 1.0) -> dict:
        """RMS vertical body acceleration (m/s^2), RMS suspension travel (mm) and RMS
        dynamic tire load (N, about the mean) per wheel, after ``skip_s`` (the road's
        fade-in; in a run shorter than twice that, after half the run: ``skip_s`` in
        the result says which)."""
        t = self.table["time_s"]
        skip_s = min(skip_s, 0.5 * float(t[-1]))
        sel = t >= skip_s

        def rms(name):
            x = self.table[name][sel]
            return float(np.sqrt(np.mean((x - np.mean(x)) ** 2)))
        return {
            "skip_s": skip_s,
            "rms_body_vertical_accel_m_s2": rms("az_g") * GRAVITY_M_S2,
            "rms_travel_mm": {c: rms(f"travel_{c}_mm") for c in mdl.CORNERS},
            "rms_dynamic_tire_load_N": {c: rms(f"fz_{c}_N") for c in mdl.CORNERS},
        }


def _finite_or_null(value):
    """``value`` with every NaN or infinite float (nested in dicts) as None: a
    summary is written as strict JSON."""
    if isinstance(value, dict):
        return {k: _finite_or_null(v) for k, v in value.items()}
    if isinstance(value, float) and not np.isfinite(value):
        return None
    return value


def _signed_peak(x: np.ndarray) -> float:
    return float(x[np.argmax(np.abs(x))])
