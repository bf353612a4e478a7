"""Study benchmark: the per-geometry cost of a candidate and evaluations per
second on a plain loop and on Dask (1 and 2 workers), measured in one run.

    python bench/study.py [--evaluations 100] [--batch 50] [--repeat 3]

One evaluation = one candidate corner of the seed-002 front (six pivot
coordinates moved by a Sobol sample within +-10 mm) swept over 21 bump states
with every column and its exact derivative with respect to the six variables
(``suspkit.study.evaluate.evaluate(..., jacobian=True)``). Per-geometry cost:
building a Linkage from scratch (Pinocchio model, topology, design checks)
against updating one in place (``Linkage.update_geometry``, what
``evaluate`` does), a 21-state bump sweep with all columns (model set-up
included; the in-place one split into update, solve and columns, with its
Newton iterations per state) and the same with sensitivities, each both ways,
and a 401-state sweep of the same axle per state; CPU time, best of
``--repeat``. Dask: a LocalCluster of single-
threaded worker processes started and warmed before the clock, tasks of
``--batch`` evaluations; the Dask overhead is the worker time not spent in the
tasks' own work (workers x wall - the tasks' summed wall time) as a share of
that work. On a shared machine wall times are noisy (other jobs take the
cores): the per-CPU-second rates and the overhead share are the comparable
numbers.
"""

from __future__ import annotations

import argparse
import tempfile
import textwrap
import time
from pathlib import Path

import numpy as np
from kinematics import best_of  # bench/: CPU time, best of N
from scipy.stats import qmc

from suspkit.linkage.axle import Axle
from suspkit.linkage.solver import Linkage
from suspkit.study.evaluate import candidate, evaluate, seeds
from suspkit.study.sensitivity import bump_sensitivity, bump_sensitivity_of
from suspkit.study.spec import load_study
from suspkit.sweep import bump_columns, bump_sweep

ROOT = Path(__file__).resolve().parent.parent
STUDY = """
corner = "{corner}"
mode = "doe"
[sweep]
bump_mm = [-50, 50]
steps = 21
[[target]]
column = "camber_deg"
value = -1.0
tolerance = 0.01
[[target]]
column = "roll_center_height_mm"
value = 60.0
tolerance = 1.0
"""
VARIABLES = [("lca_front", "z"), ("lca_front", "y"), ("lca_rear", "z"), ("uca_front", "z"),
             ("uca_front", "y"), ("uca_rear", "z")]


def _warm(study) -> None:
    """Imports and first-call costs of a worker, paid before the clock."""
    evaluate(study, 0, [0.0] * len(study.variables), jacobian=True)


def jacobian_batch(batch, study):
    """One task: evaluations with their exact Jacobians; returns (the
    evaluations, CPU s, wall s) of the task's own work."""
    cpu, wall = time.process_time(), time.perf_counter()
    out = [evaluate(study, i, x, jacobian=True) for i, x in batch]
    return out, time.process_time() - cpu, time.perf_counter() - wall


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--evaluations", type=int, default=100)
    parser.add_argument("--batch", type=int, default=50)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()

    folder = Path(tempfile.mkdtemp())
    text = STUDY.format(corner=ROOT / "hardpoints" / "ecoprt_front.toml")
    for point, axis in VARIABLES:
        text += f'[[variable]]\npoints = "{point}"\naxis = "{axis}"\nbounds_mm = [-10, 10]\n'
    (folder / "study.toml").write_text(textwrap.dedent(text))
    study = load_study(folder / "study.toml")
    corner = study.corner
    travel = study.travel_mm

    # two candidates alternated, so every in-place update really moves the points
    moved = [candidate(study, study.lower + f * (study.upper - study.lower))
             for f in (0.3, 0.7)]
    linkage, axle = Linkage(corner), Axle(corner)

    def in_place(fn):
        def run():
            for c in moved:
                fn(c)
        return best_of(args.repeat, run) / len(moved)

    def sweep_in_place(c):
        axle.update_geometry(c)
        return axle, axle.solve(travel)

    build = in_place(Linkage)
    update = in_place(linkage.update_geometry)
    sweep = in_place(lambda c: bump_sweep(c, travel))
    sweep_up = in_place(lambda c: bump_columns(c, sweep_in_place(c)[1]))
    axle_update = in_place(axle.update_geometry)
    solve_up = in_place(lambda c: sweep_in_place(c)) - axle_update
    held = sweep_in_place(moved[0])[1]
    columns = best_of(args.repeat, lambda: [bump_columns(moved[0], held) for _ in moved]) / 2
    iterations = held.left.iterations
    sens = in_place(lambda c: bump_sensitivity(c, travel, seeds=seeds(study)))
    sens_up = in_place(lambda c: bump_sensitivity_of(*sweep_in_place(c), seeds=seeds(study)))
    n = len(travel)
    print(f"per geometry (CPU, best of {args.repeat}; fresh build / in-place update):")
    print(f"  Linkage build from scratch          {1e3 * build:8.2f} ms")
    print(f"  Linkage.update_geometry in place    {1e3 * update:8.2f} ms "
          f"({build / update:.2f}x faster)")
    print(f"  {n}-state bump sweep, all columns    {1e3 * sweep:8.2f} ms / {1e3 * sweep_up:.2f} ms "
          f"({sweep / sweep_up:.2f}x; model set-up included; target < 1 ms in place: "
          f"{'met' if sweep_up < 1e-3 else 'not met'})")
    print(f"    per state                         {1e6 * sweep / n:8.1f} us / "
          f"{1e6 * sweep_up / n:.1f} us")
    print(f"    in place: update {1e3 * axle_update:.3f} ms + solve {1e3 * solve_up:.3f} ms "
          f"({1e6 * solve_up / n:.1f} us/state, {iterations.mean():.2f} Newton iterations/"
          f"state, {int(iterations.sum())} in all) + columns {1e3 * columns:.3f} ms")
    print(f"  + exact sensitivities (6 variables) {1e3 * sens:8.2f} ms / {1e3 * sens_up:.2f} ms "
          f"({sens / sens_up:.2f}x)")
    long = np.linspace(travel[0], travel[-1], 401)
    long_solve = best_of(args.repeat, lambda: axle.solve(long))
    long_sweep = best_of(args.repeat, lambda: bump_columns(axle.left_corner, axle.solve(long)))
    print(f"  long sweep (401 states, same axle)  {1e6 * long_solve / len(long):8.1f} us/state "
          f"solve, {1e6 * long_sweep / len(long):.1f} us/state with columns")

    unit = qmc.Halton(len(VARIABLES), scramble=True, seed=0).random(args.evaluations)
    xs = qmc.scale(unit, study.lower, study.upper)
    tasks = [(i, x.tolist()) for i, x in enumerate(xs)]
    batches = [tasks[i:i + args.batch] for i in range(0, len(tasks), args.batch)]
    _warm(study)
    cpu0, t0 = time.process_time(), time.perf_counter()
    for batch in batches:
        jacobian_batch(batch, study)
    loop_wall, loop_cpu = time.perf_counter() - t0, time.process_time() - cpu0
    print(f"evaluations ({args.evaluations}, 21 states + sensitivities each):")
    print(f"  plain loop    {args.evaluations / loop_wall:7.2f} /s wall, "
          f"{args.evaluations / loop_cpu:7.2f} /s per CPU second")

    from distributed import Client, LocalCluster

    for n_workers in (1, 2):
        with LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                          dashboard_address=None) as cluster, Client(cluster) as client:
            shared = client.scatter(study, broadcast=True)
            client.run(_warm, study)
            t0 = time.perf_counter()
            results = client.gather(client.map(jacobian_batch, batches, study=shared,
                                               pure=False))
            wall = time.perf_counter() - t0
        task_cpu = sum(r[1] for r in results)
        task_wall = sum(r[2] for r in results)
        # time a worker was not computing: scheduling, transfer, result collection
        overhead = n_workers * wall - task_wall
        label = f"Dask {n_workers} worker{'s' if n_workers > 1 else ''}"
        print(f"  {label:<13} {args.evaluations / wall:7.2f} /s wall, "
              f"{args.evaluations / task_cpu:7.2f} /s per task CPU second; overhead "
              f"{100 * overhead / task_wall:+.1f} % of the work at batch {args.batch} "
              f"({1e3 * overhead / len(batches):.1f} ms per task)")


if __name__ == "__main__":
    main()
