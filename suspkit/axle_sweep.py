"""Bump and roll sweeps of a dependent axle (an axle file, docs/axles.md) as
:class:`~suspkit.table.SweepTable`s, from the main path's solve
(:class:`suspkit.linkage.dependent.DependentAxle`).

Columns carry the registry's names (:mod:`suspkit.fields`; per-wheel columns
end in ``_left`` / ``_right`` as a corner sweep's do): the inputs
(``travel_mm`` of a bump sweep, ``roll_deg`` of a roll sweep, each wheel's
``travel_mm_left`` / ``_right``), the roll center (height above the ground
line through the two contact points, lateral position from mid-track), roll
steer and roll camber (to the ground), the axle's lateral shift and angles,
each wheel's camber (to the body), wheel-center x change and spring / damper
motion ratios, the side-view instant center, the left wheel's front-view swing
arm, the parallel 4-link's upper-link bind and the closure residual.

Frame ISO 8855 vehicle frame, body fixed, mm and degrees; signs as
docs/axles.md and :mod:`suspkit.linkage.dependent` state them. The roll sweep's
``roll_deg`` is the body's roll (ISO, + left side up) relative to the line
through the two wheel centers: opposite wheel travel, left ``-s``, right ``+s``
with ``2 s = track tan(roll)``, the track that of the solved state.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from suspkit.axle_file import AxleFile
from suspkit.errors import SuspkitInputError
from suspkit.linkage.dependent import DependentAxle, DependentMotion
from suspkit.linkage.solver import TOLERANCE_MM
from suspkit.table import SweepTable

ROLL_ITERATIONS = 30       # fixed-point steps on the track of the rolled state
ROLL_TOLERANCE_MM = 1e-12  # wheel travel change that ends them


def _meta(axle: AxleFile, sweep: str) -> dict:
    return {
        "sweep": sweep, "file": axle.source, "name": axle.name, "type": axle.type,
        "frame": "ISO 8855 vehicle frame (x forward, y left, z up), body fixed",
        "units": "mm, deg", "travel": "wheel-center z relative to design, + = bump",
        "roll_center": "kinematic: the front-view point the axle turns about under "
                       "opposite wheel travel (twist beam: the contact-patch lines)",
        "solver": f"Pinocchio {pin.__version__} closed loop, one mechanism for both wheels, "
                  f"Newton to {TOLERANCE_MM:g} mm, exact tangents",
    }


def _finite(values, key: str, axle: AxleFile) -> np.ndarray:
    arr = np.atleast_1d(np.asarray(values, dtype=float))
    if arr.size == 0 or not np.all(np.isfinite(arr)):
        raise SuspkitInputError("must be one or more finite numbers", source=axle.source,
                                key=key)
    return arr


def axle_columns(axle: AxleFile, solver: DependentAxle, motion: DependentMotion
                 ) -> dict[str, np.ndarray]:
    """The sweep columns of a solved dependent-axle motion (module docstring)."""
    wl, wr = motion.points_mm["wc_left"], motion.points_mm["wc_right"]
    radius = axle.wheel_radius_mm
    # the ground line through the two contact points, at the roll center's y
    share = (motion.roll_center_y_mm - wr[:, 1]) / (wl[:, 1] - wr[:, 1])
    ground = (wr[:, 2] - radius) + share * (wl[:, 2] - wr[:, 2])
    cols = {
        "travel_mm_left": motion.travel_left_mm, "travel_mm_right": motion.travel_right_mm,
        "roll_center_height_mm": motion.roll_center_z_mm - ground,
        "roll_center_lateral_mm": motion.roll_center_y_mm - motion.lateral_shift_mm,
        "roll_steer_deg_per_deg": motion.roll_steer_deg_per_deg,
        "roll_camber_deg_per_deg": motion.roll_camber_deg_per_deg - 1.0,
        "lateral_shift_mm": motion.lateral_shift_mm,
        "axle_yaw_deg": motion.axle_yaw_deg, "axle_pitch_deg": motion.axle_pitch_deg,
        "axle_roll_deg": motion.axle_roll_deg,
    }
    for side in ("left", "right"):
        cols[f"camber_deg_{side}"] = getattr(motion, f"camber_{side}_deg")
        cols[f"wheel_center_x_change_mm_{side}"] = getattr(motion,
                                                           f"wheelbase_change_{side}_mm")
        cols[f"spring_motion_ratio_{side}"] = getattr(motion, f"spring_mr_{side}")
        if np.isfinite(getattr(motion, f"damper_mr_{side}")).any():
            cols[f"damper_motion_ratio_{side}"] = getattr(motion, f"damper_mr_{side}")
    cols["side_ic_x_mm"], cols["side_ic_z_mm"] = motion.side_ic_x_mm, motion.side_ic_z_mm
    cols["fvsa_mm"] = motion.fvsa_mm
    if solver.template.replaced:
        cols["upper_bind_mm_left"] = motion.upper_bind_left_mm
        cols["upper_bind_mm_right"] = motion.upper_bind_right_mm
    cols["closure_residual_mm"] = motion.residual_mm
    return cols


def axle_bump_sweep(axle: AxleFile, travel_mm) -> SweepTable:
    """Equal travel of both wheels (mm, + = bump), body fixed."""
    travel = _finite(travel_mm, "travel_mm", axle)
    solver = DependentAxle(axle)
    motion = solver.solve(travel, travel)
    return SweepTable("bump", {"travel_mm": travel, **axle_columns(axle, solver, motion)},
                      _meta(axle, "bump"))


def axle_roll_sweep(axle: AxleFile, roll_deg) -> SweepTable:
    """Opposite wheel travel at the requested body roll angles (module
    docstring): the travel follows the solved state's track, a fixed point
    reached to ROLL_TOLERANCE_MM."""
    rolls = _finite(roll_deg, "roll_deg", axle)
    if np.any(np.abs(rolls) >= 45.0):
        raise SuspkitInputError("body roll must be within +-45 deg", source=axle.source,
                                key="roll_deg")
    solver = DependentAxle(axle)
    motion, track = solve_rolled(solver, rolls)
    cols = {"roll_deg": np.degrees(np.arctan2(-(motion.travel_left_mm - motion.travel_right_mm),
                                              track)),
            **axle_columns(axle, solver, motion)}
    return SweepTable("roll", cols, _meta(axle, "roll"))


def solve_rolled(solver: DependentAxle, rolls_deg: np.ndarray, bump_mm: float = 0.0
                 ) -> tuple[DependentMotion, np.ndarray]:
    """The states of body roll ``rolls_deg`` (ISO, + left side up, relative to the
    line through the wheel centers) on top of the equal travel ``bump_mm``: left
    ``bump - s``, right ``bump + s`` with ``2 s = track tan(roll)``, the track that
    of the solved state (a fixed point reached to ROLL_TOLERANCE_MM). Returns the
    motion and its track (S,) mm."""
    axle = solver.axle
    slope = np.tan(np.radians(rolls_deg))
    travel = -0.5 * axle.track_mm * slope
    for _ in range(ROLL_ITERATIONS):
        motion = solver.solve(bump_mm + travel, bump_mm - travel)
        track = motion.points_mm["wc_left"][:, 1] - motion.points_mm["wc_right"][:, 1]
        new = -0.5 * track * slope
        if np.max(np.abs(new - travel)) < ROLL_TOLERANCE_MM:
            return motion, track
        travel = new
    raise SuspkitInputError(f"the roll sweep's wheel travel did not settle in "
                            f"{ROLL_ITERATIONS} solves", source=axle.source, key="roll_deg")


