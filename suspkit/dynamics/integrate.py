"""Time integration of the 14-DOF model.

- :func:`simulate`: one vehicle with scipy ``solve_ivp`` (LSODA by default, the
  compiled Jacobian for the implicit methods) and events: first wheel lift-off
  (recorded), rollover and stop (terminal).
- :func:`simulate_batch`: a fixed-step exponential RK4 (stable to 10 ms; the wheel
  spins integrated through their linear part) over a batch of N parameter sets
  (``pack`` -> (N, N_PARAMS)), compiled, in parallel over the batch.

Rollover: roll relative to the road under the car beyond ``roll_limit_deg`` or,
on a flat road, both wheels of one side more than 50.8 mm (NHTSA's two inches)
off the ground (on a road profile wheels leave the ground over crests and dips
with the body level, so only the roll counts there); the run stops there cleanly and
the summary says so. A run also stops when the speed drops below
``stop_speed_m_s`` (braking to rest, where the slip model degenerates).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit, prange

from suspkit.dynamics import model as mdl
from suspkit.dynamics import params as P
from suspkit.dynamics.harness import Events, FixedGrid, run_single
from suspkit.dynamics.maneuvers import Maneuver
from suspkit.dynamics.model import ModelOptions, static_state
from suspkit.dynamics.params import VehicleParams, pack
from suspkit.dynamics.results import SimulationResult
from suspkit.dynamics.tire import JIT


@njit(inline="always", **JIT)
def _derivative(t, x, p, opt, sched_t, sched, ctrl, path, road, kin, dx, sig, want_sig,
                want_spin_jac, inp, zroad, work, mass6, rhs6, flags):
    """Inputs at (t, x) into ``inp``/``zroad``, then the model's derivative into ``dx``.
    The two wants reach the model as run-time values (through ``flags``), not as the
    constants the callers write: numba would compile the whole model once per
    combination of constants (about 18 s each on a cold cache)."""
    mdl.evaluate_inputs(t, x, p, sched_t, sched, ctrl, path, road, inp, zroad)
    flags[0] = want_sig
    flags[1] = want_spin_jac
    mdl.vehicle_rhs(x, p, opt, inp, zroad, kin, dx, sig, flags[0], flags[1], work, mass6,
                    rhs6)


@njit(**JIT)
def _scratch():
    """(sig, inp, zroad, work, mass6, rhs6, flags): the scratch arrays of
    :func:`_derivative`, allocated once per caller and reused for every evaluation."""
    return (np.empty(mdl.N_SIG), np.empty(mdl.N_INPUT), np.empty(4),
            np.empty((mdl.N_WORK_ROWS, 4)), np.empty((6, 6)), np.empty(6),
            np.zeros(2, dtype=np.bool_))


RHS, JACOBIAN, SIGNALS, MARGINS = 0, 1, 2, 3
"""What :func:`_evaluate` computes."""


@njit(**JIT)
def _evaluate(what, t, x, times, states, p, opt, sched_t, sched, ctrl, path, road, kin):
    """The one compiled entry of a single run, as a 2-D array: ``RHS`` dx/dt at
    (``t``, ``x``) as (1, NX); ``JACOBIAN`` d(dx/dt)/dx (NX, NX) at (``t``, ``x``) by
    forward differences; ``SIGNALS`` the output signals (K, N_SIG) at the K rows of
    (``times``, ``states``); ``MARGINS`` the event margins of :func:`_margins` at
    (``t``, ``x``), the road heights evaluated there, as (1, 4) (the wheel index a
    float). One function rather than four: each compiled caller of the model links
    and optimises the whole model (or its inputs) again (about 0.8 s each on a cold
    cache), and the four would compile in every first run."""
    n = mdl.NX
    sig, inp, zroad, work, mass6, rhs6, flags = _scratch()
    if what == MARGINS:
        mdl.evaluate_inputs(t, x, p, sched_t, sched, ctrl, path, road, inp, zroad)
        lowest, wheel, roll_margin, speed_margin = _margins(x, p, zroad, ctrl,
                                                            road.shape[0] <= 1)
        out = np.empty((1, 4))
        out[0, 0], out[0, 1], out[0, 2], out[0, 3] = lowest, wheel, roll_margin, speed_margin
        return out
    if what == SIGNALS:
        out = np.empty((times.shape[0], mdl.N_SIG))
        dx = np.empty(n)
        for k in range(times.shape[0]):
            _derivative(times[k], states[k], p, opt, sched_t, sched, ctrl, path, road, kin,
                        dx, sig, True, False, inp, zroad, work, mass6, rhs6, flags)
            for j in range(mdl.N_SIG):     # element-wise: a row assignment ``out[k] = sig``
                out[k, j] = sig[j]         # compiles numba's shape-mismatch error (3 s)
        return out
    f0 = np.empty(n)
    _derivative(t, x, p, opt, sched_t, sched, ctrl, path, road, kin, f0, sig, False, False,
                inp, zroad, work, mass6, rhs6, flags)
    if what == RHS:
        return f0.reshape((1, n))
    f1 = np.empty(n)
    jac = np.empty((n, n))
    xp = x.copy()
    for j in range(n):
        h = 1.5e-8 * max(1.0, abs(x[j]))          # ~ sqrt(machine epsilon)
        xp[j] = x[j] + h
        _derivative(t, xp, p, opt, sched_t, sched, ctrl, path, road, kin, f1, sig, False,
                    False, inp, zroad, work, mass6, rhs6, flags)
        xp[j] = x[j]
        for i in range(n):
            jac[i, j] = (f1[i] - f0[i]) / h
    return jac


# the arguments _evaluate does not read for a call (its types fixed: one specialisation)
_NO_X = np.zeros(mdl.NX)
_NO_TIMES = np.zeros(0)
_NO_STATES = np.zeros((0, mdl.NX))


def rhs_single(t, x, p, opt, sched_t, sched, ctrl, path, road, kin):
    """dx/dt (NX,) of one vehicle at time ``t`` (s), state ``x`` (for solve_ivp)."""
    return _evaluate(RHS, float(t), x, _NO_TIMES, _NO_STATES, p, opt, sched_t, sched, ctrl,
                     path, road, kin)[0]


def jacobian_single(t, x, p, opt, sched_t, sched, ctrl, path, road, kin):
    """d(dx/dt)/dx (NX, NX) of one vehicle by forward differences, all in compiled code
    (one call from solve_ivp's implicit methods instead of NX + 1)."""
    return _evaluate(JACOBIAN, float(t), x, _NO_TIMES, _NO_STATES, p, opt, sched_t, sched,
                     ctrl, path, road, kin)


def signals_at(times, states, p, opt, sched_t, sched, ctrl, path, road, kin):
    """The output signals (K, N_SIG) of one vehicle at the K (time, state) rows."""
    return _evaluate(SIGNALS, 0.0, _NO_X, times, states, p, opt, sched_t, sched, ctrl, path,
                     road, kin)


@njit(**JIT)
def _margins(x, p, zroad, ctrl, flat):
    """(lowest tire compression m, its wheel, rollover margin, speed margin m/s); each
    event fires when its margin crosses zero from above. Rollover: the body's roll
    relative to the road under it (the mean cross-slope of the two axles' wheel
    tracks) beyond the roll limit, or, on a ``flat`` road (NHTSA's test surface),
    both wheels of one side 50.8 mm off the ground; on a road profile wheels leave
    the ground over crests and dips without the body rolling, so only the roll counts."""
    lowest = 1e9
    wheel = 0
    lift = np.empty(4)
    for i in range(4):
        xte = x[mdl.XT + i] + zroad[i]
        if xte < lowest:
            lowest, wheel = xte, i
        lift[i] = -xte
    cross_slope = 0.5 * (math.atan((zroad[0] - zroad[1]) / p[P.FRONT + P.TRACK])
                         + math.atan((zroad[2] - zroad[3]) / p[P.REAR + P.TRACK]))
    roll_margin = ctrl[mdl.ROLL_LIMIT] - abs(x[mdl.PHI] - cross_slope)
    if flat:
        side_lift = max(min(lift[0], lift[2]), min(lift[1], lift[3]))
        roll_margin = min(roll_margin, mdl.TIP_UP_LIFT_M - side_lift)
    return lowest, wheel, roll_margin, x[mdl.U] - ctrl[mdl.STOP_SPEED]


def event_margins(t, x, p, opt, sched_t, sched, ctrl, path, road, kin):
    """The event margins (4,) of :func:`_margins` at (t, x), the road heights evaluated
    there, in the harness's shape (the model's whole argument tuple)."""
    return _evaluate(MARGINS, float(t), x, _NO_TIMES, _NO_STATES, p, opt, sched_t, sched,
                     ctrl, path, road, kin)[0]


#: the margins of :func:`_margins`: lowest tire compression (its wheel next), rollover, stop
EVENTS = Events(lift=0, rollover=(2,), stop=(3,))


@dataclass(frozen=True)
class _Arrays:
    """The maneuver and model options as the arrays the compiled code reads."""

    opt: np.ndarray
    sched_t: np.ndarray
    sched: np.ndarray
    ctrl: np.ndarray
    path: np.ndarray
    road: np.ndarray
    kin: np.ndarray

    def args(self):
        return (self.opt, self.sched_t, self.sched, self.ctrl, self.path, self.road, self.kin)

    def inputs(self):
        return (self.sched_t, self.sched, self.ctrl, self.path, self.road)


def _arrays(maneuver: Maneuver, options: ModelOptions, kin: np.ndarray | None) -> _Arrays:
    opt = options.vector()
    if opt[mdl.KIN_TABLE] and kin is None:
        raise ValueError("kinematics_table needs the bump tables (kinematics_tables)")
    kin = np.zeros((2, 4, 2)) if kin is None else np.ascontiguousarray(kin, dtype=float)
    return _Arrays(opt, maneuver.schedule_t, maneuver.schedule, maneuver.controller(),
                   maneuver.path, maneuver.road, kin)


def simulate(params: VehicleParams, maneuver: Maneuver, options: ModelOptions | None = None,
             *, kin: np.ndarray | None = None, output_dt_s: float = 0.01,
             method: str = "LSODA", rtol: float = 1e-6, atol: float = 1e-8) -> SimulationResult:
    """One run with ``solve_ivp`` and events (:func:`suspkit.dynamics.harness.run_single`);
    signals sampled every ``output_dt_s``. The implicit methods get the compiled
    finite-difference Jacobian."""
    options = options or ModelOptions()
    p = pack(params)
    if p.shape[0] != 1:
        raise ValueError("simulate runs one vehicle; use simulate_batch for a batch")
    p = p[0]
    arr = _arrays(maneuver, options, kin)
    x0 = static_state(p, maneuver.speed_m_s, maneuver.initial_roll_rate_rad_s, maneuver.road)
    run = run_single(rhs_single, signals_at, event_margins, (p, *arr.args()), x0, maneuver,
                     EVENTS, mdl.CORNERS, method=method, rtol=rtol, atol=atol,
                     output_dt_s=output_dt_s, jacobian=jacobian_single)
    return SimulationResult.from_run(
        run, params=params, maneuver=maneuver, options=options,
        solver=f"solve_ivp {method} rtol={rtol} atol={atol}")


@njit(**JIT)
def _phi123(z):
    """(exp z, phi1 z, phi2 z, phi3 z), phi_k(z) = sum_j z^j / (j + k)! (the exponential
    integrator's functions; phi1 = (e^z - 1) / z ...); Taylor series near 0."""
    e = math.exp(z)
    if abs(z) >= 1.0:
        p1 = (e - 1.0) / z
        p2 = (p1 - 1.0) / z
        return e, p1, p2, (p2 - 0.5) / z
    p1, p2, p3 = 0.0, 0.0, 0.0
    f1, f2, f3 = 1.0, 0.5, 1.0 / 6.0
    zj = 1.0
    for j in range(17):                     # |z|^17 / 17! < 3e-15
        p1 += zj * f1
        p2 += zj * f2
        p3 += zj * f3
        zj *= z
        f1 /= j + 2
        f2 /= j + 3
        f3 /= j + 4
    return e, p1, p2, p3


@njit(**JIT)
def _spin_coefficients(spin_jac, dt, lam, e_half, e_full, q, c1, c2, c3):
    """The wheel-spin entries of the ETDRK4 coefficient vectors from the spins' diagonal
    Jacobian ``spin_jac`` (4): ``lam`` = L, and the phi functions of L dt (the other
    entries keep classical RK4's values, L = 0)."""
    for i in range(4):
        j = mdl.OMEGA + i
        lam[j] = spin_jac[i]
        e, p1, p2, p3 = _phi123(lam[j] * dt)
        e_full[j] = e
        c1[j] = dt * (p1 - 3.0 * p2 + 4.0 * p3)
        c2[j] = 2.0 * dt * (p2 - 2.0 * p3)
        c3[j] = dt * (4.0 * p3 - p2)
        e, p1, _, _ = _phi123(0.5 * lam[j] * dt)
        e_half[j] = e
        q[j] = 0.5 * dt * p1


@njit(inline="always", **JIT)
def record_events(events, k, t, lowest, wheel, stop_margin, speed_margin):
    """A fixed-step batch's events of run ``k`` at time ``t`` into ``events`` (N, 4):
    the first lift-off (``lowest`` < 0: time, ``wheel``), a terminal stop (``stop_margin``
    < 0: rollover or tip-up) or stop below the speed floor; True when the run ends."""
    if lowest < 0.0 and math.isnan(events[k, 0]):
        events[k, 0] = t
        events[k, 1] = wheel
    if stop_margin < 0.0:
        events[k, 2] = t
        return True
    if speed_margin < 0.0:
        events[k, 3] = t
        return True
    return False


@njit(parallel=True, **JIT)
def _etdrk4_batch(x0, p, opt, grid, table, ctrl, path, road, kin, dt, n_steps, record_every,
                  out, events):
    """Fixed-step exponential RK4 for every row of ``p`` (parallel): Cox & Matthews'
    ETDRK4 (J. Comput. Phys. 176, 2002) with the linear part L = the wheel spins'
    diagonal Jacobian (the model's ``want_spin_jac``), refreshed every step. L is zero for
    every other state, where the scheme is classical RK4; the stiff spin mode of a
    loaded tire, rate r^2 dFx/dkappa / (Jw u), is integrated exactly in its linear part,
    so the step is no longer bound by it. Equilibria are kept exactly (N(x*) = -L x*).
    ``out`` (N, n_rec, N_SIG) gets the signals every ``record_every`` steps (NaN after
    a stop); ``events`` (N, 4): first lift-off time, its wheel, rollover time, stop
    time (NaN when none)."""
    n = x0.shape[0]
    for k in prange(n):
        x = x0[k].copy()
        pk = p[k].copy()           # thread-local: views of it do not share a refcount
        k1 = np.empty(mdl.NX)
        k2 = np.empty(mdl.NX)
        k3 = np.empty(mdl.NX)
        k4 = np.empty(mdl.NX)
        xa = np.empty(mdl.NX)
        xb = np.empty(mdl.NX)
        xc = np.empty(mdl.NX)
        lam = np.zeros(mdl.NX)
        e_half = np.ones(mdl.NX)
        e_full = np.ones(mdl.NX)
        q = np.full(mdl.NX, 0.5 * dt)
        c1 = np.full(mdl.NX, dt / 6.0)
        c2 = np.full(mdl.NX, dt / 3.0)
        c3 = np.full(mdl.NX, dt / 6.0)
        sig, inp, zroad, work, mass6, rhs6, flags = _scratch()
        events[k, :] = np.nan
        flat = road.shape[0] <= 1
        t = 0.0
        rec = 0
        for step in range(n_steps + 1):
            record = step % record_every == 0
            _derivative(t, x, pk, opt, grid, table, ctrl, path, road, kin, k1, sig, record, True,
                        inp, zroad, work, mass6, rhs6, flags)
            if record:
                for j in range(mdl.N_SIG):     # element-wise, as signals_at
                    out[k, rec, j] = sig[j]
                rec += 1
            lowest, wheel, roll_margin, speed_margin = _margins(x, pk, zroad, ctrl, flat)
            if record_events(events, k, t, lowest, wheel, roll_margin, speed_margin) \
                    or step == n_steps:
                break
            _spin_coefficients(work[mdl.SPIN_JAC_ROW], dt, lam, e_half, e_full, q, c1, c2, c3)
            # N(y) = f(y) - L y at each stage, overwriting the k's
            for j in range(mdl.NX):
                k1[j] -= lam[j] * x[j]
                xa[j] = e_half[j] * x[j] + q[j] * k1[j]
            _derivative(t + 0.5 * dt, xa, pk, opt, grid, table, ctrl, path, road, kin, k2, sig,
                        False, False, inp, zroad, work, mass6, rhs6, flags)
            for j in range(mdl.NX):
                k2[j] -= lam[j] * xa[j]
                xb[j] = e_half[j] * x[j] + q[j] * k2[j]
            _derivative(t + 0.5 * dt, xb, pk, opt, grid, table, ctrl, path, road, kin, k3, sig,
                        False, False, inp, zroad, work, mass6, rhs6, flags)
            for j in range(mdl.NX):
                k3[j] -= lam[j] * xb[j]
                xc[j] = e_half[j] * xa[j] + q[j] * (2.0 * k3[j] - k1[j])
            _derivative(t + dt, xc, pk, opt, grid, table, ctrl, path, road, kin, k4, sig, False,
                        False, inp, zroad, work, mass6, rhs6, flags)
            for j in range(mdl.NX):
                k4[j] -= lam[j] * xc[j]
                x[j] = (e_full[j] * x[j] + c1[j] * k1[j] + c2[j] * (k2[j] + k3[j])
                        + c3[j] * k4[j])
            t = (step + 1) * dt
        for r in range(rec, out.shape[1]):
            out[k, r, :] = np.nan


@dataclass(frozen=True)
class BatchSignals:
    """Signals of N runs on one time grid: ``signals`` (N, n_times, N_SIG) named by
    ``signal_names`` (a model's SIGNAL_NAMES), NaN after a run stopped; per-run
    events as arrays (NaN / -1 when none). The batch result of any model."""

    time_s: np.ndarray
    signals: np.ndarray
    first_lift_off_s: np.ndarray
    first_lift_off_wheel: np.ndarray
    rollover_s: np.ndarray
    stop_s: np.ndarray
    signal_names: tuple[str, ...] = mdl.SIGNAL_NAMES

    def signal(self, name: str) -> np.ndarray:
        """(N, n_times) array of one named signal."""
        return self.signals[:, :, self.signal_names.index(name)]


@dataclass(frozen=True)
class BatchResult(BatchSignals):
    """The 14-DOF model's batch (:func:`simulate_batch`): :class:`BatchSignals`
    named by :data:`suspkit.dynamics.model.SIGNAL_NAMES`, each run available as a
    :class:`SimulationResult`."""

    solver: str = "ETDRK4 fixed step"

    def run(self, k: int, params: VehicleParams, maneuver: Maneuver,
            options: ModelOptions) -> SimulationResult:
        """Run ``k`` as a :class:`SimulationResult` (its rows up to the stop)."""
        keep = ~np.isnan(self.signals[k, :, 0])
        wheel = int(self.first_lift_off_wheel[k])
        return SimulationResult.from_signals(
            self.time_s[keep], self.signals[k, keep], params=params, maneuver=maneuver,
            options=options,
            first_lift_off_s=_or_none(self.first_lift_off_s[k]),
            first_lift_off_wheel=mdl.CORNERS[wheel] if wheel >= 0 else None,
            rollover_s=_or_none(self.rollover_s[k]), solver=self.solver)


def _or_none(value: float) -> float | None:
    return None if math.isnan(value) else float(value)


def simulate_batch(params: VehicleParams, maneuver: Maneuver,
                   options: ModelOptions | None = None, *, kin: np.ndarray | None = None,
                   dt_s: float = 5e-3, output_dt_s: float = 0.01) -> BatchResult:
    """Fixed-step exponential RK4 (:func:`_etdrk4_batch`) over the batch of ``params``
    (fields of shape (N,)), compiled and parallel; the same model, inputs and events as
    :func:`simulate`. ``dt_s`` up to 10 ms is stable and within plot accuracy of a small
    step while driving (docs/dynamics.md); at standstill use <= 2.5 ms."""
    options = options or ModelOptions()
    p = pack(params)
    arr = _arrays(maneuver, options, kin)
    grid = FixedGrid.of(maneuver.duration_s, dt_s, output_dt_s)
    x0 = np.array([static_state(row, maneuver.speed_m_s, maneuver.initial_roll_rate_rad_s,
                                maneuver.road) for row in p])
    out = np.empty((p.shape[0], grid.n_records, mdl.N_SIG))
    events = np.empty((p.shape[0], 4))
    _etdrk4_batch(x0, p, arr.opt, arr.sched_t, arr.sched, arr.ctrl, arr.path, arr.road,
                  arr.kin, dt_s, grid.n_steps, grid.record_every, out, events)
    wheel = np.nan_to_num(events[:, 1], nan=-1).astype(int)
    return BatchResult(time_s=grid.times(), signals=out,
                       first_lift_off_s=events[:, 0], first_lift_off_wheel=wheel,
                       rollover_s=events[:, 2], stop_s=events[:, 3],
                       solver=f"ETDRK4 fixed step {dt_s * 1e3:g} ms")
