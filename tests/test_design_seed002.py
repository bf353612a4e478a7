"""Seed 002 (EcoPRT gen 2.5) chapters 4-5, number by number, from the
paper's own inputs through the pure design functions.

Where the paper is inconsistent the test checks the correct formula and says
what the paper printed. The paper's track: section 4.3 lists t = 0.711 m, but
Table 2 and the hardpoints give 0.771 m, and every number it prints from
eq 4.5 on (SSF, roll rates, bars) was computed with 0.771 m, except eq 4.16.
"""

import math

import pytest

from suspkit.design import arb, rates, ride
from suspkit.design import load_transfer as lt
from suspkit.design import rollover as ro
from suspkit.design import understeer as us

TRACK_M = 0.771
CG_HEIGHT_M = 0.62
ROLL_ARM_M = 0.542          # H, CG above the roll axis
WEIGHT_N = 5000.0           # W_t
A_M, B_M, L_M = 0.8, 0.978, 1.778
TIRE_RATE_N_PER_M = 200000.0
ROLL_AXIS_HEIGHT_M = 0.0779  # z_r, the mean of 80.9 and 75.0 mm
FRONT_ROLL_NM_PER_RAD, REAR_ROLL_NM_PER_RAD = 10170.0, 9145.0   # eq 4.28a


def close(value, published, rel=1e-3):
    return value == pytest.approx(published, rel=rel)


def test_static_stability_factor_table5():
    assert close(ro.static_stability_factor(TRACK_M, CG_HEIGHT_M), 0.622)
    # TTR 0.614 and SPR 1.622 of Table 5 are not reproducible: for a rigid
    # vehicle both equal the SSF (the tilt angle is atan(SSF) = 31.9 deg) and
    # the printed SPR is SSF + 1.
    assert ro.tilt_table_angle_deg(0.622) == pytest.approx(31.88, abs=0.01)
    rigid = ro.tilt_table_ratio(TRACK_M, CG_HEIGHT_M, ROLL_ARM_M, 4905.0, 1e14, 1e14)
    assert rigid == pytest.approx(ro.static_stability_factor(TRACK_M, CG_HEIGHT_M), rel=1e-6)


def test_banked_rigid_threshold_eq_4_3():
    # a_y/g = t/2h + alpha (small angle): eq 4.5's SSF 0.622 on a level road,
    # plus the bank in radians; the section 4.3.1 bank of 10 deg adds 0.1745 g.
    assert close(ro.banked_rigid_threshold_g(TRACK_M, CG_HEIGHT_M, 0.0), 0.622)
    assert close(ro.banked_rigid_threshold_g(TRACK_M, CG_HEIGHT_M, 10.0), 0.622 + 0.1745)
    assert ro.banked_rigid_threshold_g(TRACK_M, CG_HEIGHT_M, -10.0) < 0.622


def test_tilt_table_ratio_with_compliance():
    # On the table only W cos(alpha) loads the springs: TTR lies between the
    # suspended threshold (the side-pull ratio) and the SSF, and solves its
    # own equation.
    args = (TRACK_M, CG_HEIGHT_M, ROLL_ARM_M, 4905.0, 19315.0, TIRE_RATE_N_PER_M)
    ttr = ro.tilt_table_ratio(*args)
    assert ro.suspended_threshold_g(*args) < ttr < ro.static_stability_factor(TRACK_M,
                                                                               CG_HEIGHT_M)
    alpha = math.atan(ttr)
    tilted = (*args[:3], 4905.0 * math.cos(alpha), *args[4:])
    assert ttr == pytest.approx(ro.suspended_threshold_g(*tilted), rel=1e-9)


def test_suspended_threshold_at_final_roll_stiffness():
    # "The rollover threshold at this stiffness is 0.5138g": eq 4.18 with
    # K_phi = 19315 Nm/rad, one tire's 200000 N/m as the side's tire rate, and
    # m = 500 kg (mg = 4905 N, not the 5000 N of section 4.3).
    threshold = ro.suspended_threshold_g(TRACK_M, CG_HEIGHT_M, ROLL_ARM_M, 500 * 9.81,
                                         19315.0, TIRE_RATE_N_PER_M)
    assert close(threshold, 0.5138, rel=2e-4)
    # Both outside tires carry the weight at lift-off: with 2 x 200000 N/m the
    # threshold is higher.
    assert ro.suspended_threshold_g(TRACK_M, CG_HEIGHT_M, ROLL_ARM_M, 4905.0, 19315.0,
                                    2 * TIRE_RATE_N_PER_M) > threshold


def test_suspended_threshold_tends_to_ssf_minus_tire_term():
    stiff = ro.suspended_threshold_g(TRACK_M, CG_HEIGHT_M, ROLL_ARM_M, 4905.0, 1e12, 2e5)
    ssf = ro.static_stability_factor(TRACK_M, CG_HEIGHT_M)
    assert stiff == pytest.approx(ssf - ro.tire_compliance_g(4905.0, TRACK_M, 2e5), rel=1e-6)


def test_minimum_spring_rate_eq_4_16():
    # The paper prints K_s >= 10528.63 N/m: 2 mgH / t^2 with t = 0.711 m (and
    # mg about 4910 N). With the car's real 0.771 m track the bound is lower.
    assert close(ro.minimum_wheel_rate_N_per_m(500 * 9.81, ROLL_ARM_M, 0.711), 10528.63,
                 rel=1.5e-3)
    assert ro.minimum_wheel_rate_N_per_m(500 * 9.81, ROLL_ARM_M, TRACK_M) == pytest.approx(
        2 * 4905.0 * 0.542 / 0.771**2)


def test_roll_gradient_first_pass_and_final():
    # eq 4.27 / 4.28b: W H / K with W = 5000 N (the text writes W' but
    # computes with W), no overturning term.
    first = rates.roll_gradient_rad_per_g(WEIGHT_N, ROLL_ARM_M, 15000.0, overturning=False)
    final = rates.roll_gradient_rad_per_g(WEIGHT_N, ROLL_ARM_M, 19315.0, overturning=False)
    assert close(math.degrees(first), 10.359, rel=1e-3)   # paper: -0.1808 rad/g
    assert close(math.degrees(final), 8.04, rel=1e-3)


def test_banked_turn_eq_4_19_to_4_25():
    # The text says R = 50 m, eq 4.19 divides by 45 m; the paper prints
    # A = 0.5091 g but its A_y and W' follow from 15^2 / (9.81 x 45) = 0.5097 g.
    turn = lt.banked_turn(15.0, 45.0, 10.0)
    assert close(turn.lateral_g, 0.3284, rel=1e-3)       # paper: -0.3284 g (its sign)
    effective = WEIGHT_N * turn.weight_factor
    assert close(effective, 5366.0, rel=2e-4)
    assert close(effective * B_M / L_M, 2951.5, rel=2e-4)
    assert close(effective * A_M / L_M, 2414.9, rel=2e-4)


def _paper_transfer(share_of_weight, roll_share):
    turn = lt.banked_turn(15.0, 45.0, 10.0)
    # eq 4.29-4.30: total weight as the rolling weight, the mean roll-axis
    # height z_r at both axles (Milliken uses each axle's own roll center),
    # no unsprung term.
    return lt.lateral_load_transfer(turn.lateral_g, TRACK_M, WEIGHT_N, share_of_weight,
                                    roll_share, ROLL_ARM_M, ROLL_AXIS_HEIGHT_M)


def test_lateral_load_transfer_eq_4_29_4_30():
    total = FRONT_ROLL_NM_PER_RAD + REAR_ROLL_NM_PER_RAD
    front = _paper_transfer(B_M / L_M, FRONT_ROLL_NM_PER_RAD / total)
    rear = _paper_transfer(A_M / L_M, REAR_ROLL_NM_PER_RAD / total)
    assert close(front.total_N, 699.11, rel=1e-3)
    assert close(rear.total_N, 621.26, rel=1e-3)
    assert front.unsprung_N == 0.0
    assert front.elastic_N + front.geometric_N == pytest.approx(front.total_N)


def test_wheel_loads_eq_4_31():
    front = lt.wheel_loads(2951.5, 699.11)
    rear = lt.wheel_loads(2414.9, 621.26)
    assert (front.outside_N, front.inside_N) == pytest.approx((2174.86, 776.64), abs=0.01)
    assert (rear.outside_N, rear.inside_N) == pytest.approx((1828.71, 586.19), abs=0.01)
    assert not front.lifted and not rear.lifted


def test_ride_rate_and_frequency_eq_4_33_4_34():
    assert rates.rate_for_travel_N_per_m(2174.86 - 1375.0, 0.040) == pytest.approx(19996.5)
    assert rates.rate_for_travel_N_per_m(1828.71 - 1125.0, 0.040) == pytest.approx(17592.75)
    # eq 4.34 divides by the whole corner weight W_f / 2 (spec section 5).
    assert close(rates.ride_frequency_hz(19996.5, 1375.0 / 9.81), 1.902, rel=1e-3)


def test_rear_ride_rate_eq_4_36():
    # A 2.187 Hz target on a 1125 N corner needs 21654 N/m; the paper prints
    # 23122 N/m (2.26 Hz) and carries 23122 on into eq 4.38 and 4.40.
    rear = rates.rate_for_frequency_N_per_m(2.187, 1125.0 / 9.81)
    assert rear == pytest.approx(21654.1, rel=1e-4)
    assert rates.ride_frequency_hz(23122.0, 1125.0 / 9.81) == pytest.approx(2.262, rel=1e-3)


def test_spring_roll_rates_eq_4_37_4_38():
    assert close(rates.axle_roll_stiffness_Nm_per_rad(19996.5, TRACK_M), 5943.5, rel=1e-4)
    assert close(rates.axle_roll_stiffness_Nm_per_rad(23122.0, TRACK_M), 6872.5, rel=1e-4)


def test_wheel_rates_eq_4_39_4_40():
    front = rates.wheel_rate_for_ride_rate_N_per_m(19996.5, TIRE_RATE_N_PER_M)
    rear = rates.wheel_rate_for_ride_rate_N_per_m(23122.0, TIRE_RATE_N_PER_M)
    assert close(front, 22218.0, rel=1e-4)
    assert close(rear, 26145.0, rel=1e-4)


def test_arb_roll_stiffness_eq_4_41_4_42():
    tires = arb.tire_roll_stiffness_Nm_per_rad(TIRE_RATE_N_PER_M, TRACK_M)
    front = arb.required_arb_roll_stiffness_Nm_per_rad(
        FRONT_ROLL_NM_PER_RAD, rates.axle_roll_stiffness_Nm_per_rad(22218.0, TRACK_M), tires)
    rear = arb.required_arb_roll_stiffness_Nm_per_rad(
        REAR_ROLL_NM_PER_RAD, rates.axle_roll_stiffness_Nm_per_rad(26145.0, TRACK_M), tires)
    assert close(front, 5665.3, rel=1e-4)
    assert close(rear, 3036.8, rel=2e-4)


def test_spring_rates_eq_4_43_4_44():
    # The paper prints 82171 N/m; 22218 / 0.52^2 = 82167 N/m.
    assert close(rates.spring_rate_N_per_m(22218.0, 0.52), 82171.0, rel=1e-4)
    assert close(rates.spring_rate_N_per_m(26145.0, 0.49), 108892.0, rel=1e-5)


def test_bar_twist_rates_eq_4_45_4_46():
    front = arb.twist_rate_for_roll_stiffness_Nm_per_rad(5665.3, 0.23, 0.095, TRACK_M)
    rear = arb.twist_rate_for_roll_stiffness_Nm_per_rad(3036.8, 0.23, 0.095, TRACK_M)
    assert close(front, 1625.79, rel=1e-4)
    assert close(rear, 871.48, rel=1e-4)
    assert close(math.radians(front), 28.4, rel=2e-3)   # Nm/deg


def test_understeer_gradient_eq_5_10_and_characteristic_speed():
    # The paper divides the AXLE loads (2750 / 2250 N) by ONE tire's 803.5
    # N/deg, i.e. treats 803.5 as the axle's stiffness. With two tires per
    # axle (1607 N/deg) the gradient is half: 0.311 deg/g.
    assert close(us.tire_understeer_deg_per_g(2750.0, 2250.0, 803.5, 803.5), 0.6223, rel=1e-4)
    assert close(us.tire_understeer_deg_per_g(2750.0, 2250.0, 1607.0, 1607.0), 0.3111,
                 rel=1e-3)
    speed = us.characteristic_speed_m_per_s(0.6223, L_M)
    assert close(speed / 0.44704, 89.5, rel=2e-3)        # "89.5 mph" (and "90 mph")
    assert us.critical_speed_m_per_s(0.6223, L_M) is None
    # Gen 2: K = -0.8001 deg/g oversteer, critical speed "78 mph".
    assert close(us.critical_speed_m_per_s(-0.8001, L_M) / 0.44704, 78.9, rel=2e-3)


def test_quarter_car_section_4_4_inputs():
    # Tables 7-8 print 1.78 / 2.15 Hz damped and 1.47 / 1.49 peak gain. The
    # model of eq 4.47-4.53 with the listed parameters gives 1.92 / 2.31 Hz
    # damped (2.19 / 2.63 Hz undamped) and peaks of 1.58 / 1.63: the paper's
    # numbers cannot be reproduced from what it lists. The rear wheel hop,
    # "a second peak around 15 Hz", does match.
    front = ride.QuarterCar(118.25, 10.0, 22218.0, 1750.0, TIRE_RATE_N_PER_M)
    rear = ride.QuarterCar(96.75, 25.0, 26145.0, 1750.0, TIRE_RATE_N_PER_M)
    body_f, _ = ride.modes(front)
    body_r, hop_r = ride.modes(rear)
    assert body_f.damped_frequency_hz == pytest.approx(1.919, abs=2e-3)
    assert body_r.damped_frequency_hz == pytest.approx(2.313, abs=2e-3)
    assert hop_r.natural_frequency_hz == pytest.approx(14.15, abs=0.05)
    assert ride.peak_body_transmissibility(front)[1] == pytest.approx(1.581, abs=2e-3)
    assert ride.peak_body_transmissibility(rear)[1] == pytest.approx(1.633, abs=2e-3)


def test_understeer_terms_table_9():
    # Table 9: K_phi = 8.05 deg/g, roll steer eps_f = -0.156 deg/g (already
    # times the roll gradient), roll camber 6.2 deg/g front and rear. In ISO
    # signs the front roll steer is +0.156 / 8.05 deg/deg (steer into the
    # turn), which takes 0.156 deg/g of understeer away, as eq 5.21 gives.
    # Equal roll camber on equal tires front and rear cancels (eq 5.22). The
    # paper prints no total for eq 5.24 (no camber stiffness or aligning data).
    terms = us.understeer_terms(
        2750.0, 2250.0, A_M, B_M, 803.5, 803.5, roll_gradient_deg_per_g=8.05,
        front_roll_steer_deg_per_deg=0.156 / 8.05, rear_roll_steer_deg_per_deg=0.0,
        front_camber_stiffness_N_per_deg=50.0, rear_camber_stiffness_N_per_deg=50.0,
        front_roll_camber_deg_per_deg=6.2 / 8.05, rear_roll_camber_deg_per_deg=6.2 / 8.05)
    assert terms.roll_steer_deg_per_g == pytest.approx(-0.156)
    assert terms.camber_thrust_deg_per_g == pytest.approx(0.0, abs=1e-12)
    assert terms.total_deg_per_g == pytest.approx(0.6223 - 0.156, rel=1e-3)
