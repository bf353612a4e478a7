"""Conformance of every shipped corner file (discovered from hardpoints/: any
TOML with a ``type`` and a ``[points]`` table, so a new example joins by being
there) against the independent natural-coordinate reference.

Per corner, along bump, roll and steer states of the main path
(:mod:`suspkit.sweep`, :class:`suspkit.linkage.Axle`), both sides:

- closure: the sweep tables' residual and the reference's own check of the
  main path's points below 1e-9 mm;
- agreement: every reference metric (camber, toe, steering axis values,
  half-track and wheelbase change, spring and damper length, rocker angle)
  equals the sweep's column to 1e-6 deg / 1e-6 mm, the points to 1e-6 mm;
- statics: the main path's member and joint forces equal the reference's
  Lagrange multipliers, and the main path's spring force does the virtual work
  of the tire wrench and the bar torque along the reference's exact travel
  tangent (1e-9 relative to the load).

The default run takes three states per sweep; ``-m slow`` runs the long form.
"""

from pathlib import Path

import numpy as np
import pytest
from shipped import corner_files

from suspkit.hardpoints import load_corner
from suspkit.linkage import Axle
from suspkit.loads.load import WheelLoad, upright_wrench
from suspkit.loads.reference import reference_loads
from suspkit.loads.statics import Statics
from suspkit.reference_solver import (
    closure_residual_mm,
    describe,
    reference_metrics,
    solve_reference,
    travel_motion,
)
from suspkit.sweep import bump_sweep, roll_sweep, steer_sweep

ANGLE_TOL_DEG = 1e-6
LENGTH_TOL_MM = 1e-6
CLOSURE_TOL_MM = 1e-9
STATICS_REL = 1e-9
LOAD = WheelLoad(fx_N=-1900.0, fy_N=2700.0, fz_N=3800.0, mz_Nm=-45.0,
                 spin_torque_to_chassis=0.3, spin_torque_to_upright=0.6, arb_torque_Nm=25.0)
SCALE_N = 3800.0


FILES = corner_files()
#: (bump +-mm, roll +-deg, rack +-mm, states per sweep)
FAST = (20.0, 1.5, 10.0, 3)
LONG = (40.0, 3.0, 20.0, 21)


def test_the_shipped_corners_are_found():
    assert len(FILES) >= 6
    assert {p.stem for p in FILES} >= {"ecoprt_front", "macpherson_hatchback", "pushrod_fsae"}


def assert_metrics_agree(table: dict, reference: dict, suffix: str = ""):
    for name, expected in reference.items():
        if name == "arb_deg" or name + suffix not in table:   # the sweep reports bar rates
            continue
        tol = ANGLE_TOL_DEG if name.endswith("_deg") else LENGTH_TOL_MM
        np.testing.assert_allclose(table[name + suffix], expected, rtol=0, atol=tol,
                                   err_msg=name + suffix)


def assert_states_agree(corner, motion):
    """The main path's states against the reference solved at the same inputs."""
    reference = solve_reference(corner, motion.travel_mm, motion.rack_mm)
    for i, state in enumerate(motion):
        points = dict(state.points_mm, spin_axis=state.spin_axis)
        assert closure_residual_mm(corner, points, state.travel_mm,
                                   state.rack_mm) < CLOSURE_TOL_MM
        for name, point in state.points_mm.items():
            np.testing.assert_allclose(point, reference[name][i], rtol=0, atol=LENGTH_TOL_MM,
                                       err_msg=name)
    return reference


def assert_statics_conform(corner, linkage, motion):
    statics = Statics(linkage, axial_split=0.3)
    wheel_body = describe(corner).wheel_body
    for state in motion:
        mine, theirs = statics.solve(state, LOAD), reference_loads(corner, state, LOAD, 0.3)
        assert theirs.residual_N < STATICS_REL * SCALE_N
        tol = STATICS_REL * SCALE_N
        assert set(mine.members_N) == set(theirs.members_N)
        for key, value in mine.members_N.items():
            assert value == pytest.approx(theirs.members_N[key], abs=tol), key
        for a, b in ((mine.upright_joints, theirs.upright_joints),
                     (mine.chassis_pickups, theirs.chassis_pickups)):
            assert set(a) == set(b)
            for key, jf in a.items():
                np.testing.assert_allclose(jf.force_N, b[key].force_N, rtol=0, atol=tol,
                                           err_msg=key)
                np.testing.assert_allclose(jf.moment_Nm, b[key].moment_Nm, rtol=0, atol=tol,
                                           err_msg=key)
        # virtual work of the main path's spring force on the reference's exact tangent
        p = state.points_mm
        velocity, omega = travel_motion(corner, dict(p, spin_axis=state.spin_axis),
                                        state.travel_mm, state.rack_mm)
        w = omega[wheel_body]
        force, moment, _ = upright_wrench(LOAD, p["contact"], p["wheel_center"],
                                          state.spin_axis)
        power = (force @ (velocity["wheel_center"] + np.cross(w, p["contact"]
                                                             - p["wheel_center"]))
                 + moment @ w)
        if "arb" in omega:
            power += 1000.0 * LOAD.arb_torque_Nm * omega["arb"][1] * corner.y_sign
        u = p["spring_outer"] - p["spring_inner"]
        u /= np.linalg.norm(u)
        spring_power = mine.spring_force_N * (u @ (velocity["spring_outer"]
                                                   - velocity["spring_inner"]))
        assert power == pytest.approx(spring_power, rel=STATICS_REL, abs=STATICS_REL * SCALE_N)


def conform(path: Path, ranges: tuple) -> None:
    bump, roll, rack_max, n = ranges
    left = load_corner(path)
    travel = np.linspace(-bump, bump, n)
    axle = Axle(left)
    table = bump_sweep(left, travel_mm=travel).columns
    assert np.max(table["closure_residual_mm"]) < CLOSURE_TOL_MM
    motion = axle.solve(travel, -travel)           # both sides, opposite travel
    for corner, side in ((axle.left_corner, motion.left), (axle.right_corner, motion.right)):
        assert np.max(side.residual_mm) < CLOSURE_TOL_MM
        assert_states_agree(corner, side)
    assert_metrics_agree(table, reference_metrics(left, solve_reference(left, travel)))
    rolled = roll_sweep(left, roll_deg=np.linspace(-roll, roll, n)).columns
    assert np.max(rolled["closure_residual_mm"]) < CLOSURE_TOL_MM
    for corner, suffix in ((axle.left_corner, "_left"), (axle.right_corner, "_right")):
        assert_metrics_agree(rolled, reference_metrics(corner, solve_reference(
            corner, rolled["travel_mm" + suffix])), suffix)
    if left.steered:
        rack = np.linspace(-rack_max, rack_max, n)
        steered = steer_sweep(left, rack_mm=rack, travel_mm=0.5 * bump).columns
        assert np.max(steered["closure_residual_mm"]) < CLOSURE_TOL_MM
        for corner, suffix in ((axle.left_corner, "_left"), (axle.right_corner, "_right")):
            assert_metrics_agree(steered, reference_metrics(corner, solve_reference(
                corner, np.full(n, 0.5 * bump), rack)), suffix)
        statics_motion = axle.left.solve_path(np.full(n, 0.5 * bump), rack)
    else:
        statics_motion = axle.left.solve_path(travel)
    assert_statics_conform(axle.left_corner, axle.left, statics_motion)


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_corner_conforms(path):
    conform(path, FAST)


@pytest.mark.slow
@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_corner_conforms_long(path):
    conform(path, LONG)
