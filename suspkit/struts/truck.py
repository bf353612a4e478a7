"""The two-axle solid-axle truck of seed 004 (Cao, Rakheja & Su, Part 2) as typed
parameters, and its file layout (``hardpoints/hydropneumatic_truck.toml``), which the
one vehicle reader (:func:`suspkit.vehicle.load_vehicle`) reads through
:func:`truck_from_dict` (a component below the vehicle reader and both models).

Geometry in the seed's terms (spec 1.3), SI: l_f, l_r from the sprung CG to the
axles; strut half spacings l_sf, l_sr; half tracks l_tf, l_tr; h the sprung CG
height above the ground and h_1 above the roll axis. Tire values per tire position
(the rear position is a twin tire).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from suspkit.errors import SuspkitInputError
from suspkit.file_kinds import TRUCK_MODEL
from suspkit.hardpoints import read_toml
from suspkit.struts.circuit import Circuit, Strut
from suspkit.struts.modes import StrutLayout, circuit_mode_rates, u1bar_bars
from suspkit.struts.suspension import CircuitSettings, read_circuit
from suspkit.tire_coefficients import DEFAULT_MAGIC_FORMULA, magic_formula_vector
from suspkit.units import G_M_S2
from suspkit.validation import Reader

# the fixture's tires (spec 6.3): C_s = 10 Fz, C_alpha = 6 Fz per rad, peak = mu Fz;
# the MF shape factors of suspkit's default set, the friction scaled per tire by mu
FIXTURE_MAGIC_FORMULA = {**DEFAULT_MAGIC_FORMULA, "PDX1": 1.0, "PDY1": 1.0, "PKX1": 10.0,
                         "PKY1": -6.0, "PDY3": 0.0, "PVY3": 0.0, "PHY3": 0.0}


@dataclass(frozen=True)
class TruckParams:
    """Seed 004's 14-DOF truck (spec 6.2): masses kg, inertias kg m^2 (sprung about its
    CG, axles in roll, wheels in spin), lengths m, tire rates N/m and dampings N s/m
    per tire position, bars N m/rad (body against axle; None: U1bar sizes them, others
    none), struts and circuit.

    An axle whose file names an axle file (``[geometry] front_axle`` / ``rear_axle``,
    docs/axles.md) takes its half track, its kinematic roll center's height above the
    ground (``*_roll_center_height_m``) and its roll steer (road-wheel steer + left per
    degree of body roll relative to the axle, ISO) from
    :func:`suspkit.linkage.dependent.axle_roll_values` (``*_axle_file``: its path);
    without, the roll center is the truck's one roll axis, h - h_1, and there is no roll
    steer. ``cg_above_roll_axis_m`` (h_1) is the sprung CG over the roll axis (the line
    through the two roll centers) at the CG."""

    name: str
    sprung_mass_kg: float
    front_axle_mass_kg: float
    rear_axle_mass_kg: float
    roll_inertia_kgm2: float
    pitch_inertia_kgm2: float
    yaw_inertia_kgm2: float
    front_axle_roll_inertia_kgm2: float
    rear_axle_roll_inertia_kgm2: float
    cg_to_front_axle_m: float
    cg_to_rear_axle_m: float
    front_strut_half_spacing_m: float
    rear_strut_half_spacing_m: float
    front_half_track_m: float
    rear_half_track_m: float
    cg_height_m: float
    cg_above_roll_axis_m: float
    front_tire_rate_N_per_m: float
    rear_tire_rate_N_per_m: float
    front_tire_damping_N_s_per_m: float
    rear_tire_damping_N_s_per_m: float
    front_wheel_inertia_kgm2: float
    rear_wheel_inertia_kgm2: float
    rolling_radius_m: float
    front_strut: Strut
    rear_strut: Strut
    circuit: CircuitSettings = CircuitSettings()
    roll_yaw_product_kgm2: float = 0.0
    front_arb_Nm_per_rad: float | None = None
    rear_arb_Nm_per_rad: float | None = None
    magic_formula: dict = field(default_factory=lambda: dict(FIXTURE_MAGIC_FORMULA))
    gravity_m_s2: float = G_M_S2
    source: str = "<truck>"          # the file it was read from (errors name it)
    front_roll_center_height_m: float | None = None     # None (no axle file): h - h_1
    rear_roll_center_height_m: float | None = None
    front_roll_steer_deg_per_deg: float = 0.0
    rear_roll_steer_deg_per_deg: float = 0.0
    front_axle_file: str | None = None
    rear_axle_file: str | None = None

    def roll_center_height_m(self, axle: str) -> float:
        """The kinematic roll center of ``axle`` above the ground (m)."""
        given = getattr(self, f"{axle}_roll_center_height_m")
        return self.cg_height_m - self.cg_above_roll_axis_m if given is None else given

    @property
    def wheelbase_m(self) -> float:
        return self.cg_to_front_axle_m + self.cg_to_rear_axle_m

    @property
    def total_mass_kg(self) -> float:
        return self.sprung_mass_kg + self.front_axle_mass_kg + self.rear_axle_mass_kg

    def static_strut_loads_N(self) -> np.ndarray:
        """Static strut loads (fl, fr, rl, rr), N: the sprung weight split by the axle
        distances (the struts carry the sprung mass only)."""
        w = self.sprung_mass_kg * self.gravity_m_s2 / (2.0 * self.wheelbase_m)
        return np.array([w * self.cg_to_rear_axle_m] * 2 + [w * self.cg_to_front_axle_m] * 2)

    def layout(self) -> StrutLayout:
        return StrutLayout(self.cg_to_front_axle_m, self.cg_to_rear_axle_m,
                           self.front_strut_half_spacing_m, self.rear_strut_half_spacing_m)

    def with_configuration(self, name: str) -> TruckParams:
        """The same truck with circuit configuration ``name``."""
        return replace(self, circuit=replace(self.circuit, configuration=name))

    def build_circuit(self, name: str | None = None) -> Circuit:
        """The :class:`Circuit` of configuration ``name`` (default: the file's)."""
        return self.circuit.build(self.front_strut, self.rear_strut,
                                  self.static_strut_loads_N(), name, self.source)

    def bars_Nm_per_rad(self) -> tuple[float, float]:
        """(front, rear) anti-roll bar stiffness: the file's, or for U1bar without them
        the seed's rule (roll stiffness of U1 + bars = C1's, split as C1's)."""
        if self.front_arb_Nm_per_rad is not None or self.rear_arb_Nm_per_rad is not None:
            return (self.front_arb_Nm_per_rad or 0.0, self.rear_arb_Nm_per_rad or 0.0)
        if self.circuit.configuration != "U1bar":
            return 0.0, 0.0
        layout = self.layout()
        return u1bar_bars(circuit_mode_rates(self.build_circuit("C1"), layout),
                          circuit_mode_rates(self.build_circuit("U1"), layout))


_SECTIONS = {
    "mass": ("sprung_mass_kg", "front_axle_mass_kg", "rear_axle_mass_kg", "roll_inertia_kgm2",
             "pitch_inertia_kgm2", "yaw_inertia_kgm2", "front_axle_roll_inertia_kgm2",
             "rear_axle_roll_inertia_kgm2"),
    "geometry": ("cg_to_front_axle_m", "cg_to_rear_axle_m", "front_strut_half_spacing_m",
                 "rear_strut_half_spacing_m", "front_half_track_m", "rear_half_track_m",
                 "cg_height_m"),
    "tires": ("front_tire_rate_N_per_m", "rear_tire_rate_N_per_m",
              "front_wheel_inertia_kgm2", "rear_wheel_inertia_kgm2", "rolling_radius_m"),
}
# keys that may be zero (or absent, with the default)
_NON_NEGATIVE = {"mass": ("roll_yaw_product_kgm2",), "geometry": ("cg_above_roll_axis_m",),
                 "tires": ("front_tire_damping_N_s_per_m", "rear_tire_damping_N_s_per_m")}
AXLE_FILE_KEYS = ("front_axle", "rear_axle")      # [geometry]: an axle file per axle


def truck_from_dict(data: dict, source: str = "<truck>",
                    base_dir: Path | None = None) -> TruckParams:
    """:class:`TruckParams` from a parsed vehicle file of ``model =
    "hydropneumatic-14dof"`` (layout: ``hardpoints/hydropneumatic_truck.toml``; axle
    files relative to ``base_dir``); every problem is one :class:`SuspkitInputError`
    naming the file and key."""
    read = Reader(source)
    read.keys(data, ("model", "name", *_SECTIONS, "tire", "circuit"), required=(*_SECTIONS,
                                                                                "circuit"))
    values: dict = {}
    axles = _axle_files(read, read.table(data, "geometry"), base_dir)
    for section, keys in _SECTIONS.items():
        table = read.table(data, section)
        given = [k for k in keys if not (k.endswith("_half_track_m")
                                         and axles[k.split("_")[0]] is not None)]
        read.keys(table, given + list(_NON_NEGATIVE[section])
                  + (list(AXLE_FILE_KEYS) if section == "geometry" else []), section)
        for key in given:
            values[key] = read.positive(table, key, section)
        for key in _NON_NEGATIVE[section]:
            values[key] = read.number(table, key, section, required=False, default=0.0,
                                      bounds=(0.0, 1e9))
    if not values["cg_above_roll_axis_m"] < values["cg_height_m"]:
        read.fail("geometry.cg_above_roll_axis_m", "must be below cg_height_m")
    values.update(_axle_values(read, data["geometry"], axles, values))
    settings, struts, bars = read_circuit(read, data)
    tire = read.table(data, "tire", required=False)
    read.keys(tire, ("magic_formula",), "tire")
    mf = {**FIXTURE_MAGIC_FORMULA, **read.table(tire, "magic_formula", "tire", required=False)}
    magic_formula_vector(mf, source=source, key="tire.magic_formula")     # checks the names
    name = read.string(data, "name", default=Path(source).stem)
    truck = TruckParams(name=name, front_strut=struts["front"], rear_strut=struts["rear"],
                        circuit=settings, magic_formula=mf, front_arb_Nm_per_rad=bars[0],
                        rear_arb_Nm_per_rad=bars[1], source=source, **values)
    truck.build_circuit()       # pressures positive, valves realisable: fail at load time
    return truck


def _axle_files(read: Reader, geometry: dict, base_dir: Path | None) -> dict:
    """{axle: AxleFile or None} of ``[geometry] front_axle`` / ``rear_axle``; beside one,
    that axle's ``*_half_track_m`` is an error (the axle file gives it)."""
    if not any(k in geometry for k in AXLE_FILE_KEYS):
        return {"front": None, "rear": None}
    from suspkit.linkage.dependent import named_axle_file  # only for an axle file

    out = {}
    for key in AXLE_FILE_KEYS:
        axle = key.split("_")[0]
        if key in geometry and f"{axle}_half_track_m" in geometry:
            read.fail(f"geometry.{axle}_half_track_m", f"given beside {key} = "
                      f"\"{geometry[key]}\", which gives it: leave one out")
        out[axle] = named_axle_file(read, geometry, key, "geometry", base_dir)
    if all(out.values()) and "cg_above_roll_axis_m" in geometry:
        read.fail("geometry.cg_above_roll_axis_m", "both axles name axle files, whose roll "
                  "centers give the roll axis: leave it out")
    return out


def _axle_values(read: Reader, geometry: dict, axles: dict, values: dict) -> dict:
    """The TruckParams fields of the axle files (half tracks, roll centers, roll steer,
    their paths) and, with both, h_1 from the roll axis through their roll centers."""
    out: dict = {}
    if not any(axles.values()):
        return out
    from suspkit.linkage.dependent import axle_roll_values
    from suspkit.plausibility import tire_radius_mismatch

    heights = {}
    for axle, file in axles.items():
        if file is None:       # the file's one roll axis at this axle
            heights[axle] = out[f"{axle}_roll_center_height_m"] = (
                values["cg_height_m"] - values["cg_above_roll_axis_m"])
            continue
        allowed = tire_radius_mismatch(values["rolling_radius_m"] * 1e3, file.wheel_radius_mm)
        if allowed is not None:
            read.fail("tires.rolling_radius_m", f"{values['rolling_radius_m']:g} m, but the "
                      f"axle file {file.source} has wheel.radius = {file.wheel_radius_mm:g} "
                      f"mm (more than {allowed:g} mm apart)")
        kin = axle_roll_values(file)
        out[f"{axle}_half_track_m"] = 0.5 * kin.track_mm * 1e-3
        heights[axle] = out[f"{axle}_roll_center_height_m"] = kin.roll_center_height_mm * 1e-3
        out[f"{axle}_roll_steer_deg_per_deg"] = kin.roll_steer_deg_per_deg
        out[f"{axle}_axle_file"] = file.source
    lf, lr = values["cg_to_front_axle_m"], values["cg_to_rear_axle_m"]
    axis = (heights["front"] * lr + heights["rear"] * lf) / (lf + lr)
    h1 = values["cg_height_m"] - axis
    if not 0.0 <= h1 < values["cg_height_m"]:
        read.fail("geometry.cg_height_m", f"the roll axis through the axle files' roll "
                  f"centers is {axis * 1e3:.1f} mm high at the sprung CG, not below the CG "
                  f"and above the ground")
    out["cg_above_roll_axis_m"] = h1
    return out


def load_truck(path: str | Path) -> TruckParams:
    """Read a ``hydropneumatic-14dof`` vehicle file; bad input raises
    :class:`SuspkitInputError` naming the file and key."""
    path = Path(path)
    data = read_toml(path)
    if data.get("model") != TRUCK_MODEL:
        raise SuspkitInputError(f"model must be {TRUCK_MODEL!r}, got {data.get('model')!r}",
                                source=str(path), key="model")
    return truck_from_dict(data, source=str(path), base_dir=path.parent)
