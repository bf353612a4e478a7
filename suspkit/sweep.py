"""Bump, roll, steer and bump x steer sweeps returning :class:`SweepTable`s with
the spec's column names (interface.md section 3), plus the design-point
summary the design calculations consume.

Per-wheel columns of two-sided sweeps (roll, steer, grid) carry ``_left`` /
``_right`` appended to the single-corner name (``camber_deg_left``); the steer
angles use the spec's own names ``road_wheel_left_deg`` / ``road_wheel_right_deg``.
The body is fixed in every sweep; travel is wheel-center z relative to design.
"""

from __future__ import annotations

import math

import numpy as np

from suspkit import metrics
from suspkit.errors import SuspkitInputError
from suspkit.hardpoints import Corner
from suspkit.linkage.axle import Axle, AxleMotion, Progress
from suspkit.linkage.motion import Motion, wheel_contact_point
from suspkit.linkage.solver import TOLERANCE_MM
from suspkit.point import DesignPoint
from suspkit.table import SweepTable
from suspkit.vector import cross, norm


def wheel_columns(motion: Motion, corner: Corner) -> dict[str, np.ndarray]:
    """Single-corner geometry columns of each state (spec names, no side suffix)."""
    pts, vel = motion.points_mm, motion.velocity_per_travel
    y_sign = motion.y_sign
    camber, toe = metrics.camber_toe_deg(motion.spin_axis, y_sign)
    bottom, top = steering_axis_line(motion, corner)
    camber_gain, toe_rate = metrics.camber_toe_rates_deg_per_mm(
        motion.spin_axis, motion.omega_per_travel["upright"], y_sign)
    cols = {"camber_deg": camber, "toe_deg": toe, "camber_gain_deg_per_mm": camber_gain,
            "bump_steer_deg_per_m": 1000.0 * toe_rate}
    cols.update(metrics.steering_axis_metrics(bottom, top, pts["contact"],
                                              pts["wheel_center"], y_sign))
    contact0 = _design_contact(corner)
    cols["half_track_change_mm"] = y_sign * (pts["contact"][:, 1] - contact0[1])
    cols["wheelbase_change_mm"] = pts["contact"][:, 0] - contact0[0]
    fvsa, svsa = metrics.swing_arms_mm(pts["contact"], vel["contact"],
                                       motion.omega_per_travel["upright"], y_sign)
    cols["fvsa_mm"] = fvsa
    cols["svsa_mm"] = svsa
    for link in ("spring", "damper"):
        length, ratio = metrics.link_length_and_ratio(
            pts[f"{link}_inner"], pts[f"{link}_outer"],
            vel[f"{link}_inner"], vel[f"{link}_outer"])
        cols[f"{link}_length_mm"] = length
        cols[f"{link}_motion_ratio"] = ratio
    cols["spring_motion_ratio_lbj"] = (cols["spring_motion_ratio"]
                                       / vel[corner.kind.lbj_point][:, 2])
    for column, body in corner.kind.angle_columns:
        # right-handed about the joint's axis on the left corner; the right corner
        # reports its mirror image, so both read the same in parallel bump
        cols[column] = y_sign * np.degrees(motion.joint_angle_rad[body])
    if corner.has_arb:
        lever = pts["arb_link_inner"] - pts["arb_pivot"]
        lever_mm = np.hypot(lever[:, 0], lever[:, 2])
        # rad/mm about the bar (+y). An angular velocity's y component is unchanged by the
        # y mirror, so the right corner needs no y_sign: in parallel bump both bar arms
        # turn the same way and both sides read the same MR (the design value's sign)
        rate = motion.omega_per_travel["arb_arm"][:, 1]
        cols["arb_rotation_deg_per_mm"] = np.degrees(rate)
        cols["arb_motion_ratio"] = rate * lever_mm
    cols["closure_residual_mm"] = motion.residual_mm
    return cols


def steering_axis_line(motion: Motion, corner: Corner) -> tuple[np.ndarray, np.ndarray]:
    """Two points (N, 3) mm, lower then upper, on the steering axis of each state.
    Where the template names a physical kingpin (ball joints, a strut top) its
    two points: the line the twist definition gives there (within 1e-12 deg / mm
    on every shipped corner, tests/test_templates.py), without computing it.
    Else the motion's zero-pitch axis (:func:`suspkit.linkage.motion.steering_axes`,
    one point 1 m above the other along it; Jets for a motion of Jets); NaN where
    there is none (a trailing arm without toe link)."""
    if corner.kind.kingpin is not None:
        bottom, top = corner.kind.kingpin
        return motion.points_mm[bottom], motion.points_mm[top]
    axis = motion.steering_axis_mm
    if axis is not None:
        point, direction = axis
        return point, point + _AXIS_SPAN_MM * direction
    nan = np.full((len(motion.travel_mm), 3), np.nan)
    return nan, nan


_AXIS_SPAN_MM = 1000.0


def _design_contact(corner: Corner) -> np.ndarray:
    """Contact point at design (mm)."""
    return wheel_contact_point(corner.wheel_center_mm[None], corner.spin_axis_design()[None],
                               corner.wheel_radius_mm)[0]


def _mirror_rows(points: np.ndarray) -> np.ndarray:
    return points * np.array([1.0, -1.0, 1.0])


def _pinocchio_version() -> str:
    """Pinocchio's version from its distribution's metadata (importing it takes
    about 0.25 s and the solve does not need it), else from the module."""
    from importlib.metadata import PackageNotFoundError, version

    for name in ("pin", "pinocchio"):
        try:
            return version(name)
        except PackageNotFoundError:
            pass
    import pinocchio

    return pinocchio.__version__


def _meta(corner: Corner, sweep: str, **inputs) -> dict:
    return {
        "sweep": sweep, "file": corner.source, "name": corner.name, "type": corner.type,
        "frame": "ISO 8855 vehicle frame (x forward, y left, z up), body fixed",
        "units": "mm, deg", "travel": "wheel-center z relative to design, + = bump",
        "instant_centers": "kinematic (upright instantaneous motion, spec section 3)",
        "solver": f"Pinocchio {_pinocchio_version()} closed loop, Newton to "
                  f"{TOLERANCE_MM:g} mm, exact tangents",
        **inputs,
    }


def _check_range(values, key: str, corner: Corner) -> np.ndarray:
    arr = np.atleast_1d(np.asarray(values, dtype=float))
    if arr.size == 0 or not np.all(np.isfinite(arr)):
        raise SuspkitInputError("must be one or more finite numbers",
                                source=corner.source, key=key)
    return arr


def bump_sweep(corner: Corner, travel_mm, rack_mm: float = 0.0) -> SweepTable:
    """Parallel wheel travel: both wheels at the same travel, body fixed.

    At rack 0 the axle solves the left corner and mirrors it (exact); with a
    rack offset the right corner is solved too.
    """
    travel = _check_range(travel_mm, "travel_mm", corner)
    axle = Axle(corner)
    cols = {"travel_mm": travel}
    cols.update(bump_columns(axle.left_corner, axle.solve(travel, rack_mm=rack_mm)))
    return SweepTable("bump", _ordered(cols), _meta(corner, "bump", rack_mm=rack_mm))


def bump_columns(left_corner: Corner, motion: AxleMotion) -> dict[str, np.ndarray]:
    """The left wheel's columns of a parallel-travel axle motion, with the roll
    center (and the plane-construction one of a symmetric motion). Pure numpy
    on the motion's arrays, so a motion of Jets (suspkit.study) gives each
    column's derivative."""
    cols = wheel_columns(motion.left, left_corner)
    cols["roll_center_height_mm"] = motion.roll_center_height_mm
    cols["roll_center_lateral_mm"] = motion.roll_center_lateral_mm
    if motion.symmetric:
        cols["roll_center_height_planes_mm"] = _plane_construction_rc_height(left_corner,
                                                                             motion.left)
    return cols


def _plane_construction_rc_height(corner: Corner, motion: Motion) -> np.ndarray:
    """Roll-center height of a symmetric bump state by the textbook drawing: the
    front-view IC where the template's two link planes (``roll_planes``: an
    arm's pivot axis + ball joint, or for a strut the plane through the top
    mount normal to the strut axis) cut the contact point's transverse plane.
    Named as such in the table (``roll_center_height_planes_mm``); the kinematic
    one is the reference. NaN for a template without the drawing."""
    pts = motion.points_mm
    contact = pts["contact"]
    if corner.kind.roll_planes is None:
        return np.full(len(contact), np.nan)

    def plane(points: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray]:
        if len(points) == 2:                  # normal to bottom -> top, through top
            bottom, top = points
            axis = pts[top] - pts[bottom]
            return axis / norm(axis, axis=1, keepdims=True), pts[top]
        front, rear, ball = points
        normal = cross(pts[front] - pts[rear], pts[ball] - pts[rear])
        return normal / norm(normal, axis=1, keepdims=True), pts[rear]

    lower, upper = (plane(p.points) for p in corner.kind.roll_planes)
    ic = metrics.plane_construction_ic_mm([lower, upper], contact[:, 0])
    # traces parallel: the IC is at infinity along them, the line runs their way
    trace = np.stack([-lower[0][:, 2], lower[0][:, 1]], axis=1)
    line = np.where(np.isfinite(ic), ic - contact[:, 1:], trace)
    height, _ = metrics.roll_center_mm(contact, line, _mirror_rows(contact),
                                       line * np.array([-1.0, 1.0]))
    return height


_ORDER = ("travel_mm", "camber_deg", "toe_deg", "caster_deg", "kpi_deg", "scrub_radius_mm",
          "mechanical_trail_mm", "kingpin_offset_wheel_mm", "half_track_change_mm",
          "wheelbase_change_mm", "roll_center_height_mm", "roll_center_lateral_mm", "fvsa_mm",
          "svsa_mm", "spring_length_mm", "spring_motion_ratio", "damper_motion_ratio",
          "closure_residual_mm")


def _ordered(cols: dict) -> dict:
    first = {k: cols[k] for k in _ORDER if k in cols}
    return {**first, **{k: v for k, v in cols.items() if k not in first}}


def _sided(cols: dict, suffix: str) -> dict:
    return {f"{k}_{suffix}": v for k, v in cols.items()}


def roll_sweep(corner: Corner, roll_deg) -> SweepTable:
    """Opposite wheel travel (left +s, right -s) at the requested body roll
    angles; s is found for each roll angle by Newton on the exact roll."""
    rolls = _check_range(roll_deg, "roll_deg", corner)
    axle = Axle(corner)
    return SweepTable("roll", _roll_columns(axle, axle.solve_heave_roll(0.0, rolls)),
                      _meta(corner, "roll"))


def _roll_columns(axle: Axle, motion: AxleMotion) -> dict[str, np.ndarray]:
    m_l, m_r = motion.left, motion.right
    cols = {"roll_deg": motion.roll_deg, "travel_mm_left": m_l.travel_mm,
            "travel_mm_right": m_r.travel_mm,
            "roll_center_height_mm": motion.roll_center_height_mm,
            "roll_center_lateral_mm": motion.roll_center_lateral_mm}
    for side_motion, side_corner, suffix in ((m_l, axle.left_corner, "left"),
                                             (m_r, axle.right_corner, "right")):
        wheel = wheel_columns(side_motion, side_corner)
        wheel["camber_ground_deg"] = camber_to_ground_deg(side_motion.spin_axis,
                                                          cols["roll_deg"], side_motion.y_sign)
        wheel["road_wheel_deg"] = metrics.road_wheel_angle_deg(side_motion.spin_axis,
                                                               side_motion.y_sign)
        cols.update(_sided(wheel, suffix))
    cols["closure_residual_mm"] = motion.closure_residual_mm
    return cols


def camber_to_ground_deg(spin_axis: np.ndarray, roll_deg: np.ndarray, y_sign: float
                         ) -> np.ndarray:
    """Camber relative to the ground of a wheel on a body rolled by ``roll_deg``
    (ISO), from its spin axis in body axes (N, 3)."""
    phi = np.radians(roll_deg)
    c, s = np.cos(phi), np.sin(phi)
    rotated = np.stack([spin_axis[:, 0], c * spin_axis[:, 1] - s * spin_axis[:, 2],
                        s * spin_axis[:, 1] + c * spin_axis[:, 2]], axis=1)
    return metrics.camber_toe_deg(rotated, y_sign)[0]


def steer_sweep(corner: Corner, rack_mm, travel_mm: float = 0.0,
                wheelbase_mm: float | None = None) -> SweepTable:
    """Rack travel at a fixed wheel travel, both wheels. Ackermann % needs the
    wheelbase (mm); without it the column is left out."""
    racks = _check_range(rack_mm, "rack_mm", corner)
    if not corner.steered:
        raise SuspkitInputError("corner is not steered (steered = false): no steer sweep",
                                source=corner.source, key="steered")
    return _steer_table(corner, np.full(len(racks), float(travel_mm)), racks, wheelbase_mm,
                        "steer")


def grid_sweep(corner: Corner, travel_mm, rack_mm, wheelbase_mm: float | None = None,
               progress: Progress | None = None) -> SweepTable:
    """Every combination of travel and rack (rows: travel-major, rack
    snaking so each step is short), both wheels."""
    travels = _check_range(travel_mm, "travel_mm", corner)
    racks = _check_range(rack_mm, "rack_mm", corner)
    if not corner.steered:
        raise SuspkitInputError("corner is not steered (steered = false): no steer grid",
                                source=corner.source, key="steered")
    t_rows, r_rows = [], []
    for i, t in enumerate(travels):
        row_racks = racks if i % 2 == 0 else racks[::-1]
        t_rows.append(np.full(len(racks), t))
        r_rows.append(row_racks)
    return _steer_table(corner, np.concatenate(t_rows), np.concatenate(r_rows), wheelbase_mm,
                        "grid", progress=progress, chunk=len(racks))


def _steer_table(corner: Corner, travel: np.ndarray, rack: np.ndarray,
                 wheelbase_mm: float | None, name: str, progress: Progress | None = None,
                 chunk: int | None = None) -> SweepTable:
    if wheelbase_mm is not None and not (wheelbase_mm > 0 and math.isfinite(wheelbase_mm)):
        raise SuspkitInputError(f"must be a positive length, got {wheelbase_mm}",
                                source=corner.source, key="wheelbase_mm")
    axle = Axle(corner)
    motion = axle.solve(travel, rack_mm=rack, progress=progress, chunk=chunk)
    cols = steer_columns(axle.left_corner, axle.right_corner, motion, wheelbase_mm)
    meta = _meta(corner, name, wheelbase_mm=wheelbase_mm)
    return SweepTable(name, cols, meta)


def steer_columns(left_corner: Corner, right_corner: Corner, motion: AxleMotion,
                  wheelbase_mm: float | None) -> dict[str, np.ndarray]:
    """Both wheels' columns of a steered axle motion, road-wheel angles and (with
    the wheelbase, mm) Ackermann %. Pure numpy on the motion's arrays."""
    cols = {"travel_mm": motion.left.travel_mm, "rack_mm": motion.left.rack_mm,
            "road_wheel_left_deg": motion.road_wheel_left_deg,
            "road_wheel_right_deg": motion.road_wheel_right_deg}
    if wheelbase_mm is not None:
        track = 2.0 * abs(_design_contact(left_corner)[1])
        angles = (cols["road_wheel_left_deg"], cols["road_wheel_right_deg"], track, wheelbase_mm)
        cols["ackermann_pct"] = metrics.ackermann_pct(*angles)
        cols["ackermann_mean_radius_pct"] = metrics.ackermann_mean_radius_pct(*angles)
    cols["roll_center_height_mm"] = motion.roll_center_height_mm
    cols["roll_center_lateral_mm"] = motion.roll_center_lateral_mm
    for side_motion, side_corner, suffix in ((motion.left, left_corner, "left"),
                                             (motion.right, right_corner, "right")):
        cols.update(_sided(wheel_columns(side_motion, side_corner), suffix))
    cols["closure_residual_mm"] = motion.closure_residual_mm
    return cols


def design_point(corner: Corner) -> DesignPoint:
    """Static (design-position) values the design calculations need, from the
    solved kinematics: track, roll-center height, motion ratios (per wheel-center
    travel, and the spring's against lower-ball-joint travel), roll camber and
    roll steer (per degree of body roll, camber relative to the ground), camber
    gain and bump steer at design (exact), and the side-view slopes dx/dz of the contact
    point and the wheel center that set anti-dive / anti-squat: a
    :class:`~suspkit.point.DesignPoint`, lengths mm, angles deg."""
    axle = Axle(corner)
    left = axle.left_corner
    bump = bump_columns(left, axle.solve([-0.5, 0.0, 0.5]))
    roll = _roll_columns(axle, axle.solve_heave_roll(0.0, [-0.5, 0.0, 0.5]))
    mid = 1
    contact = _design_contact(left)

    def slope(table: dict, col: str, x: str) -> float:
        return float((table[col][2] - table[col][0]) / (table[x][2] - table[x][0]))

    road_slope = 0.5 * (slope(roll, "road_wheel_deg_left", "roll_deg")
                        + slope(roll, "road_wheel_deg_right", "roll_deg"))
    at_design = axle.left.solve_path(0.0).velocity_per_travel
    return DesignPoint(
        track_mm=2.0 * abs(contact[1]),
        half_track_mm=abs(contact[1]),
        wheel_center_x_mm=float(left.wheel_center_mm[0]),
        roll_center_height_mm=float(bump["roll_center_height_mm"][mid]),
        spring_motion_ratio=float(bump["spring_motion_ratio"][mid]),
        damper_motion_ratio=float(bump["damper_motion_ratio"][mid]),
        spring_motion_ratio_lbj=float(bump["spring_motion_ratio_lbj"][mid]),
        arb_motion_ratio=float(bump["arb_motion_ratio"][mid]) if left.has_arb else None,
        camber_gain_deg_per_mm=float(bump["camber_gain_deg_per_mm"][mid]),
        bump_steer_deg_per_m=float(bump["bump_steer_deg_per_m"][mid]),
        roll_camber_deg_per_deg=slope(roll, "camber_ground_deg_left", "roll_deg"),
        roll_steer_deg_per_deg=road_slope,
        camber_deg=float(bump["camber_deg"][mid]),
        toe_deg=float(bump["toe_deg"][mid]),
        caster_deg=float(bump["caster_deg"][mid]),
        kpi_deg=float(bump["kpi_deg"][mid]),
        scrub_radius_mm=float(bump["scrub_radius_mm"][mid]),
        mechanical_trail_mm=float(bump["mechanical_trail_mm"][mid]),
        fvsa_mm=float(bump["fvsa_mm"][mid]),
        svsa_mm=float(bump["svsa_mm"][mid]),
        side_view_slope_contact=_side_view_slope(at_design["contact"]),
        side_view_slope_wheel_center=_side_view_slope(at_design["wheel_center"]),
    )


def _side_view_slope(velocity_per_travel: np.ndarray) -> float:
    """Forward motion per unit bump of a wheel point in side view, dx/dz (+ = the
    point moves forward as it rises): tan of the side-view anti angle."""
    v = velocity_per_travel[0]
    return float(v[0] / v[2])
