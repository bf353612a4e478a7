"""Closed-loop suspension linkages on Pinocchio: topology per suspension type,
model assembly, the Newton solver with continuation, the solved motion of a
corner, the axle of two mirrored corners, and the dependent axle (one
mechanism carrying both wheels, :mod:`suspkit.linkage.dependent`)."""

from suspkit.hardpoints import Corner
from suspkit.linkage.axle import Axle, AxleMotion
from suspkit.linkage.dependent import DependentAxle, DependentMotion, axle_roll_values
from suspkit.linkage.motion import Motion, State
from suspkit.linkage.solver import Linkage


def build_linkage(corner: Corner) -> Linkage:
    """The Pinocchio linkage of one corner (left, or ``corner.mirrored()``)."""
    return Linkage(corner)


__all__ = ["Axle", "AxleMotion", "DependentAxle", "DependentMotion", "Linkage", "Motion",
           "State", "axle_roll_values", "build_linkage"]
