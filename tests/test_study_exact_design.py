"""Design-chain study targets get their Jacobian rows exactly (the candidate's
design point as Jets through the chain's closed forms): checked against
central differences of full re-solves (the whole chain re-run on moved
corners) on the seed-002 vehicle (EcoPRT), with translation, symmetric and
rotation variables, at a point away from the file's design."""

from pathlib import Path

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from study_files import HP, VEHICLE_HEAD, vehicle_study
from study_files import VARIABLES as SHARED_VARIABLES

from suspkit.design.ride import QuarterCar, modes, peak_body_transmissibility
from suspkit.design.rollover import tilt_table_ratio
from suspkit.jet import Jet
from suspkit.study.evaluate import evaluate
from suspkit.study.spec import load_study

OUTPUTS = ("front.ride_frequency_hz", "vehicle.roll_gradient_deg_per_g",
           "vehicle.understeer_gradient_deg_per_g", "vehicle.rollover_threshold_g",
           "vehicle.tilt_table_ratio", "front.body_mode_frequency_hz",
           "front.body_damping_ratio", "front.body_peak_transmissibility",
           "front.body_peak_frequency_hz", "front.lateral_load_transfer_N",
           "vehicle.anti_dive_front_pct", "front.roll_camber_deg_per_deg",
           "front.roll_steer_deg_per_deg", "vehicle.sprung_cg_above_roll_axis_mm",
           "vehicle.mode_roll_stiffness_Nm_per_rad")
VARIABLES = SHARED_VARIABLES + '''
[[variable]]
points = ["uca_front", "uca_rear"]
axis = "z"
signs = [1, -1]
bounds_mm = [-10, 10]
[[variable]]
points = "spring_outer"
axis = "y"
bounds_mm = [-30, 30]
'''
X = np.array([3.0, -2.0, 0.7, 1.5, 8.0])       # a candidate away from the file's design


def study(folder: Path):
    targets = "".join(f'[[target]]\ndesign = "{name}"\nvalue = 1.0\n' for name in OUTPUTS)
    return load_study(vehicle_study(folder, VEHICLE_HEAD + VARIABLES + targets))


def test_design_rows_equal_central_differences_of_full_resolves(tmp_path):
    s = study(tmp_path)
    x = X
    exact = evaluate(s, 0, x, jacobian=True)
    assert exact.status == "ok"
    h = 1e-3
    fd = np.column_stack([
        (evaluate(s, 1, x + h * e).residual - evaluate(s, 2, x - h * e).residual) / (2 * h)
        for e in np.eye(len(x))])
    for row, name in enumerate(OUTPUTS):
        scale = np.abs(fd[row]).max()
        assert scale > 0.0, name                    # every output moves with the geometry
        err = np.abs(exact.jacobian[row] - fd[row]).max() / scale
        assert err < 1e-6, (name, err, exact.jacobian[row], fd[row])


@settings(max_examples=25, deadline=None)
@given(ms=st.floats(60.0, 600.0), mu=st.floats(8.0, 80.0), k=st.floats(8e3, 8e4),
       zeta=st.floats(0.05, 0.6), kt=st.floats(8e4, 4e5))
def test_quarter_car_mode_jets_are_exact_for_any_car(ms, mu, k, zeta, kt):
    """Property: for any underdamped car the mode Jets' derivatives by each
    number equal central differences (and the plain values are unchanged).
    Near critical damping a root pair meets its conjugate and its derivative
    grows without bound: cars with a mode above 0.95 of critical are left out."""
    c = 2.0 * zeta * np.sqrt(k * ms)
    base = np.array([ms, mu, k, c, kt])
    assume(all(m.damping_ratio < 0.95 for m in modes(QuarterCar(*base))))
    jets = modes(QuarterCar(*(Jet(v, np.eye(5)[i]) for i, v in enumerate(base))))
    plain = modes(QuarterCar(*base))
    for jet, value in zip(jets, plain, strict=True):
        assert jet.natural_frequency_hz.v == pytest.approx(value.natural_frequency_hz,
                                                           rel=1e-14)
    for i in range(5):
        h = 1e-5 * base[i]
        up, down = base.copy(), base.copy()
        up[i] += h
        down[i] -= h
        for j, (a, b) in enumerate(zip(modes(QuarterCar(*up)), modes(QuarterCar(*down)),
                                       strict=True)):
            fd = (a.natural_frequency_hz - b.natural_frequency_hz) / (2 * h)
            scale = abs(jets[j].natural_frequency_hz.v) / base[i]
            assert jets[j].natural_frequency_hz.d[i] == pytest.approx(fd, abs=1e-6 * scale)


def test_quarter_car_jets_match_differences():
    """The modes' root derivative, the transmissibility peak (envelope and
    implicit peak condition) and the tilt-table root, each on its own."""
    base = np.array([120.0, 15.0, 18000.0, 900.0, 150000.0])
    seed = np.eye(5)

    def car(values, jets=False):
        if jets:
            return QuarterCar(*(Jet(v, seed[i]) for i, v in enumerate(values)))
        return QuarterCar(*values)

    def flat(c):
        body, hop = modes(c)
        return [body.natural_frequency_hz, body.damping_ratio, body.damped_frequency_hz,
                hop.natural_frequency_hz, *peak_body_transmissibility(c)]

    jets = flat(car(base, jets=True))
    for i in range(5):
        h = 1e-4 * base[i]
        up, down = base.copy(), base.copy()
        up[i] += h
        down[i] -= h
        fd = (np.array(flat(car(up))) - np.array(flat(car(down)))) / (2 * h)
        exact = np.array([j.d[i] for j in jets])
        np.testing.assert_allclose(exact, fd, rtol=1e-5, atol=1e-12)
    args = np.array([1.5, 0.5, 0.4, 15000.0, 40000.0, 4.0e5])
    ttr = tilt_table_ratio(*(Jet(v, np.eye(6)[i]) for i, v in enumerate(args)))
    for i in range(6):
        h = 1e-6 * args[i]
        up, down = args.copy(), args.copy()
        up[i] += h
        down[i] -= h
        fd = (tilt_table_ratio(*up) - tilt_table_ratio(*down)) / (2 * h)
        assert ttr.d[i] == pytest.approx(fd, rel=1e-6, abs=1e-12)


def test_outputs_without_an_exact_derivative_are_named():
    """Struts that take the corner's motion ratio: none; otherwise all."""
    from dataclasses import replace

    from suspkit.study.design_targets import design_outputs, exact_outputs
    from suspkit.vehicle import load_vehicle

    hydro = load_vehicle(HP / "ghike_shim_hydro.toml")
    front = hydro.front
    overrides = {k: v for k, v in front.overrides.items() if k != "motion_ratio"}
    assert exact_outputs(replace(hydro, front=replace(front, overrides=overrides)), "front") == ()
    car = load_vehicle(HP / "ecoprt.toml")
    assert exact_outputs(car, "front") == tuple(design_outputs(car))
