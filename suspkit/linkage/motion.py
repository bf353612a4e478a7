"""Positions and exact first-order motion of every hardpoint along a solved path.

From a :class:`~suspkit.linkage.solver.PathSolution` (body placements, world
joint Jacobians, tangents dq/d(travel) and dq/d(rack)) this computes, as arrays
over the N states: the world position of every hardpoint (mm), its velocity per
mm of wheel travel and per mm of rack (mm/mm), the upright's angular velocity
per mm of travel and of rack (rad/mm), the wheel spin axis and the contact
point. ISO vehicle frame, body fixed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from suspkit.linkage.solver import Linkage, PathSolution
from suspkit.linkage.topology import CHASSIS


@dataclass
class CornerMotion:
    """Arrays over N states of one corner (ISO frame, mm, rad)."""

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

    def __len__(self) -> int:
        return len(self.travel_mm)


def corner_motion(linkage: Linkage, sol: PathSolution) -> CornerMotion:
    """Evaluate every hardpoint's position and velocity along ``sol``."""
    corner = linkage.corner
    pl = linkage.pin
    n = len(sol.travel_mm)
    twists_t, twists_r = {}, {}
    for body in sol.bodies:
        mask = pl.support_mask[body]
        J = sol.jacobian[:, :, mask]
        twists_t[body] = np.einsum("nij,nj->ni", J, sol.dq_dtravel[:, mask])
        twists_r[body] = np.einsum("nij,nj->ni", J, sol.dq_drack[:, mask])

    points, vel_t, vel_r = {}, {}, {}
    local_points = dict(corner.points)
    local_points["wheel_center"] = corner.wheel_center_mm
    for name, p0 in local_points.items():
        body = linkage.point_body(name) if name != "wheel_center" else "upright"
        if body == CHASSIS:
            points[name] = np.broadcast_to(p0, (n, 3)).copy()
            vel_t[name] = np.zeros((n, 3))
            vel_r[name] = np.zeros((n, 3))
            continue
        k = sol.bodies.index(body)
        H = sol.placements[:, k]
        p = np.einsum("nij,j->ni", H[:, :3, :3], p0 - pl.origin_mm[body]) + H[:, :3, 3]
        points[name] = p
        vel_t[name] = _point_velocity(twists_t[body], p)
        vel_r[name] = _point_velocity(twists_r[body], p)

    k_up = sol.bodies.index("upright")
    spin = np.einsum("nij,j->ni", sol.placements[:, k_up, :3, :3], corner.spin_axis_design())
    contact = wheel_contact_point(points["wheel_center"], spin, corner.wheel_radius_mm)
    points["contact"] = contact
    vel_t["contact"] = _point_velocity(twists_t["upright"], contact)
    vel_r["contact"] = _point_velocity(twists_r["upright"], contact)

    angles = {}
    model = pl.model
    for spec in linkage.topology.joints:
        if spec.kind == "revolute":
            angles[spec.body] = sol.q[:, model.idx_qs[pl.joint_id[spec.body]]].copy()
    return CornerMotion(
        travel_mm=sol.travel_mm, rack_mm=sol.rack_mm, points_mm=points,
        velocity_per_travel=vel_t, velocity_per_rack=vel_r,
        omega_per_travel={b: t[:, 3:] for b, t in twists_t.items()},
        omega_per_rack={b: t[:, 3:] for b, t in twists_r.items()},
        spin_axis=spin, joint_angle_rad=angles, residual_mm=sol.residual_mm,
        iterations=sol.iterations, y_sign=corner.y_sign)


def concatenate_motions(motions: list[CornerMotion]) -> CornerMotion:
    """Join motions of the same corner in order (arrays and dicts of arrays
    concatenated along the state axis)."""
    first = motions[0]
    joined = {}
    for name, value in vars(first).items():
        if isinstance(value, dict):
            joined[name] = {k: np.concatenate([getattr(m, name)[k] for m in motions])
                            for k in value}
        elif isinstance(value, np.ndarray):
            joined[name] = np.concatenate([getattr(m, name) for m in motions])
        else:
            joined[name] = value
    return CornerMotion(**joined)


def _point_velocity(twist_world: np.ndarray, point: np.ndarray) -> np.ndarray:
    """Velocity of a body-fixed point from the body's world-frame twist
    (linear part = velocity of the body point at the world origin)."""
    return twist_world[:, :3] + np.cross(twist_world[:, 3:], point)


def wheel_contact_point(center: np.ndarray, spin_axis: np.ndarray,
                        radius_mm: float) -> np.ndarray:
    """Lowest point of the rim circle (radius about the wheel center, in the
    wheel plane): a rigid tire's contact point, (N, 3) mm."""
    down = np.array([0.0, 0.0, -1.0])
    in_plane = down - np.einsum("ni,i->n", spin_axis, down)[:, None] * spin_axis
    in_plane /= np.linalg.norm(in_plane, axis=1, keepdims=True)
    return center + radius_mm * in_plane


@dataclass
class State:
    """One solved state of a corner: positions (mm) of every hardpoint plus
    "wheel_center" and "contact", the unit outboard spin axis, the closure
    residual (mm), and the exact first-order motion per mm of travel."""

    travel_mm: float
    rack_mm: float
    points_mm: dict[str, np.ndarray]
    velocity_per_travel: dict[str, np.ndarray]
    omega_per_travel: dict[str, np.ndarray]
    spin_axis: np.ndarray
    closure_residual_mm: float


def state_at(motion: CornerMotion, i: int) -> State:
    """Row ``i`` of a :class:`CornerMotion` as a :class:`State`."""
    return State(
        travel_mm=float(motion.travel_mm[i]), rack_mm=float(motion.rack_mm[i]),
        points_mm={k: v[i].copy() for k, v in motion.points_mm.items()},
        velocity_per_travel={k: v[i].copy() for k, v in motion.velocity_per_travel.items()},
        omega_per_travel={k: v[i].copy() for k, v in motion.omega_per_travel.items()},
        spin_axis=motion.spin_axis[i].copy(), closure_residual_mm=float(motion.residual_mm[i]))
