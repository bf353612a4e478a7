"""One evaluation of a study: the variables' values -> a candidate corner ->
its bump sweep -> weighted target residuals (and their exact Jacobian with
respect to the variables, by the implicit function theorem), with packaging,
link-length and lock-up checks. A candidate that cannot be built or solved is
an infeasible evaluation with its reason, never an exception."""

from __future__ import annotations

import threading
from dataclasses import dataclass

import numpy as np

from suspkit.errors import SuspkitInputError
from suspkit.hardpoints import Corner
from suspkit.linkage.axle import Axle
from suspkit.study.design_targets import (
    design_jacobian,
    design_jet,
    design_outputs,
    fixed_points,
    with_corner,
)
from suspkit.study.implicit import Parameters
from suspkit.study.sensitivity import bump_sensitivity_of
from suspkit.study.spec import Study
from suspkit.study.sweeps import candidate_rows
from suspkit.study.variables import moved_points
from suspkit.sweep import bump_columns, design_point

INFEASIBLE_RESIDUAL = 1e3   # per residual row of an infeasible candidate (least squares)


@dataclass(frozen=True)
class Evaluation:
    """``x`` (mm, per variable); ``status`` "ok" or "infeasible" (``message``
    says why); ``residual`` (R,) weighted (value - target) / tolerance over
    every target's states; ``values`` per target, the column at its states;
    ``jacobian`` (R, n_variables) when asked for; ``cost`` = 0.5 |residual|^2."""

    index: int
    x: np.ndarray
    status: str
    message: str
    residual: np.ndarray
    values: tuple[np.ndarray, ...]
    jacobian: np.ndarray | None = None

    @property
    def cost(self) -> float:
        return 0.5 * float(self.residual @ self.residual) if self.status == "ok" else np.inf


def seeds(study: Study, x=None) -> np.ndarray:
    """d parameters / d variables (P, n) at ``x`` (default the file's design):
    each variable's points moved or turned (:mod:`suspkit.study.variables`)."""
    x = np.zeros(len(study.variables)) if x is None else np.asarray(x, dtype=float)
    names = Parameters.of(study.corner).names
    out = np.zeros((len(names), len(study.variables)))
    for point, slope in moved_points(study.variables, study.corner.points, x)[1].items():
        for i, axis in enumerate("xyz"):
            out[names.index(f"points.{point}.{axis}")] = slope[i]
    return out


def candidate(study: Study, x: np.ndarray) -> Corner:
    """The study's corner with each variable's points moved by x (mm, deg)."""
    return study.corner.with_points(**moved_points(study.variables, study.corner.points, x)[0])


def _packaging(study: Study, corner: Corner) -> str | None:
    """Why a candidate breaks a packaging rule (None when it does not)."""
    for box in study.boxes:
        p = corner.points[box.point]
        inside = bool(np.all(p >= box.low_mm) and np.all(p <= box.high_mm))
        if inside == box.keep_out:
            return f"{box.point} {'inside keep-out' if box.keep_out else 'outside packaging'} box"
    for rule in study.min_lengths:
        length = float(np.linalg.norm(corner.points[rule.a] - corner.points[rule.b]))
        if length < rule.min_mm:
            return f"{rule.a}-{rule.b} {length:.2f} mm shorter than {rule.min_mm:g} mm"
    return None


_workspace = threading.local()   # per thread: (the study, its candidates' axle)


def candidate_axle(study: Study, corner: Corner) -> Axle:
    """An axle of the candidate ``corner`` of ``study``: the first candidate of
    a study (in this thread) builds it, later ones take their geometry in place
    (:meth:`Axle.update_geometry`, bit-identical to a fresh build, about half
    its cost)."""
    held = getattr(_workspace, "held", None)
    if held is not None and held[0] is study:
        held[1].update_geometry(corner)
        return held[1]
    axle = Axle(corner)
    _workspace.held = (study, axle)
    return axle


def _scalar_rows(study: Study, x: np.ndarray, corner: Corner, axle: Axle, jacobian: bool
                 ) -> tuple[dict[int, float], dict[int, np.ndarray]]:
    """Target index -> value of each design-chain and load target for
    ``corner`` (the chain run once, on the vehicle with the candidate on the
    study's axle) and (``jacobian``) its exact derivative (n_variables,):
    the design chain on Jets (:func:`~suspkit.study.design_targets.design_jacobian`),
    the statics differentiated implicitly (:meth:`LoadOutput.jacobian`)."""
    if all(t.kind == "curve" for t in study.targets):
        return {}, {}
    vehicle = with_corner(study.vehicle, study.axle, corner) if study.vehicle else None
    slope_seeds = seeds(study, x) if jacobian else None
    jets = design_jet(vehicle, study.axle, axle, slope_seeds) if jacobian and vehicle else None
    values, slopes = {}, {}
    if any(t.kind == "design" for t in study.targets):
        if jacobian:
            chain, chain_slopes = design_jacobian(jets, len(x))
        else:
            points = {**fixed_points(vehicle, study.axle), study.axle: design_point(corner)}
            chain, chain_slopes = design_outputs(vehicle, points), {}
        for k, t in enumerate(study.targets):
            if t.kind == "design":
                if t.column not in chain:      # e.g. no characteristic speed: oversteer
                    raise SuspkitInputError(f"{t.column} has no value for this candidate")
                values[k] = chain[t.column]
                if jacobian:
                    slopes[k] = chain_slopes[t.column]
    for k, t in enumerate(study.targets):
        if t.kind != "load":
            continue
        if jacobian:
            values[k], slopes[k] = t.output.jacobian(vehicle, study.axle, axle, slope_seeds,
                                                     jets)
        else:
            values[k] = t.output(corner, vehicle, study.axle)
    return values, slopes


def _roll_steer_rows(study: Study, x: np.ndarray, axle: Axle, jacobian: bool) -> dict:
    """Sweep -> (columns, their exact derivatives by the variables or None)
    of the candidate's roll and steer sweeps that curve targets are on."""
    kinds = {t.sweep for t in study.targets if t.kind == "curve"} - {"bump"}
    slope_seeds = seeds(study, x) if jacobian else None
    return {kind: candidate_rows(kind, axle, study.inputs(kind), study.wheelbase_mm,
                                 slope_seeds) for kind in sorted(kinds)}


def evaluate(study: Study, index: int, x, jacobian: bool = False) -> Evaluation:
    """Evaluate the candidate at ``x``; infeasible ones carry the reason."""
    x = np.asarray(x, dtype=float)
    rows = sum(t.states.size for t in study.targets)

    def infeasible(message: str) -> Evaluation:
        jac = np.zeros((rows, len(x))) if jacobian else None
        return Evaluation(index, x, "infeasible", message,
                          np.full(rows, INFEASIBLE_RESIDUAL), (), jac)

    try:
        corner = candidate(study, x)
        reason = _packaging(study, corner)
        if reason is not None:
            return infeasible(reason)
        axle = candidate_axle(study, corner)
        motion = axle.solve(study.travel_mm)
        if jacobian:
            sens = bump_sensitivity_of(axle, motion, seeds=seeds(study, x))
            table = {c: sens.values[:, k] for k, c in enumerate(sens.columns)}
        else:
            table = {"travel_mm": study.travel_mm, **bump_columns(axle.left_corner, motion)}
        scalar, slopes = _scalar_rows(study, x, corner, axle, jacobian)
        swept = _roll_steer_rows(study, x, axle, jacobian)
    except SuspkitInputError as err:     # no assembly, lock-up inside the travel
        return infeasible(str(err))
    residual, values, jac = [], [], []
    for k, t in enumerate(study.targets):
        if t.kind != "curve":
            v, dv = np.array([scalar[k]]), slopes.get(k)
        elif t.sweep != "bump":
            columns, derivatives = swept[t.sweep]
            v = columns[t.column][t.states]
            dv = derivatives[t.column][t.states] if jacobian else None
        else:
            v = table[t.column][t.states]
            dv = sens.column(t.column)[t.states] if jacobian else None
        values.append(v)
        residual.append(t.weight * (v - t.values) / t.tolerance)
        if jacobian:
            jac.append(t.weight * np.atleast_2d(dv) / t.tolerance)
    residual = np.concatenate(residual)
    if not np.all(np.isfinite(residual)):
        return infeasible("a target column has no value (an instant center at infinity)")
    return Evaluation(index, x, "ok", "", residual, tuple(values),
                      np.concatenate(jac) if jacobian else None)


def evaluate_batch(study: Study, batch: list[tuple[int, list[float]]]) -> list[Evaluation]:
    """Evaluations of (index, x) pairs, in order (one Dask task)."""
    return [evaluate(study, index, x) for index, x in batch]
