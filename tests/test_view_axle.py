"""The viewer's drawing of a dependent axle (an axle file), headless: the scene
data of `web/axle_scene.py` against the main-path solve
(`suspkit.linkage.dependent.DependentAxle`) in bump, roll and mixed states,
and `suspkit view AXLEFILE` serving and exporting."""

import math

import numpy as np
import pytest
from shipped import AXLES, axle_files, axle_variants

from suspkit.axle_file import axle_from_dict, load_axle
from suspkit.linkage.dependent import DependentAxle
from suspkit.linkage.topology import CHASSIS
from suspkit.web.axle_scene import roll_center_point_mm
from suspkit.web.model import DependentAxleModel, axles_from_file
from suspkit.web.scene import CHASSIS_JOINT, MOVING_JOINT

TOL_MM = 1e-9
STATES = ((0.0, 0.0), (45.0, 0.0), (-60.0, 0.0), (20.0, 3.0), (-30.0, -2.5))   # (mm, deg)


def _axles() -> dict:
    out = {}
    for path in axle_files():
        if load_axle(path).type != "leaf_spring":      # not solved yet (docs/axles.md)
            out[path.stem] = load_axle(path)
    for name, raw in axle_variants().items():
        out[name] = axle_from_dict(raw, source=f"<{name}>")
    return out


AXLE_CASES = _axles()


@pytest.fixture(scope="module")
def drawn():
    """case -> (model, [(state, scene) per STATES])."""
    cache = {}

    def get(case):
        if case not in cache:
            model = DependentAxleModel(AXLE_CASES[case], "axle")
            cache[case] = model, [(s, model.scene(s)) for s in
                                  (model.solve(t, r) for t, r in STATES)]
        return cache[case]
    return get


def _tube(scene, name):
    i = scene.tubes.names.index(f"axle/{name}")
    return scene.tubes.start_mm[i], scene.tubes.end_mm[i]


@pytest.mark.parametrize("case", sorted(AXLE_CASES))
def test_every_link_tube_runs_between_its_solved_ends(case, drawn):
    model, states = drawn(case)
    solver = DependentAxle(model.axle_file)
    axle = model.axle_file
    replaced = solver.template.replaced
    for state, scene in states:
        m = state.motion
        # the same state solved afresh: the tubes sit on the solve's points
        again = solver.solve(m.travel_left_mm, m.travel_right_mm)
        p = {k: v[0] for k, v in again.points_mm.items()}
        for link in axle.links:
            start, end = _tube(scene, link.name)
            np.testing.assert_allclose(start, p[link.body_point], rtol=0, atol=TOL_MM)
            np.testing.assert_allclose(end, p[link.axle_point], rtol=0, atol=TOL_MM)
            length = np.linalg.norm(end - start)
            design = np.linalg.norm(axle.points_mm[link.body_point]
                                    - axle.points_mm[link.axle_point])
            if link.name in replaced:    # the real upper link: its length change is the bind
                bind = getattr(m, f"upper_bind_{link.name.rsplit('_', 1)[-1]}_mm")[0]
                assert length - design == pytest.approx(bind, abs=TOL_MM)
            else:
                assert length == pytest.approx(design, abs=1e-8)
        for spec in solver.topology.links:         # the template's links (Watt rods)
            if spec.inner.startswith("~"):
                assert f"axle/{spec.body}" not in scene.tubes.names   # an equivalent: not drawn
                continue
            start, end = _tube(scene, spec.body)
            np.testing.assert_allclose(start, p[spec.inner], rtol=0, atol=TOL_MM)
            np.testing.assert_allclose(end, p[spec.outer], rtol=0, atol=TOL_MM)
        for name, _, a, b, _ in solver.template.members:   # axle tube, rocker, arms, beam
            start, end = _tube(scene, name)
            np.testing.assert_allclose(start, p[a], rtol=0, atol=TOL_MM)
            np.testing.assert_allclose(end, p[b], rtol=0, atol=TOL_MM)


@pytest.mark.parametrize("case", sorted(AXLE_CASES))
def test_wheels_sit_at_the_solved_centers_with_the_solved_spin_axes(case, drawn):
    model, states = drawn(case)
    solver = model.solver
    axle = model.axle_file
    body_of = solver.topology.point_body
    for state, scene in states:
        m = state.motion
        w = scene.wheels
        assert w.names == ("axle/wheel_left", "axle/wheel_right")
        for k, side in enumerate(("left", "right")):
            np.testing.assert_allclose(w.center_mm[k], m.points_mm[f"wc_{side}"][0], rtol=0,
                                       atol=TOL_MM)
            axis = w.spin_axis[k]
            np.testing.assert_allclose(axis, getattr(m, f"spin_axis_{side}")[0], rtol=0,
                                       atol=1e-12)
            assert np.linalg.norm(axis) == pytest.approx(1.0, abs=1e-12)
            assert math.copysign(1.0, axis[1]) == (1.0 if side == "left" else -1.0)
            # the axis turns with its wheel's body: its angle to every vector between
            # two points of that body keeps its design value
            body = solver.template.wheel_bodies[k]
            carried = [n for n, b in body_of.items() if b == body]
            design_axis = axle_design_axis(axle, side)
            for a, b in zip(carried, carried[1:], strict=False):
                now = m.points_mm[a][0] - m.points_mm[b][0]
                then = solver.points[a] - solver.points[b]
                assert axis @ now == pytest.approx(design_axis @ then, abs=1e-9)
        # the wheel centers' travel and the body roll the sliders asked for
        wl, wr = m.points_mm["wc_left"][0], m.points_mm["wc_right"][0]
        mean = 0.5 * (wl[2] + wr[2]) - axle.wheel_center_left_mm[2]
        assert mean == pytest.approx(state.travel_mm, abs=1e-9)
        assert math.degrees(math.atan2(wl[2] - wr[2], wl[1] - wr[1])) == pytest.approx(
            -state.roll_deg, abs=1e-9)


def axle_design_axis(axle, side):
    """Design spin axis from static camber (- top in) and toe (+ in), written out here."""
    g, d = math.radians(axle.static_camber_deg), math.radians(axle.static_toe_deg)
    return np.array([math.sin(d) * math.cos(g), (1 if side == "left" else -1) * math.cos(d)
                     * math.cos(g), -math.sin(g)])


@pytest.mark.parametrize("case", sorted(AXLE_CASES))
def test_roll_center_marker_is_the_motions_roll_center(case, drawn):
    model, states = drawn(case)
    x = 0.5 * (model.axle_file.wheel_center_left_mm[0] + model.axle_file.wheel_center_right_mm[0])
    for state, scene in states:
        m = state.motion
        i = scene.markers.names.index("axle/roll_center")
        np.testing.assert_array_equal(scene.markers.center_mm[i],
                                      [x, m.roll_center_y_mm[0], m.roll_center_z_mm[0]])
        np.testing.assert_array_equal(roll_center_point_mm(model.solver, m, 0),
                                      scene.markers.center_mm[i])
        assert np.all(np.isfinite(scene.markers.center_mm[i]))
        # the readout is the sweep column of the same state
        assert state.readouts["roll_center_lateral_mm"] == pytest.approx(
            m.roll_center_y_mm[0] - m.lateral_shift_mm[0], abs=1e-12)


@pytest.mark.parametrize("case", sorted(AXLE_CASES))
def test_joints_springs_and_dampers_sit_on_the_solved_points(case, drawn):
    model, states = drawn(case)
    axle, solver = model.axle_file, model.solver
    names = None
    for state, scene in states:
        p = state.motion.points_mm
        if names is None:
            names = (scene.tubes.names, scene.coils.names, scene.joints.names, scene.lines.names,
                     scene.markers.names)
        # one topology for every state: the renderer sends poses only
        assert names == (scene.tubes.names, scene.coils.names, scene.joints.names,
                         scene.lines.names, scene.markers.names)
        assert scene.joints.names == tuple(f"axle/{n}" for n in axle.points_mm)
        for k, name in enumerate(axle.points_mm):
            np.testing.assert_allclose(scene.joints.center_mm[k], p[name][0], rtol=0,
                                       atol=TOL_MM)
            moved = np.linalg.norm(p[name][0] - axle.points_mm[name]) > 1e-6
            color = tuple(scene.joints.color[k])
            if solver.topology.point_body[name] == CHASSIS or name.endswith("_body") \
                    or name.endswith("_end") and axle.watt_pivot_on == "axle":
                assert color == CHASSIS_JOINT, name
            if moved:
                assert color == MOVING_JOINT, name
        for side in ("left", "right"):
            if f"spring_body_{side}" in p:
                i = scene.coils.names.index(f"axle/spring_{side}")
                np.testing.assert_allclose(scene.coils.start_mm[i], p[f"spring_body_{side}"][0],
                                           rtol=0, atol=TOL_MM)
                np.testing.assert_allclose(scene.coils.end_mm[i], p[f"spring_axle_{side}"][0],
                                           rtol=0, atol=TOL_MM)
            if f"damper_body_{side}" in p:
                start, _ = _tube(scene, f"damper_{side}_body")
                shaft, _ = _tube(scene, f"damper_{side}_shaft")
                np.testing.assert_allclose(start, p[f"damper_body_{side}"][0], atol=TOL_MM)
                np.testing.assert_allclose(shaft, p[f"damper_axle_{side}"][0], atol=TOL_MM)


def test_a_bracket_joins_each_link_end_to_the_axle_tube():
    """The Panhard truck: each link's axle end is joined to the axle tube by a
    bracket ending on the tube's line (the tube runs wheel center to wheel center)."""
    model = DependentAxleModel(AXLE_CASES["heavy_truck_rear_panhard"])
    scene = model.scene(model.solve(30.0, 2.0))
    a, b = _tube(scene, "axle_tube")
    for link in model.axle_file.links:
        start, end = _tube(scene, f"bracket_{link.axle_point}")
        off_line = np.linalg.norm(np.cross(end - a, b - a)) / np.linalg.norm(b - a)
        assert off_line == pytest.approx(0.0, abs=1e-9)
        np.testing.assert_allclose(start, _tube(scene, link.name)[1], atol=TOL_MM)


def test_axle_file_gives_one_dependent_model_and_the_leaf_spring_is_refused():
    title, models = axles_from_file(AXLES / "watt_sedan_rear.toml")
    assert len(models) == 1 and isinstance(models[0], DependentAxleModel)
    assert title == models[0].axle_file.name


def test_view_command_on_an_axle_file(tmp_path, capsys):
    from cli_run import run_cli

    done = run_cli(capsys, "view", AXLES / "watt_sedan_rear.toml", "--export",
                   tmp_path / "axle.html", "--steps", "5")
    assert done.code == 0, done.output
    html = (tmp_path / "axle.html").read_text()
    assert "__VISER_EMBED_DATA__" in html
    glb = run_cli(capsys, "view", AXLES / "hatchback_rear_twist_beam.toml", "--export",
                  tmp_path / "beam.glb", "--travel", "25")
    assert glb.code == 0, glb.output
    import trimesh

    nodes = set(trimesh.load(tmp_path / "beam.glb").graph.nodes_geometry)
    assert {"axle/arm_left", "axle/beam_left", "axle/wheel_right"} <= nodes
    leaf = run_cli(capsys, "view", AXLES / "heavy_truck_front_leaf.toml", "--export",
                   tmp_path / "leaf.glb")
    assert leaf.code == 2 and "Traceback" not in leaf.output
    lines = leaf.stderr.strip().splitlines()
    assert len(lines) == 1 and "heavy_truck_front_leaf.toml: type:" in lines[0]
    assert not (tmp_path / "leaf.glb").exists()


def test_view_command_serves_an_axle_file():
    from cli_run import serve_and_stop

    out, err = serve_and_stop(AXLES / "heavy_truck_rear_panhard.toml")
    assert "viewer stopped" in out and "Traceback" not in err


def test_axle_viewer_sliders_pose_the_axle():
    from suspkit.web.axle_app import AxleFileViewer
    from suspkit.web.export import free_port

    model = DependentAxleModel(AXLE_CASES["pickup_rear_4link"])
    viewer = AxleFileViewer(model, "pickup", port=free_port())
    try:
        assert viewer.set_state(35.0, 2.0)
        wc = viewer.state.motion.points_mm["wc_left"][0]
        assert viewer.renderer.wheels[0].position == pytest.approx(wc * 1e-3, abs=1e-9)
        assert "roll-center height" in viewer.readouts.content
        assert viewer.update_count == 1 and math.isfinite(viewer.last_update_ms)
        assert not viewer.set_state(5000.0, 0.0)           # out of reach: picture kept
        assert viewer.state.travel_mm == 35.0 and "Cannot reach" in viewer.status.content
    finally:
        viewer.stop()


def test_the_twist_beams_shear_center_turns_with_the_beam():
    """The beam's shear center lies on each arm's hinge axis, so it keeps its
    distance to every point of either arm; in bump it moves (it is on the
    beam, not on the chassis) and the drawn beam runs through it."""
    model = DependentAxleModel(AXLE_CASES["hatchback_rear_twist_beam"])
    design = model.solver.points
    for travel, roll in STATES[1:]:
        state = model.solve(travel, roll)
        p = {k: v[0] for k, v in state.motion.points_mm.items()}
        for side in ("left", "right"):
            for point in (f"wc_{side}", f"~beam_{side}", f"spring_axle_{side}"):
                assert np.linalg.norm(p["shear_center"] - p[point]) == pytest.approx(
                    np.linalg.norm(design["shear_center"] - design[point]), abs=1e-9)
        assert np.linalg.norm(p["shear_center"] - design["shear_center"]) > 1.0
        np.testing.assert_allclose(_tube(model.scene(state), "beam_left")[1], p["shear_center"],
                                   rtol=0, atol=TOL_MM)


def _mixed_vehicle(tmp_path):
    """The seed-003 truck with the ecoprt front corner (its tire radius) and the
    Panhard rear axle file: one independent and one dependent axle."""
    root = AXLES.parent
    text = (root / "heavy_truck_axles.toml").read_text()
    text = text.replace('axle = "axles/', f'axle = "{AXLES}/', 1)
    text = text.replace("[front]\n", f'[front]\ncorner = "{root / "ecoprt_front.toml"}"\n', 1)
    text = text.replace("radius_mm = 500.0                      #", "radius_mm = 207.0 #", 1)
    text = text.replace("track_mm = 1900.0                      # l = 0.95 m", "", 1)
    path = tmp_path / "mixed.toml"
    path.write_text(text)
    return path


def test_a_vehicle_file_shows_its_axle_files(tmp_path, capsys):
    from cli_run import run_cli

    from suspkit.web.model import AxleModel

    title, models = axles_from_file(AXLES.parent / "heavy_truck_axles.toml")
    assert [(type(m), m.name) for m in models] == [(DependentAxleModel, "rear")]
    mixed = _mixed_vehicle(tmp_path)
    _, models = axles_from_file(mixed)
    assert [(type(m), m.name) for m in models] == [(AxleModel, "front"),
                                                    (DependentAxleModel, "rear")]
    done = run_cli(capsys, "view", mixed, "--export", tmp_path / "both.glb", "--travel", "10")
    assert done.code == 0, done.output
    import trimesh

    nodes = set(trimesh.load(tmp_path / "both.glb").graph.nodes_geometry)
    assert {"front/left/wheel", "rear/axle_tube", "rear/panhard_rod", "rear/wheel_left"} <= nodes
    served = run_cli(capsys, "view", mixed, "--port", "8791")
    assert served.code == 2 and "one dependent axle at a time" in served.stderr
    assert len(served.stderr.strip().splitlines()) == 1
