"""The hydro-pneumatic 14-DOF truck: static equilibrium (H1), the sign checks of H7,
circuit-state conservation and integrator agreement (spec hydropneumatic-14dof.md)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from suspkit.dynamics.maneuvers import Maneuver, _table
from suspkit.errors import SuspkitInputError
from suspkit.hydropneumatic import maneuvers as hm
from suspkit.hydropneumatic import model as mdl
from suspkit.hydropneumatic.simulate import (
    HydroOptions,
    derivative,
    initial_state,
    simulate,
    simulate_fixed,
)
from suspkit.struts.circuit import CONFIGURATIONS
from suspkit.struts.truck import load_truck, truck_from_dict

FILE = Path(__file__).parents[1] / "hardpoints" / "hydropneumatic_truck.toml"
TRUCK = load_truck(FILE)
G = TRUCK.gravity_m_s2
V = 28.0


def _run(config, **columns):
    """A 28 m/s open-loop run of the given schedule columns (knots at 0, 0.5, 1, 6 s)."""
    t, s = _table([0.0, 0.5, 1.0, 6.0], **columns)
    return simulate(TRUCK.with_configuration(config), Maneuver("check", 6.0, V, t, s),
                    HydroOptions(axle_roll_center_moment=False))


@pytest.mark.parametrize("config", sorted(CONFIGURATIONS))
def test_static_equilibrium_H1(config):
    """H1: straight running at 28 m/s at ride height is an equilibrium to round-off."""
    truck = TRUCK.with_configuration(config)
    m = hm.steady_turn(truck, speed_m_s=V, steer_deg=0.0)
    x0 = initial_state(truck, V)
    dx = derivative(truck, m, x0)
    dx[mdl.XP] -= V
    assert np.abs(dx).max() < 1e-9


def test_static_tire_loads_and_pitch_balance_H1():
    r = _run("C1", speed=V)
    fz = [r[f"fz_{c}_N"][0] for c in ("fl", "fr", "rl", "rr")]
    assert fz == pytest.approx([18639.0, 18639.0, 28449.0, 28449.0], abs=1.0)
    assert sum(fz) == pytest.approx(94176.0, abs=1.0)
    f = [r[f"strut_force_{c}_N"][0] for c in ("fl", "rl")]
    assert 2.898 * 2 * f[0] == pytest.approx(1.932 * 2 * f[1], rel=1e-9)
    assert 2.898 * 2 * f[0] == pytest.approx(90974.0, abs=1.0)


def test_right_steer_signs_H7():
    """H7: a 1 deg right ramp-step: yaw right, a_y 2.65 m/s^2 to the right, roll left
    side down (-2.28 deg U1, -0.54 deg C1 in the spec's linear-strut check), left tires
    loaded. ISO signals: right is negative."""
    steer = np.radians([0.0, 0.0, -1.0, -1.0])
    u1 = _run("U1", steer=steer, speed=V)
    c1 = _run("C1", steer=steer, speed=V)
    for r in (u1, c1):
        assert r.steady("yaw_rate_deg_s") < 0.0
        assert r.steady("ay_g") * G == pytest.approx(-2.65, abs=0.03)
        assert r.steady("fz_fl_N") > r.steady("fz_fr_N")
        assert r.steady("fz_rl_N") > r.steady("fz_rr_N")
    # the full model adds the tires' roll compliance and the nonlinear struts
    assert u1.steady("roll_deg") == pytest.approx(-2.28, rel=0.08)
    assert c1.steady("roll_deg") == pytest.approx(-0.54, rel=0.05)


def test_braking_signs_H7():
    """H7: 30 kN m brake torque split by static load: decelerating, nose down (-1.18 deg
    U1, -0.32 deg C1 after 2.5 s; ISO pitch + = nose down), front struts loaded."""
    loads = np.array([18639.0, 18639.0, 28449.0, 28449.0])
    brake = np.outer([0, 0, 1, 1], 30000.0 * loads / loads.sum())
    t, s = _table([0.0, 0.5, 0.5001, 3.0], brake=brake)
    for config, pitch in (("U1", 1.18), ("C1", 0.32)):
        r = simulate(TRUCK.with_configuration(config), Maneuver("brake", 3.0, V, t, s))
        assert r["ax_g"][-1] < 0.0
        assert r["pitch_deg"][-1] == pytest.approx(pitch, rel=0.03)
        assert r["strut_force_fl_N"][-1] > r["strut_force_fl_N"][0]
        assert r["strut_force_rl_N"][-1] < r["strut_force_rl_N"][0]


def test_left_side_braking_yaws_left_H7():
    brake = np.outer([0, 0, 1, 1], [3000.0, 0.0, 3000.0, 0.0])
    r = _run("U1", brake=brake)
    assert r["yaw_rate_deg_s"][-1] > 0.0          # ISO: + = left


def test_gas_volume_states_conserve_oil():
    """The integrated gas volumes stay V_c0 - B^T x (incompressible oil) over a rough
    road, and the pressures the model reports follow the polytropic law."""
    truck = TRUCK.with_configuration("C1")
    m = hm.ride(truck, road="rough", speed_kmh=70.0, duration_s=2.0)
    circuit = truck.build_circuit()
    r = simulate_fixed(truck, m)[0]
    x = np.column_stack([r[f"travel_{c}_mm"] for c in ("fl", "fr", "rl", "rr")]) * 1e-3
    expected = np.array([circuit.pressures_Pa(circuit.gas_volumes_m3(row)) for row in x]) / 1e6
    got = np.column_stack([r[f"pressure_c{k}_MPa"] for k in range(4)])
    assert got == pytest.approx(expected, rel=1e-9)
    assert np.ptp(got[:, 0]) > 0.1               # the run does load the circuits


def test_fixed_step_agrees_with_lsoda():
    truck = TRUCK.with_configuration("U1")
    m = hm.ride(truck, road="smooth", speed_kmh=50.0, duration_s=3.0)
    a = simulate(truck, m)
    b = simulate_fixed(truck, m)[0]
    for name in ("az_g", "travel_fl_mm", "roll_deg"):
        scale = np.abs(a[name]).max()
        assert np.abs(a[name] - b[name]).max() < 1e-2 * scale    # road kinks every 5 cm


def test_batch_rows_are_independent_runs():
    m = hm.ride(TRUCK, road="smooth", speed_kmh=50.0, duration_s=1.0)
    heavy = replace(TRUCK, sprung_mass_kg=9000.0)
    batch = simulate_fixed([TRUCK, heavy], m)
    single = simulate_fixed(heavy, m)[0]
    assert batch[1]["az_g"] == pytest.approx(single["az_g"], abs=1e-12)
    assert not np.allclose(batch[0]["az_g"], batch[1]["az_g"])


def test_body_euler_option_changes_only_second_order():
    steer = np.radians([0.0, 0.0, -1.0, -1.0])
    t, s = _table([0.0, 0.5, 1.0, 6.0], steer=steer, speed=V)
    m = Maneuver("check", 6.0, V, t, s)
    a = simulate(TRUCK, m)
    b = simulate(TRUCK, m, HydroOptions(inertia_groups="body_euler"))
    assert b.steady("roll_deg") == pytest.approx(a.steady("roll_deg"), rel=0.02)
    with pytest.raises(SuspkitInputError):
        HydroOptions(inertia_groups="exact")


def test_bad_vehicle_file_names_the_key():
    import tomllib
    data = tomllib.loads(FILE.read_text())
    data["circuit"]["configuration"] = "C9"
    with pytest.raises(SuspkitInputError, match="circuit.configuration"):
        truck_from_dict(data, "t.toml")
    data = tomllib.loads(FILE.read_text())
    data["circuit"]["front_strut"]["rod_m"] = 0.2
    with pytest.raises(SuspkitInputError, match="front_strut"):
        truck_from_dict(data, "t.toml")
    data = tomllib.loads(FILE.read_text())
    del data["mass"]["sprung_mass_kg"]
    with pytest.raises(SuspkitInputError, match="mass.sprung_mass_kg"):
        truck_from_dict(data, "t.toml")


def test_the_model_object_runs_named_maneuvers_and_refuses_the_rest():
    """The registry's hydropneumatic-14dof object in the one Simulation: seed 004's
    manoeuvres by name (km/h converted, rough-road is the ride), its options checked."""
    from suspkit import models
    from suspkit.simulation import Simulation

    model = models.get("hydropneumatic-14dof")
    truck = model.read(FILE)
    spec = model.spec("split-mu", {"speed_kmh": 90.0, "duration_s": 1.0})
    r = Simulation(truck, spec, model=model, configuration="U1").run()
    assert r.meta["model"]["configuration"] == "U1"
    assert r["u_m_s"][0] == pytest.approx(25.0)
    assert "notes" in r.meta and "tire_source" in r.meta
    ride = Simulation(TRUCK, model.spec(
        "rough-road", {"speed_kmh": 50.0, "road_class": "B", "duration_s": 3.0}),
        model=model).run()
    assert ride.summary()["ride"]["rms_travel_mm"]["fl"] > 0.0
    with pytest.raises(SuspkitInputError, match="not offered"):
        model.spec("fishhook", {})
    with pytest.raises(SuspkitInputError, match="does not apply to model"):
        Simulation(truck, spec, model=model, variant="1a")
    with pytest.raises(SuspkitInputError, match="configuration"):
        Simulation(truck, spec, model=model, configuration="C7")


def test_simulate_command_runs_the_registered_model(capsys, tmp_path):
    """``suspkit simulate`` reads the file's ``model = "hydropneumatic-14dof"`` through the
    registry; ``--circuit`` picks the configuration and is refused for other models."""
    import json

    from tests.cli_run import run_cli
    result = run_cli(capsys, "simulate", FILE, "-m", "split-mu", "--duration-s", "1",
                     "--circuit", "U1", "--out", tmp_path / "out")
    assert result.code == 0, result.output
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["model"] == "hydropneumatic-14dof"
    assert (tmp_path / "out" / "roll.png").exists()
    ghike = FILE.parent / "ghike_shim.toml"
    bad = run_cli(capsys, "simulate", ghike, "-m", "straight", "--circuit", "C1",
                  "--out", tmp_path / "bad")
    assert bad.code == 2 and "--circuit" in bad.stderr
