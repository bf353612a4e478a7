"""``suspkit simulate``: outputs and one-line errors with exit 2."""

import json
import subprocess
import sys

import pytest

GHIKE = "hardpoints/ghike_shim.toml"


def _run(*args):
    return subprocess.run([sys.executable, "-c", "from suspkit.cli.main import main; main()",
                           "simulate", *args], capture_output=True, text=True, timeout=300)


def test_simulate_writes_timeseries_summary_and_plots(tmp_path):
    proc = _run(GHIKE, "--maneuver", "step-steer", "--duration-s", "2", "--out", str(tmp_path))
    assert proc.returncode == 0, proc.stderr
    summary = json.loads((tmp_path / "summary.json").read_text())
    for key in ("max_roll_deg", "steady_roll_deg", "steady_lateral_accel_g",
                "steady_yaw_rate_deg_s", "first_lift_off_s", "first_lift_off_wheel", "rollover"):
        assert key in summary
    assert summary["steady_roll_deg"] > 0 and summary["rollover"] is False
    header = (tmp_path / "timeseries.csv").read_text().splitlines()[0].split(",")
    assert {"time_s", "roll_deg", "ay_g", "fz_fl_N", "slip_angle_rr_deg", "hand_wheel_deg"} \
        <= set(header)
    for png in ("roll.png", "lateral_accel.png", "yaw_rate.png", "tire_loads.png"):
        assert (tmp_path / png).stat().st_size > 1000


@pytest.mark.parametrize("args,match", [
    (["--maneuver", "moonwalk"], "unknown manoeuvre"),
    (["--maneuver", "step-steer", "--speed-kmh", "900"], "speed"),
    (["--maneuver", "step-steer", "--variant", "2z"], "variant"),
])
def test_bad_input_is_one_line_and_exit_2(tmp_path, args, match):
    proc = _run(GHIKE, *args, "--out", str(tmp_path))
    assert proc.returncode == 2
    assert match in proc.stderr and len(proc.stderr.strip().splitlines()) == 1


def test_vehicle_without_tire_data_is_exit_2(tmp_path):
    text = open(GHIKE).read().split("[front.tire]")[0]
    bad = tmp_path / "no_tire.toml"
    bad.write_text(text + "\n[rear.tire]\nradius_mm = 285.0\nvertical_rate_N_per_m = 2e5\n")
    proc = _run(str(bad), "--maneuver", "step-steer", "--out", str(tmp_path))
    assert proc.returncode == 2 and "tire" in proc.stderr


def test_vary_writes_one_batch_summary_row_per_value(tmp_path):
    proc = _run(GHIKE, "--maneuver", "step-steer", "--duration-s", "1.5",
                "--vary", "front.arb_roll_stiffness_Nm_per_rad=0:20000:3", "--out", str(tmp_path))
    assert proc.returncode == 0, proc.stderr
    rows = (tmp_path / "batch_summary.csv").read_text().splitlines()
    assert rows[0].split(",") == ["front.arb_roll_stiffness_Nm_per_rad", "max_roll_deg",
                                  "steady_roll_deg", "steady_lateral_accel_g",
                                  "steady_yaw_rate_deg_s", "first_lift_off_s",
                                  "first_lift_off_wheel", "rollover"]
    values = [float(r.split(",")[0]) for r in rows[1:]]
    assert values == [0.0, 10000.0, 20000.0]
    rolls = [float(r.split(",")[2]) for r in rows[1:]]
    assert rolls[0] > rolls[1] > rolls[2] > 0.0          # a stiffer front bar rolls less


@pytest.mark.parametrize("spec", ["front.track_m", "side.track_m=1:2:3", "nonsense=1:2:3"])
def test_bad_vary_is_exit_2(tmp_path, spec):
    proc = _run(GHIKE, "--maneuver", "step-steer", "--vary", spec, "--out", str(tmp_path))
    assert proc.returncode == 2 and "vary" in proc.stderr
