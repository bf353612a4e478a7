"""Parameters of the Abbassi, Ait-Amirat & Outbib 6-DOF heavy-vehicle model (seed 003),
from a vehicle file, and its two CG forms M1 / M2.

Spec: ``shared/spec/heavy-vehicle-6dof.md`` (sections 1.3, 3.4, 4, 7.2). SI. The
model works in SAE axes at the ground point below the whole-vehicle CG G (x forward,
y right, z down); the fields here are frame-free magnitudes except the signed
x offsets, + forward of G. Heights are above the ground.

- ``sprung_cg_x_m`` (x_s = -c_p) and ``unsprung_cg_x_m`` (x_u = +c_u) follow from
  the vehicle file (spec 7.2): x_u is the unsprung-mass-weighted axle position,
  x_s the sprung CG's; with the loader's consistent CG both satisfy
  ``M_s x_s + M_u x_u = 0`` and ``M_s h_p + M_u h_u = M h`` (A_c = 0, A_h = M h).
- Suspension constants are per axle (spec 3.4): K = 2 x wheel rate, B = 2 x wheel
  damping (the design chain's values), B_a = the axle's anti-roll-bar roll stiffness.
- Roll axis: seed 003's model rolls about the ground. An axle that names an axle file
  (docs/axles.md) puts its kinematic roll center at that file's height and steers in
  roll by its roll steer (:func:`suspkit.linkage.dependent.axle_roll_values` through
  the design chain); the sprung body then rolls about the line through the two roll
  centers (module :func:`inertia`). Every other axle keeps the seed's roll center at
  the ground and no roll steer, whatever its file's overrides say (as before).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from suspkit.dynamics.tire import N_MF, magic_formula_vector
from suspkit.errors import SuspkitInputError
from suspkit.heavy.tire import TRUCK_LOAD_RANGE_N, TRUCK_MAGIC_FORMULA, TRUCK_SOURCE
from suspkit.tire_coefficients import DYNAMICS_TIRE_KEYS
from suspkit.units import G_M_S2

FORMS = ("M1", "M2")
M2_READINGS = ("rigid", "literal")      # the spec's R2 (default) and R1


@dataclass(frozen=True)
class HeavyAxle:
    """One axle: per-axle suspension constants (N/m, N s/m, N m/rad), half gauge l (m),
    unsprung mass of the axle (kg: two wheels plus spindle/beam), tire loaded radius (m),
    Magic Formula coefficients, drive and brake shares; the kinematic roll center's
    height above the ground (m; 0: seed 003's roll axis at the ground) and the roll
    steer (road-wheel steer + left, ISO, per degree of ISO body roll, + = right side
    down; the axle's yaw relative to the body)."""

    stiffness_N_per_m: float
    damping_N_s_per_m: float
    arb_roll_stiffness_Nm_per_rad: float
    half_track_m: float
    unsprung_mass_kg: float
    tire_radius_m: float
    magic_formula: dict = field(default_factory=lambda: dict(TRUCK_MAGIC_FORMULA))
    magic_formula_source: str = TRUCK_SOURCE
    drive_share: float = 0.5
    brake_share: float = 0.5
    roll_center_height_m: float = 0.0
    roll_steer_deg_per_deg: float = 0.0


@dataclass(frozen=True)
class HeavyParams:
    """The whole vehicle (spec section 2 symbols in brackets). ``cg_to_front_axle_m`` a,
    ``cg_to_rear_axle_m`` b from G; ``cg_height_m`` h; ``sprung_cg_height_m`` h_p,
    ``unsprung_cg_height_m`` h_u; ``sprung_cg_x_m`` x_s, ``unsprung_cg_x_m`` x_u
    (+ forward of G); sprung inertias about G_s (I_xs, I_ys, I_zs) and the sprung
    product of inertia ``product_xz_kgm2`` (I_xzs, SAE axes); aero as
    ``k_ax = rho S_x c_ax / 2`` (kg/m) etc., its center of pressure height above the
    ground and distance ahead of G."""

    name: str
    sprung_mass_kg: float
    cg_to_front_axle_m: float
    cg_to_rear_axle_m: float
    cg_height_m: float
    sprung_cg_height_m: float
    unsprung_cg_height_m: float
    sprung_cg_x_m: float
    unsprung_cg_x_m: float
    roll_inertia_kgm2: float
    pitch_inertia_kgm2: float
    yaw_inertia_kgm2: float
    front: HeavyAxle
    rear: HeavyAxle
    product_xz_kgm2: float = 0.0
    drag_k_kg_per_m: float = 0.0
    side_force_k_kg_per_m: float = 0.0
    pressure_center_height_m: float | None = None     # None: at G's height h
    pressure_center_ahead_m: float = 0.0
    steering_ratio: float | None = None
    gravity_m_s2: float = G_M_S2
    meta: dict = field(default_factory=dict)

    @property
    def unsprung_mass_kg(self) -> float:
        return self.front.unsprung_mass_kg + self.rear.unsprung_mass_kg

    @property
    def total_mass_kg(self) -> float:
        return self.sprung_mass_kg + self.unsprung_mass_kg

    @property
    def wheelbase_m(self) -> float:
        return self.cg_to_front_axle_m + self.cg_to_rear_axle_m

    def consistency(self) -> tuple[float, float]:
        """(A_c = M_s x_s + M_u x_u in kg m, M h - (M_s h_p + M_u h_u) in kg m): both
        zero when G is the true combined CG (spec 1.3)."""
        ms, mu = self.sprung_mass_kg, self.unsprung_mass_kg
        return (ms * self.sprung_cg_x_m + mu * self.unsprung_cg_x_m,
                self.total_mass_kg * self.cg_height_m
                - (ms * self.sprung_cg_height_m + mu * self.unsprung_cg_height_m))


@dataclass(frozen=True)
class Inertia:
    """The model's inertia coefficients (spec eqs 5 and 8, section 4's table): roll,
    pitch, yaw inertias about the ground point below G / about G (kg m^2), A_h and A_c
    (kg m), the Euler coefficients A_yz, A_zx, A_xy (kg m^2), the product of inertia,
    the bounce-pitch coupling M_s x_s (kg m), the rolling mass and its height above
    the roll axis of the roll coupling and roll gravity, the bounce mass, the
    pitch-gravity moment per g (kg m) and the directly transferring mass x height per
    axle (kg m: the non-rolling mass at its height, plus the rolling mass's share on
    the axle at the axle's roll center); ``roll_axis_height_m``: the roll axis's
    height below the rolling mass's CG (0: the seed's, at the ground). ``ix_kgm2`` is
    the roll inertia about the roll axis (the Euler coefficients keep the seed's,
    about the ground point)."""

    ix_kgm2: float
    iy_kgm2: float
    iz_kgm2: float
    a_h_kgm: float
    a_c_kgm: float
    a_yz_kgm2: float
    a_zx_kgm2: float
    a_xy_kgm2: float
    i_xz_kgm2: float
    bounce_pitch_kgm: float
    roll_mass_kg: float
    roll_height_m: float
    bounce_mass_kg: float
    pitch_gravity_kgm: float
    direct_front_kgm: float
    direct_rear_kgm: float
    sprung_x_m: float
    roll_axis_height_m: float = 0.0


def inertia(params: HeavyParams, form: str = "M1", m2_reading: str = "rigid",
            pitch_gravity: str = "printed") -> Inertia:
    """The coefficients of ``form`` M1 (eq 5) or M2 (eqs 7-8, ``m2_reading`` "rigid" =
    the spec's R2, the whole mass rolls on the springs, or "literal" = R1, eq 9 as
    printed). ``pitch_gravity`` "printed" uses M_s g h (M2 rigid: M g h), "a_h" the
    consistent A_h g (spec 4e ambiguity).

    Roll centers above the ground (axle files): the roll axis is the line through the
    front and rear roll centers, h_ra its height below the rolling mass's CG (the
    sprung CG for M1 and the M2 literal reading's rolling mass, G for M2 rigid); the
    rolling mass's height over it is its height less h_ra (roll coupling, roll gravity,
    the roll inertia), and each axle's share of the rolling mass (the CG's split by
    the axles) transfers its load at the axle's roll-center height directly, the
    geometric load transfer (Milliken eq 18.x, the design chain's
    :mod:`suspkit.design.load_transfer`). With both heights 0 every coefficient is the
    seed's, bit for bit."""
    if form not in FORMS:
        raise SuspkitInputError(f"unknown form {form!r} (one of {', '.join(FORMS)})", key="form")
    if m2_reading not in M2_READINGS:
        raise SuspkitInputError(f"unknown M2 reading {m2_reading!r} (one of "
                                f"{', '.join(M2_READINGS)})", key="m2_reading")
    if pitch_gravity not in ("printed", "a_h"):
        raise SuspkitInputError(f"unknown pitch gravity {pitch_gravity!r} (printed, a_h)",
                                key="pitch_gravity")
    p = params
    ms, mu, m = p.sprung_mass_kg, p.unsprung_mass_kg, p.total_mass_kg
    ixs, iys, izs = p.roll_inertia_kgm2, p.pitch_inertia_kgm2, p.yaw_inertia_kgm2
    h, hp, hu = p.cg_height_m, p.sprung_cg_height_m, p.unsprung_cg_height_m
    xs, xu = p.sprung_cg_x_m, p.unsprung_cg_x_m
    hu_front = hu_rear = hu
    if form == "M1":
        ix = ixs + ms * hp**2
        iy = iys + ms * (hp**2 + xs**2) + mu * (hu**2 + xu**2)
        iz = izs + ms * xs**2 + mu * xu**2
        a_h = ms * hp + mu * hu
        a_c = ms * xs + mu * xu
        a_yz, a_zx, a_xy = iys - izs, izs - ixs, ixs - iys
        roll_mass, roll_h, bounce_mass, x_s = ms, hp, ms, xs
        pitch_g = ms * h
    else:
        ix, iy, iz = ixs + m * h**2, iys + m * h**2, izs
        a_h, a_c = m * h, 0.0
        a_yz, a_zx, a_xy = iy - iz, iz - ix, ix - iy
        x_s = 0.0
        if m2_reading == "rigid":
            roll_mass, roll_h, bounce_mass, pitch_g = m, h, m, m * h
            hu_front = hu_rear = 0.0          # the whole mass rolls: no direct transfer
        else:
            roll_mass, roll_h, bounce_mass, pitch_g = ms, h, ms, ms * h
            hu_front = hu_rear = h
    if pitch_gravity == "a_h":
        pitch_g = a_h
    # the roll axis below the rolling mass's CG (behind the front axle by a_roll)
    length = p.cg_to_front_axle_m + p.cg_to_rear_axle_m
    a_roll = p.cg_to_front_axle_m - (xs if form == "M1" or m2_reading == "literal" else 0.0)
    share_front, share_rear = (length - a_roll) / length, a_roll / length
    h_rf, h_rr = p.front.roll_center_height_m, p.rear.roll_center_height_m
    h_ra = h_rf * share_front + h_rr * share_rear
    ix_mass, ix_h = (ms, hp) if form == "M1" else (m, h)
    ix = ixs + ix_mass * (ix_h - h_ra)**2          # the roll inertia about the roll axis
    return Inertia(ix, iy, iz, a_h, a_c, a_yz, a_zx, a_xy, p.product_xz_kgm2, ms * x_s,
                   roll_mass, roll_h - h_ra, bounce_mass, pitch_g,
                   p.front.unsprung_mass_kg * hu_front + roll_mass * share_front * h_rf,
                   p.rear.unsprung_mass_kg * hu_rear + roll_mass * share_rear * h_rr, x_s,
                   h_ra)


# ---- packed layout (read by the compiled model) ----------------------------------------
(G, M, MS, A, B, H, IX, IY, IZ, AH, AC, AYZ, AZX, AXY, IXZ, MSXS, ROLL_M, ROLL_H, BOUNCE_M,
 PITCH_G, XREF, KAX, KAY, CP_H, CP_X, STEER_RATIO, SPEED_HOLD_MASS, Z_ST, PHI_ST,
 CP_ROLL_H) = range(30)
_BODY_SIZE = 30
# ROLL_STEER: SAE road-wheel steer (+ right) per rad of SAE roll (+ right side down)
(K, C, KARB, L, MU_AXLE, DIRECT, R, DRIVE, BRAKE, FZ0_WHEEL, ROLL_STEER) = range(11)
MF = 11
AXLE_SIZE = MF + N_MF
FRONT = _BODY_SIZE
REAR = FRONT + AXLE_SIZE
N_PARAMS = REAR + AXLE_SIZE


def trim(p: np.ndarray, pitch_moment_Nm: float = 0.0) -> tuple[float, float]:
    """(z m, phi rad) of equilibrium from the spring-free datum (spec 3.3) of a packed
    vector (the suspension, mass and gravity entries): the 2x2 system with the sprung
    weight's static nose-up moment -M_s g x_s (M_s g c_p) plus ``pitch_moment_Nm``
    (SAE, + nose up; e.g. the drag's at the center of pressure)."""
    g, a, b = p[G], p[A], p[B]
    kf, kr = p[FRONT + K], p[REAR + K]
    mat = np.array([[kf + kr, -(a * kf - b * kr)],
                    [-(a * kf - b * kr), a * a * kf + b * b * kr - p[PITCH_G] * g]])
    rhs = np.array([p[BOUNCE_M] * g, -p[MSXS] * g + pitch_moment_Nm])
    z, phi = np.linalg.solve(mat, rhs)
    return float(z), float(phi)


def pack(params: HeavyParams, form: str = "M1", m2_reading: str = "rigid",
         pitch_gravity: str = "printed", slip_reference: str = "G") -> np.ndarray:
    """The (N_PARAMS,) vector the compiled model reads. ``slip_reference`` "G" (spec
    default, a' = a, b' = b) or "printed" (x_ref = x_s + x_u, M1 only: eq 3 as printed)."""
    if slip_reference not in ("G", "printed"):
        raise SuspkitInputError(f"unknown slip reference {slip_reference!r} (G, printed)",
                                key="slip_reference")
    _check(params)
    inert = inertia(params, form, m2_reading, pitch_gravity)
    p = np.zeros(N_PARAMS)
    q = params
    p[G], p[M], p[MS] = q.gravity_m_s2, q.total_mass_kg, q.sprung_mass_kg
    p[A], p[B], p[H] = q.cg_to_front_axle_m, q.cg_to_rear_axle_m, q.cg_height_m
    p[IX], p[IY], p[IZ] = inert.ix_kgm2, inert.iy_kgm2, inert.iz_kgm2
    p[AH], p[AC] = inert.a_h_kgm, inert.a_c_kgm
    p[AYZ], p[AZX], p[AXY], p[IXZ] = (inert.a_yz_kgm2, inert.a_zx_kgm2, inert.a_xy_kgm2,
                                      inert.i_xz_kgm2)
    p[MSXS] = inert.bounce_pitch_kgm
    p[ROLL_M], p[ROLL_H], p[BOUNCE_M] = inert.roll_mass_kg, inert.roll_height_m, \
        inert.bounce_mass_kg
    p[PITCH_G] = inert.pitch_gravity_kgm
    p[XREF] = (q.sprung_cg_x_m + q.unsprung_cg_x_m
               if slip_reference == "printed" and form == "M1" else 0.0)
    p[KAX], p[KAY] = q.drag_k_kg_per_m, q.side_force_k_kg_per_m
    p[CP_H] = q.cg_height_m if q.pressure_center_height_m is None else q.pressure_center_height_m
    p[CP_ROLL_H] = p[CP_H] - inert.roll_axis_height_m       # the aero roll arm, roll axis
    p[CP_X] = q.pressure_center_ahead_m
    p[STEER_RATIO] = np.nan if q.steering_ratio is None else q.steering_ratio
    p[SPEED_HOLD_MASS] = q.total_mass_kg
    length = q.wheelbase_m
    for base, axle, arm, direct in ((FRONT, q.front, q.cg_to_rear_axle_m, inert.direct_front_kgm),
                                    (REAR, q.rear, q.cg_to_front_axle_m, inert.direct_rear_kgm)):
        p[base + K] = axle.stiffness_N_per_m
        p[base + C] = axle.damping_N_s_per_m
        p[base + KARB] = axle.arb_roll_stiffness_Nm_per_rad
        p[base + L] = axle.half_track_m
        p[base + MU_AXLE] = axle.unsprung_mass_kg
        p[base + DIRECT] = direct
        p[base + R] = axle.tire_radius_m
        p[base + DRIVE] = axle.drive_share
        p[base + BRAKE] = axle.brake_share
        p[base + ROLL_STEER] = -axle.roll_steer_deg_per_deg     # ISO deg/deg -> SAE
        p[base + FZ0_WHEEL] = q.total_mass_kg * q.gravity_m_s2 * arm / (2.0 * length)
        p[base + MF:base + MF + N_MF] = magic_formula_vector(
            axle.magic_formula, source=q.name, key="magic_formula")
    p[Z_ST], p[PHI_ST] = trim(p)
    return p


def _check(params: HeavyParams) -> None:
    for obj in (params, params.front, params.rear):
        for name, value in obj.__dict__.items():
            if isinstance(value, bool) or not isinstance(value, int | float):
                continue
            if not math.isfinite(value):
                raise SuspkitInputError(f"{name} must be finite", source=params.name, key=name)
    for name in ("sprung_mass_kg", "cg_to_front_axle_m", "cg_to_rear_axle_m", "cg_height_m",
                 "sprung_cg_height_m", "roll_inertia_kgm2", "pitch_inertia_kgm2",
                 "yaw_inertia_kgm2"):
        if getattr(params, name) <= 0.0:
            raise SuspkitInputError(f"{name} must be > 0", source=params.name, key=name)
    for axle in (params.front, params.rear):
        for name in ("stiffness_N_per_m", "half_track_m", "unsprung_mass_kg", "tire_radius_m"):
            if getattr(axle, name) <= 0.0:
                raise SuspkitInputError(f"{name} must be > 0", source=params.name, key=name)


# What a solid axle without a corner file is in this model (file units): roll axis at
# the ground, wheels upright on the road and unsteered in roll, the rate at the wheel.
SOLID_AXLE = {"roll_center_height_mm": 0.0, "roll_camber_deg_per_deg": 0.0,
              "roll_steer_deg_per_deg": 0.0, "motion_ratio": 1.0}


def solid_axle_defaults(vehicle):
    """``vehicle`` with :data:`SOLID_AXLE` for the kinematic values an axle without a
    corner file or an axle file leaves out (a truck file needs only its tracks); the
    file's win. An axle that names an axle file takes them from it (the design chain's
    :func:`suspkit.design.kinematics.axle_kinematics`)."""
    extra = {}
    for name in ("front", "rear"):
        axle = vehicle.axle(name)
        if axle.corner is None and axle.axle_file is None:
            extra[name] = {k: v for k, v in SOLID_AXLE.items() if k not in axle.overrides
                           and not (k == "motion_ratio" and axle.spring_rate_N_per_m)}
    return vehicle.with_overrides(**extra) if extra else vehicle


def heavy_params_from_vehicle(vehicle) -> HeavyParams:
    """:class:`HeavyParams` of a :class:`suspkit.vehicle.Vehicle` (spec 7.2): masses,
    CGs and inertias from ``[mass]`` (h_u: ``unsprung_cg_height_mm`` or the wheel
    centers), per-axle rates, damping and bars from the design chain, the tire set
    from ``[axle.tire.magic_formula]`` over :data:`TRUCK_MAGIC_FORMULA`, aero from
    ``[aero]``."""
    from suspkit.dynamics.vehicle_params import require_inertias
    from suspkit.vehicle_design import design

    require_inertias(vehicle, "the heavy-vehicle model")
    vehicle = solid_axle_defaults(vehicle)
    result = design(vehicle, size=False)
    mass = vehicle.mass
    a = mass.cg_to_front_axle_m
    b = vehicle.wheelbase_m - a
    notes = []

    def axle(name: str) -> HeavyAxle:
        ax = vehicle.axle(name)
        springs = result.axle(name).springs
        table = {k: v for k, v in (ax.tire.magic_formula or {}).items()
                 if k not in DYNAMICS_TIRE_KEYS}
        damping = springs.wheel_damping_N_s_per_m.value
        if damping is None:
            notes.append(f"{name}: no damping in the file, the model runs undamped")
        unsprung = mass.unsprung_front_kg if name == "front" else mass.unsprung_rear_kg
        # an axle file's roll center and roll steer (the design's, from
        # suspkit.linkage.dependent.axle_roll_values); else the seed's ground roll axis
        kin = result.axle(name).kinematics
        rolls = ({"roll_center_height_m": kin.roll_center_height_m,
                  "roll_steer_deg_per_deg": kin.roll_steer_deg_per_deg}
                 if ax.axle_file is not None else {})
        return HeavyAxle(
            stiffness_N_per_m=2.0 * springs.wheel_rate_N_per_m.value,
            damping_N_s_per_m=2.0 * (damping or 0.0),
            arb_roll_stiffness_Nm_per_rad=springs.roll_stiffness_arb_Nm_per_rad.value or 0.0,
            half_track_m=0.5 * springs.track_mm.value * 1e-3,
            unsprung_mass_kg=2.0 * unsprung, tire_radius_m=ax.tire.radius_m,
            magic_formula={**TRUCK_MAGIC_FORMULA, **table},
            magic_formula_source=(f"vehicle file [{name}.tire.magic_formula] over "
                                  if table else "") + TRUCK_SOURCE,
            drive_share=ax.drive_share, brake_share=ax.brake_share, **rolls)

    front, rear = axle("front"), axle("rear")
    mu = front.unsprung_mass_kg + rear.unsprung_mass_kg
    x_u = (front.unsprung_mass_kg * a - rear.unsprung_mass_kg * b) / mu
    x_s = a - mass.sprung_cg_to_front_axle_m
    aero = vehicle.aero
    k = {}
    if aero is not None:
        half_rho = 0.5 * aero.air_density_kg_m3
        k = {"drag_k_kg_per_m": half_rho * aero.frontal_area_m2 * aero.drag_coefficient,
             "side_force_k_kg_per_m": half_rho * aero.side_area_m2 * aero.side_force_coefficient,
             "pressure_center_height_m": aero.center_of_pressure_height_m,
             "pressure_center_ahead_m": aero.center_of_pressure_ahead_of_cg_m}
    else:
        notes.append("no [aero] table: no drag and no crosswind force")
    params = HeavyParams(
        name=vehicle.name, sprung_mass_kg=mass.sprung_kg, cg_to_front_axle_m=a,
        cg_to_rear_axle_m=b, cg_height_m=mass.cg_height_m,
        sprung_cg_height_m=mass.sprung_cg_height_m,
        unsprung_cg_height_m=mass.unsprung_cg_height_m, sprung_cg_x_m=x_s, unsprung_cg_x_m=x_u,
        roll_inertia_kgm2=mass.roll_inertia_kgm2, pitch_inertia_kgm2=mass.pitch_inertia_kgm2,
        yaw_inertia_kgm2=mass.yaw_inertia_kgm2, front=front, rear=rear,
        steering_ratio=vehicle.steering_ratio, **k,
        meta={"source": vehicle.source, "notes": notes,
              "tire_source": {"front": front.magic_formula_source,
                              "rear": rear.magic_formula_source}})
    outside = tire_data_warning(params, vehicle.source)
    if outside is not None:
        notes.append(outside.message)
        params.meta["warnings"] = [outside]
    a_c, a_h_gap = params.consistency()
    if abs(a_c) > 1e-6 * params.total_mass_kg or abs(a_h_gap) > 1e-6 * params.total_mass_kg:
        notes.append(f"inconsistent CG geometry: A_c = {a_c:.4g} kg m, "
                     f"M h - (M_s h_p + M_u h_u) = {a_h_gap:.4g} kg m")
    return params


def tire_data_warning(params: HeavyParams, source: str):
    """One :class:`suspkit.plausibility.PlausibilityWarning` when an axle runs the
    shipped truck tire set (no ``[axle.tire.magic_formula]`` of its own) at a static
    wheel load outside the loads its data covers (:data:`TRUCK_LOAD_RANGE_N`); None
    when every such axle is inside."""
    from suspkit.plausibility import PlausibilityWarning

    low, high = TRUCK_LOAD_RANGE_N
    weight = params.total_mass_kg * G_M_S2 / params.wheelbase_m
    loads = {"front": 0.5 * weight * params.cg_to_rear_axle_m,
             "rear": 0.5 * weight * params.cg_to_front_axle_m}
    out = [name for name in ("front", "rear")
           if getattr(params, name).magic_formula_source == TRUCK_SOURCE
           and not low <= loads[name] <= high]
    if not out:
        return None
    at = ", ".join(f"{name} {loads[name] / 1e3:.3g} kN" for name in out)
    return PlausibilityWarning(
        source, f"{out[0]}.tire.magic_formula",
        f"the heavy model's truck tire set (data {low / 1e3:g}-{high / 1e3:g} kN per wheel) "
        f"runs outside its data at static wheel loads of {at}; give the axle's own "
        f"[{out[0]}.tire.magic_formula] for a vehicle of this weight")
