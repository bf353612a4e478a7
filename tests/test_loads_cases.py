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
    vehicle_case_loads,
)
from suspkit.loads.load import upright_wrench
from suspkit.loads.statics import Statics
from suspkit.vehicle import load_vehicle, vehicle_from_dict
from suspkit.vehicle_design import design
from tests.cli_run import run_cli

G = 9.81             # suspkit.design.rates.G, as seed 002 (W = 5000 N)


def _loading(vehicle, axle):
    """The load cases' AxleLoading of ``axle`` from the vehicle's design."""
    return AxleLoading.of(vehicle, axle, design(vehicle, size=False).axle(axle))


@pytest.fixture(scope="module")
def ecoprt():
    vehicle = load_vehicle("hardpoints/ecoprt.toml")
    return vehicle, _loading(vehicle, "front")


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
    front = _loading(vehicle, "front")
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
                       design=design(vehicle, size=False), axle="front")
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
                       np.linspace(-50.0, 50.0, 11), design=design(vehicle, size=False),
                       axle="front")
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


def _cases_file(tmp_path, text: str):
    path = tmp_path / "cases.toml"
    path.write_text(text)
    return path


def _upright_free_body(state, load_N, to_chassis: bool) -> dict:
    """Independent statics of the seed-002 front (SLA, coilover on the lower
    arm): the upright's six equations and each arm's moment about its pivot
    axis, eight unknowns (lower and upper ball joint forces on the upright,
    tie-rod and spring tension). The tire force acts at the contact point; a
    half shaft (``to_chassis``) takes the spin-axis part of its moment about
    the wheel center off the upright."""
    p = state.points_mm
    axis = state.spin_axis / np.linalg.norm(state.spin_axis)
    force = np.asarray(load_N, dtype=float)
    moment = np.cross(p["contact"] - p["wheel_center"], force)     # N mm about the center
    if to_chassis:
        moment = moment - (moment @ axis) * axis

    def unit(a, b):                       # from point a toward point b
        d = p[b] - p[a]
        return d / np.linalg.norm(d)

    u_tie = unit("tie_rod_outer", "tie_rod_inner")       # tension pulls the upright inward
    u_spring = unit("spring_outer", "spring_inner")      # tension pulls the arm toward the body
    A = np.zeros((8, 8))
    b = np.zeros(8)
    wc = p["wheel_center"]
    for k, (point, direction) in enumerate(
            [("lca_outer", e) for e in np.eye(3)] + [("uca_outer", e) for e in np.eye(3)]
            + [("tie_rod_outer", u_tie)]):
        A[:3, k] = direction
        A[3:6, k] = np.cross(p[point] - wc, direction)
    b[:3], b[3:6] = -force, -moment
    lower = unit("lca_front", "lca_rear")
    for k in range(3):                   # the arm receives minus the upright's joint force
        A[6, k] = -lower @ np.cross(p["lca_outer"] - p["lca_front"], np.eye(3)[k])
    A[6, 7] = lower @ np.cross(p["spring_outer"] - p["lca_front"], u_spring)
    upper = unit("uca_front", "uca_rear")
    for k in range(3):
        A[7, 3 + k] = -upper @ np.cross(p["uca_outer"] - p["uca_front"], np.eye(3)[k])
    x = np.linalg.solve(A, b)
    return {"lca_outer": x[:3], "uca_outer": x[3:6], "tie_rod_N": x[6], "spring_N": x[7],
            "spin_Nm": float(np.cross(p["contact"] - wc, force) @ axis) / 1000.0}


@pytest.mark.parametrize(("keys", "to_chassis"), [
    ('drive_torque_on = "chassis"\n', True),
    ('drive_torque_on = "upright"\n', False),
    ("", True),                                     # the documented default: a half shaft
])
def test_explicit_drive_torque_on_acts(keys, to_chassis, capsys, tmp_path):
    """Issue 20: seed-002 front at -30 mm, Fx 1200 N, Fz 2500 N driven through
    a half shaft: tie rod 939.4 N and the upper ball joint's x force -924 N on
    the upright (not 730.6 N / +814 N with the torque on the upright), each
    checked against an independent free body."""
    path = _cases_file(tmp_path, f"[cases.drive]\nfx_N = 1200.0\nfz_N = 2500.0\n{keys}")
    result = run_cli(capsys, "loads", "hardpoints/ecoprt_front.toml", "--cases", path,
                     "--case", "drive", "--bump=-30:30", "--steps", "3", "--out", tmp_path / "o")
    assert result.code == 0, result.output
    row = json.loads((tmp_path / "o" / "drive.json").read_text())["rows"][0]
    assert row["travel_mm"] == -30.0
    state = Linkage(load_corner("hardpoints/ecoprt_front.toml")).solve_path(-30.0)[0]
    ref = _upright_free_body(state, [1200.0, 0.0, 2500.0], to_chassis)
    assert row["tie_rod_N"] == pytest.approx(ref["tie_rod_N"], rel=1e-9)
    assert row["spring_N"] == pytest.approx(ref["spring_N"], rel=1e-9)
    for point in ("lca_outer", "uca_outer"):
        got = [row[f"upright_{point}_{a}_N"] for a in "xyz"]
        np.testing.assert_allclose(got, ref[point], rtol=1e-9, atol=1e-9 * 2500.0)
    assert row["spin_torque_to_chassis_Nm"] == pytest.approx(ref["spin_Nm"] if to_chassis
                                                             else 0.0, abs=1e-12)
    if to_chassis:        # the numbers, to its digits
        assert round(row["tie_rod_N"], 1) == 939.4 and round(row["upright_uca_outer_x_N"]) == -924
    else:
        assert round(row["tie_rod_N"], 1) == 730.6 and round(row["upright_uca_outer_x_N"]) == 814


@pytest.mark.parametrize(("text", "fx", "to_chassis", "to_upright"), [
    ('fx_N = -900.0\nbrake_torque_on = "chassis"\n', -900.0, 1.0, 0.0),
    ('fx_N = -900.0\n', -900.0, 0.0, 1.0),                  # outboard brake by default
    ('fx_N = -900.0\nlongitudinal_at = "center"\n', -900.0, 0.0, 0.0),
    ('fx_N = 900.0\ndrive_torque_on = "upright"\n', 900.0, 0.0, 1.0),
])
def test_explicit_torque_keys_and_force_point(text, fx, to_chassis, to_upright, tmp_path):
    cases = load_cases(_cases_file(tmp_path, f"[cases.x]\nfz_N = 2000.0\n{text}"))
    load = case_load(cases["x"], None).load
    assert (load.fx_N, load.spin_torque_to_chassis, load.spin_torque_to_upright) == \
        (fx, to_chassis, to_upright)


def test_aligning_moment_is_mz(ecoprt, tmp_path):
    """``aligning_moment_Nm`` is ``mz_Nm`` under its long name, in either kind of case."""
    _, front = ecoprt
    cases = load_cases(_cases_file(
        tmp_path, "[cases.a]\nfz_N = 2000.0\naligning_moment_Nm = 35.0\n"
                  "[cases.b]\nfz_N = 2000.0\nmz_Nm = 35.0\n"
                  "[cases.c]\nlateral_g = -0.5\naligning_moment_Nm = -20.0\n"))
    assert case_load(cases["a"], None).load.mz_Nm == 35.0
    assert case_load(cases["a"], None).load == case_load(cases["b"], None).load
    assert case_load(cases["c"], front).load.mz_Nm == -20.0


def test_g_case_torque_keys_act(ecoprt, tmp_path):
    """Seed 002 brakes on both axles and drives the rear."""
    vehicle, front = ecoprt
    rear = _loading(vehicle, "rear")
    cases = load_cases(_cases_file(
        tmp_path, '[cases.braking]\nbrake_torque_on = "chassis"\n'
                  '[cases.acceleration]\ndrive_torque_on = "upright"\n'))
    braking = case_load(cases["braking"], front).load
    assert (braking.spin_torque_to_chassis, braking.spin_torque_to_upright) == (1.0, 0.0)
    drive = case_load(cases["acceleration"], rear).load
    assert drive.fx_N > 0.0
    assert (drive.spin_torque_to_chassis, drive.spin_torque_to_upright) == (0.0, 1.0)
    default = case_load(BUILTIN["acceleration"], rear).load
    assert (default.spin_torque_to_chassis, default.spin_torque_to_upright) == (1.0, 0.0)


@pytest.mark.parametrize(("text", "message"), [
    ('[cases.x]\nfz_N = 1.0\nfx_N = -5.0\ndrive_torque_on = "upright"\n',
     "cases.x.drive_torque_on: does not apply: the case brakes"),
    ('[cases.x]\nfz_N = 1.0\nfx_N = 5.0\nbrake_torque_on = "chassis"\n',
     "cases.x.brake_torque_on: does not apply: the case drives"),
    ('[cases.x]\nfz_N = 1.0\nbrake_torque_on = "chassis"\n',
     "cases.x.brake_torque_on: does not apply: the case has no longitudinal force"),
    ('[cases.x]\nfz_N = 1.0\nlongitudinal_at = "center"\n',
     "cases.x.longitudinal_at: does not apply"),
    ('[cases.x]\nfz_N = 1.0\nfx_N = -5.0\nlongitudinal_at = "center"\n'
     'brake_torque_on = "upright"\n', "cases.x.brake_torque_on: does not apply: longitudinal_at"),
    ('[cases.x]\nfz_N = 1.0\nlateral_g = 1.0\n', "cases.x.lateral_g: does not apply to explicit"),
    ('[cases.pothole]\nbrake_torque_on = "chassis"\n', "cases.pothole.brake_torque_on"),
    ('[cases.acceleration]\nbrake_torque_on = "chassis"\n',
     "cases.acceleration.brake_torque_on: does not apply: the case drives"),
    ('[cases.static]\ndrive_torque_on = "upright"\n', "cases.static.drive_torque_on"),
    ('[cases.x]\nfz_N = 1.0\nmz_Nm = 2.0\naligning_moment_Nm = 2.0\n',
     "cases.x.aligning_moment_Nm: is mz_Nm under another name"),
    ('[cases.x]\nlateral_g = 0.5\nfy_N = 3.0\n', "cases.x.fz_N: missing"),
])
def test_keys_that_cannot_act_are_errors(text, message, capsys, tmp_path):
    path = _cases_file(tmp_path, text)
    result = run_cli(capsys, "loads", "hardpoints/ecoprt_front.toml", "--vehicle",
                     "hardpoints/ecoprt.toml", "--cases", path, "--out", tmp_path / "o")
    assert result.code == 2, result.output
    assert message in result.stderr and str(path) in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "o").exists()


def test_spin_torque_to_chassis_is_reported(ecoprt, capsys, tmp_path):
    """The acceleration case drives through half shafts: the chassis reacts the
    contact force's moment about the spin axis; braking on outboard brakes
    puts none on the chassis. CSV and JSON carry the column."""
    result = run_cli(capsys, "loads", "hardpoints/ecoprt.toml", "--axle", "rear", "--case",
                     "acceleration", "--case", "braking_cornering", "--steps", "2",
                     "--out", tmp_path)
    assert result.code == 0, result.output
    corner = load_corner("hardpoints/ecoprt_rear.toml")
    motion = Linkage(corner).solve_path(np.array([-50.0, 50.0]))
    for i, row in enumerate(json.loads((tmp_path / "acceleration.json").read_text())["rows"]):
        p = motion.points_mm
        arm = p["contact"][i] - p["wheel_center"][i]
        spin = np.cross(arm, [row["fx_N"], row["fy_N"], row["fz_N"]]) @ motion.spin_axis[i]
        assert row["spin_torque_to_chassis_Nm"] == pytest.approx(spin / 1000.0, rel=1e-12)
        assert row["spin_torque_to_chassis_Nm"] < 0.0     # driving: the shaft pushes forward
    header = (tmp_path / "braking_cornering.csv").read_text().splitlines()[0].split(",")
    rows = json.loads((tmp_path / "braking_cornering.json").read_text())["rows"]
    assert "spin_torque_to_chassis_Nm" in header
    assert all(r["spin_torque_to_chassis_Nm"] == 0.0 for r in rows)


def test_rear_axle_rigid_columns_have_no_empty_cells(capsys, tmp_path):
    """The unsteered rear has no rack: no rack_force_N column (it was one
    empty cell per state); every other rigid cell is a number."""
    result = run_cli(capsys, "loads", "hardpoints/ecoprt.toml", "--axle", "rear", "--case",
                     "static", "--steps", "3", "--out", tmp_path)
    assert result.code == 0, result.output
    lines = (tmp_path / "static.csv").read_text().splitlines()
    header = lines[0].split(",")
    assert "rack_force_N" not in header and len(lines) == 4
    for line in lines[1:]:
        cells = line.split(",")
        assert len(cells) == len(header) and all(c not in ("", "nan") for c in cells), line
    rows = json.loads((tmp_path / "static.json").read_text())["rows"]
    assert all(v is not None for r in rows for v in r.values())
    front = run_cli(capsys, "loads", "hardpoints/ecoprt.toml", "--case", "static", "--steps",
                    "3", "--out", tmp_path / "f")
    assert front.code == 0
    rows = json.loads((tmp_path / "f" / "static.json").read_text())["rows"]
    assert all(isinstance(r["rack_force_N"], float) for r in rows)


@pytest.mark.parametrize(("name", "message"), [
    ("../victim", "a case name names its files"),
    ("a/b", "a case name names its files"),
    ("", "a case name names its files"),
    (".hidden", "a case name names its files"),
    ("x" * 65, "at most 64 characters"),
    ("envelope", "is the name of the command's own output"),
    ("Report", "is the name of the command's own output"),
    ("Bump", "differs from case 'bump' only in letter case"),
])
def test_unsafe_case_names_are_refused(name, message, capsys, tmp_path):
    """A case name is a file name in --out: nothing outside it, no clash with
    the envelope or another case, no traceback, nothing written."""
    path = tmp_path / "cases.toml"
    path.write_text(f'[cases.{json.dumps(name)}]\nfz_N = 2000.0\n')
    out = tmp_path / "run" / "o"
    result = run_cli(capsys, "loads", "hardpoints/ecoprt_front.toml", "--cases", path,
                     "--out", out)
    assert result.code == 2, result.output
    assert message in result.stderr and str(path) in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "run").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cases.toml"]


def test_safe_case_names_write_their_files(capsys, tmp_path):
    path = tmp_path / "cases.toml"
    path.write_text('[cases.kerb-strike_2]\nfz_N = 2000.0\n[cases.Envelope2]\nfz_N = 1.0\n')
    result = run_cli(capsys, "loads", "hardpoints/ecoprt_front.toml", "--cases", path,
                     "--steps", "2", "--out", tmp_path / "o")
    assert result.code == 0, result.output
    names = {p.name for p in (tmp_path / "o").iterdir()}
    assert {"kerb-strike_2.csv", "Envelope2.json", "envelope.csv", "report.html"} <= names


@pytest.mark.parametrize("command", ["loads", "kc"])
def test_corner_that_is_not_the_named_axles_is_refused(command, capsys, tmp_path):
    """Issue 21: the front corner with --axle rear got the rear axle's loads
    and spring (Fz 1125 N instead of 1375 N): an error naming both corners
    and the vehicle. A variant of the axle's corner (the bushed front) stands
    in for it."""
    for corner in ("hardpoints/ecoprt_front.toml", "hardpoints/ecoprt_front_bushed.toml"):
        result = run_cli(capsys, command, corner, "--vehicle", "hardpoints/ecoprt.toml",
                         "--axle", "rear", "--out", tmp_path / "o")
        assert result.code == 2, result.output
        line = result.stderr.strip()
        assert len(line.splitlines()) == 1
        assert line.startswith(f"error: {corner}: --axle: its wheel center (x = 0 mm) is not "
                               "at the rear axle of hardpoints/ecoprt.toml (x = -1778 mm")
        assert "ecoprt_rear.toml" in line and not (tmp_path / "o").exists()
    ok = run_cli(capsys, command, "hardpoints/ecoprt_front_bushed.toml", "--vehicle",
                 "hardpoints/ecoprt.toml", "--axle", "front", "--case", "static", "--steps",
                 "2", "--out", tmp_path / "f")
    assert ok.code == 0, ok.output
    if command == "loads":
        ok = run_cli(capsys, command, "hardpoints/ecoprt_rear.toml", "--vehicle",
                     "hardpoints/ecoprt.toml", "--axle", "rear", "--steps", "2",
                     "--out", tmp_path / "r")
        assert ok.code == 0, ok.output
        rows = json.loads((tmp_path / "r" / "static.json").read_text())["rows"]
        assert rows[0]["fz_N"] == pytest.approx(
            case_load(BUILTIN["static"],
                      _loading(load_vehicle("hardpoints/ecoprt.toml"), "rear")).load.fz_N)


def test_loads_figures_draw_every_state(ecoprt, capsys, tmp_path):
    """Issue 18: the loads pictures showed the 0 mm state only, though the
    envelope peaks at +-50 mm: envelope.png draws every member over travel
    for every case with the envelope marked, and each case's picture is the
    state of its largest member force; fixed layouts (no layout engine)."""
    from suspkit.fields import field
    from suspkit.loads.report import corner_figure, envelope_figure, peak_state

    result = run_cli(capsys, "loads", "hardpoints/ecoprt_front.toml", "--vehicle",
                     "hardpoints/ecoprt.toml", "--case", "static", "--case",
                     "braking_cornering", "--out", tmp_path / "o")
    assert result.code == 0, result.output
    page = (tmp_path / "o" / "report.html").read_text()
    assert (tmp_path / "o" / "envelope.png").read_bytes()[:4] == b"\x89PNG"
    assert "Member forces over travel" in page and "braking_cornering at +50 mm" in page
    vehicle, _ = ecoprt
    analysis = analyze(vehicle.front.corner, [BUILTIN["static"], BUILTIN["braking_cornering"]],
                       np.linspace(-50.0, 50.0, 11), design=design(vehicle, size=False),
                       axle="front")
    fig = envelope_figure(analysis)
    assert fig.get_layout_engine() is None
    panels = [ax for ax in fig.axes if ax.get_visible()]
    assert [ax.get_title() for ax in panels] == [field("tie_rod_N").label,
                                                 field("spring_N").label]
    tie = panels[0]
    assert len(tie.get_lines()) == 2 + 2 + 1          # two cases, two markers, the zero line
    env = next(e for e in analysis.envelope if e.member == "tie_rod")
    xs = {float(line.get_xdata()[0]) for line in tie.get_lines() if len(line.get_xdata()) == 1}
    assert xs == {env.tension.travel_mm, env.compression.travel_mm}
    assert np.array_equal(tie.get_lines()[0].get_xdata(), np.linspace(-50.0, 50.0, 11))
    result = analysis.cases[1]
    i = peak_state(result)
    biggest = max(abs(v) for s in result.states for v in s.members_N.values())
    assert max(abs(v) for v in result.states[i].members_N.values()) == biggest
    state = analysis.motion[i]
    assert corner_figure(result.states[i], state.points_mm, "t").get_layout_engine() is None


def test_the_cases_take_the_design_result_as_input(ecoprt, monkeypatch):
    """``AxleLoading.of`` and ``vehicle_case_loads`` read the design result they are
    given; neither runs the design chain again (they did: ``design()`` per call)."""
    import suspkit.design.chain as chain

    vehicle, front = ecoprt
    result = design(vehicle, size=False)

    def refuse(*args, **kwargs):
        raise AssertionError("the load cases ran the design chain")

    monkeypatch.setattr(chain, "design", refuse)
    assert AxleLoading.of(vehicle, "front", result.axle("front")) == front
    cases = vehicle_case_loads(result)
    assert set(cases["static"]) == {"front", "rear"}
    with pytest.raises(TypeError):
        AxleLoading.of(vehicle, "front")
