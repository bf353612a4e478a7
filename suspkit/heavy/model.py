"""The Abbassi, Ait-Amirat & Outbib 6-DOF heavy-vehicle model (seed 003, eqs 1-9), M1
and M2 in one compiled function.

Transcription: ``shared/spec/heavy-vehicle-6dof.md`` (equation numbers are the
paper's, signs as reconstructed there). Inside, SAE axes at the ground point below
the whole-vehicle CG G: x forward, y right, z down; roll theta + = right side down,
pitch phi + = nose up, yaw psi + = right turn, steer + = right; wheels 1 FL, 2 FR,
3 RL, 4 RR (left at y = -l). Outputs are converted to ISO 8855 (suspkit's frame) in
the signals (spec 1.5).

State (NX = 12): V_x, V_y, V_z, V_theta, V_phi, V_psi (body), theta, phi, psi (eq 1),
bounce z (down, from the spring-free datum), X, Y (ground, SAE).

Choices where the paper is silent (docs/dynamics.md): the symmetric partners
A_c (yaw row) and -M_s x_s (bounce row) added (``opt[PARTNERS]``); the printed single
Coriolis term of (4a), the exact pair as ``opt[CORIOLIS_EXACT]``; vertical pairing
(a): V_z body-axis, the dampers on dz/dt = V_z - V_x phi + V_y theta; algebraic
normal loads of spec section 6 with the lateral acceleration from one fixed-point
pass, clipped at 0; F_x prescribed (speed hold / brake torques over the loaded radius)
and limited, with F_y, by the friction ellipse; aerodynamic forces at the center of
pressure, with their roll, pitch and yaw moments about G's ground point.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from suspkit.dynamics import model as dm
from suspkit.dynamics import params as dp
from suspkit.dynamics.rigid_body import solve_in_place
from suspkit.dynamics.tire import FZ0 as MF_FZ0
from suspkit.dynamics.tire import JIT, PDX1, PDX2, tire_forces
from suspkit.heavy import params as P

VX, VY, VZ, VTH, VPH, VPS, TH, PH, PS, Z, XG, YG = range(12)
NX = 12
CORNERS = dm.CORNERS
PARTNERS, CORIOLIS_EXACT = 0, 1
N_OPT = 2
V_LOW_M_S = dm.V_LOW_M_S
DEG = 180.0 / math.pi

BODY_SIGNALS = (
    "u_m_s", "v_m_s", "w_m_s", "roll_rate_deg_s", "pitch_rate_deg_s", "yaw_rate_deg_s",
    "roll_deg", "pitch_deg", "yaw_deg", "x_m", "y_m", "speed_kmh", "sideslip_deg",
    "ax_g", "ay_g", "az_g", "steer_deg", "hand_wheel_deg", "bounce_mm", "crosswind_m_s",
    "aero_side_force_N",
)
CORNER_SIGNALS = (("travel", "_mm"), ("fz", "_N"), ("fx", "_N"), ("fy", "_N"),
                  ("slip_angle", "_deg"))
SIGNAL_NAMES = BODY_SIGNALS + tuple(f"{stem}_{c}{unit}" for stem, unit in CORNER_SIGNALS
                                    for c in CORNERS)
NB = len(BODY_SIGNALS)
NC = len(CORNER_SIGNALS)
N_SIG = len(SIGNAL_NAMES)
# rows of the per-wheel scratch ``work`` (N_WORK_ROWS, 4)
R_FZ, R_FZRAW, R_FX, R_FY, R_ALPHA, R_TRAVEL = range(6)
N_WORK_ROWS = 6


def proxy_row(p: np.ndarray) -> np.ndarray:
    """A 14-DOF parameter row holding only what :func:`suspkit.dynamics.model.evaluate_inputs`
    reads (wheelbase, total mass, drive shares, wheel radius), so the 14-DOF driver and
    speed hold drive this model too (their wheel torques are divided by the same radius)."""
    row = np.zeros(dp.N_PARAMS)
    row[dp.G], row[dp.M] = p[P.G], p[P.SPEED_HOLD_MASS]
    row[dp.A], row[dp.B] = p[P.A], p[P.B]
    row[dp.STEER_RATIO] = p[P.STEER_RATIO]
    for base14, base in ((dp.FRONT, P.FRONT), (dp.REAR, P.REAR)):
        row[base14 + dp.DRIVE] = p[base + P.DRIVE]
        row[base14 + dp.R0] = p[base + P.R]
        row[base14 + dp.BRAKE] = p[base + P.BRAKE]
    return row


@njit(**JIT)
def evaluate_inputs(t, x, p14, sched_t, sched, ctrl, path, no_road, wind, inp, iso, zroad):
    """The 14-DOF model's inputs (schedule, driver, speed hold) at (t, x): ``iso`` gets
    the ISO ground position and heading the driver reads (``no_road`` an empty (0, 3)
    road: the model has no vertical road input); returns the crosswind (m/s, ISO: + =
    blowing towards the vehicle's left) from ``wind`` (K, 2) [t s, w m/s]."""
    iso[dm.U] = x[VX]
    iso[dm.XPOS] = x[XG]
    iso[dm.YPOS] = -x[YG]
    iso[dm.PSI] = -x[PS]
    dm.evaluate_inputs(t, iso, p14, sched_t, sched, ctrl, path, no_road, inp, zroad)
    if wind.shape[0] < 2:
        return 0.0
    return dm._interp_table(t, wind, 1)


@njit(**JIT)
def _steer(p, inp, th):
    """(front, rear) road-wheel steer, SAE rad (+ right): the schedule's at the front and
    each axle's roll steer times the body roll ``th`` (axle files only; without, the
    schedule's steer as it is)."""
    delta_f = -inp[dm.STEER_COL]
    delta_r = 0.0
    if p[P.FRONT + P.ROLL_STEER] != 0.0 or p[P.REAR + P.ROLL_STEER] != 0.0:
        delta_f += p[P.FRONT + P.ROLL_STEER] * th
        delta_r = p[P.REAR + P.ROLL_STEER] * th
    return delta_f, delta_r


@njit(**JIT)
def _loads_and_forces(x, p, inp, a_y, zdot, work):
    """Normal loads (spec section 6, lateral acceleration ``a_y`` SAE m/s^2), slip angles
    (eq 3), prescribed F_x and Magic Formula F_y per wheel into ``work`` (SAE)."""
    th, ph = x[TH], x[PH]
    vx, vy, vz, vth, vph, vps = x[VX], x[VY], x[VZ], x[VTH], x[VPH], x[VPS]
    delta_f, delta_r = _steer(p, inp, th)
    for i in range(4):
        base = P.FRONT if i < 2 else P.REAR
        xi = p[P.A] if i < 2 else -p[P.B]
        half = p[base + P.L]
        side = -1.0 if i % 2 == 0 else 1.0
        yi = side * half
        k, c = 0.5 * p[base + P.K], 0.5 * p[base + P.C]
        travel = x[Z] - xi * x[PH] + yi * th - (p[P.Z_ST] - xi * p[P.PHI_ST])
        rate = zdot - xi * vph + yi * vth
        fz = (p[base + P.FZ0_WHEEL] + k * travel + c * rate + side * p[base + P.KARB] * th
              / (2.0 * half) - side * p[base + P.DIRECT] * a_y / (2.0 * half))
        work[R_TRAVEL, i] = travel
        work[R_FZRAW, i] = fz
        fz = max(fz, 0.0)
        work[R_FZ, i] = fz
        lever = p[P.A] - p[P.XREF] if i < 2 else -(p[P.B] + p[P.XREF])
        denom = max(vx + vz * ph - yi * vps, V_LOW_M_S)
        delta = delta_f if i < 2 else delta_r
        alpha = delta - (vy - vz * th + lever * vps) / denom            # (3), SAE
        work[R_ALPHA, i] = alpha
        mu_scale = inp[dm.MU_COL + i]
        at = base + P.MF
        fx = (inp[dm.DRIVE_COL + i]
              - inp[dm.BRAKE_COL + i] * math.tanh(vx / dm.OMEGA_BRAKE_RAD_S)) / p[base + P.R]
        mu_x = (p[at + PDX1] + p[at + PDX2] * (fz - p[at + MF_FZ0]) / p[at + MF_FZ0]) * mu_scale
        limit = mu_x * fz
        fx = min(max(fx, -limit), limit)
        ellipse = math.sqrt(max(1.0 - (fx / limit) ** 2, 0.0)) if limit > 0.0 else 0.0
        work[R_FX, i] = fx
        work[R_FY, i] = -tire_forces(0.0, alpha, 0.0, fz, mu_scale, p, at)[1] * ellipse


@njit(**JIT)
def assemble(x, p, opt, inp, wind, zdot, work, mm, rhs):
    """Eqs (4a)-(4f) as ``mm`` (6, 6) acc = ``rhs`` (6), acc = (dV_x, dV_y, dV_z, dV_theta,
    dV_phi, dV_psi), from the wheel forces in ``work``; returns the aerodynamic
    (F_ax, F_ay) SAE N."""
    g = p[P.G]
    m = p[P.M]
    a, b = p[P.A], p[P.B]
    th, ph = x[TH], x[PH]
    vx, vy, vth, vph, vps = x[VX], x[VY], x[VTH], x[VPH], x[VPS]
    delta_f, delta_r = _steer(p, inp, th)
    cf, sf = math.cos(delta_f), math.sin(delta_f)
    fxf = work[R_FX, 0] + work[R_FX, 1]
    fyf = work[R_FY, 0] + work[R_FY, 1]
    dfxf = work[R_FX, 1] - work[R_FX, 0]
    dfyf = work[R_FY, 1] - work[R_FY, 0]
    # the rear axle's forces in body axes: it steers only in roll (roll steer, 0 for
    # the seed's axle: then these are its wheel forces as they are, bit for bit)
    cr, sr = math.cos(delta_r), math.sin(delta_r)
    fxr_w = work[R_FX, 2] + work[R_FX, 3]
    fyr_w = work[R_FY, 2] + work[R_FY, 3]
    fxr = fxr_w * cr - fyr_w * sr
    fyr = fxr_w * sr + fyr_w * cr
    dfxr = (work[R_FX, 3] - work[R_FX, 2]) * cr - (work[R_FY, 3] - work[R_FY, 2]) * sr
    rel_y = vy + wind                                   # SAE wind = -ISO wind
    f_ax = -p[P.KAX] * vx * abs(vx)
    f_ay = -p[P.KAY] * rel_y * abs(rel_y)
    kf, kr = p[P.FRONT + P.K], p[P.REAR + P.K]
    bf, br = p[P.FRONT + P.C], p[P.REAR + P.C]
    lf, lr = p[P.FRONT + P.L], p[P.REAR + P.L]
    roll_mh = p[P.ROLL_M] * p[P.ROLL_H]
    partner = 1.0 if opt[PARTNERS] == 1 else 0.0
    coriolis = 2.0 if opt[CORIOLIS_EXACT] == 1 else 1.0
    mm[:, :] = 0.0
    # (4a)
    mm[0, 0] = m
    mm[0, 4] = -p[P.AH]
    if opt[CORIOLIS_EXACT] == 1:
        mm[0, 5] = -roll_mh * th
    rhs[0] = (fxf * cf + fxr - fyf * sf + f_ax + m * vps * vy + coriolis * roll_mh * vth * vps)
    # (4b)
    mm[1, 1] = m
    mm[1, 3] = roll_mh
    mm[1, 5] = p[P.AC]
    rhs[1] = fxf * sf + fyf * cf + fyr + f_ay - m * vps * vx
    # (4c), pairing (a)
    mm[2, 2] = p[P.BOUNCE_M]
    mm[2, 4] = -partner * p[P.MSXS]
    rhs[2] = (p[P.BOUNCE_M] * g - (kf + kr) * x[Z] - (bf + br) * zdot + (a * kf - b * kr) * ph
              + (a * bf - b * br) * vph + p[P.BOUNCE_M] * vx * vph)
    # (4d)
    mm[3, 1] = roll_mh
    mm[3, 3] = p[P.IX]
    mm[3, 5] = -p[P.IXZ]
    rhs[3] = (-roll_mh * vps * vx + p[P.AYZ] * vph * vps
              - (lf * lf * kf + lr * lr * kr + p[P.FRONT + P.KARB] + p[P.REAR + P.KARB]) * th
              - (lf * lf * bf + lr * lr * br) * vth + roll_mh * g * th + p[P.CP_ROLL_H] * f_ay)
    # (4e), with the static moment of the sprung weight at G_s (spec 3.3)
    mm[4, 0] = -p[P.AH]
    mm[4, 2] = -partner * p[P.MSXS]
    mm[4, 4] = p[P.IY]
    rhs[4] = (-p[P.AH] * vps * vy + p[P.AZX] * vps * vth
              - (a * a * kf + b * b * kr - p[P.PITCH_G] * g) * ph - (a * a * bf + b * b * br) * vph
              + (a * bf - b * br) * zdot + (a * kf - b * kr) * x[Z] - p[P.MSXS] * g
              - p[P.CP_H] * f_ax)
    # (4f)
    mm[5, 1] = partner * p[P.AC]
    mm[5, 3] = -p[P.IXZ]
    mm[5, 5] = p[P.IZ]
    rhs[5] = (a * (fxf * sf + fyf * cf) - b * fyr - lf * (dfxf * cf - dfyf * sf) - lr * dfxr
              + p[P.AXY] * vth * vph + p[P.CP_X] * f_ay - partner * p[P.AC] * vps * vx)
    return f_ax, f_ay


@njit(**JIT)
def vehicle_rhs(x, p, opt, inp, wind, dx, sig, want_sig, work, mm, rhs):
    """State derivative ``dx`` (NX) of one vehicle; with ``want_sig`` the ISO output
    signals ``sig`` (N_SIG). ``wind``: crosswind m/s (ISO, + towards the left).
    ``work`` (N_WORK_ROWS, 4), ``mm`` (6, 6), ``rhs`` (6,) are scratch."""
    th, ph, ps = x[TH], x[PH], x[PS]
    vx, vy, vz, vth, vph, vps = x[VX], x[VY], x[VZ], x[VTH], x[VPH], x[VPS]
    zdot = vz - vx * ph + vy * th
    # normal loads need a_y: centripetal first, then one pass with the solved dV_y
    a_y = vps * vx
    for _ in range(2):
        _loads_and_forces(x, p, inp, a_y, zdot, work)
        f_ax, f_ay = assemble(x, p, opt, inp, wind, zdot, work, mm, rhs)
        solve_in_place(mm, rhs)
        a_y = rhs[1] + vps * vx
    for k in range(6):
        dx[k] = rhs[k]
    dx[TH] = vth + vps * ph                                           # (1)
    dx[PH] = vph - vps * th
    dx[PS] = vps + vph * th
    dx[Z] = zdot
    cps, sps = math.cos(ps), math.sin(ps)
    dx[XG] = vx * cps - vy * sps
    dx[YG] = vx * sps + vy * cps
    if want_sig:
        g = p[P.G]
        sig[0], sig[1], sig[2] = vx, -vy, -vz
        sig[3], sig[4], sig[5] = vth * DEG, -vph * DEG, -vps * DEG
        sig[6], sig[7], sig[8] = th * DEG, -(ph - p[P.PHI_ST]) * DEG, -ps * DEG
        sig[9], sig[10] = x[XG], -x[YG]
        sig[11] = math.hypot(vx, vy) * 3.6
        sig[12] = -math.atan2(vy, max(abs(vx), V_LOW_M_S)) * DEG
        sig[13] = (rhs[0] - vps * vy) / g
        sig[14] = -a_y / g
        sig[15] = -(rhs[2] - vx * vph) / g
        sig[16] = inp[dm.STEER_COL] * DEG
        sig[17] = inp[dm.STEER_COL] * DEG * p[P.STEER_RATIO]
        sig[18] = -(x[Z] - p[P.Z_ST]) * 1000.0
        sig[19] = wind
        sig[20] = -f_ay
        for i in range(4):
            values = (work[R_TRAVEL, i] * 1000.0, work[R_FZ, i], work[R_FX, i], -work[R_FY, i],
                      work[R_ALPHA, i] * DEG)
            for k in range(NC):
                sig[NB + 4 * k + i] = values[k]


def mass_matrix(p: np.ndarray, opt: np.ndarray, roll_rad: float = 0.0) -> np.ndarray:
    """The (6, 6) mass matrix of eqs (4a)-(4f) (constant unless ``coriolis_exact``, which
    adds -M_s h_p theta in (4a)); spec check C7: symmetric, positive definite."""
    x = static_state(p, 10.0)
    x[TH] = roll_rad
    inp = np.zeros(dm.N_INPUT)
    inp[dm.MU_COL:dm.MU_COL + 4] = 1.0
    mm = np.empty((6, 6))
    assemble(x, p, opt, inp, 0.0, 0.0, np.zeros((N_WORK_ROWS, 4)), mm, np.empty(6))
    return mm


def static_state(p: np.ndarray, speed_m_s: float, roll_rate_rad_s: float = 0.0) -> np.ndarray:
    """Straight running at ``speed_m_s`` in equilibrium (spec 3.3; at speed with the
    drag's nose-up moment at the center of pressure, so that a run does not start with a
    pitch transient): bounce and pitch trimmed, everything else zero; optionally a roll
    rate (ISO = SAE sign)."""
    x = np.zeros(NX)
    x[VX] = speed_m_s
    x[VTH] = roll_rate_rad_s
    x[Z], x[PH] = P.trim(p, p[P.CP_H] * p[P.KAX] * speed_m_s * abs(speed_m_s))
    return x
