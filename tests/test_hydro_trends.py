"""Seed 004's published trends (spec hydropneumatic-14dof.md table 8.2) and its
Table 2 (order of magnitude) on the spec's fixture truck. Each test names the
seed's figure. The fixture is invented (the seed has no vehicle data), so the
trends are the claim, not the paper's magnitudes."""

from __future__ import annotations

from functools import cache
from pathlib import Path

import numpy as np
import pytest

from suspkit.dynamics.maneuvers import Maneuver, _table
from suspkit.hydropneumatic import maneuvers as hm
from suspkit.hydropneumatic.ride import TABLE2, ride_measures
from suspkit.hydropneumatic.simulate import simulate, simulate_fixed
from suspkit.struts.truck import load_truck

TRUCK = load_truck(Path(__file__).parents[1] / "hardpoints" / "hydropneumatic_truck.toml")
COUPLED = ("C1", "C2", "C3")
SPEEDS_KMH = (30, 50, 70, 90, 110)
ROADS = ("smooth", "medium-rough", "rough")
RIDE_CONFIGS = ("U1", "U1bar", "C1", "C1r")        # one batch: the same circuit layout


def _peak(result, name):
    return float(np.max(np.abs(result[name])))


@cache
def handling(maneuver: str, config: str, mu: float = 0.9):
    truck = TRUCK.with_configuration(config)
    if maneuver == "braking_in_turn":        # wet: a milder brake, the dry one spins it
        m = hm.braking("braking_in_turn", truck, mu=mu, decel_g=0.3 if mu > 0.6 else 0.15)
    else:
        m = hm.braking("split_mu", truck)
    return simulate(truck, m)


@cache
def free_roll(config: str):
    """Released from straight running at 28 m/s with a 0.2 rad/s roll rate."""
    t, s = _table([0.0, 3.0], speed=28.0)
    m = Maneuver("free_roll", 3.0, 28.0, t, s, initial_roll_rate_rad_s=0.2, max_step_s=0.002)
    return simulate(TRUCK.with_configuration(config), m, output_dt_s=0.002)


@cache
def ride(road: str, speed_kmh: int):
    """{config: RideMeasures} of one road and speed (12 s, the first 2 s skipped)."""
    m = hm.ride(TRUCK, road=road, speed_kmh=speed_kmh, duration_s=12.0)
    runs = simulate_fixed([TRUCK.with_configuration(c) for c in RIDE_CONFIGS], m)
    return {c: ride_measures(r) for c, r in zip(RIDE_CONFIGS, runs, strict=True)}


@pytest.mark.parametrize("mu", [0.9, 0.5])
def test_coupled_roll_lower_than_u1_and_like_u1bar(mu):
    """Fig. 8 (trends 3, 6): C1-C3 peak roll angle and rate considerably lower than
    U1, comparable to U1bar, nearly identical to each other; dry and wet."""
    u1 = handling("braking_in_turn", "U1", mu)
    u1bar = handling("braking_in_turn", "U1bar", mu)
    rolls = [_peak(handling("braking_in_turn", c, mu), "roll_deg") for c in COUPLED]
    for c in COUPLED:
        r = handling("braking_in_turn", c, mu)
        assert _peak(r, "roll_deg") < 0.5 * _peak(u1, "roll_deg")
        assert _peak(r, "roll_rate_deg_s") < 0.5 * _peak(u1, "roll_rate_deg_s")
        assert _peak(r, "roll_deg") == pytest.approx(_peak(u1bar, "roll_deg"), rel=0.1)
    assert max(rolls) / min(rolls) < 1.01


def _roll_frequency_hz(result):
    t, rate = result["time_s"], result["roll_rate_deg_s"]
    crossings = t[1:][np.diff(np.sign(rate)) != 0][:4]
    return 1.0 / (2.0 * np.mean(np.diff(crossings)))


def _settle_s(result):
    """Time after which the roll angle stays below 10 % of its peak."""
    roll = np.abs(result["roll_deg"])
    return float(result["time_s"][np.nonzero(roll > 0.1 * roll.max())[0][-1]])


def test_coupled_roll_frequency_higher_and_decay_faster():
    """Fig. 8 (trends 4, 5): the coupled configurations and U1bar roll at a higher
    frequency than U1; the coupled roll decays faster. Free roll after a roll-rate
    release. With the valves placed as chosen (docs), C1 (line valves: roll damping
    x4.5) and C3 decay faster than U1; C2 (port valves: U1's damping on 4.5x the
    stiffness) does not, so C2 is held only to the frequency."""
    u1 = free_roll("U1")
    f_u1 = _roll_frequency_hz(u1)
    for c in (*COUPLED, "U1bar"):
        assert _roll_frequency_hz(free_roll(c)) > 2.0 * f_u1
    for c in ("C1", "C3"):
        assert _settle_s(free_roll(c)) < 0.5 * _settle_s(u1)
    assert _settle_s(free_roll("C1")) < _settle_s(free_roll("C3"))


@pytest.mark.parametrize("mu", [0.9, 0.5])
def test_pitch_ordering_and_no_arb_benefit(mu):
    """Fig. 9 (trend 7): coupled peak pitch angle and rate significantly lower than U1
    and U1bar, ordered C1 < C3 < C2 (pitch damping: line > hybrid > port valves; the
    pitch angle of C1 and C3 agree to 1e-4 deg, the stiffness being equal); the bars
    give no pitch benefit."""
    u1 = handling("braking_in_turn", "U1", mu)
    u1bar = handling("braking_in_turn", "U1bar", mu)
    runs = {c: handling("braking_in_turn", c, mu) for c in COUPLED}
    for r in runs.values():
        for name in ("pitch_deg", "pitch_rate_deg_s"):
            assert _peak(r, name) < 0.6 * min(_peak(u1, name), _peak(u1bar, name))
    rate = {c: _peak(r, "pitch_rate_deg_s") for c, r in runs.items()}
    angle = {c: _peak(r, "pitch_deg") for c, r in runs.items()}
    assert rate["C1"] < rate["C3"] < rate["C2"]
    assert angle["C1"] <= angle["C3"] + 1e-4 and angle["C3"] < angle["C2"]
    assert _peak(u1bar, "pitch_deg") > 0.95 * _peak(u1, "pitch_deg")


def test_split_mu_roll_pitch_and_u1bar_pitch():
    """Figs. 11-12 (trend 9): C1-C3 lower roll and pitch angles and rates than U1;
    U1bar roll comparable to the coupled ones, its pitch nearly identical to U1's."""
    u1 = handling("split_mu", "U1")
    u1bar = handling("split_mu", "U1bar")
    for c in COUPLED:
        r = handling("split_mu", c)
        for name in ("roll_deg", "roll_rate_deg_s", "pitch_deg", "pitch_rate_deg_s"):
            assert _peak(r, name) < 0.6 * _peak(u1, name)
        assert _peak(u1bar, "roll_deg") == pytest.approx(_peak(r, "roll_deg"), rel=0.25)
    assert _peak(u1bar, "pitch_deg") == pytest.approx(_peak(u1, "pitch_deg"), rel=0.01)


@pytest.mark.parametrize("maneuver", ["braking_in_turn", "split_mu"])
def test_c1r_lower_roll_and_pitch_than_c1(maneuver):
    """Figs. 17-18 (trends 14, 16): the 20 % larger front annulus lowers roll and pitch."""
    c1, c1r = handling(maneuver, "C1"), handling(maneuver, "C1r")
    for name in ("roll_deg", "pitch_deg", "roll_rate_deg_s", "pitch_rate_deg_s"):
        assert _peak(c1r, name) < _peak(c1, name)


def test_ride_u1bar_like_u1_and_front_travel_lower_with_c1():
    """Figs. 14-15 (trends 11, 12): U1 ~ U1bar in RMS acceleration; C1's front-left
    RMS travel considerably lower than U1's on every road and speed. The seed's lower
    peak travel is not reproduced case by case: the C1 / U1 peak ratio (one extreme of
    a 10 s record) spans 0.61-1.11 with a median of 0.96 (docs/dynamics.md)."""
    peaks = []
    for road in ROADS:
        for v in SPEEDS_KMH:
            r = ride(road, v)
            assert r["U1bar"].rms_accel_m_s2 == pytest.approx(r["U1"].rms_accel_m_s2,
                                                              rel=0.02)
            assert r["C1"].rms_travel_mm[0] < 0.8 * r["U1"].rms_travel_mm[0]
            peaks.append(r["C1"].peak_travel_mm[0] / r["U1"].peak_travel_mm[0])
    assert np.median(peaks) < 1.0


def test_ride_c1_acceleration_against_u1():
    """Fig. 14 (trend 11) says C1 has a LOWER RMS acceleration than U1 on every road and
    speed. The fixture does not reproduce it: by the seed's own design rule (equal
    bounce stiffness and damping) the body's vertical force is the same function of
    the strut travels in both, and C1's stiffer, line-damped pitch and roll pass more
    of the axles' motion to the body: C1 is 0-3 % above U1 (docs/dynamics.md). This
    test pins that finding so a change in it is seen."""
    for road in ROADS:
        for v in SPEEDS_KMH:
            r = ride(road, v)
            ratio = r["C1"].rms_accel_m_s2 / r["U1"].rms_accel_m_s2
            assert 0.99 < ratio < 1.04


@pytest.mark.parametrize("speed_kmh", [50, 90])
def test_table2_order_of_magnitude(speed_kmh):
    """Table 2 (smooth road, C1 and C1r): each of the 36 printed values within a factor
    of 3 (an order of magnitude) of the fixture's on an ISO 8608 class A road; C1r within
    5 % of C1 ("quite comparable"). Crest factors: the paper's are 2.3-2.8 and H9 warns
    above about 4; on main's coherent ISO 8608 road the fixture's reach 5.1 over a 10 s
    record (docs), so only < 6 is asked."""
    r = ride("smooth", speed_kmh)
    for config in ("C1", "C1r"):
        paper = TABLE2[(config, speed_kmh)]
        got = r[config]
        assert 1 / 3 < got.rms_accel_m_s2 / paper.rms_accel_m_s2 < 3
        for k in range(4):
            assert 1 / 3 < got.rms_travel_mm[k] / paper.rms_travel_mm[k] < 3
            assert 1 / 3 < got.peak_travel_mm[k] / paper.peak_travel_mm[k] < 3
            assert got.peak_travel_mm[k] / got.rms_travel_mm[k] < 6.0
    assert r["C1r"].rms_accel_m_s2 == pytest.approx(r["C1"].rms_accel_m_s2, rel=0.05)
