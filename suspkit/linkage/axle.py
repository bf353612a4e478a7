"""An axle: a left corner and its mirror (or an edited right corner), solved
together. The only place that mirrors a corner for solving or pairs the two
sides' motions.

Inputs, ISO 8855 frame, body fixed, mm and deg:

- ``travel_left_mm`` / ``travel_right_mm``: each wheel center's z relative to
  design (+ = bump); ``rack_mm`` along +y, both sides of a steered axle;
- or ``heave_mm`` / ``roll_deg``: both wheels at the heave travel plus the
  opposite travel (left +s, right -s) that gives body roll ``roll_deg``
  (+ = left side up) relative to the ground line through both contact points.

Both return one :class:`AxleMotion`: the two corners' motions, the body roll
relative to the contact line, the roll center and the road-wheel angles.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from suspkit import metrics
from suspkit.errors import SuspkitInputError
from suspkit.hardpoints import Corner
from suspkit.linkage.motion import Motion, concatenate
from suspkit.linkage.solver import Linkage

ROLL_TOLERANCE_DEG = 1e-10
ROLL_ITERATIONS = 30
Progress = Callable[[int, int], None]


def contact_line_roll_deg(contact_left: np.ndarray, contact_right: np.ndarray) -> np.ndarray:
    """Body roll (deg, ISO: + = left side up) relative to the ground line through
    both contact points (N, 3 each), with the body fixed."""
    d = contact_left - contact_right
    return -np.degrees(np.arctan2(d[:, 2], d[:, 1]))


@dataclass(frozen=True, eq=False)
class AxleMotion:
    """Both corners of an axle over N states (ISO frame, mm, deg).

    ``roll_deg``: body roll relative to the contact line; ``roll_center_height_mm``
    / ``roll_center_lateral_mm``: the roll center's height above that line and
    its position along it from the contacts' midpoint (+ = left), NaN where the
    lines contact -> front-view IC are parallel (:func:`metrics.roll_center_mm`);
    on a mirror-symmetric state (``symmetric``) the lateral position is 0.
    ``road_wheel_*_deg``: + = steer left. A motion is also the warm start of
    the next solve of the same axle.
    """

    left: Motion
    right: Motion
    roll_deg: np.ndarray
    roll_center_height_mm: np.ndarray
    roll_center_lateral_mm: np.ndarray
    road_wheel_left_deg: np.ndarray
    road_wheel_right_deg: np.ndarray
    symmetric: bool = False

    @classmethod
    def of(cls, left: Motion, right: Motion, symmetric: bool = False) -> AxleMotion:
        contact_l, contact_r = left.points_mm["contact"], right.points_mm["contact"]
        lines = [(m.points_mm["contact"],
                  metrics.front_view_line(m.points_mm["contact"],
                                          m.velocity_per_travel["contact"]))
                 for m in (left, right)]
        height, lateral = metrics.roll_center_mm(*lines[0], *lines[1])
        if symmetric:
            lateral = np.where(np.isfinite(lateral), 0.0, lateral)  # on the centerline
        return cls(left=left, right=right, roll_deg=contact_line_roll_deg(contact_l, contact_r),
                   roll_center_height_mm=height, roll_center_lateral_mm=lateral,
                   road_wheel_left_deg=metrics.road_wheel_angle_deg(left.spin_axis,
                                                                    left.y_sign),
                   road_wheel_right_deg=metrics.road_wheel_angle_deg(right.spin_axis,
                                                                     right.y_sign),
                   symmetric=symmetric)

    def __len__(self) -> int:
        return len(self.left)

    @property
    def closure_residual_mm(self) -> np.ndarray:
        """The larger of the two corners' closure residuals, per state (mm)."""
        return np.maximum(self.left.residual_mm, self.right.residual_mm)

    @property
    def roll_center_mm(self) -> np.ndarray:
        """The roll center as a vehicle-frame point (N, 3) mm (NaN where
        undefined), x midway between the contact points."""
        a = self.left.points_mm["contact"]
        b = self.right.points_mm["contact"]
        u = (a[:, 1:] - b[:, 1:]) / np.linalg.norm(a[:, 1:] - b[:, 1:], axis=1, keepdims=True)
        normal = np.stack([-u[:, 1], u[:, 0]], axis=1)
        yz = (0.5 * (a[:, 1:] + b[:, 1:]) + self.roll_center_lateral_mm[:, None] * u
              + self.roll_center_height_mm[:, None] * normal)
        return np.column_stack([0.5 * (a[:, 0] + b[:, 0]), yz])


class Axle:
    """Two corners of one axle: ``corner`` (either side; its left version is
    used) and its mirror, or an explicit ``right`` corner (an edited copy).

    :meth:`solve` and :meth:`solve_heave_roll` are functions of their inputs
    and of the explicit warm start ``start`` (a previous :class:`AxleMotion` of
    this axle; None = the design pose).
    """

    def __init__(self, corner: Corner, right: Corner | None = None):
        self.left_corner = corner if corner.side == "left" else corner.mirrored()
        self.symmetric = right is None
        self._right_corner = right       # None: the mirror, made when first asked for
        self.left = Linkage(self.left_corner)

    @property
    def right_corner(self) -> Corner:
        """The right corner: the left one's mirror, or the explicit right corner."""
        if self._right_corner is None:
            self._right_corner = self.left_corner.mirrored()
        return self._right_corner

    def update_geometry(self, corner: Corner) -> None:
        """Take a mirror-symmetric axle of ``corner`` (either side; same structure
        as this axle's corner) in place, without rebuilding the Pinocchio
        models (:meth:`Linkage.update_geometry`)."""
        left = corner if corner.side == "left" else corner.mirrored()
        self.left.update_geometry(left)
        self.left_corner, self._right_corner, self.symmetric = left, None, True
        if "right" in self.__dict__:
            self.right.update_geometry(self.right_corner)

    @cached_property
    def right(self) -> Linkage:
        """The right corner's linkage (built when first needed: a symmetric
        parallel bump at rack 0 mirrors the left motion instead)."""
        return Linkage(self.right_corner)

    @property
    def half_track_mm(self) -> float:
        """Half the wheel-center track at design (mm)."""
        return abs(float(self.left_corner.wheel_center_mm[1]))

    def solve(self, travel_left_mm, travel_right_mm=None, rack_mm=0.0, *,
              start: AxleMotion | None = None, progress: Progress | None = None,
              chunk: int | None = None) -> AxleMotion:
        """Solve the states (travel_left[i], travel_right[i], rack[i]); the right
        travel defaults to the left (parallel bump). A mirror-symmetric axle in
        parallel bump at rack 0 from the design pose solves the left corner and
        mirrors it, walking outward from design (:meth:`Linkage.solve_path`).
        ``progress(done, total)`` is called after each ``chunk``
        states of each side."""
        travel_left = np.atleast_1d(np.asarray(travel_left_mm, dtype=float))
        parallel = travel_right_mm is None
        travel_right = travel_left if parallel else np.asarray(travel_right_mm, dtype=float)
        if (self.symmetric and start is None and np.all(np.asarray(rack_mm) == 0.0)
                and (parallel or np.array_equal(travel_left, travel_right))):
            left = self.left.solve_path(travel_left, rack_mm, outward=True)
            return AxleMotion.of(left, left.mirrored(), symmetric=True)
        sides = ((self.left, travel_left, None if start is None else start.left),
                 (self.right, travel_right, None if start is None else start.right))
        motions = []
        for part, (linkage, travel, begin) in enumerate(sides):
            if begin is not None and begin.continuation is None:
                begin = None   # a mirrored side was never solved: start at design
            motions.append(_solve_chunked(linkage, travel, rack_mm, begin, progress, chunk,
                                          part, len(sides)))
        return AxleMotion.of(*motions)

    def solve_heave_roll(self, heave_mm, roll_deg, rack_mm=0.0, *,
                         start: AxleMotion | None = None) -> AxleMotion:
        """Solve the states (heave[i], roll[i], rack[i]) in order: for each, the
        opposite travel s is found by Newton on the exact roll, with the slope
        from the contact points' motion, from the previous state's s (or the
        start's, or 0)."""
        heave, roll, rack = np.broadcast_arrays(
            np.atleast_1d(np.asarray(heave_mm, float)), np.atleast_1d(np.asarray(roll_deg, float)),
            np.atleast_1d(np.asarray(rack_mm, float)))
        s = 0.0
        m_l = m_r = None
        if start is not None:
            m_l, m_r = start.left, start.right
            s = 0.5 * float(m_l.travel_mm[-1] - m_r.travel_mm[-1])
            if m_r.continuation is None:
                m_r = None
        lefts, rights = [], []
        for heave_i, roll_i, rack_i in zip(heave.tolist(), roll.tolist(), rack.tolist(),
                                           strict=True):
            s, m_l, m_r = self._roll_state(heave_i, roll_i, rack_i, s, m_l, m_r)
            lefts.append(m_l)
            rights.append(m_r)
        return AxleMotion.of(concatenate(lefts), concatenate(rights))

    def _roll_state(self, heave_mm: float, roll_deg: float, rack_mm: float, s: float,
                    m_l: Motion | None, m_r: Motion | None) -> tuple[float, Motion, Motion]:
        """Opposite travel s (mm) giving ``roll_deg`` at the heave and rack
        travel, and the two solved one-state motions."""
        for _ in range(ROLL_ITERATIONS):
            m_l = self.left.solve_path(heave_mm + s, rack_mm, start=m_l)
            m_r = self.right.solve_path(heave_mm - s, rack_mm, start=m_r)
            c_l, c_r = m_l.points_mm["contact"], m_r.points_mm["contact"]
            err = float(contact_line_roll_deg(c_l, c_r)[0]) - roll_deg
            if abs(err) < ROLL_TOLERANCE_DEG:
                return s, m_l, m_r
            d = (c_l - c_r)[0]
            v_l, v_r = m_l.velocity_per_travel["contact"][0], m_r.velocity_per_travel["contact"][0]
            dz, dy = v_l[2] + v_r[2], v_l[1] + v_r[1]
            slope = -math.degrees((d[1] * dz - d[2] * dy) / (d[1] ** 2 + d[2] ** 2))
            s -= err / slope
        raise SuspkitInputError(f"cannot reach roll {roll_deg:+.3f} deg (roll iteration does "
                                "not converge)", source=self.left_corner.source, key="roll_deg")


def _solve_chunked(linkage: Linkage, travel: np.ndarray, rack, start: Motion | None,
                   progress: Progress | None, chunk: int | None, part: int,
                   parts: int) -> Motion:
    """One side's path, in chunks of ``chunk`` states when progress is reported."""
    if progress is None or chunk is None:
        return linkage.solve_path(travel, rack, start=start)
    travel, rack = np.broadcast_arrays(travel, np.asarray(rack, dtype=float))
    motions: list[Motion] = []
    n = len(travel)
    for first in range(0, n, chunk):
        start = linkage.solve_path(travel[first:first + chunk], rack[first:first + chunk],
                                   start=start)
        motions.append(start)
        progress(part * n + min(first + chunk, n), parts * n)
    return concatenate(motions)
