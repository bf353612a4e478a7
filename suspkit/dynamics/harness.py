"""The one simulation harness of every vehicle model (:mod:`suspkit.models`).

A model hands the harness its compiled kernels in one shape, each called with the
model's own argument tuple ``args`` (its packed parameters and input tables):

- ``rhs(t, x, *args) -> dx/dt`` (one vehicle, for ``solve_ivp``);
- ``signals(times, states, *args) -> (K, n_signals)`` (the output signals at K rows);
- ``margins(t, x, *args) -> tuple``: the event margins, each firing when it crosses
  zero from above; :class:`Events` says which is which.

:func:`run_single` is the single run (``solve_ivp`` with the events, the signals
sampled on one grid, the first lift-off wheel found again at its event);
:class:`FixedGrid` the step and record counts of every fixed-step batch, whose
compiled loop each model keeps (the JIT cannot cache a loop that takes the model's
kernel as an argument: it would compile again in every process).

Nothing compiled here: the kernels are the models'.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

IMPLICIT_METHODS = ("LSODA", "BDF", "Radau")   # given the model's compiled Jacobian


@dataclass(frozen=True)
class Events:
    """The roles of a model's event margins (indices into its ``margins`` tuple):
    ``lift`` the lowest tire margin (recorded, not terminal; its wheel index is the
    next entry of the tuple), ``rollover`` the margins that end the run as a
    rollover, ``stop`` those that end it as a stop (speed floor)."""

    lift: int = 0
    rollover: tuple[int, ...] = ()
    stop: tuple[int, ...] = ()

    def solver_events(self) -> tuple[tuple[int, bool], ...]:
        """((margin index, terminal), ...) in the order lift, rollover, stop."""
        return ((self.lift, False), *((k, True) for k in (*self.rollover, *self.stop)))


@dataclass(frozen=True)
class SingleRun:
    """One run's arrays: ``time_s`` (K,), ``signals`` (K, n_signals), the first
    lift-off time and its wheel (a name of the model's ``wheels``; None when none) and
    the rollover time (None when none)."""

    time_s: np.ndarray
    signals: np.ndarray
    first_lift_off_s: float | None
    first_lift_off_wheel: str | None
    rollover_s: float | None


def solve_with_events(fun, x0: np.ndarray, maneuver, margins, events, *,
                      method: str, rtol: float, atol: float, output_dt_s: float, jac=None):
    """``solve_ivp`` over the manoeuvre with event functions read from one compiled
    ``margins(t, x)`` tuple (evaluated once per (t, x): solve_ivp asks each event at the
    same point); ``events`` = ((index into the margins, terminal), ...), each firing when
    its margin crosses zero from above. Returns (sol, times, states) sampled every
    ``output_dt_s``, a terminal event's own (t, x) appended (the run ends exactly there)."""
    last = [None, None, None]

    def cached(t, x):
        if x is not last[1] or t != last[0]:
            last[:] = t, x, margins(t, x)
        return last[2]

    functions = []
    for index, terminal in events:
        def event(t, x, index=index):
            return cached(t, x)[index]
        event.direction = -1.0
        event.terminal = terminal
        functions.append(event)
    t_eval = np.minimum(np.arange(0.0, maneuver.duration_s + 0.5 * output_dt_s, output_dt_s),
                        maneuver.duration_s)
    sol = solve_ivp(fun, (0.0, maneuver.duration_s), x0, method=method, t_eval=t_eval,
                    events=functions, rtol=rtol, atol=atol, max_step=maneuver.max_step_s,
                    **({"jac": jac} if jac is not None else {}))
    if sol.status < 0:
        raise RuntimeError(f"integration failed: {sol.message}")
    ends = [k for k, (_, terminal) in enumerate(events) if terminal and sol.t_events[k].size]
    times = np.append(sol.t, [sol.t_events[k][0] for k in ends])
    states = np.vstack([sol.y.T, *[sol.y_events[k][0][None, :] for k in ends]])
    return sol, times, states


def run_single(rhs, signals, margins, args: tuple, x0: np.ndarray, maneuver, events: Events,
               wheels: tuple[str, ...], *, method: str, rtol: float, atol: float,
               output_dt_s: float = 0.01, jacobian=None) -> SingleRun:
    """One run of a model's kernels (module doc) from ``x0`` through ``maneuver``
    (its duration and largest step); ``wheels`` names the wheel indices of the lift
    margin; ``jacobian(t, x, *args)`` is handed to the implicit methods."""
    jac = None
    if jacobian is not None and method in IMPLICIT_METHODS:
        def jac(t, x):
            return jacobian(t, x, *args)
    sol, times, states = solve_with_events(
        lambda t, x: rhs(t, x, *args), x0, maneuver, lambda t, x: margins(t, x, *args),
        events.solver_events(), method=method, rtol=rtol, atol=atol, output_dt_s=output_dt_s,
        jac=jac)
    out = signals(times, np.ascontiguousarray(states), *args)
    lift_t = float(sol.t_events[0][0]) if sol.t_events[0].size else None
    wheel = None
    if lift_t is not None:        # the wheel of least margin, found again at the event
        wheel = wheels[int(margins(lift_t, sol.y_events[0][0], *args)[events.lift + 1])]
    tipped = [sol.t_events[k][0] for k in range(1, 1 + len(events.rollover))
              if sol.t_events[k].size]
    return SingleRun(times, out, lift_t, wheel, float(min(tipped)) if tipped else None)


@dataclass(frozen=True)
class FixedGrid:
    """A fixed-step run's grid: ``n_steps`` steps of ``dt_s`` over the manoeuvre, the
    signals recorded every ``record_every`` steps, ``n_records`` rows."""

    dt_s: float
    n_steps: int
    record_every: int
    n_records: int

    @classmethod
    def of(cls, duration_s: float, dt_s: float, output_dt_s: float) -> FixedGrid:
        n_steps = int(round(duration_s / dt_s))
        every = max(1, int(round(output_dt_s / dt_s)))
        return cls(dt_s, n_steps, every, n_steps // every + 1)

    def times(self) -> np.ndarray:
        """The recorded times (s)."""
        return np.arange(self.n_records) * self.record_every * self.dt_s


@dataclass(frozen=True)
class ModelSetup:
    """What a vehicle model (:class:`suspkit.models.VehicleModel`) runs on: its typed
    parameters ``params`` (the model's own dataclass, built from a
    :class:`~suspkit.design.results.VehicleDesign` or the model's file), ``tables``
    (tabulated inputs such as the 14-DOF model's kinematics tables; None when off),
    the ``design`` it came from (None for a model with a file of its own), and what
    every result of it carries in ``meta``: the parameter ``notes``, the
    ``tire_source`` and plausibility ``warnings``."""

    params: object
    tables: np.ndarray | None = None
    design: object | None = None
    notes: tuple[str, ...] | list = ()
    tire_source: object = None
    warnings: tuple[str, ...] | list = ()

    def tag(self, result):
        """``result`` (a :class:`~suspkit.dynamics.results.SimulationResult`) with this
        setup's notes, tire source and warnings in its ``meta``."""
        result.meta["notes"] = self.notes
        result.meta["tire_source"] = self.tire_source
        result.meta["warnings"] = list(self.warnings)
        return result
