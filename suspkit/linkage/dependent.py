"""TEMPORARY stand-in: replaced by the main-path solve at merge.

A dependent axle's kinematic values at design, as the vehicle models take them,
from an axle file (:mod:`suspkit.axle_file`). Until the main-path (Pinocchio)
solve of dependent axles lands, the values come from the independent reference
(:func:`suspkit.reference_axle.heavy_axle_values`, :func:`~suspkit.reference_axle.axle_motion`).
The dataclass and the signature of :func:`axle_roll_values` are the interface the
design chain and the models call; only the body of the function changes.

Frame ISO 8855 vehicle frame (body-fixed), mm and degrees.
"""

from __future__ import annotations

from dataclasses import dataclass

from suspkit.axle_file import AxleFile


@dataclass(frozen=True)
class AxleRollValues:
    """One dependent axle at design. ``roll_center_height_mm``: the kinematic roll
    center above the ground (wheel-center z minus the wheel radius);
    ``roll_steer_deg_per_deg``: axle yaw (+ nose left, ISO) per degree of body roll
    (ISO, + = right side down) relative to the axle; ``roll_camber_deg_per_deg``: the
    left wheel's camber relative to the road per degree of body roll (0 for a rigid
    beam: its wheels keep their camber to the road); ``spring_motion_ratio``: spring
    compression per mm of that wheel's travel, the other held (per side, the mean of
    the two); ``track_mm``: between the wheel centers."""

    roll_center_height_mm: float
    roll_steer_deg_per_deg: float
    roll_camber_deg_per_deg: float
    spring_motion_ratio: float
    track_mm: float


def axle_roll_values(axle: AxleFile) -> AxleRollValues:
    """TEMPORARY stand-in: replaced by the main-path solve at merge.

    The design values of ``axle`` (see :class:`AxleRollValues`) from the independent
    reference: roll center and roll steer of :func:`~suspkit.reference_axle.heavy_axle_values`,
    the spring motion ratio of :func:`~suspkit.reference_axle.axle_motion` at design (mean
    of the sides), roll camber 0 (the reference's solid types are rigid beams; a twist
    beam or leaf spring is refused by the reference with its one-line error), the track
    between the wheel centers."""
    from suspkit.reference_axle import axle_motion, heavy_axle_values

    motion = axle_motion(axle, [0.0], [0.0])
    values = heavy_axle_values(axle)
    return AxleRollValues(
        roll_center_height_mm=values["roll_center_height_mm"],
        roll_steer_deg_per_deg=values["roll_steer_deg_per_deg"],
        roll_camber_deg_per_deg=0.0,
        spring_motion_ratio=float(0.5 * (motion.spring_mr_left[0] + motion.spring_mr_right[0])),
        track_mm=axle.track_mm)
