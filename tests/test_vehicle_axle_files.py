"""A vehicle file naming an axle file (``[rear] axle = "axles/..."``, docs/axles.md) on the
seed-003 truck: hardpoints/heavy_truck_axles.toml is hardpoints/heavy_truck.toml with its
rear axle from hardpoints/axles/heavy_truck_rear_panhard.toml. The kinematic values come
from :func:`suspkit.linkage.dependent.axle_roll_values`; without an axle file every value
is today's (the heavy model's packed rows and time series byte for byte)."""

import math
import shutil
from pathlib import Path

import numpy as np
import pytest

from suspkit.axle_file import load_axle
from suspkit.design import load_transfer as lt
from suspkit.design import rates
from suspkit.dynamics.maneuvers import Steering, sine_slalom, step_steer
from suspkit.heavy import params as hp
from suspkit.heavy.params import heavy_params_from_vehicle
from suspkit.heavy.simulate import HeavyOptions, simulate_heavy
from suspkit.linkage.dependent import axle_roll_values
from suspkit.vehicle import load_vehicle
from suspkit.vehicle_design import design
from tests.cli_run import run_cli
from tests.golden_series import series_differences

TRUCK = Path("hardpoints/heavy_truck.toml")
WITH_AXLE = Path("hardpoints/heavy_truck_axles.toml")
REAR_AXLE = Path("hardpoints/axles/heavy_truck_rear_panhard.toml")
G = 9.81


@pytest.fixture(scope="module")
def vehicles():
    return {"without": load_vehicle(TRUCK), "with": load_vehicle(WITH_AXLE)}


@pytest.fixture(scope="module")
def trucks(vehicles):
    return {k: heavy_params_from_vehicle(v) for k, v in vehicles.items()}


def _columns(result) -> dict[str, np.ndarray]:
    return {c: result[c] for c in result.table.columns}


def test_without_an_axle_file_the_heavy_model_is_today_s(trucks):
    """(a) The shipped truck without an axle file: roll centers at the ground and no roll
    steer in the packed rows, and the M1 / M2 slalom time series are the ones of the code
    before axle files (golden series recorded from it, tests/golden_series.py)."""
    truck = trucks["without"]
    for form in ("M1", "M2"):
        p = hp.pack(truck, form)
        assert p[hp.FRONT + hp.ROLL_STEER] == 0.0 and p[hp.REAR + hp.ROLL_STEER] == 0.0
        assert p[hp.CP_ROLL_H] == p[hp.CP_H]
        assert p[hp.ROLL_H] == (truck.sprung_cg_height_m if form == "M1" else truck.cg_height_m)
    for form in ("M1", "M2"):
        result = simulate_heavy(truck, sine_slalom(Steering(20.0), speed_kmh=60.0,
                                                   steer_deg=2.0), HeavyOptions(form=form))
        assert not series_differences(f"heavy_truck-slalom-{form}", _columns(result))


def test_without_an_axle_file_the_design_is_the_same(vehicles):
    """(a) The two files differ only in the rear axle: the front axle's design values
    are equal, and the rear's wheel rate (given in both files)."""
    without, with_ = (design(vehicles[k], size=False) for k in ("without", "with"))
    for key in ("track_mm", "roll_center_height_mm", "wheel_rate_N_per_m",
                "roll_stiffness_arb_Nm_per_rad"):
        assert with_.front.springs[key].value == without.front.springs[key].value
    assert with_.rear.springs["wheel_rate_N_per_m"].value == 450000.0


def test_with_the_axle_file_the_rear_takes_the_axle_s_values(vehicles, trucks):
    """(b) The rear axle's roll-center height, roll steer, roll camber, motion ratio and
    track are axle_roll_values' of the Panhard 3-link: 546.670 mm above the ground,
    -0.04444 deg/deg, 0, 0.81599, 1900 mm, in the design (source "kinematics") and in the
    heavy model's parameters and packed row (roll steer in SAE: + right per + roll)."""
    values = axle_roll_values(load_axle(REAR_AXLE))
    assert values.roll_center_height_mm == pytest.approx(546.670, abs=5e-4)
    assert values.roll_steer_deg_per_deg == pytest.approx(-0.04444, abs=5e-6)
    kin = design(vehicles["with"], size=False).rear.kinematics
    assert kin.roll_center_height_m == values.roll_center_height_mm * 1e-3
    assert kin.roll_steer_deg_per_deg == values.roll_steer_deg_per_deg
    assert kin.roll_camber_deg_per_deg == 0.0
    assert kin.motion_ratio == pytest.approx(0.81599, abs=1e-5)
    assert kin.track_m == pytest.approx(1.9, abs=1e-12)
    assert kin.source["roll_center_height_m"] == "kinematics"
    rear = trucks["with"].rear
    assert rear.roll_center_height_m == values.roll_center_height_mm * 1e-3
    assert rear.roll_steer_deg_per_deg == values.roll_steer_deg_per_deg
    assert trucks["with"].front.roll_center_height_m == 0.0
    p = hp.pack(trucks["with"], "M1")
    assert p[hp.REAR + hp.ROLL_STEER] == -values.roll_steer_deg_per_deg
    # the roll axis under the sprung CG: the rear roll center's share a_s / L
    a_s = trucks["with"].cg_to_front_axle_m - trucks["with"].sprung_cg_x_m
    h_ra = values.roll_center_height_mm * 1e-3 * a_s / trucks["with"].wheelbase_m
    assert p[hp.ROLL_H] == pytest.approx(trucks["with"].sprung_cg_height_m - h_ra, abs=1e-12)


def test_m1_rolls_less_than_m2_with_the_axle_file(trucks):
    """(c) The seed-003 trend of tests/test_heavy_trends.py (the paper's slalom, 2 deg
    road-wheel steer, 60 km/h): M1's peak roll below M2's with the axle file as without:
    0.698 / 0.749 deg without, 0.525 / 0.545 deg with (the raised roll axis rolls less)."""
    peaks = {}
    for key, truck in trucks.items():
        for form in ("M1", "M2"):
            result = simulate_heavy(truck, sine_slalom(Steering(20.0), speed_kmh=60.0,
                                                       steer_deg=2.0), HeavyOptions(form=form))
            peaks[key, form] = float(np.max(np.abs(result["roll_deg"])))
    assert peaks["with", "M1"] < peaks["with", "M2"]
    assert peaks["without", "M1"] < peaks["without", "M2"]
    assert peaks["without", "M1"] == pytest.approx(0.698, abs=5e-4)
    assert peaks["without", "M2"] == pytest.approx(0.749, abs=5e-4)
    assert peaks["with", "M1"] == pytest.approx(0.525, abs=5e-4)
    assert peaks["with", "M2"] == pytest.approx(0.545, abs=5e-4)


def test_roll_gradient_follows_the_design_chain_s_roll_axis(vehicles, trucks):
    """(d) M1's steady roll gradient (1 deg step steer at 60 km/h) against the design
    chain's W_s H / (K - W_s H) (suspkit.design.rates, K the chain's spring + bar roll
    stiffness: the model's tires are rigid vertically), H the chain's sprung CG height
    over its roll axis: 3.4726 deg/g simulated vs 3.4731 from the chain without the axle
    file (H = 1.350 m), 2.5815 vs 2.5821 with it (H = 1.0186 m: the roll axis 331.4 mm up
    under the sprung CG), each within 0.1 %. Each axle's lateral load transfer is the
    chain's Milliken split with the axle's roll center (elastic + geometric + unsprung)
    within 0.1 %."""
    measured = {}
    for key in ("without", "with"):
        chain = design(vehicles[key], size=False)
        k_axle = {a: chain.axle(a)["roll_stiffness_springs_Nm_per_rad"].value
                  + chain.axle(a)["roll_stiffness_arb_Nm_per_rad"].value
                  for a in ("front", "rear")}
        k_total = sum(k_axle.values())
        truck = trucks[key]
        arm = chain.vehicle.roll.arm_sprung_m
        expected = math.degrees(rates.roll_gradient_rad_per_g(truck.sprung_mass_kg * G, arm,
                                                               k_total))
        result = simulate_heavy(truck, step_steer(Steering(20.0), speed_kmh=60.0, steer_deg=1.0,
                                                  duration_s=10.0), HeavyOptions(form="M1"))
        ay = result.steady("ay_g")
        measured[key] = result.steady("roll_deg") / ay
        assert measured[key] == pytest.approx(expected, rel=1e-3)
        a_s = truck.cg_to_front_axle_m - truck.sprung_cg_x_m
        shares = {"front": 1.0 - a_s / truck.wheelbase_m, "rear": a_s / truck.wheelbase_m}
        for axle, left, right in (("front", "fl", "fr"), ("rear", "rl", "rr")):
            formula = lt.lateral_load_transfer(
                ay, chain.axle(axle)["track_mm"].value * 1e-3, truck.sprung_mass_kg * G,
                shares[axle], k_axle[axle] / k_total, arm,
                chain.axle(axle)["roll_center_height_mm"].value * 1e-3,
                getattr(truck, axle).unsprung_mass_kg * G, truck.unsprung_cg_height_m,
                k_total).total_N
            model = 0.5 * (result.steady(f"fz_{right}_N") - result.steady(f"fz_{left}_N"))
            assert model == pytest.approx(formula, rel=1e-3)
    assert measured["without"] == pytest.approx(3.4726, abs=5e-4)
    assert measured["with"] == pytest.approx(2.5815, abs=5e-4)


def test_the_14dof_takes_the_axle_s_roll_center(vehicles):
    """The 14-DOF model's parameters take the rear roll-center height from the design
    (the axle file's)."""
    from suspkit.dynamics.vehicle_params import params_from_design

    chain = design(vehicles["with"], size=False)
    assert params_from_design(chain).rear.roll_center_height_m == pytest.approx(0.546670,
                                                                                abs=5e-7)


def _variant(tmp_path: Path, old: str, new: str, name: str = "truck.toml") -> Path:
    """heavy_truck_axles.toml with ``old`` replaced by ``new``, beside a copy of the
    axles folder (the axle path is relative to the vehicle file)."""
    shutil.copytree("hardpoints/axles", tmp_path / "axles", dirs_exist_ok=True)
    shutil.copy(TRUCK.parent / "ecoprt_rear.toml", tmp_path / "ecoprt_rear.toml")
    text = WITH_AXLE.read_text()
    assert old in text
    path = tmp_path / name
    path.write_text(text.replace(old, new))
    return path


AXLE_LINE = 'axle = "axles/heavy_truck_rear_panhard.toml"'
BAD = [
    (AXLE_LINE, 'axle = "axles/missing.toml"', "rear.axle: axle file",
     "not found"),
    (AXLE_LINE, 'axle = "ecoprt_rear.toml"', "rear.axle:", "is a corner file"),
    (AXLE_LINE, 'corner = "axles/heavy_truck_rear_panhard.toml"', "rear.corner:",
     "is an axle file"),
    (AXLE_LINE, AXLE_LINE + "\nroll_center_height_mm = 300.0", "rear.roll_center_height_mm:",
     "given beside axle"),
    (AXLE_LINE, AXLE_LINE + "\ntrack_mm = 1900.0", "rear.track_mm:", "given beside axle"),
    (AXLE_LINE, AXLE_LINE + '\ncorner = "ecoprt_rear.toml"', "rear.axle:", "not both"),
    (AXLE_LINE, 'axle = "axles/heavy_truck_front_leaf.toml"',
     "heavy_truck_front_leaf.toml: type:", "leaf_spring"),
]


@pytest.mark.parametrize("old,new,where,what", BAD)
@pytest.mark.parametrize("command", ["design", "validate"])
def test_bad_axle_references_are_one_line_exit_2(capsys, tmp_path, command, old, new, where,
                                                 what):
    """(e) A missing axle file, a corner file named as an axle file and the reverse, a
    kinematic key beside an axle file, both a corner and an axle, an axle file the
    main path refuses (the leaf spring): one line ``error: FILE: key: problem``, exit 2,
    nothing on stdout."""
    path = _variant(tmp_path, old, new)
    res = run_cli(capsys, command, path)
    assert res.code == 2, res.output
    assert res.stdout == ""
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), res.stderr
    assert where in lines[0] and what in lines[0], lines[0]


def test_a_tire_radius_unlike_the_axle_file_s_wheel_is_refused(capsys, tmp_path):
    """The vehicle's rear tire radius is checked against the axle file's wheel radius as
    against a corner file's."""
    text = WITH_AXLE.read_text()
    rear = text.index("[rear.tire]")
    path = _variant(tmp_path, text[rear:], text[rear:].replace("radius_mm = 500.0",
                                                                "radius_mm = 350.0"))
    res = run_cli(capsys, "design", path)
    assert res.code == 2 and "rear.tire.radius_mm" in res.stderr and "axle file" in res.stderr


def test_the_shipped_file_designs_and_validates(capsys):
    for command in ("design", "validate"):
        res = run_cli(capsys, command, WITH_AXLE)
        assert res.code == 0, res.output
    res = run_cli(capsys, "design", WITH_AXLE, "--json")
    assert "546.67" in res.stdout


def test_the_14dof_kinematics_table_of_an_axle_file_is_its_design_values(tmp_path):
    """The EcoPRT with its rear corner replaced by the Watt-linkage axle file (tire radius
    300 mm, the axle's): the 14-DOF kinematics table of the rear is the axle's design
    values (no camber or toe change in bump, the roll center flat at axle_roll_values'
    330 mm: the Watt pivot's height), the front's the corner's sweep as before."""
    from suspkit.dynamics.vehicle_params import kinematics_tables

    shutil.copytree("hardpoints", tmp_path / "hp")
    text = (tmp_path / "hp" / "ecoprt.toml").read_text()
    rear = text.index("\n[rear]\n")
    text = text[:rear] + text[rear:].replace('corner = "ecoprt_rear.toml"',
                                             'axle = "axles/watt_sedan_rear.toml"', 1
                                             ).replace("radius_mm = 207.01", "radius_mm = 300.0", 1)
    path = tmp_path / "hp" / "ecoprt_watt.toml"
    path.write_text(text)
    vehicle = load_vehicle(path)
    chain = design(vehicle, size=False)
    tables = kinematics_tables(chain)
    rc = axle_roll_values(vehicle.rear.axle_file).roll_center_height_mm
    assert rc == pytest.approx(330.0, abs=1e-9)
    assert np.all(tables[1, 1:3] == 0.0)
    assert np.allclose(tables[1, 3], rc * 1e-3, rtol=0.0, atol=1e-15)
    original = kinematics_tables(design(load_vehicle("hardpoints/ecoprt.toml"), size=False))
    assert np.array_equal(tables[0], original[0])
