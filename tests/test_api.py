"""The public API (``import suspkit as sk``) and the one road from a vehicle
file to the dynamics model: file overrides reach every part of the model,
manoeuvres take physical inputs, results write themselves."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import suspkit as sk
from suspkit.dynamics import model as mdl
from suspkit.dynamics import params as P
from suspkit.dynamics.integrate import simulate
from suspkit.dynamics.maneuvers import build_maneuver
from suspkit.dynamics.params import pack
from suspkit.dynamics.vehicle_params import (
    kinematics_tables,
    params_from_design,
    params_from_vehicle,
)
from suspkit.vehicle_design import design

ECOPRT = sk.load_vehicle("hardpoints/ecoprt.toml")
GHIKE = sk.load_vehicle("hardpoints/ghike_shim.toml")
BASE_TABLES = kinematics_tables(design(ECOPRT, size=False))


def test_import_suspkit_loads_nothing_heavy():
    heavy = ("numpy", "numba", "pinocchio", "scipy", "matplotlib")
    code = f"import sys, suspkit; print(sorted(set({heavy!r}) & set(sys.modules)))"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True)
    assert done.stdout.strip() == "[]"
    assert {"load_corner", "bump_sweep", "design", "Simulation", "maneuvers"} <= set(dir(sk))


def test_file_roll_center_reaches_the_kinematics_tables():
    """The two-roads bug: with --kinematics-table the file's roll-center height
    was ignored (the tables came from the bump sweep, not the design)."""
    base = design(ECOPRT, size=False)
    moved = design(ECOPRT.with_overrides(front={"roll_center_height_mm": 120.0}), size=False)
    assert moved.front.kinematics.source["roll_center_height_m"] == "file"
    before, after = kinematics_tables(base), kinematics_tables(moved)
    travel = after[0, 0]
    # at design the table gives the file's value, over the travel the corner's curve shape
    assert np.interp(0.0, travel, after[0, 3]) == pytest.approx(0.120, abs=1e-12)
    shift = 0.120 - np.interp(0.0, travel, before[0, 3])
    assert abs(shift) > 0.03
    np.testing.assert_allclose(after[0, 3] - before[0, 3], shift, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(after[0, :3], before[0, :3])   # camber, toe untouched
    np.testing.assert_array_equal(after[1], before[1])           # the rear untouched
    # and through the public Simulation, which the CLI uses
    sim = sk.Simulation(moved.inputs, sk.maneuvers.straight(speed_kmh=30.0, duration_s=0.5),
                        kinematics_table=True)
    np.testing.assert_array_equal(sim.kinematics, after)
    assert sim.params.front.roll_center_height_m == pytest.approx(0.120, abs=1e-12)


def test_vehicle_file_roll_center_changes_the_simulated_car(tmp_path):
    """The same through a vehicle file and the run: the file's key moves the tables the
    model reads, so the body's roll in a steady turn changes (a higher roll center,
    a shorter roll arm, less roll)."""
    text = Path("hardpoints/ecoprt.toml").read_text()
    text = text.replace('corner = "ecoprt_front.toml"',
                        f'corner = "{Path("hardpoints/ecoprt_front.toml").resolve()}"\n'
                        "roll_center_height_mm = 200.0")
    text = text.replace('corner = "ecoprt_rear.toml"',
                        f'corner = "{Path("hardpoints/ecoprt_rear.toml").resolve()}"')
    (tmp_path / "car.toml").write_text(text)
    spec = sk.maneuvers.step_steer(speed_kmh=30.0, steer_deg=3.0, duration_s=2.0)
    high = sk.Simulation(sk.load_vehicle(tmp_path / "car.toml"), spec, kinematics_table=True)
    base = sk.Simulation(ECOPRT, spec, kinematics_table=True)
    assert np.interp(0.0, high.kinematics[0, 0], high.kinematics[0, 3]) == pytest.approx(0.2)
    np.testing.assert_array_equal(high.kinematics[1], base.kinematics[1])
    roll_high = high.run().steady("roll_deg")
    roll_base = base.run().steady("roll_deg")
    assert 0.0 < roll_high < 0.95 * roll_base


@settings(max_examples=15, deadline=None)
@given(front_mm=st.floats(0.0, 400.0), rear_mm=st.floats(-50.0, 400.0))
def test_any_file_roll_center_is_the_tables_value_at_design(front_mm, rear_mm):
    """For any file roll-center heights, the tables pass through them at zero travel,
    keep the corners' curve shapes, and the model's fixed RC is the same value."""
    car = ECOPRT.with_overrides(front={"roll_center_height_mm": front_mm},
                                rear={"roll_center_height_mm": rear_mm})
    d = design(car, size=False)
    tables, base = kinematics_tables(d), BASE_TABLES
    params = params_from_design(d)
    for k, (mm, axle) in enumerate(((front_mm, params.front), (rear_mm, params.rear))):
        at_design = np.interp(0.0, tables[k, 0], tables[k, 3])
        assert at_design == pytest.approx(mm * 1e-3, abs=1e-12)
        assert axle.roll_center_height_m == pytest.approx(mm * 1e-3, abs=1e-15)
        np.testing.assert_allclose(np.diff(tables[k, 3]), np.diff(base[k, 3]), atol=1e-12)
        np.testing.assert_array_equal(tables[k, :3], base[k, :3])


def test_simulation_takes_a_design_too():
    d = design(GHIKE, size=False)
    spec = sk.maneuvers.straight(speed_kmh=40.0, duration_s=0.5)
    assert sk.Simulation(d, spec).design is d
    with pytest.raises(TypeError, match="not both"):
        sk.Simulation(d, spec, sk.ModelOptions(), variant="1a")


def test_corner_roll_center_tables_are_the_bump_sweep_unchanged():
    tables = kinematics_tables(design(ECOPRT, size=False))
    sweep = sk.bump_sweep(ECOPRT.front.corner, travel_mm=tables[0, 0] * 1e3)
    np.testing.assert_array_equal(tables[0, 3], sweep["roll_center_height_mm"] * 1e-3)


def test_simulation_equals_the_model_run_directly():
    spec = sk.maneuvers.step_steer(speed_kmh=60.0, steer_deg=2.0, duration_s=1.5)
    res = sk.Simulation(GHIKE, spec).run()
    direct = simulate(params_from_vehicle(GHIKE),
                      build_maneuver("step_steer", 20.0, speed_kmh=60.0, steer_deg=2.0,
                                     duration_s=1.5))
    np.testing.assert_array_equal(res["roll_deg"], direct["roll_deg"])
    assert res.meta["notes"] == params_from_vehicle(GHIKE).meta["notes"]


def test_braking_maneuver_takes_g_not_a_parameter_row():
    """The brake torques follow from decel_g and the vehicle, resolved by the
    simulation; they equal the packed-row builder's."""
    spec = sk.maneuvers.braking_in_turn(speed_kmh=70.0, steer_deg=2.0, decel_g=0.5,
                                        duration_s=3.0)
    sim = sk.Simulation(GHIKE, spec)
    params = params_from_vehicle(GHIKE)
    old = build_maneuver("braking_in_turn", params.steering_ratio, pack(params)[0],
                         speed_kmh=70.0, steer_deg=2.0, decel_g=0.5, duration_s=3.0)
    np.testing.assert_array_equal(sim.maneuver.schedule, old.schedule)
    # the brake forces at the static loaded radii add up to 0.5 g x the total mass
    row = pack(params)[0]
    radius = [row[base + P.R0] - row[base + P.XTI] for base in (P.FRONT,) * 2 + (P.REAR,) * 2]
    torque = sim.maneuver.schedule[-1, mdl.BRAKE_COL:mdl.BRAKE_COL + 4]
    assert np.sum(torque / radius) == pytest.approx(0.5 * 9.81 * params.total_mass_kg, rel=1e-12)


def test_maneuver_options_are_checked_when_given(tmp_path):
    with pytest.raises(sk.SuspkitInputError,
                       match="option not accepted by step_steer: 'speed_mph'"):
        sk.maneuvers.step_steer(speed_mph=50.0)
    with pytest.raises(sk.SuspkitInputError, match="unknown manoeuvre"):
        sk.maneuvers.by_name("moose-test")
    with pytest.raises(sk.SuspkitInputError, match="speed"):
        sk.Simulation(GHIKE, sk.maneuvers.step_steer(speed_kmh=900.0))
    with pytest.raises(sk.SuspkitInputError, match="mu: must be between"):
        sk.Simulation(GHIKE, sk.maneuvers.straight().with_friction(7.0))


def test_results_write_csv_json_and_plots(tmp_path):
    res = sk.Simulation(GHIKE, sk.maneuvers.straight(speed_kmh=40.0, duration_s=0.5)).run()
    res.to_csv(tmp_path / "t.csv")
    header = (tmp_path / "t.csv").read_text().splitlines()[0].split(",")
    assert header[0] == "time_s" and "roll_deg" in header
    summary = json.loads(res.to_json(tmp_path / "s.json").read_text())
    assert summary["maneuver"] == "straight" and "tire_source" in summary
    written = res.plot(tmp_path / "plots")
    assert written and all(p.read_bytes().startswith(b"\x89PNG") for p in written)


def test_batch_runs_each_value():
    sim = sk.Simulation(GHIKE, sk.maneuvers.step_steer(speed_kmh=60.0, steer_deg=2.0,
                                                       duration_s=1.0))
    runs = sim.run_batch("front.arb_roll_stiffness_Nm_per_rad", [0.0, 30000.0])
    assert len(runs) == 2
    assert abs(runs[1].summary()["max_roll_deg"]) < abs(runs[0].summary()["max_roll_deg"])
    with pytest.raises(sk.SuspkitInputError, match="no numeric field"):
        sim.run_batch("front.nothing", [1.0])


def test_design_views_come_from_the_dataclasses():
    d = sk.design(ECOPRT)
    data = d.to_json()
    assert list(data["front"])[:2] == ["track_mm", "roll_center_height_mm"]
    assert data["front"]["track_mm"] == d.front.springs.track_mm.value
    assert data["front"]["sources"]["track_mm"] == "kinematics"
    assert sk.field("roll_gradient_deg_per_g").unit == "deg/g"
    assert sk.field("wheel_rate_N_per_m").label == "wheel rate"
