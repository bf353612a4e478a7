"""An independent statics of a solved corner: the Lagrange multipliers of the
reference's natural-coordinate mechanism (:mod:`suspkit.reference_solver`),
without Pinocchio and without a type branch. It checks
:mod:`suspkit.loads.statics` and is the baseline of ``bench/loads.py``.

Every point of a moving body is a particle; the constraint rows (rigid bodies,
links, joints, the rack held, and the spring holding its length in place of
the wheel-height driver) put the forces ``-J^T lambda`` on the particles, and
equilibrium with the applied loads ``Q`` is ``J_q^T lambda = Q_q`` over the
unknown coordinates, solved by least squares. A distance row is scaled to
unit gradient, so a two-force link's multiplier is its axial force
(+ = tension). The force a group of rows (a body, a link, a joint) puts on a
particle is what that body gives the pin there: the force on the wheel body
at a joint is the other side's contribution, the force on the chassis at a
pickup is every contribution at that chassis point; a group that also pushes
on virtual points (the strut's line normals, the bar's axis point, a universal
joint's cross axis) is reduced to a wrench at its real point. The tire load
and the bar torque are applied at particles of their own body only (the
wheel center and virtual load frames), so no joint force depends on where.

ISO frame, mm, N, N mm internally; the result is a
:class:`~suspkit.loads.results.CornerLoads` without joint wrenches.
"""

from __future__ import annotations

import numpy as np

from suspkit.hardpoints import Corner
from suspkit.linkage import State
from suspkit.loads.load import WheelLoad, upright_wrench
from suspkit.loads.results import CornerLoads, JointForce
from suspkit.reference_solver import WHEEL, coordinates, describe

SPRING, DAMPER = ("spring_inner", "spring_outer"), ("damper_inner", "damper_outer")


def _couple(model, X: np.ndarray, Q: np.ndarray, body: str, moment: np.ndarray) -> None:
    """Add the moment (N mm) to ``Q`` as forces on ``body``'s load frame
    (origin + three orthogonal 100 mm offsets d_i: f_i = M x d_i / (2 |d|^2),
    minus their sum at the origin)."""
    origin = model.index[f"~{body}~load0"]
    for k in (1, 2, 3):
        i = model.index[f"~{body}~load{k}"]
        d = X[i] - X[origin]
        f = np.cross(moment, d) / (2.0 * (d @ d))
        Q[i] += f
        Q[origin] -= f


def reference_loads(corner: Corner, state: State, load: WheelLoad, share: float = 0.5,
                    lstsq=None) -> CornerLoads:
    """Equilibrium of ``corner`` (the side the state was solved for) at
    ``state`` under ``load``; ``share``: the first pivot's share of each
    hinge's axial force (front pivot of an arm, ``rocker_pivot``,
    ``arm_pivot_inner``). ``lstsq``: a least squares routine
    ``(A, b) -> (x, ...)`` (numpy's by default)."""
    lstsq = lstsq or (lambda A, b: np.linalg.lstsq(A, b, rcond=None))
    cm = describe(corner, load_frames=True)
    model, mech = cm.model, cm.mechanism
    rack = state.rack_mm if corner.steered else 0.0
    points = dict(state.points_mm, spin_axis=state.spin_axis)
    X = coordinates(cm, points, state.travel_mm, rack)
    p = state.points_mm

    _, J = model.residual_jacobian(X, [state.travel_mm, rack])
    keep = [i for i, owner in enumerate(model.owner) if owner != "travel"]
    owner = [model.owner[i] for i in keep] + ["spring"]
    n = len(model.names)
    spring_row = np.zeros((n, 3))
    inner, outer = (model.index[k] for k in SPRING)
    d = X[outer] - X[inner]
    spring_row[outer], spring_row[inner] = d / np.linalg.norm(d), -d / np.linalg.norm(d)
    A = np.vstack([J[keep], spring_row.reshape(1, -1)])

    Q = np.zeros((n, 3))
    force, moment, to_chassis = upright_wrench(load, p["contact"], p["wheel_center"],
                                               state.spin_axis)
    Q[model.index[WHEEL]] += force
    _couple(model, X, Q, cm.wheel_body, moment + np.cross(p["contact"] - p["wheel_center"],
                                                          force))
    if cm.arb:
        _couple(model, X, Q, "arb", 1000.0 * load.arb_torque_Nm
                * np.array([0.0, corner.y_sign, 0.0]))
    lam = lstsq(A[:, model.columns].T, Q.ravel()[model.columns])[0]
    residual = float(np.abs(A[:, model.columns].T @ lam - Q.ravel()[model.columns]).max())

    # the force each group of rows puts on each particle: -lambda J
    groups: dict[str, np.ndarray] = {}
    touched: dict[str, set] = {}
    for g in dict.fromkeys(owner):
        rows = [i for i, o in enumerate(owner) if o == g]
        block = A[rows].reshape(len(rows), n, 3)
        groups[g] = -np.einsum("r,rpk->pk", lam[rows], block)
        touched[g] = set(np.flatnonzero(np.any(block != 0.0, axis=(0, 2))))

    zero = np.zeros(3)

    def jf(point: str, f: np.ndarray, m: np.ndarray = zero) -> JointForce:
        return JointForce(point, X[model.index[point]].copy(), f, m / 1000.0)

    wheel = set(mech.body(cm.wheel_body).points)
    given = model.given
    upright: dict[str, list] = {}
    chassis: dict[str, list] = {}

    def add(where: dict, name: str, f: np.ndarray, m: np.ndarray = zero) -> None:
        total = where.setdefault(name, [zero.copy(), zero.copy()])
        total[0] = total[0] + f
        total[1] = total[1] + m

    for g, forces in groups.items():
        for side, members in ((upright, wheel), (chassis, given)):
            if g == cm.wheel_body and side is upright:
                continue
            mine = [i for i in touched[g] if model.names[i] in members]
            real = [i for i in mine if not model.names[i].startswith("~")]
            if not real:
                continue
            if len(real) < len(mine):            # a joint on virtual points: one wrench
                anchor = real[0]
                f = forces[mine].sum(axis=0)
                m = sum(np.cross(X[i] - X[anchor], forces[i]) for i in mine)
                add(side, model.names[anchor], f, m)
            else:
                for i in real:
                    add(side, model.names[i], forces[i])
    for end in DAMPER:                          # the damper carries no force, but is listed
        if end not in p:
            continue
        if end in given:
            add(chassis, end, zero)
        elif end in wheel:
            add(upright, end, zero)
    for body in mech.bodies:
        if body.pivot:
            _split_axial(chassis, body.pivot, p, share)

    members = {link.name: float(lam[owner.index(link.name)]) for link in mech.links}
    members["spring"] = float(lam[-1])
    members["damper"] = 0.0                     # no velocity, no damper force
    rack_force = None
    if mech.sliders:
        slider = mech.sliders[0]
        rack_force = -float(sum(chassis[name][0] for name in slider.points) @ slider.axis)
    return CornerLoads(
        travel_mm=state.travel_mm, rack_mm=state.rack_mm, load=load, axial_split=share,
        members_N=members,
        upright_joints={k: jf(k, f, m) for k, (f, m) in upright.items()},
        chassis_pickups={k: jf(k, f, m) for k, (f, m) in chassis.items()},
        joint_wrenches={}, rack_force_N=rack_force,
        spin_torque_to_chassis_Nm=to_chassis / 1000.0, residual_N=residual)


def _split_axial(chassis: dict, pivot: tuple[str, str], p: dict, share: float) -> None:
    """Share the force along a hinge's axis between its two pivots: ``share``
    to the first (the part the rigid equilibrium leaves undetermined)."""
    first, second = pivot
    e = np.asarray(p[first], dtype=float) - np.asarray(p[second], dtype=float)
    e /= np.linalg.norm(e)
    f1, f2 = chassis[first][0], chassis[second][0]
    axial = (f1 + f2) @ e
    chassis[first][0] = f1 - (f1 @ e) * e + share * axial * e
    chassis[second][0] = f2 - (f2 @ e) * e + (1.0 - share) * axial * e
