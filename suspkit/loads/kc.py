"""K&C sweep of a corner: its compliance values at each travel of a bump
sweep, and the kinematic-plus-compliant camber and toe under a load case.

Columns (ISO frame, spec signs; per kN of contact-patch force, per kN m of
aligning moment): ``travel_mm camber_deg toe_deg
steer_per_lateral_deg_per_kN steer_per_longitudinal_deg_per_kN
steer_per_aligning_deg_per_kNm camber_per_lateral_deg_per_kN
camber_per_longitudinal_deg_per_kN wheel_center_lateral_mm_per_kN
wheel_center_longitudinal_mm_per_kN`` and, under a case, ``fx_N fy_N fz_N``,
the compliant equilibrium's ``camber_loaded_deg toe_loaded_deg`` (Newton on
the nonlinear problem) and ``camber_loaded_linear_deg
toe_loaded_linear_deg`` (the same to first order), ``contact_dx_mm
contact_dy_mm contact_dz_mm`` (the contact point's compliant displacement),
each member's axial force ``<member>_N`` (+ = tension), the bushing force on
the chassis at each pivot ``chassis_<point>_N`` (magnitude), the K&C values
about the loaded state ``loaded_<K&C column>`` (the preload's geometric
stiffness included), ``rig_force_N`` and ``newton_iterations``. Steer + =
left; the rig holds the wheel center's height (see
:mod:`suspkit.loads.compliance`).
"""

from __future__ import annotations

from dataclasses import fields

import numpy as np

from suspkit import metrics
from suspkit.hardpoints import Corner
from suspkit.linkage import Linkage, Motion
from suspkit.loads.bushings import Compliances, compliances_of
from suspkit.loads.cases import CaseLoad, loads_at
from suspkit.loads.compliance import CompliantLoads, KandC, compliant_from_rigid, kc_at
from suspkit.loads.statics import Statics
from suspkit.table import SweepTable

KC_COLUMNS = [f.name for f in fields(KandC) if f.name not in ("travel_mm", "matrix")]


def kc_sweep(corner: Corner, travel_mm: np.ndarray, case: CaseLoad | None = None) -> SweepTable:
    """The K&C table over ``travel_mm`` (rack centered)."""
    comp = compliances_of(corner)
    linkage = Linkage(corner)
    motion = linkage.solve_path(travel_mm)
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
        cols.update(_loaded_columns(linkage, motion, comp, case))
        meta.update(case=case.case.name, magnitudes=case.case.summary())
    return SweepTable("kc", cols, meta=meta)


def loaded_states(linkage: Linkage, motion: Motion, comp: Compliances, case: CaseLoad
                  ) -> list[CompliantLoads]:
    """The compliant equilibrium of each state of ``motion`` (solved by
    ``linkage``) under ``case``, the spring and drop link carrying their
    rigid-statics forces."""
    statics = Statics(linkage)
    return [compliant_from_rigid(linkage.corner, state, comp,
                                 statics.solve(state, loads_at(case, motion, i, linkage)))
            for i, state in enumerate(motion)]


def _loaded_columns(linkage: Linkage, motion: Motion, comp: Compliances, case: CaseLoad
                    ) -> dict[str, list]:
    states = loaded_states(linkage, motion, comp, case)
    first = states[0]
    cols: dict[str, list] = {key: [getattr(s.load, key) for s in states]
                             for key in ("fx_N", "fy_N", "fz_N")}
    for key in ("camber", "toe"):
        cols[f"{key}_loaded_deg"] = [getattr(s, f"{key}_deg") for s in states]
        cols[f"{key}_loaded_linear_deg"] = [getattr(s, f"{key}_linear_deg") for s in states]
    for k, axis in enumerate("xyz"):
        cols[f"contact_d{axis}_mm"] = [float(s.contact_displacement_mm[k]) for s in states]
    for member in first.members_N:
        cols[f"{member}_N"] = [s.members_N[member] for s in states]
    for point in first.chassis_pickups:
        cols[f"chassis_{point}_N"] = [s.chassis_pickups[point].magnitude_N for s in states]
    for name in KC_COLUMNS:
        cols[f"loaded_{name}"] = [getattr(s.kc, name) for s in states]
    cols["rig_force_N"] = [s.rig_force_N for s in states]
    cols["newton_iterations"] = [s.iterations for s in states]
    return cols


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
