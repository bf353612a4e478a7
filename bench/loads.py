"""Loads benchmark: microseconds per loaded state of the rigid statics on
Pinocchio (suspkit.loads.statics) against the independent free-body statics of
suspkit.loads.reference solved with scipy's least squares
(``scipy.linalg.lstsq``), on the same solved states, in the same process; and
their largest disagreement. Then the compliant evaluations per state, with
bushings at the arm pivots and elastic steering and tie rod
(suspkit.loads.compliance), against the same scipy statics baseline: the
K&C tangent (the 6 x 6 contact compliance, linear), and the compliant
equilibrium under the load (Newton on the nonlinear problem, the spring
carrying its rigid-statics force; model build included, rigid statics
for the preload not).

    python bench/loads.py [--corner hardpoints/ecoprt_front.toml] [--states 101] [--repeat 5]

The kinematic solve is not timed (both use the same states); the load is a
combined braking-and-cornering tire load.
"""

from __future__ import annotations

import argparse

import numpy as np
import scipy.linalg
from kinematics import best_of  # bench/kinematics.py: best CPU time of repeated runs

from suspkit.hardpoints import load_corner
from suspkit.linkage import Linkage
from suspkit.loads.bushings import Bushing, Compliances
from suspkit.loads.compliance import Preloads, compliant_loads, kc_at
from suspkit.loads.load import WheelLoad
from suspkit.loads.reference import reference_loads
from suspkit.loads.statics import Statics

LOAD = WheelLoad(fx_N=-1750.0, fy_N=-4500.0, fz_N=4500.0, mz_Nm=-40.0)


def disagreement(a, b) -> float:
    """Largest relative difference over members, upright joints and pickups."""
    worst = 0.0
    for key, value in a.members_N.items():
        worst = max(worst, abs(value - b.members_N[key]) / max(abs(b.members_N[key]), 1.0))
    for mine, theirs in ((a.upright_joints, b.upright_joints),
                         (a.chassis_pickups, b.chassis_pickups)):
        for key, jf in mine.items():
            ref = np.linalg.norm(theirs[key].force_N)
            worst = max(worst, np.linalg.norm(jf.force_N - theirs[key].force_N) / max(ref, 1.0))
    return worst


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--corner", default="hardpoints/ecoprt_front.toml")
    parser.add_argument("--states", type=int, default=101)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    corner = load_corner(args.corner)
    linkage = Linkage(corner)
    states = list(linkage.solve_path(np.linspace(-50.0, 50.0, args.states)))
    statics = Statics(linkage)
    scipy_lstsq = scipy.linalg.lstsq

    def rigid():
        for s in states:
            statics.solve(s, LOAD)

    def reference():
        for s in states:
            reference_loads(corner, s, LOAD, statics.share, lstsq=scipy_lstsq)

    pivots = [p for p in ("lca_front", "lca_rear", "uca_front", "uca_rear", "rocker_pivot",
                          "rocker_axis", "strut_top") if p in corner.points]
    comp = Compliances({p: Bushing(4000.0, 1000.0) for p in pivots}, tie_rod_N_per_mm=30000.0,
                       steering_N_per_mm=10000.0 if corner.steered else None)

    def compliant():
        for s in states:
            kc_at(corner, s, comp)

    preloads = [Preloads(statics.solve(s, LOAD).members_N["spring"]) for s in states]
    iterations = []

    def equilibrium():
        iterations.clear()
        for s, pre in zip(states, preloads, strict=True):
            iterations.append(compliant_loads(corner, s, comp, LOAD, pre).iterations)

    t_rigid = best_of(args.repeat, rigid) / len(states) * 1e6
    t_kc = best_of(args.repeat, compliant) / len(states) * 1e6
    t_eq = best_of(args.repeat, equilibrium) / len(states) * 1e6
    t_ref = best_of(args.repeat, reference) / len(states) * 1e6
    worst = max(disagreement(statics.solve(s, LOAD),
                             reference_loads(corner, s, LOAD, statics.share, lstsq=scipy_lstsq))
                for s in states)
    print(f"{corner.name} ({corner.type}), {len(states)} states, load {LOAD}")
    print(f"rigid statics (Pinocchio)        {t_rigid:9.1f} us/state")
    print(f"free-body statics (scipy lstsq)  {t_ref:9.1f} us/state   "
          f"ratio {t_ref / t_rigid:5.2f}")
    print(f"largest relative disagreement    {worst:9.2e}")
    print(f"compliant K&C (linear, bushings) {t_kc:9.1f} us/state   "
          f"scipy statics / K&C {t_ref / t_kc:5.2f}")
    print(f"compliant equilibrium (Newton)   {t_eq:9.1f} us/state   "
          f"scipy statics / it {t_ref / t_eq:5.2f}   "
          f"{np.mean(iterations):.1f} iterations/state")


if __name__ == "__main__":
    main()
