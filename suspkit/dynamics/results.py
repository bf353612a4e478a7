"""Simulation results: a table of named, unit-suffixed signals and a summary.

Signals (``suspkit.dynamics.model.SIGNAL_NAMES``) plus ``time_s``: body states
in frame 1 (``u_m_s`` ...), rates in deg/s, cardan angles in deg (ISO: roll > 0
= left side up), CG accelerations in g in the yawed road frame (gravity
excluded), per-wheel (``fl fr rl rr``) travel (+ bump), tire forces in tire
axes, slip angle (ISO) and ratio, wheel speed and torque, the link jacking
force of eq. (22), the steer at the road wheel and the hand wheel (the hand wheel
only for a vehicle with a steering ratio: without one the column is left out).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from suspkit.dynamics import model as mdl
from suspkit.dynamics.harness import SingleRun
from suspkit.table import SweepTable
from suspkit.units import G_M_S2

STEADY_WINDOW_S = 0.5


@dataclass
class SimulationResult:
    """One run: ``table`` (SweepTable "simulate") and the events; ``meta`` the
    run's vehicle, manoeuvre, model and solver, and (from
    :class:`~suspkit.dynamics.simulation.Simulation`) the parameter ``notes`` and
    ``tire_source``. Write it with :meth:`to_csv`, :meth:`to_json`, :meth:`plot`."""

    table: SweepTable
    first_lift_off_s: float | None
    first_lift_off_wheel: str | None
    rollover_s: float | None
    meta: dict = field(default_factory=dict)

    @classmethod
    def from_signals(cls, time_s, signals, *, params, maneuver, options, first_lift_off_s,
                     first_lift_off_wheel, rollover_s, solver, signal_names=mdl.SIGNAL_NAMES,
                     frame="ISO 8855 body frame at the sprung CG",
                     model: dict | None = None) -> SimulationResult:
        """``signals`` (K, len(signal_names)); ``frame`` says where the body signals are
        taken (the heavy-vehicle model's: at the ground point below the vehicle's CG);
        ``model`` the run's model entry of ``meta`` (default: the options' fields)."""
        columns = {"time_s": np.asarray(time_s)}
        columns.update({name: signals[:, k] for k, name in enumerate(signal_names)})
        if getattr(params, "steering_ratio", None) is None:
            # no [steering] ratio in the file: no hand-wheel angle (a column of NaN
            # would be a column of empty cells)
            columns.pop("hand_wheel_deg", None)
        meta = {"vehicle": params.name, "maneuver": maneuver.name,
                "description": maneuver.description, "settings": maneuver.settings,
                "model": dict(options.__dict__) if model is None else model,
                "solver": solver,
                "frame": f"{frame}; angles deg; accelerations g"}
        return cls(SweepTable("simulate", columns, meta), first_lift_off_s,
                   first_lift_off_wheel, rollover_s, meta)

    @classmethod
    def from_run(cls, run: SingleRun, **fields) -> SimulationResult:
        """The result of a harness run (:func:`suspkit.dynamics.harness.run_single`);
        ``fields`` as :meth:`from_signals` takes them."""
        return cls.from_signals(run.time_s, run.signals, first_lift_off_s=run.first_lift_off_s,
                                first_lift_off_wheel=run.first_lift_off_wheel,
                                rollover_s=run.rollover_s, **fields)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.table[name]

    def to_csv(self, path: str | Path) -> Path:
        """The signals, one row per output time (``timeseries.csv``)."""
        self.table.write_csv(path)
        return Path(path)

    def to_json(self, path: str | Path) -> Path:
        """:meth:`summary` with the parameter notes and tire sources (``summary.json``,
        strict JSON)."""
        summary = self.summary()
        for key in ("notes", "tire_source"):
            if key in self.meta:
                summary[key] = self.meta[key]
        Path(path).write_text(json.dumps(summary, indent=1, allow_nan=False))
        return Path(path)

    def report(self, path: str | Path, summary: dict | None = None,
               data_files: tuple[str, ...] = ("timeseries.csv", "summary.json")) -> Path:
        """``report.html`` at ``path``: the run's meta, headline numbers and the plots
        (drawn into the same folder), linking ``data_files``."""
        from suspkit.dynamics.plots import report_html

        path = Path(path)
        plots = self.plot(path.parent)
        page = report_html(self, summary or self.summary(), plots, list(data_files))
        path.write_text(page, encoding="utf-8")
        return path

    def plot(self, out_dir: str | Path) -> list[Path]:
        """The PNG plots (roll, lateral acceleration, yaw rate, tire loads) in ``out_dir``."""
        from suspkit.dynamics.plots import write_plots  # matplotlib, only when plotting

        out_dir = Path(out_dir)
        out_dir.mkdir(parents=True, exist_ok=True)
        return write_plots(self, out_dir)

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
            "rms_body_vertical_accel_m_s2": rms("az_g") * G_M_S2,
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
