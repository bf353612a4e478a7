"""Rigid-linkage statics (suspkit.loads.statics) against conservation laws,
an independent free-body solve and closed forms.

- Virtual work: with a vertical contact load Fz the spring force is
  Fz x (contact vertical speed / spring length speed) from the kinematics
  (1e-9 relative); for any load, the work of the tire wrench on a virtual
  travel equals the spring's (and the bar's).
- The independent least-squares solve of suspkit.loads.reference (no
  Pinocchio) agrees on every member and pickup force to 1e-6 relative, for the
  shipped corners and for corners with skewed pivot axes, static camber and toe.
- A planar double wishbone under a vertical load: ball-joint forces from
  moments about the ball joint and the pivot axis; two-force members carry
  only axial force (their universal joint passes no moment).
"""

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from suspkit.errors import SuspkitInputError
from suspkit.hardpoints import Corner, corner_from_dict, load_corner
from suspkit.linkage import Linkage
from suspkit.loads.load import WheelLoad, upright_wrench
from suspkit.loads.reference import reference_loads
from suspkit.loads.statics import Statics, split_pivots

SHIPPED = ["ecoprt_front", "ecoprt_rear", "macpherson_hatchback", "pushrod_fsae",
           "pullrod_fsae", "sla_upper_spring"]
_CACHE = {}


def linkage_of(name: str) -> tuple[Linkage, Statics]:
    if name not in _CACHE:
        linkage = Linkage(load_corner(f"hardpoints/{name}.toml"))
        _CACHE[name] = linkage, Statics(linkage)
    return _CACHE[name]


def spring_length_speed(motion, i):
    p = motion.points_mm
    u = p["spring_outer"][i] - p["spring_inner"][i]
    u /= np.linalg.norm(u)
    return float(u @ (motion.velocity_per_travel["spring_outer"][i]
                      - motion.velocity_per_travel["spring_inner"][i]))


@pytest.mark.parametrize("name", SHIPPED)
def test_vertical_load_spring_force_by_virtual_work(name):
    linkage, statics = linkage_of(name)
    motion = linkage.solve_path(np.linspace(-30.0, 30.0, 7))
    fz = 2500.0
    for i, state in enumerate(motion):
        loads = statics.solve(state, WheelLoad(fz_N=fz))
        expected = fz * motion.velocity_per_travel["contact"][i][2] / spring_length_speed(motion, i)
        assert loads.spring_force_N == pytest.approx(expected, rel=1e-9)
        assert loads.spring_force_N < 0.0        # the spring is compressed by a wheel load
        assert loads.residual_N < 1e-8


@st.composite
def loads_strategy(draw):
    """Any tire load, its spin torque split between chassis, upright and free rolling."""
    chassis = draw(st.floats(0, 1))
    return WheelLoad(
        fx_N=draw(st.floats(-5000, 5000)), fy_N=draw(st.floats(-5000, 5000)),
        fz_N=draw(st.floats(0, 8000)), mz_Nm=draw(st.floats(-200, 200)),
        spin_torque_to_chassis=chassis,
        spin_torque_to_upright=(1.0 - chassis) * draw(st.floats(0, 1)),
        arb_torque_Nm=draw(st.floats(-100, 100)))


@settings(max_examples=30)
@given(name=st.sampled_from(SHIPPED), load=loads_strategy(), travel=st.floats(-25, 25))
def test_virtual_work_of_any_load(name, load, travel):
    """Power balance along the travel tangent (rack held): tire wrench on the
    upright + bar torque on its arm = spring force x spring length speed."""
    linkage, statics = linkage_of(name)
    motion = linkage.solve_path(travel)
    state = motion[0]
    loads = statics.solve(state, load)
    p = state.points_mm
    force, moment, _ = upright_wrench(load, p["contact"], p["wheel_center"], state.spin_axis)
    power = (force @ motion.velocity_per_travel["contact"][0]
             + moment @ motion.omega_per_travel["upright"][0])
    if linkage.corner.has_arb:
        axis = np.array([0.0, linkage.corner.y_sign, 0.0])
        power += 1000.0 * load.arb_torque_Nm * (axis @ motion.omega_per_travel["arb_arm"][0])
    spring_power = loads.spring_force_N * spring_length_speed(motion, 0)
    scale = 1.0 + np.abs(load.force_N).max()
    assert power == pytest.approx(spring_power, rel=1e-9, abs=1e-9 * scale)


def skewed(name: str, camber: float, toe: float) -> Corner:
    """A shipped corner with both arms' pivot axes skewed (front pivots moved
    up, in and forward) and static camber and toe."""
    corner = load_corner(f"hardpoints/{name}.toml")
    moved = {"lca_front": corner.points["lca_front"] + np.array([15.0, -12.0, 18.0])}
    if corner.has_upper_arm:
        moved["uca_front"] = corner.points["uca_front"] + np.array([-10.0, 14.0, -16.0])
    corner = corner.with_points(**moved)
    return replace(corner, static_camber_deg=camber, static_toe_deg=toe)


CASES = [(name, None) for name in SHIPPED] + [
    ("ecoprt_front", (-2.0, 0.5)), ("macpherson_hatchback", (-1.5, -0.3)),
    ("pushrod_fsae", (-2.5, 0.25)), ("pullrod_fsae", (1.0, -0.4)),
    ("ecoprt_rear", (-1.0, 0.3))]
AGREEMENT = 1e-6


def assert_agree(a, b, scale):
    assert set(a.members_N) == set(b.members_N)
    for key, value in a.members_N.items():
        assert value == pytest.approx(b.members_N[key], rel=AGREEMENT, abs=1e-9 * scale)
    for mine, theirs in ((a.upright_joints, b.upright_joints),
                         (a.chassis_pickups, b.chassis_pickups)):
        assert set(mine) == set(theirs)
        for key, jf in mine.items():
            ref = theirs[key]
            tol = AGREEMENT * np.linalg.norm(ref.force_N) + 1e-9 * scale
            assert np.linalg.norm(jf.force_N - ref.force_N) <= tol, key
            tol = AGREEMENT * np.linalg.norm(ref.moment_Nm) + 1e-9 * scale
            assert np.linalg.norm(jf.moment_Nm - ref.moment_Nm) <= tol, key
    if b.rack_force_N is None:
        assert a.rack_force_N is None
    else:
        assert a.rack_force_N == pytest.approx(b.rack_force_N, rel=AGREEMENT, abs=1e-9 * scale)


@pytest.mark.parametrize(("name", "skew"), CASES)
@pytest.mark.parametrize("split", ["equal", "front", 0.3])
def test_independent_free_body_solve_agrees(name, skew, split):
    corner = load_corner(f"hardpoints/{name}.toml") if skew is None else skewed(name, *skew)
    linkage = Linkage(corner)
    statics = Statics(linkage, axial_split=split)
    rack = np.array([0.0, 0.0, 4.0, -6.0]) if corner.steered else 0.0
    motion = linkage.solve_path(np.array([-20.0, 0.0, 15.0, 30.0]), rack)
    load = WheelLoad(fx_N=-2100.0, fy_N=3300.0, fz_N=4100.0, mz_Nm=-55.0,
                     spin_torque_to_chassis=0.4, spin_torque_to_upright=0.5,
                     arb_torque_Nm=35.0)
    for state in motion:
        mine = statics.solve(state, load)
        theirs = reference_loads(corner, state, load, statics.share)
        assert theirs.residual_N < 1e-6
        assert_agree(mine, theirs, scale=4100.0)


def test_mirrored_corner_agrees_too():
    corner = load_corner("hardpoints/ecoprt_front.toml").mirrored()
    linkage = Linkage(corner)
    state = linkage.solve_path(12.0, 3.0)[0]
    load = WheelLoad(fx_N=900.0, fy_N=-2500.0, fz_N=3000.0, mz_Nm=30.0)
    assert_agree(Statics(linkage).solve(state, load), reference_loads(corner, state, load),
                 scale=3000.0)


PLANAR = {
    "name": "planar SLA", "type": "double_wishbone", "steered": True,
    "wheel": {"center": [0.0, 640.0, 290.0], "radius": 290.0},
    "points": {
        "lca_front": [150.0, 220.0, 140.0], "lca_rear": [-150.0, 220.0, 140.0],
        "lca_outer": [0.0, 610.0, 120.0],
        "uca_front": [120.0, 300.0, 420.0], "uca_rear": [-120.0, 300.0, 420.0],
        "uca_outer": [0.0, 580.0, 440.0],
        "tie_rod_inner": [-110.0, 260.0, 300.0], "tie_rod_outer": [-110.0, 600.0, 300.0],
        "spring_inner": [0.0, 360.0, 560.0], "spring_outer": [0.0, 470.0, 130.0]},
}


def cross2(a, b):
    return a[0] * b[1] - a[1] * b[0]


def test_planar_double_wishbone_closed_form():
    """Pivot axes along x, all loads in the y-z plane: the upper arm is a
    two-force member; moments about the lower ball joint give its force,
    the upright's force balance the lower ball joint's, moments of the lower
    arm about its pivot axis the spring's."""
    corner = corner_from_dict(PLANAR)
    linkage = Linkage(corner)
    state = linkage.solve_path(0.0)[0]
    fz = 3000.0
    loads = Statics(linkage).solve(state, WheelLoad(fz_N=fz))
    p = {k: v[1:] for k, v in state.points_mm.items()}       # (y, z)
    d_upper = p["uca_front"] - p["uca_outer"]
    d_upper /= np.linalg.norm(d_upper)
    contact = p["contact"]
    # upright: moments about the lower ball joint of the contact load and the upper arm force
    f_upper = -cross2(contact - p["lca_outer"], [0.0, fz]) / cross2(p["uca_outer"]
                                                                    - p["lca_outer"], d_upper)
    upper = f_upper * d_upper                        # force on the upright at uca_outer
    lower = -(upper + np.array([0.0, fz]))           # force on the upright at lca_outer
    np.testing.assert_allclose(loads.upright_joints["uca_outer"].force_N[1:], upper, rtol=1e-9)
    np.testing.assert_allclose(loads.upright_joints["lca_outer"].force_N[1:], lower, rtol=1e-9)
    np.testing.assert_allclose(loads.upright_joints["uca_outer"].force_N[0], 0.0, atol=1e-9)
    assert abs(loads.members_N["tie_rod"]) < 1e-9 * fz
    # lower arm: moments about its pivot axis of the ball-joint force and the spring
    u_spring = p["spring_outer"] - p["spring_inner"]
    u_spring /= np.linalg.norm(u_spring)
    pivot = p["lca_front"]
    tension = cross2(p["lca_outer"] - pivot, -lower) / cross2(p["spring_outer"] - pivot, u_spring)
    assert loads.spring_force_N == pytest.approx(tension, rel=1e-9)
    # the arm pivots share the chassis load equally (symmetric about x = 0)
    front, rear = loads.chassis_pickups["lca_front"], loads.chassis_pickups["lca_rear"]
    np.testing.assert_allclose(front.force_N, rear.force_N, rtol=1e-9, atol=1e-9 * fz)


@pytest.mark.parametrize("name", SHIPPED)
def test_two_force_members_carry_only_axial_force(name):
    linkage, statics = linkage_of(name)
    state = linkage.solve_path(18.0)[0]
    loads = statics.solve(state, WheelLoad(fx_N=1500.0, fy_N=-2800.0, fz_N=3500.0,
                                           mz_Nm=60.0, arb_torque_Nm=25.0))
    ends = {"tie_rod": ("tie_rod_inner", "tie_rod_outer"), "rod": ("rod_outer", "rod_inner"),
            "arb_link": ("arb_link_outer", "arb_link_inner")}
    for body, (a, b) in ends.items():
        if body not in loads.joint_wrenches:
            continue
        w = loads.joint_wrenches[body]
        u = state.points_mm[b] - state.points_mm[a]
        u /= np.linalg.norm(u)
        assert np.linalg.norm(w.moment_Nm) < 1e-9 * 3500.0
        assert np.linalg.norm(np.cross(w.force_N, u)) < 1e-9 * 3500.0
        # the joint force on the link at its inner end is minus the tension along it
        assert w.force_N @ u == pytest.approx(-loads.members_N[body], rel=1e-9, abs=1e-9)


def test_axial_split_moves_only_the_axial_part():
    linkage, _ = linkage_of("ecoprt_front")
    state = linkage.solve_path(10.0)[0]
    load = WheelLoad(fx_N=-3000.0, fz_N=3000.0)
    front = Statics(linkage, "front").solve(state, load).chassis_pickups
    rear = Statics(linkage, "rear").solve(state, load).chassis_pickups
    p = state.points_mm
    e = p["lca_front"] - p["lca_rear"]
    e /= np.linalg.norm(e)
    total = front["lca_front"].force_N + front["lca_rear"].force_N
    np.testing.assert_allclose(rear["lca_front"].force_N + rear["lca_rear"].force_N, total)
    assert rear["lca_front"].force_N @ e == pytest.approx(0.0, abs=1e-9)
    assert front["lca_rear"].force_N @ e == pytest.approx(0.0, abs=1e-9)
    normal = front["lca_front"].force_N - (front["lca_front"].force_N @ e) * e
    np.testing.assert_allclose(rear["lca_front"].force_N, normal, atol=1e-9)


def test_split_pivots_reproduces_the_wrench():
    rng = np.random.default_rng(3)
    first, second = rng.normal(size=3) * 100, rng.normal(size=3) * 100
    e = (first - second) / np.linalg.norm(first - second)
    force = rng.normal(size=3) * 1000
    moment = rng.normal(size=3) * 1e5
    moment -= (moment @ e) * e
    f1, f2 = split_pivots(force, moment, first, second, 0.25)
    np.testing.assert_allclose(f1 + f2, force)
    np.testing.assert_allclose(np.cross(first - second, f1), moment)
    assert f1 @ e == pytest.approx(0.25 * (force @ e))


def test_bad_split_is_an_input_error():
    linkage, _ = linkage_of("ecoprt_front")
    with pytest.raises(SuspkitInputError, match="axial split"):
        Statics(linkage, "middle")
    with pytest.raises(SuspkitInputError, match="fraction"):
        Statics(linkage, 1.5)
    with pytest.raises(SuspkitInputError, match="finite"):
        WheelLoad(fz_N=float("nan"))
