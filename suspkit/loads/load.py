"""A load at the tire and the wrench it puts on the upright.

ISO 8855 vehicle frame (x forward, y left, z up), body fixed; forces in N,
moments in N m, lengths in mm. The contact-patch force (Fx, Fy, Fz) is the
force the road applies to the tire at the contact point (Fz > 0 = the ground
pushes the wheel up); ``mz_Nm`` is the aligning moment about the vertical at
the contact point (+ = about +z).

Wheel spin torque: the moment of the contact force about the wheel's spin
axis (through the wheel center) is reacted by the brake caliper or the drive
shaft: ``spin_torque_to_chassis`` is the fraction reacted by the chassis (an
inboard brake, a half-shaft drive), ``spin_torque_to_upright`` the fraction
reacted on the upright (an outboard brake caliper, a hub motor). What is left
(1 - both) is a free-rolling wheel, which cannot react a spin torque: its part
of the longitudinal force acts through the wheel center (an impact). The
upright carries the contact wrench minus the spin moment not reacted on it.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from suspkit.errors import SuspkitInputError
from suspkit.vector import cross


@dataclass(frozen=True)
class WheelLoad:
    """Contact-patch load of one wheel (N, N m, ISO frame) and how its spin
    torque is reacted; ``arb_torque_Nm``: torque of the anti-roll bar on this
    corner's lever arm about the corner's bar axis (0, +-1, 0) outboard-y
    (+ = right-hand about that axis), used only when the corner has a bar."""

    fx_N: float = 0.0
    fy_N: float = 0.0
    fz_N: float = 0.0
    mz_Nm: float = 0.0
    spin_torque_to_chassis: float = 0.0
    arb_torque_Nm: float = 0.0
    spin_torque_to_upright: float = 1.0

    def __post_init__(self):
        for name in ("fx_N", "fy_N", "fz_N", "mz_Nm", "spin_torque_to_chassis",
                     "arb_torque_Nm", "spin_torque_to_upright"):
            if not np.isfinite(getattr(self, name)):   # numbers or Jets (suspkit.study)
                raise SuspkitInputError(f"{name} must be a finite number")
        shares = (self.spin_torque_to_chassis, self.spin_torque_to_upright)
        if min(shares) < 0.0 or sum(shares) > 1.0 + 1e-12:
            raise SuspkitInputError("spin_torque_to_chassis and spin_torque_to_upright must "
                                    "be fractions 0..1 adding up to at most 1")

    @property
    def force_N(self) -> np.ndarray:
        return np.array([self.fx_N, self.fy_N, self.fz_N])

    def scaled(self, factor: float) -> WheelLoad:
        """The same load times ``factor`` (the torque split unchanged)."""
        return replace(self, fx_N=self.fx_N * factor, fy_N=self.fy_N * factor,
                       fz_N=self.fz_N * factor, mz_Nm=self.mz_Nm * factor,
                       arb_torque_Nm=self.arb_torque_Nm * factor)


def upright_wrench(load: WheelLoad, contact_mm: np.ndarray, wheel_center_mm: np.ndarray,
                   spin_axis: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    """The wrench of ``load`` on the upright: (force N at the contact point,
    moment N mm about the contact point, world) and the spin torque reacted by
    the chassis (N mm, about the outboard spin axis)."""
    force = load.force_N
    moment = np.array([0.0, 0.0, 1000.0 * load.mz_Nm])
    spin = float(cross(contact_mm - wheel_center_mm, force) @ spin_axis)
    off_upright = (1.0 - load.spin_torque_to_upright) * spin
    return force, moment - off_upright * spin_axis, load.spin_torque_to_chassis * spin
