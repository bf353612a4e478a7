"""The seed-004 truck file (hardpoints/hydropneumatic_truck.toml, its own layout) read by
the one vehicle reader: ``suspkit design``, ``sk.design`` and ``suspkit validate`` read it
through :func:`suspkit.vehicle.load_vehicle` (the truck's reader, then the vehicle it
is), and ``suspkit simulate`` on it gives the time series it gave before (sha256 recorded
from the code before the change)."""

import hashlib
import json
from pathlib import Path

import numpy as np
import pytest

import suspkit as sk
from suspkit.errors import SuspkitInputError
from suspkit.hardpoints import read_toml
from suspkit.struts.modes import circuit_mode_rates
from suspkit.struts.truck import TruckParams, truck_from_dict
from tests.cli_run import run_cli

TRUCK = "hardpoints/hydropneumatic_truck.toml"


@pytest.fixture(scope="module")
def vehicle():
    return sk.load_vehicle(TRUCK)


def test_the_vehicle_reader_reads_the_truck_file(vehicle):
    """The vehicle holds the truck's parameters as its reader gives them, and the truck's
    geometry in vehicle terms: wheelbase l_f + l_r = 4.830 m, sprung 8000 kg at h = 1.30 m,
    axle halves 300 / 500 kg, tracks 2 l_t = 2000 / 1800 mm, roll centers h - h_1 = 600 mm,
    struts 2 l_s = 1600 mm apart, motion ratio 1, the circuit C1."""
    truck = vehicle.model_params
    assert isinstance(truck, TruckParams)
    assert truck == truck_from_dict(read_toml(Path(TRUCK)), source=TRUCK)
    assert vehicle.model == "hydropneumatic-14dof"
    assert vehicle.wheelbase_m == pytest.approx(4.830, abs=1e-12)
    assert vehicle.mass.sprung_kg == 8000.0
    assert vehicle.mass.sprung_cg_height_m == pytest.approx(1.30, abs=1e-12)
    assert (vehicle.mass.unsprung_front_kg, vehicle.mass.unsprung_rear_kg) == (300.0, 500.0)
    for axle, track in (("front", 2000.0), ("rear", 1800.0)):
        a = vehicle.axle(axle)
        assert a.overrides["track_mm"] == pytest.approx(track, abs=1e-9)
        assert a.overrides["roll_center_height_mm"] == pytest.approx(600.0, abs=1e-9)
        assert a.strut_spacing_m == pytest.approx(1.6, abs=1e-12)
    assert vehicle.suspension.settings.configuration == "C1"


def test_design_of_the_truck_has_the_truck_s_circuit_mode_rates(vehicle):
    """sk.design on the truck: the chain's strut modes (struts 1.6 m apart on solid axles,
    motion ratio 1) are the truck's own circuit mode rates (what ``validate`` prints:
    bounce 7.106e5 N/m, roll 2.054e6 N m/rad, pitch 1.855e7 N m/rad) to 1e-12."""
    truck = vehicle.model_params
    rates = circuit_mode_rates(truck.build_circuit(), truck.layout(), *truck.bars_Nm_per_rad())
    modes = sk.design(vehicle).vehicle.modes
    for key, value in (("mode_bounce_stiffness_N_per_m", rates.bounce_N_per_m),
                       ("mode_roll_stiffness_Nm_per_rad", rates.roll_Nm_per_rad),
                       ("mode_pitch_stiffness_Nm_per_rad", rates.pitch_Nm_per_rad),
                       ("mode_warp_stiffness_N_per_m", rates.warp_N_per_m)):
        assert modes[key].value == pytest.approx(value, rel=1e-12)
    assert rates.roll_Nm_per_rad == pytest.approx(2.054e6, rel=1e-3)


def test_design_and_validate_commands_read_the_truck(capsys):
    """Before: ``suspkit design`` refused the file with one line (exit 2)."""
    res = run_cli(capsys, "design", TRUCK, "--json")
    assert res.code == 0, res.output
    out = json.loads(res.stdout)
    assert "mode_roll_stiffness_Nm_per_rad" in json.dumps(out)
    res = run_cli(capsys, "validate", TRUCK)
    assert res.code == 0 and "roll / pitch [N m/rad]" in res.stdout


def test_simulate_on_the_truck_is_today_s(capsys, tmp_path, vehicle):
    """``suspkit simulate`` of the 2 s steady turn writes the same timeseries.csv as the
    code before the one reader (sha256 recorded from it), and sk.Simulation of the vehicle
    the reader gives equals that of its TruckParams, bit for bit."""
    res = run_cli(capsys, "simulate", TRUCK, "-m", "steady-turn", "--duration-s", "2",
                  "--out", tmp_path)
    assert res.code == 0, res.output
    digest = hashlib.sha256((tmp_path / "timeseries.csv").read_bytes()).hexdigest()
    assert digest == "0bb2223ba4318954ecbf6e9f6e892ee5d3002b92a1f97f49064c9cb2331f6e53"
    model = sk.models.get("hydropneumatic-14dof")
    spec = model.spec("steady-turn", {"duration_s": 1.0})
    runs = [sk.Simulation(source, spec, model=model).run()
            for source in (vehicle, vehicle.model_params)]
    for name in runs[0].table.columns:
        assert np.array_equal(runs[0][name], runs[1][name]), name


def test_a_vehicle_layout_file_for_the_truck_model_is_one_line(capsys, tmp_path):
    """A vehicle-layout file run with the truck model: one line naming the file."""
    res = run_cli(capsys, "simulate", "hardpoints/ghike_shim_hydro.toml", "--model",
                  "hydropneumatic-14dof", "-m", "steady-turn", "--out", tmp_path)
    assert res.code == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and "ghike_shim_hydro.toml: model:" in lines[0], res.stderr


def test_strut_spacing_needs_struts(tmp_path):
    text = open("hardpoints/heavy_truck.toml").read().replace(
        "[front]\n", "[front]\nstrut_spacing_mm = 1600.0\n", 1)
    path = tmp_path / "t.toml"
    path.write_text(text)
    with pytest.raises(SuspkitInputError, match="front.strut_spacing_mm: .*hydropneumatic"):
        sk.load_vehicle(path)
