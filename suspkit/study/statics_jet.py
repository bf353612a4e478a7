"""Exact derivatives of a corner's rigid-statics member forces
(:class:`suspkit.loads.statics.Statics`) with respect to its geometry.

At each state the statics solve the square system S x = -(tau + tau_bar):
x = (ball-joint forces lambda of the loop closures, spring tension T, rack
force), S's row j the virtual power of each unknown along the generalized
velocity e_j (a loop's relative point velocity, the spring's -dL, the rack's
slide), tau_j the tire wrench's power (force at the contact point, moment on
the upright), tau_bar the bar torque. Every entry is written here from the
Jet kinematics of :func:`suspkit.study.implicit.forward`: the configuration
moving with the geometry by the implicit function theorem (dq/dp), the
tangent e_j fixed, so each entry carries its total derivative by the
parameters; the wheel load and bar torque arrive as Jets from the caller
(the case's load through the Jet design chain). Then
dx = S^-1 (d rhs - dS x). Member forces: lambda at the member's loop point
along the member (+ = tension), the spring's T. Frame ISO 8855, left corner,
N; derivatives per variable unit (mm or deg).
"""

from __future__ import annotations

import numpy as np

from suspkit.jet import Jet
from suspkit.linkage.motion import Motion
from suspkit.linkage.solver import Linkage
from suspkit.linkage.topology import build_topology
from suspkit.loads.load import WheelLoad
from suspkit.loads.mechanism import mechanism_of, pickup_forces
from suspkit.study.implicit import (
    JetCorner,
    _velocity,
    body_point,
    configuration_derivative,
    forward,
)


def _rows(x: Jet, repeat: int) -> Jet:
    """Each state's row of ``x`` repeated ``repeat`` times (state-major)."""
    return Jet(np.repeat(x.v, repeat, axis=0), np.repeat(x.d, repeat, axis=0))


def _stack_loads(loads: list[WheelLoad], n: int):
    """(force (N, 3), aligning moment N mm (N,), upright spin share (N,),
    bar torque N mm (N,)) of the states' loads, as Jets."""
    def jet(values):
        return np.stack([v if isinstance(v, Jet) else Jet(v, np.zeros(n)) for v in values])

    force = jet([c for w in loads for c in (w.fx_N, w.fy_N, w.fz_N)])
    force = Jet(force.v.reshape(-1, 3), force.d.reshape(-1, 3, n))
    return (force, 1000.0 * jet([w.mz_Nm for w in loads]),
            np.array([w.spin_torque_to_upright for w in loads]),
            1000.0 * jet([w.arb_torque_Nm for w in loads]))


def force_columns(linkage: Linkage, corner: JetCorner, motion: Motion, jet_motion: Motion,
                  loads: list[WheelLoad], member_names: list[str], share: float
                  ) -> dict[str, Jet]:
    """The force columns of a load case's table (:mod:`suspkit.loads.analysis`)
    at every state of ``motion`` (solved by ``linkage`` on the real corner)
    under ``loads`` (one per state; numbers or Jets), as Jets (N,) of their
    exact derivative by the parameters ``corner`` carries: ``<member>_N``
    (axial, + = tension) of each of ``member_names``, ``rack_force_N`` when
    steered, ``upright_<point>_{x,y,z}_N`` / ``upright_<point>_N`` (on the
    upright) and ``chassis_<point>_...`` (on the chassis), the pivot pairs
    sharing their axial force by ``share``. ``jet_motion`` is
    :func:`~suspkit.study.implicit.jet_motion` of the same motion."""
    n_states, nv = len(motion), linkage.nv
    n = corner.wheel_radius_mm.n_params
    dq = configuration_derivative(linkage, motion, corner).dq
    tangent = np.tile(np.eye(nv), (n_states, 1))            # e_j per state, state-major
    bodies = forward(linkage, corner, np.repeat(motion.q, nv, axis=0),
                     Jet(np.zeros((n_states * nv, nv)), np.repeat(dq, nv, axis=0)), tangent)
    topology = build_topology(corner)
    pts = jet_motion.points_mm

    def velocity(body: str, at: Jet) -> Jet:
        return _velocity(bodies[body], at)

    columns = []
    for loop in topology.loops:
        a, b = bodies[loop.body_a], bodies[loop.body_b]
        xa, xb = body_point(a, loop.position_mm), body_point(b, loop.position_mm)
        columns.append(velocity(loop.body_a, xa) - velocity(loop.body_b, xb))
    spring = pts["spring_outer"] - pts["spring_inner"]
    u_spring = _rows(spring / np.linalg.norm(spring, axis=1)[:, None], nv)
    outer = _rows(pts["spring_outer"], nv)
    v_spring = velocity(topology.point_body["spring_outer"], outer)
    columns.append(-np.sum(u_spring * v_spring, axis=1)[:, None])
    model = linkage.pin.model
    rack_v = None
    if topology.rack_body is not None:
        rack_v = model.idx_vs[linkage.pin.joint_id[topology.rack_body]]
        columns.append(Jet(tangent[:, rack_v:rack_v + 1], np.zeros((n_states * nv, 1, n))))
    s = np.concatenate(columns, axis=1)                      # (N nv, nv): row j = S[j, :]
    s_v, s_d = s.v.reshape(n_states, nv, nv), s.d.reshape(n_states, nv, nv, n)

    force, mz, to_upright, bar = _stack_loads(loads, n)
    contact, center, spin_axis = pts["contact"], pts["wheel_center"], jet_motion.spin_axis
    spin = np.sum(np.cross(contact - center, force) * spin_axis, axis=1)
    moment = (np.stack([mz * 0.0, mz * 0.0, mz], axis=1)
              - ((1.0 - to_upright) * spin)[:, None] * spin_axis)
    upright = bodies[topology.wheel_body]
    power = (np.sum(_rows(force, nv) * velocity(topology.wheel_body, _rows(contact, nv)), axis=1)
             + np.sum(_rows(moment, nv) * upright.omega, axis=1))
    rhs_v, rhs_d = -power.v.reshape(n_states, nv), -power.d.reshape(n_states, nv, n)
    if topology.arb_body is not None:
        arb_v = model.idx_vs[linkage.pin.joint_id[topology.arb_body]]
        rhs_v[:, arb_v] -= bar.v
        rhs_d[:, arb_v] -= bar.d
    x = np.linalg.solve(s_v, rhs_v[..., None])[..., 0]
    dx = np.linalg.solve(s_v, rhs_d - np.einsum("njcp,nc->njp", s_d, x))
    unknowns = Jet(x, dx)
    n_loop = 3 * len(topology.loops)
    lam = [unknowns[:, 3 * k:3 * k + 3] for k in range(len(topology.loops))]
    tension = unknowns[:, n_loop]
    mech = mechanism_of(linkage)
    wrench = _joint_wrenches(topology, bodies, nv, pts, lam, tension, u_spring[::nv], force,
                             moment)
    members = {}
    for name in member_names:
        link = mech.link_of.get(name)
        if link is not None:
            members[name] = mech.link_force(link, pts, lam, wrench)
        elif name == "spring":
            members[name] = tension
        else:                               # the damper at rest
            members[name] = Jet(np.zeros(n_states), np.zeros((n_states, n)))
    columns = {f"{name}_N": value for name, value in members.items()}
    if rack_v is not None:
        columns["rack_force_N"] = unknowns[:, n_loop + 1]
    upright, chassis = pickup_forces(mech, pts, members, lam, wrench, share)
    for prefix, joints in (("upright", upright), ("chassis", chassis)):
        for point, f in joints.items():
            f = f[0]
            for k, axis_name in enumerate("xyz"):
                columns[f"{prefix}_{point}_{axis_name}_N"] = f[:, k]
            columns[f"{prefix}_{point}_N"] = _magnitude(f)
    return columns


def _magnitude(f: Jet) -> Jet:
    """|f| of forces (N, 3); a zero force (a damper at rest) has derivative 0."""
    size = np.linalg.norm(f.v, axis=1)
    safe = np.where(size > 0.0, size, 1.0)
    return Jet(size, np.einsum("ni,nip->np", f.v, f.d) / safe[:, None])


def _joint_wrenches(topology, bodies, nv, pts, lam, tension, u_spring, force, moment):
    """Body -> (force N (N, 3), moment N mm about the joint origin (N, 3),
    the origin (N, 3)) of the wrench of each body's parent on it through its
    joint: minus the applied wrenches of the body and everything it carries
    (the rigid statics at rest, as Pinocchio's rnea gives them)."""
    zero = Jet(np.zeros_like(force.v), np.zeros_like(force.d))
    applied = {spec.body: [zero, zero] for spec in topology.joints}

    def apply(body: str, f: Jet, at: Jet) -> None:
        if body in applied:
            applied[body] = [applied[body][0] + f, applied[body][1] + np.cross(at, f)]

    apply(topology.wheel_body, force, pts["contact"])
    applied[topology.wheel_body][1] = applied[topology.wheel_body][1] + moment
    for k, loop in enumerate(topology.loops):
        apply(loop.body_a, lam[k], pts[loop.point])
        apply(loop.body_b, -lam[k], pts[loop.point])
    apply(topology.point_body["spring_outer"], -tension[:, None] * u_spring,
          pts["spring_outer"])
    carried = {}
    for spec in reversed(topology.joints):           # children before their parents
        f, m = applied[spec.body]
        for child, (cf, cm) in carried.items():
            if _parent(topology, child) == spec.body:
                f, m = f + cf, m + cm
        carried[spec.body] = (f, m)
    out = {}
    for spec in topology.joints:
        f, m = carried[spec.body]
        origin = bodies[spec.body].origin[::nv]
        out[spec.body] = (-f, -m + np.cross(origin, f), origin)
    return out


def _parent(topology, body: str) -> str:
    """The body a joint's body hangs on."""
    return next(spec.parent for spec in topology.joints if spec.body == body)
