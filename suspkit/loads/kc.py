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

The 6x6 compliance matrix of each state (:class:`ComplianceMatrices`), at the
contact point and at the wheel center: ISO 8855 frame (body fixed, left
corner); row i, column j = the upright's response i at the point per unit
load j applied there. Responses (rows) ``dx_mm dy_mm dz_mm`` (displacement)
``rx_mrad ry_mrad rz_mrad`` (small rotation about x, y, z, right-hand);
loads (columns) ``fx_kN fy_kN fz_kN`` (force) ``mx_kNm my_kNm mz_kNm``
(moment). kN with mm and kN m with mrad both make J, so the matrix is
symmetric (Maxwell-Betti). The rig holds the wheel center's height: a
vertical force at the wheel center goes into the rig, so the wheel-center
matrix's ``fz_kN`` column and ``dz_mm`` row are zero.
"""

from __future__ import annotations

import csv
import json
from dataclasses import dataclass, fields
from pathlib import Path

import numpy as np

from suspkit import metrics
from suspkit.errors import SuspkitInputError
from suspkit.fields import register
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
from suspkit.plausibility import PlausibilityWarning
from suspkit.table import SweepTable

KC_COLUMNS = [f.name for f in fields(KandC) if f.name not in ("travel_mm", "matrix")]
# the K&C columns' words and units (suspkit.fields): per unit load at the contact point
for _args in (
    ("steer_per_lateral_deg_per_kN", "steer per lateral force", "deg/kN",
     "+ = steer left per kN of Fy (+ = to the left)"),
    ("steer_per_longitudinal_deg_per_kN", "steer per longitudinal force", "deg/kN",
     "+ = steer left per kN of Fx (+ = forward)"),
    ("steer_per_aligning_deg_per_kNm", "steer per aligning moment", "deg/kN m",
     "+ = steer left per kN m of Mz (+ about +z)"),
    ("camber_per_lateral_deg_per_kN", "camber per lateral force", "deg/kN",
     "- = top in, per kN of Fy"),
    ("camber_per_longitudinal_deg_per_kN", "camber per longitudinal force", "deg/kN",
     "- = top in, per kN of Fx"),
    ("wheel_center_lateral_mm_per_kN", "wheel-center lateral compliance", "mm/kN",
     "y motion per kN of Fy"),
    ("wheel_center_longitudinal_mm_per_kN", "wheel-center longitudinal compliance", "mm/kN",
     "x motion per kN of Fx"),
    ("camber_loaded_deg", "camber under the case", "deg", "- = top in; kinematic + compliant"),
    ("toe_loaded_deg", "toe under the case", "deg", "+ = toe-in; kinematic + compliant"),
    ("rig_force_N", "rig force", "N", "+ = up on the wheel center"),
):
    register(*_args)
#: The compliance matrix's rows (responses) and columns (loads), module doc.
MATRIX_RESPONSES = ("dx_mm", "dy_mm", "dz_mm", "rx_mrad", "ry_mrad", "rz_mrad")
MATRIX_LOADS = ("fx_kN", "fy_kN", "fz_kN", "mx_kNm", "my_kNm", "mz_kNm")
#: :attr:`KandC.matrix` (mm, rad per N, N mm) -> the written units (mm, mrad per kN, kN m)
_MATRIX_SCALE = np.outer([1.0, 1.0, 1.0, 1e3, 1e3, 1e3], [1e3, 1e3, 1e3, 1e6, 1e6, 1e6])
MATRIX_META = {
    "frame": "ISO 8855 (x forward, y left, z up), body fixed; left corner",
    "rows": list(MATRIX_RESPONSES), "columns": list(MATRIX_LOADS),
    "entry": "the upright's response (row) at the point per unit load (column) at the point",
    "units": "mm and mrad (rotation about x, y, z) per kN and per kN m",
    "symmetric": "kN mm and kN m mrad are both J: symmetric (Maxwell-Betti)",
    "support": "body fixed, wheel-center height held (K&C rig): the wheel-center matrix's "
               "fz_kN column and dz_mm row are zero"}


#: Plausibility of the K&C values (their unit suffix -> the largest magnitude
#: that is not flagged): real corners are below about 1 deg/kN, 10 deg/kN m
#: and 5 mm/kN; ten to a hundred times that means rates off by their units or
#: a corner the bushings barely hold, where a linear compliance says little.
WARN_KC = {"deg_per_kN": 10.0, "deg_per_kNm": 100.0, "mm_per_kN": 100.0}


def kc_warnings(table: SweepTable) -> list[PlausibilityWarning]:
    """One warning (``FILE: bushings: ...``) for the K&C value of ``table``
    furthest beyond its :data:`WARN_KC` bound, none when all are within."""
    worst = None
    for name in KC_COLUMNS:
        unit, bound = next((k, v) for k, v in WARN_KC.items() if name.endswith(k))
        values = np.abs(table[name])
        if not np.isfinite(values).any():
            continue
        i = int(np.nanargmax(values))
        if values[i] > bound and (worst is None or values[i] / bound > worst[0]):
            worst = (values[i] / bound, name, table[name][i], table["travel_mm"][i], bound,
                     unit.replace("_per_", "/"))
    if worst is None:
        return []
    _, name, value, travel, bound, unit = worst
    return [PlausibilityWarning(table.meta["file"], "bushings", (
        f"{name} {value:.3g} at travel {travel:+g} mm is beyond {bound:g} {unit} (real "
        "corners: a tenth of that or less): check the rates and their units (N/mm, N m/deg)"))]


def _at_other_point(G: np.ndarray, r_mm: np.ndarray) -> np.ndarray:
    """A compliance G (internal units) at point c moved to point c + r on the
    same body: a wrench (F, M) there is (F, M + r x F) at c, and the
    displacement there is d + theta x r (G' = A^T G A)."""
    A = np.eye(6)
    A[3:, :3] = np.array([[0.0, -r_mm[2], r_mm[1]], [r_mm[2], 0.0, -r_mm[0]],
                          [-r_mm[1], r_mm[0], 0.0]])
    return A.T @ G @ A


@dataclass(frozen=True, eq=False)
class ComplianceMatrices:
    """The 6x6 compliance of each state of a K&C sweep (module doc: rows
    :data:`MATRIX_RESPONSES`, columns :data:`MATRIX_LOADS`, written units):
    ``at_contact`` / ``at_wheel_center`` (N, 6, 6); the points' positions
    (mm, ISO) and the wheel's spin axis (unit, outboard) of each state."""

    travel_mm: np.ndarray
    contact_mm: np.ndarray
    wheel_center_mm: np.ndarray
    spin_axis: np.ndarray
    at_contact: np.ndarray
    at_wheel_center: np.ndarray

    @classmethod
    def of(cls, rows: list[KandC], motion: Motion) -> ComplianceMatrices:
        contact = motion.points_mm["contact"]
        center = motion.points_mm["wheel_center"]
        at_contact = np.array([r.matrix for r in rows])
        at_center = np.array([_at_other_point(G, wc - c)
                              for G, c, wc in zip(at_contact, contact, center, strict=True)])
        return cls(motion.travel_mm.copy(), contact.copy(), center.copy(),
                   motion.spin_axis.copy(), at_contact * _MATRIX_SCALE,
                   at_center * _MATRIX_SCALE)

    def _points(self, i: int):
        return (("contact", self.contact_mm[i], self.at_contact[i]),
                ("wheel_center", self.wheel_center_mm[i], self.at_wheel_center[i]))

    def to_json_dict(self, meta: dict) -> dict:
        """``{"meta", "states": [{"travel_mm", "spin_axis", "contact":
        {"position_mm", "matrix"}, "wheel_center": {...}}]}``; ``matrix`` a
        list of six rows."""
        states = []
        for i, travel in enumerate(self.travel_mm):
            state = {"travel_mm": float(travel), "spin_axis": self.spin_axis[i].tolist()}
            for name, position, matrix in self._points(i):
                state[name] = {"position_mm": position.tolist(), "matrix": matrix.tolist()}
            states.append(state)
        return {"meta": {**meta, **MATRIX_META}, "states": states}

    def write_json(self, path: str | Path, meta: dict) -> None:
        Path(path).write_text(json.dumps(self.to_json_dict(meta), indent=1, allow_nan=False))

    def write_csv(self, path: str | Path) -> None:
        """One line per state, point and response: ``travel_mm point
        response`` and the entry per each load (``per_<load>``)."""
        with Path(path).open("w", newline="") as fh:
            writer = csv.writer(fh)
            writer.writerow(["travel_mm", "point", "response",
                             *(f"per_{load}" for load in MATRIX_LOADS)])
            for i, travel in enumerate(self.travel_mm):
                for name, _, matrix in self._points(i):
                    for response, row in zip(MATRIX_RESPONSES, matrix, strict=True):
                        writer.writerow([repr(float(travel)), name, response,
                                         *(repr(float(v)) for v in row)])


@dataclass(frozen=True, eq=False)
class KCSweep:
    """A K&C sweep: its table (module doc) and compliance matrices."""

    table: SweepTable
    matrices: ComplianceMatrices


def require_bushings(corner: Corner) -> Compliances:
    """The corner's compliances; a corner without ``[bushings]`` is an input
    error (every compliance would be 0)."""
    comp = compliances_of(corner)
    if comp.rigid:
        raise SuspkitInputError("no [bushings] table: a rigid corner has no compliance (every "
                                "K&C value is 0); add bushing rates, as in "
                                "hardpoints/ecoprt_front_bushed.toml", source=corner.source,
                                key="bushings")
    return comp


def kc_sweep(corner: Corner, travel_mm: np.ndarray, case: CaseLoad | None = None) -> KCSweep:
    """The K&C table and matrices over ``travel_mm`` (rack centered). A corner
    without ``[bushings]`` is an input error: every compliance would be 0."""
    comp = require_bushings(corner)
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
            "support": "body fixed, wheel-center height held (K&C rig)"}
    if case is not None:
        loaded, notes = _loaded_columns(linkage, motion, comp, case)
        cols.update(loaded)
        meta.update(case=case.case.name, magnitudes=case.case.summary(), notes=notes)
    return KCSweep(SweepTable("kc", cols, meta=meta), ComplianceMatrices.of(rows, motion))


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
