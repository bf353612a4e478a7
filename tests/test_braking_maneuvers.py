"""The braking manoeuvres are one library (suspkit.dynamics.maneuvers): the
hydro-pneumatic truck's braking in a turn and split-mu braking are the
library's with seed 004's values (eq. (5) brake pulse, its brake split by the
static axle loads), and their time series, like the 14-DOF's, are those of
the code before (golden series recorded from it, the truck's own builders:
tests/golden_series.py, compared at its tolerance)."""

from functools import partial
from pathlib import Path

import numpy as np
import pytest

import suspkit as sk
from suspkit.dynamics import model as mdl
from suspkit.dynamics.maneuvers import brake_pulse, build_maneuver
from suspkit.dynamics.vehicle_params import params_from_vehicle
from suspkit.errors import SuspkitInputError
from suspkit.hydropneumatic import maneuvers as hm
from suspkit.struts.truck import load_truck
from tests.cli_run import run_cli
from tests.golden_series import csv_columns, series_differences

TRUCK = "hardpoints/hydropneumatic_truck.toml"
#: the runs whose timeseries.csv is pinned by a golden series (recorded before the change)
BEFORE = [(TRUCK, "braking-in-turn"), (TRUCK, "split-mu"), ("hardpoints/ecoprt.toml", "split-mu")]


@pytest.mark.parametrize("file, maneuver", BEFORE)
def test_the_braking_time_series_are_those_of_before(capsys, tmp_path, file, maneuver):
    res = run_cli(capsys, "simulate", file, "-m", maneuver, "--out", tmp_path)
    assert res.code == 0, res.output
    name = f"{Path(file).stem}-{maneuver}"
    assert not series_differences(name, csv_columns(tmp_path / "timeseries.csv"))


def test_the_truck_has_no_braking_builders_of_its_own():
    """Its braking manoeuvres are the library's builders with seed 004's values."""
    for name in ("braking_in_turn", "split_mu_braking", "brake_pulse", "_braking"):
        assert not hasattr(hm, name), name
    truck = load_truck(TRUCK)
    for key, name in (("braking-in-turn", "braking_in_turn"), ("split-mu", "split_mu")):
        mine = hm.BUILDERS[key](truck)
        library = build_maneuver(name, None, brakes=partial(hm._axle_torques, truck),
                                 **hm.SEED004_OPTIONS[name])
        np.testing.assert_array_equal(mine.schedule, library.schedule)
        np.testing.assert_array_equal(mine.schedule_t, library.schedule_t)
        assert (mine.max_step_s, mine.stop_speed_m_s) == (0.005, 0.5)


def test_the_seed004_pulse_is_an_option_of_the_library():
    """On a 14-DOF car: eq. (5)'s flat-topped pulse of 4 s from t_brake_s (the
    ramp's full torque in the middle, 1/e of it at the pulse's end, none at the
    end of the run), where the default ramp holds;
    an unknown pulse is an error naming the option."""
    params = params_from_vehicle(sk.load_vehicle("hardpoints/ghike_shim.toml"))
    pulse = sk.maneuvers.split_mu(brake_pulse="seed004", brake_s=4.0, t_brake_s=0.5,
                                  duration_s=6.0).build(params)
    held = sk.maneuvers.split_mu(t_brake_s=0.5, duration_s=6.0).build(params)
    brake = mdl.BRAKE_COL
    full = held.schedule[-1, brake]
    assert full > 0.0
    assert np.interp(2.5, pulse.schedule_t, pulse.schedule[:, brake]) == pytest.approx(
        full, rel=1e-12)
    edge = np.interp(4.5, pulse.schedule_t, pulse.schedule[:, brake])
    assert edge == pytest.approx(np.exp(-1.0) * full, rel=1e-12)   # |b5 (t - b7/2)| = 1
    assert pulse.schedule[-1, brake] < 1e-6 * full
    assert brake_pulse(2.0, 1.0) == pytest.approx(1.0) and brake_pulse(4.3, 1.0) < 1e-6
    with pytest.raises(SuspkitInputError, match="brake_pulse.*brake pulse 'square'"):
        sk.maneuvers.split_mu(brake_pulse="square").build(params)
