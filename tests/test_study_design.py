"""Study targets on design-chain outputs: the vehicle file with the candidate
corner on its axle. Checked against a closed form computed here (ride
frequency from the candidate's own spring motion ratio) and a target met by
the nominal design."""

import textwrap
from pathlib import Path

import numpy as np
import pytest
from cli_run import run_cli
from study_files import HP, VEHICLE_HEAD, vehicle_study

from suspkit.study.evaluate import candidate, evaluate
from suspkit.study.spec import load_study
from suspkit.sweep import bump_sweep
from suspkit.vehicle import load_vehicle
from suspkit.vehicle_design import design


def study_file(folder: Path, targets: str) -> Path:
    return vehicle_study(folder, VEHICLE_HEAD + textwrap.dedent('''
        [[variable]]
        points = "spring_outer"
        axis = "y"
        bounds_mm = [-30, 30]
        [optimize]
        starts = 1
        ''') + textwrap.dedent(targets))


def test_nominal_target_zero_and_a_known_shift(tmp_path):
    vehicle = load_vehicle(HP / "ecoprt.toml")
    nominal = design(vehicle, size=False)
    f0 = nominal.front["ride_frequency_hz"].value
    rg0 = nominal.vehicle["roll_gradient_deg_per_g"].value
    study = load_study(study_file(tmp_path, f'''
        [[target]]
        design = "front.ride_frequency_hz"
        value = {f0!r}
        tolerance = 0.01
        [[target]]
        design = "vehicle.roll_gradient_deg_per_g"
        value = {rg0!r}
        tolerance = 0.1
        '''))
    at_design = evaluate(study, 0, [0.0])
    assert at_design.status == "ok"
    np.testing.assert_allclose(at_design.residual, 0.0, atol=1e-12)

    # spring_outer 15 mm outboard: the ride frequency from the candidate's own
    # spring motion ratio (sweep column at design), closed form here
    moved = evaluate(study, 1, [15.0], jacobian=True)
    mr = bump_sweep(candidate(study, np.array([15.0])), np.array([0.0]))["spring_motion_ratio"][0]
    spring = vehicle.front.spring_rate_N_per_m
    tire = vehicle.front.tire.vertical_rate_N_per_m
    mass = nominal.front["sprung_corner_mass_kg"].value
    wheel = spring * mr ** 2
    ride = wheel * tire / (wheel + tire)
    expected = np.sqrt(ride / mass) / (2 * np.pi)
    assert abs(mr - nominal.front["motion_ratio"].value) > 0.01     # a real shift
    np.testing.assert_allclose(moved.values[0][0], expected, rtol=1e-9)
    np.testing.assert_allclose(moved.residual[0], (expected - f0) / 0.01, rtol=1e-9)
    # the Jacobian row against a wider central difference of the evaluation
    h = 0.05
    fd = (evaluate(study, 2, [15.0 + h]).residual
          - evaluate(study, 3, [15.0 - h]).residual) / (2 * h)
    np.testing.assert_allclose(moved.jacobian[:, 0], fd, rtol=1e-4, atol=1e-8)


def test_optimize_meets_a_ride_frequency_target(tmp_path):
    from suspkit.study.runner import run_study
    from suspkit.study.store import Store

    study = load_study(study_file(tmp_path, '''
        [[target]]
        design = "front.ride_frequency_hz"
        value = 2.0
        tolerance = 0.001
        '''))
    result = run_study(study, Store(tmp_path / "s.sqlite", "k", resume=False))
    assert abs(result.best.values[0][0] - 2.0) < 1e-6


@pytest.mark.parametrize("edit, message", [
    ('design = "front.ride_frequency"', "target[0].design: unknown design output"),
    ('value = "x"', "target[0].value"),
])
def test_bad_design_targets_are_one_line_errors(edit, message, capsys, tmp_path):
    body = 'design = "front.ride_frequency_hz"\nvalue = 2.0\n'
    key = edit.split(" =")[0]
    body = "\n".join(edit if line.startswith(key + " =") else line for line in body.splitlines())
    path = study_file(tmp_path, "[[target]]\n" + body + "\n")
    result = run_cli(capsys, "study", str(path), "--out", str(tmp_path / "o"), "--workers", "0")
    code, err = result.code, result.stderr
    assert code == 2 and message in err and len(err.strip().splitlines()) == 1, err


def test_design_target_without_vehicle_is_an_error(capsys, tmp_path):
    path = study_file(tmp_path, '[[target]]\ndesign = "front.ride_frequency_hz"\nvalue = 2\n')
    text = path.read_text().replace('vehicle = "ecoprt.toml"\n', 'corner = "ecoprt_front.toml"\n')
    path.write_text(text)
    result = run_cli(capsys, "study", str(path), "--out", str(tmp_path / "o"), "--workers", "0")
    code, err = result.code, result.stderr
    assert code == 2 and "needs vehicle" in err, err


def test_load_target_against_the_independent_free_body_solve(tmp_path):
    from suspkit.linkage import Linkage
    from suspkit.loads.cases import BUILTIN, AxleLoading, case_load, loads_at
    from suspkit.loads.reference import reference_loads
    from suspkit.study.design_targets import with_corner

    study = load_study(study_file(tmp_path, '''
        [[target]]
        load = "tie_rod_N"
        case = "cornering_outer"
        peak = "abs"
        travel_mm = [-20, 20]
        value = 600.0
        tolerance = 10.0
        '''))
    x = np.array([12.0])
    moved = evaluate(study, 0, x, jacobian=True)
    corner = candidate(study, x)
    linkage = Linkage(corner)
    motion = linkage.solve_path(study.travel_mm)
    loading = AxleLoading.of(with_corner(study.vehicle, "front", corner), "front",
                             design(with_corner(study.vehicle, "front", corner),
                                    size=False).axle("front"))
    load = case_load(BUILTIN["cornering_outer"], loading)
    forces = [reference_loads(corner, s, loads_at(load, motion, i, linkage)).members_N["tie_rod"]
              for i, s in enumerate(motion)]
    peak = max(abs(f) for f in forces)
    np.testing.assert_allclose(moved.values[0][0], peak, rtol=1e-6)
    np.testing.assert_allclose(moved.residual[0], (peak - 600.0) / 10.0, rtol=1e-6)
    assert moved.jacobian.shape == (1, 1) and np.isfinite(moved.jacobian).all()


def test_load_target_bad_column_is_one_line(capsys, tmp_path):
    path = study_file(tmp_path, '[[target]]\nload = "tie_rod"\ncase = "bump"\nvalue = 1\n')
    result = run_cli(capsys, "study", str(path), "--out", str(tmp_path / "o"), "--workers", "0")
    assert result.code == 2 and "target[0].load: unknown force column 'tie_rod'" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
