"""Tolerance-mode extras: the shop preset (every coordinate of every point)
and the nominal nudge that maximises the linearised yield, verified by Monte
Carlo through the full solve against the closed-form normal band
probability."""

import shutil
import textwrap
from pathlib import Path

import numpy as np
from scipy.stats import norm

from suspkit.study.evaluate import evaluate
from suspkit.study.runner import run_study
from suspkit.study.spec import PRESETS_MM, load_study
from suspkit.study.store import Store

HP = Path(__file__).resolve().parent.parent / "hardpoints"


def study_file(folder: Path, body: str) -> Path:
    shutil.copy(HP / "ecoprt_front.toml", folder / "front.toml")
    path = folder / "study.toml"
    path.write_text('corner = "front.toml"\nmode = "tolerance"\n' + textwrap.dedent(body))
    return path


def test_fs_shop_preset_tolerances_every_point_and_agrees_with_monte_carlo(tmp_path):
    study = load_study(study_file(tmp_path, '''
        [sweep]
        bump_mm = [-20, 20]
        steps = 3
        [[variable]]
        points = "uca_outer"
        axis = "z"
        tolerance_mm = 0.2
        [[target]]
        column = "camber_deg"
        value = 0.0
        tolerance = 0.5
        [tolerance]
        preset = "fs-shop"
        samples = 128
        '''))
    n_points = len(study.corner.points)
    assert len(study.variables) == 3 * n_points           # uca_outer.z declared, not doubled
    tolerances = {v.name: v.tolerance for v in study.variables}
    assert tolerances["uca_outer.z"] == 0.2
    assert sum(t == PRESETS_MM["fs-shop"] for t in tolerances.values()) == 3 * n_points - 1
    result = run_study(study, Store(tmp_path / "s.sqlite", "k", resume=False))
    for mc, lin in zip(result.mc_variance, result.linear_variance, strict=True):
        np.testing.assert_allclose(mc, lin, rtol=0.15, atol=1e-12)  # camber at design: fixed


def test_nudge_centres_the_band_and_monte_carlo_confirms_the_yield(tmp_path):
    body = '''
        [sweep]
        bump_mm = [-10, 10]
        steps = 3
        [[variable]]
        points = ["lca_front", "lca_rear"]
        axis = "z"
        bounds_mm = [-5, 5]
        tolerance_mm = {tol}
        [[target]]
        column = "roll_center_height_mm"
        travel_mm = [-1, 1]
        value = {value}
        tolerance = 1.0
        [tolerance]
        samples = 256
        nudge = true
        '''
    probe = load_study(study_file(tmp_path, body.format(tol=0.1, value=0.0)))
    # the lower pivot axis raised: the roll-center height moves about 4 mm per mm
    nominal = evaluate(probe, -1, [0.0], jacobian=True)
    height = nominal.values[0][0]
    slope = nominal.jacobian[0, 0] * 1.0                # mm per mm
    band = 1.0
    tol = 3 * band / abs(slope)                         # spread of the height = the band
    text = body.format(tol=float(tol), value=float(height + band))
    study = load_study(study_file(tmp_path, text))
    result = run_study(study, Store(tmp_path / "s.sqlite", "k", resume=False))
    n = result.nudge
    np.testing.assert_allclose(n.x[0], band / slope, rtol=0.02)   # centres the band
    assert abs(n.linear_yield_before - (norm.cdf(0.0) - norm.cdf(-2.0))) < 1e-3
    after = 2 * norm.cdf(1.0) - 1                        # 0.683
    assert abs(n.linear_yield_after - after) < 1e-3
    assert n.yield_ci[0] <= after <= n.yield_ci[1]       # the full solve agrees
    assert result.yield_ci[0] <= norm.cdf(0.0) - norm.cdf(-2.0) <= result.yield_ci[1]
    assert n.yield_fraction > result.yield_fraction
