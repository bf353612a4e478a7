"""Seed 004's 14-DOF two-axle truck with solid axles and a hydro-pneumatic strut
network (spec ``hydropneumatic-14dof.md`` eqs (1a)-(1j), (2)-(4), 3.5, 4.7), one
compiled right-hand side.

Internally the seed's frame: SAE J670 (x forward, y right, z down), roll theta
(right side down +), pitch phi (nose up +), yaw psi (right +). The signals leave in
``interface.md``'s ISO 8855 terms (x forward, y left, z up; steer + left).

State (NX_BASE + N gas volumes): u, v, w (m/s), p, q, r (rad/s), theta, phi, psi
(rad), Z (m, down + from ride height), X, Y (m), axle bounce z_uf, z_ur (m, down +
from the free-tire datum), axle roll theta_uf, theta_ur (rad), their rates, the four
wheel spins omega (rad/s) and the circuits' gas volumes V_c (m^3,
dV_c/dt = -b_c . dx/dt).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from suspkit.dynamics.model import (
    BRAKE_COL,
    DRIVE_COL,
    MU_COL,
    OMEGA_BRAKE_RAD_S,
    SPEED_COL,
    STEER_COL,
    V_LOW_M_S,
    _interp_row,
    bracket,
)
from suspkit.dynamics.tire import JIT, N_MF, magic_formula_vector, tire_forces
from suspkit.struts.circuit import CORNERS, Circuit
from suspkit.struts.truck import TruckParams

# ---- state layout --------------------------------------------------------------------
U, V, W, P, Q, R, TH, PH, PS, Z, XP, YP = range(12)
ZU, TU, DZU, DTU, OM = 12, 14, 16, 18, 20          # (front, rear) pairs; OM: 4 wheels
GAS = 24
NX_BASE = 24

# ---- parameter vector ------------------------------------------------------------------
_NAMES = ("G", "MS", "MUF", "MUR", "IX", "IY", "IZ", "IXZ", "IUF", "IUR", "LF", "LR", "LSF",
          "LSR", "LTF", "LTR", "H", "H1", "KTF", "KTR", "CTF", "CTR", "IWF", "IWR", "RW",
          "KBF", "KBR", "FSTF", "FSTR", "ZUSTF", "ZUSTR", "TAU", "ARMF", "ARMR", "RCHF", "RCHR",
          "RSF", "RSR")
# ARMF / ARMR: the sprung CG's height over each axle's roll center, RCHF / RCHR the roll
# centers' heights above the ground (m), RSF / RSR the roll steer (SAE road-wheel steer,
# + right, per rad of body roll relative to the axle, + right side down)
(G, MS, MUF, MUR, IX, IY, IZ, IXZ, IUF, IUR, LF, LR, LSF, LSR, LTF, LTR, H, H1, KTF, KTR, CTF,
 CTR, IWF, IWR, RW, KBF, KBR, FSTF, FSTR, ZUSTF, ZUSTR, TAU, ARMF, ARMR, RCHF, RCHR, RSF,
 RSR) = range(len(_NAMES))
MFC = len(_NAMES)                    # the Magic Formula block
N_PARAMS = MFC + N_MF
SPEED_TAU_S = 0.5                    # speed hold: drive force m (u* - u) / tau on the rear

# ---- options ---------------------------------------------------------------------------
INERTIA_GROUPS, AXLE_RC_MOMENT, DIFF_LATERAL, ROLL_AXIS_SLIP = range(4)
N_OPT = 4
INERTIA_CHOICES = ("as_printed", "body_euler")

# ---- signals ---------------------------------------------------------------------------
BODY_SIGNALS = (
    "u_m_s", "v_m_s", "w_m_s", "roll_rate_deg_s", "pitch_rate_deg_s", "yaw_rate_deg_s",
    "roll_deg", "pitch_deg", "yaw_deg", "x_m", "y_m", "speed_kmh", "sideslip_deg",
    "ax_g", "ay_g", "az_g", "steer_deg", "body_height_mm", "front_axle_roll_deg",
    "rear_axle_roll_deg", "front_axle_height_mm", "rear_axle_height_mm",
)
CORNER_SIGNALS = (("travel", "_mm"), ("strut_force", "_N"), ("fz", "_N"), ("fx", "_N"),
                  ("fy", "_N"), ("slip_angle", "_deg"), ("slip_ratio", ""),
                  ("wheel_speed", "_rad_s"), ("torque", "_Nm"))
NB = len(BODY_SIGNALS)
NC = len(CORNER_SIGNALS)
DEG = 180.0 / math.pi


def signal_names(n_circuits: int) -> tuple[str, ...]:
    """Names of the signal columns: body, per corner, then circuit pressures (MPa)."""
    return (BODY_SIGNALS + tuple(f"{s}_{c}{u}" for s, u in CORNER_SIGNALS for c in CORNERS)
            + tuple(f"pressure_c{k}_MPa" for k in range(n_circuits)))


def pack(truck: TruckParams) -> np.ndarray:
    """The parameter vector (N_PARAMS,) the compiled model reads, static preloads
    (strut loads, free-tire datum of the axles) included."""
    p = np.zeros(N_PARAMS)
    t = truck
    kbf, kbr = t.bars_Nm_per_rad()
    values = (t.gravity_m_s2, t.sprung_mass_kg, t.front_axle_mass_kg, t.rear_axle_mass_kg,
              t.roll_inertia_kgm2, t.pitch_inertia_kgm2, t.yaw_inertia_kgm2,
              t.roll_yaw_product_kgm2, t.front_axle_roll_inertia_kgm2,
              t.rear_axle_roll_inertia_kgm2, t.cg_to_front_axle_m, t.cg_to_rear_axle_m,
              t.front_strut_half_spacing_m, t.rear_strut_half_spacing_m, t.front_half_track_m,
              t.rear_half_track_m, t.cg_height_m, t.cg_above_roll_axis_m,
              t.front_tire_rate_N_per_m, t.rear_tire_rate_N_per_m,
              t.front_tire_damping_N_s_per_m, t.rear_tire_damping_N_s_per_m,
              t.front_wheel_inertia_kgm2, t.rear_wheel_inertia_kgm2, t.rolling_radius_m,
              kbf, kbr)
    p[:len(values)] = values
    loads = t.static_strut_loads_N()
    p[FSTF], p[FSTR] = loads[0], loads[2]
    p[ZUSTF] = (p[MUF] * p[G] + 2.0 * p[FSTF]) / (2.0 * p[KTF])
    p[ZUSTR] = (p[MUR] * p[G] + 2.0 * p[FSTR]) / (2.0 * p[KTR])
    p[TAU] = SPEED_TAU_S
    # each axle's roll center: the truck's one roll axis (h - h_1), or its axle file's
    for arm, height, steer, axle in ((ARMF, RCHF, RSF, "front"), (ARMR, RCHR, RSR, "rear")):
        given = getattr(t, f"{axle}_roll_center_height_m")
        p[arm] = p[H1] if given is None else p[H] - given
        p[height] = p[H] - p[H1] if given is None else given
        p[steer] = -getattr(t, f"{axle}_roll_steer_deg_per_deg")       # ISO -> SAE
    p[MFC:] = magic_formula_vector(t.magic_formula, source=t.name, key="tire.magic_formula")
    return p


def static_state(p: np.ndarray, circuit: Circuit, speed_m_s: float,
                 roll_rate_rad_s: float = 0.0) -> np.ndarray:
    """Straight running at ``speed_m_s`` at the static ride height (H1 of the spec),
    optionally released with a body roll rate (ISO sign, the seed's p: same sign)."""
    x = np.zeros(NX_BASE + circuit.n_circuits)
    x[U] = speed_m_s
    x[P] = roll_rate_rad_s
    x[ZU], x[ZU + 1] = p[ZUSTF], p[ZUSTR]
    x[OM:OM + 4] = speed_m_s / p[RW]
    x[GAS:] = circuit.gas_volume_m3
    return x


@njit(**JIT)
def _road(road, s):
    """(height m, up +; slope dz/ds) of the road track columns at distance ``s``."""
    n = road.shape[0]
    if n < 2 or s <= road[0, 0] or s >= road[n - 1, 0]:
        return 0.0, 0.0, 0.0, 0.0
    lo = bracket(road, s)
    hi = lo + 1
    ds = road[hi, 0] - road[lo, 0]
    f = (s - road[lo, 0]) / ds
    sl = (road[hi, 1] - road[lo, 1]) / ds
    sr = (road[hi, 2] - road[lo, 2]) / ds
    return road[lo, 1] + f * sl * ds, sl, road[lo, 2] + f * sr * ds, sr


@njit(**JIT)
def _solve3(a, b):
    """x with a x = b for a 3x3 system (Cramer's rule; a, b overwritten-free)."""
    c00 = a[1, 1] * a[2, 2] - a[1, 2] * a[2, 1]
    c01 = a[1, 2] * a[2, 0] - a[1, 0] * a[2, 2]
    c02 = a[1, 0] * a[2, 1] - a[1, 1] * a[2, 0]
    det = a[0, 0] * c00 + a[0, 1] * c01 + a[0, 2] * c02
    x0 = (b[0] * c00 + a[0, 1] * (a[1, 2] * b[2] - b[1] * a[2, 2])
          + a[0, 2] * (b[1] * a[2, 1] - a[1, 1] * b[2])) / det
    x1 = (a[0, 0] * (b[1] * a[2, 2] - a[1, 2] * b[2]) + b[0] * c01
          + a[0, 2] * (a[1, 0] * b[2] - b[1] * a[2, 0])) / det
    x2 = (a[0, 0] * (a[1, 1] * b[2] - b[1] * a[2, 1]) + a[0, 1] * (b[1] * a[2, 0] - a[1, 0] * b[2])
          + b[0] * c02) / det
    return x0, x1, x2


@njit(**JIT)
def rhs(t, x, p, opt, bmat, vg0, pg0, n_poly, p_amb, vrows, vlaws, sched_t, sched, road,
        dx, sig, want_sig):
    """dx/dt into ``dx``; with ``want_sig`` the ISO signals into ``sig``. Arguments
    after ``opt``: the circuit (B, V_c0, p_c0, n, p_amb, valve rows, valve laws), the
    manoeuvre schedule (``suspkit.dynamics.model`` columns, steer ISO + left) and road
    (distance, z_left, z_right up +)."""
    inp = np.empty(sched.shape[1])
    _interp_row(t, sched_t, sched, inp)
    g, ms = p[G], p[MS]
    u, v, w, pr, qr, rr = x[U], x[V], x[W], x[P], x[Q], x[R]
    th, ph, ps = x[TH], x[PH], x[PS]
    groups = 1.0 if opt[INERTIA_GROUPS] == 1 else 0.0
    # (3) Euler rates, 3.1 road-frame velocities
    dth = pr + rr * ph
    dph = qr - rr * th
    dps = rr + qr * th
    big_u = u + w * ph
    big_v = v - w * th
    dz = w - u * ph + v * th
    delta_f = -inp[STEER_COL]                    # SAE: + right
    delta_r = 0.0
    if p[RSF] != 0.0 or p[RSR] != 0.0:           # roll steer of an axle file's axle
        delta_f += p[RSF] * (th - x[TU])
        delta_r = p[RSR] * (th - x[TU + 1])
    # ---- struts (3.5): compressions, rates, forces
    xs = np.empty(4)
    xd = np.empty(4)
    for i in range(4):
        front = i < 2
        side = -1.0 if i % 2 == 0 else 1.0           # y of the left strut is -l_s
        ls = p[LSF] if front else p[LSR]
        lx = p[LF] if front else -p[LR]
        a = 0 if front else 1
        zst = p[ZUSTF] if front else p[ZUSTR]
        xs[i] = (x[Z] - lx * ph + side * ls * th) - (x[ZU + a] + side * ls * x[TU + a] - zst)
        xd[i] = (dz - lx * dph + side * ls * dth) - (x[DZU + a] + side * ls * x[DTU + a])
    nc = bmat.shape[1]
    force = np.zeros(4)
    for c in range(nc):
        vol = x[GAS + c]
        pc = (pg0[c] + p_amb) * (vg0[c] / vol) ** n_poly - p_amb
        flow = 0.0
        for i in range(4):
            force[i] += bmat[i, c] * pc
            flow += bmat[i, c] * xd[i]
        dx[GAS + c] = -flow
        if want_sig:
            sig[NB + NC * 4 + c] = pc * 1e-6
    for k in range(vrows.shape[0]):
        qv = 0.0
        for i in range(4):
            qv += vrows[k, i] * xd[i]
        kk = vlaws[k, 1] if qv > 0.0 else vlaws[k, 2]
        drop = vlaws[k, 0] * qv + kk * qv * abs(qv)
        for i in range(4):
            force[i] += vrows[k, i] * drop
    # ---- tires: loads (3.3), slips (4), forces
    ft = np.empty(4)
    fxs = np.empty(4)
    fys = np.empty(4)
    kap = np.empty(4)
    alp = np.empty(4)
    torque = np.empty(4)
    zroad = np.zeros(4)
    for i in range(4):
        front = i < 2
        a = 0 if front else 1
        side = -1.0 if i % 2 == 0 else 1.0
        lt = p[LTF] if front else p[LTR]
        lx = p[LF] if front else -p[LR]
        zl, sl, zr, sr = _road(road, x[XP] + lx * math.cos(ps))
        z0 = -(zl if i % 2 == 0 else zr)                  # SAE: down +
        dz0 = -(sl if i % 2 == 0 else sr) * big_u
        zroad[i] = -z0
        zu = x[ZU + a] + side * lt * x[TU + a]
        dzu = x[DZU + a] + side * lt * x[DTU + a]
        kt = p[KTF] if front else p[KTR]
        ct = p[CTF] if front else p[CTR]
        ft[i] = max(0.0, kt * (zu - z0) + ct * (dzu - dz0))
        lat = big_v + lx * dps
        if opt[ROLL_AXIS_SLIP] == 1:
            lat -= (p[ARMF] if front else p[ARMR]) * pr
        lon = big_u - side * lt * dps
        den = max(abs(lon), V_LOW_M_S)
        delta = delta_f if front else delta_r
        alp[i] = delta - math.atan(lat / den)
        kap[i] = p[RW] * x[OM + i] / den - 1.0
        fx_iso, fy_iso = tire_forces(kap[i], alp[i], 0.0, ft[i], inp[MU_COL + i], p, MFC)
        fxs[i] = -fx_iso                                  # braking force, + rearward
        fys[i] = -fy_iso                                  # cornering force, + right
        drive = inp[DRIVE_COL + i]
        if not math.isnan(inp[SPEED_COL]) and not front:
            drive += 0.5 * ms * (inp[SPEED_COL] - u) / p[TAU] * p[RW]
        torque[i] = drive - inp[BRAKE_COL + i] * math.tanh(x[OM + i] / OMEGA_BRAKE_RAD_S)
        iw = p[IWF] if front else p[IWR]
        dx[OM + i] = (fxs[i] * p[RW] + torque[i]) / iw         # (2), T_b = -torque
    cf, sf = math.cos(delta_f), math.sin(delta_f)
    cr, sr = math.cos(delta_r), math.sin(delta_r)
    xt = 0.0
    yt_f = 0.0
    yt_r = 0.0
    for i in range(4):
        c, s = (cf, sf) if i < 2 else (cr, sr)
        xt -= fys[i] * s + fxs[i] * c
        if i < 2:
            yt_f += fys[i] * c - fxs[i] * s
        else:
            yt_r += fys[i] * c - fxs[i] * s
    yt = yt_f + yt_r
    f_f = force[0] + force[1]
    f_r = force[2] + force[3]
    f_sum = f_f + f_r
    # ---- sprung mass (1a)-(1f): two 3x3 blocks in (du, dv, dw) and (dp, dq, dr)
    ix, iy, iz, ixz = p[IX], p[IY], p[IZ], p[IXZ]
    m3 = np.empty((3, 3))
    b3 = np.empty(3)
    m3[0, 0], m3[0, 1], m3[0, 2] = ms, 0.0, ms * ph
    m3[1, 0], m3[1, 1], m3[1, 2] = 0.0, ms, -ms * th
    m3[2, 0], m3[2, 1], m3[2, 2] = -ms * ph, ms * th, ms
    b3[0] = xt - ms * (w * qr - v * rr - v * qr * th)
    b3[1] = yt + f_f * x[TU] + f_r * x[TU + 1] - ms * (u * rr - w * pr + u * qr * th)
    b3[2] = ms * g - f_sum - ms * (v * pr - u * qr + u * rr * th + v * rr * ph)
    dx[U], dx[V], dx[W] = _solve3(m3, b3)
    kbf, kbr = p[KBF], p[KBR]
    lf, lr = p[LF], p[LR]
    roll_m = (p[LSF] * (force[0] - force[1]) + p[LSR] * (force[2] - force[3])
              - kbf * (th - x[TU]) - kbr * (th - x[TU + 1]))
    pitch_m = lf * f_f - lr * f_r
    yaw_m = (lf * ((fys[0] + fys[1]) * cf - (fxs[0] + fxs[1]) * sf)
             - lr * ((fys[2] + fys[3]) * cr - (fxs[2] + fxs[3]) * sr)
             - p[LTF] * (fxs[0] - fxs[1]) * cf - p[LTR] * ((fxs[2] - fxs[3]) * cr))
    if opt[DIFF_LATERAL] == 1:
        yaw_m -= p[LTF] * (fys[0] - fys[1]) * sf
        yaw_m -= p[LTR] * ((fys[2] - fys[3]) * sr)
    m3[0, 0], m3[0, 1], m3[0, 2] = ix, 0.0, -ixz
    m3[1, 0], m3[1, 1], m3[1, 2] = groups * ixz * th, iy, -groups * iz * th
    m3[2, 0], m3[2, 1], m3[2, 2] = (-groups * ix * ph - ixz, groups * iy * th,
                                    iz + groups * ixz * ph)
    b3[0] = ((iy - iz) * qr * rr + roll_m + ixz * pr * qr
             + groups * (iy * qr * qr + iz * rr * rr - ixz * pr * rr) * th
             + p[H1] * ms * g * th - p[ARMF] * yt - (p[ARMR] - p[ARMF]) * yt_r)
    b3[1] = ((iz - ix) * pr * rr + pitch_m + ixz * (rr * rr - pr * pr)
             + groups * (iz * rr * rr * ph + ixz * (rr * qr * th - rr * pr * ph)
                         - ix * pr * qr * th) + p[H] * xt)
    b3[2] = ((ix - iy) * pr * qr + yaw_m - ixz * rr * qr
             + groups * (-ix * pr * rr * th - iy * qr * rr * ph + ixz * rr * rr * th))
    dx[P], dx[Q], dx[R] = _solve3(m3, b3)
    dx[TH], dx[PH], dx[PS] = dth, dph, dps
    dx[Z] = dz
    dx[XP] = big_u * math.cos(ps) - big_v * math.sin(ps)
    dx[YP] = big_u * math.sin(ps) + big_v * math.cos(ps)
    # ---- axles (1g)-(1j)
    rc = 1.0 if opt[AXLE_RC_MOMENT] == 1 else 0.0
    for a in range(2):
        i, j = 2 * a, 2 * a + 1
        mu_ = p[MUF] if a == 0 else p[MUR]
        iu = p[IUF] if a == 0 else p[IUR]
        ls = p[LSF] if a == 0 else p[LSR]
        lt = p[LTF] if a == 0 else p[LTR]
        kb = kbf if a == 0 else kbr
        ya = yt_f if a == 0 else yt_r
        rch = p[RCHF] if a == 0 else p[RCHR]
        dx[ZU + a] = x[DZU + a]
        dx[TU + a] = x[DTU + a]
        dx[DZU + a] = (mu_ * g + force[i] + force[j] - ft[i] - ft[j]) / mu_
        dx[DTU + a] = (-ls * force[i] + ls * force[j] + kb * (th - x[TU + a])
                       + lt * (ft[i] - ft[j]) - rc * rch * ya) / iu
    if want_sig:
        speed = math.hypot(big_u, big_v)
        body = (u, -v, -w, pr * DEG, -qr * DEG, -rr * DEG, th * DEG, -ph * DEG, -ps * DEG,
                x[XP], -x[YP], speed * 3.6, -math.atan2(big_v, max(big_u, V_LOW_M_S)) * DEG,
                xt / ms / g, -(yt + f_f * x[TU] + f_r * x[TU + 1]) / ms / g,
                (f_sum / ms - g) / g, inp[STEER_COL] * DEG, -x[Z] * 1e3, x[TU] * DEG,
                x[TU + 1] * DEG, -(x[ZU] - p[ZUSTF]) * 1e3, -(x[ZU + 1] - p[ZUSTR]) * 1e3)
        for k in range(NB):
            sig[k] = body[k]
        for i in range(4):
            corner = (xs[i] * 1e3, force[i], ft[i], -fxs[i], -fys[i], alp[i] * DEG, kap[i],
                      x[OM + i], torque[i])
            for k in range(NC):
                sig[NB + 4 * k + i] = corner[k]


@njit(**JIT)
def margins(t, x, p, road, stop_speed):
    """(least static tire compression m, its wheel, speed margin m/s): the lift-off and
    stop events fire when a margin crosses zero from above."""
    lowest = 1e9
    wheel = 0
    for i in range(4):
        a = 0 if i < 2 else 1
        side = -1.0 if i % 2 == 0 else 1.0
        lt = p[LTF] if i < 2 else p[LTR]
        lx = p[LF] if i < 2 else -p[LR]
        zl, _, zr, _ = _road(road, x[XP] + lx * math.cos(x[PS]))
        comp = x[ZU + a] + side * lt * x[TU + a] + (zl if i % 2 == 0 else zr)
        if comp < lowest:
            lowest, wheel = comp, i
    return lowest, wheel, x[U] - stop_speed
