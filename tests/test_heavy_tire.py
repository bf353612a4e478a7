"""The heavy-truck Magic Formula set (suspkit.heavy.tire: Goodyear G275 MSA
335/65R22.5, 95 psi, MF-Tyre 5.0) against its own MF 5.2 closed forms, and the reason
for it: it does not saturate at truck loads."""

import math

import numpy as np
import pytest

from suspkit.dynamics.tire import magic_formula_vector, tire_forces_array
from suspkit.heavy.tire import TRUCK_MAGIC_FORMULA

FZ0 = 29912.0


@pytest.fixture(scope="module")
def truck():
    return magic_formula_vector(TRUCK_MAGIC_FORMULA)


def test_cornering_stiffness_is_the_mf52_load_curve(truck):
    """Ky = PKY1 FZ0 sin(2 atan(Fz / (PKY2 FZ0))): 199 kN/rad (6.67 Fz) at FNOMIN."""
    for fz in (10e3, FZ0, 40e3):
        _, fy = tire_forces_array(0.0, 1e-7, fz, truck)
        expected = 9.5432 * FZ0 * math.sin(2.0 * math.atan(fz / (2.4559 * FZ0)))
        assert -fy / 1e-7 == pytest.approx(expected, rel=1e-5)
    assert 9.5432 * math.sin(2.0 * math.atan(1 / 2.4559)) == pytest.approx(6.67, abs=0.005)


def test_lateral_force_keeps_rising_with_load_over_the_truck_range(truck):
    """At every slip angle up to the file's 0.19 rad, |Fy| rises with load from 5 to
    60 kN (the 1987 car polynomials peak at 22.9 kN and reach zero at 45.7 kN); the
    friction falls gently with load (PDY2 < 0): peak mu_y 1.1188 sin(PCY1 pi/2) = 0.82
    at FZ0 as the slip grows without bound."""
    loads = np.linspace(5e3, 60e3, 23)
    for alpha in (0.02, 0.05, 0.1, 0.19):
        _, fy = tire_forces_array(0.0, alpha, loads, truck)
        assert np.all(np.diff(-fy) > 0.0)
        assert np.all(np.diff(-fy / loads) < 0.0)
    _, fy = tire_forces_array(0.0, 1.5, FZ0, truck)
    assert -fy / FZ0 == pytest.approx(1.1188 * math.sin(0.54764 * math.pi / 2), abs=0.03)


def test_iso_signs_and_no_force_free_rolling(truck):
    fx, fy = tire_forces_array(0.0, 0.0, FZ0, truck)
    assert fx == 0.0 and fy == 0.0
    _, fy = tire_forces_array(0.0, 0.05, FZ0, truck)
    assert fy < 0.0
