"""Load cases: the tire load of one corner of a vehicle in a manoeuvre.

A case is a set of accelerations of the whole vehicle in g (ISO: ``vertical_g``
the vertical load factor, 1 = standing; ``longitudinal_g`` + = accelerating,
- = braking; ``lateral_g`` + = left turn) or explicit contact-patch forces.
For the corner's wheel (files describe the LEFT corner, so a right turn,
``lateral_g < 0``, makes it the outside wheel):

- Fz = vertical_g x W_axle / 2 - longitudinal_g x W h / (2 L) (front; + at the
  rear) + lateral transfer: the axle's transfer per g from the vehicle's design,
  an input (:func:`suspkit.vehicle_design.design`: sprung mass about each axle's roll
  center, the elastic part shared by roll stiffness) times ``lateral_g``;
- Fx = longitudinal_g x W x share / 2, the axle's ``brake_share`` when braking,
  its ``drive_share`` when accelerating;
- Fy = lateral_g x Fz (the axle's side force shared in proportion to load);
- Mz = ``mz_Nm``, the aligning moment (``aligning_moment_Nm`` is the same key
  under its long name; a table gives one of them).

W: vehicle weight, W_axle: the axle's static load, h: CG height, L: wheelbase.
The spin torque of Fx is reacted per ``brake_torque_on`` when it brakes (Fx <
0; outboard brake: "upright", the default; inboard: "chassis") and per
``drive_torque_on`` when it drives (Fx > 0; half shaft: "chassis", the default;
hub motor: "upright"); ``longitudinal_at = "center"`` makes Fx an impact on
this wheel alone (the pothole): Fx = longitudinal_g x the static wheel load
through the wheel center of a free-rolling wheel, no load transfer. The same
keys act on explicit loads (``fx_N``'s sign picks the brake or the drive;
``longitudinal_at = "center"``: ``fx_N`` through the wheel center).

Every key a case file gives acts: a key that cannot act on its case (an
acceleration beside explicit loads, ``brake_torque_on`` on a case that drives,
either torque key on a case without a longitudinal force or with it at the
wheel center, ``longitudinal_at`` without a longitudinal force) is a one-line
error naming it. Case names name the command's files (``DIR/<case>.csv``):
letters, digits, ``_`` and ``-`` (first a letter or digit, at most
:data:`MAX_NAME` characters), not ``envelope`` or ``report`` (the command's own
outputs), and no two differing only in letter case.

With a bar in the corner geometry the bar carries its roll-stiffness share of
the elastic transfer (a bar torque on its arm from the state's kinematics);
without one the spring carries all of it.

Built-in cases (:data:`BUILTIN`), each overridable key by key in a ``[cases.NAME]``
table of a cases TOML file, which may add cases of its own.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from suspkit.errors import SuspkitInputError
from suspkit.hardpoints import read_toml
from suspkit.linkage import Linkage, Motion
from suspkit.loads.load import WheelLoad
from suspkit.units import G_M_S2 as G
from suspkit.validation import Reader, show
from suspkit.vehicle import Vehicle

if TYPE_CHECKING:
    from suspkit.design.results import AxleDesign, VehicleDesign

TORQUE_ON = ("upright", "chassis")
FORCE_AT = ("contact", "center")
MAX_G = 20.0
MAX_NAME = 64
#: Names of the ``loads`` command's own outputs, which no case may take.
RESERVED_NAMES = ("envelope", "report")
_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_-]*")


@dataclass(frozen=True)
class LoadCase:
    """One case (see the module doc); ``fz_N`` set: explicit loads ``fx_N fy_N
    fz_N`` (N, ISO, the road's force on the tire; no vehicle needed), the
    accelerations (g) are then not used. ``mz_Nm``: the aligning moment (N m,
    + about +z) of either kind."""

    name: str
    description: str = ""
    vertical_g: float = 1.0
    longitudinal_g: float = 0.0
    lateral_g: float = 0.0
    mz_Nm: float = 0.0
    brake_torque_on: str = "upright"
    drive_torque_on: str = "chassis"
    longitudinal_at: str = "contact"
    fx_N: float | None = None
    fy_N: float | None = None
    fz_N: float | None = None

    @property
    def explicit(self) -> bool:
        return self.fz_N is not None

    @property
    def longitudinal(self) -> float:
        """The sign of the case's longitudinal force (-1 brakes, +1 drives, 0 none)."""
        value = (self.fx_N or 0.0) if self.explicit else self.longitudinal_g
        return float(np.sign(value))

    def inapplicable(self, key: str) -> str | None:
        """Why ``key`` cannot act on this case (None when it acts)."""
        if self.explicit and key in ("vertical_g", "longitudinal_g", "lateral_g"):
            return "does not apply to explicit loads (fz_N): the accelerations are not used"
        force = "fx_N" if self.explicit else "longitudinal_g"
        if key in ("brake_torque_on", "drive_torque_on", "longitudinal_at") \
                and self.longitudinal == 0.0:
            return f"does not apply: the case has no longitudinal force ({force} = 0)"
        if key in ("brake_torque_on", "drive_torque_on") and self.longitudinal_at == "center":
            return ("does not apply: longitudinal_at = \"center\" is a free-rolling wheel "
                    "(no spin torque to react)")
        if key == "brake_torque_on" and self.longitudinal > 0.0:
            return f"does not apply: the case drives ({force} > 0): drive_torque_on acts"
        if key == "drive_torque_on" and self.longitudinal < 0.0:
            return f"does not apply: the case brakes ({force} < 0): brake_torque_on acts"
        return None

    @property
    def torque_on(self) -> str:
        """Where the spin torque of the longitudinal force goes."""
        return self.brake_torque_on if self.longitudinal < 0.0 else self.drive_torque_on

    def summary(self) -> str:
        """The case's magnitudes in one line, with where a longitudinal force's
        spin torque goes."""
        if self.explicit:
            text = (f"Fx {self.fx_N or 0.0:g} N, Fy {self.fy_N or 0.0:g} N, Fz {self.fz_N:g} N, "
                    f"Mz {self.mz_Nm:g} N m")
        else:
            text = f"{self.vertical_g:g} g vertical"
            if self.longitudinal_g:
                text += f", {self.longitudinal_g:+g} g longitudinal"
            if self.lateral_g:
                text += f", {self.lateral_g:+g} g lateral"
            if self.mz_Nm:
                text += f", Mz {self.mz_Nm:g} N m"
        if self.longitudinal != 0.0:
            text += (" (Fx at the wheel center)" if self.longitudinal_at == "center"
                     else f" (spin torque to the {self.torque_on})")
        return text


BUILTIN = {c.name: c for c in (
    LoadCase("static", "standing, 1 g"),
    LoadCase("bump", "3 g vertical (kerb or bump strike)", vertical_g=3.0),
    LoadCase("braking", "1.5 g braking with the load transfer", longitudinal_g=-1.5),
    LoadCase("acceleration", "0.8 g acceleration with the load transfer",
             longitudinal_g=0.8),
    LoadCase("cornering_outer", "1.5 g steady turn, this wheel outside (a right turn)",
             lateral_g=-1.5),
    LoadCase("cornering_inner", "1.5 g steady turn, this wheel inside (a left turn)",
             lateral_g=1.5),
    LoadCase("braking_cornering", "1.0 g braking in a 1.0 g turn, this wheel outside",
             longitudinal_g=-1.0, lateral_g=-1.0),
    LoadCase("pothole", "3 g vertical with a 2 g rearward impact through the wheel center",
             vertical_g=3.0, longitudinal_g=-2.0, longitudinal_at="center"),
)}
_KEYS = ("description", "vertical_g", "longitudinal_g", "lateral_g", "mz_Nm",
         "aligning_moment_Nm", "brake_torque_on", "drive_torque_on", "longitudinal_at",
         "fx_N", "fy_N", "fz_N")
#: Accepted spellings of one key: the long name -> the key it stands for.
ALIASES = {"aligning_moment_Nm": "mz_Nm"}


def check_case_name(name: str, known, read: Reader) -> None:
    """A case name must be a safe, distinct file name (module doc); ``known``:
    the names already taken."""
    key = f"cases.{name}" if _NAME.fullmatch(name) else f"cases.{show(name)}"
    if not _NAME.fullmatch(name) or len(name) > MAX_NAME:
        read.fail(key, f"a case name names its files (<case>.csv): use letters, digits, _ "
                       f"and -, first a letter or digit, at most {MAX_NAME} characters")
    if name.lower() in RESERVED_NAMES:
        read.fail(key, f"is the name of the command's own output ({name.lower()}.*): "
                       "rename the case")
    twin = next((k for k in known if k != name and k.lower() == name.lower()), None)
    if twin is not None:
        read.fail(key, f"differs from case {twin!r} only in letter case (they would share "
                       "one file on a case-insensitive disk)")


def load_cases(path: str | Path | None = None) -> dict[str, LoadCase]:
    """The built-in cases, with those of a cases TOML file (``[cases.NAME]``
    tables, keys of :class:`LoadCase`) merged over them; every given key
    checked to act on its case (:meth:`LoadCase.inapplicable`)."""
    cases = dict(BUILTIN)
    if path is None:
        return cases
    source = str(path)
    data = read_toml(Path(path))
    read = Reader(source)
    read.keys(data, ("cases",), required=("cases",))
    for name, table in read.table(data, "cases").items():
        check_case_name(name, cases, read)
        prefix = f"cases.{name}"
        if not isinstance(table, dict):
            read.fail(prefix, "must be a table of case keys")
        read.keys(table, _KEYS, prefix)
        for alias, key in ALIASES.items():
            if alias in table and key in table:
                read.fail(f"{prefix}.{alias}", f"is {key} under another name: give one of them")
        spelled = {ALIASES.get(k, k): k for k in table}      # key -> as the file spells it
        table = {ALIASES.get(k, k): v for k, v in table.items()}
        base = cases.get(name, LoadCase(name))
        values = {}
        for key in ("vertical_g", "longitudinal_g", "lateral_g"):
            values[key] = read.number(table, key, prefix, required=False,
                                      default=getattr(base, key), bounds=(-MAX_G, MAX_G))
        for key in ("fx_N", "fy_N", "fz_N", "mz_Nm"):
            values[key] = read.number(table, key, prefix, required=False,
                                      default=getattr(base, key), bounds=(-1e6, 1e6))
        for key, choices in (("brake_torque_on", TORQUE_ON), ("drive_torque_on", TORQUE_ON),
                             ("longitudinal_at", FORCE_AT)):
            values[key] = read.choice(table, key, choices, prefix, default=getattr(base, key))
        values["description"] = read.string(table, "description", prefix,
                                            default=base.description)
        given = [k for k in ("fx_N", "fy_N") if k in table]
        if given and "fz_N" not in table and base.fz_N is None:
            read.fail(f"{prefix}.fz_N", f"missing: explicit loads ({given[0]}) need fz_N")
        case = replace(base, **values)
        for key in table:
            why = case.inapplicable(key)
            if why is not None:
                read.fail(f"{prefix}.{spelled[key]}", why)
        cases[name] = case
    return cases


@dataclass(frozen=True)
class AxleLoading:
    """What the cases need of a vehicle for one axle, SI (N, m)."""

    weight_N: float
    axle_load_N: float
    cg_height_m: float
    wheelbase_m: float
    front: bool
    brake_share: float
    drive_share: float
    transfer_per_g_N: float
    elastic_per_g_N: float
    arb_share: float

    @classmethod
    def of(cls, vehicle: Vehicle, axle: str, result: AxleDesign) -> AxleLoading:
        """The axle's loading; ``result``: the axle's section of the vehicle's
        design (:class:`~suspkit.design.results.AxleDesign`, its numbers may be
        Jets, :mod:`suspkit.jet`), which the caller has (the load cases take the
        design result as an input: :func:`suspkit.vehicle_design.design`)."""
        a = vehicle.mass.cg_to_front_axle_m
        weight = vehicle.mass.total_kg * G
        share = (vehicle.wheelbase_m - a) / vehicle.wheelbase_m if axle == "front" \
            else a / vehicle.wheelbase_m
        total = result.transfer.lateral_load_transfer_N.value
        per_g = result.transfer.lateral_load_transfer_N_per_g.value
        elastic = result.transfer.lateral_load_transfer_elastic_N.value
        arb_share = result.springs.arb_share
        return cls(weight_N=weight, axle_load_N=weight * share,
                   cg_height_m=vehicle.mass.cg_height_m, wheelbase_m=vehicle.wheelbase_m,
                   front=axle == "front", brake_share=vehicle.axle(axle).brake_share,
                   drive_share=vehicle.axle(axle).drive_share, transfer_per_g_N=per_g,
                   elastic_per_g_N=per_g * elastic / total if total != 0.0 else 0.0,
                   arb_share=0.0 if arb_share is None or arb_share.value is None
                   else arb_share.value)


@dataclass(frozen=True)
class CaseLoad:
    """A case's tire load on the left corner of an axle, before any state:
    the load (bar torque not yet set) and the bar's part of the wheel load (N).
    ``inside_wheel_lifted``: the lateral transfer exceeds the inside wheel's
    load, so it is capped: the inside wheel carries nothing, the outside one
    the whole axle (the vehicle is past its rollover threshold)."""

    case: LoadCase
    load: WheelLoad
    bar_wheel_load_N: float
    inside_wheel_lifted: bool = False


def _spin_split(case: LoadCase, fx) -> tuple[float, float]:
    """(to chassis, to upright): the shares of the wheel's spin torque (load.py)
    for a longitudinal force ``fx`` of ``case``: none reacted for a force at
    the wheel center (a free-rolling wheel), all on the upright without a
    longitudinal force, else per the brake (Fx < 0) or drive (Fx > 0) key."""
    if case.longitudinal_at == "center" and case.longitudinal != 0.0:
        return 0.0, 0.0
    if fx == 0.0:
        return 0.0, 1.0
    to_chassis = 1.0 if case.torque_on == "chassis" else 0.0
    return to_chassis, 1.0 - to_chassis


def case_load(case: LoadCase, axle: AxleLoading | None, source: str = "") -> CaseLoad:
    """The contact-patch load of ``case`` on the left wheel of ``axle`` (module
    doc); explicit loads need no axle."""
    if case.explicit:
        fx = case.fx_N or 0.0
        to_chassis, to_upright = _spin_split(case, fx)
        load = WheelLoad(fx, case.fy_N or 0.0, case.fz_N, case.mz_Nm,
                         spin_torque_to_chassis=to_chassis, spin_torque_to_upright=to_upright)
        return CaseLoad(case, load, 0.0)
    if axle is None:
        raise SuspkitInputError(f"case {case.name!r} is given in g: it needs --vehicle",
                                source=source)
    impact = case.longitudinal_at == "center"
    sign = -1.0 if axle.front else 1.0
    transfer = 0.0 if impact else sign * case.longitudinal_g * axle.weight_N \
        * axle.cg_height_m / (2.0 * axle.wheelbase_m)
    lateral = -case.lateral_g * axle.transfer_per_g_N     # + onto the left wheel in a right turn
    straight = case.vertical_g * axle.axle_load_N / 2.0 + transfer
    if straight < 0.0:
        raise SuspkitInputError(f"case {case.name!r}: the axle lifts (Fz {straight:.0f} N)",
                                source=source)
    lifted = abs(lateral) > straight       # the inside wheel lifts: all on the outside one
    fz = straight + min(max(lateral, -straight), straight)
    if impact:           # on this wheel alone, in g of its static load
        fx = case.longitudinal_g * axle.axle_load_N / 2.0
    else:
        share = axle.brake_share if case.longitudinal < 0.0 else axle.drive_share
        fx = case.longitudinal_g * axle.weight_N * share / 2.0
    to_chassis, to_upright = _spin_split(case, fx)
    load = WheelLoad(fx, case.lateral_g * fz, fz, case.mz_Nm,
                     spin_torque_to_chassis=to_chassis, spin_torque_to_upright=to_upright)
    bar = 0.0 if fz == 0.0 else -case.lateral_g * axle.elastic_per_g_N * axle.arb_share
    return CaseLoad(case, load, bar * (1.0 if not lifted else straight / abs(lateral)), lifted)


def loads_at(case_load: CaseLoad, motion: Motion, i: int, linkage: Linkage) -> WheelLoad:
    """The case's load at state i of ``motion``: with a bar in the corner, the
    bar torque on its arm that makes the bar carry its part of the wheel load
    (virtual work: tau omega_arm = -F_bar v_contact,z, both per mm of travel)."""
    load = case_load.load
    if not linkage.corner.has_arb or case_load.bar_wheel_load_N == 0.0:
        return load
    axis = np.array([0.0, linkage.corner.y_sign, 0.0])
    omega = np.sum(axis * motion.omega_per_travel["arb_arm"][i])     # rad/mm
    vz = motion.velocity_per_travel["contact"][i][2]
    if abs(omega) < 1e-12:
        return load
    torque_Nmm = -case_load.bar_wheel_load_N * vz / omega
    return replace(load, arb_torque_Nm=torque_Nmm / 1000.0)


def jacking_force_N(motion: Motion, i: int, fy_left_N: float, fy_right_N: float) -> float:
    """Jacking force of an axle (N, + lifts the body) from the two wheels'
    lateral forces at state i of the left corner's ``motion`` (the right wheel
    its mirror): each wheel's -Fy v_y / v_z, the vertical force its links put
    on the body for its lateral force (virtual work along the travel)."""
    v = motion.velocity_per_travel["contact"][i]
    ratio = float(v[1] / v[2])
    return -fy_left_N * ratio + fy_right_N * ratio


def lateral_forces(case: LoadCase, axle: AxleLoading) -> tuple[float, float]:
    """(left, right) wheel lateral forces of a case, N."""
    left = case_load(case, axle).load
    right = case_load(replace(case, lateral_g=-case.lateral_g), axle).load
    return left.fy_N, -right.fy_N



def vehicle_case_loads(design: VehicleDesign, cases: dict[str, LoadCase] | None = None
                       ) -> dict[str, dict[str, CaseLoad]]:
    """Case name -> axle name -> the case's load on that axle's left wheel, for
    every axle with a corner file of the designed vehicle (``design.inputs``; the
    built-in cases by default); an axle the case lifts off the ground is left out of
    that case."""
    vehicle = design.inputs
    axles = {name: AxleLoading.of(vehicle, name, design.axle(name))
             for name in ("front", "rear") if vehicle.axle(name).corner is not None}
    out: dict[str, dict[str, CaseLoad]] = {}
    for case in (cases or BUILTIN).values():
        for name, loading in axles.items():
            try:
                out.setdefault(case.name, {})[name] = case_load(case, loading, vehicle.source)
            except SuspkitInputError:
                continue
    return out
