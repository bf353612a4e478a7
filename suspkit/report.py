"""Sweep reports: one PNG figure per sweep and a self-contained ``report.html``.

Inputs are :class:`~suspkit.table.SweepTable` objects with the spec's column
names (interface.md section 3): lengths in mm, angles in deg, ISO 8855 signs.
Every axis label names the unit and the sign convention. Figures are drawn
with matplotlib's Agg canvas directly (no pyplot, no global backend switch),
so reports render headless and never touch the caller's matplotlib state;
matplotlib is imported on the first figure, so the quantity tables here cost
no plotting import (the CLI reads them for its summaries).
"""

from __future__ import annotations

import base64
import html
import io
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from suspkit.fields import Field, field
from suspkit.point import DesignPoint
from suspkit.table import SweepTable

if TYPE_CHECKING:
    from matplotlib.figure import Figure

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
UNIT_SUFFIXES = ("_deg_per_deg", "_deg_per_mm", "_deg_per_m", "_deg", "_mm", "_pct")
MAX_GRID_CURVES = 7
CLIP_RATIO = 10.0   # full range / 10-90 % range above which an axis is clipped


CAMBER, TOE, CASTER, KPI = (field(n) for n in ("camber_deg", "toe_deg", "caster_deg", "kpi_deg"))
SCRUB, TRAIL = field("scrub_radius_mm"), field("mechanical_trail_mm")
KINGPIN_OFFSET = field("kingpin_offset_wheel_mm")
HALF_TRACK, WHEELBASE = field("half_track_change_mm"), field("wheelbase_change_mm")
RC_HEIGHT, RC_LATERAL = field("roll_center_height_mm"), field("roll_center_lateral_mm")
FVSA, SVSA = field("fvsa_mm"), field("svsa_mm")
SPRING_MR, DAMPER_MR = field("spring_motion_ratio"), field("damper_motion_ratio")
ARB_MR, ARB_RATE = field("arb_motion_ratio"), field("arb_rotation_deg_per_mm")
SPRING_MR_LBJ, CAMBER_GROUND = field("spring_motion_ratio_lbj"), field("camber_ground_deg")
TRAVEL = field("travel_mm")
SPRING_LENGTH, DAMPER_LENGTH = field("spring_length_mm"), field("damper_length_mm")
ROCKER, ROAD_WHEEL = field("rocker_deg"), field("road_wheel_deg")
ACKERMANN, ACKERMANN_MEAN = field("ackermann_pct"), field("ackermann_mean_radius_pct")

PANEL_GROUPS: tuple[tuple[str, tuple[Field, ...]], ...] = (
    ("Alignment angles", (CAMBER, CAMBER_GROUND, TOE, CASTER, KPI)),
    ("Scrub, trail and offsets", (SCRUB, TRAIL, KINGPIN_OFFSET)),
    ("Travel, track and wheelbase change", (TRAVEL, HALF_TRACK, WHEELBASE)),
    ("Roll center and swing arms", (RC_HEIGHT, RC_LATERAL, FVSA, SVSA)),
    ("Spring, damper and ARB", (SPRING_MR, SPRING_MR_LBJ, DAMPER_MR, ARB_MR, ARB_RATE,
                                SPRING_LENGTH, DAMPER_LENGTH, ROCKER)),
    ("Steering", (ROAD_WHEEL, ACKERMANN, ACKERMANN_MEAN)),
)

AXLE_PANEL_GROUPS: tuple[tuple[str, tuple[Field, ...]], ...] = (
    ("Roll center, roll steer and roll camber",
     (RC_HEIGHT, RC_LATERAL, field("roll_steer_deg_per_deg"), field("roll_camber_deg_per_deg"))),
    ("Axle position", (field("lateral_shift_mm"), field("axle_yaw_deg"), field("axle_pitch_deg"),
                       field("axle_roll_deg"))),
    ("Wheels", (CAMBER, field("wheel_center_x_change_mm"), SPRING_MR, DAMPER_MR)),
    ("Side view and bind", (field("side_ic_x_mm"), field("side_ic_z_mm"), FVSA,
                            field("upper_bind_mm"))),
)
"""The panels of a dependent axle's sweep (suspkit.axle_sweep), as PANEL_GROUPS a corner's."""

SWEEP_AXES = {
    "bump": replace(TRAVEL, sign="+ = bump, both wheels"),
    "roll": field("roll_deg"),
    "steer": field("rack_mm"),
    "grid": TRAVEL,
}
GRID_FAMILY = replace(field("rack_mm"), label="rack", sign="")
# The sweep's inputs: never plotted as a metric of that sweep.
SWEEP_INPUTS = {"bump": {"travel_mm"}, "roll": {"roll_deg"}, "steer": {"travel_mm", "rack_mm"},
                "grid": {"travel_mm", "rack_mm"}}


def side_columns(table: SweepTable, column: str) -> list[tuple[str, str]]:
    """The columns holding ``column``: ``[("", column)]`` or its per-wheel variants.

    Per-wheel names are accepted both as ``camber_left_deg`` (side before the
    unit suffix, as ``road_wheel_left_deg``) and ``camber_deg_left``.
    Returns ``(side, name)`` pairs, side "" / "left" / "right".
    """
    if column in table:
        return [("", column)]
    found = []
    for side in ("left", "right"):
        candidates = [f"{column}_{side}"]
        candidates += [column[: -len(u)] + f"_{side}{u}" for u in UNIT_SUFFIXES
                       if column.endswith(u)]
        found += [(side, name) for name in candidates if name in table]
    return found


def _has_values(table: SweepTable, names: Iterable[str]) -> bool:
    return any(np.isfinite(table[n]).any() for n in names)


def _is_static(values: np.ndarray) -> bool:
    """True when every finite value is within round-off of the first one."""
    finite = values[np.isfinite(values)]
    return finite.size > 0 and np.ptp(finite) <= 1e-9 * max(1.0, float(np.abs(finite).max()))


def _x_axis(table: SweepTable) -> Field:
    axis = SWEEP_AXES.get(table.name)
    if axis is not None and axis.column in table:
        return axis
    for candidate in SWEEP_AXES.values():
        if candidate.column in table:
            return candidate
    raise ValueError(f"sweep table {table.name!r} has none of the sweep input columns "
                     f"{sorted({a.column for a in SWEEP_AXES.values()})}")


def _panel_quantities(table: SweepTable, quantities: Sequence[Field], x: Field):
    out = []
    inputs = SWEEP_INPUTS.get(table.name, set()) | {x.column}
    for quantity in quantities:
        if quantity.column in inputs:
            continue
        columns = side_columns(table, quantity.column)
        if columns:
            out.append((quantity, columns))
    return out


def sweep_figure(table: SweepTable, groups: Sequence = PANEL_GROUPS) -> Figure:
    """One figure for one sweep: a row (sub-figure) per metric group present in
    the table, one axes per quantity. Two-sided sweeps (roll, steer) draw the
    left and right wheels; a grid draws the left wheel, one curve per rack
    value (at most MAX_GRID_CURVES). One legend for the figure. A quantity with
    no finite value (an instant center at infinity throughout) keeps its panel
    with a note. ``groups``: (title, quantities) rows (a dependent axle's:
    AXLE_PANEL_GROUPS)."""

    x = _x_axis(table)
    groups = [(title, found) for title, quantities in groups
              if (found := _panel_quantities(table, quantities, x))]
    if not groups:
        raise ValueError(f"sweep table {table.name!r} has no plottable metric columns")
    ncols = max(len(found) for _, found in groups)
    fig, cells = fixed_grid(len(groups), ncols, _figure_title(table),
                            [title for title, _ in groups],
                            panels=[len(found) for _, found in groups])
    curves = _curves(table)
    legend: dict[str, object] = {}
    for row, (_, found) in zip(cells, groups, strict=True):
        for ax, (quantity, columns) in zip(row, found, strict=True):
            legend.update(_draw_quantity(ax, table, x, quantity, columns, curves))
    bottom_only_x_labels(cells)
    if any(legend):
        fig.legend(list(legend.values()), list(legend), loc="lower center",
                   ncol=min(len(legend), 8), fontsize=9, frameon=False)
    return fig


PANEL_W_IN, PANEL_H_IN = 3.6, 3.1       # one panel with its labels, inches
TITLE_IN, LEGEND_IN = 0.6, 0.45         # figure title band, legend band


def fixed_grid(rows: int, cols: int, title: str, row_titles: Sequence[str] = (),
               panels: Sequence[int] | None = None):
    """A figure of ``rows`` x ``cols`` panels at fixed positions (no constrained
    layout: the layout engine cost seconds per figure and re-ran per panel), its
    title on top, each row's title at its top left, room for a legend below.
    ``panels``: how many panels each row has, from the left (default ``cols``);
    the empty cells get no axes (each costs about 20 ms to make and draw, its
    ticks most of it). Returns (figure with an Agg canvas, rows of axes). The
    style every report's figures share: 100 dpi, 8-point axis labels, 7-point
    ticks, a light grid."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    width, height = PANEL_W_IN * cols, PANEL_H_IN * rows + TITLE_IN + LEGEND_IN
    fig = Figure(figsize=(width, height), dpi=100)
    FigureCanvasAgg(fig)
    fig.suptitle(title, fontsize=13, fontweight="bold", y=1.0 - 0.15 / height, va="top")
    row_h = PANEL_H_IN / height
    fig.subplots_adjust(left=0.75 / width, right=1.0 - 0.15 / width,
                        top=1.0 - (TITLE_IN + 0.3) / height, bottom=(LEGEND_IN + 0.45) / height,
                        wspace=0.85 / PANEL_W_IN * 1.6, hspace=0.85 / PANEL_H_IN * 1.4)
    grid = fig.add_gridspec(rows, cols)
    counts = [cols] * rows if panels is None else list(panels)
    cells = [[fig.add_subplot(grid[r, c]) for c in range(n)] for r, n in enumerate(counts)]
    for r, text in enumerate(row_titles):
        top = 1.0 - (TITLE_IN + 0.05) / height - r * row_h
        fig.text(0.01, top, text, fontsize=11, ha="left", va="top")
    return fig, cells


@dataclass(frozen=True)
class _Curve:
    side: str            # "", "left" or "right": which per-wheel columns it draws
    mask: np.ndarray     # rows of the table on this curve
    label: str
    colour: str


def _curves(table: SweepTable) -> list[_Curve]:
    """The curves each panel draws: per wheel, or (grid) per rack value, left wheel."""
    everything = np.ones(len(table), dtype=bool)
    if table.name == "grid" and GRID_FAMILY.column in table:
        racks = np.unique(table[GRID_FAMILY.column])
        if racks.size > MAX_GRID_CURVES:
            picks = np.linspace(0, racks.size - 1, MAX_GRID_CURVES).round().astype(int)
            racks = racks[np.unique(picks)]
        from matplotlib import cm

        colours = cm.viridis(np.linspace(0.0, 0.9, racks.size))
        return [_Curve("left", table[GRID_FAMILY.column] == r, f"rack {r:+g} mm (left wheel)",
                       colours[i]) for i, r in enumerate(racks)]
    return [_Curve("left", everything, "left wheel", "C0"),
            _Curve("right", everything, "right wheel", "C3")]


def _draw_quantity(ax, table, x, quantity, columns, curves) -> dict[str, object]:
    """Draw one quantity; returns {legend label: line} of the per-wheel curves."""
    xs = table[x.column]
    ax.set_xlabel(x.axis_label, fontsize=8)
    ax.set_ylabel(quantity.axis_label, fontsize=8)
    ax.tick_params(labelsize=7)
    ax.locator_params(nbins=5)          # fewer tick labels: most of a panel's drawing time
    ax.grid(True, alpha=0.3)
    ax.set_xlim(float(np.min(xs)), float(np.max(xs)))    # the same on every panel
    names = [name for _, name in columns]
    if not _has_values(table, names):
        ax.set_yticks([])
        ax.text(0.5, 0.5, "no finite value\n(instant center at infinity)", ha="center",
                va="center", transform=ax.transAxes, fontsize=8, color="0.4")
        return {}
    by_side = dict(columns)
    legend: dict[str, object] = {}
    if "" in by_side:   # one column for the axle or corner (RC height, a bump sweep)
        for curve in curves if table.name == "grid" else curves[:1]:
            colour = curve.colour if table.name == "grid" else "k"
            (line,) = ax.plot(*through_infinity(xs[curve.mask], table[by_side[""]][curve.mask]),
                              lw=1.4, color=colour)
            if table.name == "grid":
                legend[curve.label] = line
    else:
        for curve in curves:
            if curve.side in by_side:
                (line,) = ax.plot(*through_infinity(xs[curve.mask],
                                                    table[by_side[curve.side]][curve.mask]),
                                  lw=1.4, color=curve.colour)
                legend[curve.label] = line
    values = np.concatenate([table[n] for n in names])
    if _is_static(values):
        ax.ticklabel_format(axis="y", useOffset=False)
    elif (limits := robust_limits(values)) is not None:
        ax.set_ylim(*limits)
        ax.text(0.02, 0.02, "axis clipped: value runs off toward infinity", fontsize=6,
                color="0.4", transform=ax.transAxes)
    return legend


def bottom_only_x_labels(cells: Sequence[Sequence]) -> None:
    """Keep the x label and tick labels on the lowest visible panel of each
    column only (every panel of a sweep figure shares the sweep's x axis, and
    the repeated labels were most of the figure's text to draw); rows may have
    fewer panels than others (:func:`fixed_grid`'s ``panels``)."""
    for c in range(max((len(row) for row in cells), default=0)):
        visible = [row[c] for row in cells if c < len(row) and row[c].get_visible()]
        for ax in visible[:-1]:
            ax.set_xlabel("")
            ax.tick_params(labelbottom=False)


def through_infinity(x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(x, y)`` with a gap (NaN) wherever the curve passes through infinity
    between two samples (a swing arm whose instant center crosses infinity), so
    the plot shows no vertical line across the axes there. A sign change is
    taken as a pass through infinity when 1/y is smoother across it than y,
    each step compared with the steps beside it."""
    y = np.asarray(y, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        inverse = 1.0 / y
        dy, dinv = np.abs(np.diff(y)), np.abs(np.diff(inverse))
    gaps = []
    for i in np.flatnonzero(y[:-1] * y[1:] < 0.0):
        beside = [j for j in (i - 1, i + 1) if 0 <= j < dy.size]
        near_y, near_inv = np.nanmean(dy[beside]) if beside else 0.0, \
            np.nanmean(dinv[beside]) if beside else 0.0
        if beside and near_y > 0 and near_inv > 0 and dinv[i] / near_inv < dy[i] / near_y:
            gaps.append(i + 1)
    if not gaps:
        return x, y
    return np.insert(np.asarray(x, dtype=float), gaps, np.nan), np.insert(y, gaps, np.nan)


def robust_limits(values: np.ndarray) -> tuple[float, float] | None:
    """Y limits that keep the bulk of the curve readable when a few values run
    off toward infinity (a swing arm as its instant center passes through
    infinity); None when the full range is fine."""
    finite = values[np.isfinite(values)]
    low, high = np.percentile(finite, [10.0, 90.0])
    bulk = high - low
    if bulk <= 0 or np.ptp(finite) <= CLIP_RATIO * bulk:
        return None
    return float(low - 0.5 * bulk), float(high + 0.5 * bulk)


def _figure_title(table: SweepTable) -> str:
    corner = table.meta.get("corner") or table.meta.get("name") or ""
    return f"{corner} - {table.name} sweep".strip(" -")


PNG_COMPRESS_LEVEL = 1   # zlib level: 1 writes a sweep figure ~0.4 s faster than 6, ~1.4x the bytes


def figure_png(fig: Figure) -> bytes:
    """PNG bytes of a figure (Agg)."""
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", pil_kwargs={"compress_level": PNG_COMPRESS_LEVEL})
    return buffer.getvalue()


def sweep_png(table: SweepTable, groups: Sequence = PANEL_GROUPS) -> bytes:
    """The sweep's figure as PNG bytes (``groups``: :func:`sweep_figure`)."""
    return figure_png(sweep_figure(table, groups))


# -- design-point summary ----------------------------------------------------

@dataclass(frozen=True)
class SummaryRow:
    """One line of the design-point table; ``value`` is preformatted text."""

    quantity: str
    value: str
    unit: str
    note: str = ""


STATIC_QUANTITIES = (CAMBER, TOE, CASTER, KPI, SCRUB, TRAIL, KINGPIN_OFFSET, FVSA, SVSA,
                     SPRING_LENGTH, DAMPER_LENGTH)

# DesignPoint fields in the summary after the static values (words: suspkit.fields)
DESIGN_POINT_ROWS = ("track_mm", "half_track_mm", "wheel_center_x_mm", "roll_center_height_mm",
                     "camber_gain_deg_per_mm", "bump_steer_deg_per_m", "roll_camber_deg_per_deg",
                     "roll_steer_deg_per_deg", "spring_motion_ratio", "spring_motion_ratio_lbj",
                     "damper_motion_ratio", "arb_motion_ratio")


def _fmt(value: float | None, digits: int = 4) -> str:
    if value is None or not math.isfinite(value):
        return "-"
    text = f"{value:.{digits}f}"
    return text.lstrip("-") if float(text) == 0 else text


def _value_at(table: SweepTable, column: str, x_column: str, x0: float) -> float:
    xs, ys = table[x_column], table[column]
    ok = np.isfinite(ys)
    if not ok.any() or not xs.min() <= x0 <= xs.max():
        return math.nan
    order = np.argsort(xs[ok])
    return float(np.interp(x0, xs[ok][order], ys[ok][order]))


def design_summary(design: DesignPoint | None, tables: Sequence[SweepTable]
                   ) -> list[SummaryRow]:
    """Rows for the HTML summary: static values (from ``design_point()``, else
    read at zero travel from the bump sweep), the design-point gains and ratios
    (``design_point()``), and the range each sweep covers of roll-center height
    and lateral position (camber and toe too for bump and roll sweeps); a
    quantity that does not move over a sweep gets no range row."""
    rows: list[SummaryRow] = []
    bump = next((t for t in tables if t.name == "bump" and "travel_mm" in t), None)
    for quantity in STATIC_QUANTITIES:
        if design is not None and hasattr(design, quantity.column):
            value = getattr(design, quantity.column)
        elif bump is not None and quantity.column in bump:
            value = _value_at(bump, quantity.column, "travel_mm", 0.0)
        else:
            continue
        rows.append(SummaryRow(f"static {quantity.label}", _fmt(value), quantity.unit or "-",
                               quantity.sign))
    for key in DESIGN_POINT_ROWS if design is not None else ():
        value, spec = getattr(design, key), field(key)
        rows.append(SummaryRow(spec.label, _fmt(value), spec.unit or "-",
                               spec.sign if value is not None else "not present in this corner"))
    for table in tables:
        rows += _migration_rows(table)
    return rows


def _migration_rows(table: SweepTable) -> list[SummaryRow]:
    try:
        x = _x_axis(table)
    except ValueError:
        return []
    xs = table[x.column]
    span = f"{x.label} {xs.min():+g} to {xs.max():+g} {x.unit}"
    rows = []
    quantities = (RC_HEIGHT, RC_LATERAL) + ((CAMBER, TOE) if table.name in ("bump", "roll")
                                            else ())
    for quantity in quantities:
        for side, name in side_columns(table, quantity.column):
            values = table[name][np.isfinite(table[name])]
            if values.size < 2 or np.ptp(values) == 0.0:
                continue
            who = f" ({side})" if side else ""
            rows.append(SummaryRow(
                f"{quantity.label}{who} over {table.name} sweep",
                f"{_fmt(float(values.min()), 3)} .. {_fmt(float(values.max()), 3)} "
                f"(range {_fmt(float(np.ptp(values)), 3)})",
                quantity.unit, span))
    return rows


# -- HTML --------------------------------------------------------------------

_CSS = """
body{font-family:system-ui,-apple-system,Segoe UI,sans-serif;margin:2em auto;max-width:1400px;
color:#222;padding:0 1em}
h1{font-size:1.5em}h2{font-size:1.2em;border-bottom:1px solid #ccc;padding-bottom:.2em}
table{border-collapse:collapse;font-size:.9em;margin:.5em 0 1.5em}
td,th{border:1px solid #ddd;padding:.25em .6em;text-align:left}
th{background:#f3f3f3}td.num{text-align:right;font-variant-numeric:tabular-nums}
img{max-width:100%;height:auto;border:1px solid #eee}
.meta{color:#555;font-size:.9em}
"""


def png_img_html(png: bytes, alt: str) -> str:
    """An ``<img>`` with the PNG embedded as base64 (no external file)."""
    encoded = base64.b64encode(png).decode("ascii")
    return f'<img alt="{html.escape(alt)}" src="data:image/png;base64,{encoded}">'


def data_files_html(names: Sequence[str]) -> list[str]:
    """The "Data files" section linking a run's files (nothing without any)."""
    if not names:
        return []
    esc = html.escape
    return (["<h2>Data files</h2><ul>"]
            + [f'<li><a href="{esc(name)}">{esc(name)}</a></li>' for name in names]
            + ["</ul>"])


def report_html(*, title: str, meta: dict, summary: Sequence[SummaryRow],
                figures: Sequence[tuple[SweepTable, bytes]],
                links: Sequence[str] = ()) -> str:
    """A self-contained HTML page: meta block, design-point summary table and
    one section per sweep with its PNG embedded as base64 (no external files)."""
    esc = html.escape
    parts = ["<h2>Design point</h2><table><tr><th>quantity</th><th>value</th>"
             "<th>unit</th><th>convention / note</th></tr>"]
    parts += [f"<tr><td>{esc(r.quantity)}</td><td class=\"num\">{esc(r.value)}</td>"
              f"<td>{esc(r.unit)}</td><td>{esc(r.note)}</td></tr>" for r in summary]
    parts.append("</table>")
    for table, png in figures:
        parts.append(f"<h2>{esc(table.name.capitalize())} sweep "
                     f"<span class=\"meta\">({len(table)} states)</span></h2>")
        parts.append(png_img_html(png, f"{table.name} sweep plots"))
    return page_html(title, meta, parts, links)


def page_html(title: str, meta: dict, body: Sequence[str], links: Sequence[str] = ()) -> str:
    """A self-contained HTML page in the reports' one style: the title, a meta
    block, the ``body`` parts (HTML, already escaped; figures through
    :func:`png_img_html`) and the data files (:func:`data_files_html`)."""
    esc = html.escape
    parts = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
             f"<title>{esc(title)}</title><style>{_CSS}</style></head><body>",
             f"<h1>{esc(title)}</h1>", '<table class="meta">']
    parts += [f"<tr><th>{esc(str(k))}</th><td>{esc(str(v))}</td></tr>" for k, v in meta.items()]
    parts.append("</table>")
    parts += list(body)
    parts += data_files_html(links)
    parts.append("</body></html>")
    return "\n".join(parts)
