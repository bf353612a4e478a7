"""Load study targets get their Jacobian rows exactly (the rigid statics
differentiated implicitly, the joint wrenches as subtree sums of the Jet
forces, the wheel loads through the Jet design chain, the bar torque from the
Jet kinematics): values equal to the Pinocchio statics (suspkit.loads.analysis:
rnea's joint wrenches, the pivot split), derivatives equal to central
differences of full re-solves (corner, vehicle chain and statics re-run), on
the seed-002 vehicle with its own front corner and with a push-rod corner
(rocker, bar): members, rack, chassis pickups and upright joints."""

from pathlib import Path

import numpy as np
import pytest
from cli_run import run_cli
from study_files import HP, VARIABLES, VEHICLE_HEAD, vehicle_study

from suspkit.hardpoints import load_corner
from suspkit.linkage.axle import Axle
from suspkit.loads.analysis import analyze
from suspkit.loads.cases import BUILTIN, AxleLoading, case_load, loads_at
from suspkit.loads.statics import Statics
from suspkit.study.design_targets import design_jet, with_corner
from suspkit.study.evaluate import evaluate
from suspkit.study.implicit import Parameters, jet_corner, jet_motion
from suspkit.study.load_targets import LoadOutput
from suspkit.study.spec import load_study
from suspkit.study.statics_jet import force_columns
from suspkit.vehicle import load_vehicle
from suspkit.vehicle_design import design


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
    ("ecoprt_front.toml", ("tie_rod_N", "spring_N", "rack_force_N", "chassis_lca_front_N",
                           "chassis_uca_rear_y_N", "upright_lca_outer_z_N",
                           "chassis_tie_rod_inner_N"), (2, 10, 25)),
    ("pushrod_fsae.toml", ("rod_N", "arb_link_N", "spring_N", "chassis_rocker_pivot_N",
                           "chassis_arb_pivot_N", "upright_uca_outer_N"), (1, 14, 30)),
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


@pytest.mark.parametrize("corner_file", ["ecoprt_front.toml", "pushrod_fsae.toml",
                                         "pullrod_fsae.toml", "macpherson_hatchback.toml",
                                         "sla_upper_spring.toml"])
def test_every_force_column_equals_the_pinocchio_statics(corner_file):
    """The Jet statics' values: every target column of the case table
    (members, rack, pickups after the pivot split, upright joints)."""
    corner = load_corner(HP / corner_file)
    vehicle = with_corner(load_vehicle(HP / "ecoprt.toml"), "front", corner)
    axle = Axle(corner)
    travel = (-15.0, 0.0, 15.0)
    case = BUILTIN["braking_cornering"]
    table = analyze(corner, [case], np.array(travel), design=design(vehicle, size=False),
                    axle="front").cases[0].table
    out = LoadOutput(case, "x", "abs", travel)
    linkage, left = axle.left, axle.left_corner
    seeds = np.eye(len(Parameters.of(left)))[:, :1]
    load = case_load(case, AxleLoading.of(vehicle, "front", design_jet(
        vehicle, "front", axle, seeds).axle("front")))
    motion = linkage.solve_path(np.array(travel))
    jc = jet_corner(left, seeds)
    jm = jet_motion(linkage, motion, jc)
    statics = Statics(linkage)
    forces = force_columns(linkage, jc, motion, jm, [loads_at(load, jm, i, linkage)
                                                     for i in range(len(travel))],
                           statics.members, statics.share)
    names = out.columns(corner, vehicle, "front")
    assert len(names) > 10 and set(names) <= set(forces)
    for name in names:
        scale = max(np.abs(table[name]).max(), 1.0)
        np.testing.assert_allclose(forces[name].v, table[name], atol=1e-11 * scale, err_msg=name)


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


def test_a_column_that_is_not_a_force_target_is_a_one_line_error(capsys, tmp_path):
    path = study_file(tmp_path, "fz_N")          # the tire load itself: an input
    result = run_cli(capsys, "study", str(path), "--out", str(tmp_path / "o"), "--workers", "0")
    assert result.code == 2, result.stderr
    assert "target[0].load: unknown force column 'fz_N'" in result.stderr
    assert "chassis_lca_front_N" in result.stderr and len(result.stderr.strip().splitlines()) == 1
