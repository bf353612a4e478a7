"""Hostile inputs of the hydro-pneumatic models: a circuit checked physically when the
file is read (one range table, the error names the file and the file key), and the
seed-004 manoeuvres held to the 14-DOF manoeuvres' speed, steer and duration ranges."""

import re

import numpy as np
import pytest

from suspkit.errors import SuspkitInputError
from suspkit.struts.circuit import CIRCUIT_RANGES, MIN_GAS_STROKE_M, build_circuit
from suspkit.struts.truck import load_truck
from suspkit.vehicle import load_vehicle
from tests.cli_run import run_cli

TRUCK = "hardpoints/hydropneumatic_truck.toml"
CAR = "hardpoints/ghike_shim_hydro.toml"


def _edited(tmp_path, source, key, value, name="edited.toml"):
    """``source`` with ``key = value`` in its ``[circuit]`` table (replaced or added)."""
    text = open(source).read()
    line = f"{key} = {value}"
    pattern = re.compile(rf"^{key} = .*$", re.M)
    text = pattern.sub(line, text, count=1) if pattern.search(text) else \
        text.replace("[circuit]\n", f"[circuit]\n{line}\n", 1)
    path = tmp_path / name
    path.write_text(text)
    return path


@pytest.mark.parametrize("key,value", [
    ("gas_volume_m3", "1e-12"), ("gas_volume_m3", "-1e-4"),
    ("ambient_pressure_Pa", "-1e7"), ("oil_density_kg_m3", "-860.0"),
    ("discharge_coefficient", "0.0"), ("line_laminar_Pa_s_per_m3", "-1e8"),
    ("line_turbulent_Pa_s2_per_m6", "-1e10"), ("polytropic_index", "0.5"),
])
@pytest.mark.parametrize("source", [TRUCK, CAR])
def test_unphysical_circuit_is_one_line_naming_file_and_key(capsys, tmp_path, source, key,
                                                           value):
    path = _edited(tmp_path, source, key, value)
    res = run_cli(capsys, "validate", path)
    assert res.code == 2, res.output
    assert res.stderr.strip().splitlines() == [res.stderr.strip()]
    assert res.stderr.startswith(f"error: {path}: circuit.{key}: "), res.stderr


@pytest.mark.parametrize("source", [TRUCK, CAR])
def test_gas_used_up_within_the_stroke_is_refused_at_load(tmp_path, source):
    # 1e-4 m^3 is inside the range, but the fixture's X circuit (piston + annulus
    # 0.0107 m^2) takes it up within 9.4 mm of strut stroke
    path = _edited(tmp_path, source, "gas_volume_m3", "1e-4" if source == TRUCK else "2e-5")
    load = load_truck if source == TRUCK else load_vehicle
    with pytest.raises(SuspkitInputError) as err:
        load(path)
    assert str(err.value).startswith(f"{path}: circuit.gas_volume_m3: ")
    assert f"needs at least {MIN_GAS_STROKE_M * 1e3:g} mm" in str(err.value)


def test_error_names_the_file_not_the_vehicle_name(tmp_path):
    # the gas-stroke check runs where the circuit is built from the truck's loads; it
    # named the vehicle's `name` ("hydro-pneumatic truck (seed 004 ...)") as the file
    path = _edited(tmp_path, TRUCK, "gas_volume_m3", "1e-4")
    with pytest.raises(SuspkitInputError, match=re.escape(f"{path}: circuit.")):
        load_truck(path)


def test_a_vehicle_file_circuit_error_names_the_file_key_not_a_calculator_argument(capsys,
                                                                                  tmp_path):
    # a negative ambient pressure made the strut rates negative and design failed
    # with "error: rate_a: must be > 0"
    path = _edited(tmp_path, CAR, "ambient_pressure_Pa", "-1e7")
    res = run_cli(capsys, "design", path)
    assert res.code == 2
    assert res.stderr.startswith(f"error: {path}: circuit.ambient_pressure_Pa: ")
    assert "rate_a" not in res.stderr


def test_every_range_is_checked_for_a_circuit_built_in_python():
    from suspkit.struts.circuit import Strut

    strut = Strut.from_diameters(0.1, 0.08, 12000.0)
    loads = np.full(4, 3.0e4)
    good = build_circuit("U1", (strut,) * 4, loads, source="api")
    assert good.pressure_Pa[0] > 0.0
    for key, (low, _) in CIRCUIT_RANGES.items():
        bad = {key: low - max(1.0, abs(low))}
        with pytest.raises(SuspkitInputError, match=rf"api: circuit\.{key}: must be between"):
            build_circuit("U1", (strut,) * 4, loads, source="api", **bad)


@pytest.mark.parametrize("args,option", [
    (["-m", "ride", "--speed-kmh", "0"], "--speed-kmh"),
    (["-m", "ride", "--speed-kmh", "nan"], "--speed-kmh"),
    (["-m", "steady-turn", "--speed-kmh", "nan"], "--speed-kmh"),
    (["-m", "steady-turn", "--speed-kmh", "1e6"], "--speed-kmh"),
    (["-m", "braking-in-turn", "--speed-kmh", "1e6"], "--speed-kmh"),
    (["-m", "ride", "--duration-s", "1e6"], "--duration-s"),
    (["-m", "steady-turn", "--duration-s", "1e5"], "--duration-s"),
    (["-m", "split-mu", "--duration-s", "1e5"], "--duration-s"),
    (["-m", "steady-turn", "--steer-deg", "1000"], "--steer-deg"),
    (["-m", "braking-in-turn", "--steer-deg", "-1000"],    # the library's manoeuvre
     "--steer-deg / --hand-wheel-deg"),
    (["-m", "steady-turn", "--circuit", ""], "--circuit"),
    (["-m", "steady-turn", "--circuit", "C9"], "--circuit"),
])
def test_truck_manoeuvre_out_of_range_is_one_line_exit_2(capsys, tmp_path, args, option):
    res = run_cli(capsys, "simulate", TRUCK, *args, "--out", tmp_path / "o")
    assert res.code == 2, res.output
    assert res.stderr.startswith(f"error: {option}: ")
    assert len(res.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "o").exists()


def test_truck_api_speed_in_m_s_is_range_checked():
    from suspkit.hydropneumatic import maneuvers as hm

    truck = load_truck(TRUCK)
    with pytest.raises(SuspkitInputError, match="speed_m_s: must be between"):
        hm.steady_turn(truck, speed_m_s=0.0)
    for name in ("braking_in_turn", "split_mu"):      # the library's, in km/h
        with pytest.raises(SuspkitInputError, match="speed_kmh: must be between"):
            hm.braking(name, truck, speed_kmh=0.0)


@pytest.mark.parametrize("key", ["orifice_area_m2", "check_area_m2"])
def test_a_vanishing_valve_area_is_refused_not_a_division_by_zero(tmp_path, key):
    # found by the slow fuzz: 1e-300 m^2 made rho / (2 (C_d A)^2) divide by zero
    text = open(TRUCK).read().replace("[circuit.rear_strut]\n",
                                      f"[circuit.rear_strut]\n{key} = 1e-300\n")
    path = tmp_path / "truck.toml"
    path.write_text(text)
    with pytest.raises(SuspkitInputError,
                       match=rf"{re.escape(str(path))}: circuit\.rear_strut\.{key}: must be 0"):
        load_truck(path)
