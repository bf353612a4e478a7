"""Typed results of a corner's static load analysis.

ISO 8855 vehicle frame, body fixed; forces in N, moments in N m, lengths in mm.
Signs: a member's axial force is + in tension. A joint force is the force the
named body *receives* at that point: ``upright_joints`` the force on the
upright (from the arm, link or strut it meets there), ``chassis_pickups`` the
force the suspension puts on the chassis (what an insert or bracket carries).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from suspkit.loads.load import WheelLoad

#: The two-force members: name -> (end point, end point); + = tension.
MEMBER_ENDS = {
    "tie_rod": ("tie_rod_inner", "tie_rod_outer"),
    "rod": ("rod_outer", "rod_inner"),
    "arb_link": ("arb_link_outer", "arb_link_inner"),
    "spring": ("spring_inner", "spring_outer"),
    "damper": ("damper_inner", "damper_outer"),
}
#: Chassis pivot axes of hinged bodies: body -> (first point, second point). The
#: axial share (see :data:`AXIAL_SPLITS`) is the first point's.
PIVOTS = {
    "lca": ("lca_front", "lca_rear"),
    "uca": ("uca_front", "uca_rear"),
    "rocker": ("rocker_pivot", "rocker_axis"),
}
#: How the force along a pivot axis is shared by its two pivots (a statically
#: indeterminate part: it depends on the bushings' axial stiffness and on how
#: the pivots are shimmed): the fraction taken by the first point of
#: :data:`PIVOTS` (front pivot of an arm, ``rocker_pivot`` of a rocker).
AXIAL_SPLITS = {"equal": 0.5, "front": 1.0, "rear": 0.0}


@dataclass(frozen=True, eq=False)
class JointForce:
    """Force (N, world, (3,)) and moment (N m about ``point``) at a joint."""

    point: str
    position_mm: np.ndarray
    force_N: np.ndarray
    moment_Nm: np.ndarray

    @property
    def magnitude_N(self) -> float:
        return float(np.linalg.norm(self.force_N))


def member_ends(name: str) -> tuple[str, str]:
    """The two end points of a member named in a result's ``members_N``
    without its mechanism at hand (a drawing): the shipped links' and force
    elements' (:data:`MEMBER_ENDS`), else the templates' naming
    ``<link>_inner`` / ``<link>_outer`` (a multilink's links)."""
    return MEMBER_ENDS.get(name) or (f"{name}_inner", f"{name}_outer")


def member_end_forces(members_N: dict[str, float], points_mm: dict[str, np.ndarray],
                      body_of: dict[str, str]) -> tuple[dict, dict]:
    """(upright joints, chassis pickups): the force of each member (+ = tension,
    which pulls each end toward the other) at its ends on the upright or on
    the chassis, as :class:`JointForce` dicts keyed by the end's point."""
    upright: dict[str, JointForce] = {}
    chassis: dict[str, JointForce] = {}
    for name, tension in members_N.items():
        a, b = member_ends(name)
        u = points_mm[b] - points_mm[a]
        u = u / np.linalg.norm(u)
        for end, sign in ((a, 1.0), (b, -1.0)):
            where = {"upright": upright, "chassis": chassis}.get(body_of[end])
            if where is not None:
                where[end] = JointForce(end, points_mm[end].copy(), sign * tension * u,
                                        np.zeros(3))
    return upright, chassis


@dataclass(frozen=True, eq=False)
class MemberForces:
    """The forces of one loaded state that drawings and tables read:
    ``members_N`` the axial force of each two-force member (:data:`MEMBER_ENDS`,
    + = tension), ``upright_joints`` the force on the upright at each of its
    joints, ``chassis_pickups`` the force on the chassis at each chassis point,
    ``rack_force_N`` the steering system's force on the rack along +y (None
    when not steered); at ``travel_mm`` under ``load``."""

    travel_mm: float
    load: WheelLoad
    members_N: dict[str, float]
    upright_joints: dict[str, JointForce]
    chassis_pickups: dict[str, JointForce]
    rack_force_N: float | None


@dataclass(frozen=True, eq=False)
class CornerLoads(MemberForces):
    """Static equilibrium of one corner at one solved state under ``load``
    (rigid linkage; :class:`MemberForces`).

    The damper carries no force in a static state; ``strut_lower`` of a
    McPherson carries the strut's bending moment too; arm pivots are split
    per ``axial_split``; the rack end and ``arb_pivot`` carry their moments,
    the bar's own torque excluded. ``joint_wrenches``: wrench from parent to
    child through every tree joint of the Pinocchio model, at the joint's
    point (N, N m). ``spin_torque_to_chassis_Nm``: the wheel torque reacted by
    the chassis (drive shaft / inboard brake). ``residual_N``: largest
    equilibrium residual (N, or N m for torques)."""

    rack_mm: float
    axial_split: float
    joint_wrenches: dict[str, JointForce]
    spin_torque_to_chassis_Nm: float
    residual_N: float

    @property
    def spring_force_N(self) -> float:
        """The spring's axial force holding the state (+ = tension)."""
        return self.members_N["spring"]
