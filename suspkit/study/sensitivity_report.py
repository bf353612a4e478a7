"""Tables and figures of a :class:`~suspkit.study.sensitivity.Sensitivity`: a
ranked table per column, a heat map (hardpoints x columns) and a tornado plot
of one column. Derivatives in column units per mm (per deg for static camber
and toe)."""

from __future__ import annotations

import csv
import io
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from suspkit.report import figure_png
from suspkit.study.sensitivity import Sensitivity

#: columns of the heat map and the ranked table, where the sweep has them
KEY_COLUMNS = ("camber_deg", "toe_deg", "camber_gain_deg_per_mm", "bump_steer_deg_per_m",
               "caster_deg", "kpi_deg", "scrub_radius_mm", "mechanical_trail_mm",
               "roll_center_height_mm", "roll_center_lateral_mm", "fvsa_mm", "svsa_mm",
               "spring_motion_ratio", "damper_motion_ratio", "arb_motion_ratio",
               "anti_dive_pct", "anti_lift_pct", "anti_squat_pct", "ackermann_pct")


def key_columns(sens: Sensitivity) -> list[str]:
    """The columns of the heat map: the key ones present, else all."""
    present = [c for c in KEY_COLUMNS if c in sens.columns]
    present += [c for c in sens.columns if c.endswith("_left") and c[:-5] in KEY_COLUMNS
                and c[:-5] not in present]
    return present or list(sens.columns)


#: the note of a cell with no value or no derivative (written empty)
NO_VALUE = {"ackermann": "no value: Ackermann is 0/0 straight ahead",
            "": "no value: an instant center at infinity (the swing arm through infinity)"}
NO_DERIVATIVE = "no derivative at this state"


def null_note(column: str, value: float, derivative: float) -> str:
    """Why a cell of the long table is empty ('' when both numbers are finite)."""
    if not np.isfinite(value):
        return NO_VALUE["ackermann" if column.startswith("ackermann") else ""]
    return "" if np.isfinite(derivative) else NO_DERIVATIVE


def derivative_rows(sens: Sensitivity) -> list[list]:
    """Long table: input, column, parameter, value of the column, derivative,
    note; where the column has no value (Ackermann straight ahead, an instant
    center at infinity) value and derivative are empty (null) and the note
    says why."""
    rows = []
    for i, x in enumerate(sens.inputs):
        for k, col in enumerate(sens.columns):
            value = float(sens.values[i, k])
            for j, par in enumerate(sens.parameters.names):
                d = float(sens.derivative[i, k, j])
                note = null_note(col, value, d)
                rows.append([float(x), col, par, value if np.isfinite(value) else "",
                             d if note == "" else "", note])
    return rows


def ranked_rows(sens: Sensitivity, columns: list[str], at: float | None = None,
                top: int | None = None) -> list[list]:
    """Per column, the parameters ranked by |derivative| (at the state nearest
    ``at``, or each at its strongest state): column, rank, parameter,
    derivative, unit, input of that state."""
    rows = []
    for col in columns:
        for rank, (par, d, x) in enumerate(sens.ranked(col, at)[:top], start=1):
            unit = sens.parameters.units[sens.parameters.names.index(par)]
            rows.append([col, rank, par, d, f"{_column_unit(col)} per {unit}", x])
    return rows


def _column_unit(column: str) -> str:
    base = column.removesuffix("_left").removesuffix("_right")
    for suffix, unit in (("_deg_per_mm", "deg/mm"), ("_deg_per_m", "deg/m"), ("_deg", "deg"),
                         ("_mm", "mm"), ("_pct", "%"), ("ratio", "-")):
        if base.endswith(suffix):
            return unit
    return "-"


def csv_text(header: list[str], rows: list[list]) -> str:
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(header)
    for row in rows:
        writer.writerow([f"{v:.10g}" if isinstance(v, float) else v for v in row])
    return buffer.getvalue()


def influence_matrix(sens: Sensitivity, columns: list[str]) -> tuple[list[str], np.ndarray]:
    """(points, matrix points x columns): each point's largest |derivative|
    over states and axes, divided by the column's largest (so 1 = the point
    that moves the column most)."""
    influences = [sens.point_influence(c) for c in columns]
    points = list(dict.fromkeys(k for inf in influences for k in inf))
    matrix = np.array([[inf.get(p, 0.0) for inf in influences] for p in points])
    scale = matrix.max(axis=0)
    matrix = matrix / np.where(scale > 0, scale, 1.0)
    order = np.argsort(-matrix.max(axis=1))
    return [points[i] for i in order], matrix[order]


def heatmap_png(sens: Sensitivity, columns: list[str]) -> bytes:
    points, matrix = influence_matrix(sens, columns)
    fig = Figure(figsize=(1.2 + 0.45 * len(columns), 1.5 + 0.3 * len(points)),
                 layout="constrained")
    ax = fig.add_subplot()
    image = ax.imshow(matrix, cmap="viridis", vmin=0.0, vmax=1.0, aspect="auto")
    ax.set_xticks(range(len(columns)), columns, rotation=60, ha="right", fontsize=8)
    ax.set_yticks(range(len(points)), points, fontsize=8)
    ax.set_title(f"{sens.sweep} sweep: influence of each point (max |d column / d coord| over "
                 "states, / column max)", fontsize=9)
    fig.colorbar(image, ax=ax, shrink=0.6)
    return figure_png(fig)


def tornado_png(sens: Sensitivity, column: str, at: float = 0.0, top: int = 15) -> bytes:
    """The ``top`` parameters' derivatives of ``column`` at the state nearest ``at``."""
    ranked = sens.ranked(column, at)[:top][::-1]
    fig = Figure(figsize=(7.0, 1.2 + 0.3 * len(ranked)), layout="constrained")
    ax = fig.add_subplot()
    values = [d for _, d, _ in ranked]
    ax.barh(range(len(ranked)), values, color=["tab:red" if v < 0 else "tab:blue"
                                               for v in values])
    ax.set_yticks(range(len(ranked)), [p for p, _, _ in ranked], fontsize=8)
    ax.axvline(0.0, color="k", lw=0.8)
    x = sens.inputs[sens.state_index(at)]
    ax.set_xlabel(f"d {column} / d parameter ({_column_unit(column)} per mm or deg)")
    ax.set_title(f"{column} at {sens.input_name} = {x:g}", fontsize=9)
    return figure_png(fig)


def strongest_point(sens: Sensitivity, column: str) -> tuple[str, float, float]:
    """The hardpoint coordinate that moves ``column`` most over the sweep:
    (parameter, derivative, input of that state)."""
    return next(r for r in sens.ranked(column) if r[0].startswith("points."))


def write_report(sens: Sensitivity, folder: Path, metric: str, at: float = 0.0) -> list[Path]:
    """<sweep>_sensitivities.csv (every state/column/parameter),
    <sweep>_ranked.csv (per key column, each parameter at its strongest state),
    <sweep>_heatmap.png and <sweep>_tornado_<metric>.png (at the state nearest
    ``at``), in ``folder``."""
    columns = key_columns(sens)
    files = {
        "sensitivities.csv": csv_text(["input", "column", "parameter", "value", "derivative",
                                       "note"], derivative_rows(sens)).encode(),
        "ranked.csv": csv_text(["column", "rank", "parameter", "derivative", "unit",
                                sens.input_name], ranked_rows(sens, columns)).encode(),
        "heatmap.png": heatmap_png(sens, columns),
        f"tornado_{metric}.png": tornado_png(sens, metric, at),
    }
    written = []
    for name, data in files.items():
        path = folder / f"{sens.sweep}_{name}"
        path.write_bytes(data)
        written.append(path)
    return written


def report_html(title: str, meta: dict, results: list[Sensitivity], folder: Path,
                lines: list[str], links: list[str]) -> str:
    """The sensitivity report page: the console summary and each sweep's heat
    map and tornado plot (read back from ``folder``), the data files linked."""
    import html

    from suspkit.report import page_html, png_img_html

    body = ["<h2>Summary</h2><pre>" + html.escape("\n".join(lines)) + "</pre>"]
    for sens in results:
        body.append(f"<h2>{html.escape(sens.sweep.capitalize())} sweep "
                    f"<span class=\"meta\">({len(sens.inputs)} states, "
                    f"{len(sens.parameters.names)} parameters)</span></h2>")
        for png in sorted(folder.glob(f"{sens.sweep}_*.png")):
            body.append(png_img_html(png.read_bytes(), png.stem))
    return page_html(title, meta, body, links)
