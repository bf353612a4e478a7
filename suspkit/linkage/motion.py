"""The one result of a corner solve: a :class:`Motion` (arrays over N solved
states) and its rows, :class:`State`.

A motion holds, per state, the inputs (wheel travel, rack), the configuration
q and its exact tangents dq/d(travel), dq/d(rack), the world position of every
hardpoint (mm), its velocity per mm of wheel travel and per mm of rack (mm/mm),
the angular velocity of each moving body per mm of travel and of rack (rad/mm),
the wheel spin axis, the contact point, the revolute joint angles, the closure
residual and the Newton iterations, and the steering axis (computed on first
use from the states' Jacobians, :func:`steering_axes`). ISO vehicle frame,
body fixed, mm. The key ``"upright"`` of the angular-velocity dictionaries is
the wheel-carrying body (the arm of a trailing arm without a toe link).

A motion is also a warm start: ``Linkage.solve_path(..., start=motion)``
continues from its last state with the predictor history it ended with, and
``start=motion[i]`` from state i alone. This module imports no solver.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace
from functools import cached_property

import numpy as np

from suspkit.jet import Jet, value_of
from suspkit.linkage import backend, kernel
from suspkit.linkage.topology import CHASSIS
from suspkit.vector import norm

#: (x, y, z) -> (x, -y, z) for positions and velocities (a polar vector).
_MIRROR = np.array([1.0, -1.0, 1.0])
#: the same reflection applied to an angular velocity (an axial vector).
_MIRROR_AXIAL = np.array([-1.0, 1.0, -1.0])
#: a twist (linear part first) scaled as the kernel's zero_pitch_axis does
_TWIST_SCALE = np.array([*(3 * [1.0 / kernel.TWIST_SCALE_MM]), 1.0, 1.0, 1.0])


@dataclass(frozen=True, eq=False)
class Continuation:
    """Where a path ended, for the next solve to continue from it: the last
    configuration and its inputs (mm), its exact tangent (nv, 2), and the
    predictor history ((q, input step that reached it), up to two, newest
    first) with the input step that reached the last state."""

    q: np.ndarray
    travel_mm: float
    rack_mm: float
    tangent: np.ndarray
    history: tuple = ()
    step_taken: tuple[float, float] = (0.0, 0.0)


@dataclass(frozen=True, eq=False)
class SteeringSystem:
    """What the steering axis of N states is computed from. ``twists`` (2, N, 6):
    the wheel carrier's twist per mm of travel and per mm of rack (linear part
    first: the velocity of the point at the world origin, mm/mm; then the
    angular velocity, rad/mm); numbers, or Jets (:mod:`suspkit.jet`, the
    studies' derivatives: the axis is then a Jet too). ``has_rack``: the second
    twist is given (a rack's, or a Jet motion's); else it is one linear solve
    per state (:func:`suspkit.linkage.kernel.steering_link_twist`, its twist per
    mm of steering-link length), from (None where not needed): ``jacobian``
    (N, 6, nv) the world joint
    Jacobian, every loop closure as ``loop_masks`` (L, nv: +1 on the joints
    moving the loop's first body, -1 on those moving its second) and
    ``loop_points`` (L, N, 3) mm, ``steering_loop`` the steering link's loop
    index, ``steering_inner`` (N, 3) its inner end, ``wheel_mask`` (nv,) the
    joints moving the wheel carrier, ``wheel_center`` (N, 3) mm.
    ``has_steering_link`` False: no steering axis (NaN). ``flip`` (3,) mirrors
    the result (a mirrored motion)."""

    twists: np.ndarray
    has_steering_link: bool
    has_rack: bool
    jacobian: np.ndarray | None = None
    loop_masks: np.ndarray | None = None
    loop_points: np.ndarray | None = None
    steering_loop: int = -1
    steering_inner: np.ndarray | None = None
    wheel_mask: np.ndarray | None = None
    wheel_center: np.ndarray | None = None
    flip: np.ndarray = field(default_factory=lambda: np.ones(3))

    @staticmethod
    def joined(systems: list[SteeringSystem]) -> SteeringSystem:
        """The systems of consecutive states of one linkage, as one."""
        first = systems[0]
        joined = replace(first, twists=np.concatenate([s.twists for s in systems], axis=1))
        if first.jacobian is None:
            return joined
        return replace(
            joined, jacobian=np.concatenate([s.jacobian for s in systems]),
            loop_points=np.concatenate([s.loop_points for s in systems], axis=1),
            steering_inner=np.concatenate([s.steering_inner for s in systems]),
            wheel_center=np.concatenate([s.wheel_center for s in systems]))


def steering_axes(system: SteeringSystem) -> tuple[np.ndarray, np.ndarray]:
    """The steering axis of each state: (point, unit direction) (N, 3) each, ISO
    frame, mm; the point is the axis' point nearest the world origin, the
    direction points up (+z). NaN where there is none. Jets (with their exact
    derivatives) when the system's twists are Jets.

    Definition (docs/architecture.md, "The steering axis"): with the steering
    link (tie rod / toe link) removed, the upright may move relative to the
    body with the twists of a 2-system, spanned here by two exact tangents: its
    twist per mm of travel and per mm of rack (or, without a rack, per mm of
    steering-link length; both keep every other loop closed). Its zero-pitch
    members are (in general) two lines; the steering axis is the one whose
    direction is nearest the body z axis (the other is the bump rotation).
    Where every member has zero pitch (two intersecting lines) it is the line
    of the pencil nearest z; where the bump is a pure translation (parallel
    equal arms) the members are parallel lines and the one taken is the axis of
    the second tangent's twist (:func:`suspkit.linkage.kernel.zero_pitch_axis`,
    compiled with the solver's kernel). For ball joints this is the line
    through them, for a McPherson the line lower ball joint -> strut top, for
    links meeting in pairs the line through the two virtual ball joints.
    """
    n = system.twists.shape[1]
    if not system.has_steering_link:
        nan = np.full((n, 3), np.nan)
        return nan, nan.copy()
    code = backend.kernel()
    twists = value_of(system.twists)
    if system.has_rack:
        second = twists[1]
    else:
        second = np.empty((n, 6))
        code.steering_link_twist(system.jacobian, system.loop_masks, system.loop_points,
                                 system.steering_loop, system.steering_inner,
                                 system.wheel_mask, system.wheel_center, second)
    point, direction = np.empty((n, 3)), np.empty((n, 3))
    member, branch = np.empty((n, 2)), np.empty(n, dtype=np.int64)
    code.zero_pitch_axis(np.ascontiguousarray(twists[0]), second, system.flip, point,
                         direction, member, branch)
    if isinstance(system.twists, Jet):
        return _member_axis(system.twists[0], system.twists[1], member, branch, system.flip)
    return point, direction


def _unit_scaled(twist: Jet) -> Jet:
    """:func:`suspkit.linkage.kernel._unit_scaled` of (N, 6) twists, on Jets."""
    scaled = twist * _TWIST_SCALE
    return scaled / np.linalg.norm(scaled, axis=1, keepdims=True)


def _member_axis(first: Jet, second: Jet, member: np.ndarray, branch: np.ndarray,
                 flip: np.ndarray) -> tuple[Jet, Jet]:
    """The steering axis (point, direction) (N, 3) as Jets: the member
    a b1 + b b2 of the unit scaled twists that
    :func:`~suspkit.linkage.kernel.zero_pitch_axis` chose (``member`` (a, b),
    ``branch``), with the derivative of that choice. A root of the pitch form
    moves to stay a root: its angle s off (a, b) has ds = -dQ / (dQ/ds), Q the
    pitch form w.v of the member (the implicit function theorem); a pencil's
    member nearest z is G^-1 (w1z, w2z), differentiated as it stands; a
    pencil's rotating basis twist is that twist."""
    b1, b2 = _unit_scaled(first), _unit_scaled(second)
    w1, v1, w2, v2 = b1[:, 3:], b1[:, :3], b2[:, 3:], b2[:, :3]
    a0, c0 = member[:, :1], member[:, 1:]
    w, v = a0 * w1 + c0 * w2, a0 * v1 + c0 * v2
    turn_w, turn_v = a0 * w2.v - c0 * w1.v, a0 * v2.v - c0 * v1.v    # d/ds of (w, v)
    q = np.sum(w * v, axis=1)
    q_s = np.sum(turn_w * v.v + w.v * turn_v, axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        s = Jet(np.zeros(len(q_s)), -q.d / q_s[:, None])
    g11, g22, g12 = (np.sum(x * y, axis=1) for x, y in ((w1, w1), (w2, w2), (w1, w2)))
    pencil_a, pencil_b = g22 * w1[:, 2] - g12 * w2[:, 2], g11 * w2[:, 2] - g12 * w1[:, 2]
    root, pencil = branch == kernel.ROOT, branch == kernel.PENCIL_MEMBER
    a = np.where(root, a0[:, 0] - s * c0[:, 0], np.where(pencil, pencil_a, a0[:, 0]))
    b = np.where(root, c0[:, 0] + s * a0[:, 0], np.where(pencil, pencil_b, c0[:, 0]))
    w = a[:, None] * w1 + b[:, None] * w2
    v = (a[:, None] * v1 + b[:, None] * v2) * kernel.TWIST_SCALE_MM
    ww = np.sum(w * w, axis=1)
    up = np.where(w.v[:, 2] >= 0.0, 1.0, -1.0)
    direction = w * (up / np.sqrt(ww))[:, None]
    point = np.cross(w, v) / ww[:, None]
    return point * flip, direction * flip


@dataclass(frozen=True, eq=False)
class State:
    """One solved state of a corner: positions (mm) of every hardpoint plus
    "wheel_center" and "contact", their velocities per mm of travel, the
    bodies' angular velocities per mm of travel (rad/mm), the unit outboard
    spin axis and the closure residual (mm). ``q`` / ``tangent`` are the
    configuration and its exact tangent (None for a mirrored state, which no
    linkage solved). ``steering_axis_mm``: (point, unit upward direction) of
    the steering axis (:func:`steering_axes`), None where not computed."""

    travel_mm: float
    rack_mm: float
    points_mm: dict[str, np.ndarray]
    velocity_per_travel: dict[str, np.ndarray]
    omega_per_travel: dict[str, np.ndarray]
    spin_axis: np.ndarray
    closure_residual_mm: float
    q: np.ndarray | None = None
    tangent: np.ndarray | None = None
    steering_axis_mm: tuple[np.ndarray, np.ndarray] | None = None

    @property
    def continuation(self) -> Continuation | None:
        """This state as a warm start (no predictor history)."""
        if self.q is None:
            return None
        return Continuation(self.q, self.travel_mm, self.rack_mm, self.tangent)


@dataclass(frozen=True, eq=False)
class Motion:
    """Arrays over N solved states of one corner (ISO frame, mm, rad); see the
    module docstring. ``q`` (N, nq) and ``tangent`` (N, nv, 2) are None and
    ``continuation`` is None for a mirrored motion (:meth:`mirrored`).
    ``steering``: what :attr:`steering_axis_mm` is computed from (Jets for a
    motion of Jets; None where no steering axis is computed: a Jet motion
    whose template names a physical kingpin)."""

    travel_mm: np.ndarray
    rack_mm: np.ndarray
    points_mm: dict[str, np.ndarray]            # name -> (N, 3)
    velocity_per_travel: dict[str, np.ndarray]  # name -> (N, 3) mm/mm
    velocity_per_rack: dict[str, np.ndarray]    # name -> (N, 3) mm/mm
    omega_per_travel: dict[str, np.ndarray]     # body -> (N, 3) rad/mm
    omega_per_rack: dict[str, np.ndarray]       # body -> (N, 3) rad/mm
    spin_axis: np.ndarray                       # (N, 3) unit, outboard
    joint_angle_rad: dict[str, np.ndarray]      # revolute body -> (N,) rotation from design
    residual_mm: np.ndarray
    iterations: np.ndarray
    y_sign: float
    q: np.ndarray | None = None
    tangent: np.ndarray | None = None
    continuation: Continuation | None = None
    #: the arrays whose rows the dictionaries' first entries are, for a mirror in
    #: three products: positions (M, N, 3), velocities per travel and rack
    #: (2, M, N, 3), angular velocities per travel and rack (2, B, N, 3); None
    #: when the dictionaries hold separate arrays
    stacked: tuple[np.ndarray, np.ndarray, np.ndarray] | None = field(default=None, repr=False)
    steering: SteeringSystem | None = field(default=None, repr=False)

    @cached_property
    def steering_axis_mm(self) -> tuple[np.ndarray, np.ndarray] | None:
        """(point, unit upward direction) (N, 3) of the steering axis of each
        state (:func:`steering_axes`), None without a :attr:`steering` system."""
        return None if self.steering is None else steering_axes(self.steering)

    def __len__(self) -> int:
        return len(self.travel_mm)

    def __getitem__(self, i: int) -> State:
        """Row ``i`` as a :class:`State` (copies)."""
        return State(
            travel_mm=float(self.travel_mm[i]), rack_mm=float(self.rack_mm[i]),
            points_mm={k: v[i].copy() for k, v in self.points_mm.items()},
            velocity_per_travel={k: v[i].copy() for k, v in self.velocity_per_travel.items()},
            omega_per_travel={k: v[i].copy() for k, v in self.omega_per_travel.items()},
            spin_axis=self.spin_axis[i].copy(), closure_residual_mm=float(self.residual_mm[i]),
            q=None if self.q is None else self.q[i].copy(),
            tangent=None if self.tangent is None else self.tangent[i].copy(),
            steering_axis_mm=None if self.steering is None else tuple(
                a[i].copy() for a in self.steering_axis_mm))

    def __iter__(self):
        return (self[i] for i in range(len(self)))

    def mirrored(self) -> Motion:
        """The mirror image (y -> -y) of this motion: the motion of the mirrored
        corner at the same inputs (exact for a mirror-symmetric axle at rack 0).
        Revolute angles change sign (a mirrored axis turns the other way); it
        carries no configuration, so it is no warm start."""
        stacked, rows = None, ((),) * 5
        if self.stacked is not None:
            position, velocity, omega = self.stacked
            stacked = position * _MIRROR, velocity * _MIRROR, omega * _MIRROR_AXIAL
            rows = (stacked[0], stacked[1][0], stacked[1][1], stacked[2][0], stacked[2][1])

        def mirror(d: dict, rows, factor: np.ndarray) -> dict:
            # the first len(rows) entries from the mirrored stack, the rest one by one
            keys = list(d)
            out = dict(zip(keys, rows, strict=False))
            out.update((k, d[k] * factor) for k in keys[len(rows):])
            return out

        dicts = (self.points_mm, self.velocity_per_travel, self.velocity_per_rack,
                 self.omega_per_travel, self.omega_per_rack)
        factors = (_MIRROR, _MIRROR, _MIRROR, _MIRROR_AXIAL, _MIRROR_AXIAL)
        points, vel_t, vel_r, omega_t, omega_r = (
            mirror(d, r, f) for d, r, f in zip(dicts, rows, factors, strict=True))
        return replace(
            self, points_mm=points, velocity_per_travel=vel_t, velocity_per_rack=vel_r,
            omega_per_travel=omega_t, omega_per_rack=omega_r, spin_axis=self.spin_axis * _MIRROR,
            joint_angle_rad={k: -v for k, v in self.joint_angle_rad.items()},
            y_sign=-self.y_sign, q=None, tangent=None, continuation=None, stacked=stacked,
            steering=None if self.steering is None else replace(
                self.steering, flip=self.steering.flip * _MIRROR))


def concatenate(motions: list[Motion]) -> Motion:
    """Join motions of the same corner in order (arrays and dicts of arrays
    concatenated along the state axis; the last one's continuation)."""
    joined = {}
    for f in fields(Motion):
        values = [getattr(m, f.name) for m in motions]
        first = values[0]
        if f.name == "continuation":
            joined[f.name] = values[-1]
        elif f.name == "stacked":
            joined[f.name] = None
        elif f.name == "steering":
            joined[f.name] = (None if any(v is None for v in values)
                              else SteeringSystem.joined(values))
        elif isinstance(first, dict):
            joined[f.name] = {k: np.concatenate([v[k] for v in values]) for k in first}
        elif isinstance(first, np.ndarray):
            joined[f.name] = np.concatenate(values)
        else:
            joined[f.name] = first
    return Motion(**joined)


@dataclass(frozen=True, eq=False)
class PointLayout:
    """Where a linkage's named points ride: ``names`` (the corner's points, then
    "wheel_center"), ``body`` (M,) each one's index into the linkage's moving
    bodies (B, one past the last, for the chassis), ``local_mm`` (M, 3) each
    point relative to its body's joint origin at design (a chassis point: the
    point itself), ``support`` (B, nv) 1.0 where a joint moves the body,
    ``upright`` the wheel-carrying body's index, ``revolute`` (body, q index)
    of the revolute joints, and for the steering axis (:class:`SteeringSystem`)
    the loops (``loops`` their points, ``loop_masks`` (L, nv)), ``wheel_mask``
    (nv,), the steering link's loop index (``steering_loop``, -1: none) and inner
    point, and whether a rack drives it."""

    names: tuple[str, ...]
    body: np.ndarray
    local_mm: np.ndarray
    support: np.ndarray
    upright: int
    revolute: tuple[tuple[str, int], ...]
    loops: tuple[str, ...] = ()
    loop_masks: np.ndarray | None = None
    wheel_mask: np.ndarray | None = None
    steering_loop: int = -1
    steering_inner: str | None = None
    has_rack: bool = False


def point_layout(linkage, previous: PointLayout | None = None) -> PointLayout:
    """The :class:`PointLayout` of ``linkage`` (a
    :class:`~suspkit.linkage.solver.Linkage`) for its current corner; with the
    ``previous`` layout of the same structure only the local offsets are new."""
    corner, pl, bodies = linkage.corner, linkage.numbers, linkage.bodies
    if previous is None:
        topology = linkage.topology
        wheel = topology.wheel_body
        names = (*corner.points, "wheel_center")
        carriers = [linkage.point_body(name) for name in corner.points] + [wheel]
        index = {body: k for k, body in enumerate(bodies)}
        index[CHASSIS] = len(bodies)
        loops = topology.loops
        masks = np.array([pl.support_mask[lp.body_a].astype(float)
                          - pl.support_mask[lp.body_b] for lp in loops]).reshape(
            len(loops), pl.nv)
        steering = [k for k, lp in enumerate(loops) if lp.point == topology.steering_loop]
        inner = next((link.inner for link in topology.links
                      if link.outer == topology.steering_loop), None)
        previous = PointLayout(
            names=names, body=np.array([index[body] for body in carriers]), local_mm=None,
            support=np.array([pl.support_mask[body] for body in bodies], dtype=float),
            upright=index[wheel],
            revolute=tuple((spec.body, pl.idx_q[pl.joint_id[spec.body] - 1])
                           for spec in topology.joints if spec.kind == "revolute"),
            loops=tuple(lp.point for lp in loops), loop_masks=masks,
            wheel_mask=pl.support_mask[wheel].astype(float),
            steering_loop=steering[0] if steering else -1, steering_inner=inner,
            has_rack=topology.rack_body is not None)
    origin = np.array([*(pl.origin_mm[body] for body in bodies), pl.origin_mm[CHASSIS]],
                      dtype=float)
    positions = [corner.points[name] for name in previous.names[:-1]]
    positions.append(corner.wheel_center_mm)
    return replace(previous, local_mm=np.array(positions, dtype=float) - origin[previous.body])


def evaluate_motion(linkage, travel: np.ndarray, rack: np.ndarray, q: np.ndarray,
                    rotations: np.ndarray, translations: np.ndarray, jacobian: np.ndarray,
                    tangent: np.ndarray, residual: np.ndarray, iterations: np.ndarray,
                    continuation: Continuation) -> Motion:
    """The motion of ``linkage`` (a :class:`~suspkit.linkage.solver.Linkage`)
    from its solver's raw arrays over N states: ``rotations`` (N, B + 1, 3, 3)
    and ``translations`` (N, B + 1, 3) world placements of ``linkage.bodies``
    (mm) and, last, the chassis (identity), ``jacobian`` (N, 6, nv) world joint
    Jacobian (linear rows first), ``tangent`` (N, nv, 2) exact [dq/dtravel,
    dq/drack] per mm. Every point of every body in one compiled pass
    (:func:`~suspkit.linkage.kernel.body_points`; the dictionaries hold views
    of its arrays)."""
    corner = linkage.corner
    layout: PointLayout = linkage.layout
    n, bodies, m = len(travel), len(linkage.bodies), len(layout.names)
    twists = np.empty((2, bodies, n, 6))      # per mm of travel and of rack, world
    kernel = backend.kernel()
    kernel.body_twists(jacobian, tangent, layout.support, twists)
    position = np.empty((m, n, 3))
    velocity = np.empty((2, m, n, 3))
    kernel.body_points(rotations, translations, twists, layout.body, layout.local_mm,
                       position, velocity)
    names = layout.names
    points = dict(zip(names, position, strict=True))
    vel_t = dict(zip(names, velocity[0], strict=True))
    vel_r = dict(zip(names, velocity[1], strict=True))

    up = layout.upright
    spin = np.einsum("nij,j->ni", rotations[:, up], corner.spin_axis_design())
    contact = wheel_contact_point(points["wheel_center"], spin, corner.wheel_radius_mm)
    points["contact"] = contact
    contact_velocity = np.empty((2, n, 3))
    kernel.point_velocity(twists, up, contact, contact_velocity)
    vel_t["contact"], vel_r["contact"] = contact_velocity
    omega = np.ascontiguousarray(twists[..., 3:])     # (2, B, N, 3)
    omega_t = dict(zip(linkage.bodies, omega[0], strict=True))
    omega_r = dict(zip(linkage.bodies, omega[1], strict=True))
    wheel = linkage.topology.wheel_body
    upright_alias(omega_t, wheel)
    upright_alias(omega_r, wheel)
    has_link = layout.steering_loop >= 0
    steering = SteeringSystem(twists=twists[:, up], has_steering_link=has_link,
                              has_rack=layout.has_rack)
    if has_link and not layout.has_rack:     # what the steering-link twist is solved from
        steering = replace(
            steering, jacobian=jacobian, loop_masks=layout.loop_masks,
            loop_points=np.array([points[name] for name in layout.loops]),
            steering_loop=layout.steering_loop, steering_inner=points[layout.steering_inner],
            wheel_mask=layout.wheel_mask, wheel_center=points["wheel_center"])
    return Motion(
        travel_mm=travel, rack_mm=rack, points_mm=points,
        velocity_per_travel=vel_t, velocity_per_rack=vel_r,
        omega_per_travel=omega_t, omega_per_rack=omega_r,
        spin_axis=spin, joint_angle_rad={body: q[:, i].copy() for body, i in layout.revolute},
        residual_mm=residual, iterations=iterations, y_sign=corner.y_sign, q=q,
        tangent=tangent, continuation=continuation, stacked=(position, velocity, omega),
        steering=steering)


def upright_alias(omega: dict[str, np.ndarray], wheel_body: str) -> dict[str, np.ndarray]:
    """``omega`` (body -> angular velocity) with the wheel carrier also under its
    common name ``"upright"`` (a trailing arm's carrier is the body ``arm``),
    which the metrics read; in place, returned."""
    omega.setdefault("upright", omega[wheel_body])
    return omega


def wheel_contact_point(center: np.ndarray, spin_axis: np.ndarray,
                        radius_mm: float) -> np.ndarray:
    """Lowest point of the rim circle (radius about the wheel center, in the
    wheel plane): a rigid tire's contact point, (N, 3) mm."""
    down = np.array([0.0, 0.0, -1.0])
    in_plane = down - np.einsum("ni,i->n", spin_axis, down)[:, None] * spin_axis
    in_plane /= norm(in_plane, axis=1, keepdims=True)
    return center + radius_mm * in_plane
