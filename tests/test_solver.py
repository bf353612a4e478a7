"""Pinocchio solver behaviour: closure, warm-started continuation, lock-up reporting."""

import numpy as np
import pytest

from suspkit.errors import LinkageLockupError, SuspkitInputError
from suspkit.hardpoints import load_corner
from suspkit.linkage import build_linkage
from suspkit.sweep import bump_sweep, steer_sweep

FRONT = "hardpoints/ecoprt_front.toml"
SHIPPED = ["hardpoints/ecoprt_front.toml", "hardpoints/ecoprt_rear.toml",
           "hardpoints/macpherson_hatchback.toml", "hardpoints/pushrod_fsae.toml",
           "hardpoints/pullrod_fsae.toml", "hardpoints/sla_upper_spring.toml"]


@pytest.mark.parametrize("path", SHIPPED)
def test_shipped_corners_close_to_machine_precision(path):
    corner = load_corner(path)
    table = bump_sweep(corner, np.linspace(-25.0, 25.0, 11))
    assert np.max(table["closure_residual_mm"]) < 1e-9
    assert table["travel_mm"][5] == 0.0
    # design pose reproduces the file's static alignment
    assert table["camber_deg"][5] == pytest.approx(corner.static_camber_deg, abs=1e-9)
    assert table["toe_deg"][5] == pytest.approx(corner.static_toe_deg, abs=1e-9)


def test_state_api_points_follow_travel():
    linkage = build_linkage(load_corner(FRONT))
    state = linkage.solve_path(20.0)[0]
    assert state.points_mm["wheel_center"][2] == pytest.approx(207.01 + 20.0, abs=1e-10)
    assert state.closure_residual_mm < 1e-9
    # chassis points do not move; ball joint lengths are kept
    np.testing.assert_allclose(state.points_mm["lca_front"], [100.0, 160.55, 156.35])
    p = state.points_mm
    corner = linkage.corner
    for a, b in (("lca_front", "lca_outer"), ("uca_rear", "uca_outer"),
                 ("tie_rod_inner", "tie_rod_outer"), ("lca_outer", "uca_outer")):
        assert np.linalg.norm(p[a] - p[b]) == pytest.approx(
            np.linalg.norm(corner.points[a] - corner.points[b]), abs=1e-9)
    np.testing.assert_allclose(np.linalg.norm(state.spin_axis), 1.0)


def test_path_order_does_not_change_the_answer():
    corner = load_corner(FRONT)
    up = bump_sweep(corner, np.linspace(-40.0, 40.0, 9))
    down = bump_sweep(corner, np.linspace(40.0, -40.0, 9))
    for col in ("camber_deg", "toe_deg", "spring_length_mm", "roll_center_height_mm"):
        np.testing.assert_allclose(up[col], down[col][::-1], atol=1e-9)


def test_travel_beyond_assembly_limits_names_where_it_locks_up():
    corner = load_corner(FRONT)
    with pytest.raises(LinkageLockupError) as bump:
        bump_sweep(corner, np.linspace(0.0, 200.0, 41))
    assert bump.value.travel_mm == pytest.approx(174.25, abs=0.1)
    assert "locks up at travel +174.2" in str(bump.value)
    assert str(bump.value).startswith(FRONT)
    with pytest.raises(LinkageLockupError) as droop:
        bump_sweep(corner, np.linspace(0.0, -150.0, 31))
    assert droop.value.travel_mm == pytest.approx(-106.3, abs=0.1)


def test_rack_beyond_reach_is_a_lockup_not_garbage():
    with pytest.raises(LinkageLockupError) as err:
        steer_sweep(load_corner(FRONT), np.linspace(0.0, -150.0, 16))
    assert err.value.rack_mm == pytest.approx(-96.1, abs=0.2)


def test_unsteered_corner_refuses_rack_input():
    with pytest.raises(SuspkitInputError, match="not steered"):
        steer_sweep(load_corner("hardpoints/ecoprt_rear.toml"), [0.0, 5.0])


def test_rod_in_line_with_the_rocker_arm_is_singular_at_design():
    corner = load_corner("hardpoints/pushrod_fsae.toml")
    p = corner.points
    axis = p["rocker_axis"] - p["rocker_pivot"]
    axis /= np.linalg.norm(axis)
    radial = p["rod_inner"] - p["rocker_pivot"]
    radial -= (radial @ axis) * axis
    # the rod along the rocker's radius: rocker on dead center, its angle undetermined
    bad = corner.with_points(rod_outer=p["rod_inner"] + 1.5 * radial)
    with pytest.raises(SuspkitInputError, match="cannot assemble at design"):
        build_linkage(bad)


def test_warm_start_needs_few_newton_iterations():
    linkage = build_linkage(load_corner(FRONT))
    sol = linkage.solve_path(np.linspace(-50.0, 50.0, 101))
    assert np.max(sol.iterations) <= 3
    assert np.mean(sol.iterations) <= 2.0


def test_random_jumps_and_repeats_give_the_same_states_as_a_fresh_solve():
    # repeated requests (zero steps), rounding-size steps and long jumps must not
    # confuse the continuation's predictor
    corner = load_corner("hardpoints/pullrod_fsae.toml")
    linkage = build_linkage(corner)
    rng = np.random.default_rng(7)
    choices = [0.0, 4.9, 14.7, -30.0, 30.0, 1e-3, 1e-3 + 1e-15]
    motion = None
    for _ in range(60):
        travel = float(rng.choice(choices)) if rng.random() < 0.5 else rng.uniform(-30, 30)
        motion = linkage.solve_path(travel, start=motion)
        state = motion[0]
        fresh = build_linkage(corner).solve_path(travel)[0]
        np.testing.assert_allclose(state.points_mm["uca_outer"], fresh.points_mm["uca_outer"],
                                   atol=1e-9)
        assert state.closure_residual_mm < 1e-9


@pytest.mark.parametrize("path", SHIPPED)
def test_exact_camber_gain_and_bump_steer_match_finite_differences(path):
    travel = np.linspace(-20.0, 20.0, 801)          # 0.05 mm spacing
    table = bump_sweep(load_corner(path), travel)
    inner = slice(1, -1)
    camber_fd = np.gradient(table["camber_deg"], travel)[inner]
    toe_fd = 1000.0 * np.gradient(table["toe_deg"], travel)[inner]
    np.testing.assert_allclose(table["camber_gain_deg_per_mm"][inner], camber_fd, atol=1e-7)
    np.testing.assert_allclose(table["bump_steer_deg_per_m"][inner], toe_fd, atol=1e-4)


def test_spring_on_the_upper_arm_rides_with_it():
    # the example variant: a double wishbone whose spring acts on the upper arm
    corner = load_corner("hardpoints/sla_upper_spring.toml")
    linkage = build_linkage(corner)
    assert linkage.point_body("spring_outer") == linkage.point_body("damper_outer") == "uca"
    motion = linkage.solve_path(np.linspace(-60.0, 60.0, 13))
    p, p0 = motion.points_mm, corner.points
    for pivot in ("uca_front", "uca_rear", "uca_outer"):
        np.testing.assert_allclose(np.linalg.norm(p["spring_outer"] - p[pivot], axis=1),
                                   np.linalg.norm(p0["spring_outer"] - p0[pivot]), atol=1e-9)
    table = bump_sweep(corner, np.linspace(-60.0, 60.0, 13))
    assert np.all(np.diff(table["spring_length_mm"]) < 0.0)   # compresses in bump
    assert np.all((table["spring_motion_ratio"] > 0.4) & (table["spring_motion_ratio"] < 0.7))


def test_outward_walk_gives_the_same_states_and_continues_from_the_last():
    linkage = build_linkage(load_corner(FRONT))
    travel = np.linspace(-50.0, 50.0, 21)
    plain = linkage.solve_path(travel)
    outward = linkage.solve_path(travel, outward=True)
    # from design outward: no walk 0 -> -50 first
    assert outward.iterations.sum() < plain.iterations.sum()
    assert outward.iterations[10] == 0                      # the design state itself
    for name in ("uca_outer", "tie_rod_outer", "contact"):
        np.testing.assert_allclose(outward.points_mm[name], plain.points_mm[name], atol=1e-9)
    assert outward.continuation.travel_mm == 50.0
    on = [linkage.solve_path(60.0, start=m).points_mm["uca_outer"] for m in (plain, outward)]
    np.testing.assert_allclose(on[0], on[1], atol=1e-9)
    # a path ending at design walks only back from it, and continues from its last state
    down = linkage.solve_path(travel[:11], outward=True)
    assert down.continuation.travel_mm == 0.0
    up = linkage.solve_path([5.0, 10.0], start=down)
    np.testing.assert_allclose(up.points_mm["uca_outer"], outward.points_mm["uca_outer"][11:13],
                               atol=1e-9)
