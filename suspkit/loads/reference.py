"""An independent statics solve of a solved corner: free-body equilibrium of
each rigid body, written from the suspension types' definitions (interface
section 2) without Pinocchio, solved by least squares. It checks
:mod:`suspkit.loads.statics` and is the baseline of ``bench/loads.py``.

Unknowns: a 3-D force per ball joint, an axial force per two-force member
(tie rod, push/pull rod, bar link, spring), two pivot forces per hinged arm
or rocker (plus the axial-share equation), a force and a moment normal to the
axis for the bar's pivot, the rack's and the strut's sliding joints. Each
moving body gives six equations (forces, moments about the origin). Only the
state's point positions and spin axis are used. ISO frame, mm, N, N mm
internally; the result is a :class:`~suspkit.loads.results.CornerLoads`
without joint wrenches.
"""

from __future__ import annotations

import numpy as np

from suspkit.hardpoints import Corner
from suspkit.linkage import State
from suspkit.loads.load import WheelLoad, upright_wrench
from suspkit.loads.results import CornerLoads, JointForce, member_end_forces

CHASSIS = "chassis"


class _System:
    """Rows: six per body (force, moment about the origin) plus extra rows."""

    def __init__(self, bodies: list[str]):
        self.row = {b: 6 * i for i, b in enumerate(bodies)}
        self.n_body_rows = 6 * len(bodies)
        self.columns: list[tuple[str, list]] = []   # (unknown name, [(body, coef 6)])
        self.extra: list[dict[int, float]] = []
        self.rhs_body = np.zeros(self.n_body_rows)

    def unknown(self, name: str) -> int:
        self.columns.append((name, []))
        return len(self.columns) - 1

    def force(self, col: int, body: str, direction: np.ndarray, point: np.ndarray) -> None:
        """Unknown ``col`` times ``direction`` acts on ``body`` at ``point``."""
        if body != CHASSIS:
            self.columns[col][1].append((body, np.concatenate(
                [direction, np.cross(point, direction)])))

    def moment(self, col: int, body: str, direction: np.ndarray) -> None:
        if body != CHASSIS:
            self.columns[col][1].append((body, np.concatenate([np.zeros(3), direction])))

    def known(self, body: str, force: np.ndarray, moment_origin: np.ndarray) -> None:
        r = self.row[body]
        self.rhs_body[r:r + 6] -= np.concatenate([force, moment_origin])

    def solve(self, lstsq) -> tuple[np.ndarray, float]:
        n = len(self.columns)
        A = np.zeros((self.n_body_rows + len(self.extra), n))
        for j, (_, entries) in enumerate(self.columns):
            for body, coef in entries:
                r = self.row[body]
                A[r:r + 6, j] += coef
        for i, row in enumerate(self.extra):
            for j, c in row.items():
                A[self.n_body_rows + i, j] = c
        b = np.concatenate([self.rhs_body, np.zeros(len(self.extra))])
        x = lstsq(A, b)[0]
        return x, float(np.abs(A @ x - b).max())


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def reference_loads(corner: Corner, state: State, load: WheelLoad, share: float = 0.5,
                    lstsq=None) -> CornerLoads:
    """Equilibrium of ``corner`` (the side the state was solved for) at
    ``state`` under ``load``; ``share``: the first pivot's share of each
    arm's axial force (front pivot, ``rocker_pivot``). ``lstsq``: a least
    squares routine ``(A, b) -> (x, ...)`` (numpy's by default)."""
    lstsq = lstsq or (lambda A, b: np.linalg.lstsq(A, b, rcond=None))
    p = state.points_mm
    kind = corner.type
    attach = corner.attach
    bodies = ["lca", "upright"]
    if kind == "macpherson":
        bodies.append("strut")
    else:
        bodies.append("uca")
    if corner.steered:
        bodies.append("rack")
    if corner.has_rocker:
        bodies.append("rocker")
    if corner.has_arb:
        bodies.append("arb_arm")
    s = _System(bodies)
    e3 = np.eye(3)

    def vector3(name: str) -> list[int]:
        return [s.unknown(f"{name}.{i}") for i in range(3)]

    # ball joints: force on body_a from body_b
    balls = {}

    def ball(point: str, body_a: str, body_b: str) -> None:
        cols = vector3(point)
        for i, c in enumerate(cols):
            s.force(c, body_a, e3[i], p[point])
            s.force(c, body_b, -e3[i], p[point])
        balls[point] = (cols, body_a, body_b)

    ball("lca_outer", "lca", "upright")
    if kind != "macpherson":
        ball("uca_outer", "uca", "upright")

    # two-force members: + tension pulls each end toward the other
    links = {}

    def link(name: str, a: str, body_a: str, b: str, body_b: str) -> None:
        col = s.unknown(name)
        u = _unit(p[b] - p[a])
        s.force(col, body_a, u, p[a])
        s.force(col, body_b, -u, p[b])
        links[name] = (col, a, body_a, b, body_b)

    link("tie_rod", "tie_rod_inner", "rack" if corner.steered else CHASSIS,
         "tie_rod_outer", "upright")
    link("spring", "spring_inner", CHASSIS, "spring_outer", attach["spring_outer"])
    if corner.has_rocker:
        link("rod", "rod_outer", attach["rod_outer"], "rod_inner", "rocker")
    if corner.has_arb:
        link("arb_link", "arb_link_outer", attach["arb_link_outer"], "arb_link_inner",
             "arb_arm")

    # hinges to the chassis: a force at each pivot, axial share as an extra row
    hinges = {}

    def hinge(body: str, first: str, second: str) -> None:
        c1, c2 = vector3(first), vector3(second)
        for i in range(3):
            s.force(c1[i], body, e3[i], p[first])
            s.force(c2[i], body, e3[i], p[second])
        e = _unit(p[first] - p[second])
        row = {c1[i]: (1.0 - share) * e[i] for i in range(3)}
        row.update({c2[i]: -share * e[i] for i in range(3)})
        s.extra.append(row)
        hinges[body] = (first, c1, second, c2)

    hinge("lca", "lca_front", "lca_rear")
    if kind != "macpherson":
        hinge("uca", "uca_front", "uca_rear")
    if corner.has_rocker:
        hinge("rocker", "rocker_pivot", "rocker_axis")

    # a full wrench (force at a point, moment) on `body` from `other`
    wrenches = {}

    def wrench(name: str, body: str, other: str, point: str) -> tuple[list[int], list[int]]:
        fc, mc = vector3(f"{name}.F"), vector3(f"{name}.M")
        for i in range(3):
            s.force(fc[i], body, e3[i], p[point])
            s.force(fc[i], other, -e3[i], p[point])
            s.moment(mc[i], body, e3[i])
            s.moment(mc[i], other, -e3[i])
        wrenches[name] = (fc, mc, point)
        return fc, mc

    if corner.steered:
        wrench("rack", "rack", CHASSIS, "tie_rod_inner")     # the steering holds the rack
    if corner.has_arb:
        axis = np.array([0.0, corner.y_sign, 0.0])
        _, mc = wrench("arb", "arb_arm", CHASSIS, "arb_pivot")
        s.extra.append({mc[i]: axis[i] for i in range(3)})   # the bearing carries no torque
        s.known("arb_arm", np.zeros(3), 1000.0 * load.arb_torque_Nm * axis)
    if kind == "macpherson":
        ball("strut_top", "strut", CHASSIS)
        axis = _unit(p["strut_top"] - p["strut_lower"])
        fc, _ = wrench("strut", "upright", "strut", "strut_lower")
        s.extra.append({fc[i]: axis[i] for i in range(3)})  # the strut slides freely

    force, moment, to_chassis = upright_wrench(load, p["contact"], p["wheel_center"],
                                               state.spin_axis)
    s.known("upright", force, np.cross(p["contact"], force) + moment)
    x, residual = s.solve(lstsq)

    zero = np.zeros(3)

    def jf(point: str, f: np.ndarray, m: np.ndarray = zero) -> JointForce:
        return JointForce(point, p[point].copy(), f, m / 1000.0)

    members = {name: float(x[col]) for name, (col, *_ends) in links.items()}
    members["damper"] = 0.0                     # no velocity, no damper force
    body_of = {"spring_inner": CHASSIS, "damper_inner": CHASSIS, "upright": "upright",
               **{end: body for _c, a, ba, b, bb in links.values()
                  for end, body in ((a, ba), (b, bb))},
               "damper_outer": attach["damper_outer"]}
    upright, chassis = member_end_forces(members, p, body_of)
    for point, (cols, _body_a, body_b) in balls.items():
        f = x[cols]
        if body_b == "upright":
            upright[point] = jf(point, -f)
        elif body_b == CHASSIS:
            chassis[point] = jf(point, -f)
    for _body, (first, c1, second, c2) in hinges.items():
        chassis[first] = jf(first, -x[c1])
        chassis[second] = jf(second, -x[c2])
    rack_force = None
    if "rack" in wrenches:
        fc, mc, point = wrenches["rack"]
        chassis[point] = jf(point, -x[fc], -x[mc])
        rack_force = float(x[fc][1])
    if "arb" in wrenches:
        fc, mc, point = wrenches["arb"]
        chassis[point] = jf(point, -x[fc], -x[mc])
    if "strut" in wrenches:
        fc, mc, point = wrenches["strut"]
        upright[point] = jf(point, x[fc], x[mc])
    return CornerLoads(
        travel_mm=state.travel_mm, rack_mm=state.rack_mm, load=load, axial_split=share,
        members_N=members, upright_joints=upright, chassis_pickups=chassis, joint_wrenches={},
        rack_force_N=rack_force, spin_torque_to_chassis_Nm=to_chassis / 1000.0,
        residual_N=residual / 1000.0)
