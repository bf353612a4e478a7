"""Several corners' bump sweeps overlaid in one report, with a table of the
differences (to the first corner) at design and at both ends of travel.
Frame and units of the sweeps (ISO, mm, deg)."""

from __future__ import annotations

import html
import math

import numpy as np
from matplotlib.figure import Figure

from suspkit.hardpoints import Corner
from suspkit.report import figure_png, page_html, png_img_html, robust_limits
from suspkit.sweep import bump_sweep
from suspkit.table import SweepTable

COLUMNS = ("camber_deg", "toe_deg", "caster_deg", "kpi_deg", "scrub_radius_mm",
           "mechanical_trail_mm", "roll_center_height_mm", "half_track_change_mm",
           "camber_gain_deg_per_mm", "bump_steer_deg_per_m", "fvsa_mm", "spring_motion_ratio")


def sweeps(corners: list[Corner], travel_mm: np.ndarray) -> list[SweepTable]:
    return [bump_sweep(c, travel_mm) for c in corners]


def difference_rows(names: list[str], tables: list[SweepTable]) -> list[list]:
    """column, travel (min, 0 when swept, max), each corner's value, and each
    other corner's difference to the first."""
    travel = tables[0]["travel_mm"]
    stations = [float(travel[0])] + ([0.0] if travel[0] < 0.0 < travel[-1] else []) + [
        float(travel[-1])]
    rows = []
    for column in COLUMNS:
        if not all(column in t for t in tables):
            continue
        for x in stations:
            values = [float(np.interp(x, t["travel_mm"], t[column])) for t in tables]
            rows.append([column, x, *values, *(v - values[0] for v in values[1:])])
    return rows


def header(names: list[str]) -> list[str]:
    return ["column", "travel_mm", *names, *(f"{n} - {names[0]}" for n in names[1:])]


#: the overlay's panels per row and size of a panel (in): 3 x 3.3 in = 990 px at 100 dpi
OVERLAY_COLUMNS = 3
PANEL_IN = (3.3, 2.6)


def overlay_figure(names: list[str], tables: list[SweepTable]) -> Figure:
    """One panel per column, the corners overlaid. A column that runs off
    toward infinity (a swing arm as its instant center passes through
    infinity) is drawn on clipped limits (:func:`suspkit.report.robust_limits`,
    noted on the panel), the line broken where it leaves them."""
    columns = [c for c in COLUMNS if all(c in t for t in tables)]
    nrows = math.ceil(len(columns) / OVERLAY_COLUMNS)
    fig = Figure(figsize=(PANEL_IN[0] * OVERLAY_COLUMNS, PANEL_IN[1] * nrows), dpi=100)
    for k, column in enumerate(columns):
        ax = fig.add_subplot(nrows, OVERLAY_COLUMNS, k + 1)
        values = np.concatenate([np.asarray(t[column], float) for t in tables])
        limits = robust_limits(values) if np.isfinite(values).sum() > 2 else None
        for name, table in zip(names, tables, strict=True):
            y = np.where(np.isfinite(table[column]), table[column], np.nan)
            if limits is not None:
                span = limits[1] - limits[0]
                y = np.where((y < limits[0] - span) | (y > limits[1] + span), np.nan, y)
            ax.plot(table["travel_mm"], y, label=name)
        if limits is not None:
            ax.set_ylim(*limits)
            ax.text(0.02, 0.02, "axis clipped: value runs off toward infinity", fontsize=6,
                    color="0.4", transform=ax.transAxes)
        ax.set_title(column, fontsize=9)
        ax.tick_params(labelsize=7)
        ax.set_xlabel("travel [mm]", fontsize=8)
        ax.grid(alpha=0.3)
    fig.axes[0].legend(fontsize=7)
    fig.subplots_adjust(left=0.07, right=0.98, top=1 - 0.35 / (PANEL_IN[1] * nrows),
                        bottom=0.55 / (PANEL_IN[1] * nrows), wspace=0.3, hspace=0.55)
    return fig


def overlay_png(names: list[str], tables: list[SweepTable]) -> bytes:
    return figure_png(overlay_figure(names, tables))


def compare_html(names: list[str], sources: list[str], rows: list[list], png: bytes,
                 links: list[str]) -> str:
    """The compare report page (``report.html``), in the reports' one style."""
    esc = html.escape
    body = ["<p>ISO 8855 frame, body fixed, left corner; mm and deg. Differences "
            f"to {esc(names[0])}.</p><h2>Differences</h2><table><tr>"]
    body += [f"<th>{esc(h)}</th>" for h in header(names)]
    body.append("</tr>")
    for row in rows:
        cells = [f"<td>{esc(row[0])}</td>"] + [
            f'<td class="num">{v:+.4f}</td>' if math.isfinite(v) else '<td class="num">-</td>'
            for v in row[1:]]
        body.append("<tr>" + "".join(cells) + "</tr>")
    body.append("</table><h2>Overlaid sweeps</h2>" + png_img_html(png, "overlaid sweeps"))
    meta = dict(zip(names, sources, strict=True))
    return page_html("Bump sweeps compared", meta, body, links)
