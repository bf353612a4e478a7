"""Roll-sweep sensitivities at fixed body roll against Richardson-extrapolated
central differences of full roll-sweep re-solves (the opposite travel found
again by the sweep's Newton each time)."""

import numpy as np
import pytest

from suspkit.hardpoints import load_corner
from suspkit.study.implicit import Parameters
from suspkit.study.sensitivity import roll_sensitivity
from suspkit.sweep import roll_sweep

ROLLS = np.array([-2.0, 0.5, 3.0])


@pytest.mark.parametrize("name", ["ecoprt_front", "pullrod_fsae", "macpherson_hatchback"])
def test_roll_sensitivity_matches_re_solves(name):
    corner = load_corner(f"hardpoints/{name}.toml")
    sens = roll_sensitivity(corner, ROLLS)
    params = Parameters.of(corner)
    assert "camber_ground_deg_left" in sens.columns and "toe_deg_right" in sens.columns
    # every third parameter and the wheel ones (design references in the columns)
    chosen = sorted(set(range(0, len(params), 3)) | set(range(len(params) - 6, len(params))))
    for j in chosen:
        def central(h, j=j):
            up, down = params.values.copy(), params.values.copy()
            up[j] += h
            down[j] -= h
            a, b = roll_sweep(params.corner(corner, up), ROLLS), roll_sweep(
                params.corner(corner, down), ROLLS)
            return np.stack([(np.asarray(a[c]) - np.asarray(b[c])) / (2 * h)
                             for c in sens.columns], axis=1)
        fd = (4 * central(1.25e-4) - central(2.5e-4)) / 3
        scale = np.nanmax(np.abs(sens.derivative), axis=(0, 2)) + 1e-12
        error = np.nanmax(np.abs(fd - sens.derivative[:, :, j]), axis=0) / scale
        assert np.all(error < 1e-6), (params.names[j], sens.columns[int(np.argmax(error))])


def test_sensitivity_cli_roll_writes_its_report(capsys, tmp_path):
    from cli_run import run_cli

    out = tmp_path / "s"
    result = run_cli(capsys, "sensitivity", "hardpoints/ecoprt_front.toml", "--bump=-20:20",
                     "--steps", "3", "--roll=-2:2", "--out", str(out))
    assert result.code == 0, result.stderr
    for name in ("roll_sensitivities.csv", "roll_ranked.csv", "roll_heatmap.png"):
        assert (out / name).stat().st_size > 0
    bad = run_cli(capsys, "sensitivity", "hardpoints/ecoprt_front.toml", "--roll=2:x",
                  "--out", str(tmp_path / "b"))
    assert bad.code == 2 and "--roll" in bad.stderr
