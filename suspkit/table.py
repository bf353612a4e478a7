"""Sweep and simulation tables: named, unit-suffixed columns of equal length.

A NaN in a column means "no value" (e.g. an instant center at infinity); it is
written as null in JSON and as an empty field in CSV.
"""

from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


@dataclass
class SweepTable:
    """Columns keyed by spec names (``travel_mm``, ``camber_deg``, ...), one row per state.

    ``name`` is the sweep kind ("bump", "roll", "steer", "grid"); ``meta`` holds
    the inputs and provenance (file, corner name, type, units, conventions).
    """

    name: str
    columns: dict[str, np.ndarray]
    meta: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        lengths = {len(v) for v in self.columns.values()}
        if len(lengths) > 1:
            raise ValueError(f"columns of unequal length: {lengths}")
        self.columns = {k: np.asarray(v, dtype=float) for k, v in self.columns.items()}

    def __getitem__(self, column: str) -> np.ndarray:
        return self.columns[column]

    def __contains__(self, column: str) -> bool:
        return column in self.columns

    def __len__(self) -> int:
        return len(next(iter(self.columns.values()))) if self.columns else 0

    @property
    def column_names(self) -> list[str]:
        return list(self.columns)

    def rows(self) -> list[dict[str, float | None]]:
        """One dict per state; NaN becomes None."""
        names = self.column_names
        data = np.column_stack([self.columns[n] for n in names]) if names else np.empty((0, 0))
        return [{n: _finite_or_none(v) for n, v in zip(names, row, strict=True)} for row in data]

    def to_json_dict(self) -> dict:
        """``{"meta": {...}, "rows": [{column: value}, ...]}`` (spec section 4)."""
        return {"meta": self.meta, "rows": self.rows()}

    def write_json(self, path: str | Path) -> None:
        Path(path).write_text(json.dumps(self.to_json_dict(), indent=1, allow_nan=False))

    def write_csv(self, path: str | Path) -> None:
        names = self.column_names
        with Path(path).open("w", newline="") as fh:
            writer = csv.writer(fh)
            writer.writerow(names)
            for row in self.rows():
                writer.writerow(["" if row[n] is None else repr(row[n]) for n in names])


def _finite_or_none(value: float) -> float | None:
    value = float(value)
    return value if math.isfinite(value) else None
