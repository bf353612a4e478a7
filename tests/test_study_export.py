"""The study store's Parquet export: the same history as the CSV, and a
missing pyarrow named in one line (exit 2) before any work."""

import csv
import sys

import numpy as np
import pytest
from cli_run import run_cli
from test_study_variables import study_file

VARIABLES = '''
[[variable]]
points = ["lca_front", "lca_rear"]
axis = "z"
bounds_mm = [-5, 5]
[doe]
samples = 8
'''


def test_parquet_history_matches_the_csv(capsys, tmp_path):
    pq = pytest.importorskip("pyarrow.parquet")
    path = study_file(tmp_path, VARIABLES)
    path.write_text(path.read_text().replace('mode = "optimize"', 'mode = "doe"'))
    out = tmp_path / "o"
    result = run_cli(capsys, "study", str(path), "--out", str(out), "--workers", "0",
                     "--parquet")
    assert result.code == 0, result.stderr
    table = pq.read_table(out / "history.parquet").to_pydict()
    with open(out / "history.csv", newline="") as handle:
        rows = list(csv.DictReader(handle))
    assert table["index"] == [int(r["index"]) for r in rows] and len(rows) == 8
    np.testing.assert_allclose(table["cost"], [float(r["cost"]) for r in rows], rtol=1e-9)
    name = "lca_front+lca_rear.z"
    np.testing.assert_allclose(table[name], [float(r[name]) for r in rows], rtol=1e-9)
    assert all(len(v) == 3 for v in table["values"])          # three targets per evaluation


def test_missing_pyarrow_is_one_line(capsys, tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "pyarrow", None)        # import pyarrow -> ImportError
    monkeypatch.setitem(sys.modules, "pyarrow.parquet", None)
    path = study_file(tmp_path, VARIABLES)
    result = run_cli(capsys, "study", str(path), "--out", str(tmp_path / "o"), "--workers",
                     "0", "--parquet")
    assert result.code == 2 and "--parquet" in result.stderr and "pyarrow" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "o").exists()
