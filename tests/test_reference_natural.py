"""The natural-coordinate reference on the types the main path does not have
yet (multilink, trailing arm, a solid axle) and its steering axis, against
closed forms.

- Steering axis (zero-pitch twist with the tie rod removed, nearest body z):
  the ball-joint line of every shipped wishbone, lower ball joint -> strut top
  of the McPherson (1e-9), the line through the two virtual ball joints of a
  multilink whose links meet in pairs, the toe-hinge line of a trailing arm.
- A multilink whose links meet in pairs at the double wishbone's ball joints
  is that double wishbone (1e-9 mm).
- Pure trailing arm: camber and toe constant, the wheel center on the arc
  about the pivot axis; semi-trailing: camber and toe of the rotation about
  the swept, inclined pivot axis (1e-9).
- A solid axle on two lower trailing links, an upper link and a Panhard rod,
  driven by both wheel-center heights: its roll center is where the rod
  crosses the axle's center plane (1e-9 mm).
- ``[attach]`` variants the shipped files do not use agree with the main
  path (points 1e-6 mm, statics 1e-9 of the load).
"""

import math
from dataclasses import replace

import numpy as np
import pytest

from suspkit.errors import SuspkitInputError
from suspkit.hardpoints import Corner, load_corner
from suspkit.linkage import Linkage
from suspkit.loads.load import WheelLoad
from suspkit.loads.reference import reference_loads
from suspkit.loads.statics import Statics
from suspkit.natural import Body, Driver, Link, Mechanism, NaturalModel, twist
from suspkit.reference_solver import (
    closure_residual_mm,
    reference_metrics,
    solve_reference,
    steering_axis,
)

TOL_MM = 1e-9
TOL_DEG = 1e-9
LINKS = ("upper_front_link", "upper_rear_link", "lower_front_link", "lower_rear_link",
         "tie_rod")


def corner_of(type_: str, points: dict, attach: dict, steered: bool, center, camber=0.0,
              toe=0.0, radius=300.0) -> Corner:
    return Corner(name=f"test {type_}", type=type_, source=f"<{type_}>", steered=steered,
                  wheel_center_mm=np.asarray(center, dtype=float), wheel_radius_mm=radius,
                  wheel_width_mm=200.0, static_camber_deg=camber, static_toe_deg=toe,
                  points={k: np.asarray(v, dtype=float) for k, v in points.items()},
                  attach=attach)


def multilink_of_wishbone(dw: Corner) -> Corner:
    """The double wishbone written as five links meeting in pairs at its ball joints."""
    p = dw.points
    ends = {"upper_front_link": ("uca_front", "uca_outer"),
            "upper_rear_link": ("uca_rear", "uca_outer"),
            "lower_front_link": ("lca_front", "lca_outer"),
            "lower_rear_link": ("lca_rear", "lca_outer"),
            "tie_rod": ("tie_rod_inner", "tie_rod_outer")}
    points = {}
    for link, (inner, outer) in ends.items():
        points[f"{link}_inner"], points[f"{link}_outer"] = p[inner], p[outer]
    points["spring_inner"], points["spring_outer"] = p["spring_inner"], p["spring_outer"]
    return replace(dw, type="multilink", points=points, attach={"spring_outer": "upright"})


@pytest.mark.parametrize("name", ["ecoprt_front", "ecoprt_rear", "macpherson_hatchback",
                                  "pushrod_fsae", "pullrod_fsae", "sla_upper_spring"])
def test_steering_axis_is_the_ball_joint_line(name):
    left = load_corner(f"hardpoints/{name}.toml")
    top = "strut_top" if left.type == "macpherson" else "uca_outer"
    for corner in (left, left.mirrored()):
        rack = np.array([0.0, 10.0, -10.0]) if corner.steered else 0.0
        solution = solve_reference(corner, np.array([-20.0, 0.0, 25.0]), rack)
        for i in range(3):
            state = {k: v[i] for k, v in solution.items() if np.ndim(v) == 2}
            point, direction = steering_axis(corner, state)
            lower, upper = state["lca_outer"], state[top]
            line = (upper - lower) / np.linalg.norm(upper - lower)
            assert np.linalg.norm(np.cross(direction, line)) < 1e-12
            for end in (lower, upper):
                assert np.linalg.norm(np.cross(end - point, direction)) < TOL_MM


def test_multilink_meeting_in_pairs_is_the_double_wishbone():
    dw = load_corner("hardpoints/ecoprt_front.toml")
    dw = replace(dw, attach={**dw.attach, "spring_outer": "upright",
                             "damper_outer": "upright"})
    ml = multilink_of_wishbone(dw)
    travel = np.linspace(-50.0, 50.0, 11)
    rack = np.linspace(-20.0, 20.0, 11)
    for a, b in ((dw, ml), (dw.mirrored(), ml.mirrored())):
        ref, got = solve_reference(a, travel, rack), solve_reference(b, travel, rack)
        pairs = {"lca_outer": "lower_front_link_outer", "uca_outer": "upper_rear_link_outer",
                 "tie_rod_outer": "tie_rod_outer", "wheel_center": "wheel_center",
                 "contact": "contact", "spring_outer": "spring_outer"}
        for mine, theirs in pairs.items():
            np.testing.assert_allclose(got[theirs], ref[mine], rtol=0, atol=TOL_MM, err_msg=mine)
        np.testing.assert_allclose(got["spin_axis"], ref["spin_axis"], rtol=0, atol=1e-12)
        assert np.max(got["residual_mm"]) < TOL_MM
        metrics_a, metrics_b = reference_metrics(a, ref), reference_metrics(b, got)
        for key, value in metrics_a.items():
            tol = TOL_DEG if key.endswith("_deg") else TOL_MM
            np.testing.assert_allclose(metrics_b[key], value, rtol=0, atol=tol, err_msg=key)


def virtual_kingpin_front() -> tuple[Corner, np.ndarray, np.ndarray]:
    """A 4-link + tie-rod front whose lower links cross at a virtual ball joint
    outboard of their ends and whose upper links cross inboard: (corner, lower
    virtual joint, upper virtual joint)."""
    lower, upper = np.array([5.0, 690.0, 140.0]), np.array([-20.0, 610.0, 520.0])
    inner = {"lower_front_link": [250.0, 300.0, 160.0], "lower_rear_link": [-230.0, 320.0, 150.0],
             "upper_front_link": [180.0, 380.0, 500.0], "upper_rear_link": [-200.0, 390.0, 510.0]}
    points = {}
    for link, start in inner.items():
        start = np.asarray(start)
        joint = lower if link.startswith("lower") else upper
        fraction = 0.85 if link.startswith("lower") else 1.12   # short of, beyond the joint
        points[f"{link}_inner"] = start
        points[f"{link}_outer"] = start + fraction * (joint - start)
    points["tie_rod_inner"] = np.array([-150.0, 330.0, 260.0])
    points["tie_rod_outer"] = np.array([-140.0, 660.0, 250.0])
    points["spring_inner"] = np.array([-30.0, 470.0, 700.0])
    points["spring_outer"] = points["lower_rear_link_inner"] + 0.7 * (
        points["lower_rear_link_outer"] - points["lower_rear_link_inner"]) + [0.0, 0.0, 25.0]
    corner = corner_of("multilink", points, {"spring_outer": "lower_rear_link"}, True,
                       [0.0, 760.0, 320.0], camber=-0.5, toe=0.1, radius=320.0)
    return corner, lower, upper


def test_virtual_kingpin_through_the_virtual_ball_joints():
    corner, lower, upper = virtual_kingpin_front()
    state = {k: v[0] for k, v in solve_reference(corner, [0.0]).items() if np.ndim(v) == 2}
    point, direction = steering_axis(corner, state)
    for joint in (lower, upper):
        assert np.linalg.norm(np.cross(joint - point, direction)) < TOL_MM
    metrics = reference_metrics(corner, solve_reference(corner, [0.0]))
    k = upper - lower
    assert metrics["kpi_deg"][0] == pytest.approx(math.degrees(math.atan2(-k[1], k[2])),
                                                  abs=TOL_DEG)
    assert metrics["caster_deg"][0] == pytest.approx(math.degrees(math.atan2(-k[0], k[2])),
                                                     abs=TOL_DEG)


def test_spring_on_the_tie_rod_is_an_input_error():
    corner, _, _ = virtual_kingpin_front()
    with pytest.raises(SuspkitInputError) as err:
        solve_reference(replace(corner, attach={"spring_outer": "tie_rod"}), [0.0])
    assert err.value.key == "attach.spring_outer"


def test_dependent_links_are_an_input_error():
    corner, _, _ = virtual_kingpin_front()
    p = corner.points
    twice = replace(corner, points={**p, "upper_rear_link_inner": p["upper_front_link_inner"],
                                    "upper_rear_link_outer": p["upper_front_link_outer"]})
    with pytest.raises(SuspkitInputError, match="not determined at design"):
        solve_reference(twice, [0.0])


def test_multilink_spring_link_and_sweeps_close():
    corner, _, _ = virtual_kingpin_front()
    for side in (corner, corner.mirrored()):
        travel = np.linspace(-60.0, 60.0, 13)
        solution = solve_reference(side, travel, np.linspace(-25.0, 25.0, 13))
        assert np.max(solution["residual_mm"]) < TOL_MM
        np.testing.assert_allclose(solution["wheel_center"][:, 2] - side.wheel_center_mm[2],
                                   travel, atol=TOL_MM)
        # the spring end rides on the lower rear link: fixed distances to its two ends
        for end in ("lower_rear_link_inner", "lower_rear_link_outer"):
            length = np.linalg.norm(solution["spring_outer"] - solution[end], axis=1)
            np.testing.assert_allclose(length, length[0], atol=TOL_MM)
        # its spin about the link is held by the universal joint: a state with the end
        # turned about the link axis is caught
        state = {k: v[6] for k, v in solution.items() if np.ndim(v) == 2}
        a, b = state["lower_rear_link_inner"], state["lower_rear_link_outer"]
        axis = (b - a) / np.linalg.norm(b - a)
        r = state["spring_outer"] - a
        turned = a + r * math.cos(0.01) + np.cross(axis, r) * math.sin(0.01) + axis * (
            axis @ r) * (1 - math.cos(0.01))
        assert closure_residual_mm(side, state, travel[6], 0.0) < TOL_MM
        assert closure_residual_mm(side, dict(state, spring_outer=turned), travel[6],
                                   0.0) > 1e-3


def trailing_arm(pivot_inner, pivot_outer, toe_link: bool = False, steered: bool = False,
                 toe_deg: float = 0.2, camber_deg: float = -1.0):
    points = {"arm_pivot_inner": pivot_inner, "arm_pivot_outer": pivot_outer,
              "spring_inner": [-330.0, 560.0, 560.0], "spring_outer": [-360.0, 600.0, 260.0]}
    attach = {"spring_outer": "arm"}
    if toe_link:
        points.update(toe_hinge_lower=[-390.0, 650.0, 200.0],
                      toe_hinge_upper=[-405.0, 640.0, 420.0],
                      tie_rod_inner=[-520.0, 330.0, 330.0], tie_rod_outer=[-500.0, 660.0, 320.0])
    return corner_of("trailing_arm", points, attach, steered, [-400.0, 740.0, 300.0],
                     camber=camber_deg, toe=toe_deg)


def rotation(axis: np.ndarray, angle: float) -> np.ndarray:
    k = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * (k @ k)


@pytest.mark.parametrize(("inner", "outer", "static"), [
    ([0.0, 350.0, 330.0], [0.0, 700.0, 330.0], 0.0),     # pure trailing arm (axis along y)
    ([60.0, 320.0, 300.0], [-90.0, 690.0, 350.0], 1.0),  # semi-trailing: swept and inclined
])
def test_trailing_arm_rotates_about_its_pivot_axis(inner, outer, static):
    left = trailing_arm(inner, outer, toe_deg=0.2 * static, camber_deg=-1.0 * static)
    travel = np.linspace(-80.0, 80.0, 17)
    for corner in (left, left.mirrored()):
        solution = solve_reference(corner, travel)
        assert np.max(solution["residual_mm"]) < TOL_MM
        p0, p1 = (corner.points[n] for n in ("arm_pivot_inner", "arm_pivot_outer"))
        axis = (p1 - p0) / np.linalg.norm(p1 - p0)
        arm = corner.wheel_center_mm - p0
        # closed form: the angle about the axis putting the wheel center at design z + travel
        # (A + B cos t + C sin t = z) and the spin axis turned by it
        perp = arm - (arm @ axis) * axis
        a = p0[2] + (arm @ axis) * axis[2]
        b, c = perp[2], np.cross(axis, perp)[2]
        expected_center, expected_spin = [], []
        for dz in travel:
            base, half = math.atan2(c, b), math.acos((corner.wheel_center_mm[2] + dz - a)
                                                     / math.hypot(b, c))
            angle = min((base + half, base - half),
                        key=lambda t: abs(math.remainder(t, 2 * math.pi)))
            rot = rotation(axis, angle)
            expected_center.append(p0 + rot @ arm)
            expected_spin.append(rot @ corner.spin_axis_design())
        np.testing.assert_allclose(solution["wheel_center"], expected_center, atol=TOL_MM)
        np.testing.assert_allclose(solution["spin_axis"], expected_spin, atol=1e-12)
        metrics = reference_metrics(corner, solution)
        spin = np.array(expected_spin)
        np.testing.assert_allclose(metrics["camber_deg"], np.degrees(np.arcsin(-spin[:, 2])),
                                   atol=TOL_DEG)
        np.testing.assert_allclose(metrics["toe_deg"], np.degrees(
            np.arctan2(spin[:, 0], corner.y_sign * spin[:, 1])), atol=TOL_DEG)
        if abs(axis[1]) == 1.0:      # pure trailing arm, wheel upright: camber, toe fixed
            np.testing.assert_allclose(metrics["camber_deg"], corner.static_camber_deg,
                                       atol=TOL_DEG)
            np.testing.assert_allclose(metrics["toe_deg"], corner.static_toe_deg, atol=TOL_DEG)
        assert np.all(np.isnan(metrics["kpi_deg"]))   # no toe link: no steering axis


def test_trailing_arm_toe_link_steering_axis_is_the_hinge_line():
    corner = trailing_arm([60.0, 320.0, 300.0], [-90.0, 690.0, 350.0], toe_link=True,
                          steered=True)
    solution = solve_reference(corner, np.array([-40.0, 0.0, 40.0]), np.array([5.0, 0.0, -5.0]))
    assert np.max(solution["residual_mm"]) < TOL_MM
    for i in range(3):
        state = {k: v[i] for k, v in solution.items() if np.ndim(v) == 2}
        point, direction = steering_axis(corner, state)
        for end in ("toe_hinge_lower", "toe_hinge_upper"):
            assert np.linalg.norm(np.cross(state[end] - point, direction)) < TOL_MM


@pytest.mark.parametrize(("change", "key"), [
    (lambda c: replace(c, steered=True), "steered"),
    (lambda c: replace(c, points={**c.points, "arm_pivot_outer": c.points["arm_pivot_inner"]}),
     "points"),
    (lambda c: replace(c, points={k: v for k, v in c.points.items() if k != "arm_pivot_outer"}),
     "points.arm_pivot_outer"),
    (lambda c: replace(c, type="five_link"), "type"),
])
def test_bad_descriptions_are_input_errors(change, key):
    corner = change(trailing_arm([0.0, 350.0, 330.0], [0.0, 700.0, 330.0]))
    with pytest.raises(SuspkitInputError) as err:
        solve_reference(corner, [0.0])
    assert err.value.key == key


# -- a dependent axle, as a description: the engine is not corner-bound ------------------
def solid_axle(panhard_chassis_z: float, panhard_axle_z: float) -> tuple[Mechanism, dict]:
    """A beam axle on two lower trailing links, one upper link (all along x) and a
    Panhard rod (across, in the plane x = 0), both wheel-center heights driven."""
    design = {"wc_left": [0.0, 750.0, 300.0], "wc_right": [0.0, -750.0, 300.0],
              "lower_left_axle": [0.0, 500.0, 180.0], "lower_left_body": [450.0, 500.0, 200.0],
              "lower_right_axle": [0.0, -500.0, 180.0],
              "lower_right_body": [450.0, -500.0, 200.0],
              "upper_axle": [30.0, 150.0, 420.0], "upper_body": [380.0, 150.0, 440.0],
              "panhard_axle": [0.0, 560.0, panhard_axle_z],
              "panhard_body": [0.0, -480.0, panhard_chassis_z]}
    design = {k: np.asarray(v, dtype=float) for k, v in design.items()}
    axle = ("wc_left", "wc_right", "lower_left_axle", "lower_right_axle", "upper_axle",
            "panhard_axle")
    links = tuple(Link(n, f"{n}_body", f"{n}_axle") for n in
                  ("lower_left", "lower_right", "upper", "panhard"))
    mech = Mechanism(design=design, ground=frozenset(n for n in design if n.endswith("_body")),
                     bodies=(Body("axle", axle),), links=links,
                     drivers=(Driver("left", "wc_left", (0.0, 0.0, 1.0), 0),
                              Driver("right", "wc_right", (0.0, 0.0, 1.0), 1)), n_drivers=2)
    return mech, design


@pytest.mark.parametrize(("chassis_z", "axle_z"), [(350.0, 350.0), (420.0, 330.0),
                                                   (250.0, 380.0)])
def test_solid_axle_roll_center_is_the_panhard_crossing(chassis_z, axle_z):
    mech, design = solid_axle(chassis_z, axle_z)
    model = NaturalModel(mech)
    targets = np.array([[0.0, 0.0], [40.0, 40.0], [-30.0, 30.0], [50.0, -20.0]])
    for q, values in zip(model.walk(targets), targets, strict=True):
        X = model.positions(q, values)
        rows, _ = model.residual_jacobian(X, values)
        assert np.max(np.abs(rows)) < TOL_MM
    q0 = model.X0[model.unknown].ravel()
    velocity = (model.tangent(q0, [0.0, 0.0]) @ np.array([1.0, -1.0])).reshape(-1, 3)
    omega, v0 = twist(model.X0[model.unknown], velocity)
    # front view: the axle point with no y-z velocity
    ic_y, ic_z = -v0[2] / omega[0], v0[1] / omega[0]
    # textbook: the rod's line in the front view crossing the axle's center plane (y = 0)
    a, b = design["panhard_body"][1:], design["panhard_axle"][1:]
    z_at_center = a[1] + (b[1] - a[1]) * (0.0 - a[0]) / (b[0] - a[0])
    assert ic_y == pytest.approx(0.0, abs=TOL_MM)
    assert ic_z == pytest.approx(z_at_center, abs=TOL_MM)


@pytest.mark.parametrize(("name", "attach"), [
    ("pushrod_fsae", {"rod_outer": "upright", "arb_link_outer": "lca"}),
    ("pullrod_fsae", {"rod_outer": "lca", "spring_outer": "rocker"}),
    ("ecoprt_front", {"spring_outer": "upright", "damper_outer": "uca"}),
    ("macpherson_hatchback", {"spring_outer": "lca", "damper_outer": "lca"}),
])
def test_attach_variants_agree_with_the_main_path(name, attach):
    base = load_corner(f"hardpoints/{name}.toml")
    corner = replace(base, attach={**base.attach, **attach})
    travel = np.linspace(-25.0, 25.0, 5)
    rack = np.linspace(-8.0, 8.0, 5) if corner.steered else 0.0
    linkage = Linkage(corner)
    motion = linkage.solve_path(travel, rack)
    reference = solve_reference(corner, travel, rack)
    load = WheelLoad(fx_N=-1500.0, fy_N=2500.0, fz_N=3500.0, mz_Nm=30.0, arb_torque_Nm=20.0)
    statics = Statics(linkage)
    for i, state in enumerate(motion):
        for point, value in state.points_mm.items():
            np.testing.assert_allclose(value, reference[point][i], rtol=0, atol=1e-6,
                                       err_msg=point)
        mine, theirs = statics.solve(state, load), reference_loads(corner, state, load)
        for member, force in mine.members_N.items():
            assert theirs.members_N[member] == pytest.approx(force, abs=1e-9 * 3500.0), member
        for point, jf in mine.upright_joints.items():
            np.testing.assert_allclose(theirs.upright_joints[point].force_N, jf.force_N,
                                       rtol=0, atol=1e-9 * 3500.0, err_msg=point)
