"""Ride measures of seed 004 (spec 7.5): unweighted RMS sprung vertical acceleration
and RMS / peak suspension travel per strut, and the seed's Table 2 as data."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from suspkit.dynamics.results import SimulationResult
from suspkit.struts.circuit import CORNERS
from suspkit.units import G_M_S2

SKIP_S = 2.0           # start-up transient left out of the statistics


@dataclass(frozen=True)
class RideMeasures:
    """RMS vertical acceleration of the sprung CG (m/s^2, unweighted, about the mean)
    and RMS and peak strut travel (mm, about the mean; fl, fr, rl, rr)."""

    rms_accel_m_s2: float
    rms_travel_mm: tuple[float, float, float, float]
    peak_travel_mm: tuple[float, float, float, float]


def ride_measures(result: SimulationResult, skip_s: float = SKIP_S) -> RideMeasures:
    """:class:`RideMeasures` of a run after ``skip_s``."""
    keep = result["time_s"] >= skip_s
    accel = result["az_g"][keep] * G_M_S2
    travel = [result[f"travel_{c}_mm"][keep] - np.mean(result[f"travel_{c}_mm"][keep])
              for c in CORNERS]
    return RideMeasures(float(np.sqrt(np.mean((accel - accel.mean()) ** 2))),
                        tuple(float(np.sqrt(np.mean(x ** 2))) for x in travel),
                        tuple(float(np.max(np.abs(x))) for x in travel))


# seed 004 Table 2: smooth road; (configuration, km/h) -> measures (travel in mm)
TABLE2 = {
    ("C1", 50): RideMeasures(0.154, (2.1, 2.2, 1.9, 2.0), (5.9, 5.8, 5.4, 5.6)),
    ("C1r", 50): RideMeasures(0.159, (2.1, 2.1, 1.9, 2.0), (5.5, 5.5, 5.4, 5.6)),
    ("C1", 90): RideMeasures(0.241, (2.3, 2.6, 3.1, 3.3), (6.5, 7.0, 7.7, 7.8)),
    ("C1r", 90): RideMeasures(0.232, (2.2, 2.4, 3.0, 3.3), (6.1, 6.7, 7.7, 7.7)),
}
