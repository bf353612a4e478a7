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
from suspkit.jet import Jet, deriv_of, implicit_root, value_of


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

    def plain(self) -> QuarterCar:
        """This car with plain numbers (itself when it has no Jets)."""
        values = {f: getattr(self, f) for f in self.__dataclass_fields__}
        if not any(isinstance(v, Jet) for v in values.values()):
            return self
        return QuarterCar(**{f: float(value_of(v)) for f, v in values.items()})


@dataclass(frozen=True)
class Mode:
    """One vibration mode: undamped natural frequency |lambda| / 2 pi, damped
    frequency |Im lambda| / 2 pi (0 when overdamped) and damping ratio."""

    natural_frequency_hz: float
    damped_frequency_hz: float
    damping_ratio: float


def modes(car: QuarterCar) -> tuple[Mode, Mode]:
    """The body (ride) and wheel-hop modes, from the state matrix's
    eigenvalues. A car whose numbers are Jets (:mod:`suspkit.jet`) gives
    each mode's values as Jets: the exact derivative of each simple root r of
    det(M s^2 + C s + K) = p(s) by dr = -(dp/dtheta dtheta) / p'(r)."""
    plain = car.plain()
    mass, damping, stiffness = plain.matrices()
    inv_mass = np.linalg.inv(mass)
    state = np.block([[np.zeros((2, 2)), np.eye(2)],
                      [-inv_mass @ stiffness, -inv_mass @ damping]])
    eig = np.linalg.eigvals(state)
    # One root of each conjugate pair (or each real pair), sorted by |lambda|.
    roots = sorted(eig[eig.imag >= 0.0], key=abs)
    if len(roots) != 2:  # overdamped modes give real roots in pairs
        roots = sorted(eig, key=abs)[::2]
    if plain is car:
        found = [Mode(natural_frequency_hz=abs(r) / (2 * np.pi),
                      damped_frequency_hz=abs(r.imag) / (2 * np.pi),
                      damping_ratio=-r.real / abs(r)) for r in roots]
    else:
        found = [_mode_jet(car, plain, r) for r in roots]
    return found[0], found[1]


def _mode_jet(car: QuarterCar, plain: QuarterCar, r: complex) -> Mode:
    """A mode whose values are Jets, from the root ``r`` of ``plain``."""
    ms, mu = plain.sprung_mass_kg, plain.unsprung_mass_kg
    k, c, kt = plain.wheel_rate_N_per_m, plain.wheel_damping_N_s_per_m, plain.tire_rate_N_per_m
    p1, p2, q = ms * r * r + c * r + k, mu * r * r + c * r + k + kt, c * r + k
    partial = {"sprung_mass_kg": r * r * p2, "unsprung_mass_kg": r * r * p1,
               "wheel_rate_N_per_m": p1 + p2 - 2 * q,
               "wheel_damping_N_s_per_m": r * (p1 + p2 - 2 * q),
               "tire_rate_N_per_m": p1}
    slope = (2 * ms * r + c) * p2 + p1 * (2 * mu * r + c) - 2 * c * q
    n = next(getattr(car, f).n_params for f in partial if isinstance(getattr(car, f), Jet))
    dr = -sum(partial[f] * deriv_of(getattr(car, f), n) for f in partial) / slope
    size = abs(r)
    dsize = (np.conj(r) * dr).real / size
    return Mode(natural_frequency_hz=Jet(size, dsize) / (2 * np.pi),
                damped_frequency_hz=Jet(abs(r.imag), np.sign(r.imag) * dr.imag) / (2 * np.pi),
                damping_ratio=Jet(-r.real / size, -dr.real / size + r.real * dsize / size**2))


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
    the ride mode: a coarse scan, a bounded refinement, then Newton on the
    peak's condition d ln T^2 / d omega^2 = 0 (:func:`_log_gain_slope`) to
    machine precision. A car of Jets gives both as Jets: the peak frequency's
    derivative by the implicit function theorem on that condition."""
    plain = car.plain()
    body, _ = modes(plain)
    top = max(3.0 * body.natural_frequency_hz, 1.0)
    grid = np.linspace(0.01, top, 600)
    gains, _ = transmissibility(plain, grid)
    i = int(np.argmax(gains))
    lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, grid.size - 1)]
    result = minimize_scalar(lambda f: -transmissibility(plain, f)[0][0], bounds=(lo, hi),
                             method="bounded", options={"xatol": 1e-6})
    numbers = _numbers(plain)
    u = (2 * np.pi * float(result.x)) ** 2
    for _ in range(3):
        slope = _log_gain_slope(Jet(u, [1.0]), *numbers)
        if slope.d[0] < 0.0:                       # a maximum: Newton on the slope
            u = float(np.clip(u - slope.v / slope.d[0], (2 * np.pi * lo) ** 2,
                              (2 * np.pi * hi) ** 2))
    u = implicit_root(_log_gain_slope, u, *_numbers(car))
    gain = np.sqrt(_gain_squared(u, *_numbers(car)))
    frequency = np.sqrt(u) / (2 * np.pi)
    if plain is car:
        return float(frequency), float(gain)
    return frequency, gain


def _numbers(car: QuarterCar) -> tuple:
    return (car.sprung_mass_kg, car.unsprung_mass_kg, car.wheel_rate_N_per_m,
            car.wheel_damping_N_s_per_m, car.tire_rate_N_per_m)


def _denominator(u, ms, mu, k, c, kt):
    """(|det Z|^2, its derivative by u) of the dynamic matrix Z = K - u M +
    j sqrt(u) C: Re det = (k - ms u)(k + kt - mu u) - k^2,
    Im det = sqrt(u) c (kt - (ms + mu) u)."""
    a, b = k - ms * u, k + kt - mu * u
    re, lean = a * b - k * k, kt - (ms + mu) * u
    size = re * re + u * c * c * lean * lean
    slope = (2 * re * (-ms * b - mu * a) + c * c * lean * lean
             - 2 * u * c * c * lean * (ms + mu))
    return size, slope


def _gain_squared(u, ms, mu, k, c, kt):
    """|Z_body / z_road|^2 at omega^2 = u: kt^2 (k^2 + u c^2) / |det Z|^2."""
    return kt * kt * (k * k + u * c * c) / _denominator(u, ms, mu, k, c, kt)[0]


def _log_gain_slope(u, ms, mu, k, c, kt):
    """d ln |Z_body / z_road|^2 / d omega^2 at omega^2 = u (zero at a peak)."""
    size, slope = _denominator(u, ms, mu, k, c, kt)
    return c * c / (k * k + u * c * c) - slope / size
