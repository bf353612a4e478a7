"""The golden-series comparison (tests/golden_series.py) passes last-digit noise
and fails a real change."""

import numpy as np

from tests import golden_series


def test_noise_passes_and_a_change_fails(tmp_path, monkeypatch):
    monkeypatch.setattr(golden_series, "GOLDEN", tmp_path)
    t = np.linspace(0.0, 2.0, 41)
    series = {"time_s": t, "roll_deg": np.sin(t), "fz_N": 4000.0 + 300.0 * np.cos(t)}
    monkeypatch.setenv("SUSPKIT_REGEN_GOLDEN", "1")
    assert golden_series.series_differences("demo", series) == []
    monkeypatch.delenv("SUSPKIT_REGEN_GOLDEN")
    noisy = {k: v * (1.0 + 1e-12) for k, v in series.items()}
    assert golden_series.series_differences("demo", noisy) == []
    changed = dict(series, fz_N=series["fz_N"] + np.where(t > 1.0, 1.0, 0.0))
    found = golden_series.series_differences("demo", changed)
    assert found and found[0].startswith("row 30 fz_N")
    assert golden_series.series_differences("demo", {k: v[:-1] for k, v in series.items()})
    assert golden_series.series_differences("missing", series)[0].startswith("no golden")
