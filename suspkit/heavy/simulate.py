"""Time integration of the 6-DOF heavy-vehicle model.

- :func:`simulate_heavy`: one run with scipy ``solve_ivp`` (RK45 by default: the model
  is not stiff, and RK45 is 1.4x faster than LSODA here at the same accuracy, 1e-6 deg
  of roll against a 1e-10 DOP853 reference) and events: first wheel
  lift-off (recorded), tip-up (both wheels of one side unloaded; terminal: the
  rollover threshold of a solid-axle vehicle, beyond which the model's springs would
  hold a body that is tipping), roll limit and stop (terminal);
- :func:`simulate_heavy_batch`: classical fixed-step RK4, compiled and parallel over
  a batch of parameter sets (the model has no stiff tire or wheel-spin states, so the
  14-DOF model's exponential integrator is not needed).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numba import njit, prange

from suspkit.dynamics import model as dm
from suspkit.dynamics.harness import Events, FixedGrid, run_single
from suspkit.dynamics.integrate import BatchSignals, record_events
from suspkit.dynamics.maneuvers import Maneuver
from suspkit.dynamics.results import SimulationResult
from suspkit.dynamics.tire import JIT
from suspkit.errors import SuspkitInputError
from suspkit.heavy import model as hm
from suspkit.heavy.params import FORMS, M2_READINGS, HeavyParams, pack

FRAME = "ISO 8855 axes at the ground point below the whole-vehicle CG"
# plots beside the 14-DOF model's (suspkit.dynamics.plots): seed 003 Figs 5a, 5b, 6b
PLOTS = {
    "speed.png": (("u_m_s",), "longitudinal velocity V_x (m/s)"),
    "path.png": (("y_m",), "path: y (m, + = left)", "x_m"),
    "pitch.png": (("pitch_deg",), "pitch angle (deg, + = nose down)"),
}


@dataclass(frozen=True)
class HeavyOptions:
    """``form`` M1 / M2; ``m2_reading`` "rigid" (spec R2, default) or "literal" (R1);
    ``partners``: add the symmetric mass-matrix partners (A_c in yaw, M_s x_s in bounce;
    off = the printed one-sided form); ``coriolis_exact``: the exact -2 M_s h_p V_psi
    V_theta - M_s h_p theta dV_psi in (4a) instead of the printed single term;
    ``pitch_gravity`` "printed" (M_s g h) or "a_h" (A_h g); ``slip_reference`` "G"
    (a' = a, b' = b) or "printed" (x_ref = x_s + x_u)."""

    form: str = "M1"
    m2_reading: str = "rigid"
    partners: bool = True
    coriolis_exact: bool = False
    pitch_gravity: str = "printed"
    slip_reference: str = "G"

    def __post_init__(self):
        if self.form not in FORMS:
            raise SuspkitInputError(f"unknown form {self.form!r}", key="form")
        if self.m2_reading not in M2_READINGS:
            raise SuspkitInputError(f"unknown M2 reading {self.m2_reading!r}",
                                    key="m2_reading")

    def vector(self) -> np.ndarray:
        opt = np.zeros(hm.N_OPT, dtype=np.int64)
        opt[hm.PARTNERS] = int(self.partners)
        opt[hm.CORIOLIS_EXACT] = int(self.coriolis_exact)
        return opt

    def packed(self, params: HeavyParams) -> np.ndarray:
        return pack(params, self.form, self.m2_reading, self.pitch_gravity,
                    self.slip_reference)


@njit(**JIT)
def _scratch():
    """(inp, iso, zroad, no_road, work, mm, rhs, sig): scratch of :func:`_derivative`."""
    return (np.empty(dm.N_INPUT), np.zeros(dm.NX), np.empty(4), np.zeros((0, 3)),
            np.empty((hm.N_WORK_ROWS, 4)), np.empty((6, 6)), np.empty(6), np.empty(hm.N_SIG))


@njit(inline="always", **JIT)
def _derivative(t, x, p, p14, opt, sched_t, sched, ctrl, path, wind, dx, want_sig, inp, iso,
                zroad, no_road, work, mm, rhs, sig):
    w = hm.evaluate_inputs(t, x, p14, sched_t, sched, ctrl, path, no_road, wind, inp, iso, zroad)
    hm.vehicle_rhs(x, p, opt, inp, w, dx, sig, want_sig, work, mm, rhs)


@njit(**JIT)
def rhs_single(t, x, p, p14, opt, sched_t, sched, ctrl, path, wind):
    """dx/dt of one vehicle (for solve_ivp)."""
    dx = np.empty(hm.NX)
    inp, iso, zroad, no_road, work, mm, rhs, sig = _scratch()
    _derivative(t, x, p, p14, opt, sched_t, sched, ctrl, path, wind, dx, False, inp, iso, zroad,
                no_road, work, mm, rhs, sig)
    return dx


@njit(**JIT)
def signals_at(times, states, p, p14, opt, sched_t, sched, ctrl, path, wind):
    """The output signals (K, N_SIG) at the K (time, state) rows."""
    out = np.empty((times.shape[0], hm.N_SIG))
    dx = np.empty(hm.NX)
    inp, iso, zroad, no_road, work, mm, rhs, sig = _scratch()
    for k in range(times.shape[0]):
        _derivative(times[k], states[k], p, p14, opt, sched_t, sched, ctrl, path, wind, dx, True,
                    inp, iso, zroad, no_road, work, mm, rhs, sig)
        for j in range(hm.N_SIG):      # element-wise: a row assignment compiles numba's
            out[k, j] = sig[j]         # shape-mismatch error (about 3 s on a cold cache)
    return out


@njit(**JIT)
def _margins(x, work, ctrl):
    """(lowest unclipped wheel load N, its wheel, tip-up margin N, roll margin rad, speed
    margin m/s): each event fires when its margin crosses zero from above."""
    lowest = 1e18
    wheel = 0
    for i in range(4):
        if work[hm.R_FZRAW, i] < lowest:
            lowest, wheel = work[hm.R_FZRAW, i], i
    tip = min(max(work[hm.R_FZRAW, 0], work[hm.R_FZRAW, 2]),
              max(work[hm.R_FZRAW, 1], work[hm.R_FZRAW, 3]))
    return (lowest, wheel, tip, ctrl[dm.ROLL_LIMIT] - abs(x[hm.TH]),
            x[hm.VX] - ctrl[dm.STOP_SPEED])


@njit(**JIT)
def event_margins(t, x, p, p14, opt, sched_t, sched, ctrl, path, wind):
    dx = np.empty(hm.NX)
    inp, iso, zroad, no_road, work, mm, rhs, sig = _scratch()
    _derivative(t, x, p, p14, opt, sched_t, sched, ctrl, path, wind, dx, False, inp, iso, zroad,
                no_road, work, mm, rhs, sig)
    return _margins(x, work, ctrl)


#: the margins of :func:`_margins`: lowest load (its wheel next), tip-up and roll limit
#: (rollover), stop
EVENTS = Events(lift=0, rollover=(2, 3), stop=(4,))


def _inputs(maneuver: Maneuver):
    wind = getattr(maneuver, "wind", np.zeros((0, 2)))
    return (maneuver.schedule_t, maneuver.schedule, maneuver.controller(), maneuver.path,
            np.ascontiguousarray(wind, dtype=float))


def simulate_heavy(params: HeavyParams, maneuver: Maneuver, options: HeavyOptions | None = None,
                   *, output_dt_s: float = 0.01, method: str = "RK45", rtol: float = 1e-6,
                   atol: float = 1e-8) -> SimulationResult:
    """One run with ``solve_ivp`` and events; signals every ``output_dt_s``."""
    options = options or HeavyOptions()
    p = options.packed(params)
    p14 = hm.proxy_row(p)
    opt = options.vector()
    args = (p, p14, opt, *_inputs(maneuver))
    x0 = hm.static_state(p, maneuver.speed_m_s, maneuver.initial_roll_rate_rad_s)
    run = run_single(rhs_single, signals_at, event_margins, args, x0, maneuver, EVENTS,
                     hm.CORNERS, method=method, rtol=rtol, atol=atol, output_dt_s=output_dt_s)
    result = SimulationResult.from_run(
        run, params=params, maneuver=maneuver, options=options,
        solver=f"solve_ivp {method} rtol={rtol} atol={atol}",
        signal_names=hm.SIGNAL_NAMES, frame=FRAME)
    result.meta["plots"] = PLOTS
    return result


@njit(parallel=True, **JIT)
def _rk4_batch(x0, p, p14, opt, grid, table, ctrl, path, wind, dt, n_steps, record_every,
               out, events):
    """Classical RK4 for every row of ``p`` (parallel); ``out`` (N, n_rec, N_SIG) the
    signals every ``record_every`` steps (NaN after a stop); ``events`` (N, 4): first
    lift-off time, its wheel, tip-up / roll-limit time, stop time (NaN when none)."""
    n = x0.shape[0]
    for k in prange(n):
        x = x0[k].copy()
        pk = p[k].copy()
        p14k = p14[k].copy()
        k1 = np.empty(hm.NX)
        k2 = np.empty(hm.NX)
        k3 = np.empty(hm.NX)
        k4 = np.empty(hm.NX)
        xs = np.empty(hm.NX)
        inp, iso, zroad, no_road, work, mm, rhs, sig = _scratch()
        events[k, :] = np.nan
        t = 0.0
        rec = 0
        for step in range(n_steps + 1):
            record = step % record_every == 0
            _derivative(t, x, pk, p14k, opt, grid, table, ctrl, path, wind, k1, record, inp,
                        iso, zroad, no_road, work, mm, rhs, sig)
            if record:
                for j in range(hm.N_SIG):     # element-wise, as signals_at
                    out[k, rec, j] = sig[j]
                rec += 1
            lowest, wheel, tip, roll_margin, speed_margin = _margins(x, work, ctrl)
            stop = -1.0 if tip < 0.0 or roll_margin < 0.0 else 1.0
            if record_events(events, k, t, lowest, wheel, stop, speed_margin) or step == n_steps:
                break
            for j in range(hm.NX):
                xs[j] = x[j] + 0.5 * dt * k1[j]
            _derivative(t + 0.5 * dt, xs, pk, p14k, opt, grid, table, ctrl, path, wind, k2,
                        False, inp, iso, zroad, no_road, work, mm, rhs, sig)
            for j in range(hm.NX):
                xs[j] = x[j] + 0.5 * dt * k2[j]
            _derivative(t + 0.5 * dt, xs, pk, p14k, opt, grid, table, ctrl, path, wind, k3,
                        False, inp, iso, zroad, no_road, work, mm, rhs, sig)
            for j in range(hm.NX):
                xs[j] = x[j] + dt * k3[j]
            _derivative(t + dt, xs, pk, p14k, opt, grid, table, ctrl, path, wind, k4, False,
                        inp, iso, zroad, no_road, work, mm, rhs, sig)
            for j in range(hm.NX):
                x[j] += dt / 6.0 * (k1[j] + 2.0 * (k2[j] + k3[j]) + k4[j])
            t = (step + 1) * dt
        for r in range(rec, out.shape[1]):
            out[k, r, :] = np.nan


def simulate_heavy_batch(params: Sequence[HeavyParams], maneuver: Maneuver,
                         options: HeavyOptions | None = None, *, dt_s: float = 5e-3,
                         output_dt_s: float = 0.01) -> BatchSignals:
    """Fixed-step RK4 over the parameter sets ``params``, compiled and parallel."""
    options = options or HeavyOptions()
    p = np.array([options.packed(q) for q in params])
    p14 = np.array([hm.proxy_row(row) for row in p])
    grid = FixedGrid.of(maneuver.duration_s, dt_s, output_dt_s)
    x0 = np.array([hm.static_state(row, maneuver.speed_m_s, maneuver.initial_roll_rate_rad_s)
                   for row in p])
    out = np.empty((p.shape[0], grid.n_records, hm.N_SIG))
    events = np.empty((p.shape[0], 4))
    _rk4_batch(x0, p, p14, options.vector(), *_inputs(maneuver), dt_s, grid.n_steps,
               grid.record_every, out, events)
    wheel = np.nan_to_num(events[:, 1], nan=-1).astype(int)
    return BatchSignals(grid.times(), out, events[:, 0], wheel,
                        events[:, 2], events[:, 3], signal_names=hm.SIGNAL_NAMES)
