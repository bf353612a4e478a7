"""``suspkit simulate VEHICLE --maneuver NAME [options] [--out DIR]``: run the vehicle
file's model (:mod:`suspkit.models`; the 14-DOF model by default, ``--model`` to choose)
and write timeseries.csv, summary.json and PNG plots.

``--vary FIELD=START:STOP:N`` runs a batch of N parameter variants with the
compiled fixed-step integrator and writes batch_summary.csv instead (FIELD is a
:class:`suspkit.dynamics.params.VehicleParams` field, ``front.`` / ``rear.`` for
an axle's, e.g. ``front.arb_roll_stiffness_Nm_per_rad=0:40000:21``).
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import typer
from rich.console import Console
from rich.progress import Progress

from suspkit.errors import SuspkitInputError
from suspkit.vehicle import load_vehicle

# the model's variants (suspkit.dynamics.model.VARIANTS, which checks the name); the
# dynamics modules load numba and are imported only when the command runs
VARIANT_HELP = "1, 1a, 1b, 1c-i, 1c-ii, 1c-iii, 1c-iv"

BATCH_CHUNK = 100
# summary entries printed after a single run and written per run by a batch
SUMMARY_KEYS = ("max_roll_deg", "steady_roll_deg", "steady_lateral_accel_g",
                "steady_yaw_rate_deg_s", "first_lift_off_s", "first_lift_off_wheel", "rollover")


def register(app: typer.Typer) -> None:
    app.command("simulate")(simulate_command)


def simulate_command(
    vehicle_file: Path = typer.Argument(..., help="Vehicle TOML file."),
    maneuver: str = typer.Option(..., "--maneuver", "-m", help="step-steer, ramp-steer, "
                                 "j-turn, fishhook, sine-with-dwell, double-lane-change, "
                                 "slalom, constant-radius, braking-in-turn, split-mu, "
                                 "rough-road, straight; heavy-6dof: sine-slalom, "
                                 "crosswind"),
    speed_kmh: float = typer.Option(None, help="Initial / held speed, km/h."),
    steer_deg: float = typer.Option(None, help="Steer amplitude at the road wheel, deg "
                                    "(+ = left)."),
    hand_wheel_deg: float = typer.Option(None, help="Steer amplitude at the hand wheel, deg."),
    rate_deg_s: float = typer.Option(None, help="Steer rate, deg/s (ramp: road wheel)."),
    duration_s: float = typer.Option(None, help="Simulated time, s."),
    radius_m: float = typer.Option(None, help="constant-radius: circle radius, m."),
    decel_g: float = typer.Option(None, help="Braking manoeuvres: deceleration demand, g."),
    road_class: str = typer.Option(None, help="rough-road: ISO 8608 class A..H."),
    hold_speed: bool = typer.Option(None, "--hold-speed/--free-speed",
                                    help="Hold the speed with the wheel torques, or coast."),
    mu: float = typer.Option(1.0, help="Road friction scale on every tire."),
    variant: str = typer.Option("1", help=f"Model variant: {VARIANT_HELP}."),
    gyroscopic: bool = typer.Option(False, help="Add the gyroscopic terms to eqs 28-30."),
    relaxation: bool = typer.Option(False, help="Tire relaxation (relaxation_length_mm)."),
    kinematics_table: bool = typer.Option(False, help="Camber, toe and RC height from "
                                          "the corners' bump sweeps."),
    tire_camber: bool = typer.Option(False, help="Inclination to the road enters the MF."),
    vary: str = typer.Option(None, help="Batch: FIELD=START:STOP:N "
                             "(fixed-step exponential RK4, 5 ms)."),
    out: Path = typer.Option(Path("simulate_out"), help="Output directory."),
    model: str = typer.Option(None, help="Model (overrides the file's model = ...): "
                              "ghike-shim-14dof, heavy-6dof-m1, heavy-6dof-m2, "
                              "heavy-6dof-m2-literal."),
) -> None:
    """Simulate a manoeuvre with the vehicle file's model (default: the 14-DOF model of
    seed 000 built from the design chain; ``model = "..."`` or ``--model``)."""
    from suspkit import models

    vehicle = load_vehicle(vehicle_file)
    entry = models.resolve(vehicle, model)
    options = {"variant": variant, "gyroscopic": gyroscopic, "relaxation": relaxation,
               "kinematics_table": kinematics_table, "tire_camber": tire_camber}
    defaults = models.get(models.DEFAULT_MODEL).options
    if entry.name != models.DEFAULT_MODEL:      # pass only what the user changed
        options = {k: v for k, v in options.items() if v != defaults[k]}
    given = {"speed_kmh": speed_kmh, "steer_deg": steer_deg, "hand_wheel_deg": hand_wheel_deg,
             "rate_deg_s": rate_deg_s, "duration_s": duration_s, "radius_m": radius_m,
             "decel_g": decel_g, "road_class": road_class, "hold_speed": hold_speed}
    given = {k: v for k, v in given.items() if v is not None}
    out.mkdir(parents=True, exist_ok=True)
    console = Console(stderr=True)
    if vary:
        if entry.name != models.DEFAULT_MODEL:
            raise SuspkitInputError(f"--vary runs the {models.DEFAULT_MODEL} model only",
                                    key="vary")
        from suspkit.dynamics.run import prepare
        _batch(*prepare(vehicle, maneuver, given, mu=mu, options=options), vary, out, console)
        return
    with console.status(f"simulating {maneuver} ({entry.name})"):
        result = entry.run(vehicle, maneuver, given, mu=mu, options=options)
    result.table.write_csv(out / "timeseries.csv")
    summary = result.summary()
    summary["model"] = entry.name
    summary["notes"] = result.meta["notes"]
    summary["tire_source"] = result.meta["tire_source"]
    (out / "summary.json").write_text(json.dumps(summary, indent=1))
    from suspkit.dynamics.plots import write_plots
    write_plots(result, out)
    _print_summary(console, summary, out)


def _print_summary(console: Console, summary: dict, out: Path) -> None:
    for key in SUMMARY_KEYS:
        value = summary[key]
        text = f"{value:.4g}" if isinstance(value, float) else str(value)
        console.print(f"{key:24s} {text}")
    console.print(f"written to {out}/ (timeseries.csv, summary.json, *.png)")


def _parse_vary(spec: str) -> tuple[str, str | None, str, np.ndarray]:
    """(FIELD as given, its axle or None, the field name, the N values) of
    ``FIELD=START:STOP:N``."""
    try:
        field, rng = spec.split("=")
        start, stop, n = rng.split(":")
        values = np.linspace(float(start), float(stop), int(n))
    except ValueError:
        raise SuspkitInputError(f"{spec!r} is not FIELD=START:STOP:N", key="vary") from None
    axle, _, name = field.rpartition(".")
    if axle not in ("", "front", "rear") or values.size < 1:
        raise SuspkitInputError(f"{field!r}: use FIELD or front.FIELD / rear.FIELD",
                                key="vary")
    return field, axle or None, name, values


def _batch(params, man, options, kin, vary, out: Path, console: Console) -> None:
    from suspkit.dynamics.integrate import simulate_batch

    field, axle, name, values = _parse_vary(vary)
    target = getattr(params, axle) if axle else params
    if not hasattr(target, name) or name in ("name", "meta", "magic_formula"):
        raise SuspkitInputError(f"no numeric field {name!r}", key="vary")
    rows = []
    with Progress(console=console) as progress:
        task = progress.add_task(f"batch of {values.size}", total=values.size)
        for start in range(0, values.size, BATCH_CHUNK):
            chunk = values[start:start + BATCH_CHUNK]
            variant = (params.with_values(**{axle: {name: chunk}}) if axle
                       else params.with_values(**{name: chunk}))
            batch = simulate_batch(variant, man, options, kin=kin)
            for k, value in enumerate(chunk):
                summary = batch.run(k, params, man, options).summary()
                rows.append({field: value, **{key: summary[key] for key in SUMMARY_KEYS}})
            progress.advance(task, chunk.size)
    with (out / "batch_summary.csv").open("w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    console.print(f"{len(rows)} runs written to {out}/batch_summary.csv")
