"""Magic Formula coefficient sets and their checks (no compiled code: the
vehicle-file reader checks a ``[axle.tire.magic_formula]`` table at load time
with the same rules the dynamics model applies, so ``validate`` rejects what
``simulate`` would).

Names and the model: :mod:`suspkit.dynamics.tire`. The table may also hold the
dynamics-only keys :data:`DYNAMICS_TIRE_KEYS` (mm, ranges in
:data:`DYNAMICS_TIRE_RANGES_MM`).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from suspkit.validation import Reader, join_key

# Coefficient order inside the packed parameter vector (one axle).
MF_KEYS = (
    "FZ0", "PCX1", "PDX1", "PDX2", "PEX1", "PKX1",
    "PCY1", "PDY1", "PDY2", "PDY3", "PEY1", "PKY1", "PKY2", "PHY3", "PVY3",
    "RBX1", "RBX2", "RCX1", "REX1", "RBY1", "RBY2", "RBY3", "RCY1", "REY1",
)

DEFAULT_MAGIC_FORMULA: dict[str, float] = {
    "FZ0": 4000.0,
    "PCX1": 1.6411, "PDX1": 1.1739, "PDX2": 0.0, "PEX1": 0.46403, "PKX1": 22.303,
    "PCY1": 1.3507, "PDY1": 1.0489, "PDY2": 0.0, "PDY3": -2.8821, "PEY1": -0.0074722,
    "PKY1": -21.92, "PKY2": 0.0, "PHY3": 0.031415, "PVY3": -0.32931,
    "RBX1": 13.276, "RBX2": -13.778, "RCX1": 1.2568, "REX1": 0.65225,
    "RBY1": 7.1433, "RBY2": 9.1916, "RBY3": -0.027856, "RCY1": 1.0719, "REY1": -0.27572,
}
DEFAULT_SOURCE = ("ADAMS handbook passenger-car set as shipped by CommonRoad "
                  "(commonroad-vehicle-models 3.0.2, parameters_tire.yaml; Althoff & "
                  "Wuersching 2020, Tab. 7), camber-free shifts dropped")

# Coefficients that must be > 0 (PKY1 must be < 0: the lateral force opposes the slip).
POSITIVE_COEFFICIENTS = ("FZ0", "PDX1", "PDY1", "PKX1", "PCX1", "PCY1")
FZ0_RANGE_N = (1.0, 1e6)
# Dynamics-only keys of the table (mm): free radius and relaxation length.
DYNAMICS_TIRE_RANGES_MM = {"unloaded_radius_mm": (50.0, 2000.0),
                           "relaxation_length_mm": (0.0, 5000.0)}
DYNAMICS_TIRE_KEYS = frozenset(DYNAMICS_TIRE_RANGES_MM)


def check_magic_formula(coefficients: Mapping | None, reader: Reader,
                        prefix: str = "magic_formula") -> dict[str, float]:
    """The checked coefficients of ``coefficients`` (upper-case MF names; the
    dynamics-only keys are checked too and left out). Errors name
    ``prefix.NAME`` in ``reader``'s file."""
    table = dict(coefficients or {})
    reader.keys(table, (*MF_KEYS, *DYNAMICS_TIRE_KEYS), prefix)
    for key, bounds in DYNAMICS_TIRE_RANGES_MM.items():
        reader.number(table, key, prefix, required=False, bounds=bounds)
    checked = {}
    for name in MF_KEYS:
        if name not in table:
            continue
        value = reader.number(table, name, prefix, positive=name in POSITIVE_COEFFICIENTS,
                              bounds=FZ0_RANGE_N if name == "FZ0" else None)
        if name == "PKY1" and value >= 0.0:
            reader.fail(join_key(prefix, name), "must be < 0 (ISO sign: the lateral force "
                        f"opposes the slip angle), got {value:g}")
        checked[name] = value
    return checked


def magic_formula_vector(coefficients: Mapping | None, *, source: str = "<tire>",
                         key: str = "magic_formula") -> np.ndarray:
    """Defaults overridden by ``coefficients`` (checked by
    :func:`check_magic_formula`), as the packed vector in :data:`MF_KEYS` order."""
    merged = {**DEFAULT_MAGIC_FORMULA, **check_magic_formula(coefficients, Reader(source), key)}
    return np.array([merged[k] for k in MF_KEYS])
