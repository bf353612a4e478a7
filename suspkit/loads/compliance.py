"""Elastokinematics of a corner: the small-load compliance of the linkage at
a solved state, with bushings at the chassis mounts and elastic links.

Every rigid body (arms, upright, rack, rocker, strut) gets a small
displacement twist (t, theta) (world frame; a body point p moves by
t + theta x p). Bushings are springs between a body and the chassis in their
pivot-axis frame (radial, axial, torsional, conical); elastic links (tie rod,
steering, push/pull rod) are axial springs; everything rigid is a linear
constraint: ball joints (3 rows), rigid hinges (the two pivots held, rotation
about the axis free), the rack's guide, the strut's slide, rigid links. The
rig holds the wheel center's height (the travel) and the body; the bar and the
spring then carry nothing (the travel does not change) and are left out.
Equilibrium is the KKT system [[K, C^T], [C, 0]] [x; mu] = [f; 0]: the exact
stiffness of the linearized problem, symmetric, so the compliance matrix at
the contact patch is symmetric (Maxwell-Betti). The preload's geometric
stiffness (a large-load, nonlinear solve) is not modelled.

Units: mm, N, rad inside; K&C results per kN (deg/kN, mm/kN) and per kN m.
Signs: steer + = left (ISO yaw), camber per the spec (negative = top
inboard), forces ISO at the contact point.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from suspkit import metrics
from suspkit.hardpoints import Corner
from suspkit.linkage import State
from suspkit.loads.bushings import Bushing, Compliances

CHASSIS = "chassis"
RIGID = None


def _skew(p: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -p[2], p[1]], [p[2], 0.0, -p[0]], [-p[1], p[0], 0.0]])


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def _normals(axis: np.ndarray) -> np.ndarray:
    """(2, 3): two unit vectors normal to ``axis`` and to each other."""
    ref = np.array([0.0, 0.0, 1.0]) if abs(axis[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    a = _unit(np.cross(axis, ref))
    return np.array([a, np.cross(axis, a)])


class ElasticAssembly:
    """Rigid bodies with small displacements, springs and linear constraints."""

    def __init__(self, bodies: list[str]):
        self.index = {b: 6 * i for i, b in enumerate(bodies)}
        self.n = 6 * len(bodies)
        self.K = np.zeros((self.n, self.n))
        self.rows: list[np.ndarray] = []

    def point_map(self, body: str, p: np.ndarray) -> np.ndarray:
        """(3, n): displacement of the body point at p (zero for the chassis)."""
        B = np.zeros((3, self.n))
        if body != CHASSIS:
            i = self.index[body]
            B[:, i:i + 3] = np.eye(3)
            B[:, i + 3:i + 6] = -_skew(p)
        return B

    def rotation_map(self, body: str) -> np.ndarray:
        R = np.zeros((3, self.n))
        if body != CHASSIS:
            i = self.index[body]
            R[:, i + 3:i + 6] = np.eye(3)
        return R

    def relative(self, a: str, b: str, p: np.ndarray) -> np.ndarray:
        return self.point_map(a, p) - self.point_map(b, p)

    def spring(self, D: np.ndarray, k: float | None) -> None:
        """A spring on the deformation rows D (m, n) with stiffness k (rigid: None)."""
        if k is None:
            self.rows.extend(np.atleast_2d(D))
        else:
            D = np.atleast_2d(D)
            self.K += k * D.T @ D

    def solve(self, loads: np.ndarray) -> np.ndarray:
        """Displacements (n, m) under the generalized loads (n, m)."""
        C = np.array(self.rows) if self.rows else np.zeros((0, self.n))
        m = len(C)
        A = np.zeros((self.n + m, self.n + m))
        A[:self.n, :self.n] = self.K
        A[:self.n, self.n:] = C.T
        A[self.n:, :self.n] = C
        rhs = np.zeros((self.n + m, loads.shape[1]))
        rhs[:self.n] = loads
        return np.linalg.solve(A, rhs)[:self.n]


def _bushing(asm: ElasticAssembly, body: str, p: np.ndarray, axis: np.ndarray,
             bushing: Bushing | None, rigid_axial: bool = True) -> None:
    """A chassis mount of ``body`` at p with its axis; None = rigid (the axial
    row only when ``rigid_axial``: a hinge's second pivot leaves it free)."""
    D = asm.relative(body, CHASSIS, p)
    normals = _normals(axis)
    if bushing is None:
        asm.spring(normals @ D, RIGID)
        if rigid_axial:
            asm.spring(axis @ D, RIGID)
        return
    asm.spring(normals @ D, bushing.radial_N_per_mm)
    asm.spring(axis @ D, bushing.axial_N_per_mm)
    R = asm.rotation_map(body)
    per_deg = 1000.0 * 180.0 / math.pi        # N m/deg -> N mm/rad
    if bushing.torsional_Nm_per_deg:
        asm.spring(axis @ R, bushing.torsional_Nm_per_deg * per_deg)
    if bushing.conical_Nm_per_deg:
        asm.spring(normals @ R, bushing.conical_Nm_per_deg * per_deg)


def build_assembly(corner: Corner, state: State, comp: Compliances) -> ElasticAssembly:
    """The linear elastic model of ``corner`` at ``state``."""
    p = state.points_mm
    bodies = ["lca", "upright"]
    bodies += ["strut"] if corner.type == "macpherson" else ["uca"]
    if corner.steered:
        bodies.append("rack")
    if corner.has_rocker:
        bodies.append("rocker")
    asm = ElasticAssembly(bodies)
    b = comp.bushings

    def hinge(body: str, first: str, second: str) -> None:
        axis = _unit(p[first] - p[second])
        both_rigid = first not in b and second not in b
        _bushing(asm, body, p[first], axis, b.get(first))
        _bushing(asm, body, p[second], axis, b.get(second), rigid_axial=not both_rigid)

    def ball(point: str, a: str, c: str) -> None:
        asm.spring(asm.relative(a, c, p[point]), RIGID)

    def link(a_point: str, a_body: str, b_point: str, b_body: str, k: float | None) -> None:
        u = _unit(p[b_point] - p[a_point])
        asm.spring(u @ asm.point_map(b_body, p[b_point]) - u @ asm.point_map(a_body, p[a_point]),
                   k)

    hinge("lca", "lca_front", "lca_rear")
    ball("lca_outer", "lca", "upright")
    if corner.type == "macpherson":
        axis = _unit(p["strut_top"] - p["strut_lower"])
        _bushing(asm, "strut", p["strut_top"], axis, b.get("strut_top"))
        # the strut slides in the upright: no relative rotation, no sideways motion
        rel = asm.relative("upright", "strut", p["strut_lower"])
        asm.spring(_normals(axis) @ rel, RIGID)
        asm.spring(asm.rotation_map("upright") - asm.rotation_map("strut"), RIGID)
    else:
        hinge("uca", "uca_front", "uca_rear")
        ball("uca_outer", "uca", "upright")
    inner_body = "rack" if corner.steered else CHASSIS
    link("tie_rod_inner", inner_body, "tie_rod_outer", "upright", comp.tie_rod_N_per_mm)
    if corner.steered:
        # the rack's guide (rigid), its travel held by the steering system
        y = np.array([0.0, 1.0, 0.0])
        D = asm.relative("rack", CHASSIS, p["tie_rod_inner"])
        asm.spring(np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]) @ D, RIGID)
        asm.spring(asm.rotation_map("rack"), RIGID)
        asm.spring(y @ D, comp.steering_N_per_mm)
    if corner.has_rocker:
        hinge("rocker", "rocker_pivot", "rocker_axis")
        link("rod_outer", corner.attach["rod_outer"], "rod_inner", "rocker", comp.rod_N_per_mm)
    # the rig holds the wheel center's height
    asm.spring(asm.point_map("upright", p["wheel_center"])[2], RIGID)
    return asm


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
    """(6, 6) compliance at the contact point (module doc)."""
    asm = build_assembly(corner, state, comp)
    c = state.points_mm["contact"]
    P = np.vstack([asm.point_map("upright", c), asm.rotation_map("upright")])  # (6, n)
    x = asm.solve(P.T)
    return P @ x


def kc_at(corner: Corner, state: State, comp: Compliances) -> KandC:
    """The K&C values of one state."""
    G = contact_compliance(corner, state, comp)
    spin, ys = state.spin_axis[None, :], corner.y_sign

    def angle_rates(column: int) -> tuple[float, float]:
        camber, toe = metrics.camber_toe_rates_deg_per_mm(spin, G[3:, column][None, :], ys)
        return float(-toe[0] * ys) * 1000.0, float(camber[0]) * 1000.0   # steer + left

    steer_y, camber_y = angle_rates(1)
    steer_x, camber_x = angle_rates(0)
    steer_mz, _ = angle_rates(5)
    wc = state.points_mm["wheel_center"] - state.points_mm["contact"]
    # wheel-center displacement = contact displacement + rotation x (wc - contact)
    move = G[:3] + np.cross(G[3:].T, wc).T
    return KandC(
        travel_mm=state.travel_mm, matrix=G,
        steer_per_lateral_deg_per_kN=steer_y, steer_per_longitudinal_deg_per_kN=steer_x,
        steer_per_aligning_deg_per_kNm=steer_mz * 1000.0,
        camber_per_lateral_deg_per_kN=camber_y, camber_per_longitudinal_deg_per_kN=camber_x,
        wheel_center_lateral_mm_per_kN=float(move[1, 1]) * 1000.0,
        wheel_center_longitudinal_mm_per_kN=float(move[0, 0]) * 1000.0)


def loaded_angles_deg(corner: Corner, state: State, comp: Compliances,
                      load_N_Nmm: np.ndarray) -> tuple[float, float]:
    """(camber, toe) in deg of ``state`` under a contact load (Fx, Fy, Fz N,
    Mx, My, Mz N mm), kinematic plus compliant to first order."""
    G = contact_compliance(corner, state, comp)
    rotation = G[3:] @ load_N_Nmm
    spin = state.spin_axis
    axis = spin + np.cross(rotation, spin)
    axis /= np.linalg.norm(axis)
    camber, toe = metrics.camber_toe_deg(axis[None, :], corner.y_sign)
    return float(camber[0]), float(toe[0])
