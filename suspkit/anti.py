"""Anti-dive, anti-lift and anti-squat percentages of a two-axle vehicle from
the side-view geometry of its corners (Milliken, Race Car Vehicle Dynamics,
ch. 17).

The side-view "anti" angle of a wheel is that of the line from the point where
the longitudinal force is reacted to the side-view instant center; with the
kinematic IC of the spec, tan(theta) is the side-view slope of that point's
path: dx/dz per unit bump. Outboard brakes and hub drive react at the contact
point (``side_view_slope_contact``); inboard (chassis-mounted) brakes or
drive through half-shafts react at the wheel center
(``side_view_slope_wheel_center``). 100 % means the longitudinal load transfer
is carried entirely by the links, with no pitch of the springs.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from suspkit.point import DesignPoint


def anti_dive_front_pct(slope_front: float, brake_share_front: float, cg_height_m: float,
                        wheelbase_m: float) -> float:
    """Front anti-dive in braking: + when the front contact point moves forward
    in bump (side-view IC behind and above it)."""
    return 100.0 * slope_front * brake_share_front * wheelbase_m / cg_height_m


def anti_lift_rear_pct(slope_rear: float, brake_share_rear: float, cg_height_m: float,
                       wheelbase_m: float) -> float:
    """Rear anti-lift in braking: + when the rear contact point moves rearward in bump."""
    return -100.0 * slope_rear * brake_share_rear * wheelbase_m / cg_height_m


def anti_squat_rear_pct(slope_rear: float, drive_share_rear: float, cg_height_m: float,
                        wheelbase_m: float) -> float:
    """Rear anti-squat under drive: + when the rear drive reaction point moves
    rearward in bump (side-view IC ahead of and above it)."""
    return -100.0 * slope_rear * drive_share_rear * wheelbase_m / cg_height_m


def anti_lift_front_pct(slope_front: float, drive_share_front: float, cg_height_m: float,
                        wheelbase_m: float) -> float:
    """Front anti-lift under drive (front- or all-wheel drive)."""
    return 100.0 * slope_front * drive_share_front * wheelbase_m / cg_height_m


def anti_geometry_pct(front_point: DesignPoint, rear_point: DesignPoint, *, cg_height_m: float,
                      wheelbase_m: float, brake_share_front: float, drive_share_front: float,
                      brake_share_rear: float, drive_share_rear: float,
                      inboard_brakes: bool = False, inboard_drive: bool = False) -> dict:
    """All four percentages from the two axles' design points
    (:func:`suspkit.sweep.design_point`)."""
    brake_key = "side_view_slope_wheel_center" if inboard_brakes else "side_view_slope_contact"
    drive_key = "side_view_slope_wheel_center" if inboard_drive else "side_view_slope_contact"
    geometry = {"cg_height_m": cg_height_m, "wheelbase_m": wheelbase_m}
    brake_front, brake_rear = getattr(front_point, brake_key), getattr(rear_point, brake_key)
    drive_front, drive_rear = getattr(front_point, drive_key), getattr(rear_point, drive_key)
    return {
        "anti_dive_front_pct": anti_dive_front_pct(brake_front, brake_share_front, **geometry),
        "anti_lift_rear_pct": anti_lift_rear_pct(brake_rear, brake_share_rear, **geometry),
        "anti_squat_rear_pct": anti_squat_rear_pct(drive_rear, drive_share_rear, **geometry),
        "anti_lift_front_pct": anti_lift_front_pct(drive_front, drive_share_front, **geometry),
    }
