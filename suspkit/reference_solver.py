"""Independent reference kinematics in natural coordinates, to check the Pinocchio path.

Written separately from :mod:`suspkit.linkage` and :mod:`suspkit.suspension_types`:
a corner is turned into a :class:`~suspkit.natural.Mechanism` (every moving
point an unknown, rigid bodies as distances and fixed combinations of three
basis points, ball joints as shared points, hinges as two shared points, a
strut as a point on a line, two-force links as distances, the wheel-center
height and the rack as drivers) by this module's own small table
(:data:`TYPES`), keyed by ``corner.type`` and reading only ``Corner.points``,
``attach``, ``steered``, ``side`` and the wheel fields. Every type is then
solved the same way (:class:`~suspkit.natural.NaturalModel`: Newton with the
exact Jacobian, continuation along the path).

Conventions read from the hardpoint schema, not from the main path: a link
that carries a spring, damper or bar end (multilink) is a body whose spin
about its own axis is fixed by a universal joint at its inner end, cross axis
``unit(d x ref)`` on the chassis and ``d x cross`` on the link (d the link's
unit direction inner -> outer, ref = z unless |d_z| >= 0.9, then x); the bar's
lever turns about the line through ``arb_pivot`` parallel to y.

The steering axis (:func:`steering_axis`) is the zero-pitch line nearest the
body z axis among the motions of the wheel carrier relative to the body that
the guides allow with the steering link removed: the null space of the
constraint Jacobian without the tie-rod row.

Frame ISO 8855 (x forward, y left, z up), lengths in mm, the corner as given
(left, or ``Corner.mirrored()``). Inputs: ``travel_mm`` = wheel-center z minus
its design z along body z (+ = bump); ``rack_mm`` = displacement of the rack
end (``tie_rod_inner``) along +y, steered corners only.
"""

from __future__ import annotations

import math
import weakref
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.spatial.transform import Rotation

from suspkit.errors import LinkageLockupError, SuspkitInputError
from suspkit.hardpoints import Corner
from suspkit.natural import (
    Body,
    Driver,
    Link,
    Mechanism,
    NaturalModel,
    NotReached,
    OnLine,
    Slider,
    Universal,
    on_line_normals,
    twist,
    zero_pitch_axes,
)

Y_AXIS = np.array([0.0, 1.0, 0.0])
Z_AXIS = (0.0, 0.0, 1.0)
AT_INFINITY_RAD_PER_MM = 1e-9  # |w| below this: IC beyond ~1e9 mm, reported as NaN
SPIN_TIP_MM = 100.0            # the virtual point on the spin axis, out from the wheel center
LINK_ENDS = ("spring_outer", "damper_outer", "rod_outer", "arb_link_outer")
WHEEL, TIP = "wheel_center", "~spin_tip"
_DAMPER_DEFAULTS = (("damper_inner", "spring_inner"), ("damper_outer", "spring_outer"))
_MULTILINK_LINKS = ("upper_front_link", "upper_rear_link", "lower_front_link",
                    "lower_rear_link", "tie_rod")
_TOE_LINK = ("toe_hinge_lower", "toe_hinge_upper", "tie_rod_inner", "tie_rod_outer")


@dataclass(frozen=True)
class TypeDescription:
    """One corner type as data: ``bodies`` (name, points, chassis pivot pair or
    None), two-force ``links`` (name, inner, outer; the one named ``tie_rod`` is
    the steering link), ``on_lines`` (name, point, body, origin), the body that
    carries the wheel, where a link end sits when ``attach`` does not say,
    the ``chassis`` points among the bodies' and links' points (pivots, inner
    link ends; ``tie_rod_inner`` moves to the rack when steered), and
    ``toe_link``: the optional toe link of :func:`_with_toe_link` (all its
    points or none)."""

    bodies: tuple
    links: tuple
    wheel_body: str
    attach: dict
    chassis: tuple
    on_lines: tuple = ()
    toe_link: bool = False


_LOWER_ARM = ("lca", ("lca_front", "lca_rear", "lca_outer"), ("lca_front", "lca_rear"))
_UPPER_ARM = ("uca", ("uca_front", "uca_rear", "uca_outer"), ("uca_front", "uca_rear"))
_ROCKER = ("rocker", ("rocker_pivot", "rocker_axis", "rod_inner"), ("rocker_pivot", "rocker_axis"))
_TIE_ROD = ("tie_rod", "tie_rod_inner", "tie_rod_outer")
_WISHBONE_UPRIGHT = ("upright", ("lca_outer", "uca_outer", "tie_rod_outer"), None)
_WISHBONE_CHASSIS = _LOWER_ARM[2] + _UPPER_ARM[2] + ("tie_rod_inner",)


def _wishbone(rocker: bool, attach: dict) -> TypeDescription:
    return TypeDescription(
        bodies=(_LOWER_ARM, _UPPER_ARM, _WISHBONE_UPRIGHT) + ((_ROCKER,) if rocker else ()),
        links=(_TIE_ROD,) + ((("rod", "rod_outer", "rod_inner"),) if rocker else ()),
        wheel_body="upright", attach=attach,
        chassis=_WISHBONE_CHASSIS + (_ROCKER[2] if rocker else ()))


#: every corner type this reference knows, by ``corner.type``
TYPES = {
    "double_wishbone": _wishbone(False, {"spring_outer": "lca", "arb_link_outer": "lca"}),
    "pushrod": _wishbone(True, {"spring_outer": "rocker", "rod_outer": "lca",
                                "arb_link_outer": "rocker"}),
    "pullrod": _wishbone(True, {"spring_outer": "rocker", "rod_outer": "uca",
                                "arb_link_outer": "rocker"}),
    "macpherson": TypeDescription(
        bodies=(_LOWER_ARM, ("upright", ("lca_outer", "strut_lower", "tie_rod_outer"), None)),
        links=(_TIE_ROD,), wheel_body="upright",
        attach={"spring_outer": "upright", "arb_link_outer": "lca"},
        chassis=_LOWER_ARM[2] + ("tie_rod_inner", "strut_top"),
        on_lines=(("strut", "strut_top", "upright", "strut_lower"),)),
    "multilink": TypeDescription(
        bodies=(("upright", tuple(f"{n}_outer" for n in _MULTILINK_LINKS), None),),
        links=tuple((n, f"{n}_inner", f"{n}_outer") for n in _MULTILINK_LINKS),
        wheel_body="upright", attach={"spring_outer": "lower_rear_link"},
        chassis=tuple(f"{n}_inner" for n in _MULTILINK_LINKS)),
    "trailing_arm": TypeDescription(
        bodies=(("arm", ("arm_pivot_inner", "arm_pivot_outer"),
                 ("arm_pivot_inner", "arm_pivot_outer")),),
        links=(), wheel_body="arm", attach={"spring_outer": "arm", "arb_link_outer": "arm"},
        chassis=("arm_pivot_inner", "arm_pivot_outer"), toe_link=True),
}


def _with_toe_link(desc: TypeDescription) -> TypeDescription:
    """A trailing arm with its toe link: the upright hinged to the arm about
    toe_hinge_lower -> toe_hinge_upper, its toe set by the tie rod."""
    (arm, points, pivot), = desc.bodies
    return TypeDescription(
        bodies=((arm, points + _TOE_LINK[:2], pivot),
                ("upright", ("toe_hinge_lower", "toe_hinge_upper", "tie_rod_outer"), None)),
        links=(_TIE_ROD,), wheel_body="upright", attach=desc.attach,
        chassis=desc.chassis + ("tie_rod_inner",), toe_link=False)


def _link_cross_axes(inner: np.ndarray, outer: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The universal joint's chassis axis and link axis at a link's inner end."""
    d = (outer - inner) / np.linalg.norm(outer - inner)
    ref = np.array([0.0, 0.0, 1.0]) if abs(d[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    cross = np.cross(d, ref)
    cross /= np.linalg.norm(cross)
    return cross, np.cross(d, cross)


@dataclass(frozen=True)
class CornerMechanism:
    """A corner's mechanism and what the reference reads from it: the
    ``wheel_body`` (carries the wheel center), the ``steering`` link's name
    (None without one), ``rocker`` (pivot, axis point, rocker point) and
    ``arb`` (pivot, lever point) where present, ``attach`` (the body of each
    link end) and the compiled ``model``."""

    mechanism: Mechanism
    model: NaturalModel
    wheel_body: str
    steering: str | None
    rocker: tuple[str, str, str] | None
    arb: tuple[str, str] | None
    attach: dict


def _fail(corner: Corner, key: str, problem: str):
    raise SuspkitInputError(problem, source=corner.source, key=key)


def describe(corner: Corner, load_frames: bool = False) -> CornerMechanism:
    """The natural-coordinate mechanism of ``corner`` (either side) from
    :data:`TYPES`; drivers: 0 = travel (wheel-center z), 1 = rack (+y).
    ``load_frames`` adds to the wheel body and the bar's lever four virtual
    points (origin + 100 mm along x, y, z) that carry applied moments."""
    held = _KEYS.get(id(corner))
    if held is None or held[0]() is not corner:
        if len(_KEYS) > 256:
            _KEYS.clear()
        held = (weakref.ref(corner), _CornerKey(corner))
        _KEYS[id(corner)] = held
    return _describe(held[1], load_frames)


_KEYS: dict = {}     # id(corner) -> (weak reference, key): the key built once per corner


class _CornerKey:
    """A corner hashed by its geometry, so the compiled mechanism is reused."""

    def __init__(self, corner: Corner):
        self.corner = corner
        pts = tuple(sorted((k, tuple(np.asarray(v, dtype=float))) for k, v in
                           corner.points.items()))
        self.key = (corner.type, corner.side, corner.steered, pts,
                    tuple(sorted(corner.attach.items())), tuple(corner.wheel_center_mm),
                    corner.static_camber_deg, corner.static_toe_deg, corner.source)

    def __hash__(self):
        return hash(self.key)

    def __eq__(self, other):
        return self.key == other.key


@lru_cache(maxsize=64)
def _describe(key: _CornerKey, load_frames: bool) -> CornerMechanism:
    corner = key.corner
    if corner.type not in TYPES:
        _fail(corner, "type", f"the reference solver has no description of {corner.type!r}")
    desc = TYPES[corner.type]
    p = {k: np.asarray(v, dtype=float) for k, v in corner.points.items()}
    toe = [n for n in _TOE_LINK if n in p]
    if desc.toe_link:
        if toe and len(toe) != len(_TOE_LINK):
            missing = next(n for n in _TOE_LINK if n not in p)
            _fail(corner, f"points.{missing}", "missing point (a toe link needs "
                  + ", ".join(_TOE_LINK) + ")")
        if toe:
            desc = _with_toe_link(desc)
        elif corner.steered:
            _fail(corner, "steered", "a trailing arm without a toe link cannot be steered")
    for name in {n for _b, pts, _pv in desc.bodies for n in pts} | {
            n for _l, a, b in desc.links for n in (a, b)}:
        if name not in p:
            _fail(corner, f"points.{name}", f"missing point (required for a {corner.type} "
                  "corner)")
    for end, source in _DAMPER_DEFAULTS:
        p.setdefault(end, p[source].copy())
    design = dict(p)
    design[WHEEL] = np.asarray(corner.wheel_center_mm, dtype=float)
    design[TIP] = design[WHEEL] + SPIN_TIP_MM * corner.spin_axis_design()
    bodies = {name: list(points) for name, points, _pivot in desc.bodies}
    pivots = {name: pivot for name, _points, pivot in desc.bodies}
    bodies[desc.wheel_body] += [WHEEL, TIP]
    links = {name: (a, b) for name, a, b in desc.links}
    universals = []
    attach = {}
    spring_body = corner.attach.get("spring_outer", desc.attach["spring_outer"])
    defaults = {"spring_outer": spring_body, "damper_outer": spring_body,
                "arb_link_outer": desc.attach.get("arb_link_outer", spring_body),
                "rod_outer": desc.attach.get("rod_outer")}
    for end in LINK_ENDS:
        if end not in p or (end == "rod_outer" and "rocker" not in bodies):
            continue
        body = corner.attach.get(end, defaults[end])
        attach[end] = body
        if body == "tie_rod":
            _fail(corner, f"attach.{end}", "the steering link cannot carry a link end")
        if body in links and body not in bodies:      # a link carrying an end: an arm body
            inner, outer = links.pop(body)
            cross, spin = _link_cross_axes(p[inner], p[outer])
            design[f"~{body}~cross"] = p[inner] + 100.0 * cross
            design[f"~{body}~spin"] = p[inner] + 100.0 * spin
            bodies[body] = [inner, outer, f"~{body}~spin"]
            pivots[body] = None
            universals.append(Universal(f"{body}~universal", body, inner, f"~{body}~cross",
                                        f"~{body}~spin"))
        if body not in bodies:
            _fail(corner, f"attach.{end}", f"no body {body!r} on a {corner.type} corner")
        bodies[body].append(end)
    on_lines = [OnLine(*spec) for spec in desc.on_lines]
    for joint in on_lines:
        normals = on_line_normals(design, joint)
        design.update(normals)
        bodies[joint.body] += list(normals)
    arb = None
    if "arb_link_outer" in p:
        arb = ("arb_pivot", "arb_link_inner")
        design["~arb~axis"] = p["arb_pivot"] + 100.0 * Y_AXIS
        bodies["arb"] = ["arb_pivot", "~arb~axis", "arb_link_inner"]
        pivots["arb"] = None
        links["arb_link"] = ("arb_link_outer", "arb_link_inner")
    if load_frames:
        for body, origin in ((desc.wheel_body, WHEEL), ("arb", "arb_link_inner")):
            if body in bodies:
                for k, offset in enumerate(np.eye(4, 3, -1) * 100.0):
                    design[f"~{body}~load{k}"] = design[origin] + offset
                    bodies[body].append(f"~{body}~load{k}")
    rack = ("tie_rod_inner",) if corner.steered else ()
    moving = {n for pts in bodies.values() for n in pts} | {n for ab in links.values() for n in ab}
    chassis = set(desc.chassis) | {"arb_pivot", "~arb~axis"}
    ground = {n for n in design if n not in moving or n in chassis} - set(rack)
    mech = Mechanism(
        design=design, ground=frozenset(ground),
        bodies=tuple(Body(name, tuple(pts), pivots.get(name)) for name, pts in bodies.items()),
        links=tuple(Link(name, a, b, steering=name == "tie_rod")
                    for name, (a, b) in links.items()),
        on_lines=tuple(on_lines), universals=tuple(universals),
        drivers=(Driver("travel", WHEEL, Z_AXIS, 0),),
        sliders=(Slider("rack", rack, tuple(Y_AXIS), 1),) if rack else (), n_drivers=2)
    try:
        model = NaturalModel(mech)
    except ValueError as err:
        _fail(corner, "points", str(err))
    _, J = model.residual_jacobian(model.X0, [0.0, 0.0])
    sv = np.linalg.svd(J[:, model.columns], compute_uv=False)
    if len(model.columns) != model.n_rows or sv[-1] < 1e-9 * sv[0]:
        _fail(corner, "points", f"the {corner.type} mechanism is not determined at design: "
              "its guides leave the wheel free or hold it twice (singular Jacobian)")
    rocker = ("rocker_pivot", "rocker_axis", "rod_inner") if "rocker" in bodies else None
    steering = next((link.name for link in mech.links if link.steering), None)
    return CornerMechanism(mech, model, desc.wheel_body, steering, rocker, arb, attach)


# -- solving ------------------------------------------------------------------------------------
def contact_point(wheel_center: np.ndarray, spin_axis: np.ndarray, radius_mm: float) -> np.ndarray:
    """Lowest point of the rim circle (radius ``radius_mm`` about the wheel center, in the
    wheel plane, i.e. perpendicular to the spin axis)."""
    down = np.array([0.0, 0.0, -1.0])
    in_plane = down - np.dot(down, spin_axis) * spin_axis
    return wheel_center + radius_mm * in_plane / np.linalg.norm(in_plane)


def _angle_about(p0: np.ndarray, p: np.ndarray, center: np.ndarray, axis: np.ndarray) -> float:
    """Signed rotation (rad, right-handed about unit ``axis``) taking p0 to p about ``center``."""
    r0, r = p0 - center, p - center
    r0 = r0 - (r0 @ axis) * axis
    r = r - (r @ axis) * axis
    return math.atan2(float(np.cross(r0, r) @ axis), float(r0 @ r))


def _state(cm: CornerMechanism, corner: Corner, X: np.ndarray) -> dict:
    """The reference's output of one state: every hardpoint, the wheel center,
    contact point, spin axis and the rocker / bar angles (deg)."""
    model = cm.model
    out = {name: X[model.index[name]].copy() for name in corner.points}
    out[WHEEL] = X[model.index[WHEEL]].copy()
    spin = (X[model.index[TIP]] - out[WHEEL]) / SPIN_TIP_MM
    out["spin_axis"] = spin / np.linalg.norm(spin)
    out["contact"] = contact_point(out[WHEEL], out["spin_axis"], corner.wheel_radius_mm)
    design = model.mech.design
    if cm.rocker:
        pivot, axis_point, point = cm.rocker
        axis = design[axis_point] - design[pivot]
        out["rocker_deg"] = corner.y_sign * math.degrees(_angle_about(
            design[point], out[point], design[pivot], axis / np.linalg.norm(axis)))
    if cm.arb:
        pivot, point = cm.arb
        out["arb_deg"] = math.degrees(_angle_about(design[point], out[point], design[pivot],
                                                   Y_AXIS))
    return out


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
    cm = describe(corner)
    targets = np.stack([travel, rack], axis=1)
    states = []
    try:
        for q, values in zip(cm.model.walk(targets), targets, strict=False):
            states.append(_state(cm, corner, cm.model.positions(q, values)))
    except NotReached as err:
        t, r = err.values
        raise LinkageLockupError(
            f"reference solver did not converge at travel {t:.3f} mm, rack {r:.3f} mm "
            f"(residual {err.residual:.2e} mm: lock-up or out of reach)",
            source=corner.source, travel_mm=float(t), rack_mm=float(r)) from None
    result = {k: np.array([st[k] for st in states]) for k in states[0]}
    result["residual_mm"] = closure_residual_mm(corner, result, travel, rack)
    return result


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


# -- reading a state of any solver --------------------------------------------------------------
def coordinates(cm: CornerMechanism, points: dict, travel_mm=0.0, rack_mm=0.0) -> np.ndarray:
    """Every point of the mechanism (virtual ones included, (n, 3) mm) at a
    state given by its hardpoints, ``wheel_center`` and ``spin_axis``; with
    (S, 3) points and (S,) travel and rack, (S, n, 3) for S states."""
    given = {k: np.asarray(v, dtype=float) for k, v in points.items() if k in cm.model.index}
    for end, source in _DAMPER_DEFAULTS:
        given.setdefault(end, given[source])
    given[TIP] = (np.asarray(points[WHEEL], dtype=float)
                  + SPIN_TIP_MM * np.asarray(points["spin_axis"], dtype=float))
    values = np.stack(np.broadcast_arrays(np.asarray(travel_mm, dtype=float),
                                          np.asarray(rack_mm, dtype=float)), axis=-1)
    return cm.model.coordinates(given, values)


def travel_motion(corner: Corner, points: dict, travel_mm: float, rack_mm: float = 0.0
                  ) -> tuple[dict, dict]:
    """The exact first-order motion per mm of travel (rack held) at a state of
    any solver (hardpoints, ``wheel_center``, ``spin_axis``): (velocity (3,)
    mm/mm of every hardpoint and of ``wheel_center``, angular velocity (3,)
    rad/mm of every moving body), from the tangent of the reference's rows."""
    cm = describe(corner)
    model = cm.model
    rack = rack_mm if corner.steered else 0.0
    X = coordinates(cm, points, travel_mm, rack)
    tangent = model.tangent(X[model.unknown].ravel(), [travel_mm, rack])
    v = np.zeros_like(X)
    v[model.unknown] = tangent[:, 0].reshape(-1, 3)
    velocity = {n: v[model.index[n]] for n in [*corner.points, WHEEL] if n in model.index}
    omega = {}
    for body in cm.mechanism.bodies:
        idx = [model.index[n] for n in body.points]
        omega[body.name] = twist(X[idx], v[idx])[0]
    return velocity, omega


def closure_residual_mm(corner: Corner, points: dict, travel_mm, rack_mm):
    """Largest violation (mm) of every constraint of the corner at a solved state.

    ``points`` holds every hardpoint plus ``wheel_center`` and ``spin_axis`` (any
    solver's output; (S, 3) arrays with (S,) travel and rack give (S,)). Checks
    every row of the corner's mechanism (rigid bodies with the spin axis as a
    point 100 mm out, links, the strut line, the universal joints, the
    wheel-center height equal to design + travel) with its virtual points
    placed by a rigid fit of their bodies, the chassis points fixed and the
    rack end moved by ``rack_mm`` along y.
    """
    cm = describe(corner)
    model = cm.model
    travel = np.asarray(travel_mm, dtype=float)
    rack = np.asarray(rack_mm, dtype=float) * (1.0 if corner.steered else 0.0)
    travel, rack = np.broadcast_arrays(travel, rack)
    values = np.stack([travel, rack], axis=-1)
    X = coordinates(cm, points, travel, rack)
    rows, _ = model.residual_jacobian(X, values, jacobian=False)
    errors = [np.max(np.abs(rows), axis=-1)]
    expected = (model.X0.ravel() + values @ model.slide_flat.T).reshape(values.shape[:-1]
                                                                        + (-1, 3))
    for name in model.given:
        if name in points:
            errors.append(np.max(np.abs(np.asarray(points[name])
                                        - expected[..., model.index[name], :]), axis=-1))
    worst = np.max(np.stack(errors), axis=0)
    return float(worst) if worst.ndim == 0 else worst


def point_bodies(corner: Corner) -> dict[str, str]:
    """Which body carries each hardpoint: chassis, rack, the wheel body
    (upright, or arm) for a point it shares, else the moving body that holds it
    (lca, uca, rocker, arb, a multilink link carrying an end)."""
    cm = describe(corner)
    mech = cm.mechanism
    out = {}
    for name in corner.points:
        holders = [b.name for b in mech.bodies if name in b.points]
        if name in mech.ground:
            out[name] = "chassis"
        elif any(name in s.points for s in mech.sliders):
            out[name] = "rack"
        elif cm.wheel_body in holders:
            out[name] = cm.wheel_body
        elif holders:
            out[name] = holders[0]
        else:
            out[name] = "chassis"
    return out


def rigid_bodies(corner: Corner) -> dict[str, list[str]]:
    """Names of the points on each moving rigid body (fixed points of its
    pivots included; the wheel body also holds ``wheel_center``)."""
    cm = describe(corner)
    return {b.name: [n for n in b.points if not n.startswith("~")]
            for b in cm.mechanism.bodies}


# -- metrics ------------------------------------------------------------------------------------
def steering_axis(corner: Corner, points: dict) -> tuple[np.ndarray, np.ndarray]:
    """The steering axis at a state (points of any solver, with ``spin_axis``):
    (a point on it, unit direction with z > 0), mm; NaN where the wheel body
    has no steering freedom (a trailing arm without toe link). Points may be
    (S, 3) arrays of S states: then (S, 3) each.

    The instantaneous pure-rotation axis of the wheel body relative to the
    chassis among the motions allowed with the steering link removed (the
    null space of the constraint Jacobian without its row and the travel
    driver, spanned by the responses to a unit change of either): of the two
    zero-pitch lines of that 2-system, the one nearest the body z axis.
    """
    cm = describe(corner)
    model = cm.model
    many = np.ndim(points[WHEEL]) == 2
    n_states = len(points[WHEEL]) if many else 1
    nan = np.full((n_states, 3), np.nan)
    if cm.steering is None:
        return (nan, nan) if many else (nan[0], nan[0])
    X = coordinates(cm, points, np.zeros(n_states), np.zeros(n_states))
    try:
        motions = model.free_motions(X, np.zeros((n_states, 2)), release={cm.steering})
    except np.linalg.LinAlgError:
        return (nan, nan) if many else (nan[0], nan[0])   # locked: no instantaneous axis
    carrier = [k for k, n in enumerate(model.unknown_names)
               if n in cm.mechanism.body(cm.wheel_body).points]
    where = X[:, model.unknown[carrier]]
    velocity = motions.reshape(n_states, -1, 3, motions.shape[-1])[:, carrier]
    twists = [twist(where, velocity[..., m]) for m in range(2)]
    point, direction, valid = zero_pitch_axes(*twists)
    upright = np.where(valid, np.abs(direction[..., 2]), -1.0)
    pick = np.argmax(upright, axis=1)
    rows = np.arange(n_states)
    point, direction = point[rows, pick], direction[rows, pick]
    direction = direction * np.where(direction[:, 2] < 0.0, -1.0, 1.0)[:, None]
    ok = valid[rows, pick][:, None]
    point, direction = np.where(ok, point, np.nan), np.where(ok, direction, np.nan)
    return (point, direction) if many else (point[0], direction[0])


def reference_metrics(corner: Corner, solution: dict) -> dict[str, np.ndarray]:
    """Wheel-geometry metrics of solved states, written from interface.md sections 1 and 3.

    Angles in deg, lengths in mm, body frame. Steering axis: :func:`steering_axis`
    (for ball joints the line through them, for a strut lower ball joint -> strut
    top), NaN columns where there is none. The ground plane is the horizontal
    plane through each state's contact point.
    """
    side = corner.y_sign
    spin = solution["spin_axis"]
    contact = solution["contact"]
    wheel = solution["wheel_center"]
    lower, k = steering_axis(corner, {n: v for n, v in solution.items() if np.ndim(v) == 2})

    def axis_at_height(z):
        return lower + k * ((z - lower[:, 2]) / k[:, 2])[:, None]

    ground = axis_at_height(contact[:, 2])
    at_wheel = axis_at_height(wheel[:, 2])
    contact0 = contact_point(corner.wheel_center_mm, corner.spin_axis_design(),
                             corner.wheel_radius_mm)
    damper = [solution.get(n, solution[s]) for n, s in _DAMPER_DEFAULTS]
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
        "damper_length_mm": np.linalg.norm(damper[1] - damper[0], axis=1),
    }
    for key in ("rocker_deg", "arb_deg"):
        if key in solution:
            columns[key] = solution[key]
    return columns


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
    cm = describe(corner)
    names = [n for n in cm.mechanism.body(cm.wheel_body).points
             if n in corner.points and n not in cm.mechanism.ground] + [WHEEL]
    body = np.stack([path[n] for n in names], axis=1).reshape(len(travel), 3, len(names), 3)
    body = np.concatenate([body, (path[WHEEL] + SPIN_TIP_MM * path["spin_axis"]).reshape(
        len(travel), 3, 1, 3)], axis=2)
    contact = path["contact"].reshape(len(travel), 3, 3)
    wheel = path[WHEEL].reshape(len(travel), 3, 3)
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
        along = (cl[i] - cr[i]) / np.linalg.norm(cl[i] - cr[i])
        up = np.array([-along[1], along[0]])
        rel = point - (cl[i] + cr[i]) / 2
        heights.append(rel @ up)
        laterals.append(rel @ along)
    return np.array(heights), np.array(laterals)
