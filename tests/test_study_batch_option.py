"""``suspkit study --batch N``: its errors name --batch (they blamed --steps, whose range
2..10001 is a sweep's), and a batch of one evaluation per task is accepted."""

import pytest
from cli_run import run_cli
from test_study import CURVES, VARIABLES, write_study


@pytest.mark.parametrize("value,message", [
    ("0", "error: --batch: must be > 0, got '0'"),
    ("-3", "error: --batch: must be > 0"),
    ("1.5", "error: --batch: expected a whole number, got '1.5'"),
])
def test_bad_batch_names_the_batch_option(capsys, tmp_path, value, message):
    body = ('mode = "tolerance"\n' + CURVES.format(steps=3, tc=0.05, tr=1.0)
            + "[tolerance]\nsamples = 4\nseed = 2\n")
    path = write_study(tmp_path, body, variables=VARIABLES[:2], corner="original.toml")
    res = run_cli(capsys, "study", path, "--out", tmp_path / "o", "--workers", "0",
                  "--batch", value)
    assert res.code == 2
    assert res.stderr.strip() == res.stderr.strip().splitlines()[0]
    assert res.stderr.startswith(message), res.stderr
    assert "--steps" not in res.stderr


def test_a_batch_of_one_runs(capsys, tmp_path):
    body = ('mode = "tolerance"\n' + CURVES.format(steps=3, tc=0.05, tr=1.0)
            + "[tolerance]\nsamples = 4\nseed = 2\n")
    path = write_study(tmp_path, body, variables=VARIABLES[:2], corner="original.toml")
    res = run_cli(capsys, "study", path, "--out", tmp_path / "o", "--workers", "0",
                  "--batch", "1")
    assert res.code == 0, res.output
    assert (tmp_path / "o" / "history.csv").read_text().count("\n") >= 5
