"""Which kind of suspkit file a parsed TOML table is, from its top-level keys
alone: a vehicle file, the seed-004 truck's own layout, or (neither) a corner
or an axle file (:func:`suspkit.axle_file.is_axle_file`). No reader is
imported here, so a command that takes any kind (``suspkit validate``) loads
only the stack of the kind it was given: a corner's check loads no vehicle,
strut or truck module."""

from __future__ import annotations

TRUCK_MODEL = "hydropneumatic-14dof"
"""``model = "..."`` of the seed-004 truck's file (:mod:`suspkit.struts.truck`)."""


def is_vehicle_table(data: dict) -> bool:
    """True for a parsed vehicle file: it names its axles' tables (or a
    wheelbase, or a dynamics ``model``) and has no hardpoints, unlike a corner file."""
    return "points" not in data and "type" not in data and (
        "wheelbase_mm" in data or isinstance(data.get("front"), dict) or "model" in data)


def is_truck_table(data: dict) -> bool:
    """True for a parsed file in the seed-004 truck's own layout (``model =
    "hydropneumatic-14dof"`` with ``[geometry]`` and none of a vehicle file's layout:
    no ``wheelbase_mm``, no ``[front]`` table; :mod:`suspkit.struts.truck`)."""
    return (data.get("model") == TRUCK_MODEL and "wheelbase_mm" not in data
            and not isinstance(data.get("front"), dict))
