"""The Ghike & Shim 14-DOF roll model (seed 000, eqs 1-35), one compiled function
for every variant the paper studies.

Transcription: ``shared/spec/ghike-shim-14dof.md`` (equation numbers below are
the paper's). Frames: body frame 1 at the sprung CG (x forward, y left, z up),
yawed road frame 2, cardan yaw-pitch-roll (ISO 8855). Corners in the order
fl, fr, rl, rr (left = +y). SI throughout.

State (NX = 35 per vehicle): u, v, w, wx, wy, wz (body), phi, theta, psi, X, Y;
then per corner: unsprung vertical velocity w_u (along body z), suspension travel
z = x_s - x_si (+ = bump, wheel towards the body), total tire compression x_t
(without the road), wheel spin rate omega, and the lagged slip ratio and slip
angle used when a relaxation length is set.

Choices for the paper's gaps (docs/dynamics.md has the reasons):
wheel spin ``Jw domega = T - r Fx``; slip denominators held at ``V_LOW_M_S`` below
1 m/s; anti-roll bars as a force couple ``K_arb / c^2 (z_i - z_mate)``; the
``-y dwz`` term of d(u_u)/dt that the printed (34) lacks is an option
(``opt[UNSPRUNG_YAW_ACCEL]``); gyroscopic terms are an option; with the
unsprung inertia on, (17)-(18) and (25)-(30) are solved together as one linear
system (the paper's "extra off-diagonal terms").
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np
from numba import njit

from suspkit.dynamics import params as P
from suspkit.dynamics.rigid_body import (
    ANGLES_EXACT,
    ANGLES_PLAIN,
    ANGLES_SMALL,
    attitude,
    cardan_rates,
    inertial_terms,
    solve_in_place,
)
from suspkit.dynamics.tire import JIT, tire_forces
from suspkit.errors import SuspkitInputError
from suspkit.struts.network import wheel_force

# ---- state layout ----------------------------------------------------------------------
U, V, W, WX, WY, WZ, PHI, THETA, PSI, XPOS, YPOS = range(11)
WU, ZS, XT, OMEGA, KAPPA, ALPHA = 11, 15, 19, 23, 27, 31
NX = 35
CORNERS = ("fl", "fr", "rl", "rr")
V_LOW_M_S = 1.0            # m/s, low-speed floor of the slip denominators
OMEGA_BRAKE_RAD_S = 1.0    # rad/s, brake torque fades in below this wheel speed (tanh)
COMPLIANCE_MAX_ITER = 50   # fixed-point passes of the compliance steer with the tire force
COMPLIANCE_TOL_N = 1e-6    # N, change of Fy between passes that ends them

# ---- options ----------------------------------------------------------------------------
(SMALL_ANGLE, UNSPRUNG_INERTIA, DIRECT_CONTACT_FORCE, UNSPRUNG_NO_ANGLES, PLAIN_TIRE_DEFLECTION,
 CONTACT_AT_CORNER, GYRO, UNSPRUNG_YAW_ACCEL, RELAXATION, KIN_TABLE, TIRE_CAMBER) = range(11)
N_OPT = 11

VARIANTS = {
    "1": {},
    "1a": {"small_angle": True},
    "1b": {"small_angle": True, "unsprung_inertia": False},
    "1c-i": {"small_angle": True, "unsprung_inertia": False, "direct_contact_force": True},
    "1c-ii": {"small_angle": True, "unsprung_inertia": False, "unsprung_no_angles": True},
    "1c-iii": {"small_angle": True, "unsprung_inertia": False, "plain_tire_deflection": True},
    "1c-iv": {"small_angle": True, "unsprung_inertia": False, "contact_at_corner": True},
}


@dataclass(frozen=True)
class ModelOptions:
    """Switches of the one model. ``variant`` names the paper's model (1, 1a, 1b,
    1c-i .. 1c-iv); the switches it implies override the fields given here."""

    variant: str = "1"
    small_angle: bool = False            # 1a: eqs (2a), (7a)-(35a)
    unsprung_inertia: bool = True        # 1b drops it: (17b), (18b), (11b)
    direct_contact_force: bool = False   # 1c-i
    unsprung_no_angles: bool = False     # 1c-ii: (11c-ii)
    plain_tire_deflection: bool = False  # 1c-iii: (14c-iii) and plain angle rates
    contact_at_corner: bool = False      # 1c-iv: (7c-iv), (8c-iv)
    gyroscopic: bool = False             # not in the paper's (28)-(30)
    unsprung_yaw_accel: bool = True      # the -y dwz term of d(u_u)/dt missing from (34)
    relaxation: bool = False             # first-order tire lag, per-axle relaxation length
    kinematics_table: bool = False       # camber / toe / RC height from the bump sweep
    tire_camber: bool = False            # inclination to the road enters the MF (PDY3)

    def __post_init__(self):
        if self.variant not in VARIANTS:
            raise SuspkitInputError(f"unknown model variant {self.variant!r} "
                                    f"(known: {', '.join(VARIANTS)})", key="variant")

    def vector(self) -> np.ndarray:
        """The switches as the compiled model's option vector (N_OPT,) of 0/1, indexed by
        SMALL_ANGLE .. TIRE_CAMBER; the variant's switches override the fields."""
        values = {**self.__dict__, **VARIANTS[self.variant]}
        return np.array([int(bool(values[n])) for n in _SWITCHES], dtype=np.int64)


# the switches in the order of the option constants (SMALL_ANGLE .. TYRE_CAMBER)
_SWITCHES = tuple(f.name for f in fields(ModelOptions) if f.name != "variant")


# ---- output signals ---------------------------------------------------------------------
BODY_SIGNALS = (
    "u_m_s", "v_m_s", "w_m_s", "roll_rate_deg_s", "pitch_rate_deg_s", "yaw_rate_deg_s",
    "roll_deg", "pitch_deg", "yaw_deg", "x_m", "y_m", "speed_kmh", "sideslip_deg",
    "ax_g", "ay_g", "az_g", "steer_deg", "hand_wheel_deg",
)
CORNER_SIGNALS = (("travel", "_mm"), ("fz", "_N"), ("fx", "_N"), ("fy", "_N"),
                  ("slip_angle", "_deg"), ("slip_ratio", ""), ("wheel_speed", "_rad_s"),
                  ("torque", "_Nm"), ("tire_deflection", "_mm"), ("jacking", "_N"),
                  ("camber", "_deg"))
SIGNAL_NAMES = BODY_SIGNALS + tuple(f"{stem}_{c}{unit}" for stem, unit in CORNER_SIGNALS
                                    for c in CORNERS)
NB = len(BODY_SIGNALS)
NC = len(CORNER_SIGNALS)
N_SIG = len(SIGNAL_NAMES)
DEG = 180.0 / math.pi
# rows of the per-corner scratch matrix ``work`` (N_WORK_ROWS, 4) of vehicle_rhs, indexed
# in place (a row view would cost an atomic reference count on every evaluation)
(R_XS, R_YS, R_LS, R_RR, R_DRC, R_UU, R_VU, R_ZDOT, R_FZS, R_FXG, R_FYG, R_FZG, R_FXGS, R_FYGS,
 R_FZGS, R_AX, R_BY, R_FXT, R_FYT, R_KAP, R_ALP, R_GAM, R_XTE, R_FXS, R_FYS, R_FDZ, R_RC,
 SPIN_JAC_ROW) = range(28)
N_WORK_ROWS = 28                 # SPIN_JAC_ROW: d(domega_i/dt)/domega_i (1/s), want_spin_jac
KAPPA_FD = 1e-6                 # slip-ratio step of that forward difference

# ---- inputs at one instant ---------------------------------------------------------------
# schedule columns: road-wheel steer (rad), drive torque x4, brake torque x4, mu scale x4,
# target speed (m/s, NaN = speed free)
STEER_COL, DRIVE_COL, BRAKE_COL, MU_COL, SPEED_COL = 0, 1, 5, 9, 13
N_INPUT = 14
# controller vector; DRIVER_ON: 0 off, 1 pure pursuit on the path y(X), 2 on a circle
SPEED_TAU, DRIVER_ON, PREVIEW_S, LOOKAHEAD_MIN, STEER_MAX, STOP_SPEED, ROLL_LIMIT, RADIUS = \
    range(8)
N_CTRL = 8
DRIVER_PATH, DRIVER_CIRCLE = 1, 2
TIP_UP_LIFT_M = 0.0508   # m: NHTSA's two-inch wheel lift, both wheels of one side


@njit(**JIT)
def _interp_row(t, grid, table, out):
    """Linear interpolation of every column of ``table`` at ``t`` (held at the ends)."""
    n = grid.shape[0]
    if t <= grid[0] or t >= grid[n - 1]:
        end = 0 if t <= grid[0] else n - 1
        for j in range(out.shape[0]):            # element-wise: a row view costs a refcount
            out[j] = table[end, j]
        return
    k, hi = 0, n - 1            # k: the last row with grid[k] < t (np.searchsorted's
    while hi - k > 1:           # left side less one, without compiling its generic code)
        mid = (k + hi) // 2
        if grid[mid] < t:
            k = mid
        else:
            hi = mid
    f = (t - grid[k]) / (grid[k + 1] - grid[k])
    for j in range(out.shape[0]):
        out[j] = table[k, j] + f * (table[k + 1, j] - table[k, j])


@njit(**JIT)
def bracket(table, s):
    """The row ``lo`` with ``table[lo, 0] <= s < table[lo + 1, 0]`` (binary search on
    the ascending first column; ``s`` strictly inside it): the one table search of the
    models' tabulated inputs (kinematics tables, road profiles)."""
    lo, hi = 0, table.shape[0] - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if table[mid, 0] <= s:
            lo = mid
        else:
            hi = mid
    return lo


@njit(**JIT)
def _interp_table(s, table, col):
    """``np.interp(s, table[:, 0], table[:, col])`` (held at the ends) without the
    column views (each an atomic reference count in the hot loop)."""
    n = table.shape[0]
    if s <= table[0, 0]:
        return table[0, col]
    if s >= table[n - 1, 0]:
        return table[n - 1, col]
    lo = bracket(table, s)
    hi = lo + 1
    f = (s - table[lo, 0]) / (table[hi, 0] - table[lo, 0])
    return table[lo, col] + f * (table[hi, col] - table[lo, col])


@njit(**JIT)
def total_mass_kg(p):
    """Sprung plus the four unsprung masses (kg) of a packed parameter row."""
    return p[P.M] + 2.0 * (p[P.FRONT + P.MU] + p[P.REAR + P.MU])


@njit(**JIT)
def evaluate_inputs(t, x, p, sched_t, sched, ctrl, path, road, inp, zroad):
    """Fill ``inp`` (N_INPUT) at time ``t``: the schedule plus the closed loops (a
    pure-pursuit driver on ``path`` (K, 2) [X, Y] m or on a circle, and a
    proportional speed hold on the wheel torques, split by the axles' drive shares),
    and ``zroad`` (4) the road height under each wheel from
    ``road`` (K, 3) [distance, z_left, z_right] m (empty: flat)."""
    _interp_row(t, sched_t, sched, inp)
    if ctrl[DRIVER_ON] > 0.0:
        lookahead = max(ctrl[PREVIEW_S] * x[U], ctrl[LOOKAHEAD_MIN])
        if ctrl[DRIVER_ON] == DRIVER_CIRCLE:      # circle through the origin, center (0, R)
            radius = ctrl[RADIUS]
            angle = math.atan2(x[XPOS], radius - x[YPOS]) + lookahead / radius
            target_x = radius * math.sin(angle)
            target_y = radius * (1.0 - math.cos(angle))
        else:
            target_x = x[XPOS] + lookahead * math.cos(x[PSI])
            # the column as a run-time int64, as road_under_wheels passes it: a literal 1
            # would compile a second copy of _interp_table
            target_y = _interp_table(target_x, path, np.int64(1))
        heading_error = math.atan2(target_y - x[YPOS], target_x - x[XPOS]) - x[PSI]
        dist = math.hypot(target_x - x[XPOS], target_y - x[YPOS])
        wheelbase = p[P.A] + p[P.B]
        steer = math.atan(2.0 * wheelbase * math.sin(heading_error) / dist)
        inp[STEER_COL] += min(max(steer, -ctrl[STEER_MAX]), ctrl[STEER_MAX])
    if not math.isnan(inp[SPEED_COL]):
        force = total_mass_kg(p) * (inp[SPEED_COL] - x[U]) / ctrl[SPEED_TAU]
        for i in range(4):
            base = P.FRONT if i < 2 else P.REAR
            inp[DRIVE_COL + i] += 0.5 * force * p[base + P.DRIVE] * p[base + P.R0]
    road_under_wheels(x, p, road, zroad)


@njit(**JIT)
def road_under_wheels(x, p, road, zroad):
    """``zroad`` (4): the road height (m, + = up) under each wheel at the state's
    position from ``road`` (K, 3) [distance, z_left, z_right] m (empty: flat)."""
    for i in range(4):
        zroad[i] = 0.0
    if road.shape[0] > 1:
        for i in range(4):
            base_x = p[P.A] if i < 2 else -p[P.B]
            s = x[XPOS] + base_x * math.cos(x[PSI])
            zroad[i] = _interp_table(s, road, 1 + (i % 2))


@njit(**JIT)
def _kin_lookup(kin, axle, z):
    """(camber change rad, toe change rad, RC height above ground m) at travel ``z``
    (m) from the axle's bump table ``kin[axle]`` = (travel, camber, toe, rc height) x K,
    camber and toe of the left wheel relative to design (interface.md signs)."""
    n = kin.shape[2]
    if z <= kin[axle, 0, 0] or z >= kin[axle, 0, n - 1]:       # held at the ends
        end = 0 if z <= kin[axle, 0, 0] else n - 1
        return kin[axle, 1, end], kin[axle, 2, end], kin[axle, 3, end]
    lo, hi = 0, n - 1                       # one bisection for the three columns, in place:
    while hi - lo > 1:                      # np.interp on row views cost a refcount each
        mid = (lo + hi) // 2
        if kin[axle, 0, mid] <= z:
            lo = mid
        else:
            hi = mid
    f = (z - kin[axle, 0, lo]) / (kin[axle, 0, hi] - kin[axle, 0, lo])
    return (kin[axle, 1, lo] + f * (kin[axle, 1, hi] - kin[axle, 1, lo]),
            kin[axle, 2, lo] + f * (kin[axle, 2, hi] - kin[axle, 2, lo]),
            kin[axle, 3, lo] + f * (kin[axle, 3, hi] - kin[axle, 3, lo]))


@njit(inline="always", **JIT)
def _wheel_torque(inp, x, i):
    """Drive minus brake torque (N m, + = driving) on wheel ``i``: the brake acts against
    the spin through tanh(omega / OMEGA_BRAKE_RAD_S), a smooth sign of the wheel speed."""
    return inp[DRIVE_COL + i] - inp[BRAKE_COL + i] * math.tanh(x[OMEGA + i] / OMEGA_BRAKE_RAD_S)


@njit(**JIT)
def stop_force(z, bump_m, droop_m, bump_rate, droop_rate):
    """Travel-stop force (N, + = pushing the body up and the wheel down, as the
    spring's) at suspension travel ``z`` (m, + = bump): zero for -droop_m <= z <= bump_m,
    beyond a stop ``k e (1 + (e / STOP_CUBIC_TRAVEL_M)^2)`` with e the signed penetration
    and k that stop's rate; its potential energy is
    ``k (e^2 / 2 + e^4 / (4 STOP_CUBIC_TRAVEL_M^2))``. Rates of 0: no stops."""
    if z > bump_m:
        e, rate = z - bump_m, bump_rate
    elif z < -droop_m:
        e, rate = z + droop_m, droop_rate
    else:
        return 0.0
    return rate * e * (1.0 + (e / P.STOP_CUBIC_TRAVEL_M) ** 2)


@njit(**JIT)
def vehicle_rhs(x, p, opt, inp, zroad, kin, dx, sig, want_sig, want_spin_jac, work, mass6,
                rhs6):
    """State derivative ``dx`` (NX) of one vehicle; with ``want_sig`` also the
    output signals ``sig`` (N_SIG); with ``want_spin_jac`` also the wheel spins' diagonal
    Jacobian d(domega_i/dt)/domega_i (1/s) in ``work[SPIN_JAC_ROW]``, the brake's tanh and,
    without relaxation, the slip ratio's pull on the tire's Fx (a forward difference of
    the Magic Formula in kappa); the fixed-step integrator's stiff part.
    ``work`` (N_WORK_ROWS, 4), ``mass6`` (6, 6) and ``rhs6`` (6,) are
    scratch space (no allocation in the hot loop). Equation numbers are the paper's."""
    g, m, a, b, h = p[P.G], p[P.M], p[P.A], p[P.B], p[P.H]
    jx, jy, jz = p[P.JX], p[P.JY], p[P.JZ]
    small = opt[SMALL_ANGLE] == 1
    inertia_on = opt[UNSPRUNG_INERTIA] == 1
    phi, theta = x[PHI], x[THETA]
    c00, c02, c10, c11, c12, c20, c21, c22 = attitude(phi, theta, small)
    u, v, w, wx, wy, wz = x[U], x[V], x[W], x[WX], x[WY], x[WZ]

    for axle in range(2):
        base = P.FRONT if axle == 0 else P.REAR
        if opt[KIN_TABLE] == 1:
            # RC height above ground at the axle's mean travel, the body lowered by it
            z_mean = 0.5 * (x[ZS + 2 * axle] + x[ZS + 2 * axle + 1])
            work[R_RC, axle] = _kin_lookup(kin, axle, z_mean)[2] + z_mean
        else:
            work[R_RC, axle] = p[base + P.HRC]

    for i in range(4):
        axle = 0 if i < 2 else 1
        base = P.FRONT if axle == 0 else P.REAR
        side = 1.0 if i % 2 == 0 else -1.0
        track = p[base + P.TRACK]
        work[R_XS, i] = a if axle == 0 else -b
        work[R_YS, i] = side * 0.5 * track
        z = x[ZS + i]
        work[R_LS, i] = p[base + P.LSI] - z
        work[R_DRC, i] = h - work[R_RC, axle]
        # (1) strut-top velocity, (9)-(10) wheel-center velocity
        us = u - work[R_YS, i] * wz
        vs = v + work[R_XS, i] * wz
        ws = w + work[R_YS, i] * wx - work[R_XS, i] * wy
        work[R_UU, i] = us - work[R_LS, i] * wy
        work[R_VU, i] = vs + work[R_LS, i] * wx
        wu = x[WU + i]
        work[R_ZDOT, i] = -ws + wu                                     # (12)
        # (13), (15), (16): tire load, radius, lift-off
        work[R_XTE, i] = x[XT + i] + zroad[i]
        if work[R_XTE, i] > 0.0:
            work[R_FZG, i] = p[base + P.KT] * work[R_XTE, i]
            work[R_RR, i] = p[base + P.R0] - work[R_XTE, i] / (c00 * c11)
        else:
            work[R_FZG, i] = 0.0
            work[R_RR, i] = p[base + P.R0]
        # (7)-(8) contact-patch velocity, frame 2
        if opt[CONTACT_AT_CORNER] == 1:
            ug, vg = us, vs
        elif small:
            ug = work[R_UU, i] - wy * work[R_RR, i]
            vg = work[R_VU, i] + wx * work[R_RR, i]
        else:
            ug = (c00 * (work[R_UU, i] - wy * work[R_RR, i])
                  + c10 * (work[R_VU, i] + wx * work[R_RR, i]) + c20 * wu)
            vg = c11 * (work[R_VU, i] + wx * work[R_RR, i]) + c21 * wu
        # steer: road-wheel angle, plus toe change from the kinematics table
        delta = inp[STEER_COL] if axle == 0 else 0.0
        work[R_GAM, i] = phi
        if opt[KIN_TABLE] == 1:
            camber, toe, _ = _kin_lookup(kin, axle, z)
            delta -= side * toe
            work[R_GAM, i] = phi - side * camber
        if opt[TIRE_CAMBER] == 0:
            work[R_GAM, i] = 0.0
        relax = p[base + P.RELAX]
        relaxed = opt[RELAXATION] == 1 and relax > 0.0
        gamma, fz = work[R_GAM, i], work[R_FZG, i]
        # lateral-force compliance steer delta_c = c Fy, solved with the tire force by
        # fixed-point iteration (c 0: one pass, the model without it)
        compliance = p[base + P.CSTEER]
        delta_kin = delta
        fy = 0.0
        for _ in range(1 if compliance == 0.0 else COMPLIANCE_MAX_ITER):
            fy_before = fy
            delta = delta_kin + compliance * fy
            cd, sd = math.cos(delta), math.sin(delta)
            vxw = ug * cd + vg * sd
            vyw = -ug * sd + vg * cd
            denom = max(abs(vxw), V_LOW_M_S)
            kappa_now = (work[R_RR, i] * x[OMEGA + i] - vxw) / denom       # (5)
            alpha_now = math.atan(vyw / denom)                     # (6)
            if relaxed:
                kappa, alpha = x[KAPPA + i], x[ALPHA + i]
            else:
                kappa, alpha = kappa_now, alpha_now
            fx, fy = tire_forces(kappa, alpha, gamma, fz, inp[MU_COL + i], p, base + P.MF)
            if abs(fy - fy_before) <= COMPLIANCE_TOL_N:
                break
        work[R_KAP, i], work[R_ALP, i] = kappa, alpha
        if relaxed:
            dx[KAPPA + i] = denom / relax * (kappa_now - kappa)
            dx[ALPHA + i] = denom / relax * (alpha_now - alpha)
        else:
            dx[KAPPA + i] = 0.0
            dx[ALPHA + i] = 0.0
        work[R_FXT, i], work[R_FYT, i] = fx, fy
        if want_spin_jac:
            brake = inp[BRAKE_COL + i] * (1.0 - math.tanh(x[OMEGA + i] / OMEGA_BRAKE_RAD_S) ** 2)
            work[SPIN_JAC_ROW, i] = -brake / OMEGA_BRAKE_RAD_S
            if not relaxed:
                fx_step = tire_forces(kappa + KAPPA_FD, alpha, gamma, fz, inp[MU_COL + i], p,
                                      base + P.MF)[0]
                work[SPIN_JAC_ROW, i] -= work[R_RR, i] ** 2 * (fx_step - fx) / KAPPA_FD / denom
            work[SPIN_JAC_ROW, i] /= p[base + P.JW]
        # (3)-(4) into frame 2, (2) into frame 1
        work[R_FXG, i] = work[R_FXT, i] * cd - work[R_FYT, i] * sd
        work[R_FYG, i] = work[R_FYT, i] * cd + work[R_FXT, i] * sd
        work[R_FXGS, i] = c00 * work[R_FXG, i] + c02 * work[R_FZG, i]
        work[R_FYGS, i] = c10 * work[R_FXG, i] + c11 * work[R_FYG, i] + c12 * work[R_FZG, i]
        work[R_FZGS, i] = c20 * work[R_FXG, i] + c21 * work[R_FYG, i] + c22 * work[R_FZG, i]
        mu = p[base + P.MU]
        if opt[DIRECT_CONTACT_FORCE] == 1:                   # (2c-i)
            work[R_FXGS, i], work[R_FYGS, i] = work[R_FXG, i], work[R_FYG, i]
            work[R_AX, i], work[R_BY, i] = work[R_FXG, i], work[R_FYG, i]
        else:                                                 # (17)-(18) without the inertia
            work[R_AX, i] = work[R_FXGS, i] - mu * g * c02
            work[R_BY, i] = work[R_FYGS, i] - mu * g * c12
            if inertia_on:
                ldot = -work[R_ZDOT, i]
                work[R_AX, i] += mu * (ldot * wy + wz * work[R_VU, i] - wy * wu)
                work[R_BY, i] += mu * (-ldot * wx + wx * wu - wz * work[R_UU, i])
        # (19) strut force on the body, with the anti-roll bar couple
        mate = i + 1 if i % 2 == 0 else i - 1
        work[R_FZS, i] = (p[base + P.FPRE] + p[base + P.KS] * z + p[base + P.BS] * work[R_ZDOT, i]
                  + p[base + P.KARB] / (track * track) * (z - x[ZS + mate]))
    if p[P.STRUTS] > 0.0:        # hydro-pneumatic struts replace the springs and dampers
        for i in range(4):
            base = P.FRONT if i < 2 else P.REAR
            track = p[base + P.TRACK]
            mate = i + 1 if i % 2 == 0 else i - 1
            work[R_FZS, i] = (wheel_force(p, P.STRUTS, x[ZS:ZS + 4], work[R_ZDOT], i)
                              + p[base + P.KARB] / (track * track) * (x[ZS + i] - x[ZS + mate]))
    for i in range(4):           # bump and droop stops, between body corner and wheel
        base = P.FRONT if i < 2 else P.REAR
        work[R_FZS, i] += stop_force(x[ZS + i], p[base + P.ZBUMP], p[base + P.ZDROOP],
                                     p[base + P.KBUMP], p[base + P.KDROOP])

    # (25)-(30): body Newton-Euler, solved with the unsprung coupling of (34)-(35)
    rhs = rhs6
    inertial_terms(m, jx, jy, jz, g, x, c02, c12, c22, opt[GYRO], rhs)
    mm = mass6
    mm[:, :] = 0.0
    mm[0, 0] = m
    mm[1, 1] = m
    mm[2, 2] = m
    mm[3, 3] = jx
    mm[4, 4] = jy
    mm[5, 5] = jz
    yaw_term = 1.0 if opt[UNSPRUNG_YAW_ACCEL] == 1 else 0.0
    for i in range(4):
        rhs[0] += work[R_AX, i]
        rhs[1] += work[R_BY, i]
        rhs[2] += work[R_FZS, i]
        rhs[3] += work[R_BY, i] * work[R_DRC, i] + work[R_YS, i] * work[R_FZS, i]  # (21), (28)
        rhs[4] += (-(work[R_FXGS, i] * work[R_RR, i] + work[R_AX, i] * work[R_LS, i])
                   - work[R_XS, i] * work[R_FZS, i])                               # (23), (29)
        rhs[5] += work[R_XS, i] * work[R_BY, i] - work[R_YS, i] * work[R_AX, i]   # (30)
        if inertia_on:
            mu = p[(P.FRONT if i < 2 else P.REAR) + P.MU]
            # F_xs = A - mu (du - l dwy - y dwz), F_ys = B - mu (dv + x dwz + l dwx)
            gx = (1.0, 0.0, 0.0, 0.0, -work[R_LS, i], -work[R_YS, i])
            jxv = (1.0, 0.0, 0.0, 0.0, -work[R_LS, i], -work[R_YS, i] * yaw_term)
            gy = (0.0, 1.0, 0.0, work[R_DRC, i], 0.0, work[R_XS, i])
            jyv = (0.0, 1.0, 0.0, work[R_LS, i], 0.0, work[R_XS, i])
            for r in range(6):
                for c in range(6):
                    mm[r, c] += mu * (gx[r] * jxv[c] + gy[r] * jyv[c])
    solve_in_place(mm, rhs)
    du, dv, dw, dwx, dwy, dwz = rhs[0], rhs[1], rhs[2], rhs[3], rhs[4], rhs[5]
    dx[U], dx[V], dx[W], dx[WX], dx[WY], dx[WZ] = du, dv, dw, dwx, dwy, dwz
    angle_mode = ANGLES_SMALL if small else ANGLES_EXACT
    if opt[PLAIN_TIRE_DEFLECTION] == 1:
        angle_mode = ANGLES_PLAIN
    dx[PHI], dx[THETA], dx[PSI] = cardan_rates(phi, theta, wx, wy, wz, angle_mode)
    # position: frame 1 -> frame 2 -> inertial
    v2x = c00 * u + c10 * v + c20 * w
    v2y = c11 * v + c21 * w
    cpsi, spsi = math.cos(x[PSI]), math.sin(x[PSI])
    dx[XPOS] = cpsi * v2x - spsi * v2y
    dx[YPOS] = spsi * v2x + cpsi * v2y

    # corner forces passed to the body, (22) jacking couple, (11) unsprung, (14), spin
    for i in range(4):
        mu = p[(P.FRONT if i < 2 else P.REAR) + P.MU]
        work[R_FXS, i] = work[R_AX, i]
        work[R_FYS, i] = work[R_BY, i]
        if inertia_on:
            work[R_FXS, i] -= mu * (du - work[R_LS, i] * dwy - work[R_YS, i] * yaw_term * dwz)
            work[R_FYS, i] -= mu * (dv + work[R_XS, i] * dwz + work[R_LS, i] * dwx)
    for axle in range(2):
        l, r = 2 * axle, 2 * axle + 1
        track = p[(P.FRONT if axle == 0 else P.REAR) + P.TRACK]
        num = (work[R_FYGS, l] * work[R_RR, l] + work[R_FYS, l] * work[R_LS, l]
               + work[R_FYGS, r] * work[R_RR, r] + work[R_FYS, r] * work[R_LS, r]
               - (work[R_FYS, l] + work[R_FYS, r]) * work[R_DRC, l])
        work[R_FDZ, r] = num / track
        work[R_FDZ, l] = -num / track
    for i in range(4):
        base = P.FRONT if i < 2 else P.REAR
        mu = p[base + P.MU]
        if opt[UNSPRUNG_NO_ANGLES] == 1:
            f_up = work[R_FZG, i] - mu * g                                   # (11c-ii)
        else:
            f_up = work[R_FZGS, i] - mu * g * c22                            # (11), (11a)
        f_up -= work[R_FDZ, i] + work[R_FZS, i]
        if inertia_on:
            f_up -= mu * (work[R_VU, i] * wx - work[R_UU, i] * wy)
        dx[WU + i] = f_up / mu
        dx[ZS + i] = work[R_ZDOT, i]
        wu = x[WU + i]
        if opt[PLAIN_TIRE_DEFLECTION] == 1:
            dx[XT + i] = -wu                                         # (14c-iii)
        else:
            dx[XT + i] = -(c02 * work[R_UU, i] + c12 * work[R_VU, i] + c22 * wu)     # (14), (14a)
        torque = _wheel_torque(inp, x, i)
        dx[OMEGA + i] = (torque - work[R_RR, i] * work[R_FXT, i]) / p[base + P.JW]

    if want_sig:
        sig[0], sig[1], sig[2] = u, v, w
        sig[3], sig[4], sig[5] = wx * DEG, wy * DEG, wz * DEG
        sig[6], sig[7], sig[8] = phi * DEG, theta * DEG, x[PSI] * DEG
        sig[9], sig[10] = x[XPOS], x[YPOS]
        sig[11] = math.hypot(v2x, v2y) * 3.6
        sig[12] = math.atan2(v, max(abs(u), V_LOW_M_S)) * DEG
        a1x = du + wy * w - wz * v
        a1y = dv + wz * u - wx * w
        a1z = dw + wx * v - wy * u
        sig[13] = (c00 * a1x + c10 * a1y + c20 * a1z) / g
        sig[14] = (c11 * a1y + c21 * a1z) / g
        sig[15] = (c02 * a1x + c12 * a1y + c22 * a1z) / g
        sig[16] = inp[STEER_COL] * DEG
        sig[17] = inp[STEER_COL] * DEG * p[P.STEER_RATIO]
        for i in range(4):
            values = (x[ZS + i] * 1000.0, work[R_FZG, i], work[R_FXT, i], work[R_FYT, i],
                      work[R_ALP, i] * DEG, work[R_KAP, i], x[OMEGA + i], _wheel_torque(inp, x, i),
                      work[R_XTE, i] * 1000.0, work[R_FDZ, i], work[R_GAM, i] * DEG)
            for k in range(NC):
                sig[NB + 4 * k + i] = values[k]


def static_state(params_row: np.ndarray, speed_m_s: float, roll_rate_rad_s: float = 0.0,
                 road: np.ndarray | None = None) -> np.ndarray:
    """The equilibrium state of one packed vehicle in straight running at
    ``speed_m_s`` (seed spec 7.1) on the road under it at the start: springs and
    tires at their static compressions, the total tire compression x_t less the
    road height under each wheel (``road`` (K, 3) as :func:`evaluate_inputs`
    reads it; None: flat), so every wheel carries its static load at t = 0;
    wheels rolling at u / r; optionally a roll rate."""
    x = np.zeros(NX)
    x[U] = speed_m_s
    x[WX] = roll_rate_rad_s
    zroad = np.zeros(4)
    if road is not None:
        road_under_wheels(x, params_row, np.ascontiguousarray(road, dtype=float), zroad)
    for i in range(4):
        base = P.FRONT if i < 2 else P.REAR
        xti = params_row[base + P.XTI]
        x[XT + i] = xti - zroad[i]
        x[OMEGA + i] = speed_m_s / (params_row[base + P.R0] - xti)
    return x
