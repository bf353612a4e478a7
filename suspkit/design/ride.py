"""Quarter-car ride model (seed 002 section 4.4, eq 4.47-4.53): natural
frequencies, damping ratios and body / wheel-hop transmissibility.

Two masses on the wheel-center rate and damping, the tire a spring to the
road. SI: kg, N/m, N s/m; frequencies in Hz. Transmissibility is the
amplitude of the body (or wheel) over the road input amplitude at steady state.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize_scalar

from suspkit.design import rates
from suspkit.design.rates import check_positive
from suspkit.errors import SuspkitInputError


@dataclass(frozen=True)
class QuarterCar:
    """One corner: sprung and unsprung mass, wheel rate and wheel damping
    (at the wheel center), tire vertical rate."""

    sprung_mass_kg: float
    unsprung_mass_kg: float
    wheel_rate_N_per_m: float
    wheel_damping_N_s_per_m: float
    tire_rate_N_per_m: float

    def __post_init__(self):
        check_positive(sprung_mass_kg=self.sprung_mass_kg,
                        unsprung_mass_kg=self.unsprung_mass_kg,
                        wheel_rate_N_per_m=self.wheel_rate_N_per_m,
                        tire_rate_N_per_m=self.tire_rate_N_per_m)
        if not self.wheel_damping_N_s_per_m >= 0.0:
            raise SuspkitInputError(f"must be >= 0, got {self.wheel_damping_N_s_per_m:g}",
                                    key="wheel_damping_N_s_per_m")

    def matrices(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """M, C, K of eq 4.50 (coordinates: body, wheel; + up)."""
        k, c, kt = self.wheel_rate_N_per_m, self.wheel_damping_N_s_per_m, self.tire_rate_N_per_m
        mass = np.diag([self.sprung_mass_kg, self.unsprung_mass_kg])
        damping = np.array([[c, -c], [-c, c]])
        stiffness = np.array([[k, -k], [-k, k + kt]])
        return mass, damping, stiffness


@dataclass(frozen=True)
class Mode:
    """One vibration mode: undamped natural frequency |lambda| / 2 pi, damped
    frequency |Im lambda| / 2 pi (0 when overdamped) and damping ratio."""

    natural_frequency_hz: float
    damped_frequency_hz: float
    damping_ratio: float


def modes(car: QuarterCar) -> tuple[Mode, Mode]:
    """The body (ride) and wheel-hop modes, from the state matrix's eigenvalues."""
    mass, damping, stiffness = car.matrices()
    inv_mass = np.linalg.inv(mass)
    state = np.block([[np.zeros((2, 2)), np.eye(2)],
                      [-inv_mass @ stiffness, -inv_mass @ damping]])
    eig = np.linalg.eigvals(state)
    # One root of each conjugate pair (or each real pair), sorted by |lambda|.
    roots = sorted(eig[eig.imag >= 0.0], key=abs)
    if len(roots) != 2:  # overdamped modes give real roots in pairs
        roots = sorted(eig, key=abs)[::2]
    found = [Mode(natural_frequency_hz=abs(r) / (2 * np.pi),
                  damped_frequency_hz=abs(r.imag) / (2 * np.pi),
                  damping_ratio=-r.real / abs(r)) for r in roots]
    return found[0], found[1]


def wheel_hop_frequency_hz(wheel_rate_N_per_m: float, tire_rate_N_per_m: float,
                           unsprung_mass_kg: float) -> float:
    """The usual wheel-hop estimate, body held still: sqrt((k_w + k_t) / m_u) / 2 pi."""
    return rates.ride_frequency_hz(wheel_rate_N_per_m + tire_rate_N_per_m, unsprung_mass_kg)


def transmissibility(car: QuarterCar, frequency_hz) -> tuple[np.ndarray, np.ndarray]:
    """|Z_body / z_road| and |Z_wheel / z_road| at each frequency (eq 4.53),
    vectorised over ``frequency_hz``."""
    mass, damping, stiffness = car.matrices()
    omega = 2 * np.pi * np.atleast_1d(np.asarray(frequency_hz, dtype=float))
    dynamic = (stiffness[None] - omega[:, None, None] ** 2 * mass[None]
               + 1j * omega[:, None, None] * damping[None])
    force = np.broadcast_to(np.array([0.0, car.tire_rate_N_per_m]), (omega.size, 2))
    response = np.linalg.solve(dynamic, force[..., None])[..., 0]
    return np.abs(response[:, 0]), np.abs(response[:, 1])


def peak_body_transmissibility(car: QuarterCar) -> tuple[float, float]:
    """(frequency_hz, gain) of the body transmissibility's highest peak near
    the ride mode: a coarse scan, then a bounded refinement."""
    body, _ = modes(car)
    top = max(3.0 * body.natural_frequency_hz, 1.0)
    grid = np.linspace(0.01, top, 600)
    gains, _ = transmissibility(car, grid)
    i = int(np.argmax(gains))
    lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, grid.size - 1)]
    result = minimize_scalar(lambda f: -transmissibility(car, f)[0][0], bounds=(lo, hi),
                             method="bounded", options={"xatol": 1e-6})
    return float(result.x), float(-result.fun)
