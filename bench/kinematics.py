"""Kinematics benchmark: microseconds per solved state, Pinocchio vs the
independent scipy reference solver, measured in the same process.

    python bench/kinematics.py [--corner hardpoints/ecoprt_front.toml] [--repeat 5]

Cases: a 101-state bump sweep (-50..50 mm by default) and a 41 x 41 bump x
steer grid (-50..50 mm travel, -30..30 mm rack, both wheels). "solve" is
``Linkage.solve_path`` from the design pose (Newton + exact tangent per state,
and the resulting Motion: every hardpoint's position and velocity), "sweep"
adds every metric column (the bump sweep of a symmetric axle solves one corner
and mirrors it; the grid solves both); the reference solver is timed on the
same states (positions only) and its ratio to the Pinocchio solve is printed.
The push-rod corner locks up inside the default grid: use
``--travel-max 30 --rack-max 20`` for it.

``--no-reference`` leaves the reference solver out (a type it does not
cover yet: multilink, trailing_arm).

``--against OLD_SOLVER.py`` (e.g. ``git show main:suspkit/linkage/solver.py >
/tmp/old_solver.py``) also times that revision's ``Linkage.solve_path`` on the
same states, interleaved with this one's, checks that both give bit-identical
motions and prints new/old.
"""

from __future__ import annotations

import argparse
import importlib.util
import math
import time

import numpy as np

from suspkit.hardpoints import load_corner
from suspkit.linkage import build_linkage
from suspkit.reference_solver import solve_reference
from suspkit.sweep import bump_sweep, grid_sweep


def best_of(repeat: int, fn) -> float:
    """Best CPU time (s) of this process over ``repeat`` runs of fn(): the
    solvers are single-threaded, and CPU time is not inflated by other jobs
    sharing the machine the way wall time is."""
    times = []
    for _ in range(repeat):
        t0 = time.process_time()
        fn()
        times.append(time.process_time() - t0)
    return min(times)


def load_solver(path: str):
    """The Linkage class of a solver.py of another revision (same package around it)."""
    spec = importlib.util.spec_from_file_location("old_solver", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.Linkage


def interleaved(repeat: int, new, old) -> tuple[float, float]:
    """Best CPU times of new() and old(), run alternately (same machine load)."""
    t_new, t_old = [], []
    for _ in range(repeat):
        t_new.append(best_of(1, new))
        t_old.append(best_of(1, old))
    return min(t_new), min(t_old)


def same_motion(a, b) -> bool:
    return all(np.array_equal(a.points_mm[k], b.points_mm[k])
               and np.array_equal(a.velocity_per_travel[k], b.velocity_per_travel[k])
               for k in a.points_mm) and np.array_equal(a.residual_mm, b.residual_mm)


def grid_inputs(travel_mm: np.ndarray, rack_mm: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Row-by-row snake through the grid, as grid_sweep walks it."""
    t = np.repeat(travel_mm, len(rack_mm))
    r = np.concatenate([rack_mm if i % 2 == 0 else rack_mm[::-1]
                        for i in range(len(travel_mm))])
    return t, r


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--corner", default="hardpoints/ecoprt_front.toml")
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--travel-max", type=float, default=50.0,
                        help="sweep travel -MAX..MAX mm (default 50)")
    parser.add_argument("--rack-max", type=float, default=30.0,
                        help="grid rack -MAX..MAX mm (default 30)")
    parser.add_argument("--against", help="a solver.py of another revision to compare with")
    parser.add_argument("--no-reference", action="store_true",
                        help="leave the scipy reference solver out")
    args = parser.parse_args()
    corner = load_corner(args.corner)

    tmax, rmax = args.travel_max, args.rack_max
    bump = np.linspace(-tmax, tmax, 101)
    grid_travel, grid_rack = np.linspace(-tmax, tmax, 41), np.linspace(-rmax, rmax, 41)
    travel, rack = grid_inputs(grid_travel, grid_rack)
    linkage = build_linkage(corner)

    def pin_solve(t, r):
        linkage.solve_path(t, r)

    rows = []
    cases = [("bump 101", bump, 0.0, lambda: bump_sweep(corner, bump))]
    if corner.steered:                         # an unsteered corner has no rack to grid
        cases.append(("grid 41x41", travel, rack,
                      lambda: grid_sweep(corner, grid_travel, grid_rack)))
    for name, t, r, sweep in cases:
        n = len(t)
        sides = 1 if name.startswith("bump") else 2
        t_pin = best_of(args.repeat, lambda t=t, r=r: pin_solve(t, r)) / n
        t_sweep = best_of(args.repeat, sweep) / (n * sides)
        t_ref = (math.nan if args.no_reference
                 else best_of(1, lambda t=t, r=r: solve_reference(corner, t, r)) / n)
        rows.append((name, n, t_pin, t_sweep, t_ref))

    print(f"corner: {corner.name} ({corner.type}), CPU time, best of {args.repeat}")
    print(f"{'case':12s} {'states':>6s} {'pin solve':>12s} {'pin sweep':>12s} "
          f"{'scipy ref':>12s} {'ref/pin':>8s}")
    for name, n, t_pin, t_sweep, t_ref in rows:
        print(f"{name:12s} {n:6d} {t_pin * 1e6:9.1f} us {t_sweep * 1e6:9.1f} us "
              f"{t_ref * 1e6:9.1f} us {t_ref / t_pin:7.1f}x")
    print("pin sweep = solve + all metric columns, per solved corner state")
    if args.against:
        old = load_solver(args.against)(corner)
        print(f"against {args.against} (interleaved, best of {args.repeat}):")
        for name, t, r, _ in cases:
            t_new, t_old = interleaved(args.repeat, lambda t=t, r=r: linkage.solve_path(t, r),
                                       lambda t=t, r=r: old.solve_path(t, r))
            same = same_motion(linkage.solve_path(t, r), old.solve_path(t, r))
            print(f"  {name:12s} new {t_new / len(t) * 1e6:6.1f} us, old "
                  f"{t_old / len(t) * 1e6:6.1f} us per state: new/old {t_new / t_old:.3f}"
                  f"{'' if same else '  RESULTS DIFFER'}")


if __name__ == "__main__":
    main()
