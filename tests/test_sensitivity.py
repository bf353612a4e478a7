"""Exact sensitivities (implicit function theorem + forward-mode column
formulas) against central finite differences of full re-solves.

Agreement measure: for each column, |exact - FD| over every state and
parameter, divided by that column's largest |derivative| (a column whose
derivative is exactly 0 at design, like half-track change, has no relative
error of its own there). FD: Richardson-extrapolated central differences of
the full sweep (steps 2h and h), O(h^4)."""

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from suspkit import metrics, sweep
from suspkit.hardpoints import load_corner
from suspkit.linkage.axle import Axle
from suspkit.study.implicit import Parameters, configuration_derivative, jet_corner
from suspkit.study.sensitivity import bump_sensitivity, steer_sensitivity

HP = Path(__file__).resolve().parent.parent / "hardpoints"
TRAVEL = np.linspace(-40.0, 40.0, 5)
SHIPPED = ("ecoprt_front.toml", "macpherson_hatchback.toml", "pushrod_fsae.toml",
           "pullrod_fsae.toml")


def skewed_corner():
    """A double wishbone with skewed pivot axes, static camber and toe."""
    c = load_corner(HP / "ecoprt_front.toml")
    moved = {"lca_front": c.points["lca_front"] + [0.0, 25.0, -8.0],
             "uca_rear": c.points["uca_rear"] + [0.0, -20.0, 12.0]}
    return replace(c.with_points(**moved), static_camber_deg=-1.5, static_toe_deg=0.3)


def fd_derivative(corner, columns, run, h=1.25e-4):
    """Richardson central differences (N, C, P) of ``run(corner) -> table``."""
    params = Parameters.of(corner)

    def table(j, step):
        values = params.values.copy()
        values[j] += step
        t = run(params.corner(corner, values))
        return np.stack([t[k] for k in columns], axis=1)

    out = []
    for j in range(len(params)):
        d_h = (table(j, h) - table(j, -h)) / (2 * h)
        d_2h = (table(j, 2 * h) - table(j, -2 * h)) / (4 * h)
        out.append((4 * d_h - d_2h) / 3)
    return np.stack(out, axis=2)


def worst_relative(exact, fd):
    scale = np.nanmax(np.abs(exact), axis=(0, 2))
    err = np.abs(exact - fd) / np.where(scale > 0, scale, 1.0)[None, :, None]
    assert np.array_equal(np.isnan(exact), np.isnan(fd))
    return np.nanmax(err, axis=(0, 2))


def check_bump(corner, travel=TRAVEL, params=None):
    sens = bump_sensitivity(corner, travel)
    ref = sweep.bump_sweep(corner, travel)
    for k, name in enumerate(sens.columns):   # the Jet values are the sweep's own
        np.testing.assert_allclose(sens.values[:, k], ref[name], rtol=1e-12, atol=1e-9)
    fd = fd_derivative(corner, sens.columns, lambda c: sweep.bump_sweep(c, travel))
    exact = sens.derivative.copy()
    # a swing arm within a decade of the infinity cutoff is 1 / (an almost vanishing
    # rotation): there finite differences of re-solves (each converged to 1e-10 mm) are
    # noise, and a step may cross the cutoff (NaN); the exact derivative is not compared
    for k, name in enumerate(sens.columns):
        if name in ("fvsa_mm", "svsa_mm"):
            far = ~(np.abs(sens.values[:, k]) < 0.1 * metrics.INFINITE_SWING_ARM_MM)
            exact[far, k] = fd[far, k] = np.nan
    worst = worst_relative(exact, fd)
    bad = {c: float(w) for c, w in zip(sens.columns, worst, strict=True) if w > 1e-6}
    assert not bad, bad
    return sens


@pytest.mark.parametrize("name", SHIPPED)
def test_bump_sensitivity_equals_finite_differences(name):
    check_bump(load_corner(HP / name))


def test_skewed_corner_with_static_camber_and_toe():
    sens = check_bump(skewed_corner())
    # static camber moves camber one for one, static toe moves toe one for one
    camber = sens.column("camber_deg")[:, sens.parameters.names.index("wheel.static_camber_deg")]
    np.testing.assert_allclose(camber[sens.state_index(0.0)], 1.0, rtol=1e-9)


def test_steer_sensitivity_with_ackermann_equals_finite_differences():
    corner = load_corner(HP / "ecoprt_front.toml")
    racks = np.array([-20.0, -8.0, 8.0, 20.0])
    sens = steer_sensitivity(corner, racks, wheelbase_mm=1600.0)
    assert "ackermann_pct" in sens.columns
    fd = fd_derivative(corner, sens.columns,
                       lambda c: sweep.steer_sweep(c, racks, wheelbase_mm=1600.0))
    worst = worst_relative(sens.derivative, fd)
    bad = {c: float(w) for c, w in zip(sens.columns, worst, strict=True) if w > 1e-6}
    assert not bad, bad


def test_system_jacobian_is_the_solvers():
    corner = load_corner(HP / "pushrod_fsae.toml")
    axle = Axle(corner)
    motion = axle.left.solve_path(TRAVEL, 3.0)
    cd = configuration_derivative(axle.left, motion, jet_corner(axle.left_corner))
    lk = axle.left
    for i in range(len(TRAVEL)):
        lk._evaluate(motion.q[i], TRAVEL[i], 3.0)
        np.testing.assert_allclose(cd.jacobian[i], lk._A, atol=1e-9)


@settings(max_examples=4)
@given(st.lists(st.floats(-8.0, 8.0), min_size=9, max_size=9))
def test_random_hardpoint_perturbations(moves):
    base = load_corner(HP / "ecoprt_front.toml")
    shift = np.reshape(moves, (3, 3))
    corner = base.with_points(**{p: base.points[p] + d for p, d in
                                 zip(("lca_outer", "uca_front", "tie_rod_inner"), shift,
                                     strict=True)})
    check_bump(corner, travel=np.array([-30.0, 0.0, 25.0]))


def test_anti_dive_with_a_vehicle_file():
    from suspkit.hardpoints import read_toml
    from suspkit.study.sensitivity import AntiGeometry
    from suspkit.vehicle import vehicle_from_dict
    from suspkit.vehicle_design import design as design_of

    path = HP / "ecoprt.toml"
    vehicle = vehicle_from_dict(read_toml(path), source=str(path), base_dir=HP)
    anti = AntiGeometry.of(vehicle, "front")
    corner = vehicle.front.corner
    sens = bump_sensitivity(corner, TRAVEL, anti)
    design = sens.values[sens.state_index(0.0), sens.columns.index("anti_dive_pct")]
    chain = design_of(vehicle).vehicle.anti.anti_dive_front_pct.value
    assert design == pytest.approx(chain, rel=1e-9)
    columns = ("anti_dive_pct",)
    fd = fd_derivative(corner, columns, lambda c: anti.columns(Axle(c).solve(TRAVEL).left))
    k = sens.columns.index("anti_dive_pct")
    assert worst_relative(sens.derivative[:, k:k + 1], fd)[0] < 1e-6


def test_sensitivity_cli_writes_tables_and_figures(capsys, tmp_path):
    from cli_run import run_cli

    result = run_cli(capsys, "sensitivity", HP / "ecoprt_front.toml", "--bump=-30:30",
                     "--steps", "5", "--out", tmp_path)
    assert result.code == 0, result.output
    assert "camber gain is moved most by points." in result.stdout
    assert "deg/m per mm" in result.stdout
    names = sorted(p.name for p in tmp_path.iterdir() if not p.name.startswith("."))
    assert names == ["bump_heatmap.png", "bump_ranked.csv", "bump_sensitivities.csv",
                     "bump_tornado_camber_gain_deg_per_mm.png", "report.html"]
    lines = (tmp_path / "bump_sensitivities.csv").read_text().splitlines()
    sens = bump_sensitivity(load_corner(HP / "ecoprt_front.toml"), np.linspace(-30, 30, 5))
    assert len(lines) == 1 + sens.derivative.size
    page = (tmp_path / "report.html").read_text()
    assert page.count("<img") == 2 and 'href="bump_sensitivities.csv"' in page
    assert "camber gain is moved most by" in page


def test_sensitivity_cells_without_a_value_are_documented_nulls(capsys, tmp_path):
    """The EcoPRT's steer sweep has no Ackermann straight ahead, its bump sweep
    no side-view swing arm at +45 mm: those cells are empty with the reason,
    every other cell a finite number."""
    import csv

    from cli_run import run_cli

    result = run_cli(capsys, "sensitivity", HP / "ecoprt.toml", "--steer=-20:20",
                     "--bump=-45:45", "--steps", "7", "--out", tmp_path)
    assert result.code == 0, result.output
    nulls = {}
    for kind in ("bump", "steer"):
        with open(tmp_path / f"{kind}_sensitivities.csv", newline="") as handle:
            for row in csv.DictReader(handle):
                if row["note"]:
                    assert row["value"] == "" and row["derivative"] == ""
                    nulls[kind, row["column"], row["input"]] = row["note"]
                else:
                    assert np.isfinite(float(row["value"])) and np.isfinite(
                        float(row["derivative"]))
    assert nulls
    for (kind, column, x), note in nulls.items():
        if column.startswith("ackermann"):
            assert kind == "steer" and float(x) == 0.0 and "straight ahead" in note
        else:
            assert "instant center at infinity" in note


def test_sensitivity_states_are_capped(capsys, tmp_path):
    from cli_run import run_cli

    result = run_cli(capsys, "sensitivity", HP / "ecoprt_front.toml", "--steps", "10001",
                     "--out", tmp_path / "o")
    assert result.code == 2 and len(result.stderr.strip().splitlines()) == 1
    assert ("--steps: 1 sweep(s) of 10001 states are 10001 states, over the cap of 2001 "
            "(raise it with --max-states)") in result.stderr
    assert not (tmp_path / "o").exists()
    raised = run_cli(capsys, "sensitivity", HP / "ecoprt_front.toml", "--steps", "3",
                     "--steer=-5:5", "--max-states", "5", "--out", tmp_path / "o")
    assert raised.code == 2 and "2 sweep(s) of 3 states are 6 states" in raised.stderr


@pytest.mark.parametrize("options, message", [
    (("--metric", "nonsense"), "--metric: unknown column 'nonsense'"),
    (("--bump=5:1",), "--bump: MIN must be less than MAX"),
    (("--steps", "1"), "--steps: must be between"),
])
def test_sensitivity_cli_bad_options(options, message, capsys, tmp_path):
    from cli_run import run_cli

    result = run_cli(capsys, "sensitivity", HP / "ecoprt_front.toml", *options,
                     "--out", tmp_path)
    assert result.code == 2
    assert message in result.stderr and len(result.stderr.strip().splitlines()) == 1
