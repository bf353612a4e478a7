"""Issue 11 item 9: nothing hangs. Every size that could run for hours (sweep
states, batch size, a model too stiff for its integrator) is capped with an error
naming the cap and the flag that raises it; an invalid viewer host is an error;
a named pipe or a device as FILE is refused instead of blocking forever."""

from __future__ import annotations

import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from cli_run import run_cli

from suspkit.limits import hop_rate_per_s

ROOT = Path(__file__).resolve().parents[1]
FRONT = ROOT / "hardpoints" / "ecoprt_front.toml"
VEHICLE = ROOT / "hardpoints" / "ghike_shim.toml"


def _line(result) -> str:
    assert result.code == 2, result.output
    assert "Traceback" not in result.output
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    return lines[0]


def test_a_huge_grid_is_refused_at_once(capsys, tmp_path):
    line = _line(run_cli(capsys, "sweep", FRONT, "--grid", "--steer=-10:10", "--steps=10001",
                         "--out", tmp_path / "o"))
    assert line == ("error: --steps: a 10001 x 10001 grid is 100020001 states, over the cap "
                    "of 250000 (raise it with --max-states)")


def test_max_states_raises_and_lowers_the_cap(capsys, tmp_path):
    args = ("sweep", FRONT, "--grid", "--bump=-5:5", "--steer=-5:5", "--steps=3",
            "--format=csv")
    assert "over the cap of 8" in _line(run_cli(capsys, *args, "--max-states", "8",
                                                "--out", tmp_path / "a"))
    assert run_cli(capsys, *args, "--max-states", "9", "--out", tmp_path / "b").code == 0
    assert "--max-states: must be > 0" in _line(run_cli(capsys, *args, "--max-states", "0"))


def test_a_huge_batch_is_refused_before_anything_runs(capsys, tmp_path):
    out = tmp_path / "sim"
    line = _line(run_cli(capsys, "simulate", VEHICLE, "-m", "step-steer",
                         "--vary=sprung_mass_kg=1000:2000:100000000", "--out", out))
    assert line == ("error: --vary: 'sprung_mass_kg=1000:2000:100000000': a batch of "
                    "100000000 variants, over the cap of 2000 (raise it with --max-batch)")
    line = _line(run_cli(capsys, "simulate", VEHICLE, "-m", "step-steer", "--max-batch", "2",
                         "--vary=sprung_mass_kg=1000:2000:3", "--out", out))
    assert "over the cap of 2 (raise it with --max-batch)" in line
    assert not out.exists()


def test_a_model_too_stiff_for_its_integrator_is_refused(capsys, tmp_path):
    out = tmp_path / "sim"
    line = _line(run_cli(capsys, "simulate", VEHICLE, "-m", "step-steer",
                         "--vary=front.wheel_rate_N_per_m=1e8:1e9:2", "--out", out))
    assert line.startswith(f"error: {VEHICLE}: --vary: front wheel-hop mode 562.8 Hz: "
                           "stiffness ratio |lambda| h = 17.7 with the batch's fixed 5 ms step, "
                           "stable up to 2.5 (80 Hz)")
    # the appendix car's hop modes are 8.6 Hz (front) and 8.5 Hz (rear)
    line = _line(run_cli(capsys, "simulate", VEHICLE, "-m", "step-steer", "--max-hop-hz", "5",
                         "--out", out))
    assert line.startswith(f"error: {VEHICLE}: --max-hop-hz: front wheel-hop mode 8.6")
    assert "raise the cap with --max-hop-hz" in line
    assert not out.exists()


@pytest.mark.parametrize(("m", "b", "k"), [(80.0, 2500.0, 235000.0), (1.0, 5000.0, 1e5),
                                           (30.0, 0.0, 1e8)])
def test_hop_rate_is_the_fastest_root_of_the_wheel_hop_mode(m, b, k):
    class Axle:
        unsprung_mass_kg, wheel_damping_N_s_per_m = m, b
        wheel_rate_N_per_m, tire_rate_N_per_m = k / 2, k / 2
        arb_roll_stiffness_Nm_per_rad, track_m = 0.0, 1.5

    expected = max(abs(r) for r in np.roots([m, b, k]))
    assert float(hop_rate_per_s(Axle)) == pytest.approx(expected, rel=1e-9)
    Axle.arb_roll_stiffness_Nm_per_rad = 1e4      # opposite-wheel mode: k + 2 K / t^2
    expected = max(abs(r) for r in np.roots([m, b, k + 2e4 / 1.5 ** 2]))
    assert float(hop_rate_per_s(Axle)) == pytest.approx(expected, rel=1e-9)
    assert math.isfinite(expected)


@pytest.mark.parametrize(("host", "message"), [
    ("999.1.1.1", "error: --host: not a valid IPv4 address: '999.1.1.1'"),
    ("8.8.8.8", "error: --host: cannot listen on '8.8.8.8' (Cannot assign requested address)"),
    ("no-such-host.invalid", "error: --host: not an address of this machine"),
])
def test_an_invalid_viewer_host_is_an_error(host, message, capsys):
    assert _line(run_cli(capsys, "view", FRONT, f"--host={host}")).startswith(message)


@pytest.fixture
def fifo(tmp_path):
    path = tmp_path / "pipe.toml"
    os.mkfifo(path)
    return path


@pytest.mark.parametrize("command", [["validate"], ["sweep"], ["design"], ["view"],
                                     ["import"], ["simulate", "-m", "straight"]])
def test_a_named_pipe_is_refused_not_waited_on(fifo, command, tmp_path):
    args = [command[0], str(fifo), *command[1:]]
    if command[0] in ("sweep", "simulate"):
        args += ["--out", str(tmp_path / "o")]
    code = "import sys; from suspkit.cli.main import main; sys.argv[0] = 'suspkit'; main()"
    done = subprocess.run([sys.executable, "-c", code, *args], capture_output=True, text=True,
                          timeout=120, cwd=tmp_path)
    assert done.returncode == 2, done.stderr
    assert done.stderr.strip().splitlines() == [
        f"error: {fifo}: is a named pipe, not a regular file: expected "
        f"{'a SHARK report or CSV' if command[0] == 'import' else 'a TOML file'}"]


def test_a_device_is_refused(capsys):
    assert _line(run_cli(capsys, "validate", "/dev/zero")) == (
        "error: /dev/zero: is a device, not a regular file: expected a TOML file")


def test_an_oversized_input_file_is_refused(capsys, tmp_path):
    """A 65 MiB "hardpoint file" (sparse: no disk used) is refused before it is read."""
    huge = tmp_path / "huge.toml"
    with open(huge, "wb") as f:
        f.truncate(65 * 2**20)
    line = _line(run_cli(capsys, "validate", huge))
    assert str(huge) in line and "over the cap of 64 MiB for an input file" in line
