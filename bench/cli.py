"""Command start-up and small-job times, before and after, in one run.

    python bench/cli.py [--runs 5] [--baseline REV]

Each row is the minimum over ``--runs`` runs of a whole process (wall clock,
and the CPU time of the child: user + system), for the current tree and for
the tree at ``--baseline`` (default: a5967c8, main before the first-contact
issue), checked out into a temporary folder and run from its sources; the two
trees' runs alternate, so that a load that changes during the run hits both. Python's
own start (``python -c "import numpy"``) is measured in the same run as the
floor; the targets are relative to it. The numba cache is warm for both trees
(each is run once first); the cold first runs, a sweep and a simulate of a
vehicle on two corner files, are measured separately, each on a fresh empty
``NUMBA_CACHE_DIR`` (minimum of ``--cold-runs``; a command the baseline cannot
run shows as failed). Bytecode is written and read as an install has it (in the
bench's temporary folder, ``PYTHONPYCACHEPREFIX``; ``PYTHONDONTWRITEBYTECODE`` is
dropped), so that no run compiles suspkit's sources.
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FRONT = ROOT / "hardpoints" / "ecoprt_front.toml"
MAIN = "import sys; from suspkit.cli.main import main; sys.argv[0] = 'suspkit'; main()"

VEHICLE = ROOT / "hardpoints" / "ecoprt.toml"
COLD = [  # (label, suspkit arguments, target s)
    ("first sweep, empty NUMBA_CACHE_DIR", ["sweep", str(FRONT)], 15.0),
    ("first simulate, empty NUMBA_CACHE_DIR",
     ["simulate", str(VEHICLE), "-m", "step-steer"], 15.0),
]
CASES = [  # (label, suspkit arguments or None for a plain python command, target over floor s)
    ("python -c 'import numpy' (floor)", None, None),
    ("suspkit --help", ["--help"], 0.3),
    ("suspkit validate FILE", ["validate", str(FRONT)], 0.3),
    ("suspkit sweep FILE --format csv", ["sweep", str(FRONT), "--format", "csv"], 0.5),
    ("suspkit sweep FILE (csv, json, png, html)", ["sweep", str(FRONT)], 1.5),
]


def _timed(command: list[str], env: dict, cwd: Path, check: bool = True
           ) -> tuple[float, float] | None:
    """(wall s, CPU s) of one run; a failed run exits, or is None without ``check``."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(command, env=env, cwd=cwd, capture_output=True, text=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        if not check:
            return None
        raise SystemExit(f"{' '.join(command)} failed:\n{done.stderr}")
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def _command(args: list[str] | None) -> list[str]:
    return ([sys.executable, "-c", "import numpy"] if args is None
            else [sys.executable, "-c", MAIN, *args])


def _baseline_tree(rev: str, folder: Path) -> Path:
    """The sources at ``rev``, importable as suspkit (cli/ and web/ linked in)."""
    tree = folder / "baseline"
    subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "-f", str(tree), rev],
                   check=True, capture_output=True)
    (tree / "suspkit" / "cli").symlink_to(tree / "cli")
    (tree / "suspkit" / "web").symlink_to(tree / "web")
    return tree


def _env(tree: Path | None, cache: Path, out: Path) -> dict:
    env = dict(os.environ, NUMBA_CACHE_DIR=str(cache), MPLCONFIGDIR=str(out / "mpl"),
               PYTHONPYCACHEPREFIX=str(out / "pycache"))
    # bytecode as an installed package has it (pip compiles at install): written on the
    # warm-up run into the bench's own folder, whatever the caller's environment says
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    if tree is not None:
        env["PYTHONPATH"] = str(tree)
    return env


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--baseline", default="a5967c8")
    parser.add_argument("--cold-runs", type=int, default=1,
                        help="first runs on a fresh empty numba cache, per command and tree")
    options = parser.parse_args()
    folder = Path(tempfile.mkdtemp(prefix="suspkit-bench-cli-"))
    try:
        trees = {"before": _baseline_tree(options.baseline, folder), "after": None}
        results: dict[str, list[tuple[float, float]]] = {name: [] for name in trees}
        places = {}
        for name, tree in trees.items():
            env = _env(tree, folder / f"numba-{name}", folder)
            cwd = folder / f"run-{name}"
            cwd.mkdir()
            places[name] = env, cwd
            for _, args, _ in CASES:          # warm the caches (numba, pyc, fonts)
                subprocess.run(_command(args), env=env, cwd=cwd, capture_output=True)
        for _, args, _ in CASES:    # the trees' runs alternate: a load that drifts hits both
            runs = {name: [] for name in trees}
            for _ in range(options.runs):
                for name, (env, cwd) in places.items():
                    runs[name].append(_timed(_command(args), env, cwd))
            for name, timed in runs.items():
                results[name].append((min(w for w, _ in timed), min(c for _, c in timed)))
        floor = results["after"][0]
        print(f"min of {options.runs} runs; wall s (CPU s); baseline {options.baseline}; "
              "over floor: after minus python -c 'import numpy', wall (CPU)")
        print(f"{'command':<44} {'before':>14} {'after':>14} {'over floor':>14} "
              f"{'target':>10} {'ratio':>6}")
        for (label, _, target), before, after in zip(CASES, results["before"],
                                                      results["after"], strict=True):
            over = (after[0] - floor[0], after[1] - floor[1])
            verdict = "" if target is None else (f"<{target:.1f} " +
                                                 ("ok" if over[0] < target else "MISSED"))
            print(f"{label:<44} {before[0]:6.2f} ({before[1]:5.2f}) {after[0]:6.2f} "
                  f"({after[1]:5.2f}) {over[0]:6.2f} ({over[1]:5.2f}) {verdict:>10} "
                  f"{before[0] / after[0]:6.1f}")
        for case, (label, args, target) in enumerate(COLD):
            cold_runs: dict[str, list] = {name: [] for name in trees}
            for k in range(options.cold_runs):
                for name, tree in trees.items():
                    env = _env(tree, folder / f"numba-cold-{name}-{case}-{k}", folder)
                    cwd = folder / f"cold-{name}-{case}-{k}"
                    cwd.mkdir()
                    cold_runs[name].append(_timed(_command(args), env, cwd, check=False))
            cold = {}
            for name, timed in cold_runs.items():
                ok = [r for r in timed if r is not None]
                cold[name] = (min(w for w, _ in ok), min(c for _, c in ok)) if ok else None
            text = {n: "failed" if v is None else f"{v[0]:6.2f} ({v[1]:5.2f})"
                    for n, v in cold.items()}
            ratio = ("" if None in cold.values()
                     else f"{cold['before'][0] / cold['after'][0]:6.1f}")
            verdict = f"<{target:.0f} " + ("ok" if cold["after"] and cold["after"][0] < target
                                          else "MISSED")
            print(f"{label:<44} {text['before']:>14} {text['after']:>14} {'':>14} "
                  f"{verdict:>10} {ratio:>6}")
    finally:
        subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force",
                        str(folder / "baseline")], capture_output=True)
        shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    main()
