"""Topology of a corner: which rigid bodies exist, how they are jointed to
their parents, which loops close, and which body carries each hardpoint.
Pure data, derived from the corner's template (:mod:`suspkit.suspension_types`,
``corner.kind.elements``, walked in order) and its points; the Pinocchio
model is assembled from it in :mod:`suspkit.linkage.model`.

Every joint frame is placed at its design position with the identity rotation,
so the neutral configuration of the model is the assembled design pose.
Lengths in mm, ISO vehicle frame.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from suspkit.hardpoints import Corner
from suspkit.suspension_types import (
    ATTACH_PREFIX,
    BAR_AXIS_TOKEN,
    CHASSIS,
    RACK,
    RACK_AXIS_TOKEN,
    Joint,
    Link,
    Loop,
)
from suspkit.vector import cross, norm

__all__ = ["CHASSIS", "RACK_AXIS", "JointSpec", "LoopSpec", "LinkSpec", "Topology",
           "build_topology"]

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


@dataclass(frozen=True)
class LinkSpec:
    """A two-force link of the corner: its body and its inner and outer points."""

    body: str
    inner: str
    outer: str


@dataclass
class Topology:
    """``joints`` (parents first), ``loops``, ``point_body`` (every hardpoint's
    carrier, ``chassis`` for body-fixed ones), the rack, rocker and bar-arm
    bodies (None where absent); added: ``links`` (the two-force links),
    ``wheel_body`` (the body carrying the wheel), ``steering_loop`` (the loop
    point of the steering link whose removal leaves the steering 2-system,
    None without one)."""

    joints: list[JointSpec]
    loops: list[LoopSpec]
    point_body: dict[str, str]
    rack_body: str | None = None
    rocker_body: str | None = None
    arb_body: str | None = None
    links: list[LinkSpec] = field(default_factory=list)
    wheel_body: str = "upright"
    steering_loop: str | None = None


def _unit(v: np.ndarray) -> np.ndarray:
    return v / norm(v)


def _link_axes(inner: np.ndarray, outer: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit axes perpendicular to a two-force link (a universal joint that
    removes the link's free spin about its own axis)."""
    d = _unit(outer - inner)
    ref = np.array([0.0, 0.0, 1.0]) if abs(d[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    a1 = _unit(cross(d, ref))
    return a1, cross(d, a1)


def build_topology(corner: Corner) -> Topology:
    """Bodies, joints and loops of ``corner`` (any suspension type, either
    side): the active elements of its template, in order."""
    kind = corner.kind
    p = corner.points
    elements = kind.active(p, corner.steered)
    built = {e.body for e in elements if not isinstance(e, Loop)}

    def body(name: str) -> str:
        """A template body reference resolved on this corner."""
        if name.startswith(ATTACH_PREFIX):
            name = corner.attach[name[len(ATTACH_PREFIX):]]
        if name == RACK and RACK not in built:
            return CHASSIS
        return name

    def axis(spec: tuple[str, ...]) -> np.ndarray:
        if spec == (RACK_AXIS_TOKEN,):
            return RACK_AXIS
        if spec == (BAR_AXIS_TOKEN,):
            return np.array([0.0, corner.y_sign, 0.0])
        return _unit(p[spec[1]] - p[spec[0]])

    joints: list[JointSpec] = []
    loops: list[LoopSpec] = []
    links: list[LinkSpec] = []
    steering_loop = None
    for e in elements:
        if isinstance(e, Joint):
            axes = (axis(e.axis),) if e.axis else ()
            joints.append(JointSpec(e.body, body(e.parent), e.kind, p[e.at], axes))
        elif isinstance(e, Link):
            joints.append(JointSpec(e.body, body(e.parent), "universal", p[e.inner],
                                    _link_axes(p[e.inner], p[e.outer])))
            links.append(LinkSpec(e.body, e.inner, e.outer))
            if e.closes_on is not None:
                loops.append(LoopSpec(e.outer, e.body, body(e.closes_on), p[e.outer]))
                if e.body == kind.steering_link:
                    steering_loop = e.outer
        else:
            loops.append(LoopSpec(e.point, body(e.body_a), body(e.body_b), p[e.point]))

    bodies = {name: body(carrier) for name, carrier in kind.carried if name in p}
    for name in p:
        bodies.setdefault(name, CHASSIS)
    return Topology(joints=joints, loops=loops, point_body=bodies,
                    rack_body=RACK if RACK in built else None,
                    rocker_body="rocker" if "rocker" in built else None,
                    arb_body="arb_arm" if "arb_arm" in built else None,
                    links=links, wheel_body=kind.wheel_body(p, corner.steered),
                    steering_loop=steering_loop)
