"""Steady-state handling of the bicycle model: understeer gradient and its
parts, characteristic / critical speed, lateral-acceleration and yaw-rate gains.

Units as engineers quote them: loads N, cornering stiffness N/deg and camber
stiffness N/deg **per axle** (both tires), aligning stiffness N m/deg per axle,
gradients deg/g (+ = understeer), speeds m/s, lengths m. Roll quantities
follow ISO: body roll + = left side up (a left turn rolls the body +), roll
steer + = road wheels steer left per degree of roll. ``roll_camber`` is the
wheels' lean away from the turn center relative to the road per degree of body
roll (1 when a wheel stays parallel to the body; seed 002 eq 3.3).
Sources: Gillespie ch. 6, seed 002 eq 5.10-5.24.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from suspkit.design.rates import check_positive
from suspkit.units import G_M_S2 as G

DEG_PER_RAD = math.degrees(1.0)


def tire_understeer_deg_per_g(front_axle_load_N: float, rear_axle_load_N: float,
                              front_cornering_stiffness_N_per_deg: float,
                              rear_cornering_stiffness_N_per_deg: float) -> float:
    """K_tire = W_f / C_af - W_r / C_ar (eq 5.17), axle loads and stiffnesses."""
    check_positive(front_cornering_stiffness_N_per_deg=front_cornering_stiffness_N_per_deg,
                    rear_cornering_stiffness_N_per_deg=rear_cornering_stiffness_N_per_deg)
    return (front_axle_load_N / front_cornering_stiffness_N_per_deg
            - rear_axle_load_N / rear_cornering_stiffness_N_per_deg)


def slip_angle_difference_deg_per_g(weight_N: float, a_m: float, b_m: float,
                                    front_cornering_stiffness_N_per_deg: float,
                                    rear_cornering_stiffness_N_per_deg: float,
                                    front_aligning_stiffness_Nm_per_deg: float = 0.0,
                                    rear_aligning_stiffness_Nm_per_deg: float = 0.0) -> float:
    """alpha_f - alpha_r per g (deg/g) from lateral and yaw balance with aligning
    moments; ``a_m`` / ``b_m``: the CG behind the front axle / ahead of the rear:
    C_f a_f + C_r a_r = W, (a C_f - N_f) a_f = (b C_r + N_r) a_r. Without
    aligning stiffness it is :func:`tire_understeer_deg_per_g`; with N = p C it
    adds Gillespie's W (p / L) (C_f + C_r) / (C_f C_r)."""
    check_positive(weight_N=weight_N, a_m=a_m, b_m=b_m)
    c_f, c_r = front_cornering_stiffness_N_per_deg, rear_cornering_stiffness_N_per_deg
    front_arm = a_m * c_f - front_aligning_stiffness_Nm_per_deg
    rear_arm = b_m * c_r + rear_aligning_stiffness_Nm_per_deg
    alpha_f = weight_N / (c_f + c_r * front_arm / rear_arm)
    return alpha_f * (1.0 - front_arm / rear_arm)


@dataclass(frozen=True)
class UndersteerTerms:
    """Contributions to the understeer gradient, deg/g (+ = understeer)."""

    tire_deg_per_g: float
    aligning_torque_deg_per_g: float = 0.0
    roll_steer_deg_per_g: float = 0.0
    camber_thrust_deg_per_g: float = 0.0
    lateral_force_compliance_deg_per_g: float = 0.0
    steering_compliance_deg_per_g: float = 0.0
    lateral_load_transfer_deg_per_g: float = 0.0

    @property
    def total_deg_per_g(self) -> float:
        return sum(getattr(self, f.name) for f in fields(self))


def understeer_terms(front_axle_load_N: float, rear_axle_load_N: float, a_m: float, b_m: float,
                     front_cornering_stiffness_N_per_deg: float,
                     rear_cornering_stiffness_N_per_deg: float, *,
                     front_aligning_stiffness_Nm_per_deg: float = 0.0,
                     rear_aligning_stiffness_Nm_per_deg: float = 0.0,
                     roll_gradient_deg_per_g: float = 0.0,
                     front_roll_steer_deg_per_deg: float = 0.0,
                     rear_roll_steer_deg_per_deg: float = 0.0,
                     front_camber_stiffness_N_per_deg: float = 0.0,
                     rear_camber_stiffness_N_per_deg: float = 0.0,
                     front_roll_camber_deg_per_deg: float = 0.0,
                     rear_roll_camber_deg_per_deg: float = 0.0,
                     front_compliance_steer_deg_per_N: float = 0.0,
                     rear_compliance_steer_deg_per_N: float = 0.0,
                     steering_stiffness_Nm_per_deg: float | None = None,
                     front_trail_m: float = 0.0,
                     front_load_transfer_N_per_g: float = 0.0,
                     rear_load_transfer_N_per_g: float = 0.0,
                     front_cornering_load_sensitivity_N_per_deg_per_N2: float = 0.0,
                     rear_cornering_load_sensitivity_N_per_deg_per_N2: float = 0.0,
                     ) -> UndersteerTerms:
    """The understeer gradient's parts (seed 002 eq 5.16-5.24, Gillespie 6-24..6-31).
    Axle loads static (N); ``a_m`` / ``b_m``: the CG behind the front axle /
    ahead of the rear axle (m).

    - tire: W_f/C_f - W_r/C_r;
    - aligning torque: the extra slip the tires' aligning moments need
      (:func:`slip_angle_difference_deg_per_g` minus the tire term);
    - roll steer: (eps_r - eps_f) phi' (ISO roll steer, front steer into the
      turn oversteers, rear steer into the turn understeers);
    - camber thrust: (C_gf G_f / C_f - C_gr G_r / C_r) phi';
    - lateral-force compliance steer: E_f W_f - E_r W_r, E = steer away from
      the turn per N of the axle's lateral force;
    - steering compliance: W_f (mechanical + pneumatic trail) / K_ss, K_ss the
      steering system's stiffness at the road wheels;
    - lateral load transfer: W_f 2 c_f dF_f^2 / C_f^2 - (rear), with the axle's
      tire cornering stiffness C(Fz) = c1 Fz - c Fz^2 per tire and dF the
      transfer at 1 g (Gillespie eq 6-24, evaluated at 1 g).
    """
    tire = tire_understeer_deg_per_g(front_axle_load_N, rear_axle_load_N,
                                     front_cornering_stiffness_N_per_deg,
                                     rear_cornering_stiffness_N_per_deg)
    weight = front_axle_load_N + rear_axle_load_N
    aligning = 0.0
    if front_aligning_stiffness_Nm_per_deg or rear_aligning_stiffness_Nm_per_deg:
        aligning = slip_angle_difference_deg_per_g(
            weight, a_m, b_m, front_cornering_stiffness_N_per_deg,
            rear_cornering_stiffness_N_per_deg, front_aligning_stiffness_Nm_per_deg,
            rear_aligning_stiffness_Nm_per_deg) - tire
    camber = (front_camber_stiffness_N_per_deg * front_roll_camber_deg_per_deg
              / front_cornering_stiffness_N_per_deg
              - rear_camber_stiffness_N_per_deg * rear_roll_camber_deg_per_deg
              / rear_cornering_stiffness_N_per_deg)
    steering = 0.0
    if steering_stiffness_Nm_per_deg is not None:
        check_positive(steering_stiffness_Nm_per_deg=steering_stiffness_Nm_per_deg)
        steering = front_axle_load_N * front_trail_m / steering_stiffness_Nm_per_deg

    def transfer(load: float, stiffness: float, sensitivity: float, delta: float) -> float:
        return load * 2.0 * sensitivity * delta**2 / stiffness**2

    return UndersteerTerms(
        tire_deg_per_g=tire,
        aligning_torque_deg_per_g=aligning,
        roll_steer_deg_per_g=(rear_roll_steer_deg_per_deg - front_roll_steer_deg_per_deg)
        * roll_gradient_deg_per_g,
        camber_thrust_deg_per_g=camber * roll_gradient_deg_per_g,
        lateral_force_compliance_deg_per_g=front_compliance_steer_deg_per_N * front_axle_load_N
        - rear_compliance_steer_deg_per_N * rear_axle_load_N,
        steering_compliance_deg_per_g=steering,
        lateral_load_transfer_deg_per_g=transfer(
            front_axle_load_N, front_cornering_stiffness_N_per_deg,
            front_cornering_load_sensitivity_N_per_deg_per_N2, front_load_transfer_N_per_g)
        - transfer(rear_axle_load_N, rear_cornering_stiffness_N_per_deg,
                   rear_cornering_load_sensitivity_N_per_deg_per_N2, rear_load_transfer_N_per_g),
    )


def characteristic_speed_m_per_s(understeer_gradient_deg_per_g: float,
                                 wheelbase_m: float) -> float | None:
    """Speed at which an understeering car needs twice its Ackermann steer
    (eq 5.12): sqrt(57.3 L g / K). None for a neutral or oversteering car."""
    if understeer_gradient_deg_per_g <= 0.0:
        return None
    return (DEG_PER_RAD * wheelbase_m * G / understeer_gradient_deg_per_g) ** 0.5


def critical_speed_m_per_s(understeer_gradient_deg_per_g: float,
                           wheelbase_m: float) -> float | None:
    """Speed at which an oversteering car becomes unstable (eq 5.13):
    sqrt(-57.3 L g / K). None for a neutral or understeering car."""
    if understeer_gradient_deg_per_g >= 0.0:
        return None
    return (-DEG_PER_RAD * wheelbase_m * G / understeer_gradient_deg_per_g) ** 0.5


def _speed_factor(speed_m_per_s, wheelbase_m: float) -> np.ndarray:
    """V^2 / (57.3 g L): lateral acceleration (g) per degree of Ackermann steer."""
    speed = np.asarray(speed_m_per_s, dtype=float)
    return speed**2 / (DEG_PER_RAD * G * wheelbase_m)


def lateral_acceleration_gain_g_per_deg(speed_m_per_s, understeer_gradient_deg_per_g: float,
                                        wheelbase_m: float) -> np.ndarray:
    """a_y / delta at the road wheels, g/deg (eq 5.14), vectorised over speed."""
    factor = _speed_factor(speed_m_per_s, wheelbase_m)
    return factor / (1.0 + understeer_gradient_deg_per_g * factor)


def yaw_rate_gain_per_s(speed_m_per_s, understeer_gradient_deg_per_g: float,
                        wheelbase_m: float) -> np.ndarray:
    """r / delta at the road wheels, (deg/s)/deg = 1/s (eq 5.15), vectorised."""
    speed = np.asarray(speed_m_per_s, dtype=float)
    factor = _speed_factor(speed, wheelbase_m)
    return (speed / wheelbase_m) / (1.0 + understeer_gradient_deg_per_g * factor)
