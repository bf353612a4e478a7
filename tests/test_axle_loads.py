"""Statics of a dependent axle on the main path (suspkit.loads.axle) against
the independent reference and the laws of statics, on every solvable shipped
axle file and variant (tests/shipped.py), at design and at bump / roll states:

- the link forces equal the reference's Lagrange multipliers
  (``reference_axle.axle_statics``) under the same wheel wrenches and the
  main path's spring forces, and the reference then needs no wheel support
  (the springs alone hold the wheel heights), 1e-9 of the load;
- virtual work: along every admissible motion of the two wheel drivers (the
  reference's tangent) the wheel loads' work and the springs' work cancel
  (1e-9 of the load per mm);
- free bodies: the axle's joint forces balance the wheel loads (forces and
  moments), each two-force link pulls its two ends along its line, equal and
  opposite, and the chassis pickups balance the road's forces (1e-9).
"""

import numpy as np
import pytest
from shipped import axle_files, axle_variants

from suspkit.axle_file import axle_from_dict, load_axle
from suspkit.errors import SuspkitInputError
from suspkit.linkage.dependent import DependentAxle
from suspkit.loads.axle import AxleStatics
from suspkit.loads.load import WheelLoad
from suspkit.natural import twist
from suspkit.reference_axle import SOLID_TYPES, axle_statics, check_mobility

SHIPPED = {p.stem: p for p in axle_files()}
SOLID = [s for s, p in SHIPPED.items() if load_axle(p).type in SOLID_TYPES]
CASES = [*SOLID, *axle_variants()]
STATES = [(0.0, 0.0), (35.0, -25.0), (50.0, 50.0), (-40.0, 20.0)]
LOADS = (WheelLoad(fx_N=-3000.0, fy_N=2500.0, fz_N=18000.0, mz_Nm=40.0),
         WheelLoad(fx_N=-2000.0, fy_N=1500.0, fz_N=12000.0, mz_Nm=-25.0))
SCALE = max(np.linalg.norm(load.force_N) for load in LOADS)
TOL = 1e-9 * SCALE


def _axle(name):
    if name in SHIPPED:
        return load_axle(SHIPPED[name])
    return axle_from_dict(axle_variants()[name], source=f"{name}.toml")


@pytest.fixture(scope="module", params=CASES)
def solved(request):
    axle = _axle(request.param)
    statics = AxleStatics(DependentAxle(axle))
    return axle, [statics.solve(*state, *LOADS) for state in STATES]


def _wheel_wrenches(result):
    """(point, force N, moment N mm) of each wheel load on the axle (the
    default spin-torque reaction: all on the axle, so the wrench is the contact
    force with the aligning moment)."""
    return [(contact, load.force_N, np.array([0.0, 0.0, 1000.0 * load.mz_Nm]))
            for contact, load in ((result.contact_left_mm, result.load_left),
                                  (result.contact_right_mm, result.load_right))]


def _spring_forces(axle, result, points):
    """(axle seat, force on the axle) of each spring (+ tension pulls the seat
    toward the body seat)."""
    out = []
    for side, tension in (("left", result.spring_force_left_N),
                          ("right", result.spring_force_right_N)):
        body, seat = points[f"spring_body_{side}"], points[f"spring_axle_{side}"]
        out.append((f"spring_axle_{side}", tension * (body - seat) / np.linalg.norm(body - seat)))
    return out


def _reference_state(axle, state):
    model = check_mobility(axle)
    values = np.array(state)
    q = next(model.walk(values[None]))
    return model, model.positions(q, values), model.tangent(q, values)


def test_contact_points_are_under_the_wheel_centers_at_design(solved):
    axle, results = solved
    result = results[0]
    assert axle.static_camber_deg == 0.0
    for contact, center in ((result.contact_left_mm, axle.wheel_center_left_mm),
                            (result.contact_right_mm, axle.wheel_center_right_mm)):
        np.testing.assert_allclose(contact, center - [0.0, 0.0, axle.wheel_radius_mm],
                                   rtol=0, atol=1e-9)


def test_link_forces_equal_the_reference_multipliers(solved):
    axle, results = solved
    for state, result in zip(STATES, results, strict=True):
        model, X, _ = _reference_state(axle, state)
        pos = {name: X[model.index[name]] for name in model.names}
        # the wheel loads and the springs as one wrench about the origin, put on
        # three reference axle points as forces (least norm, exact)
        force, moment = np.zeros(3), np.zeros(3)
        for p, f, m in _wheel_wrenches(result):
            force, moment = force + f, moment + np.cross(p, f) + m
        for seat, f in _spring_forces(axle, result, pos):
            force, moment = force + f, moment + np.cross(pos[seat], f)
        names = ("wc_left", "wc_right", "lower_link_axle_left")
        a = np.zeros((6, 9))
        for k, name in enumerate(names):
            a[:3, 3 * k:3 * k + 3] = np.eye(3)
            p = pos[name]
            a[3:, 3 * k:3 * k + 3] = [[0, -p[2], p[1]], [p[2], 0, -p[0]], [-p[1], p[0], 0]]
        wrench = np.concatenate([force, moment])
        f = np.linalg.lstsq(a, wrench, rcond=None)[0]
        assert np.abs(a @ f - wrench).max() < 1e-12 * np.abs(wrench).max()
        ref = axle_statics(axle, *state, {n: f[3 * k:3 * k + 3] for k, n in enumerate(names)})
        assert set(ref.links_N) == set(result.links_N)
        for name, value in ref.links_N.items():
            assert abs(result.links_N[name] - value) < TOL, (state, name)
        assert np.abs(ref.wheel_support_N).max() < TOL, state
        assert result.residual_N < 1e-9 * SCALE


def test_virtual_work_of_the_loads_equals_the_springs(solved):
    axle, results = solved
    for state, result in zip(STATES, results, strict=True):
        model, X, T = _reference_state(axle, state)
        pos = {name: X[model.index[name]] for name in model.names}
        axle_points = [n for n in model.mech.body("axle").points if n in model.unknown_names]
        rows = [model.unknown_names.index(n) for n in axle_points]
        P = X[model.unknown][rows]
        for ds in (np.array([1.0, 0.0]), np.array([0.0, 1.0]), np.array([0.6, -0.8])):
            omega, v0 = twist(P, (T.reshape(-1, 3, 2) @ ds)[rows])
            applied = sum(f @ (v0 + np.cross(omega, p)) + m @ omega
                          for p, f, m in _wheel_wrenches(result))
            springs = sum(f @ (v0 + np.cross(omega, pos[seat]))
                          for seat, f in _spring_forces(axle, result, pos))
            assert abs(applied) > 1e3 * TOL            # the motion does work
            assert abs(applied + springs) < TOL, (state, ds)


def test_free_bodies_balance(solved):
    axle, results = solved
    for result in results:
        force, moment = np.zeros(3), np.zeros(3)
        for p, f, m in _wheel_wrenches(result):
            force, moment = force + f, moment + np.cross(p, f) + m
        road = (force.copy(), moment.copy())
        for joint in result.axle_joints.values():
            force = force + joint.force_N
            moment = moment + np.cross(joint.position_mm, joint.force_N) + 1000.0 * joint.moment_Nm
        assert np.linalg.norm(force) < TOL
        assert np.linalg.norm(moment) < TOL * 1000.0
        # the chassis takes the road's wrench (through every link, pivot and spring)
        force, moment = np.zeros(3), np.zeros(3)
        for joint in result.chassis_pickups.values():
            force = force + joint.force_N
            moment = moment + np.cross(joint.position_mm, joint.force_N) + 1000.0 * joint.moment_Nm
        np.testing.assert_allclose(force, road[0], rtol=0, atol=TOL)
        np.testing.assert_allclose(moment, road[1], rtol=0, atol=TOL * 1000.0)
        # each link of the file: equal and opposite end forces along its line
        for link in axle.links:
            if link.name not in result.links_N:        # the parallel 4-link's real upper links
                continue
            on_axle = result.axle_joints[link.axle_point]
            on_body = result.chassis_pickups[link.body_point]
            line = on_body.position_mm - on_axle.position_mm
            line /= np.linalg.norm(line)
            np.testing.assert_allclose(on_axle.force_N, result.links_N[link.name] * line,
                                       rtol=0, atol=TOL)
            np.testing.assert_allclose(on_body.force_N, -on_axle.force_N, rtol=0, atol=TOL)


def test_a_lateral_load_loads_the_panhard_rod_not_the_trailing_links():
    """Equal and opposite vertical loads aside, a pure lateral force at the
    contact patches goes through the rod (the only lateral member): its
    lateral component carries the whole side force."""
    axle = load_axle(SHIPPED["heavy_truck_rear_panhard"])
    side = WheelLoad(fy_N=5000.0)
    result = AxleStatics(DependentAxle(axle)).solve(0.0, 0.0, side, side)
    rod = result.axle_joints["panhard_rod_axle"].force_N
    lateral = sum(j.force_N[1] for j in result.axle_joints.values())
    assert lateral == pytest.approx(-10000.0, abs=1e-6)
    assert abs(rod[1]) > 0.9 * 10000.0


@pytest.mark.parametrize("stem, words", [
    ("hatchback_rear_twist_beam", "statics of a twist_beam need its beam's torsional rate"),
    ("heavy_truck_front_leaf", "mechanism is not solved yet")])
def test_unsolved_types_are_one_line_errors(stem, words):
    with pytest.raises(SuspkitInputError) as err:
        AxleStatics(DependentAxle(load_axle(SHIPPED[stem])))
    text = str(err.value)
    assert "\n" not in text and words in text and text.startswith(str(SHIPPED[stem]))


# -- suspkit loads AXLEFILE ---------------------------------------------------------------
HARDPOINTS = SHIPPED["heavy_truck_rear_panhard"].parent.parent
TRUCK = HARDPOINTS / "heavy_truck_axles.toml"       # names heavy_truck_rear_panhard as its rear


def _table(path):
    import json

    return {k: np.array([row[k] for row in json.loads(path.read_text())["rows"]], dtype=float)
            for k in json.loads(path.read_text())["rows"][0]}


def test_loads_command_writes_each_case_of_the_axle(capsys, tmp_path):
    from cli_run import run_cli

    from suspkit import fields
    from suspkit.loads.axle_cases import wheel_loads
    from suspkit.loads.cases import BUILTIN, AxleLoading, LoadCase
    from suspkit.vehicle import load_vehicle
    from suspkit.vehicle_design import design

    axle_path = SHIPPED["heavy_truck_rear_panhard"]
    cases = tmp_path / "cases.toml"        # a turn below the truck's rollover threshold
    cases.write_text("[cases.turn]\nlateral_g = -0.3\n")
    result = run_cli(capsys, "loads", axle_path, "--vehicle", TRUCK, "--cases", cases,
                     "--case", "braking", "--case", "turn", "--steps", "3", "--bump", "-30:30",
                     "--out", tmp_path / "out")
    assert result.code == 0, result.stderr
    assert "panhard_rod_N" in result.stdout
    vehicle = load_vehicle(TRUCK)
    loading = AxleLoading.of(vehicle, "rear", design(vehicle, size=False).axle("rear"))
    statics = AxleStatics(DependentAxle(load_axle(axle_path)))
    braking = _table(tmp_path / "out" / "braking.json")
    # the vehicle's braking: the rear unloads by the longitudinal transfer, each wheel brakes
    transfer = -1.5 * loading.weight_N * loading.cg_height_m / loading.wheelbase_m
    assert braking["fz_N_left"][0] + braking["fz_N_right"][0] == pytest.approx(
        loading.axle_load_N + transfer, rel=1e-12)
    np.testing.assert_allclose(braking["fx_N_left"], -1.5 * loading.weight_N
                               * loading.brake_share / 2.0, rtol=1e-12)
    corner = _table(tmp_path / "out" / "turn.json")
    assert corner["fz_N_right"][0] > 0.0
    assert corner["fz_N_left"][0] - corner["fz_N_right"][0] == pytest.approx(
        2 * 0.3 * loading.transfer_per_g_N, rel=1e-12)
    for side in ("left", "right"):          # both tires push the axle to the right
        np.testing.assert_allclose(corner[f"fy_N_{side}"], -0.3 * corner[f"fz_N_{side}"],
                                   rtol=1e-12)
    # each row is the statics of its state under the case's two wheel loads
    for case, table in ((BUILTIN["braking"], braking),
                        (LoadCase("turn", lateral_g=-0.3), corner)):
        pair = wheel_loads(case, loading)
        for i, travel in enumerate(table["travel_mm"]):
            direct = statics.solve(travel, travel, *pair)
            for link, value in direct.links_N.items():
                column = link.replace("_left", "_N_left").replace("_right", "_N_right")
                column = column if column != link else f"{link}_N"
                assert table[column][i] == pytest.approx(value, rel=1e-12, abs=1e-9)
            assert table["spring_N_left"][i] == pytest.approx(direct.spring_force_left_N,
                                                              rel=1e-12)
            pickup = direct.chassis_pickups["panhard_rod_body"].force_N
            assert table["chassis_panhard_rod_body_y_N"][i] == pytest.approx(pickup[1],
                                                                             rel=1e-12)
    for column in braking:                  # every column's words and unit are registered
        base = column.removesuffix("_left").removesuffix("_right")
        if not column.startswith("chassis_"):
            assert base in fields.REGISTRY, column
    assert (tmp_path / "out" / "braking.csv").read_text().startswith("travel_mm,fx_N_left,")


def test_loads_command_explicit_cases_mirror_the_right_wheel(capsys, tmp_path):
    from cli_run import run_cli

    cases = tmp_path / "cases.toml"
    cases.write_text("[cases.kerb]\nfz_N = 20000.0\nfy_N = 3000.0\nmz_Nm = 50.0\n")
    result = run_cli(capsys, "loads", SHIPPED["watt_sedan_rear"], "--cases", cases,
                     "--case", "kerb", "--steps", "2", "--out", tmp_path / "out")
    assert result.code == 0, result.stderr
    table = _table(tmp_path / "out" / "kerb.json")
    np.testing.assert_allclose(table["fy_N_left"], 3000.0)
    np.testing.assert_allclose(table["fy_N_right"], -3000.0)
    np.testing.assert_allclose(table["mz_Nm_right"], -50.0)
    # the chassis takes the road's forces: the two Fy cancel, the Fz add up
    for axis, total in (("x", 0.0), ("y", 0.0), ("z", 40000.0)):
        column = sum(v for k, v in table.items()
                     if k.startswith("chassis_") and k.endswith(f"_{axis}_N"))
        np.testing.assert_allclose(column, total, rtol=0, atol=1e-6)


@pytest.mark.parametrize("args, words", [
    (("axles/hatchback_rear_twist_beam.toml", "--vehicle", "heavy_truck_axles.toml"),
     "type: statics of a twist_beam need its beam's torsional rate"),
    (("axles/heavy_truck_front_leaf.toml",), "type: the 'leaf_spring' mechanism is not solved"),
    (("axles/watt_sedan_rear.toml", "--vehicle", "heavy_truck_axles.toml"),
     "--vehicle: names"),
    (("axles/watt_sedan_rear.toml", "--axle", "rear"), "--axle: --axle picks the axle of"),
    (("axles/watt_sedan_rear.toml",), "--vehicle: the built-in cases are in g"),
    (("axles/heavy_truck_rear_panhard.toml", "--vehicle", "heavy_truck_axles.toml",
      "--axle", "front"), "--axle: its front axle is not"),
    (("axles/heavy_truck_rear_panhard.toml", "--vehicle", "heavy_truck_axles.toml",
      "--bump", "-900:50"), "axle locks up at travel"),
])
def test_loads_command_bad_input_one_line_exit_2(args, words, capsys, tmp_path):
    from cli_run import run_cli

    args = [HARDPOINTS / a if a.endswith(".toml") else a for a in args]
    result = run_cli(capsys, "loads", *args, "--out", tmp_path / "out")
    assert result.code == 2
    assert result.stdout == ""
    assert result.stderr.startswith("error: ") and result.stderr.count("\n") == 1
    assert words in result.stderr
    assert not (tmp_path / "out").exists()


# -- compliance of the bushed links (K&C rig: wheel heights held) --------------------------
def _bushed(name):
    """The axle ``name`` with every link of its type bushed (distinct rates)."""
    from shipped import axle_data

    from suspkit.axle_file import AXLE_TYPES

    raw = axle_data(name) if name in SHIPPED else axle_variants()[name]
    kind = AXLE_TYPES[raw["type"]]
    raw["bushings"] = {link: {"radial_N_per_mm": 9000.0 + 2500.0 * k, "axial_N_per_mm": 2000.0}
                       for k, link in enumerate(kind.side_links + kind.center_links)}
    return axle_from_dict(raw, source=f"{name}.toml")


@pytest.mark.parametrize("name", CASES)
@pytest.mark.parametrize("state", [(0.0, 0.0), (35.0, -25.0)])
def test_compliance_is_symmetric_and_matches_the_reference_stiffness(name, state):
    """The unit-load compliance against the reference's natural coordinates:
    the bushed links' rows become springs of their rate along the link,
    every other row (rigid bodies, rigid links, the wheel-height drivers) held,
    solved as one stiffness problem (KKT) for unit forces at the wheel centers."""
    from suspkit.loads.axle_compliance import RESPONSES, axle_compliance

    axle = _bushed(name)
    result = axle_compliance(DependentAxle(axle), *state)
    g = result.matrix
    assert np.abs(g - g.T).max() <= 1e-9 * np.abs(g).max()        # Maxwell-Betti
    model, X, _ = _reference_state(axle, state)
    _, jac = model.residual_jacobian(X, np.array(state))
    c = jac[:, model.columns]
    n = c.shape[1]
    springs = {k.name: k for k in model.mech.links if k.name in result.link_rates_N_per_mm}
    assert springs                                  # every case has bushed links
    rows = [model.owner.index(k) for k in springs]
    stiffness = np.zeros((n, n))
    for link in springs.values():
        a, b = X[model.index[link.a]], X[model.index[link.b]]
        e = np.zeros((len(model.names), 3))         # elongation per motion of the axle end
        e[model.index[link.b]] = (b - a) / np.linalg.norm(b - a)
        e = e.ravel()[model.columns]
        stiffness += result.link_rates_N_per_mm[link.name] * np.outer(e, e)
    held = np.delete(c, rows, axis=0)
    kkt = np.block([[stiffness, held.T], [held, np.zeros((len(held), len(held)))]])
    axle_points = [p for p in model.mech.body("axle").points if p in model.unknown_names]
    ui = [model.unknown_names.index(p) for p in axle_points]
    for column, (side, axis) in enumerate((("left", 0), ("left", 1), ("right", 0),
                                           ("right", 1))):
        load = np.zeros((len(model.names), 3))
        load[model.index[f"wc_{side}"], axis] = 1.0
        rhs = np.concatenate([load.ravel()[model.columns], np.zeros(len(held))])
        dx = np.linalg.lstsq(kkt, rhs, rcond=None)[0][:n].reshape(-1, 3)
        moved = np.zeros((len(model.names), 3))
        moved[model.unknown] = dx
        expected = [moved[model.index["wc_left"], 0], moved[model.index["wc_left"], 1],
                    moved[model.index["wc_right"], 0], moved[model.index["wc_right"], 1],
                    twist(X[model.unknown][ui], dx[ui])[0][2]]
        scale = np.abs(g).max()
        for row, value in enumerate(expected):
            assert abs(g[row, column] - value) <= 1e-9 * scale, (RESPONSES[row], column)
    assert result.lateral_mm_per_kN > 0.0


def test_compliance_needs_a_bushed_link():
    from suspkit.loads.axle_compliance import axle_compliance

    with pytest.raises(SuspkitInputError, match="bushings: no bushed link"):
        axle_compliance(DependentAxle(load_axle(SHIPPED["watt_sedan_rear"])))
