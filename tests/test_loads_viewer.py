"""The viewer's load-case selector (no browser): the arrows and the member
table follow the chosen case and the linkage's state; the arrows are the
statics' forces to scale."""

import numpy as np
import pytest
from shipped import corner_files

from suspkit.hardpoints import load_corner
from suspkit.linkage import Linkage
from suspkit.loads.arrows import force_arrows
from suspkit.loads.cases import vehicle_case_loads
from suspkit.loads.load import WheelLoad
from suspkit.loads.mechanism import Mechanism
from suspkit.loads.results import member_ends
from suspkit.loads.statics import Statics
from suspkit.vehicle import load_vehicle
from suspkit.vehicle_design import design


def test_force_arrows_are_the_forces_to_scale():
    corner = load_corner("hardpoints/pushrod_fsae.toml")
    linkage = Linkage(corner)
    state = linkage.solve_path(10.0)[0]
    loads = Statics(linkage).solve(state, WheelLoad(fx_N=-800.0, fy_N=1500.0, fz_N=3000.0))
    arrows = force_arrows(loads, state.points_mm, 0.05)
    shaft = arrows.segments_mm[arrows.names.index("lca_front.0")]
    np.testing.assert_allclose(shaft[1] - shaft[0],
                               0.05 * loads.chassis_pickups["lca_front"].force_N)
    tire = arrows.segments_mm[arrows.names.index("tire.0")]
    np.testing.assert_allclose(tire[0], state.points_mm["contact"])
    rod = arrows.names.index("rod.0")
    assert tuple(arrows.colors[rod]) == (36, 113, 163)        # the push rod is compressed
    assert "damper.0" not in arrows.names                     # carries nothing


@pytest.mark.parametrize("path", corner_files(), ids=lambda p: p.stem)
def test_every_member_of_every_shipped_corner_is_drawn_between_its_ends(path):
    """Members are found by name for any template (a multilink's links are
    ``<link>_inner`` / ``<link>_outer``), not from a table of the first types."""
    corner = load_corner(path)
    linkage = Linkage(corner)
    state = linkage.solve_path(5.0)[0]
    loads = Statics(linkage).solve(state, WheelLoad(fx_N=-800.0, fy_N=1500.0, fz_N=3000.0))
    arrows = force_arrows(loads, state.points_mm, 0.05)
    drawn = {name for name, value in loads.members_N.items() if value != 0.0}
    assert drawn and drawn <= {n.rsplit(".", 1)[0] for n in arrows.names}
    for name in drawn:
        a, b = member_ends(name)
        segment = arrows.segments_mm[arrows.names.index(f"{name}.0")]
        np.testing.assert_allclose(segment, [state.points_mm[a], state.points_mm[b]])


@pytest.mark.parametrize("path", corner_files(), ids=lambda p: p.stem)
def test_member_end_points_are_every_members_two_ends(path):
    """``Mechanism.member_end_points`` (the set of points that end a force
    member) is the union of each member's two ends, and a drawing's
    ``member_ends(name)`` finds the mechanism's own two ends of each member."""
    mech = Mechanism.of(load_corner(path))
    assert mech.members
    for name, ends in mech.members.items():
        assert tuple(member_ends(name)) == tuple(ends), name
    assert mech.member_end_points == {p for ends in mech.members.values() for p in ends}
    assert not hasattr(Mechanism, "member_ends")     # one name per meaning


@pytest.fixture
def viewer():
    from suspkit.web.app import Viewer
    from suspkit.web.export import free_port
    from suspkit.web.model import axles_from_file

    title, axles = axles_from_file("hardpoints/ecoprt.toml")
    app = Viewer(axles, title, port=free_port(),
                 load_cases=vehicle_case_loads(design(load_vehicle("hardpoints/ecoprt.toml"),
                                                      size=False)))
    yield app
    app.stop()


def test_viewer_selector_follows_case_and_state(viewer):
    assert viewer.loads == {}
    viewer.load_dropdown.value = "bump"
    viewer.refresh_loads()
    front = viewer.loads["front"]
    assert front.load.fz_N == pytest.approx(3 * 2750.28 / 2, rel=1e-4)
    assert "spring N" in viewer.load_readout.content
    assert viewer.set_state(travel_mm=25.0)
    assert viewer.loads["front"].travel_mm == 25.0
    statics = Statics(Linkage(viewer.axles[0].left_corner))
    expected = statics.solve(viewer.states[0].left, front.load).spring_force_N
    assert viewer.loads["front"].spring_force_N == pytest.approx(expected, rel=1e-12)
    viewer.load_dropdown.value = "custom (Fx, Fy, Fz)"
    viewer.custom_load.value = (0.0, 0.0, 1000.0)
    viewer.refresh_loads()
    assert viewer.loads["rear"].load.fz_N == 1000.0
    viewer.load_dropdown.value = "none"
    viewer.refresh_loads()
    assert viewer.loads == {} and viewer.load_readout.content == ""


def test_a_case_that_lifts_an_axle_leaves_it_out():
    cases = vehicle_case_loads(design(load_vehicle("hardpoints/ecoprt.toml"), size=False))
    assert set(cases["static"]) == {"front", "rear"}
    assert set(cases["braking"]) == {"front"}     # 1.5 g braking lifts the EcoPRT's rear axle


def test_viewer_draws_the_compliant_equilibrium_of_a_bushed_corner(tmp_path):
    """With [bushings], the "Compliant" box swaps the rigid statics for the
    compliant equilibrium (bushing forces, loaded camber and toe); a rigid
    vehicle has the box disabled."""
    from suspkit.loads.compliance import CompliantLoads, compliant_from_rigid
    from suspkit.web.app import Viewer
    from suspkit.web.export import free_port
    from suspkit.web.model import AxleModel
    from tests.test_compliance import BUSHED

    path = tmp_path / "front.toml"
    path.write_text(open("hardpoints/ecoprt_front.toml").read() + BUSHED)
    corner = load_corner(path)
    cases = vehicle_case_loads(design(load_vehicle("hardpoints/ecoprt.toml"), size=False))
    app = Viewer([AxleModel(corner, "front")], "bushed", port=free_port(), load_cases=cases)
    try:
        assert not app.bushed_checkbox.disabled
        app.load_dropdown.value = "braking"
        app.refresh_loads()
        rigid = app.loads["front"]
        app.bushed_checkbox.value = True
        app.refresh_loads()
        bushed = app.loads["front"]
        assert isinstance(bushed, CompliantLoads) and "toe deg (bushed)" in app.load_readout.content
        expected = compliant_from_rigid(corner, app.states[0].left, corner.extra["compliances"],
                                        rigid)
        np.testing.assert_allclose(bushed.chassis_pickups["lca_front"].force_N,
                                   expected.chassis_pickups["lca_front"].force_N)
        assert abs(bushed.toe_deg) > 0.05        # braking toes the bushed corner (0.145 deg)
        # the left corner drawn in its compliant pose, displacements x the slider
        app.deform_slider.value = 10.0
        app.refresh_loads()
        drawn = app._drawn(app.axles[0], app.states[0]).left.points_mm
        rigid_points = app.states[0].left.points_mm
        np.testing.assert_allclose(drawn["contact"] - rigid_points["contact"],
                                   10.0 * app.loads["front"].contact_displacement_mm)
        np.testing.assert_array_equal(drawn["lca_front"], rigid_points["lca_front"])
        app.bushed_checkbox.value = False
        app.refresh_loads()
        assert app._drawn(app.axles[0], app.states[0]) is app.states[0]
    finally:
        app.stop()


def test_the_compliant_box_is_disabled_without_bushings(viewer):
    assert viewer.bushed_checkbox.disabled
