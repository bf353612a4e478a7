"""Seed 003's 6-DOF heavy-vehicle model (M1 / M2) on the spec's fixture
(hardpoints/heavy_truck.toml = shared/spec/heavy-vehicle-6dof.md section 7.3): the spec's
consistency checks C1-C7, against closed forms and the design chain's own formulas."""

import math

import numpy as np
import pytest

from suspkit.design import load_transfer as lt
from suspkit.design import rates, understeer
from suspkit.dynamics.maneuvers import Maneuver, Steering, _table, at_rest, step_steer, straight
from suspkit.dynamics.tire import magic_formula_vector, tire_forces_array
from suspkit.heavy import model as hm
from suspkit.heavy import params as hp
from suspkit.heavy.params import heavy_params_from_vehicle, inertia
from suspkit.heavy.simulate import HeavyOptions, _inputs, rhs_single, simulate_heavy
from suspkit.vehicle import load_vehicle
from suspkit.vehicle_design import design

TRUCK = "hardpoints/heavy_truck.toml"
G = 9.81
FORMS = {"M1": HeavyOptions(form="M1"), "M2": HeavyOptions(form="M2"),
         "M2-literal": HeavyOptions(form="M2", m2_reading="literal")}


@pytest.fixture(scope="module")
def vehicle():
    return load_vehicle(TRUCK)


@pytest.fixture(scope="module")
def truck(vehicle):
    return heavy_params_from_vehicle(vehicle)


def test_fixture_geometry_is_the_spec_s(truck):
    """Spec 7.3: M = 9500 kg, h = 1.2158 m, x_u = +0.1610, x_s = -0.0302 m, consistent."""
    assert truck.total_mass_kg == pytest.approx(9500.0)
    assert truck.cg_height_m == pytest.approx(1.2158, abs=1e-4)
    assert truck.unsprung_cg_x_m == pytest.approx(0.1610, abs=1e-4)
    assert truck.sprung_cg_x_m == pytest.approx(-0.0302, abs=1e-4)
    a_c, a_h_gap = truck.consistency()
    assert abs(a_c) < 1e-9 and abs(a_h_gap) < 1e-9
    assert truck.meta["notes"] == []


@pytest.mark.parametrize("form", FORMS)
def test_c1_static_equilibrium_to_round_off(truck, form):
    """C1: from the static solution every derivative is zero to round-off; the loads are
    18 639 N per front and 27 958.5 N per rear wheel, sum Mg = 93 195 N; with a K_f = b K_r
    the M1 bounce is z_st = M_s g / (K_f + K_r) = 0.05232 m (bounce 2.18 Hz)."""
    opts = FORMS[form]
    p = opts.packed(truck)
    p14 = hm.proxy_row(p)
    x0 = hm.static_state(p, 0.0)
    dx = rhs_single(0.0, x0, p, p14, opts.vector(), *_inputs(at_rest()))
    assert np.max(np.abs(dx)) < 1e-12
    bounce_mass = 9500.0 if form == "M2" else 8000.0
    assert p[hp.Z_ST] == pytest.approx(bounce_mass * G / 1.5e6, rel=1e-12)
    assert math.sqrt(1.5e6 / 8000.0) / (2 * math.pi) == pytest.approx(2.18, abs=0.005)
    result = simulate_heavy(truck, at_rest(2.0), opts)
    fz = [result[f"fz_{c}_N"] for c in hm.CORNERS]
    for load, expected in zip(fz, (18639.0, 18639.0, 27958.5, 27958.5), strict=True):
        assert np.max(np.abs(load - expected)) < 1e-6
    assert sum(f[-1] for f in fz) == pytest.approx(93195.0, abs=1e-6)
    assert np.max(np.abs(result["roll_deg"])) < 1e-10
    assert np.max(np.abs(result["pitch_deg"])) < 1e-10


def test_c2_inertia_relations(truck):
    """C2 (spec 10, fixture numbers): I_x 18 580.0 vs 18 042.4, I_y 35 001.2 vs 34 042.4,
    I_z 22 046.2 vs 22 000.0 kg m^2; A_h = 11 550 kg m in both, A_c = 0; A_yz -2000 vs
    12 042, A_zx 18 000 vs 3958; and the exact identities for the differences."""
    m1, m2 = inertia(truck, "M1"), inertia(truck, "M2")
    assert (m1.ix_kgm2, m2.ix_kgm2) == pytest.approx((18580.0, 18042.4), abs=0.05)
    assert (m1.iy_kgm2, m2.iy_kgm2) == pytest.approx((35001.2, 34042.4), abs=0.05)
    assert (m1.iz_kgm2, m2.iz_kgm2) == pytest.approx((22046.2, 22000.0), abs=0.05)
    assert m1.a_h_kgm == pytest.approx(11550.0) and m2.a_h_kgm == pytest.approx(11550.0)
    assert abs(m1.a_c_kgm) < 1e-9 and m2.a_c_kgm == 0.0
    assert (m1.a_yz_kgm2, m2.a_yz_kgm2) == pytest.approx((-2000.0, 12042.4), abs=0.05)
    assert (m1.a_zx_kgm2, m2.a_zx_kgm2) == pytest.approx((18000.0, 3957.6), abs=0.05)
    ms, mu, m = truck.sprung_mass_kg, truck.unsprung_mass_kg, truck.total_mass_kg
    hpp, hu = truck.sprung_cg_height_m, truck.unsprung_cg_height_m
    xs, xu = truck.sprung_cg_x_m, truck.unsprung_cg_x_m
    assert m1.iy_kgm2 - m2.iy_kgm2 == pytest.approx(
        ms * mu * (hpp - hu) ** 2 / m + ms * xs**2 + mu * xu**2, rel=1e-12)
    assert m1.ix_kgm2 - m2.ix_kgm2 == pytest.approx(
        mu / m * (ms * (hpp - hu) ** 2 - m * hu**2), rel=1e-12)
    assert m1.ix_kgm2 - m2.ix_kgm2 == pytest.approx(537.6, abs=0.05)


@pytest.mark.parametrize("form", FORMS)
@pytest.mark.parametrize("partners", [True, False])
def test_c7_mass_matrix_symmetric_positive_definite(truck, form, partners):
    """C7: with the partner terms the 6x6 mass matrix is symmetric and positive definite
    (without them only where A_c = 0 and x_s = 0, i.e. M2); also with a product of
    inertia and inconsistent CG offsets."""
    from dataclasses import replace
    for params in (truck, replace(truck, product_xz_kgm2=800.0, sprung_cg_x_m=-0.3)):
        opts = HeavyOptions(form=FORMS[form].form, m2_reading=FORMS[form].m2_reading,
                            partners=partners)
        mm = hm.mass_matrix(opts.packed(params), opts.vector())
        if partners or form != "M1":
            assert np.allclose(mm, mm.T, rtol=0, atol=1e-9)
        elif params is not truck:
            assert not np.allclose(mm, mm.T)
        assert np.all(np.linalg.eigvalsh(0.5 * (mm + mm.T)) > 0.0)


def _steady_turn(truck, opts, speed_kmh, steer_deg, duration_s=10.0):
    man = step_steer(Steering(20.0), speed_kmh=speed_kmh, steer_deg=steer_deg,
                     duration_s=duration_s)
    return simulate_heavy(truck, man, opts)


@pytest.mark.parametrize("form,gradient", [("M1", 3.47), ("M2", 3.73), ("M2-literal", 3.11)])
def test_c3_c4_steady_roll_and_load_transfer_match_the_design_chain(vehicle, truck, form,
                                                                     gradient):
    """C3: the steady roll gradient (rigid tires, roll axis at the ground) equals the
    design chain's W H / (K - W H) (suspkit.design.rates) with the chain's spring + bar
    roll stiffness of this truck: 3.47 deg/g (M1, W H = M_s g h_p), 3.73 (M2 rigid body,
    M g h), 3.11 (M2 literal, M_s g h). C4: each axle's lateral load transfer equals the
    chain's Milliken split (suspkit.design.load_transfer, roll centers at the ground:
    elastic with the overturning term + unsprung at h_u) at the same a_y."""
    chain = design(vehicle, size=False)
    k_axle = {a: chain.axle(a)["roll_stiffness_springs_Nm_per_rad"].value
              + chain.axle(a)["roll_stiffness_arb_Nm_per_rad"].value for a in ("front", "rear")}
    k_total = sum(k_axle.values())
    assert k_total == pytest.approx(1.8537e6, rel=1e-4)
    m, ms = truck.total_mass_kg, truck.sprung_mass_kg
    h, hpp, hu = truck.cg_height_m, truck.sprung_cg_height_m, truck.unsprung_cg_height_m
    roll_w, roll_h, direct_h = {"M1": (ms * G, hpp, hu), "M2": (m * G, h, 0.0),
                                "M2-literal": (ms * G, h, h)}[form]
    expected = math.degrees(rates.roll_gradient_rad_per_g(roll_w, roll_h, k_total))
    assert expected == pytest.approx(gradient, abs=0.005)
    result = _steady_turn(truck, FORMS[form], 60.0, 1.0)
    ay = result.steady("ay_g")
    assert 0.05 < ay < 0.2
    assert result.steady("roll_deg") / ay == pytest.approx(expected, rel=1e-3)
    length = truck.wheelbase_m
    shares = {"front": truck.cg_to_rear_axle_m / length, "rear": truck.cg_to_front_axle_m / length}
    for axle, left, right in (("front", "fl", "fr"), ("rear", "rl", "rr")):
        unsprung_w = getattr(truck, axle).unsprung_mass_kg * G
        formula = lt.lateral_load_transfer(
            ay, chain.axle(axle)["track_mm"].value * 1e-3, roll_w, shares[axle],
            k_axle[axle] / k_total, roll_h, 0.0, unsprung_w if direct_h else 0.0,
            direct_h, k_total).total_N
        model = 0.5 * (result.steady(f"fz_{right}_N") - result.steady(f"fz_{left}_N"))
        assert model == pytest.approx(formula, rel=1e-3)


@pytest.mark.parametrize("speed_kmh", [30.0, 60.0, 90.0])
def test_small_steer_yaw_rate_matches_the_linear_bicycle_model(vehicle, truck, speed_kmh):
    """Spec 10: a 0.5 deg step steer gives the steady yaw rate of the linear bicycle
    model, r = V / L delta / (1 + K V^2 / (g L)) (suspkit.design.understeer eq 5.15),
    with the axle cornering stiffnesses of the truck tire set at the static loads and the
    design chain's understeer gradient of this truck, within 2 %. Without the [aero]
    table: the drag's nose-up moment at 90 km/h moves 650 N per axle to the rear, which
    the static-load bicycle model does not know (near the 68 m/s critical speed of this
    slightly oversteering truck that alone is 4 % of yaw rate)."""
    from dataclasses import replace
    truck = replace(truck, drag_k_kg_per_m=0.0, side_force_k_kg_per_m=0.0)
    chain = design(vehicle, size=False)
    k_us = chain.vehicle["understeer_gradient_deg_per_g"].value
    mf = magic_formula_vector(truck.front.magic_formula)
    loads = {"front": truck.total_mass_kg * G * truck.cg_to_rear_axle_m / truck.wheelbase_m,
             "rear": truck.total_mass_kg * G * truck.cg_to_front_axle_m / truck.wheelbase_m}
    per_deg = {a: -2.0 * tire_forces_array(0.0, 1e-6, loads[a] / 2, mf)[1] / 1e-6
               * math.pi / 180 for a in loads}
    k_tire = understeer.tire_understeer_deg_per_g(loads["front"], loads["rear"],
                                                  per_deg["front"], per_deg["rear"])
    assert k_us == pytest.approx(k_tire, abs=5e-3)       # the file rounds the MF stiffness
    gain = understeer.yaw_rate_gain_per_s(speed_kmh / 3.6, k_tire, truck.wheelbase_m)
    result = _steady_turn(truck, FORMS["M1"], speed_kmh, 0.5, duration_s=12.0)
    assert result.steady("yaw_rate_deg_s") == pytest.approx(0.5 * float(gain), rel=0.02)


def test_c6_signs_steer_left(truck):
    """C6 in ISO terms: steer left -> yaw rate, lateral acceleration and roll positive
    (left side up), the right (outer) wheels gain load; slip angles by G&S's sign."""
    result = _steady_turn(truck, FORMS["M1"], 60.0, 1.0, duration_s=4.0)
    for name in ("yaw_rate_deg_s", "ay_g", "roll_deg"):
        assert result.steady(name) > 0.0
    assert result.steady("fz_fr_N") > result.steady("fz_fl_N")
    assert result.steady("fz_rr_N") > result.steady("fz_rl_N")
    assert result.steady("fy_fl_N") > 0.0 and result.steady("slip_angle_fl_deg") < 0.0


def _braking(truck, torques):
    t, s = _table([0.0, 0.3, 0.5, 3.0], brake=np.outer([0, 0, 1, 1], torques))
    man = Maneuver("braking", 3.0, 60.0 / 3.6, t, s)
    return simulate_heavy(truck, man, FORMS["M1"])


def test_c6_signs_braking(truck):
    """C6: braking -> nose down (ISO pitch > 0), the front load rises; left-side-only
    braking yaws the truck to the left (ISO yaw rate > 0: the l-terms of eq 4f)."""
    both = _braking(truck, [4000.0, 4000.0, 6000.0, 6000.0])
    k = np.searchsorted(both["time_s"], 2.0)
    assert both["pitch_deg"][k] > 0.0 and both["ax_g"][k] < -0.1
    assert both["fz_fl_N"][k] > 18639.0 + 1000.0
    left = _braking(truck, [4000.0, 0.0, 6000.0, 0.0])
    assert left["yaw_rate_deg_s"][k] > 0.1


def test_c6_roll_damping_opposes_the_roll_rate(truck):
    """C6: released with a roll rate the body's roll decays (damping opposes V_theta)."""
    man = straight(Steering(20.0), speed_kmh=60.0, duration_s=3.0, initial_roll_rate_deg_s=5.0)
    result = simulate_heavy(truck, man, FORMS["M1"])
    rate = np.abs(result["roll_rate_deg_s"])
    t = result["time_s"]
    assert rate[0] == pytest.approx(5.0)
    assert np.max(rate[t > 2.0]) < 0.2 * np.max(rate[t < 1.0])


def test_crosswind_pushes_and_rolls_the_truck_downwind(truck):
    """Crosswind (spec 8.3, not simulated in the paper): 20 m/s from the right, steer
    fixed: the side force is k_ay w^2 = 0.5 rho S_y c_y w^2 = 5000 N to the left at the
    start (vehicle not yet moving sideways), the truck drifts left and rolls to the left
    (ISO roll < 0) with the moment of that force at the 1.9 m center of pressure."""
    from suspkit.dynamics.maneuvers import crosswind
    man = crosswind(Steering(20.0), speed_kmh=80.0, wind_m_s=20.0, duration_s=4.0)
    result = simulate_heavy(truck, man, FORMS["M1"])
    k = np.searchsorted(result["time_s"], 1.5)        # wind fully up at 1.5 s
    assert result["crosswind_m_s"][k] == pytest.approx(20.0)
    assert result["aero_side_force_N"][k] == pytest.approx(
        0.5 * 1.25 * 20.0 * 1.0 * 20.0**2, rel=0.05)
    assert result["y_m"][-1] > 0.1 and np.min(result["roll_deg"]) < -0.05


def test_batch_fixed_step_matches_the_single_run(truck):
    """simulate_heavy_batch (compiled RK4, 5 ms) against simulate_heavy (RK45, 1e-6): the
    paper's slalom at 60 km/h, two parameter sets, within 1e-4 deg of roll and 0.1 N."""
    from dataclasses import replace

    from suspkit.dynamics.maneuvers import sine_slalom
    from suspkit.heavy.simulate import simulate_heavy_batch
    man = sine_slalom(Steering(20.0), speed_kmh=60.0, steer_deg=2.0)
    heavier = replace(truck, sprung_mass_kg=9000.0)
    batch = simulate_heavy_batch([truck, heavier], man, FORMS["M2"], dt_s=5e-3)
    for k, params in enumerate((truck, heavier)):
        single = simulate_heavy(params, man, FORMS["M2"])
        n = min(single["time_s"].size, batch.time_s.size)
        assert np.max(np.abs(batch.signal("roll_deg")[k, :n] - single["roll_deg"][:n])) < 1e-4
        assert np.max(np.abs(batch.signal("fz_rr_N")[k, :n] - single["fz_rr_N"][:n])) < 0.1
    assert np.all(np.isnan(batch.rollover_s))
    assert np.max(np.abs(batch.signal("roll_deg")[1])) > np.max(np.abs(batch.signal("roll_deg")[0]))
