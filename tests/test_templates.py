"""The suspension templates (suspkit/suspension_types.py): the steering axis's
twist definition against the physical kingpins, the new types against closed
forms, closure along every sweep, and the topology each template builds.

Frame ISO 8855, left corner, mm and deg; tolerances 1e-9 deg / 1e-9 mm.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from shipped import corner_files

from suspkit import metrics
from suspkit.hardpoints import corner_from_dict, corner_to_dict, load_corner
from suspkit.linkage import build_linkage
from suspkit.linkage.topology import build_topology
from suspkit.suspension_types import SUSPENSION_TYPES
from suspkit.sweep import bump_sweep, grid_sweep, roll_sweep, steer_sweep

TOL = 1e-9
ROOT = Path(__file__).resolve().parent.parent
CORNERS = corner_files()
KINGPIN = [p for p in CORNERS if load_corner(p).kind.kingpin is not None]
NEW = [p for p in CORNERS if load_corner(p).type in ("multilink", "trailing_arm")]
STEERING = ("caster_deg", "kpi_deg", "scrub_radius_mm", "mechanical_trail_mm",
            "kingpin_offset_wheel_mm")


def _kingpin_metrics(motion, corner) -> dict:
    bottom, top = corner.kind.kingpin
    pts = motion.points_mm
    return metrics.steering_axis_metrics(pts[bottom], pts[top], pts["contact"],
                                         pts["wheel_center"], motion.y_sign)


def _twist_metrics(motion, corner) -> dict:
    point, direction = motion.steering_axis_mm
    pts = motion.points_mm
    return metrics.steering_axis_metrics(point, point + 500.0 * direction, pts["contact"],
                                         pts["wheel_center"], motion.y_sign)


@pytest.mark.parametrize("path", KINGPIN, ids=[p.stem for p in KINGPIN])
def test_twist_steering_axis_is_the_physical_kingpin(path):
    """Ball joints / strut top: the zero-pitch twist nearest z of the 2-system
    without the tie rod is the line through the kingpin points, so KPI, caster,
    scrub, trail and kingpin offset are today's to 1e-12 (bump, and a steer
    grid where steered; both sides; measured 7e-13): the sweeps take the
    kingpin points there (suspkit.sweep.steering_axis_line)."""
    corner = load_corner(path)
    linkage = build_linkage(corner)
    travel = np.linspace(-30.0, 30.0, 7)
    rack = np.tile([-8.0, 0.0, 8.0], 3) if corner.steered else 0.0
    motions = [linkage.solve_path(travel), linkage.solve_path(np.repeat([-15.0, 0, 15], 3), rack)]
    right = build_linkage(corner.mirrored())
    motions.append(right.solve_path(travel))
    for motion in motions + [motions[0].mirrored()]:
        ref, got = _kingpin_metrics(motion, corner), _twist_metrics(motion, corner)
        for key in STEERING:
            np.testing.assert_allclose(got[key], ref[key], rtol=0, atol=1e-12, err_msg=key)


def _as_multilink(dw) -> dict:
    """The double wishbone ``dw`` written as a multilink: each wishbone two
    links meeting at its ball joint, the spring on the upright in both."""
    table = corner_to_dict(dw)
    p = table["points"]
    links = {"upper_front_link": ("uca_front", "uca_outer"),
             "upper_rear_link": ("uca_rear", "uca_outer"),
             "lower_front_link": ("lca_front", "lca_outer"),
             "lower_rear_link": ("lca_rear", "lca_outer"),
             "tie_rod": ("tie_rod_inner", "tie_rod_outer")}
    points = {f"{link}_{end}": p[name] for link, pair in links.items()
              for end, name in zip(("inner", "outer"), pair, strict=True)}
    points.update(spring_inner=p["spring_inner"], spring_outer=p["spring_outer"])
    return {**table, "type": "multilink", "points": points,
            "attach": {"spring_outer": "upright"}}


def test_links_meeting_in_pairs_are_the_double_wishbone():
    """A five-link whose links meet in pairs (two ball joints) equals the
    double-wishbone solve of the same points to 1e-9 (bump x steer grid:
    every column, the steering axis through the two ball joints; 1e-9
    relative for the quotients that reach 1e5 near a singular point: swing arms
    of an IC near infinity, Ackermann % at a rack near zero)."""
    table = corner_to_dict(load_corner(ROOT / "hardpoints/ecoprt_front.toml"))
    table["attach"] = {"spring_outer": "upright"}
    dw = corner_from_dict(table, source="dw")
    ml = corner_from_dict(_as_multilink(dw), source="ml")
    a = grid_sweep(dw, [-30.0, 0.0, 30.0], [-10.0, 0.0, 10.0], wheelbase_mm=1600.0).columns
    b = grid_sweep(ml, [-30.0, 0.0, 30.0], [-10.0, 0.0, 10.0], wheelbase_mm=1600.0).columns
    for key, values in a.items():
        if key.startswith(("closure", "roll_center_height_planes")):
            continue
        rtol = 1e-9 if key.startswith(("fvsa", "svsa", "ackermann")) else 0.0
        np.testing.assert_allclose(b[key], values, rtol=rtol, atol=TOL, err_msg=key)


def test_virtual_ball_joints_carry_the_steering_axis():
    """The four-link front's link pairs meet (their lines) at two virtual
    ball joints, stated in its file: at design the steering axis is the line
    through them (1e-9 mm)."""
    corner = load_corner(ROOT / "hardpoints/multilink_virtual_kingpin_front.toml")
    p = corner.points

    def meet(link_a: str, link_b: str) -> np.ndarray:
        """The crossing point of two link lines (least squares; they cross)."""
        a0, a1 = p[f"{link_a}_inner"], p[f"{link_a}_outer"]
        b0, b1 = p[f"{link_b}_inner"], p[f"{link_b}_outer"]
        t = np.linalg.lstsq(np.stack([a1 - a0, b0 - b1], 1), b0 - a0, rcond=None)[0]
        assert np.linalg.norm(a0 + t[0] * (a1 - a0) - (b0 + t[1] * (b1 - b0))) < 1e-9
        return a0 + t[0] * (a1 - a0)

    lower = meet("lower_front_link", "lower_rear_link")
    upper = meet("upper_front_link", "upper_rear_link")
    point, direction = build_linkage(corner).solve_path(0.0).steering_axis_mm
    for q in (lower, upper):
        offset = q - point[0]
        assert np.linalg.norm(np.cross(offset, direction[0])) < TOL
    np.testing.assert_allclose(direction[0], (upper - lower) / np.linalg.norm(upper - lower),
                               atol=1e-12)


def _trailing(pivot_inner, pivot_outer, toe_link: dict | None = None, steered=False):
    points = {"arm_pivot_inner": pivot_inner, "arm_pivot_outer": pivot_outer,
              "spring_inner": [40.0, 560.0, 480.0], "spring_outer": [40.0, 560.0, 240.0]}
    points.update(toe_link or {})
    return corner_from_dict({"name": "trailing", "type": "trailing_arm", "units": "mm",
                             "steered": steered,
                             "wheel": {"center": [0.0, 700.0, 290.0], "radius": 290.0},
                             "points": points}, source="trailing")


def test_pure_trailing_arm_keeps_camber_and_its_wheelbase_change_is_the_arc():
    """Pivot axis along y: no camber or toe change; the contact point moves
    fore-aft by the arc of the wheel center about the axis."""
    corner = _trailing([380.0, 150.0, 330.0], [380.0, 450.0, 330.0])
    travel = np.linspace(-60.0, 60.0, 13)
    cols = bump_sweep(corner, travel).columns
    np.testing.assert_allclose(cols["camber_deg"], 0.0, atol=TOL)
    np.testing.assert_allclose(cols["toe_deg"], 0.0, atol=TOL)
    dx, dz = 0.0 - 380.0, 290.0 - 330.0
    r = math.hypot(dx, dz)
    angle = np.arcsin((dz + travel) / r)              # the arm trails: x < pivot
    arc = 380.0 - r * np.cos(angle) - 0.0
    np.testing.assert_allclose(cols["wheelbase_change_mm"], arc, rtol=0, atol=TOL)
    assert np.all(np.isnan(cols["kpi_deg"]))          # no steering axis without toe link


def _rotation(axis: np.ndarray, angle: float) -> np.ndarray:
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


def test_semi_trailing_camber_and_toe_follow_the_rotation_about_the_pivot_axis():
    """Swept 15 deg and inclined: the wheel turns about the pivot axis by the
    angle that lifts its center by the travel (solved in closed form), and its
    camber and toe are those of the rotated spin axis (1e-9 deg)."""
    corner = load_corner(ROOT / "hardpoints/trailing_arm_e30.toml")
    p0, p1 = corner.points["arm_pivot_inner"], corner.points["arm_pivot_outer"]
    u = (p1 - p0) / np.linalg.norm(p1 - p0)
    d = corner.wheel_center_mm - p0
    # z of p0 + R(u, t) d = a cos t + b sin t + c
    a, b, c = d[2] - u[2] * (u @ d), np.cross(u, d)[2], u[2] * (u @ d)
    travel = np.linspace(-50.0, 50.0, 11)
    cols = bump_sweep(corner, travel).columns
    for s, camber, toe in zip(travel, cols["camber_deg"], cols["toe_deg"], strict=True):
        target = d[2] + s - c
        t = math.atan2(b, a) - math.acos(target / math.hypot(a, b))
        if abs(t) > 1.0:
            t = math.atan2(b, a) + math.acos(target / math.hypot(a, b))
        spin = _rotation(u, t) @ corner.spin_axis_design()
        want_camber, want_toe = metrics.camber_toe_deg(spin[None], 1.0)
        assert camber == pytest.approx(want_camber[0], abs=TOL)
        assert toe == pytest.approx(want_toe[0], abs=TOL)


def test_toe_link_makes_the_toe_hinge_the_steering_axis():
    """With a toe link the upright turns on the arm about the toe hinge: the
    steering axis is that line (KPI, caster, scrub, trail to 1e-9), steered."""
    hinge = {"toe_hinge_lower": [10.0, 640.0, 180.0], "toe_hinge_upper": [-5.0, 610.0, 400.0],
             "tie_rod_inner": [-160.0, 300.0, 300.0], "tie_rod_outer": [-150.0, 630.0, 300.0]}
    corner = _trailing([249.62, 140.0, 292.14], [330.0, 440.0, 300.0], hinge, steered=True)
    assert build_topology(corner).wheel_body == "upright"
    motion = build_linkage(corner).solve_path(np.repeat([-20.0, 0.0, 20.0], 3),
                                              np.tile([-6.0, 0.0, 6.0], 3))
    pts = motion.points_mm
    ref = metrics.steering_axis_metrics(pts["toe_hinge_lower"], pts["toe_hinge_upper"],
                                        pts["contact"], pts["wheel_center"], 1.0)
    got = _twist_metrics(motion, corner)
    for key in STEERING:
        np.testing.assert_allclose(got[key], ref[key], rtol=0, atol=TOL, err_msg=key)


@pytest.mark.parametrize("path", NEW, ids=[p.stem for p in NEW])
def test_new_types_close_along_every_sweep(path):
    corner = load_corner(path)
    tables = [bump_sweep(corner, np.linspace(-50.0, 50.0, 21)),
              roll_sweep(corner, np.linspace(-3.0, 3.0, 7))]
    if corner.steered:
        tables += [steer_sweep(corner, np.linspace(-20.0, 20.0, 9), travel_mm=10.0),
                   grid_sweep(corner, [-30.0, 0.0, 30.0], [-15.0, 0.0, 15.0])]
    for table in tables:
        assert np.max(np.abs(table.columns["closure_residual_mm"])) < TOL


def test_each_template_builds_its_own_bodies_and_links():
    """The topology is the template's elements: a multilink's five links (one
    carrying the upright), a trailing arm's arm as the wheel carrier."""
    ml = build_topology(load_corner(ROOT / "hardpoints/multilink_5link_rear.toml"))
    assert [link.body for link in ml.links] == ["lower_front_link", "upper_front_link",
                                                "upper_rear_link", "lower_rear_link",
                                                "tie_rod"]
    assert [lp.point for lp in ml.loops] == ["upper_front_link_outer", "upper_rear_link_outer",
                                             "lower_rear_link_outer", "tie_rod_outer"]
    assert [j.kind for j in ml.joints[:2]] == ["universal", "spherical"]
    assert ml.point_body["spring_outer"] == "lower_rear_link" and ml.rack_body is None
    ta = build_topology(load_corner(ROOT / "hardpoints/trailing_arm_e30.toml"))
    assert [j.body for j in ta.joints] == ["arm"] and ta.wheel_body == "arm"
    assert ta.loops == [] and ta.steering_loop is None
    for kind in SUSPENSION_TYPES.values():      # every template names a wheel carrier
        assert set(kind.wheel_bodies) <= set(kind.bodies)


@pytest.mark.parametrize("path", NEW, ids=[p.stem for p in NEW])
def test_new_types_import_from_a_name_xyz_csv(path, tmp_path):
    """A ``name,x,y,z`` CSV of the points (and the wheel center) imports as the
    same corner: the type found from the point names alone."""
    from suspkit.importers import import_csv

    corner = load_corner(path)
    def row(name: str, p) -> str:
        return f"{name}," + ",".join(repr(float(c)) for c in p)

    rows = ["name,x,y,z", row("wheel_center", corner.wheel_center_mm)]
    rows += [row(name, p) for name, p in corner.points.items()]
    imported = import_csv("\n".join(rows) + "\n", source="c.csv", steered=corner.steered,
                          radius_mm=corner.wheel_radius_mm)
    again = corner_from_dict(imported.data, source="c.csv")
    assert again.type == corner.type
    for name, p in corner.points.items():
        np.testing.assert_allclose(again.points[name], p, atol=1e-6)


@pytest.mark.parametrize("path", NEW, ids=[p.stem for p in NEW])
def test_new_types_give_a_design_point(path):
    from suspkit.sweep import design_point

    corner = load_corner(path)
    point = design_point(corner)
    assert point.track_mm == pytest.approx(2.0 * corner.wheel_center_mm[1], rel=0.05)
    assert math.isfinite(point.roll_center_height_mm)
    assert math.isfinite(point.spring_motion_ratio) and point.spring_motion_ratio > 0
    assert math.isnan(point.kpi_deg) == (corner.type == "trailing_arm")
