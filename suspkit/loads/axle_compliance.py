"""The compliance of a solid dependent axle on bushed links (K&C rig: both
wheel-center heights held), by the unit-load method on the main path's statics.

Each link of an axle file with a ``[bushings.<link>]`` table is bushed at both
ends; its axial force loads each end bushing radially, so the link is an axial
spring of rate ``radial / 2`` (the two bushings in series; the axial rate, along
the bushing's sleeve, takes no link force). A link without a table is rigid,
and so are the Watt rods and the joints; the parallel 4-link's equivalent upper
link (docs/axles.md) takes the sum of the two real upper links' rates (in
parallel). For a statically determinate mechanism (every solved type) the
small-displacement compliance between two loads a and b is

    G_ab = sum_i f_i(a) f_i(b) / k_i,

f_i(a) the axial force of link i under a unit load a, held by the wheel
heights (:meth:`~suspkit.loads.axle.AxleStatics.link_forces`, ``held =
"wheels"``): the virtual-work (Castigliano) form, symmetric by construction
(Maxwell-Betti).

Loads (:data:`LOADS`, on the axle at the wheel centers, ISO 8855 vehicle
frame, body fixed): Fx and Fy at the left wheel center, Fx and Fy at the right
one (N), and a moment Mz about +z (N mm); their conjugate displacements
(:data:`RESPONSES`): each wheel center's x and y motion (mm) and the axle's
yaw (rad, + nose left). ``matrix[r, c]`` = response r per unit load c (mm/N,
rad/N, rad/(N mm)).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from suspkit.errors import SuspkitInputError
from suspkit.linkage.dependent import DependentAxle
from suspkit.loads.axle import AxleStatics

LOADS = ("fx_left_N", "fy_left_N", "fx_right_N", "fy_right_N", "mz_Nmm")
RESPONSES = ("dx_left_mm", "dy_left_mm", "dx_right_mm", "dy_right_mm", "yaw_rad")


@dataclass(frozen=True, eq=False)
class AxleCompliance:
    """An axle's compliance at one state (module docstring): ``matrix`` (5, 5)
    over :data:`RESPONSES` x :data:`LOADS`; ``link_rates_N_per_mm`` the axial
    rate of each bushed link; ``lateral_mm_per_kN`` the wheel centers' mean
    lateral motion per kN of lateral force shared equally by the two wheel
    centers (+ = along the force); ``compliance_steer_deg_per_kN`` the axle's
    yaw under it (deg per kN of +Fy, + = nose left)."""

    travel_left_mm: float
    travel_right_mm: float
    link_rates_N_per_mm: dict[str, float]
    matrix: np.ndarray
    lateral_mm_per_kN: float
    compliance_steer_deg_per_kN: float


def link_rates_N_per_mm(axle: DependentAxle) -> dict[str, float]:
    """The axial rate of each bushed link of the mechanism (module docstring)."""
    template = axle.template
    rates: dict[str, float] = {}
    for link in axle.axle.links:
        if link.bushing_N_per_mm is None:
            continue
        rate = 0.5 * link.bushing_N_per_mm[0]
        name = link.name
        if name in template.replaced:                # the parallel 4-link's upper pair
            name = name.rsplit("_", 1)[0]
            rate += rates.get(name, 0.0)
        rates[name] = rate
    if not rates:
        raise SuspkitInputError("no bushed link: the compliance needs [bushings.<link>] "
                                "radial_N_per_mm / axial_N_per_mm", source=axle.axle.source,
                                key="bushings")
    return rates


def axle_compliance(axle: DependentAxle, travel_left_mm: float = 0.0,
                    travel_right_mm: float = 0.0, axial_split: str | float = "equal"
                    ) -> AxleCompliance:
    """:class:`AxleCompliance` of ``axle`` at the wheel-center travels (mm)."""
    rates = link_rates_N_per_mm(axle)
    motion = axle.solve(travel_left_mm, travel_right_mm)
    wrenches = np.zeros((len(LOADS), 6))
    for k, (side, axis) in enumerate((("left", 0), ("left", 1), ("right", 0), ("right", 1))):
        center = motion.points_mm[f"wc_{side}"][0]
        force = np.eye(3)[axis]
        wrenches[k] = [*force, *np.cross(center, force)]
    wrenches[4, 5] = 1.0
    names, forces = AxleStatics(axle, axial_split).link_forces(travel_left_mm, travel_right_mm,
                                                               wrenches, held="wheels")
    flex = np.array([1.0 / rates[n] if n in rates else 0.0 for n in names])
    matrix = forces @ (flex[:, None] * forces.T)
    shared = np.array([0.0, 0.5, 0.0, 0.5, 0.0])
    lateral = float(0.5 * (matrix[1] + matrix[3]) @ shared)
    steer = float(matrix[4] @ shared)
    return AxleCompliance(travel_left_mm=float(travel_left_mm),
                          travel_right_mm=float(travel_right_mm), link_rates_N_per_mm=rates,
                          matrix=matrix, lateral_mm_per_kN=1000.0 * lateral,
                          compliance_steer_deg_per_kN=1000.0 * math.degrees(steer))
