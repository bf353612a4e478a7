"""``suspkit loads FILE``: static loads of a corner in load cases over a travel
range: a table per case (CSV/JSON), the member envelope (CSV/JSON), a picture
per case (PNG) and report.html.

FILE is a corner file (with ``--vehicle`` for the cases given in g), a
vehicle file (its ``--axle`` corner) or an axle file (a solid dependent axle,
docs/axles.md: a table per case of its link, spring and chassis-pickup forces,
:mod:`suspkit.loads.axle_cases`; ``--vehicle`` names the vehicle whose axle
file it is).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import typer

from suspkit.axle_file import is_axle_file
from suspkit.cli.options import DEFAULT_BUMP, parse_range, parse_steps
from suspkit.errors import SuspkitInputError
from suspkit.file_kinds import is_vehicle_table
from suspkit.files import FORCE_HELP, OutputFolder
from suspkit.hardpoints import Corner, corner_from_dict, read_toml
from suspkit.loads import report
from suspkit.loads.analysis import LoadsAnalysis, analyze
from suspkit.loads.cases import AxleLoading, case_load, load_cases
from suspkit.loads.results import AXIAL_SPLITS
from suspkit.plausibility import WHEELBASE_TOLERANCE
from suspkit.report import figure_png
from suspkit.units import MM_PER_M
from suspkit.vehicle import Vehicle, load_vehicle, vehicle_from_dict

DEFAULT_LOAD_STEPS = 11


def register(app: typer.Typer) -> None:
    app.command("loads")(loads)


def print_notes(what: str, notes: list[str]) -> None:
    """One line for the states of ``what`` that have no compliant equilibrium
    (their columns are empty), with the first reason."""
    if notes:
        print(f"note: {what}: {len(notes)} state(s) without a compliant equilibrium, "
              f"left empty; first at {notes[0]}")


def resolve(file: Path, vehicle_file: Path | None, axle: str | None):
    """(corner, vehicle or None, axle name or None) from the arguments."""
    if axle is not None and axle not in ("front", "rear"):
        raise SuspkitInputError(f"expected front or rear, got {axle!r}", key="--axle")
    data = read_toml(file)
    if is_vehicle_table(data):
        if vehicle_file is not None:
            raise SuspkitInputError("FILE is a vehicle file already: drop --vehicle",
                                    key="--vehicle")
        vehicle = vehicle_from_dict(data, source=str(file), base_dir=file.parent)
        axle = axle or "front"
        corner = vehicle.axle(axle).corner
        if corner is None:
            raise SuspkitInputError("names no corner file", source=str(file),
                                    key=f"{axle}.corner")
        return corner, vehicle, axle
    corner = corner_from_dict(data, source=str(file))
    if vehicle_file is None:
        return corner, None, axle
    vehicle = load_vehicle(vehicle_file)
    axle = axle or _axle_of(vehicle, file)
    _check_stand_in(corner, file, vehicle, axle)
    return corner, vehicle, axle


def _same_file(a: str | Path, b: str | Path) -> bool:
    return Path(a).resolve() == Path(b).resolve()


def _check_stand_in(corner: Corner, file: Path, vehicle: Vehicle, axle: str) -> None:
    """A corner file run for an axle of ``vehicle`` whose own corner is another
    file (a variant of it: bushed, modified) must sit at that axle: its wheel
    center's x within the wheelbase tolerance (:data:`WHEELBASE_TOLERANCE`) of
    the axle corner's (or, without one, a wheelbase from the other axle's);
    else it is another axle's corner and gets the wrong loads and spring."""
    named = vehicle.axle(axle).corner
    other = vehicle.axle("rear" if axle == "front" else "front").corner
    wheelbase = vehicle.wheelbase_m * MM_PER_M
    if named is not None:
        if _same_file(named.source, file):
            return
        expected = float(named.wheel_center_mm[0])
        where = f"its {axle} corner {named.source}"
    elif other is not None:
        expected = float(other.wheel_center_mm[0]) + (wheelbase if axle == "front"
                                                      else -wheelbase)
        where = f"a wheelbase from its corner {other.source}"
    else:
        return
    x = float(corner.wheel_center_mm[0])
    allowed = max(WHEELBASE_TOLERANCE[0] * wheelbase, WHEELBASE_TOLERANCE[1])
    if abs(x - expected) > allowed:
        raise SuspkitInputError(
            f"its wheel center (x = {x:g} mm) is not at the {axle} axle of {vehicle.source} "
            f"(x = {expected:g} mm, {where}): another axle's corner? give the {axle} corner",
            source=str(file), key="--axle")


def _axle_of(vehicle: Vehicle, file: Path) -> str:
    """The vehicle's axle whose corner file is ``file``."""
    for name in ("front", "rear"):
        corner = vehicle.axle(name).corner
        if corner is not None and _same_file(corner.source, file):
            return name
    raise SuspkitInputError("names neither axle's corner file: give --axle front|rear",
                            source=vehicle.source, key="--axle")


def parse_split(text: str) -> str | float:
    if text in AXIAL_SPLITS:
        return text
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not 0.0 <= value <= 1.0:
        raise SuspkitInputError(f"expected {', '.join(AXIAL_SPLITS)} or a fraction 0..1, "
                                f"got {text!r}", key="--axial-split")
    return value


def write_outputs(analysis: LoadsAnalysis, out: Path) -> list[Path]:
    """Per case CSV/JSON and PNG, envelope.csv/json and report.html, into the
    folder ``out`` (a run's staging folder, :class:`suspkit.files.OutputFolder`)."""
    written: list[Path] = []
    png = figure_png(report.envelope_figure(analysis))
    (out / "envelope.png").write_bytes(png)
    written.append(out / "envelope.png")
    figures = [("Member forces over travel, all cases", png)]
    for result in analysis.cases:
        table = result.table
        for suffix, write in (("csv", table.write_csv), ("json", table.write_json)):
            write(out / f"{table.name}.{suffix}")
            written.append(out / f"{table.name}.{suffix}")
        i = report.peak_state(result)
        state = analysis.motion[i]
        title = (f"{analysis.corner.name}: {result.case.name} ({result.case.summary()}), "
                 f"travel {state.travel_mm:+g} mm (its largest member force)")
        fig = report.corner_figure(result.states[i], state.points_mm, title, state.spin_axis,
                                   analysis.corner.wheel_radius_mm)
        png = figure_png(fig)
        (out / f"{table.name}.png").write_bytes(png)
        written.append(out / f"{table.name}.png")
        figures.append((f"{result.case.name} at {state.travel_mm:+g} mm "
                        "(its largest member force)", png))
    rows = report.envelope_rows(analysis)
    columns = list(rows[0]) if rows else []
    lines = [",".join(columns)] + [
        ",".join("" if r[c] is None else (repr(r[c]) if isinstance(r[c], float) else str(r[c]))
                 for c in columns) for r in rows]
    (out / "envelope.csv").write_text("\n".join(lines) + "\n")
    meta = dict(analysis.cases[0].table.meta) if analysis.cases else {}
    for key in ("case", "description", "magnitudes", "inside_wheel_lifted", "bushed_notes"):
        meta.pop(key, None)
    meta["cases"] = {r.case.name: r.case.summary() for r in analysis.cases}
    meta["jacking_force_N"] = analysis.jacking_N
    (out / "envelope.json").write_text(json.dumps({"meta": meta, "rows": rows}, indent=1,
                                                  allow_nan=False))
    written += [out / "envelope.csv", out / "envelope.json"]
    links = [p.name for p in written if p.suffix in (".csv", ".json")]
    (out / "report.html").write_text(report.report_html(analysis, figures, links),
                                     encoding="utf-8")
    written.append(out / "report.html")
    return written


def _lifting_cases(names: list[str], cases: dict, design, axle: str | None) -> list[str]:
    """The default cases that lift this axle off the ground (left out of a run
    that did not name them with --case); ``design``: the vehicle's design or None."""
    if design is None or axle is None:
        return []
    loading = AxleLoading.of(design.inputs, axle, design.axle(axle))
    out = []
    for name in names:
        try:
            case_load(cases[name], loading)
        except SuspkitInputError:
            out.append(name)
    return out


def chosen_cases(cases_file: Path | None, case: list[str], has_vehicle: bool
                 ) -> tuple[dict, list[str]]:
    """(every case, the names to run): ``--case`` names, else every case the
    inputs can load (those in g need a vehicle); unknown names refused."""
    all_cases = load_cases(cases_file)
    names = case or [k for k, c in all_cases.items() if has_vehicle or c.explicit]
    if not names:
        raise SuspkitInputError("the built-in cases are in g of a vehicle: give --vehicle, "
                                "or --cases with explicit loads (fz_N ...)", key="--vehicle")
    unknown = [n for n in names if n not in all_cases]
    if unknown:
        raise SuspkitInputError(f"unknown case {unknown[0]!r} (one of {', '.join(all_cases)})",
                                key="--case")
    return all_cases, names


def loads(
    file: Path = typer.Argument(..., metavar="FILE",
                                help="Corner (hardpoint) TOML file, or a vehicle file."),
    vehicle: Path | None = typer.Option(None, "--vehicle", metavar="VEH",
                                        help="Vehicle file for the cases given in g."),
    case: list[str] = typer.Option([], "--case", metavar="NAME",
                                   help="Case to run (repeatable; default all)."),
    cases_file: Path | None = typer.Option(None, "--cases", metavar="TOML",
                                           help="User cases ([cases.NAME] tables)."),
    bump: str = typer.Option(DEFAULT_BUMP, "--bump", metavar="MIN:MAX",
                             help="Wheel travel range in mm (default -50:50)."),
    steps: str | None = typer.Option(None, "--steps", metavar="N",
                                     help=f"States over the range (default {DEFAULT_LOAD_STEPS})."),
    axle: str | None = typer.Option(None, "--axle", metavar="front|rear",
                                    help="Which axle of the vehicle (default: the one whose "
                                         "corner file FILE is)."),
    axial_split: str = typer.Option("equal", "--axial-split", metavar="RULE",
                                    help="Pivot-axis force shared: equal, front, rear or the "
                                         "front pivot's fraction."),
    out: Path | None = typer.Option(None, "--out", metavar="DIR",
                                    help="Output folder (default out/<file stem>_loads)."),
    force: bool = typer.Option(False, "--force", help=FORCE_HELP),
) -> None:
    """Static loads of a corner: member and pickup forces per load case."""
    if is_axle_file(read_toml(file)):
        return axle_loads(file, vehicle, case, cases_file, bump, steps, axle, axial_split, out,
                          force)
    corner, veh, axle_name = resolve(file, vehicle, axle)
    all_cases, names = chosen_cases(cases_file, case, veh is not None)
    from suspkit.vehicle_design import design as vehicle_design

    design = None if veh is None else vehicle_design(veh, size=False)   # once, for every case
    lifted = [] if case else _lifting_cases(names, all_cases, design, axle_name)
    names = [n for n in names if n not in lifted]
    n = DEFAULT_LOAD_STEPS if steps is None else parse_steps(steps)
    travel = np.linspace(*parse_range(bump, "--bump", "mm"), n)
    split = parse_split(axial_split)
    folder = OutputFolder(out or Path("out") / f"{file.stem}_loads", run="loads", force=force)
    with folder as stage:
        analysis = analyze(corner, [all_cases[k] for k in names], travel, design=design,
                           axle=axle_name, axial_split=split)
        written = write_outputs(analysis, stage)
    print(f"{corner.name} ({corner.type}, {file}), axle {axle_name or '-'}: "
          f"{len(names)} cases x {n} states")
    if lifted:
        print(f"left out (they lift the axle off the ground): {', '.join(lifted)}")
    for result in analysis.cases:
        print_notes(f"{result.case.name} (bushed_* columns)", result.table.meta["bushed_notes"])
    print(f"{'member':<10} {'max tension N':>14} {'case @ travel':<28} "
          f"{'max compression N':>18} case @ travel")
    for env in analysis.envelope:
        def cell(ext):
            return ("-", "") if ext is None else (f"{ext.value_N:.0f}",
                                                  f"{ext.case} @ {ext.travel_mm:+g} mm")
        t, c = cell(env.tension), cell(env.compression)
        print(f"{env.member:<10} {t[0]:>14} {t[1]:<28} {c[0]:>18} {c[1]}")
    print("wrote:")
    for path in written:
        print(f"  {folder.path / path.name}")


def _vehicle_axle_of(vehicle: Vehicle, file: Path, axle: str | None) -> str:
    """The axle of ``vehicle`` whose axle file is ``file`` (``--axle`` when given)."""
    names = [axle] if axle is not None else ["front", "rear"]
    for name in names:
        named = vehicle.axle(name).axle_file
        if named is not None and _same_file(named.source, file):
            return name
    raise SuspkitInputError(f"names {file} for neither axle (its [front] / [rear] axle = "
                            "\"...\")" if axle is None else
                            f"its {axle} axle is not {file}", source=vehicle.source,
                            key="--vehicle" if axle is None else "--axle")


def axle_loads(file: Path, vehicle: Path | None, case: list[str], cases_file: Path | None,
               bump: str, steps: str | None, axle: str | None, axial_split: str,
               out: Path | None, force: bool) -> None:
    """``suspkit loads AXLEFILE``: one table per case (CSV/JSON) of a solid axle's
    forces over equal wheel travel; every input checked before any output."""
    from suspkit.axle_file import load_axle
    from suspkit.linkage.dependent import DependentAxle
    from suspkit.loads.axle import AxleStatics
    from suspkit.loads.axle_cases import case_table, wheel_loads

    if axle is not None and axle not in ("front", "rear"):
        raise SuspkitInputError(f"expected front or rear, got {axle!r}", key="--axle")
    if axle is not None and vehicle is None:
        raise SuspkitInputError("--axle picks the axle of a --vehicle: give --vehicle",
                                key="--axle")
    solved = DependentAxle(load_axle(file))         # building it checks lock / free
    statics = AxleStatics(solved, parse_split(axial_split))
    all_cases, names = chosen_cases(cases_file, case, vehicle is not None)
    loading = None
    if vehicle is not None:
        from suspkit.vehicle_design import design as vehicle_design

        veh = load_vehicle(vehicle)
        axle_name = _vehicle_axle_of(veh, file, axle)
        loading = AxleLoading.of(veh, axle_name, vehicle_design(veh, size=False).axle(axle_name))
    loads, lifted = {}, []
    for name in names:
        try:
            loads[name] = wheel_loads(all_cases[name], loading, str(file))
        except SuspkitInputError:
            if case:                       # a case asked for by name: its error stands
                raise
            lifted.append(name)
    n = DEFAULT_LOAD_STEPS if steps is None else parse_steps(steps)
    travel = np.linspace(*parse_range(bump, "--bump", "mm"), n)
    solved.solve(travel, travel)           # every state reachable before any output
    axle_file = solved.axle
    meta = {"file": str(file), "name": axle_file.name, "type": axle_file.type,
            "frame": "ISO 8855 vehicle frame, body fixed", "units": "N, N m, mm",
            "signs": "member forces + = tension; chassis_* = force on the chassis",
            "axial_split": statics.share}
    folder = OutputFolder(out or Path("out") / f"{file.stem}_loads", run="loads", force=force)
    tables = []
    with folder as stage:
        for name, pair in loads.items():
            table = case_table(statics, all_cases[name], pair, travel, meta)
            tables.append(table)
            for suffix, write in (("csv", table.write_csv), ("json", table.write_json)):
                write(stage / f"{table.name}.{suffix}")
    print(f"{axle_file.name} ({axle_file.type}, {file}): {len(tables)} cases x {n} states")
    if lifted:
        print(f"left out (they lift a wheel off the ground): {', '.join(lifted)}")
    members = [c for c in tables[0].column_names if c.endswith(("_N", "_N_left", "_N_right"))
               and not c.startswith(("chassis_", "f", "equilibrium"))] if tables else []
    print(f"{'member':<22} {'max tension N':>14} {'case':<18} {'max compression N':>18} case")
    for column in members:
        peaks = [(float(np.max(t[column])), float(np.min(t[column])), t.name) for t in tables]
        top, bottom = max(peaks), min(peaks, key=lambda p: p[1])
        print(f"{column:<22} {max(top[0], 0.0):>14.0f} {top[2]:<18} "
              f"{min(bottom[1], 0.0):>18.0f} {bottom[2]}")
    print("wrote:")
    for table in tables:
        for suffix in ("csv", "json"):
            print(f"  {folder.path / f'{table.name}.{suffix}'}")
