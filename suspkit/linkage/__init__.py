"""Closed-loop suspension linkages on Pinocchio: topology per suspension type,
model assembly, the Newton solver with continuation, the solved motion of a
corner, and the axle of two mirrored corners."""

from suspkit.hardpoints import Corner
from suspkit.linkage.axle import Axle, AxleMotion
from suspkit.linkage.motion import Motion, State
from suspkit.linkage.solver import Linkage


def build_linkage(corner: Corner) -> Linkage:
    """The Pinocchio linkage of one corner (left, or ``corner.mirrored()``)."""
    return Linkage(corner)


__all__ = ["Axle", "AxleMotion", "Linkage", "Motion", "State", "build_linkage"]
