"""Lateral-force compliance steer in the 14-DOF model against the design chain's
understeer term (seed 002 eq 5.16-5.24: E_f W_f - E_r W_r)."""

import math
from pathlib import Path

import numpy as np
import pytest

from suspkit.design.understeer import understeer_terms
from suspkit.dynamics.integrate import simulate
from suspkit.dynamics.maneuvers import build_maneuver
from suspkit.dynamics.params import pack
from suspkit.dynamics.vehicle_params import params_from_vehicle
from suspkit.errors import SuspkitInputError
from suspkit.vehicle import load_vehicle
from suspkit.vehicle_design import design

ECOPRT = load_vehicle("hardpoints/ecoprt.toml")
PARAMS = params_from_vehicle(ECOPRT)
WHEEL_DEG_PER_KN = -0.25       # ISO: a left force steers the wheel right (understeer in front)


def _understeer_deg_per_g(params):
    """(steer - L r / V) / ay (deg/g) at the end of a 0.25 deg road-wheel step at
    54 km/h (0.05 g: the linear range, where load transfer barely weights the wheels)."""
    man = build_maneuver("step_steer", params.steering_ratio, speed_kmh=54.0, steer_deg=0.25,
                         duration_s=8.0)
    res = simulate(params, man)
    length = params.cg_to_front_axle_m + params.cg_to_rear_axle_m
    speed = math.hypot(res["u_m_s"][-1], res["v_m_s"][-1])
    kinematic = math.degrees(length * math.radians(res["yaw_rate_deg_s"][-1]) / speed)
    return (res["steer_deg"][-1] - kinematic) / res["ay_g"][-1]


def _design_term(front_deg_per_kN=0.0, rear_deg_per_kN=0.0):
    """The design chain's lateral-force compliance understeer (deg/g); its E is the
    steer away from the turn per N of the axle's force, -(wheel coefficient) / 2."""
    result = design(ECOPRT)
    loads = [result.axle(a).springs.static_axle_load_N.value for a in ("front", "rear")]
    terms = understeer_terms(*loads, 1.0, 1.0, 1000.0, 1000.0,
                             front_compliance_steer_deg_per_N=-front_deg_per_kN / 2000.0,
                             rear_compliance_steer_deg_per_N=-rear_deg_per_kN / 2000.0)
    return terms.lateral_force_compliance_deg_per_g


@pytest.mark.parametrize("axle", ["front", "rear"])
def test_compliance_steer_shifts_the_understeer_by_the_design_chain_term(axle):
    base = _understeer_deg_per_g(PARAMS)
    rad_per_N = math.radians(WHEEL_DEG_PER_KN) / 1000.0
    shifted = _understeer_deg_per_g(
        PARAMS.with_values(**{axle: {"compliance_steer_rad_per_N": rad_per_N}}))
    expected = _design_term(**{f"{axle}_deg_per_kN": WHEEL_DEG_PER_KN})
    assert (expected > 0) == (axle == "front")       # front understeers, rear oversteers
    assert shifted - base == pytest.approx(expected, rel=0.02)


def test_zero_compliance_is_the_model_without_it():
    explicit = PARAMS.with_values(front={"compliance_steer_rad_per_N": 0.0},
                                  rear={"compliance_steer_rad_per_N": 0.0})
    np.testing.assert_array_equal(pack(explicit), pack(PARAMS))
    man = build_maneuver("step_steer", PARAMS.steering_ratio, speed_kmh=54.0, steer_deg=0.25,
                         duration_s=2.0)
    tiny = PARAMS.with_values(front={"compliance_steer_rad_per_N": 1e-12})
    a, b = simulate(PARAMS, man), simulate(tiny, man)
    np.testing.assert_allclose(b["ay_g"], a["ay_g"], atol=1e-6)    # continuous at 0


def test_vehicle_file_key_and_its_range(tmp_path):
    text = open("hardpoints/ecoprt.toml").read()
    path = tmp_path / "ecoprt.toml"
    for corner in ("ecoprt_front.toml", "ecoprt_rear.toml"):
        text = text.replace(f'"{corner}"', f'"{(Path("hardpoints") / corner).resolve()}"')
    path.write_text(text.replace("[front]\n", "[front]\ncompliance_steer_deg_per_kN = -0.25\n",
                                 1))
    params = params_from_vehicle(load_vehicle(path))
    assert params.front.compliance_steer_rad_per_N == pytest.approx(math.radians(-0.25) / 1e3)
    assert params.rear.compliance_steer_rad_per_N == 0.0
    # the aligning-moment coefficient through Mz = -t_p Fy, t_p = 20 / 803.5 m
    trail = 20.0 / 803.5
    aligned = text.replace("[front.tire]\n",
                           "[front.tire]\naligning_stiffness_Nm_per_deg = 20.0\n", 1)
    path.write_text(aligned.replace("[front]\n", "[front]\ncompliance_steer_deg_per_kNm = 2.0\n",
                                    1))
    params = params_from_vehicle(load_vehicle(path))
    assert params.front.compliance_steer_rad_per_N == pytest.approx(
        math.radians(-2.0 * trail) / 1e3, rel=1e-12)
    path.write_text(text.replace("[front]\n", "[front]\ncompliance_steer_deg_per_kN = 50\n", 1))
    with pytest.raises(SuspkitInputError,
                       match=r"front\.compliance_steer_deg_per_kN: must be between -10 and 10"):
        load_vehicle(path)


def test_bushed_corner_gives_the_coefficient_and_the_design_chain_term(tmp_path):
    from tests.test_compliance import BUSHED

    corner = tmp_path / "front.toml"
    corner.write_text(open("hardpoints/ecoprt_front.toml").read() + BUSHED)
    text = open("hardpoints/ecoprt.toml").read()
    text = text.replace('"ecoprt_front.toml"', f'"{corner}"').replace(
        '"ecoprt_rear.toml"', f'"{Path("hardpoints/ecoprt_rear.toml").resolve()}"')
    path = tmp_path / "ecoprt_bushed.toml"
    path.write_text(text)
    vehicle = load_vehicle(path)
    params = params_from_vehicle(vehicle)
    assert params.front.compliance_steer_rad_per_N < 0.0        # out of the turn
    assert params.rear.compliance_steer_rad_per_N == 0.0        # rigid rear corner
    rigid = params.with_values(front={"compliance_steer_rad_per_N": 0.0})
    shift = _understeer_deg_per_g(params) - _understeer_deg_per_g(rigid)
    term = design(vehicle, size=False).vehicle[
        "understeer_lateral_force_compliance_deg_per_g"].value
    assert term > 0.0 and shift == pytest.approx(term, rel=0.02)


def test_file_compliance_steer_reaches_the_design_and_the_model_alike(tmp_path):
    """`compliance_steer_deg_per_kN = -0.5` under [front] changed the 14-DOF model but
    not `suspkit design` (understeer 0.1204 deg/g, compliance term 0): both now take
    the design result's compliance steer, and the design's understeer gradient moves by
    the shift the model shows at 0.05 g."""
    text = open("hardpoints/ecoprt.toml").read()
    for corner in ("ecoprt_front.toml", "ecoprt_rear.toml"):
        text = text.replace(f'"{corner}"', f'"{(Path("hardpoints") / corner).resolve()}"')
    path = tmp_path / "ecoprt.toml"
    path.write_text(text.replace("[front]\n", "[front]\ncompliance_steer_deg_per_kN = -0.5\n",
                                 1))
    vehicle = load_vehicle(path)
    with_key, without = design(vehicle, size=False), design(ECOPRT, size=False)
    term = with_key.vehicle["understeer_lateral_force_compliance_deg_per_g"].value
    # E_f W_f: 0.5e-3 deg/N / 2 x 2750 N (the front axle's static load)
    assert term == pytest.approx(0.5e-3 / 2.0 * 2750.0, rel=1e-3)
    gradient = [d.vehicle["understeer_gradient_deg_per_g"].value for d in (with_key, without)]
    assert gradient[0] - gradient[1] == pytest.approx(term, rel=1e-12)
    params = params_from_vehicle(vehicle)
    assert params.front.compliance_steer_rad_per_N == pytest.approx(math.radians(-0.5) / 1e3,
                                                                    rel=1e-12)
    shift = _understeer_deg_per_g(params) - _understeer_deg_per_g(PARAMS)
    assert shift == pytest.approx(gradient[0] - gradient[1], rel=0.02)
    assert "compliance steer" not in with_key.vehicle.understeer.notes[0]
