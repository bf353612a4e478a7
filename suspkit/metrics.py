"""Suspension metrics as pure functions of positions and velocities.

All inputs are arrays over N states in the ISO vehicle frame (x forward, y
left, z up), lengths in mm; ``y_sign`` is +1 for a left corner and -1 for a
right one, so that "inboard" and "outboard" read the same on both sides.
Signs follow the interface contract (spec section 1):

- camber: - = top of the wheel toward the centerline;
- toe: + = toe-in (front of the wheel toward the centerline);
- road-wheel steer: + = steer left (positive yaw);
- caster: + = top of the steering axis rearward; KPI: + = top inboard;
- scrub radius: + = steering-axis ground point inboard of the contact point;
- mechanical trail: + = ground point ahead of the contact point;
- kingpin offset at the wheel: + = axis inboard of the wheel center;
- half-track change: + = contact point outboard;
- FVSA: + = front-view IC inboard of the contact point; SVSA: + = side-view IC
  behind the contact point; NaN (null) when the IC is at infinity;
- motion ratio: MR = -dL/ds, + when the link shortens in bump.
"""

from __future__ import annotations

import numpy as np

from suspkit.vector import cross, norm

#: A swing arm longer than this (mm) is reported as infinite (null).
INFINITE_SWING_ARM_MM = 1e7


def _inboard_y(y_sign: float) -> float:
    return -y_sign


def camber_toe_deg(spin_axis: np.ndarray, y_sign: float) -> tuple[np.ndarray, np.ndarray]:
    """Camber and toe (deg) from the unit outboard spin axis (N, 3)."""
    n = spin_axis * np.array([1.0, y_sign, 1.0])   # as if on the left
    camber = -np.degrees(np.arcsin(np.clip(n[:, 2], -1.0, 1.0)))
    toe = np.degrees(np.arctan2(n[:, 0], n[:, 1]))
    return camber, toe


def camber_toe_rates_deg_per_mm(spin_axis: np.ndarray, omega_per_travel: np.ndarray,
                                y_sign: float) -> tuple[np.ndarray, np.ndarray]:
    """Exact camber gain and toe change per mm of travel (deg/mm) from the
    upright's angular velocity per unit travel: dn/ds = w x n."""
    flip = np.array([1.0, y_sign, 1.0])
    n = spin_axis * flip
    dn = cross(omega_per_travel, spin_axis) * flip
    camber_rate = -dn[:, 2] / np.sqrt(np.clip(1.0 - n[:, 2] ** 2, 1e-300, None))
    toe_rate = (n[:, 1] * dn[:, 0] - n[:, 0] * dn[:, 1]) / (n[:, 0] ** 2 + n[:, 1] ** 2)
    return np.degrees(camber_rate), np.degrees(toe_rate)


def road_wheel_angle_deg(spin_axis: np.ndarray, y_sign: float) -> np.ndarray:
    """Road-wheel steer angle (deg, + = steer left) of each state."""
    _, toe = camber_toe_deg(spin_axis, y_sign)
    return -toe * y_sign


def steering_axis_metrics(bottom: np.ndarray, top: np.ndarray, contact: np.ndarray,
                          wheel_center: np.ndarray, y_sign: float) -> dict[str, np.ndarray]:
    """Caster, KPI (deg), scrub radius, mechanical trail and kingpin offset at
    the wheel (mm) of the steering axis bottom -> top. The ground plane is the
    horizontal plane through the contact point."""
    k = top - bottom
    inboard = _inboard_y(y_sign)
    caster = np.degrees(np.arctan2(-k[:, 0], k[:, 2]))
    kpi = np.degrees(np.arctan2(inboard * k[:, 1], k[:, 2]))
    ground = bottom + k * ((contact[:, 2] - bottom[:, 2]) / k[:, 2])[:, None]
    at_wheel = bottom + k * ((wheel_center[:, 2] - bottom[:, 2]) / k[:, 2])[:, None]
    return {
        "caster_deg": caster,
        "kpi_deg": kpi,
        "scrub_radius_mm": inboard * (ground[:, 1] - contact[:, 1]),
        "mechanical_trail_mm": ground[:, 0] - contact[:, 0],
        "kingpin_offset_wheel_mm": inboard * (at_wheel[:, 1] - wheel_center[:, 1]),
    }


def instant_centers_mm(contact: np.ndarray, v_contact: np.ndarray,
                       omega: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Kinematic front- and side-view instant centers (N, 3) from the velocity
    of the upright point at the contact (v) and the upright's angular velocity
    (w), both per unit travel: front-view IC = contact + (0, -v_z, v_y)/w_x,
    side-view IC = contact + (v_z, 0, -v_x)/w_y (spec section 3). Rows farther
    than ``INFINITE_SWING_ARM_MM`` from the contact (or with w = 0) are NaN."""
    zeros = np.zeros(len(contact))
    with np.errstate(divide="ignore", invalid="ignore"):
        front = contact + np.stack([zeros, -v_contact[:, 2], v_contact[:, 1]],
                                   axis=1) / omega[:, :1]
        side = contact + np.stack([v_contact[:, 2], zeros, -v_contact[:, 0]],
                                  axis=1) / omega[:, 1:2]
    for ic in (front, side):
        ic[~(norm(ic - contact, axis=1) < INFINITE_SWING_ARM_MM)] = np.nan
    return front, side


def swing_arms_mm(contact: np.ndarray, v_contact: np.ndarray, omega: np.ndarray,
                  y_sign: float) -> tuple[np.ndarray, np.ndarray]:
    """Kinematic swing-arm lengths (mm) of :func:`instant_centers_mm`: FVSA the
    IC's lateral offset from the contact point (+ = inboard), SVSA its
    longitudinal offset (+ = behind); NaN at infinity."""
    front, side = instant_centers_mm(contact, v_contact, omega)
    fvsa = _inboard_y(y_sign) * (front[:, 1] - contact[:, 1])
    svsa = -(side[:, 0] - contact[:, 0])
    return fvsa, svsa


def plane_construction_ic_mm(planes: list[tuple[np.ndarray, np.ndarray]],
                             x_mm: np.ndarray) -> np.ndarray:
    """Front-view instant center by the textbook drawing: where the two link
    planes, each given as (unit normal (N, 3), point on it (N, 3)), cut the
    transverse plane x = ``x_mm``; returns (N, 2) (y, z), NaN when the two
    traces are parallel. (The spec's kinematic IC is the reference; this is
    only the "plane construction" for comparison.)"""
    (n1, p1), (n2, p2) = planes
    d1 = np.einsum("ni,ni->n", n1, p1) - n1[:, 0] * x_mm
    d2 = np.einsum("ni,ni->n", n2, p2) - n2[:, 0] * x_mm
    det = n1[:, 1] * n2[:, 2] - n1[:, 2] * n2[:, 1]
    with np.errstate(divide="ignore", invalid="ignore"):
        y = (d1 * n2[:, 2] - d2 * n1[:, 2]) / det
        z = (n1[:, 1] * d2 - n2[:, 1] * d1) / det
    out = np.stack([y, z], axis=1)
    out[~(np.abs(det) > 1e-12)] = np.nan
    return out


def front_view_line(contact: np.ndarray, v_contact: np.ndarray) -> np.ndarray:
    """Direction (N, 2) in the (y, z) plane of the line contact -> front-view IC.

    The IC lies at contact + (-v_z, v_y)/w_x, so the line's direction is
    (-v_z, v_y) whatever w_x is: it stays defined when the IC is at infinity.
    """
    return np.stack([-v_contact[:, 2], v_contact[:, 1]], axis=1)


def roll_center_mm(contact_left: np.ndarray, dir_left: np.ndarray,
                   contact_right: np.ndarray, dir_right: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Roll center where the lines contact -> IC of the two sides cross.

    Returns (height above the ground line through both contact points, lateral
    position along that line from their midpoint, + = left), mm. Parallel lines
    give NaN, except when both run along the ground line (height 0, lateral NaN).
    """
    a = contact_left[:, 1:]
    b = contact_right[:, 1:]
    d1, d2 = dir_left, dir_right
    denom = d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]
    diff = b - a
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (diff[:, 0] * d2[:, 1] - diff[:, 1] * d2[:, 0]) / denom
    rc = a + t[:, None] * d1
    ground = a - b
    ground_unit = ground / norm(ground, axis=1, keepdims=True)  # toward left
    mid = 0.5 * (a + b)
    rel = rc - mid
    lateral = np.einsum("ni,ni->n", rel, ground_unit)
    height = ground_unit[:, 0] * rel[:, 1] - ground_unit[:, 1] * rel[:, 0]
    scale = norm(d1, axis=1)
    parallel = ~(np.abs(denom) > 1e-12 * scale * norm(d2, axis=1))
    # parallel lines through both contact points are the ground line itself: the
    # roll center lies on the ground (height 0) at no particular lateral position
    on_ground = parallel & (np.abs(diff[:, 0] * d1[:, 1] - diff[:, 1] * d1[:, 0])
                            <= 1e-9 * scale * norm(diff, axis=1))
    height[parallel] = np.where(on_ground[parallel], 0.0, np.nan)
    lateral[parallel] = np.nan
    return height, lateral


def link_length_and_ratio(inner: np.ndarray, outer: np.ndarray, v_inner: np.ndarray,
                          v_outer: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Length (mm) of a link and its motion ratio MR = -dL/ds (exact, from the
    end velocities per unit travel)."""
    d = outer - inner
    length = norm(d, axis=1)
    rate = np.einsum("ni,ni->n", d, v_outer - v_inner) / length
    return length, -rate


def _inner_outer_rad(left_deg: np.ndarray, right_deg: np.ndarray):
    """Inner and outer road-wheel angles (rad, positive) of a turn either way."""
    left, right = np.radians(left_deg), np.radians(right_deg)
    turning_left = left > 0
    inner = np.where(turning_left, left, -right)
    outer = np.where(turning_left, right, -left)
    return inner, outer


def ackermann_pct(left_deg: np.ndarray, right_deg: np.ndarray, track_mm: float,
                  wheelbase_mm: float) -> np.ndarray:
    """Percent Ackermann: (inner - outer) / (inner - outer_ideal) x 100, where
    outer_ideal is the outer angle of true Ackermann for the inner wheel's
    angle (cot outer - cot inner = track / wheelbase). NaN near straight ahead."""
    inner, outer = _inner_outer_rad(left_deg, right_deg)
    with np.errstate(divide="ignore", invalid="ignore"):
        outer_ideal = np.arctan(1.0 / (1.0 / np.tan(inner) + track_mm / wheelbase_mm))
        pct = 100.0 * (inner - outer) / (inner - outer_ideal)
    pct[np.abs(np.degrees(inner)) < 0.05] = np.nan
    return pct


def ackermann_mean_radius_pct(left_deg: np.ndarray, right_deg: np.ndarray, track_mm: float,
                              wheelbase_mm: float) -> np.ndarray:
    """Percent Ackermann by the mean-turning-radius method (seed 002 eq 3.5):
    each wheel's axis meets the rear-axle line at its own radius; the ideal
    angles are those of true Ackermann about the mean of the two radii, and
    % = (inner - outer) / (inner_ideal - outer_ideal) x 100. NaN near straight ahead."""
    inner, outer = _inner_outer_rad(left_deg, right_deg)
    half = 0.5 * track_mm
    with np.errstate(divide="ignore", invalid="ignore"):
        radius_inner = wheelbase_mm / np.tan(inner) + half
        radius_outer = wheelbase_mm / np.tan(outer) - half
        mean = 0.5 * (radius_inner + radius_outer)
        ideal = np.arctan(wheelbase_mm / (mean - half)) - np.arctan(wheelbase_mm / (mean + half))
        pct = 100.0 * (inner - outer) / ideal
    pct[np.abs(np.degrees(inner)) < 0.05] = np.nan
    return pct
