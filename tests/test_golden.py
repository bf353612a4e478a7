"""Golden sweeps: every shipped corner's bump, roll, steer and grid CSVs, written
by ``suspkit sweep``, compared byte for byte with the files stored under
``tests/golden/``. A refactor of the solver, the axle or the metrics must leave
every printed digit as it was.

The stored files were written by the code before the typed-core refactor
(issue 8). Regenerate only for an intended change of results:
``SUSPKIT_REGEN_GOLDEN=1 python -m pytest tests/test_golden.py``.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from cli_run import run_cli

from suspkit.hardpoints import read_toml

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = Path(__file__).resolve().parent / "golden"
# corner files name a suspension type and hardpoints (vehicle files do not)
CORNERS = sorted(p for p in (ROOT / "hardpoints").glob("*.toml")
                 if {"type", "points"} <= read_toml(p).keys())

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
def test_sweep_csv_is_byte_identical_to_golden(capsys, tmp_path, corner, stem, options):
    result = run_cli(capsys, "sweep", corner, *options, "--format", "csv", "--out", tmp_path)
    assert result.code == 0, result.output
    written = (tmp_path / f"{stem}.csv").read_bytes()
    golden = GOLDEN / f"{corner.stem}-{stem}.csv"
    if os.environ.get("SUSPKIT_REGEN_GOLDEN"):
        GOLDEN.mkdir(exist_ok=True)
        golden.write_bytes(written)
    assert golden.exists(), f"no golden file {golden.name}: run with SUSPKIT_REGEN_GOLDEN=1"
    assert written == golden.read_bytes(), f"{golden.name} differs from the golden sweep"
