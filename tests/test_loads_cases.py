"""Load cases from a vehicle file, the analysis over travel, jacking forces and
the ``suspkit loads`` command (outputs, bad input)."""

import json
import os
import tomllib
from dataclasses import replace

import numpy as np
import pytest

from suspkit.hardpoints import load_corner
from suspkit.linkage import Linkage
from suspkit.loads.analysis import analyze
from suspkit.loads.cases import (
    BUILTIN,
    AxleLoading,
    LoadCase,
    case_load,
    jacking_force_N,
    lateral_forces,
    load_cases,
    loads_at,
)
from suspkit.loads.load import upright_wrench
from suspkit.loads.statics import Statics
from suspkit.vehicle import load_vehicle, vehicle_from_dict
from tests.cli_run import run_cli

G = 9.81             # suspkit.design.rates.G, as seed 002 (W = 5000 N)


@pytest.fixture(scope="module")
def ecoprt():
    vehicle = load_vehicle("hardpoints/ecoprt.toml")
    return vehicle, AxleLoading.of(vehicle, "front")


def test_case_magnitudes_from_the_vehicle(ecoprt):
    """Seed 002: W = 5000 N, a = 0.8 m, L = 1.778 m, h = 0.62 m, front brake share 0.7."""
    vehicle, front = ecoprt
    weight = vehicle.mass.total_kg * G
    static_wheel = weight * (1.778 - 0.8) / 1.778 / 2.0
    assert case_load(BUILTIN["static"], front).load.fz_N == pytest.approx(static_wheel)
    assert case_load(BUILTIN["bump"], front).load.fz_N == pytest.approx(3.0 * static_wheel)
    braking = case_load(BUILTIN["braking"], front).load
    assert braking.fz_N == pytest.approx(static_wheel + 1.5 * weight * 0.62 / (2 * 1.778))
    assert braking.fx_N == pytest.approx(-1.5 * weight * 0.7 / 2.0)
    assert braking.spin_torque_to_upright == 1.0          # outboard brakes by default
    pothole = case_load(BUILTIN["pothole"], front).load
    assert pothole.fx_N == pytest.approx(-2.0 * static_wheel)
    assert pothole.spin_torque_to_upright == pothole.spin_torque_to_chassis == 0.0


def test_lateral_cases_share_the_side_force_by_load(ecoprt):
    """Below lift-off: the axle's wheel loads add up to its load, the side
    forces to lateral_g x axle load, the transfer is the design chain's."""
    vehicle, front = ecoprt
    turn = LoadCase("turn", lateral_g=-0.3)
    outer = case_load(turn, front).load
    inner = case_load(replace(turn, lateral_g=0.3), front).load
    assert not case_load(turn, front).inside_wheel_lifted
    assert outer.fz_N + inner.fz_N == pytest.approx(front.axle_load_N)
    assert outer.fz_N - inner.fz_N == pytest.approx(2 * 0.3 * front.transfer_per_g_N)
    fy_left, fy_right = lateral_forces(turn, front)
    assert fy_left + fy_right == pytest.approx(-0.3 * front.axle_load_N)


def test_inside_wheel_lift_is_capped(ecoprt):
    _, front = ecoprt
    outer = case_load(BUILTIN["cornering_outer"], front)
    inner = case_load(BUILTIN["cornering_inner"], front)
    assert outer.inside_wheel_lifted and inner.inside_wheel_lifted
    assert inner.load.fz_N == 0.0 and inner.load.fy_N == 0.0
    assert outer.load.fz_N == pytest.approx(front.axle_load_N)


def test_jacking_force_by_virtual_work(ecoprt):
    """Jacking = sum of -Fy v_y / v_z; with a roll center above the ground the
    outside wheel's larger side force lifts the body, and it vanishes with
    equal side forces."""
    vehicle, front = ecoprt
    motion = Linkage(vehicle.front.corner).solve_path(0.0)
    v = motion.velocity_per_travel["contact"][0]
    assert v[1] / v[2] > 0.0                      # the contact moves outboard in bump
    assert jacking_force_N(motion, 0, -1000.0, -1000.0) == pytest.approx(0.0)
    fy_l, fy_r = lateral_forces(LoadCase("t", lateral_g=-0.3), front)
    jack = jacking_force_N(motion, 0, fy_l, fy_r)
    assert jack == pytest.approx(-(fy_l - fy_r) * v[1] / v[2])
    assert jack > 0.0


def test_bar_carries_its_share_by_virtual_work(tmp_path):
    """EcoPRT masses on the push-rod corner with its bar link: the bar torque
    makes the bar carry its roll-stiffness share of the elastic transfer."""
    data = tomllib.loads(open("hardpoints/ecoprt.toml").read())
    data["front"]["corner"] = os.path.abspath("hardpoints/pushrod_fsae.toml")
    data["rear"]["corner"] = os.path.abspath("hardpoints/ecoprt_rear.toml")
    data["front"]["tire"]["radius_mm"] = 228.0      # the push-rod corner's wheel
    del data["front"]["arb"]["motion_ratio"]
    data["front"]["tire"]["radius_mm"] = load_corner("hardpoints/pushrod_fsae.toml").wheel_radius_mm
    vehicle = vehicle_from_dict(data, source="veh", base_dir=tmp_path)
    front = AxleLoading.of(vehicle, "front")
    linkage = Linkage(vehicle.front.corner)
    motion = linkage.solve_path(np.array([-10.0, 0.0, 10.0]))
    cl = case_load(LoadCase("turn", lateral_g=-0.3), front)
    assert cl.bar_wheel_load_N > 0.0               # the outside wheel's bar pushes it down
    statics = Statics(linkage)
    for i, state in enumerate(motion):
        load = loads_at(cl, motion, i, linkage)
        result = statics.solve(state, load)
        axis = np.array([0.0, 1.0, 0.0])
        bar_power = 1000 * load.arb_torque_Nm * (axis @ motion.omega_per_travel["arb_arm"][i])
        vz = motion.velocity_per_travel["contact"][i][2]
        assert bar_power == pytest.approx(-cl.bar_wheel_load_N * vz)
        p = state.points_mm
        force, moment, _ = upright_wrench(load, p["contact"], p["wheel_center"],
                                          state.spin_axis)
        tire_power = (force @ motion.velocity_per_travel["contact"][i]
                      + moment @ motion.omega_per_travel["upright"][i])
        u = p["spring_outer"] - p["spring_inner"]
        u /= np.linalg.norm(u)
        spring_speed = u @ motion.velocity_per_travel["spring_outer"][i]
        assert tire_power + bar_power == pytest.approx(result.spring_force_N * spring_speed,
                                                       rel=1e-9)
        assert result.members_N["arb_link"] != 0.0


def test_envelope_is_the_extreme_of_the_tables(ecoprt):
    vehicle, _ = ecoprt
    cases = [BUILTIN[k] for k in ("static", "bump", "braking", "cornering_outer")]
    analysis = analyze(vehicle.front.corner, cases, np.linspace(-30.0, 30.0, 5),
                       vehicle=vehicle, axle="front")
    for env in analysis.envelope:
        column = f"{env.member}_N"
        values = [(v, r.case.name, t) for r in analysis.cases
                  for v, t in zip(r.table[column], r.table["travel_mm"], strict=True)]
        low, high = min(values), max(values)
        if env.compression is not None:
            assert (env.compression.value_N, env.compression.case,
                    env.compression.travel_mm) == low
        if env.tension is not None:
            assert (env.tension.value_N, env.tension.case, env.tension.travel_mm) == high
    spring = next(e for e in analysis.envelope if e.member == "spring")
    assert spring.tension is None and spring.compression.case == "bump"
    table = analysis.cases[1].table
    assert np.all(table["equilibrium_residual_N"] < 1e-8)
    mr = table["spring_motion_ratio"]
    np.testing.assert_allclose(table["wheel_rate_N_per_m"], 82171.0 * mr**2)
    assert "front" in analysis.jacking_N and "cornering_outer" in analysis.jacking_N["front"]


def test_user_cases_override_and_add(tmp_path):
    path = tmp_path / "cases.toml"
    path.write_text('[cases.bump]\nvertical_g = 2.5\n[cases.kerb]\nfz_N = 4000.0\n'
                    'fy_N = 2500.0\ndescription = "kerb strike"\n')
    cases = load_cases(path)
    assert cases["bump"].vertical_g == 2.5 and cases["static"] == BUILTIN["static"]
    assert cases["kerb"].explicit and cases["kerb"].fy_N == 2500.0
    assert case_load(cases["kerb"], None).load.fz_N == 4000.0


@pytest.mark.parametrize(("text", "message"), [
    ("[cases.x]\nfz_N = nan\n", "cases.x.fz_N: must be finite"),
    ("[cases.x]\nfz_N = 1.0\nbogus = 1\n", "cases.x.bogus: unknown key"),
    ("[cases.bump]\nvertical_g = 1e30\n", "cases.bump.vertical_g: must be between"),
    ("[cases.x]\nfy_N = 1.0\n", "cases.x.fz_N: missing"),
    ("[cases.x]\nbrake_torque_on = \"wheel\"\n", "cases.x.brake_torque_on: unknown"),
    ("[other]\n", "other: unknown key"),
])
def test_bad_cases_file_one_line_exit_2(text, message, capsys, tmp_path):
    path = tmp_path / "cases.toml"
    path.write_text(text)
    result = run_cli(capsys, "loads", "hardpoints/ecoprt_front.toml", "--vehicle",
                     "hardpoints/ecoprt.toml", "--cases", path, "--out", tmp_path / "o")
    assert result.code == 2
    assert message in result.stderr and str(path) in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize(("args", "message"), [
    (["--case", "nope"], "unknown case 'nope'"),
    (["--axial-split", "2"], "--axial-split"),
    (["--bump", "5:1"], "--bump"),
    (["--axle", "middle"], "--axle"),
])
def test_bad_options_one_line_exit_2(args, message, capsys, tmp_path):
    result = run_cli(capsys, "loads", "hardpoints/ecoprt_front.toml", "--vehicle",
                     "hardpoints/ecoprt.toml", *args, "--out", tmp_path / "o")
    assert result.code == 2 and message in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


def test_without_vehicle_the_g_cases_are_refused(capsys, tmp_path):
    result = run_cli(capsys, "loads", "hardpoints/ecoprt_front.toml", "--out", tmp_path)
    assert result.code == 2 and "--vehicle" in result.stderr


def test_loads_command_writes_tables_envelope_and_report(capsys, tmp_path):
    out = tmp_path / "out"
    result = run_cli(capsys, "loads", "hardpoints/ecoprt_front.toml", "--vehicle",
                     "hardpoints/ecoprt.toml", "--case", "bump", "--case", "braking",
                     "--bump=-20:20", "--steps", "3", "--out", out)
    assert result.code == 0, result.output
    for name in ("bump.csv", "bump.json", "bump.png", "braking.csv", "envelope.csv",
                 "envelope.json", "report.html"):
        assert (out / name).stat().st_size > 0, name
    data = json.loads((out / "bump.json").read_text())
    assert [row["travel_mm"] for row in data["rows"]] == [-20.0, 0.0, 20.0]
    assert data["meta"]["magnitudes"] == "3 g vertical"
    envelope = json.loads((out / "envelope.json").read_text())
    assert {r["member"] for r in envelope["rows"]} == {"tie_rod", "spring", "damper"}
    assert "spring" in result.stdout and "<img" in (out / "report.html").read_text()


def test_vehicle_file_as_file_uses_its_axle(capsys, tmp_path):
    result = run_cli(capsys, "loads", "hardpoints/ecoprt.toml", "--axle", "rear", "--case",
                     "acceleration", "--steps", "2", "--out", tmp_path)
    assert result.code == 0, result.output
    assert "axle rear" in result.stdout
    rows = json.loads((tmp_path / "acceleration.json").read_text())["rows"]
    assert rows[0]["fx_N"] > 0.0                   # rear drive


def test_readme_envelope_is_what_the_analysis_gives(ecoprt):
    """The README's seed-002 front envelope rows, recomputed."""
    vehicle, _ = ecoprt
    analysis = analyze(vehicle.front.corner, list(BUILTIN.values()),
                       np.linspace(-50.0, 50.0, 11), vehicle=vehicle, axle="front")
    readme = open("README.md").read()
    env = {e.member: e for e in analysis.envelope}
    tie, spring = env["tie_rod"], env["spring"]
    assert (f"| tie rod | {tie.tension.value_N:.0f} | {tie.tension.case} @ "
            f"{tie.tension.travel_mm:+g} mm | {tie.compression.value_N:.0f} | "
            f"{tie.compression.case} @ {tie.compression.travel_mm:+g} mm |") in readme
    assert (f"| spring | - | - | {spring.compression.value_N:.0f} | "
            f"{spring.compression.case} @ {spring.compression.travel_mm:+g} mm |") in readme
    lower = analysis.pickup_max["upright lca_outer"]
    assert f"| upright lca_outer (lower ball joint) | {lower.value_N:.0f} |" in readme
    jack = analysis.jacking_N["front"]["cornering_outer"]
    assert f"front {jack:.0f} N" in readme


def test_default_run_leaves_out_the_cases_that_lift_the_axle(capsys, tmp_path):
    result = run_cli(capsys, "loads", "hardpoints/ecoprt.toml", "--axle", "rear", "--steps",
                     "2", "--out", tmp_path / "o")
    assert result.code == 0, result.output
    assert "left out (they lift the axle off the ground): braking" in result.stdout
    assert not (tmp_path / "o" / "braking.csv").exists()
    asked = run_cli(capsys, "loads", "hardpoints/ecoprt.toml", "--axle", "rear", "--case",
                    "braking", "--out", tmp_path / "p")
    assert asked.code == 2 and "the axle lifts" in asked.stderr
