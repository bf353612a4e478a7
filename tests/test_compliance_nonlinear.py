"""The large-load compliant equilibrium (suspkit.loads.elastic, driven by
suspkit.loads.compliance): the rigid limit against the Pinocchio statics,
an independent minimizer of the same potential (scipy SLSQP, absolute
rotation vectors, finite-difference gradients), a one-degree-of-freedom
closed form with large rotation, quadratic convergence of Newton (the exact
stiffness), agreement with the K&C tangent to second order in the load, path
independence, and a free body named."""

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq, minimize
from scipy.spatial.transform import Rotation

from suspkit.errors import SuspkitInputError
from suspkit.linkage import Linkage
from suspkit.linkage.topology import build_topology
from suspkit.loads.bushings import Compliances
from suspkit.loads.compliance import Preloads, add_bushing, compliant_loads, corner_model
from suspkit.loads.elastic import Distance, ElasticModel
from suspkit.loads.load import WheelLoad
from suspkit.loads.statics import Statics
from suspkit.vehicle_design import design
from tests.test_compliance import SHIPPED, links_for, with_bushings

LOAD = WheelLoad(fx_N=-1750.0, fy_N=-4500.0, fz_N=4500.0, mz_Nm=-40.0,
                 spin_torque_to_chassis=0.3, spin_torque_to_upright=0.7, arb_torque_Nm=60.0)


def preloads(linkage, state, load, split="equal"):
    rigid = Statics(linkage, axial_split=split).solve(state, load)
    return rigid, Preloads(rigid.members_N["spring"], rigid.members_N.get("arb_link", 0.0))


@pytest.mark.parametrize("name", SHIPPED)
def test_rigid_limit_is_the_pinocchio_statics(name):
    """No bushings: nothing moves, and every member, upright joint and chassis
    pickup force equals the Pinocchio statics (the first pivot of a rigid
    hinge takes the axial force: axial split "front"); the rig carries nothing."""
    corner, _ = with_bushings(name)
    linkage = Linkage(corner)
    for state in linkage.solve_path(np.array([-25.0, 0.0, 30.0])):
        rigid, pre = preloads(linkage, state, LOAD, split="front")
        mine = compliant_loads(corner, state, Compliances({}), LOAD, pre)
        scale = max(abs(v) for v in rigid.members_N.values())
        assert abs(mine.rig_force_N) < 1e-9 * scale
        assert np.abs(mine.contact_displacement_mm).max() < 1e-9
        for member, force in mine.members_N.items():
            assert force == pytest.approx(rigid.members_N[member], abs=1e-9 * scale)
        for mine_joints, theirs in ((mine.upright_joints, rigid.upright_joints),
                                    (mine.chassis_pickups, rigid.chassis_pickups)):
            common = set(mine_joints) & set(theirs)
            for point in common:
                np.testing.assert_allclose(mine_joints[point].force_N, theirs[point].force_N,
                                           atol=1e-9 * scale)
        pivots = {"lca_front", "lca_rear", "uca_front", "uca_rear", "rocker_pivot",
                  "rocker_axis", "strut_top", "tie_rod_inner", "spring_inner"}
        assert pivots & set(corner.points) <= set(mine.chassis_pickups)
        assert {"lca_outer", "tie_rod_outer"} <= set(mine.upright_joints)


def _solved(name, travel=10.0, load=LOAD):
    corner, comp = with_bushings(name, **links_for(name))
    linkage = Linkage(corner)
    state = linkage.solve_path(travel)[0]
    _, pre = preloads(linkage, state, load)
    model, handles = corner_model(corner, state, comp, load, pre)
    return model, model.solve()


def _independent(model: ElasticModel) -> tuple[np.ndarray, np.ndarray]:
    """Minimize the model's potential under its constraints with SLSQP over
    (origin shift mm, rotation vector mrad) per body from the reference;
    (origins, rotation vectors)."""
    B = len(model.bodies)
    handles = range(model.n_handles)
    ref = np.array([model.handle_reference(h) for h in handles])
    body = [model.handle_body(h) for h in handles]
    point = np.array([model.is_point(h) for h in handles])

    def positions(q):
        q = q.reshape(B, 6)
        X = ref.copy()
        for b, name in enumerate(model.bodies):
            R = Rotation.from_rotvec(q[b, 3:] / 1000.0).as_matrix()
            moving = np.array([x == name for x in body]) & point
            turning = np.array([x == name for x in body]) & ~point
            X[moving] = model.origin0[b] + q[b, :3] + (ref[moving] - model.origin0[b]) @ R.T
            X[turning] = ref[turning] @ R.T
        return X

    energies = [e for e in model.elements if e.stiffness is not None]
    constraints = [e for e in model.elements if e.stiffness is None]

    def potential(q):
        X = positions(q)
        total = 0.0
        for e in energies:
            c = e.measure.evaluate(X)[0] - e.reference
            total += float(np.sum(0.5 * e.stiffness * c * c + e.preload * c))
        return total

    def violation(q):
        X = positions(q)
        return np.concatenate([e.measure.evaluate(X)[0] - e.reference for e in constraints])

    def central(f, q, h=1e-5):
        cols = []
        for i in range(len(q)):
            d = np.zeros(len(q))
            d[i] = h
            cols.append((f(q + d) - f(q - d)) / (2 * h))
        return np.array(cols).T

    result = minimize(potential, np.zeros(6 * B), jac=lambda q: central(potential, q),
                      method="SLSQP", options={"ftol": 1e-16, "maxiter": 500},
                      constraints=[{"type": "eq", "fun": violation,
                                    "jac": lambda q: central(violation, q)}])
    assert result.success, result.message
    q = result.x.reshape(B, 6)
    return model.origin0 + q[:, :3], q[:, 3:] / 1000.0


@pytest.mark.parametrize("name", [
    "ecoprt_rear",                                                    # ~5-13 s
    pytest.param("ecoprt_front", marks=pytest.mark.slow),             # 10-45 s each
    pytest.param("macpherson_hatchback", marks=pytest.mark.slow),
    pytest.param("pushrod_fsae", marks=pytest.mark.slow)])
def test_an_independent_minimizer_agrees(name):
    model, eq = _solved(name)
    origins, rotvecs = _independent(model)
    assert np.abs(origins - eq.origins_mm).max() < 1e-6                        # mm
    mine = np.array([Rotation.from_matrix(R).as_rotvec() for R in eq.rotations])
    assert np.abs(rotvecs - mine).max() < 1e-8                                 # rad
    assert np.abs(eq.origins_mm - model.origin0).max() > 0.1    # it did deform


def test_arm_on_a_spring_closed_form():
    """An arm of length R on a rigid hinge (axis x) with a vertical spring
    (rate k, unloaded at the reference) from its tip to the chassis and a
    dead load F down at the tip: the angle solves k (l - H) dl/dtheta =
    -F R cos(theta) with l = |tip - top|; the rotation is large (-19 deg)."""
    R, H, k, F = 300.0, 200.0, 30.0, 3000.0
    model = ElasticModel({"arm": np.array([0.0, R / 2, 0.0])})
    axis = np.array([1.0, 0.0, 0.0])
    add_bushing(model, "arm", "front", np.array([50.0, 0.0, 0.0]), axis, None)
    add_bushing(model, "arm", "rear", np.array([-50.0, 0.0, 0.0]), axis, None, rigid_axial=False)
    tip = np.array([0.0, R, 0.0])
    model.add("spring", Distance(model.point("arm", tip), model.point("chassis", tip + [0, 0, H])),
              k)
    model.load("load", "arm", np.array([0.0, 0.0, -F]), tip)
    eq = model.solve()

    def length(t):
        return np.hypot(R * np.cos(t) - R, R * np.sin(t) - H)

    def dV(t, h=1e-7):
        energy = lambda a: 0.5 * k * (length(a) - H) ** 2 + F * R * np.sin(a)  # noqa: E731
        return (energy(t + h) - energy(t - h)) / (2 * h)

    theta = brentq(dV, -1.2, 0.0)
    mine = Rotation.from_matrix(eq.rotations[0]).as_rotvec()
    assert mine[0] == pytest.approx(theta, abs=1e-8)
    assert np.abs(mine[1:]).max() < 1e-12
    assert np.degrees(theta) < -15.0
    linear = model.tangent_compliance()[3, 0]
    assert abs(linear - theta) > 1e-3        # the first-order answer is 0.066 deg off


@pytest.mark.parametrize("name", SHIPPED)
def test_the_compliant_pose_moves_each_point_with_its_body(name):
    """Deformed points: the contact point by the reported displacement,
    chassis points not at all, and a rigid link's ends keep its length."""
    corner, comp = with_bushings(name)            # links rigid, pivots bushed
    linkage = Linkage(corner)
    state = linkage.solve_path(10.0)[0]
    _, pre = preloads(linkage, state, LOAD)
    result = compliant_loads(corner, state, comp, LOAD, pre)
    p, q = state.points_mm, result.points_mm
    np.testing.assert_allclose(q["contact"] - p["contact"], result.contact_displacement_mm)
    for name_, body in build_topology(corner).point_body.items():
        if body == "chassis":
            np.testing.assert_array_equal(q[name_], p[name_])
    a, b = "tie_rod_inner", "tie_rod_outer"
    assert np.linalg.norm(q[b] - q[a]) == pytest.approx(np.linalg.norm(p[b] - p[a]), abs=1e-9)
    assert np.abs(q["lca_outer"] - p["lca_outer"]).max() > 0.1
    assert np.linalg.norm(result.spin_axis) == pytest.approx(1.0, abs=1e-12)


@pytest.mark.parametrize("name", SHIPPED)
def test_newton_converges_quadratically(name):
    _, eq = _solved(name)
    steps = eq.step_history
    assert eq.increments == 1 and len(steps) <= 7
    for before, after in zip(steps, steps[1:], strict=False):
        if before < 1.0 and after > 1e-9:              # above the round-off floor
            assert after <= 10.0 * before**2
    assert eq.residual < 1e-5                         # N / N mm


def test_small_loads_meet_the_tangent_to_second_order():
    """nonlinear - linear camber/toe shrink with the load squared."""
    gaps = []
    for factor in (1e-2, 1e-1):
        corner, comp = with_bushings("ecoprt_rear", **links_for("ecoprt_rear"))
        linkage = Linkage(corner)
        state = linkage.solve_path(0.0)[0]
        load = LOAD.scaled(factor)
        _, pre = preloads(linkage, state, load)
        s = compliant_loads(corner, state, comp, load, pre)
        gaps.append(abs(s.toe_deg - s.toe_linear_deg) + abs(s.camber_deg - s.camber_linear_deg))
    assert 60.0 < gaps[1] / gaps[0] < 160.0
    assert gaps[1] > 1e-4


def test_the_path_does_not_matter():
    """Conservative loads: one increment or several (1/8, 1/4, 1/2, ...) give the same state."""
    model, eq = _solved("pullrod_fsae")
    stepped = model.solve(first_increment=1.0 / 8)
    assert stepped.increments >= 3
    assert np.abs(stepped.origins_mm - eq.origins_mm).max() < 1e-9
    assert np.abs(stepped.rotations - eq.rotations).max() < 1e-12


def test_a_free_body_is_named():
    model = ElasticModel({"rocker": np.zeros(3)})
    axis = np.array([0.0, 1.0, 0.0])
    add_bushing(model, "rocker", "pivot", np.zeros(3), axis, None)
    add_bushing(model, "rocker", "axis", axis * 40.0, axis, None, rigid_axial=False)
    model.load("load", "rocker", np.array([0.0, 0.0, 100.0]), np.array([80.0, 0.0, 0.0]))
    with pytest.raises(SuspkitInputError, match="rocker can move freely"):
        model.solve()


def test_bushed_pickups_share_the_axial_force_by_stiffness():
    """The loads tables of a bushed corner: with stiff radial rates, an arm's
    force along its pivot axis is shared by the two bushings' axial rates
    (3:1 here), where the rigid statics needs a convention ("equal")."""
    import tomllib

    from suspkit.hardpoints import corner_from_dict
    from suspkit.loads.analysis import analyze
    from suspkit.loads.cases import load_cases
    from suspkit.vehicle import load_vehicle

    data = tomllib.loads(open("hardpoints/ecoprt_front.toml").read())
    data["bushings"] = {"lca_front": {"radial_N_per_mm": 1e8, "axial_N_per_mm": 3e6},
                        "lca_rear": {"radial_N_per_mm": 1e8, "axial_N_per_mm": 1e6}}
    corner = corner_from_dict(data, source="x")
    table = analyze(corner, [load_cases()["braking_cornering"]], np.array([0.0]),
                    design=design(load_vehicle("hardpoints/ecoprt.toml"), size=False),
                    axle="front").cases[0].table
    p = Linkage(corner).solve_path(0.0)[0].points_mm
    axis = (p["lca_front"] - p["lca_rear"]) / np.linalg.norm(p["lca_front"] - p["lca_rear"])

    def axial(prefix, point):
        return sum(table[f"{prefix}_{point}_{a}_N"][0] * axis[k] for k, a in enumerate("xyz"))

    total = axial("bushed", "lca_front") + axial("bushed", "lca_rear")
    assert abs(total) > 100.0
    assert axial("bushed", "lca_front") / total == pytest.approx(0.75, abs=1e-3)
    assert axial("chassis", "lca_front") / total == pytest.approx(0.5, abs=1e-3)
    assert total == pytest.approx(axial("chassis", "lca_front") + axial("chassis", "lca_rear"),
                                  rel=1e-3)


@pytest.mark.parametrize("name", ["ecoprt_front", "macpherson_hatchback", "pullrod_fsae"])
def test_kc_about_the_loaded_state_is_its_exact_tangent(name):
    """The K&C matrix about a loaded state equals central differences of the
    nonlinear solve in each contact force (spring and bar forces held; the
    spin torque all on the upright, so that a change of Fx is only that), and
    stays symmetric (conservative loads). (A moment's columns are the pure
    world moment; the solve applies a moment as constant-force couples, which
    turn with the upright: they differ by its rotation, a few %.)"""
    from suspkit.loads.compliance import kc_at

    load = replace(LOAD, spin_torque_to_chassis=0.0, spin_torque_to_upright=1.0)
    corner, comp = with_bushings(name, **links_for(name))
    linkage = Linkage(corner)
    state = linkage.solve_path(10.0)[0]
    _, pre = preloads(linkage, state, load)
    base = compliant_loads(corner, state, comp, load, pre)
    G = base.kc.matrix

    def solved(**change):
        return compliant_loads(corner, state, comp, replace(load, **change), pre)

    for column, key, step, unit in ((0, "fx_N", 1.0, 1.0), (1, "fy_N", 1.0, 1.0),
                                    (2, "fz_N", 1.0, 1.0)):
        plus = solved(**{key: getattr(load, key) + step})
        minus = solved(**{key: getattr(load, key) - step})
        move = (plus.contact_displacement_mm - minus.contact_displacement_mm) / (2 * step * unit)
        turn = Rotation.from_matrix(
            Rotation.from_rotvec(np.radians(plus.upright_rotation_deg)).as_matrix()
            @ Rotation.from_rotvec(np.radians(minus.upright_rotation_deg)).as_matrix().T
        ).as_rotvec() / (2 * step * unit)
        np.testing.assert_allclose(G[:3, column], move, rtol=1e-5, atol=1e-7 * np.abs(move).max())
        np.testing.assert_allclose(G[3:, column], turn, rtol=1e-5, atol=1e-7 * np.abs(turn).max())
    for rows in (slice(0, 3), slice(3, 6)):
        for cols in (slice(0, 3), slice(3, 6)):
            block, mirror = G[rows, cols], G[cols, rows].T
            assert np.abs(block - mirror).max() <= 1e-6 * np.abs(block).max() + 1e-15
    at_rest = compliant_loads(corner, state, comp, load.scaled(1e-6),
                              Preloads(pre.spring_N * 1e-6, pre.arb_link_N * 1e-6))
    kc_at_zero = kc_at(corner, state, comp)
    np.testing.assert_allclose(at_rest.kc.matrix, kc_at_zero.matrix, rtol=1e-4,
                               atol=1e-6 * np.abs(kc_at_zero.matrix).max())
    assert abs(base.kc.steer_per_lateral_deg_per_kN
               - kc_at_zero.steer_per_lateral_deg_per_kN) > 1e-4   # the preload shows


def test_bushings_too_soft_for_a_case_leave_its_states_empty(capsys, tmp_path):
    """100 N/mm bushings cannot hold 3 g bump (the spring's thrust buckles the
    arms): loads and kc still write every table, the bushed columns of those
    states empty (NaN in CSV, null in JSON), and say so in one note per case."""
    import json

    from tests.cli_run import run_cli

    soft = "{ radial_N_per_mm = 100.0, axial_N_per_mm = 30.0 }"
    path = tmp_path / "soft.toml"
    path.write_text(open("hardpoints/ecoprt_front.toml").read() + "\n[bushings]\n" + "".join(
        f"{p} = {soft}\n" for p in ("lca_front", "lca_rear", "uca_front", "uca_rear")))
    result = run_cli(capsys, "loads", path, "--vehicle", "hardpoints/ecoprt.toml", "--axle",
                     "front", "--case", "bump", "--case", "static", "--steps", "3",
                     "--out", tmp_path / "loads")
    assert result.code == 0, result.output
    assert "note: bump (bushed_* columns): 3 state(s) without a compliant equilibrium" \
        in result.stdout and "too soft to hold it" in result.stdout
    rows = json.loads((tmp_path / "loads" / "bump.json").read_text())["rows"]
    assert rows[1]["bushed_lca_front_N"] is None and rows[1]["spring_N"] < 0.0
    static = json.loads((tmp_path / "loads" / "static.json").read_text())["rows"]
    assert static[1]["bushed_lca_front_N"] > 0.0
    result = run_cli(capsys, "kc", path, "--vehicle", "hardpoints/ecoprt.toml", "--axle",
                     "front", "--case", "bump", "--steps", "3", "--out", tmp_path / "kc")
    assert result.code == 0 and "note: case bump: 3 state(s)" in result.stdout


#: the deflection (mm) over which a rubber bushing is linear: past a few mm
#: it meets its snubber and stiffens, which the model's linear rates do not
#: have, so a load that needs more has no equilibrium the model can stand for
LINEAR_RANGE_MM = 3.0
#: the margin the load keeps below the first-order buckling load (the spring's
#: thrust and the joint forces soften the upright's fore-aft and wind-up mode,
#: which only the axial rates hold; the nonlinear path buckles at about 2/3 of
#: the first-order estimate)
BUCKLING_MARGIN = 3.0


def within_reach(model: ElasticModel) -> float:
    """The factor (<= 1) that brings the model's loads and preloads within
    reach of its linear bushings: the first-order deflection of every bushed
    pivot at most :data:`LINEAR_RANGE_MM`, and the first-order buckling load
    at least :data:`BUCKLING_MARGIN` times the load (the tangent K0 + s dK on
    the constraints' tangent space stays positive definite for s up to the
    margin; dK: the geometric stiffness of the loads, the preloads and the
    first-order constraint forces). Both scale with the load, so scaling
    the load keeps every example instead of rejecting some."""
    from scipy.linalg import eigh, null_space

    grad0, grad1, K0, C = model._at_reference()
    n, m = model.n, len(C)
    solution = model._kkt_solve(K0, C, np.concatenate([-(grad1 - grad0), np.zeros(m)]))
    step, forces = solution[:n], solution[n:]
    deflection = max(np.linalg.norm(model.point_map(e.measure.handles[0]) @ step)
                     for e in model.elements if e.name.startswith("pivot:")
                     and e.name.rpartition(":")[2] in ("radial", "axial"))
    X, lever, _ = model._reference()
    dK = model._linearize(X, lever, 1.0, forces)[1] - K0
    null = null_space(C)
    softening = eigh(-null.T @ dK @ null, null.T @ K0 @ null, eigvals_only=True).max()
    buckling = 1.0 / softening if softening > 0.0 else np.inf
    reach = LINEAR_RANGE_MM / deflection if deflection > 0.0 else np.inf
    return min(1.0, reach, buckling / BUCKLING_MARGIN)


def _soft_rear(rate, axial, travel):
    """ecoprt_rear with every pivot bushed at ``rate`` N/mm radial (axial
    ``axial`` times it) and a 40 kN/mm toe link, solved at ``travel`` mm."""
    corner, comp = with_bushings("ecoprt_rear", scale=rate / 4000.0)
    comp = Compliances({p: replace(b, axial_N_per_mm=b.radial_N_per_mm * axial)
                        for p, b in comp.bushings.items()}, tie_rod_N_per_mm=40000.0)
    return corner, comp, Linkage(corner).solve_path(travel)[0]


@settings(max_examples=12, deadline=None)
@given(name=st.sampled_from(SHIPPED), rate=st.floats(800.0, 30000.0),
       axial=st.floats(0.1, 1.0), fx=st.floats(-4000.0, 4000.0),
       fy=st.floats(-5000.0, 5000.0), fz=st.floats(0.0, 8000.0),
       travel=st.floats(-30.0, 30.0))
@example(name="ecoprt_rear", rate=800.0, axial=0.25, fx=1574.0, fy=0.0, fz=1.0, travel=0.0)
@example(name="ecoprt_rear", rate=800.0, axial=0.1, fx=0.0, fy=-5000.0, fz=8000.0, travel=30.0)
def test_the_compliant_equilibrium_balances_its_forces(name, rate, axial, fx, fy, fz, travel):
    """Any realistic bushing rates and tire load within the bushings' reach
    (:func:`within_reach`: the load scaled down where linear bushings would
    deflect past their linear range or the corner would buckle): the solve
    converges, and the tire force, the rig's force and the reactions at
    every chassis pickup sum to zero (the whole suspension's force balance,
    which no single element enforces)."""
    corner, comp = with_bushings(name, scale=rate / 4000.0)
    comp = Compliances({p: replace(b, axial_N_per_mm=b.radial_N_per_mm * axial)
                        for p, b in comp.bushings.items()}, tie_rod_N_per_mm=40000.0)
    linkage = Linkage(corner)
    state = linkage.solve_path(travel)[0]
    load = WheelLoad(fx_N=fx, fy_N=fy, fz_N=fz)
    _, pre = preloads(linkage, state, load)
    reach = within_reach(corner_model(corner, state, comp, load, pre)[0])
    load, pre = load.scaled(reach), Preloads(pre.spring_N * reach, pre.arb_link_N * reach)
    result = compliant_loads(corner, state, comp, load, pre)
    total = load.force_N + np.array([0.0, 0.0, result.rig_force_N]) - sum(
        jf.force_N for jf in result.chassis_pickups.values())
    scale = max(np.abs(load.force_N).max(), abs(pre.spring_N), 1.0)
    assert np.abs(total).max() < 1e-7 * scale
    assert result.residual < 1e-6 * scale * 1000.0


@pytest.mark.parametrize("fx, fy, fz, axial, travel, reached", [
    (1574.0, 0.0, 1.0, 0.25, 0.0, "99.6"),     # a limit load: the upright winds up 20 deg
    (0.0, -5000.0, 8000.0, 0.1, 30.0, "27.3"),  # the spring's thrust buckles the corner
])
def test_a_load_beyond_the_bushings_reach_names_where_it_gives_way(fx, fy, fz, axial, travel,
                                                                     reached):
    """800 N/mm bushings with 200 or 80 N/mm axial rates: the tangent
    stiffness of the upright's fore-aft / wind-up mode falls to zero on the
    way to the load (a limit point: the smallest eigenvalue of the exact
    tangent on the constraints' tangent space goes as the square root of the
    distance to it), so no equilibrium lies on the path from the unloaded
    state. The solve says so in one line, with the share of the load it
    reached (never rounded up to 100 %) and the body that gives way; the same
    case scaled within reach converges (the property test's examples)."""
    corner, comp, state = _soft_rear(800.0, axial, travel)
    load = WheelLoad(fx_N=fx, fy_N=fy, fz_N=fz)
    _, pre = preloads(Linkage(corner), state, load)
    with pytest.raises(SuspkitInputError) as err:
        compliant_loads(corner, state, comp, load, pre)
    message = str(err.value)
    assert "\n" not in message
    assert message.startswith(f"no compliant equilibrium past {reached}% of the load: the "
                              "upright gives way there")
    assert "too soft to hold it" in message
    assert within_reach(corner_model(corner, state, comp, load, pre)[0]) < 0.6


def test_the_property_tests_are_reproducible_under_ci():
    """The CI profile (tests/conftest.py): a fixed seed and no example
    database, so two CI runs draw the same examples."""
    ci = settings.get_profile("ci")
    assert ci.derandomize and ci.database is None and ci.deadline is None


DOC_BUSHINGS = {       # the [bushings] example of docs/loads.md
    "lca_front": {"radial_N_per_mm": 5000.0, "axial_N_per_mm": 1200.0},
    "lca_rear": {"radial_N_per_mm": 3000.0, "axial_N_per_mm": 800.0,
                 "torsional_Nm_per_deg": 0.5},
    "uca_front": {"radial_N_per_mm": 4000.0, "axial_N_per_mm": 1000.0},
    "uca_rear": {"radial_N_per_mm": 4000.0, "axial_N_per_mm": 1000.0},
    "tie_rod_N_per_mm": 30000.0, "steering_N_per_mm": 10000.0}


def _rig_force(scale: float, torsional: bool, load: WheelLoad) -> float:
    import tomllib

    from suspkit.hardpoints import corner_from_dict

    data = tomllib.loads(open("hardpoints/ecoprt_front.toml").read())
    data["bushings"] = {
        k: ({kk: vv * scale for kk, vv in v.items() if torsional or "torsional" not in kk}
            if isinstance(v, dict) else v * scale) for k, v in DOC_BUSHINGS.items()}
    corner = corner_from_dict(data, source="doc")
    linkage = Linkage(corner)
    state = linkage.solve_path(0.0)[0]
    _, pre = preloads(linkage, state, load)
    return compliant_loads(corner, state, corner.extra["compliances"], load, pre).rig_force_N


def test_rig_force_in_the_rigid_limit():
    """Every rate x 10, 100, 1000 (the rigid limit): without torsional or
    conical rates the rig's force falls as 1 / rate; with the docs example's
    torsional rate on lca_rear it levels off (the torsional spring, stiffened
    with the rest, holds part of the load that the spring's rigid-statics
    force balances alone, and the rig takes it back). docs/loads.md states
    the limit for the seed-002 front's static wheel load."""
    from suspkit.loads.cases import BUILTIN, AxleLoading, case_load
    from suspkit.vehicle import load_vehicle

    vehicle = load_vehicle("hardpoints/ecoprt.toml")
    load = case_load(BUILTIN["static"], AxleLoading.of(
        vehicle, "front", design(vehicle, size=False).axle("front"))).load
    free = [_rig_force(s, False, load) for s in (10.0, 100.0, 1000.0)]
    assert free[0] / free[1] == pytest.approx(10.0, rel=1e-2)
    assert free[1] / free[2] == pytest.approx(10.0, rel=1e-2)
    held = [_rig_force(s, True, load) for s in (100.0, 1000.0, 10000.0)]
    assert abs(held[2] - held[1]) < 0.01 * abs(held[2])
    assert abs(held[2]) > 100.0 * abs(free[2])
    docs = " ".join(open("docs/loads.md").read().split())
    assert f"levels off at {held[2]:.3f} N" in docs
