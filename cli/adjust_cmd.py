"""``suspkit adjust FILE --target COLUMN=VALUE ...``: setup adjusters (shims,
link lengths, a strut top mount, ride height) solved exactly on the full
nonlinear linkage to meet target sweep values; the adjusted hardpoint file
written with ``--out``."""

from __future__ import annotations

from pathlib import Path

import tomli_w
import typer

from suspkit.adjusters import adjuster_tables
from suspkit.axle_file import is_axle_file
from suspkit.cli.options import parse_number
from suspkit.errors import SuspkitInputError
from suspkit.files import FORCE_HELP, check_output_file, write_output_file
from suspkit.hardpoints import corner_to_dict, load_corner, read_toml
from suspkit.study.adjust import (
    KINDS,
    Adjuster,
    Target,
    check_adjuster,
    check_targets,
    default_adjuster,
    perch_change_mm,
    read_adjusters,
    solve_adjusters,
)
from suspkit.toml_writer import format_hardpoint_toml


def register(app: typer.Typer) -> None:
    app.command("adjust")(adjust)


def parse_target(text: str, travel_mm: float) -> Target:
    """``"camber_deg=-2.0"`` -> Target."""
    column, sep, value = text.partition("=")
    if not sep or not column.strip():
        raise SuspkitInputError(f"expected COLUMN=VALUE, got {text!r}", key="--target")
    return Target(column.strip(), parse_number(value, "--target", "column units"), travel_mm)


def parse_adjuster(text: str) -> Adjuster:
    """``"NAME=KIND:AT[:PITCH_MM]"`` -> Adjuster (direction outboard)."""
    name, sep, spec = text.partition("=")
    parts = spec.split(":")
    if not sep or not name.strip() or len(parts) not in (2, 3):
        raise SuspkitInputError(f"expected NAME=KIND:AT[:PITCH_MM] (kinds: {', '.join(KINDS)}), "
                                f"got {text!r}", key="--adjuster")
    pitch = parse_number(parts[2], "--adjuster", "mm", positive=True) if len(parts) == 3 else None
    return Adjuster(name.strip(), parts[0].strip(), parts[1].strip(), pitch_mm=pitch)


def adjust(
    file: Path = typer.Argument(..., metavar="FILE", help="Hardpoint (corner) TOML file."),
    target: list[str] = typer.Option(..., "--target", metavar="COLUMN=VALUE",
                                     help="A bump-sweep column's value, e.g. camber_deg=-2.0."),
    travel: str = typer.Option("0", "--travel", metavar="MM",
                               help="Wheel travel the targets apply at (default design)."),
    adjuster: list[str] = typer.Option([], "--adjuster", metavar="NAME=KIND:AT[:PITCH]",
                                       help="An adjuster, e.g. shim=shim:uca_outer or "
                                            "toe=length:tie_rod:1.5 (else the file's, else "
                                            "the defaults per target)."),
    out: Path | None = typer.Option(None, "--out", metavar="FILE.toml",
                                    help="Write the adjusted hardpoint file."),
    force: bool = typer.Option(False, "--force", help=FORCE_HELP),
) -> None:
    """Solve setup adjusters exactly to meet target values."""
    if is_axle_file(read_toml(file)):
        _adjust_axle(file, target, travel, adjuster, out, force)
        return
    corner = load_corner(file)
    if out is not None:
        check_output_file(out, option="--out", force=force, inputs=(file,))
    travel_mm = parse_number(travel, "--travel", "mm")
    targets = [parse_target(t, travel_mm) for t in target]
    check_targets(corner, targets)
    adjusters = [check_adjuster(corner, parse_adjuster(a), source="--adjuster",
                                key=a.split("=")[0]) for a in adjuster]
    adjusters = adjusters or list(read_adjusters(corner))
    if not adjusters:
        for t in targets:
            default = default_adjuster(corner, t.column)
            if default is None:
                raise SuspkitInputError(f"no default adjuster for {t.column}: declare one "
                                        "(--adjuster or [adjusters] in the file)",
                                        key="--target")
            if default not in adjusters:
                adjusters.append(default)
    result = solve_adjusters(corner, adjusters, targets)
    print(f"{corner.name} ({corner.type}, {file}): {len(adjusters)} adjuster(s), "
          f"{len(targets)} target(s), exact Newton ({result.iterations} iterations)")
    for adj, value, linear in zip(result.adjusters, result.values_mm, result.linear_mm,
                                  strict=True):
        turns = None if adj.kind == "ride_height" else adj.turns(float(value))
        extra = "" if turns is None else f" = {turns:+.3f} turns of {adj.pitch_mm:g} mm pitch"
        print(f"  {adj.name:<24} {adj.kind} at {adj.at}: {value:+.6f} mm{extra} "
              f"(small-angle/linear: {linear:+.6f} mm)")
        if adj.kind == "ride_height":
            perch = perch_change_mm(corner, result.corner)
            turns = adj.turns(perch)
            extra = "" if turns is None else f" = {turns:+.3f} turns"
            print(f"  {'':<24} spring perch {perch:+.4f} mm{extra} (same spring load)")
    for i, t in enumerate(result.targets):
        linear = ("" if result.linear_achieved is None
                  else f"; the linear solve would give {result.linear_achieved[i]:.6g}")
        print(f"  {t.column} at travel {t.travel_mm:+g} mm: {result.achieved[i]:.9g} "
              f"(target {t.value:g}{linear})")
    if result.unreachable:
        raise SuspkitInputError("; ".join(result.unreachable), source=str(file))
    if out is not None:
        data = corner_to_dict(result.corner)
        header = [f"{corner.name}: adjusted by suspkit adjust from {file}"] + [
            f"{a.name} ({a.kind} at {a.at}) {v:+.6f} mm"
            for a, v in zip(result.adjusters, result.values_mm, strict=True)]
        text = format_hardpoint_toml(data, header)
        if corner.adjusters:
            text += "\n" + tomli_w.dumps({"adjusters": adjuster_tables(corner.adjusters)})
        write_output_file(out, text, option="--out", force=force, inputs=(file,))
        print(f"wrote: {out}")


def _adjust_axle(file: Path, target: list[str], travel: str, adjuster: list[str],
                 out: Path | None, force: bool) -> None:
    """``suspkit adjust AXLEFILE``: ``mount`` adjusters (a chassis pickup moved,
    ``NAME=mount:POINT``, +z) meeting axle bump-sweep targets
    (:mod:`suspkit.axle_adjust`); ``--out`` writes the adjusted axle file."""
    from suspkit.axle_adjust import (
        AxleAdjuster,
        AxleTarget,
        adjusted_table,
        check_axle_targets,
        solve_axle_adjusters,
    )
    from suspkit.linkage.dependent import load_checked_axle

    axle = load_checked_axle(file)
    if out is not None:
        check_output_file(out, option="--out", force=force, inputs=(file,))
    travel_mm = parse_number(travel, "--travel", "mm")
    targets = [AxleTarget(t.column, t.value, t.travel_mm)
               for t in (parse_target(text, travel_mm) for text in target)]
    check_axle_targets(axle, targets)
    adjusters = []
    for text in adjuster:
        parsed = parse_adjuster(text)
        if parsed.kind != "mount" or parsed.pitch_mm is not None:
            raise SuspkitInputError(f"an axle adjuster is NAME=mount:POINT (a chassis pickup "
                                    f"moved up), got {text!r}", key="--adjuster")
        adjusters.append(AxleAdjuster(parsed.name, parsed.at))
    if not adjusters:
        raise SuspkitInputError("an axle file needs its adjusters named: --adjuster "
                                "NAME=mount:POINT (e.g. panhard=mount:panhard_rod_body)",
                                source=str(file), key="--adjuster")
    result = solve_axle_adjusters(axle, adjusters, targets)
    print(f"{axle.name} ({axle.type}, {file}): {len(adjusters)} adjuster(s), "
          f"{len(targets)} target(s), Newton on the full solve ({result.iterations} iterations)")
    for adj, value in zip(result.adjusters, result.values_mm, strict=True):
        print(f"  {adj.name:<24} mount at {adj.at} along {list(adj.direction)}: "
              f"{value:+.6f} mm")
    for t, achieved in zip(result.targets, result.achieved, strict=True):
        print(f"  {t.column} at travel {t.travel_mm:+g} mm: {achieved:.9g} (target {t.value:g})")
    if out is not None:
        header = [f"{axle.name}: adjusted by suspkit adjust from {file}"] + [
            f"{a.name} (mount at {a.at}) {v:+.6f} mm"
            for a, v in zip(result.adjusters, result.values_mm, strict=True)]
        text = format_hardpoint_toml(adjusted_table(read_toml(file), result), header)
        write_output_file(out, text, option="--out", force=force, inputs=(file,))
        print(f"wrote: {out}")
