"""``suspkit kc FILE``: compliance (K&C) of a corner with its ``[bushings]``
over a bump sweep, in sweep's file layout: ``DIR/kc.csv``, ``kc.json``
(``{"meta", "rows"}``), ``kc.png`` and ``report.html``."""

from __future__ import annotations

import base64
import html
import io
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import typer  # noqa: E402

from suspkit.cli.loads_cmd import resolve  # noqa: E402
from suspkit.cli.options import DEFAULT_BUMP, DEFAULT_STEPS, parse_range, parse_steps  # noqa: E402
from suspkit.errors import SuspkitInputError  # noqa: E402
from suspkit.files import FORCE_HELP, OutputFolder  # noqa: E402
from suspkit.loads.cases import AxleLoading, case_load, load_cases  # noqa: E402
from suspkit.loads.kc import KC_COLUMNS, kc_sweep  # noqa: E402
from suspkit.table import SweepTable  # noqa: E402


def register(app: typer.Typer) -> None:
    app.command("kc")(kc)


def kc_png(table: SweepTable) -> bytes:
    """One panel per K&C column against travel, and the loaded curves."""
    names = list(KC_COLUMNS)
    loaded = "toe_loaded_deg" in table
    n = len(names) + (2 if loaded else 0)
    fig, axes = plt.subplots((n + 2) // 3, 3, figsize=(12, 2.6 * ((n + 2) // 3)))
    axes = axes.ravel()
    x = table["travel_mm"]
    for ax, name in zip(axes, names, strict=False):
        ax.plot(x, table[name])
        ax.set_title(name, fontsize=8)
    if loaded:
        for ax, (kin, load) in zip(axes[len(names):], (("camber_deg", "camber_loaded_deg"),
                                                        ("toe_deg", "toe_loaded_deg")),
                                   strict=False):
            ax.plot(x, table[kin], label="kinematic")
            ax.plot(x, table[load], label=f"+ compliance ({table.meta['case']})")
            ax.set_title(kin, fontsize=8)
            ax.legend(fontsize=7)
    for ax in axes:
        ax.grid(True, lw=0.3)
        ax.tick_params(labelsize=7)
    for ax in axes[n:]:
        ax.set_visible(False)
    fig.supxlabel("wheel travel [mm]", fontsize=9)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100)
    plt.close(fig)
    return buf.getvalue()


def report_page(table: SweepTable, png: bytes) -> str:
    esc = html.escape
    i0 = int(np.argmin(np.abs(table["travel_mm"])))
    rows = "".join(f"<tr><td>{esc(k)}</td><td>{table[k][i0]:.5g}</td></tr>"
                   for k in KC_COLUMNS)
    meta = "".join(f"<tr><th>{esc(str(k))}</th><td>{esc(str(v))}</td></tr>"
                   for k, v in table.meta.items())
    encoded = base64.b64encode(png).decode("ascii")
    return ("<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<title>{esc(table.meta['corner'])}: K&amp;C</title></head><body>"
            f"<h1>{esc(table.meta['corner'])}: compliance (K&amp;C)</h1><table>{meta}</table>"
            f"<h2>At travel {table['travel_mm'][i0]:+g} mm</h2><table>{rows}</table>"
            f"<img alt=\"K&amp;C curves\" src=\"data:image/png;base64,{encoded}\">"
            "<p><a href=\"kc.csv\">kc.csv</a> <a href=\"kc.json\">kc.json</a></p></body></html>")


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
    loaded = None
    if case is not None:
        cases = load_cases(cases_file)
        if case not in cases:
            raise SuspkitInputError(f"unknown case {case!r} (one of {', '.join(cases)})",
                                    key="--case")
        loading = AxleLoading.of(veh, axle_name) if veh is not None and axle_name else None
        loaded = case_load(cases[case], loading, corner.source)
    n = DEFAULT_STEPS if steps is None else parse_steps(steps)
    travel = np.linspace(*parse_range(bump, "--bump", "mm"), n)
    folder = OutputFolder(out or Path("out") / f"{file.stem}_kc", run="kc", force=force)
    with folder as stage:
        table = kc_sweep(corner, travel, loaded)
        table.write_csv(stage / "kc.csv")
        table.write_json(stage / "kc.json")
        png = kc_png(table)
        (stage / "kc.png").write_bytes(png)
        (stage / "report.html").write_text(report_page(table, png), encoding="utf-8")
    print(f"{corner.name} ({corner.type}, {file}): {n} states"
          + ("  (no [bushings]: rigid, every compliance is 0)" if table.meta["rigid"] else ""))
    i0 = int(np.argmin(np.abs(table["travel_mm"])))
    for name in KC_COLUMNS:
        print(f"  {name:<40} {table[name][i0]:+.4g}")
    print("wrote:")
    for name in ("kc.csv", "kc.json", "kc.png", "report.html"):
        print(f"  {folder.path / name}")
