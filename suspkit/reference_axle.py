"""Dependent axles as natural-coordinate mechanisms (the independent reference).

:func:`describe_axle` turns an :class:`~suspkit.axle_file.AxleFile` into a
:class:`~suspkit.natural.Mechanism`: the axle is one rigid body carrying both
wheel centers and every ``*_axle`` point, each locating link a distance row,
and two drivers set the wheel-center heights (driver 0 the left, 1 the right
wheel center's z, mm, + up, relative to the body). Nothing here branches on the
type name: what differs between types is data of the axle file (its links) and
of :data:`EXTRA_BODIES` (the Watt rocker, the A-arm).

Modelling choices (docs/axles.md):

- ``parallel_4link``: 4 trailing links + a Panhard rod are 5 rows on the
  axle's 6 freedoms, and with two wheel drivers 7 rows: one is redundant. The
  redundant constraint is the axle's pitch, set once by each side's pair of
  links; in roll the two sides ask for different pitches, which the link
  bushings take up (the "roll bind" of a parallel 4-link). Kinematically the
  two upper links act as one equivalent link between the midpoints of their
  chassis ends and of their axle ends (exact in bump for a symmetric axle);
  :func:`axle_motion` reports each real upper link's length change, the bind
  the bushings take.
- ``watt_3link``: the rocker turns on a hinge along x through ``watt_pivot``
  on the axle (``pivot_on = "axle"``, rods to the body) or on the body (rods
  to the axle). Unequal rocker arms or rods are solved as they are; the
  textbook result (roll center at the pivot) holds for a symmetric linkage.
- ``a_arm``: the arm turns about the line through its two chassis pivots, its
  apex a ball joint on the axle.

Frame ISO 8855 vehicle frame (body-fixed), mm, degrees where stated.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from suspkit.axle_file import AxleFile
from suspkit.errors import SuspkitInputError
from suspkit.natural import Body, Driver, Link, Mechanism, NaturalModel, _fit_rotation, twist

Z = (0.0, 0.0, 1.0)
AXIS_MM = 500.0          # offset of the virtual hinge-axis points from their pivot
RANK_TOL = 1e-9          # relative singular value below which a direction is free


def _watt(axle: AxleFile, design: dict) -> tuple[list[Body], list[Link], list[str], set]:
    """The Watt rocker and its two rods. The rocker's hinge along x through
    ``watt_pivot`` is held by two virtual points AXIS_MM before and behind the
    pivot, shared with the body it turns on (the farthest pair of the rocker,
    so the natural description keeps their distance once)."""
    ends = ("~watt_axis_front", "~watt_axis_rear")
    for name, sign in zip(ends, (1.0, -1.0), strict=True):
        design[name] = design["watt_pivot"] + np.array([sign * AXIS_MM, 0.0, 0.0])
    rocker = Body("watt_rocker", (*ends, "watt_upper", "watt_lower"))
    rods = [Link("watt_upper_rod", "watt_upper_end", "watt_upper"),
            Link("watt_lower_rod", "watt_lower_end", "watt_lower")]
    if axle.watt_pivot_on == "axle":
        return [rocker], rods, ["watt_pivot", *ends], {"watt_upper_end", "watt_lower_end"}
    return [rocker], rods, ["watt_upper_end", "watt_lower_end"], {"watt_pivot", *ends}


def _a_arm(axle: AxleFile, design: dict) -> tuple[list[Body], list[Link], list[str], set]:
    """The A-arm: hinged on its two chassis pivots, its apex on the axle."""
    arm = Body("a_arm", ("a_arm_body_left", "a_arm_body_right", "a_arm_apex"),
               pivot=("a_arm_body_left", "a_arm_body_right"))
    return [arm], [], ["a_arm_apex"], {"a_arm_body_left", "a_arm_body_right"}


def _upper_pair(axle: AxleFile, design: dict) -> tuple[list[Body], list[Link], list[str], set]:
    """The two upper links of a parallel 4-link as their one equivalent link."""
    for end in ("body", "axle"):
        design[f"~upper_link_{end}"] = 0.5 * (design[f"upper_link_{end}_left"]
                                             + design[f"upper_link_{end}_right"])
    return ([], [Link("upper_link", "~upper_link_body", "~upper_link_axle")],
            ["~upper_link_axle"], {"~upper_link_body"})


# Per type: the bodies / links beyond the axle and its two-force links (data).
EXTRA_BODIES = {"watt_3link": _watt, "a_arm": _a_arm, "parallel_4link": _upper_pair}
# Links of the file that the description replaces by an equivalent (data).
REPLACED_LINKS = {"parallel_4link": ("upper_link_left", "upper_link_right")}


def describe_axle(axle: AxleFile) -> Mechanism:
    """The mechanism of a solid axle file (module docstring). Point names are
    the file's (``lower_link_body_left`` ...) plus ``wc_left``/``wc_right``."""
    if axle.type not in SOLID_TYPES:   # the twist beam: describe_twist_beam
        raise SuspkitInputError(f"the reference describes the solid-axle types "
                                f"{', '.join(SOLID_TYPES)}; {axle.type!r} is not one of them yet",
                                source=axle.source, key="type")
    design = {k: np.asarray(v, dtype=float) for k, v in axle.points_mm.items()}
    design["wc_left"], design["wc_right"] = axle.wheel_center_left_mm, axle.wheel_center_right_mm
    replaced = REPLACED_LINKS.get(axle.type, ())
    links = [Link(k.name, k.body_point, k.axle_point) for k in axle.links
             if k.name not in replaced]
    bodies, extra_links, on_axle, ground = [], [], [], set()
    if axle.type in EXTRA_BODIES:
        bodies, extra_links, on_axle, ground = EXTRA_BODIES[axle.type](axle, design)
    axle_points = ["wc_left", "wc_right"] + [k.b for k in links] + on_axle
    axle_points += [n for n in design if n.startswith(("spring_axle", "damper_axle"))]
    ground |= {k.a for k in links}
    ground |= {n for n in design if n.startswith(("spring_body", "damper_body"))}
    ground |= {k.body_point for k in axle.links}
    design = {k: v for k, v in design.items()
              if k in set(axle_points) | ground or any(k in b.points for b in bodies)}
    return Mechanism(design=design, ground=frozenset(ground),
                     bodies=(Body("axle", tuple(dict.fromkeys(axle_points))), *bodies),
                     links=tuple(links + extra_links),
                     drivers=(Driver("left", "wc_left", Z, 0), Driver("right", "wc_right", Z, 1)),
                     n_drivers=2)


SOLID_TYPES = ("panhard_3link", "watt_3link", "triangulated_4link", "parallel_4link", "a_arm",
               "de_dion")


def _motion_name(omega: np.ndarray, v: np.ndarray, center: np.ndarray) -> str:
    """Words for a rigid axle motion (omega, v at the origin) about ``center``."""
    vc = v + np.cross(omega, center)
    scale = np.linalg.norm(center[1:]) or 1.0
    parts = {"move laterally": abs(vc[1]), "move fore and aft": abs(vc[0]),
             "move vertically": abs(vc[2]), "yaw": abs(omega[2]) * scale,
             "pitch": abs(omega[1]) * scale, "roll": abs(omega[0]) * scale}
    return max(parts, key=parts.get)


def check_mobility(axle: AxleFile) -> NaturalModel:
    """The compiled model of a solid axle file, after the load-time mobility
    check: the constraint Jacobian at design (driver rows left out) must leave
    exactly the two freedoms the wheel drivers set, with no redundant row.
    Otherwise one :class:`SuspkitInputError` naming the free motion ("the axle
    is free to move laterally") or the locking ("the links lock the axle")."""
    model = NaturalModel(describe_axle(axle))
    rows, J = model.residual_jacobian(model.X0, np.zeros(2))
    n_drv = len(model.mech.drivers)
    C = J[:-n_drv][:, model.columns]
    sv = np.linalg.svd(C, compute_uv=False)
    rank = int(np.sum(sv > RANK_TOL * sv[0]))
    dof = C.shape[1] - rank
    if rank < C.shape[0]:
        redundant = np.abs(np.linalg.svd(C)[0][:, -1])      # a dependent combination of rows
        links = {k.name for k in model.mech.links}
        owner = max((i for i, o in enumerate(model.owner[:len(C)]) if o in links),
                    key=lambda i: redundant[i])
        owner = model.owner[owner]
        raise SuspkitInputError(f"the links lock the axle twice: the {owner} repeats a "
                                f"constraint of the others ({dof} freedoms left, 2 set by the "
                                "wheels)",
                                source=axle.source, key="type")
    if dof != 2:
        raise SuspkitInputError(f"the links {'lock' if dof < 2 else 'do not locate'} the axle "
                                f"({dof} freedoms, 2 set by the wheels)",
                                source=axle.source, key="type")
    full = J[:, model.columns]
    _, sv, vt = np.linalg.svd(full)
    if sv[-1] <= RANK_TOL * sv[0]:
        # a motion that the links allow with both wheel heights held
        free = vt[-1].reshape(-1, 3)
        axle_idx = [model.unknown_names.index(n) for n in model.mech.body("axle").points
                    if n in model.unknown_names]
        omega, v = twist(model.X0[model.unknown][axle_idx], free[axle_idx])
        center = 0.5 * (axle.wheel_center_left_mm + axle.wheel_center_right_mm)
        raise SuspkitInputError(f"the axle is free to {_motion_name(omega, v, center)} with "
                                "both wheel heights held (the links do not locate it)",
                                source=axle.source, key="type")
    return model


def heavy_axle_values(axle: AxleFile) -> dict:
    """The kinematic values of the heavy 6-DOF model's axle table
    (suspkit/heavy/params.py: ``roll_center_height_mm`` above the ground,
    ``roll_steer_deg_per_deg``) from the axle's design state: the kinematic
    roll center at the wheel centers' x, the ground at wheel-center z minus
    the wheel radius; roll steer as :class:`AxleMotion` defines it."""
    motion = axle_motion(axle, [0.0], [0.0])
    ground = float(0.5 * (axle.wheel_center_left_mm[2] + axle.wheel_center_right_mm[2])
                   - axle.wheel_radius_mm)
    return {"roll_center_height_mm": float(motion.roll_center_z_mm[0]) - ground,
            "roll_steer_deg_per_deg": float(motion.roll_steer_deg_per_deg[0])}


@dataclass(frozen=True)
class AxleMotion:
    """A solid axle along driver states (S of them): left / right wheel-center
    travel (mm, + up, relative to the body). Vehicle frame, body-fixed.

    - ``roll_center_y_mm``, ``roll_center_z_mm``: the kinematic roll center:
      the front-view point (at the axle's x) about which the axle's motion
      under opposite wheel travel (d left = -d right) is a pure rotation;
    - ``roll_steer_deg_per_deg``: axle yaw per degree of body roll at that
      motion (body roll relative to the axle = - axle roll relative to the
      body; axle yaw + = nose left, ISO, relative to the body);
    - ``lateral_shift_mm``: y of the wheel centers' midpoint (design 0 for a
      symmetric axle), ``axle_yaw_deg``, ``axle_pitch_deg`` (pinion angle
      change, + nose down: rotation about +y), ``axle_roll_deg`` (+ left up);
    - ``wheelbase_change_left_mm`` / ``_right_mm``: x of each wheel center
      minus design (+ forward);
    - ``camber_left_deg`` / ``_right_deg``: camber relative to the body
      (static + the axle's roll; + top out);
    - ``spring_mr_left`` / ``_right`` (and damper): d(length)/d(travel of
      that wheel, the other held), compression +;
    - ``side_ic_x_mm``, ``side_ic_z_mm``: the side-view instant center of
      the axle under equal wheel travel (anti-squat / anti-lift geometry);
    - ``upper_bind_left_mm`` / ``_right_mm``: parallel_4link only (else 0):
      each real upper link's length change the bushings take.
    """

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


def front_view_center(omega: np.ndarray, v0: np.ndarray, x_mm: float) -> tuple[float, float]:
    """(y, z) mm of the point in the plane x = ``x_mm`` with no y-z velocity
    under the rigid motion (omega, v at the origin)."""
    z = (v0[1] + omega[2] * x_mm) / omega[0]
    y = -(v0[2] - omega[1] * x_mm) / omega[0]
    return y, z


def side_view_center(omega: np.ndarray, v0: np.ndarray) -> tuple[float, float]:
    """(x, z) mm of the point in the plane y = 0 with no x-z velocity."""
    return v0[2] / omega[1], -v0[0] / omega[1]


def _ends(mech: Mechanism, what: str) -> list[tuple[str, str] | None]:
    out = []
    for side in ("left", "right"):
        a, b = f"{what}_body_{side}", f"{what}_axle_{side}"
        out.append((a, b) if a in mech.design and b in mech.design else None)
    return out


def axle_motion(axle: AxleFile, travel_left_mm, travel_right_mm) -> AxleMotion:
    """Solve the axle at the wheel-center travels (S,) each and report
    :class:`AxleMotion` (continuation from design, in the order given)."""
    model = check_mobility(axle)
    mech = model.mech
    targets = np.column_stack([np.atleast_1d(travel_left_mm), np.atleast_1d(travel_right_mm)]
                              ).astype(float)
    axle_names = [n for n in mech.body("axle").points]
    ai = [model.index[n] for n in axle_names]
    ui = [model.unknown_names.index(n) for n in axle_names if n in model.unknown_names]
    x_axle = 0.5 * (axle.wheel_center_left_mm[0] + axle.wheel_center_right_mm[0])
    out = {k: [] for k in AxleMotion.__dataclass_fields__ if not k.startswith("travel")}
    springs, dampers = _ends(mech, "spring"), _ends(mech, "damper")
    for q, values in zip(model.walk(targets), targets, strict=True):
        X = model.positions(q, values)
        T = model.tangent(q, values).reshape(-1, 3, 2)
        P = X[model.unknown][ui]
        w_roll, v_roll = twist(P, T[ui] @ np.array([1.0, -1.0]))
        w_bump, v_bump = twist(P, T[ui] @ np.array([1.0, 1.0]))
        y, z = front_view_center(w_roll, v_roll, x_axle)
        out["roll_center_y_mm"].append(y)
        out["roll_center_z_mm"].append(z)
        out["roll_steer_deg_per_deg"].append(-w_roll[2] / w_roll[0])
        sx, sz = side_view_center(w_bump, v_bump)
        out["side_ic_x_mm"].append(sx)
        out["side_ic_z_mm"].append(sz)
        rot = _fit_rotation(model.X0[ai], X[ai][None])[0][0]
        out["axle_yaw_deg"].append(np.degrees(np.arctan2(rot[1, 0], rot[0, 0])))
        out["axle_pitch_deg"].append(np.degrees(np.arcsin(-rot[2, 0])))
        roll = np.degrees(np.arctan2(rot[2, 1], rot[2, 2]))
        out["axle_roll_deg"].append(roll)
        out["camber_left_deg"].append(axle.static_camber_deg - roll)
        out["camber_right_deg"].append(axle.static_camber_deg + roll)
        wl, wr = X[model.index["wc_left"]], X[model.index["wc_right"]]
        out["lateral_shift_mm"].append(0.5 * (wl[1] + wr[1]))
        out["wheelbase_change_left_mm"].append(wl[0] - axle.wheel_center_left_mm[0])
        out["wheelbase_change_right_mm"].append(wr[0] - axle.wheel_center_right_mm[0])
        for key, ends in (("spring", springs), ("damper", dampers)):
            for k, (side, pair) in enumerate(zip(("left", "right"), ends, strict=True)):
                out[f"{key}_mr_{side}"].append(_rate(model, X, T, pair, k))
        for side in ("left", "right"):
            out[f"upper_bind_{side}_mm"].append(_bind(axle, model, X, side))
    return AxleMotion(travel_left_mm=targets[:, 0], travel_right_mm=targets[:, 1],
                      **{k: np.array(v, dtype=float) for k, v in out.items()})


def _rate(model: NaturalModel, X, T, pair, k: int) -> float:
    """-d|a - b| / d(driver k) (compression per mm of that wheel's travel)."""
    if pair is None:
        return float("nan")
    a, b = (model.index[n] for n in pair)
    e = X[a] - X[b]
    vel = np.zeros((len(X), 3))
    vel[model.unknown] = T[:, :, k]
    return float(-(e @ (vel[a] - vel[b])) / np.linalg.norm(e))


def _bind(axle: AxleFile, model: NaturalModel, X, side: str) -> float:
    """Length change of the real upper link of ``side`` where the description
    replaced it (parallel_4link), else 0 (mm)."""
    if f"upper_link_{side}" not in REPLACED_LINKS.get(axle.type, ()):
        return 0.0
    body = axle.points_mm[f"upper_link_body_{side}"]
    local = axle.points_mm[f"upper_link_axle_{side}"]
    names = [n for n in model.mech.body("axle").points]
    idx = [model.index[n] for n in names]
    rot = _fit_rotation(model.X0[idx], X[idx][None])[0][0]
    c0, c1 = model.X0[idx].mean(axis=0), X[idx].mean(axis=0)
    now = c1 + rot @ (local - c0)
    return float(np.linalg.norm(now - body) - np.linalg.norm(local - body))


@dataclass(frozen=True)
class AxleStatics:
    """Quasi-static equilibrium of a solid axle (Lagrange multipliers of its
    natural-coordinate rows), vehicle frame, N. ``links_N``: the force in each
    two-force link of the description, + tension (pulls the axle toward the
    body); ``wheel_support_N``: (left, right) vertical forces (+ up, on the
    axle at the wheel centers) that hold the driven wheel heights (the spring
    and tire load paths); ``multipliers``: every row's multiplier."""

    links_N: dict
    wheel_support_N: tuple[float, float]
    multipliers: np.ndarray


def axle_statics(axle: AxleFile, travel_left_mm: float, travel_right_mm: float,
                 forces_N: dict) -> AxleStatics:
    """The axle at the given wheel-center travels (mm) under external forces
    ``forces_N`` (point name -> (3,) N, applied at that axle point, e.g.
    ``wc_left``): F + J^T lambda = 0 over the unknown coordinates, so row i
    puts lambda_i grad(r_i) on the points (a link's row grows with its length:
    lambda > 0 pushes its ends apart, a compression)."""
    model = check_mobility(axle)
    values = np.array([travel_left_mm, travel_right_mm], dtype=float)
    q = next(model.walk(values[None]))
    X = model.positions(q, values)
    _, J = model.residual_jacobian(X, values)
    F = np.zeros((len(model.names), 3))
    for name, force in forces_N.items():
        F[model.index[name]] += force
    lam = np.linalg.solve(J[:, model.columns].T, -F.ravel()[model.columns])
    links = {k.name: float(-lam[model.owner.index(k.name)]) for k in model.mech.links}
    start = model.n_dot + 3 * model.n_comb
    # the driver row's gradient is +z at its wheel center: the force it puts on the axle
    support = tuple(float(lam[start + k]) for k in range(2))
    return AxleStatics(links_N=links, wheel_support_N=support, multipliers=lam)


# -- the twist beam ------------------------------------------------------------------------
def _rotate(points: np.ndarray, origin: np.ndarray, axis: np.ndarray, angle: float) -> np.ndarray:
    """``points`` (k, 3) turned by ``angle`` (rad, right-handed) about the line
    through ``origin`` along the unit ``axis`` (Rodrigues)."""
    r = points - origin
    c, s = np.cos(angle), np.sin(angle)
    return (origin + r * c + np.cross(axis, r) * s
            + np.outer(r @ axis, axis) * (1.0 - c))


def describe_twist_beam(axle: AxleFile) -> Mechanism:
    """The twist beam as a mechanism (docs/axles.md). The beam's center section
    (body ``beam``) turns about the line through the two arm bushings
    ``arm_pivot_left/right`` and carries the shear center; each arm (bodies
    ``arm_left``, ``arm_right``: wheel center, spring and damper seats) is held
    by a ball joint at its bushing and one at the shear center, so it turns
    about its bushing-to-shear-center line relative to the beam (the beam's
    twist). Drivers: 0 / 1 the left / right wheel-center z, 2 the shear center's
    z (set by :func:`twist_beam_drivers`), mm, + up, relative to the body."""
    design = {k: np.asarray(v, dtype=float) for k, v in axle.points_mm.items()}
    design["wc_left"], design["wc_right"] = axle.wheel_center_left_mm, axle.wheel_center_right_mm
    pivots = ("arm_pivot_left", "arm_pivot_right")
    arms = []
    for side in SIDES_:
        seats = [n for n in design if n.endswith(f"_axle_{side}")]
        arms.append(Body(f"arm_{side}", (f"arm_pivot_{side}", "shear_center", f"wc_{side}",
                                          *seats)))
    ground = set(pivots) | {n for n in design if "_body_" in n}
    return Mechanism(design=design, ground=frozenset(ground),
                     bodies=(Body("beam", (*pivots, "shear_center"), pivot=pivots), *arms),
                     drivers=(Driver("left", "wc_left", Z, 0), Driver("right", "wc_right", Z, 1),
                              Driver("shear_center", "shear_center", Z, 2)), n_drivers=3)


SIDES_ = ("left", "right")


def twist_beam_drivers(axle: AxleFile, travel_left_mm, travel_right_mm) -> np.ndarray:
    """Driver values (S, 3) of :func:`describe_twist_beam`: the wheel travels
    and the shear center's z change when the whole beam turns rigidly about
    the bushing line by the angle that gives the mean wheel travel (the
    shear-center model: the mean travel is the beam's rotation, the difference
    its twist)."""
    left, right = (np.atleast_1d(np.asarray(t, dtype=float)) for t in (travel_left_mm,
                                                                        travel_right_mm))
    b = axle.side_point("arm_pivot", "left")
    axis = axle.side_point("arm_pivot", "right") - b
    axis /= np.linalg.norm(axis)
    wheels = np.array([axle.wheel_center_left_mm, axle.wheel_center_right_mm])
    s0 = np.asarray(axle.points_mm["shear_center"], dtype=float)
    out = []
    for mean in 0.5 * (left + right):
        angle = 0.0
        for _ in range(50):                      # Newton on the mean wheel-center height
            now = _rotate(wheels, b, axis, angle)
            rate = np.cross(axis, now - b)[:, 2].mean()
            gap = now[:, 2].mean() - wheels[:, 2].mean() - mean
            if abs(gap) < 1e-13:
                break
            angle -= gap / rate
        out.append(_rotate(s0[None], b, axis, angle)[0, 2] - s0[2])
    return np.column_stack([left, right, out])


@dataclass(frozen=True)
class TwistBeamRoll:
    """The twist beam in roll at design, from the mechanism's motion under
    opposite wheel travel (shear center held). Vehicle frame, mm, deg.
    ``roll_camber_deg_per_deg``: left-wheel camber change relative to the
    body (+ top out) per degree of body roll (ISO, + left side up: left
    wheel travel - right wheel travel = -track x roll); ``fvsa_mm``: front-view swing-arm length of
    the left wheel (wheel center to its front-view instant center, lateral);
    ``ic_left_mm``: (y, z) of that instant center; ``roll_center_z_mm``:
    where the line from the left contact patch through it crosses y = 0."""

    roll_camber_deg_per_deg: float
    fvsa_mm: float
    ic_left_mm: tuple[float, float]
    roll_center_z_mm: float
    arm_twist: tuple[np.ndarray, np.ndarray]


def twist_beam_roll(axle: AxleFile) -> TwistBeamRoll:
    """:class:`TwistBeamRoll` of a twist-beam file."""
    model = NaturalModel(describe_twist_beam(axle))
    q0 = model.X0[model.unknown].ravel()
    T = model.tangent(q0, np.zeros(3)).reshape(-1, 3, 3) @ np.array([1.0, -1.0, 0.0])
    names = [n for n in model.mech.body("arm_left").points if n in model.unknown_names]
    ui = [model.unknown_names.index(n) for n in names]
    omega, v0 = twist(model.X0[model.unknown][ui], T[ui])
    wc = axle.wheel_center_left_mm
    y, z = front_view_center(omega, v0, wc[0])
    roll_rate = -2.0 / axle.track_mm    # body roll (ISO, + left side up) per unit driver
    camber = -omega[0] / roll_rate      # the left arm's turn about +x tilts its wheel top in
    ground = wc[2] - axle.wheel_radius_mm
    contact = np.array([wc[1], ground])
    rc = contact[1] + (z - contact[1]) * (0.0 - contact[0]) / (y - contact[0])
    return TwistBeamRoll(roll_camber_deg_per_deg=float(camber), fvsa_mm=float(wc[1] - y),
                         ic_left_mm=(float(y), float(z)), roll_center_z_mm=float(rc),
                         arm_twist=(omega, v0))
