"""``suspkit simulate`` with the heavy-vehicle models: the model from the vehicle file or
``--model`` (suspkit.models registry), outputs, and one-line errors with exit 2."""

import json

import pytest

from suspkit import models
from suspkit.errors import SuspkitInputError
from suspkit.vehicle import load_vehicle
from tests.cli_run import run_cli

TRUCK = "hardpoints/heavy_truck.toml"


def test_file_model_runs_the_paper_slalom_and_writes_its_plots(capsys, tmp_path):
    res = run_cli(capsys, "simulate", TRUCK, "--maneuver", "sine-slalom", "--speed-kmh", "60",
                  "--steer-deg", "2", "--out", tmp_path)
    assert res.code == 0, res.output
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["model"] == "heavy-6dof-m1"
    assert "Goodyear G275 MSA 335/65R22.5" in summary["tire_source"]["front"]
    assert 0.6 < summary["max_roll_deg"] < 0.8 and summary["rollover"] is False
    header = (tmp_path / "timeseries.csv").read_text().splitlines()[0].split(",")
    assert {"time_s", "roll_deg", "pitch_deg", "ay_g", "fz_fl_N", "y_m", "bounce_mm"} \
        <= set(header)
    for png in ("roll.png", "lateral_accel.png", "yaw_rate.png", "tire_loads.png",
                "pitch.png", "speed.png", "path.png"):
        assert (tmp_path / png).stat().st_size > 1000


def test_model_option_overrides_the_file(capsys, tmp_path):
    res = run_cli(capsys, "simulate", TRUCK, "--model", "heavy-6dof-m2", "--maneuver",
                  "crosswind", "--duration-s", "3", "--out", tmp_path)
    assert res.code == 0, res.output
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["model"] == "heavy-6dof-m2" and summary["max_roll_deg"] < 0.0


@pytest.mark.parametrize("args,match", [
    (["--model", "moon-6dof", "--maneuver", "straight"], "unknown model 'moon-6dof'"),
    (["--maneuver", "straight", "--variant", "1a"], "does not apply to model"),
    (["--maneuver", "rough-road"], "road input"),
    (["--maneuver", "straight", "--vary", "sprung_mass_kg=1:2:2"], "--vary runs"),
    (["--maneuver", "moonwalk"], "unknown manoeuvre"),
])
def test_bad_input_is_one_line_and_exit_2(capsys, tmp_path, args, match):
    res = run_cli(capsys, "simulate", TRUCK, *args, "--out", tmp_path)
    assert res.code == 2
    assert match in res.stderr and len(res.stderr.strip().splitlines()) == 1


def test_registry_resolves_file_model_and_names_a_bad_one(tmp_path):
    truck = load_vehicle(TRUCK)
    assert models.resolve(truck).name == "heavy-6dof-m1"
    literal = models.resolve(truck, "heavy-6dof-m2-literal")
    assert (literal.form, literal.m2_reading) == ("M2", "literal")
    bad = tmp_path / "bad.toml"
    bad.write_text(open(TRUCK).read().replace('model = "heavy-6dof-m1"', 'model = "m3"'))
    with pytest.raises(SuspkitInputError, match=r"bad.toml: model: unknown model 'm3'"):
        models.resolve(load_vehicle(bad))
    assert models.resolve(load_vehicle("hardpoints/ghike_shim.toml")).name == \
        models.DEFAULT_MODEL


@pytest.mark.parametrize("edit,match", [
    (('model = "heavy-6dof-m1"', "model = 3"), "model: must be a string"),
    (("frontal_area_m2 = 7.0", "frontal_area_m2 = -7.0"), "aero.frontal_area_m2"),
    (("drag_coefficient = 0.6", "drag_coef = 0.6"), "aero.drag_coef: unknown key"),
    (("unsprung_cg_height_mm = 500.0", "unsprung_cg_height_mm = true"),
     "mass.unsprung_cg_height_mm: must be a number"),
])
def test_bad_truck_file_names_file_and_key(tmp_path, edit, match):
    bad = tmp_path / "truck.toml"
    bad.write_text(open(TRUCK).read().replace(*edit))
    with pytest.raises(SuspkitInputError, match=match):
        load_vehicle(bad)


def test_unsprung_cg_height_sets_the_whole_vehicle_cg(tmp_path):
    """[mass] unsprung_cg_height_mm enters the combined CG: h = (M_s h_p + M_u h_u) / M."""
    truck = load_vehicle(TRUCK)
    assert truck.mass.unsprung_cg_height_m == pytest.approx(0.5)
    assert truck.mass.cg_height_m == pytest.approx((8000 * 1.35 + 1500 * 0.5) / 9500)
    low = tmp_path / "truck.toml"
    low.write_text(open(TRUCK).read().replace("unsprung_cg_height_mm = 500.0",
                                              "unsprung_cg_height_mm = 400.0"))
    assert load_vehicle(low).mass.cg_height_m == pytest.approx((8000 * 1.35 + 1500 * 0.4) / 9500)


def test_the_registry_holds_model_objects_with_what_applies_to_them():
    """``--model`` / ``model = "..."`` pick a registered object (no "module:function"
    strings): every one implements the protocol, says its options and manoeuvres, and
    the file's model key is read before the file is loaded."""
    assert all(isinstance(m, models.VehicleModel) for m in models.REGISTRY.values())
    heavy = models.get("heavy-6dof-m1")
    assert "sine_slalom" in heavy.maneuvers and "rough_road" not in heavy.maneuvers
    assert "crosswind" not in models.get(models.DEFAULT_MODEL).maneuvers
    assert models.get(heavy) is heavy
    with pytest.raises(TypeError, match="does not implement"):
        models.register(object())
    assert models.resolve_file("hardpoints/ghike_shim.toml").name == models.DEFAULT_MODEL
    assert models.resolve_file(TRUCK) is heavy
    assert models.resolve_file("hardpoints/hydropneumatic_truck.toml").name == \
        "hydropneumatic-14dof"


def test_a_truck_file_needs_only_its_tracks(tmp_path):
    """Solid axles without corner files: the heavy model takes roll center 0, roll camber
    and roll steer 0 and the rate at the wheel when the file leaves them out; the same
    parameters as the shipped file, which gives them."""
    from suspkit.heavy.params import heavy_params_from_vehicle
    text = open(TRUCK).read()
    for key in ("roll_center_height_mm = 0.0", "motion_ratio = 1.0",
                "roll_camber_deg_per_deg = 0.0", "roll_steer_deg_per_deg = 0.0"):
        text = text.replace(key, "")
    short = tmp_path / "truck.toml"
    short.write_text(text)
    full, bare = (heavy_params_from_vehicle(load_vehicle(p)) for p in (TRUCK, short))
    assert bare.front == full.front and bare.rear == full.rear


def test_one_simulation_runs_the_file_model_with_the_library_slalom():
    """``sk.Simulation`` runs the vehicle file's model (before: always the 14-DOF one),
    the seed-003 slalom is a manoeuvre of the one library, and the run is the heavy
    model's own (the same signals as ``simulate_heavy`` on its parameters)."""
    import numpy as np

    import suspkit as sk
    from suspkit.dynamics.maneuvers import Steering, sine_slalom
    from suspkit.heavy.params import heavy_params_from_vehicle
    from suspkit.heavy.simulate import HeavyOptions, simulate_heavy

    truck = load_vehicle(TRUCK)
    sim = sk.Simulation(truck, sk.maneuvers.sine_slalom(speed_kmh=60, steer_deg=2,
                                                        settle_s=0.5))
    assert sim.model.name == "heavy-6dof-m1"
    result = sim.run()
    assert result.meta["description"].endswith(", M1")
    params = heavy_params_from_vehicle(truck)
    direct = simulate_heavy(params, sine_slalom(Steering(params.steering_ratio), speed_kmh=60,
                                                steer_deg=2, settle_s=0.5), HeavyOptions())
    np.testing.assert_array_equal(result["roll_deg"], direct["roll_deg"])
    m2 = sk.Simulation(truck, sim.spec, model="heavy-6dof-m2").run()
    assert m2.meta["description"].endswith(", M2 rigid")
