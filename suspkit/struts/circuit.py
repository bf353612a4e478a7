"""Hydro-pneumatic struts and the fluid circuit joining them (spec
``hydropneumatic-14dof.md`` section 4).

Strut i (order fl, fr, rl, rr) has a piston (bore) chamber of area ``A_p`` and an
annular (rod-side) chamber of area ``A_a = A_p - A_r``. A compression x_i (jounce +,
m) shrinks the piston chamber by ``A_p x`` and enlarges the annulus by ``A_a x``.
Each chamber belongs to one *circuit* c, a body of oil ending in gas of volume V_c;
the incidence matrix B (4 x N) has ``+A_p`` where strut i's piston chamber is in c,
``-A_a`` for its annulus and ``A_r`` when both are (an unconnected strut). With
incompressible oil ``dV_c/dt = -b_c . dx/dt``, the gas follows the polytropic law
``p_c + p_amb = (p_c0 + p_amb) (V_c0 / V_c)^n`` and the strut forces (+ pushing the
body up, N) are

    F = B p + sum_v g_v dp_v(g_v . dx/dt)

with one row g_v per damping valve or line: a valve in an unconnected strut's piston
passes ``A_a dx_i``; a *line* valve between a circuit's oil and its gas passes the
circuit's net flow ``b_c . dx`` (damping with the same mode pattern as the
stiffness); a *port* valve sits at one chamber (``A_p e_i`` or ``-A_a e_i``: the same
damping in every mode). Each passage drops ``dp = r Q + k Q |Q|`` (Pa; laminar
bleed r, turbulent orifice ``k = rho / (2 (C_d A)^2)`` with a check valve adding
area in one flow direction). Gauge pressures in Pa, volumes in m^3, SI throughout.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from suspkit.errors import SuspkitInputError
from suspkit.validation import check_number

CORNERS = ("fl", "fr", "rl", "rr")
FL, FR, RL, RR = range(4)

# chamber routing (piston circuit, annulus circuit) per strut, fl fr rl rr
TOPOLOGIES: dict[str, tuple[tuple[int, ...], tuple[int, ...]]] = {
    "unconnected": ((0, 1, 2, 3), (0, 1, 2, 3)),
    # fl_P+fr_A, fr_P+fl_A, rl_P+rr_A, rr_P+rl_A
    "roll-plane": ((0, 1, 2, 3), (1, 0, 3, 2)),
    # fl_P+rl_A, fr_P+rr_A, rl_P+fl_A, rr_P+fr_A
    "pitch-plane": ((0, 1, 2, 3), (2, 3, 0, 1)),
    # X: fl_P+rr_A, fr_P+rl_A, rl_P+fr_A, rr_P+fl_A
    "x": ((0, 1, 2, 3), (3, 2, 1, 0)),
}
# where the damping valves sit (module docstring); "hybrid": port valves on the front
# struts, line valves sized for the rear struts' damping (the C3 reading, docs)
VALVE_PLACEMENTS = ("piston", "line", "port", "hybrid")

#: The physical ranges of the circuit's settings, the one place they are stated: the
#: file key under ``[circuit]`` -> (low, high) inclusive, in the key's unit. Read at
#: load time (:func:`suspkit.struts.suspension.read_circuit`) and checked again
#: by :func:`build_circuit` for a circuit built in Python. Ambient pressure 0 takes the
#: gauge pressures as the gas law's (the spec's reference numbers); a negative one
#: makes the gas law's absolute pressure, and so the rates, negative.
CIRCUIT_RANGES: dict[str, tuple[float, float]] = {
    "gas_volume_m3": (1e-6, 1.0),                  # 1 cm^3 .. 1000 l per circuit
    "polytropic_index": (1.0, 1.67),               # isothermal .. adiabatic monatomic gas
    "ambient_pressure_Pa": (0.0, 2e5),
    "discharge_coefficient": (0.1, 1.0),           # 0 would be a closed orifice
    "oil_density_kg_m3": (500.0, 2000.0),
    "line_laminar_Pa_s_per_m3": (0.0, 1e13),
    "line_turbulent_Pa_s2_per_m6": (0.0, 1e17),
}
#: The strut table's ranges (``[circuit.front_strut]`` / ``rear_strut``), as above.
STRUT_RANGES: dict[str, tuple[float, float]] = {
    "bore_m": (0.005, 1.0),
    "rod_m": (0.001, 1.0),
    "damping_N_s_per_m": (0.0, 1e9),
    "orifice_area_m2": (0.0, 0.1),
    "check_area_m2": (0.0, 0.1),
}
#: Least orifice or check-valve area (m^2) other than 0 (none): 0.01 mm^2; a smaller one
#: makes rho / (2 (C_d A)^2) overflow.
MIN_VALVE_AREA_M2 = 1e-8
#: Least strut stroke (m) that a circuit's gas may take up: a circuit's gas volume over
#: the sum of its chamber areas (the stroke of all its struts together that would
#: compress the gas to nothing) below this makes the gas law's pressure run away
#: within a few millimetres of travel (NaN time series).
MIN_GAS_STROKE_M = 0.02


def check_valve_area(area_m2: float, source: str | None, key: str) -> float:
    """An orifice or check-valve area (m^2): 0 (none) or at least
    :data:`MIN_VALVE_AREA_M2`."""
    if 0.0 < area_m2 < MIN_VALVE_AREA_M2:
        raise SuspkitInputError(f"must be 0 (none) or at least {MIN_VALVE_AREA_M2:g} m^2, "
                                f"got {area_m2:g}", source=source, key=key)
    return area_m2


def check_setting(name: str, value, source: str | None = None) -> float:
    """``value`` of the ``[circuit]`` key ``name`` checked against :data:`CIRCUIT_RANGES`
    (the error names the file ``source`` and ``circuit.NAME``)."""
    low, high = CIRCUIT_RANGES[name]
    return check_number(value, source=source, key=f"circuit.{name}", low=low, high=high)


@dataclass(frozen=True)
class Strut:
    """One hydro-pneumatic strut: bore (piston) and annulus areas (m^2) and the
    laminar damping (N s/m, along the strut) its valves give in bounce; the valves'
    optional orifice adds ``rho/2 (Q / (C_d A))^2`` (A in m^2, 0 = none), a check valve
    ``check_area_m2`` more in compression (flow out of the piston chamber)."""

    piston_area_m2: float
    annulus_area_m2: float
    damping_N_s_per_m: float
    orifice_area_m2: float = 0.0
    check_area_m2: float = 0.0

    @property
    def rod_area_m2(self) -> float:
        return self.piston_area_m2 - self.annulus_area_m2

    @classmethod
    def from_diameters(cls, bore_m: float, rod_m: float, damping_N_s_per_m: float,
                       **valve) -> Strut:
        piston = math.pi / 4.0 * bore_m ** 2
        return cls(piston, piston - math.pi / 4.0 * rod_m ** 2, damping_N_s_per_m, **valve)


@dataclass(frozen=True)
class Circuit:
    """The struts' fluid network, ready to evaluate: ``incidence_m2`` B (4, N),
    ``gas_volume_m3`` V_c0 and ``pressure_Pa`` p_c0 (gauge) at the static ride height,
    polytropic index ``polytropic_index``; ``valve_rows_m2`` (NV, 4) the g_v and
    ``valve_laws`` (NV, 3) [r Pa s/m^3, k for Q > 0, k for Q < 0 Pa s^2/m^6].
    ``name`` is the configuration (U1, C1 ...), ``topology`` and ``valves`` how it
    was built."""

    name: str
    topology: str
    valves: str
    incidence_m2: np.ndarray
    gas_volume_m3: np.ndarray
    pressure_Pa: np.ndarray
    polytropic_index: float
    valve_rows_m2: np.ndarray
    valve_laws: np.ndarray
    ambient_pressure_Pa: float = 0.0
    meta: dict = field(default_factory=dict)

    @property
    def n_circuits(self) -> int:
        return self.incidence_m2.shape[1]

    def pressures_Pa(self, gas_volume_m3: np.ndarray) -> np.ndarray:
        """Gauge pressures (Pa) of the circuits at gas volumes ``gas_volume_m3``."""
        ratio = self.gas_volume_m3 / np.asarray(gas_volume_m3)
        return ((self.pressure_Pa + self.ambient_pressure_Pa) * ratio ** self.polytropic_index
                - self.ambient_pressure_Pa)

    def gas_volumes_m3(self, x_m: np.ndarray) -> np.ndarray:
        """Gas volumes at strut compressions ``x_m`` (4,) (incompressible oil)."""
        return self.gas_volume_m3 - self.incidence_m2.T @ np.asarray(x_m)

    def forces_N(self, x_m, xdot_m_s, gas_volume_m3=None) -> np.ndarray:
        """The four strut forces (N, + pushes the body up) at compressions ``x_m`` and
        rates ``xdot_m_s``; the gas volumes follow from x unless given."""
        volume = self.gas_volumes_m3(x_m) if gas_volume_m3 is None else gas_volume_m3
        q = self.valve_rows_m2 @ np.asarray(xdot_m_s)
        dp = valve_drop_Pa(q, self.valve_laws)
        return self.incidence_m2 @ self.pressures_Pa(volume) + self.valve_rows_m2.T @ dp

    def stiffness_N_per_m(self) -> np.ndarray:
        """Linearised strut stiffness matrix K = B diag(n (p + p_amb) / V) B^T (4, 4) at
        the static state (N/m; row i: force of strut i per compression of strut j)."""
        kappa = (self.polytropic_index * (self.pressure_Pa + self.ambient_pressure_Pa)
                 / self.gas_volume_m3)
        return self.incidence_m2 @ np.diag(kappa) @ self.incidence_m2.T

    def damping_N_s_per_m(self, flow_m3_s: float = 0.0) -> np.ndarray:
        """Linearised damping matrix C = sum_v r_v g_v g_v^T (4, 4), N s/m; the orifices
        linearised at a valve flow of ``flow_m3_s`` (0: the laminar bleed only)."""
        laws = self.valve_laws
        k_mean = 0.5 * (laws[:, 1] + laws[:, 2])
        r = laws[:, 0] + 2.0 * k_mean * abs(flow_m3_s)
        return self.valve_rows_m2.T @ np.diag(r) @ self.valve_rows_m2


def valve_drop_Pa(q_m3_s: np.ndarray, laws: np.ndarray) -> np.ndarray:
    """Pressure drop (Pa) of each passage at flow ``q_m3_s``: r Q + k Q|Q|, the k of the
    flow's direction (columns of ``laws``)."""
    q = np.asarray(q_m3_s, dtype=float)
    k = np.where(q > 0.0, laws[:, 1], laws[:, 2])
    return laws[:, 0] * q + k * q * np.abs(q)


def incidence_matrix(struts: tuple[Strut, ...], topology: str | tuple) -> np.ndarray:
    """B (4, N) for a named topology or a custom (piston circuits, annulus circuits)
    pair of 4-tuples (circuit indices 0..N-1)."""
    if isinstance(topology, str):
        if topology.lower() not in TOPOLOGIES:
            raise SuspkitInputError(f"unknown circuit topology {topology!r} (known: "
                                    f"{', '.join(TOPOLOGIES)} or custom routing)",
                                    key="circuit.topology")
        piston, annulus = TOPOLOGIES[topology.lower()]
    else:
        piston, annulus = topology
    if len(piston) != 4 or len(annulus) != 4:
        raise SuspkitInputError("custom routing needs 4 piston and 4 annulus circuits",
                                key="circuit.piston_circuits")
    n = max(max(piston), max(annulus)) + 1
    if sorted(set(piston) | set(annulus)) != list(range(n)):
        raise SuspkitInputError("custom routing must use circuits 0..N-1 without gaps",
                                key="circuit.piston_circuits")
    b = np.zeros((4, n))
    for i, strut in enumerate(struts):
        b[i, piston[i]] += strut.piston_area_m2
        b[i, annulus[i]] -= strut.annulus_area_m2
    return b


def check_gas_stroke(incidence_m2: np.ndarray, gas_volume_m3, source: str | None = None
                     ) -> None:
    """Refuse a circuit whose gas (m^3, one per circuit or one for all) is used up by
    less than :data:`MIN_GAS_STROKE_M` of strut stroke: gas volume over the sum of the
    circuit's chamber areas (|B| column sums, m^2)."""
    b = np.asarray(incidence_m2)
    volume = np.broadcast_to(np.asarray(gas_volume_m3, dtype=float), (b.shape[1],))
    stroke = volume / np.abs(b).sum(axis=0)
    if np.any(stroke < MIN_GAS_STROKE_M):
        c = int(np.argmin(stroke))
        raise SuspkitInputError(
            f"{volume[c]:g} m^3 of gas in circuit {c} is used up by {stroke[c] * 1e3:.3g} mm "
            f"of strut stroke (gas volume / its chambers' areas); needs at least "
            f"{MIN_GAS_STROKE_M * 1e3:g} mm", source=source, key="circuit.gas_volume_m3")


def static_pressures_Pa(incidence_m2: np.ndarray, loads_N: np.ndarray, *,
                        source: str = "<circuit>") -> np.ndarray:
    """Circuit pressures p0 (Pa, gauge) that carry the static strut loads: B p0 = F.

    A singular B, an unsolvable load set or a non-positive pressure (the geometry
    cannot carry this load split) raise :class:`SuspkitInputError`."""
    b = np.asarray(incidence_m2)
    if b.shape[1] != 4 or abs(np.linalg.det(b)) < 1e-30:
        raise SuspkitInputError("the circuit matrix B must be square and non-singular "
                                "to fix the static pressures", source=source, key="circuit")
    p0 = np.linalg.solve(b, loads_N)
    if np.any(p0 <= 0.0):
        raise SuspkitInputError(f"static pressures {np.round(p0 / 1e6, 3)} MPa are not all "
                                "positive: this geometry cannot carry the load split",
                                source=source, key="circuit")
    return p0


def _orifice_k(area_m2: float, cd: float, rho: float) -> float:
    return 0.0 if area_m2 <= 0.0 else rho / (2.0 * (cd * area_m2) ** 2)


def _valve_set(struts, b, placement, *, cd, rho, line_laminar, line_turbulent, source):
    """(rows (NV, 4), laws (NV, 3)) of the damping valves and lines."""
    rows, laws = [], []
    damping = np.array([s.damping_N_s_per_m for s in struts])

    def add(row, r, strut):
        k_open = _orifice_k(strut.orifice_area_m2 + strut.check_area_m2, cd, rho)
        k_shut = _orifice_k(strut.orifice_area_m2, cd, rho)
        rows.append(row)
        laws.append((r, k_open, k_shut))

    def ports(i):
        s = struts[i]
        r = damping[i] / (s.piston_area_m2 ** 2 + s.annulus_area_m2 ** 2)
        add(s.piston_area_m2 * np.eye(4)[i], r, s)
        add(-s.annulus_area_m2 * np.eye(4)[i], r, s)

    def lines(target):
        # line resistances r_c with C 1 = B (r * B^T 1) = target: B y = target
        y = np.linalg.solve(b, target)
        s = b.T @ np.ones(4)
        r = y / s
        if np.any(r < 0.0):
            raise SuspkitInputError("line valves cannot give these strut dampings with "
                                    "this routing (negative resistance)", source=source,
                                    key="circuit.valves")
        for c in range(b.shape[1]):
            strut = struts[int(np.argmax(b[:, c]))]       # the circuit's piston chamber
            add(b[:, c].copy(), r[c], strut)

    if placement == "piston":
        for i, s in enumerate(struts):
            add(s.annulus_area_m2 * np.eye(4)[i], damping[i] / s.annulus_area_m2 ** 2, s)
    elif placement == "line":
        lines(damping)
    elif placement == "port":
        for i in range(4):
            ports(i)
    elif placement == "hybrid":
        for i in (FL, FR):
            ports(i)
        lines(np.array([0.0, 0.0, damping[RL], damping[RR]]))
    else:
        raise SuspkitInputError(f"unknown valve placement {placement!r} (known: "
                                f"{', '.join(VALVE_PLACEMENTS)})", source=source,
                                key="circuit.valves")
    if line_laminar > 0.0 or line_turbulent > 0.0:
        for i in range(4):        # the oil lines run to the annuli of other struts' circuits
            cols = np.nonzero(b[i])[0]
            if cols.size == 2:
                rows.append(-struts[i].annulus_area_m2 * np.eye(4)[i])
                laws.append((line_laminar, line_turbulent, line_turbulent))
    return np.array(rows), np.array(laws, dtype=float)


def build_circuit(name: str, struts: tuple[Strut, ...], loads_N, *, topology="unconnected",
                  valves="piston", gas_volume_m3=7.772e-4, polytropic_index=1.4,
                  ambient_pressure_Pa=0.0, discharge_coefficient=0.7,
                  oil_density_kg_m3=860.0, line_laminar_Pa_s_per_m3=0.0,
                  line_turbulent_Pa_s2_per_m6=0.0, source="<circuit>") -> Circuit:
    """A :class:`Circuit` for four ``struts`` carrying ``loads_N`` (4,) at ride height:
    pressures from ``B p0 = F`` and gas volumes ``gas_volume_m3`` (one per circuit or one
    for all; the gas charge is whatever gives that volume at p0)."""
    if len(struts) != 4:
        raise SuspkitInputError("a circuit joins exactly four struts", source=source,
                                key="circuit")
    for s in struts:
        if not (s.piston_area_m2 > s.annulus_area_m2 > 0.0):
            raise SuspkitInputError("strut areas must satisfy piston > annulus > 0",
                                    source=source, key="circuit.struts")
        if not s.damping_N_s_per_m >= 0.0:
            raise SuspkitInputError("strut damping must be >= 0", source=source,
                                    key="circuit.struts")
        for area in (s.orifice_area_m2, s.check_area_m2):
            check_valve_area(area, source, "circuit.struts")
    settings = {"polytropic_index": polytropic_index, "ambient_pressure_Pa": ambient_pressure_Pa,
                "discharge_coefficient": discharge_coefficient,
                "oil_density_kg_m3": oil_density_kg_m3,
                "line_laminar_Pa_s_per_m3": line_laminar_Pa_s_per_m3,
                "line_turbulent_Pa_s2_per_m6": line_turbulent_Pa_s2_per_m6}
    for key, value in settings.items():
        check_setting(key, value, source)
    b = incidence_matrix(struts, topology)
    p0 = static_pressures_Pa(b, np.asarray(loads_N, dtype=float), source=source)
    volume = np.broadcast_to(np.asarray(gas_volume_m3, dtype=float), (b.shape[1],)).copy()
    for v in volume:
        check_setting("gas_volume_m3", float(v), source)
    check_gas_stroke(b, volume, source)
    rows, laws = _valve_set(struts, b, valves, cd=discharge_coefficient, rho=oil_density_kg_m3,
                            line_laminar=line_laminar_Pa_s_per_m3,
                            line_turbulent=line_turbulent_Pa_s2_per_m6, source=source)
    top = topology if isinstance(topology, str) else "custom"
    return Circuit(name, top, valves, b, volume, p0, float(polytropic_index), rows, laws,
                   float(ambient_pressure_Pa),
                   meta={"struts": struts, "loads_N": tuple(float(f) for f in loads_N)})


# configuration name -> (topology, valve placement); C2/C3 differ from C1 only in
# where the damping valves sit (spec 4.3: the same B quasi-statically)
CONFIGURATIONS = {
    "U1": ("unconnected", "piston"),
    "U1bar": ("unconnected", "piston"),
    "C1": ("x", "line"),
    "C2": ("x", "port"),
    "C3": ("x", "hybrid"),
    "C1r": ("x", "line"),
    "roll-plane": ("roll-plane", "line"),
    "pitch-plane": ("pitch-plane", "line"),
}
C1R_ANNULUS_SCALE = 1.2       # seed 004: C1r has a 20 % larger front annulus


def configuration(name: str, front: Strut, rear: Strut, loads_N, **circuit) -> Circuit:
    """The seed's configuration ``name`` (U1, U1bar, C1, C2, C3, C1r, roll-plane,
    pitch-plane) of identical front and rear struts; C1r scales the front annulus by
    1.2 with the bore kept (thinner rod), re-solves p0 and keeps the gas volumes
    (spec 4.6 default). U1bar's bars are not part of the circuit (see
    :func:`suspkit.struts.modes.u1bar_bars`)."""
    struts, topology, valves = configuration_layout(name, front, rear, circuit.get("source"))
    circuit.setdefault("topology", topology)
    circuit.setdefault("valves", valves)
    return build_circuit(name, struts, loads_N, **circuit)


def configuration_layout(name: str, front: Strut, rear: Strut, source: str | None = None
                         ) -> tuple[tuple[Strut, ...], str, str]:
    """(the four struts fl fr rl rr, topology, valve placement) of configuration
    ``name`` (C1r: the front annulus scaled, see :func:`configuration`)."""
    if name not in CONFIGURATIONS:
        raise SuspkitInputError(f"unknown configuration {name!r} (known: "
                                f"{', '.join(CONFIGURATIONS)})", source=source,
                                key="circuit.configuration")
    topology, valves = CONFIGURATIONS[name]
    if name == "C1r":
        front = replace(front, annulus_area_m2=front.annulus_area_m2 * C1R_ANNULUS_SCALE)
    return (front, front, rear, rear), topology, valves
