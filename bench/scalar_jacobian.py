"""Jacobian rows of a study's design-chain and load targets: exact (the
design point as Jets through the chain, suspkit.study.design_targets; the
statics differentiated implicitly, suspkit.study.statics_jet) against the
central differences of the whole chain and load analysis the study took
before (two runs per variable, step 1e-3 mm), measured in the same run on
the seed-002 vehicle (EcoPRT) with five variables, fifteen design targets and
three load targets (peak tie-rod, spring and rack force in a 1.5 g turn over
+-20 mm, 3 states); with the largest difference between the two (relative to
each row's largest entry).

Run: ``python bench/scalar_jacobian.py``."""

from __future__ import annotations

import shutil
import sys
import tempfile
from pathlib import Path

import numpy as np
from timing import best_of

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))

from test_study_exact_design import X, study  # noqa: E402

from suspkit.study.evaluate import _scalar_rows, candidate, candidate_axle  # noqa: E402
from suspkit.study.spec import load_study  # noqa: E402

LOADS = "".join(f'[[target]]\nload = "{c}"\ncase = "cornering_outer"\nvalue = 1.0\n'
                for c in ("tie_rod_N", "spring_N", "rack_force_N"))


def main() -> None:
    folder = Path(tempfile.mkdtemp())
    try:
        study(folder)
        path = folder / "study.toml"
        path.write_text(path.read_text() + LOADS)
        s = load_study(path)
        x = X

        def rows(kind):
            return [k for k, t in enumerate(s.targets) if t.kind == kind]

        def exact():
            corner = candidate(s, x)
            return _scalar_rows(s, x, corner, candidate_axle(s, corner), True)[1]

        def differences(h=1e-3):
            out = {}
            for i in range(len(x)):
                step = h * np.eye(len(x))[i]
                values = []
                for moved in (x + step, x - step):
                    corner = candidate(s, moved)
                    values.append(_scalar_rows(s, moved, corner, candidate_axle(s, corner),
                                               False)[0])
                for k in values[0]:
                    out.setdefault(k, np.zeros(len(x)))[i] = (values[0][k] - values[1][k]) \
                        / (2 * h)
            return out

        t_exact, _ = best_of(exact, 3)
        t_fd, _ = best_of(differences, 2)
        e, d = exact(), differences()
        print(f"design- and load-target Jacobian rows: {len(x)} variables, "
              f"{len(rows('design'))} design + {len(rows('load'))} load targets")
        print(f"  exact:                       {1e3 * t_exact:8.1f} ms")
        print(f"  central differences (2n):    {1e3 * t_fd:8.1f} ms")
        print(f"  ratio differences / exact:   {t_fd / t_exact:8.2f}")
        for kind in ("design", "load"):
            worst = max(np.abs(e[k] - d[k]).max() / np.abs(d[k]).max() for k in rows(kind))
            print(f"  largest relative difference, {kind}: {worst:.2e}")
    finally:
        shutil.rmtree(folder)


if __name__ == "__main__":
    main()
