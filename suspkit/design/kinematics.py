"""The design chain's first step: each axle's kinematic values at design.

:func:`design_points` solves each axle's corner once
(:func:`suspkit.sweep.design_point`, the Pinocchio solver; nothing else in the
chain runs it), :func:`axle_values` each dependent axle's axle file
(:func:`suspkit.linkage.dependent.axle_roll_values`); :func:`axle_kinematics`
merges a solved point or axle with the vehicle file's overrides into a
:class:`~suspkit.vehicle.Kinematics` in SI, each value tagged ``"file"`` or
``"kinematics"``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from suspkit.errors import SuspkitInputError
from suspkit.fields import FILE, KINEMATICS
from suspkit.jet import Jet
from suspkit.vehicle import AXLES, KINEMATIC_KEYS, Axle, Kinematics, Vehicle

if TYPE_CHECKING:
    from suspkit.linkage.dependent import AxleRollValues
    from suspkit.point import DesignPoint

# Kinematics field -> the AxleRollValues field an axle file gives it from (SI factor
# as KINEMATIC_KEYS); the damper acts at the spring's motion ratio unless the file says
AXLE_VALUE_FIELDS = {"track_m": "track_mm", "roll_center_height_m": "roll_center_height_mm",
                     "motion_ratio": "spring_motion_ratio",
                     "damper_motion_ratio": "spring_motion_ratio",
                     "roll_camber_deg_per_deg": "roll_camber_deg_per_deg",
                     "roll_steer_deg_per_deg": "roll_steer_deg_per_deg"}


def design_points(vehicle: Vehicle) -> dict[str, DesignPoint | None]:
    """Each axle's solved corner (None without a corner file), by axle name."""
    if all(vehicle.axle(a).corner is None for a in AXLES):
        return dict.fromkeys(AXLES)
    from suspkit import sweep  # the linkage solver, loaded when a corner is solved

    return {a: None if vehicle.axle(a).corner is None else sweep.design_point(
        vehicle.axle(a).corner) for a in AXLES}


def axle_values(vehicle: Vehicle) -> dict[str, AxleRollValues | None]:
    """Each dependent axle's design values from its axle file (None without one)."""
    if all(vehicle.axle(a).axle_file is None for a in AXLES):
        return dict.fromkeys(AXLES)
    from suspkit.linkage.dependent import axle_roll_values

    return {a: None if vehicle.axle(a).axle_file is None else axle_roll_values(
        vehicle.axle(a).axle_file) for a in AXLES}


def axle_kinematics(axle: Axle, point: DesignPoint | None,
                    values: AxleRollValues | None = None) -> Kinematics:
    """File overrides first, the rest from the corner's solved ``point`` or the
    axle file's ``values`` (:func:`axle_values`); with neither, an error naming
    the keys the file must give."""
    overrides = axle.overrides_with_defaults()
    if values is not None:
        given, source = {}, {}
        for key, (name, _, factor) in KINEMATIC_KEYS.items():
            # a file gives damper_motion_ratio only beside an axle file (the reader's
            # check); Axle.with_overrides may set any
            if key in overrides:
                given[name], source[name] = overrides[key] * factor, FILE
            else:
                given[name] = getattr(values, AXLE_VALUE_FIELDS[name]) * factor
                source[name] = KINEMATICS
        if axle.needs_arb_point():
            raise SuspkitInputError("an axle file has no anti-roll bar link: give "
                                    "arb.motion_ratio here", source=axle.source,
                                    key=f"{axle.name}.arb.motion_ratio")
        arb_mr = axle.arb.motion_ratio if axle.arb else None
        if arb_mr is not None:
            source["arb_motion_ratio"] = FILE
        return Kinematics(**given, arb_motion_ratio=arb_mr, source=source)
    if point is None:
        missing = [k for k in KINEMATIC_KEYS if k not in overrides]
        if axle.needs_arb_point():
            missing.append("arb.motion_ratio")
        if missing:
            raise SuspkitInputError(f"no corner file, so give {', '.join(missing)} here",
                                    source=axle.source, key=axle.name)
    values: dict[str, float] = {}
    source: dict[str, str] = {}
    for key, (name, point_key, factor) in KINEMATIC_KEYS.items():
        if key in overrides:
            values[name], source[name] = overrides[key] * factor, FILE
        else:
            values[name], source[name] = _number(getattr(point, point_key)) * factor, KINEMATICS
    arb_mr = axle.arb.motion_ratio if axle.arb else None
    if arb_mr is not None:
        source["arb_motion_ratio"] = FILE
    elif axle.arb is not None and point is not None and point.arb_motion_ratio is not None:
        arb_mr, source["arb_motion_ratio"] = _number(point.arb_motion_ratio), KINEMATICS
    return Kinematics(**values, arb_motion_ratio=arb_mr, source=source, point=point)


def _number(value):
    """A float (a Jet, :mod:`suspkit.jet`, as it is: its derivatives kept)."""
    return value if isinstance(value, Jet) else float(value)


def vehicle_kinematics(vehicle: Vehicle, points: dict[str, DesignPoint | None] | None = None
                       ) -> dict[str, Kinematics]:
    """:func:`axle_kinematics` of both axles, by axle name (``points`` from
    :func:`design_points`, solved here when not given): what
    :func:`suspkit.design.chain.design` takes as ``kinematics``."""
    points = design_points(vehicle) if points is None else points
    values = axle_values(vehicle)
    return {a: axle_kinematics(vehicle.axle(a), points[a], values[a]) for a in AXLES}
