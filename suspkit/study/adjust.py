"""Setup adjusters solved exactly on the full nonlinear linkage.

An adjuster changes the corner's assembly by one number (mm):

- ``shim`` at a ball joint (``uca_outer``, ``lca_outer``: the joint moved on
  its arm) or at an arm's pivots (``uca``, ``lca``: the arm and both pivots
  moved on the chassis), along ``direction`` (default outboard, +y);
- ``length`` of a two-force link (``tie_rod``, ``rod``, any link of the
  corner's topology), + = longer at its outer (ball) end; with ``end =
  "inner"`` the link keeps its length and its inner pickup slides along it
  by the value (+ = toward the outer end: a slotted or eccentric bracket,
  the same push on the outer end); with a
  thread ``pitch_mm`` also reported as turns;
- ``mount``: the strut top (``strut_top``) moved on the chassis along
  ``direction`` (default outboard);
- ``ride_height``: the body raised by the value (mm; the wheel center stays
  at its height above the ground, the linkage moves to travel -value); with
  ``pitch_mm`` the spring perch turns that keep the spring load.

The adjusted corner is the design pose re-assembled by Newton on the loop
closures with the changed body geometry (wheel center at its design height,
rack centered), so every point, the wheel center and the static camber and
toe follow exactly; no small-angle step anywhere. Target values on sweep
columns at a wheel travel are met by Newton on the adjuster values with the
exact Jacobian (implicit function theorem through the re-assembly and the
sweep), within each adjuster's range; a target that cannot be met is named.
Frame and units: the left corner file's (ISO, mm, deg).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from suspkit import metrics
from suspkit.adjusters import (  # noqa: F401 (re-exported: the adjust API)
    ADJUSTER_KEYS,
    DEFAULT_RANGE_MM,
    KINDS,
    Adjuster,
    check_adjuster,
    read_adjusters,
)
from suspkit.errors import LinkageLockupError, SuspkitInputError
from suspkit.hardpoints import Corner
from suspkit.jet import Jet
from suspkit.linkage.solver import Linkage
from suspkit.linkage.topology import CHASSIS
from suspkit.loads.mechanism import Link, Mechanism
from suspkit.study.implicit import (
    Modification,
    Parameters,
    body_point,
    forward,
    residual_rows,
)
from suspkit.study.sensitivity import bump_sensitivity
from suspkit.sweep import bump_sweep

TOLERANCE = 1e-10            # target residual (column units)
NEWTON_TOLERANCE_MM = 1e-12  # re-assembly closure
MAX_ITERATIONS = 40


@dataclass(frozen=True)
class Target:
    """A sweep column's value (column units) at wheel travel ``travel_mm``."""

    column: str
    value: float
    travel_mm: float = 0.0


@dataclass(frozen=True)
class AdjustResult:
    """The solved adjuster values (mm), the adjusted corner, each target's
    achieved value, the targets not met (with the reason) and, for
    comparison, the one-step linear (small-angle) prediction and what it
    really gives."""

    adjusters: tuple[Adjuster, ...]
    values_mm: np.ndarray
    corner: Corner
    targets: tuple[Target, ...]
    achieved: np.ndarray
    unreachable: tuple[str, ...]
    iterations: int
    linear_mm: np.ndarray
    linear_achieved: np.ndarray | None


def check_targets(corner: Corner, targets) -> None:
    """Each target names a bump-sweep column of this corner (not an input)."""
    columns = [c for c in bump_sweep(corner, [0.0]).column_names
               if c not in ("travel_mm", "closure_residual_mm")]
    for t in targets:
        if t.column not in columns:
            raise SuspkitInputError(f"unknown sweep column {t.column!r} (one of "
                                    f"{', '.join(columns)})", key="--target")


def default_adjuster(corner: Corner, column: str) -> Adjuster | None:
    """The adjuster a target on ``column`` uses when the file declares none:
    camber by a shim at the upper ball joint of the steering axis (a
    strut's top mount laterally), toe by the tie-rod length; None where the
    corner has neither."""
    mech = Mechanism.of(corner)
    axis = getattr(corner.kind, "steering_axis", None)
    top = axis[1] if axis else None           # the steering axis's upper end (physical)
    if column.startswith("camber"):
        if top in loop_points(mech):
            return Adjuster("upper_ball_joint_shim", "shim", top)
        if any(top in m.points for m in mech.mounts if m.side == "chassis"):
            return Adjuster(f"{top}_lateral", "mount", top)
        return None
    if column.startswith("toe") and "tie_rod" in mech.link_of:
        return Adjuster("tie_rod_length", "length", "tie_rod")
    return None


# -- the adjusted assembly -------------------------------------------------------
@dataclass
class _Pose:
    q: np.ndarray
    travel_mm: np.ndarray
    rack_mm: np.ndarray


def _link(mech: Mechanism, adj: Adjuster) -> Link:
    """The two-force link a length adjuster acts on (an input error if the
    corner's topology has none of that name)."""
    link = mech.link_of.get(adj.at)
    if link is None:
        raise SuspkitInputError(f"a length adjuster acts on a two-force link (one of "
                                f"{', '.join(mech.link_of)}), got {adj.at!r}",
                                source=mech.corner.source, key=f"adjusters.{adj.name}")
    return link


def _modification(corner: Corner, adjusters, values):
    """(Modification, point moves (mm, design frame of each point's body),
    body lift) for adjuster ``values`` (numbers or Jets), from the corner's
    topology (:class:`~suspkit.loads.mechanism.Mechanism`)."""
    p = corner.points
    loop_offsets, joint_offsets, moves = {}, {}, {}
    lift = 0.0
    mech = Mechanism.of(corner)
    chassis = mech.body_of

    def add(where: dict, key: str, offset) -> None:
        where[key] = where.get(key, 0.0) + offset

    for k, adj in enumerate(adjusters):
        a = values[k]
        u = np.array(adj.direction)
        if adj.kind == "ride_height":
            lift = lift + a
        elif adj.kind == "length":
            link = _link(mech, adj)
            d = p[link.outer] - p[link.inner]
            along = d / np.linalg.norm(d) * a
            if adj.end == "inner":         # the inner pickup slides along the link
                add(joint_offsets, link.body, along)
                add(moves, link.inner, along)
            elif link.loop is None:        # the body hanging on the link: its joint moves
                add(joint_offsets, link.other, along)
            else:
                add(loop_offsets, link.outer, along)
        elif adj.at in loop_points(mech):
            add(loop_offsets, adj.at, u * a)          # a ball joint moved on its arm
        elif adj.at in upright_joint_points(mech):
            add(joint_offsets, "upright", u * a)      # the upright's joint on its parent
        else:  # arm pivots or a chassis mount: a chassis-side joint moved
            body, anchors = _chassis_joint(mech, adj.at)
            add(joint_offsets, body, u * a)
            for name in p:   # chassis points at the moved joint (a strut's spring seat)
                if chassis[name] == CHASSIS and any(
                        np.linalg.norm(p[name] - p[anchor]) < 1e-9 for anchor in anchors):
                    add(moves, name, u * a)
    return Modification(loop_offsets, joint_offsets), moves, lift


def loop_points(mech: Mechanism) -> set[str]:
    """The ball joints a shim moves on the first body of their loop closure
    (an arm's ball joint on the upright; not a link's)."""
    return {point for _, point, _ in mech.upright_balls}


def upright_joint_points(mech: Mechanism) -> set[str]:
    """The point of the upright's own joint on its parent (a lower ball joint)."""
    return {m.points[0] for m in mech.mounts if m.side == "upright" and m.kind == "ball"}


def _chassis_joint(mech: Mechanism, at: str) -> tuple[str, tuple[str, ...]]:
    """(body, its chassis points) of the chassis joint a shim or mount
    adjuster names: an arm by its body name (``lca``) or a mount by its point
    (``strut_top``)."""
    for m in mech.mounts:
        if m.side == "chassis" and (m.body == at or at in m.points):
            return m.body, m.points
    raise SuspkitInputError(f"{at!r} is no arm or chassis mount of this corner",
                            source=mech.corner.source)


def _real(x):
    return x.v if isinstance(x, Jet) else x


def _real_modification(mod: Modification) -> Modification:
    return Modification({k: _real(v) for k, v in mod.loop_offsets.items()},
                        {k: _real(v) for k, v in mod.joint_offsets.items()})


def _closure(linkage: Linkage, corner: Corner, q: np.ndarray, mod: Modification, travel):
    """(residual (nv,), Jacobian (nv, nv)) of the re-assembly at q."""
    nv = linkage.nv
    dv = Jet(np.zeros((1, nv)), np.eye(nv)[None])
    res, _ = residual_rows(linkage, corner, _Pose(q, np.array([travel]), np.zeros(1)), dv,
                           np.zeros((1, nv)), mod)
    return res.v[0], res.d[0]


def _assemble(linkage: Linkage, corner: Corner, mod: Modification, travel: float,
              q: np.ndarray) -> np.ndarray | None:
    """Newton from q to the closed assembly; None when it does not converge."""
    model = linkage.pin.model
    for _ in range(MAX_ITERATIONS):
        r, a = _closure(linkage, corner, q, mod, travel)
        if not np.all(np.isfinite(r)):
            return None
        if np.max(np.abs(r)) < NEWTON_TOLERANCE_MM:
            return q
        try:
            dq = np.linalg.solve(a, -r)
        except np.linalg.LinAlgError:
            return None
        q = pin.integrate(model, q[0], dq)[None]
    return None


def adjusted_corner(corner: Corner, adjusters, values_mm) -> tuple[Corner, np.ndarray]:
    """The corner re-assembled with the adjusters at ``values_mm`` and the exact
    derivative of its parameters (:class:`Parameters` order) with respect to
    the values, (P, m). Raises :class:`LinkageLockupError` when it cannot
    assemble (walked there in steps, so only a real end of reach stops it)."""
    left = corner if corner.side == "left" else corner.mirrored()
    values_mm = np.asarray(values_mm, dtype=float)
    m = len(adjusters)
    linkage = Linkage(left)
    nv = linkage.nv
    q = linkage.pin.q_design[None]
    fractions, done = [1.0], 0.0
    while fractions:
        f = fractions[0]
        mod, _, lift = _modification(left, adjusters, f * values_mm)
        q_new = _assemble(linkage, left, mod, -lift, q)
        if q_new is None:
            if f - done < 1e-4:
                raise LinkageLockupError(
                    "cannot assemble with adjusters " + ", ".join(
                        f"{a.name} = {v:+.3f} mm" for a, v in zip(adjusters, values_mm,
                                                                   strict=True))
                    + f": the linkage runs out of reach at {done:.0%} of the way",
                    source=left.source)
            fractions.insert(0, 0.5 * (done + f))
            continue
        q, done = q_new, fractions.pop(0)
    # implicit function theorem through the re-assembly: seeds [values (m), dv (nv)]
    mod, _, lift = _modification(left, adjusters, Jet(values_mm, np.eye(m + nv)[:m]))
    dv = Jet(np.zeros((1, nv)), np.concatenate([np.zeros((1, nv, m)), np.eye(nv)[None]], 2))
    res, _ = residual_rows(linkage, left, _Pose(q, -_row(lift), np.zeros(1)), dv,
                           np.zeros((1, nv)), mod)
    a_mat = res.d[0, :, m:]
    dq = -np.linalg.solve(a_mat, res.d[0, :, :m])
    values = Jet(values_mm, np.eye(m))
    mod, moves, lift = _modification(left, adjusters, values)
    bodies = forward(linkage, left, q, Jet(np.zeros((1, nv)), dq[None]), np.zeros((1, nv)), mod)
    params = _parameters(left, linkage, bodies, moves, lift, m)
    real = Parameters.of(left).corner(left, params.v).with_points()
    return real, params.d


def _row(lift):
    """The body lift as a one-state travel array (a Jet keeps its derivative)."""
    return lift[None] if isinstance(lift, Jet) else np.atleast_1d(float(lift))


def _parameters(left: Corner, linkage: Linkage, bodies, moves, lift, m: int) -> Jet:
    """The adjusted corner's parameter vector (Jet over the m adjuster values)."""
    up = np.array([0.0, 0.0, 1.0])
    topology = linkage.topology
    parts = []
    for name, p0 in left.points.items():
        body = topology.point_body[name]
        if body == CHASSIS:
            x = Jet(p0, np.zeros((3, m))) + moves.get(name, 0.0)
        else:
            x = body_point(bodies[body], p0 + moves.get(name, 0.0))[0]
        parts.append(x + up * lift)
    upright = bodies[topology.wheel_body]
    wc = body_point(upright, left.wheel_center_mm)[0] + up * lift
    spin = np.einsum("nij,j->ni", upright.rotation, left.spin_axis_design())
    camber, toe = metrics.camber_toe_deg(spin, left.y_sign)
    radius = Jet(np.array([left.wheel_radius_mm]), np.zeros((1, m)))
    return np.concatenate([*parts, wc, radius, camber, toe])


def perch_change_mm(original: Corner, adjusted: Corner) -> float:
    """How far the spring perch moves (mm, + = the spring's mounts farther
    apart) so the spring keeps its installed length, hence its load, when the
    ride height changes from ``original`` to ``adjusted``."""
    lengths = [bump_sweep(c, [0.0])["spring_length_mm"][0] for c in (original, adjusted)]
    return float(lengths[1] - lengths[0])


# -- meeting targets ----------------------------------------------------------------
def _evaluate(corner: Corner, adjusters, values, targets):
    """(achieved (n,), Jacobian (n, m), adjusted corner)."""
    adjusted, dtheta = adjusted_corner(corner, adjusters, values)
    travels = sorted({t.travel_mm for t in targets})
    sens = bump_sensitivity(adjusted, travels)
    achieved, jac = [], []
    for t in targets:
        if t.column not in sens.columns:
            raise SuspkitInputError(f"unknown sweep column {t.column!r} (one of "
                                    f"{', '.join(sens.columns)})", key="--target")
        i, k = travels.index(t.travel_mm), sens.columns.index(t.column)
        achieved.append(sens.values[i, k])
        jac.append(sens.derivative[i, k] @ dtheta)
    return np.array(achieved), np.array(jac), adjusted


def solve_adjusters(corner: Corner, adjusters, targets) -> AdjustResult:
    """Adjuster values (mm) meeting ``targets``: Newton with the exact Jacobian
    (least squares, minimum-norm steps), each value kept within its range; a
    step that leaves the linkage's reach is halved."""
    adjusters, targets = tuple(adjusters), tuple(targets)
    if not adjusters or not targets:
        raise SuspkitInputError("needs at least one target and one adjuster", key="--target")
    check_targets(corner, targets)
    goal = np.array([t.value for t in targets])
    low = np.array([a.range_mm[0] for a in adjusters])
    high = np.array([a.range_mm[1] for a in adjusters])
    values = np.zeros(len(adjusters))
    achieved, jac, adjusted = _evaluate(corner, adjusters, values, targets)
    linear = np.linalg.lstsq(jac, goal - achieved, rcond=None)[0]
    iterations = 0
    while iterations < MAX_ITERATIONS:
        iterations += 1
        error = goal - achieved
        if np.max(np.abs(error)) < TOLERANCE:
            break
        step = np.linalg.lstsq(jac, error, rcond=None)[0]
        for _ in range(30):
            trial = np.clip(values + step, low, high)
            try:
                new = _evaluate(corner, adjusters, trial, targets)
            except LinkageLockupError:
                step *= 0.5
                continue
            if np.linalg.norm(goal - new[0]) < np.linalg.norm(error) or np.allclose(trial,
                                                                                    values):
                break
            step *= 0.5
        else:
            break
        if np.allclose(trial, values, rtol=0.0, atol=1e-13):
            break
        values = trial
        achieved, jac, adjusted = new
    linear_achieved = None
    try:
        linear_achieved = _evaluate(corner, adjusters, np.clip(linear, low, high), targets)[0]
    except LinkageLockupError:
        pass
    error = np.abs(goal - achieved)
    tolerance = np.maximum(1e-8, 1e-9 * np.abs(goal))
    unreachable = tuple(_why(t, a, adjusters, values, low, high)
                        for t, a, e, tol in zip(targets, achieved, error, tolerance, strict=True)
                        if e > tol)
    return AdjustResult(adjusters, values, adjusted, targets, achieved, unreachable,
                        iterations, linear, linear_achieved)


def _why(target: Target, achieved: float, adjusters, values, low, high) -> str:
    at_limit = [f"{a.name} at its {'upper' if math.isclose(v, h) else 'lower'} limit "
                f"{v:+g} mm" for a, v, lo, h in zip(adjusters, values, low, high, strict=True)
                if math.isclose(v, lo) or math.isclose(v, h)]
    reason = "; ".join(at_limit) if at_limit else "no combination of the adjusters reaches it"
    return (f"{target.column} = {target.value:g} at travel {target.travel_mm:+g} mm unreachable "
            f"(best {achieved:.6g}: {reason})")
