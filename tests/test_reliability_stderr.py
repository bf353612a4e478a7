"""Issue 11 item 10: a failing command writes exactly one line on stderr: no numpy
RuntimeWarning before the error, the option that is wrong is blamed, and no
progress line comes before a --vary error."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from cli_run import run_cli

from suspkit.errors import SuspkitInputError

ROOT = Path(__file__).resolve().parents[1]
FRONT = ROOT / "hardpoints" / "ecoprt_front.toml"
VEHICLE = ROOT / "hardpoints" / "ghike_shim.toml"


def _line(result) -> str:
    assert result.code == 2, result.output
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    return lines[0]


@pytest.mark.parametrize(("args", "expected"), [
    (["sweep", FRONT, "--bump=-1e308:1e308"],
     "error: --bump: MIN and MAX must be within +-100000 mm, got '-1e308:1e308'"),
    (["view", FRONT, "--bump=-1e308:1e308", "--export", "x.html"],
     "error: --bump: MIN and MAX must be within +-100000 mm, got '-1e308:1e308'"),
    (["sweep", FRONT, "--roll=-1e300:1e300"],
     "error: --roll: MIN and MAX must be within +-90 deg, got '-1e300:1e300'"),
    (["sweep", FRONT, "--steer=-5:5", "--travel=1e308"],
     "error: --travel: must be within +-100000 mm, got '1e308'"),
])
def test_huge_ranges_blame_the_option(args, expected, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert _line(run_cli(capsys, *args)) == expected


def test_huge_coordinates_are_one_line(capsys, tmp_path):
    text = FRONT.read_text()
    start = text.index("lca_outer")
    end = text.index("\n", start)
    bad = tmp_path / "big.toml"
    bad.write_text(text[:start] + "lca_outer = [1e308, 600.0, 150.0]" + text[end:])
    for command in ("validate", "sweep", "view"):
        extra = ["--export", tmp_path / "v.glb"] if command == "view" else []
        line = _line(run_cli(capsys, command, bad, *extra))
        assert line.startswith(f"error: {bad}: points.lca_outer")


def test_a_warning_before_an_error_is_not_printed(capsys, monkeypatch):
    """Whatever emits a floating-point warning on the way to an input error, the
    user sees the error alone."""
    from suspkit.cli import sweep_cmd

    def overflow_then_fail(file, axle):
        np.float64(1e308) * 10.0
        raise SuspkitInputError("bad corner", source=str(file))

    monkeypatch.setattr(sweep_cmd, "load_sweep_corner", overflow_then_fail)
    assert _line(run_cli(capsys, "sweep", FRONT)) == f"error: {FRONT}: bad corner"


def test_a_vary_error_comes_alone(capsys, tmp_path):
    line = _line(run_cli(capsys, "simulate", VEHICLE, "-m", "step-steer",
                         "--vary=front.tire_rate_N_per_m=-1:5:3", "--out", tmp_path / "s"))
    assert line == (f"error: {VEHICLE}: --vary: front.tire_rate_N_per_m: tire_rate_N_per_m "
                    "must be > 0, got -1")
