"""Sizing: springs and anti-roll bars from ride and roll targets (seed 002
section 4.3, Milliken ch. 16).

The steps: the total roll stiffness a roll-gradient target needs, split by the
front share; each axle's ride rate (given, from a ride frequency, or from the
load change the outside wheel takes in a turn over the jounce travel allowed);
the wheel rate with the tire in series; the springs' roll stiffness; what the
bar must add (eq 4.41); the spring rate at the spring; the bar's twist rate
and diameter. A target that cannot be met raises
:class:`~suspkit.errors.SuspkitInputError` saying which and why.
SI throughout.
"""

from __future__ import annotations

from dataclasses import dataclass

from suspkit.design import arb, rates
from suspkit.design.rates import check_positive
from suspkit.errors import SuspkitInputError


@dataclass(frozen=True)
class AxleSizingInput:
    """What sizing needs to know of one axle (per wheel where it applies).
    ``motion_ratio``: the spring's, MR = -dL/ds per wheel-center travel;
    ``arb_motion_ratio``: the bar's drop-link travel per wheel travel (> 0).
    ``ride_rate_N_per_m`` or ``ride_frequency_hz`` is the axle's ride target;
    the bar fields may be None (no twist rate / diameter reported)."""

    track_m: float
    motion_ratio: float
    tire_rate_N_per_m: float
    sprung_corner_mass_kg: float
    ride_rate_N_per_m: float | None = None
    ride_frequency_hz: float | None = None
    arb_motion_ratio: float | None = None
    arb_lever_arm_m: float | None = None
    arb_active_length_m: float | None = None
    arb_shear_modulus_Pa: float = arb.STEEL_SHEAR_MODULUS_PA
    arb_wall_m: float | None = None


@dataclass(frozen=True)
class AxleSizing:
    """One axle's sized values (per wheel for rates, axle for roll stiffness)."""

    roll_stiffness_target_Nm_per_rad: float
    ride_rate_N_per_m: float
    ride_frequency_hz: float
    wheel_rate_N_per_m: float
    spring_rate_N_per_m: float
    roll_stiffness_springs_Nm_per_rad: float
    roll_stiffness_arb_Nm_per_rad: float
    arb_share: float
    arb_twist_rate_Nm_per_rad: float | None
    arb_diameter_m: float | None


def ride_rate_target_N_per_m(axle: AxleSizingInput, name: str) -> float:
    """The axle's ride rate: given, or m (2 pi f)^2 on its sprung corner mass."""
    if (axle.ride_rate_N_per_m is None) == (axle.ride_frequency_hz is None):
        raise SuspkitInputError("give one ride target: ride rate or ride frequency",
                                key=f"targets.ride_frequency_{name}_hz")
    if axle.ride_rate_N_per_m is not None:
        return axle.ride_rate_N_per_m
    return rates.rate_for_frequency_N_per_m(axle.ride_frequency_hz, axle.sprung_corner_mass_kg)


def size_axle(axle: AxleSizingInput, roll_stiffness_target_Nm_per_rad: float, name: str,
              max_arb_share: float = 0.5) -> AxleSizing:
    """Springs and bar for one axle's roll-stiffness target (tires included)."""
    ride = ride_rate_target_N_per_m(axle, name)
    if ride >= axle.tire_rate_N_per_m:
        raise SuspkitInputError(
            f"ride rate {ride:.6g} N/m is not below the tire's {axle.tire_rate_N_per_m:.6g} N/m",
            key=f"targets.ride_rate_{name}_N_per_m")
    wheel = rates.wheel_rate_for_ride_rate_N_per_m(ride, axle.tire_rate_N_per_m)
    springs = rates.axle_roll_stiffness_Nm_per_rad(wheel, axle.track_m)
    tires = arb.tire_roll_stiffness_Nm_per_rad(axle.tire_rate_N_per_m, axle.track_m)
    try:
        bar = arb.required_arb_roll_stiffness_Nm_per_rad(roll_stiffness_target_Nm_per_rad,
                                                         springs, tires)
    except SuspkitInputError as err:
        raise SuspkitInputError(f"{name} axle: {err}", key="targets.roll_gradient_deg_per_g") \
            from None
    share = bar / (bar + springs)
    if share > max_arb_share:
        raise SuspkitInputError(
            f"{name} axle: the bar would carry {share:.1%} of the roll stiffness at the "
            f"wheels, more than max_arb_share {max_arb_share:.0%}: stiffen the {name} springs "
            "(a higher ride target), lower the front share or accept a larger share",
            key="targets.max_arb_share")
    twist = diameter = None
    if axle.arb_motion_ratio is not None and axle.arb_lever_arm_m is not None and bar > 0.0:
        twist = arb.twist_rate_for_roll_stiffness_Nm_per_rad(
            bar, axle.arb_motion_ratio, axle.arb_lever_arm_m, axle.track_m)
        if axle.arb_active_length_m is not None:
            diameter = arb.bar_diameter_for_twist_rate_m(
                twist, axle.arb_active_length_m, axle.arb_shear_modulus_Pa, axle.arb_wall_m)
    return AxleSizing(
        roll_stiffness_target_Nm_per_rad=roll_stiffness_target_Nm_per_rad,
        ride_rate_N_per_m=ride,
        ride_frequency_hz=rates.ride_frequency_hz(ride, axle.sprung_corner_mass_kg),
        wheel_rate_N_per_m=wheel,
        spring_rate_N_per_m=rates.spring_rate_N_per_m(wheel, axle.motion_ratio),
        roll_stiffness_springs_Nm_per_rad=springs, roll_stiffness_arb_Nm_per_rad=bar,
        arb_share=share, arb_twist_rate_Nm_per_rad=twist, arb_diameter_m=diameter)


def total_roll_stiffness_target_Nm_per_rad(rolling_weight_N: float, roll_arm_m: float,
                                           roll_gradient_rad_per_g: float,
                                           overturning: bool = True) -> float:
    """Total roll stiffness (tires included) for a roll-gradient target; the
    CG must be above the roll axis."""
    if roll_arm_m <= 0.0:
        raise SuspkitInputError(
            f"the CG is {roll_arm_m * 1e3:.1f} mm above the roll axis: a roll-gradient "
            "target needs it above", key="targets.roll_gradient_deg_per_g")
    return rates.roll_stiffness_for_gradient_Nm_per_rad(
        rolling_weight_N, roll_arm_m, roll_gradient_rad_per_g, overturning=overturning)


def size_suspension(front: AxleSizingInput, rear: AxleSizingInput, *, rolling_weight_N: float,
                    roll_arm_m: float, roll_gradient_rad_per_g: float,
                    front_roll_stiffness_share: float, overturning: bool = True,
                    max_arb_share: float = 0.5) -> tuple[AxleSizing, AxleSizing]:
    """Size both axles for a roll gradient and front roll-stiffness share.

    ``rolling_weight_N`` and ``roll_arm_m`` define the roll moment as in
    :func:`suspkit.design.rates.roll_gradient_rad_per_g` (with or without the
    ``overturning`` term); the total roll stiffness includes the tires.
    """
    check_positive(front_roll_stiffness_share=front_roll_stiffness_share)
    if not 0.0 < front_roll_stiffness_share < 1.0:
        raise SuspkitInputError(f"must be between 0 and 1, got {front_roll_stiffness_share:g}",
                                key="targets.front_roll_stiffness_share")
    total = total_roll_stiffness_target_Nm_per_rad(rolling_weight_N, roll_arm_m,
                                                   roll_gradient_rad_per_g, overturning)
    return (size_axle(front, total * front_roll_stiffness_share, "front", max_arb_share),
            size_axle(rear, total * (1.0 - front_roll_stiffness_share), "rear", max_arb_share))
