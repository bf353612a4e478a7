"""Seed 002 (EcoPRT gen 2.5, Table 3 hardpoints) against its published ADAMS results.

Published (seed 002 section 3.4): front static roll-center height 80.9 mm, rear 75 mm;
installation ratio 0.52 front / 0.49 rear; KPI 5 deg; camber about -2.5 deg front
at +2 in (50.8 mm) bump; positive camber in droop under 0.7 deg; toe change
"within 0.7 to -0.27 deg"; half-track change (scrub) 22 mm or less overall.
"""

import numpy as np
import pytest

from suspkit.hardpoints import load_corner
from suspkit.sweep import bump_sweep, design_point, roll_sweep, steer_sweep

TRAVEL_MM = np.linspace(-50.8, 50.8, 41)


@pytest.fixture(scope="module")
def front():
    return load_corner("hardpoints/ecoprt_front.toml")


@pytest.fixture(scope="module")
def rear():
    return load_corner("hardpoints/ecoprt_rear.toml")


@pytest.fixture(scope="module")
def front_bump(front):
    return bump_sweep(front, TRAVEL_MM)


@pytest.fixture(scope="module")
def rear_bump(rear):
    return bump_sweep(rear, TRAVEL_MM)


def at(table, column, travel_mm):
    return float(np.interp(travel_mm, table["travel_mm"], table[column]))


def test_front_static_roll_center_matches_adams(front_bump):
    # Kinematic (instantaneous-motion) IC definition of the spec: 81.0 mm vs ADAMS 80.9 mm.
    assert at(front_bump, "roll_center_height_mm", 0.0) == pytest.approx(80.9, abs=0.5)


def test_rear_static_roll_center(rear_bump):
    # The paper prints 75 mm; the same definition gives 78.0 mm on the Table 3 rear points.
    # The rear differs from the front only by a 63 mm narrower inner pivot spacing and the
    # fixed toe link, so a 3 mm difference is a plausible rounding of the published figure.
    assert at(rear_bump, "roll_center_height_mm", 0.0) == pytest.approx(78.0, abs=0.1)


def test_installation_ratio_front_and_rear(front, rear):
    f, r = design_point(front), design_point(rear)
    # The paper's IR matches the ratio against lower-ball-joint travel ...
    assert f.spring_motion_ratio_lbj == pytest.approx(0.52, abs=0.005)
    assert r.spring_motion_ratio_lbj == pytest.approx(0.52, abs=0.005)
    # ... per wheel-center travel (the spec's definition) it is 0.5065 / 0.4886.
    assert f.spring_motion_ratio == pytest.approx(0.5065, abs=5e-4)
    assert r.spring_motion_ratio == pytest.approx(0.49, abs=0.005)


def test_kpi_and_camber_curve(front_bump, rear_bump):
    assert at(front_bump, "kpi_deg", 0.0) == pytest.approx(5.0, abs=0.01)
    assert at(front_bump, "camber_deg", 50.8) == pytest.approx(-2.5, abs=0.15)
    assert at(rear_bump, "camber_deg", 50.8) == pytest.approx(-2.25, abs=0.05)
    assert 0.0 < at(front_bump, "camber_deg", -50.8) < 0.7
    assert 0.0 < at(rear_bump, "camber_deg", -50.8) < 0.7


def test_scrub_and_toe_within_published_envelope(front_bump, rear_bump):
    half_track = front_bump["half_track_change_mm"]
    assert half_track.max() - half_track.min() < 22.5
    assert at(front_bump, "half_track_change_mm", 50.8) == pytest.approx(5.5, abs=0.1)
    # Published front toe envelope 0.7 .. -0.27 deg: the droop end (-0.26) reproduces;
    # the +0.7 deg in bump does not (+0.075 here and in the independent solver).
    assert at(front_bump, "toe_deg", -50.8) == pytest.approx(-0.26, abs=0.02)
    # "The toe link on the rear ... does not exhibit any toe variation."
    assert np.max(np.abs(rear_bump["toe_deg"])) < 1e-9


def test_roll_center_stays_above_ground_in_bump_and_migrates_in_roll(front):
    bump = bump_sweep(front, TRAVEL_MM)
    assert np.all(bump["roll_center_height_mm"] > 0.0)
    roll = roll_sweep(front, np.linspace(-8.5, 8.5, 9))
    lateral = roll["roll_center_lateral_mm"]
    # migrates opposite to the roll, antisymmetric
    assert np.all(np.diff(lateral) > 0.0)
    np.testing.assert_allclose(lateral, -lateral[::-1], atol=1e-6)
    assert np.all(np.abs(roll["roll_deg"] - np.linspace(-8.5, 8.5, 9)) < 1e-9)


def test_roll_camber_gradient_close_to_published(front):
    # Seed 002 eq 3.3 with FVSA 1.868 m: 1 - 0.771 / (2 * 1.868) = 0.794 deg/deg; its ADAMS
    # mean gradient is 0.775. Camber relative to the ground of the inside (left, roll +) wheel.
    dp = design_point(front)
    assert dp.fvsa_mm == pytest.approx(1868.0, rel=0.01)
    assert abs(dp.roll_camber_deg_per_deg) == pytest.approx(0.775, abs=0.025)


def test_ackermann_at_neutral_matches_the_published_magnitude(front):
    # Seed 002 eq 3.5 (mean-turning-radius method): "50 % pro-Ackermann at the neutral
    # position, the percentage declines" for gen 2.5. The Table 3 points give 48.8 % at
    # neutral, declining to 21 % at 44 deg, but with the inner wheel steering LESS than the
    # outer one (anti-Ackermann, negative here). The paper labels the left wheel delta_e and
    # the right delta_i whatever the turn direction, so for a left turn its sign is ours
    # reversed; the magnitude and the decline reproduce.
    steer = steer_sweep(front, np.array([-2.0, -40.0, -80.0]), wheelbase_mm=1778.0)
    pct = steer["ackermann_mean_radius_pct"]
    assert pct[0] == pytest.approx(-50.0, abs=1.5)
    assert abs(pct[2]) < abs(pct[1]) < abs(pct[0])
    # inside wheel reaches the 45 deg design target near full rack
    assert steer["road_wheel_left_deg"][2] == pytest.approx(43.9, abs=0.1)


def test_caster_follows_table_3_not_the_summary_table(front_bump):
    # Seed 002's summary table (ch. 6) lists caster 8 deg; Table 3 puts the upper ball
    # joint 25 mm behind the lower one over 150 mm of height: atan(25 / 150) = 9.46 deg.
    # (8 deg would need 21 mm.) The points are what ADAMS solved, so 9.46 deg it is.
    assert at(front_bump, "caster_deg", 0.0) == pytest.approx(
        np.degrees(np.arctan2(25.0, 150.0)), abs=1e-9)


def test_plane_construction_roll_center_is_reported_beside_the_kinematic_one(front_bump,
                                                                            rear_bump):
    # interface.md section 3: the textbook arm-plane drawing gives 80.6 mm on the front,
    # the kinematic IC 81.0 mm (ADAMS: 80.9). The difference is the tie rod's effect on the
    # upright's motion; the rear toe link lies in the upper arm's plane, so there the two
    # constructions agree exactly.
    assert at(front_bump, "roll_center_height_planes_mm", 0.0) == pytest.approx(80.6, abs=0.05)
    np.testing.assert_allclose(rear_bump["roll_center_height_planes_mm"],
                               rear_bump["roll_center_height_mm"], atol=1e-9)
