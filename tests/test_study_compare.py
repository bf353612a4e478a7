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
    assert names == ["compare.html", "compare.png", "differences.csv"]
    page = (tmp_path / "compare.html").read_text()
    assert "data:image/png;base64," in page and "camber_deg" in page


def test_compare_needs_two_files(capsys, tmp_path):
    result = run_cli(capsys, "compare", HP / "ecoprt_front.toml", "--out", tmp_path)
    assert result.code == 2 and "needs two or more files" in result.stderr
