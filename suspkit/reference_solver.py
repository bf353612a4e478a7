"""Independent reference kinematics in plain numpy/scipy, to check the Pinocchio path.

Written separately from :mod:`suspkit.linkage`, sharing with it only the
type descriptions (:mod:`suspkit.suspension_types`: which points sit on which
body, the steering axis), never its solving path: the arms and the rocker are
parametrised by their rotation angles about their pivot axes, the upright by a
rotation vector about its lower ball joint, and the remaining loop closures
(upper ball joint or strut line, tie rod, wheel-center height) are solved with
``scipy.optimize.root``. The push/pull-rod rocker and the anti-roll-bar lever
are then placed in closed form (intersection of a sphere about the rod's outer
end with the circle a rocker point sweeps about its axis).

Frame ISO 8855 (x forward, y left, z up), lengths in mm, the corner as given
(left, or ``Corner.mirrored()``). Inputs: ``travel_mm`` = wheel-center z minus
its design z along body z (+ = bump); ``rack_mm`` = displacement of the rack
end (``tie_rod_inner``) along +y, steered corners only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import root
from scipy.spatial.transform import Rotation

from suspkit.errors import LinkageLockupError, SuspkitInputError
from suspkit.hardpoints import Corner

MAX_STEP_MM = 5.0          # continuation sub-step of travel and rack
MIN_STEP_MM = 0.01         # smallest sub-step tried before reporting a lock-up
CONVERGED_MM = 1e-9        # largest closure residual accepted from the root finder
LINK_ENDS = ("spring_outer", "damper_outer", "rod_outer", "arb_link_outer")
Y_AXIS = np.array([0.0, 1.0, 0.0])
AT_INFINITY_RAD_PER_MM = 1e-9  # |w| below this: IC beyond ~1e9 mm, reported as NaN


@dataclass(frozen=True)
class _Circle:
    """A point rotating about a fixed axis: center, in-plane basis u, v (u = radius vector)."""

    center: np.ndarray
    u: np.ndarray
    v: np.ndarray

    @classmethod
    def about(cls, point: np.ndarray, axis_point: np.ndarray, axis_unit: np.ndarray) -> _Circle:
        center = axis_point + np.dot(point - axis_point, axis_unit) * axis_unit
        u = point - center
        return cls(center, u, np.cross(axis_unit, u))

    def angle_at_distance(self, target: np.ndarray, length_mm: float,
                          near_rad: float) -> float | None:
        """Angle where the circle point is ``length_mm`` from ``target``, nearest ``near_rad``.

        Solves A cos t + B sin t = C; None when the sphere misses the circle
        (the link would have to stretch: lock-up).
        """
        w = self.center - target
        a = 2.0 * np.dot(self.u, w)
        b = 2.0 * np.dot(self.v, w)
        c = length_mm**2 - np.dot(w, w) - np.dot(self.u, self.u)
        h = math.hypot(a, b)
        if h == 0.0 or abs(c) > h:
            return None
        base, half = math.atan2(b, a), math.acos(c / h)
        steps = [math.remainder(base + sign * half - near_rad, 2 * math.pi) for sign in (1, -1)]
        return near_rad + min(steps, key=abs)


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def _rotation_matrix(rotvec: np.ndarray) -> np.ndarray:
    """Rodrigues' formula, exact to round-off at small angles."""
    theta2 = float(np.dot(rotvec, rotvec))
    skew = np.array([[0.0, -rotvec[2], rotvec[1]],
                     [rotvec[2], 0.0, -rotvec[0]],
                     [-rotvec[1], rotvec[0], 0.0]])
    if theta2 < 1e-12:
        a, b = 1.0 - theta2 / 6.0, 0.5 - theta2 / 24.0
    else:
        theta = math.sqrt(theta2)
        a, b = math.sin(theta) / theta, (1.0 - math.cos(theta)) / theta2
    return np.eye(3) + a * skew + b * (skew @ skew)


def _rotate_about(points: np.ndarray, axis_point: np.ndarray, axis_unit: np.ndarray,
                  angle_rad: float) -> np.ndarray:
    return (points - axis_point) @ _rotation_matrix(axis_unit * angle_rad).T + axis_point


class ReferenceCorner:
    """The reference solver for one corner (left, or its mirror)."""

    def __init__(self, corner: Corner):
        self.corner = corner
        p = {k: np.asarray(v, dtype=float) for k, v in corner.points.items()}
        self.design = p
        self.wheel_center0 = np.asarray(corner.wheel_center_mm, dtype=float)
        self.spin_axis0 = corner.spin_axis_design()
        self.lbj0 = p["lca_outer"]
        self.lca_axis = _unit(p["lca_rear"] - p["lca_front"])
        self.has_uca = corner.has_upper_arm
        if self.has_uca:
            self.uca_axis = _unit(p["uca_rear"] - p["uca_front"])
        else:
            self.strut_dir0 = _unit(p["strut_top"] - p["strut_lower"])
            normal = np.cross(self.strut_dir0, [1.0, 0.0, 0.0])
            if np.linalg.norm(normal) < 0.1:
                normal = np.cross(self.strut_dir0, Y_AXIS)
            self.strut_n1 = _unit(normal)
            self.strut_n2 = np.cross(self.strut_dir0, self.strut_n1)
        self.tie_rod_mm = np.linalg.norm(p["tie_rod_outer"] - p["tie_rod_inner"])
        self.body_of = point_bodies(corner)
        if corner.has_rocker:
            self.rocker_unit = _unit(p["rocker_axis"] - p["rocker_pivot"])
            self.rocker_circle = _Circle.about(p["rod_inner"], p["rocker_pivot"], self.rocker_unit)
            self.rod_mm = np.linalg.norm(p["rod_inner"] - p["rod_outer"])
        if corner.has_arb:
            self.arb_circle = _Circle.about(p["arb_link_inner"], p["arb_pivot"], Y_AXIS)
            self.arb_link_mm = np.linalg.norm(p["arb_link_inner"] - p["arb_link_outer"])

    # -- main loop: arms and upright -------------------------------------------------
    def _upright_rotation(self, x: np.ndarray) -> np.ndarray:
        start = 2 if self.has_uca else 1
        return _rotation_matrix(x[start:start + 3])

    def _lbj(self, x: np.ndarray) -> np.ndarray:
        return _rotate_about(self.lbj0, self.design["lca_front"], self.lca_axis, x[0])

    def _closure(self, x: np.ndarray, travel_mm: float, rack_mm: float) -> np.ndarray:
        p = self.design
        rot = self._upright_rotation(x)
        lbj = self._lbj(x)

        def on_upright(name):
            return (p[name] - self.lbj0) @ rot.T + lbj

        rack_end = p["tie_rod_inner"] + (rack_mm if self.corner.steered else 0.0) * Y_AXIS
        tie_rod = np.linalg.norm(on_upright("tie_rod_outer") - rack_end) - self.tie_rod_mm
        wheel = (self.wheel_center0 - self.lbj0) @ rot.T + lbj
        height = wheel[2] - self.wheel_center0[2] - travel_mm
        if self.has_uca:
            ubj = _rotate_about(p["uca_outer"], p["uca_front"], self.uca_axis, x[1])
            joint = on_upright("uca_outer") - ubj
        else:
            offset = p["strut_top"] - on_upright("strut_lower")
            joint = np.array([offset @ (rot @ self.strut_n1), offset @ (rot @ self.strut_n2)])
        return np.concatenate([joint, [tie_rod, height]])

    def _solve_main(self, x0: np.ndarray, travel_mm: float, rack_mm: float) -> np.ndarray:
        sol = root(self._closure, x0, args=(travel_mm, rack_mm), jac=self._jacobian,
                   method="hybr", options={"xtol": 1e-15})
        x = sol.x
        for _ in range(3):                      # Newton polish with a central-difference Jacobian
            f = self._closure(x, travel_mm, rack_mm)
            if np.max(np.abs(f)) < 1e-12:
                break
            x = x - np.linalg.lstsq(self._jacobian(x, travel_mm, rack_mm), f, rcond=None)[0]
        return x

    def _jacobian(self, x: np.ndarray, travel_mm: float, rack_mm: float) -> np.ndarray:
        """Central differences with an absolute step (MINPACK's relative step fails at x ~ 0)."""
        step = 1e-7
        cols = []
        for i in range(len(x)):
            dx = np.zeros_like(x)
            dx[i] = step
            cols.append((self._closure(x + dx, travel_mm, rack_mm)
                         - self._closure(x - dx, travel_mm, rack_mm)) / (2 * step))
        return np.array(cols).T

    # -- one state -------------------------------------------------------------------
    def state(self, x: np.ndarray, angles: dict[str, float], rack_mm: float) -> dict:
        """Positions of every hardpoint, wheel center, contact point and spin axis."""
        p = self.design
        rot = self._upright_rotation(x)
        lbj = self._lbj(x)
        transforms = {
            "chassis": lambda q: q,
            "rack": lambda q: q + (rack_mm if self.corner.steered else 0.0) * Y_AXIS,
            "lca": lambda q: _rotate_about(q, p["lca_front"], self.lca_axis, x[0]),
            "upright": lambda q: (q - self.lbj0) @ rot.T + lbj,
        }
        if self.has_uca:
            transforms["uca"] = lambda q: _rotate_about(q, p["uca_front"], self.uca_axis, x[1])
        if self.corner.has_rocker:
            transforms["rocker"] = lambda q: _rotate_about(
                q, p["rocker_pivot"], self.rocker_unit, angles["rocker"])
        if self.corner.has_arb:
            transforms["arb"] = lambda q: _rotate_about(q, p["arb_pivot"], Y_AXIS, angles["arb"])
        out = {name: transforms[body](p[name]) for name, body in self.body_of.items()}
        out["lca_outer"] = lbj
        out["wheel_center"] = transforms["upright"](self.wheel_center0)
        spin = rot @ self.spin_axis0
        out["spin_axis"] = spin
        out["contact"] = contact_point(out["wheel_center"], spin, self.corner.wheel_radius_mm)
        return out

    def _place_link(self, out: dict, circle: _Circle, far_end: str, length_mm: float,
                    near_rad: float, what: str, travel_mm: float, rack_mm: float) -> float:
        angle = circle.angle_at_distance(out[far_end], length_mm, near_rad)
        if angle is None:
            raise LinkageLockupError(
                f"{what} cannot reach at travel {travel_mm:.3f} mm, rack {rack_mm:.3f} mm "
                "(link fully stretched: lock-up)", source=self.corner.source,
                travel_mm=travel_mm, rack_mm=rack_mm)
        return angle

    def solve_one(self, x0: np.ndarray, angles0: dict[str, float], travel_mm: float,
                  rack_mm: float) -> tuple[np.ndarray, dict[str, float], dict]:
        """One state from a nearby one: (arm and upright coordinates ``x``, rad;
        rocker / bar angles from design, rad; :meth:`state` points, mm).
        Raises :class:`LinkageLockupError` when the loop does not close."""
        x = self._solve_main(x0, travel_mm, rack_mm)
        residual = np.max(np.abs(self._closure(x, travel_mm, rack_mm)))
        if not residual < CONVERGED_MM:
            raise LinkageLockupError(
                f"reference solver did not converge at travel {travel_mm:.3f} mm, rack "
                f"{rack_mm:.3f} mm (residual {residual:.2e} mm: lock-up or out of reach)",
                source=self.corner.source, travel_mm=travel_mm, rack_mm=rack_mm)
        angles = dict(angles0)
        out = self.state(x, angles, rack_mm)
        if self.corner.has_rocker:
            angles["rocker"] = self._place_link(out, self.rocker_circle, "rod_outer", self.rod_mm,
                                                angles0["rocker"], "push/pull rod", travel_mm,
                                                rack_mm)
        if self.corner.has_arb:
            if self.body_of["arb_link_outer"] == "rocker":
                out = self.state(x, angles, rack_mm)
            angles["arb"] = self._place_link(out, self.arb_circle, "arb_link_outer",
                                             self.arb_link_mm, angles0["arb"],
                                             "anti-roll-bar link", travel_mm, rack_mm)
        return x, angles, self.state(x, angles, rack_mm)

    def initial(self) -> tuple[np.ndarray, dict[str, float]]:
        return np.zeros(5 if self.has_uca else 4), {"rocker": 0.0, "arb": 0.0}


def contact_point(wheel_center: np.ndarray, spin_axis: np.ndarray, radius_mm: float) -> np.ndarray:
    """Lowest point of the rim circle (radius ``radius_mm`` about the wheel center, in the
    wheel plane, i.e. perpendicular to the spin axis)."""
    down = np.array([0.0, 0.0, -1.0])
    in_plane = down - np.dot(down, spin_axis) * spin_axis
    return wheel_center + radius_mm * _unit(in_plane)


def solve_reference(corner: Corner, travel_mm, rack_mm=0.0) -> dict:
    """Solve a path of states by continuation from the design pose.

    ``travel_mm`` (N,) and ``rack_mm`` (N,) or scalar, mm. Returns a dict of
    (N, 3) arrays, one per hardpoint name plus ``wheel_center``, ``contact`` and
    ``spin_axis`` (unit, outboard), ``rocker_deg`` / ``arb_deg`` (N,) where present
    (rotation from design, right-handed about rocker_pivot -> rocker_axis of the
    left corner, resp. about +y; the right corner reads the same as its mirror),
    and ``residual_mm`` (N,): the largest violation of the corner's distance /
    rigid-body constraints recomputed from the output points
    (:func:`closure_residual_mm`). Raises :class:`LinkageLockupError` naming the
    travel where the linkage cannot be closed.
    """
    travel = np.atleast_1d(np.asarray(travel_mm, dtype=float))
    rack = np.broadcast_to(np.asarray(rack_mm, dtype=float), travel.shape)
    if not corner.steered and np.any(rack != 0.0):
        raise SuspkitInputError("rack travel given for a corner with a fixed toe link",
                                source=corner.source, key="rack_mm")
    ref = ReferenceCorner(corner)
    x, angles = ref.initial()
    last = np.zeros(2)
    states = []
    for target in np.stack([travel, rack], axis=1):
        x, angles, out = _continue(ref, x, angles, last, target)
        last = target
        out["rocker_deg"] = corner.y_sign * math.degrees(angles["rocker"])
        out["arb_deg"] = math.degrees(angles["arb"])
        states.append(out)
    result = {k: np.array([st[k] for st in states]) for k in states[0]}
    if not corner.has_rocker:
        del result["rocker_deg"]
    if not corner.has_arb:
        del result["arb_deg"]
    result["residual_mm"] = np.array([
        closure_residual_mm(corner, st, t, r) for st, t, r in zip(states, travel, rack,
                                                                 strict=True)])
    return result


def point_bodies(corner: Corner) -> dict[str, str]:
    """Which body carries each hardpoint: chassis, rack, lca, uca, upright, rocker, arb."""
    kind = corner.kind
    body = {name: "chassis" for name in kind.chassis_points}
    body["tie_rod_inner"] = "rack" if corner.steered else "chassis"
    body.update({name: "upright" for name in kind.upright_points})
    body["rod_inner"] = "rocker"
    body["arb_link_inner"] = "arb"
    body.update({name: corner.attach.get(name, "upright") for name in LINK_ENDS})
    return {k: v for k, v in body.items() if k in corner.points}


def _continue(ref: ReferenceCorner, x: np.ndarray, angles: dict, start: np.ndarray,
              target: np.ndarray):
    """Walk from (travel, rack) ``start`` to ``target`` in steps of at most
    MAX_STEP_MM, halving a step that fails down to MIN_STEP_MM, so a lock-up is
    reported within MIN_STEP_MM of where the linkage stops."""
    here, step = start.astype(float), MAX_STEP_MM
    out = None
    while out is None or np.any(here != target):
        gap = target - here
        reach = np.max(np.abs(gap))
        nxt = target if reach <= step else here + gap * (step / reach)
        try:
            x, angles, out = ref.solve_one(x, angles, float(nxt[0]), float(nxt[1]))
        except LinkageLockupError:
            if step <= MIN_STEP_MM:
                raise
            step /= 2.0
            continue
        here = nxt
    return x, angles, out


def rigid_bodies(corner: Corner) -> dict[str, list[str]]:
    """Names of the points on each rigid body (fixed points of its pivots included)."""
    members: dict[str, list[str]] = {}
    for name, body in point_bodies(corner).items():
        members.setdefault(body, []).append(name)
    pivots = {"lca": ["lca_front", "lca_rear"], "uca": ["uca_front", "uca_rear"],
              "rocker": ["rocker_pivot", "rocker_axis"], "arb": ["arb_pivot"]}
    for body, names in pivots.items():
        if body in members:
            members[body] += names
    members.setdefault("lca", []).append("lca_outer")
    if corner.has_upper_arm:
        members.setdefault("uca", []).append("uca_outer")
    members["upright"].append("wheel_center")
    members.pop("chassis", None)
    members.pop("rack", None)
    return members


def closure_residual_mm(corner: Corner, points: dict, travel_mm: float, rack_mm: float) -> float:
    """Largest violation (mm) of every constraint of the corner at a solved state.

    ``points`` holds every hardpoint plus ``wheel_center`` and ``spin_axis`` (any
    solver's output). Checks: fixed chassis points; rack end moved by rack_mm
    along y; all pairwise distances inside each rigid body (arms with their
    pivots, upright, rocker, bar lever) against design; tie rod, push/pull rod and
    ARB link lengths; the ARB lever turning about y; strut_top on the upright's
    strut axis (McPherson); spin axis carried by the upright (as a point 100 mm
    out); wheel-center height equal to design + travel.
    """
    design = dict(corner.points)
    design["wheel_center"] = corner.wheel_center_mm
    design["spin_tip"] = corner.wheel_center_mm + 100.0 * corner.spin_axis_design()
    now = dict(points)
    now["spin_tip"] = np.asarray(points["wheel_center"]) + 100.0 * np.asarray(points["spin_axis"])
    errors = [abs(now["wheel_center"][2] - design["wheel_center"][2] - travel_mm)]
    rack = rack_mm if corner.steered else 0.0
    errors.append(np.max(np.abs(now["tie_rod_inner"] - design["tie_rod_inner"] - rack * Y_AXIS)))
    for name in corner.kind.chassis_points:
        if name in design:
            errors.append(np.max(np.abs(now[name] - design[name])))
    bodies = rigid_bodies(corner)
    bodies["upright"].append("spin_tip")
    for names in bodies.values():
        for i, a in enumerate(names):
            for b in names[i + 1:]:
                errors.append(abs(np.linalg.norm(now[a] - now[b])
                                  - np.linalg.norm(design[a] - design[b])))
    links = [("tie_rod_inner", "tie_rod_outer")]
    if corner.has_rocker:
        links.append(("rod_inner", "rod_outer"))
    if corner.has_arb:
        links.append(("arb_link_inner", "arb_link_outer"))
        errors.append(abs(now["arb_link_inner"][1] - design["arb_link_inner"][1]))
    for a, b in links:
        errors.append(abs(np.linalg.norm(now[a] - now[b]) - np.linalg.norm(design[a] - design[b])))
    if not corner.has_upper_arm:
        errors.append(_strut_line_error(design, now))
    return float(max(errors))


def _strut_line_error(design: dict, now: dict) -> float:
    """Distance (mm) of strut_top from the upright's strut axis through strut_lower."""
    names = ["lca_outer", "tie_rod_outer", "strut_lower", "wheel_center"]
    a = np.array([design[n] for n in names])
    b = np.array([now[n] for n in names])
    rot, _ = Rotation.align_vectors(b - b.mean(axis=0), a - a.mean(axis=0))
    direction = rot.apply(_unit(design["strut_top"] - design["strut_lower"]))
    offset = now["strut_top"] - now["strut_lower"]
    return float(np.linalg.norm(offset - np.dot(offset, direction) * direction))


def reference_metrics(corner: Corner, solution: dict) -> dict[str, np.ndarray]:
    """Wheel-geometry metrics of solved states, written from interface.md sections 1 and 3.

    Angles in deg, lengths in mm, body frame. Steering axis: lower ball joint to
    upper ball joint (strut top for McPherson). The ground plane is the
    horizontal plane through each state's contact point.
    """
    side = corner.y_sign
    spin = solution["spin_axis"]
    contact = solution["contact"]
    wheel = solution["wheel_center"]
    bottom, top = corner.kind.steering_axis
    lower, upper = solution[bottom], solution[top]
    k = upper - lower

    def axis_at_height(z):
        return lower + k * ((z - lower[:, 2]) / k[:, 2])[:, None]

    ground = axis_at_height(contact[:, 2])
    at_wheel = axis_at_height(wheel[:, 2])
    contact0 = contact_point(corner.wheel_center_mm, corner.spin_axis_design(),
                             corner.wheel_radius_mm)
    columns = {
        "camber_deg": np.degrees(np.arcsin(-spin[:, 2])),
        "toe_deg": np.degrees(np.arctan2(spin[:, 0], side * spin[:, 1])),
        "caster_deg": np.degrees(np.arctan2(-k[:, 0], k[:, 2])),
        "kpi_deg": np.degrees(np.arctan2(-side * k[:, 1], k[:, 2])),
        "scrub_radius_mm": side * (contact[:, 1] - ground[:, 1]),
        "mechanical_trail_mm": ground[:, 0] - contact[:, 0],
        "kingpin_offset_wheel_mm": side * (wheel[:, 1] - at_wheel[:, 1]),
        "half_track_change_mm": side * (contact[:, 1] - contact0[1]),
        "wheelbase_change_mm": contact[:, 0] - contact0[0],
        "spring_length_mm": np.linalg.norm(solution["spring_outer"] - solution["spring_inner"],
                                           axis=1),
        "damper_length_mm": np.linalg.norm(solution["damper_outer"] - solution["damper_inner"],
                                           axis=1),
    }
    for key in ("rocker_deg", "arb_deg"):
        if key in solution:
            columns[key] = solution[key]
    return columns


def solve_reference_grid(corner: Corner, travel_mm, rack_mm) -> dict:
    """Every (travel, rack) combination, travel-major: row i*len(rack)+j is
    (travel_mm[i], rack_mm[j]). Solved along a serpentine path so each state
    continues from its neighbour; same outputs as :func:`solve_reference`
    plus ``travel_mm`` and ``rack_mm`` columns."""
    travel = np.asarray(travel_mm, dtype=float)
    rack = np.asarray(rack_mm, dtype=float)
    order = np.array([[i, j] for i in range(len(travel))
                      for j in (range(len(rack)) if i % 2 == 0 else reversed(range(len(rack))))])
    path = solve_reference(corner, travel[order[:, 0]], rack[order[:, 1]])
    rows = np.argsort(order[:, 0] * len(rack) + order[:, 1])
    grid = {k: v[rows] for k, v in path.items()}
    grid["travel_mm"] = travel[order[rows, 0]]
    grid["rack_mm"] = rack[order[rows, 1]]
    return grid


def upright_motion_fd(corner: Corner, travel_mm, rack_mm=0.0, step_mm: float = 1e-3) -> dict:
    """Instantaneous upright motion per mm of travel by central differences of
    the reference solution (at fixed rack): ``v`` (N, 3) velocity of the
    upright-fixed point at the contact point, ``w`` (N, 3) angular velocity
    (rad per mm), and the solved states' ``contact`` (N, 3)."""
    travel = np.atleast_1d(np.asarray(travel_mm, dtype=float))
    rack = np.broadcast_to(np.asarray(rack_mm, dtype=float), travel.shape)
    path = solve_reference(corner, np.repeat(travel, 3) + np.tile([-step_mm, 0.0, step_mm],
                                                                   len(travel)),
                           np.repeat(rack, 3))
    names = [*corner.kind.upright_points, "wheel_center"]
    body = np.stack([path[n] for n in names], axis=1).reshape(len(travel), 3, len(names), 3)
    body = np.concatenate([body, (path["wheel_center"] + 100.0 * path["spin_axis"]).reshape(
        len(travel), 3, 1, 3)], axis=2)
    contact = path["contact"].reshape(len(travel), 3, 3)
    wheel = path["wheel_center"].reshape(len(travel), 3, 3)
    v = np.zeros((len(travel), 3))
    w = np.zeros((len(travel), 3))
    for i in range(len(travel)):
        mid = body[i, 1] - body[i, 1].mean(axis=0)
        ends = []
        for k in (0, 2):
            rot, _ = Rotation.align_vectors(body[i, k] - body[i, k].mean(axis=0), mid)
            ends.append((rot, rot.apply(contact[i, 1] - wheel[i, 1]) + wheel[i, k]))
        v[i] = (ends[1][1] - ends[0][1]) / (2 * step_mm)
        w[i] = (ends[1][0].as_rotvec() - ends[0][0].as_rotvec()) / (2 * step_mm)
    return {"v": v, "w": w, "contact": contact[:, 1]}


def instant_centers(corner: Corner, motion: dict) -> dict[str, np.ndarray]:
    """Kinematic front- and side-view instant centers (interface.md section 3)
    from :func:`upright_motion_fd`: ``ic_front`` / ``ic_side`` (N, 3) mm,
    ``fvsa_mm`` (+ = IC inboard of the contact) and ``svsa_mm`` (+ = IC behind)."""
    v, w, contact = motion["v"], motion["w"], motion["contact"]
    w = np.where(np.abs(w) < AT_INFINITY_RAD_PER_MM, np.nan, w)
    ic_front = contact + np.stack([np.zeros(len(v)), -v[:, 2], v[:, 1]], axis=1) / w[:, :1]
    ic_side = contact + np.stack([v[:, 2], np.zeros(len(v)), -v[:, 0]], axis=1) / w[:, 1:2]
    return {"ic_front": ic_front, "ic_side": ic_side,
            "fvsa_mm": corner.y_sign * (contact[:, 1] - ic_front[:, 1]),
            "svsa_mm": contact[:, 0] - ic_side[:, 0]}


def roll_center(contact_left, ic_left, contact_right, ic_right) -> tuple[np.ndarray, np.ndarray]:
    """Crossing of the lines contact -> front-view IC of both sides, (N,) arrays:
    height above the ground line through both contact points and lateral
    position along it from their midpoint (+ = left), mm."""
    cl, cr = np.atleast_2d(contact_left)[:, 1:], np.atleast_2d(contact_right)[:, 1:]
    dl, dr = np.atleast_2d(ic_left)[:, 1:] - cl, np.atleast_2d(ic_right)[:, 1:] - cr
    heights, laterals = [], []
    for i in range(len(cl)):
        a, _ = np.linalg.solve(np.column_stack([dl[i], -dr[i]]), cr[i] - cl[i])
        point = cl[i] + a * dl[i]
        along = _unit(cl[i] - cr[i])
        up = np.array([-along[1], along[0]])
        rel = point - (cl[i] + cr[i]) / 2
        heights.append(rel @ up)
        laterals.append(rel @ along)
    return np.array(heights), np.array(laterals)
