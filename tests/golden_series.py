"""Tolerance comparison of a simulated time series against its golden copy.

A time series comes out of an adaptive integrator: a newer numpy, scipy or
numba that rounds one operation otherwise moves the step sequence, and with it
the last digits of every later sample (measured: up to about 1e-6 of a
column's largest value). So a golden series pins what a change must keep
without pinning bits: every ``EVERY``-th row and the last one, the column names
and the row count; each number agrees within ``RTOL`` of its column's largest
magnitude in the golden copy (its own unit: s, rad, m, N, ...). A real change of
a model or a manoeuvre moves the series far more than that.

Regenerate (after a change that is meant to move them):
``SUSPKIT_REGEN_GOLDEN=1 python -m pytest tests/<the test file>``.
"""

from __future__ import annotations

import csv
import io
import os
from pathlib import Path

import numpy as np

GOLDEN = Path(__file__).resolve().parent / "golden" / "series"
EVERY = 10          # rows kept: every 10th and the last
RTOL = 1e-6         # of each column's largest |value|


def _sampled(columns: dict[str, np.ndarray]) -> tuple[list[str], np.ndarray, list[int], int]:
    names = list(columns)
    table = np.column_stack([np.asarray(columns[n], dtype=float) for n in names])
    rows = sorted(set(range(0, len(table), EVERY)) | {len(table) - 1})
    return names, table[rows], rows, len(table)


def _write(path: Path, names: list[str], table: np.ndarray, n_rows: int) -> None:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["rows", n_rows])
    writer.writerow(names)
    writer.writerows([[repr(float(v)) for v in row] for row in table])
    path.write_text(out.getvalue())


def series_differences(name: str, columns: dict[str, np.ndarray], most: int = 5) -> list[str]:
    """Where ``columns`` (name -> samples) and the golden series ``name`` disagree, as
    readable lines (``[]`` when they agree; the golden file is written instead when
    ``SUSPKIT_REGEN_GOLDEN`` is set)."""
    path = GOLDEN / f"{name}.csv"
    names, table, kept, n_rows = _sampled(columns)
    if os.environ.get("SUSPKIT_REGEN_GOLDEN"):
        _write(path, names, table, n_rows)
    if not path.exists():
        return [f"no golden series {path.name}: run with SUSPKIT_REGEN_GOLDEN=1"]
    lines = list(csv.reader(io.StringIO(path.read_text())))
    want_rows, want_names = int(lines[0][1]), lines[1]
    if want_names != names:
        return [f"columns {names} != golden {want_names}"]
    if want_rows != n_rows or len(lines) - 2 != len(kept):
        return [f"{n_rows} rows != golden {want_rows}"]
    want = np.array([[float(v) for v in row] for row in lines[2:]])
    scale = np.max(np.abs(np.nan_to_num(want)), axis=0)
    found = []
    with np.errstate(invalid="ignore"):
        same = (table == want) | (np.abs(table - want) <= RTOL * scale) | (
            np.isnan(table) & np.isnan(want))
    for i, j in zip(*np.nonzero(~same), strict=True):
        found.append(f"row {kept[i]} {names[j]}: {table[i, j]!r} != golden {want[i, j]!r}")
    return found[:most] + ([f"... {len(found) - most} more"] if len(found) > most else [])


def csv_columns(path: Path) -> dict[str, np.ndarray]:
    """The numeric columns of a written CSV (a ``timeseries.csv``)."""
    rows = list(csv.reader(io.StringIO(Path(path).read_text())))
    data = np.array([[float(v) if v else np.nan for v in row] for row in rows[1:]])
    return {name: data[:, k] for k, name in enumerate(rows[0])}
