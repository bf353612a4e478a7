"""Issue 11 item 11: the smaller reliability defects, one test each."""

from __future__ import annotations

import tomllib
from pathlib import Path

import numpy as np
from cli_run import run_cli

ROOT = Path(__file__).resolve().parents[1]
HP = ROOT / "hardpoints"
VEHICLE = HP / "ghike_shim.toml"


def _line(result) -> str:
    assert result.code == 2, result.output
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    return lines[0]


def test_simulate_leaves_no_folder_after_a_bad_option(capsys, tmp_path):
    out = tmp_path / "sim"
    for bad in (["--vary=sprung_mass_kg=1:2:x"], ["--mu", "9"], ["--duration-s", "-1"]):
        assert run_cli(capsys, "simulate", VEHICLE, "-m", "step-steer", *bad,
                       "--out", out).code == 2
        assert not out.exists()


def test_vary_and_tire_errors_name_the_file_not_the_vehicle_name(capsys, tmp_path):
    line = _line(run_cli(capsys, "simulate", VEHICLE, "-m", "step-steer",
                         "--vary=sprung_mass_kg=-5:5:2", "--out", tmp_path / "s"))
    assert line.startswith(f"error: {VEHICLE}: --vary: sprung_mass_kg:")
    from suspkit.dynamics.params import pack
    from suspkit.dynamics.vehicle_params import params_from_vehicle
    from suspkit.errors import SuspkitInputError
    from suspkit.vehicle import load_vehicle

    params = params_from_vehicle(load_vehicle(VEHICLE))
    broken = params.with_values(front={"magic_formula": {**params.front.magic_formula,
                                                         "FZ0": float("nan")}})
    try:
        pack(broken)
    except SuspkitInputError as err:
        assert str(err).startswith(f"{VEHICLE}: "), str(err)
    else:
        raise AssertionError("a NaN coefficient passed")


def test_option_errors_name_the_option(capsys, tmp_path):
    for option, value in (("--speed-kmh", "1"), ("--duration-s", "700"), ("--mu", "9")):
        line = _line(run_cli(capsys, "simulate", VEHICLE, "-m", "step-steer", option, value,
                             "--out", tmp_path / "s"))
        assert line.startswith(f"error: {option}: "), line


def test_vary_with_n_zero_blames_n(capsys):
    line = _line(run_cli(capsys, "simulate", VEHICLE, "-m", "step-steer",
                         "--vary=sprung_mass_kg=1000:2000:0"))
    assert line == "error: --vary: 'sprung_mass_kg=1000:2000:0': N must be at least 1, got 0"


def test_brackets_survive_rich_markup(capsys, tmp_path):
    text = (HP / "ecoprt.toml").read_text()
    start = text.index("[cornering]")
    end = text.index("[targets]")
    plain = tmp_path / "no_cornering.toml"
    plain.write_text((text[:start] + text[end:]).replace('corner = "', f'corner = "{HP}/'))
    result = run_cli(capsys, "design", plain)
    assert result.code == 0, result.output
    assert "no [cornering] in the file" in " ".join(result.stdout.split())
    helped = run_cli(capsys, "design", "--help")
    assert "file's [targets]" in helped.stdout


def test_import_name_with_a_control_character_round_trips(capsys, tmp_path):
    csv = tmp_path / "c.csv"
    from suspkit.hardpoints import load_corner

    corner = load_corner(HP / "ecoprt_front.toml")
    rows = {**corner.points, "wheel_center": corner.wheel_center_mm}
    csv.write_text("".join(f"{k},{float(v[0])!r},{float(v[1])!r},{float(v[2])!r}\n"
                           for k, v in rows.items()))
    assert run_cli(capsys, "import", csv, "--name", "a\x7fb").code == 0
    target = tmp_path / "c.toml"
    assert tomllib.loads(target.read_text())["name"] == "a\x7fb"
    assert run_cli(capsys, "validate", target).code == 0


def test_shark_spindle_outboard_of_the_wheel_center(capsys, tmp_path):
    lines = [
        "LOTUS SUSPENSION ANALYSIS v4.0", "FRONT SUSPENSION FILENAME: corner.shk",
        "TYPE 1 Double Wishbone, damper to lower wishbone", "X Y Z",
        "-100.0 160.55 -50.66 POINT ( 1 ) = Lower wishbone front pivot",
        "100.0 160.55 -50.66 POINT ( 2 ) = Lower wishbone rear pivot",
        "0.0 329.55 -75.0 POINT ( 3 ) = Lower wishbone outer ball joint",
        "-100.0 190.55 82.99 POINT ( 4 ) = Upper wishbone front pivot",
        "100.0 190.55 82.99 POINT ( 5 ) = Upper wishbone rear pivot",
        "25.0 316.43 75.0 POINT ( 6 ) = Upper wishbone outer ball joint",
        "0.0 254.97 -67.06 POINT ( 7 ) = Damper wishbone end",
        "0.0 177.13 266.99 POINT ( 8 ) = Damper body end",
        "142.8 315.92 101.81 POINT ( 9 ) = Outer track rod ball joint",
        "125.0 196.85 108.39 POINT ( 10 ) = Inner track rod ball joint",
        "0.0 415.55 0.0 POINT ( 13 ) = Wheel spindle point",
        "0.0 385.55 0.0 POINT ( 14 ) = Wheel centre point",
        "TYRE ROLLING RADIUS (mm): 207.01"]
    report = tmp_path / "r.txt"
    report.write_text("\n".join(lines) + "\n")
    line = _line(run_cli(capsys, "import", report, "--out", "-"))
    assert line == (f"error: {report}: Wheel spindle point: must lie inboard of the wheel "
                    "center on the spin axis (it is +30.0 mm outboard of it, 30.0 mm away)")


def test_design_says_the_inside_wheel_lifted_and_refuses_minus_5_g(capsys, tmp_path):
    text = (HP / "ecoprt.toml").read_text().replace('corner = "', f'corner = "{HP}/')
    start = text.index("[cornering]")
    end = text.index("[targets]")
    for g, code in ((2.5, 0), (-5.0, 2)):
        path = tmp_path / f"g{g}.toml"
        path.write_text(text[:start] + f"[cornering]\nlateral_acceleration_g = {g}\n\n"
                        + text[end:])
        result = run_cli(capsys, "design", path)
        assert result.code == code, result.output
    flat = " ".join(result.stderr.split())
    assert "cornering.lateral_acceleration_g" in flat
    result = run_cli(capsys, "design", tmp_path / "g2.5.toml")
    flat = " ".join(result.stdout.split())
    assert "note: front: the inside wheel lifts off below 2.5 g (near 0.58 g" in flat
    assert "note: rear: the inside wheel lifts off" in flat


def test_a_utf8_byte_order_mark_is_accepted(capsys, tmp_path):
    path = tmp_path / "bom.toml"
    path.write_bytes(b"\xef\xbb\xbf" + (HP / "ecoprt_front.toml").read_bytes())
    assert run_cli(capsys, "validate", path).code == 0


def test_arb_motion_ratio_has_one_sign_on_both_sides(capsys, tmp_path):
    """In parallel bump both drop links move the same way: the viewer, the roll and
    grid sweeps and design_point give the same MR, sign included, on both sides."""
    from suspkit.hardpoints import load_corner
    from suspkit.sweep import design_point, roll_sweep
    from suspkit.web.model import axles_from_file

    corner = load_corner(HP / "pushrod_fsae.toml")
    _, axles = axles_from_file(HP / "pushrod_fsae.toml")
    state = axles[0].solve(10.0)
    left, right = (state.readouts[f"arb_motion_ratio_{s}"] for s in ("left", "right"))
    assert left > 0.0 and abs(left - right) < 1e-12
    roll = roll_sweep(corner, np.array([-1.0, 0.0, 1.0]))
    mr_left, mr_right = roll["arb_motion_ratio_left"], roll["arb_motion_ratio_right"]
    assert abs(mr_left[1] - mr_right[1]) < 1e-12
    # a roll moves the links opposite ways: mirrored states give equal values
    assert abs(mr_left[0] - mr_right[2]) < 1e-12 and abs(mr_left[2] - mr_right[0]) < 1e-12
    design = design_point(corner)["arb_motion_ratio"]
    assert np.sign(design) == np.sign(left)
    assert abs(roll["arb_motion_ratio_left"][1] - design) < 1e-9
