"""Measured curves as study targets: a column and a (travel | roll | rack,
value) table from a CSV or TOML file or inline, interpolated onto the sweep's
states. The recovery test: the seed-002 front's camber and toe curves
computed by the independent reference solver (scipy, not the Pinocchio path)
and written as CSV; an optimizer started from a corner with two points moved
finds them back. The before/after figure has one panel per column."""

import io

import numpy as np
import pytest
from cli_run import run_cli
from PIL import Image

from suspkit.hardpoints import load_corner, write_corner
from suspkit.reference_solver import reference_metrics, solve_reference
from suspkit.study.runner import run_study
from suspkit.study.spec import load_study
from suspkit.study.store import Store

HP = __import__("pathlib").Path(__file__).resolve().parent.parent / "hardpoints"
MOVES = {"uca_front": np.array([0.0, 0.0, 6.0]), "tie_rod_inner": np.array([0.0, 0.0, -3.0])}


def measured(folder, columns=("camber_deg", "toe_deg")):
    """The original's curves at 0.5 mm steps by the reference solver, as CSV files."""
    original = load_corner(HP / "ecoprt_front.toml")
    travel = np.linspace(-40.0, 40.0, 161)
    metrics = reference_metrics(original, solve_reference(original, travel))
    for column in columns:
        rows = "".join(f"{float(t)!r},{float(v)!r}\n"
                       for t, v in zip(travel, metrics[column], strict=True))
        (folder / f"{column}.csv").write_text(f"travel_mm,{column}\n" + rows)
    moved = original.with_points(**{p: original.points[p] + d for p, d in MOVES.items()})
    write_corner(moved, folder / "moved.toml")
    return travel, metrics


STUDY = '''corner = "moved.toml"
mode = "optimize"
[sweep]
bump_mm = [-40, 40]
steps = 9
[[target]]
column = "camber_deg"
curve = "camber_deg.csv"
tolerance = 0.001
[[target]]
column = "toe_deg"
curve = "toe_deg.csv"
tolerance = 0.001
[[variable]]
points = "uca_front"
axis = "z"
bounds_mm = [-15, 15]
[[variable]]
points = "tie_rod_inner"
axis = "z"
bounds_mm = [-10, 10]
[optimize]
starts = 1
'''


def test_curve_targets_recover_a_perturbed_geometry_from_reference_solver_csv(tmp_path):
    travel, metrics = measured(tmp_path)
    path = tmp_path / "study.toml"
    path.write_text(STUDY)
    study = load_study(path)
    camber = study.targets[0]
    np.testing.assert_array_equal(study.travel_mm[camber.states], np.linspace(-40, 40, 9))
    np.testing.assert_allclose(camber.values, np.interp(np.linspace(-40, 40, 9), travel,
                                                        metrics["camber_deg"]), rtol=0, atol=0)
    result = run_study(study, Store(tmp_path / "s.sqlite", "k", resume=False))
    np.testing.assert_allclose(result.best.x, [-6.0, 3.0], atol=1e-4)
    for v, t in zip(result.best.values, study.targets, strict=True):
        assert np.max(np.abs(v - t.values)) < 1e-6      # the two solvers agree to ~1e-9 deg


def test_curve_from_toml_inline_and_interpolated_between_points(tmp_path):
    measured(tmp_path, columns=())
    text = STUDY.replace('curve = "camber_deg.csv"', 'curve = "camber.toml"').replace(
        'curve = "toe_deg.csv"', 'curve = { travel_mm = [-35, 0, 35], value = [0.1, 0.0, -0.1] }')
    (tmp_path / "camber.toml").write_text("travel_mm = [-30.0, 30.0]\nvalue = [-1.0, 2.0]\n")
    path = tmp_path / "study.toml"
    path.write_text(text)
    study = load_study(path)
    camber, toe = study.targets
    np.testing.assert_array_equal(study.travel_mm[camber.states], [-30, -20, -10, 0, 10, 20, 30])
    np.testing.assert_allclose(camber.values, -1.0 + 3.0 * (np.arange(7) / 6.0))
    np.testing.assert_array_equal(study.travel_mm[toe.states], [-30, -20, -10, 0, 10, 20, 30])
    np.testing.assert_allclose(toe.values, -study.travel_mm[toe.states] / 350.0)


@pytest.mark.parametrize("curve, files, message", [
    ('"c.csv"', {"c.csv": "x,camber\n1,2\n3,4\n"}, "c.csv: header: must be two columns"),
    ('"c.csv"', {"c.csv": "travel_mm,camber\n-10,1\n-10,2\n"}, "c.csv: travel_mm: must "
                                                               "increase strictly: -10 then -10"),
    ('"c.csv"', {"c.csv": "travel_mm,camber\n-10,1\n10,abc\n"}, "c.csv: row 3: not a number"),
    ('"c.csv"', {"c.csv": "travel_mm,camber\n-10,1\n10,nan\n"}, "c.csv: row 3: "),
    ('"missing.csv"', {}, "missing.csv: file not found"),
    ('"c.txt"', {"c.txt": ""}, "target[0].curve: a curve file is .csv or .toml"),
    ("{ travel_mm = [0, 10], value = [1] }", {}, "target[0].curve.value: must be a list of 2"),
    ("{ travel_mm = [0, 10, 20], value = [1, 2] }", {}, "holds 2 values for 3 travel_mm"),
    ("{ rack_mm = [0, 10], value = [1, 2] }", {}, "target[0].rack_mm: a steer target needs"),
    ("{ travel_mm = [60, 70], value = [1, 2] }", {}, "target[0].travel_mm: range 60..70 mm is "
                                                     "outside the sweep"),
    ("{ travel_mm = [1, 3], value = [1, 2] }", {}, "holds no sweep state (1..3 mm falls "
                                                   "between the states 0 and 20 mm)"),
    ("3", {}, "target[0].curve: must be a file name (.csv, .toml) or a table"),
])
def test_bad_curves_are_one_line_errors(curve, files, message, capsys, tmp_path):
    measured(tmp_path, columns=())
    for name, text in files.items():
        (tmp_path / name).write_text(text)
    path = tmp_path / "study.toml"
    path.write_text(STUDY.replace('curve = "camber_deg.csv"', f"curve = {curve}").replace(
        "bump_mm = [-40, 40]\nsteps = 9", "bump_mm = [-40, 40]\nsteps = 5"))
    result = run_cli(capsys, "study", path, "--out", tmp_path / "out")
    assert result.code == 2, result.output
    assert message in result.stderr and len(result.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "out").exists()


def test_a_range_beyond_the_curve_is_refused(capsys, tmp_path):
    measured(tmp_path, columns=())
    path = tmp_path / "study.toml"
    path.write_text(STUDY.replace('curve = "camber_deg.csv"',
                                  "curve = { travel_mm = [-20, 20], value = [1, 2] }\n"
                                  "travel_mm = [-40, 40]"))
    result = run_cli(capsys, "study", path, "--out", tmp_path / "out")
    assert result.code == 2
    assert "target[0].travel_mm: range -40..40 reaches beyond the curve's -20..20" in (
        result.stderr)


def test_before_after_has_one_panel_per_column_and_worst_states(capsys, tmp_path):
    measured(tmp_path)
    text = STUDY.replace("steps = 9", "steps = 41")
    for k in range(6):       # many targets on the same two columns
        column = ("camber_deg", "toe_deg")[k % 2]
        lo = -40 + 10 * k
        text += (f'[[target]]\ncolumn = "{column}"\ncurve = "{column}.csv"\n'
                 f"travel_mm = [{lo}, {lo + 10}]\ntolerance = 0.01\n")
    path = tmp_path / "study.toml"
    path.write_text(text)
    result = run_cli(capsys, "study", path, "--out", tmp_path / "out")
    assert result.code == 0, result.output
    width, height = Image.open(io.BytesIO((tmp_path / "out" / "before_after.png").read_bytes())
                               ).size
    assert width <= 700 and height <= 300            # two panels, not a strip of eight
    summary = (tmp_path / "out" / "summary.txt").read_text()
    assert summary.count(" at travel ") == 8
