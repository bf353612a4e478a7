"""Vehicle files: TOML schema (spec section 5, extended in docs/vehicle-file.md),
validation, and a typed :class:`Vehicle` in SI units.

Files hold lengths in mm and angles in degrees; everything a :class:`Vehicle`
holds is SI (m, kg, N, s, rad) unless its name says otherwise (``_deg``,
``_hz``, ``_g``). Axles are ``front`` and ``rear``; per-wheel quantities are for
one wheel of the axle, per-axle ones say so.

Kinematic values (track, roll-center height, motion ratios, roll camber, roll
steer) come from the corner files through :func:`suspkit.sweep.design_point`
unless the file overrides them: :func:`suspkit.design.kinematics.axle_kinematics`
solves them (an explicit step, the first of the design chain) and records
where each one came from (``"file"`` or ``"kinematics"``). A :class:`Vehicle`
is the file's data only; reading it never runs the solver.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING

from suspkit.axle_file import AxleFile, is_axle_file
from suspkit.errors import SuspkitInputError
from suspkit.file_kinds import is_truck_table
from suspkit.hardpoints import PLAUSIBLE_RADIUS_MM, Corner, load_corner, named_file, read_toml
from suspkit.plausibility import check_vehicle_corners
from suspkit.struts.suspension import StrutSuspension, read_suspension
from suspkit.tire_coefficients import check_magic_formula
from suspkit.units import M_PER_MM, PA_PER_GPA
from suspkit.validation import Reader

if TYPE_CHECKING:
    from suspkit.point import DesignPoint

AXLES = ("front", "rear")

# Vehicle-file key -> (Kinematics field, DesignPoint field, factor to SI).
KINEMATIC_KEYS = {
    "track_mm": ("track_m", "track_mm", M_PER_MM),
    "roll_center_height_mm": ("roll_center_height_m", "roll_center_height_mm", M_PER_MM),
    "motion_ratio": ("motion_ratio", "spring_motion_ratio", 1.0),
    "damper_motion_ratio": ("damper_motion_ratio", "damper_motion_ratio", 1.0),
    "roll_camber_deg_per_deg": ("roll_camber_deg_per_deg", "roll_camber_deg_per_deg", 1.0),
    "roll_steer_deg_per_deg": ("roll_steer_deg_per_deg", "roll_steer_deg_per_deg", 1.0),
}
_TOP_KEYS = {"name", "model", "front", "rear", "wheelbase_mm", "mass", "steering", "cornering",
             "targets", "notes", "aero", "suspension", "circuit"}
_MASS_KEYS = {"total_kg", "sprung_kg", "cg_height_mm", "sprung_cg_height_mm",
              "cg_to_front_axle_mm", "sprung_cg_to_front_axle_mm", "unsprung_front_kg",
              "unsprung_rear_kg", "roll_inertia_kgm2", "pitch_inertia_kgm2",
              "yaw_inertia_kgm2", "wheel_spin_inertia_kgm2", "unsprung_cg_height_mm"}
# travel stops (docs/dynamics.md; absent: the 14-DOF model's documented defaults)
STOP_KEYS = ("bump_stop_travel_mm", "droop_stop_travel_mm", "bump_stop_rate_N_per_m",
             "droop_stop_rate_N_per_m")
# the kinematic keys an axle file gives (suspkit.linkage.dependent.AxleRollValues): beside
# ``axle = "..."`` they are an error (damper_motion_ratio is not among them: the file's)
AXLE_FILE_KEYS = ("track_mm", "roll_center_height_mm", "motion_ratio",
                  "roll_camber_deg_per_deg", "roll_steer_deg_per_deg")
_AXLE_KEYS = {"corner", "axle", "spring_rate_N_per_m", "wheel_rate_N_per_m", "damping_N_s_per_m",
              "wheel_damping_N_s_per_m", "brake_share", "drive_share", "arb", "tire",
              "compliance_steer_deg_per_kN", "compliance_steer_deg_per_kNm", *KINEMATIC_KEYS,
              *STOP_KEYS, "strut_spacing_mm"}
_SPRING_KEYS = ("spring_rate_N_per_m", "wheel_rate_N_per_m", "damping_N_s_per_m",
                "wheel_damping_N_s_per_m")
_TIRE_KEYS = {"radius_mm", "vertical_rate_N_per_m", "cornering_stiffness_N_per_deg",
              "camber_stiffness_N_per_deg", "aligning_stiffness_Nm_per_deg", "magic_formula"}
_ARB_RATE_KEYS = {"twist_rate_Nm_per_rad"}
_ARB_GEOMETRY_KEYS = {"diameter_mm", "wall_mm", "active_length_mm", "shear_modulus_GPa"}
_ARB_KEYS = {"roll_stiffness_Nm_per_rad", "lever_arm_mm", "motion_ratio",
             *_ARB_RATE_KEYS, *_ARB_GEOMETRY_KEYS}
_STEERING_KEYS = {"ratio", "stiffness_Nm_per_deg"}
_AERO_KEYS = {"frontal_area_m2", "side_area_m2", "drag_coefficient", "side_force_coefficient",
              "air_density_kg_m3", "center_of_pressure_height_mm",
              "center_of_pressure_ahead_of_cg_mm"}
_CORNERING_KEYS = {"lateral_acceleration_g", "speed_m_per_s", "radius_m", "bank_deg"}
# The stated range of every vehicle-file number (file units, by key; the checks
# of suspkit.validation): outside it is an error.
RANGES = {
    "wheelbase_mm": (100.0, 20000.0),
    "total_kg": (1.0, 1e6), "sprung_kg": (1.0, 1e6),
    "unsprung_front_kg": (0.1, 1e4), "unsprung_rear_kg": (0.1, 1e4),
    "cg_height_mm": (1.0, 10000.0), "sprung_cg_height_mm": (1.0, 10000.0),
    "cg_to_front_axle_mm": (0.0, 20000.0), "sprung_cg_to_front_axle_mm": (0.0, 20000.0),
    "roll_inertia_kgm2": (1e-3, 1e8), "pitch_inertia_kgm2": (1e-3, 1e8),
    "yaw_inertia_kgm2": (1e-3, 1e8), "wheel_spin_inertia_kgm2": (1e-5, 1e4),
    "spring_rate_N_per_m": (1.0, 1e8), "wheel_rate_N_per_m": (1.0, 1e8),
    "damping_N_s_per_m": (0.0, 1e7), "wheel_damping_N_s_per_m": (0.0, 1e7),
    "track_mm": (100.0, 6000.0), "roll_center_height_mm": (-2000.0, 2000.0),
    "strut_spacing_mm": (10.0, 6000.0),
    "motion_ratio": (0.0, 10.0), "damper_motion_ratio": (0.0, 10.0),
    "roll_camber_deg_per_deg": (-10.0, 10.0), "roll_steer_deg_per_deg": (-10.0, 10.0),
    "roll_stiffness_Nm_per_rad": (0.0, 1e8), "twist_rate_Nm_per_rad": (0.0, 1e8),
    "lever_arm_mm": (1.0, 2000.0), "diameter_mm": (1.0, 500.0), "wall_mm": (0.1, 250.0),
    "active_length_mm": (10.0, 5000.0), "shear_modulus_GPa": (1.0, 500.0),
    "vertical_rate_N_per_m": (1e3, 1e9),
    "cornering_stiffness_N_per_deg": (0.0, 1e6), "camber_stiffness_N_per_deg": (0.0, 1e6),
    "aligning_stiffness_Nm_per_deg": (0.0, 1e6),
    "ratio": (1.0, 100.0), "stiffness_Nm_per_deg": (0.0, 1e7),
    "lateral_acceleration_g": (-3.0, 3.0), "speed_m_per_s": (0.0, 150.0),
    "radius_m": (1.0, 1e5),
    "roll_gradient_deg_per_g": (0.0, 30.0), "front_roll_stiffness_share": (0.0, 1.0),
    "ride_frequency_front_hz": (0.0, 20.0), "ride_frequency_rear_hz": (0.0, 20.0),
    "ride_rate_front_N_per_m": (0.0, 1e8), "ride_rate_rear_N_per_m": (0.0, 1e8),
    "jounce_travel_mm": (0.0, 1000.0),
    "bump_stop_travel_mm": (1.0, 1000.0), "droop_stop_travel_mm": (1.0, 1000.0),
    "bump_stop_rate_N_per_m": (1.0, 1e10), "droop_stop_rate_N_per_m": (1.0, 1e10),
    "compliance_steer_deg_per_kN": (-10.0, 10.0), "compliance_steer_deg_per_kNm": (-100.0, 100.0),
    "max_arb_share": (0.0, 1.0),
    "unsprung_cg_height_mm": (1.0, 10000.0),
    "frontal_area_m2": (0.01, 100.0), "side_area_m2": (0.01, 500.0),
    "drag_coefficient": (0.01, 5.0), "side_force_coefficient": (0.01, 5.0),
    "air_density_kg_m3": (0.1, 5.0), "center_of_pressure_height_mm": (1.0, 10000.0),
    "center_of_pressure_ahead_of_cg_mm": (-20000.0, 20000.0),
}
TARGET_KEYS = {"roll_gradient_method", "roll_gradient_deg_per_g", "front_roll_stiffness_share",
               "ride_frequency_front_hz", "ride_frequency_rear_hz", "ride_rate_front_N_per_m",
               "ride_rate_rear_N_per_m", "jounce_travel_mm", "max_arb_share"}


@dataclass(frozen=True)
class Kinematics:
    """One axle's kinematic values at design, SI; ``source[field]`` is
    ``"file"`` or ``"kinematics"``.

    ``track_m``: between the contact points. ``roll_center_height_m``: above
    the ground. ``motion_ratio`` / ``damper_motion_ratio``: spring / damper
    length change per wheel-center travel, MR = -dL/ds (+ when the unit
    shortens in bump, spec section 1).
    ``roll_camber_deg_per_deg``: the left wheel's camber relative to the ground
    per degree of body roll (ISO roll, + = left side up; -1 for a wheel that
    stays parallel to the body, seed 002's "0.775" is -0.775);
    ``roll_steer_deg_per_deg``: road-wheel steer (+ left) per degree of body
    roll, mean of both wheels (as :func:`suspkit.sweep.design_point`).
    ``arb_motion_ratio``: the bar's drop-link travel per wheel travel, None
    without a bar link. ``point``: the corner's solved design point behind
    the ``"kinematics"`` values, None without a corner file.
    """

    track_m: float
    roll_center_height_m: float
    motion_ratio: float
    damper_motion_ratio: float
    roll_camber_deg_per_deg: float
    roll_steer_deg_per_deg: float
    arb_motion_ratio: float | None
    source: dict[str, str]
    point: DesignPoint | None = None


@dataclass(frozen=True)
class Tire:
    """One tire. ``radius_m``: loaded radius; rates per tire; cornering and
    camber stiffness in N/rad (the file gives N/deg); ``magic_formula``: the
    ``[axle.tire.magic_formula]`` table as read, for the dynamics model."""

    radius_m: float
    vertical_rate_N_per_m: float
    cornering_stiffness_N_per_rad: float | None = None
    camber_stiffness_N_per_rad: float | None = None
    aligning_stiffness_Nm_per_rad: float | None = None
    magic_formula: dict | None = None


@dataclass(frozen=True)
class AntiRollBar:
    """An axle's anti-roll bar in one of three forms (spec section 5):
    ``roll_stiffness_Nm_per_rad`` at the wheels; or a ``twist_rate_Nm_per_rad``;
    or a solid/hollow bar (``diameter_m``, ``wall_m`` None = solid,
    ``active_length_m``, ``shear_modulus_Pa``). The last two need the
    ``lever_arm_m`` and the drop link's ``motion_ratio`` (both taken from the
    corner's arb_link points when the file leaves them out)."""

    roll_stiffness_Nm_per_rad: float | None = None
    twist_rate_Nm_per_rad: float | None = None
    diameter_m: float | None = None
    wall_m: float | None = None
    active_length_m: float | None = None
    shear_modulus_Pa: float | None = None
    lever_arm_m: float | None = None
    motion_ratio: float | None = None
    lever_arm_from_corner: bool = False   # lever_arm_m measured on the corner's ARB points


@dataclass(frozen=True)
class Axle:
    """One axle's springs, dampers, bar, tire and split shares. Spring and
    damper values are per wheel; exactly one of ``spring_rate_N_per_m`` (at the
    spring) and ``wheel_rate_N_per_m`` is set, likewise for damping. ``corner``: the
    corner file of an independent axle; ``axle_file``: the axle file of a dependent one
    (at most one of the two; with neither the file gives the kinematic values)."""

    name: str
    corner: Corner | None
    tire: Tire
    spring_rate_N_per_m: float | None = None
    wheel_rate_N_per_m: float | None = None
    damping_N_s_per_m: float | None = None
    wheel_damping_N_s_per_m: float | None = None
    arb: AntiRollBar | None = None
    brake_share: float = 0.5
    drive_share: float = 0.5    # as the file reader's default
    overrides: dict[str, float] = field(default_factory=dict)
    stops: dict[str, float] = field(default_factory=dict)   # STOP_KEYS given (file units)
    compliance_steer_deg_per_kN: float | None = None   # 14-DOF model, ISO: steer + left
    #                                                     per kN of Fy (None: not given)
    compliance_steer_deg_per_kNm: float | None = None  # ... per kN m of Mz (ISO, + = left)
    source: str = "<vehicle>"
    axle_file: AxleFile | None = None   # ``axle = "..."``: a dependent axle (docs/axles.md)
    strut_spacing_m: float | None = None   # a solid axle's two struts apart (None: at the
    #                                        wheels, the track; struts only)

    def overrides_with_defaults(self) -> dict[str, float]:
        """The file's kinematic overrides (file units); without a corner file
        the damper acts where the spring does (with an axle file: at the spring's
        motion ratio the axle file gives, unless the file sets damper_motion_ratio)."""
        overrides = dict(self.overrides)
        if self.corner is None and "motion_ratio" in overrides:
            overrides.setdefault("damper_motion_ratio", overrides["motion_ratio"])
        return overrides

    def needs_arb_point(self) -> bool:
        """True when the bar's roll stiffness needs the corner's ARB motion ratio."""
        return (self.arb is not None and self.arb.motion_ratio is None
                and self.arb.roll_stiffness_Nm_per_rad is None)

    def with_overrides(self, **overrides: float) -> Axle:
        """A copy with kinematic values given as file overrides (file units:
        ``track_mm=771.0, motion_ratio=0.52``...)."""
        for key in overrides:
            if key not in KINEMATIC_KEYS:
                raise SuspkitInputError(f"not a kinematic key (one of {', '.join(KINEMATIC_KEYS)})",
                                        source=self.source, key=f"{self.name}.{key}")
        return replace(self, overrides={**self.overrides, **overrides})


@dataclass(frozen=True)
class MassProperties:
    """Masses (kg), CG positions (m) and inertias (kg m^2, sprung mass about
    its CG; None when the file omits them). CG heights are above the ground,
    CG distances are behind the front axle. Unsprung masses are per wheel, with
    their CG at the wheel center (height = tire radius) unless the file gives
    ``unsprung_cg_height_mm`` (one height for all four, e.g. a solid axle's beam);
    ``unsprung_cg_height_m`` is the mass-weighted height either way.
    ``file_keys``: the ``[mass]`` keys the file gave (the rest are derived)."""

    total_kg: float
    sprung_kg: float
    unsprung_front_kg: float
    unsprung_rear_kg: float
    cg_height_m: float
    sprung_cg_height_m: float
    cg_to_front_axle_m: float
    sprung_cg_to_front_axle_m: float
    roll_inertia_kgm2: float | None = None
    pitch_inertia_kgm2: float | None = None
    yaw_inertia_kgm2: float | None = None
    wheel_spin_inertia_kgm2: float | None = None
    unsprung_cg_height_m: float | None = None
    file_keys: frozenset[str] = frozenset()


@dataclass(frozen=True)
class Aero:
    """Aerodynamic data of the ``[aero]`` table, SI: areas (m^2), coefficients (-),
    air density (kg/m^3, default 1.25 as seed 003), the center of pressure's height
    above the ground and its distance ahead of the whole-vehicle CG (m; None: at the
    CG). Used by the heavy-vehicle model's drag and crosswind forces."""

    frontal_area_m2: float
    side_area_m2: float
    drag_coefficient: float
    side_force_coefficient: float
    air_density_kg_m3: float = 1.25
    center_of_pressure_height_m: float | None = None
    center_of_pressure_ahead_of_cg_m: float = 0.0


@dataclass(frozen=True)
class Cornering:
    """The steady turn the load-transfer report uses: a lateral acceleration
    (g, + = left turn) or a speed and radius on a road banked by ``bank_deg``
    (+ = the road's outside edge up, seed 002 Fig. 32)."""

    lateral_acceleration_g: float | None = None
    speed_m_per_s: float | None = None
    radius_m: float | None = None
    bank_deg: float = 0.0


@dataclass(frozen=True)
class Vehicle:
    """A whole vehicle in SI. ``front`` / ``rear`` are :class:`Axle`;
    ``targets`` the ``[targets]`` table (file units, keys in TARGET_KEYS;
    ``roll_gradient_method`` is a name, checked by :mod:`suspkit.design.chain`);
    ``model``: the file's ``model = "..."`` (a :mod:`suspkit.models` name, None:
    the default); ``aero``: the ``[aero]`` table, None without one;
    ``model_params``: a file in a model's own layout read as what that model runs on
    (the seed-004 truck's :class:`suspkit.struts.truck.TruckParams`), None for a
    vehicle-layout file."""

    name: str
    source: str
    wheelbase_m: float
    mass: MassProperties
    front: Axle
    rear: Axle
    steering_ratio: float | None = None
    steering_stiffness_Nm_per_rad: float | None = None
    cornering: Cornering = field(default_factory=Cornering)
    targets: dict[str, float | str] = field(default_factory=dict)
    model: str | None = None
    aero: Aero | None = None
    suspension: StrutSuspension | None = None    # None: springs, dampers and bars per axle
    model_params: object | None = None

    def axle(self, name: str) -> Axle:
        """The axle named ``"front"`` or ``"rear"`` (one of AXLES)."""
        if name not in AXLES:
            raise KeyError(f"no axle {name!r} (one of {', '.join(AXLES)})")
        return self.front if name == "front" else self.rear

    def with_overrides(self, front: dict | None = None, rear: dict | None = None) -> Vehicle:
        """A copy with kinematic overrides on either axle (file units)."""
        return replace(self, front=self.front.with_overrides(**(front or {})),
                       rear=self.rear.with_overrides(**(rear or {})))


def truck_vehicle_table(truck, data: dict) -> dict:
    """The vehicle-file table of a seed-004 truck (:class:`suspkit.struts.truck.TruckParams`
    read from the parsed ``data``): wheelbase l_f + l_r; the sprung mass at its CG
    (height h, l_f behind the front axle) and inertias as the truck gives them (its yaw
    inertia is the whole vehicle's); each solid axle's mass as two unsprung halves at the
    wheel centers; per axle the track 2 l_t, the roll center above the ground (h - h_1,
    the truck's one roll axis, or the axle file's) and the roll steer (0, or the axle
    file's), motion ratio 1 (a strut on a solid axle moves with the axle in bounce, the
    axle file's spring seats are not the truck's struts), no roll camber (a rigid beam),
    the struts ``strut_spacing_mm`` = 2 l_s apart; the tire at the rolling radius with the truck's
    tire rate and Magic Formula set; the truck's ``[circuit]`` on hydro-pneumatic struts."""
    mm = 1e3

    def axle(name: str) -> dict:
        return {"track_mm": 2.0 * getattr(truck, f"{name}_half_track_m") * mm,
                "roll_center_height_mm": truck.roll_center_height_m(name) * mm,
                "motion_ratio": 1.0, "roll_camber_deg_per_deg": 0.0,
                "roll_steer_deg_per_deg": getattr(truck, f"{name}_roll_steer_deg_per_deg"),
                "strut_spacing_mm": 2.0 * getattr(truck, f"{name}_strut_half_spacing_m") * mm,
                "tire": {"radius_mm": truck.rolling_radius_m * mm,
                         "vertical_rate_N_per_m": getattr(truck, f"{name}_tire_rate_N_per_m"),
                         "magic_formula": dict(truck.magic_formula)}}

    return {"name": truck.name, "model": data["model"],
            "wheelbase_mm": truck.wheelbase_m * mm,
            "mass": {"sprung_kg": truck.sprung_mass_kg,
                     "unsprung_front_kg": 0.5 * truck.front_axle_mass_kg,
                     "unsprung_rear_kg": 0.5 * truck.rear_axle_mass_kg,
                     "sprung_cg_height_mm": truck.cg_height_m * mm,
                     "sprung_cg_to_front_axle_mm": truck.cg_to_front_axle_m * mm,
                     "roll_inertia_kgm2": truck.roll_inertia_kgm2,
                     "pitch_inertia_kgm2": truck.pitch_inertia_kgm2,
                     "yaw_inertia_kgm2": truck.yaw_inertia_kgm2},
            "front": axle("front"), "rear": axle("rear"),
            "suspension": {"kind": "hydropneumatic"}, "circuit": data["circuit"]}


def load_vehicle(path: str | Path) -> Vehicle:
    """Read and validate a vehicle TOML file (corner and axle paths relative to it), or
    a seed-004 truck file (:func:`is_truck_table`)."""
    path = Path(path)
    return vehicle_from_dict(read_toml(path), source=str(path), base_dir=path.parent)


def vehicle_from_dict(data: dict, *, source: str = "<dict>",
                      base_dir: Path | None = None) -> Vehicle:
    """Validate a parsed vehicle table and build a :class:`Vehicle`."""
    reader = Reader(source, RANGES)
    if is_truck_table(data):            # the seed-004 truck's layout: its reader, then this
        from suspkit.struts.truck import truck_from_dict

        truck = truck_from_dict(data, source=source, base_dir=base_dir)
        return replace(vehicle_from_dict(truck_vehicle_table(truck, data), source=source),
                       model_params=truck)
    reader.keys(data, _TOP_KEYS, "")
    wheelbase_m = reader.positive(data, "wheelbase_mm", "") * 1e-3
    axle_tables = {axle: reader.table(data, axle, "") for axle in AXLES}
    corners = {axle: _corner(axle_tables[axle], axle, reader, base_dir) for axle in AXLES}
    axle_files = {axle: _axle_file(axle_tables[axle], axle, reader, base_dir) for axle in AXLES}
    suspension = read_suspension(reader, data)
    tires = {axle: _tire(axle_tables[axle], axle, reader, corners[axle] or axle_files[axle])
             for axle in AXLES}
    check_vehicle_corners(source=source, wheelbase_mm=wheelbase_m * 1e3, corners=corners,
                          tire_radius_mm={a: tires[a].radius_m * 1e3 for a in AXLES},
                          axle_files=axle_files)
    mass = _mass(reader.table(data, "mass", ""), wheelbase_m, tires, reader)
    axles = {axle: _axle(axle_tables[axle], axle, corners[axle], tires[axle], reader,
                         struts=suspension is not None, axle_file=axle_files[axle])
             for axle in AXLES}
    for share in ("brake_share", "drive_share"):
        total = getattr(axles["front"], share) + getattr(axles["rear"], share)
        given = any(share in axle_tables[a] for a in AXLES)
        if given and not math.isclose(total, 1.0, abs_tol=1e-6) and total != 0.0:
            reader.fail(f"front.{share}", f"front + rear must be 1 (or both 0), got {total:g}")
    steering = reader.table(data, "steering", "", required=False)
    reader.keys(steering, _STEERING_KEYS, "steering")
    ratio = reader.positive(steering, "ratio", "steering", required=False)
    stiffness = reader.positive(steering, "stiffness_Nm_per_deg", "steering", required=False)
    reader.string(data, "notes")
    name = reader.string(data, "name", default=Path(source).stem)
    model = reader.string(data, "model", default=None)
    return Vehicle(
        name=name, source=source, wheelbase_m=wheelbase_m, mass=mass,
        front=axles["front"], rear=axles["rear"], steering_ratio=ratio,
        steering_stiffness_Nm_per_rad=None if stiffness is None else math.degrees(stiffness),
        cornering=_cornering(reader.table(data, "cornering", "", required=False), reader),
        targets=_targets(reader.table(data, "targets", "", required=False), reader),
        model=model, aero=_aero(reader.table(data, "aero", "", required=False), reader),
        suspension=suspension,
    )


def _corner(table: dict, axle: str, reader: Reader, base_dir: Path | None) -> Corner | None:
    named = named_file(reader, table, "corner", axle, base_dir, "corner file")
    if named is None:
        return None
    path, data = named
    if is_axle_file(data):
        reader.fail(f"{axle}.corner", f"{path} is an axle file (kind = \"axle\"), not a "
                    f"corner file: name it with axle = \"{table['corner']}\"")
    return load_corner(path)


def _axle_file(table: dict, axle: str, reader: Reader, base_dir: Path | None
               ) -> AxleFile | None:
    """The axle file ``[axle] axle = "..."`` names, read and checked (its links must
    locate the axle: :func:`suspkit.linkage.dependent.load_checked_axle`); errors in
    it name it. With it the axle takes the kinematic keys of :data:`AXLE_FILE_KEYS`
    from it: a corner file or any of those keys beside it is an error."""
    if "axle" not in table:
        return None
    if "corner" in table:
        reader.fail(f"{axle}.axle", "give corner (an independent corner) or axle (a "
                    "dependent axle), not both")
    for key in AXLE_FILE_KEYS:
        if key in table:
            reader.fail(f"{axle}.{key}", f"given beside axle = \"{table['axle']}\", which "
                        f"gives it: leave one out")
    from suspkit.linkage.dependent import named_axle_file  # only for an axle file

    return named_axle_file(reader, table, "axle", axle, base_dir)


def _tire(axle_table: dict, axle: str, reader: Reader, corner: Corner | AxleFile | None
          ) -> Tire:
    """The axle's tire; its radius within PLAUSIBLE_RADIUS_MM, or, with a corner
    or axle file, checked against its wheel's by :func:`check_vehicle_corners`."""
    prefix = f"{axle}.tire"
    table = reader.table(axle_table, "tire", axle)
    reader.keys(table, _TIRE_KEYS, prefix)
    per_deg = {k: reader.positive(table, k, prefix, required=False)
               for k in ("cornering_stiffness_N_per_deg", "camber_stiffness_N_per_deg",
                         "aligning_stiffness_Nm_per_deg")}
    rad = {k: None if v is None else math.degrees(v) for k, v in per_deg.items()}
    radius_mm = reader.positive(table, "radius_mm", prefix,
                                bounds=None if corner else PLAUSIBLE_RADIUS_MM)
    magic = reader.table(table, "magic_formula", prefix, required=False) or None
    check_magic_formula(magic, reader, f"{prefix}.magic_formula")
    if magic and magic.get("unloaded_radius_mm", radius_mm) < radius_mm:
        reader.fail(f"{prefix}.magic_formula.unloaded_radius_mm",
                    f"{magic['unloaded_radius_mm']:g} mm is less than the loaded radius "
                    f"radius_mm = {radius_mm:g} mm")
    return Tire(
        radius_m=radius_mm * 1e-3,
        vertical_rate_N_per_m=reader.positive(table, "vertical_rate_N_per_m", prefix),
        cornering_stiffness_N_per_rad=rad["cornering_stiffness_N_per_deg"],
        camber_stiffness_N_per_rad=rad["camber_stiffness_N_per_deg"],
        aligning_stiffness_Nm_per_rad=rad["aligning_stiffness_Nm_per_deg"],
        magic_formula=magic,
    )


def _mass(table: dict, wheelbase_m: float, tires: dict[str, Tire],
          reader: Reader) -> MassProperties:
    reader.keys(table, _MASS_KEYS, "mass")
    unsprung = {a: reader.positive(table, f"unsprung_{a}_kg", "mass") for a in AXLES}
    unsprung_axles_kg = 2.0 * (unsprung["front"] + unsprung["rear"])
    which, value = reader.one_of(table, ("total_kg", "sprung_kg"), "mass")
    total = value if which == "total_kg" else value + unsprung_axles_kg
    sprung = total - unsprung_axles_kg
    if sprung <= 0.0:
        reader.fail("mass.total_kg", f"{total:g} kg leaves no sprung mass after the "
                    f"{unsprung_axles_kg:g} kg of unsprung mass")
    # Unsprung CGs: heights at the wheel centers (or the file's one height), x at the
    # axles (x behind the front axle).
    unsprung_h = reader.positive(table, "unsprung_cg_height_mm", "mass", required=False)
    unsprung_moment_z = (unsprung_axles_kg * unsprung_h * 1e-3 if unsprung_h is not None
                         else 2.0 * sum(unsprung[a] * tires[a].radius_m for a in AXLES))
    unsprung_moment_x = 2.0 * unsprung["rear"] * wheelbase_m

    def whole_and_sprung(keys: tuple[str, str], unsprung_moment: float) -> tuple[str, float, float]:
        """(key given, whole-vehicle CG coordinate, sprung CG coordinate) in m
        from whichever of the pair ``keys`` (whole, sprung) the file gives."""
        which, value = reader.one_of(table, keys, "mass")
        if which == keys[0]:
            whole = value * 1e-3
            return which, whole, (total * whole - unsprung_moment) / sprung
        sprung_coordinate = value * 1e-3
        return which, (sprung * sprung_coordinate + unsprung_moment) / total, sprung_coordinate

    _, cg_h, sprung_h = whole_and_sprung(("cg_height_mm", "sprung_cg_height_mm"),
                                         unsprung_moment_z)
    if sprung_h <= 0.0:
        reader.fail("mass.cg_height_mm", "puts the sprung mass's CG below the ground")
    which, cg_x, sprung_x = whole_and_sprung(("cg_to_front_axle_mm",
                                              "sprung_cg_to_front_axle_mm"), unsprung_moment_x)
    given_x = cg_x if which == "cg_to_front_axle_mm" else sprung_x
    for key, x in ((which, given_x), ("sprung_cg_to_front_axle_mm", sprung_x)):
        if not 0.0 < x < wheelbase_m:
            reader.fail(f"mass.{key}", f"{x * 1e3:g} mm is not between the axles "
                        f"(wheelbase {wheelbase_m * 1e3:g} mm)")
    inertias = {k: reader.positive(table, k, "mass", required=False)
                for k in ("roll_inertia_kgm2", "pitch_inertia_kgm2", "yaw_inertia_kgm2",
                          "wheel_spin_inertia_kgm2")}
    return MassProperties(
        total_kg=total, sprung_kg=sprung, unsprung_front_kg=unsprung["front"],
        unsprung_rear_kg=unsprung["rear"], cg_height_m=cg_h, sprung_cg_height_m=sprung_h,
        cg_to_front_axle_m=cg_x, sprung_cg_to_front_axle_m=sprung_x, **inertias,
        unsprung_cg_height_m=unsprung_moment_z / unsprung_axles_kg, file_keys=frozenset(table))


def _axle(table: dict, axle: str, corner: Corner | None, tire: Tire, reader: Reader, *,
          struts: bool = False, axle_file: AxleFile | None = None) -> Axle:
    """One axle; with hydro-pneumatic ``struts`` the [circuit] replaces its spring,
    damper and bar keys."""
    reader.keys(table, _AXLE_KEYS, axle)
    if struts:
        for key in (*_SPRING_KEYS, "arb"):
            if key in table:
                reader.fail(f"{axle}.{key}", 'replaced by [circuit] with [suspension] kind = '
                            '"hydropneumatic"')
    elif "strut_spacing_mm" in table:
        reader.fail(f"{axle}.strut_spacing_mm", 'the struts\' spacing needs [suspension] kind = '
                    '"hydropneumatic"')
    spacing = reader.positive(table, "strut_spacing_mm", axle, required=False)
    rate_key, rate = reader.one_of(table, ("spring_rate_N_per_m", "wheel_rate_N_per_m"), axle,
                                   required=not struts)
    damping_key, damping = reader.one_of(
        table, ("damping_N_s_per_m", "wheel_damping_N_s_per_m"), axle, required=False)
    for stop in ("bump", "droop"):
        if f"{stop}_stop_rate_N_per_m" in table and f"{stop}_stop_travel_mm" not in table:
            reader.fail(f"{axle}.{stop}_stop_rate_N_per_m",
                        f"needs {stop}_stop_travel_mm (the travel where the stop engages)")
    overrides = {}
    for key in KINEMATIC_KEYS:
        value = reader.number(table, key, axle, required=False,
                              positive=key in ("track_mm", "motion_ratio", "damper_motion_ratio"))
        if value is not None:
            overrides[key] = value
    return Axle(
        name=axle, corner=corner, tire=tire, **({rate_key: rate} if rate_key else {}),
        **({damping_key: damping} if damping_key else {}),
        arb=_arb(reader.table(table, "arb", axle, required=False), axle, reader, corner),
        brake_share=reader.fraction(table, "brake_share", axle, 0.5),
        drive_share=reader.fraction(table, "drive_share", axle, 0.5),
        overrides=overrides, source=reader.source,
        stops={key: reader.positive(table, key, axle) for key in STOP_KEYS if key in table},
        compliance_steer_deg_per_kN=reader.number(table, "compliance_steer_deg_per_kN", axle,
                                                  required=False),
        compliance_steer_deg_per_kNm=reader.number(table, "compliance_steer_deg_per_kNm", axle,
                                                   required=False),
        axle_file=axle_file, strut_spacing_m=None if spacing is None else spacing * M_PER_MM,
    )


def _arb(table: dict, axle: str, reader: Reader, corner: Corner | None
         ) -> AntiRollBar | None:
    if not table:
        return None
    prefix = f"{axle}.arb"
    reader.keys(table, _ARB_KEYS, prefix)
    forms = [name for name, keys in (("roll_stiffness", {"roll_stiffness_Nm_per_rad"}),
                                     ("twist_rate", _ARB_RATE_KEYS),
                                     ("geometry", _ARB_GEOMETRY_KEYS)) if keys & table.keys()]
    if len(forms) != 1:
        reader.fail(prefix, "give exactly one of roll_stiffness_Nm_per_rad, "
                    "twist_rate_Nm_per_rad, or diameter_mm + active_length_mm + "
                    "shear_modulus_GPa (+ wall_mm)")
    num = {k: reader.positive(table, k, prefix, required=False) for k in _ARB_KEYS}
    lever_from_corner = corner is not None and corner.has_arb and "lever_arm_mm" not in table
    if forms[0] != "roll_stiffness" and not lever_from_corner:
        reader.positive(table, "lever_arm_mm", prefix)
    if forms[0] == "geometry":
        for key in ("diameter_mm", "active_length_mm", "shear_modulus_GPa"):
            reader.positive(table, key, prefix)
        if num["wall_mm"] is not None and 2.0 * num["wall_mm"] >= num["diameter_mm"]:
            reader.fail(f"{prefix}.wall_mm", "must be less than half the diameter "
                        "(leave it out for a solid bar)")

    def si(key: str, factor: float) -> float | None:
        return None if num[key] is None else num[key] * factor

    return AntiRollBar(
        roll_stiffness_Nm_per_rad=num["roll_stiffness_Nm_per_rad"],
        twist_rate_Nm_per_rad=num["twist_rate_Nm_per_rad"],
        diameter_m=si("diameter_mm", M_PER_MM), wall_m=si("wall_mm", M_PER_MM),
        active_length_m=si("active_length_mm", M_PER_MM),
        shear_modulus_Pa=si("shear_modulus_GPa", PA_PER_GPA),
        lever_arm_m=(arb_lever_arm_mm(corner) * M_PER_MM if lever_from_corner
                     else si("lever_arm_mm", M_PER_MM)),
        motion_ratio=num["motion_ratio"],
        lever_arm_from_corner=lever_from_corner,
    )


def arb_lever_arm_mm(corner: Corner) -> float:
    """The bar's lever arm at design from a corner's ARB points: distance from
    ``arb_link_inner`` to the bar's axis (parallel to y through ``arb_pivot``)."""
    lever = corner.points["arb_link_inner"] - corner.points["arb_pivot"]
    return math.hypot(lever[0], lever[2])


def _aero(table: dict, reader: Reader) -> Aero | None:
    if not table:
        return None
    reader.keys(table, _AERO_KEYS, "aero")
    value = {k: reader.positive(table, k, "aero", required=k in (
        "frontal_area_m2", "side_area_m2", "drag_coefficient", "side_force_coefficient"))
        for k in _AERO_KEYS if k != "center_of_pressure_ahead_of_cg_mm"}
    ahead = reader.number(table, "center_of_pressure_ahead_of_cg_mm", "aero", required=False,
                          default=0.0)
    height = value["center_of_pressure_height_mm"]
    return Aero(frontal_area_m2=value["frontal_area_m2"], side_area_m2=value["side_area_m2"],
                drag_coefficient=value["drag_coefficient"],
                side_force_coefficient=value["side_force_coefficient"],
                air_density_kg_m3=value["air_density_kg_m3"] or 1.25,
                center_of_pressure_height_m=None if height is None else height * 1e-3,
                center_of_pressure_ahead_of_cg_m=ahead * 1e-3)


def _cornering(table: dict, reader: Reader) -> Cornering:
    reader.keys(table, _CORNERING_KEYS, "cornering")
    if not table:
        return Cornering()
    if "lateral_acceleration_g" in table:
        if {"speed_m_per_s", "radius_m"} & table.keys():
            reader.fail("cornering.lateral_acceleration_g",
                        "give lateral_acceleration_g or speed_m_per_s + radius_m, not both")
        if "bank_deg" in table:
            reader.fail("cornering.bank_deg", "a banked turn needs speed_m_per_s + radius_m "
                        "(lateral_acceleration_g is in the road plane already)")
        return Cornering(lateral_acceleration_g=reader.number(
            table, "lateral_acceleration_g", "cornering"))
    bank = reader.number(table, "bank_deg", "cornering", required=False, default=0.0)
    if abs(bank) >= 45.0:
        reader.fail("cornering.bank_deg", f"{bank:g} deg: degrees expected, under 45")
    return Cornering(speed_m_per_s=reader.positive(table, "speed_m_per_s", "cornering"),
                     radius_m=reader.positive(table, "radius_m", "cornering"), bank_deg=bank)


def check_targets(table: dict, *, source: str) -> dict[str, float | str]:
    """Validate a targets table (``[targets]`` keys, file units): numbers > 0,
    shares below 1, the method a string. Errors name ``source`` and the key."""
    return _targets(table, Reader(source, RANGES))


def _targets(table: dict, reader: Reader) -> dict[str, float | str]:
    reader.keys(table, TARGET_KEYS, "targets")
    targets: dict[str, float | str] = {}
    for key in table:
        if key == "roll_gradient_method":
            if not isinstance(table[key], str):
                reader.fail("targets.roll_gradient_method", "must be a string")
            targets[key] = table[key]
        else:
            targets[key] = reader.positive(table, key, "targets")
    for key in ("front_roll_stiffness_share", "max_arb_share"):
        if key in targets and targets[key] >= 1.0:
            reader.fail(f"targets.{key}", f"must be between 0 and 1, got {targets[key]:g}")
    return targets
