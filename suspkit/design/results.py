"""Typed results of the design chain (:mod:`suspkit.design.chain`).

Each step returns one frozen section of :class:`~suspkit.fields.Quantity`
fields (value + source); :class:`AxleDesign` and :class:`VehicleDesign`
gather them. Field names carry the unit people read (``track_mm``,
``roll_gradient_deg_per_g``); rates, loads and stiffnesses are SI. Per-wheel
values are for one wheel of the axle, roll stiffnesses per axle. The JSON and
the tables of ``suspkit design`` are views of these dataclasses
(:class:`~suspkit.fields.Section`), the labels and units come from the field
registry. A field that is None does not apply to this vehicle and is left out
of the views; a Quantity whose value is None is shown as null.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import suspkit.point  # noqa: F401  (registers the fields the axle sections reuse)
from suspkit.fields import Quantity, Section, hidden, registered, spec
from suspkit.vehicle import Kinematics, Vehicle

if TYPE_CHECKING:
    from suspkit.struts.suspension import StrutSetup


@registered
class AxleSprings(Section):
    """Kinematics, static load, rates, quarter car and roll stiffness of one
    axle (step :func:`suspkit.design.chain.axle_springs`)."""

    track_mm: Quantity = spec()
    roll_center_height_mm: Quantity = spec()
    motion_ratio: Quantity = spec("spring motion ratio", "-dL/ds per wheel-center travel")
    damper_motion_ratio: Quantity = spec()
    roll_camber_deg_per_deg: Quantity = spec()
    roll_steer_deg_per_deg: Quantity = spec()
    static_axle_load_N: Quantity = spec("static axle load", description="both wheels")
    sprung_corner_mass_kg: Quantity = spec(
        "sprung corner mass", description="axle load / 2 g - unsprung")
    spring_rate_N_per_m: Quantity = spec("spring rate", description="at the spring")
    wheel_rate_N_per_m: Quantity = spec("wheel rate", description="spring rate x MR^2")
    tire_rate_N_per_m: Quantity = spec("tire vertical rate")
    ride_rate_N_per_m: Quantity = spec("ride rate", description="wheel and tire in series")
    ride_frequency_hz: Quantity = spec("ride frequency", description="sprung corner mass")
    ride_frequency_corner_weight_hz: Quantity = spec(
        "ride frequency (corner weight)", description="whole corner mass")
    wheel_damping_N_s_per_m: Quantity = spec("wheel damping", description="damping x damper MR^2")
    wheel_hop_frequency_hz: Quantity = spec("wheel-hop frequency", description="wheel + tire rate")
    body_mode_frequency_hz: Quantity = spec(
        "body mode frequency", description="quarter car, undamped")
    wheel_hop_mode_frequency_hz: Quantity = spec(
        "wheel-hop mode frequency", description="quarter car, undamped")
    body_damping_ratio: Quantity | None = spec("body damping ratio", default=None)
    body_damped_frequency_hz: Quantity | None = spec("body damped frequency", default=None)
    body_peak_transmissibility: Quantity | None = spec(
        "body peak transmissibility", description="road to body", default=None)
    body_peak_frequency_hz: Quantity | None = spec("body peak frequency", default=None)
    roll_stiffness_springs_Nm_per_rad: Quantity = spec("roll stiffness, springs", default=None)
    roll_stiffness_arb_Nm_per_rad: Quantity = spec("roll stiffness, anti-roll bar", default=None)
    arb_twist_rate_Nm_per_rad: Quantity = spec("bar twist rate", default=None)
    arb_motion_ratio: Quantity | None = spec(default=None)
    arb_lever_arm_mm: Quantity | None = spec("bar lever arm", default=None)
    arb_share: Quantity = spec("bar share of suspension roll stiffness", default=None)
    roll_stiffness_tires_Nm_per_rad: Quantity = spec("roll stiffness, tires", default=None)
    roll_stiffness_Nm_per_rad: Quantity = spec(
        "roll stiffness", description="springs + bar in series with the tires", default=None)
    roll_suspension_Nm_per_rad: float = hidden(0.0)   # springs + bar, at the wheels
    kinematics: Kinematics | None = hidden(None)      # SI, with sources
    notes: tuple[str, ...] = hidden(())


@registered
class AxleTransfer(Section):
    """Lateral load transfer of one axle in the file's steady turn (step
    :func:`suspkit.design.chain.cornering`); + = onto the outside wheel."""

    lateral_load_transfer_N: Quantity = spec("lateral load transfer", description="in the turn")
    lateral_load_transfer_no_overturning_N: Quantity = spec(
        "lateral load transfer, no overturning term")
    lateral_load_transfer_unsprung_N: Quantity = spec("load transfer, unsprung part")
    lateral_load_transfer_geometric_N: Quantity = spec(
        "load transfer, geometric part", description="through the roll center")
    lateral_load_transfer_elastic_N: Quantity = spec(
        "load transfer, elastic part", description="through the springs and bar")
    lateral_load_transfer_N_per_g: Quantity = spec("lateral load transfer per g")
    wheel_load_outside_N: Quantity = spec("outside wheel load")
    wheel_load_inside_N: Quantity = spec("inside wheel load")
    inside_wheel_lifted: Quantity = spec("inside wheel lifted")


@registered
class AxleDesign(Section):
    """One axle's design values: its springs and its load transfer."""

    springs: AxleSprings = hidden()
    transfer: AxleTransfer = hidden()

    def quantities(self) -> dict[str, Quantity]:
        return {**self.springs.quantities(), **self.transfer.quantities()}

    @property
    def kinematics(self) -> Kinematics:
        """The axle's kinematic values in SI, with their sources."""
        return self.springs.kinematics


@registered
class Roll(Section):
    """Masses, the roll axis and the roll gradient (step
    :func:`suspkit.design.chain.roll`)."""

    total_mass_kg: Quantity = spec("total mass")
    sprung_mass_kg: Quantity = spec("sprung mass")
    cg_height_mm: Quantity = spec("CG height", description="above the ground")
    sprung_cg_height_mm: Quantity = spec("sprung CG height", description="above the ground")
    roll_axis_height_at_sprung_cg_mm: Quantity = spec("roll-axis height at the sprung CG")
    sprung_cg_above_roll_axis_mm: Quantity = spec("sprung CG above the roll axis")
    roll_stiffness_Nm_per_rad: Quantity = spec()
    front_roll_stiffness_share: Quantity = spec("front share of roll stiffness")
    roll_gradient_deg_per_g: Quantity = spec("roll gradient", "+ = roll out of the turn")
    roll_gradient_method: Quantity = spec("roll-gradient method")
    roll_gradient_sprung_overturning_deg_per_g: Quantity = spec(
        "roll gradient, sprung weight with overturning term")
    roll_gradient_sprung_deg_per_g: Quantity = spec("roll gradient, sprung weight")
    roll_gradient_total_weight_deg_per_g: Quantity = spec("roll gradient, total weight")
    arm_total_m: float = hidden(0.0)     # whole-vehicle CG above the roll axis
    arm_sprung_m: float = hidden(0.0)    # sprung CG above the roll axis


@registered
class Cornering(Section):
    """The file's steady turn (step :func:`suspkit.design.chain.cornering`)."""

    lateral_acceleration_g: Quantity = spec(
        "lateral acceleration", description="in the road plane")
    road_normal_weight_N: Quantity = spec("road-normal weight", description="W' on a banked road")
    lateral_load_transfer_method: Quantity = spec("load-transfer method")
    notes: tuple[str, ...] = hidden(())


@registered
class Rollover(Section):
    """Rollover thresholds (step :func:`suspkit.design.chain.rollover`)."""

    static_stability_factor: Quantity = spec("static stability factor", description="t / 2h")
    minimum_roll_stiffness_Nm_per_rad: Quantity = spec("minimum roll stiffness")
    rollover_threshold_g: Quantity = spec("rollover threshold", description="suspended vehicle")
    rollover_threshold_method: Quantity = spec("rollover-threshold method")
    side_pull_ratio: Quantity = spec("side-pull ratio")
    tilt_table_ratio: Quantity = spec("tilt-table ratio")
    tilt_table_angle_deg: Quantity = spec("tilt-table angle")


@registered
class Understeer(Section):
    """The understeer gradient and its terms (step
    :func:`suspkit.design.chain.understeer`); + = understeer. Without the
    tires' cornering stiffnesses the gradient and speeds are null and the
    terms absent."""

    understeer_gradient_deg_per_g: Quantity = spec("understeer gradient", "+ = understeer")
    understeer_tire_deg_per_g: Quantity | None = spec("understeer, tires", default=None)
    understeer_aligning_torque_deg_per_g: Quantity | None = spec(
        "understeer, aligning torque", default=None)
    understeer_roll_steer_deg_per_g: Quantity | None = spec("understeer, roll steer", default=None)
    understeer_camber_thrust_deg_per_g: Quantity | None = spec(
        "understeer, camber thrust", default=None)
    understeer_lateral_force_compliance_deg_per_g: Quantity | None = spec(
        "understeer, lateral-force compliance steer", default=None)
    understeer_steering_compliance_deg_per_g: Quantity | None = spec(
        "understeer, steering compliance", default=None)
    understeer_lateral_load_transfer_deg_per_g: Quantity | None = spec(
        "understeer, lateral load transfer", default=None)
    characteristic_speed_m_per_s: Quantity = spec("characteristic speed", default=None)
    critical_speed_m_per_s: Quantity = spec("critical speed", default=None)
    notes: tuple[str, ...] = hidden(())
    # (front, rear) suspkit.loads.steer.ComplianceSteer or None: the lateral-force
    # compliance steer the terms above took, which the 14-DOF model takes too
    compliance_steer: tuple = hidden((None, None))


@registered
class AntiGeometry(Section):
    """Anti-dive / anti-lift / anti-squat from the corners' side-view geometry
    (step :func:`suspkit.design.chain.anti_geometry`), outboard brakes and drive."""

    anti_dive_front_pct: Quantity = spec("anti-dive, front")
    anti_lift_rear_pct: Quantity = spec("anti-lift, rear (braking)")
    anti_squat_rear_pct: Quantity = spec("anti-squat, rear")
    anti_lift_front_pct: Quantity = spec("anti-lift, front (drive)")


@registered
class Modes(Section):
    """Suspension mode stiffness and damping at the wheels, tires excluded
    (step :func:`suspkit.design.chain.modes`; hydropneumatic-14dof.md 4.5):
    bounce (all wheels up), roll, pitch and warp (diagonal pairs opposed), for
    springs and bars or hydro-pneumatic struts alike; with struts also the
    circuit and its static pressures."""

    mode_bounce_stiffness_N_per_m: Quantity = spec("bounce stiffness", description="at the wheels")
    mode_roll_stiffness_Nm_per_rad: Quantity = spec("roll stiffness (mode)",
                                                    description="suspension, tires excluded")
    mode_pitch_stiffness_Nm_per_rad: Quantity = spec("pitch stiffness",
                                                     description="suspension, tires excluded")
    mode_warp_stiffness_N_per_m: Quantity = spec("warp stiffness",
                                                 description="diagonal pairs opposed")
    mode_bounce_damping_N_s_per_m: Quantity = spec("bounce damping")
    mode_roll_damping_Nm_s_per_rad: Quantity = spec("roll damping")
    mode_pitch_damping_Nm_s_per_rad: Quantity = spec("pitch damping")
    mode_warp_damping_N_s_per_m: Quantity = spec("warp damping")
    circuit_configuration: Quantity | None = spec("circuit configuration", default=None)
    circuit_static_pressures_MPa: Quantity | None = spec(
        "circuit static pressures", description="one per circuit", default=None)


@registered
class VehicleSection(Section):
    """The whole vehicle's values: roll, cornering, rollover, understeer and
    (with both corner files) the anti geometry; ``notes`` say what was left
    out and why."""

    roll: Roll
    cornering: Cornering
    rollover: Rollover
    understeer: Understeer
    anti: AntiGeometry | None = None
    modes: Modes | None = None


@registered
class SizedAxle(Section):
    """The springs and bar that meet the targets on one axle (:mod:`suspkit.design.sizing`)."""

    roll_stiffness_target_Nm_per_rad: Quantity = spec("roll stiffness target")
    ride_rate_N_per_m: Quantity = spec()
    ride_frequency_hz: Quantity = spec()
    wheel_rate_N_per_m: Quantity = spec()
    spring_rate_N_per_m: Quantity = spec()
    roll_stiffness_springs_Nm_per_rad: Quantity = spec()
    roll_stiffness_arb_Nm_per_rad: Quantity = spec()
    arb_share: Quantity = spec()
    arb_twist_rate_Nm_per_rad: Quantity = spec()
    arb_diameter_mm: Quantity = spec("bar diameter", description="solid or with the file's wall")


@registered
class SizingTargets(Section):
    """The targets the sizing met."""

    roll_gradient_method: Quantity = spec()
    roll_gradient_deg_per_g: Quantity = spec()
    front_roll_stiffness_share: Quantity = spec()
    roll_stiffness_Nm_per_rad: Quantity = spec()


@registered
class Sizing:
    """Sizing for targets: per axle and the targets met."""

    front: SizedAxle
    rear: SizedAxle
    vehicle: SizingTargets

    def to_json(self) -> dict:
        return {"front": self.front.to_json(), "rear": self.rear.to_json(),
                "vehicle": self.vehicle.to_json()}


@registered
class VehicleDesign:
    """The design chain's result (:func:`suspkit.design.chain.design`):
    ``front`` / ``rear`` axles, the ``vehicle`` section, ``sizing`` when
    targets were given, ``notes`` in the order the steps wrote them, and the
    :class:`~suspkit.vehicle.Vehicle` it was computed from (``inputs``)."""

    name: str
    front: AxleDesign
    rear: AxleDesign
    vehicle: VehicleSection
    inputs: Vehicle
    sizing: Sizing | None = None
    notes: tuple[str, ...] = ()
    struts: StrutSetup | None = None     # the linearised hydro-pneumatic struts (None: springs)

    def axle(self, name: str) -> AxleDesign:
        """The axle ``"front"`` or ``"rear"``."""
        if name not in ("front", "rear"):
            raise KeyError(f"no axle {name!r} (one of front, rear)")
        return self.front if name == "front" else self.rear

    def to_json(self) -> dict:
        """Plain values per section, each with its ``sources`` map; the
        vehicle section also carries the ``notes``."""
        data = {"front": self.front.to_json(), "rear": self.rear.to_json(),
                "vehicle": self.vehicle.to_json()}
        if self.sizing is not None:
            data["sizing"] = self.sizing.to_json()
        data["vehicle"]["notes"] = list(self.notes)
        return data
