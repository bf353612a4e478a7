"""Magic Formula tire forces (pure and combined slip), ISO sign convention.

Form: Pacejka's MF 5.2 without shifts, turn slip or aligning moment, the
subset CommonRoad's multi-body model uses (Althoff & Wuersching, *CommonRoad:
Vehicle Models*, 2020, Tab. 7), extended with the optional MF 5.2 load
sensitivity terms ``PDX2``, ``PDY2`` and ``PKY2``:

- pure longitudinal: ``Fx0 = Dx sin(Cx atan(Bx k - Ex (Bx k - atan(Bx k))))`` with
  ``Dx = (PDX1 + PDX2 dfz) lambda_mu Fz``, ``Kx = PKX1 Fz``, ``Bx = Kx / (Cx Dx)``;
- pure lateral: ``Fy0 = Dy sin(Cy atan(By a' - Ey (By a' - atan(By a')))) + Svy`` with
  the camber terms ``a' = a + PHY3 gamma``, ``Svy = PVY3 gamma lambda_mu Fz``, and
  ``Dy = (PDY1 + PDY2 dfz)(1 - PDY3 gamma^2) lambda_mu Fz`` and ``Ky = PKY1 Fz``, or
  ``Ky = PKY1 FZ0 sin(2 atan(Fz / (PKY2 FZ0)))`` where ``PKY2 > 0``;
- combined slip: MF 5.2 cosine weighting, ``Fx = Gxa Fx0``, ``Fy = Gyk Fy0``,
  ``Gxa = cos(RCX1 atan(Bxa a - REX1 (Bxa a - atan(Bxa a))))``,
  ``Bxa = RBX1 cos(atan(RBX2 k))`` and likewise ``Byk = RBY1 cos(atan(RBY2 (a - RBY3)))``.

Here ``dfz = (Fz - FZ0) / FZ0``. Signs (ISO 8855 tire axes): slip ratio ``k`` > 0
when driving gives ``Fx`` > 0; slip angle ``a`` > 0 (contact velocity
counter-clockwise of the wheel heading) gives ``Fy`` < 0, because ``PKY1`` < 0.

Default coefficients: the passenger-car set "from the ADAMS handbook" that
CommonRoad ships (``vehiclemodels/parameters/parameters_tire.yaml``,
commonroad-vehicle-models 3.0.2), the camber-free shifts and the combined-slip
vertical shift dropped so that a free-rolling upright wheel carries no force. Peak friction
1.17 longitudinal and 1.05 lateral, cornering stiffness 21.9 Fz per rad. The
widely quoted 1987 Bakker-Nyborg-Pacejka set peaks near 0.9 and cannot lift a
wheel of the Ghike & Shim car; this one can (docs/dynamics.md).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from suspkit.jit_cache import FAST_MATH as FAST_MATH
from suspkit.jit_cache import JIT as JIT
from suspkit.tire_coefficients import DEFAULT_MAGIC_FORMULA as DEFAULT_MAGIC_FORMULA
from suspkit.tire_coefficients import DEFAULT_SOURCE as DEFAULT_SOURCE
from suspkit.tire_coefficients import MF_KEYS
from suspkit.tire_coefficients import magic_formula_vector as magic_formula_vector

N_MF = len(MF_KEYS)
_I = {k: i for i, k in enumerate(MF_KEYS)}
FZ0, PCX1, PDX1, PDX2, PEX1, PKX1 = (_I[k] for k in MF_KEYS[:6])
PCY1, PDY1, PDY2, PDY3, PEY1, PKY1, PKY2, PHY3, PVY3 = (_I[k] for k in MF_KEYS[6:15])
RBX1, RBX2, RCX1, REX1, RBY1, RBY2, RBY3, RCY1, REY1 = (_I[k] for k in MF_KEYS[15:])


@njit(**JIT)
def _shape(b, c, e, x):
    bx = b * x
    return math.sin(c * math.atan(bx - e * (bx - math.atan(bx))))


@njit(**JIT)
def _weight(b, c, e, x):
    bx = b * x
    return math.cos(c * math.atan(bx - e * (bx - math.atan(bx))))


@njit(**JIT)
def tire_forces(kappa, alpha, gamma, fz, mu_scale, c, at=0):
    """Combined-slip (Fx, Fy) in N, tire axes, for slip ratio ``kappa`` (-),
    ISO slip angle ``alpha`` (rad), inclination ``gamma`` (rad), load ``fz`` (N),
    road friction scale ``mu_scale`` and packed coefficients ``c[at:at + N_MF]`` (an offset,
    not a slice: no array view in the hot loop). Zero load: zero force."""
    if fz <= 0.0:
        return 0.0, 0.0
    fz0 = c[at + FZ0]
    dfz = (fz - fz0) / fz0
    cx = c[at + PCX1]
    dx = (c[at + PDX1] + c[at + PDX2] * dfz) * mu_scale * fz
    bx = c[at + PKX1] * fz / (cx * dx)
    fx0 = dx * _shape(bx, cx, min(c[at + PEX1], 1.0), kappa)
    cy = c[at + PCY1]
    dy = (c[at + PDY1] + c[at + PDY2] * dfz) * (1.0 - c[at + PDY3] * gamma * gamma) * mu_scale * fz
    if c[at + PKY2] > 0.0:
        ky = c[at + PKY1] * fz0 * math.sin(2.0 * math.atan(fz / (c[at + PKY2] * fz0)))
    else:
        ky = c[at + PKY1] * fz
    by = ky / (cy * dy)
    fy0 = (dy * _shape(by, cy, min(c[at + PEY1], 1.0), alpha + c[at + PHY3] * gamma)
           + c[at + PVY3] * gamma * mu_scale * fz)
    bxa = c[at + RBX1] / math.sqrt(1.0 + (c[at + RBX2] * kappa) ** 2)     # cos(atan(.))
    gxa = _weight(bxa, c[at + RCX1], min(c[at + REX1], 1.0), alpha)
    byk = c[at + RBY1] / math.sqrt(1.0 + (c[at + RBY2] * (alpha - c[at + RBY3])) ** 2)
    gyk = _weight(byk, c[at + RCY1], min(c[at + REY1], 1.0), kappa)
    return fx0 * gxa, fy0 * gyk


def tire_forces_array(kappa, alpha, fz, coefficients: np.ndarray, gamma=0.0, mu_scale=1.0):
    """Vectorised :func:`tire_forces` over broadcast arrays (for plots and tests)."""
    k, a, g, f, m = np.broadcast_arrays(*(np.asarray(v, dtype=float)
                                          for v in (kappa, alpha, gamma, fz, mu_scale)))
    out = np.array([tire_forces(*vals, coefficients)
                    for vals in zip(k.ravel(), a.ravel(), g.ravel(), f.ravel(), m.ravel(),
                                    strict=True)])
    return out[:, 0].reshape(k.shape), out[:, 1].reshape(k.shape)
