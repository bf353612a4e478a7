"""Closed-form and invariant checks of the Pinocchio kinematics.

Parallel equal-length arms (pure translation of the upright), a planar
four-bar against its circle-intersection solution, left/right mirror symmetry,
closure residuals, travel monotonicity and path independence, and motion ratio
against the finite difference of spring length.
"""

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from suspkit.hardpoints import load_corner
from suspkit.linkage import build_linkage
from suspkit.reference_solver import closure_residual_mm, reference_metrics
from suspkit.sweep import bump_sweep

TOL_DEG = 1e-9
TOL_MM = 1e-9

SHIPPED = {
    "hardpoints/ecoprt_front.toml": (50.8, 25.0),
    "hardpoints/ecoprt_rear.toml": (50.8, 0.0),
    "hardpoints/macpherson_hatchback.toml": (80.0, 25.0),
    "hardpoints/pushrod_fsae.toml": (30.0, 25.0),
    "hardpoints/pullrod_fsae.toml": (30.0, 0.0),
    "hardpoints/sla_upper_spring.toml": (60.0, 30.0),
}
HYPOTHESIS = settings(max_examples=25, deadline=None,
                      suppress_health_check=[HealthCheck.function_scoped_fixture])


def state_columns(corner, states):
    """Reference metric formulas applied to Pinocchio states."""
    keys = list(states[0].points_mm)
    solution = {k: np.array([s.points_mm[k] for s in states]) for k in keys}
    solution["spin_axis"] = np.array([s.spin_axis for s in states])
    return reference_metrics(corner, solution)


def test_parallel_equal_arms_translate_the_upright():
    corner = load_corner("tests/data/parallel_equal_arms.toml")
    travel = np.linspace(-60.0, 60.0, 25)
    table = bump_sweep(corner, travel_mm=travel).columns
    np.testing.assert_allclose(table["camber_deg"], corner.static_camber_deg, atol=TOL_DEG)
    np.testing.assert_allclose(table["toe_deg"], corner.static_toe_deg, atol=TOL_DEG)
    np.testing.assert_allclose(table["kpi_deg"], 0.0, atol=TOL_DEG)
    # the arms (350 mm, horizontal at design) swing the wheel inboard by L (1 - cos theta)
    arm_mm = corner.points["lca_outer"][1] - corner.points["lca_front"][1]
    np.testing.assert_allclose(table["half_track_change_mm"],
                               np.sqrt(arm_mm**2 - travel**2) - arm_mm, atol=TOL_MM)


def four_bar_upper_joint(corner, lower_joint_yz):
    """Planar four-bar, written out: the upper ball joint is where the circle of
    the upper arm (about its pivot) meets the circle of the upright (about the
    lower ball joint), on the branch of the design pose. Returns (N, 2) in yz."""
    p = {k: v[1:] for k, v in corner.points.items()}
    pivot, r_arm = p["uca_front"], np.linalg.norm(p["uca_outer"] - p["uca_front"])
    r_upright = np.linalg.norm(p["uca_outer"] - p["lca_outer"])
    out = []
    for b in lower_joint_yz:
        d_vec = pivot - b
        d = np.linalg.norm(d_vec)
        along = (r_upright**2 - r_arm**2 + d**2) / (2 * d)
        across = math.sqrt(r_upright**2 - along**2)
        unit = d_vec / d
        normal = np.array([-unit[1], unit[0]])
        candidates = [b + along * unit + s * across * normal for s in (1.0, -1.0)]
        out.append(min(candidates, key=lambda c: np.linalg.norm(c - p["uca_outer"])))
    return np.array(out)


def test_planar_four_bar_matches_circle_intersection():
    corner = load_corner("tests/data/planar_four_bar.toml")
    travel = np.linspace(-60.0, 60.0, 25)
    states = build_linkage(corner).solve_path(travel)
    lower = np.array([s.points_mm["lca_outer"] for s in states])
    upper = np.array([s.points_mm["uca_outer"] for s in states])
    np.testing.assert_allclose(upper[:, 1:], four_bar_upper_joint(corner, lower[:, 1:]),
                               atol=1e-8)
    # upright angle in the yz plane: rotation alpha about +x gives camber change -alpha
    design = corner.points["uca_outer"] - corner.points["lca_outer"]
    alpha = np.arctan2((upper - lower)[:, 2], (upper - lower)[:, 1]) - math.atan2(design[2],
                                                                                   design[1])
    columns = state_columns(corner, states)
    np.testing.assert_allclose(columns["camber_deg"],
                               corner.static_camber_deg - np.degrees(alpha), atol=1e-8)
    np.testing.assert_allclose(columns["toe_deg"], 0.0, atol=TOL_DEG)
    for name in ("lca_outer", "uca_outer", "tie_rod_outer", "wheel_center"):
        x = np.array([s.points_mm[name][0] for s in states])
        np.testing.assert_allclose(x, corner.points.get(name, corner.wheel_center_mm)[0],
                                   atol=TOL_MM)


@pytest.mark.parametrize("path", list(SHIPPED))
def test_mirror_symmetry(path):
    travel_max, rack_max = SHIPPED[path]
    left = load_corner(path)
    linkages = build_linkage(left), build_linkage(left.mirrored())
    last = [None, None]   # each side continues from its previous example (warm start)

    @HYPOTHESIS
    @given(travel=st.floats(-travel_max, travel_max),
           rack=st.floats(-rack_max, rack_max) if rack_max else st.just(0.0))
    def check(travel, rack):
        # the rack moves toward +y on both sides: the right corner at +rack mirrors
        # the left corner at -rack
        last[0] = linkages[0].solve_path(travel, -rack, start=last[0])
        last[1] = linkages[1].solve_path(travel, rack, start=last[1])
        state_left, state_right = last[0][0], last[1][0]
        flip = np.array([1.0, -1.0, 1.0])
        for name, point in state_left.points_mm.items():
            np.testing.assert_allclose(state_right.points_mm[name], point * flip, atol=1e-8,
                                       err_msg=name)
        np.testing.assert_allclose(state_right.spin_axis, state_left.spin_axis * flip,
                                   atol=1e-12)
        cols_left = state_columns(left, [state_left])
        cols_right = state_columns(left.mirrored(), [state_right])
        for key in ("camber_deg", "toe_deg", "caster_deg", "kpi_deg", "scrub_radius_mm"):
            np.testing.assert_allclose(cols_right[key], cols_left[key], atol=1e-8, err_msg=key)

    check()


@pytest.mark.parametrize("side", ["left", "right"])
@pytest.mark.parametrize("path", list(SHIPPED))
def test_closure_residual_is_tiny_anywhere_in_range(path, side):
    travel_max, rack_max = SHIPPED[path]
    corner = load_corner(path)
    corner = corner if side == "left" else corner.mirrored()
    linkage = build_linkage(corner)
    last = [None]   # continue from the previous example (warm start)

    @HYPOTHESIS
    @given(travel=st.floats(-travel_max, travel_max),
           rack=st.floats(-rack_max, rack_max) if rack_max else st.just(0.0))
    def check(travel, rack):
        last[0] = linkage.solve_path(travel, rack, start=last[0])
        state = last[0][0]
        assert state.closure_residual_mm < TOL_MM
        points = dict(state.points_mm, spin_axis=state.spin_axis)
        assert closure_residual_mm(corner, points, travel, rack) < TOL_MM

    check()


@pytest.mark.parametrize("path", list(SHIPPED))
def test_travel_is_monotone_and_path_independent(path):
    travel_max, _ = SHIPPED[path]
    corner = load_corner(path)
    travel = np.linspace(-travel_max, travel_max, 31)
    states = build_linkage(corner).solve_path(travel)
    wheel_z = np.array([s.points_mm["wheel_center"][2] for s in states])
    np.testing.assert_allclose(wheel_z - corner.wheel_center_mm[2], travel, atol=TOL_MM)
    spring = state_columns(corner, states)["spring_length_mm"]
    assert np.all(np.diff(spring) < 0.0), "spring must compress monotonically in bump"
    shuffled = np.random.default_rng(7).permutation(len(travel))
    again = build_linkage(corner).solve_path(travel[shuffled])
    for state, i in zip(again, shuffled, strict=True):
        for name, point in state.points_mm.items():
            np.testing.assert_allclose(point, states[i].points_mm[name], atol=1e-8)


@pytest.mark.parametrize("path", list(SHIPPED))
def test_motion_ratio_is_the_derivative_of_spring_length(path):
    travel_max, _ = SHIPPED[path]
    corner = load_corner(path)
    travel = np.linspace(-travel_max, travel_max, 11)
    step = 1e-3
    table = bump_sweep(corner, travel_mm=travel).columns
    up = bump_sweep(corner, travel_mm=travel + step).columns["spring_length_mm"]
    down = bump_sweep(corner, travel_mm=travel - step).columns["spring_length_mm"]
    np.testing.assert_allclose(table["spring_motion_ratio"], -(up - down) / (2 * step),
                               atol=1e-6)


def test_parallel_equal_arms_put_the_roll_center_on_the_ground():
    # horizontal, parallel, equal arms: both front-view ICs at infinity along the ground,
    # so the contact -> IC lines are the ground line itself (textbook: RC at ground level)
    from suspkit.sweep import bump_sweep

    table = bump_sweep(load_corner("tests/data/parallel_equal_arms.toml"), [0.0])
    assert np.isnan(table["fvsa_mm"][0])
    assert table["roll_center_height_mm"][0] == 0.0
    assert table["roll_center_height_planes_mm"][0] == 0.0
