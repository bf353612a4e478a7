"""The one solve API (Linkage.solve_path -> Motion, motion[i] -> State, explicit
warm start) and the Axle of two mirrored corners."""

import numpy as np
import pytest

from suspkit.hardpoints import load_corner
from suspkit.linkage import Axle, Linkage
from suspkit.linkage.axle import contact_line_roll_deg
from suspkit.linkage.motion import concatenate

FRONT = "hardpoints/ecoprt_front.toml"
PUSHROD = "hardpoints/pushrod_fsae.toml"


def test_a_solve_is_a_function_of_its_inputs_only():
    linkage = Linkage(load_corner(FRONT))
    first = linkage.solve_path([10.0, 20.0], 5.0)
    linkage.solve_path([-40.0, 35.0], -12.0)           # an unrelated solve in between
    again = linkage.solve_path([10.0, 20.0], 5.0)
    fresh = Linkage(load_corner(FRONT)).solve_path([10.0, 20.0], 5.0)
    for other in (again, fresh):
        np.testing.assert_array_equal(other.q, first.q)
        np.testing.assert_array_equal(other.points_mm["uca_outer"], first.points_mm["uca_outer"])


def test_starting_from_a_motion_continues_the_path_exactly():
    linkage = Linkage(load_corner(PUSHROD))
    travel = np.linspace(-20.0, 20.0, 9)
    rack = np.linspace(-10.0, 10.0, 9)
    whole = linkage.solve_path(travel, rack)
    head = linkage.solve_path(travel[:4], rack[:4])
    tail = linkage.solve_path(travel[4:], rack[4:], start=head)
    joined = concatenate([head, tail])
    np.testing.assert_array_equal(joined.q, whole.q)
    np.testing.assert_array_equal(joined.points_mm["rod_inner"], whole.points_mm["rod_inner"])
    assert len(joined) == 9 and joined.continuation is tail.continuation


def test_starting_from_a_state_lands_on_the_same_assembly():
    linkage = Linkage(load_corner(FRONT))
    path = linkage.solve_path(np.linspace(0.0, 60.0, 13))
    state = path[6]
    assert state.travel_mm == pytest.approx(30.0)
    assert list(path)[6].q.tolist() == state.q.tolist()
    from_state = linkage.solve_path(45.0, start=state)
    from_design = linkage.solve_path(45.0)
    np.testing.assert_allclose(from_state.points_mm["uca_outer"],
                               from_design.points_mm["uca_outer"], atol=1e-9)


def test_a_mirrored_motion_is_no_warm_start():
    linkage = Linkage(load_corner(FRONT))
    with pytest.raises(ValueError, match="mirrored"):
        linkage.solve_path(5.0, start=linkage.solve_path(0.0).mirrored())


def test_mirrored_left_motion_equals_the_solved_right_corner():
    axle = Axle(load_corner(FRONT))
    travel = np.linspace(-40.0, 40.0, 9)
    symmetric = axle.solve(travel)
    assert symmetric.symmetric
    solved = axle.right.solve_path(travel)
    for name, point in solved.points_mm.items():
        np.testing.assert_allclose(symmetric.right.points_mm[name], point, atol=1e-9)
        np.testing.assert_allclose(symmetric.right.velocity_per_travel[name],
                                   solved.velocity_per_travel[name], atol=1e-9)
    for body, omega in solved.omega_per_travel.items():
        np.testing.assert_allclose(symmetric.right.omega_per_travel[body], omega, atol=1e-12)
    np.testing.assert_allclose(symmetric.right.spin_axis, solved.spin_axis, atol=1e-12)
    both = axle.solve(travel, travel + 0.0, 0.0, start=symmetric)   # both sides solved
    assert not both.symmetric
    np.testing.assert_allclose(both.roll_center_height_mm, symmetric.roll_center_height_mm,
                               atol=1e-8)
    np.testing.assert_allclose(both.roll_center_lateral_mm, 0.0, atol=1e-8)
    np.testing.assert_array_equal(symmetric.roll_center_lateral_mm, 0.0)


def test_mirrored_rocker_angle_reads_the_same_on_both_sides():
    axle = Axle(load_corner(PUSHROD))
    travel = np.linspace(-20.0, 20.0, 5)
    mirrored = axle.solve(travel).right
    solved = axle.right.solve_path(travel)
    np.testing.assert_allclose(mirrored.joint_angle_rad["rocker"],
                               solved.joint_angle_rad["rocker"], atol=1e-12)


def test_heave_roll_solve_reaches_the_requested_roll_and_heave():
    axle = Axle(load_corner(PUSHROD))
    roll = np.array([-2.0, -0.5, 1.5])
    motion = axle.solve_heave_roll(10.0, roll, 4.0)
    np.testing.assert_allclose(motion.roll_deg, roll, atol=1e-9)
    np.testing.assert_allclose(0.5 * (motion.left.travel_mm + motion.right.travel_mm), 10.0,
                               atol=1e-12)
    np.testing.assert_allclose(motion.left.rack_mm, 4.0)
    again = axle.solve_heave_roll(10.0, 1.5, 4.0, start=motion)
    np.testing.assert_allclose(again.left.points_mm["contact"][0],
                               motion.left.points_mm["contact"][-1], atol=1e-9)


def test_travel_pair_solve_and_roll_center_point():
    axle = Axle(load_corner(FRONT))
    motion = axle.solve([20.0, -5.0], [-20.0, 5.0], 0.0)
    np.testing.assert_allclose(motion.left.travel_mm, [20.0, -5.0])
    np.testing.assert_allclose(motion.right.travel_mm, [-20.0, 5.0])
    roll = contact_line_roll_deg(motion.left.points_mm["contact"],
                                 motion.right.points_mm["contact"])
    np.testing.assert_array_equal(motion.roll_deg, roll)
    assert roll[0] < 0.0 < roll[1]     # left bump rolls the body right side up (ISO -)
    # the roll-center point sits at the reported height above the contact line
    rc = motion.roll_center_mm
    a, b = motion.left.points_mm["contact"], motion.right.points_mm["contact"]
    for i in range(2):
        u = (a[i, 1:] - b[i, 1:]) / np.linalg.norm(a[i, 1:] - b[i, 1:])
        rel = rc[i, 1:] - 0.5 * (a[i, 1:] + b[i, 1:])
        assert u[0] * rel[1] - u[1] * rel[0] == pytest.approx(
            motion.roll_center_height_mm[i], abs=1e-9)
        assert rel @ u == pytest.approx(motion.roll_center_lateral_mm[i], abs=1e-9)


def test_a_right_corner_file_is_taken_as_its_left_mirror():
    left = load_corner(FRONT)
    axle = Axle(left.mirrored())
    assert axle.left_corner.side == "left" and axle.right_corner.side == "right"
    np.testing.assert_allclose(axle.left_corner.points["uca_outer"], left.points["uca_outer"])
