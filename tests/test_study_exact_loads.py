"""Load study targets get their Jacobian rows exactly (the rigid statics
differentiated implicitly, the wheel loads through the Jet design chain, the
bar torque from the Jet kinematics): values equal to the Pinocchio statics
(suspkit.loads.analysis), derivatives equal to central differences of full
re-solves (corner, vehicle chain and statics re-run), on the seed-002 vehicle
with its own front corner and with a push-rod corner (rocker, bar)."""

from pathlib import Path

import numpy as np
import pytest
from cli_run import run_cli
from study_files import HP, VARIABLES, VEHICLE_HEAD, vehicle_study

from suspkit.hardpoints import load_corner
from suspkit.linkage.axle import Axle
from suspkit.loads.cases import BUILTIN
from suspkit.study.design_targets import with_corner
from suspkit.study.evaluate import evaluate
from suspkit.study.implicit import Parameters
from suspkit.study.load_targets import LoadOutput
from suspkit.study.spec import load_study
from suspkit.vehicle import load_vehicle


def differences(out: LoadOutput, vehicle, corner, index, h=1e-3):
    """Central differences of the peak by the left corner's parameters ``index``."""
    params = Parameters.of(corner)
    rows = []
    for i in index:
        moved = []
        for step in (h, -h):
            values = params.values.copy()
            values[i] += step
            c = params.corner(corner, values)
            moved.append(out(c, with_corner(vehicle, "front", c), "front"))
        rows.append((moved[0] - moved[1]) / (2 * h))
    return np.array(rows)


@pytest.mark.parametrize("corner_file, columns, index", [
    ("ecoprt_front.toml", ("tie_rod_N", "spring_N", "rack_force_N"), (2, 10, 25)),
    ("pushrod_fsae.toml", ("rod_N", "arb_link_N", "spring_N"), (1, 14, 30)),
])
def test_peak_forces_and_exact_rows_against_full_resolves(corner_file, columns, index):
    corner = load_corner(HP / corner_file)
    vehicle = with_corner(load_vehicle(HP / "ecoprt.toml"), "front", corner)
    axle = Axle(corner)
    seeds = np.eye(len(Parameters.of(axle.left_corner)))[:, list(index)]
    travel = tuple(np.linspace(-15.0, 15.0, 3))
    for column in columns:
        for case, peak in (("cornering_outer", "abs"), ("braking_cornering", "compression")):
            out = LoadOutput(BUILTIN[case], column, peak, travel)
            value, exact = out.jacobian(vehicle, "front", axle, seeds)
            assert value == pytest.approx(out(corner, vehicle, "front"), rel=1e-9)
            fd = differences(out, vehicle, axle.left_corner, index)
            scale = np.abs(fd).max()
            assert scale > 1e-3, (column, case)           # the force moves with the geometry
            assert np.abs(exact - fd).max() < 1e-6 * scale, (column, case, exact, fd)


def study_file(folder: Path, column: str) -> Path:
    return vehicle_study(folder, VEHICLE_HEAD + VARIABLES + f'''
[[target]]
load = "{column}"
case = "cornering_outer"
peak = "abs"
value = 600.0
tolerance = 10.0
[[target]]
design = "vehicle.roll_gradient_deg_per_g"
value = 8.0
''')


def test_study_rows_equal_differences_of_the_evaluation(tmp_path):
    study = load_study(study_file(tmp_path, "tie_rod_N"))
    x = np.array([2.0, -1.0, 0.5])
    exact = evaluate(study, 0, x, jacobian=True)
    h = 1e-3
    fd = np.column_stack([(evaluate(study, 1, x + h * e).residual
                           - evaluate(study, 2, x - h * e).residual) / (2 * h)
                          for e in np.eye(3)])
    np.testing.assert_allclose(exact.jacobian, fd, rtol=1e-6, atol=1e-9)


def test_a_pickup_column_is_a_one_line_error(capsys, tmp_path):
    path = study_file(tmp_path, "chassis_lca_front_N")
    result = run_cli(capsys, "study", str(path), "--out", str(tmp_path / "o"), "--workers", "0")
    assert result.code == 2, result.stderr
    assert "target[0].load: unknown force column 'chassis_lca_front_N'" in result.stderr
    assert "tie_rod_N" in result.stderr and len(result.stderr.strip().splitlines()) == 1
