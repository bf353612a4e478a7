"""Dependent axles on the main path: one Pinocchio mechanism carrying both
wheels (:mod:`suspkit.linkage.axle_templates`), solved by the compiled
kinematics kernel (:func:`suspkit.linkage.kernel.walk`) with two wheel-center
drivers (left, right), and what it reports.

Inputs: ``travel_left_mm`` / ``travel_right_mm`` = each wheel center's z
relative to its design value, along body z (+ = bump). The twist beam's
center section turns, as a third driven coordinate, by the rigid turn about
its bushing line that gives the mean wheel travel (docs/axles.md: the mean
travel is the beam's rotation, the difference its twist).

Frame ISO 8855 vehicle frame (x forward, y left, z up), body fixed; mm and
degrees. Every rate comes from the exact tangent of the converged square
system, no finite differences. Signs (those of docs/axles.md):

- roll center: the front-view point (plane x = the design wheel centers' x)
  about which the axle's motion under opposite wheel travel (d left = -d
  right) is a pure rotation; for the twist beam the crossing of the two
  lines from each contact patch through its wheel's front-view instant center;
- body roll relative to the axle = minus the axle's roll relative to the body
  (ISO: + left side up); for the twist beam -(d left - d right) / track;
- roll steer: axle yaw (+ nose left) per degree of body roll (the twist
  beam: the wheels' mean yaw);
- axle angles: yaw, pitch (+ about +y: nose down, the pinion angle change),
  roll (+ left up), Z-Y-X angles of the axle body's rotation;
- camber relative to the body: static minus (left) / plus (right) the roll
  of the wheel's body (+ top out);
- motion ratios: compression (+) of the spring / damper per mm of that
  wheel's travel, the other wheel held;
- side-view instant center of equal travel (anti-squat / anti-lift geometry).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from suspkit.axle_file import AxleFile, is_axle_file, load_axle
from suspkit.errors import LinkageLockupError, SuspkitInputError
from suspkit.hardpoints import named_file
from suspkit.linkage import backend, kernel
from suspkit.linkage.axle_templates import AxleTemplate, axle_template, build_axle_topology
from suspkit.linkage.axle_templates import axle_points as template_points
from suspkit.linkage.model import PinocchioLinkage, assemble, numbering
from suspkit.linkage.solver import (
    HISTORY,
    MAX_ITERATIONS,
    MAX_STEP_MM,
    MIN_STEP_MM,
    SINGULAR_RATIO,
    TOLERANCE_MM,
    kernel_geometry,
    kernel_structure,
)
from suspkit.linkage.topology import CHASSIS

SIDES = ("left", "right")
RANK_TOL = 1e-9          # singular values below this share of the largest: rank lost
_DIRECTIONS = {"roll": (1.0, -1.0), "bump": (1.0, 1.0), "left": (1.0, 0.0), "right": (0.0, 1.0)}


@dataclass(frozen=True)
class DependentMotion:
    """A dependent axle along S states of left / right wheel-center travel
    (mm). Arrays (S,); vehicle frame, body fixed, mm and degrees (module
    docstring for every sign). The fields of the reference's
    ``AxleMotion`` (the same names and meanings), and:

    - ``roll_camber_deg_per_deg``: the left wheel's camber change relative to
      the body per degree of body roll (1 for a rigid axle: its wheels keep
      their camber to the road);
    - ``fvsa_mm``: the left wheel's front-view swing arm under opposite
      travel (wheel center y minus its instant center's y);
    - ``upper_bind_left_mm`` / ``_right_mm``: the length change of each link
      the mechanism replaced by an equivalent (parallel 4-link), else 0;
    - ``residual_mm``: the closure residual of each state;
    - ``points_mm``: every point of the mechanism, name -> (S, 3);
    - ``spin_axis_left`` / ``_right``: each wheel's unit outboard spin axis
      (S, 3), its design axis (static camber and toe, :func:`design_spin_axis`)
      turned with the body carrying the wheel."""

    travel_left_mm: np.ndarray
    travel_right_mm: np.ndarray
    roll_center_y_mm: np.ndarray
    roll_center_z_mm: np.ndarray
    roll_steer_deg_per_deg: np.ndarray
    lateral_shift_mm: np.ndarray
    axle_yaw_deg: np.ndarray
    axle_pitch_deg: np.ndarray
    axle_roll_deg: np.ndarray
    wheelbase_change_left_mm: np.ndarray
    wheelbase_change_right_mm: np.ndarray
    camber_left_deg: np.ndarray
    camber_right_deg: np.ndarray
    spring_mr_left: np.ndarray
    spring_mr_right: np.ndarray
    damper_mr_left: np.ndarray
    damper_mr_right: np.ndarray
    side_ic_x_mm: np.ndarray
    side_ic_z_mm: np.ndarray
    upper_bind_left_mm: np.ndarray
    upper_bind_right_mm: np.ndarray
    roll_camber_deg_per_deg: np.ndarray
    fvsa_mm: np.ndarray
    residual_mm: np.ndarray
    points_mm: MappingProxyType
    spin_axis_left: np.ndarray
    spin_axis_right: np.ndarray


def design_spin_axis(axle: AxleFile, side: str) -> np.ndarray:
    """Unit outboard spin axis (3,) of ``side``'s wheel at design from the
    file's static camber (- = top in: the outboard end tips up) and toe (+ =
    toe-in: the front of the wheel points inboard), the right the mirror of
    the left (vehicle frame)."""
    gamma, delta = math.radians(axle.static_camber_deg), math.radians(axle.static_toe_deg)
    sign = 1.0 if side == "left" else -1.0
    return np.array([math.sin(delta) * math.cos(gamma), sign * math.cos(delta) * math.cos(gamma),
                     -math.sin(gamma)])


@dataclass(frozen=True)
class AxleRollValues:
    """What a vehicle model takes from a dependent axle at design (mm, deg):
    ``roll_center_height_mm`` the kinematic roll center above the ground
    (mean wheel-center z minus the wheel radius); ``roll_steer_deg_per_deg``
    axle yaw (+ nose left) per degree of body roll (ISO, + left side up);
    ``roll_camber_deg_per_deg`` the wheels' camber change relative to the
    road per degree of body roll (0 for a rigid axle); ``spring_motion_ratio``
    spring compression per mm of its wheel's travel, the other wheel held (the
    mean of the two sides: one value per axle, as the vehicle models take it);
    ``track_mm`` the wheel centers' lateral distance."""

    roll_center_height_mm: float
    roll_steer_deg_per_deg: float
    roll_camber_deg_per_deg: float
    spring_motion_ratio: float
    track_mm: float


def _skew_rate(rotation: np.ndarray, omega: np.ndarray) -> np.ndarray:
    """dR of a rotation R (3, 3) under the world angular velocity omega."""
    w = np.array([[0.0, -omega[2], omega[1]], [omega[2], 0.0, -omega[0]],
                  [-omega[1], omega[0], 0.0]])
    return w @ rotation


def _zyx(rotation: np.ndarray) -> tuple[float, float, float]:
    """Z-Y-X (yaw, pitch, roll) angles of a rotation, rad."""
    return (math.atan2(rotation[1, 0], rotation[0, 0]), math.asin(-rotation[2, 0]),
            math.atan2(rotation[2, 1], rotation[2, 2]))


def _roll_rate(rotation: np.ndarray, omega: np.ndarray) -> float:
    """d(Z-Y-X roll) of a rotation under the angular velocity omega."""
    d = _skew_rate(rotation, omega)
    r21, r22 = rotation[2, 1], rotation[2, 2]
    return float((r22 * d[2, 1] - r21 * d[2, 2]) / (r21 * r21 + r22 * r22))


def _front_view_center(omega: np.ndarray, v0: np.ndarray, x_mm: float) -> tuple[float, float]:
    """(y, z) of the point of the plane x = x_mm whose velocity has no y and no z
    part under the twist (omega, v0 at the world origin)."""
    a = np.array([[0.0, -omega[0]], [omega[0], 0.0]])
    b = -np.array([v0[1] + omega[2] * x_mm, v0[2] - omega[1] * x_mm])
    y, z = np.linalg.solve(a, b)
    return float(y), float(z)


def _side_view_center(omega: np.ndarray, v0: np.ndarray) -> tuple[float, float]:
    """(x, z) of the point of the plane y = 0 whose velocity has no x and no z part."""
    a = np.array([[0.0, omega[1]], [-omega[1], 0.0]])
    b = -np.array([v0[0], v0[2]])
    x, z = np.linalg.solve(a, b)
    return float(x), float(z)


def _line_crossing(p1, q1, p2, q2) -> tuple[float, float]:
    """Crossing of the front-view lines p1 -> q1 and p2 -> q2 ((y, z) each)."""
    d1, d2 = np.subtract(q1, p1), np.subtract(q2, p2)
    s = np.linalg.solve(np.column_stack([d1, -d2]), np.subtract(p2, p1))
    y, z = np.asarray(p1) + s[0] * d1
    return float(y), float(z)


def _free_motion(omega: np.ndarray, v0: np.ndarray, center: np.ndarray, half_track: float
                 ) -> str:
    """Words for the axle's largest motion (omega, v0 at the origin) about
    ``center``: translations in mm, rotations as mm at half the track."""
    vc = v0 + np.cross(omega, center)
    sizes = (("move fore and aft", abs(vc[0])), ("move laterally", abs(vc[1])),
             ("move vertically", abs(vc[2])), ("roll", abs(omega[0]) * half_track),
             ("pitch", abs(omega[1]) * half_track), ("yaw", abs(omega[2]) * half_track))
    return max(sizes, key=lambda item: item[1])[0]


class DependentAxle:
    """A dependent axle file solved as one mechanism on the main path (module
    docstring). Building it runs the load-time lock / free check
    (:meth:`_check_mobility`); :meth:`solve` is the one solve."""

    def __init__(self, axle: AxleFile):
        self.axle = axle
        self.template: AxleTemplate = axle_template(axle)
        self.topology = build_axle_topology(axle)
        self.numbers = numbering(self.topology)
        self._pin: PinocchioLinkage | None = None       # built on first use (.pin)
        numbers = self.numbers
        self.nv, self.nq = numbers.nv, numbers.nq
        self.points = template_points(axle, self.template)
        structure, loop_bodies, self._index = kernel_structure(self.topology, numbers)
        origin = numbers.origin_mm
        wheels = self.template.wheel_bodies
        centers = [self.points[f"wc_{side}"] for side in SIDES]
        self._turn_q = self._turn_v = -1
        if self.template.turned is not None:
            k = numbers.joint_id[self.template.turned] - 1
            self._turn_q, self._turn_v = int(numbers.idx_q[k]), int(numbers.idx_v[k])
        # each wheel center in its body's frame, and its design z (kernel.evaluate)
        drivers = (np.array([self._index[b] for b in wheels], dtype=np.int64),
                   np.array([[*(c - origin[b]), c[2]] for c, b in zip(centers, wheels,
                                                                    strict=True)]),
                   self._turn_q, self._turn_v)
        self._kernel = (*structure, *kernel_geometry(self.topology, numbers, loop_bodies),
                        *drivers)
        self._n_loop_rows = 3 * len(self.topology.loops)
        self._n_inputs = 3                   # left, right, the turned coordinate
        rows = self._n_loop_rows + 2 + (self._turn_q >= 0)
        if rows != self.nv:
            raise SuspkitInputError(
                f"axle mechanism has {self.nv} joint freedoms but {rows} equations "
                f"(internal template error for type {axle.type})", source=axle.source,
                key="type")
        n_joints = len(self.topology.joints)
        self._rows = np.arange(n_joints, dtype=np.int64)
        self._buffers = (np.zeros((n_joints, 3, 3)), np.zeros((n_joints, 3)),
                         np.zeros((6, self.nv)), np.zeros((self.nv, self.nv)),
                         np.zeros(self.nv))
        self._support = np.array([self.numbers.support_mask[spec.body] for spec in
                                  self.topology.joints], dtype=float)
        self._turn_setup()
        self._det0 = self._check_mobility()
        self._settings = np.array([MAX_STEP_MM, MIN_STEP_MM, self._det0, SINGULAR_RATIO,
                                   MAX_ITERATIONS, TOLERANCE_MM ** 2])

    # -- the twist beam's turned coordinate --------------------------------------
    @property
    def pin(self) -> PinocchioLinkage:
        """The Pinocchio model of the axle's mechanism, built on first use (the
        solve runs the kernel on :attr:`numbers` alone; the tests check the kernel's
        rows against the model's constraint Jacobian)."""
        if self._pin is None:
            self._pin = assemble(self.topology)
        return self._pin

    def _turn_setup(self) -> None:
        """The constants of the turn giving a mean wheel travel m: turning both
        wheel centers by t about the turned joint's axis moves their mean z by
        C (cos t - 1) + S sin t (a rotation about a unit axis)."""
        self._turn = None
        if self.template.turned is None:
            return
        spec = next(j for j in self.topology.joints if j.body == self.template.turned)
        a, o = spec.axes[0], spec.origin_mm
        r = np.array([self.points[f"wc_{side}"] - o for side in SIDES])
        c = float(np.mean(r[:, 2] - a[2] * (r @ a)))
        s = float(np.mean(np.cross(a, r)[:, 2]))
        self._turn = (c, s)

    def _turned(self, mean_mm: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The turned coordinate (rad) and its rate per mm of mean travel, (S,)
        each; zeros without a turned body."""
        if self._turn is None:
            return np.zeros_like(mean_mm), np.zeros_like(mean_mm)
        c, s = self._turn
        radius = math.hypot(s, c)
        reach = (mean_mm + c) / radius
        if np.any(np.abs(reach) >= 1.0):
            bad = float(mean_mm[np.argmax(np.abs(reach))])
            raise LinkageLockupError(f"the {self.template.turned} cannot turn to a mean wheel "
                                     f"travel of {bad:+.2f} mm", source=self.axle.source,
                                     travel_mm=bad)
        sign = 1.0 if s > 0.0 else -1.0
        angle = sign * (np.arcsin(reach) - math.asin(c / radius))
        rate = sign / np.sqrt(radius * radius - (mean_mm + c) ** 2)
        return angle, rate

    # -- evaluation and the load-time check --------------------------------------
    def _evaluate(self, q: np.ndarray, inputs: np.ndarray) -> float:
        rotation, translation, jac, system, minus_r = self._buffers
        return backend.kernel().evaluate(*self._kernel, q, inputs, rotation, translation, jac,
                                         system, minus_r, np.zeros(kernel.SCRATCH))

    def _loop_link(self, k: int) -> str:
        """The link (or body) whose ball joint closes loop k."""
        loop = self.topology.loops[k]
        return next((link.body for link in self.topology.links if link.outer == loop.point),
                    loop.body_a)

    def _check_mobility(self) -> float:
        """The design closes; the loop rows have full rank (else the link whose
        rows repeat a constraint is named: the links lock the axle twice) and
        leave exactly the driven freedoms; with the driver rows the system is
        regular (else the motion left free with both wheel heights held is
        named). Returns det J at design."""
        axle = self.axle
        with backend.kernel().first_use:
            res = self._evaluate(self.numbers.q_design, np.zeros(self._n_inputs))
        system = self._buffers[3].copy()
        if not (np.all(np.isfinite(system)) and res < 1e-12):
            raise SuspkitInputError("the mechanism does not close at design",
                                    source=axle.source, key="type")
        loops = system[:self._n_loop_rows]
        driven = self.nv - self._n_loop_rows
        if len(loops):
            u, sv, _ = np.linalg.svd(loops)
            rank = int(np.sum(sv > RANK_TOL * sv[0]))
            if rank < len(loops):
                weight = np.abs(u[:, -1]).reshape(-1, 3).max(axis=1)
                link = self._loop_link(int(np.argmax(weight)))
                raise SuspkitInputError(
                    f"the links lock the axle twice: the {link} repeats a constraint of the "
                    f"others (rank {rank} of {len(loops)} loop rows; {self.nv - rank} freedoms "
                    f"left, {driven} driven)", source=axle.source, key="type")
        _, sv, vt = np.linalg.svd(system)
        if sv[-1] <= RANK_TOL * sv[0]:
            body = self.template.axle_body
            jac = self._buffers[2] * self.numbers.support_mask[body]
            twist = jac @ vt[-1]
            center = 0.5 * (self.points["wc_left"] + self.points["wc_right"])
            motion = _free_motion(twist[3:], twist[:3], center, 0.5 * axle.track_mm)
            raise SuspkitInputError(f"the axle is free to {motion} with both wheel heights "
                                    "held (the links do not locate it)", source=axle.source,
                                    key="type")
        lu = system.copy()
        return float(backend.kernel().lu_in_place(lu, np.zeros(self.nv, dtype=np.int64)))

    # -- the solve ------------------------------------------------------------------
    def solve(self, travel_left_mm, travel_right_mm) -> DependentMotion:
        """Solve the states (travel_left_mm[i], travel_right_mm[i]) in order,
        walking from the design pose; scalars broadcast. Raises
        :class:`LinkageLockupError` where a state cannot be reached."""
        return self.configurations(travel_left_mm, travel_right_mm)[0]

    def configurations(self, travel_left_mm, travel_right_mm
                       ) -> tuple[DependentMotion, np.ndarray]:
        """:meth:`solve`, and the solved joint coordinates (S, nq): the
        Pinocchio configuration of each state (:attr:`pin`; the loads'
        statics, :mod:`suspkit.loads.axle`)."""
        left, right = np.broadcast_arrays(np.atleast_1d(np.asarray(travel_left_mm, float)),
                                          np.atleast_1d(np.asarray(travel_right_mm, float)))
        if not (np.all(np.isfinite(left)) and np.all(np.isfinite(right))):
            raise SuspkitInputError("wheel travels must be finite numbers",
                                    source=self.axle.source)
        turn, turn_rate = self._turned(0.5 * (left + right))
        targets = np.column_stack([left, right, turn])
        n = len(left)
        n_bodies = len(self.topology.joints)
        q_out = np.empty((n, self.nq))
        tangents = np.empty((n, self.nv, self._n_inputs))
        jac = np.empty((n, 6, self.nv))
        rotations = np.empty((n, n_bodies + 1, 3, 3))
        translations = np.empty((n, n_bodies + 1, 3))
        rotations[:, -1], translations[:, -1] = np.eye(3), 0.0
        residual = np.empty(n)
        iterations = np.empty(n, dtype=np.int64)
        rotation, translation, jac_now, system, minus_r = self._buffers
        q = self.numbers.q_design.copy()
        tangent = np.zeros((self.nv, self._n_inputs))
        history = np.zeros((HISTORY, self.nq))
        reaches = np.zeros((HISTORY + 1, self._n_inputs))
        held = np.zeros(self._n_inputs + 1)
        code = backend.kernel()
        with code.first_use:
            failed, diverged = code.walk(
                *self._kernel, q, tangent, history, reaches, held, targets,
                np.arange(n, dtype=np.int64), self._settings, self._rows, q_out, tangents, jac,
                rotations, translations, residual, iterations, rotation, translation, jac_now,
                system, minus_r, np.zeros((self.nv, self.nv)))
        if failed >= 0:
            why = ("no assembly beyond it: a link fully stretched" if diverged else
                   "the mechanism becomes singular there")
            raise LinkageLockupError(
                f"axle locks up at travel left {held[0]:+.2f} mm, right {held[1]:+.2f} mm "
                f"(requested {left[failed]:+.2f} / {right[failed]:+.2f} mm): {why}",
                source=self.axle.source, travel_mm=float(held[0]))
        # the turned coordinate follows the mean travel: fold its rate into the wheels' columns
        tangents[:, :, 0] += 0.5 * turn_rate[:, None] * tangents[:, :, 2]
        tangents[:, :, 1] += 0.5 * turn_rate[:, None] * tangents[:, :, 2]
        return self._report(left, right, rotations, translations, jac, tangents[:, :, :2],
                            np.sqrt(residual)), q_out

    # -- what is reported ------------------------------------------------------------
    def _report(self, left, right, rotations, translations, jac, tangents, residual
                ) -> DependentMotion:
        """The :class:`DependentMotion` of the solved states."""
        axle, template, origin = self.axle, self.template, self.numbers.origin_mm
        n = len(left)
        twists = np.zeros((2, len(self.topology.joints), n, 6))
        backend.kernel().body_twists(jac, np.ascontiguousarray(tangents), self._support, twists)
        index = self._index

        def placement(body: str):
            k = index[body]
            return rotations[:, k], translations[:, k]

        def position(name: str) -> np.ndarray:
            body = self.topology.point_body[name]
            if body == CHASSIS:
                return np.broadcast_to(self.points[name], (n, 3)).copy()
            rot, trans = placement(body)
            return trans + rot @ (self.points[name] - origin[body])

        def twist(body: str, direction: str) -> tuple[np.ndarray, np.ndarray]:
            """(omega, v0) (S, 3) each of ``body`` per unit of a travel direction."""
            if body == CHASSIS:
                return np.zeros((n, 3)), np.zeros((n, 3))
            a, b = _DIRECTIONS[direction]
            t = a * twists[0, index[body]] + b * twists[1, index[body]]
            return t[:, 3:], t[:, :3]

        def velocity(name: str, direction: str) -> np.ndarray:
            omega, v0 = twist(self.topology.point_body[name], direction)
            return v0 + np.cross(omega, position(name))

        points = {name: position(name) for name in self.points}
        wheel_l, wheel_r = template.wheel_bodies
        wc = {side: points[f"wc_{side}"] for side in SIDES}
        x_axle = 0.5 * (self.points["wc_left"][0] + self.points["wc_right"][0])
        out = {k: np.full(n, np.nan) for k in DependentMotion.__dataclass_fields__
               if k not in ("travel_left_mm", "travel_right_mm", "residual_mm", "points_mm",
                            "spin_axis_left", "spin_axis_right")}
        axle_rot = placement(template.axle_body)[0]
        w_roll = {side: twist(body, "roll") for side, body in zip(SIDES, template.wheel_bodies,
                                                                  strict=True)}
        w_bump = twist(template.axle_body, "bump")
        track = wc["left"][:, 1] - wc["right"][:, 1]
        for i in range(n):
            for key, angle in zip(("axle_yaw_deg", "axle_pitch_deg", "axle_roll_deg"),
                                  _zyx(axle_rot[i]), strict=True):
                out[key][i] = math.degrees(angle)
            rot_l, rot_r = placement(wheel_l)[0][i], placement(wheel_r)[0][i]
            out["camber_left_deg"][i] = axle.static_camber_deg - math.degrees(_zyx(rot_l)[2])
            out["camber_right_deg"][i] = axle.static_camber_deg + math.degrees(_zyx(rot_r)[2])
            omega_l, v_l = w_roll["left"][0][i], w_roll["left"][1][i]
            omega_r, v_r = w_roll["right"][0][i], w_roll["right"][1][i]
            ic_l = _front_view_center(omega_l, v_l, wc["left"][i, 0])
            if template.rigid:
                body_roll = -omega_l[0]
                rc = _front_view_center(omega_l, v_l, x_axle)
                steer = omega_l[2]
            else:
                body_roll = -2.0 / track[i]
                ic_r = _front_view_center(omega_r, v_r, wc["right"][i, 0])
                contact = [(wc[s][i, 1], wc[s][i, 2] - axle.wheel_radius_mm) for s in SIDES]
                rc = _line_crossing(contact[0], ic_l, contact[1], ic_r)
                steer = 0.5 * (omega_l[2] + omega_r[2])
            out["roll_center_y_mm"][i], out["roll_center_z_mm"][i] = rc
            out["roll_steer_deg_per_deg"][i] = steer / body_roll
            out["roll_camber_deg_per_deg"][i] = -_roll_rate(rot_l, omega_l) / body_roll
            out["fvsa_mm"][i] = wc["left"][i, 1] - ic_l[0]
            out["side_ic_x_mm"][i], out["side_ic_z_mm"][i] = _side_view_center(
                w_bump[0][i], w_bump[1][i])
        out["lateral_shift_mm"] = 0.5 * (wc["left"][:, 1] + wc["right"][:, 1])
        for side in SIDES:
            out[f"wheelbase_change_{side}_mm"] = wc[side][:, 0] - self.points[f"wc_{side}"][0]
            for what in ("spring", "damper"):
                ends = (f"{what}_body_{side}", f"{what}_axle_{side}")
                if all(e in self.points for e in ends):
                    e = points[ends[0]] - points[ends[1]]
                    rate = velocity(ends[0], side) - velocity(ends[1], side)
                    out[f"{what}_mr_{side}"] = -np.einsum("ij,ij->i", e, rate) / np.linalg.norm(
                        e, axis=1)
            out[f"upper_bind_{side}_mm"] = np.zeros(n)
        for link in axle.links:
            if link.name in template.replaced:
                side = link.name.rsplit("_", 1)[-1]
                body = self.points[link.body_point]
                rot, trans = placement(template.axle_body)
                local = self.points[link.axle_point] - origin[template.axle_body]
                out[f"upper_bind_{side}_mm"] = (np.linalg.norm(trans + rot @ local - body, axis=1)
                                               - np.linalg.norm(local + origin[
                                                   template.axle_body] - body))
        spin = {f"spin_axis_{side}": placement(body)[0] @ design_spin_axis(axle, side)
                for side, body in zip(SIDES, template.wheel_bodies, strict=True)}
        return DependentMotion(travel_left_mm=left.copy(), travel_right_mm=right.copy(),
                               residual_mm=residual, points_mm=MappingProxyType(points),
                               **spin, **out)


def axle_roll_values(axle: AxleFile) -> AxleRollValues:
    """:class:`AxleRollValues` of an axle file from its main-path solve at
    design (the roll camber relative to the road: relative to the body minus 1,
    the body's own roll)."""
    motion = DependentAxle(axle).solve(0.0, 0.0)
    ground = float(0.5 * (axle.wheel_center_left_mm[2] + axle.wheel_center_right_mm[2])
                   - axle.wheel_radius_mm)
    return AxleRollValues(
        roll_center_height_mm=float(motion.roll_center_z_mm[0]) - ground,
        roll_steer_deg_per_deg=float(motion.roll_steer_deg_per_deg[0]),
        roll_camber_deg_per_deg=float(motion.roll_camber_deg_per_deg[0]) - 1.0,
        spring_motion_ratio=float(0.5 * (motion.spring_mr_left[0] + motion.spring_mr_right[0])),
        track_mm=axle.track_mm)


def load_checked_axle(path) -> AxleFile:
    """:func:`~suspkit.axle_file.load_axle` followed by the main path's load-time
    lock / free check (building the :class:`DependentAxle`): a file whose links
    leave the axle free or lock it, or a type the main path refuses (a leaf
    spring), fails here, at load time, with its one-line error."""
    axle = load_axle(path)
    DependentAxle(axle)
    return axle


def named_axle_file(reader, table: dict, key: str, prefix: str, base_dir) -> AxleFile | None:
    """The axle file ``table[key]`` names (a vehicle file's ``[rear] axle``, a truck
    file's ``[geometry] rear_axle``; relative to ``base_dir``), read and checked by
    :func:`load_checked_axle`; None when the key is absent. A missing file, or one that
    is not an axle file (a corner file), is one line naming ``prefix.key``."""
    named = named_file(reader, table, key, prefix, base_dir, "axle file")
    if named is None:
        return None
    path, data = named
    if not is_axle_file(data):
        what = "a corner file" if "points" in data else "not an axle file"
        reader.fail(f"{prefix}.{key}", f"{path} is {what} (an axle file has kind = "
                    "\"axle\", docs/axles.md)")
    return load_checked_axle(path)
