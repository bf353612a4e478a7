"""``suspkit sweep FILE``: bump / roll / steer sweeps and a bump x steer grid of
one corner, written as CSV, JSON (``{"meta", "rows"}``), PNG plots and a
self-contained ``report.html``.

Options are parsed here rather than by Click so that every mistake (``--bump=abc``,
``--steps=0``, MIN > MAX, an unknown format) is one line on stderr and exit 2.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import typer
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

from suspkit import report
from suspkit.axle_file import is_axle_file
from suspkit.cli.options import DEFAULT_BUMP, DEFAULT_STEPS, parse_number, parse_range, parse_steps
from suspkit.cli.strict import report as report_warnings
from suspkit.cli.strict import strict_option
from suspkit.errors import SuspkitInputError
from suspkit.file_kinds import is_vehicle_table
from suspkit.files import FORCE_HELP, OutputFolder
from suspkit.hardpoints import Corner, corner_from_dict, read_toml
from suspkit.limits import MAX_STATES, check_cap, parse_cap
from suspkit.plausibility import corner_warnings
from suspkit.table import SweepTable
from suspkit.vehicle import vehicle_from_dict

FORMATS = ("csv", "json", "png", "html")
DEFAULT_GRID_STEPS = 21


def register(app: typer.Typer) -> None:
    app.command("sweep")(sweep)


@dataclass(frozen=True)
class SweepRequest:
    """One sweep to run: its kind, the input arrays and the extra arguments."""

    kind: str
    values: np.ndarray                  # travel_mm (bump), roll_deg, rack_mm (steer)
    rack_mm: np.ndarray | None = None   # grid only
    travel_mm: float = 0.0              # steer only
    wheelbase_mm: float | None = None

    @property
    def states(self) -> int:
        """The states this sweep solves (per side)."""
        return self.values.size * (1 if self.rack_mm is None else self.rack_mm.size)


def parse_formats(text: str) -> list[str]:
    """``"csv,json"`` -> ["csv", "json"]; each one of FORMATS."""
    formats = [f.strip().lower() for f in text.split(",") if f.strip()]
    if not formats:
        raise SuspkitInputError(f"no format given (any of {','.join(FORMATS)})", key="--format")
    unknown = [f for f in formats if f not in FORMATS]
    if unknown:
        raise SuspkitInputError(f"unknown format {unknown[0]!r} (any of {','.join(FORMATS)})",
                                key="--format")
    return list(dict.fromkeys(formats))


def plan_sweeps(*, bump: str | None, roll: str | None, steer: str | None, steps: str | None,
                travel: str | None, wheelbase: str | None, grid: bool,
                default_wheelbase_mm: float | None = None,
                max_states: float = MAX_STATES) -> list[SweepRequest]:
    """The sweeps the options ask for (bump -50:50 mm, 51 states when none is named).
    ``default_wheelbase_mm`` (a vehicle file's) applies when --wheelbase is not given;
    more than ``max_states`` states in all is refused."""
    requests = _plan(bump=bump, roll=roll, steer=steer, steps=steps, travel=travel,
                     wheelbase=wheelbase, grid=grid, default_wheelbase_mm=default_wheelbase_mm)
    total = sum(r.states for r in requests)
    n = requests[0].values.size
    what = (f"a {n} x {n} grid is {total} states" if grid
            else f"{len(requests)} sweep(s) of {n} states are {total} states")
    check_cap(total, max_states, what=what, key="--steps", option="--max-states")
    return requests


def _plan(*, bump, roll, steer, steps, travel, wheelbase, grid,
          default_wheelbase_mm) -> list[SweepRequest]:
    wheelbase_mm = default_wheelbase_mm if wheelbase is None else parse_number(
        wheelbase, "--wheelbase", "mm", positive=True)
    if travel is not None and (steer is None or grid):
        raise SuspkitInputError("sets the wheel travel of a steer sweep: give --steer too "
                                "(a --grid spans --bump instead)", key="--travel")
    travel_mm = 0.0 if travel is None else parse_number(travel, "--travel", "mm")
    if grid:
        if roll is not None:
            raise SuspkitInputError("a --grid is bump x steer: run roll separately", key="--roll")
        if steer is None:
            raise SuspkitInputError("needs --steer=MIN:MAX (the rack range in mm)", key="--grid")
        n = DEFAULT_GRID_STEPS if steps is None else parse_steps(steps)
        travels = np.linspace(*parse_range(bump or DEFAULT_BUMP, "--bump", "mm"), n)
        racks = np.linspace(*parse_range(steer, "--steer", "mm"), n)
        return [SweepRequest("grid", travels, rack_mm=racks, wheelbase_mm=wheelbase_mm)]
    n = DEFAULT_STEPS if steps is None else parse_steps(steps)
    requests = []
    if bump is not None or (roll is None and steer is None):
        requests.append(SweepRequest("bump", np.linspace(*parse_range(bump or DEFAULT_BUMP,
                                                                      "--bump", "mm"), n)))
    if roll is not None:
        requests.append(SweepRequest("roll", np.linspace(*parse_range(roll, "--roll", "deg"), n)))
    if steer is not None:
        requests.append(SweepRequest("steer", np.linspace(*parse_range(steer, "--steer", "mm"), n),
                                     travel_mm=travel_mm, wheelbase_mm=wheelbase_mm))
    return requests


def load_sweep_corner(file: Path, axle: str) -> tuple[Corner, float | None]:
    """The corner to sweep: the file itself, or the ``axle`` corner of a vehicle
    file (then with the vehicle's wheelbase in mm, else None)."""
    if axle not in ("front", "rear"):
        raise SuspkitInputError(f"expected front or rear, got {axle!r}", key="--axle")
    data = read_toml(file)
    if not is_vehicle_table(data):
        return corner_from_dict(data, source=str(file)), None
    vehicle = vehicle_from_dict(data, source=str(file), base_dir=file.parent)
    corner = getattr(vehicle, axle).corner
    if corner is None:
        raise SuspkitInputError("names no corner file: nothing to sweep", source=str(file),
                                key=f"{axle}.corner")
    return corner, vehicle.wheelbase_m * 1e3


def run_sweep(corner: Corner, request: SweepRequest, progress=None) -> SweepTable:
    """Run one planned sweep on the corner (the kinematics API of suspkit.sweep)."""
    from suspkit import sweep as sweeps

    if request.kind == "bump":
        return sweeps.bump_sweep(corner, travel_mm=request.values)
    if request.kind == "roll":
        return sweeps.roll_sweep(corner, roll_deg=request.values)
    if request.kind == "steer":
        return sweeps.steer_sweep(corner, rack_mm=request.values, travel_mm=request.travel_mm,
                                  wheelbase_mm=request.wheelbase_mm)
    return sweeps.grid_sweep(corner, travel_mm=request.values, rack_mm=request.rack_mm,
                             wheelbase_mm=request.wheelbase_mm, progress=progress)


def _run_with_progress(corner: Corner, request: SweepRequest) -> SweepTable:
    if request.kind != "grid":
        return run_sweep(corner, request)
    columns = (TextColumn("grid sweep"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn())
    with Progress(*columns, console=Console(stderr=True), transient=True) as bar:
        task = bar.add_task("grid", total=None)

        def advance(done: int, total: int) -> None:
            bar.update(task, completed=done, total=total)

        return run_sweep(corner, request, progress=advance)


def _range_text(table: SweepTable, quantity: report.Quantity, digits: int = 3) -> str:
    """``min..max`` over every column (both wheels) holding the quantity."""
    values = np.concatenate([table[name] for _, name in report.side_columns(table,
                                                                           quantity.column)]
                            or [np.array([np.nan])])
    values = values[np.isfinite(values)]
    if not values.size:
        return "-"
    return f"{values.min():+.{digits}f}..{values.max():+.{digits}f}"


CORNER_SUMMARY = ((report.CAMBER, 3), (report.TOE, 3), (report.RC_HEIGHT, 1))


def summary_lines(tables: list[SweepTable], quantities=CORNER_SUMMARY) -> list[str]:
    """Per sweep, one line: states, input range, the ranges of ``quantities``
    ((field, digits): a corner's camber / toe / roll-center height; both wheels
    where two-sided) and the worst closure residual."""
    lines = []
    for table in tables:
        inputs = [report.SWEEP_AXES[table.name]]
        if table.name == "grid":
            inputs.append(report.GRID_FAMILY)
        words = [f"{table.name:<5} {len(table):>5} states"]
        words += [f"{q.label} {table[q.column].min():+g}..{table[q.column].max():+g} {q.unit}"
                  for q in inputs]
        words += [f"{q.label} {_range_text(table, q, digits)} {q.unit}"
                  for q, digits in quantities]
        if "closure_residual_mm" in table:
            words.append(f"closure <= {np.max(table['closure_residual_mm']):.1e} mm")
        lines.append("  ".join(words))
    return lines


def write_outputs(corner: Corner, tables: list[SweepTable], out: Path,
                  formats: list[str]) -> list[Path]:
    """Write each table of a corner's sweeps in the requested formats, and
    report.html, into the folder ``out`` (a run's staging folder,
    :class:`suspkit.files.OutputFolder`); returns the files."""
    from suspkit.sweep import design_point

    meta = {"file": corner.source, "corner": corner.name, "type": corner.type,
            "frame": "ISO 8855 (x forward, y left, z up), body fixed; left corner",
            "units": "mm, deg"}
    return write_report(tables, out, formats, title=f"{corner.name}: suspension kinematics",
                        meta=meta, summary=lambda: report.design_summary(design_point(corner),
                                                                         tables))


def write_report(tables: list[SweepTable], out: Path, formats: list[str], *, title: str,
                 meta: dict, summary, groups=report.PANEL_GROUPS) -> list[Path]:
    """Write each table in the requested formats (CSV, JSON, PNG with the panel
    ``groups``) and report.html (``title``, ``meta``, the summary rows
    ``summary()`` returns) into ``out``; returns the files."""
    written: list[Path] = []
    figures = []
    data_writers = {"csv": SweepTable.write_csv, "json": SweepTable.write_json}
    for table in tables:
        for suffix, write in data_writers.items():
            if suffix in formats:
                write(table, out / f"{table.name}.{suffix}")
                written.append(out / f"{table.name}.{suffix}")
        if "png" in formats or "html" in formats:
            png = report.sweep_png(table, groups)
            figures.append((table, png))
            if "png" in formats:
                (out / f"{table.name}.png").write_bytes(png)
                written.append(out / f"{table.name}.png")
    if "html" in formats:
        links = [p.name for p in written if p.suffix in (".csv", ".json")]
        page = report.report_html(title=title, meta=meta, summary=summary(), figures=figures,
                                  links=links)
        (out / "report.html").write_text(page, encoding="utf-8")
        written.append(out / "report.html")
    return written


def sweep(
    file: Path = typer.Argument(..., metavar="FILE",
                                help="Hardpoint (corner) TOML file, an axle file or a "
                                     "vehicle file."),
    bump: str | None = typer.Option(None, "--bump", metavar="MIN:MAX",
                                    help="Bump sweep, wheel travel in mm (default -50:50)."),
    roll: str | None = typer.Option(None, "--roll", metavar="MIN:MAX",
                                    help="Roll sweep, body roll in deg (ISO sign)."),
    steer: str | None = typer.Option(None, "--steer", metavar="MIN:MAX",
                                     help="Steer sweep, rack displacement in mm (+ = toward +y)."),
    steps: str | None = typer.Option(None, "--steps", metavar="N",
                                     help=f"States per sweep (default {DEFAULT_STEPS}; "
                                          f"per axis for --grid, default {DEFAULT_GRID_STEPS})."),
    out: Path | None = typer.Option(None, "--out", metavar="DIR",
                                    help="Output folder (default out/<file stem>)."),
    formats: str = typer.Option(",".join(FORMATS), "--format", metavar="LIST",
                                help="Comma-separated: csv,json,png,html."),
    travel: str | None = typer.Option(None, "--travel", metavar="MM",
                                      help="Wheel travel of the steer sweep in mm (default 0)."),
    wheelbase: str | None = typer.Option(None, "--wheelbase", metavar="MM",
                                         help="Wheelbase in mm, for Ackermann %."),
    grid: bool = typer.Option(False, "--grid", help="Bump x steer grid over --bump and --steer."),
    axle: str = typer.Option("front", "--axle", metavar="front|rear",
                             help="Vehicle file: which axle's corner (its wheelbase is used)."),
    strict: bool = strict_option(),
    force: bool = typer.Option(False, "--force", help=FORCE_HELP),
    max_states: str | None = typer.Option(None, "--max-states", metavar="N",
                                          help="Cap on the states of all sweeps "
                                               f"(default {MAX_STATES})."),
) -> None:
    """Run kinematic sweeps of a corner or an axle file and write tables, plots
    and report.html."""
    cap = parse_cap(max_states, MAX_STATES, "--max-states")
    if is_axle_file(read_toml(file)):
        given = {"--steer": steer is not None, "--grid": grid, "--travel": travel is not None,
                 "--wheelbase": wheelbase is not None, "--axle": axle != "front"}
        if any(given.values()):
            option = next(k for k, v in given.items() if v)
            raise SuspkitInputError("an axle file takes --bump and --roll sweeps only (no "
                                    "shipped axle type is steered)", source=str(file),
                                    key=option)
        requests = plan_sweeps(bump=bump, roll=roll, steer=None, steps=steps, travel=None,
                               wheelbase=None, grid=False, default_wheelbase_mm=None,
                               max_states=cap)
        sweep_axle(file, requests, parse_formats(formats), out, force)
        return
    corner, wheelbase_mm = load_sweep_corner(file, axle)
    requests = plan_sweeps(bump=bump, roll=roll, steer=steer, steps=steps, travel=travel,
                           wheelbase=wheelbase, grid=grid, default_wheelbase_mm=wheelbase_mm,
                           max_states=cap)
    from suspkit.linkage import backend
    from suspkit.sweep import design_point

    backend.expect_states(2 * sum(r.states for r in requests))   # both sides, at most
    report_warnings(corner_warnings(corner, design_point(corner)), strict)
    chosen = parse_formats(formats)
    stem = file.stem if wheelbase_mm is None else f"{file.stem}_{axle}"
    folder = OutputFolder(out or Path("out") / stem, run="sweep", force=force)
    with folder as stage:
        tables = [_run_with_progress(corner, request) for request in requests]
        written = write_outputs(corner, tables, stage, chosen)
    print(f"{corner.name} ({corner.type}, {file})")
    for line in summary_lines(tables):
        print(line)
    print("wrote:")
    for path in written:
        print(f"  {folder.path / path.name}")


def sweep_axle(file: Path, requests: list[SweepRequest], formats: list[str], out: Path | None,
               force: bool) -> None:
    """The bump / roll sweeps of an axle file (suspkit.axle_sweep), written as a
    corner's are; the summary table holds the solved design values."""
    from suspkit.axle_file import AXLE_TYPES, axle_from_dict
    from suspkit.axle_sweep import axle_bump_sweep, axle_roll_sweep
    from suspkit.fields import field
    from suspkit.linkage import backend
    from suspkit.linkage.dependent import DependentAxle, axle_roll_values

    axle_file = axle_from_dict(read_toml(file), source=str(file))
    DependentAxle(axle_file)          # the load-time lock / free check, before any output
    backend.expect_states(sum(r.states for r in requests))
    run = {"bump": axle_bump_sweep, "roll": axle_roll_sweep}
    folder = OutputFolder(out or Path("out") / file.stem, run="sweep", force=force)

    def summary() -> list[report.SummaryRow]:
        values = axle_roll_values(axle_file)
        rows = []
        for key in ("roll_center_height_mm", "roll_steer_deg_per_deg",
                    "roll_camber_deg_per_deg", "spring_motion_ratio", "track_mm"):
            spec = field(key)
            rows.append(report.SummaryRow(spec.label, f"{getattr(values, key):.{spec.digits}f}",
                                          spec.unit or "-", spec.note))
        return rows

    with folder as stage:
        tables = [run[r.kind](axle_file, r.values) for r in requests]
        meta = {"file": str(file), "axle": axle_file.name,
                "type": f"{axle_file.type}: {AXLE_TYPES[axle_file.type].about}",
                "frame": "ISO 8855 (x forward, y left, z up), body fixed; both wheels",
                "units": "mm, deg"}
        written = write_report(tables, stage, formats, title=f"{axle_file.name}: axle "
                               "kinematics", meta=meta, summary=summary,
                               groups=report.AXLE_PANEL_GROUPS)
    print(f"{axle_file.name} ({axle_file.type}, {file})")
    quantities = ((report.RC_HEIGHT, 1), (field("roll_steer_deg_per_deg"), 4),
                  (field("lateral_shift_mm"), 3), (report.CAMBER, 3))
    for line in summary_lines(tables, quantities):
        print(line)
    print("wrote:")
    for path in written:
        print(f"  {folder.path / path.name}")
