"""An axle's lateral-force compliance steer at design: the one value the design chain's
understeer step takes as an input (:func:`compliance_steer`, handed to it by
:func:`suspkit.vehicle_design.design`) and the design result carries to the 14-DOF model.

ISO 8855 signs: steer + = left, lateral force Fy + = left, aligning moment Mz + =
left (counter-clockwise seen from above); per wheel (both wheels of an axle alike by
symmetry), deg per kN of the wheel's Fy at the contact point and per kN m of its Mz.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from suspkit.vehicle import Axle, Vehicle


@dataclass(frozen=True)
class ComplianceSteer:
    """One axle's compliance steer coefficients per wheel (module doc): steer per kN of
    lateral force (the mechanical trail included: the force acts at the contact point)
    and per kN m of aligning moment; ``source`` "file" (the vehicle file's
    ``compliance_steer_deg_per_kN`` / ``_deg_per_kNm``) or "bushings" (the corner's
    ``[bushings]`` at design, :func:`suspkit.loads.compliance.kc_at`)."""

    steer_per_lateral_deg_per_kN: float
    steer_per_aligning_deg_per_kNm: float
    source: str

    def wheel_deg_per_N(self, pneumatic_trail_m: float) -> float:
        """Steer (deg, + left) per N of the wheel's Fy with the tire's moment
        Mz = -t_p Fy (``pneumatic_trail_m`` t_p, m)."""
        return (self.steer_per_lateral_deg_per_kN
                - self.steer_per_aligning_deg_per_kNm * pneumatic_trail_m) / 1000.0

    def away_deg_per_N(self, pneumatic_trail_m: float) -> float:
        """The understeer term's E: steer away from the turn (deg) per N of the axle's
        lateral force (2 Fy)."""
        return -self.wheel_deg_per_N(pneumatic_trail_m) / 2.0


def axle_compliance_steer(axle: Axle) -> ComplianceSteer | None:
    """The compliance steer of a vehicle file's axle: its file keys where it gives
    either, else its corner's bushings at design (one linkage solve), else None (a
    rigid or absent corner: no compliance steer)."""
    force, moment = axle.compliance_steer_deg_per_kN, axle.compliance_steer_deg_per_kNm
    if force is not None or moment is not None:
        return ComplianceSteer(force or 0.0, moment or 0.0, "file")
    from suspkit.linkage import Linkage
    from suspkit.loads.bushings import compliances_of
    from suspkit.loads.compliance import kc_at

    corner = axle.corner
    if corner is None or compliances_of(corner).rigid:
        return None
    state = Linkage(corner).solve_path(0.0)[0]
    kc = kc_at(corner, state, compliances_of(corner))
    return ComplianceSteer(kc.steer_per_lateral_deg_per_kN, kc.steer_per_aligning_deg_per_kNm,
                           "bushings")


def compliance_steer(vehicle: Vehicle) -> tuple[ComplianceSteer | None, ComplianceSteer | None]:
    """(front, rear) :func:`axle_compliance_steer` of a vehicle: the design chain's
    ``compliance`` input."""
    return axle_compliance_steer(vehicle.front), axle_compliance_steer(vehicle.rear)
