"""The studies' steering-axis columns on every type: the Jet kinematics
(suspkit/study/implicit.py) carry the zero-pitch axis of the upright's twists
with the steering link removed (suspkit/linkage/motion.py ``steering_axes`` on
Jets) where the template names no physical kingpin (multilink, trailing arm
with a toe link).

- Values: every column of the Jet bump sweep (and steer sweep where steered)
  equals the main sweep's on every shipped corner file, 1e-9 (deg, mm; the
  steering columns measured within 4e-13).
- Derivatives: KPI, caster, scrub, trail and kingpin offset against central
  differences of re-solved sweeps (step 1e-3 mm, every parameter): within
  1e-7 of the column's largest derivative (measured at most 5.4e-10: the
  difference quotients' truncation and the re-solves' round-off).
- On physical kingpins the twist Jets give the kingpin line's derivatives
  (1e-9 relative).
- A pencil (a toe hinge meeting the arm's pivot axis: every member zero
  pitch) gives its line nearest z, and its Jets along moves that keep it.
- A study and an adjuster with KPI / caster targets on the virtual-kingpin
  front converge.

ISO 8855, left corner file, mm, deg."""

from __future__ import annotations

import textwrap
from pathlib import Path

import numpy as np
import pytest
from shipped import corner_files

from suspkit import metrics, sweep
from suspkit.hardpoints import corner_from_dict, load_corner, write_corner
from suspkit.linkage.axle import Axle
from suspkit.study.implicit import Parameters, jet_corner, jet_motion
from suspkit.study.runner import run_study
from suspkit.study.sensitivity import bump_sensitivity, roll_sensitivity, steer_sensitivity
from suspkit.study.spec import load_study
from suspkit.study.store import Store

HP = Path(__file__).resolve().parent.parent / "hardpoints"
CORNERS = corner_files()
STEERING = ("caster_deg", "kpi_deg", "scrub_radius_mm", "mechanical_trail_mm",
            "kingpin_offset_wheel_mm")
SIDED = tuple(f"{c}_{side}" for c in STEERING for side in ("left", "right"))
TRAVEL = np.array([-20.0, 0.0, 20.0])
RACK = np.array([-12.0, 4.0, 12.0])
FD_STEP_MM = 1e-3
FD_RELATIVE = 1e-7


def toe_link_trailing_arm(steered: bool):
    """A semi-trailing arm with a toe link (the upright on a hinge on the arm):
    on a rack when ``steered``, else the toe link's inner end on the body."""
    points = {"arm_pivot_inner": [249.62, 140.0, 292.14], "arm_pivot_outer": [330.0, 440.0, 300.0],
              "spring_inner": [40.0, 560.0, 480.0], "spring_outer": [40.0, 560.0, 240.0],
              "toe_hinge_lower": [10.0, 640.0, 180.0], "toe_hinge_upper": [-5.0, 610.0, 400.0],
              "tie_rod_inner": [-160.0, 300.0, 300.0], "tie_rod_outer": [-150.0, 630.0, 300.0]}
    return corner_from_dict({"name": "toe-link trailing arm", "type": "trailing_arm",
                             "units": "mm", "steered": steered,
                             "wheel": {"center": [0.0, 700.0, 290.0], "radius": 290.0},
                             "points": points}, source="trailing")


def _assert_columns_equal(sens, table, steering=STEERING) -> None:
    """Every Jet column equals the sweep's (1e-9, and 1e-12 relative for a
    swing arm near infinity); a steering column is a Jet wherever the sweep
    has a value (and NaN where it has none: a trailing arm without toe link)."""
    for name in steering:
        finite = np.isfinite(table[name])
        assert finite.all() or not finite.any(), name
        assert name in sens.columns or not finite.any(), name
    for k, name in enumerate(sens.columns):
        np.testing.assert_allclose(sens.values[:, k], table[name], rtol=1e-12, atol=1e-9,
                                   err_msg=name)


@pytest.mark.parametrize("path", CORNERS, ids=[p.stem for p in CORNERS])
def test_jet_columns_equal_the_sweep_on_every_corner(path):
    corner = load_corner(path)
    _assert_columns_equal(bump_sensitivity(corner, TRAVEL), sweep.bump_sweep(corner, TRAVEL))
    if corner.steered:
        _assert_columns_equal(steer_sensitivity(corner, RACK, travel_mm=10.0),
                              sweep.steer_sweep(corner, RACK, travel_mm=10.0), SIDED)


def _central_differences(corner, run, columns) -> np.ndarray:
    """(N, C, P) central differences of ``run(corner) -> table`` by every parameter."""
    params = Parameters.of(corner)

    def table(j: int, step: float) -> np.ndarray:
        values = params.values.copy()
        values[j] += step
        t = run(params.corner(corner, values))
        return np.stack([t[c] for c in columns], axis=1)

    return np.stack([(table(j, FD_STEP_MM) - table(j, -FD_STEP_MM)) / (2 * FD_STEP_MM)
                     for j in range(len(params))], axis=2)


def _assert_derivatives(sens, fd, columns) -> None:
    exact = np.stack([sens.column(c) for c in columns], axis=1)
    scale = np.abs(exact).max(axis=(0, 2))
    assert np.all(scale > 0.0)
    worst = np.abs(exact - fd).max(axis=(0, 2)) / scale
    assert np.all(worst < FD_RELATIVE), dict(zip(columns, worst, strict=True))


CASES = {"virtual_kingpin_front": lambda: load_corner(HP / "multilink_virtual_kingpin_front.toml"),
         "5link_rear": lambda: load_corner(HP / "multilink_5link_rear.toml"),
         "toe_link_on_body": lambda: toe_link_trailing_arm(False),
         "toe_link_on_rack": lambda: toe_link_trailing_arm(True)}


@pytest.mark.parametrize("case", CASES)
def test_bump_steering_derivatives_equal_central_differences(case):
    corner = CASES[case]()
    fd = _central_differences(corner, lambda c: sweep.bump_sweep(c, TRAVEL), STEERING)
    _assert_derivatives(bump_sensitivity(corner, TRAVEL), fd, STEERING)


def test_steer_and_roll_steering_derivatives_on_the_virtual_kingpin():
    """The rack moves the two-system (steer sweep, both sides) and a roll
    moves the travel with the geometry (roll sweep, its travel a Jet)."""
    corner = load_corner(HP / "multilink_virtual_kingpin_front.toml")
    fd = _central_differences(corner, lambda c: sweep.steer_sweep(c, RACK), SIDED)
    _assert_derivatives(steer_sensitivity(corner, RACK), fd, SIDED)
    rolls = np.array([-2.0, 1.5])
    fd = _central_differences(corner, lambda c: sweep.roll_sweep(c, rolls), SIDED)
    _assert_derivatives(roll_sensitivity(corner, rolls), fd, SIDED)


def pencil_trailing_arm():
    """A toe-link trailing arm whose toe hinge meets the arm's pivot axis (at
    ``X``): without the toe link the upright turns about lines through X in
    the plane of the two axes (a pencil, every member zero pitch)."""
    corner = toe_link_trailing_arm(False)
    p = corner.points
    x = p["arm_pivot_inner"] + 1.6 * (p["arm_pivot_outer"] - p["arm_pivot_inner"])
    upper = p["toe_hinge_lower"] + 0.6 * (x - p["toe_hinge_lower"])
    return corner.with_points(toe_hinge_upper=upper), x


def test_a_pencil_gives_its_line_nearest_z_and_its_derivatives():
    """The pencil's member nearest z: the line through X whose direction is z
    projected on the plane of the pivot and hinge axes (1e-9); its Jets along
    moves that keep the pencil (the wheel center and radius, the hinge's upper
    point along the hinge) equal central differences (1e-7 relative)."""
    corner, x = pencil_trailing_arm()
    motion = Axle(corner).left.solve_path(TRAVEL)
    point, direction = motion.steering_axis_mm
    p = motion.points_mm
    pivot = p["arm_pivot_outer"] - p["arm_pivot_inner"]
    normal = np.cross(pivot, p["toe_hinge_upper"] - p["toe_hinge_lower"])
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    z = np.array([0.0, 0.0, 1.0])
    want = z - normal[:, 2:] * normal
    np.testing.assert_allclose(direction, want / np.linalg.norm(want, axis=1, keepdims=True),
                               atol=1e-9)
    off = (x - point) - np.sum((x - point) * direction, axis=1, keepdims=True) * direction
    np.testing.assert_allclose(off, 0.0, atol=1e-9)            # the line passes through X
    names = Parameters.of(corner).names
    along = corner.points["toe_hinge_upper"] - corner.points["toe_hinge_lower"]
    seeds = np.zeros((len(names), 5))
    for k, axis in enumerate("xyz"):
        seeds[names.index(f"wheel.center.{axis}"), k] = 1.0
        seeds[names.index(f"points.toe_hinge_upper.{axis}"), 4] = along[k] / np.linalg.norm(along)
    seeds[names.index("wheel.radius"), 3] = 1.0
    sens = bump_sensitivity(corner, TRAVEL, seeds=seeds)
    params = Parameters.of(corner)

    def table(k: int, step: float) -> np.ndarray:
        t = sweep.bump_sweep(params.corner(corner, params.values + step * seeds[:, k]), TRAVEL)
        return np.stack([t[c] for c in STEERING], axis=1)

    fd = np.stack([(table(k, FD_STEP_MM) - table(k, -FD_STEP_MM)) / (2 * FD_STEP_MM)
                   for k in range(seeds.shape[1])], axis=2)
    _assert_derivatives(sens, fd, STEERING)


KINGPIN = [p for p in CORNERS if load_corner(p).kind.kingpin is not None
           and load_corner(p).steered]


@pytest.mark.parametrize("path", KINGPIN, ids=[p.stem for p in KINGPIN])
def test_twist_jets_give_the_kingpin_line_derivatives(path):
    """Ball joints / strut top: the twist axis's Jets equal the kingpin
    points' Jets, values and derivatives (1e-9 of the largest)."""
    corner = load_corner(path)
    axle = Axle(corner)
    motion = axle.left.solve_path(np.repeat([-15.0, 0.0, 15.0], 2), np.tile([-8.0, 8.0], 3))
    jc = jet_corner(axle.left_corner)
    by_kingpin = sweep.wheel_columns(jet_motion(axle.left, motion, jc), jc)
    jm = jet_motion(axle.left, motion, jc, physical_kingpin=False)
    point, direction = jm.steering_axis_mm
    p = jm.points_mm
    by_twists = metrics.steering_axis_metrics(point, point + 1000.0 * direction, p["contact"],
                                              p["wheel_center"], jm.y_sign)
    for name in STEERING:
        want, got = by_kingpin[name], by_twists[name]
        np.testing.assert_allclose(got.v, want.v, rtol=0, atol=1e-9, err_msg=name)
        np.testing.assert_allclose(got.d, want.d, rtol=0, atol=1e-9 * np.abs(want.d).max(),
                                   err_msg=name)


# -- inverse design with steering-axis targets on the virtual kingpin ------------
MOVES = {"upper_front_link_outer": [0.0, -6.0, 0.0], "upper_rear_link_outer": [5.0, 0.0, 0.0]}


def test_inverse_design_recovers_kpi_and_caster_on_the_virtual_kingpin(tmp_path):
    """KPI and caster curves of the file's corner as targets, two upper link
    ends moved: the optimizer moves them back (1e-6 mm)."""
    original = load_corner(HP / "multilink_virtual_kingpin_front.toml")
    write_corner(original, tmp_path / "original.toml")
    moved = original.with_points(**{p: original.points[p] + d for p, d in MOVES.items()})
    write_corner(moved, tmp_path / "moved.toml")
    text = textwrap.dedent('''
        corner = "moved.toml"
        mode = "optimize"
        [sweep]
        bump_mm = [-30, 30]
        steps = 5
        [[target]]
        column = "kpi_deg"
        reference = "original.toml"
        tolerance = 0.001
        [[target]]
        column = "caster_deg"
        reference = "original.toml"
        tolerance = 0.001
        [[variable]]
        points = "upper_front_link_outer"
        axis = "y"
        bounds_mm = [-15, 15]
        [[variable]]
        points = "upper_rear_link_outer"
        axis = "x"
        bounds_mm = [-15, 15]
        ''')
    (tmp_path / "study.toml").write_text(text)
    study = load_study(tmp_path / "study.toml")
    result = run_study(study, Store(tmp_path / "s.sqlite", "k", resume=False))
    np.testing.assert_allclose(result.best.x, [6.0, -5.0], atol=1e-6)
    for values, target in zip(result.best.values, study.targets, strict=True):
        np.testing.assert_allclose(values, target.values, atol=1e-8)


def test_adjuster_meets_a_kpi_target_on_the_virtual_kingpin():
    """An upper link made 0.8 mm longer changes KPI; its length adjuster with
    the file's KPI as the target takes it back (1e-7 mm)."""
    from suspkit.study.adjust import Adjuster, Target, adjusted_corner, solve_adjusters

    corner = load_corner(HP / "multilink_virtual_kingpin_front.toml")
    adjuster = Adjuster("upper_front_link_length", "length", "upper_front_link")
    target = float(sweep.bump_sweep(corner, [0.0])["kpi_deg"][0])
    perturbed, _ = adjusted_corner(corner, [adjuster], [0.8])
    assert abs(float(sweep.bump_sweep(perturbed, [0.0])["kpi_deg"][0]) - target) > 1e-3
    result = solve_adjusters(perturbed, [adjuster], [Target("kpi_deg", target)])
    assert not result.unreachable
    assert abs(result.values_mm[0] + 0.8) < 1e-7, result.values_mm
    assert abs(result.achieved[0] - target) < 1e-9
