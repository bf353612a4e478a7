"""One description per suspension type: everything the rest of suspkit knows
about a type, in one table.

A :class:`SuspensionType` names the type's hardpoints (required, optional and
their defaults), the moving bodies a link end may sit on and where each end
sits by default, which points are fixed to the body, which ride on the
upright, what guides the upright at its top (an upper arm or a strut), whether
a push/pull rod drives the spring through a rocker, the steering-axis points,
and what the viewer draws. The hardpoint reader (:mod:`suspkit.hardpoints`),
the linkage topology (:mod:`suspkit.linkage.topology`), the sweep metrics,
the viewer scene and the independent reference solver read it; none of them
branches on a type's name.

To add a type: add one entry to :data:`SUSPENSION_TYPES`; a new way of guiding
the upright also needs its joint builder in :mod:`suspkit.linkage.topology`
(``GUIDES``) and its closure in :mod:`suspkit.reference_solver`.
Point names and frame: interface.md section 2 (ISO 8855, left corner).
"""

from __future__ import annotations

from dataclasses import dataclass
from types import MappingProxyType

Segment = tuple[str, str]


@dataclass(frozen=True)
class Member:
    """A straight member the viewer draws between two hardpoints; ``role``
    picks its size and colour (arm, link, steer, rod, arb)."""

    name: str
    start: str
    end: str
    role: str


@dataclass(frozen=True)
class SuspensionType:
    """Everything known about one suspension type (see the module docstring).

    ``guide``: "upper_arm" (an upper wishbone, ``uca_*``) or "strut" (a
    telescopic strut from ``strut_lower`` on the upright to the ``strut_top``
    mount). ``point_defaults``: (point, copied from) pairs applied in order
    to points a file leaves out. ``attach_bodies``: the moving bodies a link end
    (``attach`` key) may sit on. ``upper_plane``: the points whose plane (or
    for a strut, the plane normal to the strut axis through the top) is the
    upper link in the textbook roll-center drawing. ``members``: the viewer's
    arms and links, ``upright_outline``: its upright frame, ``body_members``:
    the members a link end carried by a body may hang from (brackets);
    ``damper_body_end``: the damper end its body hangs from.
    """

    name: str
    required_points: tuple[str, ...]
    optional_points: tuple[str, ...]
    point_defaults: tuple[Segment, ...]
    attach_bodies: tuple[str, ...]
    default_attach: MappingProxyType
    guide: str
    rocker: bool
    chassis_points: tuple[str, ...]
    upright_points: tuple[str, ...]
    steering_axis: Segment
    upper_plane: tuple[str, ...]
    members: tuple[Member, ...]
    upright_outline: tuple[Segment, ...]
    body_members: MappingProxyType
    damper_body_end: str

    @property
    def has_upper_arm(self) -> bool:
        return self.guide == "upper_arm"


#: the rack end: on the rack of a steered corner, else fixed to the body
RACK_POINTS = ("tie_rod_inner",)
#: link ends that ``attach`` places on a moving body
ATTACH_KEYS = ("spring_outer", "damper_outer", "rod_outer", "arb_link_outer")
#: an anti-roll bar is optional on every type: all three points or none
ARB_POINTS = ("arb_link_outer", "arb_link_inner", "arb_pivot")

_LOWER = ("lca_front", "lca_rear", "lca_outer")
_UPPER = ("uca_front", "uca_rear", "uca_outer")
_STEER = ("tie_rod_inner", "tie_rod_outer")
_SPRING = ("spring_inner", "spring_outer")
_ROCKER = ("rod_outer", "rod_inner", "rocker_pivot", "rocker_axis")
_STRUT = ("strut_top", "strut_lower")
#: optional on every type: the damper ends (default: the spring's) and an anti-roll bar
COMMON_OPTIONAL_POINTS = ("damper_inner", "damper_outer") + ARB_POINTS
_DAMPER_DEFAULTS = (("damper_inner", "spring_inner"), ("damper_outer", "spring_outer"))

_LOWER_ARM = (Member("lca_front_arm", "lca_front", "lca_outer", "arm"),
              Member("lca_rear_arm", "lca_rear", "lca_outer", "arm"))
_UPPER_ARM = (Member("uca_front_arm", "uca_front", "uca_outer", "arm"),
              Member("uca_rear_arm", "uca_rear", "uca_outer", "arm"))
_TIE_ROD = (Member("tie_rod", "tie_rod_inner", "tie_rod_outer", "steer"),)
_ROD_AND_ROCKER = (Member("push_pull_rod", "rod_outer", "rod_inner", "rod"),
                   Member("rocker_rod_arm", "rocker_pivot", "rod_inner", "rocker"),
                   Member("rocker_spring_arm", "rocker_pivot", "spring_outer", "rocker"),
                   Member("rocker_web", "rod_inner", "spring_outer", "rocker"))
_ARB = (Member("arb_link", "arb_link_outer", "arb_link_inner", "arb"),   # drawn when present
        Member("arb_lever", "arb_pivot", "arb_link_inner", "arb_lever"))

_ARM_BODIES = {"lca": (("lca_front", "lca_outer"), ("lca_rear", "lca_outer")),
               "uca": (("uca_front", "uca_outer"), ("uca_rear", "uca_outer"))}
_ROCKER_BODY = {"rocker": (("rocker_pivot", "rod_inner"), ("rocker_pivot", "spring_outer"),
                           ("rod_inner", "spring_outer"))}
_WISHBONE_OUTLINE = (("lca_outer", "uca_outer"), ("lca_outer", "tie_rod_outer"),
                     ("uca_outer", "tie_rod_outer"), ("uca_outer", "wheel_center"),
                     ("lca_outer", "wheel_center"))
_WISHBONE_CHASSIS = ("lca_front", "lca_rear", "uca_front", "uca_rear", "spring_inner",
                     "damper_inner", "arb_pivot")


def _wishbone(name: str, rocker: bool, default_attach: dict) -> SuspensionType:
    """A double-wishbone family member: upper and lower arm, optionally a
    push/pull rod and rocker driving the spring."""
    return SuspensionType(
        name=name,
        required_points=_LOWER + _UPPER + _STEER + _SPRING + (_ROCKER if rocker else ()),
        optional_points=COMMON_OPTIONAL_POINTS, point_defaults=_DAMPER_DEFAULTS,
        attach_bodies=("lca", "uca", "upright") + (("rocker",) if rocker else ()),
        default_attach=MappingProxyType(default_attach), guide="upper_arm", rocker=rocker,
        chassis_points=_WISHBONE_CHASSIS + (("rocker_pivot", "rocker_axis") if rocker else ()),
        upright_points=("lca_outer", "uca_outer", "tie_rod_outer"),
        steering_axis=("lca_outer", "uca_outer"), upper_plane=_UPPER,
        members=_LOWER_ARM + _UPPER_ARM + _TIE_ROD + (_ROD_AND_ROCKER if rocker else ()) + _ARB,
        upright_outline=_WISHBONE_OUTLINE,
        body_members=MappingProxyType({**_ARM_BODIES, "upright": (("lca_outer", "uca_outer"),),
                                       **(_ROCKER_BODY if rocker else {})}),
        damper_body_end="damper_inner")


MACPHERSON = SuspensionType(
    name="macpherson",
    required_points=_LOWER + _STEER + _STRUT,
    optional_points=COMMON_OPTIONAL_POINTS + _SPRING,
    point_defaults=(("spring_inner", "strut_top"), ("spring_outer", "strut_lower"),
                    *_DAMPER_DEFAULTS),
    attach_bodies=("lca", "upright"),
    default_attach=MappingProxyType({"spring_outer": "upright", "arb_link_outer": "lca"}),
    guide="strut", rocker=False,
    chassis_points=("lca_front", "lca_rear", "strut_top", "spring_inner", "damper_inner",
                    "arb_pivot"),
    upright_points=("lca_outer", "strut_lower", "tie_rod_outer"),
    steering_axis=("lca_outer", "strut_top"), upper_plane=("strut_lower", "strut_top"),
    members=_LOWER_ARM + _TIE_ROD + _ARB,
    upright_outline=(("lca_outer", "strut_lower"), ("strut_lower", "tie_rod_outer"),
                     ("lca_outer", "tie_rod_outer"), ("strut_lower", "wheel_center"),
                     ("lca_outer", "wheel_center")),
    body_members=MappingProxyType({"lca": _ARM_BODIES["lca"],
                                   "upright": (("lca_outer", "strut_lower"),)}),
    damper_body_end="damper_outer")   # the strut body is clamped to the upright

#: every suspension type by its file name (``type = "..."``)
SUSPENSION_TYPES: MappingProxyType = MappingProxyType({t.name: t for t in (
    _wishbone("double_wishbone", False, {"spring_outer": "lca", "arb_link_outer": "lca"}),
    MACPHERSON,
    _wishbone("pushrod", True, {"spring_outer": "rocker", "rod_outer": "lca",
                                "arb_link_outer": "rocker"}),
    _wishbone("pullrod", True, {"spring_outer": "rocker", "rod_outer": "uca",
                                "arb_link_outer": "rocker"}),
)})
