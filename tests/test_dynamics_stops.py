"""Bump and droop stops of the 14-DOF model: zero inside their travel, the
closed-form force and energy beyond it, the static equilibrium untouched, the
vehicle-file keys, and the class-H ISO 8608 road they exist for."""

import numpy as np
import pytest
from scipy.integrate import quad

from suspkit.dynamics import model as mdl
from suspkit.dynamics import params as P
from suspkit.dynamics.integrate import rhs_single, simulate
from suspkit.dynamics.maneuvers import build_maneuver
from suspkit.dynamics.model import ModelOptions, static_state, stop_force
from suspkit.dynamics.params import ghike_shim_appendix, pack
from suspkit.dynamics.vehicle_params import params_from_vehicle
from suspkit.errors import SuspkitInputError
from suspkit.vehicle import load_vehicle

CAR = ghike_shim_appendix()
STOPS = {"bump_stop_travel_m": 0.060, "droop_stop_travel_m": 0.080}
STOPPED = CAR.with_values(front=STOPS, rear=STOPS)
CUBIC = P.STOP_CUBIC_TRAVEL_M


def _closed_form(e, k):
    return k * e * (1.0 + (e / CUBIC) ** 2)


def test_stop_force_is_zero_inside_and_the_closed_form_beyond():
    kb, kd = 350000.0, 200000.0
    for z in np.linspace(-0.080, 0.060, 29):
        assert stop_force(z, 0.060, 0.080, kb, kd) == 0.0
    for e in (1e-4, 0.005, 0.010, 0.030):
        assert stop_force(0.060 + e, 0.060, 0.080, kb, kd) == pytest.approx(_closed_form(e, kb))
        assert stop_force(-0.080 - e, 0.060, 0.080, kb, kd) == pytest.approx(
            -_closed_form(e, kd))
    # 10 mm in: the cubic term equals the linear one, twice the linear force
    assert stop_force(0.070, 0.060, 0.080, kb, kd) == pytest.approx(2 * kb * 0.010)
    assert stop_force(0.5, 0.060, 0.080, 0.0, 0.0) == 0.0            # rates 0: no stops


@pytest.mark.parametrize("e", [0.004, 0.020, 0.045])
def test_stop_work_is_its_potential_energy(e):
    # V(z) = integral of the stop force over the travel from inside the stops
    k = 350000.0
    work, _ = quad(lambda z: stop_force(z, 0.060, 0.080, k, k), 0.060, 0.060 + e)
    assert work == pytest.approx(k * (e ** 2 / 2 + e ** 4 / (4 * CUBIC ** 2)), rel=1e-10)
    work, _ = quad(lambda z: stop_force(z, 0.060, 0.080, k, k), -0.080, -0.080 - e)
    assert work == pytest.approx(k * (e ** 2 / 2 + e ** 4 / (4 * CUBIC ** 2)), rel=1e-10)


def test_default_is_no_stop_and_the_default_rate_is_ten_wheel_rates():
    row, stopped = pack(CAR)[0], pack(STOPPED)[0]
    for base in (P.FRONT, P.REAR):
        assert row[base + P.KBUMP] == row[base + P.KDROOP] == 0.0
        assert stopped[base + P.KBUMP] == stopped[base + P.KDROOP] == \
            P.STOP_RATE_FACTOR * row[base + P.KS]
        assert stopped[base + P.ZBUMP] == 0.060 and stopped[base + P.ZDROOP] == 0.080


def _rhs(row, x, man, options=ModelOptions()):
    return rhs_single(0.0, x, row, options.vector(), man.schedule_t, man.schedule,
                      man.controller(), man.path, man.road, np.zeros((2, 4, 2)))


@pytest.mark.parametrize("variant", ["1", "1b"])
def test_static_equilibrium_is_unchanged_by_the_stops(variant):
    man = build_maneuver("straight", 16.0, speed_kmh=50.0)
    row = pack(STOPPED)[0]
    x = static_state(row, man.speed_m_s)
    dx = _rhs(row, x, man, ModelOptions(variant=variant))
    np.testing.assert_array_equal(dx, _rhs(pack(CAR)[0], x, man, ModelOptions(variant=variant)))
    dx[mdl.XPOS] -= man.speed_m_s
    assert np.max(np.abs(dx)) < 1e-9


@pytest.mark.parametrize("corner", range(4))
@pytest.mark.parametrize("travel", [0.059, 0.061, 0.075, -0.079, -0.081, -0.100])
def test_a_stop_acts_on_the_wheel_only_beyond_its_travel(corner, travel):
    # without the unsprung inertia coupling (1b) the wheel's vertical acceleration
    # carries -F_stop / m_u exactly
    man = build_maneuver("straight", 16.0, speed_kmh=50.0)
    options = ModelOptions(variant="1b")
    free, stopped = pack(CAR)[0], pack(STOPPED)[0]
    x = static_state(free, man.speed_m_s)
    x[mdl.ZS + corner] = travel
    delta = _rhs(stopped, x, man, options) - _rhs(free, x, man, options)
    base = P.FRONT if corner < 2 else P.REAR
    k = P.STOP_RATE_FACTOR * free[base + P.KS]
    e = travel - 0.060 if travel > 0 else travel + 0.080
    force = _closed_form(e, k) if (travel > 0.060 or travel < -0.080) else 0.0
    assert delta[mdl.WU + corner] == pytest.approx(-force / free[base + P.MU], abs=1e-9)
    others = [mdl.WU + i for i in range(4) if i != corner]
    np.testing.assert_allclose(delta[others], 0.0, atol=1e-9)
    assert (np.max(np.abs(delta)) == 0.0) == (force == 0.0)


def _ghike_file(tmp_path, front_lines: str):
    text = open("hardpoints/ghike_shim.toml").read()
    text = text.replace("[front]\n", "[front]\n" + front_lines + "\n", 1)
    path = tmp_path / "ghike_stops.toml"
    path.write_text(text)
    return path


def test_vehicle_file_stop_keys_reach_the_model(tmp_path):
    path = _ghike_file(tmp_path, "bump_stop_travel_mm = 60.0\ndroop_stop_travel_mm = 80.0\n"
                                 "droop_stop_rate_N_per_m = 123456.0")
    params = params_from_vehicle(load_vehicle(path))
    assert params.front.bump_stop_travel_m == pytest.approx(0.060)
    assert params.front.droop_stop_travel_m == pytest.approx(0.080)
    assert params.front.bump_stop_rate_N_per_m is None
    assert params.front.droop_stop_rate_N_per_m == 123456.0
    assert params.rear.bump_stop_travel_m is None
    row = pack(params)[0]
    assert row[P.FRONT + P.KBUMP] == 350000.0 and row[P.FRONT + P.KDROOP] == 123456.0
    assert row[P.REAR + P.KBUMP] == 0.0


@pytest.mark.parametrize("lines, match", [
    ("bump_stop_travel_mm = -5.0", r"front\.bump_stop_travel_mm: must be > 0"),
    ("bump_stop_travel_mm = 5000.0", r"front\.bump_stop_travel_mm: must be between 1 and 1000"),
    ("droop_stop_travel_mm = 'x'", r"front\.droop_stop_travel_mm: must be a number"),
    ("bump_stop_rate_N_per_m = 1e6", r"front\.bump_stop_rate_N_per_m: needs bump_stop_travel"),
    ("droop_stop_rate_N_per_m = 0.0", r"front\.droop_stop_rate_N_per_m: needs droop_stop_trav"),
])
def test_bad_stop_keys_are_one_line_errors(tmp_path, lines, match):
    with pytest.raises(SuspkitInputError, match=match) as err:
        load_vehicle(_ghike_file(tmp_path, lines))
    assert "\n" not in str(err.value)


def _rough(params, seed):
    man = build_maneuver("rough_road", 20.0, pack(params)[0], road_class="H", speed_kmh=30.0,
                         duration_s=8.0, seed=seed)
    res = simulate(params, man)
    travel = np.array([res[f"travel_{c}_mm"] for c in mdl.CORNERS])
    return res.summary()["rollover_s"], np.max(np.abs(travel))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_class_h_road_stops_hold_the_travel(seed):
    # Class H at 30 km/h (Gd(n0) = 0.262 m^3): left-right height differences of 0.4-1.0 m
    # and slopes to 1.8 in the first 20 m. Without stops the wheels travel 350-600 mm and
    # the car rolls over in every seed; with 60 / 80 mm stops the travel stays within
    # ~35 mm of a stop. Seed 2 then runs the 8 s upright; seeds 0 and 1 still tip
    # (1.6 s, 2.2 s) where the road's cross-slope reaches 33 / 24 deg: terrain, not
    # suspension travel (docs/dynamics.md).
    rolled_free, travel_free = _rough(CAR, seed)
    rolled, travel = _rough(STOPPED, seed)
    assert travel_free > 250.0 and rolled_free is not None
    assert travel < 80.0 + 35.0
    assert (rolled is None) == (seed == 2)
