"""Sweep figures and report.html from synthetic tables with known curves."""

from __future__ import annotations

import base64
import dataclasses
import io
import math
import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from matplotlib.image import imread

from suspkit import report
from suspkit.point import DesignPoint
from suspkit.table import SweepTable

TRAVEL = np.linspace(-50.0, 50.0, 21)


def bump_table() -> SweepTable:
    s = TRAVEL
    n = len(s)
    columns = {
        "travel_mm": s, "camber_deg": -0.02 * s - 1e-4 * s**2, "toe_deg": 0.001 * s,
        "caster_deg": 5 + 0.01 * s, "kpi_deg": 5 + 0.02 * s, "scrub_radius_mm": 20 - 0.1 * s,
        "mechanical_trail_mm": 10 + 0.05 * s, "kingpin_offset_wheel_mm": np.full(n, 50.0),
        "half_track_change_mm": -0.002 * s**2, "wheelbase_change_mm": 0.01 * s,
        "roll_center_height_mm": 80 + 0.9 * s, "fvsa_mm": 1500 - 3 * s,
        "svsa_mm": np.full(n, np.nan), "spring_length_mm": 350 - 0.5 * s,
        "spring_motion_ratio": 0.5 + 0.001 * s, "damper_motion_ratio": 0.5 + 0.001 * s,
        "closure_residual_mm": np.full(n, 1e-12),
    }
    return SweepTable("bump", columns, {"name": "Synthetic <SLA> & co"})


def roll_table() -> SweepTable:
    roll = np.linspace(-3.0, 3.0, 13)
    columns = {"roll_deg": roll, "roll_center_height_mm": 80 - 0.1 * roll**2,
               "roll_center_lateral_mm": 20 * roll}
    for side, sign in (("left", 1.0), ("right", -1.0)):
        columns[f"camber_deg_{side}"] = sign * 0.3 * roll
        columns[f"travel_mm_{side}"] = -sign * 6.5 * roll
        columns[f"toe_deg_{side}"] = 0.01 * roll
    return SweepTable("roll", columns, {"name": "Synthetic"})


def grid_table(n_rack: int = 11) -> SweepTable:
    travel, rack = (a.ravel() for a in np.meshgrid(np.linspace(-30, 30, 7),
                                                   np.linspace(-25, 25, n_rack), indexing="ij"))
    columns = {"travel_mm": travel, "rack_mm": rack, "road_wheel_left_deg": -0.6 * rack,
               "road_wheel_right_deg": -0.55 * rack, "camber_deg_left": -0.02 * travel,
               "camber_deg_right": -0.02 * travel, "roll_center_height_mm": 80 + travel}
    return SweepTable("grid", columns, {"name": "Synthetic"})


def _axes(fig):
    return [ax for ax in fig.axes if ax.get_visible()]


def _axis(fig, label: str):
    matches = [ax for ax in _axes(fig) if ax.get_ylabel().startswith(label)]
    assert len(matches) == 1, [ax.get_ylabel() for ax in _axes(fig)]
    return matches[0]


def test_every_axis_names_its_unit_and_sign_convention():
    fig = report.sweep_figure(bump_table())
    ylabels = [ax.get_ylabel() for ax in _axes(fig)]
    assert "camber [deg]\n(- = top in)" in ylabels
    assert "toe [deg]\n(+ = toe-in)" in ylabels
    assert "spring MR [-]\n(-dL/ds, + = compresses in bump)" in ylabels
    for ax in _axes(fig):
        assert re.search(r"\[[^\]]+\]\n\(.+\)", ax.get_ylabel()), ax.get_ylabel()
    for ax in _column_bottoms(fig):
        assert ax.get_xlabel() == "wheel travel [mm]\n(+ = bump, both wheels)"


def _column_bottoms(fig):
    """The lowest visible panel of each column: the one that names the shared x axis."""
    bottoms = {}
    for ax in _axes(fig):
        spec = ax.get_subplotspec()
        col, row = spec.colspan.start, spec.rowspan.start
        if col not in bottoms or row > bottoms[col].get_subplotspec().rowspan.start:
            bottoms[col] = ax
    return list(bottoms.values())


def test_panels_of_a_column_share_the_x_axis_and_only_the_bottom_one_labels_it():
    fig = report.sweep_figure(bump_table())
    fig.canvas.draw()
    bottoms = _column_bottoms(fig)
    assert len(bottoms) < len(_axes(fig))         # several rows: some panels are not bottoms
    for ax in _axes(fig):
        assert ax.get_xlim() == bottoms[0].get_xlim()
        labelled = any(t.get_visible() and t.get_text() for t in ax.get_xticklabels())
        assert labelled == (ax in bottoms), ax.get_ylabel()
        assert bool(ax.get_xlabel()) == (ax in bottoms)


def test_one_panel_per_metric_group_and_no_column_dropped():
    table = bump_table()
    fig = report.sweep_figure(table)
    titles = [t.get_text() for t in fig.texts if t is not fig._suptitle]   # row titles
    assert titles == ["Alignment angles", "Scrub, trail and offsets",
                      "Travel, track and wheelbase change", "Roll center and swing arms",
                      "Spring, damper and ARB"]
    plotted = {q.column for _, qs in report.PANEL_GROUPS for q in qs
               if q.column in table and q.column != "travel_mm"}
    assert plotted == set(table.column_names) - {"travel_mm", "closure_residual_mm"}
    assert len(_axes(fig)) == len(plotted)
    camber = _axis(fig, "camber")
    (line,) = camber.get_lines()
    np.testing.assert_allclose(line.get_ydata(), table["camber_deg"])


def test_sweep_figure_makes_axes_only_for_its_panels():
    """A row with fewer quantities than the widest leaves its cells empty, without
    axes (a hidden axes still cost about 20 ms to make and lay out its ticks)."""
    fig = report.sweep_figure(bump_table())
    assert len(fig.axes) == len(_axes(fig))
    per_row = {}
    for ax in fig.axes:
        per_row.setdefault(ax.get_subplotspec().rowspan.start, []).append(ax)
    assert len({len(row) for row in per_row.values()}) > 1     # rows of different widths


def test_quantity_with_no_finite_value_keeps_a_labelled_panel():
    fig = report.sweep_figure(bump_table())
    svsa = _axis(fig, "SVSA")
    assert not svsa.get_lines()
    assert "instant center at infinity" in " ".join(t.get_text() for t in svsa.texts)


def test_two_sided_sweep_draws_both_wheels_and_one_legend():
    fig = report.sweep_figure(roll_table())
    camber = _axis(fig, "camber")
    assert len(camber.get_lines()) == 2
    np.testing.assert_allclose(camber.get_lines()[1].get_ydata(), -0.3 * np.linspace(-3, 3, 13))
    (legend,) = fig.legends
    assert [t.get_text() for t in legend.get_texts()] == ["left wheel", "right wheel"]
    assert all(ax.get_xlabel().startswith("body roll [deg]") for ax in _column_bottoms(fig))
    assert len(_axis(fig, "roll-center height").get_lines()) == 1


def test_grid_draws_at_most_seven_rack_curves_of_the_left_wheel():
    fig = report.sweep_figure(grid_table(11))
    road = _axis(fig, "road-wheel angle")
    assert len(road.get_lines()) == report.MAX_GRID_CURVES
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    assert labels[0] == "rack -25 mm (left wheel)" and labels[-1] == "rack +25 mm (left wheel)"
    np.testing.assert_allclose(road.get_lines()[0].get_ydata(), np.full(7, 15.0))


def test_side_columns_accept_both_per_wheel_spellings():
    table = grid_table()
    assert report.side_columns(table, "road_wheel_deg") == [
        ("left", "road_wheel_left_deg"), ("right", "road_wheel_right_deg")]
    assert report.side_columns(table, "camber_deg") == [
        ("left", "camber_deg_left"), ("right", "camber_deg_right")]
    assert report.side_columns(table, "roll_center_height_mm") == [("", "roll_center_height_mm")]
    assert report.side_columns(table, "toe_deg") == []


def test_axis_is_clipped_when_a_swing_arm_runs_off_to_infinity():
    table = bump_table()
    spike = 1500 - 3 * TRAVEL
    spike[10] = 4.0e7
    table.columns["fvsa_mm"] = spike
    ax = _axis(report.sweep_figure(table), "FVSA")
    low, high = ax.get_ylim()
    assert high < 1e5 and low < 1350 and high > 1650
    assert any("clipped" in t.get_text() for t in ax.texts)


@settings(max_examples=50, deadline=None)
@given(st.floats(-1e3, 1e3), st.floats(1e-3, 1e3))
def test_smooth_monotone_curves_are_never_clipped(offset, slope):
    assert report.robust_limits(offset + slope * TRAVEL) is None
    assert report.robust_limits(offset + slope * TRAVEL**3) is None


def test_png_is_a_real_image_of_the_figure_size():
    png = report.sweep_png(bump_table())
    assert png.startswith(report.PNG_SIGNATURE)
    image = imread(io.BytesIO(png))
    assert image.shape[1] == 4 * 360       # four quantities in the widest row, 3.6 in at 100 dpi
    assert image.shape[0] > 1500


def _design_point(**values) -> DesignPoint:
    """A DesignPoint with ``values`` and NaN (not known) elsewhere."""
    return DesignPoint(**{**{f.name: math.nan for f in dataclasses.fields(DesignPoint)},
                          **values})


def test_design_summary_rows():
    tables = [bump_table(), roll_table()]
    design = _design_point(**{"camber_gain_deg_per_mm": -0.0305,
                               "bump_steer_deg_per_m": 3.117, "spring_motion_ratio": 0.5065,
                               "arb_motion_ratio": None, "caster_deg": 9.462})
    rows = {r.quantity: r for r in report.design_summary(design, tables)}
    assert rows["camber gain"].value == "-0.0305" and rows["camber gain"].unit == "deg/mm"
    assert rows["bump steer"].value == "3.1170"
    assert rows["ARB MR"].value == "-"
    assert rows["ARB MR"].note == "not present in this corner"
    assert rows["static caster"].value == "9.4620"         # design value wins over the table
    from_tables = {r.quantity: r for r in report.design_summary(None, tables)}
    assert from_tables["static camber"].value == "0.0000"   # bump table at zero travel
    assert from_tables["static scrub radius"].value == "20.0000"
    rc = rows["roll-center height over bump sweep"]
    assert rc.value == "35.000 .. 125.000 (range 90.000)"
    assert rc.note == "wheel travel -50 to +50 mm"
    lateral = rows["roll-center lateral over roll sweep"]
    assert lateral.value == "-60.000 .. 60.000 (range 120.000)"
    assert "camber (left) over roll sweep" in rows and "camber (right) over roll sweep" in rows
    assert rows["camber over bump sweep"].value == "-1.250 .. 0.750 (range 2.000)"
    still = roll_table()
    still.columns["roll_center_lateral_mm"] = np.zeros(len(still))
    grid = grid_table()
    names = {r.quantity for r in report.design_summary(None, [still, grid])}
    assert "roll-center lateral over roll sweep" not in names       # it does not move
    assert "roll-center height over grid sweep" in names
    assert not any(n.startswith("camber") and "grid" in n for n in names)


def test_report_html_is_self_contained_and_escaped():
    table = bump_table()
    png = report.sweep_png(table)
    summary = report.design_summary(_design_point(camber_gain_deg_per_mm=-0.0305), [table])
    page = report.report_html(title="Synthetic <SLA> & co", meta={"file": "a<b>.toml"},
                              summary=summary, figures=[(table, png)], links=["bump.csv"])
    assert page.startswith("<!DOCTYPE html>") and page.rstrip().endswith("</html>")
    assert "Synthetic &lt;SLA&gt; &amp; co" in page and "<SLA>" not in page
    assert "a&lt;b&gt;.toml" in page
    (encoded,) = re.findall(r'src="data:image/png;base64,([A-Za-z0-9+/=]+)"', page)
    assert base64.b64decode(encoded) == png
    assert not re.search(r"(src|href)=\"(https?:)?//", page)      # nothing fetched from outside
    assert "<td>camber gain</td><td class=\"num\">-0.0305</td><td>deg/mm</td>" in page
    assert '<a href="bump.csv">bump.csv</a>' in page


def test_table_without_a_sweep_input_is_refused():
    with pytest.raises(ValueError, match="none of the sweep input columns"):
        report.sweep_figure(SweepTable("bump", {"camber_deg": np.zeros(3)}))


def test_a_curve_through_infinity_is_drawn_with_a_gap_not_a_vertical_line():
    """A swing arm whose instant center crosses infinity between two samples: the
    plotted curve breaks there; a curve crossing zero smoothly does not."""
    from suspkit.report import through_infinity

    x = np.linspace(-50.0, 50.0, 11)
    swing = 1e5 / (x - 12.5)              # crosses infinity between 10 and 20 mm
    gx, gy = through_infinity(x, swing)
    assert np.isnan(gy).sum() == 1 and gy.size == x.size + 1
    assert gx[np.flatnonzero(np.isnan(gy))[0] - 1] == 10.0
    camber = -0.05 * x                    # crosses zero: no gap
    assert not np.isnan(through_infinity(x, camber)[1]).any()
    assert not np.isnan(through_infinity(x, 3.0 * x**3 - 2.0)[1]).any()
