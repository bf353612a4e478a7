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
from suspkit.loads.compliance import (
    CompliantLoads,
    KandC,
    column,
    compliant_states,
    kc_at,
    template,
)
from suspkit.loads.results import CornerLoads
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
        loaded, notes = _loaded_columns(linkage, motion, comp, case)
        cols.update(loaded)
        meta.update(case=case.case.name, magnitudes=case.case.summary(), notes=notes)
    return SweepTable("kc", cols, meta=meta)


def loaded_states(linkage: Linkage, motion: Motion, comp: Compliances, case: CaseLoad
                  ) -> tuple[list[CornerLoads], list[CompliantLoads | None], list[str]]:
    """The rigid statics and the compliant equilibrium of each state of
    ``motion`` (solved by ``linkage``) under ``case`` (the spring and drop
    link carrying their rigid-statics forces; None where the bushings cannot
    hold the load, with a note)."""
    statics = Statics(linkage)
    rigid = [statics.solve(state, loads_at(case, motion, i, linkage))
             for i, state in enumerate(motion)]
    return rigid, *compliant_states(linkage.corner, list(motion), comp, rigid)


def _loaded_columns(linkage: Linkage, motion: Motion, comp: Compliances, case: CaseLoad
                    ) -> tuple[dict[str, list], list[str]]:
    rigid, states, notes = loaded_states(linkage, motion, comp, case)
    cols: dict[str, list] = {key: [getattr(r.load, key) for r in rigid]
                             for key in ("fx_N", "fy_N", "fz_N")}
    first = template(states, linkage.corner, motion[0], comp)
    for key in ("camber", "toe"):
        cols[f"{key}_loaded_deg"] = column(states, lambda s, k=key: getattr(s, f"{k}_deg"))
        cols[f"{key}_loaded_linear_deg"] = column(
            states, lambda s, k=key: getattr(s, f"{k}_linear_deg"))
    for k, axis in enumerate("xyz"):
        cols[f"contact_d{axis}_mm"] = column(
            states, lambda s, k=k: float(s.contact_displacement_mm[k]))
    for member in first.members_N:
        cols[f"{member}_N"] = column(states, lambda s, m=member: s.members_N[m])
    for point in first.chassis_pickups:
        cols[f"chassis_{point}_N"] = column(
            states, lambda s, p=point: s.chassis_pickups[p].magnitude_N)
    for name in KC_COLUMNS:
        cols[f"loaded_{name}"] = column(states, lambda s, n=name: getattr(s.kc, n))
    cols["rig_force_N"] = column(states, lambda s: s.rig_force_N)
    cols["newton_iterations"] = column(states, lambda s: s.iterations)
    return cols, notes
