"""Tolerance comparison of a written CSV against its golden copy.

A golden file pins every result a refactor must keep; it must not pin the last
binary digit that a newer numpy, scipy, Pinocchio or numba may round otherwise.
Two tables agree when their headers are equal, they have as many rows, every
text cell is equal, every empty cell (a value the contract leaves blank: an
instant center at infinity, Ackermann at rack 0) is empty in both, and every
number agrees within ``atol + rtol * |golden|`` (mm, deg and the other units of
the column, as written).
"""

from __future__ import annotations

import csv
import io
import math

RTOL = 1e-11
ATOL = 1e-10


def _number(text: str) -> float | None:
    try:
        return float(text)
    except ValueError:
        return None


def csv_differences(written: str, golden: str, *, rtol: float = RTOL,
                    atol: float = ATOL, most: int = 5) -> list[str]:
    """The cells where ``written`` and ``golden`` disagree, as readable lines
    (``[]`` when they agree); at most ``most`` of them, the count after."""
    got = list(csv.reader(io.StringIO(written)))
    want = list(csv.reader(io.StringIO(golden)))
    if not want or not got or got[0] != want[0]:
        return [f"header {got[:1]} != golden {want[:1]}"]
    if len(got) != len(want):
        return [f"{len(got) - 1} rows != golden {len(want) - 1}"]
    header = want[0]
    found = []
    for row, (a_row, b_row) in enumerate(zip(got[1:], want[1:], strict=True), start=1):
        if len(a_row) != len(b_row):
            found.append(f"row {row}: {len(a_row)} cells != golden {len(b_row)}")
            continue
        for column, a, b in zip(header, a_row, b_row, strict=True):
            x, y = _number(a), _number(b)
            if x is None or y is None or math.isnan(y):
                same = a == b or (x is not None and y is not None
                                  and math.isnan(x) and math.isnan(y))
            else:
                same = abs(x - y) <= atol + rtol * abs(y) or x == y
            if not same:
                found.append(f"row {row} {column}: {a!r} != golden {b!r}")
    if len(found) > most:
        return found[:most] + [f"... {len(found) - most} more"]
    return found
