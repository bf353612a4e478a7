"""The one validation reader (suspkit.validation): every number checked at load
time, odd TOML values a one-line error, and ``validate`` rejecting every tire
and manoeuvre input that ``simulate`` rejects, with the same message."""

from __future__ import annotations

import tomllib
from pathlib import Path

import pytest
import tomli_w
from cli_run import run_cli
from hypothesis import given
from hypothesis import strategies as st

from suspkit.errors import SuspkitInputError
from suspkit.validation import MAX_MAGNITUDE, Reader, check_number

HARDPOINTS = Path(__file__).resolve().parents[1] / "hardpoints"
GHIKE = HARDPOINTS / "ghike_shim.toml"
ECOPRT_FRONT = HARDPOINTS / "ecoprt_front.toml"


@pytest.mark.parametrize("value, message", [
    (True, "must be a number, got True"),
    ("1.0", "must be a number, got '1.0'"),
    ([1.0], "must be a number, got [1.0]"),
    ({"a": 1}, "must be a number, got a table"),
    (10 ** 400, "a 401-digit integer"),
    (float("nan"), "must be finite, got nan"),
    (float("-inf"), "must be finite, got -inf"),
    (1e200, f"must be between {-MAX_MAGNITUDE:g} and {MAX_MAGNITUDE:g}, got 1e+200"),
])
def test_check_number_rejects(value, message):
    with pytest.raises(SuspkitInputError) as err:
        check_number(value, source="f.toml", key="a.b")
    assert str(err.value) == f"f.toml: a.b: {message}" or message in str(err.value)
    assert str(err.value).startswith("f.toml: a.b: ")
    assert "\n" not in str(err.value)


@given(st.one_of(st.integers(), st.floats(allow_nan=True, allow_infinity=True),
                 st.booleans(), st.text(max_size=5), st.none(),
                 st.lists(st.integers(), max_size=3)))
def test_check_number_returns_a_float_in_range_or_a_clean_error(value):
    try:
        number = check_number(value, key="k", low=-10.0, high=10.0)
    except SuspkitInputError as err:
        assert str(err).startswith("k: ") and "\n" not in str(err)
    else:
        assert isinstance(number, float) and -10.0 <= number <= 10.0
        assert not isinstance(value, bool)


def test_reader_keys_and_ranges():
    read = Reader("v.toml", {"x_mm": (0.0, 5.0)})
    with pytest.raises(SuspkitInputError,
                       match=r"^v.toml: t.y: unknown key \(expected one of x_mm\)$"):
        read.keys({"y": 1}, {"x_mm"}, "t")
    with pytest.raises(SuspkitInputError, match=r"^v.toml: t.x_mm: missing$"):
        read.keys({}, {"x_mm"}, "t", required=("x_mm",))
    with pytest.raises(SuspkitInputError, match=r"t.x_mm: must be between 0 and 5, got 6"):
        read.number({"x_mm": 6}, "x_mm", "t")
    assert read.number({"x_mm": 4}, "x_mm", "t") == 4.0


def _validate_text(capsys, tmp_path, name: str, text: str):
    path = tmp_path / name
    path.write_text(text)
    return path, run_cli(capsys, "validate", path)


def _assert_one_line(result, path, fragment: str):
    assert result.code == 2, result.output
    assert "Traceback" not in result.output
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith(f"error: {path}: "), lines[0]
    assert fragment in lines[0], lines[0]


CORNER_TEXT = ECOPRT_FRONT.read_text()


@pytest.mark.parametrize("old, new, fragment", [
    ('units = "mm"', 'units = ["mm"]', "units: unknown units ['mm']"),
    ("center = [0.0, 385.55, 207.01]", "center = [0.0, 385.55, 2" + "0" * 400 + "]",
     "wheel.center: must be a number between"),
    ("lca_outer = [0.0, 329.55, 132.01]", "lca_outer = [0.0, 329.55, " + "9" * 5000 + "]",
     "not valid input: Exceeds the limit (4300 digits)"),
    ("lca_outer = [0.0, 329.55, 132.01]", "lca_outer = " + "[" * 3000 + "]" * 3000,
     "nested too deep"),
    ("lca_outer = [0.0, 329.55, 132.01]", "lca_outer = [0.0, 329.55, 1e308]",
     "points.lca_outer: must be between -100000 and 100000 mm"),
    ("lca_outer = [0.0, 329.55, 132.01]", "lca_outer = [0.0, 329.55, [1.0]]",
     "points.lca_outer: must be a number, got [1.0]"),
    ("steered = true", "steered = 1", "steered: must be true or false, got 1"),
    ('name = "EcoPRT gen 2.5 front"', "name = 5", "name: must be a string, got 5"),
    ("width = 89.0", "width = true", "wheel.width: must be a number, got True"),
])
def test_odd_corner_values_are_one_line_errors(capsys, tmp_path, old, new, fragment):
    assert old in CORNER_TEXT
    path, result = _validate_text(capsys, tmp_path, "corner.toml", CORNER_TEXT.replace(old, new))
    _assert_one_line(result, path, fragment)


def _ghike() -> dict:
    return tomllib.loads(GHIKE.read_text())


def _write_vehicle(tmp_path: Path, data: dict) -> Path:
    path = tmp_path / "vehicle.toml"
    path.write_text(tomli_w.dumps(data))
    return path


@pytest.mark.parametrize("section, key, value, fragment", [
    (None, "wheelbase_mm", 10 ** 400, "wheelbase_mm: must be a number between 100 and 20000"),
    ("cornering", "speed_m_per_s", 1e200, "cornering.speed_m_per_s: must be between 0 and 150"),
    ("cornering", "lateral_acceleration_g", -5.0, "must be between -3 and 3"),
    ("mass", "roll_inertia_kgm2", [900.0], "mass.roll_inertia_kgm2: must be a number"),
    ("front", "wheel_rate_N_per_m", 1e15, "front.wheel_rate_N_per_m: must be between 1 and"),
    ("front", "brake_share", True, "front.brake_share: must be a number, got True"),
])
def test_odd_vehicle_values_are_one_line_errors(capsys, tmp_path, section, key, value, fragment):
    data = _ghike()
    table = data if section is None else data.setdefault(section, {})
    table[key] = value
    path = _write_vehicle(tmp_path, data)
    for command in (("validate",), ("design",)):
        _assert_one_line(run_cli(capsys, *command, path), path, fragment)


# Each tire / manoeuvre input of a vehicle file that simulate rejects: validate
# rejects it at load time with the same one-line message.
REJECTED_INPUTS = [
    ("front.tire.magic_formula", "PKY1", 20.0, "front.tire.magic_formula.PKY1: must be < 0"),
    ("front.tire.magic_formula", "FZ0", 0.0, "front.tire.magic_formula.FZ0: must be > 0"),
    ("rear.tire.magic_formula", "PDX1", -1.0, "rear.tire.magic_formula.PDX1: must be > 0"),
    ("rear.tire.magic_formula", "PCY1", "1.3", "rear.tire.magic_formula.PCY1: must be a number"),
    ("rear.tire.magic_formula", "PDX1", True, "rear.tire.magic_formula.PDX1: must be a number"),
    ("rear.tire.magic_formula", "PXX9", 1.0, "rear.tire.magic_formula.PXX9: unknown key"),
    ("rear.tire.magic_formula", "PEY1", float("nan"), "PEY1: must be finite"),
    ("front.tire.magic_formula", "unloaded_radius_mm", -1.0,
     "front.tire.magic_formula.unloaded_radius_mm: must be between 50 and 2000"),
    ("front.tire.magic_formula", "unloaded_radius_mm", 200.0,
     "unloaded_radius_mm: 200 mm is less than the loaded radius"),
    ("front.tire.magic_formula", "relaxation_length_mm", -5.0,
     "front.tire.magic_formula.relaxation_length_mm: must be between 0 and 5000"),
    ("front.tire.magic_formula", "relaxation_length_mm", "300",
     "relaxation_length_mm: must be a number"),
    ("front.tire", "magic_formula", 3.0, "front.tire.magic_formula: must be a table"),
    ("front.tire", "radius_mm", 5000.0, "front.tire.radius_mm: must be between 50 and 1000"),
    ("front.tire", "vertical_rate_N_per_m", 0.0, "front.tire.vertical_rate_N_per_m: must be > 0"),
    ("steering", "ratio", 0.5, "steering.ratio: must be between 1 and 100"),
    ("steering", "ratio", "20", "steering.ratio: must be a number"),
    ("mass", "wheel_spin_inertia_kgm2", -1.0, "mass.wheel_spin_inertia_kgm2: must be > 0"),
]


@pytest.mark.parametrize("section, key, value, fragment", REJECTED_INPUTS,
                         ids=[f"{s}.{k}={v!r}" for s, k, v, _ in REJECTED_INPUTS])
def test_validate_rejects_what_simulate_rejects(capsys, tmp_path, section, key, value, fragment):
    data = _ghike()
    table = data
    for part in section.split("."):
        table = table.setdefault(part, {})
    table[key] = value
    path = _write_vehicle(tmp_path, data)
    out = tmp_path / "out"
    simulated = run_cli(capsys, "simulate", path, "-m", "straight", "--duration-s=0.1",
                        "--out", out)
    validated = run_cli(capsys, "validate", path)
    _assert_one_line(simulated, path, fragment)
    _assert_one_line(validated, path, fragment)
    assert simulated.stderr == validated.stderr
    assert not out.exists() or not any(out.iterdir())


@pytest.mark.parametrize("options, fragment", [
    (["--speed-kmh=1e400"], "--speed-kmh: must be finite"),
    (["--speed-kmh=300"], "--speed-kmh: must be between 5 and 250 km/h, got 300"),
    (["--duration-s=0"], "--duration-s: must be > 0"),
    (["--duration-s=1e9"], "--duration-s: must be between 0 and 600 s"),
    (["--mu=5"], "--mu: must be between 0.05 and 2"),
])
def test_manoeuvre_inputs_go_through_the_checked_conversion(capsys, tmp_path, options, fragment):
    result = run_cli(capsys, "simulate", GHIKE, "-m", "straight", *options,
                     "--out", tmp_path / "out")
    assert result.code == 2 and "Traceback" not in result.output
    assert len(result.stderr.strip().splitlines()) == 1
    assert fragment in result.stderr


@pytest.mark.parametrize("ref, fragment", [
    ("x" * 5000, "front.corner: corner file "),
    ("a\x00b", "front.corner: corner file "),
    (5, "front.corner: must be a string, got 5"),
])
def test_odd_corner_paths_in_a_vehicle_file(capsys, tmp_path, ref, fragment):
    data = tomllib.loads((HARDPOINTS / "ecoprt.toml").read_text())
    data["front"]["corner"] = ref
    path = _write_vehicle(tmp_path, data)
    _assert_one_line(run_cli(capsys, "validate", path), path, fragment)
