"""Time integration of the hydro-pneumatic 14-DOF truck: scipy ``solve_ivp``
(LSODA) over the compiled right-hand side, with the lift-off (recorded) and stop
(terminal) events, into the same :class:`suspkit.dynamics.results.SimulationResult`
the Ghike & Shim model returns (same signal names where the quantity is the same,
ISO signs; plus strut forces, axle motions and circuit pressures)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit, prange

from suspkit.dynamics.harness import Events, FixedGrid, SingleRun, run_single
from suspkit.dynamics.maneuvers import Maneuver
from suspkit.dynamics.results import SimulationResult
from suspkit.dynamics.tire import JIT
from suspkit.errors import SuspkitInputError
from suspkit.hydropneumatic import MODEL_NAME
from suspkit.hydropneumatic import model as mdl
from suspkit.struts.circuit import CORNERS
from suspkit.struts.truck import TruckParams


@dataclass(frozen=True)
class HydroOptions:
    """The spec's open choices (section 11): ``inertia_groups`` "as_printed" or
    "body_euler" (the second-order groups of (1d)-(1f) dropped); the axle roll-centre
    moment -(h - h_1) Y_axle in (1i)-(1j) (on: physical); the differential lateral
    force sin(delta) terms of (1f) (on: exact statics); the roll-axis lateral velocity
    v - h_1 p in the slips (off: as printed)."""

    inertia_groups: str = "as_printed"
    axle_roll_center_moment: bool = True
    differential_lateral: bool = True
    roll_axis_slip: bool = False

    def __post_init__(self):
        if self.inertia_groups not in mdl.INERTIA_CHOICES:
            raise SuspkitInputError(f"unknown inertia_groups {self.inertia_groups!r} "
                                    f"(known: {', '.join(mdl.INERTIA_CHOICES)})",
                                    key="inertia_groups")

    def vector(self) -> np.ndarray:
        out = np.zeros(mdl.N_OPT, dtype=np.int64)
        out[mdl.INERTIA_GROUPS] = self.inertia_groups == "as_printed"
        out[mdl.AXLE_RC_MOMENT] = self.axle_roll_center_moment
        out[mdl.DIFF_LATERAL] = self.differential_lateral
        out[mdl.ROLL_AXIS_SLIP] = self.roll_axis_slip
        return out


@njit(**JIT)
def _rhs(t, x, p, opt, bmat, vg0, pg0, n_poly, p_amb, vrows, vlaws, sched_t, sched, road):
    dx = np.empty(x.shape[0])
    sig = np.empty(1)
    mdl.rhs(t, x, p, opt, bmat, vg0, pg0, n_poly, p_amb, vrows, vlaws, sched_t, sched, road,
            dx, sig, False)
    return dx


@njit(**JIT)
def _signals(times, states, n_sig, p, opt, bmat, vg0, pg0, n_poly, p_amb, vrows, vlaws,
             sched_t, sched, road):
    out = np.empty((times.shape[0], n_sig))
    dx = np.empty(states.shape[1])
    sig = np.empty(n_sig)
    for k in range(times.shape[0]):
        mdl.rhs(times[k], states[k], p, opt, bmat, vg0, pg0, n_poly, p_amb, vrows, vlaws,
                sched_t, sched, road, dx, sig, True)
        for j in range(n_sig):         # element-wise: a row assignment compiles numba's
            out[k, j] = sig[j]         # shape-mismatch error (about 3 s on a cold cache)
    return out


def _args(truck: TruckParams, maneuver: Maneuver, options: HydroOptions):
    circuit = truck.build_circuit()
    p = mdl.pack(truck)
    args = (p, options.vector(), np.ascontiguousarray(circuit.incidence_m2),
            circuit.gas_volume_m3, circuit.pressure_Pa, circuit.polytropic_index,
            circuit.ambient_pressure_Pa, np.ascontiguousarray(circuit.valve_rows_m2),
            np.ascontiguousarray(circuit.valve_laws), maneuver.schedule_t, maneuver.schedule,
            np.ascontiguousarray(maneuver.road))
    return circuit, p, args


def derivative(truck: TruckParams, maneuver: Maneuver, x: np.ndarray, t: float = 0.0,
               options: HydroOptions | None = None) -> np.ndarray:
    """dx/dt of the model at (t, x) (for equilibrium checks)."""
    _, _, args = _args(truck, maneuver, options or HydroOptions())
    return _rhs(t, np.asarray(x, dtype=float), *args)


def initial_state(truck: TruckParams, speed_m_s: float) -> np.ndarray:
    """Straight running at ``speed_m_s`` at the static ride height."""
    return mdl.static_state(mdl.pack(truck), truck.build_circuit(), speed_m_s)


def simulate(truck: TruckParams, maneuver: Maneuver, options: HydroOptions | None = None, *,
             output_dt_s: float = 0.01, rtol: float = 1e-6, atol: float = 1e-8
             ) -> SimulationResult:
    """One run of ``maneuver`` (a :class:`suspkit.dynamics.maneuvers.Maneuver`: steer ISO +
    left, brake / drive torques, friction per tire, held speed or NaN, road) from
    straight running at its speed, through the one harness
    (:func:`suspkit.dynamics.harness.run_single`, LSODA); signals every ``output_dt_s``."""
    options = options or HydroOptions()
    circuit, p, args = _args(truck, maneuver, options)
    x0 = mdl.static_state(p, circuit, maneuver.speed_m_s, maneuver.initial_roll_rate_rad_s)
    road = args[-1]
    stop_speed = maneuver.stop_speed_m_s
    n_sig = len(mdl.signal_names(circuit.n_circuits))

    def margins(t, x, *_):
        return mdl.margins(t, x, p, road, stop_speed)

    def signals(times, states, *a):
        return _signals(times, states, n_sig, *a)

    run = run_single(_rhs, signals, margins, args, x0, maneuver, EVENTS, CORNERS,
                     method="LSODA", rtol=rtol, atol=atol, output_dt_s=output_dt_s)
    return _result(run, truck, maneuver, circuit, options,
                   f"solve_ivp LSODA rtol={rtol} atol={atol}")


#: the margins of :func:`suspkit.hydropneumatic.model.margins`: lowest tire compression
#: (its wheel next), stop
EVENTS = Events(lift=0, stop=(2,))


def _result(run: SingleRun, truck: TruckParams, maneuver: Maneuver, circuit,
            options: HydroOptions, solver: str) -> SimulationResult:
    """The :class:`SimulationResult` of a run (its model entry: the model name, the circuit
    configuration and the options)."""
    return SimulationResult.from_run(
        run, params=truck, maneuver=maneuver, options=options, solver=solver,
        signal_names=mdl.signal_names(circuit.n_circuits),
        model={"model": MODEL_NAME, "configuration": circuit.name, **options.__dict__})


@njit(parallel=True, **JIT)
def _rk4_batch(x0, p, opt, bmats, vg0s, pg0s, n_poly, p_amb, vrowss, vlawss, grid, table,
               road, dt, n_steps, record_every, n_sig, stop_speed, out):
    """Classical RK4 at fixed step ``dt`` for every row of ``p`` / ``x0`` and the
    circuit arrays stacked along their first axis (parallel over the rows); the
    signals every ``record_every`` steps into ``out`` (N, n_rec, n_sig), NaN after a
    stop."""
    for k in prange(p.shape[0]):
        x = x0[k].copy()
        pk = p[k].copy()
        bmat = bmats[k].copy()
        vg0 = vg0s[k].copy()
        pg0 = pg0s[k].copy()
        vrows = vrowss[k].copy()
        vlaws = vlawss[k].copy()
        n = x.shape[0]
        k1 = np.empty(n)
        k2 = np.empty(n)
        k3 = np.empty(n)
        k4 = np.empty(n)
        xs = np.empty(n)
        sig = np.empty(n_sig)
        rec = 0
        t = 0.0
        for step in range(n_steps + 1):
            record = step % record_every == 0
            mdl.rhs(t, x, pk, opt, bmat, vg0, pg0, n_poly, p_amb, vrows, vlaws, grid, table,
                    road, k1, sig, record)
            if record:
                for j in range(sig.shape[0]):     # element-wise, as _signals
                    out[k, rec, j] = sig[j]
                rec += 1
            if step == n_steps or x[mdl.U] < stop_speed:
                break
            for j in range(n):
                xs[j] = x[j] + 0.5 * dt * k1[j]
            mdl.rhs(t + 0.5 * dt, xs, pk, opt, bmat, vg0, pg0, n_poly, p_amb, vrows, vlaws,
                    grid, table, road, k2, sig, False)
            for j in range(n):
                xs[j] = x[j] + 0.5 * dt * k2[j]
            mdl.rhs(t + 0.5 * dt, xs, pk, opt, bmat, vg0, pg0, n_poly, p_amb, vrows, vlaws,
                    grid, table, road, k3, sig, False)
            for j in range(n):
                xs[j] = x[j] + dt * k3[j]
            mdl.rhs(t + dt, xs, pk, opt, bmat, vg0, pg0, n_poly, p_amb, vrows, vlaws,
                    grid, table, road, k4, sig, False)
            for j in range(n):
                x[j] += dt / 6.0 * (k1[j] + 2.0 * (k2[j] + k3[j]) + k4[j])
            t = (step + 1) * dt
        for r in range(rec, out.shape[1]):
            out[k, r, :] = np.nan


def simulate_fixed(trucks: TruckParams | list[TruckParams], maneuver: Maneuver,
                   options: HydroOptions | None = None, *, dt_s: float = 0.001,
                   output_dt_s: float = 0.01) -> list[SimulationResult]:
    """Fixed-step RK4 runs of one or several trucks (the same circuit configuration and
    routing, any parameter values; run in parallel) through ``maneuver``: the ride
    and batch path (1 ms is stable for the fixture: its fastest mode, the rear wheel
    spin at 30 km/h, is near 500 1/s)."""
    options = options or HydroOptions()
    trucks = [trucks] if isinstance(trucks, TruckParams) else list(trucks)
    setups = [_args(t, maneuver, options) for t in trucks]
    circuit, _, args = setups[0]
    for c, _, _ in setups[1:]:
        if (c.incidence_m2.shape != circuit.incidence_m2.shape
                or c.valve_laws.shape != circuit.valve_laws.shape
                or c.polytropic_index != circuit.polytropic_index
                or c.ambient_pressure_Pa != circuit.ambient_pressure_Pa):
            raise SuspkitInputError("a batch needs one circuit routing, valve layout and gas law",
                                    key="circuit.configuration")
    p = np.array([s[1] for s in setups])
    x0 = np.array([mdl.static_state(s[1], s[0], maneuver.speed_m_s,
                                   maneuver.initial_roll_rate_rad_s) for s in setups])
    grid = FixedGrid.of(maneuver.duration_s, dt_s, output_dt_s)
    n_sig = len(mdl.signal_names(circuit.n_circuits))
    out = np.empty((len(trucks), grid.n_records, n_sig))
    stacked = [np.ascontiguousarray(np.array([s[2][j] for s in setups])) for j in (2, 3, 4)]
    rows = [np.ascontiguousarray(np.array([s[2][j] for s in setups])) for j in (7, 8)]
    _rk4_batch(x0, p, args[1], *stacked, args[5], args[6], *rows, *args[9:], dt_s,
               grid.n_steps, grid.record_every, n_sig, maneuver.stop_speed_m_s, out)
    times = grid.times()
    solver = f"RK4 fixed step {dt_s * 1e3:g} ms"
    results = []
    for k, truck in enumerate(trucks):
        keep = ~np.isnan(out[k, :, 0])
        run = SingleRun(times[keep], out[k, keep], None, None, None)
        results.append(_result(run, truck, maneuver, circuit, options, solver))
    return results
