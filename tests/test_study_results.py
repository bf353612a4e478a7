"""What a finished study says: "not met" and exit 3 when its answer misses the
targets (or nothing is feasible), the state of each worst error, no `nan` in
a tolerance summary, the DOE sample-size warning, one set of store column
names (an older store renamed on opening)."""

import sqlite3

import numpy as np
import pytest
from cli_run import run_cli
from test_study import CURVES, HP, VARIABLES, write_study

from suspkit.study.evaluate import Evaluation
from suspkit.study.store import Store

MISSED = """
[sweep]
bump_mm = [-20, 20]
steps = 3
[[target]]
column = "camber_deg"
travel_mm = [-20, 20]
value = 40.0
tolerance = 0.01
[optimize]
starts = 1
"""
KEEP_OUT = ('[[keep_out]]\npoint = "lca_front"\nmin_mm = [-1000, -1000, -1000]\n'
            'max_mm = [1000, 1000, 1000]\n')


def test_a_target_missed_by_40_deg_is_not_met_exit_3(capsys, tmp_path):
    path = write_study(tmp_path, 'mode = "optimize"\n' + MISSED, variables=VARIABLES[:2],
                       bounds=5.0)
    result = run_cli(capsys, "study", path, "--out", tmp_path / "out")
    assert result.code == 3, result.output
    summary = (tmp_path / "out" / "summary.txt").read_text()
    assert "targets not met: camber_deg outside the tolerance" in summary
    line = next(s for s in summary.splitlines() if s.startswith("  camber_deg: max |error|"))
    assert line.endswith("(tolerance 0.01): not met")
    assert " at travel " in line and " mm " in line        # the state of the worst error
    error = float(line.split("max |error| ")[1].split()[0])
    assert 38.0 < error < 42.0
    assert "targets met" not in result.stdout.replace("targets not met", "")


def test_every_candidate_infeasible_is_not_met_exit_3(capsys, tmp_path):
    body = ('mode = "doe"\n' + CURVES.format(steps=3, tc=0.01, tr=1.0)
            + "[doe]\nsamples = 40\n" + KEEP_OUT)
    path = write_study(tmp_path, body, variables=VARIABLES[:2])
    result = run_cli(capsys, "study", path, "--out", tmp_path / "out")
    assert result.code == 3, result.output
    assert "no feasible candidate: targets not met" in (tmp_path / "out" /
                                                        "summary.txt").read_text()
    body = ('mode = "tolerance"\n' + CURVES.format(steps=3, tc=0.01, tr=1.0)
            + "[tolerance]\nsamples = 8\n" + KEEP_OUT)
    path = write_study(tmp_path, body, variables=VARIABLES[:2])
    result = run_cli(capsys, "study", path, "--out", tmp_path / "tol")
    assert result.code == 3, result.output
    summary = (tmp_path / "tol" / "summary.txt").read_text()
    assert "no feasible sample: targets not met" in summary and "nan" not in summary


def test_met_targets_exit_0_and_tolerance_summary_has_no_nan(capsys, tmp_path):
    body = ('mode = "tolerance"\n' + CURVES.format(steps=3, tc=0.05, tr=1.0)
            + "[tolerance]\nsamples = 16\n")
    path = write_study(tmp_path, body, variables=VARIABLES[:2], corner="original.toml")
    result = run_cli(capsys, "study", path, "--out", tmp_path / "out")
    assert result.code == 0, result.output
    summary = (tmp_path / "out" / "summary.txt").read_text()
    assert "nan" not in summary and "std MC " in summary


def test_doe_from_few_samples_warns(capsys, tmp_path):
    body = 'mode = "doe"\n' + CURVES.format(steps=3, tc=0.01, tr=1.0) + "[doe]\nsamples = 8\n"
    path = write_study(tmp_path, body, variables=VARIABLES[:2], bounds=5.0)
    result = run_cli(capsys, "study", path, "--out", tmp_path / "out")
    assert result.code in (0, 3), result.output
    warning = ("doe.samples: global indices from 8 samples are rough (noise of the order of "
               "the indices themselves): use at least 32 for 2 variables")
    assert f"warning: {path}: {warning}" in result.stderr
    assert f"warning: {warning}" in (tmp_path / "out" / "summary.txt").read_text()
    body = body.replace("samples = 8", "samples = 40")
    path = write_study(tmp_path, body, variables=VARIABLES[:2], bounds=5.0)
    quiet = run_cli(capsys, "study", path, "--out", tmp_path / "big")
    assert "warning" not in quiet.stderr


def test_store_columns_are_the_exports_names_and_an_old_store_is_renamed(tmp_path):
    path = tmp_path / "old.sqlite"
    with sqlite3.connect(path) as db:          # the layout of an older suspkit
        db.execute("CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT)")
        db.execute("INSERT INTO meta VALUES ('fingerprint', 'k')")
        db.execute("CREATE TABLE evaluations (idx INTEGER PRIMARY KEY, status TEXT, "
                   "message TEXT, cost REAL, x TEXT, residual TEXT, vals TEXT)")
        db.execute("INSERT INTO evaluations VALUES (3, 'ok', '', 0.5, '[1.0]', '[1.0]', "
                   "'[[2.0]]')")
    db.close()
    store = Store(path, "k", resume=True)
    columns = [r[1] for r in store.db.execute("PRAGMA table_info(evaluations)")]
    assert columns == ["index", "status", "message", "cost", "x", "residual", "values"]
    store.add([Evaluation(4, np.array([2.0]), "ok", "", np.array([0.0]), (np.array([1.0]),))])
    assert [e.index for e in store.evaluations()] == [3, 4]
    assert store.export_csv(["a"]).splitlines()[0] == "index,status,cost,a,message"
    store.close()


def design_target(folder, column, key="travel_mm", extra=""):
    body = ('mode = "tolerance"\n[sweep]\nbump_mm = [-20, 20]\nsteps = 5\nrack_mm = [-10, 10]\n'
            + extra + f'[[target]]\ncolumn = "{column}"\n{key} = [0, 0]\nvalue = 0.0\n'
            'tolerance = 0.01\n')
    return write_study(folder, body, variables=VARIABLES[:2], corner="original.toml")


@pytest.mark.parametrize("column, key", [("camber_deg", "travel_mm"), ("toe_deg", "travel_mm"),
                                         ("camber_ground_deg_left", "roll_deg"),
                                         ("toe_deg_left", "rack_mm")])
def test_a_target_fixed_by_construction_at_design_is_refused(column, key, capsys, tmp_path):
    path = design_target(tmp_path, column, key)
    result = run_cli(capsys, "study", path, "--out", tmp_path / "out")
    assert result.code == 2 and len(result.stderr.strip().splitlines()) == 1, result.output
    assert f"{path}: target[0].{key}: {column} at " in result.stderr
    assert "(design) is fixed by construction" in result.stderr
    assert not (tmp_path / "out").exists()


def test_fixed_columns_are_those_no_hardpoint_moves(tmp_path):
    """The refused columns are the ones whose exact derivative by every
    coordinate vanishes at design; camber off design and the roll-center
    height at design are targets."""
    from suspkit.hardpoints import load_corner
    from suspkit.study.sweeps import fixed_at_design

    corner = load_corner(HP / "ecoprt_front.toml")
    fixed = fixed_at_design("bump", corner, None)
    assert {"camber_deg", "toe_deg", "half_track_change_mm"} <= fixed
    assert "roll_center_height_mm" not in fixed and "caster_deg" not in fixed
    # a single-state target at design on a column the points move is accepted
    path = design_target(tmp_path, "roll_center_height_mm")
    path.write_text(path.read_text().replace("value = 0.0", 'reference = "original.toml"'))
    from suspkit.study.spec import load_study
    study = load_study(path)
    assert study.targets[0].states.tolist() == [2]


def test_doe_with_too_few_samples_for_rbd_fast_says_so(capsys, tmp_path):
    body = 'mode = "doe"\n' + CURVES.format(steps=3, tc=0.01, tr=1.0) + "[doe]\nsamples = 4\n"
    path = write_study(tmp_path, body, variables=VARIABLES[:2], bounds=5.0)
    result = run_cli(capsys, "study", path, "--out", tmp_path / "out")
    assert result.code in (0, 3) and "Traceback" not in result.output, result.output
    assert "no global indices (too few samples (4) for the estimator)" in result.stdout


@pytest.mark.parametrize("damage, message", [
    ("UPDATE evaluations SET x = 'oops' WHERE \"index\" = 0", "row 0 is damaged"),
    ("UPDATE evaluations SET \"values\" = '[[1.0]]' WHERE \"index\" = 0", "row 0 is damaged "
                                                                          "(sizes differ"),
    ("UPDATE evaluations SET status = 'great' WHERE \"index\" = 1", "row 1 is damaged"),
])
def test_a_damaged_store_is_one_line_on_resume(damage, message, capsys, tmp_path):
    body = ('mode = "tolerance"\n' + CURVES.format(steps=3, tc=0.05, tr=1.0)
            + "[tolerance]\nsamples = 8\n")
    path = write_study(tmp_path, body, variables=VARIABLES[:2], corner="original.toml")
    out = tmp_path / "out"
    assert run_cli(capsys, "study", path, "--out", out).code == 0
    with sqlite3.connect(out / "study.sqlite") as db:
        db.execute(damage)
    db.close()
    result = run_cli(capsys, "study", path, "--out", out, "--resume")
    assert result.code == 2 and len(result.stderr.strip().splitlines()) == 1, result.output
    assert f"{out / 'study.sqlite'}: {message}" in result.stderr
    assert "--force starts the study over" in result.stderr
    assert run_cli(capsys, "study", path, "--out", out, "--force").code == 0
