"""Every simulation starts in static equilibrium on the road under it; rough
roads are two coherent tracks of one isotropic surface; summary.json is strict
JSON (no NaN) however short the run."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from cli_run import run_cli
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.special import k1

from suspkit.dynamics import model as mdl
from suspkit.dynamics.integrate import rhs_single, simulate
from suspkit.dynamics.maneuvers import ISO8608_CLASSES, build_maneuver, iso8608_profile
from suspkit.dynamics.model import VARIANTS, ModelOptions, static_state
from suspkit.dynamics.params import pack
from suspkit.dynamics.vehicle_params import params_from_vehicle
from suspkit.vehicle import load_vehicle

GHIKE = Path(__file__).resolve().parents[1] / "hardpoints" / "ghike_shim.toml"
CAR = params_from_vehicle(load_vehicle(GHIKE))    # the appendix car, as the CLI builds it
ROW = pack(CAR)[0]


def _derivative_at_start(maneuver, options=ModelOptions()):
    x = static_state(ROW, maneuver.speed_m_s, road=maneuver.road)
    dx = rhs_single(0.0, x, ROW, options.vector(), maneuver.schedule_t, maneuver.schedule,
                    maneuver.controller(), maneuver.path, maneuver.road, np.zeros((2, 4, 2)))
    dx[mdl.XPOS] -= maneuver.speed_m_s          # the car rolls forward at its speed
    return x, dx


@settings(max_examples=40)
@given(seed=st.integers(0, 2 ** 32 - 1), road_class=st.sampled_from(ISO8608_CLASSES),
       speed_kmh=st.floats(5.0, 150.0), variant=st.sampled_from(list(VARIANTS)))
def test_every_derivative_is_zero_at_the_start_on_any_road(seed, road_class, speed_kmh, variant):
    man = build_maneuver("rough_road", CAR.steering_ratio, ROW, road_class=road_class,
                         speed_kmh=speed_kmh, seed=seed, duration_s=1.0)
    x, dx = _derivative_at_start(man, ModelOptions(variant=variant))
    assert np.max(np.abs(dx)) < 1e-8
    # and each wheel carries its static load on the road under it
    zroad = np.zeros(4)
    mdl.road_under_wheels(x, ROW, man.road, zroad)
    for i in range(4):
        base = mdl.P.FRONT if i < 2 else mdl.P.REAR
        assert x[mdl.XT + i] + zroad[i] == pytest.approx(ROW[base + mdl.P.XTI], abs=1e-12)


def test_the_start_has_the_static_wheel_loads_on_a_class_h_road():
    man = build_maneuver("rough_road", CAR.steering_ratio, ROW, road_class="H",
                         speed_kmh=30.0, duration_s=0.2)
    res = simulate(CAR, man)
    # seed spec 5.4: 5022.72 N front, 3610.08 N rear per wheel (the road was not in
    # the initial state: 13631 / 0 / 3610 / 3610 N)
    fz0 = [res[f"fz_{c}_N"][0] for c in mdl.CORNERS]
    np.testing.assert_allclose(fz0, [5022.72, 5022.72, 3610.08, 3610.08], atol=1e-6)


@pytest.mark.parametrize("seed", [0, 1])
def test_a_class_h_road_at_walking_pace_does_not_roll_the_appendix_car_over(seed):
    # class H: 0.6 m rms elevation, cross-slopes up to ~30 deg; the car follows it
    man = build_maneuver("rough_road", CAR.steering_ratio, ROW, road_class="H",
                         speed_kmh=5.0, seed=seed, duration_s=8.0)
    summary = simulate(CAR, man).summary()
    assert summary["rollover"] is False, summary
    assert summary["duration_s"] == pytest.approx(8.0)


def test_wheels_leaving_a_rough_road_are_no_tip_up():
    """At 30 km/h on class H the wheels leave the road within 0.5 s; the run went on
    past 0.76 s, where two lifted wheels of one side once counted as a rollover."""
    man = build_maneuver("rough_road", CAR.steering_ratio, ROW, road_class="H",
                         speed_kmh=30.0, duration_s=1.2)
    summary = simulate(CAR, man).summary()
    assert summary["first_lift_off_s"] < 0.5
    assert summary["rollover"] is False and summary["duration_s"] == pytest.approx(1.2)


def test_road_tracks_have_the_isotropic_coherence():
    track = 1.5
    prof = iso8608_profile("C", 4000.0, track_m=track, seed=3)
    left, right = prof[:, 1] - prof[:, 1].mean(), prof[:, 2] - prof[:, 2].mean()
    spec_l, spec_r = np.fft.rfft(left), np.fft.rfft(right)
    freq = np.fft.rfftfreq(left.size, d=prof[1, 0] - prof[0, 0])
    for low, high in ((0.02, 0.05), (0.2, 0.4), (1.0, 2.0)):
        band = (freq >= low) & (freq <= high)
        cross = np.sum((spec_l[band] * np.conj(spec_r[band])).real)
        coherence = cross / np.sqrt(np.sum(np.abs(spec_l[band]) ** 2)
                                    * np.sum(np.abs(spec_r[band]) ** 2))
        n = freq[band]
        x = 2 * np.pi * n * track
        expected = np.sum(x * k1(x) * n ** -2) / np.sum(n ** -2)   # PSD-weighted mean
        assert coherence == pytest.approx(expected, abs=0.08)


def test_short_rough_road_run_writes_strict_json(capsys, tmp_path):
    out = tmp_path / "out"
    result = run_cli(capsys, "simulate", GHIKE, "-m", "rough-road", "--duration-s=0.5",
                     "--out", out)
    assert result.code == 0, result.output
    text = (out / "summary.json").read_text()
    summary = json.loads(text, parse_constant=lambda name: pytest.fail(f"{name} in JSON"))
    ride = summary["ride"]
    assert ride["skip_s"] == pytest.approx(0.25)
    assert np.isfinite(ride["rms_body_vertical_accel_m_s2"])
    assert all(np.isfinite(v) for v in ride["rms_travel_mm"].values())
