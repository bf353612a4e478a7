"""Spring, wheel and ride rates, ride frequencies and roll stiffness.

SI throughout: rates in N/m, roll stiffness in N m/rad, masses in kg, track in
m. Rates are per wheel unless the name says axle. Definitions (spec section 5,
seed 002 sections 4.3.3-4.3.4, Milliken ch. 16): the wheel rate is the spring
rate times the motion ratio squared; the ride rate is the wheel rate and the
tire rate in series; the spring roll stiffness of an axle is wheel rate x
track^2 / 2 (both wheels, tires excluded).
"""

from __future__ import annotations

import math

import numpy as np

from suspkit.errors import SuspkitInputError


def check_positive(**values: float) -> None:
    """Raise :class:`SuspkitInputError` (key = the argument's name) unless every
    value is finite and > 0; the design functions' shared input check."""
    for name, value in values.items():
        if not (np.isfinite(value) and value > 0.0):
            raise SuspkitInputError(f"must be > 0, got {value:g}", key=name)


def series_rate(rate_a: float, rate_b: float) -> float:
    """Two springs in series: a*b / (a+b) (any consistent unit)."""
    check_positive(rate_a=rate_a, rate_b=rate_b)
    return rate_a * rate_b / (rate_a + rate_b)


def series_partner_rate(combined_rate: float, known_rate: float) -> float:
    """The rate that, in series with ``known_rate``, gives ``combined_rate``
    (seed 002 eq 4.39: K_w = K_r K_t / (K_t - K_r)). Raises when the known
    spring alone is already softer than the combination."""
    check_positive(combined_rate=combined_rate, known_rate=known_rate)
    if combined_rate >= known_rate:
        raise SuspkitInputError(
            f"{combined_rate:.6g} cannot be reached in series with {known_rate:.6g} "
            "(a series combination is always softer than either spring)",
            key="combined_rate")
    return combined_rate * known_rate / (known_rate - combined_rate)


def wheel_rate_N_per_m(spring_rate_N_per_m: float, motion_ratio: float) -> float:
    """Wheel-center rate of a spring with motion ratio MR = -dL/ds: k_s MR^2."""
    check_positive(spring_rate_N_per_m=spring_rate_N_per_m, motion_ratio=motion_ratio)
    return spring_rate_N_per_m * motion_ratio**2


def spring_rate_N_per_m(wheel_rate_N_per_m: float, motion_ratio: float) -> float:
    """Rate at the spring giving a wheel rate (seed 002 eq 4.43): k_w / MR^2."""
    check_positive(wheel_rate_N_per_m=wheel_rate_N_per_m, motion_ratio=motion_ratio)
    return wheel_rate_N_per_m / motion_ratio**2


def ride_rate_N_per_m(wheel_rate_N_per_m: float, tire_rate_N_per_m: float) -> float:
    """Ride rate: wheel rate and tire vertical rate in series."""
    return series_rate(wheel_rate_N_per_m, tire_rate_N_per_m)


def wheel_rate_for_ride_rate_N_per_m(ride_rate_N_per_m: float, tire_rate_N_per_m: float) -> float:
    """Wheel rate that gives a ride rate with the tire in series (seed 002 eq 4.39)."""
    return series_partner_rate(ride_rate_N_per_m, tire_rate_N_per_m)


def ride_frequency_hz(rate_N_per_m: float, mass_kg: float) -> float:
    """Undamped natural frequency sqrt(k/m) / 2 pi of a mass on a spring."""
    check_positive(rate_N_per_m=rate_N_per_m, mass_kg=mass_kg)
    return (rate_N_per_m / mass_kg) ** 0.5 / (2.0 * math.pi)


def rate_for_frequency_N_per_m(frequency_hz: float, mass_kg: float) -> float:
    """Rate giving a natural frequency: m (2 pi f)^2."""
    check_positive(frequency_hz=frequency_hz, mass_kg=mass_kg)
    return mass_kg * (2.0 * math.pi * frequency_hz) ** 2


def rate_for_travel_N_per_m(load_change_N: float, travel_m: float) -> float:
    """Rate that takes a load change within a wheel travel (seed 002 eq 4.33)."""
    check_positive(load_change_N=load_change_N, travel_m=travel_m)
    return load_change_N / travel_m


def axle_roll_stiffness_Nm_per_rad(wheel_rate_N_per_m: float, track_m: float) -> float:
    """Roll stiffness of an axle from its two wheel rates: k_w t^2 / 2 (eq 4.37)."""
    check_positive(wheel_rate_N_per_m=wheel_rate_N_per_m, track_m=track_m)
    return wheel_rate_N_per_m * track_m**2 / 2.0


def wheel_rate_for_roll_stiffness_N_per_m(roll_stiffness_Nm_per_rad: float,
                                          track_m: float) -> float:
    """Per-wheel rate giving an axle roll stiffness: 2 K_phi / t^2."""
    check_positive(roll_stiffness_Nm_per_rad=roll_stiffness_Nm_per_rad, track_m=track_m)
    return 2.0 * roll_stiffness_Nm_per_rad / track_m**2


def roll_gradient_rad_per_g(weight_N: float, roll_arm_m: float, roll_stiffness_Nm_per_rad: float,
                            *, overturning: bool = True) -> float:
    """Body roll per g of lateral acceleration, rad/g (ISO: + for a left turn).

    ``weight_N`` rolls about the roll axis ``roll_arm_m`` below its CG;
    ``roll_stiffness_Nm_per_rad`` is the sum over both axles. With
    ``overturning`` the weight's own moment as the body rolls is included
    (Milliken eq 18.4: W H / (K - W H)); without it, seed 002 eq 4.27: W H / K.
    Raises when the body cannot hold itself up (K <= W H).
    """
    check_positive(weight_N=weight_N, roll_stiffness_Nm_per_rad=roll_stiffness_Nm_per_rad)
    moment = weight_N * roll_arm_m
    if not overturning:
        return moment / roll_stiffness_Nm_per_rad
    if roll_stiffness_Nm_per_rad <= moment:
        raise SuspkitInputError(
            f"roll stiffness {roll_stiffness_Nm_per_rad:.6g} Nm/rad cannot hold the body up: "
            f"its weight times the roll arm is {moment:.6g} Nm/rad (CG too high for the "
            "springs, seed 002 eq 4.16)", key="roll_stiffness_Nm_per_rad")
    return moment / (roll_stiffness_Nm_per_rad - moment)


def roll_stiffness_for_gradient_Nm_per_rad(weight_N: float, roll_arm_m: float,
                                           roll_gradient_rad_per_g: float, *,
                                           overturning: bool = True) -> float:
    """Total roll stiffness giving a roll gradient: the inverse of
    :func:`roll_gradient_rad_per_g` (W H / phi', plus W H with ``overturning``)."""
    check_positive(weight_N=weight_N, roll_gradient_rad_per_g=roll_gradient_rad_per_g)
    moment = weight_N * roll_arm_m
    return moment / roll_gradient_rad_per_g + (moment if overturning else 0.0)


def roll_stiffness_share(front_Nm_per_rad: float, rear_Nm_per_rad: float) -> float:
    """Front share of the total roll stiffness (0..1)."""
    check_positive(front_Nm_per_rad=front_Nm_per_rad, rear_Nm_per_rad=rear_Nm_per_rad)
    return front_Nm_per_rad / (front_Nm_per_rad + rear_Nm_per_rad)
