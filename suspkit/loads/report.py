"""Pictures and the report page of a load analysis: the corner drawn in
front and side view with each two-force member colored by tension (red) or
compression (blue), its width by the force, and the chassis-pickup forces
(force on the chassis) and the tire force as arrows to one scale."""

from __future__ import annotations

import html

import numpy as np
from matplotlib.figure import Figure

from suspkit.fields import Field, field
from suspkit.loads.analysis import LoadsAnalysis
from suspkit.loads.kc import KC_COLUMNS
from suspkit.loads.results import CornerLoads, member_ends
from suspkit.report import SummaryRow, data_files_html, png_img_html
from suspkit.report import report_html as sweep_style_html
from suspkit.table import SweepTable

TENSION, COMPRESSION, STRUCTURE, TIRE = "#c0392b", "#2471a3", "#7f8c8d", "#27ae60"
_STRUCTURE = (("lca_front", "lca_outer"), ("lca_rear", "lca_outer"),
              ("uca_front", "uca_outer"), ("uca_rear", "uca_outer"),
              ("lca_outer", "uca_outer"), ("strut_lower", "strut_top"),
              ("lca_outer", "tie_rod_outer"), ("rocker_pivot", "rod_inner"),
              ("rocker_pivot", "spring_outer"), ("rocker_pivot", "rocker_axis"),
              ("arb_pivot", "arb_link_inner"), ("lca_outer", "strut_lower"))
VIEWS = (("front view (from ahead)", 1, 2, "y [mm]"), ("side view (from the left)", 0, 2,
                                                       "x [mm]"))


def _rim(center: np.ndarray, spin_axis: np.ndarray, radius_mm: float) -> np.ndarray:
    """(N, 3) points of the wheel's rim circle."""
    down = np.array([0.0, 0.0, -1.0])
    down = down - (down @ spin_axis) * spin_axis
    down /= np.linalg.norm(down)
    side = np.cross(spin_axis, down)
    t = np.linspace(0.0, 2.0 * np.pi, 73)[:, None]
    return center + radius_mm * (np.cos(t) * down + np.sin(t) * side)


def corner_figure(loads: CornerLoads, points_mm: dict[str, np.ndarray], title: str,
                  spin_axis: np.ndarray | None = None, radius_mm: float | None = None):
    """Front and side views of one loaded state (matplotlib Figure); the rim
    drawn when ``spin_axis`` and ``radius_mm`` are given. Drawn on a Figure
    object (no pyplot, no global backend switch)."""
    fig = Figure(figsize=(11, 5.2), dpi=110)
    axes = fig.subplots(1, 2)
    forces = [jf.magnitude_N for jf in loads.chassis_pickups.values()]
    forces.append(float(np.linalg.norm(loads.load.force_N)))
    f_max = max(forces + [1.0])
    all_pts = np.array(list(points_mm.values()))
    extent = float(np.ptp(all_pts, axis=0).max())
    scale = 0.3 * extent / f_max                       # mm per N
    m_max = max([abs(v) for v in loads.members_N.values()] + [1.0])
    rim = None if spin_axis is None else _rim(points_mm["wheel_center"], spin_axis, radius_mm)
    for ax, (name, i, j, label) in zip(axes, VIEWS, strict=True):
        if rim is not None:
            ax.plot(rim[:, i], rim[:, j], color="#bbb", lw=1.0, zorder=0)
        for a, b in _STRUCTURE:
            if a in points_mm and b in points_mm:
                pa, pb = points_mm[a], points_mm[b]
                ax.plot([pa[i], pb[i]], [pa[j], pb[j]], color=STRUCTURE, lw=1.5, zorder=1)
        for member, value in loads.members_N.items():
            a, b = member_ends(member)
            pa, pb = points_mm[a], points_mm[b]
            color = TENSION if value > 0 else COMPRESSION
            ax.plot([pa[i], pb[i]], [pa[j], pb[j]], color=color if value else STRUCTURE,
                    lw=1.0 + 5.0 * abs(value) / m_max, zorder=2, solid_capstyle="round")
        for point, jf in loads.chassis_pickups.items():
            p, f = jf.position_mm, jf.force_N * scale
            if np.hypot(f[i], f[j]) > 1e-9 * extent:
                ax.annotate("", xy=(p[i] + f[i], p[j] + f[j]), xytext=(p[i], p[j]),
                            arrowprops={"arrowstyle": "->", "color": "black", "lw": 1.2})
            ax.plot(p[i], p[j], "ks", ms=3)
            ax.text(p[i], p[j], f" {point}", fontsize=6, color="#333")
        c, f = points_mm["contact"], loads.load.force_N * scale
        ax.annotate("", xy=(c[i] + f[i], c[j] + f[j]), xytext=(c[i], c[j]),
                    arrowprops={"arrowstyle": "-|>", "color": TIRE, "lw": 2.0})
        ax.plot(c[i], c[j], "o", color=TIRE, ms=4)
        ax.set_title(name, fontsize=9)
        ax.set_xlabel(label)
        ax.set_ylabel("z [mm]")
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(True, lw=0.3)
        if i == 0:
            ax.invert_xaxis()            # seen from the left: forward to the left
    fig.suptitle(f"{title}\nmembers: red tension, blue compression (width ~ force); "
                 f"arrows: force on the chassis and the tire force, "
                 f"{1.0 / scale:.1f} N per mm of drawing", fontsize=9)
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.1, top=0.84, wspace=0.2)
    return fig


def _panel(ax, quantity: Field, x: Field) -> None:
    """Title, y label and unit of one panel from the field registry."""
    ax.set_title(quantity.label, fontsize=8)
    ax.set_ylabel(f"[{quantity.unit or '-'}]", fontsize=7)
    ax.set_xlabel(f"{x.label} [{x.unit}]", fontsize=7)
    ax.grid(True, lw=0.3)
    ax.tick_params(labelsize=7)


def _grid(n: int, ncols: int, width: float, height: float, title: str):
    """A figure of n panels in rows of ``ncols``, laid out once by fixed
    margins (no layout engine: drawing it costs no re-layout)."""
    rows = max(1, (n + ncols - 1) // ncols)
    fig = Figure(figsize=(width * ncols, height * rows + 0.7), dpi=100)
    axes = np.atleast_1d(fig.subplots(rows, ncols)).ravel()
    top = 1.0 - 0.55 / (height * rows + 0.7)
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.5 / (height * rows + 0.7) + 0.02,
                        top=top, wspace=0.35, hspace=0.75)
    fig.suptitle(title, fontsize=10)
    for ax in axes[n:]:
        ax.set_visible(False)
    return fig, axes


def kc_figure(table: SweepTable) -> Figure:
    """One panel per K&C column of a :func:`~suspkit.loads.kc.kc_sweep` table
    against wheel travel (with the values about the loaded state), and the
    kinematic + compliant camber and toe curves when the table has a load
    case; titles, labels and units from the field registry."""
    names = list(KC_COLUMNS)
    loaded = "toe_loaded_deg" in table
    case = table.meta.get("case")
    panels = [(field(n), [(n, "at zero load")] + ([(f"loaded_{n}", f"about {case}")]
                                                  if f"loaded_{n}" in table else []))
              for n in names]
    if loaded:
        panels += [(field(kin), [(kin, "kinematic"), (load, f"+ compliance ({case})")])
                   for kin, load in (("camber_deg", "camber_loaded_deg"),
                                     ("toe_deg", "toe_loaded_deg"))]
    fig, axes = _grid(len(panels), 3, 4.0, 2.4,
                      f"{table.meta.get('corner', '')}: compliance (K&C), per unit load at "
                      "the contact point")
    x = field("travel_mm")
    for ax, (quantity, curves) in zip(axes, panels, strict=False):
        for column, label in curves:
            ax.plot(table[x.column], table[column], label=label, lw=1.3)
        if len(curves) > 1:
            ax.legend(fontsize=6)
        _panel(ax, quantity, x)
    return fig


def envelope_figure(analysis: LoadsAnalysis) -> Figure:
    """Each member's axial force against wheel travel, one curve per case,
    with its envelope's max tension and max compression marked: every state
    of the run (the corner pictures show one)."""
    members = [e for e in analysis.envelope if e.tension or e.compression]
    fig, axes = _grid(max(len(members), 1), min(max(len(members), 1), 3), 4.2, 2.8,
                      f"{analysis.corner.name}: member forces over travel, all cases "
                      "(markers: the envelope)")
    x = field("travel_mm")
    for ax, env in zip(axes, members, strict=False):
        column = f"{env.member}_N"
        for result in analysis.cases:
            ax.plot(result.table[x.column], result.table[column], lw=1.1,
                    label=result.case.name)
        for ext, marker in ((env.tension, "^"), (env.compression, "v")):
            if ext is not None:
                ax.plot(ext.travel_mm, ext.value_N, marker, color="black", ms=6)
                right = ext.travel_mm > float(np.mean(result.table[x.column]))
                ax.annotate(f"{ext.value_N:.0f} ({ext.case})", (ext.travel_mm, ext.value_N),
                            fontsize=6, xytext=(-4 if right else 4, 3),
                            textcoords="offset points", ha="right" if right else "left")
        ax.axhline(0.0, color="#999", lw=0.5)
        _panel(ax, field(column), x)
    if members:
        axes[0].legend(fontsize=6, ncol=2)
    return fig


def peak_state(result) -> int:
    """The state of a case where its largest member force (magnitude) is."""
    forces = np.array([[abs(v) for v in s.members_N.values()] for s in result.states])
    return int(np.unravel_index(np.argmax(forces), forces.shape)[0]) if forces.size else 0


def kc_report_html(table: SweepTable, png: bytes, links: list[str]) -> str:
    """The K&C report page in the sweep's style (:func:`suspkit.report.report_html`):
    the table's inputs and conventions, the values at the state nearest
    design with their labels, units and signs from the field registry, the
    figure embedded and the data files."""
    i0 = int(np.argmin(np.abs(table["travel_mm"])))
    meta = {k: v for k, v in table.meta.items() if k in KC_META and v not in (None, "")}
    if table.meta.get("notes"):
        meta["states without a compliant equilibrium"] = (
            f"{len(table.meta['notes'])}; first at {table.meta['notes'][0]}")
    summary = [SummaryRow(f.label, f"{table[f.column][i0]:.4g}", f.unit, f.note)
               for f in map(field, KC_COLUMNS)]
    title = f"{table.meta['corner']}: compliance (K&C)"
    page = sweep_style_html(title=title, meta=meta, summary=summary, figures=[(table, png)],
                            links=links)
    # the sweep page's headings, named for K&C
    return page.replace("<h2>Design point</h2>",
                        f"<h2>At travel {table['travel_mm'][i0]:+g} mm</h2>", 1).replace(
        "<h2>Kc sweep", "<h2>K&amp;C over travel", 1)


#: The kc table's meta shown on its page, in order.
KC_META = ("file", "corner", "type", "frame", "units", "signs", "support", "case",
           "magnitudes")


def envelope_rows(analysis: LoadsAnalysis) -> list[dict]:
    """One row per member: max tension / compression (N) with case and travel."""
    rows = []
    for env in analysis.envelope:
        row = {"member": env.member}
        for kind in ("tension", "compression"):
            ext = getattr(env, kind)
            row[f"max_{kind}_N"] = None if ext is None else ext.value_N
            row[f"{kind}_case"] = None if ext is None else ext.case
            row[f"{kind}_travel_mm"] = None if ext is None else ext.travel_mm
        rows.append(row)
    return rows


def _fmt(value) -> str:
    if value is None:
        return "-"
    return f"{value:.0f}" if isinstance(value, float) else str(value)


def report_html(analysis: LoadsAnalysis, figures: list[tuple[str, bytes]],
                links: list[str]) -> str:
    """A self-contained page: the cases and magnitudes, the member envelope,
    the largest joint forces, jacking forces and one picture per case."""
    esc = html.escape
    c = analysis.corner
    parts = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
             f"<title>{esc(c.name)}: loads</title><style>body{{font-family:sans-serif;"
             "margin:2em}table{border-collapse:collapse}td,th{border:1px solid #ccc;"
             "padding:2px 8px}td.num{text-align:right}</style></head><body>",
             f"<h1>{esc(c.name)}: static loads</h1>",
             f"<p>{esc(c.source)} ({esc(c.type)}), axle {esc(str(analysis.axle))}. ISO 8855 "
             "frame, left corner. Members: + = tension. Joint forces: on the chassis at "
             "chassis pickups, on the upright at upright joints. Arm pivots share the "
             "axial force "
             f"{analysis.cases[0].states[0].axial_split:.2f} front / rear.</p>",
             "<h2>Cases</h2><table><tr><th>case</th><th>magnitudes</th><th>Fx N</th>"
             "<th>Fy N</th><th>Fz N</th><th>note</th></tr>"]
    for r in analysis.cases:
        ld = r.case_load.load
        note = "inside wheel lifts: capped" if r.case_load.inside_wheel_lifted else ""
        parts.append(f"<tr><td>{esc(r.case.name)}</td><td>{esc(r.case.summary())}</td>"
                     + "".join(f'<td class="num">{v:.0f}</td>'
                               for v in (ld.fx_N, ld.fy_N, ld.fz_N))
                     + f"<td>{esc(note)}</td></tr>")
    parts.append("</table><h2>Member envelope</h2><table><tr><th>member</th>"
                 "<th>max tension N</th><th>case</th><th>travel mm</th>"
                 "<th>max compression N</th><th>case</th><th>travel mm</th></tr>")
    for row in envelope_rows(analysis):
        parts.append("<tr>" + "".join(
            f'<td class="num">{esc(_fmt(row[k]))}</td>' for k in (
                "member", "max_tension_N", "tension_case", "tension_travel_mm",
                "max_compression_N", "compression_case", "compression_travel_mm")) + "</tr>")
    parts.append("</table><h2>Largest joint forces</h2><table><tr><th>joint</th>"
                 "<th>N</th><th>case</th><th>travel mm</th></tr>")
    for key, ext in analysis.pickup_max.items():
        parts.append(f"<tr><td>{esc(key)}</td><td class=\"num\">{ext.value_N:.0f}</td>"
                     f"<td>{esc(ext.case)}</td><td class=\"num\">{ext.travel_mm:g}</td></tr>")
    parts.append("</table>")
    if analysis.jacking_N:
        parts.append("<h2>Jacking force at design (N, + lifts the body)</h2><table>"
                     "<tr><th>axle</th><th>case</th><th>N</th></tr>")
        for axle, cases in analysis.jacking_N.items():
            parts += [f"<tr><td>{axle}</td><td>{esc(k)}</td><td class=\"num\">{v:.0f}</td></tr>"
                      for k, v in cases.items()]
        parts.append("</table>")
    for name, png in figures:
        parts.append(f"<h2>{esc(name)}</h2>{png_img_html(png, name)}")
    parts += data_files_html(links)
    parts.append("</body></html>")
    return "\n".join(parts)
