"""``suspkit compare A B [C ...]``: bump sweeps of several corners (or vehicle
files' corners) overlaid in one report (PNG + HTML) with a differences table
at design and at the ends of travel."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import typer

from suspkit.cli.options import DEFAULT_BUMP, DEFAULT_STEPS, parse_range, parse_steps
from suspkit.cli.sweep_cmd import load_sweep_corner
from suspkit.errors import SuspkitInputError
from suspkit.files import FORCE_HELP, OutputFolder
from suspkit.study import compare as cmp
from suspkit.study.sensitivity_report import csv_text

FILES = ("compare.png", "differences.csv", "report.html")


def register(app: typer.Typer) -> None:
    app.command("compare")(compare)


def compare(
    files: list[Path] = typer.Argument(..., metavar="A B [C ...]",
                                       help="Corner or vehicle files (two or more)."),
    bump: str = typer.Option(DEFAULT_BUMP, "--bump", metavar="MIN:MAX",
                             help="Bump travel in mm (default -50:50)."),
    steps: str | None = typer.Option(None, "--steps", metavar="N",
                                     help=f"States (default {DEFAULT_STEPS})."),
    axle: str = typer.Option("front", "--axle", metavar="front|rear",
                             help="Vehicle files: which axle's corner."),
    out: Path = typer.Option(Path("out") / "compare", "--out", metavar="DIR",
                             help="Output folder (default out/compare)."),
    force: bool = typer.Option(False, "--force", help=FORCE_HELP),
) -> None:
    """Overlay the bump sweeps of several corners, with their differences."""
    if len(files) < 2:
        raise SuspkitInputError("needs two or more files to compare", key="FILES")
    corners = [load_sweep_corner(f, axle)[0] for f in files]
    n = DEFAULT_STEPS if steps is None else parse_steps(steps)
    travel = np.linspace(*parse_range(bump, "--bump", "mm"), n)
    names = list(dict.fromkeys(f"{c.name}" for c in corners))
    if len(names) < len(corners):
        names = [f"{c.name} ({f.name})" for c, f in zip(corners, files, strict=True)]
    folder = OutputFolder(out, run="compare", force=force)
    with folder as stage:
        tables = cmp.sweeps(corners, travel)
        rows = cmp.difference_rows(names, tables)
        png = cmp.overlay_png(names, tables)
        (stage / "compare.png").write_bytes(png)
        (stage / "differences.csv").write_text(csv_text(cmp.header(names), rows))
        (stage / "report.html").write_text(
            cmp.compare_html(names, [str(f) for f in files], rows, png, list(FILES[:2])),
            encoding="utf-8")
    print(f"compared {len(corners)} corners over travel {travel[0]:g}..{travel[-1]:g} mm")
    for row in rows:
        if row[0] in ("camber_deg", "toe_deg", "roll_center_height_mm"):
            diffs = ", ".join(f"{d:+.4f}" for d in row[2 + len(corners):])
            print(f"  {row[0]:<24} at {row[1]:+g} mm: differences to the first {diffs}")
    print("wrote:")
    for name in FILES:
        print(f"  {folder.path / name}")
