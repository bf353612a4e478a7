"""Build the 14-DOF parameters from a vehicle's design (one road from the
vehicle file to the model).

Nothing is typed in twice and nothing is read past the design: wheel rates
(spring rate x MR^2), wheel damping, anti-roll-bar roll stiffness, tracks and
roll-center heights are the :class:`~suspkit.design.results.VehicleDesign`'s
values (:func:`suspkit.design.chain.design`, itself fed by the solved corner
kinematics or the file's overrides); masses, CG, inertias and tires are its
``inputs``. The kinematics tables (``--kinematics-table``) are the corners'
bump sweeps with their roll-center curve passing through the design's
roll-center height, so a file's ``roll_center_height_mm`` reaches them too.
Dynamics-only keys live in ``[axle.tire.magic_formula]`` (docs/dynamics.md):
upper-case MF 5.2 coefficients, plus ``unloaded_radius_mm`` (default: the
loaded radius plus the static tire deflection) and ``relaxation_length_mm``; the
axle's travel stops (``bump_stop_travel_mm`` ...) are the axle table's.
Without ``PKY1`` in the table and with ``cornering_stiffness_N_per_deg`` in
``[axle.tire]``, PKY1 is set so that the MF cornering stiffness at the static
wheel load equals the file's.
"""

from __future__ import annotations

import numpy as np

from suspkit.design.results import VehicleDesign
from suspkit.dynamics.params import AxleParams, VehicleParams
from suspkit.errors import SuspkitInputError
from suspkit.fields import FILE
from suspkit.tire_coefficients import (
    DEFAULT_MAGIC_FORMULA,
    DEFAULT_SOURCE,
    DYNAMICS_TIRE_KEYS,
)
from suspkit.units import G_M_S2, M_PER_MM

SWEEP_TRAVEL_MM = np.linspace(-80.0, 80.0, 33)


def require_inertias(vehicle, model: str = "the dynamics model") -> None:
    """A dynamics model needs ``[mass]`` roll, pitch and yaw inertias: an error naming
    the first missing one."""
    for key in ("roll_inertia_kgm2", "pitch_inertia_kgm2", "yaw_inertia_kgm2"):
        if getattr(vehicle.mass, key) is None:
            raise SuspkitInputError(f"{model} needs the sprung mass's inertias",
                                    source=vehicle.source, key=f"mass.{key}")


def params_from_vehicle(vehicle) -> VehicleParams:
    """:class:`VehicleParams` of a :class:`suspkit.vehicle.Vehicle`: its design
    as built (sizing targets do not apply), then :func:`params_from_design`."""
    from suspkit.vehicle_design import design

    require_inertias(vehicle)          # before the design: the first thing missing
    return params_from_design(design(vehicle, size=False))


def params_from_design(result: VehicleDesign) -> VehicleParams:
    """:class:`VehicleParams` of a vehicle's design (see module doc)."""
    vehicle = result.inputs
    require_inertias(vehicle)
    mass = vehicle.mass
    a = mass.sprung_cg_to_front_axle_m
    b = vehicle.wheelbase_m - a
    notes = []
    sprung_weight = mass.sprung_kg * G_M_S2
    corner_sprung_N = {"front": sprung_weight * b / vehicle.wheelbase_m / 2,
                       "rear": sprung_weight * a / vehicle.wheelbase_m / 2}

    def axle_params(name: str) -> AxleParams:
        axle = vehicle.axle(name)
        springs = result.axle(name).springs
        unsprung = mass.unsprung_front_kg if name == "front" else mass.unsprung_rear_kg
        table = dict(axle.tire.magic_formula or {})
        # checked when the file was read (suspkit.tire_coefficients)
        extra = {k: table.pop(k) for k in list(table) if k in DYNAMICS_TIRE_KEYS}
        wheel_load = corner_sprung_N[name] + unsprung * G_M_S2
        k_t = axle.tire.vertical_rate_N_per_m
        if "unloaded_radius_mm" in extra:
            free_radius = extra["unloaded_radius_mm"] * 1e-3
        else:
            free_radius = axle.tire.radius_m + wheel_load / k_t
            notes.append(f"{name}: unloaded tire radius = loaded radius + static deflection")
        source = DEFAULT_SOURCE if not table else f"vehicle file [{name}.tire.magic_formula]"
        cornering = axle.tire.cornering_stiffness_N_per_rad
        if "PKY1" not in table and cornering is not None:
            table["PKY1"] = -cornering / wheel_load
            source += f"; PKY1 from cornering_stiffness_N_per_deg at {wheel_load:.0f} N"
        spin = mass.wheel_spin_inertia_kgm2
        if spin is None:
            spin = 0.5 * unsprung * free_radius ** 2
            notes.append(f"{name}: wheel spin inertia estimated as a disc of the unsprung mass")
        return AxleParams(
            track_m=springs.track_mm.value * M_PER_MM,
            wheel_rate_N_per_m=springs.wheel_rate_N_per_m.value,
            wheel_damping_N_s_per_m=springs.wheel_damping_N_s_per_m.value,
            unsprung_mass_kg=unsprung,
            tire_rate_N_per_m=k_t,
            tire_free_radius_m=free_radius,
            roll_center_height_m=springs.roll_center_height_mm.value * M_PER_MM,
            wheel_inertia_kgm2=spin,
            arb_roll_stiffness_Nm_per_rad=springs.roll_stiffness_arb_Nm_per_rad.value or 0.0,
            relaxation_length_m=extra.get("relaxation_length_mm", 0.0) * M_PER_MM,
            magic_formula={**DEFAULT_MAGIC_FORMULA, **table},
            magic_formula_source=source,
            drive_share=axle.drive_share, brake_share=axle.brake_share,
            compliance_steer_rad_per_N=_compliance_steer_rad_per_N(
                axle, result.vehicle.understeer.compliance_steer[0 if name == "front" else 1]),
            **_stops(axle.stops))

    front, rear = axle_params("front"), axle_params("rear")
    return VehicleParams(
        name=vehicle.name, sprung_mass_kg=mass.sprung_kg,
        roll_inertia_kgm2=mass.roll_inertia_kgm2, pitch_inertia_kgm2=mass.pitch_inertia_kgm2,
        yaw_inertia_kgm2=mass.yaw_inertia_kgm2, cg_to_front_axle_m=a, cg_to_rear_axle_m=b,
        sprung_cg_height_m=mass.sprung_cg_height_m, front=front, rear=rear,
        steering_ratio=vehicle.steering_ratio, struts=result.struts,
        meta={"source": vehicle.source, "notes": notes,
              "tire_source": {"front": front.magic_formula_source,
                              "rear": rear.magic_formula_source}})


def _compliance_steer_rad_per_N(axle, compliance) -> float:
    """An axle's lateral-force compliance steer per wheel (rad/N, ISO: steer + left per
    N of Fy + left) from the design's :class:`suspkit.loads.steer.ComplianceSteer`
    (the file's ``compliance_steer_deg_per_kN`` / ``_deg_per_kNm``, else the corner's
    [bushings]; None: 0), the aligning moment taken as -pneumatic trail x Fy, the
    trail the file tire's aligning over cornering stiffness."""
    if compliance is None:
        return 0.0
    tire = axle.tire
    trail = 0.0
    if tire.cornering_stiffness_N_per_rad:
        trail = (tire.aligning_stiffness_Nm_per_rad or 0.0) / tire.cornering_stiffness_N_per_rad
    return float(np.radians(compliance.wheel_deg_per_N(trail)))


def _stops(stops: dict[str, float]) -> dict[str, float]:
    """The :class:`AxleParams` travel-stop fields of an axle's file keys (file units;
    absent keys keep the model's defaults)."""
    return {key[:-3] + "_m" if key.endswith("_mm") else key:
            value * M_PER_MM if key.endswith("_mm") else value for key, value in stops.items()}


def kinematics_tables(result: VehicleDesign, travel_mm: np.ndarray = SWEEP_TRAVEL_MM
                      ) -> np.ndarray:
    """(2, 4, K) bump tables [axle][travel m, camber change rad, toe change rad,
    RC height m] from :func:`suspkit.sweep.bump_sweep` of each axle's corner (left
    wheel, interface.md signs), for ``ModelOptions(kinematics_table=True)``. Where
    the vehicle file sets the roll-center height, the swept curve is moved to
    pass through it at design (its shape stays the corner's).

    An axle that names an axle file (a dependent axle) has no corner sweep here:
    until a bump sweep of dependent axles is available, its table is the one its
    design values give (:func:`suspkit.linkage.dependent.axle_roll_values`, through
    the design): no camber and no toe change in bump (a symmetric rigid beam in
    equal travel neither cambers nor yaws) and the roll center flat at its design
    height (its migration over travel is not known from design values). A beam's
    roll steer and its camber to the body in roll are motions of both wheels
    together, which these per-wheel tables cannot hold."""
    from suspkit.sweep import bump_sweep

    vehicle = result.inputs
    tables = np.empty((2, 4, travel_mm.size))
    for k, name in enumerate(("front", "rear")):
        corner = vehicle.axle(name).corner
        if corner is None and vehicle.axle(name).axle_file is not None:
            tables[k, 0] = travel_mm * M_PER_MM
            tables[k, 1:3] = 0.0
            tables[k, 3] = result.axle(name).kinematics.roll_center_height_m
            continue
        if corner is None:
            raise SuspkitInputError("the kinematics-table option needs a corner file",
                                    source=vehicle.source, key=f"{name}.corner")
        sweep = bump_sweep(corner, travel_mm=travel_mm)
        at_design = {c: float(np.interp(0.0, sweep["travel_mm"], sweep[c]))
                     for c in ("camber_deg", "toe_deg", "roll_center_height_mm")}
        tables[k, 0] = sweep["travel_mm"] * M_PER_MM
        tables[k, 1] = np.radians(sweep["camber_deg"] - at_design["camber_deg"])
        tables[k, 2] = np.radians(sweep["toe_deg"] - at_design["toe_deg"])
        tables[k, 3] = sweep["roll_center_height_mm"] * M_PER_MM
        kin = result.axle(name).kinematics
        if kin.source["roll_center_height_m"] == FILE:
            tables[k, 3] += kin.roll_center_height_m \
                - at_design["roll_center_height_mm"] * M_PER_MM
        if not np.all(np.isfinite(tables[k])):
            raise SuspkitInputError("bump sweep has no roll center over the travel range",
                                    source=vehicle.source, key=f"{name}.corner")
    return tables
