"""``suspkit sensitivity FILE``: exact derivatives of every sweep column with
respect to every hardpoint coordinate and wheel parameter (implicit function
theorem on the loop closure), written as tables, a heat map and a tornado plot."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import typer

from suspkit.cli.options import DEFAULT_BUMP, parse_number, parse_range, parse_steps
from suspkit.cli.sweep_cmd import load_sweep_corner
from suspkit.errors import SuspkitInputError
from suspkit.file_kinds import is_vehicle_table
from suspkit.files import FORCE_HELP, OutputFolder
from suspkit.hardpoints import read_toml
from suspkit.limits import MAX_SENSITIVITY_STATES, check_cap, parse_cap
from suspkit.study import sensitivity_report as report
from suspkit.study.sensitivity import (
    AntiGeometry,
    bump_sensitivity,
    roll_sensitivity,
    steer_sensitivity,
)
from suspkit.vehicle import vehicle_from_dict

DEFAULT_SENSITIVITY_STEPS = 21


def register(app: typer.Typer) -> None:
    app.command("sensitivity")(sensitivity)


def sensitivity(
    file: Path = typer.Argument(..., metavar="FILE",
                                help="Hardpoint (corner) TOML file, or a vehicle file."),
    bump: str = typer.Option(DEFAULT_BUMP, "--bump", metavar="MIN:MAX",
                             help="Bump travel in mm (default -50:50)."),
    steps: str | None = typer.Option(None, "--steps", metavar="N",
                                     help=f"States (default {DEFAULT_SENSITIVITY_STEPS})."),
    steer: str | None = typer.Option(None, "--steer", metavar="MIN:MAX",
                                     help="Also a steer sweep, rack in mm."),
    roll: str | None = typer.Option(None, "--roll", metavar="MIN:MAX",
                                    help="Also a roll sweep, body roll in deg (held fixed)."),
    wheelbase: str | None = typer.Option(None, "--wheelbase", metavar="MM",
                                         help="Wheelbase in mm, for Ackermann %."),
    metric: str = typer.Option("camber_gain_deg_per_mm", "--metric", metavar="COLUMN",
                               help="Column of the tornado plot."),
    axle: str = typer.Option("front", "--axle", metavar="front|rear",
                             help="Vehicle file: which axle's corner (anti % and wheelbase)."),
    out: Path | None = typer.Option(None, "--out", metavar="DIR",
                                    help="Output folder (default out/<file stem>_sensitivity)."),
    max_states: str | None = typer.Option(
        None, "--max-states", metavar="N",
        help=f"Cap on the states over all sweeps (default {MAX_SENSITIVITY_STATES}; about "
             "11 ms and 55 kB of derivatives each)."),
    force: bool = typer.Option(False, "--force", help=FORCE_HELP),
) -> None:
    """Exact sensitivities of the sweep columns to the hardpoints."""
    corner, wheelbase_mm = load_sweep_corner(file, axle)
    if wheelbase is not None:
        wheelbase_mm = parse_number(wheelbase, "--wheelbase", "mm", positive=True)
    data = read_toml(file)
    anti = None
    if is_vehicle_table(data):
        anti = AntiGeometry.of(vehicle_from_dict(data, source=str(file), base_dir=file.parent),
                               axle)
    n = DEFAULT_SENSITIVITY_STEPS if steps is None else parse_steps(steps)
    travel = np.linspace(*parse_range(bump, "--bump", "mm"), n)
    racks = None if steer is None else np.linspace(*parse_range(steer, "--steer", "mm"), n)
    rolls = None if roll is None else np.linspace(*parse_range(roll, "--roll", "deg"), n)
    sweeps = 1 + (racks is not None) + (rolls is not None)
    check_cap(sweeps * n, parse_cap(max_states, MAX_SENSITIVITY_STATES, "--max-states"),
              what=f"{sweeps} sweep(s) of {n} states are {sweeps * n} states", key="--steps",
              option="--max-states")
    folder = OutputFolder(out or Path("out") / f"{file.stem}_sensitivity", run="sensitivity",
                          force=force)
    with folder as stage:
        results = [bump_sensitivity(corner, travel, anti)]
        if racks is not None:
            results.append(steer_sensitivity(corner, racks, wheelbase_mm=wheelbase_mm))
        if rolls is not None:
            results.append(roll_sensitivity(corner, rolls))
        if metric not in results[0].columns:
            raise SuspkitInputError(f"unknown column {metric!r} (one of "
                                    f"{', '.join(results[0].columns)})", key="--metric")
        written = []
        for sens in results:
            chosen = next((c for c in (metric, f"{metric}_left") if c in sens.columns),
                          report.key_columns(sens)[0])
            written += [folder.path / p.name for p in report.write_report(sens, stage, chosen)]
        lines = _summary(corner, file, results[0], metric)
        links = [p.name for p in written]
        (stage / "report.html").write_text(report.report_html(
            f"{corner.name}: exact sensitivities", {"file": str(file), "corner": corner.name,
                                                    "type": corner.type}, results, stage,
            lines, links), encoding="utf-8")
        written.append(folder.path / "report.html")
    for line in lines:
        print(line)
    print("wrote:")
    for path in written:
        print(f"  {path}")


def _summary(corner, file: Path, bump_sens, metric: str) -> list[str]:
    """The console summary: size of the tables, the point that moves each key
    column most."""
    lines = [f"{corner.name} ({corner.type}, {file}): {len(bump_sens.parameters)} parameters x "
             f"{len(bump_sens.columns)} columns x {len(bump_sens.inputs)} states, exact (IFT)"]
    for column in dict.fromkeys(("camber_deg", "toe_deg", "roll_center_height_mm", metric)):
        if column in bump_sens.columns:
            name, d, x = report.strongest_point(bump_sens, column)
            lines.append(f"  {column:<26} moved most by {name}: {d:+.4g} per mm "
                         f"(at travel {x:+g} mm)")
    if "camber_gain_deg_per_mm" in bump_sens.columns:
        name, d, x = report.strongest_point(bump_sens, "camber_gain_deg_per_mm")
        lines.append(f"camber gain is moved most by {name}: {1000.0 * d:+.4f} deg/m per mm "
                     f"(at travel {x:+g} mm)")
    return lines
