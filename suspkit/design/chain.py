"""``design(vehicle)``: the whole design chain of a vehicle file, with where
every value came from.

The chain is a sequence of pure steps, each a function of the vehicle and
the typed results of the steps before it, returning one frozen section of
:mod:`suspkit.design.results`:

1. :func:`~suspkit.design.kinematics.design_points` (the only step
   that solves the linkage), and :func:`static_loads`;
2. :func:`axle_springs` per axle: rates, ride, quarter car, roll stiffness;
3. :func:`roll`: masses, roll axis, roll gradient;
4. :func:`cornering`: the file's steady turn and each axle's load transfer;
5. :func:`rollover`, :func:`understeer`, :func:`anti_geometry`;
6. :func:`size` when targets are given: the springs and bars that meet them.

Each value is a :class:`~suspkit.fields.Quantity` whose ``source`` is
``"file"``, ``"kinematics"`` or ``"computed"``. Values are SI inside; field
names carry the units people read (mm, deg, g, Hz) as they say.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import TYPE_CHECKING

from suspkit.anti import anti_geometry_pct
from suspkit.design import arb, rates, ride, sizing
from suspkit.design import load_transfer as lt
from suspkit.design import rollover as ro
from suspkit.design import understeer as us
from suspkit.design.kinematics import vehicle_kinematics
from suspkit.design.results import (
    AntiGeometry,
    AxleDesign,
    AxleSprings,
    AxleTransfer,
    Cornering,
    Modes,
    Roll,
    Rollover,
    SizedAxle,
    Sizing,
    SizingTargets,
    Understeer,
    VehicleDesign,
    VehicleSection,
)
from suspkit.errors import SuspkitInputError
from suspkit.fields import COMPUTED, FILE, KINEMATICS, STRUTS, Quantity
from suspkit.point import DesignPoint
from suspkit.struts.modes import StrutLayout, spring_mode_rates
from suspkit.struts.suspension import StrutSetup, strut_setup
from suspkit.units import G_M_S2, M_PER_MM, MM_PER_M
from suspkit.vehicle import AXLES, KINEMATIC_KEYS, Axle, Kinematics, Vehicle

if TYPE_CHECKING:
    from suspkit.loads.steer import ComplianceSteer

DEFAULT_LATERAL_G = 1.0

# name -> (description, rolling weight, overturning term)
ROLL_GRADIENT_METHODS = {
    "sprung_overturning": ("sprung weight about the roll axis, with its overturning "
                           "moment (Milliken eq 18.4), tires in series", "sprung", True),
    "sprung": ("sprung weight about the roll axis, no overturning term, tires in series",
               "sprung", False),
    "total_weight": ("total weight, whole-vehicle CG above the roll axis, no overturning "
                     "term, tires in series (seed 002 eq 4.27)", "total", False),
}
DEFAULT_ROLL_GRADIENT_METHOD = "sprung_overturning"


@dataclass(frozen=True)
class StaticLoads:
    """Weights (N) and the static share of each on the front and rear axles."""

    weight_N: float
    sprung_weight_N: float
    share: dict[str, float]          # axle -> share of the total weight
    sprung_share: dict[str, float]   # axle -> share of the sprung weight


def design(vehicle: Vehicle, targets: dict | None = None, *, size: bool = True,
           points: dict[str, DesignPoint | None] | None = None,
           compliance: tuple[ComplianceSteer | None, ComplianceSteer | None]
           ) -> VehicleDesign:
    """Run the design chain. ``targets`` (file units, the ``[targets]`` keys)
    are merged over the vehicle's own; with any (and ``size``), the result has
    ``sizing``. ``size=False`` analyses the vehicle as it is, so that an
    infeasible target does not stop a caller that needs no sizing.
    ``points``: the corners' solved design points
    (:func:`~suspkit.design.kinematics.design_points`) when the caller has them
    already; solved here otherwise. ``compliance``: the (front, rear) lateral-force
    compliance steer the understeer step takes (None: a rigid axle), computed where
    compliance lives (:func:`suspkit.loads.steer.compliance_steer`); the public road
    that hands it over is :func:`suspkit.vehicle_design.design`."""
    kin = vehicle_kinematics(vehicle, points)
    loads = static_loads(vehicle)
    layout = strut_layout(vehicle, kin)
    struts = struts_at_rest(vehicle, kin, loads, layout)
    springs = {a: axle_springs(vehicle, a, kin[a], loads, struts, layout) for a in AXLES}
    rolled = roll(vehicle, springs, loads)
    turn, transfers = cornering(vehicle, springs, rolled, loads)
    section = VehicleSection(
        roll=rolled, cornering=turn, rollover=rollover(vehicle, springs, rolled, loads),
        understeer=understeer(vehicle, springs, rolled, compliance),
        anti=anti_geometry(vehicle, kin),
        modes=modes(springs, struts, layout))
    merged = {**vehicle.targets, **(targets or {})}
    sized = size_for(vehicle, merged, springs, rolled, loads) if merged and size else None
    notes = (*springs["front"].notes, *springs["rear"].notes, *turn.notes,
             *section.understeer.notes)
    return VehicleDesign(
        name=vehicle.name, inputs=vehicle, vehicle=section, sizing=sized, notes=notes,
        struts=struts,
        **{a: AxleDesign(springs=springs[a], transfer=transfers[a]) for a in AXLES})


def static_loads(vehicle: Vehicle) -> StaticLoads:
    """The static weights and their front / rear shares."""
    m = vehicle.mass
    share_front = 1.0 - m.cg_to_front_axle_m / vehicle.wheelbase_m
    sprung_front = 1.0 - m.sprung_cg_to_front_axle_m / vehicle.wheelbase_m
    return StaticLoads(m.total_kg * G_M_S2, m.sprung_kg * G_M_S2,
                       {"front": share_front, "rear": 1.0 - share_front},
                       {"front": sprung_front, "rear": 1.0 - sprung_front})


def strut_layout(vehicle: Vehicle, kin: dict[str, Kinematics]) -> StrutLayout:
    """The struts' positions: sprung CG to the axles and half their spacing (m): the
    half tracks (struts at the wheels), or a solid axle's ``strut_spacing_mm`` / 2."""
    a = vehicle.mass.sprung_cg_to_front_axle_m

    def half(name: str) -> float:
        spacing = vehicle.axle(name).strut_spacing_m
        return kin[name].track_m / 2 if spacing is None else spacing / 2

    return StrutLayout(a, vehicle.wheelbase_m - a, half("front"), half("rear"))


def struts_at_rest(vehicle: Vehicle, kin: dict[str, Kinematics], loads: StaticLoads,
                   layout: StrutLayout) -> StrutSetup | None:
    """The hydro-pneumatic struts linearised at the static state (None: springs)."""
    if vehicle.suspension is None:
        return None
    corner = tuple(loads.sprung_weight_N * loads.sprung_share[n] / 2.0 for n in AXLES)
    return strut_setup(vehicle.suspension, motion_ratios=tuple(
        kin[n].motion_ratio for n in AXLES), corner_sprung_N=corner, layout=layout,
        source=vehicle.source)


# -- per axle ---------------------------------------------------------------------
def axle_springs(vehicle: Vehicle, name: str, kin: Kinematics, loads: StaticLoads,
                 struts: StrutSetup | None = None, layout: StrutLayout | None = None
                 ) -> AxleSprings:
    """Kinematics (file units), static load, rates, ride, quarter car and roll
    stiffness of the axle ``name``; with ``struts`` (and their ``layout``) the
    wheel rate, damping and roll rate are the struts' linearised values."""
    axle = vehicle.axle(name)
    out: dict = {key: Quantity(getattr(kin, field_name) * (1.0 / to_si), kin.source[field_name])
                 for key, (field_name, _, to_si) in KINEMATIC_KEYS.items()}   # file units
    axle_load = loads.weight_N * loads.share[name]
    unsprung_kg = vehicle.mass.unsprung_front_kg if name == "front" \
        else vehicle.mass.unsprung_rear_kg
    corner_mass = axle_load / G_M_S2 / 2.0 - unsprung_kg
    if corner_mass <= 0.0:
        raise SuspkitInputError(
            f"the {name} axle's static load leaves no sprung mass at the corner "
            f"({corner_mass:.3g} kg)", source=vehicle.source, key=f"mass.unsprung_{name}_kg")
    out["static_axle_load_N"] = Quantity(axle_load)
    out["sprung_corner_mass_kg"] = Quantity(corner_mass)
    wheel_index = 0 if name == "front" else 2
    if struts is not None:                      # the struts' bounce rate per wheel
        wheel = float(struts.wheel_stiffness_N_per_m[wheel_index].sum())
        out["spring_rate_N_per_m"] = Quantity(
            float(struts.circuit.stiffness_N_per_m()[wheel_index].sum()), STRUTS)
        out["wheel_rate_N_per_m"] = Quantity(wheel, STRUTS)
    elif axle.spring_rate_N_per_m is not None:
        spring = axle.spring_rate_N_per_m
        wheel = rates.wheel_rate_N_per_m(spring, kin.motion_ratio)
        out["spring_rate_N_per_m"] = Quantity(spring, FILE)
        out["wheel_rate_N_per_m"] = Quantity(wheel)
    else:
        wheel = axle.wheel_rate_N_per_m
        out["spring_rate_N_per_m"] = Quantity(rates.spring_rate_N_per_m(wheel, kin.motion_ratio))
        out["wheel_rate_N_per_m"] = Quantity(wheel, FILE)
    tire = axle.tire.vertical_rate_N_per_m
    ride_rate = rates.ride_rate_N_per_m(wheel, tire)
    out["tire_rate_N_per_m"] = Quantity(tire, FILE)
    out["ride_rate_N_per_m"] = Quantity(ride_rate)
    out["ride_frequency_hz"] = Quantity(rates.ride_frequency_hz(ride_rate, corner_mass))
    out["ride_frequency_corner_weight_hz"] = Quantity(
        rates.ride_frequency_hz(ride_rate, axle_load / G_M_S2 / 2.0))
    strut_damping = None if struts is None else \
        float(struts.wheel_damping_N_s_per_m[wheel_index].sum())
    quarter, notes = _quarter_car(name, axle, corner_mass, unsprung_kg, wheel, tire,
                                  kin.damper_motion_ratio, strut_damping)
    roll_rates = _roll_stiffness(vehicle, name, axle, kin, wheel, tire)
    if struts is not None:
        roll_rates = _strut_roll_stiffness(name, roll_rates, struts, layout)
    return AxleSprings(**out, **quarter, **roll_rates, kinematics=kin, notes=notes)


def _quarter_car(name: str, axle: Axle, corner_mass_kg: float, unsprung_kg: float,
                 wheel_rate: float, tire_rate: float, damper_mr: float,
                 strut_damping: float | None = None
                 ) -> tuple[dict[str, Quantity], tuple[str, ...]]:
    if strut_damping is not None:
        damping, source = strut_damping, STRUTS
    elif axle.wheel_damping_N_s_per_m is not None:
        damping, source = axle.wheel_damping_N_s_per_m, FILE
    elif axle.damping_N_s_per_m is not None:
        damping, source = axle.damping_N_s_per_m * damper_mr**2, COMPUTED
    else:
        damping, source = None, FILE
    car = ride.QuarterCar(corner_mass_kg, unsprung_kg, wheel_rate, damping or 0.0, tire_rate)
    body, hop = ride.modes(car)
    out = {"wheel_damping_N_s_per_m": Quantity(damping, source),
           "wheel_hop_frequency_hz": Quantity(ride.wheel_hop_frequency_hz(
               wheel_rate, tire_rate, unsprung_kg)),
           "body_mode_frequency_hz": Quantity(body.natural_frequency_hz),
           "wheel_hop_mode_frequency_hz": Quantity(hop.natural_frequency_hz)}
    if damping is None:
        return out, (f"{name}: no damping in the file, no damping ratio or transmissibility",)
    peak_hz, peak = ride.peak_body_transmissibility(car)
    out.update(body_damping_ratio=Quantity(body.damping_ratio),
               body_damped_frequency_hz=Quantity(body.damped_frequency_hz),
               body_peak_transmissibility=Quantity(peak),
               body_peak_frequency_hz=Quantity(peak_hz))
    return out, ()


def _roll_stiffness(vehicle: Vehicle, name: str, axle: Axle, kin: Kinematics,
                    wheel_rate: float, tire_rate: float) -> dict:
    track = kin.track_m
    springs = rates.axle_roll_stiffness_Nm_per_rad(wheel_rate, track)
    bar, bar_source, twist = _arb(vehicle, name, axle, kin, track)
    tires = arb.tire_roll_stiffness_Nm_per_rad(tire_rate, track)
    suspension = springs + bar
    out = {"roll_stiffness_springs_Nm_per_rad": Quantity(springs),
           "roll_stiffness_arb_Nm_per_rad": Quantity(bar, bar_source),
           "arb_twist_rate_Nm_per_rad": Quantity(
               twist, FILE if axle.arb and axle.arb.twist_rate_Nm_per_rad else COMPUTED)}
    if axle.arb is not None and kin.arb_motion_ratio is not None:
        out["arb_motion_ratio"] = Quantity(kin.arb_motion_ratio, kin.source["arb_motion_ratio"])
    if axle.arb is not None and axle.arb.lever_arm_m is not None:
        out["arb_lever_arm_mm"] = Quantity(axle.arb.lever_arm_m * MM_PER_M,
                                           KINEMATICS if axle.arb.lever_arm_from_corner
                                           else FILE)
    out.update(arb_share=Quantity(bar / suspension),
               roll_stiffness_tires_Nm_per_rad=Quantity(tires),
               roll_stiffness_Nm_per_rad=Quantity(rates.series_rate(suspension, tires)),
               roll_suspension_Nm_per_rad=suspension)
    return out


def _strut_roll_stiffness(name: str, rates_out: dict, struts: StrutSetup,
                          layout: StrutLayout) -> dict:
    """The axle's share of the circuit's roll rate (struts and bars) in place of
    the springs' and the bar's, the tires in series as before."""
    m = struts.modes(layout)
    bars = struts.bars_Nm_per_rad
    if name == "front":
        springs, bar = m.front_roll_Nm_per_rad - bars[0], bars[0]
    else:
        springs, bar = m.roll_Nm_per_rad - m.front_roll_Nm_per_rad - bars[1], bars[1]
    tires = rates_out["roll_stiffness_tires_Nm_per_rad"].value
    suspension = springs + bar
    return {**rates_out,
            "roll_stiffness_springs_Nm_per_rad": Quantity(springs),
            "roll_stiffness_arb_Nm_per_rad": Quantity(bar, STRUTS),
            "arb_share": Quantity(bar / suspension),
            "roll_stiffness_Nm_per_rad": Quantity(rates.series_rate(suspension, tires)),
            "roll_suspension_Nm_per_rad": suspension}


def _arb(vehicle: Vehicle, name: str, axle: Axle, kin: Kinematics, track: float
         ) -> tuple[float, str, float | None]:
    """(roll stiffness at the wheels, its source, bar twist rate) of the bar."""
    bar = axle.arb
    if bar is None:
        return 0.0, FILE, None
    if bar.roll_stiffness_Nm_per_rad is not None:
        return bar.roll_stiffness_Nm_per_rad, FILE, None
    if kin.arb_motion_ratio is None:
        raise SuspkitInputError("give motion_ratio (the corner file has no arb_link points)",
                                source=vehicle.source, key=f"{name}.arb.motion_ratio")
    twist = bar.twist_rate_Nm_per_rad
    if twist is None:
        twist = arb.bar_twist_rate_Nm_per_rad(bar.diameter_m, bar.active_length_m,
                                              bar.shear_modulus_Pa, bar.wall_m)
    roll_Nm = arb.arb_roll_stiffness_Nm_per_rad(twist, abs(kin.arb_motion_ratio),
                                                bar.lever_arm_m, track)
    return roll_Nm, COMPUTED, twist


def _track_m(springs: AxleSprings) -> float:
    return springs.kinematics.track_m


def _rc_m(springs: AxleSprings) -> float:
    return springs.kinematics.roll_center_height_m


def _roll_total(springs: AxleSprings) -> float:
    return springs.roll_stiffness_Nm_per_rad.value


# -- vehicle ----------------------------------------------------------------------
def roll_axis_height_m(vehicle: Vehicle, springs: dict[str, AxleSprings],
                       x_behind_front_m: float) -> float:
    """Height of the line through both roll centers, ``x_behind_front_m`` behind
    the front axle."""
    front, rear = _rc_m(springs["front"]), _rc_m(springs["rear"])
    return front + (rear - front) * x_behind_front_m / vehicle.wheelbase_m


def roll(vehicle: Vehicle, springs: dict[str, AxleSprings], loads: StaticLoads) -> Roll:
    """Masses, CG heights over the roll axis, roll stiffness and the roll gradient
    by each of :data:`ROLL_GRADIENT_METHODS` (the default one as
    ``roll_gradient_deg_per_g``)."""
    m = vehicle.mass

    def given(key: str) -> str:
        return FILE if key in m.file_keys else COMPUTED

    arm_total = m.cg_height_m - roll_axis_height_m(vehicle, springs, m.cg_to_front_axle_m)
    axis_at_sprung = roll_axis_height_m(vehicle, springs, m.sprung_cg_to_front_axle_m)
    arm_sprung = m.sprung_cg_height_m - axis_at_sprung
    front, rear = _roll_total(springs["front"]), _roll_total(springs["rear"])
    total = front + rear
    gradients = {name: us.DEG_PER_RAD * (roll_gradient_rad_per_g(
        vehicle, loads, arm_total, arm_sprung, name, total)) for name in ROLL_GRADIENT_METHODS}
    return Roll(
        total_mass_kg=Quantity(m.total_kg, given("total_kg")),
        sprung_mass_kg=Quantity(m.sprung_kg, given("sprung_kg")),
        cg_height_mm=Quantity(m.cg_height_m * MM_PER_M, given("cg_height_mm")),
        sprung_cg_height_mm=Quantity(m.sprung_cg_height_m * MM_PER_M,
                                     given("sprung_cg_height_mm")),
        roll_axis_height_at_sprung_cg_mm=Quantity(axis_at_sprung * MM_PER_M),
        sprung_cg_above_roll_axis_mm=Quantity(arm_sprung * MM_PER_M),
        roll_stiffness_Nm_per_rad=Quantity(total),
        front_roll_stiffness_share=Quantity(rates.roll_stiffness_share(front, rear)),
        roll_gradient_deg_per_g=Quantity(gradients[DEFAULT_ROLL_GRADIENT_METHOD]),
        roll_gradient_method=Quantity(DEFAULT_ROLL_GRADIENT_METHOD),
        **{f"roll_gradient_{name}_deg_per_g": Quantity(value)
           for name, value in gradients.items()},
        arm_total_m=arm_total, arm_sprung_m=arm_sprung)


def rolling(vehicle: Vehicle, loads: StaticLoads, arm_total_m: float, arm_sprung_m: float,
            method: str) -> tuple[float, float, bool]:
    """(weight, roll arm, overturning) of a roll-gradient method, from the
    whole-vehicle and the sprung CG's heights above the roll axis."""
    if method not in ROLL_GRADIENT_METHODS:
        raise SuspkitInputError(f"unknown method {method!r} (one of "
                                f"{', '.join(ROLL_GRADIENT_METHODS)})",
                                source=vehicle.source, key="targets.roll_gradient_method")
    _, weight, overturning = ROLL_GRADIENT_METHODS[method]
    if weight == "sprung":
        return loads.sprung_weight_N, arm_sprung_m, overturning
    return loads.weight_N, arm_total_m, overturning


def roll_gradient_rad_per_g(vehicle: Vehicle, loads: StaticLoads, arm_total_m: float,
                            arm_sprung_m: float, method: str, total_Nm_per_rad: float) -> float:
    """Body roll per g of lateral acceleration by ``method`` at a total roll stiffness."""
    weight, arm, overturning = rolling(vehicle, loads, arm_total_m, arm_sprung_m, method)
    try:
        return rates.roll_gradient_rad_per_g(weight, arm, total_Nm_per_rad,
                                             overturning=overturning)
    except SuspkitInputError as err:
        raise SuspkitInputError(str(err), source=vehicle.source, key=_cg_key(vehicle)) \
            from None


def _cg_key(vehicle: Vehicle) -> str:
    """The file's CG-height key, for messages about a CG that is too high."""
    given = "cg_height_mm" if "cg_height_mm" in vehicle.mass.file_keys \
        else "sprung_cg_height_mm"
    return f"mass.{given}"


def turn_of(vehicle: Vehicle) -> tuple[float, float]:
    """(lateral g in the road plane, road-normal weight factor W'/W) of the
    file's steady turn."""
    c = vehicle.cornering
    if c.speed_m_per_s is not None:
        banked = lt.banked_turn(c.speed_m_per_s, c.radius_m, c.bank_deg)
        return banked.lateral_g, banked.weight_factor
    lateral = DEFAULT_LATERAL_G if c.lateral_acceleration_g is None \
        else c.lateral_acceleration_g
    return lateral, 1.0


def transfer(vehicle: Vehicle, name: str, springs: AxleSprings, loads: StaticLoads,
             rolled: Roll, lateral_g: float, roll_share: float,
             total_roll_stiffness_Nm_per_rad: float | None) -> lt.LoadTransfer:
    """Per-axle transfer with this vehicle's masses and roll centers; with the
    total roll stiffness, the body's roll includes its overturning term (seed
    001 eq 6.20) as the default roll gradient does."""
    unsprung_kg = vehicle.mass.unsprung_front_kg if name == "front" \
        else vehicle.mass.unsprung_rear_kg
    return lt.lateral_load_transfer(
        lateral_g, _track_m(springs), loads.sprung_weight_N, loads.sprung_share[name],
        roll_share, rolled.arm_sprung_m, _rc_m(springs), 2.0 * unsprung_kg * G_M_S2,
        vehicle.axle(name).tire.radius_m, total_roll_stiffness_Nm_per_rad)


def cornering(vehicle: Vehicle, springs: dict[str, AxleSprings], rolled: Roll,
              loads: StaticLoads) -> tuple[Cornering, dict[str, AxleTransfer]]:
    """The file's steady turn and each axle's lateral load transfer in it."""
    lateral, factor = turn_of(vehicle)
    c = vehicle.cornering
    notes = []
    if c.speed_m_per_s is None and c.lateral_acceleration_g is None:
        notes.append(f"no [cornering] in the file: load transfer at {DEFAULT_LATERAL_G:g} g "
                     "on a flat road")
    total = rolled.roll_stiffness_Nm_per_rad.value
    transfers = {}
    for name in AXLES:
        s = springs[name]
        share = _roll_total(s) / total
        per_g = transfer(vehicle, name, s, loads, rolled, 1.0, share, total)
        at_turn = transfer(vehicle, name, s, loads, rolled, lateral, share, total)
        wheel = lt.wheel_loads(loads.weight_N * factor * loads.share[name], at_turn.total_N)
        transfers[name] = AxleTransfer(
            lateral_load_transfer_N=Quantity(at_turn.total_N),
            lateral_load_transfer_no_overturning_N=Quantity(
                transfer(vehicle, name, s, loads, rolled, lateral, share, None).total_N),
            lateral_load_transfer_unsprung_N=Quantity(at_turn.unsprung_N),
            lateral_load_transfer_geometric_N=Quantity(at_turn.geometric_N),
            lateral_load_transfer_elastic_N=Quantity(at_turn.elastic_N),
            lateral_load_transfer_N_per_g=Quantity(per_g.total_N),
            wheel_load_outside_N=Quantity(wheel.outside_N),
            wheel_load_inside_N=Quantity(wheel.inside_N),
            inside_wheel_lifted=Quantity(wheel.lifted))
        if wheel.lifted:
            lift_g = abs(lateral) * (wheel.outside_N + wheel.inside_N) / 2.0 \
                / abs(at_turn.total_N)
            notes.append(f"{name}: the inside wheel lifts off below {abs(lateral):g} g (near "
                         f"{lift_g:.2f} g, linear transfer); its load of {wheel.inside_N:.0f} N "
                         "is past lift-off, not reachable")
    section = Cornering(
        lateral_acceleration_g=Quantity(
            lateral, FILE if c.lateral_acceleration_g is not None else COMPUTED),
        road_normal_weight_N=Quantity(loads.weight_N * factor),
        lateral_load_transfer_method=Quantity(
            "sprung mass about each axle's roll center, elastic part with the body's "
            "overturning term (seed 001 eq 6.20), unsprung mass at the wheel centers"),
        notes=tuple(notes))
    return section, transfers


def rollover(vehicle: Vehicle, springs: dict[str, AxleSprings], rolled: Roll,
             loads: StaticLoads) -> Rollover:
    """Static stability factor, suspended-vehicle threshold (seed 002 eq 4.18),
    tilt-table ratio and the least roll stiffness that keeps the body up."""
    m = vehicle.mass
    track = 0.5 * (_track_m(springs["front"]) + _track_m(springs["rear"]))
    suspension = springs["front"].roll_suspension_Nm_per_rad \
        + springs["rear"].roll_suspension_Nm_per_rad
    side_tires = springs["front"].tire_rate_N_per_m.value + springs["rear"].tire_rate_N_per_m.value
    ssf = ro.static_stability_factor(track, m.cg_height_m)
    args = (track, m.cg_height_m, rolled.arm_total_m, loads.weight_N, suspension, side_tires)
    try:
        threshold = ro.suspended_threshold_g(*args)
    except SuspkitInputError as err:
        raise SuspkitInputError(str(err), source=vehicle.source, key=_cg_key(vehicle)) \
            from None
    if threshold <= 0.0:
        raise SuspkitInputError(
            f"the CG is too high for the {track * MM_PER_M:.0f} mm track: with the tires and "
            f"springs deflecting, the vehicle tips at {threshold:.3f} g (SSF {ssf:.3f})",
            source=vehicle.source, key=_cg_key(vehicle))
    ttr = ro.tilt_table_ratio(*args)
    return Rollover(
        static_stability_factor=Quantity(ssf),
        minimum_roll_stiffness_Nm_per_rad=Quantity(
            ro.minimum_roll_stiffness_Nm_per_rad(loads.weight_N, rolled.arm_total_m)),
        rollover_threshold_g=Quantity(threshold),
        rollover_threshold_method=Quantity(
            "suspended vehicle, seed 002 eq 4.18: springs and bars of both axles, "
            "the outside tires of both axles"),
        side_pull_ratio=Quantity(threshold),
        tilt_table_ratio=Quantity(ttr),
        tilt_table_angle_deg=Quantity(ro.tilt_table_angle_deg(ttr)))


def understeer(vehicle: Vehicle, springs: dict[str, AxleSprings], rolled: Roll,
               compliance_steer: tuple[ComplianceSteer | None, ComplianceSteer | None]
               ) -> Understeer:
    """The understeer gradient and its terms, characteristic and critical speed;
    ``compliance_steer`` the (front, rear) lateral-force compliance steer (an input,
    carried on in the result)."""
    tires = {a: vehicle.axle(a).tire for a in AXLES}
    compliance = dict(zip(AXLES, compliance_steer, strict=True))
    carried = tuple(compliance_steer)
    if any(t.cornering_stiffness_N_per_rad is None for t in tires.values()):
        return Understeer(
            understeer_gradient_deg_per_g=Quantity(None),
            characteristic_speed_m_per_s=Quantity(None), critical_speed_m_per_s=Quantity(None),
            notes=("no cornering_stiffness_N_per_deg for both tires: no understeer gradient",),
            compliance_steer=carried)
    per_deg = {a: {k: 2.0 * math.radians(getattr(t, f"{k}_N_per_rad") or 0.0)
                   for k in ("cornering_stiffness", "camber_stiffness")}
               for a, t in tires.items()}
    aligning = {a: 2.0 * math.radians(t.aligning_stiffness_Nm_per_rad or 0.0)
                for a, t in tires.items()}
    kin = {a: springs[a].kinematics for a in AXLES}
    steering = vehicle.steering_stiffness_Nm_per_rad
    trail = _front_trail_m(vehicle, kin["front"], per_deg["front"]["cornering_stiffness"],
                           aligning["front"])
    away = {a: None if compliance[a] is None else compliance[a].away_deg_per_N(
        aligning[a] / per_deg[a]["cornering_stiffness"]) for a in AXLES}
    terms = us.understeer_terms(
        springs["front"].static_axle_load_N.value, springs["rear"].static_axle_load_N.value,
        vehicle.mass.cg_to_front_axle_m, vehicle.wheelbase_m - vehicle.mass.cg_to_front_axle_m,
        per_deg["front"]["cornering_stiffness"], per_deg["rear"]["cornering_stiffness"],
        front_aligning_stiffness_Nm_per_deg=aligning["front"],
        rear_aligning_stiffness_Nm_per_deg=aligning["rear"],
        roll_gradient_deg_per_g=rolled.roll_gradient_deg_per_g.value,
        front_roll_steer_deg_per_deg=kin["front"].roll_steer_deg_per_deg,
        rear_roll_steer_deg_per_deg=kin["rear"].roll_steer_deg_per_deg,
        front_camber_stiffness_N_per_deg=per_deg["front"]["camber_stiffness"],
        rear_camber_stiffness_N_per_deg=per_deg["rear"]["camber_stiffness"],
        # The left wheel's ground camber per roll is minus its lean away from the turn.
        front_roll_camber_deg_per_deg=-kin["front"].roll_camber_deg_per_deg,
        rear_roll_camber_deg_per_deg=-kin["rear"].roll_camber_deg_per_deg,
        steering_stiffness_Nm_per_deg=None if steering is None else math.radians(steering),
        front_trail_m=trail,
        front_compliance_steer_deg_per_N=away["front"] or 0.0,
        rear_compliance_steer_deg_per_N=away["rear"] or 0.0,
    )
    gradient = terms.total_deg_per_g
    left_out = ["tire load sensitivity"]
    if all(c is None for c in compliance.values()):
        left_out.insert(0, "lateral-force compliance steer (no [bushings] in the corners)")
    if steering is None:
        left_out.append("steering compliance (no [steering] stiffness_Nm_per_deg)")
    return Understeer(
        understeer_gradient_deg_per_g=Quantity(gradient),
        **{f"understeer_{key}": Quantity(value) for key, value in vars(terms).items()},
        characteristic_speed_m_per_s=Quantity(
            us.characteristic_speed_m_per_s(gradient, vehicle.wheelbase_m)),
        critical_speed_m_per_s=Quantity(us.critical_speed_m_per_s(gradient, vehicle.wheelbase_m)),
        notes=("understeer gradient leaves out: " + ", ".join(left_out),),
        compliance_steer=carried)


def _front_trail_m(vehicle: Vehicle, front: Kinematics, cornering_N_per_deg: float,
                   aligning_Nm_per_deg: float) -> float:
    """Mechanical trail (from the front corner's design point, if any) plus
    pneumatic trail N / C."""
    mechanical = 0.0
    if front.point is not None and vehicle.steering_stiffness_Nm_per_rad is not None:
        mechanical = front.point.mechanical_trail_mm * M_PER_MM
    return mechanical + aligning_Nm_per_deg / cornering_N_per_deg


def anti_geometry(vehicle: Vehicle, kin: dict[str, Kinematics]) -> AntiGeometry | None:
    """Anti-dive / anti-lift / anti-squat from the corners' side-view geometry
    (outboard brakes and drive), when both axles have corner files."""
    if kin["front"].point is None or kin["rear"].point is None:
        return None
    anti = anti_geometry_pct(
        kin["front"].point, kin["rear"].point,
        cg_height_m=vehicle.mass.cg_height_m, wheelbase_m=vehicle.wheelbase_m,
        brake_share_front=vehicle.front.brake_share, drive_share_front=vehicle.front.drive_share,
        brake_share_rear=vehicle.rear.brake_share, drive_share_rear=vehicle.rear.drive_share)
    return AntiGeometry(**{k: Quantity(v, KINEMATICS) for k, v in anti.items()})


def modes(springs: dict[str, AxleSprings], struts: StrutSetup | None,
          layout: StrutLayout) -> Modes:
    """Suspension bounce, roll, pitch and warp stiffness and damping at the wheels
    (tires excluded; spec hydropneumatic-14dof.md 4.5), springs or struts alike."""
    if struts is not None:
        m, source = struts.modes(layout), STRUTS
    else:
        f, r = springs["front"], springs["rear"]
        m = spring_mode_rates(
            f.wheel_rate_N_per_m.value, r.wheel_rate_N_per_m.value,
            f.wheel_damping_N_s_per_m.value or 0.0, r.wheel_damping_N_s_per_m.value or 0.0,
            layout, f.roll_stiffness_arb_Nm_per_rad.value,
            r.roll_stiffness_arb_Nm_per_rad.value)
        source = COMPUTED
    out = {f"mode_{key.replace('_', '_stiffness_', 1)}": Quantity(getattr(m, key), source)
           for key in ("bounce_N_per_m", "roll_Nm_per_rad", "pitch_Nm_per_rad", "warp_N_per_m")}
    out.update({f"mode_{key}": Quantity(getattr(m, key), source)
                for key in ("bounce_damping_N_s_per_m", "roll_damping_Nm_s_per_rad",
                            "pitch_damping_Nm_s_per_rad", "warp_damping_N_s_per_m")})
    if struts is not None:
        c = struts.circuit
        out["circuit_configuration"] = Quantity(c.name, FILE)
        out["circuit_static_pressures_MPa"] = Quantity(
            tuple(float(p) * 1e-6 for p in c.pressure_Pa))
    return Modes(**out)


# -- sizing -----------------------------------------------------------------------
def size_for(vehicle: Vehicle, targets: dict, springs: dict[str, AxleSprings], rolled: Roll,
             loads: StaticLoads) -> Sizing:
    """The springs and bars that meet ``targets`` (file units, ``[targets]`` keys)."""
    src = vehicle.source
    for key in ("roll_gradient_deg_per_g", "front_roll_stiffness_share"):
        if key not in targets:
            raise SuspkitInputError("missing: sizing needs a roll gradient and a front "
                                    "roll-stiffness share", source=src, key=f"targets.{key}")
    method = targets.get("roll_gradient_method", DEFAULT_ROLL_GRADIENT_METHOD)
    weight, arm, overturning = rolling(vehicle, loads, rolled.arm_total_m, rolled.arm_sprung_m,
                                       method)
    share = targets["front_roll_stiffness_share"]
    gradient = math.radians(targets["roll_gradient_deg_per_g"])
    try:
        total = sizing.total_roll_stiffness_target_Nm_per_rad(weight, arm, gradient,
                                                              overturning)
        inputs = {a: _sizing_input(vehicle, a, springs[a], loads, rolled, targets,
                                   share if a == "front" else 1 - share, total) for a in AXLES}
        front, rear = sizing.size_suspension(
            inputs["front"], inputs["rear"], rolling_weight_N=weight, roll_arm_m=arm,
            roll_gradient_rad_per_g=gradient, front_roll_stiffness_share=share,
            overturning=overturning, max_arb_share=targets.get("max_arb_share", 0.5))
    except SuspkitInputError as err:
        if err.source:
            raise
        raise SuspkitInputError(str(err), source=src) from None
    sized = {"front": front, "rear": rear}
    _check_travel(vehicle, targets, springs, loads, rolled, sized, total)
    return Sizing(
        front=_sized(front), rear=_sized(rear),
        vehicle=SizingTargets(
            roll_gradient_method=Quantity(method, FILE if "roll_gradient_method" in targets
                                          else COMPUTED),
            roll_gradient_deg_per_g=Quantity(targets["roll_gradient_deg_per_g"], FILE),
            front_roll_stiffness_share=Quantity(share, FILE),
            roll_stiffness_Nm_per_rad=Quantity(front.roll_stiffness_target_Nm_per_rad
                                               + rear.roll_stiffness_target_Nm_per_rad)))


def _outside_load_change_N(vehicle: Vehicle, name: str, springs: AxleSprings,
                           loads: StaticLoads, rolled: Roll, roll_share: float,
                           total_roll_stiffness_Nm_per_rad: float) -> float:
    """Load the outside wheel gains over static in the file's turn."""
    lateral, factor = turn_of(vehicle)
    axle_load = springs.static_axle_load_N.value
    total_N = transfer(vehicle, name, springs, loads, rolled, lateral, roll_share,
                       total_roll_stiffness_Nm_per_rad).total_N
    return lt.wheel_loads(axle_load * factor, total_N).outside_N - axle_load / 2.0


def _sizing_input(vehicle: Vehicle, name: str, springs: AxleSprings, loads: StaticLoads,
                  rolled: Roll, targets: dict, roll_share: float,
                  total_roll_stiffness_Nm_per_rad: float) -> sizing.AxleSizingInput:
    axle = vehicle.axle(name)
    kin = springs.kinematics
    ride_rate = targets.get(f"ride_rate_{name}_N_per_m")
    frequency = targets.get(f"ride_frequency_{name}_hz")
    if ride_rate is None and frequency is None and "jounce_travel_mm" in targets:
        ride_rate = rates.rate_for_travel_N_per_m(
            _outside_load_change_N(vehicle, name, springs, loads, rolled, roll_share,
                                   total_roll_stiffness_Nm_per_rad),
            targets["jounce_travel_mm"] * M_PER_MM)
    if ride_rate is not None and frequency is not None:
        raise SuspkitInputError("give a ride rate or a ride frequency, not both",
                                source=vehicle.source, key=f"targets.ride_rate_{name}_N_per_m")
    if ride_rate is None and frequency is None:
        raise SuspkitInputError(
            f"missing: give ride_frequency_{name}_hz, ride_rate_{name}_N_per_m or "
            "jounce_travel_mm", source=vehicle.source, key=f"targets.ride_frequency_{name}_hz")
    bar = axle.arb
    geometry = bar is not None and bar.active_length_m is not None
    return sizing.AxleSizingInput(
        track_m=kin.track_m, motion_ratio=kin.motion_ratio,
        tire_rate_N_per_m=springs.tire_rate_N_per_m.value,
        sprung_corner_mass_kg=springs.sprung_corner_mass_kg.value,
        ride_rate_N_per_m=ride_rate, ride_frequency_hz=frequency,
        arb_motion_ratio=None if kin.arb_motion_ratio is None else abs(kin.arb_motion_ratio),
        arb_lever_arm_m=bar.lever_arm_m if bar is not None else None,
        arb_active_length_m=bar.active_length_m if geometry else None,
        arb_shear_modulus_Pa=bar.shear_modulus_Pa if geometry else arb.STEEL_SHEAR_MODULUS_PA,
        arb_wall_m=bar.wall_m if geometry else None)


def _check_travel(vehicle: Vehicle, targets: dict, springs: dict[str, AxleSprings],
                  loads: StaticLoads, rolled: Roll, sized: dict[str, sizing.AxleSizing],
                  total: float) -> None:
    """The outside wheel's cornering jounce must fit the travel allowed."""
    if "jounce_travel_mm" not in targets:
        return
    travel_m = targets["jounce_travel_mm"] * M_PER_MM
    for name, s in sized.items():
        load = _outside_load_change_N(vehicle, name, springs[name], loads, rolled,
                                      s.roll_stiffness_target_Nm_per_rad / total, total)
        jounce = load / s.ride_rate_N_per_m
        if jounce > travel_m * (1.0 + 1e-9):
            raise SuspkitInputError(
                f"the {name} outside wheel moves {jounce * MM_PER_M:.1f} mm in the turn, more "
                f"than the {travel_m * MM_PER_M:g} mm allowed: raise the {name} ride target",
                source=vehicle.source, key="targets.jounce_travel_mm")


def _sized(s: sizing.AxleSizing) -> SizedAxle:
    """The sizing result as a section: the same names, the bar diameter in mm."""
    same = {f.name: Quantity(getattr(s, f.name)) for f in fields(SizedAxle)
            if f.name != "arb_diameter_mm"}
    return SizedAxle(**same, arb_diameter_mm=Quantity(
        None if s.arb_diameter_m is None else s.arb_diameter_m * MM_PER_M))
