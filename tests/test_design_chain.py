"""``design(vehicle)`` end to end: seed 002's chain from hardpoints/ecoprt.toml
with the paper's published kinematic inputs, the same chain fed by the solved
kinematics, the Ghike & Shim car, and sizing with infeasible targets."""

import math
from dataclasses import replace
from pathlib import Path

import pytest

from suspkit.errors import SuspkitInputError
from suspkit.vehicle import load_vehicle
from suspkit.vehicle_design import design

HARDPOINTS = Path(__file__).resolve().parents[1] / "hardpoints"
# Seed 002's own kinematic values (section 3.4, 4.3): the 0.771 m track of
# Table 2 (section 4.3 prints 0.711 m but computes with 0.771 m), ADAMS roll
# centers, installation ratios.
PUBLISHED = {
    "front": {"track_mm": 771.0, "roll_center_height_mm": 80.9, "motion_ratio": 0.52},
    "rear": {"track_mm": 771.0, "roll_center_height_mm": 75.0, "motion_ratio": 0.49},
}


@pytest.fixture(scope="module")
def published():
    vehicle = load_vehicle(HARDPOINTS / "ecoprt.toml").with_overrides(**PUBLISHED)
    return design(vehicle)


@pytest.fixture(scope="module")
def solved():
    return design(load_vehicle(HARDPOINTS / "ecoprt.toml"))


def rel(value, published_value, tol):
    return value == pytest.approx(published_value, rel=tol)


def test_published_inputs_rates(published):
    f, r = published.front, published.rear
    assert rel(f["wheel_rate_N_per_m"].value, 22218.0, 1e-4)          # eq 4.39 / 4.43
    assert rel(r["wheel_rate_N_per_m"].value, 26145.0, 1e-4)          # eq 4.40 / 4.44
    assert rel(f["ride_rate_N_per_m"].value, 19996.5, 1e-4)           # eq 4.33a
    # eq 4.34 divides by the corner weight: 1.902 Hz. The sprung corner mass
    # (spec section 5) gives the reported ride_frequency_hz.
    assert rel(f["ride_frequency_corner_weight_hz"].value, 1.902, 1e-3)
    assert f["ride_frequency_hz"].value > f["ride_frequency_corner_weight_hz"].value
    # The rear: the paper's 23122 N/m ride rate is 2.26 Hz, not its 2.187 Hz.
    assert rel(r["ride_rate_N_per_m"].value, 23122.0, 1e-4)
    assert rel(r["ride_frequency_corner_weight_hz"].value, 2.262, 1e-3)


def test_published_inputs_roll_stiffness(published):
    f, r, v = published.front, published.rear, published.vehicle
    assert rel(f["roll_stiffness_springs_Nm_per_rad"].value, 22218.0 * 0.771**2 / 2, 1e-4)
    assert rel(f["roll_stiffness_arb_Nm_per_rad"].value, 5665.3, 2e-4)   # from 1625.79 Nm/rad
    assert rel(r["roll_stiffness_arb_Nm_per_rad"].value, 3036.8, 2e-4)   # from 871.48 Nm/rad
    assert rel(f["roll_stiffness_Nm_per_rad"].value, 10170.0, 1e-4)      # eq 4.28a
    assert rel(r["roll_stiffness_Nm_per_rad"].value, 9145.0, 1e-4)
    assert rel(v["roll_stiffness_Nm_per_rad"].value, 19315.0, 1e-4)
    # eq 4.28b with the paper's form (total weight, no overturning term).
    assert rel(v["roll_gradient_total_weight_deg_per_g"].value, 8.04, 1e-3)
    assert v["roll_gradient_method"].value == "sprung_overturning"
    assert v["roll_gradient_deg_per_g"].value > v["roll_gradient_sprung_deg_per_g"].value


def test_published_inputs_rollover(published):
    v = published.vehicle
    assert rel(v["static_stability_factor"].value, 0.622, 1e-3)          # Table 5
    # eq 4.18 with both axles' springs and bars (23077 Nm/rad, tires
    # excluded) and both outside tires: above the paper's 0.5138 g, which
    # used 19315 Nm/rad (tires already in series) and one tire's rate.
    assert 0.5138 < v["rollover_threshold_g"].value < v["static_stability_factor"].value


def test_published_inputs_load_transfer(published):
    f, r, v = published.front, published.rear, published.vehicle
    assert rel(v["lateral_acceleration_g"].value, 0.3284, 1e-3)          # eq 4.22
    assert rel(v["road_normal_weight_N"].value, 5366.0, 2e-4)            # eq 4.23
    # Without the overturning term, Milliken's split (sprung mass, each axle's
    # own roll center, unsprung term) is close to the paper's eq 4.29-4.30,
    # which used the total weight as sprung, the mean roll-axis height and no
    # unsprung term: 699.11 / 621.26 N.
    assert rel(f["lateral_load_transfer_no_overturning_N"].value, 699.11, 0.015)
    assert rel(r["lateral_load_transfer_no_overturning_N"].value, 621.26, 0.015)
    # The reported transfer adds the body's sideways CG shift (seed 001 eq
    # 6.20), W_s H / K = 14 % here.
    assert f["lateral_load_transfer_N"].value > 699.11
    for axle, static in ((f, 2951.5), (r, 2414.9)):      # W'_f, W'_r of eq 4.24-4.25
        parts = sum(axle[f"lateral_load_transfer_{p}_N"].value
                    for p in ("unsprung", "geometric", "elastic"))
        assert parts == pytest.approx(axle["lateral_load_transfer_N"].value)
        assert rel(axle["wheel_load_outside_N"].value + axle["wheel_load_inside_N"].value,
                   static, 2e-4)
        assert axle["wheel_load_outside_N"].value - axle["wheel_load_inside_N"].value == \
            pytest.approx(2 * axle["lateral_load_transfer_N"].value)


def test_published_inputs_understeer(published):
    v = published.vehicle
    # Both tires per axle: 0.311 deg/g, half the paper's 0.6223 (which divides
    # axle loads by one tire's stiffness).
    assert rel(v["understeer_tire_deg_per_g"].value, 0.6223 / 2, 2e-3)
    # The solved front roll steer (+0.021 deg/deg: steer into the turn) takes
    # understeer away.
    assert v["understeer_roll_steer_deg_per_g"].value < 0.0
    assert v["characteristic_speed_m_per_s"].value is not None
    assert v["critical_speed_m_per_s"].value is None


def test_published_inputs_sizing_reproduces_springs_and_bars(published):
    s = published.sizing
    assert rel(s.vehicle.roll_stiffness_Nm_per_rad.value, 19315.0, 1e-3)
    assert rel(s.front.spring_rate_N_per_m.value, 82171.0, 2e-4)   # eq 4.43
    assert rel(s.rear.spring_rate_N_per_m.value, 108892.0, 2e-4)   # eq 4.44
    assert rel(s.front.wheel_rate_N_per_m.value, 22218.0, 1e-4)
    assert rel(s.front.roll_stiffness_arb_Nm_per_rad.value, 5665.3, 3e-3)   # eq 4.41
    assert rel(s.rear.roll_stiffness_arb_Nm_per_rad.value, 3036.8, 3e-3)    # eq 4.42
    assert rel(s.front.arb_twist_rate_Nm_per_rad.value, 1625.79, 3e-3)      # eq 4.45
    assert rel(s.rear.arb_twist_rate_Nm_per_rad.value, 871.48, 3e-3)        # eq 4.46
    assert s.front.arb_share.value < 0.5


def test_kinematics_fed_chain_runs_and_labels_sources(solved, published):
    f, r = solved.front, solved.rear
    for axle in (f, r):
        for key in ("track_mm", "roll_center_height_mm", "motion_ratio",
                    "roll_camber_deg_per_deg", "roll_steer_deg_per_deg"):
            assert axle[key].source == "kinematics"
        assert axle["spring_rate_N_per_m"].source == "file"
        assert axle["wheel_rate_N_per_m"].source == "computed"
    assert published.front["track_mm"].source == "file"
    assert f["track_mm"].value == pytest.approx(771.1, abs=0.05)
    assert f["roll_center_height_mm"].value == pytest.approx(80.9, abs=0.5)   # ADAMS
    # The solved installation ratios (per wheel-center travel) are 0.507 /
    # 0.489 against the paper's 0.52 / 0.49, so the front wheel rate is lower.
    assert f["motion_ratio"].value == pytest.approx(0.507, abs=0.005)
    assert r["motion_ratio"].value == pytest.approx(0.49, abs=0.005)
    assert f["wheel_rate_N_per_m"].value < published.front["wheel_rate_N_per_m"].value
    v = solved.vehicle
    for key in ("roll_gradient_deg_per_g", "static_stability_factor", "rollover_threshold_g",
                "understeer_gradient_deg_per_g"):
        assert v[key].value == pytest.approx(published.vehicle[key].value, rel=0.05)


def test_ghike_shim_appendix_values():
    result = design(load_vehicle(HARDPOINTS / "ghike_shim.toml"))
    f, r, v = result.front, result.rear, result.vehicle
    # shared/spec/ghike-shim-14dof.md section 5.4, derived static values.
    assert f["ride_frequency_hz"].value == pytest.approx(1.32, abs=0.005)
    assert r["ride_frequency_hz"].value == pytest.approx(1.51, abs=0.005)
    assert f["wheel_hop_frequency_hz"].value == pytest.approx(8.63, abs=0.005)
    assert r["wheel_hop_frequency_hz"].value == pytest.approx(8.53, abs=0.005)
    assert f["roll_stiffness_springs_Nm_per_rad"].value == pytest.approx(39375.0)
    assert r["roll_stiffness_springs_Nm_per_rad"].value == pytest.approx(33750.0)
    assert f["roll_stiffness_tires_Nm_per_rad"].value == pytest.approx(225000.0)
    assert f["roll_stiffness_arb_Nm_per_rad"].value == 0.0
    assert f["static_axle_load_N"].value + r["static_axle_load_N"].value == pytest.approx(
        17265.6)
    # Whole-vehicle CG 0.6615 m with the unsprung masses at the loaded wheel
    # centers, so the rigid SSF is 0.75 / 0.6615 = 1.134.
    assert v["cg_height_mm"].value == pytest.approx(661.5, abs=0.05)
    assert v["static_stability_factor"].value == pytest.approx(1.134, abs=5e-4)
    assert v["understeer_gradient_deg_per_g"].value is None   # no cornering stiffness
    assert any("cornering_stiffness" in note for note in result.notes)


def test_total_transfer_balances_the_overturning_moment():
    # Equal tracks: the axle transfers x track carry W a_y h_cg (whole
    # vehicle) plus the sprung CG's sideways shift W_s H phi as the body rolls.
    vehicle = load_vehicle(HARDPOINTS / "ghike_shim.toml")
    result = design(vehicle)
    moment = sum(result.axle(a)["lateral_load_transfer_N_per_g"].value for a in
                 ("front", "rear")) * 1.5
    m = vehicle.mass
    roll_rad_per_g = math.radians(result.vehicle["roll_gradient_deg_per_g"].value)
    shift = m.sprung_kg * 9.81 * result.vehicle["sprung_cg_above_roll_axis_mm"].value * 1e-3 \
        * roll_rad_per_g
    assert moment == pytest.approx(m.total_kg * 9.81 * m.cg_height_m + shift, rel=1e-9)


def test_stiffer_springs_lower_roll_gradient():
    vehicle = load_vehicle(HARDPOINTS / "ghike_shim.toml")
    gradients = []
    for rate in (20000.0, 35000.0, 60000.0, 120000.0):
        stiffer = replace(vehicle, front=replace(vehicle.front, wheel_rate_N_per_m=rate))
        gradients.append(design(stiffer).vehicle["roll_gradient_deg_per_g"].value)
    assert gradients == sorted(gradients, reverse=True)


GHIKE_TARGETS = {"roll_gradient_deg_per_g": 6.0, "front_roll_stiffness_share": 0.6,
                 "ride_frequency_front_hz": 1.3, "ride_frequency_rear_hz": 1.5}


def test_sizing_meets_its_targets():
    vehicle = load_vehicle(HARDPOINTS / "ghike_shim.toml")
    result = design(vehicle, GHIKE_TARGETS)
    s = result.sizing
    assert s.front.ride_frequency_hz.value == pytest.approx(1.3)
    # Build the car with the sized springs and bars: it has the target roll
    # gradient and share.
    sized = replace(
        vehicle,
        front=replace(vehicle.front, wheel_rate_N_per_m=s.front.wheel_rate_N_per_m.value,
                      arb=_bar(s.front.roll_stiffness_arb_Nm_per_rad.value)),
        rear=replace(vehicle.rear, wheel_rate_N_per_m=s.rear.wheel_rate_N_per_m.value,
                     arb=_bar(s.rear.roll_stiffness_arb_Nm_per_rad.value)))
    check = design(sized).vehicle
    assert check["roll_gradient_deg_per_g"].value == pytest.approx(6.0, rel=1e-9)
    assert check["front_roll_stiffness_share"].value == pytest.approx(0.6, rel=1e-9)


def _bar(roll_stiffness):
    from suspkit.vehicle import AntiRollBar

    return AntiRollBar(roll_stiffness_Nm_per_rad=roll_stiffness)


@pytest.mark.parametrize("targets, message", [
    ({"max_arb_share": 0.2}, "the bar would carry .* more than max_arb_share"),
    ({"roll_gradient_deg_per_g": 20.0}, "the springs alone give"),
    ({"front_roll_stiffness_share": None}, "targets.front_roll_stiffness_share: missing"),
    ({"ride_frequency_front_hz": None}, "give ride_frequency_front_hz"),
    ({"ride_rate_front_N_per_m": 25000.0}, "not both"),
    ({"ride_frequency_front_hz": None, "ride_rate_front_N_per_m": 300000.0},
     "not below the tire"),
    ({"roll_gradient_deg_per_g": 0.5}, "is not below the tires' own"),
    ({"roll_gradient_method": "magic"}, "unknown method 'magic'"),
    ({"jounce_travel_mm": 20.0}, "outside wheel moves .* more than the 20 mm allowed"),
])
def test_infeasible_targets(targets, message):
    merged = {k: v for k, v in {**GHIKE_TARGETS, **targets}.items() if v is not None}
    with pytest.raises(SuspkitInputError, match=message) as err:
        design(load_vehicle(HARDPOINTS / "ghike_shim.toml"), merged)
    assert "ghike_shim.toml" in str(err.value)


def test_cg_too_high_for_the_springs():
    vehicle = load_vehicle(HARDPOINTS / "ghike_shim.toml")
    tall = replace(vehicle, mass=replace(vehicle.mass, sprung_cg_height_m=5.0,
                                         cg_height_m=4.2))
    with pytest.raises(SuspkitInputError, match="CG too high"):
        design(tall)


def test_each_corner_is_solved_once(monkeypatch):
    """The chain reads every kinematic value (trail for steering compliance,
    the anti geometry) from each axle's one solved design point."""
    import suspkit.sweep

    solved = []
    real = suspkit.sweep.design_point

    def counting(corner):
        solved.append(corner.name)
        return real(corner)

    monkeypatch.setattr(suspkit.sweep, "design_point", counting)
    vehicle = load_vehicle(HARDPOINTS / "ecoprt.toml")
    steered = replace(vehicle, steering_stiffness_Nm_per_rad=math.degrees(50.0))
    result = design(steered)
    assert result.vehicle["understeer_steering_compliance_deg_per_g"].value > 0.0
    assert sorted(solved) == sorted([vehicle.front.corner.name, vehicle.rear.corner.name])


def test_infeasible_targets_do_not_stop_an_analysis_without_sizing():
    vehicle = load_vehicle("hardpoints/ecoprt.toml")
    impossible = {"roll_gradient_deg_per_g": 0.01}
    with pytest.raises(SuspkitInputError):
        design(vehicle, impossible)
    result = design(vehicle, impossible, size=False)
    assert result.sizing is None
    assert result.vehicle["roll_gradient_deg_per_g"].value > 1.0


def test_the_understeer_step_takes_the_compliance_steer_as_an_input():
    """The chain no longer computes the compliance steer (it imported the loads package
    for it): the understeer step takes it as an input, which ``suspkit.vehicle_design``
    computes in ``loads/steer.py`` and hands over; the result carries it."""
    from suspkit.design.chain import design as chain
    from suspkit.loads.steer import ComplianceSteer, compliance_steer

    car = load_vehicle(HARDPOINTS / "ecoprt.toml")
    rigid = chain(car, size=False, compliance=(None, None))
    steer = ComplianceSteer(-0.5, 0.0, "file")
    given = chain(car, size=False, compliance=(steer, None))
    term = given.vehicle["understeer_lateral_force_compliance_deg_per_g"].value
    # E_f W_f: 0.5e-3 deg/N / 2 x 2750 N (the front axle's static load)
    assert term == pytest.approx(0.5e-3 / 2.0 * 2750.0, rel=1e-3)
    assert given.vehicle["understeer_gradient_deg_per_g"].value - \
        rigid.vehicle["understeer_gradient_deg_per_g"].value == pytest.approx(term, rel=1e-12)
    assert given.vehicle.understeer.compliance_steer == (steer, None)
    assert compliance_steer(car) == (None, None)      # the shipped file: rigid corners
    assert design(car, size=False).vehicle.understeer.compliance_steer == (None, None)
    with pytest.raises(TypeError, match="compliance"):
        chain(car, size=False)                          # no silent second road
