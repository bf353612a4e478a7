"""Steady cornering on a flat or banked road: lateral acceleration in the
vehicle frame, effective weight, per-axle lateral load transfer split into
unsprung, geometric (roll-center) and elastic parts, and the four wheel loads.

SI: forces N, lengths m; accelerations in g. Lateral acceleration follows ISO
(+ = left turn); a positive transfer moves load onto the outside wheels. Bank
angle + = the road's outside edge up (seed 002 Fig. 32, eq 4.19-4.32;
Milliken eq 18.4 for the split).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from suspkit.design.rates import check_positive
from suspkit.units import G_M_S2 as G


@dataclass(frozen=True)
class BankedTurn:
    """A steady turn on a banked road. ``centripetal_g``: V^2 / (g R);
    ``lateral_g``: in the road plane, what the tires must supply per unit
    weight; ``weight_factor``: road-normal load per unit weight (W'/W)."""

    centripetal_g: float
    lateral_g: float
    weight_factor: float


def banked_turn(speed_m_per_s: float, radius_m: float, bank_deg: float = 0.0) -> BankedTurn:
    """Seed 002 eq 4.19-4.23: A_y = A cos(a) - sin(a), W'/W = A sin(a) + cos(a)
    for a turn of radius R at speed V on a road banked by a (ISO sign: the
    paper's -0.3284 g is +0.3284 g here)."""
    check_positive(speed_m_per_s=speed_m_per_s, radius_m=radius_m)
    centripetal = speed_m_per_s**2 / (G * radius_m)
    bank = math.radians(bank_deg)
    return BankedTurn(centripetal_g=centripetal,
                      lateral_g=centripetal * math.cos(bank) - math.sin(bank),
                      weight_factor=centripetal * math.sin(bank) + math.cos(bank))


@dataclass(frozen=True)
class LoadTransfer:
    """One axle's lateral load transfer (N, onto the outside wheel) by path."""

    unsprung_N: float
    geometric_N: float
    elastic_N: float

    @property
    def total_N(self) -> float:
        return self.unsprung_N + self.geometric_N + self.elastic_N


def lateral_load_transfer(lateral_g: float, track_m: float, sprung_weight_N: float,
                          axle_sprung_share: float, roll_stiffness_share: float,
                          roll_arm_m: float, roll_center_height_m: float,
                          axle_unsprung_weight_N: float = 0.0,
                          unsprung_cg_height_m: float = 0.0,
                          total_roll_stiffness_Nm_per_rad: float | None = None) -> LoadTransfer:
    """Lateral load transfer on one axle (Milliken eq 18.4, seed 002 eq 4.29,
    seed 001 eq 6.20).

    - elastic: the sprung body's roll moment W_s A_y H, shared by the axle's
      roll-stiffness share, through the springs and bars. Given the total roll
      stiffness K, the moment of the CG's sideways shift as the body rolls is
      added: x K / (K - W_s H) (seed 001 eq 6.20); without it, seed 002's form;
    - geometric: the axle's part of the sprung weight (``axle_sprung_share``,
      b/l at the front) times A_y, acting at the axle's roll center;
    - unsprung: the axle's unsprung weight times A_y at its CG height.

    Each divided by the track. ``roll_arm_m`` H: sprung CG above the roll axis.
    """
    check_positive(track_m=track_m)
    per_track = lateral_g / track_m
    moment = sprung_weight_N * roll_arm_m
    roll_factor = 1.0
    if total_roll_stiffness_Nm_per_rad is not None:
        roll_factor = total_roll_stiffness_Nm_per_rad / (total_roll_stiffness_Nm_per_rad
                                                         - moment)
    return LoadTransfer(
        unsprung_N=per_track * axle_unsprung_weight_N * unsprung_cg_height_m,
        geometric_N=per_track * sprung_weight_N * axle_sprung_share * roll_center_height_m,
        elastic_N=per_track * moment * roll_stiffness_share * roll_factor,
    )


@dataclass(frozen=True)
class WheelLoads:
    """Outside and inside wheel loads of one axle (N); ``lifted`` when the
    inside wheel would need a negative load."""

    outside_N: float
    inside_N: float

    @property
    def lifted(self) -> bool:
        return self.inside_N < 0.0


def wheel_loads(axle_load_N: float, transfer_N: float) -> WheelLoads:
    """Wheel loads of an axle carrying ``axle_load_N`` (normal to the road,
    e.g. W'_f) with a lateral transfer (seed 002 eq 4.31)."""
    half = axle_load_N / 2.0
    return WheelLoads(outside_N=half + abs(transfer_N), inside_N=half - abs(transfer_N))
