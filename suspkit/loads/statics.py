"""Static equilibrium of a solved corner under a tire load, on Pinocchio.

At a solved state (q) the generalized forces balance:

    J_c^T lambda + g_spring T + e_rack F_rack + tau_load + tau_bar = 0,

with J_c the loop-closure Jacobian (``getConstraintsJacobian``), lambda the
ball-joint forces of the loop closures (on the constraint's first body, from
the second), T the spring's tension (g_spring its generalized force per
newton: minus the spring-end point Jacobian along the spring), F_rack the
steering system's force on the rack and tau_load the tire wrench mapped
through the upright's Jacobians. The matrix [J_c^T g_spring e_rack] is square
(nv x nv) and regular wherever the kinematics is (the spring replaces the
travel driver). The joint wrenches then come from ``pin.rnea`` at rest with
every applied force (tire, spring, closures) as an external force: ``data.f[i]``
is the wrench of the parent on body i through joint i. The torque rnea returns
must equal the actuated generalized forces (rack, bar): its mismatch is the
reported residual.

Frame ISO 8855, body fixed; Pinocchio works in mm, N and N mm; results in N
and N m (:mod:`suspkit.loads.results`).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from suspkit.errors import SuspkitInputError
from suspkit.linkage import Linkage, State
from suspkit.linkage.topology import CHASSIS
from suspkit.loads.load import WheelLoad, upright_wrench
from suspkit.loads.mechanism import mechanism_of, pickup_forces, split_pivots
from suspkit.loads.results import AXIAL_SPLITS, CornerLoads, JointForce
from suspkit.vector import cross

__all__ = ["Statics", "axial_share", "split_pivots"]


def axial_share(split: str | float) -> float:
    """The first pivot's share of the axial force: a name of
    :data:`~suspkit.loads.results.AXIAL_SPLITS` or a fraction in 0..1."""
    if isinstance(split, str):
        if split not in AXIAL_SPLITS:
            raise SuspkitInputError(f"axial split must be one of {', '.join(AXIAL_SPLITS)} "
                                    f"or a fraction 0..1, got {split!r}")
        return AXIAL_SPLITS[split]
    share = float(split)
    if not 0.0 <= share <= 1.0:
        raise SuspkitInputError(f"axial split must be a fraction 0..1, got {split!r}")
    return share


def _skew(p: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -p[2], p[1]], [p[2], 0.0, -p[0]], [-p[1], p[0], 0.0]])


class Statics:
    """Static load analysis of one :class:`~suspkit.linkage.Linkage`'s states.

    ``axial_split``: how the force along each arm's pivot axis is shared by its
    two pivots (:func:`axial_share`). Holds its own Pinocchio data."""

    def __init__(self, linkage: Linkage, axial_split: str | float = "equal"):
        self.linkage = linkage
        self.share = axial_share(axial_split)
        pl = linkage.pin
        self.model = model = pl.model
        self.data = model.createData()
        self.cms = pl.constraint_models
        self.cds = pin.StdVec_RigidConstraintData()
        for cm in self.cms:
            self.cds.append(cm.createData())
        self.topology = top = linkage.topology
        self.nv = model.nv
        self.masks = {b: m.astype(float) for b, m in pl.support_mask.items()}
        self.jid = pl.joint_id
        self.body_of = top.point_body
        self.rack_v = (model.idx_vs[self.jid[top.rack_body]]
                       if top.rack_body is not None else None)
        self.arb_v = (model.idx_vs[self.jid[top.arb_body]]
                      if top.arb_body is not None else None)
        self.mechanism = mechanism_of(linkage)
        #: the two-force members (links, spring, damper; + = tension)
        self.members = list(self.mechanism.members)
        self._member_links = [(m, self.mechanism.link_of.get(m)) for m in self.members]

    # -- Jacobians at the state set by _kinematics -------------------------
    def _point_jacobian(self, body: str, p: np.ndarray) -> np.ndarray:
        """(3, nv): velocity of the body-fixed point at world position p (mm)."""
        if body == CHASSIS:
            return np.zeros((3, self.nv))
        J = self.data.J * self.masks[body]
        return J[:3] - _skew(p) @ J[3:]

    def _angular_jacobian(self, body: str) -> np.ndarray:
        return self.data.J[3:] * self.masks[body]

    def solve(self, state: State, load: WheelLoad) -> CornerLoads:
        """The static equilibrium of ``state`` (solved by this linkage) under ``load``."""
        if state.q is None:
            raise ValueError("a mirrored state has no configuration: solve the mirrored corner")
        model, data, top = self.model, self.data, self.topology
        q = state.q
        pin.computeJointJacobians(model, data, q)
        for cm, cd in zip(self.cms, self.cds, strict=True):
            cm.calc(model, data, cd)
        Jc = pin.getConstraintsJacobian(model, data, self.cms, self.cds)
        pts = state.points_mm
        n_loop = Jc.shape[0]

        spring_in, spring_out = pts["spring_inner"], pts["spring_outer"]
        u_spring = (spring_out - spring_in) / np.linalg.norm(spring_out - spring_in)
        spring_body = self.body_of["spring_outer"]
        A = np.zeros((self.nv, self.nv))
        A[:, :n_loop] = Jc.T
        A[:, n_loop] = -self._point_jacobian(spring_body, spring_out).T @ u_spring
        if self.rack_v is not None:
            A[self.rack_v, n_loop + 1] = 1.0

        force, moment, to_chassis = upright_wrench(load, pts["contact"], pts["wheel_center"],
                                                   state.spin_axis)
        wheel = self.linkage.topology.wheel_body
        tau = (self._point_jacobian(wheel, pts["contact"]).T @ force
               + self._angular_jacobian(wheel).T @ moment)
        tau_act = np.zeros(self.nv)
        if self.arb_v is not None:
            tau_act[self.arb_v] = 1000.0 * load.arb_torque_Nm
        x = np.linalg.solve(A, -(tau + tau_act))
        lam = x[:n_loop].reshape(-1, 3)
        tension = float(x[n_loop])
        if self.rack_v is not None:
            tau_act[self.rack_v] = x[n_loop + 1]

        # every applied force as (world force, world moment about the origin) per body
        wrench = {body: [np.zeros(3), np.zeros(3)] for body in self.jid}

        def apply(body: str, f: np.ndarray, p: np.ndarray) -> None:
            if body != CHASSIS:
                wrench[body][0] += f
                wrench[body][1] += cross(p, f)

        apply(wheel, force, pts["contact"])
        wrench[wheel][1] += moment
        for k, loop in enumerate(top.loops):
            apply(loop.body_a, lam[k], pts[loop.point])
            apply(loop.body_b, -lam[k], pts[loop.point])
        apply(spring_body, -tension * u_spring, spring_out)

        joints, tau_rnea = self._joint_wrenches(q, wrench)
        residual = float(np.abs(tau_rnea - tau_act).max()) / 1000.0  # N m (N for the rack)
        loads = self._collect(state, lam, tension, joints)
        return CornerLoads(
            travel_mm=state.travel_mm, rack_mm=state.rack_mm, load=load,
            axial_split=self.share, members_N=loads[0], upright_joints=loads[1],
            chassis_pickups=loads[2],
            joint_wrenches={b: JointForce(b, p, f, m / 1000.0) for b, (f, m, p) in joints.items()},
            rack_force_N=None if self.rack_v is None else float(x[n_loop + 1]),
            spin_torque_to_chassis_Nm=to_chassis / 1000.0,
            residual_N=residual)

    def _joint_wrenches(self, q: np.ndarray, wrench: dict) -> tuple[dict, np.ndarray]:
        """The tree joints' wrenches under the applied forces ``wrench`` (body ->
        [world force N, world moment N mm about the origin]) at rest, by
        ``pin.rnea``: body -> (force of the parent on the body, its moment about
        the joint origin, the origin), world, N / N mm / mm; and the generalized
        torque rnea returns (what the actuated joints must supply)."""
        model, data = self.model, self.data
        fext = pin.StdVec_Force()
        for _ in range(model.njoints):
            fext.append(pin.Force.Zero())
        for body, (f, m) in wrench.items():
            jid = self.jid[body]
            if jid:
                fext[jid] = data.oMi[jid].actInv(pin.Force(f, m))
        zero = np.zeros(self.nv)
        tau_rnea = pin.rnea(model, data, q, zero, zero, fext)
        joints = {}
        for spec in self.topology.joints:
            jid = self.jid[spec.body]
            fw = data.oMi[jid].act(data.f[jid])
            p = data.oMi[jid].translation.copy()
            joints[spec.body] = (fw.linear.copy(), fw.angular - cross(p, fw.linear), p)
        return joints, tau_rnea

    def _collect(self, state: State, lam, tension, joints):
        """Member, upright-joint and chassis-pickup forces from the closure
        forces and the joint wrenches (:func:`~suspkit.loads.mechanism.pickup_forces`)."""
        pts, mech = state.points_mm, self.mechanism
        members: dict[str, float] = {}
        for name, link in self._member_links:
            if link is None:           # a force element: the spring, the damper at rest
                members[name] = tension if name == "spring" else 0.0
            else:
                members[name] = float(mech.link_force(link, pts, lam, joints))
        upright, chassis = pickup_forces(mech, pts, members, list(lam), joints, self.share)

        def jf(forces: dict) -> dict[str, JointForce]:
            return {point: JointForce(point, pts[point].copy(), f, m / 1000.0)
                    for point, (f, m) in forces.items()}

        return members, jf(upright), jf(chassis)

