"""The viewer's model of an axle: solve both corners for a slider state and
compute the live readouts. No viser here.

An axle is a left corner and its mirror (or an edited copy of it). A viewer
state is (bump travel, roll angle, rack travel):

- bump: both wheels at the same travel ``travel_mm`` (+ = bump);
- roll: body roll ``roll_deg`` (ISO sign: + = left side up) relative to the
  line through both contact points, made by opposite travel ``+s`` left and
  ``-s`` right on top of the bump travel (so left bump gives negative roll);
- rack: ``rack_mm`` along +y, both sides of a steered axle.

Frame ISO 8855, mm and degrees; metrics and signs are those of
:mod:`suspkit.metrics` (spec section 1).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from suspkit import metrics
from suspkit.errors import SuspkitInputError
from suspkit.file_kinds import is_vehicle_table
from suspkit.hardpoints import Corner, corner_from_dict, read_toml
from suspkit.linkage import Axle, AxleMotion, Motion, State
from suspkit.sweep import camber_to_ground_deg, wheel_columns
from suspkit.vehicle import vehicle_from_dict
from suspkit.web.scene import Scene, axle_scene, concat


def corner_readouts(corner: Corner, motion: Motion,
                    roll_deg: float) -> tuple[State, dict]:
    """One solved state of ``corner`` as a :class:`State` and its single-wheel sweep
    columns (spec names, floats), plus ``camber_ground_deg``: the camber
    relative to the ground with the body rolled by ``roll_deg`` (ISO: + = left up)."""
    columns = wheel_columns(motion, corner)
    columns["camber_ground_deg"] = camber_to_ground_deg(motion.spin_axis,
                                                        np.array([roll_deg]), motion.y_sign)
    return motion[0], {k: float(v[0]) for k, v in columns.items()}


@dataclass(frozen=True)
class AxleState:
    """Both corners at one viewer state, their front-view ICs, the roll center
    (as a point in the vehicle frame and as height/lateral position relative to
    the ground line through both contacts) and the readouts. ``motion`` is the
    solved one-state axle motion (the warm start of the next solve)."""

    travel_mm: float
    roll_deg: float
    rack_mm: float
    left: State
    right: State
    ic_left_mm: np.ndarray
    ic_right_mm: np.ndarray
    rc_mm: np.ndarray
    readouts: dict[str, float]
    motion: AxleMotion

    @property
    def slider_values(self) -> tuple[float, float, float]:
        """(travel_mm, roll_deg, rack_mm) of this state."""
        return self.travel_mm, self.roll_deg, self.rack_mm

    @property
    def wheel_centers_mm(self) -> np.ndarray:
        """(2, 3) mm: the left and the right wheel center."""
        return np.array([self.left.points_mm["wheel_center"], self.right.points_mm["wheel_center"]])


def front_view_ic_mm(motion: Motion) -> np.ndarray:
    """Front-view instant center (3,) mm of a one-state motion, NaN at infinity
    (spec section 3)."""
    ic, _ = metrics.instant_centers_mm(motion.points_mm["contact"],
                                       motion.velocity_per_travel["contact"],
                                       motion.omega_per_travel["upright"])
    return ic[0]


class AxleModel:
    """Solves an axle for viewer states, each warm-started from the last one."""

    def __init__(self, left: Corner, name: str = "axle", right: Corner | None = None):
        self.name = name
        self.axle = Axle(left, right)
        self.left_corner, self.right_corner = self.axle.left_corner, self.axle.right_corner
        self.half_track_mm = self.axle.half_track_mm
        self._last: AxleMotion | None = None

    def solve(self, travel_mm: float = 0.0, roll_deg: float = 0.0,
              rack_mm: float = 0.0) -> AxleState:
        """Solve both sides from the last solved state; a roll is met by
        opposite travel on top of the bump travel
        (:meth:`suspkit.linkage.Axle.solve_heave_roll`). Raises ``LinkageLockupError``."""
        rack = rack_mm if self.left_corner.steered else 0.0
        if roll_deg == 0.0:
            motion = self.axle.solve(travel_mm, rack_mm=rack, start=self._last)
        else:
            motion = self.axle.solve_heave_roll(travel_mm, roll_deg, rack, start=self._last)
        self._last = motion
        m_l, m_r = motion.left, motion.right
        left, cols_l = corner_readouts(self.left_corner, m_l, roll_deg)
        right, cols_r = corner_readouts(self.right_corner, m_r, roll_deg)
        readouts = {f"{k}_left": v for k, v in cols_l.items()}
        readouts.update({f"{k}_right": v for k, v in cols_r.items()})
        readouts["roll_center_height_mm"] = float(motion.roll_center_height_mm[0])
        readouts["roll_center_lateral_mm"] = float(motion.roll_center_lateral_mm[0])
        readouts["closure_residual_mm"] = float(motion.closure_residual_mm[0])
        return AxleState(travel_mm=travel_mm, roll_deg=roll_deg, rack_mm=rack, left=left,
                         right=right, ic_left_mm=front_view_ic_mm(m_l),
                         ic_right_mm=front_view_ic_mm(m_r), rc_mm=motion.roll_center_mm[0],
                         readouts=readouts, motion=motion)

    def scene(self, state: AxleState) -> Scene:
        """The drawable scene of ``state`` (names under ``self.name``)."""
        return axle_scene(self.left_corner, state.left, self.right_corner, state.right,
                          prefix=self.name, ic_left_mm=state.ic_left_mm,
                          ic_right_mm=state.ic_right_mm, rc_mm=state.rc_mm)


@dataclass(frozen=True)
class DependentAxleState:
    """A dependent axle at one viewer state (bump ``travel_mm``, body roll
    ``roll_deg`` relative to the line through the wheel centers, ISO + left up):
    the one-state main-path ``motion`` and its sweep columns as ``readouts``
    (:func:`suspkit.axle_sweep.axle_columns`, floats). ``rack_mm`` is 0: no
    axle type is steered."""

    travel_mm: float
    roll_deg: float
    motion: object
    readouts: dict[str, float]
    rack_mm: float = 0.0

    @property
    def slider_values(self) -> tuple[float, float, float]:
        """(travel_mm, roll_deg, rack_mm) of this state."""
        return self.travel_mm, self.roll_deg, self.rack_mm

    @property
    def wheel_centers_mm(self) -> np.ndarray:
        """(2, 3) mm: the left and the right wheel center."""
        return np.array([self.motion.points_mm["wc_left"][0],
                         self.motion.points_mm["wc_right"][0]])


class DependentAxleModel:
    """A dependent axle (an axle file) for the viewer: each viewer state is one
    main-path solve (:class:`suspkit.linkage.dependent.DependentAxle`) of equal
    travel ``travel_mm`` plus the opposite travel of body roll ``roll_deg``
    (:func:`suspkit.axle_sweep.solve_rolled`). The solve walks from design, so a
    state does not depend on the ones before it."""

    def __init__(self, axle, name: str = "axle"):
        from suspkit.linkage.dependent import DependentAxle

        self.name = name
        self.axle_file = axle
        self.solver = DependentAxle(axle)
        self.half_track_mm = 0.5 * axle.track_mm

    def solve(self, travel_mm: float = 0.0, roll_deg: float = 0.0,
              rack_mm: float = 0.0) -> DependentAxleState:
        """Both wheels at ``travel_mm`` (mm, + bump) with the body rolled by
        ``roll_deg``; ``rack_mm`` is ignored (no axle type is steered). Raises
        ``LinkageLockupError`` where the axle cannot reach the state."""
        from suspkit.axle_sweep import axle_columns, solve_rolled

        del rack_mm
        if roll_deg == 0.0:
            motion = self.solver.solve(travel_mm, travel_mm)
        else:
            motion, _ = solve_rolled(self.solver, np.array([float(roll_deg)]), float(travel_mm))
        columns = axle_columns(self.axle_file, self.solver, motion)
        return DependentAxleState(travel_mm=float(travel_mm), roll_deg=float(roll_deg),
                                  motion=motion,
                                  readouts={k: float(v[0]) for k, v in columns.items()})

    def scene(self, state: DependentAxleState) -> Scene:
        """The drawable scene of ``state`` (names under ``self.name``)."""
        from suspkit.web.axle_scene import dependent_scene

        return dependent_scene(self.solver, state.motion, 0, prefix=self.name)


def axles_scene(axles: list[AxleModel], states: list[AxleState]) -> Scene:
    """The joined scene of several axles, each at its state (same order)."""
    return concat([m.scene(s) for m, s in zip(axles, states, strict=True)])


def axles_from_file(path: str | Path) -> tuple[str, list[AxleModel]]:
    """(title, axles) of a corner file (one mirrored axle, "front" or "rear" by
    its x position being behind the front axle), an axle file (one
    :class:`DependentAxleModel`, read and checked by the main path's
    :func:`~suspkit.linkage.dependent.load_checked_axle`, named "axle") or a
    vehicle file (its front and rear axles with a corner or an axle file,
    named so)."""
    from suspkit.axle_file import is_axle_file
    from suspkit.linkage.dependent import load_checked_axle

    path = Path(path)
    data = read_toml(path)
    if is_axle_file(data):
        axle = load_checked_axle(path)
        return axle.name, [DependentAxleModel(axle, "axle")]
    if not is_vehicle_table(data):
        corner = corner_from_dict(data, source=str(path))
        name = "rear" if corner.wheel_center_mm[0] < -500.0 else "front"
        return corner.name, [AxleModel(corner, name)]
    vehicle = vehicle_from_dict(data, source=str(path), base_dir=path.parent)
    axles = []
    for name, axle in (("front", vehicle.front), ("rear", vehicle.rear)):
        if axle.corner is not None:
            axles.append(AxleModel(axle.corner, name))
        elif axle.axle_file is not None:
            axles.append(DependentAxleModel(axle.axle_file, name))
    if not axles:
        raise SuspkitInputError("names no corner or axle files (front / rear): nothing to "
                                "show", source=str(path), key="front")
    return vehicle.name, axles
