"""Elastokinematics of a corner at a solved state, with bushings at the
chassis mounts and elastic links: the small-load K&C compliance (the
tangent at zero load) and the large-load compliant equilibrium under a tire
load (:mod:`suspkit.loads.elastic`, Newton with the exact stiffness,
continued from the rigid state).

Bodies: the arms (or the strut), the upright, the rack and the rocker, each
free in space. Bushings are springs between a body point and the chassis in
the pivot-axis frame fixed in the chassis (radial, axial; torsional and
conical on the body's rotation from the state); elastic links (tie rod,
steering, push/pull rod) are axial springs on the distance of their ends;
everything rigid is a constraint: ball joints (3 rows), a rigid hinge (both
pivots held on the axis, rotation about it free), the rack's guide, the
strut's slide in the upright, rigid links (their length). The rig holds the
wheel center's height (the travel) and the body.

Under a load case the spring and the anti-roll bar's drop link carry the
forces the rigid statics gives them at that state and load (constant-tension
elements along their current lines, scaled with the load), so the tire load
flows through the linkage and the bushings as on the car and the rig's
reaction is small: it vanishes in the rigid limit (all rates x k, k large)
only without torsional and conical bushing rates; with them it levels off
(the torsional springs hold part of what the spring's force balances
alone). The bar's lever is taken as fixed. The
K&C coefficients are the rig's incremental ones: the tangent at zero load,
where spring and bar carry nothing (the travel is held). The compliance
matrix at the contact patch is symmetric (Maxwell-Betti).

Units: mm, N, rad inside; K&C results per kN (deg/kN, mm/kN) and per kN m.
Signs: steer + = left (ISO yaw), camber per the spec (negative = top
inboard), forces ISO at the contact point, member forces + = tension.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from suspkit import metrics
from suspkit.errors import SuspkitInputError
from suspkit.hardpoints import Corner
from suspkit.linkage import State
from suspkit.linkage.topology import CHASSIS, RACK_AXIS
from suspkit.loads.bushings import Bushing, Compliances
from suspkit.loads.elastic import Affine, Bilinear, Distance, ElasticModel, Equilibrium, cross_rows
from suspkit.loads.load import WheelLoad, upright_wrench
from suspkit.loads.mechanism import Mechanism
from suspkit.loads.results import CornerLoads, JointForce, MemberForces
from suspkit.vector import cross


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def _normals(axis: np.ndarray) -> np.ndarray:
    """(2, 3): two unit vectors normal to ``axis`` and to each other."""
    ref = np.array([0.0, 0.0, 1.0]) if abs(axis[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    a = _unit(cross(axis, ref))
    return np.array([a, cross(axis, a)])


def add_bushing(model: ElasticModel, body: str, point: str, p: np.ndarray, axis: np.ndarray,
                bushing: Bushing | None, rigid_axial: bool = True) -> None:
    """A chassis mount of ``body`` at p (elements ``pivot:POINT:...``) with
    its axis; None = rigid (the axial row only when ``rigid_axial``: a
    hinge's second pivot leaves it free)."""
    h = model.point(body, p)
    normals = _normals(axis)
    name = f"pivot:{point}"
    if bushing is None:
        rows = np.vstack([normals, axis]) if rigid_axial else normals
        model.add(f"{name}:rigid", Affine([h], rows[:, None, :]))
        return
    model.add(f"{name}:radial", Affine([h], normals[:, None, :]), bushing.radial_N_per_mm)
    model.add(f"{name}:axial", Affine([h], axis[None, None, :]), bushing.axial_N_per_mm)
    per_deg = 1000.0 * 180.0 / math.pi        # N m/deg -> N mm/rad
    if bushing.torsional_Nm_per_deg:
        model.add(f"{name}~torsional", model.rotation_rows(body, axis),
                  bushing.torsional_Nm_per_deg * per_deg)
    if bushing.conical_Nm_per_deg:
        model.add(f"{name}~conical", model.rotation_rows(body, normals),
                  bushing.conical_Nm_per_deg * per_deg)


def _pinned(a: int, b: int) -> Affine:
    """X_a - X_b (3 rows): a ball joint."""
    A = np.zeros((3, 2, 3))
    A[:, 0], A[:, 1] = np.eye(3), -np.eye(3)
    return Affine([a, b], A)


@dataclass(frozen=True)
class Preloads:
    """Forces the rigid statics gives the force elements at the state under
    the load (N, + = tension): the spring and the bar's drop link."""

    spring_N: float = 0.0
    arb_link_N: float = 0.0


#: the element of the rack's travel (held by the steering system)
STEERING = "steering"


def _elastic_body(mech: Mechanism, body: str) -> str:
    """The body of the elastic model a kinematic body is: itself, or the
    chassis for the anti-roll bar's lever (held: the bar's lever is fixed)."""
    return CHASSIS if body == mech.topology.arb_body else body


def point_bodies(corner: Corner, mech: Mechanism | None = None) -> dict[str, str]:
    """Each point of ``corner`` -> the body of the elastic model it sits on
    (or the chassis)."""
    return dict(_plan(Mechanism.of(corner) if mech is None else mech).bodies)


@dataclass(frozen=True)
class _Plan:
    """What the elastic model of a mechanism is made of, read once from its
    topology: ``origins`` (body, rule, points: the upright at the wheel
    center, an arm at the centroid of ``points``, another body at its joint's
    point or ``origin``), the build ``steps`` (``member`` / ``held`` link,
    ``joint`` spec, ``ball`` loop), the ``places`` a bushing may take and the
    elastic body of each point."""

    origins: tuple
    steps: tuple
    places: frozenset
    bodies: dict


def _plan(mech: Mechanism) -> _Plan:
    plan = getattr(mech, "_elastic_plan", None)
    if plan is not None:
        return plan
    top = mech.topology
    meets: dict[str, list[str]] = {}
    for spec in top.joints:
        if spec.body == mech.wheel and spec.parent != CHASSIS:
            meets.setdefault(spec.parent, []).append(mech.joint_point(spec))
    for k, point, _ in mech.upright_balls:
        lp = top.loops[k]
        meets.setdefault(lp.body_a if lp.body_b == mech.wheel else lp.body_b, []).append(point)
    hinges = {m.body: m.points for m in mech.mounts if m.kind == "hinge" and m.side == "chassis"}
    origins = []
    for spec in top.joints:
        body = spec.body
        if body in mech.link_of or _elastic_body(mech, body) == CHASSIS:
            continue
        if body == mech.wheel:
            origins.append((body, "point", ("wheel_center",)))
        elif body in hinges and meets.get(body):
            origins.append((body, "mean", (*hinges[body], *meets[body])))
        elif mech.joint_point(spec) is not None:
            origins.append((body, "point", (mech.joint_point(spec),)))
        else:
            origins.append((body, "origin", spec.origin_mm))
    slides = {spec.parent: spec for spec in top.joints if spec.kind == "prismatic"}
    steps = []
    for spec in _build_order(top):
        link = mech.link_of.get(spec.body)
        if link is not None:
            held = CHASSIS == _elastic_body(mech, link.other) != link.other
            steps.append(("held" if held else "member", link))   # held: on the bar's lever
            continue
        if _elastic_body(mech, spec.body) == CHASSIS or spec.parent in mech.link_of:
            continue                             # held, or hanging on a link (its member)
        mount = next((m for m in mech.mounts if m.body == spec.body), None)
        steps.append(("joint", (spec, mount, mech.joint_point(spec), slides.get(spec.body))))
        for lp in top.loops:
            if spec.body == lp.body_a and lp.body_b not in mech.link_of:
                steps.append(("ball", lp))
    places = frozenset({q for m in mech.mounts if m.side == "chassis"
                        and _elastic_body(mech, m.body) != CHASSIS for q in m.points}
                       | {e for link in mech.links for e in link.ends})
    bodies = {name: _elastic_body(mech, body) for name, body in mech.body_of.items()}
    plan = _Plan(tuple(origins), tuple(steps), places, bodies)
    mech._elastic_plan = plan
    return plan


def _origins(plan: _Plan, p: dict) -> dict[str, np.ndarray]:
    """The elastic bodies and their reference origins (mm) at the state's
    points ``p`` (:class:`_Plan`)."""
    origins = {}
    for body, rule, at in plan.origins:
        if rule == "origin":
            origins[body] = at
        elif rule == "point":
            origins[body] = p[at[0]]
        else:
            total = p[at[0]]
            for name in at[1:]:
                total = total + p[name]
            origins[body] = total / float(len(at))
    return origins


def corner_model(corner: Corner, state: State, comp: Compliances,
                 load: WheelLoad | None = None, preloads: Preloads = Preloads(),
                 bodies: dict[str, str] | None = None, mech: Mechanism | None = None,
                 ) -> tuple[ElasticModel, dict[str, int]]:
    """The elastic model of ``corner`` at ``state`` (module doc), from the
    corner's one :class:`~suspkit.linkage.topology.Topology` (through
    :class:`~suspkit.loads.mechanism.Mechanism`): each joint kinematic, or
    bushed where ``comp`` gives a bushing at its point; with ``load`` at the
    contact point when given; and its handles on the upright's ``contact``
    and ``wheel_center``. ``bodies``: :func:`point_bodies` of the corner,
    when the caller has it."""
    mech = Mechanism.of(corner) if mech is None else mech
    plan = _plan(mech)
    p = state.points_mm
    model = ElasticModel(_origins(plan, p))
    b = comp.bushings
    _check_places(mech, plan, b)
    handles = {name: model.point(mech.wheel, p[name]) for name in ("contact", "wheel_center")}
    bodies = plan.bodies if bodies is None else bodies

    def hinge(body: str, first: str, second: str) -> None:
        axis = _unit(p[first] - p[second])
        both_rigid = first not in b and second not in b
        add_bushing(model, body, first, p[first], axis, b.get(first))
        add_bushing(model, body, second, p[second], axis, b.get(second),
                    rigid_axial=not both_rigid)

    def ball(point: str, body_a: str, body_b: str) -> None:
        model.add(f"ball:{point}", _pinned(model.point(body_a, p[point]),
                                           model.point(body_b, p[point])))

    def member(name: str, ends: tuple[str, str], stiffness: float | None = None,
               tension: float | None = None) -> None:
        """A two-force member between ``ends``: a rigid or elastic link, or
        (``tension``) a constant-tension force element."""
        handles_ = [model.point(bodies[x], p[x]) for x in ends]
        if tension is None:
            model.add(f"member:{name}", Distance(*handles_), stiffness)
        else:
            model.add(f"member:{name}", Distance(*handles_), 0.0, preload=tension)

    for step, what in plan.steps:
        if step == "member":
            member(what.body, what.ends, link_rate(comp, what))
        elif step == "joint":
            _joint(model, mech, what, p, b, hinge, ball, comp)
        elif step == "ball":
            ball(what.point, what.body_a, what.body_b)
    # the rig holds the wheel center's height
    model.add("rig", Affine([handles["wheel_center"]], np.array([[[0.0, 0.0, 1.0]]])))
    if load is not None:
        force, moment, _ = upright_wrench(load, p["contact"], p["wheel_center"],
                                          state.spin_axis)
        model.load("load", mech.wheel, force, p["contact"], moment)
        if preloads.spring_N:
            member("spring", mech.members["spring"], tension=preloads.spring_N)
        if preloads.arb_link_N:
            for step, link in plan.steps:
                if step == "held":
                    member(link.body, link.ends, tension=preloads.arb_link_N)
    return model, handles


def _check_places(mech: Mechanism, plan: _Plan, bushings: dict) -> None:
    """Every bushing sits at a chassis mount or a two-force link's end of
    the corner's mechanism (one-line input error otherwise)."""
    for key in bushings:
        if key not in plan.places:
            raise SuspkitInputError(
                f"is no chassis pivot, top mount or link end of this corner's mechanism "
                f"(bushings go on {', '.join(sorted(plan.places))})",
                source=mech.corner.source, key=f"bushings.{key}")


def link_rate(comp: Compliances, link) -> float | None:
    """The axial stiffness (N/mm) of a two-force link with its end bushings:
    the link's own rate and the axial rates of bushings at its ends in series
    (a two-force link passes only its axial force, so only they act); None =
    rigid."""
    rates = [comp.link_N_per_mm(link.body)] + [
        comp.bushings[end].axial_N_per_mm for end in link.ends if end in comp.bushings]
    rates = [k for k in rates if k is not None]
    if not rates:
        return None
    return rates[0] if len(rates) == 1 else 1.0 / sum(1.0 / k for k in rates)


def _build_order(top) -> list:
    """The topology's joints with the wheel body's right after its parent's
    (the elements' order: the joints on one arm together)."""
    joints = [spec for spec in top.joints if spec.body != top.wheel_body]
    wheel = next((spec for spec in top.joints if spec.body == top.wheel_body), None)
    if wheel is None:          # the wheel body hangs on a link (a multilink): no joint of its own
        return joints
    at = next((i + 1 for i, spec in enumerate(joints) if spec.body == wheel.parent), 0)
    return joints[:at] + [wheel] + joints[at:]


def _joint(model: ElasticModel, mech: Mechanism, step: tuple, p: dict, b: dict, hinge, ball,
           comp: Compliances) -> None:
    """The elements of one tree joint of the topology (not a link's): a hinge,
    a ball, a slide; to the chassis through its bushings. ``step``: (joint
    spec, its mount, its point, the slide below it)."""
    spec, mount, point, slide = step
    body, parent = spec.body, spec.parent
    if spec.kind == "revolute" and mount is not None and mount.kind == "hinge" \
            and parent == CHASSIS:
        hinge(body, *mount.points)
    elif spec.kind == "spherical" and parent == CHASSIS:
        # a strut's top mount: the strut axis at the state
        axis = _unit(p[point] - p[mech.joint_point(slide)]) if slide is not None \
            else np.array([0.0, 0.0, 1.0])
        add_bushing(model, body, point, p[point], axis, b.get(point))
    elif spec.kind == "spherical":
        ball(point, parent, body)
    elif spec.kind == "revolute" and mount is not None and mount.kind == "hinge":
        # a hinge between two moving bodies (an upright on a trailing arm): the
        # first point pinned, the second held on the axis (rigid)
        first, second = mount.points
        axis = _unit(p[first] - p[second])
        ball(first, parent, body)
        rows = _normals(axis)
        A = np.zeros((2, 2, 3))
        A[:, 0], A[:, 1] = rows, -rows
        model.add(f"ball:{second}", Affine([model.point(parent, p[second]),
                                            model.point(body, p[second])], A))
    elif spec.kind == "universal" and parent == CHASSIS:
        # an arm that is a link carrying a spring, damper or bar end: its inner
        # end a ball (or bushing, in the link's frame), its spin about the link
        # held (the universal joint)
        axis = _unit(p[mech.far_point(spec)] - p[point])
        add_bushing(model, body, point, p[point], axis, b.get(point))
        model.add(f"pivot:{point}~spin", model.rotation_rows(body, axis))
    elif spec.kind == "prismatic" and parent == CHASSIS:
        # a guide (rigid), its travel held by what drives it (the steering system)
        axis = spec.axes[0]
        h = model.point(body, p[point])
        model.add(f"pivot:{point}:guide", Affine([h], _normals(axis)[:, None, :]))
        model.add(f"pivot:{point}~lock", model.rotation_rows(body, np.eye(3)))
        model.add(f"pivot:{point}:{STEERING}", Affine([h], axis[None, None, :]),
                  comp.steering_N_per_mm if body == mech.topology.rack_body else None)
    elif spec.kind == "prismatic":
        # the child slides on its parent: no sideways motion, no relative rotation
        top = mech.parent_point(spec)
        axis = _unit(p[top] - p[point]) if top is not None else _unit(spec.axes[0])
        normals = [model.direction(parent, n) for n in _normals(axis)]
        on_child = model.point(body, p[point])
        on_parent = model.point(parent, p[point])
        select = np.zeros((2, 2, 3, 3))
        select[0, 0], select[1, 1] = np.eye(3), np.eye(3)
        model.add(f"slide:{point}", Bilinear(
            [(normals[r], on_child, select[r]) for r in range(2)]
            + [(normals[r], on_parent, -select[r]) for r in range(2)], rows=2))
        model.add(f"lock:{parent}", Bilinear(
            [cross_rows(s, u, 0.5) for s, u in zip(model.basis(parent), model.basis(body),
                                                   strict=True)], rows=3))
    else:
        raise SuspkitInputError(f"the compliant model has no {spec.kind} joint of {body} "
                                f"on {parent}", source=mech.corner.source)


@dataclass(frozen=True)
class KandC:
    """Compliance of one corner at one state (per unit load at the contact
    point, ISO frame): ``matrix`` (6, 6) maps (Fx, Fy, Fz N, Mx, My, Mz N mm)
    at the contact point to (displacement mm, rotation rad) of the upright at
    the contact point; the K&C values below are read from it."""

    travel_mm: float
    matrix: np.ndarray
    steer_per_lateral_deg_per_kN: float
    steer_per_longitudinal_deg_per_kN: float
    steer_per_aligning_deg_per_kNm: float
    camber_per_lateral_deg_per_kN: float
    camber_per_longitudinal_deg_per_kN: float
    wheel_center_lateral_mm_per_kN: float
    wheel_center_longitudinal_mm_per_kN: float


def contact_compliance(corner: Corner, state: State, comp: Compliances) -> np.ndarray:
    """(6, 6) compliance at the contact point (module doc): the tangent of
    the elastic model at zero load."""
    model, handles = corner_model(corner, state, comp)
    wheel = Mechanism.of(corner).wheel
    P = np.vstack([model.point_map(handles["contact"]), model.rotation_map(wheel)])
    return P @ model.tangent_compliance(P.T)


def kc_at(corner: Corner, state: State, comp: Compliances) -> KandC:
    """The K&C values of one state (at zero load)."""
    p = state.points_mm
    return _kandc(corner, contact_compliance(corner, state, comp), state.travel_mm,
                  state.spin_axis, p["contact"], p["wheel_center"])


def _kandc(corner: Corner, G: np.ndarray, travel_mm: float, spin: np.ndarray,
           contact: np.ndarray, wheel_center: np.ndarray) -> KandC:
    """The K&C values of a contact compliance G with the wheel's spin axis
    and contact and wheel-center positions (mm)."""
    spin, ys = spin[None, :], corner.y_sign

    def angle_rates(column: int) -> tuple[float, float]:
        camber, toe = metrics.camber_toe_rates_deg_per_mm(spin, G[3:, column][None, :], ys)
        return float(-toe[0] * ys) * 1000.0, float(camber[0]) * 1000.0   # steer + left

    steer_y, camber_y = angle_rates(1)
    steer_x, camber_x = angle_rates(0)
    steer_mz, _ = angle_rates(5)
    wc = wheel_center - contact
    # wheel-center displacement = contact displacement + rotation x (wc - contact)
    move = G[:3] + np.cross(G[3:].T, wc).T
    return KandC(
        travel_mm=travel_mm, matrix=G,
        steer_per_lateral_deg_per_kN=steer_y, steer_per_longitudinal_deg_per_kN=steer_x,
        steer_per_aligning_deg_per_kNm=steer_mz * 1000.0,
        camber_per_lateral_deg_per_kN=camber_y, camber_per_longitudinal_deg_per_kN=camber_x,
        wheel_center_lateral_mm_per_kN=float(move[1, 1]) * 1000.0,
        wheel_center_longitudinal_mm_per_kN=float(move[0, 0]) * 1000.0)


@dataclass(frozen=True, eq=False)
class CompliantLoads(MemberForces):
    """The compliant equilibrium of one state under ``load`` (module doc;
    :class:`~suspkit.loads.results.MemberForces`).

    ``camber_deg`` / ``toe_deg``: kinematic plus compliant (spec signs);
    ``camber_linear_deg`` / ``toe_linear_deg`` the same to first order (the
    K&C tangent under the same forces); ``contact_displacement_mm`` and
    ``upright_rotation_deg`` (world) of the upright from the rigid state.
    ``members_N``: axial force of each two-force member (+ = tension; the
    spring and drop link carry their rigid-statics forces);
    ``upright_joints`` / ``chassis_pickups``: the force on the upright at its
    ball joints and link ends, and on the chassis at each pivot and link end
    (bushing forces, N, world; moments not reported); ``rack_force_N`` the
    steering system's force on the rack along +y; ``rig_force_N`` the rig's
    vertical force on the wheel center (0 for a rigid corner, the bushings'
    small share of the vertical load otherwise); ``kc`` the K&C values about
    this loaded state (its tangent, the preload's geometric stiffness
    included; incremental loads at the displaced contact point);
    ``iterations`` of Newton, ``residual`` the largest generalized force
    left (N, N mm)."""

    camber_deg: float
    toe_deg: float
    camber_linear_deg: float
    toe_linear_deg: float
    contact_displacement_mm: np.ndarray
    upright_rotation_deg: np.ndarray
    points_mm: dict[str, np.ndarray]
    spin_axis: np.ndarray
    rig_force_N: float
    kc: KandC
    iterations: int
    residual: float


def _angles(corner: Corner, spin: np.ndarray) -> tuple[float, float]:
    camber, toe = metrics.camber_toe_deg(spin[None, :], corner.y_sign)
    return float(camber[0]), float(toe[0])


def compliant_loads(corner: Corner, state: State, comp: Compliances, load: WheelLoad,
                    preloads: Preloads = Preloads()) -> CompliantLoads:
    """The compliant equilibrium of ``state`` under ``load`` (module doc)."""
    mech = Mechanism.of(corner)
    bodies = point_bodies(corner, mech)
    model, handles = corner_model(corner, state, comp, load, preloads, bodies, mech)
    eq = model.solve()
    up = model.bodies.index(mech.wheel)
    R = eq.rotations[up]
    spin = state.spin_axis
    step = model.tangent_compliance()[6 * up + 3:6 * up + 6, 0]
    linear = spin + np.cross(step, spin)
    camber, toe = _angles(corner, R @ spin)
    camber_lin, toe_lin = _angles(corner, linear / np.linalg.norm(linear))
    P = np.vstack([model.point_map(handles["contact"], eq), model.rotation_map(mech.wheel)])
    contact = eq.handles_mm[handles["contact"]]
    kc = _kandc(corner, P @ model.compliance_at(eq, P.T), state.travel_mm, R @ spin, contact,
                eq.handles_mm[handles["wheel_center"]])
    angle = np.arccos(np.clip((np.trace(R) - 1.0) / 2.0, -1.0, 1.0))
    vee = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    rot = vee * (angle / (2.0 * np.sin(angle)) if angle > 1e-12 else 0.5)
    return CompliantLoads(
        travel_mm=state.travel_mm, load=load, camber_deg=camber, toe_deg=toe,
        camber_linear_deg=camber_lin, toe_linear_deg=toe_lin,
        contact_displacement_mm=contact - state.points_mm["contact"],
        upright_rotation_deg=np.degrees(rot),
        points_mm=_moved_points(bodies, model, eq, state, mech.wheel),
        spin_axis=R @ spin, **_forces(model, eq, handles, state, mech), kc=kc,
        iterations=eq.iterations, residual=eq.residual)


def _moved_points(bodies: dict[str, str], model: ElasticModel, eq: Equilibrium,
                  state: State, wheel: str) -> dict[str, np.ndarray]:
    """Every point of ``state`` carried by its body's compliant pose
    (``wheel_center`` and ``contact`` are the wheel body's)."""
    moved = {}
    for name, p in state.points_mm.items():
        body = bodies.get(name, wheel)
        if body == CHASSIS or body not in model.bodies:
            moved[name] = p.copy()
            continue
        b = model.bodies.index(body)
        moved[name] = eq.origins_mm[b] + eq.rotations[b] @ (p - model.origin0[b])
    return moved


def compliant_from_rigid(corner: Corner, state: State, comp: Compliances,
                         rigid: CornerLoads) -> CompliantLoads:
    """:func:`compliant_loads` under the load of a rigid-statics result of the
    same state, its spring and drop-link forces as the preloads."""
    preloads = Preloads(rigid.members_N["spring"], rigid.members_N.get("arb_link", 0.0))
    return compliant_loads(corner, state, comp, rigid.load, preloads)


def compliant_states(corner: Corner, states: list[State], comp: Compliances,
                     rigid: list[CornerLoads]) -> tuple[list[CompliantLoads | None], list[str]]:
    """:func:`compliant_from_rigid` of each state; a state the bushings cannot
    hold is None and its reason a note ("travel 10 mm: no compliant
    equilibrium past 28 % of the load ...")."""
    out, notes = [], []
    for state, result in zip(states, rigid, strict=True):
        try:
            out.append(compliant_from_rigid(corner, state, comp, result))
        except SuspkitInputError as err:
            out.append(None)
            notes.append(f"travel {state.travel_mm:g} mm: {err.message}")
    return out, notes


def template(solved: list[CompliantLoads | None], corner: Corner, state: State,
             comp: Compliances) -> CompliantLoads:
    """The first solved state, or (none solved) the unloaded equilibrium of
    ``state``: what names the columns of a table of ``solved``."""
    first = next((s for s in solved if s is not None), None)
    return first or compliant_loads(corner, state, comp, WheelLoad())


def column(states: list, value) -> list[float]:
    """``value(state)`` of each state, NaN where a state is None."""
    return [math.nan if s is None else value(s) for s in states]


def _forces(model: ElasticModel, eq: Equilibrium, handles: dict[str, int], state: State,
            mech: Mechanism) -> dict:
    """Member, joint and pickup forces of a solved model (see :class:`CompliantLoads`)."""
    p = state.points_mm
    members, joints, pickups = {}, {}, {}
    rack = None

    def add(where: dict, point: str, force: np.ndarray) -> None:
        total = where[point].force_N + force if point in where else force
        where[point] = JointForce(point, p[point].copy(), total, np.zeros(3))

    for e in model.elements:
        kind, _, point = e.name.partition(":")
        if not point or "~" in point:          # loads, the rig, rotational rows
            continue
        point, _, role = point.partition(":")
        on = model.forces_on_handles(e, eq)     # the element's force on each body
        bodies = {h: model.handle_body(h) for h in on}
        if kind == "member":
            members[point] = float(eq.forces[e.name][0])
            for h, end in zip(e.measure.handles, mech.members[point], strict=True):
                if bodies[h] in (mech.wheel, CHASSIS):
                    add(joints if bodies[h] == mech.wheel else pickups, end, on[h])
        elif kind == "pivot":                 # body to chassis: the chassis gets the opposite
            for f in on.values():
                add(pickups, point, -f)
                if role == STEERING:
                    rack = float(f @ RACK_AXIS)
        else:                                 # ball joints, slides
            for h, f in on.items():
                if bodies[h] == mech.wheel and model.is_point(h):
                    add(joints, point, f)
    rig = next(e for e in model.elements if e.name == "rig")
    rig_force = model.forces_on_handles(rig, eq)[handles["wheel_center"]]
    return dict(members_N=members, upright_joints=joints, chassis_pickups=pickups,
                rack_force_N=rack, rig_force_N=float(rig_force[2]))
