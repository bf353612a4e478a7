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
from suspkit.hardpoints import read_toml
from suspkit.struts.circuit import Circuit, Strut
from suspkit.struts.modes import StrutLayout, circuit_mode_rates, u1bar_bars
from suspkit.struts.suspension import CircuitSettings, read_circuit
from suspkit.tire_coefficients import DEFAULT_MAGIC_FORMULA, magic_formula_vector
from suspkit.units import G_M_S2
from suspkit.validation import Reader

MODEL_NAME = "hydropneumatic-14dof"     # ``model = "..."`` of the truck's file

# the fixture's tires (spec 6.3): C_s = 10 Fz, C_alpha = 6 Fz per rad, peak = mu Fz;
# the MF shape factors of suspkit's default set, the friction scaled per tire by mu
FIXTURE_MAGIC_FORMULA = {**DEFAULT_MAGIC_FORMULA, "PDX1": 1.0, "PDY1": 1.0, "PKX1": 10.0,
                         "PKY1": -6.0, "PDY3": 0.0, "PVY3": 0.0, "PHY3": 0.0}


@dataclass(frozen=True)
class TruckParams:
    """Seed 004's 14-DOF truck (spec 6.2): masses kg, inertias kg m^2 (sprung about its
    CG, axles in roll, wheels in spin), lengths m, tire rates N/m and dampings N s/m
    per tire position, bars N m/rad (body against axle; None: U1bar sizes them, others
    none), struts and circuit."""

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


def truck_from_dict(data: dict, source: str = "<truck>") -> TruckParams:
    """:class:`TruckParams` from a parsed vehicle file of ``model =
    "hydropneumatic-14dof"`` (layout: ``hardpoints/hydropneumatic_truck.toml``); every
    problem is one :class:`SuspkitInputError` naming the file and key."""
    read = Reader(source)
    read.keys(data, ("model", "name", *_SECTIONS, "tire", "circuit"), required=(*_SECTIONS,
                                                                                "circuit"))
    values: dict = {}
    for section, keys in _SECTIONS.items():
        table = read.table(data, section)
        read.keys(table, keys + _NON_NEGATIVE[section], section)
        for key in keys:
            values[key] = read.positive(table, key, section)
        for key in _NON_NEGATIVE[section]:
            values[key] = read.number(table, key, section, required=False, default=0.0,
                                      bounds=(0.0, 1e9))
    if not values["cg_above_roll_axis_m"] < values["cg_height_m"]:
        read.fail("geometry.cg_above_roll_axis_m", "must be below cg_height_m")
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


def load_truck(path: str | Path) -> TruckParams:
    """Read a ``hydropneumatic-14dof`` vehicle file; bad input raises
    :class:`SuspkitInputError` naming the file and key."""
    path = Path(path)
    data = read_toml(path)
    if data.get("model") != MODEL_NAME:
        raise SuspkitInputError(f"model must be {MODEL_NAME!r}, got {data.get('model')!r}",
                                source=str(path), key="model")
    return truck_from_dict(data, source=str(path))
