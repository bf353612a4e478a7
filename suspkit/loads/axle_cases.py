"""The load cases (:mod:`suspkit.loads.cases`) on a solid dependent axle: each
case's two wheel loads and one table per case of the axle's link, spring and
pickup forces over equal wheel travel (:mod:`suspkit.loads.axle`).

Wheel loads: the left wheel takes the case's load as a corner's left wheel
does (:func:`~suspkit.loads.cases.case_load`); the right wheel the mirror
(y -> -y: Fy and Mz change sign) of the case's load with the lateral
acceleration reversed (the left wheel's view of the other side: in a right
turn the left wheel is the outside one, the right wheel the inside one), so
both wheels' Fy have the sign of ``lateral_g`` and their Fz the lateral load
transfer. An explicit case (``fz_N``) loads both wheels with the mirror of
each other. A case that lifts a wheel off the ground (the axle's Fz < 0 on
one side) is a one-line error naming it.

Columns (names, labels, units and signs in :mod:`suspkit.fields`; per wheel
``_left`` / ``_right``): ``travel_mm`` (both wheels), ``fx_N``, ``fy_N``,
``fz_N``, ``mz_Nm`` per wheel, each link's axial force ``<link>_N`` (+
tension; ``lower_link_N_left`` ...), ``spring_N`` per side (+ tension),
``chassis_<point>_{x,y,z}_N`` and ``chassis_<point>_N`` (force on the chassis
at each chassis point; a virtual point's ``~`` reads ``equivalent_``: the
parallel 4-link's equivalent upper link), ``equilibrium_residual_N``. ISO 8855 vehicle frame,
body fixed.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from suspkit.linkage.dependent import SIDES
from suspkit.loads.analysis import force_columns
from suspkit.loads.axle import AxleLoads, AxleStatics
from suspkit.loads.cases import AxleLoading, LoadCase, case_load
from suspkit.loads.load import WheelLoad
from suspkit.table import SweepTable


def mirrored(load: WheelLoad) -> WheelLoad:
    """A left wheel's load as the right wheel's (y -> -y: Fy and Mz change sign)."""
    return replace(load, fy_N=-load.fy_N, mz_Nm=-load.mz_Nm, arb_torque_Nm=0.0)


def wheel_loads(case: LoadCase, loading: AxleLoading | None, source: str = ""
                ) -> tuple[WheelLoad, WheelLoad]:
    """(left, right) wheel loads of ``case`` on the axle (module docstring)."""
    left = case_load(case, loading, source).load
    other = case if case.explicit else replace(case, lateral_g=-case.lateral_g)
    right = mirrored(case_load(other, loading, source).load)
    return replace(left, arb_torque_Nm=0.0), right


def sided(name: str, unit: str) -> str:
    """The column of ``name``'s quantity in ``unit``: ``lower_link_left`` ->
    ``lower_link_N_left`` (the per-wheel suffix last), ``panhard_rod`` ->
    ``panhard_rod_N``."""
    for side in SIDES:
        if name.endswith(f"_{side}"):
            return f"{name[:-len(side) - 1]}_{unit}_{side}"
    return f"{name}_{unit}"


def case_table(statics: AxleStatics, case: LoadCase, loads: tuple[WheelLoad, WheelLoad],
               travel_mm: np.ndarray, meta: dict) -> SweepTable:
    """One case's table over equal wheel travel ``travel_mm`` (module docstring)."""
    results: list[AxleLoads] = [statics.solve(t, t, *loads) for t in travel_mm]
    cols: dict[str, list[float] | np.ndarray] = {"travel_mm": np.asarray(travel_mm, float)}
    for key in ("fx_N", "fy_N", "fz_N", "mz_Nm"):
        for side, load in zip(SIDES, loads, strict=True):
            cols[f"{key}_{side}"] = [getattr(load, key)] * len(results)
    for name in results[0].links_N:
        cols[sided(name, "N")] = [r.links_N[name] for r in results]
    for side in SIDES:
        cols[f"spring_N_{side}"] = [getattr(r, f"spring_force_{side}_N") for r in results]
    force_columns(cols, "chassis", results[0].chassis_pickups, results, "chassis_pickups")
    cols["equilibrium_residual_N"] = [r.residual_N for r in results]
    # a virtual point (the parallel 4-link's equivalent upper link's ends: "~...")
    cols = {k.replace("~", "equivalent_"): v for k, v in cols.items()}
    return SweepTable(case.name, cols, meta={**meta, "case": case.name,
                                              "description": case.description,
                                              "magnitudes": case.summary()})
