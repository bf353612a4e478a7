"""Hydro-pneumatic struts inside the Ghike & Shim 14-DOF model: the circuit packed
into a block of the model's parameter vector, and the compiled strut forces that
replace its corner springs and dampers (``[suspension] kind = "hydropneumatic"``).

Block layout (offsets from its start): on flag, N circuits, NV valve rows, n, p_amb,
motion ratios (4), B (4 x MAX_CIRCUITS), V_c0, p_c0 (MAX_CIRCUITS each), valve rows
(MAX_VALVES x 4), valve laws (MAX_VALVES x 3). Oil is incompressible and the lines
carry no state, so the gas volumes follow the travels: V_c = V_c0 - b_c . (MR z).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from suspkit.errors import SuspkitInputError
from suspkit.jit_cache import JIT
from suspkit.struts.suspension import StrutSetup

MAX_CIRCUITS = 4
MAX_VALVES = 12
ON, NCIRC, NVALVE, NPOLY, PAMB, MR = 0, 1, 2, 3, 4, 5
BMAT = MR + 4
VOL = BMAT + 4 * MAX_CIRCUITS
PRES = VOL + MAX_CIRCUITS
ROWS = PRES + MAX_CIRCUITS
LAWS = ROWS + 4 * MAX_VALVES
BLOCK_SIZE = LAWS + 3 * MAX_VALVES


def pack_struts(setup: StrutSetup | None) -> np.ndarray:
    """The block (BLOCK_SIZE,) of a :class:`StrutSetup` (all zero: springs)."""
    out = np.zeros(BLOCK_SIZE)
    if setup is None:
        return out
    c = setup.circuit
    nc, nv = c.n_circuits, c.valve_rows_m2.shape[0]
    if nc > MAX_CIRCUITS or nv > MAX_VALVES:
        raise SuspkitInputError(f"the 14-DOF model takes up to {MAX_CIRCUITS} circuits and "
                                f"{MAX_VALVES} valves", key="circuit")
    out[ON], out[NCIRC], out[NVALVE] = 1.0, nc, nv
    out[NPOLY], out[PAMB] = c.polytropic_index, c.ambient_pressure_Pa
    out[MR:MR + 4] = setup.motion_ratios
    b = np.zeros((4, MAX_CIRCUITS))
    b[:, :nc] = c.incidence_m2
    out[BMAT:VOL] = b.ravel()
    out[VOL:VOL + nc] = c.gas_volume_m3
    out[PRES:PRES + nc] = c.pressure_Pa
    rows = np.zeros((MAX_VALVES, 4))
    rows[:nv] = c.valve_rows_m2
    out[ROWS:LAWS] = rows.ravel()
    laws = np.zeros((MAX_VALVES, 3))
    laws[:nv] = c.valve_laws
    out[LAWS:] = laws.ravel()
    return out


@njit(**JIT)
def wheel_force(p, at, travel, rate, i):
    """Force (N, + pushing the body up, along the wheel's travel) of the strut of
    corner ``i`` from the four wheel travels ``travel`` (m, + bump) and rates ``rate``
    (m/s): MR_i F_i(MR z, MR dz), total (static load included)."""
    force = 0.0
    for c in range(int(p[at + NCIRC])):
        b_ic = p[at + BMAT + MAX_CIRCUITS * i + c]
        if b_ic == 0.0:
            continue
        vol = p[at + VOL + c]
        for j in range(4):
            vol -= p[at + BMAT + MAX_CIRCUITS * j + c] * p[at + MR + j] * travel[j]
        p_amb = p[at + PAMB]
        pc = (p[at + PRES + c] + p_amb) * (p[at + VOL + c] / vol) ** p[at + NPOLY] - p_amb
        force += b_ic * pc
    for v in range(int(p[at + NVALVE])):
        g_i = p[at + ROWS + 4 * v + i]
        if g_i == 0.0:
            continue
        q = 0.0
        for j in range(4):
            q += p[at + ROWS + 4 * v + j] * p[at + MR + j] * rate[j]
        k = p[at + LAWS + 3 * v + 1] if q > 0.0 else p[at + LAWS + 3 * v + 2]
        force += g_i * (p[at + LAWS + 3 * v] * q + k * q * abs(q))
    return p[at + MR + i] * force
