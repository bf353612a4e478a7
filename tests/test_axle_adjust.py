"""Setup adjusters of a dependent axle (suspkit/axle_adjust.py): a chassis
pickup moved along a direction, targets on the axle bump sweep's columns met
on the full main-path solve; a perturbed pickup is recovered from the target
values it gives."""

import numpy as np
import pytest
from shipped import AXLES

from suspkit.axle_adjust import (
    AxleAdjuster,
    AxleTarget,
    adjusted_axle,
    check_axle_adjuster,
    solve_axle_adjusters,
    target_values,
)
from suspkit.axle_file import load_axle
from suspkit.errors import SuspkitInputError
from suspkit.linkage.dependent import DependentAxle

PANHARD = AXLES / "heavy_truck_rear_panhard.toml"


def _recover(axle, adjusters, columns, values):
    """Perturb by ``values``, take the targets' values there, solve from zero."""
    checked = [check_axle_adjuster(axle, a) for a in adjusters]
    perturbed = adjusted_axle(axle, checked, values)
    probe = [AxleTarget(c, 0.0, t) for c, t in columns]
    wanted = target_values(perturbed, probe)
    # the perturbation moves every target well beyond the tolerance
    assert np.all(np.abs(wanted - target_values(axle, probe)) > 1e-3)
    targets = [AxleTarget(t.column, float(v), t.travel_mm)
               for t, v in zip(probe, wanted, strict=True)]
    return solve_axle_adjusters(axle, adjusters, targets), wanted


def test_the_panhard_rods_body_end_height_sets_the_roll_center_height():
    axle = load_axle(PANHARD)
    result, wanted = _recover(axle, [AxleAdjuster("panhard_height", "panhard_rod_body")],
                              [("roll_center_height_mm", 0.0)], [12.3])
    assert result.values_mm[0] == pytest.approx(12.3, abs=1e-6)
    assert result.achieved[0] == pytest.approx(wanted[0], abs=1e-9)
    # the adjusted axle: only the rod's chassis end moved, straight up by the value
    moved = {k for k in axle.points_mm
             if not np.array_equal(axle.points_mm[k], result.axle.points_mm[k])}
    assert moved == {"panhard_rod_body"}
    np.testing.assert_allclose(result.axle.points_mm["panhard_rod_body"]
                               - axle.points_mm["panhard_rod_body"], [0.0, 0.0, 12.3],
                               atol=1e-6)
    # the textbook: the roll center is where the rod crosses the center plane, so
    # raising the rod's body end raises it by the share of the rod's length there
    body, end = axle.points_mm["panhard_rod_body"], axle.points_mm["panhard_rod_axle"]
    share = end[1] / (end[1] - body[1])
    design = target_values(axle, [AxleTarget("roll_center_height_mm", 0.0)])[0]
    assert wanted[0] - design == pytest.approx(12.3 * share, rel=2e-2)


def test_two_pickups_meet_two_targets_at_travel():
    axle = load_axle(PANHARD)
    result, wanted = _recover(
        axle, [AxleAdjuster("panhard_height", "panhard_rod_body"),
               AxleAdjuster("upper_height", "upper_link_body")],
        [("roll_center_height_mm", 30.0), ("axle_pitch_deg", 50.0)], [-7.5, 9.0])
    np.testing.assert_allclose(result.values_mm, [-7.5, 9.0], rtol=0, atol=1e-6)
    np.testing.assert_allclose(result.achieved, wanted, rtol=1e-12, atol=1e-12)


def test_a_side_point_moves_both_sides_mirrored():
    axle = load_axle(AXLES / "pickup_rear_4link.toml")
    adjuster = check_axle_adjuster(axle, AxleAdjuster("upper", "upper_link_body",
                                                      direction=(0.0, 1.0, 1.0)))
    moved = adjusted_axle(axle, [adjuster], [4.0]).points_mm
    step = 4.0 / np.sqrt(2.0)
    np.testing.assert_allclose(moved["upper_link_body_left"] - axle.points_mm[
        "upper_link_body_left"], [0.0, step, step], atol=1e-12)
    np.testing.assert_allclose(moved["upper_link_body_right"] - axle.points_mm[
        "upper_link_body_right"], [0.0, -step, step], atol=1e-12)
    result, _ = _recover(axle, [AxleAdjuster("upper", "upper_link_body")],
                         [("roll_center_height_mm", 0.0)], [-8.0])
    assert result.values_mm[0] == pytest.approx(-8.0, abs=1e-6)
    DependentAxle(result.axle)          # the adjusted axle passes the lock / free check


def test_bad_adjusters_and_targets_are_one_line_errors():
    axle = load_axle(PANHARD)
    with pytest.raises(SuspkitInputError, match="adjusters.a.at: 'panhard_rod_axle' is not a "
                                                "chassis point"):
        solve_axle_adjusters(axle, [AxleAdjuster("a", "panhard_rod_axle")],
                             [AxleTarget("roll_center_height_mm", 500.0)])
    with pytest.raises(SuspkitInputError, match="unknown column 'camber_deg'"):
        solve_axle_adjusters(axle, [AxleAdjuster("a", "panhard_rod_body")],
                             [AxleTarget("camber_deg", 1.0)])
    with pytest.raises(SuspkitInputError, match="as many adjusters as targets"):
        solve_axle_adjusters(axle, [AxleAdjuster("a", "panhard_rod_body")], [])
    with pytest.raises(SuspkitInputError, match="out of reach"):
        solve_axle_adjusters(axle, [AxleAdjuster("a", "panhard_rod_body", range_mm=(-5.0, 5.0))],
                             [AxleTarget("roll_center_height_mm", 700.0)])
    with pytest.raises(SuspkitInputError, match="direction: must be a nonzero vector"):
        check_axle_adjuster(axle, AxleAdjuster("a", "panhard_rod_body", direction=(0, 0, 0)))
    err = pytest.raises(SuspkitInputError, check_axle_adjuster, axle,
                        AxleAdjuster("a", "nowhere")).value
    assert len(str(err).splitlines()) == 1 and str(err).startswith(str(PANHARD))


def test_adjust_command_on_an_axle_file_writes_the_adjusted_file(tmp_path, capsys):
    from cli_run import run_cli

    out = tmp_path / "adjusted.toml"
    done = run_cli(capsys, "adjust", PANHARD, "--target", "roll_center_height_mm=560",
                   "--adjuster", "p=mount:panhard_rod_body", "--out", out)
    assert done.code == 0, done.output
    adjusted = load_axle(out)
    # the file holds the points to 1e-6 mm (suspkit/toml_writer.py)
    assert target_values(adjusted, [AxleTarget("roll_center_height_mm", 0.0)])[0] == \
        pytest.approx(560.0, abs=1e-6)
    original = load_axle(PANHARD)
    assert {k for k in original.points_mm if not np.allclose(
        original.points_mm[k], adjusted.points_mm[k], rtol=0, atol=1e-6)} == {"panhard_rod_body"}
    assert original.links == adjusted.links          # the bushings kept
    for bad, message in ((["--adjuster", "w=mount:panhard_rod_axle"], "is not a chassis point"),
                         (["--adjuster", "w=length:panhard_rod"], "NAME=mount:POINT"),
                         ([], "needs its adjusters named")):
        failed = run_cli(capsys, "adjust", PANHARD, "--target", "roll_center_height_mm=560",
                         *bad, "--out", tmp_path / "no.toml")
        assert failed.code == 2 and message in failed.stderr, failed.output
        assert len(failed.stderr.strip().splitlines()) == 1
        assert not (tmp_path / "no.toml").exists()
