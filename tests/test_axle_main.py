"""Dependent axles on the main path (suspkit.linkage.dependent: the Pinocchio
mechanism and the compiled kernel with two wheel drivers) against the
independent natural-coordinate reference (suspkit.reference_axle) and the
textbook closed forms.

- Every axle file in hardpoints/axles/ and the variants of the types no file
  ships (A-arm, parallel 4-link, De Dion, Watt pivot on the body): closure
  below 1e-9 mm in bump (+-80 mm equal travel), roll (opposite travel) and a
  mixed grid, checked on the solved points (every link keeps its length, each
  wheel center at its driven height); every quantity of the reference's
  AxleMotion agrees to 1e-6 (mm, deg, ratio). A type neither solver takes
  (the leaf spring) is skipped by its refusal.
- Closed forms, 1e-6: the Panhard roll center at the rod's crossing of the
  center plane and the lateral shift on the rod's arc; the Watt roll center at
  the pivot (each carried to the wheel centers' plane x along the roll axis,
  parallel to the parallel lower links) and the pivot's lateral drift over +-80 mm (the planar Watt
  four-bar); the triangulated 4-link's roll center on the line through the
  upper apex and the lower links' crossing; roll steer = -tan(lower-link
  inclination) for parallel lower links; the twist beam's roll camber, swing
  arm and roll center from the bushing-to-shear-center axis.
- Bad input: free or locked axles name the motion or the link in one line.
"""

import numpy as np
import pinocchio as pin
import pytest
from scipy.optimize import fsolve
from shipped import AXLES, BAD_AXLES, axle_data, axle_files, axle_variants, load_error

from suspkit.axle_file import axle_from_dict, load_axle
from suspkit.errors import SuspkitInputError
from suspkit.linkage import backend, kernel
from suspkit.linkage.dependent import (
    DependentAxle,
    DependentMotion,
    axle_roll_values,
    load_checked_axle,
)
from suspkit.reference_axle import axle_motion, describe_axle, twist_beam_roll

TOL = 1e-6                # agreement and closed forms (mm, deg, ratio)
CLOSURE_MM = 1e-9
FAR_RTOL = 1e-10          # relative, for instant centers far out
BUMP = np.linspace(-80.0, 80.0, 9)
ROLL = np.linspace(-60.0, 60.0, 7)
GRID = np.array([(a, b) for a in (-50.0, 0.0, 50.0) for b in (-40.0, 10.0, 60.0)])
LEFT = np.concatenate([BUMP, ROLL, GRID[:, 0]])
RIGHT = np.concatenate([BUMP, -ROLL, GRID[:, 1]])
CASES = {p.stem: p for p in axle_files()} | axle_variants()
REFERENCE_FIELDS = [k for k in DependentMotion.__dataclass_fields__
                    if k not in ("roll_camber_deg_per_deg", "fvsa_mm", "residual_mm",
                                 "points_mm", "spin_axis_left", "spin_axis_right")]


def axle_of(case: str):
    value = CASES[case]
    return load_axle(value) if not isinstance(value, dict) else axle_from_dict(value,
                                                                               source=case)


def main_or_skip(axle) -> DependentAxle:
    """The main-path axle; a type both solvers refuse (with one line each) is skipped."""
    try:
        return DependentAxle(axle)
    except SuspkitInputError as main_refusal:
        with pytest.raises(SuspkitInputError) as ref_refusal:
            describe_axle(axle)
        assert "\n" not in str(main_refusal) and "\n" not in str(ref_refusal.value)
        pytest.skip(f"refused: {main_refusal}")


@pytest.fixture(scope="module")
def solved():
    cache = {}

    def get(case: str):
        if case not in cache:
            axle = axle_of(case)
            cache[case] = axle, main_or_skip(axle).solve(LEFT, RIGHT)
        return cache[case]
    return get


@pytest.mark.parametrize("case", sorted(CASES))
def test_closure_of_every_axle(case, solved):
    axle, motion = solved(case)
    assert np.max(motion.residual_mm) < CLOSURE_MM
    p = motion.points_mm
    np.testing.assert_allclose(p["wc_left"][:, 2] - axle.wheel_center_left_mm[2], LEFT,
                               rtol=0, atol=CLOSURE_MM)
    np.testing.assert_allclose(p["wc_right"][:, 2] - axle.wheel_center_right_mm[2], RIGHT,
                               rtol=0, atol=CLOSURE_MM)
    d = DependentAxle(axle)
    replaced = d.template.replaced
    for link in axle.links:
        if link.name in replaced:
            continue
        length = np.linalg.norm(p[link.body_point] - p[link.axle_point], axis=1)
        design = np.linalg.norm(axle.points_mm[link.body_point]
                                - axle.points_mm[link.axle_point])
        np.testing.assert_allclose(length, design, rtol=0, atol=CLOSURE_MM, err_msg=link.name)
    for spec in d.topology.links:                  # template links (rods, equivalents)
        length = np.linalg.norm(p[spec.inner] - p[spec.outer], axis=1)
        design = np.linalg.norm(d.points[spec.inner] - d.points[spec.outer])
        np.testing.assert_allclose(length, design, rtol=0, atol=CLOSURE_MM, err_msg=spec.body)


@pytest.mark.parametrize("case", sorted(CASES))
def test_every_quantity_agrees_with_the_reference(case, solved):
    axle, motion = solved(case)
    if not DependentAxle(axle).template.rigid:
        # the twist beam: the reference's construction at design (twist_beam_roll)
        roll, design = twist_beam_roll(axle), int(np.argmin(np.abs(LEFT) + np.abs(RIGHT)))
        assert motion.roll_camber_deg_per_deg[design] == pytest.approx(
            roll.roll_camber_deg_per_deg, abs=TOL)
        assert motion.fvsa_mm[design] == pytest.approx(roll.fvsa_mm, abs=TOL)
        assert motion.roll_center_z_mm[design] == pytest.approx(roll.roll_center_z_mm, abs=TOL)
        return
    reference = axle_motion(axle, LEFT, RIGHT)
    for name in REFERENCE_FIELDS:
        # rtol: a side-view instant center kilometres out (an axle nearly not
        # pitching) is ill-conditioned; every other value is far below 1e4
        np.testing.assert_allclose(getattr(motion, name), getattr(reference, name),
                                   rtol=FAR_RTOL, atol=TOL, err_msg=name)


def test_heavy_values_and_roll_values_agree():
    for path in axle_files():
        axle = load_axle(path)
        try:
            values = axle_roll_values(axle)
        except SuspkitInputError:
            continue
        motion = DependentAxle(axle).solve(0.0, 0.0)
        ground = axle.wheel_center_left_mm[2] - axle.wheel_radius_mm
        assert values.roll_center_height_mm == pytest.approx(
            motion.roll_center_z_mm[0] - ground, abs=1e-12)
        assert values.track_mm == axle.track_mm
        mean = 0.5 * (motion.spring_mr_left[0] + motion.spring_mr_right[0])
        assert values.spring_motion_ratio == pytest.approx(mean, abs=1e-12)
        if axle.type == "twist_beam":
            assert values.roll_camber_deg_per_deg == pytest.approx(
                twist_beam_roll(axle).roll_camber_deg_per_deg - 1.0, abs=TOL)
        else:
            assert values.roll_camber_deg_per_deg == pytest.approx(0.0, abs=1e-12)
            reference = axle_motion(axle, [0.0], [0.0])
            assert values.roll_steer_deg_per_deg == pytest.approx(
                reference.roll_steer_deg_per_deg[0], abs=TOL)
            assert values.roll_center_height_mm == pytest.approx(
                reference.roll_center_z_mm[0] - ground, abs=TOL)


# -- closed forms --------------------------------------------------------------------------
def lower_slope(axle) -> float:
    """dz/dx of the (parallel) lower links."""
    body, end = (axle.side_point(f"lower_link_{e}", "left") for e in ("body", "axle"))
    return float((body[2] - end[2]) / (body[0] - end[0]))


@pytest.mark.parametrize("rod_body_z", [560.0, 480.0])
def test_panhard_roll_center_and_shift_on_the_rods_arc(rod_body_z):
    raw = axle_data("heavy_truck_rear_panhard")
    raw["center"]["panhard_rod_body"][2] = rod_body_z
    raw["center"]["upper_link_body"][1] = raw["center"]["upper_link_axle"][1] = 0.0
    axle = axle_from_dict(raw)
    motion = DependentAxle(axle).solve(BUMP, BUMP)
    a, b = (np.asarray(raw["center"][k], float) for k in ("panhard_rod_body", "panhard_rod_axle"))
    design = BUMP == 0.0
    crossing = a[2] + (b[2] - a[2]) * (0.0 - a[1]) / (b[1] - a[1])
    # the roll axis: through the crossing, parallel to the (parallel) lower links;
    # the roll center is where it pierces the wheel centers' plane x
    assert motion.roll_center_z_mm[design][0] == pytest.approx(
        crossing + (axle.wheel_center_left_mm[0] - b[0]) * lower_slope(axle), abs=TOL)
    assert motion.roll_center_y_mm[design][0] == pytest.approx(0.0, abs=TOL)
    # equal travel of the symmetric axle: no roll, no yaw; the rod's axle end
    # is on the rod's arc about its body end, and the axle shifts with it
    end = motion.points_mm["panhard_rod_axle"]
    length = np.linalg.norm(b - a)
    arc_y = a[1] + np.sign(b[1] - a[1]) * np.sqrt(
        length ** 2 - (end[:, 0] - a[0]) ** 2 - (end[:, 2] - a[2]) ** 2)
    np.testing.assert_allclose(motion.axle_roll_deg, 0.0, atol=TOL)
    np.testing.assert_allclose(motion.axle_yaw_deg, 0.0, atol=TOL)
    np.testing.assert_allclose(motion.lateral_shift_mm, arc_y - b[1], rtol=0, atol=TOL)
    assert np.ptp(motion.lateral_shift_mm) > 1.0            # the shift is there to check


@pytest.mark.parametrize("pivot_on", ["axle", "body"])
def test_watt_roll_center_at_the_pivot_and_its_drift(pivot_on):
    raw = axle_data("watt_sedan_rear")
    raw["watt"]["pivot_on"] = pivot_on
    # upper link on the center plane and parallel to the lower links (a side-view
    # parallelogram): in equal travel the axle translates without turning
    raw["center"]["upper_link_axle"] = [40.0, 0.0, 380.0]
    raw["center"]["upper_link_body"] = [520.0, 0.0, 420.0]
    if pivot_on == "body":      # the rods' far ends on the axle
        raw["center"]["watt_upper_end"] = [-120.0, 520.0, 400.0]
        raw["center"]["watt_lower_end"] = [-120.0, -520.0, 240.0]
    axle = axle_from_dict(raw)
    motion = DependentAxle(axle).solve(BUMP, BUMP)
    c = raw["center"]
    pivot, upper, lower, upper_end, lower_end = (np.asarray(c[k], float) for k in (
        "watt_pivot", "watt_upper", "watt_lower", "watt_upper_end", "watt_lower_end"))
    design = int(np.argmin(np.abs(BUMP)))
    assert motion.roll_center_y_mm[design] == pytest.approx(pivot[1], abs=TOL)
    assert motion.roll_center_z_mm[design] == pytest.approx(
        pivot[2] + (axle.wheel_center_left_mm[0] - pivot[0]) * lower_slope(axle), abs=TOL)
    np.testing.assert_allclose(motion.axle_pitch_deg, 0.0, atol=1e-9)
    np.testing.assert_allclose(motion.axle_roll_deg, 0.0, atol=1e-9)
    moved = motion.points_mm["wc_left"] - axle.wheel_center_left_mm    # the axle's translation
    arm_up, arm_down = upper - pivot, lower - pivot
    rod_up, rod_down = np.linalg.norm(upper_end - upper), np.linalg.norm(lower_end - lower)
    for k in range(len(BUMP)):
        dx, _, dz = moved[k]

        def closure(unknowns, dx=dx, dz=dz):
            """The planar Watt four-bar: lateral shift s of the axle and rocker angle t."""
            s, t = unknowns
            turn = np.array([[1.0, 0.0, 0.0], [0.0, np.cos(t), -np.sin(t)],
                             [0.0, np.sin(t), np.cos(t)]])
            shift = np.array([dx, s, dz])
            center = pivot + (shift if pivot_on == "axle" else 0.0)
            ends = [center + turn @ arm_up, center + turn @ arm_down]
            far = [upper_end + (0.0 if pivot_on == "axle" else shift),
                   lower_end + (0.0 if pivot_on == "axle" else shift)]
            return [np.linalg.norm(ends[0] - far[0]) - rod_up,
                    np.linalg.norm(ends[1] - far[1]) - rod_down]

        s, _ = fsolve(closure, [0.0, 0.0], xtol=1e-14)
        assert motion.lateral_shift_mm[k] == pytest.approx(s, abs=TOL)
        if pivot_on == "axle":          # the pivot's lateral drift is the axle's shift
            assert motion.points_mm["watt_pivot"][k, 1] - pivot[1] == pytest.approx(s, abs=TOL)
    assert np.ptp(motion.lateral_shift_mm) > 1e-3      # a drift to check (third order)


def _crossing(p1, d1, p2, d2):
    """The point nearest two lines (least squares)."""
    s, t = np.linalg.lstsq(np.column_stack([d1, -d2]), p2 - p1, rcond=None)[0]
    return 0.5 * (p1 + s * d1 + p2 + t * d2)


def test_triangulated_4link_roll_center_on_the_apex_line():
    axle = load_axle(next(p for p in axle_files() if p.stem == "pickup_rear_4link"))
    motion = DependentAxle(axle).solve(0.0, 0.0)
    apex = {}
    for link in ("upper_link", "lower_link"):
        ends = [(axle.side_point(f"{link}_body", s), axle.side_point(f"{link}_axle", s))
                for s in ("left", "right")]
        apex[link] = _crossing(ends[0][1], ends[0][0] - ends[0][1],
                               ends[1][1], ends[1][0] - ends[1][1])
    a, b = apex["upper_link"], apex["lower_link"]
    x = axle.wheel_center_left_mm[0]
    pierce = a + (b - a) * (x - a[0]) / (b[0] - a[0])       # the roll axis at the axle's x
    assert motion.roll_center_y_mm[0] == pytest.approx(pierce[1], abs=TOL)
    assert motion.roll_center_z_mm[0] == pytest.approx(pierce[2], abs=TOL)
    # roll steer: the roll axis's slope in side view
    assert motion.roll_steer_deg_per_deg[0] == pytest.approx(
        -(b[2] - a[2]) / (b[0] - a[0]), abs=TOL)


def test_parallel_lower_links_give_roll_steer_of_their_inclination():
    axle = load_axle(next(p for p in axle_files() if p.stem == "heavy_truck_rear_panhard"))
    body, end = axle.side_point("lower_link_body", "left"), axle.side_point("lower_link_axle",
                                                                           "left")
    inclination = np.arctan2(body[2] - end[2], body[0] - end[0])
    motion = DependentAxle(axle).solve(0.0, 0.0)
    assert motion.roll_steer_deg_per_deg[0] == pytest.approx(-np.tan(inclination), abs=TOL)


def test_twist_beam_roll_from_the_bushing_to_shear_center_axis():
    axle = load_axle(next(p for p in axle_files() if p.stem == "hatchback_rear_twist_beam"))
    d = DependentAxle(axle)
    motion = d.solve(BUMP, BUMP)
    design = int(np.argmin(np.abs(BUMP)))
    b, s = axle.side_point("arm_pivot", "left"), np.asarray(axle.points_mm["shear_center"])
    wc = axle.wheel_center_left_mm
    u = (s - b) / np.linalg.norm(s - b)
    k = 1.0 / np.cross(u, wc - b)[2]            # turn rate that lifts the wheel center 1 mm
    assert motion.roll_camber_deg_per_deg[design] == pytest.approx(
        k * u[0] * axle.track_mm / 2.0, abs=TOL)
    ic = b + (wc[0] - b[0]) / u[0] * u          # the axis pierces the wheel's x plane
    ground = wc[2] - axle.wheel_radius_mm
    rc = ground + (ic[2] - ground) * (0.0 - wc[1]) / (ic[1] - wc[1])
    assert motion.roll_center_z_mm[design] == pytest.approx(rc, abs=TOL)
    assert motion.fvsa_mm[design] == pytest.approx(wc[1] - ic[1], abs=TOL)
    # equal travel: the rigid turn about the bushing line, every point on its arc
    axis = axle.side_point("arm_pivot", "right") - b
    axis /= np.linalg.norm(axis)
    for name in ("wc_left", "wc_right", "spring_axle_left", "shear_center"):
        p0, p = d.points[name], motion.points_mm[name]
        np.testing.assert_allclose((p - p0) @ axis, 0.0, atol=1e-9)
        r0 = p0 - b - ((p0 - b) @ axis) * axis
        r = p - b - np.outer((p - b) @ axis, axis)
        np.testing.assert_allclose(np.linalg.norm(r, axis=1), np.linalg.norm(r0), atol=1e-9)
    np.testing.assert_allclose(motion.camber_left_deg, axle.static_camber_deg, atol=1e-9)


# -- bad input -----------------------------------------------------------------------------
def error(raw, source="axle.toml") -> str:
    text = load_error(DependentAxle, raw, source)
    assert text.startswith(f"{source}: type: ")
    return text


@pytest.mark.parametrize("case", sorted(BAD_AXLES))
def test_a_free_or_locked_axle_is_named_at_load(case):
    build, words = BAD_AXLES[case]
    assert words in error(build())


def test_leaf_spring_is_refused_in_one_line():
    raw = axle_data("heavy_truck_front_leaf")
    assert "'leaf_spring' mechanism is not solved yet" in error(raw)


# -- the kernel's driver rows on the axle model ----------------------------------------------
@pytest.mark.parametrize("case", ["watt_sedan_rear", "hatchback_rear_twist_beam", "a_arm"])
def test_kernel_system_equals_pinocchio_with_two_drivers(case):
    """The square system at random configurations: the loop rows are Pinocchio's
    constraint Jacobian and residual, the two driver rows the z rows of the wheel
    centers' velocities, the turned row (twist beam) its joint coordinate."""
    d = DependentAxle(axle_of(case))
    pl = d.pin
    model, data = pl.model, pl.data
    rng = np.random.default_rng(3)
    for _ in range(3):
        q = pin.integrate(model, pl.q_design, rng.normal(scale=0.1, size=d.nv))
        inputs = rng.normal(scale=20.0, size=3)
        for code in (backend._interpreted, backend.compiled()):
            rotation, translation, jac, system, minus_r = d._buffers
            code.evaluate(*d._kernel, q, inputs, rotation, translation, jac, system, minus_r,
                          np.zeros(kernel.SCRATCH))
            pin.computeJointJacobians(model, data, q)
            n_loop = 3 * len(d.topology.loops)
            want = np.zeros(d.nv)
            for k, (cm, cd) in enumerate(zip(pl.constraint_models, pl.constraint_datas,
                                             strict=True)):
                cm.calc(model, data, cd)
                want[3 * k:3 * k + 3] = cd.oMc1.translation - cd.oMc2.translation
            if n_loop:
                np.testing.assert_allclose(system[:n_loop], pin.getConstraintsJacobian(
                    model, data, pl.constraint_models, pl.constraint_datas), atol=1e-10)
            J = np.asarray(data.J).reshape(6, d.nv)
            for row, (side, body) in enumerate(zip(("left", "right"), d.template.wheel_bodies,
                                                   strict=True)):
                placement = data.oMi[pl.joint_id[body]]
                wc = placement.act(d.points[f"wc_{side}"] - pl.origin_mm[body])
                want[n_loop + row] = wc[2] - d.points[f"wc_{side}"][2] - inputs[row]
                Jb = J * pl.support_mask[body]
                np.testing.assert_allclose(system[n_loop + row],
                                           Jb[2] + wc[1] * Jb[3] - wc[0] * Jb[4], atol=1e-10)
            if d.template.turned is not None:
                jid = pl.joint_id[d.template.turned]
                want[-1] = q[model.idx_qs[jid]] - inputs[2]
            np.testing.assert_allclose(-minus_r, want, atol=1e-10)


def test_interpreted_and_compiled_axle_paths_agree(monkeypatch):
    """The same walk run both ways: every reported quantity and point within 1e-9."""
    axle = axle_of("watt_sedan_rear")
    motions = {}
    for mode in ("interpreted", "compiled"):
        monkeypatch.setenv("SUSPKIT_KERNEL", mode)
        motions[mode] = DependentAxle(axle).solve(LEFT, RIGHT)
    a, b = motions["interpreted"], motions["compiled"]
    for name in REFERENCE_FIELDS + ["roll_camber_deg_per_deg", "fvsa_mm"]:
        np.testing.assert_allclose(getattr(a, name), getattr(b, name), rtol=FAR_RTOL, atol=1e-9,
                                   err_msg=name)
    for point in a.points_mm:
        np.testing.assert_allclose(a.points_mm[point], b.points_mm[point], rtol=0, atol=1e-9,
                                   err_msg=point)


def test_a_state_out_of_reach_is_a_one_line_lockup():
    """Past full stretch of a link the walk stops at the last state it reached and
    names it (one line, the file first)."""
    from suspkit.errors import LinkageLockupError

    axle = axle_of("watt_sedan_rear")
    with pytest.raises(LinkageLockupError) as err:
        DependentAxle(axle).solve([0.0, -300.0], [0.0, -300.0])
    text = str(err.value)
    assert "\n" not in text and text.startswith(f"{axle.source}: axle locks up at travel left ")
    assert "(requested -300.00 / -300.00 mm)" in text
    assert -300.0 < err.value.travel_mm < -80.0       # it got past the sweeps' range


def test_load_checked_axle_fails_at_load_time(tmp_path):
    text = (AXLES / "heavy_truck_rear_panhard.toml").read_text().replace(
        "panhard_rod_body = [-150.0, -600.0, 560.0]", "panhard_rod_body = [750.0, 600.0, 520.0]")
    path = tmp_path / "free.toml"
    path.write_text(text)
    with pytest.raises(SuspkitInputError) as err:
        load_checked_axle(path)
    assert str(err.value).startswith(f"{path}: type: the axle is free to move laterally")
    assert load_checked_axle(AXLES / "heavy_truck_rear_panhard.toml").type == "panhard_3link"
