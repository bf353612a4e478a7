"""Exact derivatives of a solved corner motion with respect to its geometry,
by the implicit function theorem on the loop-closure system.

A corner's parameters (:class:`Parameters`) are every hardpoint coordinate
(mm), the wheel center (mm), the wheel radius (mm) and the static camber and
toe (deg), in the frame and units of :class:`~suspkit.hardpoints.Corner`.

At each solved state the Pinocchio solve gives the configuration q and the
exact tangent t = dq/d(travel). The loop-closure system R(q, p) = 0 (loop
residuals, travel driver, rack driver; the same rows as the solver's) is
re-evaluated here by forward kinematics written for :class:`Jet` numbers, so
that with A = dR/dq (equal to the solver's Jacobian):

    dq/dp = -A^-1 dR/dp,
    dt/dp = -A^-1 d(A t)/dp   (the total derivative, q moving with p).

The kinematic quantities of the state (hardpoint positions, their velocities
per mm of travel, the bodies' angular velocities, the spin axis, the contact
point) are then evaluated as Jets carrying d/dp, and put in a
:class:`~suspkit.linkage.motion.Motion`, so the sweep's own column formulas
(:mod:`suspkit.sweep`, :mod:`suspkit.metrics`) give each column's exact
derivative. Nothing here differentiates a solve numerically.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from suspkit.hardpoints import Corner
from suspkit.jet import Jet
from suspkit.linkage.motion import (
    Motion,
    SteeringSystem,
    upright_alias,
    wheel_contact_point,
)
from suspkit.linkage.solver import Linkage
from suspkit.linkage.topology import CHASSIS, build_topology

_EPS = np.zeros((3, 3, 3))
for _i, _j, _k in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
    _EPS[_i, _j, _k], _EPS[_i, _k, _j] = 1.0, -1.0
_FLIP = np.array([1.0, -1.0, 1.0])
WHEEL_PARAMETERS = ("wheel.center.x", "wheel.center.y", "wheel.center.z", "wheel.radius",
                    "wheel.static_camber_deg", "wheel.static_toe_deg")


@dataclass(frozen=True)
class Parameters:
    """The differentiable parameters of a (left) corner file, in order:
    ``points.<name>.<x|y|z>`` (mm) for every point the corner holds, then
    ``WHEEL_PARAMETERS`` (mm, mm, mm, mm, deg, deg). ``unit`` per name."""

    names: tuple[str, ...]
    values: np.ndarray
    units: tuple[str, ...]

    @classmethod
    def of(cls, corner: Corner) -> Parameters:
        left = corner if corner.side == "left" else corner.mirrored()
        names, values = [], []
        for point, xyz in left.points.items():
            for axis, value in zip("xyz", xyz, strict=True):
                names.append(f"points.{point}.{axis}")
                values.append(float(value))
        names += WHEEL_PARAMETERS
        values += [*map(float, left.wheel_center_mm), float(left.wheel_radius_mm),
                   float(left.static_camber_deg), float(left.static_toe_deg)]
        units = tuple("deg" if n.endswith("_deg") else "mm" for n in names)
        return cls(tuple(names), np.array(values), units)

    def __len__(self) -> int:
        return len(self.names)

    def corner(self, base: Corner, values: np.ndarray) -> Corner:
        """``base`` (a left corner) with these parameters set to ``values``
        (plain numbers: a real corner; not re-validated)."""
        return _with_values(base, values)


def _with_values(base: Corner, values) -> Corner:
    """A left corner with the parameter vector ``values`` (numbers or a Jet)."""
    n_points = len(base.points)
    points = {name: values[3 * i:3 * i + 3] for i, name in enumerate(base.points)}
    w = 3 * n_points
    return replace(base, points=points, wheel_center_mm=values[w:w + 3],
                   wheel_radius_mm=values[w + 3], static_camber_deg=values[w + 4],
                   static_toe_deg=values[w + 5])


class JetCorner(Corner):
    """A corner whose numbers are Jets (derivatives with respect to the
    parameters); its design spin axis is the Jet of Corner.spin_axis_design."""

    def spin_axis_design(self):
        gamma = np.radians(self.static_camber_deg)
        delta = np.radians(self.static_toe_deg)
        return np.stack([np.sin(delta) * np.cos(gamma),
                         self.y_sign * np.cos(delta) * np.cos(gamma), -np.sin(gamma)])


def jet_corner(corner: Corner, seeds: np.ndarray | None = None) -> JetCorner:
    """``corner`` with every parameter a Jet seeded by ``seeds`` (P, K): the
    derivative with respect to K variables that move the LEFT corner file's
    parameters by d parameters / d variables (default the identity: the
    parameters themselves). A right corner is the mirror, so its y
    derivatives change sign."""
    left = corner if corner.side == "left" else corner.mirrored()
    params = Parameters.of(left)
    seeded = Jet(params.values, np.eye(len(params)) if seeds is None else seeds)
    jc = JetCorner(**{f: getattr(left, f) for f in Corner.__dataclass_fields__})
    jc = _with_values(jc, seeded)
    return jc if corner.side == "left" else jc.mirrored()


def _skew(a):
    return np.einsum("ijk,...k->...ij", -_EPS, a)


def _rotation(axis, angle):
    """Rotation matrices (N, 3, 3) about the unit ``axis`` by ``angle`` (N,) rad."""
    k = _skew(axis)
    kk = np.einsum("...ij,...jk->...ik", k, k)
    s, c = np.sin(angle), 1.0 - np.cos(angle)
    return np.eye(3) + s[:, None, None] * k + c[:, None, None] * kk


def _quat_matrix(quat: np.ndarray) -> np.ndarray:
    """Rotation matrices of Pinocchio's (x, y, z, w) unit quaternions (N, 4)."""
    x, y, z, w = quat.T
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1),
    ], -2)


def _rot(r, v):
    return np.einsum("...ij,...j->...i", r, v)


@dataclass
class _Body:
    rotation: object     # (N, 3, 3)
    origin: object       # (N, 3) world position of the joint origin
    omega: object        # (N, 3) angular velocity along the tangent
    v0: object           # (N, 3) velocity of the body point at the world origin
    design_origin: object  # (3,) the joint origin at design (body frame = world there)


@dataclass(frozen=True)
class Modification:
    """Body-fixed changes to a corner's assembly (a setup adjustment): the
    point ``loop_offsets[point]`` (mm, design frame) moved on the first body of
    that loop closure (the arm's ball joint, a link's outer end), and the
    joint of body ``joint_offsets[body]`` moved on its parent (an arm's pivots,
    a strut top mount), so the loops no longer close at the design pose."""

    loop_offsets: dict = None
    joint_offsets: dict = None


NO_MODIFICATION = Modification({}, {})


def forward(linkage: Linkage, corner: Corner, q: np.ndarray, dv, tangent,
            modification: Modification = NO_MODIFICATION) -> dict[str, _Body]:
    """World placement and velocity (along ``tangent`` (N, nv)) of every body
    of ``linkage`` built on ``corner`` (whose numbers may be Jets), at the
    configurations q (N, nq) moved by the tangent-space increment ``dv``
    (N, nv). Mirrors Pinocchio's joints: revolute/prismatic (one axis, additive),
    spherical (quaternion, right increment), universal (R = R(a1, q1) R(a2, q2)).
    ``modification`` moves joints on their parents (body geometry unchanged)."""
    model = linkage.pin.model
    topology = build_topology(corner)
    n = len(q)
    zero3 = np.zeros((n, 3))
    bodies = {CHASSIS: _Body(np.broadcast_to(np.eye(3), (n, 3, 3)), zero3, zero3, zero3,
                             np.zeros(3))}
    origin_of = {CHASSIS: np.zeros(3)}
    for spec in topology.joints:
        jid = linkage.pin.joint_id[spec.body]
        iq, iv = model.idx_qs[jid], model.idx_vs[jid]
        parent = bodies[spec.parent]
        local = spec.origin_mm - origin_of[spec.parent]
        if spec.body in modification.joint_offsets:
            local = local + modification.joint_offsets[spec.body]
        center = parent.origin + _rot(parent.rotation, local)
        origin = center
        if spec.kind == "revolute":
            axis_w = _rot(parent.rotation, spec.axes[0])
            rotation = np.einsum("nij,njk->nik", parent.rotation,
                                 _rotation(spec.axes[0], q[:, iq] + dv[:, iv]))
            omega_j = axis_w * tangent[:, iv][:, None]
        elif spec.kind == "prismatic":
            axis_w = _rot(parent.rotation, spec.axes[0])
            rotation = parent.rotation
            origin = center + axis_w * (q[:, iq] + dv[:, iv])[:, None]
            omega_j = None
            v_slide = axis_w * tangent[:, iv][:, None]
        elif spec.kind == "spherical":
            r_q = np.einsum("nij,njk->nik", parent.rotation, _quat_matrix(q[:, iq:iq + 4]))
            rotation = np.einsum("nij,njk->nik", r_q, np.eye(3) + _skew(dv[:, iv:iv + 3]))
            omega_j = _rot(r_q, tangent[:, iv:iv + 3])
        elif spec.kind == "universal":
            a1, a2 = spec.axes
            r1 = _rotation(a1, q[:, iq] + dv[:, iv])
            r2 = _rotation(a2, q[:, iq + 1] + dv[:, iv + 1])
            rotation = np.einsum("nij,njk,nkl->nil", parent.rotation, r1, r2)
            rate = (a1 * tangent[:, iv][:, None]
                    + _rot(r1, a2) * tangent[:, iv + 1][:, None])
            omega_j = _rot(parent.rotation, rate)
        else:
            raise NotImplementedError(f"the Jet kinematics have no {spec.kind!r} joint "
                                      f"({spec.body} on {spec.parent})")
        if omega_j is None:
            omega, v0 = parent.omega, parent.v0 + v_slide
        else:
            omega, v0 = parent.omega + omega_j, parent.v0 + np.cross(center, omega_j)
        bodies[spec.body] = _Body(rotation, origin, omega, v0, spec.origin_mm)
        origin_of[spec.body] = spec.origin_mm
    return bodies


def body_point(body: _Body, p0):
    """World position of the body point designed at ``p0``."""
    return body.origin + _rot(body.rotation, p0 - body.design_origin)


def _velocity(body: _Body, x):
    return body.v0 + np.cross(body.omega, x)


def residual_rows(linkage: Linkage, corner: Corner, motion: Motion, dv, tangent,
                  modification: Modification = NO_MODIFICATION):
    """(R, A t) of the solver's square system at the motion's states moved by
    ``dv``: loop residuals (mm), travel driver, rack driver; and their rate
    along ``tangent`` (N, nv). Shapes (N, nv). ``motion`` needs only ``q``,
    ``travel_mm`` and ``rack_mm``."""
    topology = build_topology(corner)
    bodies = forward(linkage, corner, motion.q, dv, tangent, modification)
    rows, rates = [], []
    for loop in topology.loops:
        a, b = bodies[loop.body_a], bodies[loop.body_b]
        pa = loop.position_mm
        if loop.point in modification.loop_offsets:
            pa = pa + modification.loop_offsets[loop.point]
        xa, xb = body_point(a, pa), body_point(b, loop.position_mm)
        rows.append(xa - xb)
        rates.append(_velocity(a, xa) - _velocity(b, xb))
    upright = bodies[topology.wheel_body]
    wc = body_point(upright, corner.wheel_center_mm)
    rows.append((wc[:, 2] - corner.wheel_center_mm[2] - motion.travel_mm)[:, None])
    rates.append(_velocity(upright, wc)[:, 2:3])
    if topology.rack_body is not None:
        model = linkage.pin.model
        jid = linkage.pin.joint_id[topology.rack_body]
        iq, iv = model.idx_qs[jid], model.idx_vs[jid]
        rows.append((motion.q[:, iq] + dv[:, iv] - motion.rack_mm)[:, None])
        rates.append(tangent[:, iv:iv + 1])
    return np.concatenate(rows, axis=1), np.concatenate(rates, axis=1)


@dataclass(frozen=True)
class ConfigurationDerivative:
    """dq/dp (tangent space, (N, nv, P)) and dt/dp ((N, nv, P)) of a motion,
    and the system Jacobian A (N, nv, nv) they were solved with."""

    dq: np.ndarray
    dtangent: np.ndarray
    jacobian: np.ndarray


def configuration_derivative(linkage: Linkage, motion: Motion,
                             corner: JetCorner) -> ConfigurationDerivative:
    """The implicit-function-theorem step: dq/dp and dt/dp at every state."""
    n_params = corner.wheel_radius_mm.n_params
    seeded = _seeded(linkage, motion, corner)
    res, rate = residual_rows(linkage, *seeded, motion.tangent[:, :, 0])
    a = res.d[:, :, n_params:]
    dq = -np.linalg.solve(a, res.d[:, :, :n_params])
    return ConfigurationDerivative(dq=dq, dtangent=-np.linalg.solve(a, _total(rate, dq)),
                                   jacobian=a)


def _total(rate: Jet, dq: np.ndarray) -> np.ndarray:
    """d(A t)/dp (N, nv, P) at fixed t with q moving with the parameters, from
    the rate A t of :func:`residual_rows` (derivatives by the P parameters,
    then by dv) and dq/dp (N, nv, P)."""
    n_params = dq.shape[2]
    return rate.d[:, :, :n_params] + np.einsum("nij,njp->nip", rate.d[:, :, n_params:], dq)


def _seeded(linkage: Linkage, motion: Motion, corner: JetCorner) -> tuple:
    """(corner, motion, dv) for :func:`residual_rows` with the derivatives by
    the parameters (the corner's Jets, a Jet travel's) and then by the
    tangent-space increment dv (nv more columns)."""
    n, nv = len(motion), linkage.nv
    n_params = corner.wheel_radius_mm.n_params
    grow = _grow(corner, nv)
    if isinstance(motion.travel_mm, Jet):      # a travel that depends on the parameters
        motion = replace(motion, travel_mm=Jet(motion.travel_mm.v, np.concatenate(
            [motion.travel_mm.d, np.zeros((n, nv))], axis=1)))
    dv = Jet(np.zeros((n, nv)), np.concatenate(
        [np.zeros((n, nv, n_params)), np.broadcast_to(np.eye(nv), (n, nv, nv))], axis=2))
    return grow, motion, dv


def tangent_derivative(linkage: Linkage, motion: Motion, corner: JetCorner,
                       cd: ConfigurationDerivative, tangent: np.ndarray,
                       rhs: Jet | None = None) -> Jet:
    """The tangent t (N, nv) that solves A t = ``rhs`` (default: a constant
    right-hand side, as the rack's unit driver row) at every state, as a Jet
    of its exact total derivative by the parameters (q moving with them):
    dt/dp = A^-1 (d rhs/dp - d(A t)/dp at fixed t)."""
    _, rate = residual_rows(linkage, *_seeded(linkage, motion, corner), tangent)
    change = -_total(rate, cd.dq)
    if rhs is not None:
        change = change + rhs.d
    return Jet(tangent, np.linalg.solve(cd.jacobian, change))


def _grow(corner: JetCorner, extra: int) -> JetCorner:
    """The corner's Jets with ``extra`` zero derivative columns appended."""
    def grow(x):
        return Jet(x.v, np.concatenate([x.d, np.zeros(x.d.shape[:-1] + (extra,))], axis=-1))

    return replace(corner, points={k: grow(v) for k, v in corner.points.items()},
                   wheel_center_mm=grow(corner.wheel_center_mm),
                   wheel_radius_mm=grow(corner.wheel_radius_mm),
                   static_camber_deg=grow(corner.static_camber_deg),
                   static_toe_deg=grow(corner.static_toe_deg))


def jet_motion(linkage: Linkage, motion: Motion, corner: JetCorner,
               physical_kingpin: bool = True) -> Motion:
    """``motion`` (solved by ``linkage`` on the real corner) with every
    kinematic array a Jet of its exact derivative with respect to the
    parameters of ``corner``. The travel-rate fields are filled; the rack-rate
    fields are left empty. The steering axis (:attr:`Motion.steering_axis_mm`)
    is the zero-pitch axis of the Jet twists (:func:`_steering_system`) where
    the template names no physical kingpin (or ``physical_kingpin`` is False);
    where it names one the sweep's columns take the line through the kingpin's
    points, the same line with the same derivatives
    (tests/test_steering_axis_jet.py), and none is computed."""
    cd = configuration_derivative(linkage, motion, corner)
    n_params = corner.wheel_radius_mm.n_params
    dv = Jet(np.zeros(cd.dq.shape[:2]), cd.dq)
    tangent = Jet(motion.tangent[:, :, 0], cd.dtangent)
    bodies = forward(linkage, corner, motion.q, dv, tangent)
    topology = build_topology(corner)
    points, velocity = {}, {}
    named = dict(corner.points)
    named["wheel_center"] = corner.wheel_center_mm
    n = len(motion)
    for name, p0 in named.items():
        body = topology.wheel_body if name == "wheel_center" else topology.point_body[name]
        if body == CHASSIS:
            points[name] = np.broadcast_to(p0, (n, 3))
            velocity[name] = Jet(np.zeros((n, 3)), np.zeros((n, 3, n_params)))
            continue
        points[name] = body_point(bodies[body], p0)
        velocity[name] = _velocity(bodies[body], points[name])
    upright = bodies[topology.wheel_body]
    spin = _rot(upright.rotation, corner.spin_axis_design())
    points["contact"] = wheel_contact_point(points["wheel_center"], spin, corner.wheel_radius_mm)
    velocity["contact"] = _velocity(upright, points["contact"])
    model = linkage.pin.model
    angles = {}
    for spec in topology.joints:
        if spec.kind == "revolute":
            jid = linkage.pin.joint_id[spec.body]
            angles[spec.body] = motion.q[:, model.idx_qs[jid]] + dv[:, model.idx_vs[jid]]
    omega = upright_alias({b: bodies[b].omega for b in linkage.bodies}, topology.wheel_body)
    steering = (_steering_system(linkage, motion, corner, cd, dv, upright, points, topology)
                if topology.steering_loop is not None
                and not (physical_kingpin and corner.kind.kingpin is not None)
                else None)
    return Motion(
        travel_mm=motion.travel_mm, rack_mm=motion.rack_mm, points_mm=points,
        velocity_per_travel=velocity, velocity_per_rack={},
        omega_per_travel=omega,
        omega_per_rack={}, spin_axis=spin, joint_angle_rad=angles,
        residual_mm=motion.residual_mm, iterations=motion.iterations, y_sign=motion.y_sign,
        steering=steering)


def _twist(body: _Body) -> Jet:
    """A body's twist (N, 6): the velocity of its point at the world origin,
    then its angular velocity (the kernel's layout)."""
    return np.concatenate([body.v0, body.omega], axis=1)


def _steering_system(linkage: Linkage, motion: Motion, corner: JetCorner,
                     cd: ConfigurationDerivative, dv: Jet, wheel: _Body, points: dict,
                     topology) -> SteeringSystem:
    """The steering 2-system of the Jet motion (:class:`SteeringSystem` of
    Jets): the wheel carrier's twist per mm of travel (``wheel``, moved by the
    travel tangent) and per mm of rack, or without a rack per mm of steering
    link length at fixed travel (A t = the link's unit direction on its loop's
    rows, as :func:`suspkit.linkage.kernel.steering_link_twist` solves it);
    each tangent with its exact derivative (:func:`tangent_derivative`)."""
    if topology.rack_body is not None:
        second = tangent_derivative(linkage, motion, corner, cd, motion.tangent[:, :, 1])
    else:
        k = next(i for i, lp in enumerate(topology.loops) if lp.point == topology.steering_loop)
        inner = next(link.inner for link in topology.links
                     if link.outer == topology.steering_loop)
        along = points[topology.steering_loop] - points[inner]
        along = along / np.linalg.norm(along, axis=1, keepdims=True)
        n, nv = cd.dq.shape[:2]
        rhs = Jet(np.zeros((n, nv)), np.zeros((n, nv, cd.dq.shape[2])))
        rhs[:, 3 * k:3 * k + 3] = along
        second = tangent_derivative(linkage, motion, corner, cd,
                                    np.linalg.solve(cd.jacobian, rhs.v[..., None])[..., 0], rhs)
    turned = forward(linkage, corner, motion.q, dv, second)[topology.wheel_body]
    return SteeringSystem(twists=np.stack([_twist(wheel), _twist(turned)]),
                          has_steering_link=True, has_rack=True)
