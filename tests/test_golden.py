"""Golden sweeps: every shipped corner's bump, roll, steer and grid CSVs, written
by ``suspkit sweep``, compared with the files stored under ``tests/golden/`` cell
by cell at 1e-11 relative + 1e-10 absolute (mm, deg; ``golden_compare.py``), the
blank cells blank in both. A refactor of the solver, the axle or the metrics
must leave every result as it was; a newer numpy, scipy, Pinocchio or numba
that rounds the last binary digit otherwise is not a failure.

The stored files were written by the code before the typed-core refactor
(issue 8). Regenerate only for an intended change of results:
``SUSPKIT_REGEN_GOLDEN=1 python -m pytest tests/test_golden.py``.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from cli_run import run_cli
from golden_compare import csv_differences
from shipped import corner_files

from suspkit.hardpoints import read_toml

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = Path(__file__).resolve().parent / "golden"
# corner files name a suspension type and hardpoints (vehicle files do not)
CORNERS = corner_files()

# (output stem, CLI options); steer and grid only for steered corners
SWEEPS = (
    ("bump", ("--bump=-40:40", "--steps", "9")),
    ("roll", ("--roll=-2.5:2.5", "--steps", "5")),
    ("steer", ("--steer=-15:15", "--steps", "5", "--travel", "5", "--wheelbase", "1600")),
    ("grid", ("--grid", "--bump=-20:20", "--steer=-10:10", "--steps", "3",
              "--wheelbase", "1600")),
)


def _steered(path: Path) -> bool:
    return read_toml(path).get("steered", True)


CASES = [(corner, stem, options) for corner in CORNERS for stem, options in SWEEPS
         if stem in ("bump", "roll") or _steered(corner)]


def test_every_shipped_corner_is_covered():
    assert len(CORNERS) >= 5
    assert {p.stem for p in CORNERS} >= {"ecoprt_front", "ecoprt_rear", "macpherson_hatchback",
                                         "pushrod_fsae", "pullrod_fsae"}


@pytest.mark.parametrize(("corner", "stem", "options"), CASES,
                         ids=[f"{c.stem}-{s}" for c, s, _ in CASES])
def test_sweep_csv_equals_golden(capsys, tmp_path, corner, stem, options):
    result = run_cli(capsys, "sweep", corner, *options, "--format", "csv", "--out", tmp_path)
    assert result.code == 0, result.output
    written = (tmp_path / f"{stem}.csv").read_text()
    golden = GOLDEN / f"{corner.stem}-{stem}.csv"
    if os.environ.get("SUSPKIT_REGEN_GOLDEN"):
        GOLDEN.mkdir(exist_ok=True)
        golden.write_text(written)
    assert golden.exists(), f"no golden file {golden.name}: run with SUSPKIT_REGEN_GOLDEN=1"
    differences = csv_differences(written, golden.read_text())
    assert not differences, f"{golden.name} differs from the golden sweep:\n" + "\n".join(
        differences)


GOLDEN_TEXT = (GOLDEN / "ecoprt_front-bump.csv").read_text()


def _changed(text: str, column: str, delta: float, relative: bool = False) -> str:
    rows = text.splitlines()
    index = rows[0].split(",").index(column)
    cells = rows[3].split(",")
    value = float(cells[index])
    cells[index] = repr(value + delta * (abs(value) if relative else 1.0))
    rows[3] = ",".join(cells)
    return "\n".join(rows) + "\n"


@pytest.mark.parametrize("column", ["camber_deg", "toe_deg", "half_track_change_mm"])
def test_golden_check_fails_on_a_change_of_1e_9(column):
    """1e-9 (deg, mm) in a column of values up to about 10."""
    assert csv_differences(GOLDEN_TEXT, GOLDEN_TEXT) == []
    assert csv_differences(_changed(GOLDEN_TEXT, column, 1e-9), GOLDEN_TEXT)
    assert csv_differences(_changed(GOLDEN_TEXT, column, -1e-9), GOLDEN_TEXT)


_HEADER, _ROW = (line.split(",") for line in GOLDEN_TEXT.splitlines()[::3][:2])
LARGE = [c for c, v in zip(_HEADER, _ROW, strict=True) if abs(float(v)) >= 1.0]


@pytest.mark.parametrize("column", LARGE)
def test_golden_check_fails_on_a_relative_change_of_1e_9(column):
    """1e-9 relative in any column whose value is at least 1 (mm, deg, ...)."""
    assert csv_differences(_changed(GOLDEN_TEXT, column, 1e-9, relative=True), GOLDEN_TEXT)


def test_golden_check_fails_on_a_blank_cell_filled_or_a_column_renamed():
    golden = "travel_mm,fvsa_mm,camber_deg\n-10.0,,0.5\n10.0,1200.0,-0.5\n"
    assert csv_differences(golden, golden) == []
    assert csv_differences(golden.replace(",,", ",1.0,"), golden)
    assert csv_differences(golden.replace("camber_deg", "camber"), golden)
    assert csv_differences(golden + "20.0,1300.0,-0.7\n", golden)
