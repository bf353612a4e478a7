"""Study targets on loads (:mod:`suspkit.loads`): the peak of one force
column of a load case over the target's travel range, for the candidate
corner (with the study's vehicle, when it has one, for the case's wheel
loads). ISO 8855 frame, left corner, N; member forces + = tension."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from suspkit.hardpoints import Corner
from suspkit.loads.analysis import analyze
from suspkit.loads.cases import LoadCase
from suspkit.vehicle import Vehicle

PEAKS = ("abs", "tension", "compression")


@dataclass(frozen=True)
class LoadOutput:
    """``column`` (a case-table force column: ``tie_rod_N``,
    ``chassis_lca_front_N``, ...) of ``case`` over ``travel_mm``: its largest
    magnitude (``peak = "abs"``, N >= 0), largest value (``"tension"``) or
    smallest (``"compression"``, a negative number for compression)."""

    case: LoadCase
    column: str
    peak: str
    travel_mm: tuple[float, ...]

    def columns(self, corner: Corner, vehicle: Vehicle | None, axle: str) -> list[str]:
        """Force columns the case table of ``corner`` has."""
        table = self._table(corner, vehicle, axle, np.array(self.travel_mm[:1]))
        return [c for c in table.column_names if c.endswith("_N") and c != "travel_mm"]

    def _table(self, corner, vehicle, axle, travel):
        return analyze(corner, [self.case], travel, vehicle=vehicle,
                       axle=axle if vehicle is not None else None).cases[0].table

    def __call__(self, corner: Corner, vehicle: Vehicle | None, axle: str) -> float:
        force = np.asarray(self._table(corner, vehicle, axle, np.array(self.travel_mm))
                           [self.column], dtype=float)
        if self.peak == "abs":
            return float(np.max(np.abs(force)))
        return float(np.max(force) if self.peak == "tension" else np.min(force))
