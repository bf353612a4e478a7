"""K&C sweep of a corner: its compliance values at each travel of a bump
sweep, and the kinematic-plus-compliant camber and toe under a load case.

Columns (ISO frame, spec signs; per kN of contact-patch force, per kN m of
aligning moment): ``travel_mm camber_deg toe_deg
steer_per_lateral_deg_per_kN steer_per_longitudinal_deg_per_kN
steer_per_aligning_deg_per_kNm camber_per_lateral_deg_per_kN
camber_per_longitudinal_deg_per_kN wheel_center_lateral_mm_per_kN
wheel_center_longitudinal_mm_per_kN`` and, under a case, ``fx_N fy_N fz_N
camber_loaded_deg toe_loaded_deg``. Steer + = left; the rig holds the wheel
center's height (see :mod:`suspkit.loads.compliance`).
"""

from __future__ import annotations

from dataclasses import fields

import numpy as np

from suspkit import metrics
from suspkit.hardpoints import Corner
from suspkit.linkage import Linkage
from suspkit.loads.bushings import Compliances
from suspkit.loads.cases import CaseLoad
from suspkit.loads.compliance import KandC, kc_at, loaded_angles_deg
from suspkit.loads.load import upright_wrench
from suspkit.table import SweepTable

KC_COLUMNS = [f.name for f in fields(KandC) if f.name not in ("travel_mm", "matrix")]


def compliances_of(corner: Corner) -> Compliances:
    """The corner's ``[bushings]`` (rigid when the file has none)."""
    return corner.extra.get("compliances", Compliances({}))


def kc_sweep(corner: Corner, travel_mm: np.ndarray, case: CaseLoad | None = None) -> SweepTable:
    """The K&C table over ``travel_mm`` (rack centered)."""
    comp = compliances_of(corner)
    motion = Linkage(corner).solve_path(travel_mm)
    camber, toe = metrics.camber_toe_deg(motion.spin_axis, corner.y_sign)
    cols: dict[str, list | np.ndarray] = {"travel_mm": motion.travel_mm, "camber_deg": camber,
                                          "toe_deg": toe}
    rows = [kc_at(corner, state, comp) for state in motion]
    for name in KC_COLUMNS:
        cols[name] = [getattr(r, name) for r in rows]
    meta = {"file": corner.source, "corner": corner.name, "type": corner.type,
            "frame": "ISO 8855 (x forward, y left, z up), body fixed; left corner",
            "units": "deg, mm, per kN / kN m at the contact point",
            "signs": "steer + = left (ISO yaw); camber - = top inboard; toe + = toe-in",
            "support": "body fixed, wheel-center height held (K&C rig)",
            "rigid": comp.rigid}
    if case is not None:
        load = case.load
        loaded = []
        for state in motion:
            p = state.points_mm
            force, moment, _ = upright_wrench(load, p["contact"], p["wheel_center"],
                                              state.spin_axis)
            loaded.append(loaded_angles_deg(corner, state, comp,
                                            np.concatenate([force, moment])))
        for key in ("fx_N", "fy_N", "fz_N"):
            cols[key] = np.full(len(motion), getattr(load, key))
        cols["camber_loaded_deg"] = [c for c, _ in loaded]
        cols["toe_loaded_deg"] = [t for _, t in loaded]
        meta.update(case=case.case.name, magnitudes=case.case.summary())
    return SweepTable("kc", cols, meta=meta)


def compliance_steer_deg_per_N(corner: Corner | None, pneumatic_trail_m: float) -> float | None:
    """Lateral-force compliance steer of an axle for the understeer gradient:
    steer away from the turn (deg) per N of the axle's lateral force, from the
    corner's bushings at design (None without a corner or bushings). Each
    wheel steers by s Fy + s_Mz Mz with Mz = -t_p Fy (t_p the pneumatic trail;
    the mechanical trail is in s, the force acting at the contact point); the
    axle's force is 2 Fy; both wheels have the same coefficients by symmetry."""
    if corner is None or compliances_of(corner).rigid:
        return None
    state = Linkage(corner).solve_path(0.0)[0]
    kc = kc_at(corner, state, compliances_of(corner))
    per_wheel = (kc.steer_per_lateral_deg_per_kN
                 - kc.steer_per_aligning_deg_per_kNm * pneumatic_trail_m) / 1000.0
    return -per_wheel / 2.0
