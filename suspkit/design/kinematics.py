"""The design chain's first step: each axle's kinematic values at design.

:func:`axle_kinematics` solves the axle's corner once
(:func:`suspkit.sweep.design_point`, the Pinocchio solver) and merges it with
the vehicle file's overrides into a :class:`~suspkit.vehicle.Kinematics` in
SI, each value tagged ``"file"`` or ``"kinematics"``. Nothing else in the
chain runs the solver.
"""

from __future__ import annotations

from suspkit.errors import SuspkitInputError
from suspkit.fields import FILE, KINEMATICS
from suspkit.vehicle import AXLES, KINEMATIC_KEYS, Axle, Kinematics, Vehicle


def axle_kinematics(axle: Axle) -> Kinematics:
    """File overrides first, the rest from the corner's solved design point;
    without a corner file, an error naming the keys the file must give."""
    overrides = axle.overrides_with_defaults()
    if axle.corner is None:
        missing = [k for k in KINEMATIC_KEYS if k not in overrides]
        if axle.needs_arb_point():
            missing.append("arb.motion_ratio")
        if missing:
            raise SuspkitInputError(f"no corner file, so give {', '.join(missing)} here",
                                    source=axle.source, key=axle.name)
        point = None
    else:
        from suspkit import sweep  # the linkage solver, loaded when a corner is solved

        point = sweep.design_point(axle.corner)
    values: dict[str, float] = {}
    source: dict[str, str] = {}
    for key, (name, point_key, factor) in KINEMATIC_KEYS.items():
        if key in overrides:
            values[name], source[name] = overrides[key] * factor, FILE
        else:
            values[name], source[name] = float(getattr(point, point_key)) * factor, KINEMATICS
    arb_mr = axle.arb.motion_ratio if axle.arb else None
    if arb_mr is not None:
        source["arb_motion_ratio"] = FILE
    elif axle.arb is not None and point is not None and point.arb_motion_ratio is not None:
        arb_mr, source["arb_motion_ratio"] = float(point.arb_motion_ratio), KINEMATICS
    return Kinematics(**values, arb_motion_ratio=arb_mr, source=source, point=point)


def vehicle_kinematics(vehicle: Vehicle) -> dict[str, Kinematics]:
    """:func:`axle_kinematics` of both axles, by axle name: what
    :func:`suspkit.design.chain.design` takes as ``kinematics``."""
    return {a: axle_kinematics(vehicle.axle(a)) for a in AXLES}
