"""Curve targets over a roll or a steer range (``roll_deg`` / ``rack_mm`` in
a target, the sweeps in ``[sweep]``): values equal to the roll and steer
sweeps of the candidate, Jacobian rows exact (implicit function theorem)
against central differences of full re-solves, a known answer recovered by
the optimizer, and bad ranges as one-line errors."""

import textwrap
from pathlib import Path

import numpy as np
import pytest
from cli_run import run_cli
from study_files import VARIABLES, vehicle_study

from suspkit.hardpoints import corner_to_dict
from suspkit.study.evaluate import candidate, evaluate
from suspkit.study.runner import run_study
from suspkit.study.spec import load_study
from suspkit.study.store import Store
from suspkit.sweep import roll_sweep, steer_sweep
from suspkit.toml_writer import format_hardpoint_toml

HEAD = '''
vehicle = "ecoprt.toml"
axle = "front"
mode = "optimize"
[sweep]
bump_mm = [-20, 20]
roll_deg = [-3, 3]
rack_mm = [-20, 20]
steps = 5
[optimize]
starts = 1
'''
TARGETS = '''
[[target]]
column = "camber_ground_deg_left"
roll_deg = [-3, 3]
reference = "ecoprt_front.toml"
tolerance = 0.01
[[target]]
column = "road_wheel_deg_right"
roll_deg = [0, 3]
value = 0.0
tolerance = 0.01
[[target]]
column = "ackermann_pct"
rack_mm = [5, 20]
reference = "ecoprt_front.toml"
tolerance = 0.5
[[target]]
column = "toe_deg_left"
rack_mm = [-20, 20]
reference = "ecoprt_front.toml"
tolerance = 0.01
[[target]]
column = "camber_deg"
reference = "ecoprt_front.toml"
tolerance = 0.01
'''


def study_file(folder: Path, body: str = VARIABLES + TARGETS, head: str = HEAD) -> Path:
    return vehicle_study(folder, textwrap.dedent(head) + textwrap.dedent(body))


def test_values_are_the_roll_and_steer_sweeps_and_rows_are_exact(tmp_path):
    study = load_study(study_file(tmp_path))
    assert [t.sweep for t in study.targets] == ["roll", "roll", "steer", "steer", "bump"]
    at_design = evaluate(study, 0, np.zeros(3))
    np.testing.assert_allclose(at_design.values[0], roll_sweep(
        study.corner, study.roll_deg)["camber_ground_deg_left"], atol=1e-12)
    np.testing.assert_allclose(at_design.residual[:5], 0.0, atol=1e-9)   # own reference
    x = np.array([6.0, -3.0, 1.0])
    moved = evaluate(study, 1, x, jacobian=True)
    corner = candidate(study, x)
    rolls, racks = study.roll_deg, study.rack_mm
    np.testing.assert_allclose(moved.values[1], roll_sweep(corner, rolls)[
        "road_wheel_deg_right"][rolls >= 0], atol=1e-10)
    steer = steer_sweep(corner, racks, 0.0, study.wheelbase_mm)
    np.testing.assert_allclose(moved.values[2], steer["ackermann_pct"][racks >= 5], atol=1e-9)
    np.testing.assert_allclose(moved.values[3], steer["toe_deg_left"], atol=1e-12)
    h = 1e-3
    fd = np.column_stack([(evaluate(study, 2, x + h * e).residual
                           - evaluate(study, 3, x - h * e).residual) / (2 * h)
                          for e in np.eye(3)])
    start = 0
    for t in study.targets:                       # relative to each target's largest entry
        rows = slice(start, start + t.states.size)
        start += t.states.size
        scale = np.abs(fd[rows]).max()
        assert scale > 0, t.column
        assert np.abs(moved.jacobian[rows] - fd[rows]).max() < 1e-6 * scale, t.column


def test_optimize_recovers_a_moved_point_from_roll_and_steer_curves(tmp_path):
    body = '''
    [[variable]]
    points = "tie_rod_inner"
    axis = "z"
    bounds_mm = [-10, 10]
    [[variable]]
    points = "uca_outer"
    axis = "z"
    bounds_mm = [-15, 15]
    [[target]]
    column = "toe_deg_left"
    rack_mm = [-20, 20]
    reference = "ecoprt_front.toml"
    tolerance = 0.001
    [[target]]
    column = "camber_ground_deg_left"
    roll_deg = [-3, 3]
    reference = "ecoprt_front.toml"
    tolerance = 0.001
    '''
    path = study_file(tmp_path, body)
    original = load_study(path).corner
    shifted = original.with_points(
        tie_rod_inner=original.points["tie_rod_inner"] + [0.0, 0.0, 4.0],
        uca_outer=original.points["uca_outer"] + [0.0, 0.0, -6.0])
    (tmp_path / "moved.toml").write_text(format_hardpoint_toml(corner_to_dict(shifted)))
    path.write_text(path.read_text().replace('vehicle = "ecoprt.toml"\naxle = "front"\n',
                                             'corner = "moved.toml"\n'))
    study = load_study(path)
    result = run_study(study, Store(tmp_path / "s.sqlite", "k", resume=False))
    np.testing.assert_allclose(result.best.x, [-4.0, 6.0], atol=1e-4)
    assert max(np.abs(v - t.values).max() for v, t in zip(
        result.best.values, study.targets, strict=True)) < 1e-6


@pytest.mark.parametrize("target, head_edit, message", [
    ('column = "camber_ground_deg_left"\nroll_deg = [-5, 2]\nvalue = 0\n', None,
     "target[0].roll_deg: range -5..2 deg is outside the sweep -3..3 deg"),
    ('column = "toe_deg_left"\nrack_mm = [-10, 10]\nvalue = 0\n', ("rack_mm = [-20, 20]\n", ""),
     "target[0].rack_mm: a steer target needs the steer sweep"),
    ('column = "toe_deg_left"\nrack_mm = [-10, 10]\nroll_deg = [-1, 1]\nvalue = 0\n', None,
     "give one range: travel_mm, roll_deg or rack_mm"),
    ('column = "camber_ground_deg"\nroll_deg = [-1, 1]\nvalue = 0\n', None,
     "target[0].column: unknown roll metric 'camber_ground_deg'"),
    ('column = "toe_deg_left"\nrack_mm = [10, -10]\nvalue = 0\n', None,
     "target[0].rack_mm: bounds reversed"),
    ('column = "camber_deg"\nvalue = 0\n', ("roll_deg = [-3, 3]", "roll_deg = [3, -3]"),
     "sweep.roll_deg: bounds reversed"),
    ('column = "camber_deg"\nvalue = 0\n', ('axle = "front"', 'axle = "rear"'),
     "sweep.rack_mm: the corner is not steered"),
    ('column = "ackermann_pct"\nrack_mm = [-20, 20]\nvalue = 50\n', None,
     "target[0].rack_mm: ackermann_pct has no value at rack 0 mm of the file's corner"),
])
def test_bad_roll_and_steer_ranges_are_one_line_errors(capsys, tmp_path, target, head_edit,
                                                       message):
    head = HEAD if head_edit is None else HEAD.replace(*head_edit)
    path = study_file(tmp_path, VARIABLES + "[[target]]\n" + target, head)
    result = run_cli(capsys, "study", str(path), "--out", str(tmp_path / "o"), "--workers", "0")
    assert result.code == 2 and message in result.stderr, result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
