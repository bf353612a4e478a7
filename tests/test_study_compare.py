"""suspkit compare: overlaid sweeps and the differences table."""

from pathlib import Path

import numpy as np
import pytest
from cli_run import run_cli

from suspkit.hardpoints import load_corner
from suspkit.study import compare
from suspkit.sweep import bump_sweep

HP = Path(__file__).resolve().parent.parent / "hardpoints"


def test_differences_are_the_sweeps_differences():
    a, b = load_corner(HP / "ecoprt_front.toml"), load_corner(HP / "ecoprt_rear.toml")
    travel = np.linspace(-40.0, 40.0, 9)
    rows = compare.difference_rows(["a", "b"], compare.sweeps([a, b], travel))
    ta, tb = bump_sweep(a, travel), bump_sweep(b, travel)
    for column, x, va, vb, diff in rows:
        i = int(np.argmin(np.abs(travel - x)))
        assert va == pytest.approx(ta[column][i]) and vb == pytest.approx(tb[column][i])
        assert diff == pytest.approx(tb[column][i] - ta[column][i])
    assert {r[1] for r in rows} == {-40.0, 0.0, 40.0}


def test_compare_cli_writes_png_html_and_table(capsys, tmp_path):
    result = run_cli(capsys, "compare", HP / "ecoprt_front.toml", HP / "pushrod_fsae.toml",
                     HP / "ecoprt.toml", "--axle", "rear", "--steps", "5", "--out", tmp_path)
    assert result.code == 0, result.output
    names = sorted(p.name for p in tmp_path.iterdir() if not p.name.startswith("."))
    assert names == ["compare.png", "differences.csv", "report.html"]
    page = (tmp_path / "report.html").read_text()
    assert "data:image/png;base64," in page and "camber_deg" in page
    assert 'href="differences.csv"' in page and "<style>" in page


def test_compare_figure_is_narrow_and_clips_a_swing_arm_at_infinity():
    """The EcoPRT rear's front-view swing arm passes through infinity inside
    +-50 mm: its panel keeps the bulk readable; the figure is under 1000 px."""
    corners = [load_corner(HP / n) for n in ("ecoprt_front.toml", "ecoprt_rear.toml")]
    tables = compare.sweeps(corners, np.linspace(-50.0, 50.0, 51))
    fvsa = np.concatenate([t["fvsa_mm"] for t in tables])
    fig = compare.overlay_figure(["front", "rear"], tables)
    width, _ = fig.get_size_inches() * fig.dpi
    assert width <= 1000
    ax = next(a for a in fig.axes if a.get_title() == "fvsa_mm")
    low, high = ax.get_ylim()
    assert np.nanmax(np.abs(fvsa)) > 10 * max(abs(low), abs(high))   # a spike, clipped


def test_compare_needs_two_files(capsys, tmp_path):
    result = run_cli(capsys, "compare", HP / "ecoprt_front.toml", "--out", tmp_path)
    assert result.code == 2 and "needs two or more files" in result.stderr
