"""``suspkit design VEHICLE [--json] [--target KEY=VALUE ...]``: the design
calculations of a vehicle file, each value labelled file / kinematics /
computed; with targets, the springs and bars that meet them."""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING

import typer
from rich.console import Console
from rich.markup import escape
from rich.table import Table

from suspkit.cli.strict import report as report_warnings
from suspkit.cli.strict import strict_option
from suspkit.errors import SuspkitInputError
from suspkit.fields import field
from suspkit.files import FORCE_HELP, check_output_file, write_output_file
from suspkit.plausibility import vehicle_warnings
from suspkit.vehicle import TARGET_KEYS, check_targets

if TYPE_CHECKING:
    from suspkit.design.results import VehicleDesign
    from suspkit.fields import Quantity, Section

SOURCE_STYLE = {"file": "cyan", "kinematics": "green", "computed": "dim", "struts": "magenta"}


def register(app: typer.Typer) -> None:
    app.command("design")(design_command)


def design_command(
    vehicle: Path = typer.Argument(..., metavar="VEHICLE", help="Vehicle TOML file."),
    json_output: bool = typer.Option(False, "--json", help="Print one JSON object."),
    target: list[str] = typer.Option(
        None, "--target", metavar="KEY=VALUE",
        help="A sizing target over the file's [targets], e.g. roll_gradient_deg_per_g=6.5 "
             f"(keys: {', '.join(sorted(TARGET_KEYS))}). Repeatable."),
    strict: bool = strict_option(),
    out: Path | None = typer.Option(None, "--out", metavar="FILE",
                                    help="Also write the JSON object to FILE."),
    force: bool = typer.Option(False, "--force", help=FORCE_HELP),
) -> None:
    """Ride, roll, load transfer, rollover and understeer of a vehicle file."""
    import suspkit as sk  # the chain (scipy, the solver) loads when the command runs

    if out is not None:
        check_output_file(out, option="--out", force=force, inputs=(vehicle,))
    car = sk.load_vehicle(vehicle)
    points = sk.design_points(car)      # the chain's solve step, once
    report_warnings(vehicle_warnings(car, points), strict)
    result = sk.design(car, parse_targets(target or []), points=points)
    text = json.dumps(result.to_json(), indent=2, allow_nan=False)
    if out is not None:
        write_output_file(out, text + "\n", option="--out", force=force, inputs=(vehicle,))
    if json_output:
        typer.echo(text)
        return
    print_result(result, Console())
    if out is not None:
        print(f"wrote {out}")


def parse_targets(items: list[str]) -> dict[str, float | str]:
    """``KEY=VALUE`` strings -> targets (numbers, except roll_gradient_method),
    checked like a vehicle file's ``[targets]`` table."""
    targets: dict[str, float | str] = {}
    for item in items:
        key, sep, value = item.partition("=")
        key = key.strip()
        if not sep or key not in TARGET_KEYS:
            raise SuspkitInputError(f"{item!r}: expected KEY=VALUE with KEY one of "
                                    f"{', '.join(sorted(TARGET_KEYS))}", key="--target")
        if key == "roll_gradient_method":
            targets[key] = value.strip()
            continue
        try:
            number = float(value)
        except ValueError:
            raise SuspkitInputError(f"{item!r}: {value!r} is not a number",
                                    key="--target") from None
        targets[key] = number
    return check_targets(targets, source="--target")


ROUND_OFF = 1e-9
"""A computed value this small (in its unit) is round-off of an exact zero (the
roll steer of a symmetric unsteered axle, -2e-14 deg/deg): shown as 0."""


def _format(value) -> str:
    """A cell's text: numbers to 6 significant figures, round-off shown as 0,
    flags as yes / no, absent as -."""
    if value is None:
        return "-"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return "0" if abs(value) < ROUND_OFF else f"{value:.6g}"
    if isinstance(value, tuple):
        return ", ".join(_format(v) for v in value)
    return str(value)


def _cell(quantity: Quantity | None) -> tuple[str, str]:
    if quantity is None:
        return "", ""
    style = SOURCE_STYLE.get(quantity.source, "")
    return escape(_format(quantity.value)), f"[{style}]{escape(quantity.source)}[/]"


def _quantity(key: str) -> str:
    """The registry's words for a quantity (its label; the JSON keeps the name)."""
    return escape(field(key).label)


def _axle_table(title: str, front_section: Section, rear_section: Section) -> Table:
    front, rear = front_section.quantities(), rear_section.quantities()
    table = Table(title=escape(title))
    for col in ("quantity", "unit", "front", "source", "rear", "source"):
        table.add_column(col, justify="right" if col in ("front", "rear") else "left",
                         overflow="fold")
    for key in dict.fromkeys([*front, *rear]):
        table.add_row(_quantity(key), field(key).unit, *_cell(front.get(key)),
                      *_cell(rear.get(key)))
    return table


def _vehicle_table(title: str, section: Section) -> Table:
    table = Table(title=escape(title))
    for col in ("quantity", "unit", "value", "source"):
        table.add_column(col, justify="right" if col == "value" else "left", overflow="fold")
    for key, quantity in section.quantities().items():
        table.add_row(_quantity(key), field(key).unit, *_cell(quantity))
    return table


def print_result(result: VehicleDesign, console: Console) -> None:
    """Rich tables (views of the result's sections, units from the field
    registry): axles, vehicle, sizing (if any), then the notes."""
    console.print(_axle_table(f"{result.name}: axles (per wheel; roll stiffness per axle)",
                              result.front, result.rear))
    console.print(_vehicle_table(f"{result.name}: vehicle", result.vehicle))
    if result.sizing is not None:
        console.print(_axle_table("sizing for the targets", result.sizing.front,
                                  result.sizing.rear))
        console.print(_vehicle_table("sizing targets", result.sizing.vehicle))
    for note in result.notes:
        console.print(f"note: {note}", markup=False, highlight=False)
