"""Topology of each suspension type: which rigid bodies exist, how they are
jointed to their parents, which loops close, and which body carries each
hardpoint. Pure data built from a :class:`~suspkit.hardpoints.Corner`; the
Pinocchio model is assembled from it in :mod:`suspkit.linkage.model`.

Every joint frame is placed at its design position with the identity rotation,
so the neutral configuration of the model is the assembled design pose.
Lengths in mm, ISO vehicle frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from suspkit.hardpoints import Corner
from suspkit.vector import cross, norm

CHASSIS = "chassis"
RACK_AXIS = np.array([0.0, 1.0, 0.0])  # rack_mm + = rack toward +y, both sides


@dataclass(frozen=True)
class JointSpec:
    """A body and the joint to its parent. ``kind``: revolute | prismatic (``axes``
    = one unit axis), spherical (no axis), universal (two unit axes, both
    perpendicular to the link)."""

    body: str
    parent: str
    kind: str
    origin_mm: np.ndarray
    axes: tuple[np.ndarray, ...] = ()


@dataclass(frozen=True)
class LoopSpec:
    """A ball-joint loop closure: the point ``point`` of body ``body_a``
    coincides with the same point of body ``body_b``."""

    point: str
    body_a: str
    body_b: str
    position_mm: np.ndarray


@dataclass
class Topology:
    joints: list[JointSpec]
    loops: list[LoopSpec]
    point_body: dict[str, str]
    rack_body: str | None = None
    rocker_body: str | None = None
    arb_body: str | None = None


def _unit(v: np.ndarray) -> np.ndarray:
    return v / norm(v)


def _link_axes(inner: np.ndarray, outer: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit axes perpendicular to a two-force link (a universal joint that
    removes the link's free spin about its own axis)."""
    d = _unit(outer - inner)
    ref = np.array([0.0, 0.0, 1.0]) if abs(d[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    a1 = _unit(cross(d, ref))
    return a1, cross(d, a1)


def _upper_arm_guide(p: dict, joints: list, loop) -> None:
    """Upright on a ball joint at the lower arm's outer end, closed by the
    upper arm's ball joint."""
    joints.append(_revolute(p, "uca", "uca_rear", "uca_front"))
    joints.append(JointSpec("upright", "lca", "spherical", p["lca_outer"]))
    loop("uca_outer", "uca", "upright")


def _strut_guide(p: dict, joints: list, loop) -> None:
    """Upright sliding along the strut axis below a spherical top mount, closed
    by the lower arm's ball joint."""
    strut_axis = _unit(p["strut_top"] - p["strut_lower"])
    joints.append(JointSpec("strut_mount", CHASSIS, "spherical", p["strut_top"]))
    joints.append(JointSpec("upright", "strut_mount", "prismatic", p["strut_top"],
                            (strut_axis,)))
    loop("lca_outer", "lca", "upright")


#: how the upright is guided at its top (SuspensionType.guide) -> its joints and loop
GUIDES = {"upper_arm": _upper_arm_guide, "strut": _strut_guide}


def _revolute(p: dict, body: str, origin: str, toward: str) -> JointSpec:
    """A body hinged to the chassis about the line ``origin`` -> ``toward``."""
    return JointSpec(body, CHASSIS, "revolute", p[origin], (_unit(p[toward] - p[origin]),))


def build_topology(corner: Corner) -> Topology:
    """Bodies, joints and loops of ``corner`` (any suspension type, either
    side), from its type's description (:mod:`suspkit.suspension_types`)."""
    kind = corner.kind
    p = corner.points
    joints: list[JointSpec] = []
    loops: list[LoopSpec] = []
    bodies: dict[str, str] = {}

    def loop(point: str, body_a: str, body_b: str) -> None:
        loops.append(LoopSpec(point, body_a, body_b, p[point]))

    def two_force_link(body: str, parent: str, inner: str, outer: str) -> None:
        """A rod jointed at ``inner`` to ``parent`` and closed by a ball joint at ``outer``."""
        joints.append(JointSpec(body, parent, "universal", p[inner],
                                _link_axes(p[inner], p[outer])))

    joints.append(_revolute(p, "lca", "lca_rear", "lca_front"))
    GUIDES[kind.guide](p, joints, loop)
    for name in kind.upright_points:
        bodies[name] = "upright"

    rack_body = None
    if corner.steered:
        rack_body = "rack"
        joints.append(JointSpec("rack", CHASSIS, "prismatic", p["tie_rod_inner"], (RACK_AXIS,)))
        bodies["tie_rod_inner"] = "rack"
    two_force_link("tie_rod", rack_body or CHASSIS, "tie_rod_inner", "tie_rod_outer")
    loop("tie_rod_outer", "tie_rod", "upright")

    rocker_body = None
    if kind.rocker:
        rocker_body = "rocker"
        joints.append(_revolute(p, "rocker", "rocker_pivot", "rocker_axis"))
        two_force_link("rod", corner.attach["rod_outer"], "rod_outer", "rod_inner")
        loop("rod_inner", "rod", "rocker")
        bodies["rod_outer"] = corner.attach["rod_outer"]
        bodies["rod_inner"] = "rocker"

    arb_body = None
    if corner.has_arb:
        arb_body = "arb_arm"
        joints.append(JointSpec("arb_arm", CHASSIS, "revolute", p["arb_pivot"],
                                (np.array([0.0, corner.y_sign, 0.0]),)))
        two_force_link("arb_link", corner.attach["arb_link_outer"], "arb_link_outer",
                       "arb_link_inner")
        loop("arb_link_inner", "arb_link", "arb_arm")
        bodies["arb_link_outer"] = corner.attach["arb_link_outer"]
        bodies["arb_link_inner"] = "arb_arm"

    for end in ("spring_outer", "damper_outer"):
        bodies[end] = corner.attach[end]
    for name in p:
        bodies.setdefault(name, CHASSIS)
    return Topology(joints=joints, loops=loops, point_body=bodies,
                    rack_body=rack_body,
                    rocker_body=rocker_body, arb_body=arb_body)
