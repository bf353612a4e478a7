"""The Magic Formula tire (suspkit.dynamics.tire) against its closed-form values with the
default coefficients (CommonRoad's ADAMS-handbook set): peak friction D / Fz = PDX1 and
PDY1 at the nominal load, cornering stiffness dFy/dalpha = PKY1 Fz at zero slip, the ISO
signs, no force when free rolling upright, and combined slip below pure slip."""

import numpy as np
import pytest

from suspkit.dynamics.tire import DEFAULT_MAGIC_FORMULA, magic_formula_vector, tire_forces_array

MF = magic_formula_vector(None)
FZ_N = DEFAULT_MAGIC_FORMULA["FZ0"]          # nominal load: dfz = 0


def test_peak_friction_is_pdx1_and_pdy1_at_the_nominal_load():
    slip = np.linspace(0.0, 0.6, 6001)
    fx, _ = tire_forces_array(slip, 0.0, FZ_N, MF)
    _, fy = tire_forces_array(0.0, slip, FZ_N, MF)
    assert np.max(fx) / FZ_N == pytest.approx(1.1739, rel=1e-4)       # docstring: 1.17
    assert -np.min(fy) / FZ_N == pytest.approx(1.0489, rel=1e-4)      # docstring: 1.05


def test_slip_stiffnesses_at_zero_slip_are_pkx1_and_pky1_times_the_load():
    h = 1e-7
    fx, _ = tire_forces_array(h, 0.0, FZ_N, MF)
    _, fy = tire_forces_array(0.0, h, FZ_N, MF)
    assert float(fx) / h == pytest.approx(22.303 * FZ_N, rel=1e-5)
    assert float(fy) / h == pytest.approx(-21.92 * FZ_N, rel=1e-5)    # 21.9 Fz per rad


def test_iso_signs_and_no_force_when_free_rolling_or_unloaded():
    fx, fy = tire_forces_array(np.array([0.05, -0.05, 0.0, 0.0, 0.0]),
                               np.array([0.0, 0.0, 0.05, -0.05, 0.0]), FZ_N, MF)
    assert fx[0] > 0 > fx[1]                  # driving slip pushes forward
    assert fy[2] < 0 < fy[3]                  # positive slip angle pulls to the right
    assert fx[4] == 0.0 and fy[4] == 0.0      # free rolling, upright
    unloaded = tire_forces_array(0.1, 0.1, 0.0, MF)
    assert float(unloaded[0]) == 0.0 and float(unloaded[1]) == 0.0


def test_combined_slip_stays_below_pure_slip():
    kappa, alpha = np.meshgrid(np.linspace(0.02, 0.3, 8), np.linspace(0.02, 0.3, 8))
    fx, fy = tire_forces_array(kappa, alpha, FZ_N, MF)
    fx0, _ = tire_forces_array(kappa, 0.0, FZ_N, MF)
    _, fy0 = tire_forces_array(0.0, alpha, FZ_N, MF)
    assert np.all(np.abs(fx) < np.abs(fx0)) and np.all(np.abs(fy) < np.abs(fy0))
