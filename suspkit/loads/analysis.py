"""Load cases over a travel range of one corner: per-case tables, the
envelope of every member and pickup over cases and travel, and the jacking
force of each axle in the cornering cases.

ISO 8855 frame, left corner, body fixed. Columns: ``travel_mm``, the tire
load (``fx_N fy_N fz_N mz_Nm``), each member's axial force ``<member>_N``
(+ = tension), each upright joint's force on the upright
``upright_<point>_{x,y,z}_N`` and magnitude ``upright_<point>_N``, each chassis
pickup's force on the chassis ``chassis_<point>_{x,y,z}_N`` / ``chassis_<point>_N``,
``rack_force_N`` (a steered corner only: an unsteered one has no rack),
``arb_torque_Nm``, ``spin_torque_to_chassis_Nm`` (the wheel's spin torque the
chassis reacts, a drive shaft or inboard brake, N m about the outboard spin
axis), ``spring_motion_ratio`` and (with a
vehicle) ``wheel_rate_N_per_m`` = spring rate x MR^2 at that travel. A
corner with ``[bushings]`` adds the compliant equilibrium's force on the
chassis at each pickup, ``bushed_<point>_{x,y,z}_N`` / ``bushed_<point>_N``
(the bushings share what the rigid statics splits by convention, e.g. the
axial force of an arm), and ``bushed_toe_deg`` / ``bushed_camber_deg``
(:mod:`suspkit.loads.compliance`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from suspkit.fields import register
from suspkit.hardpoints import Corner
from suspkit.linkage import Linkage, Motion
from suspkit.loads.bushings import compliances_of
from suspkit.loads.cases import (
    AxleLoading,
    CaseLoad,
    LoadCase,
    case_load,
    jacking_force_N,
    lateral_forces,
    loads_at,
)
from suspkit.loads.compliance import CompliantLoads, column, compliant_states, template
from suspkit.loads.results import CornerLoads
from suspkit.loads.statics import Statics
from suspkit.table import SweepTable
from suspkit.vehicle import Vehicle

if TYPE_CHECKING:
    from suspkit.design.results import VehicleDesign

# the member-force columns' words and units (suspkit.fields)
for _member, _label in (("tie_rod", "tie-rod force"), ("rod", "push/pull-rod force"),
                        ("arb_link", "bar drop-link force"), ("spring", "spring force"),
                        ("damper", "damper force")):
    register(f"{_member}_N", _label, "N", "+ = tension")


@dataclass(frozen=True, eq=False)
class CaseResult:
    """One case over the travel states: the load it puts on the wheel, the
    statics of each state and its table."""

    case: LoadCase
    case_load: CaseLoad
    states: tuple[CornerLoads, ...]
    table: SweepTable


@dataclass(frozen=True)
class Extreme:
    """The largest value of one quantity over cases and travel, and where."""

    value_N: float
    case: str
    travel_mm: float


@dataclass(frozen=True)
class MemberEnvelope:
    """Max tension (largest positive axial force) and max compression (most
    negative, reported as a negative number) of a member; None when it never
    is in tension / compression."""

    member: str
    tension: Extreme | None
    compression: Extreme | None


@dataclass(frozen=True)
class LoadsAnalysis:
    """Every case of one corner; ``envelope`` per member, ``pickup_max`` the
    largest force magnitude at each chassis pickup and upright joint;
    ``jacking_N``: axle name -> case name -> jacking force at design
    (N, + lifts the body) for the cases with a lateral acceleration."""

    corner: Corner
    axle: str | None
    motion: Motion
    cases: tuple[CaseResult, ...]
    envelope: tuple[MemberEnvelope, ...]
    pickup_max: dict[str, Extreme]
    jacking_N: dict[str, dict[str, float]]


def spring_rate_N_per_m(vehicle: Vehicle | None, axle: str | None,
                        mr_design: float) -> float | None:
    """The spring's rate at the spring (from a wheel rate with the design MR)."""
    if vehicle is None or axle is None:
        return None
    a = vehicle.axle(axle)
    if a.spring_rate_N_per_m is not None:
        return a.spring_rate_N_per_m
    return a.wheel_rate_N_per_m / mr_design**2


def _spring_mr(motion) -> np.ndarray:
    p, v = motion.points_mm, motion.velocity_per_travel
    u = p["spring_outer"] - p["spring_inner"]
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    return -np.einsum("ni,ni->n", u, v["spring_outer"] - v["spring_inner"])


def force_columns(cols: dict, prefix: str, points, states: list, attr: str) -> None:
    """``<prefix>_<point>_{x,y,z}_N`` and ``<prefix>_<point>_N`` of each of
    ``points`` from each state's joint forces ``attr`` (NaN for a None state)."""
    for point in points:
        forces = np.array([[np.nan] * 3 if s is None else getattr(s, attr)[point].force_N
                           for s in states])
        for k, axis in enumerate("xyz"):
            cols[f"{prefix}_{point}_{axis}_N"] = forces[:, k]
        cols[f"{prefix}_{point}_N"] = np.linalg.norm(forces, axis=1)


def case_table(case: LoadCase, results: list[CornerLoads], mr: np.ndarray,
               spring_rate: float | None, meta: dict,
               bushed: list[CompliantLoads | None] | None = None,
               first: CompliantLoads | None = None) -> SweepTable:
    """One case's table (module doc); ``bushed`` the compliant equilibrium of
    each state (None where the bushings cannot hold it: empty cells) and
    ``first`` the state that names its columns."""
    cols: dict[str, list[float]] = {"travel_mm": [r.travel_mm for r in results]}
    for key in ("fx_N", "fy_N", "fz_N", "mz_Nm"):
        cols[key] = [getattr(r.load, key) for r in results]
    for name in results[0].members_N:
        cols[f"{name}_N"] = [r.members_N[name] for r in results]
    for prefix, attr in (("upright", "upright_joints"), ("chassis", "chassis_pickups")):
        force_columns(cols, prefix, getattr(results[0], attr), results, attr)
    if results[0].rack_force_N is not None:
        cols["rack_force_N"] = [r.rack_force_N for r in results]
    cols["arb_torque_Nm"] = [r.load.arb_torque_Nm for r in results]
    cols["spin_torque_to_chassis_Nm"] = [r.spin_torque_to_chassis_Nm for r in results]
    cols["spring_motion_ratio"] = mr
    if spring_rate is not None:
        cols["wheel_rate_N_per_m"] = spring_rate * mr**2
    cols["equilibrium_residual_N"] = [r.residual_N for r in results]
    if bushed:
        force_columns(cols, "bushed", first.chassis_pickups, bushed, "chassis_pickups")
        cols["bushed_camber_deg"] = column(bushed, lambda b: b.camber_deg)
        cols["bushed_toe_deg"] = column(bushed, lambda b: b.toe_deg)
    return SweepTable(case.name, cols, meta={**meta, "case": case.name,
                                              "description": case.description,
                                              "magnitudes": case.summary()})


def analyze(corner: Corner, cases: list[LoadCase], travel_mm: np.ndarray, *,
            design: VehicleDesign | None = None, axle: str | None = None,
            axial_split: str | float = "equal") -> LoadsAnalysis:
    """Solve the corner over ``travel_mm`` (rack centered) and each case's
    statics at every state; ``design``: the design of the vehicle whose ``axle``
    the corner is (:func:`suspkit.vehicle_design.design`), for the cases in g."""
    vehicle = None if design is None else design.inputs
    linkage = Linkage(corner)
    statics = Statics(linkage, axial_split)
    comp = compliances_of(corner)
    motion = linkage.solve_path(travel_mm)
    states = list(motion)
    mr = _spring_mr(motion)
    at_design = linkage.solve_path(0.0)
    loading = AxleLoading.of(vehicle, axle, design.axle(axle)) \
        if vehicle is not None and axle else None
    rate = spring_rate_N_per_m(vehicle, axle, float(_spring_mr(at_design)[0]))
    meta = {"file": corner.source, "corner": corner.name, "type": corner.type,
            "axle": axle, "frame": "ISO 8855 (x forward, y left, z up), body fixed; left corner",
            "units": "N, N m, mm", "signs": "member + = tension; upright_* force on the "
            "upright, chassis_* force on the chassis", "axial_split_front": statics.share}
    results = []
    for case in cases:
        cl = case_load(case, loading, corner.source)
        solved = [statics.solve(s, loads_at(cl, motion, i, linkage))
                  for i, s in enumerate(states)]
        bushed, notes, first = None, [], None
        if not comp.rigid:
            bushed, notes = compliant_states(corner, states, comp, solved)
            first = template(bushed, corner, states[0], comp)
        meta_case = {**meta, "inside_wheel_lifted": cl.inside_wheel_lifted,
                     "bushed_notes": notes}
        results.append(CaseResult(case, cl, tuple(solved),
                                  case_table(case, solved, mr, rate, meta_case, bushed,
                                             first)))
    jacking = {}
    if vehicle is not None:
        jacking = jacking_forces(design, [c for c in cases if c.lateral_g and not c.explicit],
                                 {axle: at_design} if axle else {})
    return LoadsAnalysis(corner, axle, motion, tuple(results), envelope(results),
                         pickup_extremes(results), jacking)


def jacking_forces(design: VehicleDesign, cases: list[LoadCase], motions: dict) -> dict:
    """Jacking force of each axle with a corner file of the designed vehicle, per
    cornering case (``motions``: axle -> its corner solved at design, where the caller
    has it)."""
    vehicle = design.inputs
    out = {}
    for name in ("front", "rear"):
        corner = vehicle.axle(name).corner
        if corner is None or not cases:
            continue
        at_design = motions.get(name) or Linkage(corner).solve_path(0.0)
        loading = AxleLoading.of(vehicle, name, design.axle(name))
        out[name] = {c.name: jacking_force_N(at_design, 0, *lateral_forces(c, loading))
                     for c in cases}
    return out


def envelope(results: list[CaseResult]) -> tuple[MemberEnvelope, ...]:
    """Max tension and compression of each member over cases and travel."""
    members = list(results[0].states[0].members_N) if results else []
    scale = max((abs(v) for r in results for s in r.states for v in s.members_N.values()),
                default=0.0)
    zero = 1e-9 * scale          # round-off of a member that carries nothing
    out = []
    for member in members:
        tension = compression = None
        for result in results:
            for state in result.states:
                value = state.members_N[member]
                if value > zero and (tension is None or value > tension.value_N):
                    tension = Extreme(value, result.case.name, state.travel_mm)
                if value < -zero and (compression is None or value < compression.value_N):
                    compression = Extreme(value, result.case.name, state.travel_mm)
        out.append(MemberEnvelope(member, tension, compression))
    return tuple(out)


def pickup_extremes(results: list[CaseResult]) -> dict[str, Extreme]:
    """Largest force magnitude at each joint ("chassis <point>", "upright <point>")."""
    out: dict[str, Extreme] = {}
    for result in results:
        for state in result.states:
            for prefix, joints in (("chassis", state.chassis_pickups),
                                   ("upright", state.upright_joints)):
                for point, jf in joints.items():
                    key = f"{prefix} {point}"
                    value = jf.magnitude_N
                    if key not in out or value > out[key].value_N:
                        out[key] = Extreme(value, result.case.name, state.travel_mm)
    return out
