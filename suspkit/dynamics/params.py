"""14-DOF model parameters in SI, with an optional batch dimension.

Every numeric field may be a float or an array of shape (N,): :func:`pack`
broadcasts them into one (N, N_PARAMS) matrix, the layout the compiled model
reads (index constants below). Frame and signs as ``interface.md``: x forward,
y left, z up; heights above the ground at design ride height.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace

import numpy as np

from suspkit.dynamics.tire import DEFAULT_MAGIC_FORMULA, DEFAULT_SOURCE, N_MF, magic_formula_vector
from suspkit.errors import SuspkitInputError
from suspkit.struts.network import BLOCK_SIZE as STRUT_BLOCK_SIZE
from suspkit.struts.network import pack_struts
from suspkit.struts.suspension import StrutSetup
from suspkit.units import G_M_S2


@dataclass(frozen=True)
class AxleParams:
    """One axle (values per wheel unless named roll stiffness).

    ``tire_free_radius_m`` is the unloaded radius r_o (the static loaded radius
    follows from the tire rate); ``roll_center_height_m`` is above the ground at
    design and moves with the body (seed 000); ``wheel_rate_N_per_m`` acts along
    body z at the wheel (spring rate x MR^2); ``arb_roll_stiffness_Nm_per_rad`` is
    the bar's roll stiffness at the wheels; ``relaxation_length_m`` 0 means
    instantaneous tire forces (the paper).

    Travel stops (docs/dynamics.md): ``bump_stop_travel_m`` / ``droop_stop_travel_m``
    are the wheel travels from static (> 0, bump = wheel towards the body) at which
    the bump / droop stop engages (None: no stop, the paper's model); beyond it the
    stop pushes the wheel back
    with ``F = k e (1 + (e / STOP_CUBIC_TRAVEL_M)^2)``, ``e`` the penetration (m),
    ``k`` = ``bump_stop_rate_N_per_m`` / ``droop_stop_rate_N_per_m`` (None:
    ``STOP_RATE_FACTOR`` x the wheel rate),
    acting between body corner and wheel like the spring. Zero force inside.

    ``compliance_steer_rad_per_N``: lateral-force compliance steer of each wheel, ISO
    (the road-wheel angle, + = left, grows by this times the tire's lateral force,
    + = left; negative at the front understeers), solved with the tire force."""

    track_m: float
    wheel_rate_N_per_m: float
    wheel_damping_N_s_per_m: float
    unsprung_mass_kg: float
    tire_rate_N_per_m: float
    tire_free_radius_m: float
    roll_center_height_m: float
    wheel_inertia_kgm2: float = 1.0
    arb_roll_stiffness_Nm_per_rad: float = 0.0
    relaxation_length_m: float = 0.0
    magic_formula: dict = field(default_factory=lambda: dict(DEFAULT_MAGIC_FORMULA))
    magic_formula_source: str = DEFAULT_SOURCE
    drive_share: float = 0.5
    brake_share: float = 0.5
    bump_stop_travel_m: float | None = None
    droop_stop_travel_m: float | None = None
    bump_stop_rate_N_per_m: float | None = None
    droop_stop_rate_N_per_m: float | None = None
    compliance_steer_rad_per_N: float = 0.0


@dataclass(frozen=True)
class VehicleParams:
    """Sprung mass, its CG (``cg_to_front_axle_m`` = a, ``cg_to_rear_axle_m`` = b,
    ``sprung_cg_height_m`` = h above ground), principal inertias about the sprung
    CG, both axles, and the steering ratio (hand-wheel / road-wheel angle; None when
    unknown, then only road-wheel steer inputs are accepted)."""

    name: str
    sprung_mass_kg: float
    roll_inertia_kgm2: float
    pitch_inertia_kgm2: float
    yaw_inertia_kgm2: float
    cg_to_front_axle_m: float
    cg_to_rear_axle_m: float
    sprung_cg_height_m: float
    front: AxleParams
    rear: AxleParams
    steering_ratio: float | None = 16.0
    gravity_m_s2: float = G_M_S2
    meta: dict = field(default_factory=dict)
    struts: StrutSetup | None = None      # hydro-pneumatic struts replace springs and dampers

    @property
    def wheelbase_m(self):
        return np.add(self.cg_to_front_axle_m, self.cg_to_rear_axle_m)

    @property
    def total_mass_kg(self):
        return self.sprung_mass_kg + 2 * (np.asarray(self.front.unsprung_mass_kg)
                                          + np.asarray(self.rear.unsprung_mass_kg))

    def with_values(self, front: dict | None = None, rear: dict | None = None,
                    **body) -> VehicleParams:
        """A copy with fields replaced (floats or (N,) arrays for a batch)."""
        return replace(self, front=replace(self.front, **(front or {})),
                       rear=replace(self.rear, **(rear or {})), **body)


# ---- packed layout -------------------------------------------------------------------
_BODY = ("G", "M", "JX", "JY", "JZ", "A", "B", "H", "STEER_RATIO")
G, M, JX, JY, JZ, A, B, H, STEER_RATIO = range(len(_BODY))
_AXLE = ("TRACK", "KS", "BS", "KARB", "MU", "KT", "R0", "HRC", "JW", "RELAX",
         "FPRE", "XTI", "LSI", "DRIVE", "BRAKE", "ZBUMP", "ZDROOP", "KBUMP", "KDROOP",
         "CSTEER")
(TRACK, KS, BS, KARB, MU, KT, R0, HRC, JW, RELAX, FPRE, XTI, LSI, DRIVE, BRAKE, ZBUMP, ZDROOP,
 KBUMP, KDROOP, CSTEER) = range(len(_AXLE))
STOP_RATE_FACTOR = 10.0       # default stop rate: this many times the wheel rate
STOP_CUBIC_TRAVEL_M = 0.010   # m: the stop's cubic term equals its linear one this deep
MF = len(_AXLE)                     # offset of the Magic Formula block in an axle block
AXLE_SIZE = MF + N_MF
FRONT = len(_BODY)                  # offset of the front axle block
REAR = FRONT + AXLE_SIZE
STRUTS = REAR + AXLE_SIZE          # hydro-pneumatic strut block (zeros: springs)
N_PARAMS = STRUTS + STRUT_BLOCK_SIZE

_AXLE_FIELDS = {
    TRACK: "track_m", KS: "wheel_rate_N_per_m", BS: "wheel_damping_N_s_per_m",
    KARB: "arb_roll_stiffness_Nm_per_rad", MU: "unsprung_mass_kg", KT: "tire_rate_N_per_m",
    R0: "tire_free_radius_m", HRC: "roll_center_height_m", JW: "wheel_inertia_kgm2",
    RELAX: "relaxation_length_m", DRIVE: "drive_share", BRAKE: "brake_share",
    CSTEER: "compliance_steer_rad_per_N",
}
# (packed travel, packed rate, travel field, rate field) of the two travel stops
_STOPS = ((ZBUMP, KBUMP, "bump_stop_travel_m", "bump_stop_rate_N_per_m"),
          (ZDROOP, KDROOP, "droop_stop_travel_m", "droop_stop_rate_N_per_m"))
_BODY_FIELDS = {
    G: "gravity_m_s2", M: "sprung_mass_kg", JX: "roll_inertia_kgm2", JY: "pitch_inertia_kgm2",
    JZ: "yaw_inertia_kgm2", A: "cg_to_front_axle_m", B: "cg_to_rear_axle_m",
    H: "sprung_cg_height_m", STEER_RATIO: "steering_ratio",
}
_POSITIVE = ("sprung_mass_kg", "roll_inertia_kgm2", "pitch_inertia_kgm2", "yaw_inertia_kgm2",
             "cg_to_front_axle_m", "cg_to_rear_axle_m", "sprung_cg_height_m", "steering_ratio",
             "track_m", "wheel_rate_N_per_m", "unsprung_mass_kg", "tire_rate_N_per_m",
             "tire_free_radius_m", "wheel_inertia_kgm2", "bump_stop_travel_m",
             "droop_stop_travel_m", "bump_stop_rate_N_per_m", "droop_stop_rate_N_per_m")


def batch_size(params: VehicleParams) -> int:
    """N of the batch (1 when every field is a scalar)."""
    sizes = {np.size(getattr(obj, f.name)) for obj in (params, params.front, params.rear)
             for f in fields(obj) if isinstance(getattr(obj, f.name), np.ndarray)}
    sizes.discard(1)
    if len(sizes) > 1:
        raise SuspkitInputError(f"batch fields have different lengths {sorted(sizes)}",
                                source=_source(params))
    return sizes.pop() if sizes else 1


def pack(params: VehicleParams) -> np.ndarray:
    """The (N, N_PARAMS) matrix the compiled model reads, with the static preloads
    (spring force, tire compression, strut length at rest) filled in."""
    n = batch_size(params)
    p = np.zeros((n, N_PARAMS))
    for index, name in _BODY_FIELDS.items():
        if name == "steering_ratio" and params.steering_ratio is None:
            p[:, index] = np.nan           # no ratio: hand-wheel signal NaN
            continue
        p[:, index] = _checked(params, params, name)
    for base, axle in ((FRONT, params.front), (REAR, params.rear)):
        for index, name in _AXLE_FIELDS.items():
            p[:, base + index] = _checked(params, axle, name)
        _pack_stops(params, axle, p[:, base:base + MF])
        p[:, base + MF:base + MF + N_MF] = magic_formula_vector(
            axle.magic_formula, source=_source(params), key="magic_formula")
    length = p[:, A] + p[:, B]
    for base, arm in ((FRONT, p[:, B]), (REAR, p[:, A])):
        p[:, base + FPRE] = p[:, M] * p[:, G] * arm / (2.0 * length)
        p[:, base + XTI] = (p[:, base + FPRE] + p[:, base + MU] * p[:, G]) / p[:, base + KT]
        p[:, base + LSI] = p[:, H] - (p[:, base + R0] - p[:, base + XTI])
    p[:, STRUTS:] = pack_struts(params.struts)   # the nominal pre-charge on every row
    return p


def _pack_stops(params: VehicleParams, axle: AxleParams, block: np.ndarray) -> None:
    """The travel stops into an axle's packed ``block`` (N, MF) in place: no stop is a
    rate of 0 (the travel then unused); a given stop's rate defaults to
    ``STOP_RATE_FACTOR`` x the wheel rate."""
    for z_index, k_index, travel, rate in _STOPS:
        if getattr(axle, travel) is None:
            if getattr(axle, rate) is not None:
                raise SuspkitInputError(f"needs {travel} (the travel where the stop engages)",
                                        source=_source(params), key=rate)
            block[:, z_index] = block[:, k_index] = 0.0
            continue
        block[:, z_index] = _checked(params, axle, travel)
        block[:, k_index] = (STOP_RATE_FACTOR * block[:, KS] if getattr(axle, rate) is None
                             else _checked(params, axle, rate))


def _source(params: VehicleParams) -> str:
    """What errors name: the vehicle file where the parameters came from one, else the
    vehicle's name."""
    return params.meta.get("source") or params.name


def _checked(params: VehicleParams, obj, name: str) -> np.ndarray:
    value = np.asarray(getattr(obj, name), dtype=float)
    if not np.all(np.isfinite(value)):
        raise SuspkitInputError(f"{name} must be finite", source=_source(params), key=name)
    if name in _POSITIVE and np.any(value <= 0.0):
        first = float(value[value <= 0.0].flat[0])
        raise SuspkitInputError(f"{name} must be > 0, got {first:g}", source=_source(params),
                                key=name)
    return value


def ghike_shim_appendix() -> VehicleParams:
    """The appendix vehicle of seed 000 (Ghike & Shim, SAE 2006-01-1277), typed in
    for tests that must not depend on the vehicle-file chain; the CLI builds the same
    car from ``hardpoints/ghike_shim.toml`` through :func:`suspkit.dynamics.params_from_vehicle`."""
    def axle(k_s, b_s, h_rc):
        return AxleParams(track_m=1.5, wheel_rate_N_per_m=k_s, wheel_damping_N_s_per_m=b_s,
                          unsprung_mass_kg=80.0, tire_rate_N_per_m=200000.0,
                          tire_free_radius_m=0.285, roll_center_height_m=h_rc,
                          wheel_inertia_kgm2=1.0)
    return VehicleParams(name="Ghike & Shim appendix vehicle", sprung_mass_kg=1440.0,
                         roll_inertia_kgm2=900.0, pitch_inertia_kgm2=2000.0,
                         yaw_inertia_kgm2=2000.0, cg_to_front_axle_m=1.016,
                         cg_to_rear_axle_m=1.524, sprung_cg_height_m=0.75,
                         front=axle(35000.0, 2500.0, 0.10), rear=axle(30000.0, 2000.0, 0.15),
                         steering_ratio=20.0)
