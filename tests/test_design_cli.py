"""``suspkit design``: JSON keys, the labelled table, and exit 2 with one
line on stderr for bad input."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import typer
from typer.testing import CliRunner

from suspkit.cli import design_cmd
from suspkit.errors import SuspkitInputError

ROOT = Path(__file__).resolve().parents[1]
ECOPRT = ROOT / "hardpoints" / "ecoprt.toml"
GHIKE = ROOT / "hardpoints" / "ghike_shim.toml"
RUN = "from suspkit.cli.main import main; main()"

AXLE_KEYS = ("track_mm", "roll_center_height_mm", "motion_ratio", "wheel_rate_N_per_m",
             "ride_rate_N_per_m", "ride_frequency_hz", "roll_stiffness_springs_Nm_per_rad",
             "roll_stiffness_arb_Nm_per_rad", "lateral_load_transfer_N")
VEHICLE_KEYS = ("roll_gradient_deg_per_g", "static_stability_factor", "rollover_threshold_g",
                "understeer_gradient_deg_per_g", "characteristic_speed_m_per_s",
                "critical_speed_m_per_s")


def suspkit(*args: str) -> subprocess.CompletedProcess:
    """The console script's entry point in a fresh interpreter."""
    return subprocess.run([sys.executable, "-c", RUN, *args], capture_output=True, text=True,
                          cwd=ROOT, timeout=120)


@pytest.fixture(scope="module")
def app():
    app = typer.Typer()
    design_cmd.register(app)
    app.command("noop")(lambda: None)    # a second command keeps "design" a subcommand
    return app


def invoke(app, *args: str):
    return CliRunner().invoke(app, list(args))


def test_json_has_the_contract_keys(app):
    run = invoke(app, "design", str(ECOPRT), "--json")
    assert run.exit_code == 0, run.output
    data = json.loads(run.stdout)
    assert {"front", "rear", "vehicle"} <= data.keys()
    for axle in ("front", "rear"):
        for key in AXLE_KEYS:
            assert isinstance(data[axle][key], float), key
        assert data[axle]["sources"]["track_mm"] == "kinematics"
        assert data[axle]["sources"]["spring_rate_N_per_m"] == "file"
    for key in VEHICLE_KEYS:
        assert key in data["vehicle"]
    assert data["vehicle"]["critical_speed_m_per_s"] is None
    assert data["vehicle"]["characteristic_speed_m_per_s"] > 0
    assert data["vehicle"]["roll_gradient_method"] == "sprung_overturning"
    assert data["sizing"]["front"]["spring_rate_N_per_m"] > 0


def test_table_labels_sources_and_targets_from_the_command_line(app):
    run = invoke(app, "design", str(GHIKE), "--target", "roll_gradient_deg_per_g=6",
                 "--target", "front_roll_stiffness_share=0.6",
                 "--target", "ride_frequency_front_hz=1.3", "--target",
                 "ride_frequency_rear_hz=1.5")
    assert run.exit_code == 0, run.output
    assert "file" in run.stdout and "computed" in run.stdout
    assert "sizing for the targets" in run.stdout
    kinematic = invoke(app, "design", str(ECOPRT))
    assert "kinematics" in kinematic.stdout


@pytest.mark.parametrize("edit, message", [
    (("unsprung_front_kg = 80.0", "unsprung_front_kg = -80.0"),
     "mass.unsprung_front_kg: must be > 0"),
    (("sprung_kg = 1440.0", "# no sprung mass"), "mass.total_kg: missing"),
    (("sprung_cg_height_mm = 750.0", "sprung_cg_height_mm = 5000.0"), "CG too high"),
])
def test_bad_vehicle_is_an_input_error(app, tmp_path, edit, message):
    path = tmp_path / "car.toml"
    path.write_text(GHIKE.read_text().replace(*edit))
    run = invoke(app, "design", str(path))
    assert isinstance(run.exception, SuspkitInputError)
    assert message in str(run.exception) and "car.toml" in str(run.exception)


@pytest.mark.parametrize("targets, message", [
    (["max_arb_share=0.1"], "more than max_arb_share"),
    (["roll_gradient=5"], "--target: 'roll_gradient=5': expected KEY=VALUE"),
    (["max_arb_share=abc"], "is not a number"),
    (["max_arb_share=1.5"], "--target: targets.max_arb_share: must be between 0 and 1"),
    (["ride_frequency_front_hz=-1"], "--target: targets.ride_frequency_front_hz: must be > 0"),
])
def test_bad_targets_are_input_errors(app, targets, message):
    args = [a for t in targets for a in ("--target", t)]
    run = invoke(app, "design", str(ECOPRT), *args)
    assert isinstance(run.exception, SuspkitInputError)
    assert message in str(run.exception)


def test_console_script_exits_2_with_one_line(tmp_path):
    path = tmp_path / "car.toml"
    path.write_text(GHIKE.read_text().replace("sprung_cg_height_mm = 750.0",
                                              "sprung_cg_height_mm = 5000.0"))
    for args in (["design", str(path)],
                 ["design", str(ECOPRT), "--target", "max_arb_share=0.1"]):
        run = suspkit(*args)
        assert run.returncode == 2
        assert run.stderr.startswith("error: ") and run.stderr.count("\n") == 1
        assert "Traceback" not in run.stderr


def test_table_at_80_columns_truncates_nothing_and_shows_round_off_as_zero():
    """Every quantity's label appears whole (folded, never cut with an ellipsis)
    and a round-off value such as the rear's -2e-14 deg/deg roll steer reads 0."""
    done = subprocess.run([sys.executable, "-c", RUN, "design", str(ECOPRT)],
                          capture_output=True, text=True, cwd=ROOT, timeout=300,
                          env={**os.environ, "COLUMNS": "80"})
    assert done.returncode == 0, done.stderr
    assert "…" not in done.stdout
    assert "e-1" not in done.stdout
    assert max(len(line) for line in done.stdout.splitlines()) <= 80
    row = next(line for line in done.stdout.splitlines() if line.startswith("│ roll steer"))
    assert row.split("│")[5].strip() == "0"
