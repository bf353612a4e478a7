"""``suspkit simulate`` as a user meets it: the default output folder, report.html, the
shipped EcoPRT's steering ratio, a readable --help, a heavy model on a car file (tire
data range, no empty cells); ``design`` on the seed-004 truck file:
tests/test_truck_vehicle_file.py."""

import csv
import json
import os

from tests.cli_run import run_cli

ECOPRT = "hardpoints/ecoprt.toml"


def _empty_cells(path):
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    return sum(cell == "" for row in rows[1:] for cell in row), rows[0]


def test_default_folder_is_out_stem_simulate_with_a_report(capsys, tmp_path, monkeypatch):
    # it wrote ./simulate_out, where every other command writes out/<stem...>, and no HTML
    here = os.getcwd()
    monkeypatch.chdir(tmp_path)
    res = run_cli(capsys, "simulate", os.path.join(here, ECOPRT), "--maneuver", "step-steer",
                  "--duration-s", "1")
    assert res.code == 0, res.output
    out = tmp_path / "out" / "ecoprt_simulate"
    assert not (tmp_path / "simulate_out").exists()
    page = (out / "report.html").read_text()
    assert page.count('src="data:image/png;base64,') == 4
    assert 'href="timeseries.csv"' in page and 'href="summary.json"' in page
    assert "max_roll_deg" in page
    # the shipped EcoPRT has a steering ratio: the default 60 deg hand-wheel step runs
    summary = json.loads((out / "summary.json").read_text())
    assert summary["max_roll_deg"] > 0.0
    empty, header = _empty_cells(out / "timeseries.csv")
    assert empty == 0 and "hand_wheel_deg" in header


def test_without_a_steering_ratio_the_hand_wheel_column_is_left_out(capsys, tmp_path):
    text = open(ECOPRT).read()
    start = text.index("[steering]")
    end = text.index("[targets]")
    bare = tmp_path / "ecoprt.toml"
    bare.write_text((text[:start] + text[end:]).replace('"ecoprt_', '"'
                                                        + os.path.abspath("hardpoints")
                                                        + '/ecoprt_'))
    res = run_cli(capsys, "simulate", bare, "--maneuver", "step-steer", "--duration-s", "0.5",
                  "--out", tmp_path / "o")
    assert res.code == 2
    assert "--steer-deg" in res.stderr and "ratio" in res.stderr
    res = run_cli(capsys, "simulate", bare, "--maneuver", "step-steer", "--steer-deg", "2",
                  "--duration-s", "0.5", "--out", tmp_path / "o")
    assert res.code == 0, res.output
    empty, header = _empty_cells(tmp_path / "o" / "timeseries.csv")
    assert empty == 0 and "hand_wheel_deg" not in header


def test_help_has_no_markup_or_paper_equation_numbers(capsys):
    res = run_cli(capsys, "simulate", "--help")
    assert res.code == 0
    for text in ("``", "eqs ", "seed 000", "(MF)", " MF."):
        assert text not in res.stdout, text


def test_heavy_model_on_a_car_file_warns_about_its_tire_data(capsys, tmp_path):
    # the truck tire set's data covers 8.9-42.2 kN; EcoPRT's wheels carry 0.7-1.8 kN
    res = run_cli(capsys, "simulate", ECOPRT, "--model", "heavy-6dof-m1", "--maneuver",
                  "step-steer", "--steer-deg", "1", "--duration-s", "1", "--out",
                  tmp_path / "o")
    assert res.code == 0, res.output
    warnings = [line for line in res.stderr.splitlines() if line.startswith("warning:")]
    assert len(warnings) == 1
    assert warnings[0].startswith(f"warning: {ECOPRT}: front.tire.magic_formula: ")
    # 5000 N on a = 0.8 m, b = 0.978 m: 1375 N per front wheel, 1125 N per rear one
    assert "8.9-42.2 kN" in warnings[0] and "front 1.38 kN, rear 1.12 kN" in warnings[0]
    empty, _ = _empty_cells(tmp_path / "o" / "timeseries.csv")
    assert empty == 0
    summary = json.loads((tmp_path / "o" / "summary.json").read_text())
    assert any("outside its data" in note for note in summary["notes"])
    strict = run_cli(capsys, "simulate", ECOPRT, "--model", "heavy-6dof-m1", "--maneuver",
                     "step-steer", "--steer-deg", "1", "--duration-s", "1", "--strict",
                     "--out", tmp_path / "s")
    assert strict.code == 2 and not (tmp_path / "s").exists()


def test_heavy_truck_inside_its_tire_data_has_no_warning():
    from suspkit.heavy.params import heavy_params_from_vehicle, tire_data_warning
    from suspkit.vehicle import load_vehicle

    params = heavy_params_from_vehicle(load_vehicle("hardpoints/heavy_truck.toml"))
    assert tire_data_warning(params, "x") is None
    assert "warnings" not in params.meta
