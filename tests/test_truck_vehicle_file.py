"""The seed-004 truck file (hardpoints/hydropneumatic_truck.toml, its own layout) read by
the one vehicle reader: ``suspkit design``, ``sk.design`` and ``suspkit validate`` read it
through :func:`suspkit.vehicle.load_vehicle` (the truck's reader, then the vehicle it
is), and ``suspkit simulate`` on it gives the time series it gave before (a golden series
recorded from the code before the change, compared at its tolerance)."""

import json
import shutil
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

import suspkit as sk
from suspkit.axle_file import load_axle
from suspkit.errors import SuspkitInputError
from suspkit.hardpoints import read_toml
from suspkit.struts.modes import circuit_mode_rates
from suspkit.struts.truck import TruckParams, truck_from_dict
from tests.cli_run import run_cli
from tests.golden_series import csv_columns, series_differences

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
    code before the one reader (a golden series recorded from it, tests/golden_series.py),
    and sk.Simulation of the vehicle the reader gives equals that of its TruckParams, bit
    for bit (one process)."""
    res = run_cli(capsys, "simulate", TRUCK, "-m", "steady-turn", "--duration-s", "2",
                  "--out", tmp_path)
    assert res.code == 0, res.output
    series = csv_columns(tmp_path / "timeseries.csv")
    assert not series_differences("hydropneumatic_truck-steady-turn-2s", series)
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


# ---- the truck with an axle file ([geometry] rear_axle) --------------------------------
def _truck_file(tmp_path, old="rear_half_track_m = 0.90",
                new='rear_axle = "axles/heavy_truck_rear_panhard.toml"') -> Path:
    shutil.copytree("hardpoints/axles", tmp_path / "axles", dirs_exist_ok=True)
    text = Path(TRUCK).read_text()
    assert old in text
    path = tmp_path / "truck.toml"
    path.write_text(text.replace(old, new))
    return path


@pytest.fixture(scope="module")
def axle_truck(tmp_path_factory):
    return sk.load_vehicle(_truck_file(tmp_path_factory.mktemp("axle_truck")))


def test_a_truck_axle_file_sets_the_rear_roll_center_roll_steer_and_track(axle_truck):
    """``[geometry] rear_axle``: the rear's half track 0.95 m, roll center 546.670 mm and
    roll steer -0.04444 deg/deg are axle_roll_values'; the front keeps the file's roll axis
    (h - h_1 = 600 mm); h_1 is the sprung CG over the line through the two (568.0 mm high
    under the CG: h_1 = 732.0 mm), which is also the design chain's roll axis there. In
    the packed row: the CG 700 / 753.33 mm over the front / rear roll center, the rear's
    SAE roll steer +0.04444."""
    from suspkit.hydropneumatic import model as mdl
    from suspkit.linkage.dependent import axle_roll_values

    truck = axle_truck.model_params
    values = axle_roll_values(load_axle("hardpoints/axles/heavy_truck_rear_panhard.toml"))
    assert truck.rear_half_track_m == pytest.approx(0.95, abs=1e-12)
    assert truck.rear_roll_center_height_m == values.roll_center_height_mm * 1e-3
    assert truck.rear_roll_steer_deg_per_deg == values.roll_steer_deg_per_deg
    assert truck.roll_center_height_m("front") == pytest.approx(0.6, abs=1e-12)
    axis = (0.6 * 1.932 + values.roll_center_height_mm * 1e-3 * 2.898) / 4.83
    assert truck.cg_above_roll_axis_m == pytest.approx(1.30 - axis, abs=1e-12)
    assert axis == pytest.approx(0.5680, abs=1e-4)
    chain = sk.design(axle_truck)
    assert chain.vehicle.roll["roll_axis_height_at_sprung_cg_mm"].value == pytest.approx(
        axis * 1e3, abs=1e-9)
    p = mdl.pack(truck)
    assert p[mdl.ARMF] == pytest.approx(0.7, abs=1e-12)
    assert p[mdl.ARMR] == pytest.approx(1.30 - values.roll_center_height_mm * 1e-3, abs=1e-12)
    assert p[mdl.RSR] == -values.roll_steer_deg_per_deg and p[mdl.RSF] == 0.0
    plain = mdl.pack(sk.load_vehicle(TRUCK).model_params)
    assert plain[mdl.ARMF] == plain[mdl.ARMR] == plain[mdl.H1] == 0.7
    assert plain[mdl.RSF] == plain[mdl.RSR] == 0.0


def test_the_rear_roll_steer_enters_the_rear_slip_angles(axle_truck):
    """Straight running at 12 m/s with the body rolled 0.02 rad (ISO, right side down) over
    level axles: the rear tires' slip angle is the roll steer x 0.02 rad (SAE, + right:
    0.04444 x 0.02 rad = 0.0509 deg), 0 without the axle file's roll steer."""
    from suspkit.hydropneumatic import maneuvers as hm
    from suspkit.hydropneumatic import model as mdl
    from suspkit.hydropneumatic.simulate import HydroOptions, _args, _signals, initial_state

    truck = axle_truck.model_params
    slips = {}
    for key, t in (("with", truck), ("without", replace(truck, rear_roll_steer_deg_per_deg=0.0))):
        man = hm.BUILDERS["steady-turn"](t)
        circuit, p, args = _args(t, man, HydroOptions())
        x = initial_state(t, 12.0)
        x[mdl.TH] = 0.02
        names = mdl.signal_names(circuit.n_circuits)
        sig = _signals(np.array([0.0]), x[None, :], len(names), *args)[0]
        slips[key] = [sig[names.index(f"slip_angle_{c}_deg")] for c in ("rl", "rr")]
    expected = np.degrees(-truck.rear_roll_steer_deg_per_deg * 0.02)
    assert expected == pytest.approx(0.0509, abs=1e-4)
    assert np.allclose(slips["with"], expected, rtol=0, atol=1e-12)
    assert np.allclose(slips["without"], 0.0, rtol=0, atol=1e-12)


def test_the_truck_s_steady_turn_with_the_axle_file(axle_truck, vehicle):
    """The seed-004 steady turn (4 deg right at 12 m/s, 6 s): without the axle file
    -0.4953 deg steady roll, -9.831 deg/s yaw rate; with it -0.5068 deg (the rear roll
    center 53 mm lower) and -9.873 deg/s; the rear roll steer alone (the axle file with its
    roll steer zeroed) gives the lower yaw rate: roll steer that turns the rear axle
    against the front steer oversteers."""
    model = sk.models.get("hydropneumatic-14dof")
    spec = model.spec("steady-turn", {})
    truck = axle_truck.model_params
    runs = {key: sk.Simulation(source, spec, model=model).run().summary()
            for key, source in (("without", vehicle), ("with", axle_truck),
                                ("no_steer", replace(truck, rear_roll_steer_deg_per_deg=0.0)))}
    assert runs["without"]["steady_roll_deg"] == pytest.approx(-0.4953, abs=5e-4)
    assert runs["with"]["steady_roll_deg"] == pytest.approx(-0.5068, abs=5e-4)
    assert runs["without"]["steady_yaw_rate_deg_s"] == pytest.approx(-9.831, abs=5e-3)
    assert runs["with"]["steady_yaw_rate_deg_s"] == pytest.approx(-9.873, abs=5e-3)
    assert abs(runs["no_steer"]["steady_yaw_rate_deg_s"]) < abs(
        runs["with"]["steady_yaw_rate_deg_s"])


REAR_AXLE_LINE = 'rear_axle = "axles/heavy_truck_rear_panhard.toml"'
TRUCK_BAD = [
    ([("rear_half_track_m = 0.90", "rear_half_track_m = 0.90\n" + REAR_AXLE_LINE)],
     "geometry.rear_half_track_m: given beside rear_axle"),
    ([("rear_half_track_m = 0.90", 'rear_axle = "axles/missing.toml"')],
     "geometry.rear_axle: axle file"),
    ([("rear_half_track_m = 0.90", REAR_AXLE_LINE),
      ("rolling_radius_m = 0.5", "rolling_radius_m = 0.3")],
     "tires.rolling_radius_m: 0.3 m, but the axle file"),
    ([("front_half_track_m = 1.00\nrear_half_track_m = 0.90", REAR_AXLE_LINE.replace(
        "rear_axle", "front_axle") + "\n" + REAR_AXLE_LINE)],
     "geometry.cg_above_roll_axis_m: both axles name axle files"),
]


@pytest.mark.parametrize("edits,where", TRUCK_BAD)
@pytest.mark.parametrize("command", ["design", "validate"])
def test_bad_truck_axle_references_are_one_line(capsys, tmp_path, command, edits, where):
    """A truck's axle file beside the half track it gives, missing, on a wheel of another
    radius, or on both axles beside h_1: one line naming the key, exit 2."""
    path = _truck_file(tmp_path, *edits[0])
    for old, new in edits[1:]:
        path.write_text(path.read_text().replace(old, new, 1))
    res = run_cli(capsys, command, path)
    assert res.code == 2 and res.stdout == "", res.output
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and where in lines[0], res.stderr
