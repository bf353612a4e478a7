"""``suspkit study`` under the one overwrite policy and Ctrl-C: a user's files
refused before any work (and written with --force), atomic history.csv, a
clean interrupt that says how to resume, nothing left behind by a study that
fails before it stores anything, missing extras named in one line, the
executor named, caps on the evaluations a file asks for."""

import csv
import sys

import pytest
from cli_run import run_cli
from test_study import CURVES, HP, VARIABLES, write_study

from suspkit.errors import SuspkitInputError

TOLERANCE = ('mode = "tolerance"\n' + CURVES.format(steps=3, tc=0.05, tr=1.0)
             + "[tolerance]\nsamples = 24\nseed = 1\n")


def tolerance_study(folder):
    return write_study(folder, TOLERANCE, variables=VARIABLES[:2], corner="original.toml")


def one_line(result):
    lines = result.stderr.strip().splitlines()
    return len(lines) == 1 and "Traceback" not in result.stderr


@pytest.mark.parametrize("name", ["history.csv", "summary.txt"])
def test_a_users_file_is_refused_before_any_work_and_force_writes(name, capsys, tmp_path):
    path = tolerance_study(tmp_path)
    out = tmp_path / "out"
    out.mkdir()
    (out / name).write_text("my own notes\n")
    refused = run_cli(capsys, "study", path, "--out", out)
    assert refused.code == 2 and one_line(refused), refused.output
    assert name in refused.stderr and "--force" in refused.stderr
    assert sorted(p.name for p in out.iterdir()) == [name]       # no store, no outputs
    assert (out / name).read_text() == "my own notes\n"
    forced = run_cli(capsys, "study", path, "--out", out, "--force")
    assert forced.code == 0, forced.output
    assert (out / name).read_text() != "my own notes\n"
    assert {"study.sqlite", "history.csv", "summary.txt", "report.html"} <= {
        p.name for p in out.iterdir()}


def test_force_starts_a_stored_study_over(capsys, tmp_path):
    path = tolerance_study(tmp_path)
    out = tmp_path / "out"
    assert run_cli(capsys, "study", path, "--out", out).code == 0
    again = run_cli(capsys, "study", path, "--out", out)
    assert again.code == 2 and "--resume" in again.stderr and "--force" in again.stderr
    forced = run_cli(capsys, "study", path, "--out", out, "--force")
    assert forced.code == 0, forced.output
    assert "24 evaluations" in (out / "summary.txt").read_text()


def test_ctrl_c_while_resume_rewrites_history_keeps_it(capsys, tmp_path, monkeypatch):
    path = tolerance_study(tmp_path)
    out = tmp_path / "out"
    assert run_cli(capsys, "study", path, "--out", out).code == 0
    before = (out / "history.csv").read_bytes()
    assert before.count(b"\n") == 26               # header, the nominal, 24 samples

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(csv, "writer", interrupted)
    result = run_cli(capsys, "study", path, "--out", out, "--resume")
    assert result.code == 130 and one_line(result), result.output
    assert "--resume" in result.stderr
    assert (out / "history.csv").read_bytes() == before


def test_ctrl_c_stops_cleanly_keeps_the_store_and_resumes(capsys, tmp_path, monkeypatch):
    from suspkit.study import runner

    path = tolerance_study(tmp_path)
    full = run_cli(capsys, "study", path, "--out", tmp_path / "full", "--batch", "4")
    assert full.code == 0, full.output
    calls = []
    evaluate_batch = runner.evaluate_batch

    def stop_third(study, batch):
        calls.append(len(batch))
        if len(calls) == 3:
            raise KeyboardInterrupt
        return evaluate_batch(study, batch)

    monkeypatch.setattr(runner, "evaluate_batch", stop_third)
    out = tmp_path / "cut"
    cut = run_cli(capsys, "study", path, "--out", out, "--batch", "4")
    assert cut.code == 130 and one_line(cut), cut.output
    assert f"suspkit study {path} --out {out} --resume" in cut.stderr
    assert "9 evaluations kept" in cut.stderr          # the nominal and two batches of 4
    assert not (out / "history.csv").exists()
    monkeypatch.setattr(runner, "evaluate_batch", evaluate_batch)
    resumed = run_cli(capsys, "study", path, "--out", out, "--batch", "4", "--resume")
    assert resumed.code == 0, resumed.output
    assert (out / "summary.txt").read_text() == (tmp_path / "full" / "summary.txt").read_text()
    assert (out / "history.csv").read_text() == (tmp_path / "full" / "history.csv").read_text()


def test_unreachable_scheduler_leaves_nothing_and_a_retry_is_not_refused(capsys, tmp_path,
                                                                        monkeypatch):
    pytest.importorskip("distributed")
    from suspkit.cli import study_cmd

    monkeypatch.setattr(study_cmd, "SCHEDULER_TIMEOUT", "2s")
    path = tolerance_study(tmp_path)
    out = tmp_path / "deep" / "out"
    for _ in range(2):
        result = run_cli(capsys, "study", path, "--out", out, "--scheduler",
                         "tcp://127.0.0.1:9")
        assert result.code == 2 and one_line(result), result.output
        assert "--scheduler: cannot reach the scheduler" in result.stderr
        assert not (tmp_path / "deep").exists()


def both_named_a(text):
    return text.replace('axis = "z"', 'axis = "z"\nname = "a"', 1).replace(
        'axis = "y"', 'axis = "y"\nname = "a"', 1)


@pytest.mark.parametrize("edit, message", [
    (lambda t: t.replace("steps = 3", "steps = 3.7"), "sweep.steps: must be a whole number, "
                                                      "got 3.7"),
    (both_named_a, "variable[1].name: 'a' names another variable (variable[0])"),
    (lambda t: t.replace("samples = 24", "samples = 24.5"), "tolerance.samples: must be a "
                                                            "whole number"),
])
def test_a_study_that_fails_validation_leaves_no_output(edit, message, capsys, tmp_path):
    path = tolerance_study(tmp_path)
    path.write_text(edit(path.read_text()))
    result = run_cli(capsys, "study", path, "--out", tmp_path / "out")
    assert result.code == 2 and one_line(result), result.output
    assert message in result.stderr and str(path) in result.stderr
    assert not (tmp_path / "out").exists()


def test_a_study_failing_after_it_started_leaves_no_output(capsys, tmp_path, monkeypatch):
    from suspkit.study import runner

    def fails(*args, **kwargs):
        raise SuspkitInputError("went wrong", key="target[0]")

    monkeypatch.setattr(runner, "run_study", fails)
    result = run_cli(capsys, "study", tolerance_study(tmp_path), "--out", tmp_path / "a" / "b")
    assert result.code == 2 and one_line(result)
    assert not (tmp_path / "a").exists()


def test_without_the_study_extra_dask_and_doe_are_one_line(capsys, tmp_path, monkeypatch):
    path = tolerance_study(tmp_path)
    monkeypatch.setitem(sys.modules, "distributed", None)     # import -> ImportError
    for name in ("SALib", "SALib.sample", "SALib.sample.sobol", "SALib.analyze",
                 "SALib.analyze.rbd_fast", "SALib.analyze.sobol"):
        monkeypatch.setitem(sys.modules, name, None)
    out = tmp_path / "out"
    dask = run_cli(capsys, "study", path, "--out", out, "--workers", "2")
    assert dask.code == 2 and one_line(dask), dask.output
    assert 'pip install "suspkit[study]"' in dask.stderr and "--workers" in dask.stderr
    assert not out.exists()
    path.write_text(path.read_text().replace('mode = "tolerance"', 'mode = "doe"').replace(
        "[tolerance]", "[doe]"))
    doe = run_cli(capsys, "study", path, "--out", out)
    assert doe.code == 2 and one_line(doe), doe.output
    assert 'pip install "suspkit[study]"' in doe.stderr and "SALib" in doe.stderr
    assert f"{path}: mode: " in doe.stderr
    assert not out.exists()
    path.write_text(path.read_text().replace('mode = "doe"', 'mode = "tolerance"').replace(
        "[doe]", "[tolerance]"))
    plain = run_cli(capsys, "study", path, "--out", out)        # in process: no extra
    assert plain.code == 0, plain.output
    assert "in process" in plain.stdout.splitlines()[0]


@pytest.mark.parametrize("body, key, value", [
    ('mode = "tolerance"\n[tolerance]\nsamples = 1000000\n', "tolerance.samples", "1000000"),
    ('mode = "optimize"\n[optimize]\nstarts = 10000\n', "optimize.starts", "600000"),
    ('mode = "doe"\n[doe]\nmethod = "sobol"\nsamples = 1000000\n', "doe.samples", "4000000"),
])
def test_study_sizes_are_capped(body, key, value, capsys, tmp_path):
    path = write_study(tmp_path, body + CURVES.format(steps=3, tc=0.05, tr=1.0),
                       variables=VARIABLES[:2])
    result = run_cli(capsys, "study", path, "--out", tmp_path / "out")
    assert result.code == 2 and one_line(result), result.output
    assert f"{path}: {key}: " in result.stderr and f"up to {value} evaluations" in result.stderr
    assert "over the cap of 50000 (raise it with --max-evaluations)" in result.stderr
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("options, message", [
    (("--batch", "0"), "--batch: must be at least 1, got 0"),
    (("--batch", "x"), "--batch: expected a whole number of evaluations per task, got 'x'"),
    (("--workers", "-1"), "--workers: must be at least 0, got -1"),
    (("--max-evaluations", "0"), "--max-evaluations: must be > 0"),
])
def test_bad_study_options_name_the_option(options, message, capsys, tmp_path):
    result = run_cli(capsys, "study", tolerance_study(tmp_path), "--out", tmp_path / "out",
                     *options)
    assert result.code == 2 and one_line(result), result.output
    assert message in result.stderr and "--steps" not in result.stderr
    assert not (tmp_path / "out").exists()
    ok = run_cli(capsys, "study", tolerance_study(tmp_path), "--out", tmp_path / "out",
                 "--batch", "1")
    assert ok.code == 0, ok.output


def test_a_400_digit_cap_is_no_cap_not_an_overflow(capsys, tmp_path):
    result = run_cli(capsys, "study", tolerance_study(tmp_path), "--out", tmp_path / "out",
                     "--max-evaluations", "9" * 400)
    assert result.code == 0, result.output
    huge = run_cli(capsys, "sensitivity", HP / "ecoprt_front.toml", "--steps", "3",
                   "--max-states", "9" * 400, "--out", tmp_path / "s")
    assert huge.code == 0, huge.output
