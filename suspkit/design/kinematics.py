"""The design chain's first step: each axle's kinematic values at design.

:func:`design_points` solves each axle's corner once
(:func:`suspkit.sweep.design_point`, the Pinocchio solver; nothing else in the
chain runs it); :func:`axle_kinematics` merges a solved point with the
vehicle file's overrides into a :class:`~suspkit.vehicle.Kinematics` in SI,
each value tagged ``"file"`` or ``"kinematics"``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from suspkit.errors import SuspkitInputError
from suspkit.fields import FILE, KINEMATICS
from suspkit.jet import Jet
from suspkit.vehicle import AXLES, KINEMATIC_KEYS, Axle, Kinematics, Vehicle

if TYPE_CHECKING:
    from suspkit.point import DesignPoint


def design_points(vehicle: Vehicle) -> dict[str, DesignPoint | None]:
    """Each axle's solved corner (None without a corner file), by axle name."""
    if all(vehicle.axle(a).corner is None for a in AXLES):
        return dict.fromkeys(AXLES)
    from suspkit import sweep  # the linkage solver, loaded when a corner is solved

    return {a: None if vehicle.axle(a).corner is None else sweep.design_point(
        vehicle.axle(a).corner) for a in AXLES}


def axle_kinematics(axle: Axle, point: DesignPoint | None) -> Kinematics:
    """File overrides first, the rest from the corner's solved ``point``;
    without a corner file, an error naming the keys the file must give."""
    overrides = axle.overrides_with_defaults()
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
    return {a: axle_kinematics(vehicle.axle(a), points[a]) for a in AXLES}
