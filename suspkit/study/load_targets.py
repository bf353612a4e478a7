"""Study targets on loads (:mod:`suspkit.loads`): the peak of one force
column of a load case (a member's axial force, the rack force, an upright
joint's or a chassis pickup's force component or magnitude) over the
target's travel range, for the candidate corner (with the study's vehicle, when it has one,
for the case's wheel loads). ISO 8855 frame, left corner, N; member forces
+ = tension.

Exact derivatives (:meth:`LoadOutput.jacobian`): the statics differentiated
implicitly (:mod:`suspkit.study.statics_jet`), the wheel loads through the
Jet design chain (:func:`~suspkit.study.design_targets.design_jet`: the
lateral transfer moves with the roll center), the bar torque from the Jet
kinematics; the peak's derivative is that of the force at the state that
holds the peak."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from suspkit.design.results import VehicleDesign
from suspkit.hardpoints import Corner
from suspkit.linkage.axle import Axle
from suspkit.loads.analysis import analyze
from suspkit.loads.cases import AxleLoading, LoadCase, case_load, loads_at
from suspkit.loads.statics import Statics
from suspkit.study.design_targets import design_jet
from suspkit.study.implicit import jet_corner, jet_motion
from suspkit.study.statics_jet import force_columns
from suspkit.vehicle import Vehicle

PEAKS = ("abs", "tension", "compression")
#: force columns of a case table that are inputs or diagnostics
NOT_TARGETS = ("fx_N", "fy_N", "fz_N", "equilibrium_residual_N")


@dataclass(frozen=True)
class LoadOutput:
    """``column`` (a case-table force column: ``tie_rod_N``,
    ``chassis_lca_front_N``, ...) of ``case`` over ``travel_mm``: its largest
    magnitude (``peak = "abs"``, N >= 0), largest value (``"tension"``) or
    smallest (``"compression"``, a negative number for compression)."""

    case: LoadCase
    column: str
    peak: str
    travel_mm: tuple[float, ...]

    def columns(self, corner: Corner, vehicle: Vehicle | None, axle: str) -> list[str]:
        """Force columns of the case table of ``corner`` a target may name:
        members, rack (steered), upright joints and chassis pickups (not the
        tire load itself, the equilibrium residual or the bushed-statics
        columns)."""
        table = self._table(corner, vehicle, axle, np.array(self.travel_mm[:1]))
        return [c for c in table.column_names if c.endswith("_N") and c not in NOT_TARGETS
                and not c.startswith("bushed_") and np.isfinite(table[c][0])]

    def _table(self, corner, vehicle, axle, travel):
        from suspkit.vehicle_design import design

        return analyze(corner, [self.case], travel,
                       design=None if vehicle is None else design(vehicle, size=False),
                       axle=axle if vehicle is not None else None).cases[0].table

    def __call__(self, corner: Corner, vehicle: Vehicle | None, axle: str) -> float:
        force = np.asarray(self._table(corner, vehicle, axle, np.array(self.travel_mm))
                           [self.column], dtype=float)
        value = float(force[self._peak_state(force)])
        return abs(value) if self.peak == "abs" else value

    def _peak_state(self, force: np.ndarray) -> int:
        """The state holding the peak of ``force`` (N,)."""
        if self.peak == "abs":
            return int(np.argmax(np.abs(force)))
        return int(np.argmax(force) if self.peak == "tension" else np.argmin(force))

    def jacobian(self, vehicle: Vehicle | None, axle_name: str, axle: Axle,
                 seeds: np.ndarray, chain: VehicleDesign | None = None
                 ) -> tuple[float, np.ndarray]:
        """(peak, its exact derivative (K,) by the variables) for the
        candidate ``axle`` (its left corner the candidate) on ``vehicle``'s
        ``axle_name``, the variables moving the corner's parameters by
        ``seeds`` (P, K); ``chain``: the vehicle's
        :func:`~suspkit.study.design_targets.design_jet` when the caller has it."""
        linkage, corner = axle.left, axle.left_corner
        loading = None
        if vehicle is not None:
            chain = design_jet(vehicle, axle_name, axle, seeds) if chain is None else chain
            loading = AxleLoading.of(vehicle, axle_name, chain.axle(axle_name))
        load = case_load(self.case, loading, corner.source)
        motion = linkage.solve_path(np.array(self.travel_mm))
        jc = jet_corner(corner, seeds)
        jm = jet_motion(linkage, motion, jc)
        loads = [loads_at(load, jm, i, linkage) for i in range(len(motion))]
        statics = Statics(linkage)
        force = force_columns(linkage, jc, motion, jm, loads, statics.members,
                              statics.share)[self.column]
        k = self._peak_state(force.v)
        value = force[k]
        sign = np.sign(value.v) if self.peak == "abs" else 1.0
        return float(sign * value.v), sign * value.d.reshape(seeds.shape[1])
