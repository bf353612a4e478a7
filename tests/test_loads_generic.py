"""The loads, K&C, Jet statics and adjusters read the corner's one Topology,
not a type name or a point name: the conformance checks of
tests/conformance_loads.py on every shipped corner, on the spring moved onto
the upright (an ``[attach]`` variant) and on a hand-built five-link upright
(five two-force links, no arm, no ``lca_outer``), which the type-name code
could not analyse; link-length adjusters on any link, at either end."""

import tomllib

import numpy as np
import pytest
from conformance_loads import (
    check_compliance_symmetry,
    check_force_derivatives,
    check_link_adjuster,
    check_sensitivities,
    check_statics,
)
from shipped import corner_files

from suspkit.hardpoints import corner_from_dict, load_corner
from suspkit.linkage import topology as topology_module
from suspkit.linkage.topology import CHASSIS, JointSpec, LoopSpec, Topology, _link_axes
from suspkit.loads.mechanism import Mechanism

SHIPPED = [path.stem for path in corner_files()]   # every template's shipped examples


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_statics_conform(name):
    check_statics(load_corner(f"hardpoints/{name}.toml"))


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_compliance_is_symmetric(name):
    check_compliance_symmetry(load_corner(f"hardpoints/{name}.toml"))


@pytest.mark.parametrize("name", ["ecoprt_rear", "pushrod_fsae"])
def test_shipped_force_derivatives_conform(name):
    check_force_derivatives(load_corner(f"hardpoints/{name}.toml"))


@pytest.mark.parametrize("name", ["macpherson_hatchback", "trailing_arm_e30",
                                  "multilink_5link_rear"])
def test_shipped_sensitivities_conform(name):
    """Exact sensitivities against re-solves, on a body named upright and on a
    trailing arm whose arm carries the wheel. The central differences (step
    1e-3 mm) are round-off bound at ~1e-10 deg/mm on the five-link (they
    scatter with the step instead of shrinking), hence 1e-9 absolute."""
    check_sensitivities(load_corner(f"hardpoints/{name}.toml"), h=1e-3, atol=1e-9)


def spring_on_upright():
    data = tomllib.loads(open("hardpoints/ecoprt_front.toml").read())
    data.setdefault("attach", {})["spring_outer"] = "upright"
    data["points"]["spring_outer"] = data["points"]["tie_rod_outer"][:2] + [200.0]
    return corner_from_dict(data, source="spring_on_upright")


def test_spring_on_the_upright_conforms():
    corner = spring_on_upright()
    assert Mechanism(corner).body_of["spring_outer"] == "upright"
    check_statics(corner)
    check_compliance_symmetry(corner)
    check_force_derivatives(corner, index=(2, 20))


@pytest.mark.parametrize(("name", "link", "column"), [
    ("ecoprt_front", "tie_rod", "toe_deg"), ("pushrod_fsae", "rod", "spring_length_mm"),
    ("multilink_5link_rear", "tie_rod", "toe_deg"),
    ("multilink_5link_rear", "upper_front_link", "camber_deg"),
    ("multilink_virtual_kingpin_front", "lower_front_link", "camber_deg")])
@pytest.mark.parametrize("end", ["outer", "inner"])
def test_link_length_adjusters_recover_a_perturbed_length(name, link, column, end):
    check_link_adjuster(load_corner(f"hardpoints/{name}.toml"), link, column=column, end=end)


def test_the_inner_end_slides_the_pickup_and_keeps_the_length():
    """end = outer: the link is longer by the value, its inner pickup stays;
    end = inner: the inner pickup slides along the link by the value, its
    length stays; either pushes the upright's end the same way (same toe)."""
    from suspkit.study.adjust import Adjuster, adjusted_corner

    corner = load_corner("hardpoints/ecoprt_rear.toml")     # toe link on the chassis
    p = corner.points
    length0 = np.linalg.norm(p["tie_rod_outer"] - p["tie_rod_inner"])
    moved = {end: adjusted_corner(corner, [Adjuster("t", "length", "tie_rod", end=end)],
                                  [1.5])[0] for end in ("inner", "outer")}
    for end, c in moved.items():
        q = c.points
        length = np.linalg.norm(q["tie_rod_outer"] - q["tie_rod_inner"])
        slid = np.linalg.norm(q["tie_rod_inner"] - p["tie_rod_inner"])
        assert length == pytest.approx(length0 + (1.5 if end == "outer" else 0.0), abs=1e-9)
        assert slid == pytest.approx(1.5 if end == "inner" else 0.0, abs=1e-9)
    assert abs(moved["inner"].static_toe_deg) > 0.05
    assert moved["inner"].static_toe_deg == pytest.approx(moved["outer"].static_toe_deg,
                                                          rel=0.05)


# -- a five-link upright built by hand (not the template's topology) ---------------------
LINKS = {   # link: (inner on the chassis, outer on the upright), mm, left corner
    "upper_front_link": ([-1580.0, 300.0, 330.0], [-1600.0, 560.0, 360.0]),
    "upper_rear_link": ([-1760.0, 320.0, 320.0], [-1640.0, 565.0, 355.0]),
    "lower_front_link": ([-1500.0, 250.0, 150.0], [-1590.0, 610.0, 140.0]),
    "lower_rear_link": ([-1800.0, 260.0, 140.0], [-1680.0, 615.0, 135.0]),
    "tie_rod": ([-1850.0, 300.0, 220.0], [-1760.0, 600.0, 220.0]),
}


def five_link_corner():
    """A corner whose points are the five links' ends and a spring on the
    upright (a double-wishbone file's wheel, its points replaced)."""
    from dataclasses import replace
    base = load_corner("hardpoints/ecoprt_rear.toml")
    points = {f"{k}_{end}": np.array(v[i]) for k, v in LINKS.items()
              for i, end in enumerate(("inner", "outer"))}
    points.update(spring_inner=np.array([-1640.0, 380.0, 520.0]),
                  spring_outer=np.array([-1640.0, 560.0, 200.0]))
    points["damper_inner"], points["damper_outer"] = points["spring_inner"], points["spring_outer"]
    return replace(base, name="five-link", points=points,
                   wheel_center_mm=np.array([-1640.0, 660.0, 250.0]), steered=False,
                   attach={"spring_outer": "upright", "damper_outer": "upright"})


def five_link_topology(corner, spring_link: str | None = None) -> Topology:
    """The upright on a ball joint at the lower rear link's outer end, the
    other four links closed on it by ball joints: 4 x 2 + 2 + 3 = 13
    freedoms, 12 loop rows and the travel driver."""
    p = corner.points
    joints, loops = [], []
    for link in LINKS:
        inner, outer = p[f"{link}_inner"], p[f"{link}_outer"]
        joints.append(JointSpec(link, CHASSIS, "universal", inner, _link_axes(inner, outer)))
    joints.append(JointSpec("upright", "lower_rear_link", "spherical", p["lower_rear_link_outer"]))
    for link in LINKS:
        if link != "lower_rear_link":
            loops.append(LoopSpec(f"{link}_outer", link, "upright", p[f"{link}_outer"]))
    bodies = {name: ("upright" if name.endswith("_outer") else CHASSIS) for name in p}
    if spring_link is not None:          # the spring on a link: that link is an arm
        bodies["spring_outer"] = bodies["damper_outer"] = spring_link
    return Topology(joints=joints, loops=loops, point_body=bodies)


@pytest.fixture
def five_link(monkeypatch):
    """The five-link topology for that corner, everywhere a topology is built."""
    import suspkit.linkage.solver as solver
    import suspkit.loads.mechanism as mechanism
    import suspkit.study.implicit as implicit
    import suspkit.study.statics_jet as statics_jet

    original = topology_module.build_topology
    corner = five_link_corner()

    def build(c):
        if "lower_rear_link_outer" in c.points:
            return five_link_topology(c, c.attach.get("spring_outer")
                                      if c.attach.get("spring_outer") in LINKS else None)
        return original(c)

    for module in (solver, mechanism, implicit, statics_jet):
        monkeypatch.setattr(module, "build_topology", build)
    monkeypatch.setattr(type(corner), "kind", property(lambda self: _FiveLinkKind()))
    return corner


class _FiveLinkKind:
    """The hand-built corner's point order. The topology is built by hand on
    purpose: its upright hangs on the lower rear link, where the multilink
    template's hangs on the lower front one, so the loads are shown to read
    whatever topology they are given."""

    required_points = tuple(f"{k}_{e}" for k in LINKS for e in ("inner", "outer"))
    optional_points = ()


def test_five_link_mechanism_reads_the_topology(five_link):
    mech = Mechanism(five_link)
    assert {link.body for link in mech.links} == set(LINKS)
    by_body = mech.link_of
    assert by_body["lower_rear_link"].loop is None            # the upright hangs on it
    assert by_body["upper_front_link"].ends == ("upper_front_link_inner",
                                                "upper_front_link_outer")
    assert mech.mounts == ()                                  # no arm, no mount: links only


def test_five_link_statics_conform(five_link):
    """The force in each of the five links, every pickup, virtual work."""
    check_statics(five_link)


def test_five_link_compliance_is_symmetric(five_link):
    check_compliance_symmetry(five_link)


def test_five_link_force_derivatives_conform(five_link):
    check_force_derivatives(five_link, index=(0, 7, 13))


def test_five_link_loads_figure_draws_every_link(five_link):
    """The loads drawing finds each link's ends by the templates' naming."""
    from conformance_loads import LOAD

    from suspkit.linkage import Linkage
    from suspkit.loads.report import corner_figure
    from suspkit.loads.statics import Statics

    linkage = Linkage(five_link)
    state = linkage.solve_path(np.array([0.0]))[0]
    loads = Statics(linkage).solve(state, LOAD)
    assert set(LINKS) <= set(loads.members_N)
    fig = corner_figure(loads, state.points_mm, "five-link")
    lines = sum(len(ax.lines) for ax in fig.axes)
    assert lines >= 2 * len(loads.members_N)


def test_jet_kinematics_refuse_a_joint_kind_they_do_not_know(monkeypatch):
    """A joint kind the Jet forward kinematics do not mirror is named, not
    silently taken for a universal joint."""
    from dataclasses import replace

    import suspkit.study.implicit as implicit
    from suspkit.linkage import Linkage

    corner = load_corner("hardpoints/ecoprt_front.toml")
    linkage = Linkage(corner)
    motion = linkage.solve_path(np.array([0.0]))
    top = topology_module.build_topology(corner)
    odd = replace(top, joints=[replace(j, kind="cylindrical") if j.body == "tie_rod" else j
                               for j in top.joints])
    monkeypatch.setattr(implicit, "build_topology", lambda c: odd)
    with pytest.raises(NotImplementedError, match="no 'cylindrical' joint"):
        implicit.jet_motion(linkage, motion, implicit.jet_corner(corner))


def test_five_link_with_the_spring_on_a_link(five_link):
    """A link that carries the spring is an arm (universal joint, spin held):
    four two-force links, the arm's inner pickup a wrench; statics, K&C and
    Jet forces conform."""
    from dataclasses import replace

    p = dict(five_link.points)
    inner, outer = p["lower_front_link_inner"], p["lower_front_link_outer"]
    p["spring_outer"] = p["damper_outer"] = inner + 0.7 * (outer - inner)
    corner = replace(five_link, points=p, attach={"spring_outer": "lower_front_link",
                                                  "damper_outer": "lower_front_link"})
    mech = Mechanism(corner)
    assert "lower_front_link" not in mech.link_of and len(mech.links) == 4
    assert any(m.body == "lower_front_link" and m.side == "chassis" for m in mech.mounts)
    check_statics(corner)
    check_compliance_symmetry(corner)
    check_force_derivatives(corner, index=(0, 7))


# -- a semi-trailing arm with a toe link (the trailing_arm template) ---------------------
@pytest.fixture
def trailing_arm():
    """An arm on two chassis pivots (semi-trailing: the axis swept and
    inclined), the upright hinged to it about a toe-hinge line, a toe link
    from the chassis to the upright, the spring on the arm."""
    points = {
        "arm_pivot_inner": [-1300.0, 200.0, 260.0], "arm_pivot_outer": [-1350.0, 480.0, 250.0],
        "toe_hinge_lower": [-1600.0, 600.0, 150.0], "toe_hinge_upper": [-1610.0, 595.0, 350.0],
        "tie_rod_inner": [-1750.0, 350.0, 250.0], "tie_rod_outer": [-1760.0, 610.0, 260.0],
        "spring_inner": [-1580.0, 450.0, 560.0], "spring_outer": [-1580.0, 500.0, 180.0],
    }
    return corner_from_dict({
        "name": "trailing arm", "type": "trailing_arm", "units": "mm", "steered": False,
        "wheel": {"center": [-1640.0, 700.0, 280.0], "radius": 280.0, "width": 180.0},
        "points": points, "attach": {"spring_outer": "arm"}})


def test_trailing_arm_mechanism_reads_the_topology(trailing_arm):
    mech = Mechanism(trailing_arm)
    assert [link.body for link in mech.links] == ["tie_rod"]
    kinds = {(m.body, m.side): (m.kind, m.points) for m in mech.mounts}
    assert kinds[("arm", "chassis")] == ("hinge", ("arm_pivot_inner", "arm_pivot_outer"))
    assert kinds[("upright", "upright")] == ("hinge", ("toe_hinge_lower", "toe_hinge_upper"))


def test_trailing_arm_statics_and_compliance_conform(trailing_arm):
    """Both pivot bushings of the arm and the toe link's rate; the upright
    hinged on the arm in the elastic model."""
    check_statics(trailing_arm)
    check_compliance_symmetry(trailing_arm)
    check_force_derivatives(trailing_arm, index=(1, 4))
