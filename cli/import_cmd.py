"""``suspkit import FILE``: a Lotus SHARK report point table or a ``name,x,y,z``
CSV -> a hardpoint TOML (ISO 8855 left corner, mm), stating the frame
conversion it applied."""

from __future__ import annotations

import sys
from pathlib import Path

import typer

from suspkit.cli.options import parse_number
from suspkit.errors import SuspkitInputError
from suspkit.files import FORCE_HELP, write_output_file
from suspkit.importers import import_file


def register(app: typer.Typer) -> None:
    app.command("import")(import_points)


def _choice(value: str | None, option: str, choices: tuple[str, ...]) -> str | None:
    if value is not None and value not in choices:
        raise SuspkitInputError(f"expected one of {', '.join(choices)}, got {value!r}",
                                key=option)
    return value


def import_points(
    file: Path = typer.Argument(..., metavar="FILE", help="SHARK report text or name,x,y,z CSV."),
    out: str | None = typer.Option(None, "--out", metavar="FILE",
                                   help="TOML to write (default FILE with .toml; - = stdout)."),
    source_format: str | None = typer.Option(None, "--from", metavar="shark|csv",
                                             help="Input kind (default: detected)."),
    axle: str | None = typer.Option(None, "--axle", metavar="front|rear",
                                    help="SHARK: which suspension, when the report has both."),
    frame: str = typer.Option("iso", "--frame", metavar="iso|lotus",
                              help="CSV: the frame of the rows."),
    units: str = typer.Option("mm", "--units", metavar="mm|m|in", help="CSV: length units."),
    radius: str | None = typer.Option(None, "--radius", metavar="MM",
                                      help="CSV: wheel (tire rolling) radius in mm."),
    kind: str | None = typer.Option(None, "--type", metavar="TYPE",
                                    help="CSV: suspension type (default: from the points)."),
    x_offset: str | None = typer.Option(None, "--x-offset", metavar="MM",
                                        help="Lotus input: ISO x of the wheel center in mm "
                                             "(default 0 front, -wheelbase rear)."),
    fixed_toe: bool = typer.Option(False, "--fixed-toe",
                                   help="CSV: the tie rod is a fixed toe link (steered = false)."),
    name: str | None = typer.Option(None, "--name", help="Corner name in the TOML."),
    force: bool = typer.Option(False, "--force", help=FORCE_HELP),
) -> None:
    """Convert a SHARK point table or a CSV to a hardpoint TOML."""
    source_format = _choice(source_format, "--from", ("shark", "csv"))
    options = {"axle": _choice(axle, "--axle", ("front", "rear")), "name": name}
    if x_offset is not None:
        options["x_offset_mm"] = parse_number(x_offset, "--x-offset", "mm")
    options.update(frame=frame, units=units, kind=kind, steered=not fixed_toe,
                   radius_mm=None if radius is None else parse_number(
                       radius, "--radius", "mm", positive=True))
    imported = import_file(file, source_format=source_format, **options)
    target = None if out == "-" else Path(out) if out else file.with_suffix(".toml")
    text = imported.to_toml()
    if target is None:
        sys.stdout.write(text)
        return
    write_output_file(target, text, option="--out", force=force, inputs=(file,))
    print(f"frame conversion: {imported.conversion}")
    for note in imported.notes:
        print(f"note: {note}")
    print(f"wrote {target} ({imported.data['type']}, {len(imported.data['points'])} points)")
