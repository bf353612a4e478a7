"""Hydro-pneumatic struts as the suspension of a vehicle file: the ``[circuit]`` table
(read here for both the seed-004 truck and ``[suspension] kind = "hydropneumatic"`` of
any vehicle file), its settings, and the circuit it builds for given strut loads."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from suspkit.struts.circuit import (
    CIRCUIT_RANGES,
    CONFIGURATIONS,
    STRUT_RANGES,
    Circuit,
    Strut,
    check_gas_stroke,
    check_valve_area,
    configuration,
    configuration_layout,
    incidence_matrix,
)
from suspkit.struts.modes import (
    ModeRates,
    StrutLayout,
    mode_rates_from_matrices,
    u1bar_bars,
)
from suspkit.validation import Reader

SUSPENSION_KINDS = ("springs", "hydropneumatic")


@dataclass(frozen=True)
class CircuitSettings:
    """The circuit data a vehicle file gives besides the struts: ``configuration``
    (U1, U1bar, C1, C2, C3, C1r, roll-plane, pitch-plane), gas volume per circuit
    (m^3), polytropic index, ambient pressure (Pa; 0 takes gauge pressures as the gas
    law's, as the spec's reference numbers do), orifice discharge coefficient, oil
    density (kg/m^3) and the oil lines' laminar (Pa s/m^3) and turbulent (Pa s^2/m^6)
    losses (0: none)."""

    configuration: str = "C1"
    gas_volume_m3: float = 7.772e-4
    polytropic_index: float = 1.4
    ambient_pressure_Pa: float = 0.0
    discharge_coefficient: float = 0.7
    oil_density_kg_m3: float = 860.0
    line_laminar_Pa_s_per_m3: float = 0.0
    line_turbulent_Pa_s2_per_m6: float = 0.0

    def build(self, front: Strut, rear: Strut, loads_N, name: str | None = None,
              source: str = "<circuit>") -> Circuit:
        """The :class:`Circuit` of configuration ``name`` (default: this one's) for the
        struts carrying ``loads_N`` (fl, fr, rl, rr) at ride height."""
        return configuration(name or self.configuration, front, rear, loads_N,
                             gas_volume_m3=self.gas_volume_m3,
                             polytropic_index=self.polytropic_index,
                             ambient_pressure_Pa=self.ambient_pressure_Pa,
                             discharge_coefficient=self.discharge_coefficient,
                             oil_density_kg_m3=self.oil_density_kg_m3,
                             line_laminar_Pa_s_per_m3=self.line_laminar_Pa_s_per_m3,
                             line_turbulent_Pa_s2_per_m6=self.line_turbulent_Pa_s2_per_m6,
                             source=source)


@dataclass(frozen=True)
class StrutSuspension:
    """``[suspension] kind = "hydropneumatic"`` of a vehicle file: the struts (one
    design per axle, acting at the wheel through the axle's motion ratio), the circuit
    settings and the file's bars (N m/rad at the wheels; None: none, or sized by the
    U1bar rule)."""

    settings: CircuitSettings
    front_strut: Strut
    rear_strut: Strut
    front_arb_Nm_per_rad: float | None = None
    rear_arb_Nm_per_rad: float | None = None

    def circuit(self, strut_loads_N, name: str | None = None, source="<vehicle>") -> Circuit:
        return self.settings.build(self.front_strut, self.rear_strut, strut_loads_N, name,
                                   source)


_STRUT_KEYS = ("bore_m", "rod_m", "damping_N_s_per_m", "orifice_area_m2", "check_area_m2")
_BARS = ("front_arb_Nm_per_rad", "rear_arb_Nm_per_rad")
_SETTINGS = tuple(CircuitSettings.__dataclass_fields__)


def read_circuit(read: Reader, data: dict
                 ) -> tuple[CircuitSettings, dict[str, Strut], tuple[float | None, float | None]]:
    """(settings, {"front": strut, "rear": strut}, (front bar, rear bar)) of the file's
    ``[circuit]`` table, every key checked."""
    circuit = read.table(data, "circuit")
    read.keys(circuit, (*_SETTINGS, *_BARS, "front_strut", "rear_strut"), "circuit")
    struts = {}
    for axle in ("front", "rear"):
        where = f"circuit.{axle}_strut"
        table = read.table(circuit, f"{axle}_strut", "circuit")
        read.keys(table, _STRUT_KEYS, where, required=_STRUT_KEYS[:3])
        bore = read.number(table, "bore_m", where, bounds=STRUT_RANGES["bore_m"])
        rod = read.number(table, "rod_m", where, bounds=STRUT_RANGES["rod_m"])
        if not rod < bore:
            read.fail(where, "needs rod_m < bore_m")
        valve = {k: check_valve_area(read.number(table, k, where, bounds=STRUT_RANGES[k]),
                                     read.source, f"{where}.{k}")
                 for k in _STRUT_KEYS[3:] if k in table}
        struts[axle] = Strut.from_diameters(
            bore, rod, read.number(table, "damping_N_s_per_m", where,
                                   bounds=STRUT_RANGES["damping_N_s_per_m"]), **valve)
    settings = {k: read.number(circuit, k, "circuit", bounds=CIRCUIT_RANGES[k])
                for k in _SETTINGS[1:] if k in circuit}
    settings["configuration"] = read.choice(circuit, "configuration", CONFIGURATIONS, "circuit",
                                            default="C1", what="configuration")
    bars = tuple(read.number(circuit, k, "circuit", required=False, bounds=(0.0, 1e9))
                 for k in _BARS)
    settings = CircuitSettings(**settings)
    four, topology, _ = configuration_layout(settings.configuration, struts["front"],
                                             struts["rear"], read.source)
    check_gas_stroke(incidence_matrix(four, topology), settings.gas_volume_m3, read.source)
    return settings, struts, bars


def read_suspension(read: Reader, data: dict) -> StrutSuspension | None:
    """The vehicle file's ``[suspension]`` choice: None for springs (the default),
    a :class:`StrutSuspension` for ``kind = "hydropneumatic"`` (then ``[circuit]`` is
    required; without it a ``[circuit]`` table is an error)."""
    table = read.table(data, "suspension", required=False)
    read.keys(table, ("kind",), "suspension")
    kind = read.choice(table, "kind", SUSPENSION_KINDS, "suspension", default="springs",
                       what="suspension kind")
    if kind == "springs":
        if "circuit" in data:
            read.fail("circuit", 'a [circuit] needs [suspension] kind = "hydropneumatic"')
        return None
    settings, struts, bars = read_circuit(read, data)
    return StrutSuspension(settings, struts["front"], struts["rear"], *bars)


@dataclass(frozen=True)
class StrutSetup:
    """A vehicle's struts at its static state: the circuit (strut level), the motion
    ratios (strut compression / wheel travel, fl fr rl rr), the wheel-level linearised
    stiffness and damping matrices (N/m, N s/m: K_w = R K R, R = diag(MR)) and the bars
    (front, rear, N m/rad at the wheels)."""

    circuit: Circuit
    motion_ratios: np.ndarray
    wheel_stiffness_N_per_m: np.ndarray
    wheel_damping_N_s_per_m: np.ndarray
    bars_Nm_per_rad: tuple[float, float]

    def modes(self, layout: StrutLayout) -> ModeRates:
        """Bounce, roll, pitch and warp rates at the wheels (``layout``: half tracks)."""
        return mode_rates_from_matrices(self.wheel_stiffness_N_per_m,
                                        self.wheel_damping_N_s_per_m, layout,
                                        *self.bars_Nm_per_rad)


def strut_setup(suspension: StrutSuspension, *, motion_ratios: tuple[float, float],
                corner_sprung_N: tuple[float, float], layout: StrutLayout,
                source: str = "<vehicle>") -> StrutSetup:
    """The :class:`StrutSetup` of a vehicle whose wheels (``layout``: CG to axles and half
    tracks) carry ``corner_sprung_N`` (front, rear) of sprung weight through struts at
    ``motion_ratios`` (front, rear): strut loads = wheel load / MR. Bars: the file's, or
    for U1bar without them the seed's rule (U1 + bars = C1 in roll, split as C1)."""
    mr = np.array([motion_ratios[0]] * 2 + [motion_ratios[1]] * 2, dtype=float)
    loads = np.array([corner_sprung_N[0]] * 2 + [corner_sprung_N[1]] * 2) / mr

    def at_wheels(circuit: Circuit) -> tuple[np.ndarray, np.ndarray]:
        r = np.diag(mr)
        return r @ circuit.stiffness_N_per_m() @ r, r @ circuit.damping_N_s_per_m() @ r

    circuit = suspension.circuit(loads, source=source)
    k, c = at_wheels(circuit)
    bars = (suspension.front_arb_Nm_per_rad, suspension.rear_arb_Nm_per_rad)
    if bars == (None, None) and suspension.settings.configuration == "U1bar":
        rates = {name: mode_rates_from_matrices(*at_wheels(suspension.circuit(loads, name,
                                                                              source)), layout)
                 for name in ("C1", "U1")}
        bars = u1bar_bars(rates["C1"], rates["U1"])
    bars = tuple(b or 0.0 for b in bars)
    return StrutSetup(circuit, mr, k, c, bars)
