"""The static (design-position) values of one corner from its solved
kinematics: :class:`DesignPoint`, what :func:`suspkit.sweep.design_point`
returns and the design chain, ``suspkit validate`` and the sweep report read.

ISO 8855 frame, left corner; lengths mm, angles deg, signs as the sweep
columns of the same name (interface.md section 3).
"""

from __future__ import annotations

from suspkit.fields import registered, spec


@registered
class DesignPoint:
    """A corner at design. Motion ratios are per wheel-center travel (the
    ``_lbj`` one per lower-ball-joint travel), MR = -dL/ds (+ when the unit
    shortens in bump). Roll camber is the left wheel's camber to the ground
    per degree of body roll (ISO roll, + = left side up), roll steer the mean
    road-wheel steer (+ = left) of both wheels per degree of roll. The
    side-view slopes dx/dz of the contact point and the wheel center (+ = the
    point moves forward as it rises) set anti-dive / anti-squat."""

    track_mm: float = spec("track", description="between contact points", digits=1)
    half_track_mm: float = spec("half-track", description="centerline to contact point", digits=1)
    wheel_center_x_mm: float = spec("wheel-center x", "ISO x, + = forward", digits=1)
    roll_center_height_mm: float = spec()
    spring_motion_ratio: float = spec()
    damper_motion_ratio: float = spec()
    spring_motion_ratio_lbj: float = spec()
    arb_motion_ratio: float | None = spec()
    camber_gain_deg_per_mm: float = spec("camber gain", description="d camber / d travel, bump")
    bump_steer_deg_per_m: float = spec(
        "bump steer", "d toe / d travel, + = toe-in in bump", digits=3)
    roll_camber_deg_per_deg: float = spec(
        "roll camber", description="camber to ground per body roll")
    roll_steer_deg_per_deg: float = spec("roll steer", "road-wheel steer (+ = left) per body roll")
    camber_deg: float = spec()
    toe_deg: float = spec()
    caster_deg: float = spec()
    kpi_deg: float = spec()
    scrub_radius_mm: float = spec()
    mechanical_trail_mm: float = spec()
    fvsa_mm: float = spec()
    svsa_mm: float = spec()
    side_view_slope_contact: float = spec(
        "side-view slope, contact point", "dx/dz, + = moves forward in bump")
    side_view_slope_wheel_center: float = spec(
        "side-view slope, wheel center", "dx/dz, + = moves forward in bump")
