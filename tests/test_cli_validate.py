"""``suspkit validate``: every shipped file validates; the summary shows the
corner, its solved design point, and a vehicle's axles."""

from __future__ import annotations

from pathlib import Path

import pytest
from cli_run import run_cli

from suspkit.hardpoints import load_corner
from suspkit.sweep import design_point

ROOT = Path(__file__).resolve().parent.parent
SHIPPED = sorted((ROOT / "hardpoints").glob("*.toml"))


@pytest.mark.parametrize("path", SHIPPED, ids=[p.stem for p in SHIPPED])
def test_every_shipped_file_validates(path, capsys):
    result = run_cli(capsys, "validate", path)
    assert result.code == 0, result.output
    assert result.stdout.rstrip().endswith(f"ok: {path}")


def test_corner_summary_shows_type_points_wheel_and_design_point(capsys):
    path = ROOT / "hardpoints" / "ecoprt_front.toml"
    result = run_cli(capsys, "validate", path)
    out = result.stdout
    for text in ("double_wishbone", "wheel center [mm]", "[0.00, 385.55, 207.01]",
                 "tie_rod_outer", "-142.80", "design point (solved kinematics)"):
        assert text in out, text
    design = design_point(load_corner(path))
    rc_line = next(line for line in out.splitlines() if "roll-center height" in line)
    assert f"{design.roll_center_height_mm:.2f}" in rc_line
    gain_line = next(line for line in out.splitlines() if "camber gain" in line)
    assert f"{design.camber_gain_deg_per_mm:.4f}" in gain_line and "deg/mm" in gain_line


def test_vehicle_summary_shows_wheelbase_and_both_axles(capsys):
    result = run_cli(capsys, "validate", ROOT / "hardpoints" / "ecoprt.toml")
    assert result.code == 0, result.output
    out = result.stdout
    assert "wheelbase [mm]" in out and "1778.0" in out
    track = next(line for line in out.splitlines() if line.lstrip("│ ").startswith("track"))
    assert track.count("771.") == 2
    assert "ecoprt_front.toml" in out and "ecoprt_rear.toml" in out


def test_a_vehicle_without_inertias_validates_with_a_note(capsys, tmp_path):
    text = (ROOT / "hardpoints" / "ecoprt.toml").read_text()
    lines = [line for line in text.splitlines() if "_inertia_kgm2" not in line]
    path = tmp_path / "design_only.toml"
    path.write_text("\n".join(lines).replace('corner = "', f'corner = "{ROOT / "hardpoints"}/'))
    result = run_cli(capsys, "validate", path)
    assert result.code == 0, result.output
    flat = " ".join(result.stdout.split())
    assert "no mass.roll_inertia_kgm2, mass.pitch_inertia_kgm2, mass.yaw_inertia_kgm2" in flat
    assert "`suspkit simulate` needs them" in flat
    assert "simulate` needs" not in run_cli(capsys, "validate",
                                           ROOT / "hardpoints" / "ecoprt.toml").stdout


def test_axle_files_validate_with_their_solved_roll_values(capsys):
    """An axle file: type, links and the main path's design values; a type not
    solved yet (the leaf spring) and a free axle are one line, exit 2."""
    from shipped import axle_files

    from suspkit.axle_file import load_axle
    from suspkit.linkage.dependent import axle_roll_values

    for path in axle_files():
        result = run_cli(capsys, "validate", path)
        if load_axle(path).type == "leaf_spring":
            assert result.code == 2 and result.stdout == ""
            assert result.stderr.count("\n") == 1 and "not solved yet" in result.stderr
            continue
        assert result.code == 0, result.output
        values = axle_roll_values(load_axle(path))
        rc_line = next(line for line in result.stdout.splitlines()
                       if "roll-center height" in line)
        assert f"{values.roll_center_height_mm:.2f}" in rc_line
        steer_line = next(line for line in result.stdout.splitlines() if "roll steer" in line)
        assert f"{values.roll_steer_deg_per_deg:.4f}" in steer_line
        assert load_axle(path).type in result.stdout


def test_a_free_axle_fails_validate_in_one_line(capsys, tmp_path):
    text = (ROOT / "hardpoints" / "axles" / "heavy_truck_rear_panhard.toml").read_text()
    bad = tmp_path / "free.toml"
    bad.write_text(text.replace("panhard_rod_body = [-150.0, -600.0, 560.0]",
                                "panhard_rod_body = [750.0, 600.0, 520.0]"))
    result = run_cli(capsys, "validate", bad)
    assert result.code == 2 and result.stdout == ""
    assert result.stderr == (f"error: {bad}: type: the axle is free to move laterally with "
                             "both wheel heights held (the links do not locate it)\n")
