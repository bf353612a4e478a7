"""``design(vehicle)``: the whole design chain of a vehicle file, with where
every value came from.

Rates, ride, roll stiffness, roll gradient, load transfer in the file's
steady turn, rollover thresholds and the understeer gradient, per axle and for
the vehicle; and, when the vehicle (or the caller) gives targets, the springs
and bars that meet them. Each value is a :class:`Quantity` whose ``source`` is
``"file"``, ``"kinematics"`` (from the corner files' solved design point) or
``"computed"``. Values are SI inside; the result's keys carry the units
people read (mm, deg, g, Hz) as their names say.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from suspkit.anti import vehicle_anti_pct
from suspkit.design import arb, rates, ride, rollover, sizing, understeer
from suspkit.design import load_transfer as lt
from suspkit.design.rates import G
from suspkit.errors import SuspkitInputError
from suspkit.hydropneumatic.modes import StrutLayout, spring_mode_rates
from suspkit.hydropneumatic.suspension import StrutSetup, strut_setup
from suspkit.vehicle import AXLES, KINEMATIC_KEYS, Axle, Vehicle

FILE, KINEMATICS, COMPUTED = "file", "kinematics", "computed"
STRUTS = "struts"            # linearised from the hydro-pneumatic [circuit]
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
class Quantity:
    """A value (None where it does not apply) and where it came from."""

    value: float | str | bool | None
    source: str = COMPUTED


@dataclass
class DesignResult:
    """Sections ``front``, ``rear``, ``vehicle`` (and ``sizing`` with targets):
    ordered dicts of name -> :class:`Quantity`; ``notes`` say what was left
    out and why; ``struts`` the linearised hydro-pneumatic struts (None: springs)."""

    name: str
    front: dict[str, Quantity] = field(default_factory=dict)
    rear: dict[str, Quantity] = field(default_factory=dict)
    vehicle: dict[str, Quantity] = field(default_factory=dict)
    sizing: dict[str, dict[str, Quantity]] | None = None
    notes: list[str] = field(default_factory=list)
    struts: StrutSetup | None = None

    def section(self, name: str) -> dict[str, Quantity]:
        return {"front": self.front, "rear": self.rear, "vehicle": self.vehicle}[name]

    def value(self, section: str, key: str):
        return self.section(section)[key].value

    def to_json(self) -> dict:
        """Plain values per section, plus each section's ``sources`` map."""

        def plain(items: dict[str, Quantity]) -> dict:
            out = {k: _plain(q.value) for k, q in items.items()}
            out["sources"] = {k: q.source for k, q in items.items()}
            return out

        data = {"front": plain(self.front), "rear": plain(self.rear),
                "vehicle": plain(self.vehicle)}
        if self.sizing is not None:
            data["sizing"] = {k: plain(v) for k, v in self.sizing.items()}
        data["vehicle"]["notes"] = list(self.notes)
        return data


def _plain(value):
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return float(value) if isinstance(value, int | float) and not isinstance(value, bool) \
        else value


def design(vehicle: Vehicle, targets: dict | None = None, *, size: bool = True) -> DesignResult:
    """Run the design chain. ``targets`` (file units, the ``[targets]`` keys)
    are merged over the vehicle's own; with any (and ``size``), the result has
    ``sizing``. ``size=False`` analyses the vehicle as it is, so that an
    infeasible target does not stop a caller that needs no sizing."""
    result = DesignResult(name=vehicle.name)
    chain = _Chain(vehicle, result)
    chain.axles()
    chain.roll()
    chain.cornering()
    chain.rollover()
    chain.understeer()
    chain.anti_geometry()
    chain.modes()
    merged = {**vehicle.targets, **(targets or {})}
    if merged and size:
        result.sizing = chain.size(merged)
    return result


class _Chain:
    """The chain's steps, sharing the intermediate SI values in ``self.si``."""

    def __init__(self, vehicle: Vehicle, result: DesignResult):
        self.v = vehicle
        self.r = result
        self.si: dict[str, dict[str, float]] = {a: {} for a in AXLES}
        m = vehicle.mass
        self.weight_N = m.total_kg * G
        self.sprung_weight_N = m.sprung_kg * G
        self.share = {"front": 1.0 - m.cg_to_front_axle_m / vehicle.wheelbase_m}
        self.share["rear"] = 1.0 - self.share["front"]
        self.sprung_share = {"front": 1.0 - m.sprung_cg_to_front_axle_m / vehicle.wheelbase_m}
        self.sprung_share["rear"] = 1.0 - self.sprung_share["front"]

    # -- per axle -----------------------------------------------------------------
    def axles(self) -> None:
        self.struts = self.r.struts = self._strut_setup()
        for name in AXLES:
            self._axle(name, self.v.axle(name))

    def layout(self) -> StrutLayout:
        """The wheels' positions: sprung CG to the axles and half tracks (m)."""
        a = self.v.mass.sprung_cg_to_front_axle_m
        return StrutLayout(a, self.v.wheelbase_m - a, self.v.front.kinematics.track_m / 2,
                           self.v.rear.kinematics.track_m / 2)

    def _strut_setup(self) -> StrutSetup | None:
        """The hydro-pneumatic struts linearised at the static state (None: springs)."""
        if self.v.suspension is None:
            return None
        corner = tuple(self.sprung_weight_N * self.sprung_share[n] / 2.0 for n in AXLES)
        return strut_setup(self.v.suspension, motion_ratios=tuple(
            self.v.axle(n).kinematics.motion_ratio for n in AXLES), corner_sprung_N=corner,
            layout=self.layout(), source=self.v.source)

    def _axle(self, name: str, axle: Axle) -> None:
        out = self.r.section(name)
        si = self.si[name]
        kin = axle.kinematics
        si["track_m"], si["rc_m"] = kin.track_m, kin.roll_center_height_m
        for key, (field_name, _, to_si) in KINEMATIC_KEYS.items():   # back in file units
            out[key] = Quantity(getattr(kin, field_name) * (1.0 / to_si),
                                kin.source[field_name])
        axle_load = self.weight_N * self.share[name]
        unsprung_kg = self.v.mass.unsprung_front_kg if name == "front" \
            else self.v.mass.unsprung_rear_kg
        corner_mass = axle_load / G / 2.0 - unsprung_kg
        if corner_mass <= 0.0:
            raise SuspkitInputError(
                f"the {name} axle's static load leaves no sprung mass at the corner "
                f"({corner_mass:.3g} kg)", source=self.v.source, key=f"mass.unsprung_{name}_kg")
        si.update(axle_load_N=axle_load, corner_mass_kg=corner_mass, unsprung_kg=unsprung_kg)
        out["static_axle_load_N"] = Quantity(axle_load)
        out["sprung_corner_mass_kg"] = Quantity(corner_mass)

        if self.struts is not None:             # the struts' bounce rate per wheel
            i = 0 if name == "front" else 2
            wheel = float(self.struts.wheel_stiffness_N_per_m[i].sum())
            out["spring_rate_N_per_m"] = Quantity(
                float(self.struts.circuit.stiffness_N_per_m()[i].sum()), STRUTS)
            out["wheel_rate_N_per_m"] = Quantity(wheel, STRUTS)
        elif axle.spring_rate_N_per_m is not None:
            spring = axle.spring_rate_N_per_m
            wheel = rates.wheel_rate_N_per_m(spring, kin.motion_ratio)
            out["spring_rate_N_per_m"] = Quantity(spring, FILE)
            out["wheel_rate_N_per_m"] = Quantity(wheel)
        else:
            wheel = axle.wheel_rate_N_per_m
            out["spring_rate_N_per_m"] = Quantity(
                rates.spring_rate_N_per_m(wheel, kin.motion_ratio))
            out["wheel_rate_N_per_m"] = Quantity(wheel, FILE)
        tire = axle.tire.vertical_rate_N_per_m
        ride_rate = rates.ride_rate_N_per_m(wheel, tire)
        si.update(wheel_rate=wheel, tire_rate=tire, ride_rate=ride_rate)
        out["tire_rate_N_per_m"] = Quantity(tire, FILE)
        out["ride_rate_N_per_m"] = Quantity(ride_rate)
        out["ride_frequency_hz"] = Quantity(rates.ride_frequency_hz(ride_rate, corner_mass))
        out["ride_frequency_corner_weight_hz"] = Quantity(
            rates.ride_frequency_hz(ride_rate, axle_load / G / 2.0))
        self._quarter_car(name, axle, wheel, kin.damper_motion_ratio)
        self._roll_stiffness(name, axle, wheel)

    def _quarter_car(self, name: str, axle: Axle, wheel_rate: float, damper_mr: float) -> None:
        out = self.r.section(name)
        si = self.si[name]
        if self.struts is not None:
            i = 0 if name == "front" else 2
            damping = float(self.struts.wheel_damping_N_s_per_m[i].sum())
            source = STRUTS
        elif axle.wheel_damping_N_s_per_m is not None:
            damping, source = axle.wheel_damping_N_s_per_m, FILE
        elif axle.damping_N_s_per_m is not None:
            damping, source = axle.damping_N_s_per_m * damper_mr**2, COMPUTED
        else:
            damping, source = None, FILE
        out["wheel_damping_N_s_per_m"] = Quantity(damping, source)
        car = ride.QuarterCar(si["corner_mass_kg"], si["unsprung_kg"], wheel_rate,
                              damping or 0.0, si["tire_rate"])
        body, hop = ride.modes(car)
        out["wheel_hop_frequency_hz"] = Quantity(ride.wheel_hop_frequency_hz(
            wheel_rate, si["tire_rate"], si["unsprung_kg"]))
        out["body_mode_frequency_hz"] = Quantity(body.natural_frequency_hz)
        out["wheel_hop_mode_frequency_hz"] = Quantity(hop.natural_frequency_hz)
        if damping is None:
            self.r.notes.append(f"{name}: no damping in the file, no damping ratio or "
                                "transmissibility")
            return
        peak_hz, peak = ride.peak_body_transmissibility(car)
        out["body_damping_ratio"] = Quantity(body.damping_ratio)
        out["body_damped_frequency_hz"] = Quantity(body.damped_frequency_hz)
        out["body_peak_transmissibility"] = Quantity(peak)
        out["body_peak_frequency_hz"] = Quantity(peak_hz)

    def _roll_stiffness(self, name: str, axle: Axle, wheel_rate: float) -> None:
        out = self.r.section(name)
        si = self.si[name]
        track = si["track_m"]
        springs = rates.axle_roll_stiffness_Nm_per_rad(wheel_rate, track)
        bar, bar_source, twist = self._arb(name, axle, track)
        if self.struts is not None:            # the axle's share of the circuit's roll rate
            modes = self.struts.modes(self.layout())
            front_struts = modes.front_roll_Nm_per_rad - self.struts.bars_Nm_per_rad[0]
            rear_struts = (modes.roll_Nm_per_rad - modes.front_roll_Nm_per_rad
                           - self.struts.bars_Nm_per_rad[1])
            springs = front_struts if name == "front" else rear_struts
            bar = self.struts.bars_Nm_per_rad[0 if name == "front" else 1]
            bar_source = STRUTS
        tires = arb.tire_roll_stiffness_Nm_per_rad(si["tire_rate"], track)
        suspension = springs + bar
        total = rates.series_rate(suspension, tires)
        si.update(roll_springs=springs, roll_arb=bar, roll_suspension=suspension,
                  roll_tires=tires, roll_total=total)
        out["roll_stiffness_springs_Nm_per_rad"] = Quantity(springs)
        out["roll_stiffness_arb_Nm_per_rad"] = Quantity(bar, bar_source)
        out["arb_twist_rate_Nm_per_rad"] = Quantity(
            twist, FILE if axle.arb and axle.arb.twist_rate_Nm_per_rad else COMPUTED)
        if axle.arb is not None and axle.kinematics.arb_motion_ratio is not None:
            out["arb_motion_ratio"] = Quantity(axle.kinematics.arb_motion_ratio,
                                               axle.kinematics.source["arb_motion_ratio"])
        if axle.arb is not None and axle.arb.lever_arm_m is not None:
            out["arb_lever_arm_mm"] = Quantity(
                axle.arb.lever_arm_m * 1e3,
                KINEMATICS if axle.arb.lever_arm_from_corner else FILE)
        out["arb_share"] = Quantity(bar / suspension)
        out["roll_stiffness_tires_Nm_per_rad"] = Quantity(tires)
        out["roll_stiffness_Nm_per_rad"] = Quantity(total)

    def _arb(self, name: str, axle: Axle, track: float) -> tuple[float, str, float | None]:
        """(roll stiffness at the wheels, its source, bar twist rate) of the bar."""
        bar = axle.arb
        if bar is None:
            return 0.0, FILE, None
        if bar.roll_stiffness_Nm_per_rad is not None:
            return bar.roll_stiffness_Nm_per_rad, FILE, None
        motion_ratio = axle.kinematics.arb_motion_ratio
        if motion_ratio is None:
            raise SuspkitInputError("give motion_ratio (the corner file has no arb_link points)",
                                    source=self.v.source, key=f"{name}.arb.motion_ratio")
        twist = bar.twist_rate_Nm_per_rad
        if twist is None:
            twist = arb.bar_twist_rate_Nm_per_rad(bar.diameter_m, bar.active_length_m,
                                                  bar.shear_modulus_Pa, bar.wall_m)
        roll = arb.arb_roll_stiffness_Nm_per_rad(twist, abs(motion_ratio), bar.lever_arm_m,
                                                 track)
        return roll, COMPUTED, twist

    # -- vehicle ------------------------------------------------------------------
    def modes(self) -> None:
        """Suspension bounce, roll, pitch and warp stiffness and damping at the wheels
        (tires excluded; spec hydropneumatic-14dof.md 4.5), springs or struts alike."""
        layout = self.layout()
        if self.struts is not None:
            m, source = self.struts.modes(layout), STRUTS
        else:
            f, r = self.r.section("front"), self.r.section("rear")
            m = spring_mode_rates(
                self.si["front"]["wheel_rate"], self.si["rear"]["wheel_rate"],
                f["wheel_damping_N_s_per_m"].value or 0.0,
                r["wheel_damping_N_s_per_m"].value or 0.0, layout,
                self.si["front"]["roll_arb"], self.si["rear"]["roll_arb"])
            source = COMPUTED
        out = self.r.vehicle
        for key in ("bounce_N_per_m", "roll_Nm_per_rad", "pitch_Nm_per_rad", "warp_N_per_m"):
            out[f"mode_{key.replace('_', '_stiffness_', 1)}"] = Quantity(getattr(m, key), source)
        for key in ("bounce_damping_N_s_per_m", "roll_damping_Nm_s_per_rad",
                    "pitch_damping_Nm_s_per_rad", "warp_damping_N_s_per_m"):
            out[f"mode_{key}"] = Quantity(getattr(m, key), source)
        if self.struts is not None:
            c = self.struts.circuit
            out["circuit_configuration"] = Quantity(c.name, FILE)
            for k, p in enumerate(c.pressure_Pa):
                out[f"circuit_{k}_static_pressure_MPa"] = Quantity(float(p) * 1e-6)

    def anti_geometry(self) -> None:
        """Anti-dive / anti-lift / anti-squat from the corners' side-view geometry
        (outboard brakes and drive), when both axles have corner files."""
        anti = vehicle_anti_pct(self.v)
        for key, value in (anti or {}).items():
            self.r.vehicle[key] = Quantity(value, KINEMATICS)

    def _roll_axis_height_m(self, x_behind_front_m: float) -> float:
        front, rear = self.si["front"]["rc_m"], self.si["rear"]["rc_m"]
        return front + (rear - front) * x_behind_front_m / self.v.wheelbase_m

    def roll(self) -> None:
        out = self.r.vehicle
        m = self.v.mass
        def given(key: str) -> str:
            return FILE if key in m.file_keys else COMPUTED

        out["total_mass_kg"] = Quantity(m.total_kg, given("total_kg"))
        out["sprung_mass_kg"] = Quantity(m.sprung_kg, given("sprung_kg"))
        out["cg_height_mm"] = Quantity(m.cg_height_m * 1e3, given("cg_height_mm"))
        out["sprung_cg_height_mm"] = Quantity(m.sprung_cg_height_m * 1e3,
                                              given("sprung_cg_height_mm"))
        self.arm_total_m = m.cg_height_m - self._roll_axis_height_m(m.cg_to_front_axle_m)
        self.arm_sprung_m = (m.sprung_cg_height_m
                             - self._roll_axis_height_m(m.sprung_cg_to_front_axle_m))
        out["roll_axis_height_at_sprung_cg_mm"] = Quantity(
            self._roll_axis_height_m(m.sprung_cg_to_front_axle_m) * 1e3)
        out["sprung_cg_above_roll_axis_mm"] = Quantity(self.arm_sprung_m * 1e3)
        total = self.si["front"]["roll_total"] + self.si["rear"]["roll_total"]
        self.roll_total = total
        out["roll_stiffness_Nm_per_rad"] = Quantity(total)
        out["front_roll_stiffness_share"] = Quantity(rates.roll_stiffness_share(
            self.si["front"]["roll_total"], self.si["rear"]["roll_total"]))
        gradients = {name: self.roll_gradient_rad_per_g(name, total)
                     for name in ROLL_GRADIENT_METHODS}
        self.roll_gradient_deg_per_g = math.degrees(gradients[DEFAULT_ROLL_GRADIENT_METHOD])
        out["roll_gradient_deg_per_g"] = Quantity(self.roll_gradient_deg_per_g)
        out["roll_gradient_method"] = Quantity(DEFAULT_ROLL_GRADIENT_METHOD)
        for name, value in gradients.items():
            out[f"roll_gradient_{name}_deg_per_g"] = Quantity(math.degrees(value))

    def rolling(self, method: str) -> tuple[float, float, bool]:
        """(weight, roll arm, overturning) of a roll-gradient method."""
        if method not in ROLL_GRADIENT_METHODS:
            raise SuspkitInputError(f"unknown method {method!r} (one of "
                                    f"{', '.join(ROLL_GRADIENT_METHODS)})",
                                    source=self.v.source, key="targets.roll_gradient_method")
        _, weight, overturning = ROLL_GRADIENT_METHODS[method]
        if weight == "sprung":
            return self.sprung_weight_N, self.arm_sprung_m, overturning
        return self.weight_N, self.arm_total_m, overturning

    def roll_gradient_rad_per_g(self, method: str, total_Nm_per_rad: float) -> float:
        weight, arm, overturning = self.rolling(method)
        try:
            return rates.roll_gradient_rad_per_g(weight, arm, total_Nm_per_rad,
                                                 overturning=overturning)
        except SuspkitInputError as err:
            raise SuspkitInputError(str(err), source=self.v.source, key=self._cg_key()) \
                from None

    def _cg_key(self) -> str:
        """The file's CG-height key, for messages about a CG that is too high."""
        given = "cg_height_mm" if "cg_height_mm" in self.v.mass.file_keys \
            else "sprung_cg_height_mm"
        return f"mass.{given}"

    def turn(self) -> tuple[float, float]:
        """(lateral g in the road plane, road-normal weight factor W'/W)."""
        c = self.v.cornering
        if c.speed_m_per_s is not None:
            turn = lt.banked_turn(c.speed_m_per_s, c.radius_m, c.bank_deg)
            return turn.lateral_g, turn.weight_factor
        lateral = DEFAULT_LATERAL_G if c.lateral_acceleration_g is None \
            else c.lateral_acceleration_g
        return lateral, 1.0

    def transfer(self, name: str, lateral_g: float, roll_share: float,
                 total_roll_stiffness_Nm_per_rad: float | None) -> lt.LoadTransfer:
        """Per-axle transfer with this vehicle's masses and roll centers; with
        the total roll stiffness, the body's roll includes its overturning term
        (seed 001 eq 6.20) as the default roll gradient does."""
        si = self.si[name]
        return lt.lateral_load_transfer(
            lateral_g, si["track_m"], self.sprung_weight_N, self.sprung_share[name], roll_share,
            self.arm_sprung_m, si["rc_m"], 2.0 * si["unsprung_kg"] * G,
            self.v.axle(name).tire.radius_m, total_roll_stiffness_Nm_per_rad)

    def cornering(self) -> None:
        lateral, factor = self.turn()
        out = self.r.vehicle
        out["lateral_acceleration_g"] = Quantity(
            lateral, FILE if self.v.cornering.lateral_acceleration_g is not None else COMPUTED)
        out["road_normal_weight_N"] = Quantity(self.weight_N * factor)
        out["lateral_load_transfer_method"] = Quantity(
            "sprung mass about each axle's roll center, elastic part with the body's "
            "overturning term (seed 001 eq 6.20), unsprung mass at the wheel centers")
        if self.v.cornering.speed_m_per_s is None and self.v.cornering.lateral_acceleration_g \
                is None:
            self.r.notes.append(f"no [cornering] in the file: load transfer at "
                                f"{DEFAULT_LATERAL_G:g} g on a flat road")
        for name in AXLES:
            out_axle = self.r.section(name)
            share = self.si[name]["roll_total"] / self.roll_total
            per_g = self.transfer(name, 1.0, share, self.roll_total)
            at_turn = self.transfer(name, lateral, share, self.roll_total)
            loads = lt.wheel_loads(self.weight_N * factor * self.share[name], at_turn.total_N)
            out_axle["lateral_load_transfer_N"] = Quantity(at_turn.total_N)
            out_axle["lateral_load_transfer_no_overturning_N"] = Quantity(
                self.transfer(name, lateral, share, None).total_N)
            out_axle["lateral_load_transfer_unsprung_N"] = Quantity(at_turn.unsprung_N)
            out_axle["lateral_load_transfer_geometric_N"] = Quantity(at_turn.geometric_N)
            out_axle["lateral_load_transfer_elastic_N"] = Quantity(at_turn.elastic_N)
            out_axle["lateral_load_transfer_N_per_g"] = Quantity(per_g.total_N)
            out_axle["wheel_load_outside_N"] = Quantity(loads.outside_N)
            out_axle["wheel_load_inside_N"] = Quantity(loads.inside_N)
            out_axle["inside_wheel_lifted"] = Quantity(loads.lifted)
            if loads.lifted:
                lift_g = abs(lateral) * (loads.outside_N + loads.inside_N) / 2.0 \
                    / abs(at_turn.total_N)
                self.r.notes.append(
                    f"{name}: the inside wheel lifts off below {abs(lateral):g} g (near "
                    f"{lift_g:.2f} g, linear transfer); its load of {loads.inside_N:.0f} N "
                    "is past lift-off, not reachable")
            self.si[name]["transfer_per_g"] = per_g.total_N

    def rollover(self) -> None:
        out = self.r.vehicle
        m = self.v.mass
        track = 0.5 * (self.si["front"]["track_m"] + self.si["rear"]["track_m"])
        suspension = self.si["front"]["roll_suspension"] + self.si["rear"]["roll_suspension"]
        side_tires = self.si["front"]["tire_rate"] + self.si["rear"]["tire_rate"]
        ssf = rollover.static_stability_factor(track, m.cg_height_m)
        out["static_stability_factor"] = Quantity(ssf)
        out["minimum_roll_stiffness_Nm_per_rad"] = Quantity(
            rollover.minimum_roll_stiffness_Nm_per_rad(self.weight_N, self.arm_total_m))
        args = (track, m.cg_height_m, self.arm_total_m, self.weight_N, suspension, side_tires)
        try:
            threshold = rollover.suspended_threshold_g(*args)
        except SuspkitInputError as err:
            raise SuspkitInputError(str(err), source=self.v.source, key=self._cg_key()) \
                from None
        if threshold <= 0.0:
            raise SuspkitInputError(
                f"the CG is too high for the {track * 1e3:.0f} mm track: with the tires and "
                f"springs deflecting, the vehicle tips at {threshold:.3f} g (SSF {ssf:.3f})",
                source=self.v.source, key=self._cg_key())
        out["rollover_threshold_g"] = Quantity(threshold)
        out["rollover_threshold_method"] = Quantity(
            "suspended vehicle, seed 002 eq 4.18: springs and bars of both axles, "
            "the outside tires of both axles")
        out["side_pull_ratio"] = Quantity(threshold)
        ttr = rollover.tilt_table_ratio(*args)
        out["tilt_table_ratio"] = Quantity(ttr)
        out["tilt_table_angle_deg"] = Quantity(rollover.tilt_table_angle_deg(ttr))

    def understeer(self) -> None:
        out = self.r.vehicle
        tires = {a: self.v.axle(a).tire for a in AXLES}
        if any(t.cornering_stiffness_N_per_rad is None for t in tires.values()):
            self.r.notes.append("no cornering_stiffness_N_per_deg for both tires: no "
                                "understeer gradient")
            for key in ("understeer_gradient_deg_per_g", "characteristic_speed_m_per_s",
                        "critical_speed_m_per_s"):
                out[key] = Quantity(None)
            return
        per_deg = {a: {k: 2.0 * math.radians(getattr(t, f"{k}_N_per_rad") or 0.0)
                       for k in ("cornering_stiffness", "camber_stiffness")}
                   for a, t in tires.items()}
        aligning = {a: 2.0 * math.radians(t.aligning_stiffness_Nm_per_rad or 0.0)
                    for a, t in tires.items()}
        kin = {a: self.v.axle(a).kinematics for a in AXLES}
        steering = self.v.steering_stiffness_Nm_per_rad
        trail = self._front_trail_m(per_deg["front"]["cornering_stiffness"], aligning["front"])
        from suspkit.loads.kc import compliance_steer_deg_per_N

        compliance = {a: compliance_steer_deg_per_N(
            self.v.axle(a).corner, aligning[a] / per_deg[a]["cornering_stiffness"]) for a in AXLES}
        terms = understeer.understeer_terms(
            self.si["front"]["axle_load_N"], self.si["rear"]["axle_load_N"],
            self.v.mass.cg_to_front_axle_m,
            self.v.wheelbase_m - self.v.mass.cg_to_front_axle_m,
            per_deg["front"]["cornering_stiffness"], per_deg["rear"]["cornering_stiffness"],
            front_aligning_stiffness_Nm_per_deg=aligning["front"],
            rear_aligning_stiffness_Nm_per_deg=aligning["rear"],
            roll_gradient_deg_per_g=self.roll_gradient_deg_per_g,
            front_roll_steer_deg_per_deg=kin["front"].roll_steer_deg_per_deg,
            rear_roll_steer_deg_per_deg=kin["rear"].roll_steer_deg_per_deg,
            front_camber_stiffness_N_per_deg=per_deg["front"]["camber_stiffness"],
            rear_camber_stiffness_N_per_deg=per_deg["rear"]["camber_stiffness"],
            # The left wheel's ground camber per roll is minus its lean away from the turn.
            front_roll_camber_deg_per_deg=-kin["front"].roll_camber_deg_per_deg,
            rear_roll_camber_deg_per_deg=-kin["rear"].roll_camber_deg_per_deg,
            steering_stiffness_Nm_per_deg=None if steering is None else math.radians(steering),
            front_trail_m=trail,
            front_compliance_steer_deg_per_N=compliance["front"] or 0.0,
            rear_compliance_steer_deg_per_N=compliance["rear"] or 0.0,
        )
        gradient = terms.total_deg_per_g
        out["understeer_gradient_deg_per_g"] = Quantity(gradient)
        for key, value in vars(terms).items():
            out[f"understeer_{key}"] = Quantity(value)
        out["characteristic_speed_m_per_s"] = Quantity(
            understeer.characteristic_speed_m_per_s(gradient, self.v.wheelbase_m))
        out["critical_speed_m_per_s"] = Quantity(
            understeer.critical_speed_m_per_s(gradient, self.v.wheelbase_m))
        left_out = ["tire load sensitivity"]
        if all(c is None for c in compliance.values()):
            left_out.insert(0, "lateral-force compliance steer (no [bushings] in the corners)")
        if steering is None:
            left_out.append("steering compliance (no [steering] stiffness_Nm_per_deg)")
        self.r.notes.append("understeer gradient leaves out: " + ", ".join(left_out))

    def _front_trail_m(self, cornering_N_per_deg: float, aligning_Nm_per_deg: float) -> float:
        """Mechanical trail (from the front corner's design point, if any) plus
        pneumatic trail N / C."""
        front = self.v.front
        mechanical = 0.0
        if front.corner is not None and self.v.steering_stiffness_Nm_per_rad is not None:
            mechanical = front.design_point["mechanical_trail_mm"] * 1e-3
        return mechanical + aligning_Nm_per_deg / cornering_N_per_deg

    # -- sizing -------------------------------------------------------------------
    def size(self, targets: dict) -> dict[str, dict[str, Quantity]]:
        src = self.v.source
        for key in ("roll_gradient_deg_per_g", "front_roll_stiffness_share"):
            if key not in targets:
                raise SuspkitInputError("missing: sizing needs a roll gradient and a front "
                                        "roll-stiffness share", source=src, key=f"targets.{key}")
        method = targets.get("roll_gradient_method", DEFAULT_ROLL_GRADIENT_METHOD)
        weight, arm, overturning = self.rolling(method)
        share = targets["front_roll_stiffness_share"]
        gradient = math.radians(targets["roll_gradient_deg_per_g"])
        try:
            total = sizing.total_roll_stiffness_target_Nm_per_rad(weight, arm, gradient,
                                                                  overturning)
            inputs = {a: self._sizing_input(a, targets, share if a == "front" else 1 - share,
                                            total) for a in AXLES}
            front, rear = sizing.size_suspension(
                inputs["front"], inputs["rear"], rolling_weight_N=weight, roll_arm_m=arm,
                roll_gradient_rad_per_g=gradient, front_roll_stiffness_share=share,
                overturning=overturning, max_arb_share=targets.get("max_arb_share", 0.5))
        except SuspkitInputError as err:
            if err.source:
                raise
            raise SuspkitInputError(str(err), source=src) from None
        sized = {"front": _sized(front), "rear": _sized(rear)}
        self._check_travel(targets, {"front": front, "rear": rear}, total)
        sized["vehicle"] = {
            "roll_gradient_method": Quantity(method, FILE if "roll_gradient_method" in targets
                                             else COMPUTED),
            "roll_gradient_deg_per_g": Quantity(targets["roll_gradient_deg_per_g"], FILE),
            "front_roll_stiffness_share": Quantity(share, FILE),
            "roll_stiffness_Nm_per_rad": Quantity(front.roll_stiffness_target_Nm_per_rad
                                                  + rear.roll_stiffness_target_Nm_per_rad),
        }
        return sized

    def _outside_load_change_N(self, name: str, roll_share: float,
                               total_roll_stiffness_Nm_per_rad: float) -> float:
        """Load the outside wheel gains over static in the file's turn."""
        lateral, factor = self.turn()
        axle_load = self.si[name]["axle_load_N"]
        transfer = self.transfer(name, lateral, roll_share,
                                 total_roll_stiffness_Nm_per_rad).total_N
        return lt.wheel_loads(axle_load * factor, transfer).outside_N - axle_load / 2.0

    def _sizing_input(self, name: str, targets: dict, roll_share: float,
                      total_roll_stiffness_Nm_per_rad: float) -> sizing.AxleSizingInput:
        si = self.si[name]
        axle = self.v.axle(name)
        ride_rate = targets.get(f"ride_rate_{name}_N_per_m")
        frequency = targets.get(f"ride_frequency_{name}_hz")
        if ride_rate is None and frequency is None and "jounce_travel_mm" in targets:
            ride_rate = rates.rate_for_travel_N_per_m(
                self._outside_load_change_N(name, roll_share, total_roll_stiffness_Nm_per_rad),
                targets["jounce_travel_mm"] * 1e-3)
        if ride_rate is not None and frequency is not None:
            raise SuspkitInputError("give a ride rate or a ride frequency, not both",
                                    source=self.v.source, key=f"targets.ride_rate_{name}_N_per_m")
        if ride_rate is None and frequency is None:
            raise SuspkitInputError(
                f"missing: give ride_frequency_{name}_hz, ride_rate_{name}_N_per_m or "
                "jounce_travel_mm", source=self.v.source, key=f"targets.ride_frequency_{name}_hz")
        bar = axle.arb
        geometry = bar is not None and bar.active_length_m is not None
        return sizing.AxleSizingInput(
            track_m=si["track_m"], motion_ratio=axle.kinematics.motion_ratio,
            tire_rate_N_per_m=si["tire_rate"], sprung_corner_mass_kg=si["corner_mass_kg"],
            ride_rate_N_per_m=ride_rate, ride_frequency_hz=frequency,
            arb_motion_ratio=None if axle.kinematics.arb_motion_ratio is None
            else abs(axle.kinematics.arb_motion_ratio),
            arb_lever_arm_m=bar.lever_arm_m if bar is not None else None,
            arb_active_length_m=bar.active_length_m if geometry else None,
            arb_shear_modulus_Pa=bar.shear_modulus_Pa if geometry
            else arb.STEEL_SHEAR_MODULUS_PA,
            arb_wall_m=bar.wall_m if geometry else None)

    def _check_travel(self, targets: dict, sized: dict, total: float) -> None:
        """The outside wheel's cornering jounce must fit the travel allowed."""
        if "jounce_travel_mm" not in targets:
            return
        travel_m = targets["jounce_travel_mm"] * 1e-3
        for name, s in sized.items():
            load = self._outside_load_change_N(name, s.roll_stiffness_target_Nm_per_rad / total,
                                               total)
            jounce = load / s.ride_rate_N_per_m
            if jounce > travel_m * (1.0 + 1e-9):
                raise SuspkitInputError(
                    f"the {name} outside wheel moves {jounce * 1e3:.1f} mm in the turn, more "
                    f"than the {travel_m * 1e3:g} mm allowed: raise the {name} ride target",
                    source=self.v.source, key="targets.jounce_travel_mm")


def _sized(s: sizing.AxleSizing) -> dict[str, Quantity]:
    return {
        "roll_stiffness_target_Nm_per_rad": Quantity(s.roll_stiffness_target_Nm_per_rad),
        "ride_rate_N_per_m": Quantity(s.ride_rate_N_per_m),
        "ride_frequency_hz": Quantity(s.ride_frequency_hz),
        "wheel_rate_N_per_m": Quantity(s.wheel_rate_N_per_m),
        "spring_rate_N_per_m": Quantity(s.spring_rate_N_per_m),
        "roll_stiffness_springs_Nm_per_rad": Quantity(s.roll_stiffness_springs_Nm_per_rad),
        "roll_stiffness_arb_Nm_per_rad": Quantity(s.roll_stiffness_arb_Nm_per_rad),
        "arb_share": Quantity(s.arb_share),
        "arb_twist_rate_Nm_per_rad": Quantity(s.arb_twist_rate_Nm_per_rad),
        "arb_diameter_mm": Quantity(None if s.arb_diameter_m is None else s.arb_diameter_m * 1e3),
    }
