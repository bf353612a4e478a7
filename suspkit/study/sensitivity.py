"""Exact sensitivities of sweep columns to a corner's geometry.

``d column / d parameter`` at every state of a bump sweep (and of a steer
sweep, with Ackermann when the wheelbase is known), for every hardpoint
coordinate and wheel parameter of the LEFT corner file (the right corner is
its mirror, so a file coordinate moves both sides). The solve's dependence is
the implicit function theorem on the loop-closure system
(:mod:`suspkit.study.implicit`); each column's formula is differentiated in
forward mode by running the sweep's own column code on Jets
(:mod:`suspkit.jet`). Units: column unit per parameter unit (mm or deg).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from suspkit import anti, sweep
from suspkit.errors import SuspkitInputError
from suspkit.hardpoints import Corner
from suspkit.jet import Jet
from suspkit.linkage.axle import Axle, AxleMotion
from suspkit.study.implicit import Parameters, jet_corner, jet_motion

#: columns that are inputs or diagnostics, not geometry outputs
NOT_DIFFERENTIATED = ("travel_mm", "rack_mm", "closure_residual_mm")


@dataclass(frozen=True)
class Sensitivity:
    """Columns of one sweep and their exact derivatives.

    ``values`` (N, C): the sweep's columns (as :mod:`suspkit.sweep` computes
    them); ``derivative`` (N, C, P): d column / d parameter, in column units
    per mm (coordinates, wheel center, radius) or per deg (static camber,
    toe); NaN where the column has no value (an instant center at infinity).
    """

    sweep: str
    input_name: str               # "travel_mm" (bump) or "rack_mm" (steer)
    inputs: np.ndarray            # (N,)
    columns: tuple[str, ...]
    values: np.ndarray
    derivative: np.ndarray
    parameters: Parameters

    def column(self, name: str) -> np.ndarray:
        """d ``name`` / d parameters, (N, P)."""
        if name not in self.columns:
            raise SuspkitInputError(f"unknown column {name!r} (one of {', '.join(self.columns)})",
                                    key="--metric")
        return self.derivative[:, self.columns.index(name)]

    def point_influence(self, name: str) -> dict[str, float]:
        """Per hardpoint (and the wheel), the largest |d column / d coordinate|
        over the states and the three axes; largest first."""
        d = np.abs(self.column(name))
        influence: dict[str, float] = {}
        for j, pname in enumerate(self.parameters.names):
            point = _point_of(pname)
            worst = float(np.nanmax(d[:, j])) if np.any(np.isfinite(d[:, j])) else 0.0
            influence[point] = max(influence.get(point, 0.0), worst)
        return dict(sorted(influence.items(), key=lambda kv: -kv[1]))

    def ranked(self, name: str, at: float | None = None) -> list[tuple[str, float, float]]:
        """Parameters ranked by |d column / d parameter|: at the state nearest
        input ``at``, or (None) at each parameter's strongest state over the
        sweep. Returns (parameter, derivative, input of that state)."""
        d = self.column(name)
        magnitude = np.nan_to_num(np.abs(d), nan=-1.0)
        rows = (np.full(d.shape[1], self.state_index(at)) if at is not None
                else np.argmax(magnitude, axis=0))
        cols = np.arange(d.shape[1])
        order = np.argsort(-magnitude[rows, cols], kind="stable")
        return [(self.parameters.names[j], float(d[rows[j], j]), float(self.inputs[rows[j]]))
                for j in order]

    def state_index(self, at: float) -> int:
        """The state whose input is nearest ``at``."""
        return int(np.argmin(np.abs(self.inputs - at)))


def _point_of(parameter: str) -> str:
    """"points.lca_outer.x" -> "lca_outer"; wheel parameters -> "wheel"."""
    parts = parameter.split(".")
    return parts[1] if parts[0] == "points" else "wheel"


def _collect(sweep_name: str, input_name: str, inputs: np.ndarray, cols: dict,
             parameters: Parameters) -> Sensitivity:
    names = tuple(k for k, v in cols.items() if isinstance(v, Jet) and k not in NOT_DIFFERENTIATED)
    values = np.stack([cols[k].v for k in names], axis=1)
    deriv = np.stack([cols[k].d for k in names], axis=1)
    return Sensitivity(sweep_name, input_name, np.asarray(inputs, float), names, values, deriv,
                       parameters)


def bump_sensitivity(corner: Corner, travel_mm, anti_geometry: AntiGeometry | None = None,
                     seeds: np.ndarray | None = None) -> Sensitivity:
    """Exact derivatives of every bump-sweep column (both wheels in parallel
    travel, body fixed, rack 0) at the travels ``travel_mm`` (mm); with
    ``anti_geometry`` (a vehicle's axle) the anti percentages too. ``seeds``
    (P, K): derivatives with respect to K variables instead of the P
    parameters (:func:`~suspkit.study.implicit.jet_corner`)."""
    travel = np.atleast_1d(np.asarray(travel_mm, dtype=float))
    axle = Axle(corner)
    motion = axle.solve(travel)
    return bump_sensitivity_of(axle, motion, anti_geometry, seeds)


def bump_sensitivity_of(axle: Axle, motion: AxleMotion,
                        anti_geometry: AntiGeometry | None = None,
                        seeds: np.ndarray | None = None) -> Sensitivity:
    """:func:`bump_sensitivity` of an already solved symmetric bump motion."""
    left = axle.left_corner
    jc = jet_corner(left, seeds)
    jm = jet_motion(axle.left, motion.left, jc)
    cols = sweep.bump_columns(jc, AxleMotion.of(jm, jm.mirrored(), symmetric=True))
    if anti_geometry is not None:
        cols.update(anti_geometry.columns(jm))
    return _collect("bump", "travel_mm", motion.left.travel_mm, cols, Parameters.of(left))


@dataclass(frozen=True)
class AntiGeometry:
    """What the side-view anti percentages of one axle need (suspkit.anti):
    ``axle`` "front" or "rear", CG height and wheelbase (m), brake and drive
    shares of this axle, outboard brakes and drive (reaction at the contact)."""

    axle: str
    cg_height_m: float
    wheelbase_m: float
    brake_share: float
    drive_share: float

    @classmethod
    def of(cls, vehicle, axle: str) -> AntiGeometry:
        side = getattr(vehicle, axle)
        return cls(axle, vehicle.mass.cg_height_m, vehicle.wheelbase_m, side.brake_share,
                   side.drive_share)

    def columns(self, motion) -> dict:
        """Anti-dive / anti-lift (front) or anti-lift / anti-squat (rear), %, at
        every state of a motion, from the contact point's side-view slope dx/dz."""
        v = motion.velocity_per_travel["contact"]
        slope = v[:, 0] / v[:, 2]
        geometry = {"cg_height_m": self.cg_height_m, "wheelbase_m": self.wheelbase_m}
        if self.axle == "front":
            return {"anti_dive_pct": anti.anti_dive_front_pct(slope, self.brake_share, **geometry),
                    "anti_lift_pct": anti.anti_lift_front_pct(slope, self.drive_share, **geometry)}
        return {"anti_lift_pct": anti.anti_lift_rear_pct(slope, self.brake_share, **geometry),
                "anti_squat_pct": anti.anti_squat_rear_pct(slope, self.drive_share, **geometry)}


def steer_sensitivity(corner: Corner, rack_mm, travel_mm: float = 0.0,
                      wheelbase_mm: float | None = None, seeds: np.ndarray | None = None,
                      axle: Axle | None = None) -> Sensitivity:
    """Exact derivatives of every steer-sweep column (both wheels solved;
    Ackermann % with the wheelbase, mm) at the racks ``rack_mm`` (mm).
    ``seeds`` (P, K): derivatives with respect to K variables instead of the
    P parameters; ``axle``: the corner's axle when the caller has one built."""
    if not corner.steered:
        raise SuspkitInputError("corner is not steered (steered = false): no steer sweep",
                                source=corner.source, key="steered")
    rack = np.atleast_1d(np.asarray(rack_mm, dtype=float))
    axle = Axle(corner) if axle is None else axle
    motion = axle.solve(np.full(len(rack), float(travel_mm)), rack_mm=rack)
    jc = jet_corner(axle.left_corner, seeds)
    jr = jc.mirrored()
    jm = AxleMotion.of(jet_motion(axle.left, motion.left, jc),
                       jet_motion(axle.right, motion.right, jr))
    cols = sweep.steer_columns(jc, jr, jm, wheelbase_mm)
    return _collect("steer", "rack_mm", rack, cols, Parameters.of(axle.left_corner))


@dataclass(frozen=True)
class _JetCorners:
    """The two corners a roll sweep's columns read, as Jet corners."""

    left_corner: object
    right_corner: object


def roll_sensitivity(corner: Corner, roll_deg, seeds: np.ndarray | None = None,
                     axle: Axle | None = None) -> Sensitivity:
    """Exact derivatives of every roll-sweep column (both wheels, ``_left`` /
    ``_right``) at the body roll angles ``roll_deg`` (deg) held fixed: the
    opposite travel s that gives each roll moves with the geometry,
    ds/dp = -(d roll / dp) / (d roll / ds), both from the implicit function
    theorem with the travel itself a Jet (left +s, right -s). ``seeds``
    (P, K): derivatives with respect to K variables instead of the P
    parameters; ``axle``: the corner's axle when the caller has one built."""
    rolls = np.atleast_1d(np.asarray(roll_deg, dtype=float))
    axle = Axle(corner) if axle is None else axle
    motion = axle.solve_heave_roll(0.0, rolls)
    n_all = len(Parameters.of(axle.left_corner))
    seeds = np.eye(n_all) if seeds is None else np.asarray(seeds, dtype=float)
    n_params = seeds.shape[1]
    jc = jet_corner(axle.left_corner, np.concatenate([seeds, np.zeros((n_all, 1))], axis=1))
    jr = jc.mirrored()
    sides = []
    for side, m, c, sign in ((axle.left, motion.left, jc, 1.0), (axle.right, motion.right, jr,
                                                                  -1.0)):
        d = np.zeros((len(rolls), n_params + 1))
        d[:, -1] = sign                       # travel = heave + sign * s
        sides.append(jet_motion(side, replace(m, travel_mm=Jet(m.travel_mm, d)), c))
    # the sweep's own column code, on the Jet corners (design references differentiated)
    cols = sweep._roll_columns(_JetCorners(jc, jr), AxleMotion.of(*sides))
    roll = cols["roll_deg"]
    ds = -roll.d[:, :n_params] / roll.d[:, -1:]            # (N, P) at fixed roll
    fixed = {}
    for key, value in cols.items():
        if isinstance(value, Jet) and key != "roll_deg":
            d = value.d[..., :n_params] + value.d[..., -1:] * ds
            fixed[key] = Jet(value.v, d)
    return _collect("roll", "roll_deg", rolls, fixed, Parameters.of(axle.left_corner))
