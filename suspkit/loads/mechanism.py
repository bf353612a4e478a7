"""How the load analyses read a corner's mechanism: the two-force links, the
force elements and the mounts of its :class:`~suspkit.linkage.topology.Topology`,
each named by the hardpoints it sits at.

One Topology (:func:`~suspkit.linkage.topology.build_topology`) describes the
corner; the rigid statics (:mod:`suspkit.loads.statics`), its Jet derivative
(:mod:`suspkit.study.statics_jet`), the elastic model
(:mod:`suspkit.loads.compliance`) and the adjusters read it through this
module, never through a type name or a fixed point name. From the Topology:

- a *two-force link* is a body jointed to its parent by a universal joint
  (its spin about its own axis removed) whose only other connection is one
  ball joint (a loop closure or a child's spherical joint) and which carries
  no other point; its ends are the hardpoints at the joint (``inner``, on the
  parent) and at the ball (``outer``). A link that also carries a spring,
  damper or bar end is an arm body, not a two-force link.
- a joint's hardpoint is the point at the joint's location (its origin; for
  a slide or a hinge, a point on its axis) on the parent or the child. Where
  points coincide, a link's end is the one named after the link
  (``<link>_inner`` / ``_outer``, ``rod_outer``: the templates' naming), and
  points that end a force element (spring, damper, link) give way to the
  others for a mount (a McPherson's ``spring_inner`` defaults to
  ``strut_top``; a toe link may start at an arm's pivot).
- a *mount* is how a tree joint's wrench is reported: a hinge to the chassis
  with two chassis points on its axis (``hinge``: the moment normal to the
  axis as a couple, the axial force shared), a ball (``ball``: force only), a
  bearing with one point (``bearing``: the moment about the axis goes to what
  drives it, e.g. the anti-roll bar), or a wrench at a point (``wrench``).

Frame ISO 8855, left or right corner as given, mm.
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from suspkit.linkage.topology import CHASSIS, Topology, build_topology
from suspkit.vector import cross

#: distance (mm) within which a hardpoint is at a joint's location
AT_MM = 1e-9
#: the force elements between two hardpoints that are not links (+ = tension)
FORCE_ELEMENTS = {"spring": ("spring_inner", "spring_outer"),
                  "damper": ("damper_inner", "damper_outer")}
#: reporting order of the chassis mounts (stable within a rank: joint order)
_RANK = {"ball": 0, "hinge": 1, "wrench": 2, "bearing": 3}
#: Mechanism.of's corners (id -> (weak reference, mechanism))
_BUILT: dict[int, tuple] = {}


@dataclass(frozen=True)
class Link:
    """A two-force link (module doc): ``body`` jointed at ``inner`` to
    ``parent``, its ball end ``outer`` on ``other``; ``loop`` the index of
    the loop closure at ``outer`` (None when ``other`` hangs on it)."""

    body: str
    parent: str
    other: str
    inner: str
    outer: str
    loop: int | None

    @property
    def ends(self) -> tuple[str, str]:
        """(inner, outer): a member's two ends, + = tension pulls them together."""
        return self.inner, self.outer


@dataclass(frozen=True)
class Mount:
    """How the wrench of ``body``'s joint is reported (module doc): ``kind``
    ``hinge`` | ``ball`` | ``bearing`` | ``wrench``, at ``points`` (two for a
    hinge, the first taking the axial share), on ``side`` (``chassis``: the
    force on the chassis; ``upright``: the force on the upright), ``axis``
    the joint's unit axis (hinge, bearing), ``parent`` the joint's parent."""

    body: str
    parent: str
    kind: str
    points: tuple[str, ...]
    side: str
    axis: np.ndarray | None = None


def _on_line(p: np.ndarray, origin: np.ndarray, axis: np.ndarray | None) -> bool:
    d = p - origin
    if axis is None:
        return float(np.linalg.norm(d)) < AT_MM
    return float(np.linalg.norm(d - (d @ axis) * axis)) < AT_MM * max(1.0, float(
        np.linalg.norm(d)))


class Mechanism:
    """The loads' reading of ``topology`` built for ``corner`` (module doc).

    A hinge's first pivot (the axial share's) is the one its type lists
    first (``lca_front`` before ``lca_rear``, ``rocker_pivot`` before
    ``rocker_axis``), else the one its file lists first."""

    def __init__(self, corner, topology: Topology | None = None):
        self.corner = corner
        self.topology = top = topology if topology is not None else build_topology(corner)
        self.points = corner.points
        self.body_of = top.point_body
        #: the body that carries the wheel (results call its side "upright")
        self.wheel = top.wheel_body
        self.parent = {spec.body: spec.parent for spec in top.joints}
        kind = corner.kind
        order = [*getattr(kind, "required_points", ()), *getattr(kind, "optional_points", ()),
                 *corner.points]
        self._rank: dict[str, int] = {}
        for name in order:                   # the type's order, then the file's
            self._rank.setdefault(name, len(self._rank))
        self._joint_points: dict[tuple[str, str], str | None] = {}

    @classmethod
    def of(cls, corner) -> Mechanism:
        """The mechanism of ``corner`` (its own topology), kept while the
        corner lives: the elastic model of each state reads the same one."""
        held = _BUILT.get(id(corner))
        if held is not None and held[0]() is corner:
            return held[1]
        mech = cls(corner)
        if len(_BUILT) > 64:
            _BUILT.clear()
        _BUILT[id(corner)] = (weakref.ref(corner), mech)
        return mech

    # -- links and members ---------------------------------------------------
    @cached_property
    def links(self) -> tuple[Link, ...]:
        """The two-force links, in joint order."""
        top, out = self.topology, []
        carried = set(self.body_of.values())
        for spec in top.joints:
            if spec.kind != "universal" or spec.body in carried:
                continue
            loops = [(k, lp) for k, lp in enumerate(top.loops)
                     if spec.body in (lp.body_a, lp.body_b)]
            children = [s for s in top.joints if s.parent == spec.body]
            if len(loops) + len(children) != 1:
                continue
            inner = self.point_at(spec.origin_mm, None, (spec.parent,), ends_last=False,
                                   prefer=spec.body)
            if loops:
                k, lp = loops[0]
                other = lp.body_b if lp.body_a == spec.body else lp.body_a
                out.append(Link(spec.body, spec.parent, other, inner, lp.point, k))
            else:
                child = children[0]
                outer = self.point_at(child.origin_mm, None, (child.body,), ends_last=False,
                                       prefer=spec.body)
                out.append(Link(spec.body, spec.parent, child.body, inner, outer, None))
        return tuple(out)

    @cached_property
    def link_of(self) -> dict[str, Link]:
        return {link.body: link for link in self.links}

    @cached_property
    def members(self) -> dict[str, tuple[str, str]]:
        """Every two-force member -> its (first, second) end: the links, then
        the spring and damper; + = tension."""
        out = {link.body: link.ends for link in self.links}
        for name, ends in FORCE_ELEMENTS.items():
            if all(e in self.points for e in ends):
                out[name] = ends
        return out

    @cached_property
    def member_sides(self) -> dict[str, tuple[tuple[str, str | None], ...]]:
        """member -> ((end, side), (end, side)): ``upright`` or ``chassis``
        where the end is on one of them, else None."""
        def side(end: str) -> str | None:
            body = self.body_of.get(end)
            return "upright" if body == self.wheel else body if body == CHASSIS else None

        return {name: tuple((end, side(end)) for end in ends)
                for name, ends in self.members.items()}

    @cached_property
    def member_end_points(self) -> set[str]:
        """Every hardpoint that ends a force member (the two ends of each of
        :attr:`members`, all members together; one member's two ends are
        :func:`suspkit.loads.results.member_ends`)."""
        return {p for ends in self.members.values() for p in ends}

    # -- joints -------------------------------------------------------------
    def point_at(self, origin: np.ndarray, axis: np.ndarray | None, bodies: tuple[str, ...],
                  ends_last: bool = True, prefer: str | None = None) -> str | None:
        """The hardpoint at ``origin`` (on the line along ``axis`` when given)
        on one of ``bodies``: the one named after the body ``prefer``
        (``<body>_...``) first, then, when ``ends_last``, those that end no
        force element."""
        found = [name for name, p in self.points.items()
                 if self.body_of.get(name) in bodies and _on_line(p, origin, axis)]
        if not found:
            return None
        found.sort(key=lambda n: (prefer is None or not n.startswith(prefer + "_"),
                                  ends_last and n in self.member_end_points))
        return found[0]

    def joint_point(self, spec) -> str | None:
        """The hardpoint of a tree joint (module doc): at its origin on its
        parent or its body, else (a slide) its body's point on its axis."""
        key = (spec.body, spec.parent)
        if key not in self._joint_points:
            at = self.point_at(spec.origin_mm, None, (spec.parent, spec.body))
            if at is None and spec.kind == "prismatic":
                at = self.point_at(spec.origin_mm, spec.axes[0], (spec.body,))
            self._joint_points[key] = at
        return self._joint_points[key]

    def far_point(self, spec) -> str | None:
        """The hardpoint where the body of joint ``spec`` meets another body
        away from its joint: a loop closure's point or a child's joint point
        (the outer end of an arm that is a link)."""
        for lp in self.topology.loops:
            if spec.body in (lp.body_a, lp.body_b):
                return lp.point
        child = next((s for s in self.topology.joints if s.parent == spec.body), None)
        return None if child is None else self.joint_point(child)

    def parent_point(self, spec) -> str | None:
        """The hardpoint at a joint's origin on its parent or the chassis (a
        slide's top: a strut's top mount), None when there is none."""
        key = ("parent", spec.body)
        if key not in self._joint_points:
            self._joint_points[key] = self.point_at(spec.origin_mm, None,
                                                    (spec.parent, CHASSIS))
        return self._joint_points[key]

    def _hinge_points(self, spec, bodies: tuple[str, ...]) -> tuple[str, ...]:
        axis = spec.axes[0]
        found = [name for name, p in self.points.items()
                 if self.body_of.get(name) in bodies and name not in self.member_end_points
                 and _on_line(p, spec.origin_mm, axis)]
        found.sort(key=lambda n: self._rank.get(n, len(self._rank)))
        return tuple(found[:2])

    @cached_property
    def mounts(self) -> tuple[Mount, ...]:
        """The mounts (module doc): the chassis ones first (balls, hinges,
        slides and other wrenches, bearings), then the upright's own joint."""
        chassis, upright = [], []
        for spec in self.topology.joints:
            if spec.body in self.link_of or spec.parent in self.link_of:
                continue                     # a link's ends are its member's
            axis = spec.axes[0] if spec.kind in ("revolute", "prismatic") else None
            if spec.parent == CHASSIS:
                side, bodies = "chassis", (CHASSIS, spec.body)
            elif spec.body == self.wheel:
                side, bodies = "upright", (self.wheel, spec.parent)
            else:
                continue
            if spec.kind == "revolute":
                pts = self._hinge_points(spec, bodies)
                kind = "hinge" if len(pts) == 2 else "bearing"
                if kind == "bearing":
                    pts = (self.point_at(spec.origin_mm, None, bodies),)
            elif spec.kind == "spherical":
                kind, pts = "ball", (self.joint_point(spec),)
            else:
                kind, pts = "wrench", (self.joint_point(spec),)
            if None in pts:
                continue
            (chassis if side == "chassis" else upright).append(
                Mount(spec.body, spec.parent, kind, pts, side, axis))
        chassis.sort(key=lambda m: _RANK[m.kind])
        return tuple(chassis + upright)

    def link_force(self, link: Link, pts: dict, lam: list, wrench: dict):
        """The axial force of ``link`` (+ = tension): the force on it at its
        ball end (the loop's force, or the reaction of the body hanging on
        it) along inner -> outer. Numbers, arrays (...) or Jets."""
        if link.loop is not None:
            sign = 1.0 if self.topology.loops[link.loop].body_a == link.body else -1.0
            f = sign * lam[link.loop]
        else:
            f = -wrench[link.other][0]
        return _dot(f, _unit(pts[link.outer] - pts[link.inner]))

    @cached_property
    def upright_balls(self) -> tuple[tuple[int, str, float], ...]:
        """(loop index, point, sign) of the loop closures between the upright
        and a body that is not a two-force link: the force on the upright is
        sign x the loop's force."""
        out = []
        for k, lp in enumerate(self.topology.loops):
            if self.wheel not in (lp.body_a, lp.body_b):
                continue
            other = lp.body_a if lp.body_b == self.wheel else lp.body_b
            if other not in self.link_of:
                out.append((k, lp.point, -1.0 if lp.body_b == self.wheel else 1.0))
        return tuple(out)


# -- forces at the hardpoints (arrays (..., 3) or Jets) -------------------------------
def _dot(a, b):
    if type(a) is np.ndarray and a.ndim == 1:
        return a @ b
    return np.sum(a * b, axis=-1)


def _cross(a, b):
    """a x b: the plain cross product of two (3,) arrays, numpy's for
    batches and Jets."""
    if type(a) is np.ndarray and type(b) is np.ndarray and a.ndim == b.ndim == 1:
        return cross(a, b)
    return np.cross(a, b)


def _column(x):
    """x[..., None] of an array or a Jet (N,) (a number as it is: it broadcasts)."""
    return x[..., None] if getattr(x, "ndim", 0) else x


def _unit(v):
    if type(v) is np.ndarray and v.ndim == 1:
        return v / float(np.sqrt(v @ v))
    return v / np.linalg.norm(v, axis=-1)[..., None]


def split_pivots(force_N, moment_Nmm, first_mm, second_mm, share: float):
    """Forces at two pivots on one axis carrying a wrench (force, moment about
    ``second_mm``; the moment along the axis must be ~0): the moment normal
    to the axis becomes a couple of forces normal to it, the axial force is
    shared ``share`` / ``1 - share``. Arrays (..., 3) or Jets; N, N mm, mm."""
    d = first_mm - second_mm
    e = _unit(d)
    first = (_cross(moment_Nmm, d) / _column(_dot(d, d))
             + share * _column(_dot(force_N, e)) * e)
    return first, force_N - first


def pickup_forces(mech: Mechanism, pts: dict, members: dict, lam: list, wrench: dict,
                  share: float) -> tuple[dict, dict]:
    """(upright joints, chassis pickups): point -> (force N, moment N mm about
    the point) on the upright / on the chassis, from the members' axial
    forces (``members``, + = tension), the loop closures' forces ``lam`` (on
    the loop's first body, from its second) and the joint wrenches
    ``wrench`` (body -> (force, moment about the joint origin, origin): of the
    parent on the body). The first pivot of a hinge takes ``share`` of its
    axial force. Vectors (..., 3), numbers or Jets; ISO frame."""
    upright, chassis = {}, {}
    sides = {"upright": upright, CHASSIS: chassis}
    zero = lam[0] * 0.0 if lam else 0.0 * pts["wheel_center"]
    for name, value in members.items():
        (a, side_a), (b, side_b) = mech.member_sides[name]
        if side_a is None and side_b is None:
            continue
        along = _column(value) * _unit(pts[b] - pts[a])
        if side_a is not None:
            sides[side_a][a] = (along, zero)
        if side_b is not None:
            sides[side_b][b] = (-along, zero)
    for k, point, sign in mech.upright_balls:
        upright[point] = (sign * lam[k], zero)
    for m in mech.mounts:
        f, mo, p = wrench[m.body]
        side = chassis if m.side == "chassis" else upright
        sign = -1.0 if m.side == "chassis" else 1.0
        at = m.points[0]
        if m.kind == "hinge":
            first, second = m.points
            m_second = mo + _cross(p - pts[second], f)
            f1, f2 = split_pivots(f, m_second, pts[first], pts[second], share)
            side[first], side[second] = (sign * f1, zero), (sign * f2, zero)
        elif m.kind == "ball":
            side[at] = (sign * f, zero)
        else:
            moment = mo + _cross(p - pts[at], f)
            if m.kind == "bearing":
                moment = moment - _column(_dot(moment, m.axis)) * m.axis
            side[at] = (sign * f, sign * moment)
    return upright, chassis


def mechanism_of(linkage) -> Mechanism:
    """The :class:`Mechanism` of a :class:`~suspkit.linkage.Linkage` (its own
    topology), built once per linkage."""
    mech = getattr(linkage, "_loads_mechanism", None)
    if mech is None or mech.topology is not linkage.topology:
        mech = Mechanism(linkage.corner, linkage.topology)
        linkage._loads_mechanism = mech
    return mech
