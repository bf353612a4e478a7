"""Geometry plausibility (what cannot be a corner is an error, the implausible a
warning, --strict makes warnings errors) and the vehicle-to-corner cross-checks.
The rejected corners of the issue are files in tests/bad_inputs
(upright_point_across_centerline, ball_joint_inboard_of_pivots,
point_deep_below_ground, half_track_beyond_3m, horizontal_strut)."""

from __future__ import annotations

import tomllib
from pathlib import Path

import pytest
import tomli_w
from cli_run import run_cli
from test_import import DOUBLE_WISHBONE, shark_report

from suspkit.errors import SuspkitInputError
from suspkit.hardpoints import load_corner
from suspkit.importers import import_shark
from suspkit.plausibility import corner_warnings
from suspkit.sweep import design_point

HARDPOINTS = Path(__file__).resolve().parents[1] / "hardpoints"
ECOPRT = HARDPOINTS / "ecoprt.toml"
FRONT = load_corner(HARDPOINTS / "ecoprt_front.toml")


def _write_corner(tmp_path: Path, corner_text: str, name: str = "corner.toml") -> Path:
    path = tmp_path / name
    path.write_text(corner_text)
    return path


def _edited_corner_file(tmp_path: Path, old: str, new: str) -> Path:
    text = (HARDPOINTS / "ecoprt_front.toml").read_text()
    assert old in text
    return _write_corner(tmp_path, text.replace(old, new))


def test_shark_report_in_inches_over_millimetre_values_is_rejected():
    text = shark_report(FRONT, DOUBLE_WISHBONE).replace("(mm) (mm) (mm)", "(in) (in) (in)")
    with pytest.raises(SuspkitInputError, match=r"report.txt: wheel.center: half-track 9792"
                                                r"\.\d+ mm is beyond 3000 mm"):
        import_shark(text, source="report.txt")


def test_chassis_points_may_sit_at_or_across_the_centerline():
    pushrod = load_corner(HARDPOINTS / "pushrod_fsae.toml")
    assert pushrod.has_arb
    across = pushrod.with_points(arb_pivot=[*pushrod.points["arb_pivot"][:1], -40.0,
                                            pushrod.points["arb_pivot"][2]],
                                 rocker_axis=[*pushrod.points["rocker_axis"][:1], 0.0,
                                              pushrod.points["rocker_axis"][2]])
    assert across.points["arb_pivot"][1] == -40.0


def test_moving_spring_end_on_the_upright_across_the_centerline_is_rejected():
    strut = load_corner(HARDPOINTS / "macpherson_hatchback.toml")
    with pytest.raises(SuspkitInputError, match="points.spring_outer: y = -10 mm is on the "
                                                "wrong side"):
        strut.with_points(spring_outer=[0.0, -10.0, 400.0])


WARNING_CASES = [
    ("uca_outer = [-25.0, 316.43, 282.01]", "uca_outer = [-25.0, 240.0, 282.01]",
     "points.uca_outer", "kpi_deg: KPI 30.84 deg is beyond +-25 deg"),
    ("uca_outer = [-25.0, 316.43, 282.01]", "uca_outer = [-90.0, 316.43, 282.01]",
     "points.uca_outer", "caster_deg: caster 30.96 deg is beyond +-20 deg"),
    ("spring_inner = [0.0, 177.13, 474.0]\nspring_outer = [0.0, 254.97, 139.95]",
     "spring_inner = [0.0, 700.0, 474.0]\nspring_outer = [0.0, 700.0, 139.0]",
     "points.spring_outer", "spring_motion_ratio: spring motion ratio 3.097 is beyond +-3"),
]


@pytest.mark.parametrize("old, new, _key, fragment", WARNING_CASES,
                         ids=["kpi", "caster", "motion_ratio"])
@pytest.mark.parametrize("command", ["validate", "sweep"])
def test_implausible_geometry_warns_and_strict_makes_it_an_error(
        capsys, tmp_path, old, new, _key, fragment, command):
    path = _edited_corner_file(tmp_path, old, new)
    extra = (["--out", tmp_path / "out", "--format", "csv", "--bump=-10:10"]
             if command == "sweep" else [])
    warned = run_cli(capsys, command, path, *extra)
    assert warned.code == 0, warned.output
    lines = warned.stderr.strip().splitlines()         # one line per warning
    assert lines[0] == f"warning: {path}: {fragment}: implausible geometry"
    assert all(line.startswith(f"warning: {path}: ") for line in lines)
    strict = run_cli(capsys, command, path, "--strict", *extra)
    assert strict.code == 2
    assert strict.stderr.strip().splitlines() == [f"error: {path}: {fragment}: "
                                                  "implausible geometry (--strict)"]


def test_roll_center_beyond_a_metre_warns():
    point = {**design_point(FRONT), "roll_center_height_mm": -1200.0}
    (warning,) = corner_warnings(FRONT, point)
    assert warning.key == "roll_center_height_mm" and "beyond +-1000 mm" in warning.message


SHIPPED_14DOF = ("ecoprt_front", "ecoprt_rear", "macpherson_hatchback", "pushrod_fsae",
                 "pullrod_fsae", "ecoprt", "ghike_shim")


def test_shipped_files_give_no_warning(capsys):
    for path in (HARDPOINTS / f"{name}.toml" for name in SHIPPED_14DOF):
        result = run_cli(capsys, "validate", "--strict", path)
        assert result.code == 0 and result.stderr == "", (path, result.output)


def _vehicle(tmp_path: Path, edit) -> Path:
    data = tomllib.loads(ECOPRT.read_text())
    for axle in ("front", "rear"):
        data[axle]["corner"] = str(HARDPOINTS / data[axle]["corner"])
    edit(data)
    path = tmp_path / "vehicle.toml"
    path.write_text(tomli_w.dumps(data))
    return path


def _swap(data):
    data["front"]["corner"], data["rear"]["corner"] = data["rear"]["corner"], \
        data["front"]["corner"]


CROSS_CHECKS = [
    ("swapped", _swap, "front.corner: ",
     "is not steered (steered = false): the front corner must be"),
    ("front_as_rear", lambda d: d["rear"].update(corner=d["front"]["corner"]), "rear.corner: ",
     "the rear corner's wheel center (x = 0 mm"),
    ("wheelbase", lambda d: d.update(wheelbase_mm=3500.0), "wheelbase_mm: ",
     "3500 mm, but the corners' wheel centers are 1778 mm apart in x"),
    ("tire_radius", lambda d: d["front"]["tire"].update(radius_mm=5000.0),
     "front.tire.radius_mm: ", "5000 mm, but the corner"),
]


@pytest.mark.parametrize("name, edit, key, fragment", CROSS_CHECKS,
                         ids=[c[0] for c in CROSS_CHECKS])
@pytest.mark.parametrize("command", ["validate", "design"])
def test_vehicle_file_is_cross_checked_against_its_corners(capsys, tmp_path, name, edit, key,
                                                           fragment, command):
    path = _vehicle(tmp_path, edit)
    result = run_cli(capsys, command, path)
    assert result.code == 2, result.output
    (line,) = result.stderr.strip().splitlines()
    assert line.startswith(f"error: {path}: {key}") and fragment in line, line
    if name == "tire_radius":
        assert "wheel.radius = 207.01 mm" in line          # both values named
    if name == "wheelbase":
        assert "more than 70 mm" in line                    # 2 % of the larger, 3500 mm


def test_swapped_rear_steered_corners_are_caught_by_position(tmp_path):
    """Both corners steered (a four-wheel-steer car) and swapped: the x check."""
    rear = load_corner(HARDPOINTS / "ecoprt_rear.toml")
    text = (HARDPOINTS / "ecoprt_rear.toml").read_text().replace("steered = false",
                                                                 "steered = true")
    steered_rear = _write_corner(tmp_path, text, "rear_steered.toml")
    assert rear.wheel_center_mm[0] == -1778.0

    def edit(data):
        data["front"]["corner"] = str(steered_rear)
        data["rear"]["corner"] = str(HARDPOINTS / "ecoprt_front.toml")

    from suspkit.vehicle import load_vehicle

    with pytest.raises(SuspkitInputError, match="front and rear swapped"):
        load_vehicle(_vehicle(tmp_path, edit))


def test_wheelbase_within_tolerance_is_accepted(tmp_path):
    from suspkit.vehicle import load_vehicle

    vehicle = load_vehicle(_vehicle(tmp_path, lambda d: d.update(wheelbase_mm=1790.0)))
    assert vehicle.wheelbase_m == pytest.approx(1.79)


@pytest.mark.parametrize("command", [("validate",), ("design",),
                                     ("simulate", "-m", "straight", "--duration-s=0.05")])
def test_implausible_vehicle_file_override_warns_and_strict_rejects(capsys, tmp_path, command):
    data = tomllib.loads((HARDPOINTS / "ghike_shim.toml").read_text())
    data["front"]["roll_center_height_mm"] = 1500.0
    path = tmp_path / "vehicle.toml"
    path.write_text(tomli_w.dumps(data))
    extra = ["--out", tmp_path / "out"] if command[0] == "simulate" else []
    expected = (f"{path}: front.roll_center_height_mm: roll-centre height 1500 mm is beyond "
                "+-1000 mm: implausible geometry")
    warned = run_cli(capsys, *command, path, *extra)
    assert warned.code == 0, warned.output
    assert f"warning: {expected}" in warned.stderr.splitlines()
    strict = run_cli(capsys, *command, path, "--strict", *extra)
    assert strict.code == 2
    assert strict.stderr.strip().splitlines() == [f"error: {expected} (--strict)"]
