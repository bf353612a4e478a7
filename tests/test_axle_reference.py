"""Dependent axles: the axle-file reader and the natural-coordinate reference
against textbook constructions (closed forms).

- Panhard 3-link: the roll center is where the rod crosses the axle's center
  plane (front view at the rod's x), and with parallel lower links the roll
  axis is parallel to them: roll steer = -tan(lower-link inclination).
- Watt linkage: the roll center is the rocker's center pivot (pivot on the
  axle or on the body).
- Triangulated 4-link: the roll axis passes through the upper links' apex
  and through the lower links' crossing.
- A-arm: the roll axis passes through the apex and the lower links' crossing.
- Parallel 4-link + Panhard: the equivalent upper link gives the Panhard
  crossing too, and the real upper links' bind is antisymmetric in roll.
- Statics (Lagrange multipliers): virtual work of load and supports vanishes
  (1e-9) and the axle's free body with each link a two-force member along
  its line balances (1e-9).
- Twist beam: in roll each arm turns about its bushing-to-shear-center line
  (roll camber, front-view swing arm and roll center of that construction,
  1e-9); in bump the beam turns rigidly about the bushing line (arcs, 1e-9).
- Bad input: one line naming the file and the problem (free or locked axle,
  a zero-length link, a leaf spring without a shackle).
"""

import tomllib
from pathlib import Path

import numpy as np
import pytest
from shipped import BAD_AXLES, a_arm_axle, load_error, parallel_4link_axle
from shipped import axle_data as data

from suspkit.axle_file import axle_from_dict, is_axle_file, load_axle
from suspkit.errors import SuspkitInputError
from suspkit.natural import NaturalModel, twist, zero_pitch_axes
from suspkit.reference_axle import (
    axle_motion,
    axle_statics,
    check_mobility,
    describe_axle,
    describe_twist_beam,
    front_view_center,
    heavy_axle_values,
    twist_beam_drivers,
    twist_beam_roll,
)

HARDPOINTS = Path(__file__).resolve().parent.parent / "hardpoints" / "axles"
TOL_MM = 1e-9
STATES = ([0.0, 40.0, -40.0, 60.0, -30.0], [0.0, -40.0, 40.0, 60.0, 50.0])




def roll_twists(axle):
    """Per state: the model, the solved positions and the axle's rigid motion
    (omega, v at the origin) under opposite wheel travel, and under equal."""
    model = check_mobility(axle)
    targets = np.column_stack(STATES)
    names = [n for n in model.mech.body("axle").points if n in model.unknown_names]
    ui = [model.unknown_names.index(n) for n in names]
    for q, values in zip(model.walk(targets), targets, strict=True):
        X = model.positions(q, values)
        T = model.tangent(q, values).reshape(-1, 3, 2)
        P = X[model.unknown][ui]
        yield (model, X, twist(P, T[ui] @ np.array([1.0, -1.0])),
               twist(P, T[ui] @ np.array([1.0, 1.0])))


def axle_point(model, X, name):
    return X[model.index[name]]


def test_axle_files_are_not_corner_files():
    found = {p.stem for p in HARDPOINTS.glob("*.toml")
             if is_axle_file(tomllib.loads(p.read_text()))}
    assert {"heavy_truck_rear_panhard", "watt_sedan_rear", "pickup_rear_4link",
            "heavy_truck_front_leaf", "hatchback_rear_twist_beam"} <= found
    for stem in found:
        parsed = data(stem)
        assert "points" not in parsed          # the corner discovery needs [points]
        axle = load_axle(HARDPOINTS / f"{stem}.toml")
        assert axle.track_mm == pytest.approx(2.0 * parsed["wheel"]["center"][1], abs=1e-12)
        for key, value in parsed["left"].items():   # mirrored side written once
            np.testing.assert_array_equal(axle.side_point(key, "right"),
                                          np.array(value) * [1.0, -1.0, 1.0])


def roll_axis(roll, bump):
    """(point, unit direction) of the roll axis: the pure rotation (zero pitch)
    among the axle's motions nearest the x axis (the other is the side-view
    pitch axis)."""
    points, dirs, valid = zero_pitch_axes(tuple(w[None] for w in roll),
                                          tuple(w[None] for w in bump))
    assert valid[0].all()
    k = int(np.argmax(np.abs(dirs[0, :, 0])))
    return points[0, k], dirs[0, k]


def line_gap(p, d, a, b):
    """Distance (mm) between the line (p, d) and the line through a and b, and
    the point of the second line nearest the first."""
    e = b - a
    s_t = np.linalg.lstsq(np.column_stack([d, -e]), a - p, rcond=None)[0]
    near_first, near_second = p + s_t[0] * d, a + s_t[1] * e
    return float(np.linalg.norm(near_first - near_second)), near_second


@pytest.mark.parametrize("rod_body_z", [560.0, 480.0, 640.0])
@pytest.mark.parametrize("upper_y", [150.0, 0.0])
def test_panhard_roll_center_is_the_rod_crossing(rod_body_z, upper_y):
    raw = data("heavy_truck_rear_panhard")
    raw["center"]["panhard_rod_body"][2] = rod_body_z
    raw["center"]["upper_link_body"][1] = raw["center"]["upper_link_axle"][1] = upper_y
    axle = axle_from_dict(raw)
    for model, X, (omega, v0), bump in roll_twists(axle):
        a, b = axle_point(model, X, "panhard_rod_body"), axle_point(model, X, "panhard_rod_axle")
        # a pure rotation keeps the rod's length only if its axis meets the rod's line
        gap, meet = line_gap(*roll_axis((omega, v0), bump), a, b)
        assert gap < TOL_MM
        if upper_y == 0.0 and np.allclose(X[model.unknown], model.X0[model.unknown]):
            # symmetric links: the roll axis meets the rod at the axle's center plane
            crossing = a[2] + (b[2] - a[2]) * (0.0 - a[1]) / (b[1] - a[1])
            assert meet[1] == pytest.approx(0.0, abs=TOL_MM)
            assert meet[2] == pytest.approx(crossing, abs=TOL_MM)
            y, z = front_view_center(omega, v0, meet[0])
            assert (y, z) == pytest.approx((0.0, crossing), abs=TOL_MM)


def test_parallel_lower_links_give_roll_steer_of_their_inclination():
    axle = load_axle(HARDPOINTS / "heavy_truck_rear_panhard.toml")
    body, end = axle.side_point("lower_link_body", "left"), axle.side_point("lower_link_axle",
                                                                           "left")
    inclination = np.arctan2(body[2] - end[2], body[0] - end[0])
    motion = axle_motion(axle, [0.0], [0.0])
    assert motion.roll_steer_deg_per_deg[0] == pytest.approx(-np.tan(inclination), abs=1e-9)


@pytest.mark.parametrize("pivot_on", ["axle", "body"])
@pytest.mark.parametrize("upper_y", [120.0, 0.0])
def test_watt_roll_center_is_the_center_pivot(pivot_on, upper_y):
    raw = data("watt_sedan_rear")
    raw["watt"]["pivot_on"] = pivot_on
    raw["center"]["upper_link_body"][1] = raw["center"]["upper_link_axle"][1] = upper_y
    axle = axle_from_dict(raw)
    model, X, roll, bump = next(roll_twists(axle))
    pivot = axle_point(model, X, "watt_pivot")
    # the linkage holds the pivot laterally (rods along y at design): the roll
    # axis meets the lateral line through the pivot ...
    gap, meet = line_gap(*roll_axis(roll, bump), pivot, pivot + [0.0, 1.0, 0.0])
    assert gap < TOL_MM
    if upper_y == 0.0:
        # ... at the pivot itself for a symmetric axle, which is then the roll center
        np.testing.assert_allclose(meet, pivot, rtol=0, atol=TOL_MM)
        assert front_view_center(*roll, pivot[0]) == pytest.approx((pivot[1], pivot[2]),
                                                                   abs=TOL_MM)


def _crossing(p1, d1, p2, d2):
    """The point nearest two lines (least squares)."""
    A = np.column_stack([d1, -d2])
    s, t = np.linalg.lstsq(A, p2 - p1, rcond=None)[0]
    return 0.5 * (p1 + s * d1 + p2 + t * d2)


def test_triangulated_4link_roll_axis_through_the_upper_apex_and_lower_crossing():
    axle = load_axle(HARDPOINTS / "pickup_rear_4link.toml")
    for model, X, roll, bump in roll_twists(axle):
        if not np.allclose(X[model.unknown], model.X0[model.unknown]):
            continue
        lines = {}
        for link in ("upper_link", "lower_link"):
            ends = [(axle_point(model, X, f"{link}_body_{s}"),
                     axle_point(model, X, f"{link}_axle_{s}")) for s in ("left", "right")]
            lines[link] = _crossing(ends[0][1], ends[0][0] - ends[0][1],
                                    ends[1][1], ends[1][0] - ends[1][1])
        on_axis, direction = roll_axis(roll, bump)
        for point in lines.values():
            off = (point - on_axis) - ((point - on_axis) @ direction) * direction
            assert np.linalg.norm(off) < 1e-6


def test_parallel_4link_equivalent_and_bind():
    axle = axle_from_dict(parallel_4link_axle())
    model, X, (omega, v0), _ = next(roll_twists(axle))
    assert front_view_center(omega, v0, -120.0)[1] == pytest.approx(430.0, abs=TOL_MM)
    motion = axle_motion(axle, [30.0, -30.0, 30.0], [-30.0, 30.0, 30.0])
    # the roll bind the bushings take; in bump only the axle's small yaw on the rod's
    # arc, antisymmetric to first order
    assert min(abs(motion.upper_bind_left_mm[:2]).min(), abs(motion.upper_bind_right_mm[:2]).min()
               ) > 1e-3
    assert motion.upper_bind_left_mm[2] == pytest.approx(-motion.upper_bind_right_mm[2], abs=1e-6)
    assert abs(motion.upper_bind_left_mm[2]) < 0.1 * abs(motion.upper_bind_left_mm[:2]).min()


def test_motion_reports_are_symmetric_and_consistent():
    axle = load_axle(HARDPOINTS / "pickup_rear_4link.toml")
    m = axle_motion(axle, [40.0, -40.0, 40.0], [-40.0, 40.0, 40.0])
    assert m.lateral_shift_mm[0] == pytest.approx(-m.lateral_shift_mm[1], abs=1e-9)
    assert m.camber_left_deg[0] == pytest.approx(-m.camber_right_deg[0], abs=1e-12)
    roll = np.degrees(np.arctan2(80.0 * np.cos(0.0), axle.track_mm))
    assert m.axle_roll_deg[0] == pytest.approx(roll, abs=1e-2)  # roll ~ atan(80/track)
    assert m.lateral_shift_mm[2] == pytest.approx(0.0, abs=1e-9)  # symmetric in bump
    assert np.all(np.abs(m.spring_mr_left - 0.83) < 0.01)


def test_heavy_values_of_the_seed_003_truck_axle():
    axle = load_axle(HARDPOINTS / "heavy_truck_rear_panhard.toml")
    values = heavy_axle_values(axle)
    motion = axle_motion(axle, [0.0], [0.0])
    assert values["roll_center_height_mm"] == pytest.approx(motion.roll_center_z_mm[0], abs=1e-9)
    assert values["roll_steer_deg_per_deg"] == pytest.approx(-40.0 / 900.0, abs=1e-9)


# -- bad input: one line naming the file and the problem -----------------------------------
def error(raw, source="axle.toml") -> str:
    return load_error(check_mobility, raw, source)


@pytest.mark.parametrize("case", sorted(BAD_AXLES))
def test_a_free_or_locked_axle_is_named(case):
    build, words = BAD_AXLES[case]
    assert words in error(build())


def test_zero_length_link_is_named():
    raw = data("watt_sedan_rear")
    raw["center"]["upper_link_body"] = raw["center"]["upper_link_axle"]
    with pytest.raises(SuspkitInputError) as err:
        axle_from_dict(raw, source="w.toml")
    assert str(err.value).startswith("w.toml: center.upper_link_body: the upper_link has zero")


def test_leaf_spring_without_shackle():
    raw = data("heavy_truck_front_leaf")
    del raw["left"]["shackle_body"]
    with pytest.raises(SuspkitInputError) as err:
        axle_from_dict(raw, source="leaf.toml")
    assert str(err.value) == "leaf.toml: left.shackle_body: missing"


def test_bad_keys_and_kind():
    raw = data("watt_sedan_rear")
    raw["kind"] = "corner"
    with pytest.raises(SuspkitInputError, match="kind: must be \"axle\""):
        axle_from_dict(raw)
    raw = data("watt_sedan_rear")
    raw["watt"]["pivot_on"] = "frame"
    with pytest.raises(SuspkitInputError, match="watt.pivot_on: unknown Watt center pivot"):
        axle_from_dict(raw)
    raw = data("pickup_rear_4link")
    raw["right"] = {"lower_link_body": [600.0, -500.0, 330.0], "bogus": [0, 0, 0]}
    with pytest.raises(SuspkitInputError, match="right.bogus: unknown key"):
        axle_from_dict(raw)


def test_description_is_square_for_every_solid_example():
    for name in ("heavy_truck_rear_panhard", "watt_sedan_rear", "pickup_rear_4link"):
        model = NaturalModel(describe_axle(load_axle(HARDPOINTS / f"{name}.toml")))
        assert model.n_rows == len(model.columns)


# -- statics: Lagrange multipliers against virtual work and the axle's free body ------------
LOADS = {"wc_left": np.array([-1500.0, 2500.0, 18000.0]),
         "wc_right": np.array([-1200.0, 2200.0, -15000.0])}


@pytest.mark.parametrize("name", ["heavy_truck_rear_panhard", "pickup_rear_4link"])
@pytest.mark.parametrize("travel", [(0.0, 0.0), (35.0, -25.0)])
def test_statics_virtual_work_and_free_body(name, travel):
    axle = load_axle(HARDPOINTS / f"{name}.toml")
    result = axle_statics(axle, *travel, LOADS)
    model = check_mobility(axle)
    values = np.array(travel)
    q = next(model.walk(values[None]))
    X = model.positions(q, values)
    T = model.tangent(q, values)
    # virtual work: load work + support work = 0 along every admissible motion
    scale = max(np.linalg.norm(f) for f in LOADS.values())
    for ds in (np.array([1.0, 0.0]), np.array([0.0, 1.0]), np.array([0.7, -0.3])):
        vel = np.zeros((len(model.names), 3))
        vel[model.unknown] = (T @ ds).reshape(-1, 3)
        work = sum(f @ vel[model.index[p]] for p, f in LOADS.items())
        work += sum(s * d for s, d in zip(result.wheel_support_N, ds, strict=True))
        assert abs(work) < 1e-9 * scale
    # free body of the axle: two-force links along their lines, supports vertical
    total, moment = np.zeros(3), np.zeros(3)
    for link in model.mech.links:
        body, end = X[model.index[link.a]], X[model.index[link.b]]
        f = result.links_N[link.name] * (body - end) / np.linalg.norm(body - end)
        total, moment = total + f, moment + np.cross(end, f)
    for k, wc in enumerate(("wc_left", "wc_right")):
        f = np.array([0.0, 0.0, result.wheel_support_N[k]]) + LOADS[wc]
        total, moment = total + f, moment + np.cross(X[model.index[wc]], f)
    assert np.linalg.norm(total) < 1e-9 * scale
    assert np.linalg.norm(moment) < 1e-9 * scale * 1000.0


# -- twist beam: the pivot-axis construction ---------------------------------------------
def test_twist_beam_roll_is_the_turn_about_the_bushing_to_shear_center_line():
    axle = load_axle(HARDPOINTS / "hatchback_rear_twist_beam.toml")
    roll = twist_beam_roll(axle)
    b, s = axle.side_point("arm_pivot", "left"), np.asarray(axle.points_mm["shear_center"])
    wc = axle.wheel_center_left_mm
    u = (s - b) / np.linalg.norm(s - b)
    k = 1.0 / np.cross(u, wc - b)[2]            # turn rate that lifts the wheel center 1 mm
    omega, v0 = roll.arm_twist
    np.testing.assert_allclose(omega, k * u, rtol=0, atol=1e-12)
    for point in (b, s):                        # pure rotation about the line b -> s
        np.testing.assert_allclose(v0 + np.cross(omega, point), 0.0, rtol=0, atol=1e-9)
    assert roll.roll_camber_deg_per_deg == pytest.approx(k * u[0] * axle.track_mm / 2.0,
                                                         abs=1e-9)
    t = (wc[0] - b[0]) / u[0]                   # the axis pierces the wheel's x plane
    ic = b + t * u
    assert roll.ic_left_mm == pytest.approx((ic[1], ic[2]), abs=1e-9)
    ground = wc[2] - axle.wheel_radius_mm
    rc = ground + (ic[2] - ground) * (0.0 - wc[1]) / (ic[1] - wc[1])
    assert roll.roll_center_z_mm == pytest.approx(rc, abs=1e-9)
    assert roll.fvsa_mm == pytest.approx(wc[1] - ic[1], abs=1e-9)


def test_twist_beam_bump_is_the_rigid_turn_about_the_bushing_line():
    axle = load_axle(HARDPOINTS / "hatchback_rear_twist_beam.toml")
    model = NaturalModel(describe_twist_beam(axle))
    targets = twist_beam_drivers(axle, [30.0, -45.0, 20.0], [30.0, -45.0, -10.0])
    b = axle.side_point("arm_pivot", "left")
    axis = axle.side_point("arm_pivot", "right") - b
    axis /= np.linalg.norm(axis)
    for q, values in zip(model.walk(targets), targets, strict=True):
        X = model.positions(q, values)
        assert np.max(np.abs(model.residual_jacobian(X, values)[0])) < TOL_MM
        if values[0] != values[1]:
            continue
        # equal travel: every point of both arms on its arc about the bushing line
        for name in ("wc_left", "wc_right", "spring_axle_left", "shear_center"):
            p0, p = model.X0[model.index[name]], X[model.index[name]]
            assert (p - p0) @ axis == pytest.approx(0.0, abs=1e-9)
            r0, r = p0 - b - ((p0 - b) @ axis) * axis, p - b - ((p - b) @ axis) * axis
            assert np.linalg.norm(r) == pytest.approx(np.linalg.norm(r0), abs=1e-9)


def test_a_arm_roll_axis_through_the_apex_and_lower_crossing():
    axle = axle_from_dict(a_arm_axle())
    model, X, roll, bump = next(roll_twists(axle))
    on_axis, direction = roll_axis(roll, bump)
    ends = [(axle_point(model, X, f"lower_link_body_{s}"),
             axle_point(model, X, f"lower_link_axle_{s}")) for s in ("left", "right")]
    lower = _crossing(ends[0][1], ends[0][0] - ends[0][1], ends[1][1], ends[1][0] - ends[1][1])
    for point in (axle_point(model, X, "a_arm_apex"), lower):
        off = (point - on_axis) - ((point - on_axis) @ direction) * direction
        assert np.linalg.norm(off) < 1e-6
    motion = axle_motion(axle, [0.0, 50.0, -50.0], [0.0, -50.0, 50.0])
    assert motion.roll_center_z_mm[0] == pytest.approx(
        front_view_center(*roll, axle.wheel_center_left_mm[0])[1], abs=1e-9)


def test_de_dion_is_guided_as_the_panhard_3link():
    raw = data("heavy_truck_rear_panhard")
    panhard = axle_motion(axle_from_dict(raw), [30.0, -20.0], [-30.0, 40.0])
    raw["type"] = "de_dion"
    de_dion = axle_motion(axle_from_dict(raw), [30.0, -20.0], [-30.0, 40.0])
    np.testing.assert_array_equal(de_dion.roll_center_z_mm, panhard.roll_center_z_mm)
