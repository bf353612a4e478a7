"""Several corners' bump sweeps overlaid in one report, with a table of the
differences (to the first corner) at design and at both ends of travel.
Frame and units of the sweeps (ISO, mm, deg)."""

from __future__ import annotations

import html
import math

import numpy as np
from matplotlib.figure import Figure

from suspkit.hardpoints import Corner
from suspkit.report import figure_png, png_img_html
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


def overlay_png(names: list[str], tables: list[SweepTable]) -> bytes:
    columns = [c for c in COLUMNS if all(c in t for t in tables)]
    ncols = 4
    nrows = math.ceil(len(columns) / ncols)
    fig = Figure(figsize=(4.0 * ncols, 3.0 * nrows), layout="constrained")
    for k, column in enumerate(columns):
        ax = fig.add_subplot(nrows, ncols, k + 1)
        for name, table in zip(names, tables, strict=True):
            ax.plot(table["travel_mm"], table[column], label=name)
        ax.set_title(column, fontsize=9)
        ax.set_xlabel("travel_mm", fontsize=8)
        ax.grid(alpha=0.3)
    fig.axes[0].legend(fontsize=7)
    return figure_png(fig)


def compare_html(names: list[str], sources: list[str], rows: list[list], png: bytes) -> str:
    esc = html.escape
    parts = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
             "<title>suspkit compare</title><style>body{font-family:sans-serif}"
             "td,th{padding:2px 8px;border-bottom:1px solid #ddd}td.num{text-align:right}"
             "</style></head><body><h1>Bump sweeps compared</h1><ul>"]
    parts += [f"<li>{esc(n)}: {esc(s)}</li>" for n, s in zip(names, sources, strict=True)]
    parts.append("</ul><p>ISO 8855 frame, body fixed, left corner; mm and deg. Differences "
                 f"to {esc(names[0])}.</p><table><tr>")
    parts += [f"<th>{esc(h)}</th>" for h in header(names)]
    parts.append("</tr>")
    for row in rows:
        cells = [f"<td>{esc(row[0])}</td>"] + [
            f'<td class="num">{v:+.4f}</td>' if math.isfinite(v) else '<td class="num">-</td>'
            for v in row[1:]]
        parts.append("<tr>" + "".join(cells) + "</tr>")
    parts.append("</table><h2>Overlaid sweeps</h2>" + png_img_html(png, "overlaid sweeps")
                 + "</body></html>")
    return "\n".join(parts)
