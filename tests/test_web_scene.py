"""Viewer scene construction without a browser: every drawn primitive sits on
the solved positions, mirroring, the construction markers against the metrics."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from suspkit.hardpoints import load_corner
from suspkit.linkage.axle import contact_line_roll_deg
from suspkit.linkage.topology import build_topology
from suspkit.web import geometry
from suspkit.web.model import AxleModel
from suspkit.web.render import segment_poses, sphere_poses
from suspkit.web.scene import DesignState, axle_scene, corner_scene

FRONT = "hardpoints/ecoprt_front.toml"
TUBE_ENDS = np.array([[0.0, 0.0, -0.5], [0.0, 0.0, 0.5]])


@pytest.fixture(scope="module")
def model():
    return AxleModel(load_corner(FRONT), "front")


@pytest.fixture(scope="module")
def bumped(model):
    return model.solve(travel_mm=40.0, rack_mm=6.0)


def _index(names, name):
    return names.index(name)


def test_joints_sit_exactly_on_the_solved_hardpoints(model, bumped):
    scene = model.scene(bumped)
    for side, state in (("left", bumped.left), ("right", bumped.right)):
        for point in model.left_corner.points:
            i = _index(scene.joints.names, f"front/{side}/{point}")
            np.testing.assert_array_equal(scene.joints.center_mm[i], state.points_mm[point])
    # the state really moved: the lower ball joint rose with the wheel
    assert bumped.left.points_mm["lca_outer"][2] > model.left_corner.points["lca_outer"][2] + 20


@pytest.mark.parametrize("tube, a, b", [("lca_front_arm", "lca_front", "lca_outer"),
                                        ("uca_rear_arm", "uca_rear", "uca_outer"),
                                        ("tie_rod", "tie_rod_inner", "tie_rod_outer")])
def test_tubes_run_between_their_hardpoints(model, bumped, tube, a, b):
    scene = model.scene(bumped)
    i = _index(scene.tubes.names, f"front/left/{tube}")
    pts = bumped.left.points_mm
    np.testing.assert_array_equal(scene.tubes.start_mm[i], pts[a])
    np.testing.assert_array_equal(scene.tubes.end_mm[i], pts[b])
    pos, wxyz, scale = geometry.segment_transforms(scene.tubes.start_mm[i:i + 1],
                                                   scene.tubes.end_mm[i:i + 1],
                                                   scene.tubes.radius_mm[i:i + 1])
    ends = geometry.rotate(np.repeat(wxyz, 2, 0), TUBE_ENDS * scale) + pos
    np.testing.assert_allclose(ends, [pts[a], pts[b]], atol=1e-9)


def test_rendered_poses_place_unit_meshes_on_the_points(model, bumped):
    """The float32 metre poses sent to viser put tube ends and joints on the points."""
    scene = model.scene(bumped)
    pos, wxyz, scale = segment_poses(scene.tubes)
    for k in range(len(scene.tubes.names)):
        ends = geometry.rotate(np.repeat(wxyz[k:k + 1].astype(float), 2, 0),
                               TUBE_ENDS * scale[k]) + pos[k]
        np.testing.assert_allclose(ends * 1e3, [scene.tubes.start_mm[k], scene.tubes.end_mm[k]],
                                   atol=1e-3)
    centers, radii = sphere_poses(scene.joints)
    np.testing.assert_allclose(centers * 1e3, scene.joints.center_mm, atol=1e-3)
    assert np.all(radii > 0)


def test_spring_coil_follows_the_travel(model, bumped):
    design = model.scene(model.solve(0.0))
    scene = model.scene(bumped)
    lengths = [np.linalg.norm(s.coils.end_mm[0] - s.coils.start_mm[0]) for s in (design, scene)]
    spring = model.left_corner.points
    assert lengths[0] == pytest.approx(np.linalg.norm(spring["spring_outer"]
                                                      - spring["spring_inner"]))
    assert lengths[1] < lengths[0] - 10.0  # MR ~0.5: 40 mm bump shortens it ~20 mm


def test_wheel_shows_the_solved_spin_axis(model, bumped):
    scene = model.scene(bumped)
    np.testing.assert_array_equal(scene.wheels.spin_axis[0], bumped.left.spin_axis)
    np.testing.assert_array_equal(scene.wheels.center_mm[0], bumped.left.points_mm["wheel_center"])
    q = geometry.axis_transform(scene.wheels.spin_axis)
    np.testing.assert_allclose(geometry.rotate(q, np.tile([0.0, 1.0, 0.0], (2, 1))),
                               scene.wheels.spin_axis, atol=1e-12)


def test_mirrored_corner_gives_the_mirror_image():
    corner = load_corner(FRONT)
    model = AxleModel(corner, "front")
    state = model.solve(travel_mm=-30.0)
    scene = model.scene(state)
    flip = np.array([1.0, -1.0, 1.0])
    for name, center in zip(scene.joints.names, scene.joints.center_mm, strict=True):
        if "/left/" in name:
            j = scene.joints.names.index(name.replace("/left/", "/right/"))
            np.testing.assert_allclose(scene.joints.center_mm[j], center * flip, atol=1e-9)
    np.testing.assert_allclose(scene.wheels.spin_axis[1], scene.wheels.spin_axis[0] * flip,
                               atol=1e-12)
    # symmetric bump: the roll center is on the centerline
    assert state.rc_mm[1] == pytest.approx(0.0, abs=1e-9)


@pytest.mark.parametrize("path", ["hardpoints/macpherson_hatchback.toml",
                                  "hardpoints/pushrod_fsae.toml", "hardpoints/pullrod_fsae.toml",
                                  "hardpoints/ecoprt_rear.toml",
                                  "hardpoints/multilink_5link_rear.toml",
                                  "hardpoints/multilink_virtual_kingpin_front.toml",
                                  "hardpoints/multilink_virtual_lbj_front.toml",
                                  "hardpoints/trailing_arm_e30.toml"])
def test_every_suspension_type_draws_on_its_solved_points(path):
    corner = load_corner(path)
    model = AxleModel(corner, "axle")
    state = model.solve(travel_mm=15.0, roll_deg=1.0, rack_mm=4.0 if corner.steered else 0.0)
    scene = model.scene(state)
    for side, solved in (("left", state.left), ("right", state.right)):
        for point in corner.points:
            i = scene.joints.names.index(f"axle/{side}/{point}")
            np.testing.assert_array_equal(scene.joints.center_mm[i], solved.points_mm[point])
    assert np.all(np.isfinite(scene.tubes.start_mm)) and np.all(np.isfinite(scene.tubes.end_mm))
    lengths = np.linalg.norm(scene.tubes.end_mm - scene.tubes.start_mm, axis=1)
    assert np.all(lengths > 0.5), [n for n, n_len in zip(scene.tubes.names, lengths,
                                                         strict=True) if n_len <= 0.5]
    if corner.has_rocker:
        i = scene.tubes.names.index("axle/left/push_pull_rod")
        np.testing.assert_array_equal(scene.tubes.start_mm[i], state.left.points_mm["rod_outer"])
        np.testing.assert_array_equal(scene.tubes.end_mm[i], state.left.points_mm["rod_inner"])
    body_end = "damper_outer" if corner.type == "macpherson" else "damper_inner"
    i = scene.tubes.names.index("axle/left/damper_body")
    np.testing.assert_array_equal(scene.tubes.start_mm[i], state.left.points_mm[body_end])
    spring = scene.coils.names.index("axle/left/spring")
    np.testing.assert_array_equal(scene.coils.end_mm[spring], state.left.points_mm["spring_outer"])
    for link in build_topology(corner).links:      # every two-force link drawn on its ends
        member = next(m for m in corner.kind.members
                      if (m.start, m.end) == (link.inner, link.outer))
        i = scene.tubes.names.index(f"axle/left/{member.name}")
        np.testing.assert_array_equal(scene.tubes.start_mm[i], state.left.points_mm[link.inner])
        np.testing.assert_array_equal(scene.tubes.end_mm[i], state.left.points_mm[link.outer])


def test_vehicle_file_gives_front_and_rear_axles():
    from suspkit.web.model import axles_from_file
    from suspkit.web.scene import concat

    title, axles = axles_from_file("hardpoints/ecoprt.toml")
    assert title == "EcoPRT gen 2.5" and [a.name for a in axles] == ["front", "rear"]
    assert axles[1].left_corner.wheel_center_mm[0] == pytest.approx(-1778.0)
    scene = concat([m.scene(m.solve(10.0)) for m in axles])
    assert scene.wheels.names == ("front/left/wheel", "front/right/wheel",
                                  "rear/left/wheel", "rear/right/wheel")
    assert axles_from_file("hardpoints/ecoprt_rear.toml")[1][0].name == "rear"


def test_design_pose_scene_is_the_file():
    corner = load_corner(FRONT)
    state = DesignState.of(corner)
    np.testing.assert_allclose(state.points_mm["contact"], [0.0, 385.55, 0.0], atol=1e-12)
    scene = corner_scene(corner, state, "c")
    i = scene.joints.names.index("c/uca_outer")
    np.testing.assert_array_equal(scene.joints.center_mm[i], corner.points["uca_outer"])


def test_markers_equal_the_metrics_and_steering_axis_meets_the_ground(model):
    state = model.solve(travel_mm=20.0)
    scene = model.scene(state)
    names = scene.markers.names
    ic = scene.markers.center_mm[names.index("front/left/front_view_ic")]
    contact = state.left.points_mm["contact"]
    # front-view IC inboard of the contact by the FVSA, in the contact's transverse plane
    assert ic[0] == pytest.approx(contact[0])
    assert contact[1] - ic[1] == pytest.approx(state.readouts["fvsa_mm_left"], rel=1e-9)
    rc = scene.markers.center_mm[names.index("front/roll_center")]
    assert rc[2] - contact[2] == pytest.approx(state.readouts["roll_center_height_mm"], abs=1e-9)
    # contact, IC and RC on one line (front view)
    d1, d2 = (ic - contact)[1:], (rc - contact)[1:]
    assert d1[0] * d2[1] - d1[1] * d2[0] == pytest.approx(0.0, abs=1e-6 * np.linalg.norm(d1)
                                                          * np.linalg.norm(d2))
    ground = scene.markers.center_mm[names.index("front/left/steering_axis_ground")]
    assert ground[2] == pytest.approx(contact[2])
    assert contact[1] - ground[1] == pytest.approx(state.readouts["scrub_radius_mm_left"])
    assert ground[0] - contact[0] == pytest.approx(state.readouts["mechanical_trail_mm_left"])


def test_design_readouts_match_seed_002(model):
    """Seed 002 (ADAMS): roll-center height 80.9 mm; the kinematic IC gives 81.0."""
    readouts = model.solve(0.0).readouts
    assert readouts["roll_center_height_mm"] == pytest.approx(81.0, abs=0.2)
    assert readouts["camber_deg_left"] == pytest.approx(0.0, abs=1e-9)
    assert readouts["spring_motion_ratio_left"] == pytest.approx(0.5065, abs=1e-3)


@pytest.mark.parametrize("roll_deg", [-3.0, 1.5])
def test_roll_slider_meets_the_roll_angle(model, roll_deg):
    state = model.solve(travel_mm=5.0, roll_deg=roll_deg)
    roll = contact_line_roll_deg(state.left.points_mm["contact"][None],
                                 state.right.points_mm["contact"][None])[0]
    assert roll == pytest.approx(roll_deg, abs=1e-7)
    # left side up (+ roll) means the left wheel droops relative to the body
    left_z = state.left.points_mm["wheel_center"][2]
    right_z = state.right.points_mm["wheel_center"][2]
    assert np.sign(right_z - left_z) == np.sign(roll_deg)


def test_scene_topology_is_the_same_for_every_state(model):
    a = model.scene(model.solve(-40.0))
    b = model.scene(model.solve(45.0, roll_deg=2.0, rack_mm=-10.0))
    for part in ("tubes", "coils", "joints", "lines", "markers", "wheels"):
        assert getattr(a, part).names == getattr(b, part).names


def test_hidden_markers_collapse():
    corner = load_corner(FRONT)
    state = DesignState.of(corner)
    scene = axle_scene(corner, state, corner.mirrored(), DesignState.of(corner.mirrored()))
    centers, radii = sphere_poses(scene.markers)
    hidden = [n.endswith("front_view_ic") or n.endswith("roll_center")
              for n in scene.markers.names]
    assert np.all(radii[hidden] == 0.0) and np.all(np.isfinite(centers))


unit_vectors = st.lists(st.floats(-1.0, 1.0), min_size=3, max_size=3).map(np.array).filter(
    lambda v: np.linalg.norm(v) > 1e-3)


@settings(max_examples=60, deadline=None)
@given(src=unit_vectors, dst=unit_vectors)
def test_quat_from_to_rotates_src_onto_dst(src, dst):
    q = geometry.quat_from_to(src, dst[None])
    out = geometry.rotate(q, (src / np.linalg.norm(src))[None])
    np.testing.assert_allclose(out[0], dst / np.linalg.norm(dst), atol=1e-9)
    assert np.linalg.norm(q) == pytest.approx(1.0)


def test_quat_from_to_nearly_opposite_vectors():
    # found by hypothesis: a 1e-5 rad miss from antiparallel was rotated by exactly pi
    src = np.array([1.0, 1e-5, 0.0])
    q = geometry.quat_from_to(src, np.array([[-1.0, 0.0, 0.0]]))
    np.testing.assert_allclose(geometry.rotate(q, (src / np.linalg.norm(src))[None]),
                               [[-1.0, 0.0, 0.0]], atol=1e-12)


def test_quat_from_to_handles_opposite_vectors():
    q = geometry.quat_from_to(np.array([0.0, 0.0, 1.0]), np.array([[0.0, 0.0, -2.0]]))
    np.testing.assert_allclose(geometry.rotate(q, np.array([[0.0, 0.0, 1.0]])),
                               [[0.0, 0.0, -1.0]], atol=1e-12)


def test_markers_equal_the_bump_sweep(model):
    """The IC and RC markers drawn at a travel are the sweep table's values there."""
    from suspkit.sweep import bump_sweep

    travel = np.array([-35.0, 0.0, 25.0])
    table = bump_sweep(model.left_corner, travel)
    for i, s in enumerate(travel):
        state = model.solve(float(s))
        scene = model.scene(state)
        names = scene.markers.names
        contact = state.left.points_mm["contact"]
        ic = scene.markers.center_mm[names.index("front/left/front_view_ic")]
        rc = scene.markers.center_mm[names.index("front/roll_center")]
        assert contact[1] - ic[1] == pytest.approx(table.columns["fvsa_mm"][i], rel=1e-9)
        assert rc[2] - contact[2] == pytest.approx(table.columns["roll_center_height_mm"][i],
                                                   abs=1e-9)
        assert state.readouts["camber_deg_left"] == pytest.approx(table.columns["camber_deg"][i],
                                                                  abs=1e-9)


def test_save_as_writes_a_valid_hardpoint_file(tmp_path):
    from suspkit.hardpoints import write_corner

    corner = load_corner(FRONT).with_points(uca_outer=[-20.0, 318.0, 285.5])
    path = write_corner(corner.mirrored(), tmp_path / "edited.toml")
    again = load_corner(path)
    assert again.side == "left" and again.type == corner.type and again.steered
    for name, p in corner.points.items():
        np.testing.assert_allclose(again.points[name], p, atol=1e-6)
    np.testing.assert_allclose(again.wheel_center_mm, corner.wheel_center_mm)
    assert again.attach == corner.attach


def test_save_as_into_a_missing_folder_is_an_input_error(tmp_path):
    from suspkit.errors import SuspkitInputError
    from suspkit.hardpoints import write_corner

    with pytest.raises(SuspkitInputError, match="cannot write"):
        write_corner(load_corner(FRONT), tmp_path / "no" / "such" / "dir.toml")


def test_glb_export_holds_the_pose(tmp_path):
    import trimesh

    from suspkit.web.export import write_export

    model = AxleModel(load_corner(FRONT), "front")
    path = write_export(tmp_path / "pose.glb", [model], np.linspace(-50, 50, 3),
                        pose=(50.0, 0.0, 0.0))
    glb = trimesh.load(path)
    state = model.solve(50.0)
    for side, solved in (("left", state.left), ("right", state.right)):
        joint = glb.geometry[f"front/{side}/joint/lca_outer"].bounds.mean(axis=0)
        np.testing.assert_allclose(joint * 1e3, solved.points_mm["lca_outer"], atol=0.01)
        wheel = glb.geometry[f"front/{side}/wheel"].bounds.mean(axis=0)
        np.testing.assert_allclose(wheel * 1e3, solved.points_mm["wheel_center"], atol=1.0)


def test_view_command_rejects_bad_input(tmp_path, capsys):
    from cli_run import run_cli

    bad_port = run_cli(capsys, "view", FRONT, "--port", "0")
    assert bad_port.code == 2 and "--port" in bad_port.stderr
    bad_export = run_cli(capsys, "view", FRONT, "--export", tmp_path / "x.png")
    assert bad_export.code == 2 and ".html or .glb" in bad_export.stderr
    assert "Traceback" not in bad_export.output


def test_view_command_exports_html(tmp_path, capsys):
    from cli_run import run_cli

    done = run_cli(capsys, "view", FRONT, "--export", tmp_path / "anim.html", "--steps", "5")
    assert done.code == 0, done.output
    html = (tmp_path / "anim.html").read_text()
    assert "__VISER_EMBED_DATA__" in html and len(html) > 100_000


def test_view_command_serves_prints_the_url_and_stops_on_ctrl_c():
    from cli_run import serve_and_stop

    out, err = serve_and_stop(FRONT)
    assert "viewer stopped" in out and "Traceback" not in err


def test_loopback_hosts_need_no_exposure_warning():
    from suspkit.cli.view_cmd import is_loopback

    assert is_loopback("127.0.0.1") and is_loopback("localhost") and is_loopback("::1")
    assert not is_loopback("0.0.0.0") and not is_loopback("192.168.1.4")


def test_camber_to_ground_readout_matches_the_roll_sweep(model):
    from suspkit.sweep import roll_sweep

    state = model.solve(roll_deg=3.0)
    table = roll_sweep(model.left_corner, [3.0])
    assert state.readouts["camber_ground_deg_left"] == pytest.approx(
        table["camber_ground_deg_left"][0], abs=1e-6)
    assert state.readouts["camber_ground_deg_right"] == pytest.approx(
        table["camber_ground_deg_right"][0], abs=1e-6)
    straight = model.solve(travel_mm=10.0)
    assert straight.readouts["camber_ground_deg_left"] == pytest.approx(
        straight.readouts["camber_deg_left"], abs=1e-12)


def test_save_as_keeps_the_overwrite_policy(tmp_path):
    """Saving never replaces the input file or a file suspkit did not write;
    a second save over its own output does."""
    from suspkit.errors import SuspkitInputError
    from suspkit.hardpoints import write_corner

    corner = load_corner(FRONT)
    source = tmp_path / "front.toml"
    source.write_text(open(FRONT).read())
    with pytest.raises(SuspkitInputError, match="would overwrite the input file"):
        write_corner(corner, source, option="Save as", inputs=(source,))
    foreign = tmp_path / "mine.toml"
    foreign.write_text("# a user's notes\n")
    with pytest.raises(SuspkitInputError, match="suspkit did not write it"):
        write_corner(corner, foreign, option="Save as")
    assert foreign.read_text() == "# a user's notes\n"
    edited = tmp_path / "edited.toml"
    write_corner(corner, edited, option="Save as")
    write_corner(corner.with_points(uca_outer=[-20.0, 318.0, 285.5]), edited, option="Save as")
    assert load_corner(edited).points["uca_outer"][0] == pytest.approx(-20.0)


def test_the_first_readout_shows_no_nan_update_time():
    from suspkit.web.app import update_text

    assert update_text(float("nan")) == ""
    assert update_text(12.34) == "; update 12.3 ms"
