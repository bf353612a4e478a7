"""Jacobian rows of design-chain study targets: exact (the candidate's
design point as Jets through the chain, suspkit.study.design_targets) against
the central differences of the whole chain the study took before (two chain
runs per variable, step 1e-3 mm), on the seed-002 vehicle (EcoPRT) with five
variables and fifteen design targets, measured in the same run; with the
largest difference between the two (relative to each row's largest entry).

Run: ``python bench/design_jacobian.py``."""

from __future__ import annotations

import shutil
import sys
import tempfile
from pathlib import Path

import numpy as np
from timing import best_of

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))

from test_study_exact_design import OUTPUTS, study  # noqa: E402

from suspkit.study.design_targets import design_jacobian, design_outputs, with_corner  # noqa: E402
from suspkit.study.evaluate import candidate, candidate_axle, seeds  # noqa: E402


def main() -> None:
    folder = Path(tempfile.mkdtemp())
    try:
        s = study(folder)
        x = np.array([3.0, -2.0, 0.7, 8.0, 1.5])
        corner = candidate(s, x)

        def exact():
            vehicle = with_corner(s.vehicle, s.axle, corner)
            return design_jacobian(vehicle, s.axle, candidate_axle(s, corner), seeds(s, x))[1]

        def differences(h=1e-3):
            rows = {k: np.zeros(len(x)) for k in OUTPUTS}
            for i in range(len(x)):
                step = h * np.eye(len(x))[i]
                up = design_outputs(with_corner(s.vehicle, s.axle, candidate(s, x + step)))
                down = design_outputs(with_corner(s.vehicle, s.axle, candidate(s, x - step)))
                for k in OUTPUTS:
                    rows[k][i] = (up[k] - down[k]) / (2 * h)
            return rows

        t_exact, _ = best_of(exact, 5)
        t_fd, _ = best_of(differences, 3)
        e, d = exact(), differences()
        worst = max(np.abs(e[k] - d[k]).max() / np.abs(d[k]).max() for k in OUTPUTS)
        print(f"design-target Jacobian, {len(x)} variables, {len(OUTPUTS)} targets")
        print(f"  exact (Jets through the chain):   {1e3 * t_exact:8.1f} ms")
        print(f"  central differences (2n chains):  {1e3 * t_fd:8.1f} ms")
        print(f"  ratio differences / exact:        {t_fd / t_exact:8.2f}")
        print(f"  largest relative difference:      {worst:.2e}")
    finally:
        shutil.rmtree(folder)


if __name__ == "__main__":
    main()
