"""``suspkit sweep`` end to end on the shipped seed-002 corner, and its option errors."""

from __future__ import annotations

import csv
import json
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest
from cli_run import run_cli

from suspkit.hardpoints import load_corner
from suspkit.sweep import bump_sweep, design_point, steer_sweep

ROOT = Path(__file__).resolve().parent.parent
FRONT = ROOT / "hardpoints" / "ecoprt_front.toml"
REAR = ROOT / "hardpoints" / "ecoprt_rear.toml"
MANIFEST = ".suspkit-outputs.json"     # what suspkit wrote (suspkit.files)


def test_default_sweep_writes_csv_json_png_and_html(capsys, tmp_path):
    result = run_cli(capsys, "sweep", FRONT, "--out", tmp_path)
    assert result.code == 0, result.output
    names = sorted(p.name for p in tmp_path.iterdir() if p.name != MANIFEST)
    assert names == ["bump.csv", "bump.json", "bump.png", "report.html"]
    for name in names:
        assert str(tmp_path / name) in result.stdout
    assert re.search(r"^bump +51 states +wheel travel -50\.\.\+50 mm", result.stdout, re.M)

    expected = bump_sweep(load_corner(FRONT), np.linspace(-50.0, 50.0, 51))
    document = json.loads((tmp_path / "bump.json").read_text())
    assert set(document) == {"meta", "rows"} and len(document["rows"]) == 51
    assert document["meta"]["sweep"] == "bump"
    np.testing.assert_allclose([r["camber_deg"] for r in document["rows"]],
                               expected["camber_deg"], rtol=0, atol=1e-12)
    assert document["rows"][25]["travel_mm"] == 0.0
    with (tmp_path / "bump.csv").open() as fh:
        rows = list(csv.reader(fh))
    assert rows[0] == expected.column_names and len(rows) == 52
    np.testing.assert_allclose([float(r[rows[0].index("toe_deg")]) for r in rows[1:]],
                               expected["toe_deg"], rtol=0, atol=1e-12)

    assert (tmp_path / "bump.png").read_bytes().startswith(b"\x89PNG\r\n\x1a\n")
    page = (tmp_path / "report.html").read_text()
    design = design_point(load_corner(FRONT))
    gain = f"{design.camber_gain_deg_per_mm:.4f}"
    assert f'<td>camber gain</td><td class="num">{gain}</td>' in page
    assert "data:image/png;base64," in page and "roll-center height over bump sweep" in page


def test_bump_roll_and_steer_in_one_run(capsys, tmp_path):
    result = run_cli(capsys, "sweep", FRONT, "--out", tmp_path, "--bump=-30:30", "--roll=-2:2",
                     "--steer=-20:20", "--steps=11", "--wheelbase=1778", "--travel=10",
                     "--format=json,csv")
    assert result.code == 0, result.output
    assert sorted(p.name for p in tmp_path.iterdir() if p.name != MANIFEST) == [
        "bump.csv", "bump.json", "roll.csv", "roll.json", "steer.csv", "steer.json"]
    steer = json.loads((tmp_path / "steer.json").read_text())
    assert steer["meta"]["wheelbase_mm"] == 1778.0
    expected = steer_sweep(load_corner(FRONT), np.linspace(-20, 20, 11), travel_mm=10.0,
                           wheelbase_mm=1778.0)
    np.testing.assert_allclose([r["road_wheel_left_deg"] for r in steer["rows"]],
                               expected["road_wheel_left_deg"], rtol=0, atol=1e-12)
    assert all(r["travel_mm"] == 10.0 for r in steer["rows"])
    roll = json.loads((tmp_path / "roll.json").read_text())
    np.testing.assert_allclose([r["roll_deg"] for r in roll["rows"]], np.linspace(-2, 2, 11),
                               atol=1e-9)


def test_grid_sweep(capsys, tmp_path):
    result = run_cli(capsys, "sweep", FRONT, "--out", tmp_path, "--grid", "--bump=-20:20",
                     "--steer=-10:10", "--steps=5", "--format=csv,png")
    assert result.code == 0, result.output
    with (tmp_path / "grid.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 25
    pairs = {(float(r["travel_mm"]), float(r["rack_mm"])) for r in rows}
    assert pairs == {(t, r) for t in np.linspace(-20, 20, 5) for r in np.linspace(-10, 10, 5)}
    assert (tmp_path / "grid.png").exists()
    assert re.search(r"^grid +25 states", result.stdout, re.M)


@pytest.mark.parametrize(("options", "message"), [
    (["--bump=abc"], "error: --bump: expected MIN:MAX in mm, got 'abc'"),
    (["--bump=a:b"], "error: --bump: expected MIN:MAX in mm (two numbers), got 'a:b'"),
    (["--bump=50:-50"], "error: --bump: MIN must be less than MAX, got '50:-50'"),
    (["--bump=10:10"], "error: --bump: MIN must be less than MAX, got '10:10'"),
    (["--bump=nan:5"], "error: --bump: MIN and MAX must be finite, got 'nan:5'"),
    (["--roll=-3"], "error: --roll: expected MIN:MAX in deg, got '-3'"),
    (["--steps=0"], "error: --steps: must be between 2 and 10001, got 0"),
    (["--steps=1.5"], "error: --steps: expected a whole number of states, got '1.5'"),
    (["--format=csv,pdf"], "error: --format: unknown format 'pdf' (any of csv,json,png,html)"),
    (["--format=,"], "error: --format: no format given (any of csv,json,png,html)"),
    (["--steer=-10:10", "--wheelbase=-1"],
     "error: --wheelbase: expected a positive number in mm, got '-1'"),
    (["--travel=5"], "error: --travel: sets the wheel travel of a steer sweep: give --steer too"),
    (["--grid"], "error: --grid: needs --steer=MIN:MAX (the rack range in mm)"),
])
def test_bad_options_give_one_line_and_exit_2(options, message, capsys, tmp_path):
    out = tmp_path / "out"
    result = run_cli(capsys, "sweep", FRONT, "--out", out, *options)
    assert result.code == 2
    assert "Traceback" not in result.output
    assert result.stderr.startswith(message) and result.stderr.count("\n") == 1, result.stderr
    assert not out.exists()


def test_steer_sweep_of_a_fixed_toe_corner_is_refused(capsys, tmp_path):
    result = run_cli(capsys, "sweep", REAR, "--out", tmp_path, "--steer=-10:10")
    assert result.code == 2
    assert result.stderr.strip() == (f"error: {REAR}: steered: corner is not steered "
                                     "(steered = false): no steer sweep")


def test_out_that_is_a_file_is_refused(capsys, tmp_path):
    target = tmp_path / "taken"
    target.write_text("x")
    result = run_cli(capsys, "sweep", FRONT, "--out", target, "--steps=3")
    assert result.code == 2
    assert result.stderr == f"error: {target}: exists and is not a folder: --out names a folder\n"


def test_console_script_end_to_end(tmp_path):
    """The installed ``suspkit`` entry point, as the README runs it."""
    done = subprocess.run(["suspkit", "sweep", str(FRONT), "--out", str(tmp_path), "--steps=5",
                           "--format=csv"], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "bump.csv").exists() and done.stderr == ""


def test_vehicle_file_sweeps_an_axle_corner_with_the_vehicle_wheelbase(capsys, tmp_path):
    vehicle = ROOT / "hardpoints" / "ecoprt.toml"
    result = run_cli(capsys, "sweep", vehicle, "--out", tmp_path, "--steer=-20:20", "--steps=9",
                     "--format=json")
    assert result.code == 0, result.output
    steer = json.loads((tmp_path / "steer.json").read_text())
    assert steer["meta"]["wheelbase_mm"] == 1778.0
    expected = steer_sweep(load_corner(FRONT), np.linspace(-20, 20, 9), wheelbase_mm=1778.0)
    got = np.array([np.nan if r["ackermann_pct"] is None else r["ackermann_pct"]
                    for r in steer["rows"]])
    np.testing.assert_allclose(got, expected["ackermann_pct"], rtol=0, atol=1e-9)
    rear = run_cli(capsys, "sweep", vehicle, "--axle=rear", "--out", tmp_path / "rear",
                   "--steps=3", "--format=csv")
    assert rear.code == 0 and rear.stdout.startswith("EcoPRT gen 2.5 rear (double_wishbone")
    wrong = run_cli(capsys, "sweep", vehicle, "--axle=middle")
    assert wrong.code == 2 and wrong.stderr == "error: --axle: expected front or rear, " \
                                               "got 'middle'\n"


# -- axle files (a dependent axle: suspkit.axle_sweep on the main path) ----------------------
def _csv_columns(path: Path) -> dict[str, np.ndarray]:
    with path.open() as fh:
        rows = list(csv.reader(fh))
    return {name: np.array([float(r[k]) if r[k] else np.nan for r in rows[1:]])
            for k, name in enumerate(rows[0])}


def test_axle_file_bump_and_roll_sweeps(capsys, tmp_path):
    """Every column registered; the bump table's values are the reference's
    (lateral shift, pitch, camber, spring MR) and the design roll-center height
    the one vehicle models take; the roll sweep's roll is the requested one."""
    from shipped import AXLES

    from suspkit import fields
    from suspkit.axle_file import load_axle
    from suspkit.linkage.dependent import axle_roll_values
    from suspkit.reference_axle import axle_motion

    path = AXLES / "watt_sedan_rear.toml"
    result = run_cli(capsys, "sweep", path, "--out", tmp_path, "--bump=-80:80", "--roll=-3:3",
                     "--steps=9")
    assert result.code == 0, result.output
    assert sorted(p.name for p in tmp_path.iterdir() if p.name != MANIFEST) == [
        "bump.csv", "bump.json", "bump.png", "report.html", "roll.csv", "roll.json",
        "roll.png"]
    assert re.search(r"^bump +9 states +wheel travel -80\.\.\+80 mm +roll-center height",
                     result.stdout, re.M)
    bump, roll = _csv_columns(tmp_path / "bump.csv"), _csv_columns(tmp_path / "roll.csv")
    sided = ("_left", "_right")
    for name in [*bump, *roll]:
        base = name.removesuffix("_left").removesuffix("_right") if name.endswith(sided) \
            else name
        assert base in fields.REGISTRY or base == "closure_residual_mm", name
    axle = load_axle(path)
    travel = np.linspace(-80.0, 80.0, 9)
    reference = axle_motion(axle, travel, travel)
    np.testing.assert_allclose(bump["travel_mm"], travel, rtol=0, atol=0)
    for column, field_name in (("lateral_shift_mm", "lateral_shift_mm"),
                               ("axle_pitch_deg", "axle_pitch_deg"),
                               ("camber_deg_left", "camber_left_deg"),
                               ("spring_motion_ratio_right", "spring_mr_right")):
        np.testing.assert_allclose(bump[column], getattr(reference, field_name), rtol=0,
                                   atol=1e-6, err_msg=column)
    assert bump["roll_center_height_mm"][4] == pytest.approx(
        axle_roll_values(axle).roll_center_height_mm, abs=1e-9)
    assert np.max(bump["closure_residual_mm"]) < 1e-9
    np.testing.assert_allclose(roll["roll_deg"], np.linspace(-3.0, 3.0, 9), rtol=0, atol=1e-9)
    np.testing.assert_allclose(roll["travel_mm_left"], -roll["travel_mm_right"], atol=1e-12)
    assert np.all(np.sign(roll["travel_mm_left"][roll["roll_deg"] != 0])
                  == -np.sign(roll["roll_deg"][roll["roll_deg"] != 0]))   # left up: left rebound
    page = (tmp_path / "report.html").read_text()
    height = f"{axle_roll_values(axle).roll_center_height_mm:.2f}"
    assert f'<td>roll-center height</td><td class="num">{height}</td>' in page
    assert "data:image/png;base64," in page


@pytest.mark.parametrize(("args", "words"), [
    (("--steer=-10:10",), "--steer: an axle file takes --bump and --roll sweeps only"),
    (("--grid",), "--grid: an axle file takes --bump and --roll sweeps only"),
])
def test_axle_file_refuses_corner_options_in_one_line(capsys, tmp_path, args, words):
    from shipped import AXLES

    path = AXLES / "pickup_rear_4link.toml"
    result = run_cli(capsys, "sweep", path, "--out", tmp_path / "out", *args)
    assert result.code == 2 and result.stdout == ""
    assert result.stderr == f"error: {path}: {words} (no shipped axle type is steered)\n"
    assert not (tmp_path / "out").exists()


def test_an_unsolved_or_free_axle_fails_sweep_in_one_line(capsys, tmp_path):
    from shipped import AXLES

    result = run_cli(capsys, "sweep", AXLES / "heavy_truck_front_leaf.toml", "--out",
                     tmp_path / "leaf")
    assert result.code == 2 and "not solved yet" in result.stderr
    assert result.stderr.count("\n") == 1 and not (tmp_path / "leaf").exists()
    bad = tmp_path / "free.toml"
    bad.write_text((AXLES / "heavy_truck_rear_panhard.toml").read_text().replace(
        "panhard_rod_body = [-150.0, -600.0, 560.0]", "panhard_rod_body = [750.0, 600.0, 520.0]"))
    result = run_cli(capsys, "sweep", bad, "--out", tmp_path / "free")
    assert result.code == 2 and result.stdout == ""
    assert "the axle is free to move laterally" in result.stderr
    assert result.stderr.count("\n") == 1 and not (tmp_path / "free").exists()
