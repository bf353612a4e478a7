"""Linearised bounce, roll, pitch and warp stiffness and damping of a suspension
(spec ``hydropneumatic-14dof.md`` 4.5), for struts or springs alike.

Mode shapes over the strut compressions (fl, fr, rl, rr), SAE as the seed (y right,
x forward): bounce (1, 1, 1, 1) per m; roll (-l_sf, l_sf, -l_sr, l_sr) per rad
(right side down +); pitch (-l_f, -l_f, l_r, l_r) per rad (nose up +); warp
(1, -1, -1, 1) per m of corner motion. The rate of mode m is m^T K m; anti-roll bars
(N m/rad, body against axle) add to roll. Tires are excluded (suspension rates).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from suspkit.struts.circuit import Circuit


@dataclass(frozen=True)
class StrutLayout:
    """Where the struts act: ``cg_to_front_m`` l_f, ``cg_to_rear_m`` l_r (to the axles,
    m), half lateral spacing of the front / rear struts ``front_half_spacing_m`` l_sf,
    ``rear_half_spacing_m`` l_sr (m)."""

    cg_to_front_m: float
    cg_to_rear_m: float
    front_half_spacing_m: float
    rear_half_spacing_m: float

    def shapes(self) -> dict[str, np.ndarray]:
        lf, lr, sf, sr = (self.cg_to_front_m, self.cg_to_rear_m, self.front_half_spacing_m,
                          self.rear_half_spacing_m)
        return {"bounce": np.ones(4), "roll": np.array([-sf, sf, -sr, sr]),
                "pitch": np.array([-lf, -lf, lr, lr]), "warp": np.array([1.0, -1.0, -1.0, 1.0])}


@dataclass(frozen=True)
class ModeRates:
    """Suspension mode rates: bounce N/m, roll N m/rad, pitch N m/rad, warp N/m (corner
    units); ``*_damping`` the same in N s/m and N m s/rad. ``front_roll_Nm_per_rad`` is
    the front axle's share of the roll stiffness (its struts and bar)."""

    bounce_N_per_m: float
    roll_Nm_per_rad: float
    pitch_Nm_per_rad: float
    warp_N_per_m: float
    bounce_damping_N_s_per_m: float
    roll_damping_Nm_s_per_rad: float
    pitch_damping_Nm_s_per_rad: float
    warp_damping_N_s_per_m: float
    front_roll_Nm_per_rad: float

    def ratios(self, other: ModeRates) -> dict[str, float]:
        """Stiffness ratios self / other per mode."""
        return {m: getattr(self, f) / getattr(other, f) for m, f in
                (("bounce", "bounce_N_per_m"), ("roll", "roll_Nm_per_rad"),
                 ("pitch", "pitch_Nm_per_rad"), ("warp", "warp_N_per_m"))}


def mode_rates_from_matrices(stiffness: np.ndarray, damping: np.ndarray, layout: StrutLayout,
                             arb_front_Nm_per_rad: float = 0.0,
                             arb_rear_Nm_per_rad: float = 0.0) -> ModeRates:
    """:class:`ModeRates` of strut stiffness and damping matrices (4, 4) plus bars."""
    m = layout.shapes()
    k = {name: float(v @ stiffness @ v) for name, v in m.items()}
    c = {name: float(v @ damping @ v) for name, v in m.items()}
    front = np.array([m["roll"][0], m["roll"][1], 0.0, 0.0])
    return ModeRates(
        bounce_N_per_m=k["bounce"], roll_Nm_per_rad=k["roll"] + arb_front_Nm_per_rad
        + arb_rear_Nm_per_rad, pitch_Nm_per_rad=k["pitch"], warp_N_per_m=k["warp"],
        bounce_damping_N_s_per_m=c["bounce"], roll_damping_Nm_s_per_rad=c["roll"],
        pitch_damping_Nm_s_per_rad=c["pitch"], warp_damping_N_s_per_m=c["warp"],
        front_roll_Nm_per_rad=float(front @ stiffness @ m["roll"]) + arb_front_Nm_per_rad)


def circuit_mode_rates(circuit: Circuit, layout: StrutLayout, arb_front_Nm_per_rad=0.0,
                       arb_rear_Nm_per_rad=0.0, flow_m3_s: float = 0.0) -> ModeRates:
    """Mode rates of a hydro-pneumatic circuit linearised at its static state
    (orifices at valve flow ``flow_m3_s``)."""
    return mode_rates_from_matrices(circuit.stiffness_N_per_m(),
                                    circuit.damping_N_s_per_m(flow_m3_s), layout,
                                    arb_front_Nm_per_rad, arb_rear_Nm_per_rad)


def spring_mode_rates(front_rate_N_per_m: float, rear_rate_N_per_m: float,
                      front_damping_N_s_per_m: float, rear_damping_N_s_per_m: float,
                      layout: StrutLayout, arb_front_Nm_per_rad=0.0,
                      arb_rear_Nm_per_rad=0.0) -> ModeRates:
    """Mode rates of independent corner springs and dampers (rates at the spring
    line, per corner) plus bars: the conventional suspension in the same terms.
    The diagonal matrices' m^T K m in closed form (plain arithmetic, so numbers
    carrying derivatives, :mod:`suspkit.jet`, pass through)."""
    sf, sr = layout.front_half_spacing_m, layout.rear_half_spacing_m
    lf, lr = layout.cg_to_front_m, layout.cg_to_rear_m

    def rates(front, rear, bars=0.0):
        return (2 * (front + rear), 2 * (front * sf * sf + rear * sr * sr) + bars,
                2 * (front * lf * lf + rear * lr * lr), 2 * (front + rear))

    k = rates(front_rate_N_per_m, rear_rate_N_per_m, arb_front_Nm_per_rad + arb_rear_Nm_per_rad)
    c = rates(front_damping_N_s_per_m, rear_damping_N_s_per_m)
    return ModeRates(*k, *c, front_roll_Nm_per_rad=2 * front_rate_N_per_m * sf * sf
                     + arb_front_Nm_per_rad)


def u1bar_bars(target: ModeRates, unconnected: ModeRates) -> tuple[float, float]:
    """(front, rear) bar roll stiffness N m/rad that lift the unconnected struts' roll
    stiffness to ``target``'s (seed 004's U1bar rule), split in proportion to the
    target's front / rear roll stiffness (spec 4.6 default)."""
    total = target.roll_Nm_per_rad - unconnected.roll_Nm_per_rad
    share = target.front_roll_Nm_per_rad / target.roll_Nm_per_rad
    return total * share, total * (1.0 - share)
