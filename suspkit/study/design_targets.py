"""Study targets on the design chain's outputs (roll gradient, understeer
gradient, ride frequency, rollover threshold, ...): the study's vehicle file
with the candidate corner substituted on its axle, run through
:func:`suspkit.design.design` (analysis only, no sizing). This module is the
one adapter between a study and the design chain's result fields; a target
names one as ``SECTION.KEY`` (``front.ride_frequency_hz``,
``vehicle.roll_gradient_deg_per_g``), in the units its name says.

Exact derivatives (:func:`design_jacobian`): the candidate axle's design point
(:class:`~suspkit.point.DesignPoint`, the only thing the chain takes from the
linkage) is built from Jets (:mod:`suspkit.jet`) carrying d / d
variables: the bump columns at design and the roll camber / roll steer
secants over +-0.5 deg of roll by the implicit function theorem
(:mod:`suspkit.study.sensitivity`), exactly as :func:`suspkit.sweep.design_point`
defines them; the chain's own closed forms then run on those Jets (the
quarter-car modes, the transmissibility peak and the tilt-table root by their
implicit derivatives, :mod:`suspkit.design.ride`, :mod:`suspkit.design.rollover`).
"""

from __future__ import annotations

import threading
from dataclasses import replace

import numpy as np

from suspkit import sweep
from suspkit.design.kinematics import design_points
from suspkit.design.results import VehicleDesign
from suspkit.hardpoints import Corner
from suspkit.jet import Jet, deriv_of, value_of
from suspkit.linkage.axle import Axle, AxleMotion
from suspkit.loads.bushings import compliances_of
from suspkit.point import DesignPoint
from suspkit.study.implicit import jet_corner, jet_motion
from suspkit.study.sensitivity import roll_sensitivity
from suspkit.vehicle import AXLES, Vehicle
from suspkit.vehicle_design import design

SECTIONS = ("front", "rear", "vehicle")
DESIGN_TRAVEL_MM = (-0.5, 0.0, 0.5)     # sweep.design_point's states (bump, roll deg)
#: outputs through the lateral-force compliance steer of the corner's bushings
#: (suspkit.loads.kc, not differentiated): no exact derivative with bushings
COMPLIANCE_OUTPUTS = ("vehicle.understeer", "vehicle.characteristic_speed",
                      "vehicle.critical_speed")
#: DesignPoint fields that are the bump columns of the same name at design
_BUMP_FIELDS = {"roll_center_height_mm": "roll_center_height_mm",
                "spring_motion_ratio": "spring_motion_ratio",
                "damper_motion_ratio": "damper_motion_ratio",
                "spring_motion_ratio_lbj": "spring_motion_ratio_lbj",
                "camber_gain_deg_per_mm": "camber_gain_deg_per_mm",
                "bump_steer_deg_per_m": "bump_steer_deg_per_m",
                **{k: k for k in ("camber_deg", "toe_deg", "caster_deg", "kpi_deg",
                                  "scrub_radius_mm", "mechanical_trail_mm", "fvsa_mm",
                                  "svsa_mm")}}


def with_corner(vehicle: Vehicle, axle: str, corner: Corner) -> Vehicle:
    """The vehicle with ``corner`` as its ``axle``'s corner (kinematics
    re-solved from it; file overrides kept)."""
    return replace(vehicle, **{axle: replace(vehicle.axle(axle), corner=corner)})


def _flat(result: VehicleDesign) -> dict:
    """Every numeric output of a design result as ``SECTION.KEY`` -> value (a
    number or a Jet)."""
    out = {}
    for section in SECTIONS:
        for key, quantity in getattr(result, section).quantities().items():
            value = quantity.value
            if isinstance(value, Jet) or (isinstance(value, int | float)
                                          and not isinstance(value, bool)):
                out[f"{section}.{key}"] = value
    return out


def design_outputs(vehicle: Vehicle, points: dict | None = None) -> dict[str, float]:
    """Every numeric design-chain output as ``SECTION.KEY`` -> value
    (``points``: the axles' design points when the caller has them)."""
    return {k: float(value_of(v)) for k, v in _flat(design(vehicle, size=False,
                                                           points=points)).items()}


_held = threading.local()     # per thread: (the fixed axles' corners, their design points)


def fixed_points(vehicle: Vehicle, axle_name: str) -> dict[str, DesignPoint | None]:
    """The design points of ``vehicle``'s axles other than ``axle_name`` (the
    study's, left out): solved once per thread while those corners stay the
    same objects (a study's candidates share them), then reused."""
    others = tuple(vehicle.axle(a).corner for a in AXLES if a != axle_name)
    held = getattr(_held, "points", None)
    if held is None or len(held[0]) != len(others) or not all(
            a is b for a, b in zip(held[0], others, strict=True)):
        points = design_points(replace(vehicle, **{axle_name: replace(
            vehicle.axle(axle_name), corner=None)}))
        held = _held.points = (others, {a: p for a, p in points.items() if a != axle_name})
    return dict(held[1])


def exact_outputs(vehicle: Vehicle, axle: str) -> tuple[str, ...]:
    """The outputs :func:`design_jacobian` differentiates exactly for a study
    on ``axle`` of ``vehicle``: all, except those through the compliance steer
    of bushings on that axle's corner (:mod:`suspkit.loads.kc`), and none on a
    vehicle whose hydro-pneumatic struts take the corner's motion ratio (the
    strut linearisation is not differentiated)."""
    if vehicle.suspension is not None and "motion_ratio" not in vehicle.axle(axle).overrides:
        return ()
    names = tuple(design_outputs(vehicle))
    corner = vehicle.axle(axle).corner
    if corner is None or compliances_of(corner).rigid:
        return names
    return tuple(n for n in names if not n.startswith(COMPLIANCE_OUTPUTS))


def design_point_jet(axle: Axle, seeds: np.ndarray) -> DesignPoint:
    """:func:`suspkit.sweep.design_point` of the axle's corner with every
    value a Jet of its exact derivative by K variables (``seeds`` (P, K):
    d corner parameters / d variables, :func:`~suspkit.study.implicit.jet_corner`)."""
    left = axle.left_corner
    jc = jet_corner(left, seeds)
    states = np.array(DESIGN_TRAVEL_MM)
    jm = jet_motion(axle.left, axle.solve(states).left, jc)
    bump = sweep.bump_columns(jc, AxleMotion.of(jm, jm.mirrored(), symmetric=True))
    rolled = roll_sensitivity(left, states, seeds, axle)

    def roll_slope(name: str) -> Jet:
        k = rolled.columns.index(name)
        value, deriv = rolled.values[:, k], rolled.derivative[:, k]
        return Jet(value[2] - value[0], deriv[2] - deriv[0]) / (states[2] - states[0])

    contact = sweep._design_contact(jc)
    v = jm.velocity_per_travel
    return DesignPoint(
        track_mm=2.0 * abs(contact[1]), half_track_mm=abs(contact[1]),
        wheel_center_x_mm=jc.wheel_center_mm[0],
        arb_motion_ratio=bump["arb_motion_ratio"][1] if left.has_arb else None,
        roll_camber_deg_per_deg=roll_slope("camber_ground_deg_left"),
        roll_steer_deg_per_deg=0.5 * (roll_slope("road_wheel_deg_left")
                                      + roll_slope("road_wheel_deg_right")),
        side_view_slope_contact=v["contact"][1, 0] / v["contact"][1, 2],
        side_view_slope_wheel_center=v["wheel_center"][1, 0] / v["wheel_center"][1, 2],
        **{f: bump[column][1] for f, column in _BUMP_FIELDS.items()})


def design_jet(vehicle: Vehicle, axle_name: str, axle: Axle, seeds: np.ndarray
               ) -> VehicleDesign:
    """The design chain of ``vehicle`` whose ``axle_name`` corner is
    ``axle``'s, with every value that depends on that corner a Jet of its
    exact derivative by the variables (``seeds`` (P, K))."""
    points = fixed_points(vehicle, axle_name)
    points[axle_name] = design_point_jet(axle, seeds)
    return design(vehicle, size=False, points=points)


def design_jacobian(result: VehicleDesign, n_variables: int
                    ) -> tuple[dict[str, float], dict[str, np.ndarray]]:
    """(value, exact derivative (n_variables,)) of every design-chain output
    of a :func:`design_jet` result. Outputs that do not depend on the
    candidate corner have zero derivatives."""
    outputs = _flat(result)
    return ({k: float(value_of(v)) for k, v in outputs.items()},
            {k: deriv_of(v, n_variables).reshape(n_variables) for k, v in outputs.items()})
