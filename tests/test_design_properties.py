"""Closed-form checks and invariants of the design functions: inverses
round-trip, hand-computed bar and spring cases, limits of the quarter car."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from suspkit.design import arb, rates, ride, rollover, understeer
from suspkit.errors import SuspkitInputError

RATE = st.floats(1e3, 5e5)
RATIO = st.floats(0.2, 1.5)
TRACK = st.floats(0.5, 2.0)
MASS = st.floats(5.0, 2000.0)


@given(RATE, RATIO)
def test_spring_and_wheel_rate_round_trip(spring, ratio):
    wheel = rates.wheel_rate_N_per_m(spring, ratio)
    assert rates.spring_rate_N_per_m(wheel, ratio) == pytest.approx(spring, rel=1e-12)


@given(RATE, st.floats(1.01, 100.0))
def test_ride_and_wheel_rate_round_trip(wheel, tire_factor):
    tire = wheel * tire_factor
    ride_rate = rates.ride_rate_N_per_m(wheel, tire)
    assert ride_rate < min(wheel, tire)
    assert rates.wheel_rate_for_ride_rate_N_per_m(ride_rate, tire) == pytest.approx(
        wheel, rel=1e-9)


@given(st.floats(0.3, 30.0), MASS)
def test_frequency_and_rate_round_trip(frequency, mass):
    rate = rates.rate_for_frequency_N_per_m(frequency, mass)
    assert rates.ride_frequency_hz(rate, mass) == pytest.approx(frequency, rel=1e-12)


@given(RATE, TRACK)
def test_roll_stiffness_and_wheel_rate_round_trip(wheel, track):
    roll = rates.axle_roll_stiffness_Nm_per_rad(wheel, track)
    assert rates.wheel_rate_for_roll_stiffness_N_per_m(roll, track) == pytest.approx(
        wheel, rel=1e-12)


@given(st.floats(1e3, 2e4), st.floats(0.1, 1.0), st.floats(2e-3, 0.5), st.booleans())
def test_roll_gradient_and_stiffness_round_trip(weight, arm, gradient, overturning):
    stiffness = rates.roll_stiffness_for_gradient_Nm_per_rad(weight, arm, gradient,
                                                             overturning=overturning)
    assert rates.roll_gradient_rad_per_g(weight, arm, stiffness, overturning=overturning) \
        == pytest.approx(gradient, rel=1e-9)


@given(st.floats(1e3, 2e4), st.floats(0.1, 1.0), st.floats(5e3, 1e5), st.floats(1.01, 3.0))
def test_stiffer_never_rolls_more(weight, arm, stiffness, factor):
    if stiffness <= weight * arm * 1.001:
        return
    for overturning in (True, False):
        soft = rates.roll_gradient_rad_per_g(weight, arm, stiffness, overturning=overturning)
        stiff = rates.roll_gradient_rad_per_g(weight, arm, stiffness * factor,
                                              overturning=overturning)
        assert stiff < soft


@given(st.floats(10.0, 5e4), RATIO, st.floats(0.05, 0.4), TRACK)
def test_bar_twist_and_roll_stiffness_round_trip(twist, ratio, lever, track):
    roll = arb.arb_roll_stiffness_Nm_per_rad(twist, ratio, lever, track)
    assert arb.twist_rate_for_roll_stiffness_Nm_per_rad(roll, ratio, lever, track) \
        == pytest.approx(twist, rel=1e-12)


@settings(max_examples=40)
@given(st.floats(0.01, 0.05), st.floats(0.3, 1.2), st.one_of(st.none(), st.floats(1e-3, 6e-3)))
def test_bar_diameter_and_twist_rate_round_trip(diameter, length, wall):
    if wall is not None and 2 * wall >= diameter:
        wall = diameter / 4
    twist = arb.bar_twist_rate_Nm_per_rad(diameter, length, wall_m=wall)
    assert arb.bar_diameter_for_twist_rate_m(twist, length, wall_m=wall) == pytest.approx(
        diameter, rel=1e-9)


def test_bar_rate_by_hand():
    # 20 mm solid steel bar, 600 mm active length: G J / L by hand.
    j = math.pi * 0.020**4 / 32                  # 1.5708e-8 m^4
    assert arb.bar_twist_rate_Nm_per_rad(0.020, 0.6, 79.3e9) == pytest.approx(
        79.3e9 * j / 0.6, rel=1e-12)
    assert 79.3e9 * j / 0.6 == pytest.approx(2076.1, rel=1e-4)
    # A 25 x 3 mm tube: J = pi (25^4 - 19^4) / 32 mm^4.
    j_tube = math.pi * (0.025**4 - 0.019**4) / 32
    assert arb.bar_twist_rate_Nm_per_rad(0.025, 0.6, 79.3e9, wall_m=0.003) == pytest.approx(
        79.3e9 * j_tube / 0.6, rel=1e-12)


def test_ride_frequency_of_a_known_mass_spring():
    # 1000 kg on (2 pi)^2 kN/m rings at exactly 1 Hz.
    assert rates.ride_frequency_hz((2 * math.pi) ** 2 * 1000.0, 1000.0) == pytest.approx(1.0)


def test_arb_required_is_zero_when_springs_meet_the_target():
    tires = arb.tire_roll_stiffness_Nm_per_rad(2e5, 1.5)
    springs = 30000.0
    target = rates.series_rate(springs, tires)
    assert arb.required_arb_roll_stiffness_Nm_per_rad(target, springs, tires) == \
        pytest.approx(0.0, abs=1e-8)
    with pytest.raises(SuspkitInputError, match="springs alone"):
        arb.required_arb_roll_stiffness_Nm_per_rad(target * 0.9, springs, tires)


def test_quarter_car_limits():
    # A near-rigid tire and a feather-light wheel: the body mode is the
    # single mass on the wheel rate, and the static gain is 1.
    car = ride.QuarterCar(300.0, 1e-3, 30000.0, 0.0, 1e12)
    body, _ = ride.modes(car)
    assert body.natural_frequency_hz == pytest.approx(rates.ride_frequency_hz(30000.0, 300.0),
                                                      rel=1e-6)
    assert body.damping_ratio == pytest.approx(0.0, abs=1e-9)
    real = ride.QuarterCar(300.0, 35.0, 30000.0, 2000.0, 2e5)
    body_gain, wheel_gain = ride.transmissibility(real, [1e-4])
    assert body_gain[0] == pytest.approx(1.0, rel=1e-6)
    assert wheel_gain[0] == pytest.approx(1.0, rel=1e-6)
    body, hop = ride.modes(real)
    assert 0.0 < body.damping_ratio < 1.0
    assert body.damped_frequency_hz == pytest.approx(
        body.natural_frequency_hz * math.sqrt(1 - body.damping_ratio**2), rel=1e-9)
    assert hop.natural_frequency_hz > body.natural_frequency_hz


@settings(max_examples=30)
@given(st.floats(200.0, 2500.0))
def test_more_damping_lowers_the_body_peak(damping):
    light = ride.QuarterCar(300.0, 35.0, 30000.0, damping, 2e5)
    heavy = ride.QuarterCar(300.0, 35.0, 30000.0, damping * 1.5, 2e5)
    assert ride.peak_body_transmissibility(heavy)[1] < ride.peak_body_transmissibility(light)[1]


def test_aligning_torque_matches_gillespie_closed_form():
    # Equal pneumatic trail p on both axles: N = p C, and the extra
    # understeer is W (p / L) (C_f + C_r) / (C_f C_r) (Gillespie eq 6-28).
    c_f, c_r, p, a, b = 1600.0, 1700.0, 0.03, 1.1, 1.4
    weight = 12000.0
    terms = understeer.understeer_terms(weight * b / (a + b), weight * a / (a + b), a, b,
                                        c_f, c_r, front_aligning_stiffness_Nm_per_deg=p * c_f,
                                        rear_aligning_stiffness_Nm_per_deg=p * c_r)
    assert terms.aligning_torque_deg_per_g == pytest.approx(
        weight * p / (a + b) * (c_f + c_r) / (c_f * c_r), rel=1e-9)


def test_understeer_gains_and_speeds():
    k, wheelbase = 2.0, 2.6
    v_char = understeer.characteristic_speed_m_per_s(k, wheelbase)
    gain = understeer.yaw_rate_gain_per_s(np.linspace(1.0, 3 * v_char, 301), k, wheelbase)
    # An understeering car's yaw-rate gain peaks at its characteristic speed.
    speeds = np.linspace(1.0, 3 * v_char, 301)
    assert speeds[np.argmax(gain)] == pytest.approx(v_char, rel=0.02)
    # Neutral steer: a_y / delta = V^2 / (57.3 g L).
    assert understeer.lateral_acceleration_gain_g_per_deg(20.0, 0.0, wheelbase) == \
        pytest.approx(400.0 / (math.degrees(1) * 9.81 * wheelbase))
    assert understeer.characteristic_speed_m_per_s(-1.0, wheelbase) is None
    v_crit = understeer.critical_speed_m_per_s(-1.0, wheelbase)
    assert understeer.lateral_acceleration_gain_g_per_deg(v_crit * 0.999, -1.0, wheelbase) > 100


@given(st.floats(0.5, 2.0), st.floats(0.3, 1.5), st.floats(1e4, 1e6))
def test_suspended_threshold_below_ssf(track, height, stiffness):
    weight, arm = 5000.0, 0.8 * height
    if stiffness <= weight * arm * 1.01:
        return
    threshold = rollover.suspended_threshold_g(track, height, arm, weight, stiffness, 4e5)
    assert threshold < rollover.static_stability_factor(track, height)
    stiffer = rollover.suspended_threshold_g(track, height, arm, weight, stiffness * 2, 4e5)
    assert stiffer > threshold
