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
    assert models.resolve(truck, "heavy-6dof-m2-literal").fixed == {"form": "M2",
                                                                     "m2_reading": "literal"}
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


def _own_loader(path):
    return {"read": str(path)}


def _echo_runner(vehicle, maneuver, inputs, *, mu, options):
    return vehicle, maneuver, inputs, mu, options


def test_a_model_with_its_own_file_layout_registers_a_loader(tmp_path):
    """A model whose file is not a vehicle file (its own layout) names its loader; the
    file's model key is read before the file is loaded; fixed options win."""
    path = tmp_path / "own.toml"
    path.write_text('model = "own-layout-test"\n[geometry]\nx = 1.0\n')
    models.register("own-layout-test", "tests.test_heavy_cli:_echo_runner", "test model",
                    options={"k": 1}, fixed={"form": "X"},
                    loader="tests.test_heavy_cli:_own_loader")
    try:
        entry = models.resolve_file(path)
        assert entry.name == "own-layout-test"
        vehicle = entry.read(path)
        assert entry.run(vehicle, "straight", {"speed_kmh": 50.0}, mu=0.5, options={"k": 2}) \
            == ({"read": str(path)}, "straight", {"speed_kmh": 50.0}, 0.5, {"k": 2, "form": "X"})
        with pytest.raises(SuspkitInputError, match="does not apply"):
            entry.run(vehicle, "straight", {}, options={"variant": "1a"})
    finally:
        del models.REGISTRY["own-layout-test"]
    assert models.resolve_file("hardpoints/ghike_shim.toml").name == models.DEFAULT_MODEL
    assert models.resolve_file(TRUCK).name == "heavy-6dof-m1"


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
