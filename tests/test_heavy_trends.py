"""Seed 003's published results (spec section 9: trends only, no printed numbers)
reproduced on the spec's fixture truck (hardpoints/heavy_truck.toml), M1 against M2
(the default rigid-body reading R2), in the paper's slalom: four cones 40 m apart,
open-loop sine steer, speed held.

The speed series (Fig. 7) runs at 2 deg road-wheel steer: the paper's 8 deg exceeds
the fixture's tire grip at 60 and 90 km/h (M2 spins out at 60 km/h, both forms at
90: docs/dynamics.md; spec 8.1 calls it "physically impossible"), so the paper's
8 deg is checked at 30 km/h, the one speed the truck takes it (0.21 g).
"""

import numpy as np
import pytest

from suspkit.dynamics.maneuvers import Steering, sine_slalom
from suspkit.heavy.params import heavy_params_from_vehicle
from suspkit.heavy.simulate import HeavyOptions, simulate_heavy
from suspkit.vehicle import load_vehicle

SPEEDS_KMH = (30.0, 60.0, 90.0)


def _peaks(result) -> dict:
    return {"roll": float(np.max(np.abs(result["roll_deg"]))),
            "pitch": float(np.max(np.abs(result["pitch_deg"]))),
            "pitch_excursion": float(np.max(np.abs(result["pitch_deg"]
                                                   - result["pitch_deg"][0]))),
            "path": float(np.max(np.abs(result["y_m"]))),
            "vx_min": float(np.min(result["u_m_s"])),
            "vx_mean": float(np.mean(result["u_m_s"])),
            "ay": float(np.max(np.abs(result["ay_g"]))),
            "stopped": result.rollover_s is not None}


@pytest.fixture(scope="module")
def runs():
    """{(steer deg, speed km/h): {"M1": peaks, "M2": peaks}}."""
    truck = heavy_params_from_vehicle(load_vehicle("hardpoints/heavy_truck.toml"))
    cases = [(2.0, v) for v in SPEEDS_KMH] + [(8.0, 30.0)]
    return {(steer, v): {form: _peaks(simulate_heavy(
        truck, sine_slalom(Steering(20.0), speed_kmh=v, steer_deg=steer),
        HeavyOptions(form=form))) for form in ("M1", "M2")} for steer, v in cases}


def test_runs_stay_within_the_truck_s_grip(runs):
    for peaks in runs.values():
        for form in ("M1", "M2"):
            assert not peaks[form]["stopped"] and peaks[form]["ay"] < 0.4


def test_fig6a_fig7_m1_rolls_less_than_m2_at_every_speed_the_gap_growing(runs):
    """Figs. 6a and 7: M1 roll "considerably lower" than M2 at 30, 60 and 90 km/h and the
    gap grows with speed (here M1/M2 = 0.93 at each speed, spec C5, the gap growing with
    the lateral acceleration: 0.013, 0.051, 0.088 deg)."""
    gaps = []
    for v in SPEEDS_KMH:
        m1, m2 = runs[(2.0, v)]["M1"]["roll"], runs[(2.0, v)]["M2"]["roll"]
        assert m1 < m2
        assert m1 / m2 == pytest.approx(0.932, abs=0.01)
        gaps.append(m2 - m1)
    assert gaps[0] < gaps[1] < gaps[2]


def test_fig6b_fig7_m1_pitches_less_than_m2_at_every_speed_the_gap_growing(runs):
    """Figs. 6b and 7: M1 peak pitch angle (relative to the truck at rest, as plotted)
    lower than M2 at every speed, the gap growing with speed; 1.2-1.5 % of the peak, not
    "considerable". Most of that peak is the straight-running trim from the drag's
    moment at the 1.9 m center of pressure (0.0095 deg at 60 km/h), where M1 is stiffer
    in pitch (a^2 K_f + b^2 K_r - M_s g h against M g h)."""
    gaps = []
    for v in SPEEDS_KMH:
        m1, m2 = runs[(2.0, v)]["M1"]["pitch"], runs[(2.0, v)]["M2"]["pitch"]
        assert m1 < m2
        gaps.append(m2 - m1)
    assert gaps[0] < gaps[1] < gaps[2]


def test_fig6b_slalom_pitch_excursion_is_reproduced_at_90_kmh_only(runs):
    """Fig. 6b read as the slalom's own pitch excursion (from the straight-running
    trim): M1 < M2 only at 90 km/h; at 30 and 60 km/h M1's is larger by 2-4 %: its sprung
    CG 30 mm behind G couples bounce into pitch (-M_s x_s in eqs 4c/4e, with the vertical
    kinematics' V_y theta heave at twice the steer frequency); setting M_s x_s = 0 brings
    M1 to M2's value. Pinned so that a change to the reconstruction shows."""
    for v, m1_lower in ((30.0, False), (60.0, False), (90.0, True)):
        m1 = runs[(2.0, v)]["M1"]["pitch_excursion"]
        m2 = runs[(2.0, v)]["M2"]["pitch_excursion"]
        assert (m1 < m2) == m1_lower
        assert m1 == pytest.approx(m2, rel=0.05)


def test_fig5b_m1_path_magnitude_lower(runs):
    """Fig. 5b (60 km/h), and at 30 and 90 km/h: the M1 path has the lower lateral
    magnitude (M2's extra roll moves more load at the rear, 60 % of the roll stiffness,
    and it turns more), the gap growing with speed."""
    gaps = []
    for v in SPEEDS_KMH:
        m1, m2 = runs[(2.0, v)]["M1"]["path"], runs[(2.0, v)]["M2"]["path"]
        assert m1 < m2
        gaps.append(m2 - m1)
    assert gaps[0] < gaps[1] < gaps[2]


def test_fig5a_longitudinal_velocity_is_not_reproduced(runs):
    """Fig. 5a: the paper has M1's V_x lower. Not reproduced: with the speed held, M1's
    and M2's V_x agree within 2e-5 relative and M1's is the (marginally) higher one, the
    sign of M2's larger tire slip (more roll, more load transfer). This pins the
    reconstruction's result so that a change to it shows."""
    for v in SPEEDS_KMH:
        m1, m2 = runs[(2.0, v)]["M1"], runs[(2.0, v)]["M2"]
        for key in ("vx_min", "vx_mean"):
            assert m1[key] == pytest.approx(m2[key], rel=2e-5)
            assert m1[key] >= m2[key]


def test_paper_steer_8_deg_at_30_kmh_m1_lower_roll_pitch_and_path(runs):
    """The paper's 8 deg road-wheel slalom (Fig. 4 input) at 30 km/h: M1 lower in roll,
    pitch and path than M2 (Figs. 5b, 6, 7 at the paper's input)."""
    m1, m2 = runs[(8.0, 30.0)]["M1"], runs[(8.0, 30.0)]["M2"]
    for key in ("roll", "pitch", "path"):
        assert m1[key] < m2[key]
    assert m1["ay"] == pytest.approx(0.21, abs=0.01)
