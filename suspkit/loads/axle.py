"""Static loads of a dependent (solid) axle on the main path.

At a state solved by :class:`~suspkit.linkage.dependent.DependentAxle` (its
Pinocchio mechanism, :attr:`~suspkit.linkage.dependent.DependentAxle.pin`)
the generalized forces balance, as for a corner (:mod:`suspkit.loads.statics`):

    J_c^T lambda + g_left T_left + g_right T_right + tau_load = 0,

with J_c the loop-closure Jacobian, lambda the ball-joint forces of the loop
closures (on the loop's first body, from its second), T each side's spring
tension (g its generalized force per newton: minus the spring's axle-seat
point Jacobian along the seat-to-seat line, body seat -> axle seat) and
tau_load the two wheels' contact wrenches (:func:`~suspkit.loads.load.upright_wrench`,
the corner's convention) mapped through the axle's Jacobians. The two springs
take the place of the two wheel-height drivers, so the matrix
[J_c^T g_left g_right] is square (nv x nv) and regular wherever the
kinematics is. The joint wrenches come from ``pin.rnea`` with every applied
force as an external force (:meth:`Statics._joint_wrenches`), and the member
and pickup forces from them as for a corner (:mod:`suspkit.loads.mechanism`:
a two-force link is a body on a universal joint with one ball end).

Loads: :class:`~suspkit.loads.load.WheelLoad` per wheel, the road's force on
the tire at the contact point, which is the rim's lowest point (wheel radius
from the wheel center in the wheel plane; the spin axis is the design one of
the file's static camber and toe, turned with the axle). Frame ISO 8855
vehicle frame, body fixed; N, N m, mm. Signs: a link's or spring's axial force
+ in tension; ``axle_joints`` the force on the axle at each of its joints and
seats, ``chassis_pickups`` the force the axle's links, pivots and springs put
on the chassis. The twist beam is refused: with its beam's twist a third
freedom, its statics need the beam's torsional rate (the K&C model).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from suspkit.errors import SuspkitInputError
from suspkit.hardpoints import design_spin_axis
from suspkit.linkage.dependent import SIDES, DependentAxle
from suspkit.linkage.motion import wheel_contact_point
from suspkit.loads.load import WheelLoad, upright_wrench
from suspkit.loads.mechanism import pickup_forces
from suspkit.loads.results import JointForce
from suspkit.loads.statics import Statics
from suspkit.vector import cross

Y_SIGN = {"left": 1.0, "right": -1.0}


@dataclass(frozen=True)
class _AxlePoints:
    """What the loads' :class:`~suspkit.loads.mechanism.Mechanism` reads of a
    corner, for an axle: its points (mm) and no type description."""

    points: dict
    kind: None = None


class _AxleLinkage:
    """What :class:`~suspkit.loads.statics.Statics` reads of a linkage, for a
    :class:`DependentAxle`: its Pinocchio model, topology and points."""

    def __init__(self, axle: DependentAxle):
        self.pin = axle.pin
        self.topology = axle.topology
        self.corner = _AxlePoints(axle.points)


@dataclass(frozen=True, eq=False)
class AxleLoads:
    """Static equilibrium of a solid axle at one state (module docstring for
    frame, units and signs): wheel-center travels ``travel_left_mm`` /
    ``travel_right_mm`` (mm, + bump, relative to the body) under the wheel
    loads ``load_left`` / ``load_right``.

    ``links_N``: the axial force of every two-force link of the mechanism
    (the file's links, the Watt rods, the parallel 4-link's equivalent upper
    link), + tension; ``spring_force_left_N`` / ``_right_N``: each spring's
    axial force (+ tension: a spring holding the body up is negative);
    ``axle_joints``: the force on the axle at each of its joints and spring
    seats (link ends, the A-arm apex, the Watt pivot on the axle with its
    moment); ``chassis_pickups``: the force on the chassis at each chassis
    point (link ends, the A-arm's two pivots with the axial force shared per
    ``axial_split``, the Watt pivot on the body, the spring seats);
    ``contact_left_mm`` / ``_right_mm``: where the wheel loads act;
    ``spin_torque_to_chassis_Nm``: (left, right) wheel torque the chassis
    reacts (drive shafts, inboard brakes); ``residual_N``: largest equilibrium
    residual of the joint-wrench pass (N, N m for torques)."""

    travel_left_mm: float
    travel_right_mm: float
    load_left: WheelLoad
    load_right: WheelLoad
    axial_split: float
    links_N: dict[str, float]
    spring_force_left_N: float
    spring_force_right_N: float
    axle_joints: dict[str, JointForce]
    chassis_pickups: dict[str, JointForce]
    contact_left_mm: np.ndarray
    contact_right_mm: np.ndarray
    spin_torque_to_chassis_Nm: tuple[float, float]
    residual_N: float


class AxleStatics(Statics):
    """Static load analysis of a solid :class:`DependentAxle` (module
    docstring). ``axial_split``: how the force along the A-arm's pivot axis is
    shared by its two pivots (:func:`~suspkit.loads.statics.axial_share`)."""

    def __init__(self, axle: DependentAxle, axial_split: str | float = "equal"):
        source = axle.axle.source
        if not axle.template.rigid:
            raise SuspkitInputError(
                f"statics of a {axle.axle.type} need its beam's torsional rate (its twist is a "
                "third freedom beside the two springs); solved: the solid-axle types",
                source=source, key="type")
        for side in SIDES:
            if f"spring_axle_{side}" not in axle.points:
                raise SuspkitInputError(f"statics need the spring seats (spring_body_{side}, "
                                        f"spring_axle_{side})", source=source, key=side)
        super().__init__(_AxleLinkage(axle), axial_split)
        self.axle = axle
        self.wheel = axle.template.axle_body
        file = axle.axle
        self.spin_design = {side: design_spin_axis(file.static_camber_deg, file.static_toe_deg,
                                                   Y_SIGN[side]) for side in SIDES}

    def _state(self, travel_left_mm: float, travel_right_mm: float):
        """(q, points, loop Jacobian) of the solved state; the joint Jacobians
        set in :attr:`data`."""
        motion, q_all = self.axle.configurations(float(travel_left_mm), float(travel_right_mm))
        q = q_all[0]
        pts = {name: p[0].copy() for name, p in motion.points_mm.items()}
        model, data = self.model, self.data
        pin.computeJointJacobians(model, data, q)
        for cm, cd in zip(self.cms, self.cds, strict=True):
            cm.calc(model, data, cd)
        return q, pts, pin.getConstraintsJacobian(model, data, self.cms, self.cds)

    def _system(self, pts: dict, jc: np.ndarray, held: str) -> tuple[np.ndarray, dict]:
        """The square matrix [J_c^T g_left g_right]: ``held`` "springs" (g a
        spring's generalized force per newton of tension; the seats' unit
        vectors body -> axle seat returned) or "wheels" (g the generalized force
        of 1 N up at that wheel center: a rig holding the wheel heights)."""
        n_loop = jc.shape[0]
        a = np.zeros((self.nv, self.nv))
        a[:, :n_loop] = jc.T
        seats = {}
        for k, side in enumerate(SIDES):
            if held == "wheels":
                a[:, n_loop + k] = self._point_jacobian(self.wheel, pts[f"wc_{side}"])[2]
                continue
            body, seat = pts[f"spring_body_{side}"], pts[f"spring_axle_{side}"]
            u = (seat - body) / np.linalg.norm(seat - body)
            seats[side] = (f"spring_body_{side}", f"spring_axle_{side}", u)
            a[:, n_loop + k] = -self._point_jacobian(self.wheel, seat).T @ u
        return a, seats

    def _wrench_force(self, force_N: np.ndarray, moment_Nmm: np.ndarray) -> np.ndarray:
        """Generalized force of a wrench on the axle (force, moment about the origin)."""
        return (self._point_jacobian(self.wheel, np.zeros(3)).T @ force_N
                + self._angular_jacobian(self.wheel).T @ moment_Nmm)

    def _equilibrium(self, q: np.ndarray, pts: dict, jc: np.ndarray, held: str,
                     applied: list[np.ndarray]) -> tuple:
        """Solve the state (q, points, loop Jacobian) under the wrench ``applied``
        on the axle ([force N, moment N mm about the origin]) held per ``held``
        (:meth:`_system`): (the two holding forces: spring tensions or wheel
        supports, N; the loop forces (loops, 3); the links' axial forces; the
        joint wrenches; the rnea residual, N; the seats)."""
        wheel, n_loop = self.wheel, jc.shape[0]
        a, seats = self._system(pts, jc, held)
        x = np.linalg.solve(a, -self._wrench_force(*applied))
        lam = x[:n_loop].reshape(-1, 3)
        hold = (float(x[n_loop]), float(x[n_loop + 1]))
        wrench = {body: [np.zeros(3), np.zeros(3)] for body in self.jid}

        def apply(body: str, f: np.ndarray, p: np.ndarray) -> None:
            if body in wrench:
                wrench[body][0] += f
                wrench[body][1] += cross(p, f)

        wrench[wheel][0] += applied[0]
        wrench[wheel][1] += applied[1]
        for k, loop in enumerate(self.topology.loops):
            apply(loop.body_a, lam[k], pts[loop.point])
            apply(loop.body_b, -lam[k], pts[loop.point])
        for k, side in enumerate(SIDES):
            if held == "wheels":
                apply(wheel, np.array([0.0, 0.0, hold[k]]), pts[f"wc_{side}"])
            else:
                apply(wheel, -hold[k] * seats[side][2], pts[seats[side][1]])
        joints, tau_rnea = self._joint_wrenches(q, wrench)
        mech = self.mechanism
        links = {link.body: float(mech.link_force(link, pts, lam, joints))
                 for link in mech.links}
        return hold, lam, links, joints, float(np.abs(tau_rnea).max()) / 1000.0, seats

    def link_forces(self, travel_left_mm: float, travel_right_mm: float,
                    wrenches: np.ndarray, held: str = "springs") -> tuple[list[str], np.ndarray]:
        """(link names, forces (W, links)): the axial force (N, + tension) of
        each two-force link under each of the wrenches (W, 6) on the axle
        (force N, moment N mm about the origin), the state held by the springs
        (``held = "springs"``) or by the wheel heights (``"wheels"``: a K&C rig)."""
        q, pts, jc = self._state(travel_left_mm, travel_right_mm)
        rows = [self._equilibrium(q, pts, jc, held, [w[:3], w[3:]])[2]
                for w in np.atleast_2d(np.asarray(wrenches, dtype=float))]
        names = list(rows[0])
        return names, np.array([[row[n] for n in names] for row in rows])

    def solve(self, travel_left_mm: float, travel_right_mm: float, load_left: WheelLoad,
              load_right: WheelLoad) -> AxleLoads:
        """The static equilibrium of the axle at the wheel-center travels (mm)
        under the two wheel loads."""
        q, pts, jc = self._state(travel_left_mm, travel_right_mm)
        data, top, wheel = self.data, self.topology, self.wheel
        rotation = data.oMi[self.jid[wheel]].rotation
        applied = [np.zeros(3), np.zeros(3)]
        contacts, to_chassis = {}, []
        for side, load in zip(SIDES, (load_left, load_right), strict=True):
            center = pts[f"wc_{side}"]
            spin = rotation @ self.spin_design[side]
            contact = wheel_contact_point(center[None], spin[None],
                                          self.axle.axle.wheel_radius_mm)[0]
            force, moment, chassis_torque = upright_wrench(load, contact, center, spin)
            applied[0] = applied[0] + force
            applied[1] = applied[1] + cross(contact, force) + moment
            contacts[side] = contact
            to_chassis.append(chassis_torque / 1000.0)
        hold, lam, links, joints, residual, seats = self._equilibrium(q, pts, jc, "springs",
                                                                      applied)
        tension = dict(zip(SIDES, hold, strict=True))
        mech = self.mechanism
        on_axle, on_chassis = pickup_forces(mech, pts, links, list(lam), joints, self.share)
        zero = np.zeros(3)
        for side, (body, seat, u) in seats.items():
            on_chassis[body] = (tension[side] * u, zero)
            on_axle[seat] = (-tension[side] * u, zero)
        for spec in top.joints:         # a body hinged on the axle (the Watt rocker on it)
            if spec.parent == wheel and spec.body not in mech.link_of:
                at = mech.joint_point(spec)
                f, mo, p = joints[spec.body]
                on_axle[at] = (-f, -(mo + cross(p - pts[at], f)))

        def typed(forces: dict) -> dict[str, JointForce]:
            return {point: JointForce(point, pts[point].copy(), np.asarray(f, dtype=float),
                                      np.asarray(m, dtype=float) / 1000.0)
                    for point, (f, m) in forces.items()}

        return AxleLoads(
            travel_left_mm=float(travel_left_mm), travel_right_mm=float(travel_right_mm),
            load_left=load_left, load_right=load_right, axial_split=self.share,
            links_N=links, spring_force_left_N=tension["left"],
            spring_force_right_N=tension["right"], axle_joints=typed(on_axle),
            chassis_pickups=typed(on_chassis), contact_left_mm=contacts["left"],
            contact_right_mm=contacts["right"],
            spin_torque_to_chassis_Nm=(to_chassis[0], to_chassis[1]), residual_N=residual)


def axle_loads(axle: DependentAxle, travel_left_mm: float, travel_right_mm: float,
               load_left: WheelLoad, load_right: WheelLoad,
               axial_split: str | float = "equal") -> AxleLoads:
    """:class:`AxleLoads` of one state (:meth:`AxleStatics.solve`)."""
    return AxleStatics(axle, axial_split).solve(travel_left_mm, travel_right_mm, load_left,
                                                load_right)
