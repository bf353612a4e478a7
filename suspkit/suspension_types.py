"""The suspension templates: one description per type, as data.

A :class:`SuspensionType` is everything suspkit knows about a type (the
shape of Project Chrono's suspension templates): its hardpoint names
(required, optional, defaults, groups given all or none), the mechanism as an
ordered list of :class:`Joint`, :class:`Link` and :class:`Loop` elements
(bodies, joint kinds spherical / universal / revolute / prismatic, two-force
links, loop closures), which body carries each moving point, which bodies a
spring, damper or bar end may sit on, the wheel-carrying body, the steering
link, what the viewer draws and which points must lie where (the load-time
checks). The hardpoint reader (:mod:`suspkit.hardpoints`), the plausibility
checks, the linkage topology (:func:`suspkit.linkage.topology.build_topology`
walks :attr:`SuspensionType.elements`), the sweep columns, the importers and
the viewer scene read it; none of them branches on a type's name.

Adding a type is one entry in :data:`SUSPENSION_TYPES` (plus an example file,
its goldens and tests). Point names and frame: interface.md section 2 (ISO
8855, left corner, mm). Mechanism conventions:

- Every joint frame sits at its design position with the identity rotation
  (the neutral configuration is the design pose).
- ``revolute`` / ``prismatic`` axes: the unit line ``axis[0] -> axis[1]``
  (right-handed rotation / slide toward ``axis[1]``); the tokens
  :data:`RACK_AXIS_TOKEN` (+y, the rack of both sides) and
  :data:`BAR_AXIS_TOKEN` (the outboard y axis, +y on the left corner) for
  the rack and the anti-roll-bar arm.
- A :class:`Link` is a two-force link: a universal joint at its inner end whose
  two axes are perpendicular to the link (this fixes the link's spin about its
  own axis, so a spring, damper or bar end carried by the link has a defined
  position: such a link is an *arm body*), closed by a ball joint at its outer
  end on ``closes_on``; ``closes_on = None`` when a body is jointed at the outer
  end instead (the multilink's upright hangs from its ``lower_front_link``).
- A parent or carrier written ``"attach:<end>"`` is the body the corner's
  ``[attach] <end>`` names; ``"rack"`` is the steering rack of a steered corner
  and the chassis of an unsteered one.
- An element with ``when = "p"`` exists only where the corner has point ``p``
  (``when = "steered"``: only on a steered corner).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from types import MappingProxyType

Segment = tuple[str, str]

CHASSIS = "chassis"
RACK = "rack"
STEERED = "steered"
#: a revolute / prismatic axis given by a token instead of two points
RACK_AXIS_TOKEN = "+y"
BAR_AXIS_TOKEN = "outboard_y"
ATTACH_PREFIX = "attach:"


@dataclass(frozen=True)
class Member:
    """A straight member the viewer draws between two hardpoints; ``role``
    picks its size and colour (arm, link, steer, rod, arb)."""

    name: str
    start: str
    end: str
    role: str


@dataclass(frozen=True)
class Joint:
    """Body ``body`` jointed to ``parent`` at point ``at``: ``kind`` revolute or
    prismatic about/along ``axis`` (two points, or one axis token), spherical
    (no axis). Exists where ``when`` holds (module docstring)."""

    body: str
    parent: str
    kind: str
    at: str
    axis: tuple[str, ...] = ()
    when: str | None = None


@dataclass(frozen=True)
class Link:
    """A two-force link ``body`` from ``inner`` (universal joint on ``parent``,
    axes perpendicular to the link) to ``outer`` (ball joint on ``closes_on``,
    or None when a body hangs from the outer end)."""

    body: str
    parent: str
    inner: str
    outer: str
    closes_on: str | None
    when: str | None = None


@dataclass(frozen=True)
class Loop:
    """A ball-joint loop closure: point ``point`` of ``body_a`` coincides with
    the same point of ``body_b``."""

    point: str
    body_a: str
    body_b: str
    when: str | None = None


@dataclass(frozen=True)
class RollPlane:
    """One link plane of the textbook roll-center drawing: through the three
    ``points`` (an arm: pivot, pivot, ball joint), or with two points the plane
    through the second normal to the line first -> second (a strut top)."""

    points: tuple[str, ...]


@dataclass(frozen=True)
class SuspensionType:
    """One suspension template (module docstring).

    Points: ``required_points``, ``optional_points``, ``point_defaults`` ((point,
    copied from) pairs, in order, for points a file leaves out), ``groups``
    (point sets given all or none, with what they form). Mechanism:
    ``elements`` (walked in order), ``carried`` ((point, body) for every point
    not on the chassis), ``wheel_bodies`` (the first that exists carries the
    wheel), ``steering_link`` (the link removed for the steering axis),
    ``attach_bodies`` / ``default_attach`` (a default ``"attach:<end>"`` follows
    that end's body). Checks: ``distinct`` (a, b, what: a zero length),
    ``off_axis`` (p, a, b, what: no lever arm), ``outboard_of`` (point, pivots:
    not inboard of both), ``max_tilt_deg`` (a, b, limit, name, what: the line a -> b
    within limit deg of vertical). Columns: ``roll_planes`` (None: no textbook
    drawing, its column NaN), ``lbj_point`` (the point whose vertical travel
    ``spring_motion_ratio_lbj`` is per), ``angle_columns`` ((column, revolute
    body): its angle from design, deg). Viewer: ``members``, ``upright_outline``,
    ``body_members`` (where a bracket may hang), ``damper_body_end``.
    ``kingpin``: the two points a physical kingpin runs through (ball joints,
    strut top), None for a virtual one: the steering axis itself is always the
    twist definition (:func:`suspkit.linkage.motion.steering_axes`), equal to
    this line where it exists (to 1e-12), so the sweeps and the studies take
    this line there instead of computing it. ``chassis_points`` / ``upright_points``: kept
    for the independent reference solver. ``import_rule``: (point, "above" |
    "below", point, word, note): among types of the same points an importer
    picks this one where the SHARK TYPE text holds ``word``, else where the
    first point lies above / below the second (and says ``note``);
    ``import_nearest``: (end, bodies, also, note, words): an importer puts the
    end (and the ``also`` ends) on the body the TYPE text names (``words``:
    body -> text), else on the nearest of those bodies (saying ``note``).
    """

    name: str
    required_points: tuple[str, ...]
    optional_points: tuple[str, ...]
    point_defaults: tuple[Segment, ...]
    attach_bodies: tuple[str, ...]
    default_attach: MappingProxyType
    elements: tuple[Joint | Link | Loop, ...]
    carried: tuple[Segment, ...]
    chassis_points: tuple[str, ...]
    upright_points: tuple[str, ...]
    kingpin: Segment | None
    members: tuple[Member, ...]
    upright_outline: tuple[Segment, ...]
    body_members: MappingProxyType
    damper_body_end: str
    distinct: tuple[tuple[str, str, str], ...]
    off_axis: tuple[tuple[str, str, str, str], ...] = ()
    outboard_of: tuple[tuple[str, tuple[str, ...]], ...] = ()
    max_tilt_deg: tuple[tuple[str, str, float, str, str], ...] = ()
    groups: tuple[tuple[tuple[str, ...], str], ...] = ()
    roll_planes: tuple[RollPlane, RollPlane] | None = None
    lbj_point: str = "wheel_center"
    angle_columns: tuple[Segment, ...] = ()
    wheel_bodies: tuple[str, ...] = ("upright",)
    steering_link: str = "tie_rod"
    import_rule: tuple[str, str, str, str, str] | None = None
    import_nearest: tuple = field(default=())

    @property
    def steering_axis(self) -> Segment | None:
        """The physical kingpin's points (the name the reference solver reads)."""
        return self.kingpin

    @property
    def bodies(self) -> tuple[str, ...]:
        """Every body an element of this template may build (links included)."""
        return tuple(e.body for e in self.elements if not isinstance(e, Loop))

    @property
    def rocker(self) -> bool:
        """A rocker (bell crank) drives the spring: a body named ``rocker``."""
        return "rocker" in self.bodies

    @property
    def has_upper_arm(self) -> bool:
        """An upper wishbone (a body named ``uca``) guides the upright."""
        return "uca" in self.bodies

    @property
    def links(self) -> tuple[Link, ...]:
        return tuple(e for e in self.elements if isinstance(e, Link))

    def active(self, points, steered: bool) -> tuple[Joint | Link | Loop, ...]:
        """The elements that exist on a corner with ``points`` (names) and
        ``steered``, in order."""
        def holds(when: str | None) -> bool:
            return when is None or (steered if when == STEERED else when in points)

        return tuple(e for e in self.elements if holds(e.when))

    def built_bodies(self, points, steered: bool) -> tuple[str, ...]:
        """The bodies the active elements build, in order."""
        return tuple(e.body for e in self.active(points, steered) if not isinstance(e, Loop))

    def wheel_body(self, points, steered: bool) -> str:
        """The body that carries the wheel on such a corner."""
        built = self.built_bodies(points, steered)
        return next(b for b in self.wheel_bodies if b in built)

    def adjuster_places(self, points, steered: bool) -> dict[str, tuple[str, ...]]:
        """Where each setup-adjuster kind (:mod:`suspkit.adjusters`) acts on such
        a corner, read from its active elements: ``shim`` at a ball joint
        between an arm (a body on a revolute joint to the chassis) and the wheel
        carrier (a loop closure's point, or the carrier's spherical joint), then
        at those arms (the arm and its pivots moved); ``length`` at the two-force
        links; ``mount`` at a ball mount on the chassis (a spherical joint: a
        strut top); ``ride_height`` at the spring."""
        active = self.active(points, steered)
        wheel = self.wheel_body(points, steered)
        arms = {e.body for e in active
                if isinstance(e, Joint) and e.kind == "revolute" and e.parent == CHASSIS}
        balls, held = [], []
        for e in active:
            if isinstance(e, Loop) and e.body_a in arms and e.body_b == wheel:
                balls.append(e.point)
                held.append(e.body_a)
            elif (isinstance(e, Joint) and e.body == wheel and e.kind == "spherical"
                  and e.parent in arms):
                balls.append(e.at)
                held.append(e.parent)
        return {"shim": (*balls, *dict.fromkeys(held)),
                "length": tuple(e.body for e in active if isinstance(e, Link)),
                "mount": tuple(e.at for e in active if isinstance(e, Joint)
                               and e.kind == "spherical" and e.parent == CHASSIS),
                "ride_height": ("spring",)}


#: the rack end: on the rack of a steered corner, else fixed to the body
RACK_POINTS = ("tie_rod_inner",)
#: link ends that ``attach`` places on a moving body
ATTACH_KEYS = ("spring_outer", "damper_outer", "rod_outer", "arb_link_outer")
#: an anti-roll bar is optional on every type: all three points or none
ARB_POINTS = ("arb_link_outer", "arb_link_inner", "arb_pivot")
ARB_GROUP = (ARB_POINTS, "an anti-roll-bar link needs arb_link_outer, arb_link_inner and "
             "arb_pivot")

_LOWER = ("lca_front", "lca_rear", "lca_outer")
_UPPER = ("uca_front", "uca_rear", "uca_outer")
_STEER = ("tie_rod_inner", "tie_rod_outer")
_SPRING = ("spring_inner", "spring_outer")
_ROCKER = ("rod_outer", "rod_inner", "rocker_pivot", "rocker_axis")
_STRUT = ("strut_top", "strut_lower")
#: optional on every type: the damper ends (default: the spring's) and an anti-roll bar
COMMON_OPTIONAL_POINTS = ("damper_inner", "damper_outer") + ARB_POINTS
_DAMPER_DEFAULTS = (("damper_inner", "spring_inner"), ("damper_outer", "spring_outer"))

# -- mechanism pieces every type shares ---------------------------------------
#: the steering rack (steered corners) and the tie rod / toe link to the upright
_RACK = Joint(RACK, CHASSIS, "prismatic", "tie_rod_inner", (RACK_AXIS_TOKEN,), when=STEERED)
_TIE_ROD_LINK = Link("tie_rod", RACK, "tie_rod_inner", "tie_rod_outer", "upright",
                     when="tie_rod_outer")
_STEERING = (_RACK, _TIE_ROD_LINK)
#: the anti-roll-bar arm on the body (about the outboard y axis) and its drop link
_BAR = (Joint("arb_arm", CHASSIS, "revolute", "arb_pivot", (BAR_AXIS_TOKEN,), when="arb_pivot"),
        Link("arb_link", "attach:arb_link_outer", "arb_link_outer", "arb_link_inner",
             "arb_arm", when="arb_pivot"))
_BAR_CARRIED = (("arb_link_outer", "attach:arb_link_outer"), ("arb_link_inner", "arb_arm"))
_SPRING_CARRIED = (("spring_outer", "attach:spring_outer"),
                   ("damper_outer", "attach:damper_outer"), ("tie_rod_inner", RACK))

# -- checks every type shares ---------------------------------------------------
_DISTINCT_COMMON = (
    ("spring_inner", "spring_outer", "spring"),
    ("damper_inner", "damper_outer", "damper"),
)
_DISTINCT_BAR = (
    ("arb_link_inner", "arb_link_outer", "anti-roll-bar link"),
    ("arb_pivot", "arb_link_inner", "anti-roll-bar lever arm"),
)
_TIE_ROD_DISTINCT = ("tie_rod_inner", "tie_rod_outer", "tie rod")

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
_LCA = Joint("lca", CHASSIS, "revolute", "lca_rear", ("lca_rear", "lca_front"))
_LOWER_CHECKS = (("lca_front", "lca_rear", "lower arm pivot axis"),)
_LCA_OFF_AXIS = ("lca_outer", "lca_front", "lca_rear", "lower arm")
_LCA_OUTBOARD = ("lca_outer", ("lca_front", "lca_rear"))
_ROCKER_ELEMENTS = (Joint("rocker", CHASSIS, "revolute", "rocker_pivot",
                          ("rocker_pivot", "rocker_axis")),
                    Link("rod", "attach:rod_outer", "rod_outer", "rod_inner", "rocker"))
_NEAREST_ARM = ("lca", "uca")
_ARM_WORDS = MappingProxyType({"lca": "lower wishbone", "uca": "upper wishbone"})


def _wishbone(name: str, rocker: bool, default_attach: dict,
              import_rule: tuple[str, str, str, str, str] | None = None) -> SuspensionType:
    """A double-wishbone family member: upper and lower arm, optionally a
    push/pull rod and rocker driving the spring."""
    elements = (_LCA, Joint("uca", CHASSIS, "revolute", "uca_rear", ("uca_rear", "uca_front")),
                Joint("upright", "lca", "spherical", "lca_outer"),
                Loop("uca_outer", "uca", "upright"), *_STEERING,
                *(_ROCKER_ELEMENTS if rocker else ()), *_BAR)
    upright = ("lca_outer", "uca_outer", "tie_rod_outer")
    carried = tuple((p, "upright") for p in upright) + _SPRING_CARRIED + (
        (("rod_outer", "attach:rod_outer"), ("rod_inner", "rocker")) if rocker else ()
    ) + _BAR_CARRIED
    rod_checks = (("rod_inner", "rod_outer", "push/pull rod"),
                  ("rocker_pivot", "rocker_axis", "rocker pivot axis")) if rocker else ()
    nearest = (("rod_outer", _NEAREST_ARM, (), "Rod outer end put on the {body} (nearest arm).",
                {}),) if rocker else (
        ("spring_outer", _NEAREST_ARM, ("damper_outer",),
         "Spring/damper lower end put on the {body} (nearest arm).", _ARM_WORDS),)
    return SuspensionType(
        name=name,
        required_points=_LOWER + _UPPER + _STEER + _SPRING + (_ROCKER if rocker else ()),
        optional_points=COMMON_OPTIONAL_POINTS, point_defaults=_DAMPER_DEFAULTS,
        attach_bodies=("lca", "uca", "upright") + (("rocker",) if rocker else ()),
        default_attach=MappingProxyType(default_attach), elements=elements, carried=carried,
        chassis_points=_WISHBONE_CHASSIS + (("rocker_pivot", "rocker_axis") if rocker else ()),
        upright_points=upright, kingpin=("lca_outer", "uca_outer"),
        members=_LOWER_ARM + _UPPER_ARM + _TIE_ROD + (_ROD_AND_ROCKER if rocker else ()) + _ARB,
        upright_outline=_WISHBONE_OUTLINE,
        body_members=MappingProxyType({**_ARM_BODIES, "upright": (("lca_outer", "uca_outer"),),
                                       **(_ROCKER_BODY if rocker else {})}),
        damper_body_end="damper_inner",
        distinct=(*_LOWER_CHECKS, ("uca_front", "uca_rear", "upper arm pivot axis"),
                  ("lca_outer", "uca_outer", "steering axis (ball joints)"), _TIE_ROD_DISTINCT,
                  *_DISTINCT_COMMON, *rod_checks, *_DISTINCT_BAR),
        off_axis=(_LCA_OFF_AXIS, ("uca_outer", "uca_front", "uca_rear", "upper arm"),
                  *((("rod_inner", "rocker_pivot", "rocker_axis", "rocker arm to the rod"),)
                    if rocker else ()),
                  ("tie_rod_outer", "lca_outer", "uca_outer",
                   "steering arm (steering is unconstrained)")),
        outboard_of=(_LCA_OUTBOARD, ("uca_outer", ("uca_front", "uca_rear"))),
        groups=(ARB_GROUP,),
        roll_planes=(RollPlane(_LOWER), RollPlane(_UPPER)), lbj_point="lca_outer",
        angle_columns=(("rocker_deg", "rocker"),) if rocker else (),
        import_rule=import_rule, import_nearest=nearest)


MACPHERSON = SuspensionType(
    name="macpherson",
    required_points=_LOWER + _STEER + _STRUT,
    optional_points=COMMON_OPTIONAL_POINTS + _SPRING,
    point_defaults=(("spring_inner", "strut_top"), ("spring_outer", "strut_lower"),
                    *_DAMPER_DEFAULTS),
    attach_bodies=("lca", "upright"),
    default_attach=MappingProxyType({"spring_outer": "upright", "arb_link_outer": "lca"}),
    elements=(_LCA, Joint("strut_mount", CHASSIS, "spherical", "strut_top"),
              Joint("upright", "strut_mount", "prismatic", "strut_top",
                    ("strut_lower", "strut_top")),
              Loop("lca_outer", "lca", "upright"), *_STEERING, *_BAR),
    carried=(("lca_outer", "upright"), ("tie_rod_outer", "upright"), ("strut_lower", "upright"),
             *_SPRING_CARRIED, *_BAR_CARRIED),
    chassis_points=("lca_front", "lca_rear", "strut_top", "spring_inner", "damper_inner",
                    "arb_pivot"),
    upright_points=("lca_outer", "strut_lower", "tie_rod_outer"),
    kingpin=("lca_outer", "strut_top"),
    members=_LOWER_ARM + _TIE_ROD + _ARB,
    upright_outline=(("lca_outer", "strut_lower"), ("strut_lower", "tie_rod_outer"),
                     ("lca_outer", "tie_rod_outer"), ("strut_lower", "wheel_center"),
                     ("lca_outer", "wheel_center")),
    body_members=MappingProxyType({"lca": _ARM_BODIES["lca"],
                                   "upright": (("lca_outer", "strut_lower"),)}),
    damper_body_end="damper_outer",   # the strut body is clamped to the upright
    distinct=(*_LOWER_CHECKS, ("lca_outer", "strut_top", "steering axis (strut top to ball joint)"),
              _TIE_ROD_DISTINCT, *_DISTINCT_COMMON, ("strut_top", "strut_lower", "strut axis"),
              *_DISTINCT_BAR),
    off_axis=(_LCA_OFF_AXIS, ("tie_rod_outer", "lca_outer", "strut_top",
                              "steering arm (steering is unconstrained)")),
    outboard_of=(_LCA_OUTBOARD,),
    max_tilt_deg=(("strut_lower", "strut_top", 45.0, "strut axis", "not a McPherson strut"),),
    groups=(ARB_GROUP,),
    roll_planes=(RollPlane(_LOWER), RollPlane(_STRUT[::-1])), lbj_point="lca_outer")


# -- multilink: the upright held by five two-force links ------------------------
#: the four guide links of a multilink, then its steering tie rod / toe link
MULTILINK_LINKS = ("upper_front_link", "upper_rear_link", "lower_front_link",
                   "lower_rear_link")
_ML_ALL = MULTILINK_LINKS + ("tie_rod",)
_ML_POINTS = tuple(f"{link}_{end}" for link in _ML_ALL for end in ("inner", "outer"))
#: the link the upright hangs from (a spherical joint at its outer end)
_ML_CARRIER = "lower_front_link"


def _multilink_elements() -> tuple:
    carrier = Link(_ML_CARRIER, CHASSIS, f"{_ML_CARRIER}_inner", f"{_ML_CARRIER}_outer", None)
    closing = tuple(Link(link, CHASSIS, f"{link}_inner", f"{link}_outer", "upright")
                    for link in MULTILINK_LINKS if link != _ML_CARRIER)
    return (carrier, Joint("upright", _ML_CARRIER, "spherical", f"{_ML_CARRIER}_outer"),
            *closing, *_STEERING, *_BAR)


MULTILINK = SuspensionType(
    name="multilink",
    required_points=_ML_POINTS + _SPRING,
    optional_points=COMMON_OPTIONAL_POINTS, point_defaults=_DAMPER_DEFAULTS,
    attach_bodies=("upright",) + MULTILINK_LINKS,
    default_attach=MappingProxyType({"spring_outer": "lower_rear_link",
                                     "arb_link_outer": "attach:spring_outer"}),
    elements=_multilink_elements(),
    carried=tuple((f"{link}_outer", "upright") for link in _ML_ALL) + _SPRING_CARRIED
    + _BAR_CARRIED,
    chassis_points=tuple(f"{link}_inner" for link in MULTILINK_LINKS)
    + ("spring_inner", "damper_inner", "arb_pivot"),
    upright_points=tuple(f"{link}_outer" for link in _ML_ALL),
    kingpin=None,
    members=tuple(Member(link, f"{link}_inner", f"{link}_outer",
                         "steer" if link == "tie_rod" else "arm") for link in _ML_ALL) + _ARB,
    upright_outline=(("upper_front_link_outer", "upper_rear_link_outer"),
                     ("lower_front_link_outer", "lower_rear_link_outer"),
                     ("upper_front_link_outer", "lower_front_link_outer"),
                     ("upper_rear_link_outer", "lower_rear_link_outer"),
                     ("lower_rear_link_outer", "tie_rod_outer"),
                     ("upper_front_link_outer", "wheel_center"),
                     ("lower_front_link_outer", "wheel_center")),
    body_members=MappingProxyType({
        **{link: ((f"{link}_inner", f"{link}_outer"),) for link in MULTILINK_LINKS},
        "upright": (("lower_front_link_outer", "upper_front_link_outer"),
                    ("lower_rear_link_outer", "upper_rear_link_outer"))}),
    damper_body_end="damper_inner",
    distinct=(*((f"{link}_inner", f"{link}_outer", f"{link.replace('_', ' ')}")
                for link in _ML_ALL), *_DISTINCT_COMMON, *_DISTINCT_BAR),
    outboard_of=tuple((f"{link}_outer", (f"{link}_inner",)) for link in MULTILINK_LINKS),
    groups=(ARB_GROUP,), lbj_point="lower_rear_link_outer")


# -- trailing arm: the wheel carrier on one arm about one chassis pivot axis ----
_TOE_LINK = ("toe_hinge_lower", "toe_hinge_upper", "tie_rod_inner", "tie_rod_outer")
_ARM_PIVOTS = ("arm_pivot_inner", "arm_pivot_outer")

TRAILING_ARM = SuspensionType(
    name="trailing_arm",
    required_points=_ARM_PIVOTS + _SPRING,
    optional_points=_TOE_LINK + COMMON_OPTIONAL_POINTS, point_defaults=_DAMPER_DEFAULTS,
    attach_bodies=("arm", "upright"),
    default_attach=MappingProxyType({"spring_outer": "arm", "arb_link_outer": "arm"}),
    elements=(Joint("arm", CHASSIS, "revolute", "arm_pivot_inner", _ARM_PIVOTS),
              Joint("upright", "arm", "revolute", "toe_hinge_lower",
                    ("toe_hinge_lower", "toe_hinge_upper"), when="toe_hinge_lower"),
              *_STEERING, *_BAR),
    carried=(("toe_hinge_lower", "arm"), ("toe_hinge_upper", "arm"),
             ("tie_rod_outer", "upright"), *_SPRING_CARRIED, *_BAR_CARRIED),
    chassis_points=_ARM_PIVOTS + ("spring_inner", "damper_inner", "arb_pivot"),
    upright_points=("toe_hinge_lower", "toe_hinge_upper", "tie_rod_outer"),
    kingpin=None,
    members=(Member("arm_inner", "arm_pivot_inner", "wheel_center", "arm"),
             Member("arm_outer", "arm_pivot_outer", "wheel_center", "arm"),
             *_TIE_ROD, *_ARB),
    upright_outline=(("toe_hinge_lower", "toe_hinge_upper"),
                     ("toe_hinge_upper", "tie_rod_outer"),
                     ("toe_hinge_lower", "tie_rod_outer"),
                     ("toe_hinge_lower", "wheel_center"),
                     ("toe_hinge_upper", "wheel_center")),
    body_members=MappingProxyType({"arm": (("arm_pivot_inner", "wheel_center"),
                                           ("arm_pivot_outer", "wheel_center")),
                                   "upright": (("toe_hinge_lower", "toe_hinge_upper"),)}),
    damper_body_end="damper_inner",
    distinct=(("arm_pivot_inner", "arm_pivot_outer", "arm pivot axis"),
              ("toe_hinge_lower", "toe_hinge_upper", "toe hinge axis"), _TIE_ROD_DISTINCT,
              *_DISTINCT_COMMON, *_DISTINCT_BAR),
    off_axis=(("tie_rod_outer", "toe_hinge_lower", "toe_hinge_upper",
               "toe arm (toe is unconstrained)"),),
    outboard_of=(("wheel_center", _ARM_PIVOTS),),
    groups=((_TOE_LINK, "a toe link needs toe_hinge_lower, toe_hinge_upper, tie_rod_inner "
             "and tie_rod_outer"), ARB_GROUP),
    wheel_bodies=("upright", "arm"))


#: every suspension type by its file name (``type = "..."``)
SUSPENSION_TYPES: MappingProxyType = MappingProxyType({t.name: t for t in (
    _wishbone("double_wishbone", False, {"spring_outer": "lca", "arb_link_outer": "lca"}),
    MACPHERSON,
    _wishbone("pushrod", True, {"spring_outer": "rocker", "rod_outer": "lca",
                                "arb_link_outer": "rocker"},
              ("rod_inner", "above", "rod_outer", "push",
               "Type pushrod: the rod runs up to the rocker.")),
    _wishbone("pullrod", True, {"spring_outer": "rocker", "rod_outer": "uca",
                                "arb_link_outer": "rocker"},
              ("rod_inner", "below", "rod_outer", "pull",
               "Type pullrod: the rod runs down to the rocker.")),
    MULTILINK,
    TRAILING_ARM,
)})
