"""The 14-DOF model on the seed-000 appendix car: equilibrium, signs, roll and
yaw dynamics against closed-form references, variants against the paper's
statements (numbers: shared/spec/ghike-shim-14dof.md section 7)."""

import math
from dataclasses import replace

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from suspkit.dynamics import model as mdl
from suspkit.dynamics import params as P
from suspkit.dynamics.integrate import rhs_single, simulate, simulate_batch
from suspkit.dynamics.maneuvers import _table, at_rest, build_maneuver
from suspkit.dynamics.model import VARIANTS, ModelOptions, static_state
from suspkit.dynamics.params import ghike_shim_appendix, pack

CAR = ghike_shim_appendix()
ROW = pack(CAR)[0]
G = 9.81


def _rhs(x, maneuver, options=ModelOptions()):
    return rhs_single(0.0, x, ROW, options.vector(), maneuver.schedule_t, maneuver.schedule,
                      maneuver.controller(), maneuver.path, maneuver.road, np.zeros((2, 4, 2)))


@pytest.mark.parametrize("variant", list(VARIANTS))
@pytest.mark.parametrize("speed_kmh", [0.0, 50.0])
def test_static_equilibrium_every_derivative_is_zero(variant, speed_kmh):
    man = at_rest() if speed_kmh == 0 else build_maneuver("straight", 16.0, speed_kmh=speed_kmh)
    x = static_state(ROW, man.speed_m_s)
    dx = _rhs(x, man, ModelOptions(variant=variant))
    dx[mdl.XPOS] -= man.speed_m_s
    assert np.max(np.abs(dx)) < 1e-9          # fast-math reassociation: ~1e-12


def test_at_rest_the_car_stays_put_on_its_static_axle_loads():
    res = simulate(CAR, at_rest(2.0))
    fz = {c: res[f"fz_{c}_N"] for c in mdl.CORNERS}
    # seed spec 5.4: 5022.72 N front, 3610.08 N rear per wheel
    for c in ("fl", "fr"):
        np.testing.assert_allclose(fz[c], 5022.72, atol=1e-6)
    for c in ("rl", "rr"):
        np.testing.assert_allclose(fz[c], 3610.08, atol=1e-6)
    assert np.max(np.abs(res["roll_deg"])) < 1e-6 and np.max(np.abs(res["x_m"])) < 1e-6


def test_left_step_steer_signs_and_load_transfer():
    res = simulate(CAR, build_maneuver("step_steer", 16.0, steer_deg=2.0, duration_s=3.0))
    assert res.steady("yaw_rate_deg_s") > 0 and res.steady("ay_g") > 0
    assert res.steady("roll_deg") > 0                      # ISO: body leans out, right down
    assert res.steady("fz_fr_N") > res.steady("fz_fl_N")
    assert res.steady("fz_rr_N") > res.steady("fz_rl_N")
    assert res.steady("jacking_fr_N") > 0 > res.steady("jacking_fl_N")
    total = sum(res[f"fz_{c}_N"] for c in mdl.CORNERS)
    np.testing.assert_allclose(total[-50:], 17265.6, rtol=2e-3)   # Mg, models 1/1a/1b


def test_braking_pitches_nose_down_and_left_braking_yaws_left():
    res = simulate(CAR, build_maneuver("split_mu", 16.0, ROW, mu_left=0.9, mu_right=0.9,
                                       speed_kmh=80.0, decel_g=0.3, duration_s=1.5))
    assert res.steady("pitch_deg") > 0
    assert res.steady("fz_fl_N") > 5022.72 + 500
    t, s = _table([0.0, 0.2, 0.4, 1.5], brake=np.outer([0, 0, 1, 1], [300.0, 0, 300.0, 0]))
    man = build_maneuver("straight", 16.0, speed_kmh=80.0)
    left = simulate(CAR, type(man)(**{**man.__dict__, "schedule_t": t, "schedule": s,
                                      "duration_s": 1.5}))
    assert left.steady("yaw_rate_deg_s") > 0.1


def _roll_frequency_prediction_hz():
    """Spec 7.5: K_s in series with the tires, less m g h_eff, on J_x + m h_eff^2."""
    a, b, h, m = CAR.cg_to_front_axle_m, CAR.cg_to_rear_axle_m, CAR.sprung_cg_height_m, \
        CAR.sprung_mass_kg
    f, r = CAR.front, CAR.rear
    h_eff = (b * (h - f.roll_center_height_m) + a * (h - r.roll_center_height_m)) / (a + b)
    k_s = (f.wheel_rate_N_per_m * f.track_m ** 2 + r.wheel_rate_N_per_m * r.track_m ** 2) / 2
    k_t = (f.tire_rate_N_per_m * f.track_m ** 2 + r.tire_rate_N_per_m * r.track_m ** 2) / 2
    k = 1 / (1 / k_s + 1 / k_t) - m * G * h_eff
    j = CAR.roll_inertia_kgm2 + m * h_eff ** 2
    c = (f.wheel_damping_N_s_per_m * f.track_m ** 2
         + r.wheel_damping_N_s_per_m * r.track_m ** 2) / 2
    zeta = c / (2 * math.sqrt(k * j))
    return math.sqrt(k / j) / (2 * math.pi) * math.sqrt(1 - zeta ** 2)


def test_free_roll_oscillation_frequency_matches_stiffness_and_inertia():
    man = build_maneuver("straight", 16.0, speed_kmh=50.0, duration_s=3.0,
                         initial_roll_rate_deg_s=10.0)
    res = simulate(CAR, man, output_dt_s=0.002)
    t, roll = res["time_s"], res["roll_deg"]
    down = np.where((roll[:-1] > 0) & (roll[1:] <= 0))[0]
    up = np.where((roll[:-1] < 0) & (roll[1:] >= 0))[0]
    crossings = np.sort(np.concatenate([down, up]))[:4]
    t_cross = t[crossings] - roll[crossings] * (t[crossings + 1] - t[crossings]) / (
        roll[crossings + 1] - roll[crossings])
    f_sim = 1.0 / (2 * np.mean(np.diff(t_cross)))
    f_pred = _roll_frequency_prediction_hz()
    assert f_pred == pytest.approx(0.92, abs=0.01)        # spec 7.5 by hand
    assert f_sim == pytest.approx(f_pred, rel=0.05)


def test_small_step_steer_matches_linear_bicycle_with_the_same_cornering_stiffness():
    delta = math.radians(0.5)
    man = build_maneuver("step_steer", 16.0, steer_deg=math.degrees(delta), duration_s=3.0)
    res = simulate(CAR, man)
    # total-vehicle bicycle: axle loads, MF cornering stiffness |PKY1| Fz per wheel
    mu = CAR.front.unsprung_mass_kg
    m_tot = CAR.sprung_mass_kg + 4 * mu
    a, b = CAR.cg_to_front_axle_m, CAR.cg_to_rear_axle_m
    x_cg = (2 * mu * a - 2 * mu * b) / m_tot            # total CG ahead of the sprung CG
    at, bt = a - x_cg, b + x_cg
    fzf = ROW[P.FRONT + P.FPRE] + mu * G
    fzr = ROW[P.REAR + P.FPRE] + mu * G
    cf, cr = 2 * 21.92 * fzf, 2 * 21.92 * fzr
    iz = CAR.yaw_inertia_kgm2 + 2 * mu * (a ** 2 + b ** 2) + 4 * mu * 0.75 ** 2 - m_tot * x_cg ** 2
    u = man.speed_m_s

    def bicycle(t, y):
        d = np.interp(t, man.schedule_t, man.schedule[:, mdl.STEER_COL])
        v, r = y
        fyf = cf * (d - (v + at * r) / u)
        fyr = cr * (-(v - bt * r) / u)
        return [(fyf + fyr) / m_tot - u * r, (at * fyf - bt * fyr) / iz]

    ref = solve_ivp(bicycle, (0, 3.0), [0, 0], t_eval=res["time_s"], max_step=0.01)
    r_ref = np.degrees(ref.y[1])
    steady = u * delta / (at + bt)                       # neutral steer: Kus = 0 here
    assert r_ref[-1] == pytest.approx(math.degrees(steady), rel=1e-3)
    assert res.steady("yaw_rate_deg_s") == pytest.approx(r_ref[-1], rel=0.02)
    assert np.max(np.abs(res["yaw_rate_deg_s"] - r_ref)) < 0.08 * r_ref[-1]


def test_steady_roll_gradient_with_tire_compliance():
    """Spec 7.2: 9.88 deg/g absolute body roll for Model 1 (tires in series)."""
    res = simulate(CAR, build_maneuver("step_steer", 16.0, steer_deg=2.0, duration_s=4.0))
    gradient = res.steady("roll_deg") / res.steady("ay_g")
    assert gradient == pytest.approx(9.88, rel=0.02)


def test_variants_reproduce_the_papers_statements():
    man = build_maneuver("step_steer", 16.0, steer_deg=4.0, duration_s=3.5)
    out = {}
    for v in VARIANTS:
        r = simulate(CAR, man, ModelOptions(variant=v))
        fz = sum(r.steady(f"fz_{c}_N") for c in mdl.CORNERS)
        out[v] = (r.summary()["max_roll_deg"], r.steady("roll_deg"), fz,
                  r["time_s"][np.argmax(r["roll_deg"])])
    assert out["1a"][1] == pytest.approx(out["1"][1], rel=0.01)       # 1a = 1
    assert out["1b"][0] > out["1"][0]                                 # 1b higher peak
    assert out["1c-i"][1] < out["1b"][1]                              # less roll
    assert out["1c-ii"][2] < 17265.6 - 200                            # lower tire loads
    assert out["1c-iii"][2] > 17265.6 + 200                           # higher tire loads
    assert out["1c-iv"][1] == pytest.approx(out["1b"][1], rel=0.01)   # same steady state
    assert abs(out["1c-iv"][3] - out["1b"][3]) > 0.05                 # different transient


def test_ramp_steer_lifts_the_rear_inner_wheel_near_the_hand_estimate_and_stops_at_rollover():
    res = simulate(CAR, build_maneuver("ramp_steer", 16.0, duration_s=6.0))
    s = res.summary()
    assert s["first_lift_off_wheel"] == "rl"
    ay_lift = np.interp(s["first_lift_off_s"], res["time_s"], res["ay_g"])
    assert ay_lift == pytest.approx(0.86, abs=0.04)                   # spec 7.4
    assert s["rollover"] and res["time_s"][-1] == pytest.approx(s["rollover_s"])
    assert s["steady_roll_deg"] is None


def test_batch_rk4_agrees_with_solve_ivp_and_varies_per_row():
    man = build_maneuver("step_steer", 16.0, steer_deg=3.0, duration_s=2.0)
    single = simulate(CAR, man)
    batch = simulate_batch(CAR.with_values(front={"wheel_rate_N_per_m":
                                                  np.array([35000.0, 70000.0])}), man)
    roll = batch.signal("roll_deg")
    np.testing.assert_allclose(roll[0], single["roll_deg"], atol=1e-3)
    assert roll[1, -1] < roll[0, -1] - 0.5


def _spin_jacobian_and_fd_diagonal(maneuver, x):
    """The model's wheel-spin diagonal (``want_spin_jac``) and the same entries of a
    forward-difference Jacobian of the whole right-hand side."""
    arr = [maneuver.schedule_t, maneuver.schedule, maneuver.controller(), maneuver.path,
           maneuver.road]
    inp, zroad = np.empty(mdl.N_INPUT), np.empty(4)
    mdl.evaluate_inputs(0.0, x, ROW, *arr, inp, zroad)
    work = np.empty((mdl.N_WORK_ROWS, 4))
    mdl.vehicle_rhs(x, ROW, ModelOptions().vector(), inp, zroad, np.zeros((2, 4, 2)),
                    np.empty(mdl.NX), np.empty(mdl.N_SIG), False, True, work,
                    np.empty((6, 6)), np.empty(6))
    f0 = _rhs(x, maneuver)
    fd = []
    for i in range(4):
        xp = x.copy()
        xp[mdl.OMEGA + i] += 1e-5
        fd.append((_rhs(xp, maneuver)[mdl.OMEGA + i] - f0[mdl.OMEGA + i]) / 1e-5)
    return work[mdl.SPIN_JAC_ROW].copy(), np.array(fd)


def test_spin_jacobian_is_the_rhs_derivative_and_too_stiff_for_explicit_rk4_at_10_ms():
    man = build_maneuver("straight", 16.0, speed_kmh=50.0)
    x = static_state(ROW, man.speed_m_s)
    rolling, fd = _spin_jacobian_and_fd_diagonal(man, x)
    np.testing.assert_allclose(rolling, fd, rtol=1e-3)
    # classical RK4 is stable for real lambda dt > -2.785; the free-rolling spin mode
    # (r^2 PKX1 Fz / (Jw u) ~ 560 1/s front) is beyond it at 10 ms
    assert np.all(rolling * 0.01 < -2.785)
    x[mdl.OMEGA:mdl.OMEGA + 4] *= 1.0 + np.array([0.02, -0.05, 0.0, 0.1])   # slipping
    np.testing.assert_allclose(*_spin_jacobian_and_fd_diagonal(man, x), rtol=1e-3)


def test_fixed_step_10_ms_follows_solve_ivp_where_the_spin_mode_is_stiff():
    """50 km/h, 60 deg hand-wheel step: explicit RK4 would need a step under 4.4 ms."""
    man = build_maneuver("step_steer", 20.0, duration_s=4.0)
    single = simulate(CAR, man)
    batch = simulate_batch(CAR, man, dt_s=0.01)
    assert np.max(np.abs(batch.signal("roll_deg")[0] - single["roll_deg"])) < 0.02
    assert np.max(np.abs(batch.signal("ay_g")[0] - single["ay_g"])) < 0.002
    for c in mdl.CORNERS:
        assert np.max(np.abs(batch.signal(f"fz_{c}_N")[0] - single[f"fz_{c}_N"])) < 10.0


def test_fixed_step_keeps_the_static_equilibrium():
    # at standstill the 1 m/s slip floor makes the longitudinal mode stiff too: <= 2.5 ms
    batch = simulate_batch(CAR, at_rest(2.0), dt_s=0.0025)
    np.testing.assert_allclose(batch.signal("fz_fl_N")[0], 5022.72, atol=1e-6)
    np.testing.assert_allclose(batch.signal("fz_rr_N")[0], 3610.08, atol=1e-6)


def test_option_vector_follows_the_option_constants():
    constants = {"small_angle": mdl.SMALL_ANGLE, "unsprung_inertia": mdl.UNSPRUNG_INERTIA,
                 "direct_contact_force": mdl.DIRECT_CONTACT_FORCE,
                 "unsprung_no_angles": mdl.UNSPRUNG_NO_ANGLES,
                 "plain_tire_deflection": mdl.PLAIN_TIRE_DEFLECTION,
                 "contact_at_corner": mdl.CONTACT_AT_CORNER, "gyroscopic": mdl.GYRO,
                 "unsprung_yaw_accel": mdl.UNSPRUNG_YAW_ACCEL, "relaxation": mdl.RELAXATION,
                 "kinematics_table": mdl.KIN_TABLE, "tire_camber": mdl.TIRE_CAMBER}
    assert len(constants) == mdl.N_OPT
    for name, index in constants.items():
        default = ModelOptions().vector()[index]
        flipped = ModelOptions(**{name: not default}).vector()
        assert flipped[index] == 1 - default
        assert np.count_nonzero(flipped != ModelOptions().vector()) == 1, name


def test_lift_off_names_the_wheel_over_a_drop_in_the_road():
    # the right track drops 80 mm 5 m ahead: the front right tire leaves the road first;
    # the single run once named the wheel from the tire states without the road (rr)
    car = ghike_shim_appendix()
    man = build_maneuver("straight", car.steering_ratio, speed_kmh=30.0, duration_s=1.0)
    s = np.linspace(-10.0, 60.0, 1401)
    man = replace(man, road=np.column_stack([s, np.zeros_like(s),
                                             np.where(s > 5.0, -0.08, 0.0)]))
    hit_s = (5.0 - car.cg_to_front_axle_m) / man.speed_m_s
    single = simulate(car, man)
    batch = simulate_batch(car, man, dt_s=2.5e-3)
    assert single.first_lift_off_wheel == "fr"
    assert mdl.CORNERS[batch.first_lift_off_wheel[0]] == "fr"
    assert single.first_lift_off_s == pytest.approx(hit_s, abs=0.01)
    assert batch.first_lift_off_s[0] == pytest.approx(hit_s, abs=0.01)


def test_braking_in_turn_holds_the_speed_until_the_brakes_come_on():
    # the speed hold once ended at 0.7 s (the car coasted through its "steady" turn)
    car = ghike_shim_appendix()
    man = build_maneuver("braking_in_turn", car.steering_ratio, pack(car)[0], speed_kmh=80.0,
                         t_brake_s=2.0)
    result = simulate(car, man)
    t = result["time_s"]
    turning = (t > 1.0) & (t < 2.0)
    assert np.all(np.abs(result["speed_kmh"][turning] - 80.0) < 0.3)
    assert np.all(result["torque_fl_Nm"][turning] > 0.0)     # driving against the drag
    braking = t > 2.2
    assert np.all(result["torque_fl_Nm"][braking] < 0.0)
    assert result["speed_kmh"][-1] < 70.0


def test_unknown_variant_is_refused_when_the_options_are_made():
    from suspkit.errors import SuspkitInputError

    with pytest.raises(SuspkitInputError, match="unknown model variant '2z'"):
        ModelOptions(variant="2z")
