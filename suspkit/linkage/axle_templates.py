"""The main path's mechanism of each dependent-axle type, as data, and the
topology built from it (:func:`build_axle_topology`).

An axle file (:mod:`suspkit.axle_file`) gives the points and the two-force
links; :data:`AXLE_TEMPLATES` says, per type, how they form one Pinocchio
mechanism carrying both wheels, with the element kinds of the corner templates
(:class:`~suspkit.suspension_types.Joint`, ``Link``, ``Loop``):

- a solid axle is one rigid body (``axle``) carrying both wheel centers and
  every ``*_axle`` point, hung from one locating link (``hung_on``: a body
  with a universal joint at the chassis and the axle on a ball joint at its
  outer end); every other link of the file is a body with a universal joint
  at its chassis end and a ball-joint loop at the axle (or the rocker);
- the further elements (``elements``, per variant: the Watt center pivot on
  the axle or on the body): the Watt rocker (revolute about x through
  ``watt_pivot``) and its two rods, the A-arm (revolute about the line
  through its two chassis pivots, its apex a ball-joint loop on the axle),
  the parallel 4-link's equivalent upper link (between the midpoints of the
  real upper links' chassis ends and of their axle ends, the reference's
  modelling: docs/axles.md), the twist beam's center section (revolute about
  the line through the arm bushings) and its two arms (each revolute,
  relative to the beam, about its bushing-to-shear-center line);
- ``replaced``: links of the file the mechanism does not hold (the parallel
  4-link's real upper links; their length change is the bind the bushings
  take); ``wheel_bodies``: the bodies carrying the left and right wheel;
  ``axle_body``: the body whose angles and lateral shift are the axle's;
  ``rigid``: both wheels on one body (the roll center is that body's
  front-view instant center) or not (the twist beam: each wheel's instant
  center, the contact-patch lines); ``turned``: a body whose joint
  coordinate is driven (the twist beam's rigid turn for the mean travel);
  ``members``: what the viewer draws besides the file's links and the
  template's own links (``web/scene.py``): (name, body, point a, point b,
  role) tubes of the bodies that are not two-force links (the axle tube
  between the wheel centers, the Watt rocker's arms, the A-arm's legs, the
  twist beam's arms and its cross beam through the shear center).

Frame ISO 8855 vehicle frame, body fixed, mm. The wheel centers are the points
``wc_left`` / ``wc_right``; virtual points start with ``~``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fnmatch import fnmatch
from types import MappingProxyType

import numpy as np

from suspkit.axle_file import AxleFile
from suspkit.errors import SuspkitInputError
from suspkit.linkage.topology import CHASSIS, JointSpec, LinkSpec, LoopSpec, Topology, _link_axes
from suspkit.suspension_types import Joint, Link, Loop

X_AXIS_TOKEN = "+x"          # a revolute axis along body x (the Watt rocker's hinge)


@dataclass(frozen=True)
class AxleTemplate:
    """One dependent-axle type's main-path mechanism (module docstring).
    ``virtual``: (name, point a, point b) midpoints the elements use;
    ``carried``: (point pattern, body) for the points no element names (wheel
    centers, spring and damper seats; fnmatch patterns, the first match wins);
    an element's points are carried by its bodies (a link's outer end by the
    body it closes on, its inner end by its parent, a joint's point by the
    jointed body, a loop's point by its first body), the rest by the chassis;
    ``elements``: variant (None, or the file's
    ``watt_pivot_on``) -> the elements after the file's links."""

    wheel_bodies: tuple[str, str]
    axle_body: str
    rigid: bool = True
    hung_on: str | None = "lower_link_left"
    replaced: tuple[str, ...] = ()
    virtual: tuple[tuple[str, str, str], ...] = ()
    carried: tuple[tuple[str, str], ...] = (("wc_*", "axle"), ("spring_axle_*", "axle"),
                                            ("damper_axle_*", "axle"))
    elements: MappingProxyType = field(default_factory=lambda: MappingProxyType({None: ()}))
    turned: str | None = None
    members: tuple[tuple[str, str, str, str, str], ...] = (
        ("axle_tube", "axle", "wc_left", "wc_right", "axle"),)


_SOLID = dict(wheel_bodies=("axle", "axle"), axle_body="axle")
_SOLID_CARRIED = AxleTemplate.carried
AXLE_TEMPLATES = MappingProxyType({
    "panhard_3link": AxleTemplate(**_SOLID),
    "de_dion": AxleTemplate(**_SOLID),
    "triangulated_4link": AxleTemplate(**_SOLID),
    "parallel_4link": AxleTemplate(
        **_SOLID, replaced=("upper_link_left", "upper_link_right"),
        carried=(*_SOLID_CARRIED, ("upper_link_axle_*", "axle")),   # the real links' axle ends
        virtual=(("~upper_link_body", "upper_link_body_left", "upper_link_body_right"),
                 ("~upper_link_axle", "upper_link_axle_left", "upper_link_axle_right")),
        elements=MappingProxyType({None: (
            Link("upper_link", CHASSIS, "~upper_link_body", "~upper_link_axle", "axle"),)})),
    "watt_3link": AxleTemplate(
        **_SOLID,
        members=(*AxleTemplate.members,
                 ("watt_rocker_upper", "watt_rocker", "watt_pivot", "watt_upper", "rocker"),
                 ("watt_rocker_lower", "watt_rocker", "watt_pivot", "watt_lower", "rocker")),
        elements=MappingProxyType({
            "axle": (Joint("watt_rocker", "axle", "revolute", "watt_pivot", (X_AXIS_TOKEN,)),
                     Link("watt_upper_rod", CHASSIS, "watt_upper_end", "watt_upper",
                          "watt_rocker"),
                     Link("watt_lower_rod", CHASSIS, "watt_lower_end", "watt_lower",
                          "watt_rocker")),
            "body": (Joint("watt_rocker", CHASSIS, "revolute", "watt_pivot", (X_AXIS_TOKEN,)),
                     Link("watt_upper_rod", "watt_rocker", "watt_upper", "watt_upper_end",
                          "axle"),
                     Link("watt_lower_rod", "watt_rocker", "watt_lower", "watt_lower_end",
                          "axle"))})),
    "a_arm": AxleTemplate(
        **_SOLID,
        members=(*AxleTemplate.members,
                 ("a_arm_left", "a_arm", "a_arm_body_left", "a_arm_apex", "arm"),
                 ("a_arm_right", "a_arm", "a_arm_body_right", "a_arm_apex", "arm")),
        elements=MappingProxyType({None: (
            Joint("a_arm", CHASSIS, "revolute", "a_arm_body_left",
                  ("a_arm_body_left", "a_arm_body_right")),
            Loop("a_arm_apex", "a_arm", "axle"))})),
    "twist_beam": AxleTemplate(
        wheel_bodies=("arm_left", "arm_right"), axle_body="beam", rigid=False, hung_on=None,
        turned="beam",
        carried=(("wc_left", "arm_left"), ("wc_right", "arm_right"),
                 ("*_axle_left", "arm_left"), ("*_axle_right", "arm_right"),
                 ("~beam_left", "arm_left"), ("~beam_right", "arm_right"),
                 ("shear_center", "beam")),
        # where the drawn cross beam meets each arm: halfway from its bushing to the wheel
        virtual=(("~beam_left", "arm_pivot_left", "wc_left"),
                 ("~beam_right", "arm_pivot_right", "wc_right")),
        members=(("arm_left", "arm_left", "arm_pivot_left", "wc_left", "arm"),
                 ("arm_right", "arm_right", "arm_pivot_right", "wc_right", "arm"),
                 ("beam_left", "beam", "~beam_left", "shear_center", "axle"),
                 ("beam_right", "beam", "shear_center", "~beam_right", "axle")),
        elements=MappingProxyType({None: (
            Joint("beam", CHASSIS, "revolute", "arm_pivot_left",
                  ("arm_pivot_left", "arm_pivot_right")),
            Joint("arm_left", "beam", "revolute", "arm_pivot_left",
                  ("arm_pivot_left", "shear_center")),
            Joint("arm_right", "beam", "revolute", "arm_pivot_right",
                  ("arm_pivot_right", "shear_center")))})),
})
"""Type -> main-path mechanism. ``leaf_spring`` has none yet (refused by
:func:`axle_template`)."""


def axle_template(axle: AxleFile) -> AxleTemplate:
    """The template of ``axle``'s type; a type without one (the leaf spring) is
    a one-line :class:`SuspkitInputError`."""
    if axle.type not in AXLE_TEMPLATES:
        raise SuspkitInputError(
            f"the {axle.type!r} mechanism is not solved yet (solved: "
            f"{', '.join(AXLE_TEMPLATES)})", source=axle.source, key="type")
    return AXLE_TEMPLATES[axle.type]


def axle_points(axle: AxleFile, template: AxleTemplate) -> dict[str, np.ndarray]:
    """Every point of the mechanism (mm): the file's, the wheel centers
    ``wc_left`` / ``wc_right`` and the template's virtual points."""
    points = {k: np.asarray(v, dtype=float) for k, v in axle.points_mm.items()}
    points["wc_left"] = np.asarray(axle.wheel_center_left_mm, dtype=float)
    points["wc_right"] = np.asarray(axle.wheel_center_right_mm, dtype=float)
    for name, a, b in template.virtual:
        points[name] = 0.5 * (points[a] + points[b])
    return points


def _elements(axle: AxleFile, template: AxleTemplate) -> list:
    """The mechanism's elements in order: the axle hung from its link, the
    other links of the file as loops, then the template's elements."""
    out: list = []
    links = [k for k in axle.links if k.name not in template.replaced]
    hung = [k for k in links if k.name == template.hung_on]
    for k in hung:
        out.append(Link(k.name, CHASSIS, k.body_point, k.axle_point, None))
        out.append(Joint("axle", k.name, "spherical", k.axle_point))
    for k in links:
        if k.name != template.hung_on:
            out.append(Link(k.name, CHASSIS, k.body_point, k.axle_point, "axle"))
    return out + list(variant_elements(axle, template))


def variant_elements(axle: AxleFile, template: AxleTemplate) -> tuple:
    """The template's own elements for ``axle``'s variant (the Watt pivot's body)."""
    return template.elements[axle.watt_pivot_on if axle.watt_pivot_on in template.elements
                             else None]


def build_axle_topology(axle: AxleFile) -> Topology:
    """Bodies, joints, loops and point carriers of ``axle`` (module docstring);
    ``Topology.wheel_body`` is the left wheel's body."""
    template = axle_template(axle)
    p = axle_points(axle, template)

    def axis(spec: tuple[str, ...]) -> np.ndarray:
        if spec == (X_AXIS_TOKEN,):
            return np.array([1.0, 0.0, 0.0])
        d = p[spec[1]] - p[spec[0]]
        return d / np.linalg.norm(d)

    joints: list[JointSpec] = []
    loops: list[LoopSpec] = []
    links: list[LinkSpec] = []
    carriers = {name: next(body for pattern, body in template.carried if fnmatch(name, pattern))
                for name in p if any(fnmatch(name, pattern) for pattern, _ in template.carried)}
    for e in _elements(axle, template):
        if isinstance(e, Joint):
            joints.append(JointSpec(e.body, e.parent, e.kind, p[e.at],
                                    (axis(e.axis),) if e.axis else ()))
            carriers.setdefault(e.at, e.body)
        elif isinstance(e, Link):
            joints.append(JointSpec(e.body, e.parent, "universal", p[e.inner],
                                    _link_axes(p[e.inner], p[e.outer])))
            links.append(LinkSpec(e.body, e.inner, e.outer))
            carriers.setdefault(e.inner, e.parent)
            if e.closes_on is not None:      # else the body hung from it takes the point
                carriers.setdefault(e.outer, e.closes_on)
                loops.append(LoopSpec(e.outer, e.body, e.closes_on, p[e.outer]))
        else:
            loops.append(LoopSpec(e.point, e.body_a, e.body_b, p[e.point]))
            carriers.setdefault(e.point, e.body_a)
    for name in p:
        carriers.setdefault(name, CHASSIS)
    return Topology(joints=joints, loops=loops, point_body=carriers, links=links,
                    wheel_body=template.wheel_bodies[0])
