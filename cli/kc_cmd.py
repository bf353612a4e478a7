"""``suspkit kc FILE``: compliance (K&C) of a corner with its ``[bushings]``
over a bump sweep, in sweep's file layout: ``DIR/kc.csv``, ``kc.json``
(``{"meta", "rows"}``), the 6x6 compliance matrices at the contact point and
the wheel center per state ``kc_matrix.csv`` / ``kc_matrix.json``
(:mod:`suspkit.loads.kc`), ``kc.png`` and ``report.html``."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import typer

from suspkit.cli import strict
from suspkit.cli.loads_cmd import print_notes, resolve
from suspkit.cli.options import DEFAULT_BUMP, DEFAULT_STEPS, parse_range, parse_steps
from suspkit.errors import SuspkitInputError
from suspkit.files import FORCE_HELP, OutputFolder
from suspkit.loads.cases import AxleLoading, case_load, load_cases
from suspkit.loads.kc import KC_COLUMNS, kc_sweep, kc_warnings, require_bushings
from suspkit.loads.report import kc_figure, kc_report_html
from suspkit.report import figure_png


def register(app: typer.Typer) -> None:
    app.command("kc")(kc)


def kc(
    file: Path = typer.Argument(..., metavar="FILE",
                                help="Corner (hardpoint) TOML file with [bushings], or a "
                                     "vehicle file."),
    vehicle: Path | None = typer.Option(None, "--vehicle", metavar="VEH",
                                        help="Vehicle file, for a --case given in g."),
    case: str | None = typer.Option(None, "--case", metavar="NAME",
                                    help="Load case for the kinematic + compliant curves."),
    cases_file: Path | None = typer.Option(None, "--cases", metavar="TOML",
                                           help="User cases ([cases.NAME] tables)."),
    bump: str = typer.Option(DEFAULT_BUMP, "--bump", metavar="MIN:MAX",
                             help="Wheel travel range in mm (default -50:50)."),
    steps: str | None = typer.Option(None, "--steps", metavar="N",
                                     help=f"States (default {DEFAULT_STEPS})."),
    axle: str | None = typer.Option(None, "--axle", metavar="front|rear",
                                    help="Which axle of the vehicle."),
    out: Path | None = typer.Option(None, "--out", metavar="DIR",
                                    help="Output folder (default out/<file stem>_kc)."),
    force: bool = typer.Option(False, "--force", help=FORCE_HELP),
) -> None:
    """Compliance steer and camber, wheel-center compliance over a bump sweep."""
    corner, veh, axle_name = resolve(file, vehicle, axle)
    require_bushings(corner)
    loaded = None
    if case is not None:
        cases = load_cases(cases_file)
        if case not in cases:
            raise SuspkitInputError(f"unknown case {case!r} (one of {', '.join(cases)})",
                                    key="--case")
        loading = None
        if veh is not None and axle_name:
            from suspkit.vehicle_design import design

            loading = AxleLoading.of(veh, axle_name, design(veh, size=False).axle(axle_name))
        loaded = case_load(cases[case], loading, corner.source)
    n = DEFAULT_STEPS if steps is None else parse_steps(steps)
    travel = np.linspace(*parse_range(bump, "--bump", "mm"), n)
    folder = OutputFolder(out or Path("out") / f"{file.stem}_kc", run="kc", force=force)
    with folder as stage:
        sweep = kc_sweep(corner, travel, loaded)
        table = sweep.table
        table.write_csv(stage / "kc.csv")
        table.write_json(stage / "kc.json")
        matrix_meta = {k: table.meta[k] for k in ("file", "corner", "type")}
        sweep.matrices.write_csv(stage / "kc_matrix.csv")
        sweep.matrices.write_json(stage / "kc_matrix.json", matrix_meta)
        png = figure_png(kc_figure(table))
        (stage / "kc.png").write_bytes(png)
        links = ["kc.csv", "kc.json", "kc_matrix.csv", "kc_matrix.json"]
        (stage / "report.html").write_text(kc_report_html(table, png, links), encoding="utf-8")
    strict.report(kc_warnings(table), strict=False)
    print(f"{corner.name} ({corner.type}, {file}): {n} states")
    print_notes(f"case {case}", table.meta.get("notes", []))
    i0 = int(np.argmin(np.abs(table["travel_mm"])))
    print(f"at travel {table['travel_mm'][i0]:+g} mm" + (f" (about {case}: second column)"
                                                         if "toe_loaded_deg" in table else ""))
    for name in KC_COLUMNS:
        loaded = f"  {table[f'loaded_{name}'][i0]:+.4g}" if f"loaded_{name}" in table else ""
        print(f"  {name:<40} {table[name][i0]:+.4g}{loaded}")
    if "toe_loaded_deg" in table:
        for key in ("camber", "toe"):
            print(f"  {key}_deg under {case:<28} {table[f'{key}_deg'][i0]:+.4f} -> "
                  f"{table[f'{key}_loaded_deg'][i0]:+.4f} (first order "
                  f"{table[f'{key}_loaded_linear_deg'][i0]:+.4f})")
    print("wrote:")
    for name in ("kc.csv", "kc.json", "kc_matrix.csv", "kc_matrix.json", "kc.png",
                 "report.html"):
        print(f"  {folder.path / name}")
