"""The 14-DOF model built from vehicle files through the design chain, against the
design chain's own steady-state numbers (roll gradient, understeer, rollover)."""

import math

import numpy as np
import pytest

from suspkit.dynamics.integrate import simulate
from suspkit.dynamics.maneuvers import build_maneuver, iso8608_profile
from suspkit.dynamics.model import ModelOptions
from suspkit.dynamics.params import ghike_shim_appendix, pack
from suspkit.dynamics.vehicle_params import kinematics_tables, params_from_vehicle
from suspkit.errors import SuspkitInputError
from suspkit.vehicle import load_vehicle
from suspkit.vehicle_design import design

GHIKE = load_vehicle("hardpoints/ghike_shim.toml")
ECOPRT = load_vehicle("hardpoints/ecoprt.toml")


def test_ghike_file_builds_exactly_the_appendix_parameters():
    np.testing.assert_allclose(pack(params_from_vehicle(GHIKE)), pack(ghike_shim_appendix()),
                               rtol=1e-12, atol=1e-12)


def test_ecoprt_parameters_come_from_the_design_chain():
    params = params_from_vehicle(ECOPRT)
    result = design(ECOPRT)
    assert params.front.wheel_rate_N_per_m == pytest.approx(
        result.front["wheel_rate_N_per_m"].value)
    assert params.front.arb_roll_stiffness_Nm_per_rad == pytest.approx(
        result.front["roll_stiffness_arb_Nm_per_rad"].value)
    assert params.rear.roll_center_height_m * 1e3 == pytest.approx(
        result.rear["roll_center_height_mm"].value)
    # PKY1 from the file's 803.5 N/deg at the static wheel load
    load = result.front["static_axle_load_N"].value / 2
    assert -params.front.magic_formula["PKY1"] * load == pytest.approx(math.degrees(803.5))


def _slow_ramp(vehicle, options=ModelOptions(), kin=None):
    """(understeer deg/g from steer minus L r / V, roll gradient deg/g) in a 0.5 deg/s
    road-wheel ramp at 54 km/h (ISO 4138 constant speed)."""
    params = params_from_vehicle(vehicle)
    man = build_maneuver("ramp_steer", params.steering_ratio, speed_kmh=54.0, rate_deg_s=0.5,
                         duration_s=12.0)
    res = simulate(params, man, options, kin=kin)
    ay = res["ay_g"]
    sel = (ay > 0.03) & (ay < 0.15)
    linear = (ay > 0.05) & (ay < 0.3)
    length = params.cg_to_front_axle_m + params.cg_to_rear_axle_m
    speed = np.hypot(res["u_m_s"], res["v_m_s"])
    kinematic = np.degrees(length * np.radians(res["yaw_rate_deg_s"]) / speed)
    understeer = np.polyfit(ay[sel], (res["steer_deg"] - kinematic)[sel], 1)[0]
    roll_gradient = np.polyfit(ay[linear], res["roll_deg"][linear], 1)[0]
    return understeer, roll_gradient


@pytest.mark.parametrize("vehicle", [GHIKE, ECOPRT], ids=["ghike_shim", "ecoprt"])
def test_roll_gradient_matches_the_design_chain_within_5_percent(vehicle):
    _, roll_gradient = _slow_ramp(vehicle)
    expected = design(vehicle).vehicle["roll_gradient_sprung_overturning_deg_per_g"].value
    assert roll_gradient == pytest.approx(expected, rel=0.05)


def test_understeer_matches_the_design_chain_tire_term_within_10_percent():
    understeer, _ = _slow_ramp(ECOPRT)
    expected = design(ECOPRT).vehicle["understeer_tire_deg_per_g"].value
    assert understeer == pytest.approx(expected, rel=0.10)


def test_kinematics_table_brings_in_roll_steer():
    kin = kinematics_tables(design(ECOPRT, size=False))
    plain, _ = _slow_ramp(ECOPRT)
    with_kin, _ = _slow_ramp(ECOPRT, ModelOptions(kinematics_table=True), kin)
    roll_steer = design(ECOPRT).vehicle["understeer_roll_steer_deg_per_g"].value
    assert roll_steer < 0 and with_kin < plain + 0.5 * roll_steer   # same sign, same order


def test_ecoprt_lifts_a_wheel_below_its_rollover_threshold_and_stops_at_rollover():
    params = params_from_vehicle(ECOPRT)
    man = build_maneuver("ramp_steer", params.steering_ratio, speed_kmh=54.0, rate_deg_s=3.0,
                         duration_s=6.0)
    res = simulate(params, man)
    s = res.summary()
    threshold = design(ECOPRT).vehicle["rollover_threshold_g"].value
    ay_lift = np.interp(s["first_lift_off_s"], res["time_s"], res["ay_g"])
    assert s["first_lift_off_wheel"] == "rl"
    assert 0.85 * threshold < ay_lift < threshold
    assert s["rollover"]


def test_rough_road_ride_metrics_grow_with_the_road_class():
    params = ghike_shim_appendix()
    rms = {}
    for road in ("B", "D"):
        res = simulate(params, build_maneuver("rough_road", 20.0, pack(params)[0],
                                              road_class=road, duration_s=4.0))
        rms[road] = res.summary()["ride"]
    ratio = rms["D"]["rms_body_vertical_accel_m_s2"] / rms["B"]["rms_body_vertical_accel_m_s2"]
    assert ratio == pytest.approx(4.0, rel=0.1)          # two classes: x4 in amplitude
    assert rms["D"]["rms_dynamic_tire_load_N"]["fl"] > 4 * rms["B"]["rms_dynamic_tire_load_N"][
        "fl"] * 0.9


def test_iso8608_profile_has_the_class_psd():
    prof = iso8608_profile("C", 2000.0, track_m=1.5, seed=1)
    z = prof[:, 1]
    n0 = 0.1
    # variance between 0.05 and 0.2 cycle/m from Gd(n) = 256e-6 (n/n0)^-2
    expected = 256e-6 * n0 ** 2 * (1 / 0.05 - 1 / 0.2)
    spec = np.fft.rfft(z - z.mean())
    freq = np.fft.rfftfreq(z.size, d=prof[1, 0] - prof[0, 0])
    band = (freq >= 0.05) & (freq <= 0.2)
    measured = 2 * np.sum(np.abs(spec[band]) ** 2) / z.size ** 2
    assert measured == pytest.approx(expected, rel=0.15)


@pytest.mark.parametrize("name,options,match", [
    ("warp_drive", {}, "unknown manoeuvre"),
    ("step_steer", {"speed_kmh": -3.0}, "speed"),
    ("step_steer", {"steer_deg": 80.0}, "steer: must be between -45 and 45 deg at the road"),
    ("j_turn", {"steer_deg": 5.0, "rate_deg_s": 0.0}, "rate_deg_s: must be > 0"),
    ("ramp_steer", {"rate_deg_s": 0.0}, "rate_deg_s: must not be 0"),
    ("double_lane_change", {"steer_deg": 2.0}, "option not accepted"),
    ("rough_road", {"road_class": "Z"}, "road class"),
])
def test_bad_manoeuvre_input_is_a_user_error(name, options, match):
    with pytest.raises(SuspkitInputError, match=match):
        build_maneuver(name, 16.0, pack(ghike_shim_appendix())[0], **options)


def test_hand_wheel_input_without_a_steering_ratio_is_a_user_error():
    with pytest.raises(SuspkitInputError, match="steering"):
        build_maneuver("step_steer", None, hand_wheel_deg=60.0)


def test_bad_magic_formula_coefficient_is_a_user_error():
    params = ghike_shim_appendix().with_values(front={"magic_formula": {"PKY1": 20.0}})
    with pytest.raises(SuspkitInputError, match="PKY1"):
        pack(params)


@pytest.mark.parametrize("table, match", [({"PDX1": True}, "magic_formula.PDX1: must be a number"),
                                          ({"PCY1": "1.3"}, "magic_formula.PCY1: must be a number"),
                                          ({"PXX9": 1.0}, "magic_formula.PXX9: unknown key")])
def test_magic_formula_entry_that_is_no_number_is_a_user_error(table, match):
    # a TOML boolean is no coefficient (it was once read as 1.0)
    params = ghike_shim_appendix().with_values(rear={"magic_formula": table})
    with pytest.raises(SuspkitInputError, match=match):
        pack(params)


def test_kinematics_lookup_is_np_interp_of_the_bump_tables():
    from suspkit.dynamics.model import _kin_lookup

    kin = kinematics_tables(design(ECOPRT, size=False))
    for axle in (0, 1):
        for z in np.concatenate([np.linspace(-0.12, 0.12, 481), kin[axle, 0]]):
            expected = [np.interp(z, kin[axle, 0], kin[axle, c]) for c in (1, 2, 3)]
            np.testing.assert_allclose(_kin_lookup(kin, axle, z), expected, rtol=0, atol=1e-15)
