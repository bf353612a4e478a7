"""Geometry plausibility and vehicle-to-corner cross-checks.

Three kinds of check, with the thresholds below (stated in the README):

- :func:`check_corner` (at load time, an error): what cannot be a corner. A
  moving point of the upright or an arm's outer joint on the wrong side of the
  centreline (chassis points, such as an anti-roll-bar pivot or a centre
  rocker, may sit at or across it); a point more than the tire radius below the
  ground; a half-track beyond :data:`MAX_HALF_TRACK_MM`; and the template's
  own rules (:mod:`suspkit.suspension_types`): an arm's or link's outer joint
  (or a trailing arm's wheel center) inboard of all its chassis pivots
  (``outboard_of``), a line too far from vertical (``max_tilt_deg``: a
  McPherson strut axis more than 45 deg). The moving points checked are those
  the template puts on the wheel carrier, and the link ends attached to it.
- :func:`corner_warnings` / :func:`vehicle_warnings` (after the design point is
  solved): the implausible, one :class:`PlausibilityWarning` each: KPI beyond
  :data:`WARN_KPI_DEG`, caster beyond :data:`WARN_CASTER_DEG`, a spring, damper
  or bar motion ratio beyond :data:`WARN_MOTION_RATIO`, a roll-centre height
  outside +-:data:`WARN_ROLL_CENTER_MM`.
- :func:`check_vehicle_corners` (at load time, an error naming both values):
  the corners' wheel-centre x against ``wheelbase_mm``
  (:data:`WHEELBASE_TOLERANCE`), each axle's tire radius against its corner's
  (:data:`TIRE_RADIUS_TOLERANCE`), a steered front corner and the front ahead of
  the rear (corner files of one vehicle share its frame: x = 0 at the front axle).

Frame ISO 8855, mm, left corner (y > 0), as :mod:`suspkit.hardpoints`.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import TYPE_CHECKING

import numpy as np

from suspkit.errors import SuspkitInputError

if TYPE_CHECKING:
    from suspkit.hardpoints import Corner
    from suspkit.point import DesignPoint

MAX_HALF_TRACK_MM = 3000.0
WARN_KPI_DEG = 25.0
WARN_CASTER_DEG = 20.0
WARN_MOTION_RATIO = 3.0
WARN_ROLL_CENTER_MM = 1000.0
# (relative, absolute mm): a difference within the larger of the two is accepted
WHEELBASE_TOLERANCE = (0.02, 20.0)
TIRE_RADIUS_TOLERANCE = (0.05, 10.0)



@dataclass(frozen=True)
class PlausibilityWarning:
    """An implausible value: ``str()`` reads ``FILE: key: problem`` like an error."""

    source: str
    key: str
    message: str

    def __str__(self) -> str:
        return str(SuspkitInputError(self.message, source=self.source, key=self.key))


def _fail(corner: Corner, key: str, message: str):
    raise SuspkitInputError(message, source=corner.source, key=key)


def check_corner(corner: Corner) -> None:
    """Reject what cannot be a corner (module doc); ``corner`` on either side."""
    pts = {k: v * np.array([1.0, corner.y_sign, 1.0]) for k, v in corner.points.items()}
    center_y = float(corner.wheel_center_mm[1]) * corner.y_sign
    if center_y > MAX_HALF_TRACK_MM:
        _fail(corner, "wheel.center", f"half-track {center_y:g} mm is beyond "
              f"{MAX_HALF_TRACK_MM:g} mm: check the units")
    kind = corner.kind
    wheel = kind.wheel_body(corner.points, corner.steered)
    moving = [*(k for k, body in kind.carried if body == wheel),
              *(k for k, body in corner.attach.items() if body == wheel)]
    for key in dict.fromkeys(moving):
        if key in pts and pts[key][1] <= 0.0:
            _fail(corner, f"points.{key}", f"y = {pts[key][1]:g} mm is on the wrong side of "
                  "the centreline: the upright and the arms' outer joints of a left corner "
                  "have y > 0")
    floor = -corner.wheel_radius_mm
    for key, p in pts.items():
        if p[2] < floor:
            _fail(corner, f"points.{key}", f"z = {p[2]:g} mm is more than the tire radius "
                  f"({corner.wheel_radius_mm:g} mm) below the ground: check the units and "
                  "the frame (z = 0 on the ground)")
    pts["wheel_center"] = corner.wheel_center_mm * np.array([1.0, corner.y_sign, 1.0])
    for outer, pivots in kind.outboard_of:
        if outer in pts and all(k in pts for k in pivots):
            inner_y = min(pts[k][1] for k in pivots)
            if pts[outer][1] < inner_y:
                key = "wheel.center" if outer == "wheel_center" else f"points.{outer}"
                _fail(corner, key, f"y = {pts[outer][1]:g} mm is inboard of "
                      f"the arm's chassis pivots ({' and '.join(pivots)}, y >= {inner_y:g} mm)")
    for bottom, top, limit, name, what in kind.max_tilt_deg:
        axis = pts[top] - pts[bottom]
        tilt = math.degrees(math.acos(min(1.0, abs(axis[2]) / np.linalg.norm(axis))))
        if tilt > limit:
            _fail(corner, f"points.{top}", f"the {name} is {tilt:.1f} deg from vertical "
                  f"(more than {limit:g} deg): {what}")


def corner_warnings(corner: Corner, point: DesignPoint, *, source: str | None = None,
                    prefix: str = "") -> list[PlausibilityWarning]:
    """The implausible values of a solved design point (:func:`suspkit.sweep.design_point`
    of ``corner``); keys are the design-point names after ``prefix``."""
    return value_warnings(asdict(point), source or corner.source, prefix)


def value_warnings(values: dict[str, float | None], source: str, prefix: str = ""
                   ) -> list[PlausibilityWarning]:
    """The implausible ones of design-point values by name (``kpi_deg`` ...)."""
    checks = [("kpi_deg", WARN_KPI_DEG, "deg", "KPI"),
              ("caster_deg", WARN_CASTER_DEG, "deg", "caster"),
              ("spring_motion_ratio", WARN_MOTION_RATIO, "", "spring motion ratio"),
              ("damper_motion_ratio", WARN_MOTION_RATIO, "", "damper motion ratio"),
              ("arb_motion_ratio", WARN_MOTION_RATIO, "", "anti-roll-bar motion ratio"),
              ("roll_center_height_mm", WARN_ROLL_CENTER_MM, "mm", "roll-centre height")]
    warnings = []
    for key, limit, unit, what in checks:
        value = values.get(key)
        if value is not None and np.isfinite(value) and abs(value) > limit:
            warnings.append(PlausibilityWarning(
                source, f"{prefix}{key}", f"{what} {value:.4g}{' ' + unit if unit else ''} "
                f"is beyond +-{limit:g}{' ' + unit if unit else ''}: implausible geometry"))
    return warnings


# vehicle-file override -> the design-point value it replaces
_OVERRIDES = {"motion_ratio": "spring_motion_ratio", "damper_motion_ratio": "damper_motion_ratio",
              "roll_center_height_mm": "roll_center_height_mm"}


def vehicle_warnings(vehicle, points: dict[str, DesignPoint | None]
                     ) -> list[PlausibilityWarning]:
    """:func:`corner_warnings` of each axle's solved corner (``points``: the design
    chain's solve step, :func:`suspkit.design.kinematics.design_points`), and of the
    vehicle file's own overrides (``front.motion_ratio`` ...)."""
    warnings = []
    for axle in (vehicle.front, vehicle.rear):
        point = points[axle.name]
        if point is not None:
            warnings += corner_warnings(axle.corner, point, source=axle.corner.source)
        for key, point_key in _OVERRIDES.items():
            if key in axle.overrides:
                for warning in value_warnings({point_key: axle.overrides[key]},
                                              vehicle.source):
                    warnings.append(PlausibilityWarning(vehicle.source, f"{axle.name}.{key}",
                                                        warning.message))
    return warnings


def _within(a: float, b: float, tolerance: tuple[float, float]) -> tuple[bool, float]:
    allowed = max(tolerance[0] * max(abs(a), abs(b)), tolerance[1])
    return abs(a - b) <= allowed, allowed


def tire_radius_mismatch(tire_mm: float, wheel_mm: float) -> float | None:
    """None when a tire radius and a corner's or axle file's wheel radius (mm) agree
    within TIRE_RADIUS_TOLERANCE, else the allowed difference (mm)."""
    ok, allowed = _within(tire_mm, wheel_mm, TIRE_RADIUS_TOLERANCE)
    return None if ok else allowed


def check_vehicle_corners(*, source: str, wheelbase_mm: float,
                          corners: dict[str, Corner | None],
                          tire_radius_mm: dict[str, float],
                          axle_files: dict | None = None) -> None:
    """Cross-check a vehicle file against its corner files and axle files (module doc;
    ``axle_files``: :class:`suspkit.axle_file.AxleFile` or None by axle): errors name
    the vehicle file's key and both values."""

    def fail(key: str, message: str):
        raise SuspkitInputError(message, source=source, key=key)

    front, rear = corners.get("front"), corners.get("rear")
    if front is not None and not front.steered:
        fail("front.corner", f"{front.source} is not steered (steered = false): the front "
             "corner must be (the rear corner given as the front?)")
    for axle in corners:
        corner = corners[axle] or (axle_files or {}).get(axle)
        if corner is None:
            continue
        allowed = tire_radius_mismatch(tire_radius_mm[axle], corner.wheel_radius_mm)
        if allowed is not None:
            what = "corner" if corners[axle] is not None else "axle file"
            fail(f"{axle}.tire.radius_mm", f"{tire_radius_mm[axle]:g} mm, but the {what} "
                 f"{corner.source} has wheel.radius = {corner.wheel_radius_mm:g} mm "
                 f"(more than {allowed:g} mm apart)")
    if front is None or rear is None:
        return
    x_front = float(front.wheel_center_mm[0])
    x_rear = float(rear.wheel_center_mm[0])
    if x_front <= x_rear:
        fail("rear.corner", f"the rear corner's wheel center (x = {x_rear:g} mm, "
             f"{rear.source}) is not behind the front's (x = {x_front:g} mm, "
             f"{front.source}): front and rear swapped, or one corner used for both axles?")
    ok, allowed = _within(x_front - x_rear, wheelbase_mm, WHEELBASE_TOLERANCE)
    if not ok:
        fail("wheelbase_mm", f"{wheelbase_mm:g} mm, but the corners' wheel centers are "
             f"{x_front - x_rear:g} mm apart in x (front x = {x_front:g}, rear x = "
             f"{x_rear:g} mm; more than {allowed:g} mm from the wheelbase)")
