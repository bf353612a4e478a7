"""Study targets on the design chain's outputs (roll gradient, understeer
gradient, ride frequency, rollover threshold, ...): the study's vehicle file
with the candidate corner substituted on its axle, run through
:func:`suspkit.design.design` (analysis only, no sizing). This module is the
one adapter between a study and the design chain's result fields; a target
names one as ``SECTION.KEY`` (``front.ride_frequency_hz``,
``vehicle.roll_gradient_deg_per_g``), in the units its name says."""

from __future__ import annotations

from dataclasses import replace

from suspkit.design.chain import design
from suspkit.hardpoints import Corner
from suspkit.vehicle import Vehicle

SECTIONS = ("front", "rear", "vehicle")


def with_corner(vehicle: Vehicle, axle: str, corner: Corner) -> Vehicle:
    """The vehicle with ``corner`` as its ``axle``'s corner (kinematics
    re-solved from it; file overrides kept)."""
    return replace(vehicle, **{axle: replace(vehicle.axle(axle), corner=corner)})


def design_outputs(vehicle: Vehicle) -> dict[str, float]:
    """Every numeric design-chain output as ``SECTION.KEY`` -> value."""
    result = design(vehicle, size=False)
    out = {}
    for section in SECTIONS:
        for key, quantity in getattr(result, section).quantities().items():
            value = quantity.value
            if isinstance(value, int | float) and not isinstance(value, bool):
                out[f"{section}.{key}"] = float(value)
    return out
