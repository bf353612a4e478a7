"""Setup adjusters of a dependent axle (an axle file, docs/axles.md), solved on
the full nonlinear main-path mechanism (:class:`suspkit.linkage.dependent.DependentAxle`).

An axle adjuster is a ``mount``: a chassis pickup of the axle's links moved
by one number (mm) along ``direction`` (a unit vector, default +z: a bracket
with a row of holes or a slot, e.g. the Panhard rod's body-end height). The
axle stays where the file puts it at design (both wheel centers at their
design heights, the axle centered), so the link from that pickup takes the
length the new point gives it: the setup of an adjustable link re-set to the
design position after its bracket moved (a Panhard rod re-centered). ``at``
names a chassis point of the file (``panhard_rod_body``,
``upper_link_body_left``) or a side point without its side
(``upper_link_body``: both sides, the right one along the mirrored direction).

Targets are the axle bump sweep's columns (:func:`suspkit.axle_sweep.axle_columns`,
e.g. ``roll_center_height_mm``) at a wheel travel; as many adjusters as
targets, met by Newton on the adjuster values, each step a full re-build and
solve of the adjusted axle, the Jacobian by central differences of those
solves; a state is accepted when every target's residual is below
``TOLERANCE`` (1e-12) times the larger of 1 and the target's size (column
units), so the result is exact on the nonlinear mechanism, whatever the
Jacobian's own error. A target the adjusters cannot
reach within their ranges is an input error naming it.

Frame ISO 8855 vehicle frame, body fixed, mm and degrees.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from suspkit.axle_file import AxleFile
from suspkit.axle_sweep import axle_bump_sweep
from suspkit.errors import LinkageLockupError, SuspkitInputError
from suspkit.linkage.dependent import DependentAxle
from suspkit.linkage.topology import CHASSIS

DEFAULT_RANGE_MM = (-30.0, 30.0)
TOLERANCE = 1e-12            # target residual (column units, relative above 1)
STEP_MM = 1e-3               # central-difference step of the Jacobian
MAX_ITERATIONS = 30
INPUT_COLUMNS = ("travel_mm", "travel_mm_left", "travel_mm_right", "closure_residual_mm")


@dataclass(frozen=True)
class AxleAdjuster:
    """A chassis pickup ``at`` moved by the adjuster's value (mm) along the unit
    ``direction`` (left side's frame; module docstring), within ``range_mm``."""

    name: str
    at: str
    direction: tuple[float, float, float] = (0.0, 0.0, 1.0)
    range_mm: tuple[float, float] = DEFAULT_RANGE_MM


@dataclass(frozen=True)
class AxleTarget:
    """An axle bump-sweep column's value (column units) at equal wheel travel
    ``travel_mm`` (mm, + bump)."""

    column: str
    value: float
    travel_mm: float = 0.0


@dataclass(frozen=True)
class AxleAdjustResult:
    """The solved adjuster values (mm), the adjusted axle, each target's
    achieved value (column units) and the Newton iterations taken."""

    adjusters: tuple[AxleAdjuster, ...]
    values_mm: np.ndarray
    axle: AxleFile
    targets: tuple[AxleTarget, ...]
    achieved: np.ndarray
    iterations: int


def _moved_points(axle: AxleFile, adjuster: AxleAdjuster) -> tuple[tuple[str, float], ...]:
    """The file points the adjuster moves, each with the sign of its direction's y."""
    if adjuster.at in axle.points_mm:
        return ((adjuster.at, 1.0),)
    sides = (f"{adjuster.at}_left", f"{adjuster.at}_right")
    if all(s in axle.points_mm for s in sides):
        return ((sides[0], 1.0), (sides[1], -1.0))
    return ()


def check_axle_adjuster(axle: AxleFile, adjuster: AxleAdjuster) -> AxleAdjuster:
    """The adjuster with a unit direction; one-line input errors for a point that
    is not a chassis pickup of the axle, a zero direction or an empty range."""
    key = f"adjusters.{adjuster.name}"
    body = DependentAxle(axle).topology.point_body
    moved = _moved_points(axle, adjuster)
    chassis = sorted(n for n in axle.points_mm if body.get(n) == CHASSIS)
    if not moved or any(body.get(n) != CHASSIS for n, _ in moved):
        raise SuspkitInputError(f"{adjuster.at!r} is not a chassis point of this axle "
                                f"(chassis points: {', '.join(chassis)})", source=axle.source,
                                key=f"{key}.at")
    direction = np.asarray(adjuster.direction, dtype=float)
    norm = float(np.linalg.norm(direction))
    if direction.shape != (3,) or not np.isfinite(norm) or norm == 0.0:
        raise SuspkitInputError("must be a nonzero vector [x, y, z]", source=axle.source,
                                key=f"{key}.direction")
    low, high = adjuster.range_mm
    if not low < high:
        raise SuspkitInputError(f"must be [min, max] with min < max, got {[low, high]}",
                                source=axle.source, key=f"{key}.range_mm")
    return dataclasses.replace(adjuster, direction=tuple(float(c) for c in direction / norm))


def adjusted_axle(axle: AxleFile, adjusters, values_mm) -> AxleFile:
    """``axle`` with each adjuster's pickups moved by its value (mm); the name
    and source kept. The caller checks the adjusters (:func:`check_axle_adjuster`)."""
    points = dict(axle.points_mm)
    for adjuster, value in zip(adjusters, np.asarray(values_mm, dtype=float), strict=True):
        direction = np.asarray(adjuster.direction, dtype=float)
        for name, y_sign in _moved_points(axle, adjuster):
            points[name] = points[name] + value * direction * np.array([1.0, y_sign, 1.0])
    return dataclasses.replace(axle, points_mm=MappingProxyType(points))


def check_axle_targets(axle: AxleFile, targets) -> None:
    """Each target names an axle bump-sweep column (not an input) and a finite value."""
    columns = [c for c in axle_bump_sweep(axle, [0.0]).column_names if c not in INPUT_COLUMNS]
    for t in targets:
        if t.column not in columns:
            raise SuspkitInputError(f"unknown column {t.column!r} (axle columns: "
                                    f"{', '.join(columns)})", source=axle.source, key="--target")
        if not (np.isfinite(t.value) and np.isfinite(t.travel_mm)):
            raise SuspkitInputError(f"{t.column}: must be a finite number", source=axle.source,
                                    key="--target")


def target_values(axle: AxleFile, targets) -> np.ndarray:
    """Each target's column value (column units) on ``axle`` at its travel."""
    out = np.empty(len(targets))
    for travel in sorted({t.travel_mm for t in targets}):
        table = axle_bump_sweep(axle, [travel])
        for k, t in enumerate(targets):
            if t.travel_mm == travel:
                out[k] = float(table[t.column][0])
    return out


def solve_axle_adjusters(axle: AxleFile, adjusters, targets, start_mm=None
                         ) -> AxleAdjustResult:
    """The adjuster values (mm) that meet ``targets`` on the adjusted axle (module
    docstring); ``start_mm`` the first guess (zeros)."""
    adjusters = tuple(check_axle_adjuster(axle, a) for a in adjusters)
    targets = tuple(targets)
    check_axle_targets(axle, targets)
    if len(adjusters) != len(targets) or not targets:
        raise SuspkitInputError(f"needs as many adjusters as targets, got {len(adjusters)} "
                                f"adjusters for {len(targets)} targets", source=axle.source,
                                key="--target")
    wanted = np.array([t.value for t in targets])
    low = np.array([a.range_mm[0] for a in adjusters])
    high = np.array([a.range_mm[1] for a in adjusters])

    def residual(values: np.ndarray) -> np.ndarray:
        try:
            return target_values(adjusted_axle(axle, adjusters, values), targets) - wanted
        except (LinkageLockupError, SuspkitInputError) as err:
            raise SuspkitInputError(f"the adjusted axle at {np.round(values, 6).tolist()} mm "
                                    f"cannot be solved: {err}", source=axle.source,
                                    key="--target") from None

    values = np.zeros(len(adjusters)) if start_mm is None else np.asarray(start_mm, float)
    tolerance = TOLERANCE * np.maximum(1.0, np.abs(wanted))
    r = residual(values)
    for iteration in range(MAX_ITERATIONS + 1):
        if np.all(np.abs(r) < tolerance):
            break
        if iteration == MAX_ITERATIONS:
            worst = targets[int(np.argmax(np.abs(r)))]
            raise SuspkitInputError(f"{worst.column} = {worst.value:g} not met in "
                                    f"{MAX_ITERATIONS} steps", source=axle.source,
                                    key="--target")
        jac = np.empty((len(targets), len(adjusters)))
        for j in range(len(adjusters)):
            step = np.zeros(len(adjusters))
            step[j] = STEP_MM
            jac[:, j] = (residual(values + step) - residual(values - step)) / (2.0 * STEP_MM)
        try:
            delta = np.linalg.solve(jac, -r)
        except np.linalg.LinAlgError:
            delta = None
        if delta is None or not np.all(np.isfinite(delta)):
            raise SuspkitInputError("the adjusters do not move the targets independently "
                                    "(singular Jacobian)", source=axle.source, key="--target")
        new = np.clip(values + delta, low, high)
        if np.array_equal(new, values):
            worst = targets[int(np.argmax(np.abs(r)))]
            raise SuspkitInputError(f"{worst.column} = {worst.value:g} is out of reach of the "
                                    "adjusters' ranges", source=axle.source, key="--target")
        values = new
        r = residual(values)
    final = adjusted_axle(axle, adjusters, values)
    return AxleAdjustResult(adjusters=adjusters, values_mm=values, axle=final, targets=targets,
                            achieved=r + wanted, iterations=iteration)


def adjusted_table(data: dict, result: AxleAdjustResult) -> dict:
    """The parsed axle file ``data`` with the points the result moved replaced
    by their adjusted positions, in the file's ``units``: a center point in
    ``[center]``, a left point in ``[left]``, a right point in ``[right]``
    (written there even where the file mirrors it). Every other key is kept."""
    from suspkit.hardpoints import UNIT_TO_MM

    scale = UNIT_TO_MM[data.get("units", "mm")]
    out = {k: dict(v) if isinstance(v, dict) else v for k, v in data.items()}
    for adjuster in result.adjusters:
        for name, _ in _moved_points(result.axle, adjuster):
            value = [float(c) / scale for c in result.axle.points_mm[name]]
            base, _, side = name.rpartition("_")
            if side in ("left", "right") and base:
                out.setdefault(side, {})[base] = value
            else:
                out.setdefault("center", {})[name] = value
    return out
