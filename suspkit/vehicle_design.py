"""``design(vehicle)``: a vehicle's whole design, the layer above the design chain
(:mod:`suspkit.design`) and the loads package (:mod:`suspkit.loads`).

The chain's understeer step takes each axle's lateral-force compliance steer as an
input; it is computed where compliance lives (:func:`suspkit.loads.steer.compliance_steer`:
the file's ``compliance_steer_deg_per_kN`` / ``_deg_per_kNm``, else the corner's
``[bushings]`` at design) and handed to the chain here, so neither package imports the
other. The design result carries it (``Understeer.compliance_steer``) to every reader:
the 14-DOF model's parameters and the load cases take it from there.
"""

from __future__ import annotations

from suspkit.design.chain import design as design_chain
from suspkit.design.results import VehicleDesign
from suspkit.loads.steer import compliance_steer
from suspkit.point import DesignPoint
from suspkit.vehicle import Vehicle


def design(vehicle: Vehicle, targets: dict | None = None, *, size: bool = True,
           points: dict[str, DesignPoint | None] | None = None) -> VehicleDesign:
    """The design chain of ``vehicle`` (:func:`suspkit.design.chain.design`: ``targets``,
    ``size`` and ``points`` as it takes them) with its axles' compliance steer."""
    return design_chain(vehicle, targets, size=size, points=points,
                        compliance=compliance_steer(vehicle))
