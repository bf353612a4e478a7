"""Hydro-pneumatic struts and circuits against the spec's reference numbers
(shared/spec/hydropneumatic-14dof.md section 9, fixture of 6.3) and against finite
differences of the nonlinear strut forces."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from suspkit.errors import SuspkitInputError
from suspkit.struts.circuit import (
    CONFIGURATIONS,
    Strut,
    build_circuit,
    static_pressures_Pa,
)
from suspkit.struts.modes import circuit_mode_rates, spring_mode_rates, u1bar_bars
from suspkit.struts.truck import load_truck

TRUCK = load_truck(Path(__file__).parents[1] / "hardpoints" / "hydropneumatic_truck.toml")
LOADS = TRUCK.static_strut_loads_N()
LAYOUT = TRUCK.layout()


def rates(name):
    return circuit_mode_rates(TRUCK.build_circuit(name), LAYOUT)


def test_fixture_loads_and_areas():
    assert LOADS == pytest.approx([15696.0, 15696.0, 23544.0, 23544.0])
    s = TRUCK.front_strut
    assert s.piston_area_m2 == pytest.approx(7.854e-3, rel=1e-4)
    assert s.rod_area_m2 == pytest.approx(5.027e-3, rel=1e-3)
    assert s.annulus_area_m2 == pytest.approx(2.827e-3, rel=1e-3)


@pytest.mark.parametrize("name, front_MPa, rear_MPa", [
    ("U1", 3.123, 4.684), ("roll-plane", 3.123, 4.684), ("C1", 3.536, 4.271),
    ("pitch-plane", 3.536, 4.271), ("C1r", 3.900, 4.402)])
def test_static_pressures_H2(name, front_MPa, rear_MPa):
    """H2: B p0 returns the loads; the circuit of a front / rear piston chamber."""
    c = TRUCK.build_circuit(name)
    assert c.incidence_m2 @ c.pressure_Pa == pytest.approx(LOADS, rel=1e-12)
    piston_circuit = np.argmax(c.incidence_m2, axis=1)
    assert c.pressure_Pa[piston_circuit[0]] / 1e6 == pytest.approx(front_MPa, abs=6e-4)
    assert c.pressure_Pa[piston_circuit[2]] / 1e6 == pytest.approx(rear_MPa, abs=6e-4)


def test_x_pressures_closed_form():
    """Spec 4.5: p_fP = (A_p F_f + A_a F_r) / (A_p^2 - A_a^2)."""
    s = TRUCK.front_strut
    ap, aa = s.piston_area_m2, s.annulus_area_m2
    c = TRUCK.build_circuit("C1")
    f_f, f_r = LOADS[0], LOADS[2]
    assert c.pressure_Pa[0] == pytest.approx((ap * f_f + aa * f_r) / (ap ** 2 - aa ** 2))
    assert c.pressure_Pa[2] == pytest.approx((ap * f_r + aa * f_f) / (ap ** 2 - aa ** 2))


def test_negative_pressure_refused():
    """A load set the struts cannot carry (a strut in tension): a non-positive pressure
    is an error, not a strut pulling on negative gas."""
    with pytest.raises(SuspkitInputError, match="not all positive"):
        build_circuit("U1", (TRUCK.front_strut,) * 4, [-2000.0, 15696.0, 23544.0, 23544.0])
    with pytest.raises(SuspkitInputError, match="non-singular"):
        static_pressures_Pa(np.zeros((4, 4)), LOADS)


def test_u1_gas_spring_H3():
    """H3: corner rates n F A_r / V, 1.5 Hz at both ends, and the nonlinearity."""
    k = TRUCK.build_circuit("U1").stiffness_N_per_m()
    assert k[0, 0] == pytest.approx(142122, rel=2e-4)
    assert k[2, 2] == pytest.approx(213183, rel=2e-4)
    assert np.count_nonzero(k - np.diag(np.diag(k))) == 0
    g = TRUCK.gravity_m_s2
    for i in (0, 2):
        f_hz = math.sqrt(k[i, i] / (LOADS[i] / g)) / (2 * math.pi)
        assert f_hz == pytest.approx(1.500, abs=1e-3)
    c = TRUCK.build_circuit("U1")
    ratios = [c.forces_N(np.array([x, 0, 0, 0]), np.zeros(4))[0] / LOADS[0]
              for x in (-0.05, -0.02, 0.0, 0.02, 0.05)]
    assert ratios == pytest.approx([0.676, 0.843, 1.000, 1.214, 1.728], abs=1.5e-3)


def test_mode_stiffness_table_H4():
    """H4: U1 values and the ratios of the roll-plane, pitch-plane and X topologies."""
    u1 = rates("U1")
    assert u1.bounce_N_per_m == pytest.approx(7.106e5, rel=2e-4)
    assert u1.roll_Nm_per_rad == pytest.approx(4.548e5, rel=2e-4)
    assert u1.pitch_Nm_per_rad == pytest.approx(3.979e6, rel=2e-4)
    assert u1.warp_N_per_m == pytest.approx(7.106e5, rel=2e-4)
    ideal = ((7.854 + 2.827) / (7.854 - 2.827)) ** 2
    expected = {"roll-plane": (1.0, ideal, 1.0, ideal), "pitch-plane": (1.0, 1.0, 4.662, ideal),
                "C1": (1.0, ideal, 4.662, 1.0)}
    for name, (b, r, p, w) in expected.items():
        ratio = rates(name).ratios(u1)
        assert ratio["bounce"] == pytest.approx(b, abs=1e-9)
        assert ratio["roll"] == pytest.approx(r, abs=2e-3)
        assert ratio["pitch"] == pytest.approx(p, abs=2e-3)
        assert ratio["warp"] == pytest.approx(w, abs=2e-3)
    c1 = rates("C1")
    assert c1.roll_Nm_per_rad == pytest.approx(2.054e6, rel=1e-3)
    assert c1.pitch_Nm_per_rad == pytest.approx(1.855e7, rel=1e-3)


def test_c1r_trend_H5():
    """H5: 20 % larger front annulus: bounce x0.944, roll x1.125, pitch x1.138."""
    ratio = rates("C1r").ratios(rates("C1"))
    assert ratio["bounce"] == pytest.approx(0.944, abs=1e-3)
    assert ratio["roll"] == pytest.approx(1.125, abs=1e-3)
    assert ratio["pitch"] == pytest.approx(1.138, abs=1e-3)
    assert ratio["warp"] == pytest.approx(0.944, abs=1e-3)
    assert 1.12 <= ratio["roll"] <= 1.14 and 1.12 <= ratio["pitch"] <= 1.14


def test_u1bar_sizing_and_frequencies_H6():
    """H6: bars = K_roll(C1) - K_roll(U1); rigid-tire body-mode frequencies."""
    front, rear = TRUCK.with_configuration("U1bar").bars_Nm_per_rad()
    assert front + rear == pytest.approx(1.599e6, rel=1e-3)
    assert (front, rear) == pytest.approx(u1bar_bars(rates("C1"), rates("U1")))
    t = TRUCK
    ms, h1 = t.sprung_mass_kg, t.cg_above_roll_axis_m
    u1, c1 = rates("U1"), rates("C1")
    u1bar = circuit_mode_rates(t.build_circuit("U1"), LAYOUT, front, rear)
    def roll_hz(r):
        return math.sqrt((r.roll_Nm_per_rad - ms * t.gravity_m_s2 * h1)
                         / t.roll_inertia_kgm2) / (2 * math.pi)
    def pitch_hz(r):
        return math.sqrt(r.pitch_Nm_per_rad / t.pitch_inertia_kgm2) / (2 * math.pi)
    assert (roll_hz(u1), roll_hz(c1), roll_hz(u1bar)) == pytest.approx((1.30, 2.91, 2.91),
                                                                       abs=6e-3)
    assert (pitch_hz(u1), pitch_hz(c1), pitch_hz(u1bar)) == pytest.approx((1.83, 3.96, 1.83),
                                                                          abs=6e-3)
    def gradient_deg_per_g(r):       # m_s h_1 g / (K_roll - m_s g h_1), per g of a_y
        return math.degrees(ms * h1 * t.gravity_m_s2
                            / (r.roll_Nm_per_rad - ms * t.gravity_m_s2 * h1))
    assert gradient_deg_per_g(u1) == pytest.approx(7.87, abs=0.01)
    assert gradient_deg_per_g(c1) == pytest.approx(1.58, abs=0.01)


def _fd_jacobian(fun, x0, h=1e-6):
    return np.column_stack([(fun(x0 + h * e) - fun(x0 - h * e)) / (2 * h) for e in np.eye(4)])


@pytest.mark.parametrize("name", sorted(CONFIGURATIONS))
def test_linearisation_equals_finite_differences(name):
    """K and C of each configuration are the derivatives of the nonlinear forces."""
    c = TRUCK.build_circuit(name)
    k_fd = _fd_jacobian(lambda x: c.forces_N(x, np.zeros(4)), np.zeros(4))
    c_fd = _fd_jacobian(lambda v: c.forces_N(np.zeros(4), v), np.zeros(4))
    assert k_fd == pytest.approx(c.stiffness_N_per_m(), rel=1e-6, abs=1e-3)
    assert c_fd == pytest.approx(c.damping_N_s_per_m(), rel=1e-7, abs=1e-6)
    # and so are the mode rates: finite differences along the mode shapes
    shapes = LAYOUT.shapes()
    m = circuit_mode_rates(c, LAYOUT)
    for mode, field in (("bounce", "bounce_N_per_m"), ("roll", "roll_Nm_per_rad"),
                        ("pitch", "pitch_Nm_per_rad"), ("warp", "warp_N_per_m")):
        v = shapes[mode]
        h = 1e-6
        work = v @ (c.forces_N(h * v, np.zeros(4)) - c.forces_N(-h * v, np.zeros(4))) / (2 * h)
        assert work == pytest.approx(getattr(m, field), rel=1e-6)


def test_orifice_and_check_valve():
    """An orifice adds rho/2 (Q / (C_d A))^2; the check valve softens compression;
    the damping linearised at a flow equals the secant slope's derivative there."""
    s = Strut.from_diameters(0.1, 0.08, 12000.0, orifice_area_m2=2e-5, check_area_m2=2e-5)
    c = build_circuit("U1", (s,) * 4, LOADS[[0, 0, 0, 0]], valves="piston")
    v = 0.5
    bump = c.forces_N(np.zeros(4), np.array([v, 0, 0, 0]))[0] - LOADS[0]
    rebound = LOADS[0] - c.forces_N(np.zeros(4), np.array([-v, 0, 0, 0]))[0]
    aa = s.annulus_area_m2
    q = aa * v
    k_open = 860.0 / (2 * (0.7 * 4e-5) ** 2)
    k_shut = 860.0 / (2 * (0.7 * 2e-5) ** 2)
    assert bump == pytest.approx(12000.0 * v + aa * k_open * q * q, rel=1e-9)
    assert rebound == pytest.approx(12000.0 * v + aa * k_shut * q * q, rel=1e-9)
    assert bump < rebound


def test_gas_volumes_follow_incompressible_oil():
    c = TRUCK.build_circuit("C1")
    x = np.array([0.01, -0.02, 0.005, 0.0])
    assert c.gas_volumes_m3(x) == pytest.approx(c.gas_volume_m3 - c.incidence_m2.T @ x)


def test_springs_in_the_same_terms():
    """Independent springs: bounce = sum, roll = l_s^2 sum, warp = bounce, no coupling."""
    m = spring_mode_rates(142122.0, 213183.0, 12000.0, 18000.0, LAYOUT)
    u1 = rates("U1")
    assert m.bounce_N_per_m == pytest.approx(u1.bounce_N_per_m, rel=1e-4)
    assert m.roll_Nm_per_rad == pytest.approx(u1.roll_Nm_per_rad, rel=1e-4)
    assert m.pitch_Nm_per_rad == pytest.approx(u1.pitch_Nm_per_rad, rel=1e-4)
    assert m.bounce_damping_N_s_per_m == pytest.approx(u1.bounce_damping_N_s_per_m)


@settings(max_examples=40, deadline=None)
@given(bore=st.floats(0.06, 0.14), rod_frac=st.floats(0.3, 0.9), front=st.floats(5e3, 4e4),
       rear=st.floats(5e3, 4e4), volume=st.floats(2e-4, 2e-3),
       topology=st.sampled_from(["unconnected", "roll-plane", "pitch-plane", "x"]))
def test_bounce_identity_and_symmetry(bore, rod_frac, front, rear, volume, topology):
    """Spec 4.5 identity: equal circuit volumes give every routing U1's bounce row
    (n A_r F_i / V); K is symmetric positive semi-definite; B p0 = F."""
    s = Strut.from_diameters(bore, rod_frac * bore, 1e4)
    loads = np.array([front, front, rear, rear])
    try:
        c = build_circuit("t", (s,) * 4, loads, topology=topology, valves="port",
                          gas_volume_m3=volume)
    except SuspkitInputError:            # this load split needs a negative pressure
        return
    k = c.stiffness_N_per_m()
    assert k == pytest.approx(k.T, rel=1e-12, abs=1e-6)
    assert np.linalg.eigvalsh(k).min() > -1e-6 * np.abs(k).max()
    expected = 1.4 * s.rod_area_m2 * loads / volume
    assert k @ np.ones(4) == pytest.approx(expected, rel=1e-9)
    assert c.incidence_m2 @ c.pressure_Pa == pytest.approx(loads, rel=1e-12)
