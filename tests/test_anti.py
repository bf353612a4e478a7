"""Anti-dive / anti-squat from the side-view geometry: closed-form cases."""

import math
from types import SimpleNamespace

import numpy as np
import pytest

from suspkit.anti import anti_geometry_pct
from suspkit.hardpoints import load_corner
from suspkit.sweep import design_point


def tilted_four_bar(theta_deg: float):
    """The planar four-bar fixture with every point rotated about the y axis
    through the wheel center by theta: the upright then moves in a plane whose
    normal is the pivot direction (cos theta, 0, sin theta)."""
    corner = load_corner("tests/data/planar_four_bar.toml")
    c, s = math.cos(math.radians(theta_deg)), math.sin(math.radians(theta_deg))
    rot = np.array([[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]])
    pivot = corner.wheel_center_mm
    moved = {k: pivot + rot @ (v - pivot) for k, v in corner.points.items()
             if k not in ("damper_inner", "damper_outer")}
    return corner.with_points(**moved)


@pytest.mark.parametrize("theta_deg", [-8.0, 3.0, 12.0])
def test_side_view_slope_of_a_tilted_planar_linkage_is_minus_tan_theta(theta_deg):
    point = design_point(tilted_four_bar(theta_deg))
    expected = -math.tan(math.radians(theta_deg))
    assert point.side_view_slope_contact == pytest.approx(expected, abs=1e-9)
    assert point.side_view_slope_wheel_center == pytest.approx(expected, abs=1e-9)


def test_anti_percentages_from_slopes():
    # tan(theta) = h / L with all the braking at the front gives exactly 100 % anti-dive.
    h, wheelbase = 0.5, 2.5
    # only the side-view slopes of a DesignPoint enter
    front = SimpleNamespace(side_view_slope_contact=h / wheelbase,
                            side_view_slope_wheel_center=0.0)
    rear = SimpleNamespace(side_view_slope_contact=-0.5 * h / wheelbase,
                           side_view_slope_wheel_center=0.0)
    anti = anti_geometry_pct(front, rear, cg_height_m=h, wheelbase_m=wheelbase,
                             brake_share_front=1.0, drive_share_front=0.0,
                             brake_share_rear=0.0, drive_share_rear=1.0)
    assert anti["anti_dive_front_pct"] == pytest.approx(100.0)
    assert anti["anti_squat_rear_pct"] == pytest.approx(50.0)
    assert anti["anti_lift_rear_pct"] == 0.0
    inboard = anti_geometry_pct(front, rear, cg_height_m=h, wheelbase_m=wheelbase,
                                brake_share_front=1.0, drive_share_front=0.0,
                                brake_share_rear=0.0, drive_share_rear=1.0,
                                inboard_brakes=True)
    assert inboard["anti_dive_front_pct"] == 0.0


def test_ecoprt_has_no_anti_geometry():
    # Seed 002 section 3.2: "horizontal SVSA, thus anti-dive and anti-squat ... not
    # taken into account": both axles' arms pivot on horizontal, longitudinal axes.
    rear = design_point(load_corner("hardpoints/ecoprt_rear.toml"))
    front = design_point(load_corner("hardpoints/ecoprt_front.toml"))
    assert abs(rear.side_view_slope_contact) < 1e-12
    assert abs(front.side_view_slope_contact) < 0.005   # only the tie rod's small effect


def test_vehicle_file_anti_geometry():
    from suspkit.vehicle import load_vehicle
    from suspkit.vehicle_design import design

    anti = design(load_vehicle("hardpoints/ecoprt.toml")).vehicle.anti
    # 0.7 front braking x slope 0.00242 x L/h = 1778/620: 0.49 % (tie-rod effect only)
    assert anti.anti_dive_front_pct.value == pytest.approx(0.7 * 0.0024187 * 1778 / 620 * 100,
                                                           rel=1e-3)
    assert anti.anti_dive_front_pct.source == "kinematics"
    assert abs(anti.anti_squat_rear_pct.value) < 1e-9
    # the seed-000 vehicle has no corner files: no side-view geometry to work from
    assert design(load_vehicle("hardpoints/ghike_shim.toml")).vehicle.anti is None
