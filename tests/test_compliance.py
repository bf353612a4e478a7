"""Elastokinematics (suspkit.loads.compliance) and the [bushings] table:
Maxwell-Betti symmetry, the rigid limit, a single bushed arm against its
closed form, the steering compliance against the rigid statics' rack force
(Castigliano), linear scaling of small loads, and bad [bushings] input. The
large-load equilibrium: tests/test_compliance_nonlinear.py."""

import tomllib
from pathlib import Path

import numpy as np
import pytest

from suspkit import metrics
from suspkit.hardpoints import corner_from_dict
from suspkit.linkage import Linkage
from suspkit.loads.bushings import Bushing, Compliances
from suspkit.loads.compliance import (
    Preloads,
    add_bushing,
    compliant_loads,
    contact_compliance,
    kc_at,
)
from suspkit.loads.elastic import ElasticModel
from suspkit.loads.load import WheelLoad
from suspkit.loads.statics import Statics
from tests.cli_run import run_cli

SHIPPED = ["ecoprt_front", "ecoprt_rear", "macpherson_hatchback", "pushrod_fsae",
           "pullrod_fsae", "sla_upper_spring"]
PIVOTS = ("lca_front", "lca_rear", "uca_front", "uca_rear", "rocker_pivot", "rocker_axis",
          "strut_top")


def with_bushings(name: str, scale: float = 1.0, **links) -> tuple:
    data = tomllib.loads(open(f"hardpoints/{name}.toml").read())
    bushings = {p: {"radial_N_per_mm": 4000.0 * scale, "axial_N_per_mm": 900.0 * scale,
                    "torsional_Nm_per_deg": 0.5 * scale, "conical_Nm_per_deg": 2.0 * scale}
                for p in PIVOTS if p in data["points"]}
    bushings.update({k: v * scale for k, v in links.items()})
    data["bushings"] = bushings
    corner = corner_from_dict(data, source=name)
    return corner, corner.extra["compliances"]


def links_for(name: str) -> dict:
    data = tomllib.loads(open(f"hardpoints/{name}.toml").read())
    links = {"tie_rod_N_per_mm": 25000.0}
    if data.get("steered", True):
        links["steering_N_per_mm"] = 12000.0
    if data["type"] in ("pushrod", "pullrod"):
        links["rod_N_per_mm"] = 50000.0
    return links


def loaded(corner, state, comp, load: WheelLoad):
    """The compliant equilibrium, spring and bar carrying their rigid-statics forces."""
    rigid = Statics(Linkage(corner)).solve(state, load)
    preloads = Preloads(rigid.members_N["spring"], rigid.members_N.get("arb_link", 0.0))
    return compliant_loads(corner, state, comp, load, preloads)


@pytest.mark.parametrize("name", SHIPPED)
def test_compliance_matrix_is_symmetric(name):
    corner, comp = with_bushings(name, **links_for(name))
    for state in Linkage(corner).solve_path(np.array([-20.0, 0.0, 25.0])):
        G = contact_compliance(corner, state, comp)
        scale = np.abs(G).max()
        # forces and moments have different units: compare each block relative to itself
        for rows in (slice(0, 3), slice(3, 6)):
            for cols in (slice(0, 3), slice(3, 6)):
                block, mirror = G[rows, cols], G[cols, rows].T
                assert np.abs(block - mirror).max() <= 1e-6 * max(np.abs(block).max(),
                                                                  1e-12 * scale)


@pytest.mark.parametrize("name", SHIPPED)
def test_stiff_bushings_recover_the_rigid_kinematics(name):
    corner, soft = with_bushings(name, **links_for(name))
    stiff = 1e12            # beyond what a file may give (1e9 N/mm): built directly
    comp = Compliances({p: Bushing(b.radial_N_per_mm * stiff, b.axial_N_per_mm * stiff,
                                   b.torsional_Nm_per_deg * stiff, b.conical_Nm_per_deg * stiff)
                        for p, b in soft.bushings.items()},
                       **{k: v * stiff for k, v in links_for(name).items()})
    state = Linkage(corner).solve_path(15.0)[0]
    load = WheelLoad(fx_N=-3000.0, fy_N=4000.0, fz_N=5000.0, mz_Nm=80.0)
    stiff_state = loaded(corner, state, comp, load)
    rigid_camber, rigid_toe = metrics.camber_toe_deg(state.spin_axis[None, :], corner.y_sign)
    assert abs(stiff_state.camber_deg - rigid_camber[0]) < 1e-6
    assert abs(stiff_state.toe_deg - rigid_toe[0]) < 1e-6
    soft_state = loaded(corner, state, soft, load)
    camber_soft, toe_soft = soft_state.camber_deg, soft_state.toe_deg
    assert abs(toe_soft - rigid_toe[0]) + abs(camber_soft - rigid_camber[0]) > 1e-3


def test_no_bushings_is_rigid():
    corner = corner_from_dict(tomllib.loads(open("hardpoints/ecoprt_front.toml").read()),
                              source="x")
    assert "compliances" not in corner.extra
    state = Linkage(corner).solve_path(0.0)[0]
    assert np.abs(contact_compliance(corner, state, Compliances({}))).max() < 1e-12


def test_single_bushed_arm_closed_form():
    """An arm on two bushings at x = +-L/2 (axis x), loaded at (0, R, 0):
    Fz gives F/(2 k_r) + F R^2 / (2 k_t) (torsion); Fy F/(2 k_r); Fx F/(2 k_a)
    plus the yaw of the arm on its radial springs, F R^2 / (k_r L^2 / 2)."""
    L, R, kr, ka, kt_Nm_deg = 300.0, 250.0, 3000.0, 700.0, 4.0
    kt = kt_Nm_deg * 1000.0 * 180.0 / np.pi
    model = ElasticModel({"arm": np.zeros(3)})
    axis = np.array([1.0, 0.0, 0.0])
    bushing = Bushing(kr, ka, torsional_Nm_per_deg=kt_Nm_deg, conical_Nm_per_deg=0.0)
    for x in (L / 2, -L / 2):
        add_bushing(model, "arm", f"p{x}", np.array([x, 0.0, 0.0]), axis, bushing)
    P = model.point_map(model.point("arm", np.array([0.0, R, 0.0])))
    G = P @ model.tangent_compliance(P.T)
    assert G[2, 2] == pytest.approx(1 / (2 * kr) + R**2 / (2 * kt), rel=1e-12)
    assert G[1, 1] == pytest.approx(1 / (2 * kr), rel=1e-12)
    assert G[0, 0] == pytest.approx(1 / (2 * ka) + R**2 / (kr * L**2 / 2), rel=1e-12)


@pytest.mark.parametrize("name", ["ecoprt_front", "macpherson_hatchback", "pushrod_fsae"])
def test_steering_compliance_by_castigliano(name):
    """Only the steering is elastic (k): with the travel held, the rack force
    that balances a tire load is minus the load's virtual work per mm of rack
    (the Pinocchio kinematics' rack tangent), the rack deflects by -F/k, and the
    steer and camber change by that deflection times their rates per mm of
    rack."""
    k = 8000.0
    data = tomllib.loads(open(f"hardpoints/{name}.toml").read())
    data["bushings"] = {"steering_N_per_mm": k}
    corner = corner_from_dict(data, source=name)
    motion = Linkage(corner).solve_path(10.0)
    state = motion[0]
    camber_rate, toe_rate = metrics.camber_toe_rates_deg_per_mm(
        motion.spin_axis, motion.omega_per_rack["upright"], corner.y_sign)
    steer_rate = -toe_rate[0] * corner.y_sign
    kc = kc_at(corner, state, corner.extra["compliances"])
    # aligning moment 1 kN m = 1e6 N mm about z
    rack_force = -1e6 * motion.omega_per_rack["upright"][0][2]
    assert kc.steer_per_aligning_deg_per_kNm == pytest.approx(-rack_force / k * steer_rate,
                                                              rel=1e-9)
    # lateral force 1 kN at the contact point
    rack_force = -1000.0 * motion.velocity_per_rack["contact"][0][1]
    assert kc.camber_per_lateral_deg_per_kN == pytest.approx(
        -rack_force / k * camber_rate[0], rel=1e-9)
    assert kc.steer_per_lateral_deg_per_kN == pytest.approx(
        -rack_force / k * steer_rate, rel=1e-9)


def test_small_loads_scale_linearly():
    corner, comp = with_bushings("pushrod_fsae", **links_for("pushrod_fsae"))
    state = Linkage(corner).solve_path(0.0)[0]
    base = np.array(metrics.camber_toe_deg(state.spin_axis[None, :], corner.y_sign))[:, 0]
    load = WheelLoad(fx_N=-0.005, fy_N=0.008, fz_N=0.003, mz_Nm=0.0002)   # load stiffening ~F

    def change(factor):
        s = loaded(corner, state, comp, load.scaled(factor))
        return np.array([s.camber_deg, s.toe_deg]) - base

    one, two = change(1.0), change(2.0)
    np.testing.assert_allclose(two, 2 * one, rtol=1e-5)
    assert np.abs(one).max() > 0.0


@pytest.mark.parametrize(("table", "message"), [
    ('lca_outer = { radial_N_per_mm = 1.0, axial_N_per_mm = 1.0 }',
     "bushings.lca_outer: is not a chassis pivot"),
    ('spring_pad = { radial_N_per_mm = 1.0, axial_N_per_mm = 1.0 }',
     "bushings.spring_pad: is not a point of this corner"),
    ('lca_front = { radial_N_per_mm = -5.0, axial_N_per_mm = 1.0 }',
     "bushings.lca_front.radial_N_per_mm: must be > 0"),
    ('lca_front = { radial_N_per_mm = 5.0, axial_N_per_mm = nan }',
     "bushings.lca_front.axial_N_per_mm: must be finite"),
    ('lca_front = { radial_N_per_mm = 5.0 }', "bushings.lca_front.axial_N_per_mm: missing"),
    ('lca_front = { radial_N_per_mm = 5.0, axial_N_per_mm = 1.0, stiff = 2 }',
     "bushings.lca_front.stiff: unknown key"),
    ('tie_rod_N_per_mm = 0.0', "bushings.tie_rod_N_per_mm: must be > 0"),
    ('rod_N_per_mm = 10.0', "bushings.rod_N_per_mm: the corner has no push or pull rod"),
])
def test_bad_bushings_one_line_exit_2(table, message, capsys, tmp_path):
    path = tmp_path / "corner.toml"
    path.write_text(open("hardpoints/ecoprt_front.toml").read() + f"\n[bushings]\n{table}\n")
    result = run_cli(capsys, "validate", path)
    assert result.code == 2
    assert message in result.stderr and str(path) in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


BUSHED = """
[bushings]
lca_front = { radial_N_per_mm = 5000.0, axial_N_per_mm = 1200.0 }
lca_rear = { radial_N_per_mm = 3000.0, axial_N_per_mm = 800.0 }
uca_front = { radial_N_per_mm = 4000.0, axial_N_per_mm = 1000.0 }
uca_rear = { radial_N_per_mm = 4000.0, axial_N_per_mm = 1000.0 }
steering_N_per_mm = 10000.0
"""


def test_kc_command_writes_the_sweep_layout(capsys, tmp_path):
    corner = tmp_path / "front.toml"
    corner.write_text(open("hardpoints/ecoprt_front.toml").read() + BUSHED)
    out = tmp_path / "kc"
    result = run_cli(capsys, "kc", corner, "--vehicle", "hardpoints/ecoprt.toml", "--axle",
                     "front", "--case", "braking", "--steps", "5", "--out", out)
    assert result.code == 0, result.output
    for name in ("kc.csv", "kc.json", "kc.png", "report.html"):
        assert (out / name).stat().st_size > 0
    import json
    rows = json.loads((out / "kc.json").read_text())["rows"]
    assert len(rows) == 5 and rows[2]["travel_mm"] == 0.0
    assert rows[2]["steer_per_aligning_deg_per_kNm"] > 0.0
    row = rows[2]
    assert row["toe_loaded_deg"] != row["toe_deg"]
    # the nonlinear equilibrium: the upright pitches 2.3 deg on these soft bushings, so
    # the first-order toe change (0.222 deg) is half again the true one (0.145 deg); the
    # rig carries only the bushings' small share of the vertical load
    change = row["toe_loaded_deg"] - row["toe_deg"]
    assert 1.3 * change < row["toe_loaded_linear_deg"] - row["toe_deg"] < 1.7 * change
    assert abs(row["rig_force_N"]) < 0.02 * row["fz_N"] and row["newton_iterations"] >= 2
    assert row["tie_rod_N"] != 0.0 and row["chassis_lca_front_N"] > 0.0
    assert row["loaded_steer_per_aligning_deg_per_kNm"] != row["steer_per_aligning_deg_per_kNm"]


def test_kc_of_a_rigid_corner_is_an_error(capsys, tmp_path):
    """A corner without [bushings] has no compliance: one line naming the file
    and the shipped bushed example, exit 2, nothing written (it printed -0
    compliances and exited 0)."""
    for args in (["hardpoints/ecoprt_front.toml"], ["hardpoints/ecoprt.toml", "--axle", "rear"]):
        result = run_cli(capsys, "kc", *args, "--steps", "3", "--out", tmp_path / "kc")
        assert result.code == 2, result.output
        line = result.stderr.strip()
        assert len(line.splitlines()) == 1 and "bushings: no [bushings] table" in line
        assert "ecoprt_front_bushed.toml" in line and not (tmp_path / "kc").exists()
    result = run_cli(capsys, "kc", "hardpoints/ecoprt_front_bushed.toml", "--case", "nope",
                     "--out", tmp_path / "kc2")
    assert result.code == 2 and "unknown case 'nope'" in result.stderr


def test_shipped_bushed_example_is_the_seed_corner_with_bushings(capsys, tmp_path):
    """hardpoints/ecoprt_front_bushed.toml: the seed-002 front's kinematics
    exactly, its K&C within the plausible bounds (no warning)."""
    from suspkit.hardpoints import load_corner

    bushed = load_corner("hardpoints/ecoprt_front_bushed.toml")
    plain = load_corner("hardpoints/ecoprt_front.toml")
    assert set(bushed.points) == set(plain.points)
    assert all(np.array_equal(bushed.points[k], plain.points[k]) for k in plain.points)
    result = run_cli(capsys, "kc", "hardpoints/ecoprt_front_bushed.toml", "--steps", "5",
                     "--out", tmp_path / "kc")
    assert result.code == 0, result.output
    assert "warning" not in result.stderr and "-0 " not in result.stdout


def test_kc_warns_of_implausibly_soft_bushings(capsys, tmp_path):
    """Bushings of 1e-9 N/mm gave 4.5e11 deg/kN without a word: one warning
    line naming the file, the value, the travel and the bound; exit 0."""
    from suspkit.loads.kc import WARN_KC

    path = tmp_path / "soft.toml"
    path.write_text(open("hardpoints/ecoprt_front.toml").read() + "\n[bushings]\n" + "".join(
        f"{p} = {{ radial_N_per_mm = 1e-9, axial_N_per_mm = 1e-9 }}\n"
        for p in ("lca_front", "lca_rear", "uca_front", "uca_rear")))
    result = run_cli(capsys, "kc", path, "--steps", "3", "--out", tmp_path / "kc")
    assert result.code == 0, result.output
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"warning: {path}: bushings: ")
    bound = f"beyond {WARN_KC['mm_per_kN']:g} mm/kN" in lines[0] or \
        f"beyond {WARN_KC['deg_per_kN']:g} deg/kN" in lines[0] or \
        f"beyond {WARN_KC['deg_per_kNm']:g} deg/kNm" in lines[0]
    assert bound and "e+" in lines[0]


def _read_matrices(folder):
    import csv
    import json

    data = json.loads((folder / "kc_matrix.json").read_text())
    with (folder / "kc_matrix.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    return data, rows


def test_kc_writes_the_compliance_matrices(capsys, tmp_path):
    """kc_matrix.json / .csv: per state the 6x6 at the contact point and at
    the wheel center, read back: symmetric (Maxwell-Betti, mm with kN and mrad
    with kN m), CSV equal to JSON, the kc.csv columns read from the matrix,
    the wheel-center matrix the contact one moved along the upright, its
    vertical row and column zero (the rig holds the wheel center's height)."""
    import json

    from suspkit.loads.kc import MATRIX_LOADS, MATRIX_RESPONSES

    out = tmp_path / "kc"
    result = run_cli(capsys, "kc", "hardpoints/ecoprt_front_bushed.toml", "--bump=-40:40",
                     "--steps", "5", "--out", out)
    assert result.code == 0, result.output
    data, csv_rows = _read_matrices(out)
    table = json.loads((out / "kc.json").read_text())["rows"]
    meta = data["meta"]
    assert meta["rows"] == list(MATRIX_RESPONSES) and meta["columns"] == list(MATRIX_LOADS)
    assert "ISO 8855" in meta["frame"] and "mrad" in meta["units"] and "kN m" in meta["units"]
    assert len(data["states"]) == len(table) == 5 and len(csv_rows) == 5 * 2 * 6
    for state, row in zip(data["states"], table, strict=True):
        assert state["travel_mm"] == row["travel_mm"]
        G = np.array(state["contact"]["matrix"])
        W = np.array(state["wheel_center"]["matrix"])
        for M in (G, W):
            assert M.shape == (6, 6)
            np.testing.assert_allclose(M, M.T, rtol=0, atol=1e-9 * np.abs(M).max())
        for point, M in (("contact", G), ("wheel_center", W)):
            lines = [r for r in csv_rows if float(r["travel_mm"]) == state["travel_mm"]
                     and r["point"] == point]
            assert [r["response"] for r in lines] == list(MATRIX_RESPONSES)
            np.testing.assert_array_equal(
                [[float(r[f"per_{load}"]) for load in MATRIX_LOADS] for r in lines], M)
        # the kc.csv columns from the matrix: rotations (mrad/kN) -> camber and toe
        spin = np.array(state["spin_axis"])[None, :]
        for load, k in (("lateral", 1), ("longitudinal", 0)):
            camber, toe = metrics.camber_toe_rates_deg_per_mm(spin, G[3:, k][None, :] / 1e3, 1.0)
            assert row[f"steer_per_{load}_deg_per_kN"] == pytest.approx(-toe[0], rel=1e-9)
            assert row[f"camber_per_{load}_deg_per_kN"] == pytest.approx(camber[0], rel=1e-9)
        _, toe = metrics.camber_toe_rates_deg_per_mm(spin, G[3:, 5][None, :] / 1e3, 1.0)
        assert row["steer_per_aligning_deg_per_kNm"] == pytest.approx(-toe[0], rel=1e-9)
        r = np.array(state["wheel_center"]["position_mm"]) - np.array(
            state["contact"]["position_mm"])
        moved = G[:3] + np.cross(G[3:].T / 1e3, r).T       # wheel center per load at contact
        assert row["wheel_center_lateral_mm_per_kN"] == pytest.approx(moved[1, 1], rel=1e-9)
        assert row["wheel_center_longitudinal_mm_per_kN"] == pytest.approx(moved[0, 0],
                                                                           rel=1e-9)
        # a unit load at the wheel center: the same as its force plus r x force at the contact
        for k in range(3):
            force = np.eye(3)[k]
            wrench = np.concatenate([force, np.cross(r, force) / 1e3])     # kN, kN m
            response = G @ wrench
            at_center = response[:3] + np.cross(response[3:] / 1e3, r)
            np.testing.assert_allclose(W[:3, k], at_center, rtol=1e-9,
                                       atol=1e-9 * np.abs(W).max())
        assert np.abs(W[2]).max() <= 1e-9 * np.abs(W).max()
        assert np.abs(W[:, 2]).max() <= 1e-9 * np.abs(W).max()


def test_design_chain_takes_the_compliance_steer(tmp_path):
    """With a bushed front corner the understeer gradient's lateral-force
    compliance term is E_f W_f, E_f = -(steer per N of Fy)/2 at design (no
    aligning stiffness in the file), and the note no longer says it is left out."""
    from suspkit.vehicle import vehicle_from_dict
    from suspkit.vehicle_design import design

    corner = tmp_path / "front.toml"
    corner.write_text(open("hardpoints/ecoprt_front.toml").read() + BUSHED)
    data = tomllib.loads(open("hardpoints/ecoprt.toml").read())
    data["front"]["corner"] = str(corner)
    data["rear"]["corner"] = str(Path("hardpoints/ecoprt_rear.toml").resolve())
    vehicle = vehicle_from_dict(data, source="veh", base_dir=tmp_path)
    result = design(vehicle, size=False)
    state = Linkage(vehicle.front.corner).solve_path(0.0)[0]
    kc = kc_at(vehicle.front.corner, state, vehicle.front.corner.extra["compliances"])
    expected = -kc.steer_per_lateral_deg_per_kN / 1000.0 / 2.0 \
        * result.front["static_axle_load_N"].value
    term = result.vehicle["understeer_lateral_force_compliance_deg_per_g"].value
    assert term == pytest.approx(expected, rel=1e-9)
    assert term > 0.0                                    # steers out of the turn: understeer
    assert not any("lateral-force compliance" in n for n in result.notes)
    rigid = design(vehicle_from_dict(tomllib.loads(open("hardpoints/ecoprt.toml").read()),
                                     source="v", base_dir=Path("hardpoints")), size=False)
    assert rigid.vehicle["understeer_lateral_force_compliance_deg_per_g"].value == 0.0
    assert any("lateral-force compliance" in n for n in rigid.notes)


def test_kc_report_style(capsys, tmp_path):
    """Issue 18: the kc page leaked ``rigid False`` and ``notes []``, titled
    its panels with raw column names and had no y labels: now the registry's
    labels, units and signs, the sweep page's style, a fixed figure layout."""
    import re

    from suspkit.fields import field
    from suspkit.loads.kc import KC_COLUMNS, kc_sweep
    from suspkit.loads.report import kc_figure

    out = tmp_path / "kc"
    result = run_cli(capsys, "kc", "hardpoints/ecoprt_front_bushed.toml", "--steps", "3",
                     "--out", out)
    assert result.code == 0, result.output
    page = (out / "report.html").read_text()
    text = re.sub(r"<[^>]+>", " ", re.sub(r"base64,[^\"]+", "", page))
    for leak in ("rigid", "notes", "[]", "False", "_deg_per_kN"):
        assert leak not in text, leak
    for name in KC_COLUMNS:
        f = field(name)
        assert f.label != name.replace("_", " ") and f.unit in ("deg/kN", "deg/kN m", "mm/kN")
        assert f"<td>{f.label}</td>" in page and f"<td>{f.unit}</td>" in page
    assert "At travel +0 mm" in page and 'href="kc_matrix.json"' in page
    from suspkit.hardpoints import load_corner

    fig = kc_figure(kc_sweep(load_corner("hardpoints/ecoprt_front_bushed.toml"),
                             np.array([-10.0, 0.0, 10.0])).table)
    assert fig.get_layout_engine() is None
    panels = [ax for ax in fig.axes if ax.get_visible()]
    assert [ax.get_title() for ax in panels] == [field(n).label for n in KC_COLUMNS]
    assert all(ax.get_ylabel() == f"[{field(n).unit}]" for ax, n in zip(panels, KC_COLUMNS,
                                                                        strict=True))
    assert all(ax.get_xlabel() == "wheel travel [mm]" for ax in panels)
