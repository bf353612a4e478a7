"""Setup adjusters solved exactly: known answers, rigid-body invariants of the
re-assembled corner, the exact Jacobian against finite differences, the
small-angle (linear) solve's error on a large adjustment, the CLI."""

from pathlib import Path

import numpy as np
import pytest
from cli_run import run_cli

from suspkit import sweep
from suspkit.hardpoints import load_corner
from suspkit.study.adjust import (
    Adjuster,
    Target,
    adjusted_corner,
    default_adjuster,
    perch_change_mm,
    solve_adjusters,
)
from suspkit.study.implicit import Parameters

HP = Path(__file__).resolve().parent.parent / "hardpoints"
TYPES = ("ecoprt_front.toml", "macpherson_hatchback.toml", "pushrod_fsae.toml",
         "pullrod_fsae.toml")


def distance(c, a, b):
    return float(np.linalg.norm(c.points[a] - c.points[b]))


@pytest.mark.parametrize("name", TYPES)
def test_perturbed_shim_is_solved_back(name):
    corner = load_corner(HP / name)
    shim = default_adjuster(corner, "camber_deg")
    moved, _ = adjusted_corner(corner, [shim], [1.7])
    assert abs(moved.static_camber_deg - corner.static_camber_deg) > 0.05
    result = solve_adjusters(corner, [shim], [Target("camber_deg", moved.static_camber_deg)])
    assert not result.unreachable
    assert abs(result.values_mm[0] - 1.7) < 1e-6


def test_tie_rod_and_push_rod_lengths_solved_back():
    corner = load_corner(HP / "pushrod_fsae.toml")
    adjusters = [Adjuster("toe", "length", "tie_rod"), Adjuster("rod", "length", "rod")]
    moved, _ = adjusted_corner(corner, adjusters, [-2.3, 4.1])
    spring = sweep.bump_sweep(moved, [0.0])["spring_length_mm"][0]
    targets = [Target("toe_deg", moved.static_toe_deg), Target("spring_length_mm", spring)]
    result = solve_adjusters(corner, adjusters, targets)
    np.testing.assert_allclose(result.values_mm, [-2.3, 4.1], atol=1e-6)


def test_adjusted_corner_keeps_every_body_rigid():
    corner = load_corner(HP / "ecoprt_front.toml")
    adjusters = [Adjuster("shim", "shim", "uca_outer"), Adjuster("toe", "length", "tie_rod"),
                 Adjuster("pivots", "shim", "lca", direction=(0.0, 1.0, 0.0))]
    moved, _ = adjusted_corner(corner, adjusters, [3.0, -4.0, 2.5])
    upright = ("lca_outer", "uca_outer", "tie_rod_outer")
    for i, a in enumerate(upright):            # the upright is one rigid body
        for b in upright[i + 1:]:
            assert distance(moved, a, b) == pytest.approx(distance(corner, a, b), abs=1e-9)
        wc0 = np.linalg.norm(corner.points[a] - corner.wheel_center_mm)
        assert np.linalg.norm(moved.points[a] - moved.wheel_center_mm) == pytest.approx(wc0)
    # the tie rod is 4 mm shorter; the upper arm reaches 3 mm further outboard
    assert distance(moved, "tie_rod_inner", "tie_rod_outer") == pytest.approx(
        distance(corner, "tie_rod_inner", "tie_rod_outer") - 4.0, abs=1e-9)
    arm = corner.points["uca_outer"] + [0.0, 3.0, 0.0]
    for pivot in ("uca_front", "uca_rear"):
        assert distance(moved, pivot, "uca_outer") == pytest.approx(
            float(np.linalg.norm(arm - corner.points[pivot])), abs=1e-9)
    # the lower pivots moved 2.5 mm outboard; the wheel center kept its height
    np.testing.assert_allclose(moved.points["lca_front"], corner.points["lca_front"]
                               + [0.0, 2.5, 0.0], atol=1e-12)
    assert moved.wheel_center_mm[2] == pytest.approx(corner.wheel_center_mm[2], abs=1e-9)
    assert sweep.bump_sweep(moved, [0.0])["closure_residual_mm"][0] < 1e-9


def test_exact_jacobian_of_the_reassembly_equals_finite_differences():
    corner = load_corner(HP / "macpherson_hatchback.toml")
    adjusters = [default_adjuster(corner, "camber_deg"), default_adjuster(corner, "toe_deg"),
                 Adjuster("ride", "ride_height", "spring")]
    values = np.array([2.0, -1.0, 5.0])
    _, exact = adjusted_corner(corner, adjusters, values)
    h = 1e-4
    for k in range(3):
        step = np.eye(3)[k] * h
        plus = Parameters.of(adjusted_corner(corner, adjusters, values + step)[0]).values
        minus = Parameters.of(adjusted_corner(corner, adjusters, values - step)[0]).values
        np.testing.assert_allclose(exact[:, k], (plus - minus) / (2 * h), atol=1e-6)


def test_ride_height_is_the_state_at_the_opposite_travel():
    corner = load_corner(HP / "ecoprt_front.toml")
    raised, _ = adjusted_corner(corner, [Adjuster("ride", "ride_height", "spring")], [12.0])
    camber = sweep.bump_sweep(corner, [-12.0])["camber_deg"][0]
    assert raised.static_camber_deg == pytest.approx(camber, abs=1e-9)
    np.testing.assert_allclose(raised.points["lca_front"],
                               corner.points["lca_front"] + [0.0, 0.0, 12.0], atol=1e-12)
    assert raised.wheel_center_mm[2] == pytest.approx(corner.wheel_center_mm[2], abs=1e-9)
    lengths = sweep.bump_sweep(corner, [-12.0, 0.0])["spring_length_mm"]
    assert perch_change_mm(corner, raised) == pytest.approx(lengths[0] - lengths[1], abs=1e-9)


def test_large_adjustment_small_angle_is_wrong_and_exact_is_right():
    corner = load_corner(HP / "ecoprt_front.toml")
    goal = corner.static_camber_deg - 5.0
    result = solve_adjusters(corner, [default_adjuster(corner, "camber_deg")],
                             [Target("camber_deg", goal)])
    assert abs(result.achieved[0] - goal) < 1e-9
    assert abs(sweep.bump_sweep(result.corner, [0.0])["camber_deg"][0] - goal) < 1e-9
    assert abs(result.linear_achieved[0] - goal) > 0.05      # the one-step linear solve
    # the classic shim rule, shim = ball-joint spacing x change in camber (rad)
    spacing = distance(corner, "lca_outer", "uca_outer")
    rule, _ = adjusted_corner(corner, [default_adjuster(corner, "camber_deg")],
                              [spacing * np.radians(-5.0)])
    assert abs(rule.static_camber_deg - goal) > 0.05


def test_unreachable_target_is_named():
    corner = load_corner(HP / "ecoprt_front.toml")
    shim = Adjuster("shim", "shim", "uca_outer", range_mm=(-5.0, 5.0))
    result = solve_adjusters(corner, [shim], [Target("camber_deg", -9.0)])
    assert len(result.unreachable) == 1
    assert "camber_deg = -9 at travel +0 mm unreachable" in result.unreachable[0]
    assert "shim at its lower limit -5 mm" in result.unreachable[0]


def test_adjust_cli_writes_the_adjusted_file(capsys, tmp_path):
    out = tmp_path / "adjusted.toml"
    result = run_cli(capsys, "adjust", HP / "ecoprt_front.toml", "--target", "camber_deg=-2.0",
                     "--target", "toe_deg=0.1", "--out", out)
    assert result.code == 0, result.output
    assert "upper_ball_joint_shim" in result.stdout and "tie_rod_length" in result.stdout
    table = sweep.bump_sweep(load_corner(out), [0.0])
    assert table["camber_deg"][0] == pytest.approx(-2.0, abs=1e-6)
    assert table["toe_deg"][0] == pytest.approx(0.1, abs=1e-6)


def test_adjusters_declared_in_the_file(capsys, tmp_path):
    text = (HP / "ecoprt_front.toml").read_text() + (
        '\n[adjusters.lower_shims]\nkind = "shim"\nat = "lca"\npitch_mm = 1.0\n')
    path = tmp_path / "with_adjusters.toml"
    path.write_text(text)
    result = run_cli(capsys, "adjust", path, "--target", "camber_deg=-1.0",
                     "--out", tmp_path / "out.toml")
    assert result.code == 0, result.output
    assert "lower_shims" in result.stdout and "turns of 1 mm pitch" in result.stdout
    assert "[adjusters.lower_shims]" in (tmp_path / "out.toml").read_text()


@pytest.mark.parametrize("options, message", [
    (("--target", "camber_deg"), "--target: expected COLUMN=VALUE"),
    (("--target", "bogus_deg=1"), "--target: unknown sweep column 'bogus_deg'"),
    (("--target", "camber_deg=-1", "--adjuster", "x=glue:uca_outer"), "unknown adjuster kind"),
    (("--target", "camber_deg=-40"), "unreachable"),
    (("--target", "caster_deg=5"), "no default adjuster for caster_deg"),
])
def test_adjust_cli_errors_are_one_line(options, message, capsys):
    result = run_cli(capsys, "adjust", HP / "ecoprt_front.toml", *options)
    assert result.code == 2, result.output
    assert message in result.stderr and len(result.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize("table, message", [
    ('kind = "glue"\nat = "uca_outer"', "adjusters.bad.kind: unknown adjuster kind 'glue'"),
    ('kind = "shim"\nat = "tie_rod"', "adjusters.bad.at: unknown place 'tie_rod' for a shim"),
    ('kind = "shim"\nat = "lca"\nspeed = 3', "adjusters.bad.speed: unknown key"),
])
def test_a_bad_adjuster_in_the_file_fails_validation(table, message, capsys, tmp_path):
    path = tmp_path / "bad_adjuster.toml"
    path.write_text((HP / "ecoprt_front.toml").read_text() + f"\n[adjusters.bad]\n{table}\n")
    for command in ("validate", "sweep"):
        result = run_cli(capsys, command, path, *(("--out", tmp_path / "o") if command ==
                                                  "sweep" else ()))
        assert result.code == 2, result.output
        assert f"{path}: {message}" in result.stderr
        assert len(result.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize("corner, table, message", [
    ("multilink_virtual_kingpin_front.toml", 'kind = "shim"\nat = "lca_outer"',
     "adjusters.bad.kind: a multilink corner has no place for a shim adjuster"),
    ("macpherson_hatchback.toml", 'kind = "shim"\nat = "uca_outer"',
     "adjusters.bad.at: unknown place 'uca_outer' for a shim adjuster (one of lca_outer, lca)"),
    ("ecoprt_front.toml", 'kind = "mount"\nat = "strut_top"',
     "adjusters.bad.kind: a double_wishbone corner has no place for a mount adjuster"),
    ("ecoprt_front.toml", 'kind = "length"\nat = "spring"',
     "adjusters.bad.at: unknown place 'spring' for a length adjuster (one of tie_rod)"),
])
def test_adjuster_places_are_the_templates(corner, table, message, capsys, tmp_path):
    """Where a shim, mount or length adjuster acts is read from the corner's
    template (suspension_types.SuspensionType.adjuster_places): a place the
    type does not have fails at load, one line (a multilink's shim, a
    McPherson's upper ball joint, a wishbone's strut mount, a spring's length)."""
    path = tmp_path / "bad_place.toml"
    path.write_text((HP / corner).read_text() + f"\n[adjusters.bad]\n{table}\n")
    result = run_cli(capsys, "validate", path)
    assert result.code == 2, result.output
    assert f"{path}: {message}" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


def test_template_places_of_each_type():
    """Shims at the ball joints between an arm and the upright and at those
    arms, mounts at chassis ball mounts, lengths at the two-force links."""
    from suspkit.adjusters import places

    expect = {"ecoprt_front.toml": {"shim": ("lca_outer", "uca_outer", "lca", "uca"),
                                    "mount": (), "length": ("tie_rod",)},
              "macpherson_hatchback.toml": {"shim": ("lca_outer", "lca"),
                                            "mount": ("strut_top",), "length": ("tie_rod",)},
              "pushrod_fsae.toml": {"shim": ("lca_outer", "uca_outer", "lca", "uca"),
                                    "mount": (), "length": ("tie_rod", "rod", "arb_link")},
              "trailing_arm_e30.toml": {"shim": (), "mount": (), "length": ()}}
    for name, kinds in expect.items():
        corner = load_corner(HP / name)
        for kind, want in kinds.items():
            assert places(corner, kind) == want, (name, kind)
        assert places(corner, "ride_height") == ("spring",)
