"""The one result of a corner solve: a :class:`Motion` (arrays over N solved
states) and its rows, :class:`State`.

A motion holds, per state, the inputs (wheel travel, rack), the configuration
q and its exact tangents dq/d(travel), dq/d(rack), the world position of every
hardpoint (mm), its velocity per mm of wheel travel and per mm of rack (mm/mm),
the angular velocity of each moving body per mm of travel and of rack (rad/mm),
the wheel spin axis, the contact point, the revolute joint angles, the closure
residual and the Newton iterations. ISO vehicle frame, body fixed, mm.

A motion is also a warm start: ``Linkage.solve_path(..., start=motion)``
continues from its last state with the predictor history it ended with, and
``start=motion[i]`` from state i alone. This module imports no solver.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np

from suspkit.linkage.topology import CHASSIS

#: (x, y, z) -> (x, -y, z) for positions and velocities (a polar vector).
_MIRROR = np.array([1.0, -1.0, 1.0])
#: the same reflection applied to an angular velocity (an axial vector).
_MIRROR_AXIAL = np.array([-1.0, 1.0, -1.0])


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
class State:
    """One solved state of a corner: positions (mm) of every hardpoint plus
    "wheel_center" and "contact", their velocities per mm of travel, the
    bodies' angular velocities per mm of travel (rad/mm), the unit outboard
    spin axis and the closure residual (mm). ``q`` / ``tangent`` are the
    configuration and its exact tangent (None for a mirrored state, which no
    linkage solved)."""

    travel_mm: float
    rack_mm: float
    points_mm: dict[str, np.ndarray]
    velocity_per_travel: dict[str, np.ndarray]
    omega_per_travel: dict[str, np.ndarray]
    spin_axis: np.ndarray
    closure_residual_mm: float
    q: np.ndarray | None = None
    tangent: np.ndarray | None = None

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
    ``continuation`` is None for a mirrored motion (:meth:`mirrored`)."""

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
            tangent=None if self.tangent is None else self.tangent[i].copy())

    def __iter__(self):
        return (self[i] for i in range(len(self)))

    def mirrored(self) -> Motion:
        """The mirror image (y -> -y) of this motion: the motion of the mirrored
        corner at the same inputs (exact for a mirror-symmetric axle at rack 0).
        Revolute angles change sign (a mirrored axis turns the other way); it
        carries no configuration, so it is no warm start."""
        def polar(d):
            return {k: v * _MIRROR for k, v in d.items()}

        def axial(d):
            return {k: v * _MIRROR_AXIAL for k, v in d.items()}

        return replace(
            self, points_mm=polar(self.points_mm),
            velocity_per_travel=polar(self.velocity_per_travel),
            velocity_per_rack=polar(self.velocity_per_rack),
            omega_per_travel=axial(self.omega_per_travel),
            omega_per_rack=axial(self.omega_per_rack), spin_axis=self.spin_axis * _MIRROR,
            joint_angle_rad={k: -v for k, v in self.joint_angle_rad.items()},
            y_sign=-self.y_sign, q=None, tangent=None, continuation=None)


def concatenate(motions: list[Motion]) -> Motion:
    """Join motions of the same corner in order (arrays and dicts of arrays
    concatenated along the state axis; the last one's continuation)."""
    joined = {}
    for f in fields(Motion):
        values = [getattr(m, f.name) for m in motions]
        first = values[0]
        if f.name == "continuation":
            joined[f.name] = values[-1]
        elif isinstance(first, dict):
            joined[f.name] = {k: np.concatenate([v[k] for v in values]) for k in first}
        elif isinstance(first, np.ndarray):
            joined[f.name] = np.concatenate(values)
        else:
            joined[f.name] = first
    return Motion(**joined)


def evaluate_motion(linkage, travel: np.ndarray, rack: np.ndarray, q: np.ndarray,
                    placements: np.ndarray, jacobian: np.ndarray, tangent: np.ndarray,
                    residual: np.ndarray, iterations: np.ndarray,
                    continuation: Continuation) -> Motion:
    """The motion of ``linkage`` (a :class:`~suspkit.linkage.solver.Linkage`)
    from its solver's raw arrays over N states: ``placements`` (N, B, 4, 4)
    world placements of ``linkage.bodies`` (mm), ``jacobian`` (N, 6, nv) world
    joint Jacobian (linear rows first), ``tangent`` (N, nv, 2) exact
    [dq/dtravel, dq/drack] per mm."""
    corner = linkage.corner
    pl = linkage.pin
    n = len(travel)
    twists_t, twists_r = {}, {}
    for body in linkage.bodies:
        mask = pl.support_mask[body]
        J = jacobian[:, :, mask]
        twists_t[body] = np.einsum("nij,nj->ni", J, tangent[:, mask, 0])
        twists_r[body] = np.einsum("nij,nj->ni", J, tangent[:, mask, 1])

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
        k = linkage.bodies.index(body)
        H = placements[:, k]
        p = np.einsum("nij,j->ni", H[:, :3, :3], p0 - pl.origin_mm[body]) + H[:, :3, 3]
        points[name] = p
        vel_t[name] = _point_velocity(twists_t[body], p)
        vel_r[name] = _point_velocity(twists_r[body], p)

    k_up = linkage.bodies.index("upright")
    spin = np.einsum("nij,j->ni", placements[:, k_up, :3, :3], corner.spin_axis_design())
    contact = wheel_contact_point(points["wheel_center"], spin, corner.wheel_radius_mm)
    points["contact"] = contact
    vel_t["contact"] = _point_velocity(twists_t["upright"], contact)
    vel_r["contact"] = _point_velocity(twists_r["upright"], contact)

    angles = {}
    model = pl.model
    for spec in linkage.topology.joints:
        if spec.kind == "revolute":
            angles[spec.body] = q[:, model.idx_qs[pl.joint_id[spec.body]]].copy()
    return Motion(
        travel_mm=travel, rack_mm=rack, points_mm=points,
        velocity_per_travel=vel_t, velocity_per_rack=vel_r,
        omega_per_travel={b: t[:, 3:] for b, t in twists_t.items()},
        omega_per_rack={b: t[:, 3:] for b, t in twists_r.items()},
        spin_axis=spin, joint_angle_rad=angles, residual_mm=residual,
        iterations=iterations, y_sign=corner.y_sign, q=q, tangent=tangent,
        continuation=continuation)


def _point_velocity(twist_world: np.ndarray, point: np.ndarray) -> np.ndarray:
    """Velocity of a body-fixed point from the body's world-frame twist
    (linear part = velocity of the body point at the world origin)."""
    return twist_world[:, :3] + _cross(twist_world[:, 3:], point)


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise a x b of (N, 3) arrays: np.cross's products and differences
    without its per-call axis handling (this runs once per point per path)."""
    out = np.empty_like(b)
    np.subtract(a[:, 1] * b[:, 2], a[:, 2] * b[:, 1], out=out[:, 0])
    np.subtract(a[:, 2] * b[:, 0], a[:, 0] * b[:, 2], out=out[:, 1])
    np.subtract(a[:, 0] * b[:, 1], a[:, 1] * b[:, 0], out=out[:, 2])
    return out


def wheel_contact_point(center: np.ndarray, spin_axis: np.ndarray,
                        radius_mm: float) -> np.ndarray:
    """Lowest point of the rim circle (radius about the wheel center, in the
    wheel plane): a rigid tire's contact point, (N, 3) mm."""
    down = np.array([0.0, 0.0, -1.0])
    in_plane = down - np.einsum("ni,i->n", spin_axis, down)[:, None] * spin_axis
    in_plane /= np.linalg.norm(in_plane, axis=1, keepdims=True)
    return center + radius_mm * in_plane
