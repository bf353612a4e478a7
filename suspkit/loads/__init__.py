"""Loads on a suspension corner: the static equilibrium of the closed-loop
linkage under a tire load (member, ball-joint and chassis-pickup forces),
an independent free-body check of it, and load cases from a vehicle file."""

from suspkit.loads.load import WheelLoad
from suspkit.loads.results import AXIAL_SPLITS, CornerLoads, JointForce
from suspkit.loads.statics import Statics

__all__ = ["AXIAL_SPLITS", "CornerLoads", "JointForce", "Statics", "WheelLoad"]
