"""The caps that keep every command finite, each raised by an option (README
"Caps"), and the stiffness check of the 14-DOF model's integrators.

A cap is a size beyond which a run would take minutes to hours or exhaust
memory; the error names the value, the cap and the option that raises it.
"""

from __future__ import annotations

import math

import numpy as np

from suspkit.errors import SuspkitInputError

#: sweep: states over all requested sweeps (a grid counts steps^2); ``--max-states``.
MAX_STATES = 250_000
#: study: evaluations a study file asks for (optimize: starts x the
#: least-squares budget of each start; tolerance: samples, twice with a nudge;
#: doe: samples, Saltelli's N (d + 2)); about 2-20 ms each; ``--max-evaluations``.
MAX_STUDY_EVALUATIONS = 50_000
#: sensitivity: states over the requested sweeps (about 11 ms and 55 kB of
#: derivatives each); ``--max-states``.
MAX_SENSITIVITY_STATES = 2_001
#: simulate --vary: variants in a batch; ``--max-batch``.
MAX_BATCH = 2_000
#: simulate: the fastest wheel-hop mode (wheel and tire rates and the bar against
#: the unsprung mass), Hz; an adaptive solver's cost grows with it; ``--max-hop-hz``.
MAX_HOP_HZ = 200.0
#: simulate --vary: the fixed step of the batch integrator, s, and the largest
#: |lambda| h at which its exponential RK4 stays stable on the hop mode (RK4's
#: real-axis bound is 2.79; 2.5 leaves a margin). 2.5 / 5 ms = 80 Hz.
BATCH_STEP_S = 5e-3
STABLE_LAMBDA_H = 2.5


#: the largest count a cap option takes (a larger one is this: no cap at all)
MAX_CAP = 10 ** 18


def check_cap(value: float, cap: float, *, what: str, key: str, option: str,
              source: str | None = None) -> None:
    """Raise unless ``value`` <= ``cap``: ``what`` describes the value (a sentence
    fragment with the number), ``key`` the option (or, with ``source``, the file's
    key) that asked for it, ``option`` the flag that raises the cap."""
    if value > cap:
        raise SuspkitInputError(f"{what}, over the cap of {cap:g} (raise it with {option})",
                                source=source, key=key)


def parse_cap(text: str | None, default: float, option: str, *, integer: bool = True) -> float:
    """A cap option's value: a positive number (whole for counts); ``default`` when None."""
    if text is None:
        return default
    try:
        value = int(text) if integer else float(text)
    except ValueError:
        kind = "a whole number" if integer else "a number"
        raise SuspkitInputError(f"expected {kind}, got {text!r}", key=option) from None
    if integer:
        value = min(value, MAX_CAP)       # a 400-digit cap is no cap, not an OverflowError
    if not math.isfinite(value) or value <= 0:
        raise SuspkitInputError(f"must be > 0, got {text!r}", key=option)
    return value


def hop_rate_per_s(axle) -> np.ndarray:
    """|lambda| (1/s) of the wheel-hop mode of an axle
    (:class:`suspkit.dynamics.params.AxleParams`, fields scalars or batch arrays): the
    larger root magnitude of m s^2 + b s + k with m the unsprung mass, b the wheel
    damping and k = wheel rate + tire rate + the bar's 2 K / track^2 (opposite wheels)."""
    m = np.asarray(axle.unsprung_mass_kg, dtype=float)
    b = np.asarray(axle.wheel_damping_N_s_per_m, dtype=float)
    k = (np.asarray(axle.wheel_rate_N_per_m, dtype=float)
         + np.asarray(axle.tire_rate_N_per_m, dtype=float)
         + 2.0 * np.asarray(axle.arb_roll_stiffness_Nm_per_rad, dtype=float)
         / np.asarray(axle.track_m, dtype=float) ** 2)
    with np.errstate(all="ignore"):
        half = b / (2.0 * m)
        disc = half ** 2 - k / m
        over = half + np.sqrt(np.maximum(disc, 0.0))   # overdamped: the fast real root
        return np.where(disc > 0.0, over, np.sqrt(k / m))


def check_stiffness(params, *, max_hop_hz: float, batch: bool, option: str,
                    source: str | None = None) -> None:
    """Refuse a vehicle (:class:`suspkit.dynamics.params.VehicleParams`) whose
    wheel-hop mode is beyond ``max_hop_hz`` or, for a fixed-step batch, beyond
    the step's stability (|lambda| h <= :data:`STABLE_LAMBDA_H`)."""
    for name in ("front", "rear"):
        rate = hop_rate_per_s(getattr(params, name))
        worst = float(np.nanmax(rate)) if np.size(rate) else 0.0
        if not math.isfinite(worst):
            continue                        # the parameter checks name non-finite values
        hz = worst / (2.0 * math.pi)
        if batch and worst * BATCH_STEP_S > STABLE_LAMBDA_H:
            limit_hz = STABLE_LAMBDA_H / BATCH_STEP_S / (2.0 * math.pi)
            raise SuspkitInputError(
                f"{name} wheel-hop mode {hz:.4g} Hz: stiffness ratio |lambda| h = "
                f"{worst * BATCH_STEP_S:.3g} with the batch's fixed {BATCH_STEP_S * 1e3:g} ms "
                f"step, stable up to {STABLE_LAMBDA_H:g} ({limit_hz:.0f} Hz): lower the wheel, "
                "tire or bar rate or raise the unsprung mass, or run it alone without --vary",
                source=source, key="--vary")
        if hz > max_hop_hz:
            raise SuspkitInputError(
                f"{name} wheel-hop mode {hz:.4g} Hz (wheel, tire and bar rates against the "
                f"unsprung mass) exceeds the cap of {max_hop_hz:g} Hz (a model this stiff "
                f"takes minutes to integrate; raise the cap with {option})", source=source,
                key=option)
