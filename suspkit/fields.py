"""The field registry: one name, unit, label, sign convention and description
per quantity, and :class:`Quantity`, a value with where it came from.

Sweep columns, design-point values and design results are all named here
once; the report, ``suspkit validate``, the viewer's readouts and
``suspkit design`` render their labels and units from :func:`field`. Typed
results declare theirs with :func:`spec` on the dataclass field, so that
their tables and JSON are views generated from the dataclass
(:class:`Section`), never a second list of keys.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any

from suspkit.units import unit_of

FILE, KINEMATICS, COMPUTED = "file", "kinematics", "computed"
STRUTS = "struts"            # linearised from the hydro-pneumatic [circuit]


@dataclass(frozen=True)
class Quantity:
    """A value (None where it does not apply) and where it came from:
    ``"file"``, ``"kinematics"`` (the corner files' solved design point) or
    ``"computed"``."""

    value: float | str | bool | None
    source: str = COMPUTED


@dataclass(frozen=True)
class Field:
    """A named quantity. ``unit`` as people read it ("" = dimensionless),
    ``sign`` the sign convention in words, ``digits`` the decimals shown."""

    name: str
    label: str
    unit: str = ""
    sign: str = ""
    description: str = ""
    digits: int = 4

    @property
    def column(self) -> str:
        return self.name

    @property
    def axis_label(self) -> str:
        """E.g. ``camber [deg]`` over ``(- = top in)``."""
        unit = f" [{self.unit}]" if self.unit else " [-]"
        return f"{self.label}{unit}" + (f"\n({self.note})" if self.note else "")

    @property
    def note(self) -> str:
        """The sign convention, else the description."""
        return self.sign or self.description

    @property
    def caption(self) -> str:
        """E.g. ``camber (- = top in)``, ``track (between contact points)``."""
        return f"{self.label} ({self.note})" if self.note else self.label


REGISTRY: dict[str, Field] = {}


def register(name: str, label: str, unit: str | None = None, sign: str = "",
             description: str = "", digits: int = 4) -> Field:
    """Add a field (unit from the name's suffix unless given); a name is
    registered once."""
    entry = Field(name, label, unit_of(name) if unit is None else unit, sign, description,
                  digits)
    if REGISTRY.get(name, entry) != entry:
        raise ValueError(f"field {name!r} registered twice, differently")
    REGISTRY[name] = entry
    return entry


def field(name: str) -> Field:
    """The registered field ``name``; an unregistered unit-suffixed name gets
    its words from the name and its unit from the suffix."""
    if name in REGISTRY:
        return REGISTRY[name]
    return Field(name, name.replace("_", " "), unit_of(name))


def spec(label: str | None = None, sign: str = "", description: str = "", *,
         digits: int = 4, default: Any = dataclasses.MISSING):
    """A field of a :func:`registered` dataclass with its registry entry
    (registered when the class is made); without a label, the field must be
    registered already (the same quantity in another result)."""
    meta = {"label": label, "sign": sign, "description": description, "digits": digits}
    return dataclasses.field(default=default, metadata=meta)


def hidden(default: Any = dataclasses.MISSING):
    """A field of a :class:`Section` that is no part of its views (an SI
    value a later step reads, the inputs)."""
    return dataclasses.field(default=default, metadata={"view": False})


def registered(cls):
    """Class decorator: a frozen dataclass whose :func:`spec` fields are in
    the registry."""
    cls = dataclass(frozen=True)(cls)
    for f in dataclasses.fields(cls):
        m = f.metadata
        if "label" not in m:
            continue
        if m["label"] is None:
            if f.name not in REGISTRY:
                raise ValueError(f"{cls.__name__}.{f.name}: not registered, give its label")
            continue
        register(f.name, m["label"], None, m["sign"], m["description"], m["digits"])
    return cls


class Section:
    """Views of a frozen dataclass of :class:`Quantity` fields: ``quantities()``
    (name -> Quantity in field order, nested sections flattened, fields that
    are None left out), ``section["name"]``, and ``to_json()``."""

    def quantities(self) -> dict[str, Quantity]:
        out: dict[str, Quantity] = {}
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if not f.metadata.get("view", True) or value is None:
                continue
            if isinstance(value, Section):
                out.update(value.quantities())
            elif isinstance(value, Quantity):
                out[f.name] = value
        return out

    def __getitem__(self, name: str) -> Quantity:
        return self.quantities()[name]

    def __contains__(self, name: str) -> bool:
        return name in self.quantities()

    def to_json(self) -> dict:
        """Plain values by name, plus a ``sources`` map."""
        items = self.quantities()
        out = {k: plain(q.value) for k, q in items.items()}
        out["sources"] = {k: q.source for k, q in items.items()}
        return out


def plain(value):
    """A JSON-ready value: floats as float, non-finite as None."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return float(value) if isinstance(value, int | float) and not isinstance(value, bool) \
        else value


# -- sweep columns (interface.md section 3; per-wheel columns add _left / _right) --
for _args in (
    ("camber_deg", "camber", "deg", "- = top in", "", 3),
    ("toe_deg", "toe", "deg", "+ = toe-in", "", 3),
    ("caster_deg", "caster", "deg", "+ = top rearward", "", 3),
    ("kpi_deg", "KPI", "deg", "+ = top inboard", "", 3),
    ("scrub_radius_mm", "scrub radius", "mm", "+ = axis ground pt inboard", "", 2),
    ("mechanical_trail_mm", "mechanical trail", "mm", "+ = axis ground pt ahead", "", 2),
    ("kingpin_offset_wheel_mm", "kingpin offset at wheel", "mm", "+ = axis inboard"),
    ("half_track_change_mm", "half-track change", "mm", "+ = contact pt outboard"),
    ("wheelbase_change_mm", "wheelbase change", "mm", "+ = contact pt forward"),
    ("roll_center_height_mm", "roll-center height", "mm", "+ = above ground line", "", 2),
    ("roll_center_lateral_mm", "roll-center lateral", "mm", "+ = left of mid-track"),
    ("fvsa_mm", "FVSA", "mm", "+ = IC inboard; gap = at infinity", "", 1),
    ("svsa_mm", "SVSA", "mm", "+ = IC behind contact; gap = at infinity", "", 1),
    ("spring_motion_ratio", "spring MR", "", "-dL/ds, + = compresses in bump"),
    ("damper_motion_ratio", "damper MR", "", "-dL/ds, + = compresses in bump"),
    ("arb_motion_ratio", "ARB MR", "", "", "lever-tip motion per wheel travel"),
    ("arb_rotation_deg_per_mm", "ARB bar rotation rate", "deg/mm", "", "per wheel travel"),
    ("spring_motion_ratio_lbj", "spring MR vs LBJ travel", "",
     "-dL/dz of the lower ball joint"),
    ("camber_ground_deg", "camber to ground", "deg", "- = top in", "", 3),
    ("travel_mm", "wheel travel", "mm", "+ = bump"),
    ("spring_length_mm", "spring length", "mm", "", "eye to eye"),
    ("damper_length_mm", "damper length", "mm", "", "eye to eye"),
    ("rocker_deg", "rocker angle", "deg", "", "from design"),
    ("road_wheel_deg", "road-wheel angle", "deg", "+ = steer left"),
    ("ackermann_pct", "Ackermann", "%", "100 = true Ackermann, 0 = parallel"),
    ("ackermann_mean_radius_pct", "Ackermann (mean radius)", "%",
     "seed 002 eq 3.5; 100 = true Ackermann"),
    ("roll_deg", "body roll", "deg", "ISO: + = left side up"),
    ("rack_mm", "rack displacement", "mm", "+ = toward +y (left)"),
    # a dependent axle's sweep columns (suspkit.axle_sweep; docs/axles.md)
    ("lateral_shift_mm", "axle lateral shift", "mm", "+ = left", "wheel centers' midpoint y", 3),
    ("axle_yaw_deg", "axle yaw", "deg", "+ = nose left", "relative to the body", 4),
    ("axle_pitch_deg", "axle pitch", "deg", "+ = about +y", "pinion angle change", 4),
    ("axle_roll_deg", "axle roll", "deg", "+ = left side up", "relative to the body", 4),
    ("wheel_center_x_change_mm", "wheel-center x change", "mm", "+ = forward", "", 3),
    ("side_ic_x_mm", "side-view IC x", "mm", "+ = forward",
     "equal travel (anti-squat / anti-lift geometry)", 1),
    ("side_ic_z_mm", "side-view IC z", "mm", "+ = up", "equal travel", 1),
    ("upper_bind_mm", "upper-link bind", "mm", "+ = longer",
     "real upper link's length change taken by its bushings", 3),
    # a dependent axle's loads columns (suspkit.loads.axle_cases; per wheel _left / _right)
    ("fx_N", "longitudinal tire force", "N", "+ = forward", "road on tire, contact patch", 1),
    ("fy_N", "lateral tire force", "N", "+ = left", "road on tire, contact patch", 1),
    ("fz_N", "vertical tire force", "N", "+ = up", "road on tire, contact patch", 1),
    ("mz_Nm", "aligning moment", "N m", "+ = about +z", "", 2),
    ("equilibrium_residual_N", "equilibrium residual", "N", "", "largest, N m for torques"),
):
    register(*_args)
# a dependent axle's link forces (suspkit.loads.axle_cases), + = tension
for _link, _label in (("lower_link", "lower-link"), ("upper_link", "upper-link"),
                      ("panhard_rod", "Panhard-rod"), ("watt_upper_rod", "Watt upper-rod"),
                      ("watt_lower_rod", "Watt lower-rod")):
    register(f"{_link}_N", f"{_label} force", "N", "+ = tension",
             "axial (parallel 4-link upper: the equivalent link of the two)"
             if _link == "upper_link" else "axial", 1)
