"""``suspkit simulate VEHICLE --maneuver NAME [options] [--out DIR]``: run the vehicle
file's model (:mod:`suspkit.models`; the 14-DOF model by default, ``--model`` to choose)
and write timeseries.csv, summary.json, PNG plots and report.html into ``--out``
(default ``out/<file stem>_simulate``).

``--vary FIELD=START:STOP:N`` runs a batch of N parameter variants with the
compiled fixed-step integrator and writes batch_summary.csv instead (FIELD is a
:class:`suspkit.dynamics.params.VehicleParams` field, ``front.`` / ``rear.`` for
an axle's, e.g. ``front.arb_roll_stiffness_Nm_per_rad=0:40000:21``).
"""

from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import typer
from rich.console import Console
from rich.progress import Progress

from suspkit.cli.strict import report as report_warnings
from suspkit.cli.strict import strict_option
from suspkit.errors import SuspkitInputError
from suspkit.files import FORCE_HELP, OutputFolder
from suspkit.limits import MAX_BATCH, MAX_HOP_HZ, check_cap, check_stiffness, parse_cap
from suspkit.plausibility import vehicle_warnings

# the model's variants (suspkit.dynamics.model.VARIANTS, which checks the name); the
# dynamics modules load numba and are imported only when the command runs
VARIANT_HELP = "1, 1a, 1b, 1c-i, 1c-ii, 1c-iii, 1c-iv"

BATCH_CHUNK = 100
BATCH_MEMORY_BYTES = 256 * 2**20     # recorded signals of one batch chunk
# summary entries printed after a single run and written per run by a batch
SUMMARY_KEYS = ("max_roll_deg", "steady_roll_deg", "steady_lateral_accel_g",
                "steady_yaw_rate_deg_s", "first_lift_off_s", "first_lift_off_wheel", "rollover")


def register(app: typer.Typer) -> None:
    app.command("simulate")(simulate_command)


def simulate_command(
    vehicle_file: Path = typer.Argument(..., metavar="VEHICLE", help="Vehicle TOML file."),
    maneuver: str = typer.Option(..., "--maneuver", "-m", help="step-steer, ramp-steer, "
                                 "j-turn, fishhook, sine-with-dwell, double-lane-change, "
                                 "slalom, constant-radius, braking-in-turn, split-mu, "
                                 "rough-road (not the heavy-6dof models), straight, "
                                 "sine-slalom, crosswind (not the 14-DOF model); "
                                 "hydropneumatic-14dof: braking-in-turn, split-mu, "
                                 "steady-turn, ride"),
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
    gyroscopic: bool = typer.Option(False, help="Add the wheels' gyroscopic moments to the body's "
                                    "roll, pitch and yaw equations."),
    relaxation: bool = typer.Option(False, help="Tire relaxation: the slip builds up over the "
                                    "tire's relaxation length."),
    kinematics_table: bool = typer.Option(False, help="Camber, toe and RC height from "
                                          "the corners' bump sweeps."),
    tire_camber: bool = typer.Option(False, help="The wheel's inclination to the road enters the "
                                     "tire model (Magic Formula)."),
    vary: str = typer.Option(None, help="Batch: FIELD=START:STOP:N "
                             "(fixed-step exponential RK4, 5 ms)."),
    out: Path | None = typer.Option(None, "--out", metavar="DIR",
                                    help="Output folder (default out/<file stem>_simulate)."),
    strict: bool = strict_option(),
    force: bool = typer.Option(False, "--force", help=FORCE_HELP),
    max_batch: str = typer.Option(None, "--max-batch", metavar="N",
                                  help=f"Cap on the --vary batch size (default {MAX_BATCH})."),
    max_hop_hz: str = typer.Option(None, "--max-hop-hz", metavar="HZ",
                                   help="Cap on the wheel-hop mode frequency "
                                        f"(default {MAX_HOP_HZ:g} Hz)."),
    circuit: str = typer.Option(None, help="hydropneumatic-14dof: circuit configuration "
                                "(U1, U1bar, C1, C2, C3, C1r, roll-plane, pitch-plane)."),
    model: str = typer.Option(None, help="Model, instead of the file's own: "
                              "ghike-shim-14dof, heavy-6dof-m1, heavy-6dof-m2, "
                              "heavy-6dof-m2-literal, hydropneumatic-14dof."),
) -> None:
    """Simulate a manoeuvre with the vehicle file's model: by default the 14-DOF roll
    model built from the design chain; a model key in the file or --model picks
    another."""
    from suspkit import models  # the models' code (numba) loads when the command runs

    out = out or default_out(vehicle_file)
    model_object = models.resolve_file(vehicle_file, model)
    vehicle = model_object.read(vehicle_file)
    given = {"speed_kmh": speed_kmh, "steer_deg": steer_deg, "hand_wheel_deg": hand_wheel_deg,
             "rate_deg_s": rate_deg_s, "duration_s": duration_s, "radius_m": radius_m,
             "decel_g": decel_g, "road_class": road_class, "hold_speed": hold_speed}
    # the model options the command line sets: those away from their defaults (each
    # model refuses the ones that do not apply to it)
    options = {k: v for k, v in {"variant": variant, "gyroscopic": gyroscopic,
                                 "relaxation": relaxation, "kinematics_table": kinematics_table,
                                 "tire_camber": tire_camber}.items()
               if v != models.get(models.DEFAULT_MODEL).options[k]}
    if circuit is not None:
        options["configuration"] = circuit
    sim = _simulation(model_object, vehicle, maneuver, given, mu, options, strict)
    hop_cap = parse_cap(max_hop_hz, MAX_HOP_HZ, "--max-hop-hz", integer=False)
    spec = None
    if vary:
        spec = _batch_spec(sim, vary, parse_cap(max_batch, MAX_BATCH, "--max-batch"),
                           vehicle_file)
        check_stiffness(spec.variants.params, max_hop_hz=hop_cap, batch=True,
                        option="--max-hop-hz", source=str(vehicle_file))
    elif sim.design is not None:              # a model on the vehicle's design
        check_stiffness(sim.params, max_hop_hz=hop_cap, batch=False, option="--max-hop-hz",
                        source=str(vehicle_file))
    console = Console(stderr=True)
    with OutputFolder(out, run="simulate", force=force) as stage:
        if spec is not None:
            rows = _batch(sim, spec, console)
            _write_batch(rows, stage / "batch_summary.csv")
        else:
            with compile_note(sim.model.name), \
                    console.status(f"simulating {sim.maneuver.description}"):
                result = sim.run()
            report_warnings(result.meta.get("warnings", []), strict)
            summary = _write_run(result, sim.model.name, stage)
    if spec is not None:
        console.print(f"{len(rows)} runs written to {out}/batch_summary.csv", markup=False)
    else:
        _print_summary(console, summary, out)


def default_out(vehicle_file: Path) -> Path:
    """``out/<file stem>_simulate``: the commands' ``out/<stem>_<command>`` layout
    (loads, kc, sensitivity), apart from a sweep's ``out/<stem>``."""
    return Path("out") / f"{vehicle_file.stem}_simulate"


#: Keys of the manoeuvre builders' errors -> the options that set them.
OPTION_OF_KEY = {"speed_kmh": "--speed-kmh", "duration_s": "--duration-s",
                 "rate_deg_s": "--rate-deg-s", "radius_m": "--radius-m", "decel_g": "--decel-g",
                 "road_class": "--road-class", "mu": "--mu", "maneuver": "--maneuver",
                 "steer": "--steer-deg / --hand-wheel-deg", "steer_deg": "--steer-deg",
                 "configuration": "--circuit", "variant": "--variant",
                 "gyroscopic": "--gyroscopic", "relaxation": "--relaxation",
                 "kinematics_table": "--kinematics-table", "tire_camber": "--tire-camber",
                 "steering.ratio": "--steer-deg (the vehicle file has no [steering] ratio)"}


def _simulation(model, vehicle, maneuver: str, given: dict, mu: float, options: dict,
                strict: bool):
    """The one :class:`suspkit.simulation.Simulation` of the command's model, manoeuvre
    and options; the plausibility warnings of a vehicle file's corners are reported
    first (``--strict``: an error), the corners solved once for them and the design;
    the manoeuvre's and the options' errors name the option (``--speed-kmh``)."""
    from suspkit.simulation import Simulation
    from suspkit.vehicle import Vehicle

    source = vehicle
    if isinstance(vehicle, Vehicle):        # a vehicle file: the design chain's solve, once
        from suspkit.design.kinematics import design_points
        from suspkit.vehicle_design import design

        points = design_points(vehicle)
        report_warnings(vehicle_warnings(vehicle, points), strict)
        if model.takes_design:
            source = design(vehicle, size=False, points=points)
    try:
        model_options = model.model_options(options)
        spec = model.spec(maneuver, {k: v for k, v in given.items() if v is not None})
        if mu != 1.0:
            spec = spec.with_friction(mu)
        return Simulation(source, spec, model_options, model=model)
    except SuspkitInputError as err:
        raise _named_option(err) from None


def _named_option(err: SuspkitInputError) -> SuspkitInputError:
    """A manoeuvre builder's error with the option's name as its key (``--speed-kmh``)."""
    if err.source is None and err.key in OPTION_OF_KEY:
        return SuspkitInputError(err.message, key=OPTION_OF_KEY[err.key])
    return err


def _write_run(result, model: str, stage: Path) -> dict:
    """timeseries.csv, summary.json (with the model, parameter notes and tire source of
    ``result.meta``) and the plots of one run into ``stage``; returns the summary."""
    result.to_csv(stage / "timeseries.csv")
    summary = result.summary()
    summary.update(model=model, notes=result.meta["notes"],
                   tire_source=result.meta["tire_source"])
    (stage / "summary.json").write_text(json.dumps(summary, indent=1, allow_nan=False))
    result.report(stage / "report.html", summary)       # and the plots beside it
    return summary


def _print_summary(console: Console, summary: dict, out: Path) -> None:
    for key in SUMMARY_KEYS:
        value = summary[key]
        text = f"{value:.4g}" if isinstance(value, float) else str(value)
        console.print(f"{key:24s} {text}", markup=False)
    console.print(f"written to {out}/ (timeseries.csv, summary.json, *.png, report.html)",
                  markup=False)


@dataclass(frozen=True)
class BatchSpec:
    """A checked ``--vary``: the FIELD as given, its axle (None: a body field), the
    field name, the N values and the vehicle with the field set to all of them."""

    field: str
    axle: str | None
    name: str
    values: np.ndarray
    variants: object          # the model's setup, its parameter field (N,) arrays


def _parse_vary(spec: str, max_batch: float) -> tuple[str, str | None, str, np.ndarray]:
    """(FIELD as given, its axle or None, the field name, the N values) of
    ``FIELD=START:STOP:N``; N is a whole number 1..``max_batch``."""
    field, sep, rng = spec.partition("=")
    parts = rng.split(":")
    if not sep or not field.strip() or len(parts) != 3:
        raise SuspkitInputError(f"{spec!r} is not FIELD=START:STOP:N", key="--vary")
    try:
        start, stop = float(parts[0]), float(parts[1])
    except ValueError:
        raise SuspkitInputError(f"{spec!r}: START and STOP must be numbers",
                                key="--vary") from None
    if not (math.isfinite(start) and math.isfinite(stop)):
        raise SuspkitInputError(f"{spec!r}: START and STOP must be finite", key="--vary")
    try:
        n = int(parts[2])
    except ValueError:
        raise SuspkitInputError(f"{spec!r}: N must be a whole number, got {parts[2]!r}",
                                key="--vary") from None
    if n < 1:
        raise SuspkitInputError(f"{spec!r}: N must be at least 1, got {n}", key="--vary")
    check_cap(n, max_batch, what=f"{spec!r}: a batch of {n} variants", key="--vary",
              option="--max-batch")
    axle, _, name = field.strip().rpartition(".")
    return field.strip(), axle or None, name, np.linspace(start, stop, n)


def _batch_spec(sim, vary: str, max_batch: float, source: Path) -> BatchSpec:
    """The checked batch: every variant's parameters are valid (named by the vehicle
    file and ``--vary``) before anything runs or prints; the field is checked where
    ``Simulation.run_batch`` checks it (the model's ``vary``)."""
    field, axle, name, values = _parse_vary(vary, max_batch)
    try:
        variants = sim.model.vary(sim.setup, field, values)
    except SuspkitInputError as err:
        raise SuspkitInputError(err.message, source=str(source), key="--vary") from None
    return BatchSpec(field, axle, name, values, variants)


COMPILE_S = 11
"""About how long a model's first compile takes on the shared 2-core machine with one
other job running (measured: the 14-DOF model's single run 11 s, one compiled entry
for the right-hand side, Jacobian, signals and event margins; the heavy 6-DOF M2
10 s, the hydro-pneumatic truck 11 s; a loaded machine takes up to twice that; the
numba cache keeps it)."""


def compile_note(model: str):
    """The one-time compile note of a model's compiled code (suspkit.jit_cache)."""
    from suspkit.jit_cache import CompileNote

    return CompileNote(f"the {model} model", COMPILE_S)


def _batch(sim, spec: BatchSpec, console: Console) -> list[dict]:
    n_signals = len(sim.model.signal_names(sim.setup))
    records = int(sim.maneuver.duration_s / 0.01) + 2
    chunk_size = max(1, min(BATCH_CHUNK, BATCH_MEMORY_BYTES // (records * n_signals * 8)))
    rows = []
    with compile_note("14-DOF batch"), \
            Progress(console=console, transient=True) as progress:
        task = progress.add_task(f"batch of {spec.values.size}", total=spec.values.size)
        for start in range(0, spec.values.size, chunk_size):
            chunk = spec.values[start:start + chunk_size]
            for value, run in zip(chunk, sim.run_batch(spec.field, chunk), strict=True):
                summary = run.summary()
                rows.append({spec.field: value, **{key: summary[key] for key in SUMMARY_KEYS}})
            progress.advance(task, chunk.size)
    return rows


def _write_batch(rows: list[dict], path: Path) -> None:
    with path.open("w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
