"""Anti-roll bars: the roll stiffness a bar must add, its twist rate from its
geometry, and back.

SI: lengths m, shear modulus Pa, twist rate N m/rad (torque per relative
twist of the bar's two ends), roll stiffness N m/rad at the wheels (body roll).
The bar's ``motion_ratio`` is the drop link's travel per wheel travel (seed
002's installation ratio I_B) and ``lever_arm_m`` the bar arm from the bar's
axis to the link. A roll phi moves the wheels +-t phi / 2, the link ends
+-MR t phi / 2 and twists the bar by MR t phi / L, so
K_roll = K_twist (MR t / L)^2 (seed 002 eq 4.45).
"""

from __future__ import annotations

import math

from scipy.optimize import brentq

from suspkit.design.rates import (
    axle_roll_stiffness_Nm_per_rad,
    check_positive,
    series_partner_rate,
)
from suspkit.errors import SuspkitInputError

STEEL_SHEAR_MODULUS_PA = 79.3e9


def tire_roll_stiffness_Nm_per_rad(tire_rate_N_per_m: float, track_m: float) -> float:
    """Roll stiffness of an axle's two tires (vertical rate per tire): k_t t^2 / 2,
    the springs' formula :func:`~suspkit.design.rates.axle_roll_stiffness_Nm_per_rad`."""
    check_positive(tire_rate_N_per_m=tire_rate_N_per_m, track_m=track_m)
    return axle_roll_stiffness_Nm_per_rad(tire_rate_N_per_m, track_m)


def required_arb_roll_stiffness_Nm_per_rad(target_axle_roll_stiffness_Nm_per_rad: float,
                                           spring_roll_stiffness_Nm_per_rad: float,
                                           tire_roll_stiffness_Nm_per_rad: float) -> float:
    """Roll stiffness the bar must add at the wheels so that springs + bar, in
    series with the tires, give the axle's target (seed 002 eq 4.41-4.42).

    Raises :class:`SuspkitInputError` when the tires alone are softer than the
    target, or when the springs alone already exceed it (the bar would have to
    be negative).
    """
    check_positive(spring_roll_stiffness_Nm_per_rad=spring_roll_stiffness_Nm_per_rad)
    try:
        suspension = series_partner_rate(target_axle_roll_stiffness_Nm_per_rad,
                                         tire_roll_stiffness_Nm_per_rad)
    except SuspkitInputError:
        raise SuspkitInputError(
            f"target roll stiffness {target_axle_roll_stiffness_Nm_per_rad:.6g} Nm/rad is "
            f"not below the tires' own {tire_roll_stiffness_Nm_per_rad:.6g} Nm/rad",
            key="roll_stiffness") from None
    bar = suspension - spring_roll_stiffness_Nm_per_rad
    if bar < 0.0:
        raise SuspkitInputError(
            f"the springs alone give {spring_roll_stiffness_Nm_per_rad:.6g} Nm/rad, more than "
            f"the {suspension:.6g} Nm/rad the target needs before the tires: soften the "
            "springs or raise the roll-stiffness target", key="roll_stiffness")
    return bar


def arb_roll_stiffness_Nm_per_rad(twist_rate_Nm_per_rad: float, motion_ratio: float,
                                  lever_arm_m: float, track_m: float) -> float:
    """Roll stiffness at the wheels of a bar of a given twist rate (eq 4.45)."""
    check_positive(motion_ratio=motion_ratio, lever_arm_m=lever_arm_m, track_m=track_m)
    if twist_rate_Nm_per_rad < 0.0:
        raise SuspkitInputError(f"must be >= 0, got {twist_rate_Nm_per_rad:g}",
                                key="twist_rate_Nm_per_rad")
    return twist_rate_Nm_per_rad * (motion_ratio * track_m / lever_arm_m) ** 2


def twist_rate_for_roll_stiffness_Nm_per_rad(roll_stiffness_Nm_per_rad: float,
                                             motion_ratio: float, lever_arm_m: float,
                                             track_m: float) -> float:
    """Twist rate a bar needs for a roll stiffness at the wheels (eq 4.45)."""
    check_positive(motion_ratio=motion_ratio, lever_arm_m=lever_arm_m, track_m=track_m)
    return roll_stiffness_Nm_per_rad * (lever_arm_m / (motion_ratio * track_m)) ** 2


def tube_polar_moment_m4(diameter_m: float, wall_m: float | None = None) -> float:
    """Polar second moment of area of a solid bar or a tube: pi (D^4 - d^4) / 32."""
    check_positive(diameter_m=diameter_m)
    inner = 0.0
    if wall_m is not None:
        check_positive(wall_m=wall_m)
        inner = diameter_m - 2.0 * wall_m
        if inner < 0.0:
            raise SuspkitInputError(f"wall {wall_m:g} m is more than half the diameter",
                                    key="wall_m")
    return math.pi * (diameter_m**4 - inner**4) / 32.0


def bar_twist_rate_Nm_per_rad(diameter_m: float, active_length_m: float,
                              shear_modulus_Pa: float = STEEL_SHEAR_MODULUS_PA,
                              wall_m: float | None = None) -> float:
    """Torsional rate G J / L of the bar's active (twisting) length; ``wall_m``
    None for a solid bar."""
    check_positive(active_length_m=active_length_m, shear_modulus_Pa=shear_modulus_Pa)
    return shear_modulus_Pa * tube_polar_moment_m4(diameter_m, wall_m) / active_length_m


def bar_diameter_for_twist_rate_m(twist_rate_Nm_per_rad: float, active_length_m: float,
                                  shear_modulus_Pa: float = STEEL_SHEAR_MODULUS_PA,
                                  wall_m: float | None = None) -> float:
    """Outside diameter giving a twist rate: closed form for a solid bar, a
    root find on D for a tube of fixed wall."""
    check_positive(twist_rate_Nm_per_rad=twist_rate_Nm_per_rad,
                    active_length_m=active_length_m, shear_modulus_Pa=shear_modulus_Pa)
    solid = (32.0 * twist_rate_Nm_per_rad * active_length_m
             / (math.pi * shear_modulus_Pa)) ** 0.25
    if wall_m is None:
        return solid

    def excess(diameter_m: float) -> float:
        wall = min(wall_m, diameter_m / 2.0)
        rate = bar_twist_rate_Nm_per_rad(diameter_m, active_length_m, shear_modulus_Pa, wall)
        return rate - twist_rate_Nm_per_rad

    # A tube of the solid bar's diameter is softer, so the root lies above it;
    # a wall of solid/2 or more is a solid bar there already.
    upper = 2.0 * solid
    while excess(upper) < 0.0:
        upper *= 2.0
    return brentq(excess, solid, upper, xtol=1e-12)
