"""Study variables that move a pivot axis as a line: a rotation of both
pivots of an arm about a point, and a translation with opposite signs
(symmetric front/rear pivots). Positions checked against scipy's rotation,
the exact Jacobian against central differences of full re-solves."""

import shutil
import textwrap
from pathlib import Path

import numpy as np
from cli_run import run_cli
from scipy.spatial.transform import Rotation

from suspkit.study.evaluate import candidate, evaluate
from suspkit.study.spec import load_study

HP = Path(__file__).resolve().parent.parent / "hardpoints"

VARIABLES = '''
[[variable]]
points = ["lca_front", "lca_rear"]
rotate = "z"
about = "lca_front"
bounds_deg = [-4, 4]
[[variable]]
points = ["uca_front", "uca_rear"]
axis = "z"
signs = [1, -1]
bounds_mm = [-10, 10]
[[variable]]
points = ["lca_front", "lca_rear"]
rotate = [1, 0, 0]
bounds_deg = [-3, 3]
'''


def study_file(folder: Path, variables: str = VARIABLES) -> Path:
    shutil.copy(HP / "ecoprt_front.toml", folder / "front.toml")
    text = textwrap.dedent('''
        corner = "front.toml"
        mode = "optimize"
        [sweep]
        bump_mm = [-30, 30]
        steps = 5
        [[target]]
        column = "camber_deg"
        value = -1.0
        [[target]]
        column = "roll_center_height_mm"
        value = 40.0
        [[target]]
        column = "toe_deg"
        value = 0.0
        ''') + variables
    path = folder / "study.toml"
    path.write_text(text)
    return path


def test_rotated_and_symmetric_pivots_are_where_they_should_be(tmp_path):
    study = load_study(study_file(tmp_path))
    base = study.corner.points
    x = np.array([2.5, 4.0, -1.5])
    moved = candidate(study, x).points
    first = Rotation.from_rotvec(np.radians(2.5) * np.array([0, 0, 1.0]))
    center = base["lca_front"]
    mid = (base["lca_front"] + base["lca_rear"]) / 2        # the second rotation's default
    second = Rotation.from_rotvec(np.radians(-1.5) * np.array([1.0, 0, 0]))
    for point in ("lca_front", "lca_rear"):
        after_first = center + first.apply(base[point] - center)
        np.testing.assert_allclose(moved[point], mid + second.apply(after_first - mid),
                                   atol=1e-12)
    np.testing.assert_allclose(moved["uca_front"] - base["uca_front"], [0, 0, 4.0], atol=1e-12)
    np.testing.assert_allclose(moved["uca_rear"] - base["uca_rear"], [0, 0, -4.0], atol=1e-12)
    # a pivot axis moved as a line: the arm's pivot spacing is kept
    np.testing.assert_allclose(np.linalg.norm(moved["lca_front"] - moved["lca_rear"]),
                               np.linalg.norm(base["lca_front"] - base["lca_rear"]), rtol=1e-12)


def test_exact_jacobian_of_composed_moves_matches_re_solves(tmp_path):
    study = load_study(study_file(tmp_path))
    x = np.array([1.5, 3.0, -1.0])
    exact = evaluate(study, 0, x, jacobian=True).jacobian
    fd = np.zeros_like(exact)
    for k, h in enumerate((1e-4, 1e-4, 1e-4)):
        step = np.zeros(3)
        step[k] = h
        fd[:, k] = (evaluate(study, 1, x + step).residual
                    - evaluate(study, 2, x - step).residual) / (2 * h)
    np.testing.assert_allclose(exact, fd, rtol=1e-5, atol=1e-6 * np.abs(exact).max())


def test_bad_variables_are_one_line_errors(capsys, tmp_path):
    for variables, message in (
            ('[[variable]]\npoints = "lca_front"\naxis = "z"\nrotate = "z"\n',
             "variable[0].axis: give one of axis"),
            ('[[variable]]\npoints = ["lca_front", "lca_rear"]\naxis = "z"\nsigns = [1, 2]\n',
             "variable[0].signs: must be a list of 2 values 1 or -1"),
            ('[[variable]]\npoints = "lca_front"\nrotate = "z"\nbounds_mm = [-1, 1]\n',
             "variable[0].bounds_mm: does not apply to a rotation"),
            ('[[variable]]\npoints = "lca_front"\nrotate = "z"\nabout = "hub"\n',
             "variable[0].about: no point 'hub'")):
        path = study_file(tmp_path, variables)
        result = run_cli(capsys, "study", str(path), "--out", str(tmp_path / "o"),
                         "--workers", "0")
        assert result.code == 2 and message in result.stderr, result.stderr
        assert len(result.stderr.strip().splitlines()) == 1
