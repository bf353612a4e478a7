"""Steady-state rollover thresholds (seed 002 section 4.1-4.2, NHTSA metrics).

SI: lengths m, weight N, stiffness N/m and N m/rad; thresholds in g of
lateral acceleration at which the inside wheels lift. ``cg_height_m`` h is
above the ground, ``roll_arm_m`` H is the CG above the roll axis, ``track_m``
the (mean) track.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

from suspkit.design.rates import check_positive
from suspkit.errors import SuspkitInputError
from suspkit.jet import Jet, implicit_root, value_of


def static_stability_factor(track_m: float, cg_height_m: float) -> float:
    """SSF = t / 2h (seed 002 eq 4.5): the rigid vehicle's threshold, in g."""
    check_positive(track_m=track_m, cg_height_m=cg_height_m)
    return track_m / (2.0 * cg_height_m)


def banked_rigid_threshold_g(track_m: float, cg_height_m: float, bank_deg: float) -> float:
    """Rigid vehicle on a road banked by alpha (small angle, eq 4.3): t/2h + alpha,
    ``bank_deg`` + = the road's outside edge up (the bank helps)."""
    return static_stability_factor(track_m, cg_height_m) + math.radians(bank_deg)


def tilt_table_angle_deg(rollover_ratio: float) -> float:
    """Table tilt at which a vehicle of a given tilt-table ratio tips (eq 4.6):
    atan(ratio)."""
    check_positive(rollover_ratio=rollover_ratio)
    if isinstance(rollover_ratio, Jet):
        return np.degrees(np.arctan(rollover_ratio))
    return math.degrees(math.atan(rollover_ratio))


def tilt_table_ratio(track_m: float, cg_height_m: float, roll_arm_m: float, weight_N: float,
                     roll_stiffness_Nm_per_rad: float, side_tire_rate_N_per_m: float) -> float:
    """TTR = tan(alpha) at lift-off on a tilt table (eq 4.6), with the tire and
    suspension compliance of eq 4.18: the table's normal load is only
    W cos(alpha), so tan(alpha) = SSF - compliance(W cos(alpha)); solved for
    alpha. Equals the SSF for a rigid vehicle. (The side-pull ratio, pulled at
    CG height on a level table, is :func:`suspended_threshold_g` itself.)"""

    args = (track_m, cg_height_m, roll_arm_m, weight_N, roll_stiffness_Nm_per_rad,
            side_tire_rate_N_per_m)
    plain = tuple(float(value_of(a)) for a in args)
    upper = np.arctan(static_stability_factor(track_m, cg_height_m))
    if _tilt_excess(1e-9, *plain) >= 0.0:
        raise SuspkitInputError("the vehicle tips over on a level table: the CG is too high "
                                "for the track", key="cg_height_m")
    alpha = brentq(_tilt_excess, 1e-9, float(value_of(upper)), args=plain, xtol=1e-13)
    # numbers that are Jets (suspkit.jet): alpha's exact derivative
    alpha = implicit_root(_tilt_excess, alpha, *args)
    return np.tan(alpha) if isinstance(alpha, Jet) else math.tan(alpha)


def _tilt_excess(alpha, track_m, cg_height_m, roll_arm_m, weight_N, roll_stiffness_Nm_per_rad,
                 side_tire_rate_N_per_m):
    """tan(alpha) - the suspended threshold at the table's normal load W cos(alpha)."""
    return np.tan(alpha) - suspended_threshold_g(
        track_m, cg_height_m, roll_arm_m, weight_N * np.cos(alpha),
        roll_stiffness_Nm_per_rad, side_tire_rate_N_per_m)


def tire_compliance_g(weight_N: float, track_m: float, side_tire_rate_N_per_m: float) -> float:
    """Loss of threshold from tire deflection (eq 4.10): phi_1 = mg / (t K_t),
    with K_t the vertical rate of all the tires on one side (the outside ones
    take the whole weight at lift-off)."""
    check_positive(weight_N=weight_N, track_m=track_m,
                    side_tire_rate_N_per_m=side_tire_rate_N_per_m)
    return weight_N / (track_m * side_tire_rate_N_per_m)


def suspension_compliance_g(weight_N: float, track_m: float, cg_height_m: float,
                            roll_arm_m: float, roll_stiffness_Nm_per_rad: float) -> float:
    """Loss of threshold from body roll on the springs (eq 4.18, 2nd term):
    (t/2h) mgH^2 / (h K - mghH + mgH^2)."""
    check_positive(weight_N=weight_N, cg_height_m=cg_height_m,
                    roll_stiffness_Nm_per_rad=roll_stiffness_Nm_per_rad)
    minimum = minimum_roll_stiffness_Nm_per_rad(weight_N, roll_arm_m)
    if roll_stiffness_Nm_per_rad <= minimum:
        raise SuspkitInputError(
            f"roll stiffness {roll_stiffness_Nm_per_rad:.6g} Nm/rad is below the "
            f"{minimum:.6g} Nm/rad that holds the CG up (eq 4.16): the CG is too high for "
            "the springs", key="roll_stiffness_Nm_per_rad")
    h, arm = cg_height_m, roll_arm_m
    moment = weight_N * arm
    return (static_stability_factor(track_m, h) * moment * arm
            / (h * roll_stiffness_Nm_per_rad - h * moment + moment * arm))


def suspended_threshold_g(track_m: float, cg_height_m: float, roll_arm_m: float,
                          weight_N: float, roll_stiffness_Nm_per_rad: float,
                          side_tire_rate_N_per_m: float) -> float:
    """Rollover threshold of the suspended vehicle (eq 4.18): SSF minus the
    suspension and tire compliance terms. ``roll_stiffness_Nm_per_rad`` is the
    suspension's (springs and bars at the wheels, both axles, tires excluded)."""
    return (static_stability_factor(track_m, cg_height_m)
            - suspension_compliance_g(weight_N, track_m, cg_height_m, roll_arm_m,
                                      roll_stiffness_Nm_per_rad)
            - tire_compliance_g(weight_N, track_m, side_tire_rate_N_per_m))


def minimum_roll_stiffness_Nm_per_rad(weight_N: float, roll_arm_m: float) -> float:
    """Least suspension roll stiffness that holds the body up (eq 4.16):
    t^2 K_s / 2 >= mgH, i.e. K_phi >= mgH."""
    check_positive(weight_N=weight_N)
    return weight_N * max(roll_arm_m, 0.0)


def minimum_wheel_rate_N_per_m(weight_N: float, roll_arm_m: float, track_m: float) -> float:
    """Eq 4.16 as a per-wheel rate on one axle carrying the whole roll:
    K_s >= 2 mgH / t^2."""
    check_positive(track_m=track_m)
    return 2.0 * minimum_roll_stiffness_Nm_per_rad(weight_N, roll_arm_m) / track_m**2
