"""The Pinocchio sweeps agree with the independent scipy reference solver.

Over full bump, roll, steer and bump x steer sweeps of all four suspension
types, both sides: angles within 1e-6 deg, lengths within 1e-6 mm, the
Pinocchio closure residual below 1e-9 mm; motion ratios against central
differences of the reference's spring length; instant centers and roll center
against central differences of the reference's upright motion.
"""

import numpy as np
import pytest

from suspkit.errors import LinkageLockupError
from suspkit.hardpoints import load_corner
from suspkit.linkage import build_linkage
from suspkit.reference_solver import (
    closure_residual_mm,
    instant_centers,
    reference_metrics,
    roll_center,
    solve_reference,
    solve_reference_grid,
    upright_motion_fd,
)
from suspkit.sweep import bump_sweep, grid_sweep, roll_sweep, steer_sweep

ANGLE_TOL_DEG = 1e-6
LENGTH_TOL_MM = 1e-6
RESIDUAL_TOL_MM = 1e-9
FD_STEP_MM = 1e-3

# (file, full bump travel +-mm, rack +-mm or 0 for a fixed toe link, roll +-deg)
CASES = [
    ("hardpoints/ecoprt_front.toml", 50.8, 25.0, 3.0),
    ("hardpoints/ecoprt_rear.toml", 50.8, 0.0, 3.0),
    ("hardpoints/macpherson_hatchback.toml", 80.0, 25.0, 4.0),
    ("hardpoints/pushrod_fsae.toml", 30.0, 25.0, 2.5),
    ("hardpoints/pullrod_fsae.toml", 30.0, 0.0, 2.5),
    ("hardpoints/sla_upper_spring.toml", 60.0, 30.0, 3.0),
]
IDS = [c[0].split("/")[-1].removesuffix(".toml") for c in CASES]


def corners(path):
    left = load_corner(path)
    return left, left.mirrored()


def assert_metrics_agree(table: dict, reference: dict, suffix: str = "", rows=slice(None)):
    """Every reference metric equals the table's column (name + suffix)."""
    for name, expected in reference.items():
        if name == "arb_deg":               # the sweep reports its rate (checked separately)
            continue
        got = np.asarray(table[name + suffix])[rows]
        tol = ANGLE_TOL_DEG if name.endswith("_deg") else LENGTH_TOL_MM
        np.testing.assert_allclose(got, expected, rtol=0, atol=tol, err_msg=name + suffix)


def fd_motion_ratio(corner, travel, rack=0.0, key="spring_length_mm"):
    """-dL/ds of the reference's length ``key`` by central differences."""
    up = reference_metrics(corner, solve_reference(corner, travel + FD_STEP_MM, rack))[key]
    down = reference_metrics(corner, solve_reference(corner, travel - FD_STEP_MM, rack))[key]
    return -(up - down) / (2 * FD_STEP_MM)


@pytest.mark.parametrize(("path", "travel_max", "rack_max", "roll_max"), CASES, ids=IDS)
def test_bump_points_agree_both_sides(path, travel_max, rack_max, roll_max):
    travel = np.linspace(-travel_max, travel_max, 21)
    for corner in corners(path):
        reference = solve_reference(corner, travel)
        states = build_linkage(corner).solve_path(travel)
        for i, state in enumerate(states):
            assert state.closure_residual_mm < RESIDUAL_TOL_MM
            for name, point in state.points_mm.items():
                np.testing.assert_allclose(point, reference[name][i], rtol=0,
                                           atol=LENGTH_TOL_MM, err_msg=name)
            np.testing.assert_allclose(state.spin_axis, reference["spin_axis"][i], rtol=0,
                                       atol=1e-9)
            points = dict(state.points_mm, spin_axis=state.spin_axis)
            assert closure_residual_mm(corner, points, travel[i], 0.0) < RESIDUAL_TOL_MM


@pytest.mark.parametrize(("path", "travel_max", "rack_max", "roll_max"), CASES, ids=IDS)
def test_bump_sweep_agrees(path, travel_max, rack_max, roll_max):
    travel = np.linspace(-travel_max, travel_max, 41)
    for corner in corners(path):
        table = bump_sweep(corner, travel_mm=travel).columns
        assert np.max(table["closure_residual_mm"]) < RESIDUAL_TOL_MM
        assert_metrics_agree(table, reference_metrics(corner, solve_reference(corner, travel)))
        np.testing.assert_allclose(table["spring_motion_ratio"],
                                   fd_motion_ratio(corner, travel), rtol=0, atol=1e-4)
        np.testing.assert_allclose(table["damper_motion_ratio"],
                                   fd_motion_ratio(corner, travel, key="damper_length_mm"),
                                   rtol=0, atol=1e-4)


@pytest.mark.parametrize(("path", "travel_max", "rack_max", "roll_max"), CASES, ids=IDS)
def test_instant_centers_and_roll_center_agree(path, travel_max, rack_max, roll_max):
    travel = np.linspace(-travel_max, travel_max, 5)
    left, right = corners(path)
    table = bump_sweep(left, travel_mm=travel).columns
    motion_left, motion_right = upright_motion_fd(left, travel), upright_motion_fd(right, travel)
    ic_left, ic_right = instant_centers(left, motion_left), instant_centers(right, motion_right)
    np.testing.assert_allclose(table["fvsa_mm"], ic_left["fvsa_mm"], rtol=1e-6)
    np.testing.assert_allclose(table["svsa_mm"], ic_left["svsa_mm"], rtol=1e-6)
    height, lateral = roll_center(motion_left["contact"], ic_left["ic_front"],
                                  motion_right["contact"], ic_right["ic_front"])
    np.testing.assert_allclose(table["roll_center_height_mm"], height, rtol=0, atol=1e-4)
    np.testing.assert_allclose(table["roll_center_lateral_mm"], lateral, rtol=0, atol=1e-4)


def test_arb_rotation_agrees_with_finite_difference():
    corner = load_corner("hardpoints/pushrod_fsae.toml")
    travel = np.linspace(-30.0, 30.0, 13)
    table = bump_sweep(corner, travel_mm=travel).columns
    up = solve_reference(corner, travel + FD_STEP_MM)["arb_deg"]
    down = solve_reference(corner, travel - FD_STEP_MM)["arb_deg"]
    rate_deg_per_mm = (up - down) / (2 * FD_STEP_MM)
    np.testing.assert_allclose(table["arb_rotation_deg_per_mm"], rate_deg_per_mm, atol=1e-6)
    lever = corner.points["arb_link_inner"] - corner.points["arb_pivot"]
    lever_mm = np.hypot(lever[0], lever[2])
    np.testing.assert_allclose(table["arb_motion_ratio"],
                               np.radians(rate_deg_per_mm) * lever_mm, atol=1e-5)


@pytest.mark.parametrize(("path", "travel_max", "rack_max", "roll_max"), CASES, ids=IDS)
def test_roll_sweep_agrees(path, travel_max, rack_max, roll_max):
    left, right = corners(path)
    table = roll_sweep(left, roll_deg=np.linspace(-roll_max, roll_max, 11)).columns
    assert np.max(table["closure_residual_mm"]) < RESIDUAL_TOL_MM
    travel_left, travel_right = table["travel_mm_left"], table["travel_mm_right"]
    np.testing.assert_allclose(travel_left, -travel_right, atol=1e-9)
    ref_left = solve_reference(left, travel_left)
    ref_right = solve_reference(right, travel_right)
    assert_metrics_agree(table, reference_metrics(left, ref_left), "_left")
    assert_metrics_agree(table, reference_metrics(right, ref_right), "_right")
    # roll_deg: the body's roll relative to the line through both contact points
    ground = ref_left["contact"] - ref_right["contact"]
    body_roll_deg = -np.degrees(np.arctan2(ground[:, 2], ground[:, 1]))
    np.testing.assert_allclose(table["roll_deg"], body_roll_deg, rtol=0, atol=ANGLE_TOL_DEG)
    motion_left = upright_motion_fd(left, travel_left)
    motion_right = upright_motion_fd(right, travel_right)
    height, lateral = roll_center(motion_left["contact"],
                                  instant_centers(left, motion_left)["ic_front"],
                                  motion_right["contact"],
                                  instant_centers(right, motion_right)["ic_front"])
    np.testing.assert_allclose(table["roll_center_height_mm"], height, rtol=0, atol=1e-4)
    np.testing.assert_allclose(table["roll_center_lateral_mm"], lateral, rtol=1e-6, atol=1e-4)


STEERED = [case for case in CASES if case[2] > 0.0]


@pytest.mark.parametrize(("path", "travel_max", "rack_max", "roll_max"), STEERED,
                         ids=[c[0].split("/")[-1].removesuffix(".toml") for c in STEERED])
@pytest.mark.parametrize("travel_fraction", [0.0, 0.5])
def test_steer_sweep_agrees(path, travel_max, rack_max, roll_max, travel_fraction):
    left, right = corners(path)
    rack = np.linspace(-rack_max, rack_max, 21)
    travel_mm = travel_fraction * travel_max
    table = steer_sweep(left, rack_mm=rack, travel_mm=travel_mm).columns
    assert np.max(table["closure_residual_mm"]) < RESIDUAL_TOL_MM
    travel = np.full_like(rack, travel_mm)
    metrics_left = reference_metrics(left, solve_reference(left, travel, rack))
    metrics_right = reference_metrics(right, solve_reference(right, travel, rack))
    assert_metrics_agree(table, metrics_left, "_left")
    assert_metrics_agree(table, metrics_right, "_right")
    # road-wheel angle: + = steer left (positive yaw); toe-in turns the left wheel right
    np.testing.assert_allclose(table["road_wheel_left_deg"], -metrics_left["toe_deg"],
                               atol=ANGLE_TOL_DEG)
    np.testing.assert_allclose(table["road_wheel_right_deg"], metrics_right["toe_deg"],
                               atol=ANGLE_TOL_DEG)


@pytest.mark.parametrize(("path", "travel_max", "rack_max", "roll_max"), STEERED,
                         ids=[c[0].split("/")[-1].removesuffix(".toml") for c in STEERED])
def test_grid_sweep_agrees(path, travel_max, rack_max, roll_max):
    left, right = corners(path)
    travel = np.linspace(-travel_max, travel_max, 5)
    rack = np.linspace(-rack_max, rack_max, 5)
    table = grid_sweep(left, travel_mm=travel, rack_mm=rack).columns
    assert np.max(table["closure_residual_mm"]) < RESIDUAL_TOL_MM
    for corner, suffix in ((left, "_left"), (right, "_right")):
        grid = solve_reference_grid(corner, travel, rack)
        key = {(t, r): i for i, (t, r) in enumerate(zip(grid["travel_mm"], grid["rack_mm"],
                                                       strict=True))}
        rows = [key[(t, r)] for t, r in zip(table["travel_mm"], table["rack_mm"], strict=True)]
        metrics = reference_metrics(corner, {k: v[rows] for k, v in grid.items()})
        assert_metrics_agree(table, metrics, suffix)


@pytest.mark.parametrize(("path", "beyond_mm"), [
    ("tests/data/lockup_short_tie_rod.toml", -40.0),   # tie rod fully stretched in droop
    ("tests/data/lockup_rocker_toggle.toml", 40.0),    # rocker past center in bump
    ("hardpoints/pushrod_fsae.toml", -60.0),           # ARB drop link stretched in droop
])
def test_lockup_found_at_the_same_travel(path, beyond_mm):
    corner = load_corner(path)
    travel = np.linspace(0.0, beyond_mm, 11)
    with pytest.raises(LinkageLockupError) as pinocchio:
        bump_sweep(corner, travel_mm=travel)
    with pytest.raises(LinkageLockupError) as reference:
        solve_reference(corner, travel)
    assert pinocchio.value.travel_mm == pytest.approx(reference.value.travel_mm, abs=0.05)
