"""The multiplier statics (suspkit.loads.reference) on the types the main
path does not have yet, against virtual work and closed forms.

- Virtual work along the reference's exact travel tangent (rack held): the
  tire wrench and the bar torque do the work the spring's multiplier does
  (1e-9 relative), for a virtual-kingpin multilink (spring on a link, the bar
  on another) and a semi-trailing arm with toe link or with a bar.
- A multilink whose links meet in pairs at the double wishbone's ball joints
  carries the double wishbone's ball-joint forces in its link pairs, its
  spring and tie-rod forces (1e-9 relative).
- Every link's end force lies along the link (two-force member); the force
  on a link's chassis pickup is minus the force on the upright end.
"""

from dataclasses import replace

import numpy as np
import pytest
from test_reference_natural import multilink_of_wishbone, trailing_arm, virtual_kingpin_front

from suspkit.hardpoints import load_corner
from suspkit.linkage import State
from suspkit.loads.load import WheelLoad, upright_wrench
from suspkit.loads.reference import reference_loads
from suspkit.reference_solver import describe, solve_reference, travel_motion

LOAD = WheelLoad(fx_N=-1800.0, fy_N=2600.0, fz_N=4200.0, mz_Nm=40.0,
                 spin_torque_to_chassis=0.3, spin_torque_to_upright=0.6, arb_torque_Nm=20.0)


def states_of(corner, travel, rack=0.0):
    """Reference states as :class:`State` objects (points, spin axis; no velocities)."""
    travel = np.atleast_1d(np.asarray(travel, dtype=float))
    rack = np.broadcast_to(np.asarray(rack, dtype=float), travel.shape)
    solution = solve_reference(corner, travel, rack)
    names = [k for k, v in solution.items() if np.ndim(v) == 2 and k != "spin_axis"]
    return [State(travel_mm=float(t), rack_mm=float(r),
                  points_mm={k: solution[k][i] for k in names}, velocity_per_travel={},
                  omega_per_travel={}, spin_axis=solution["spin_axis"][i],
                  closure_residual_mm=float(solution["residual_mm"][i]))
            for i, (t, r) in enumerate(zip(travel, rack, strict=True))]


def with_bar(corner, body: str | None):
    """The corner with an anti-roll bar: its drop link from ``body`` (None: the
    type's default) up to a lever turning about a line parallel to y."""
    outer = corner.points["spring_outer"] + np.array([40.0, -30.0, 10.0])
    points = {**corner.points, "arb_link_outer": outer,
              "arb_link_inner": outer + np.array([-10.0, -20.0, 150.0]),
              "arb_pivot": outer + np.array([-190.0, -20.0, 150.0])}
    attach = dict(corner.attach)
    if body is not None:
        attach["arb_link_outer"] = body
    return replace(corner, points=points, attach=attach)


@pytest.mark.parametrize("build", [
    lambda: virtual_kingpin_front()[0],
    lambda: with_bar(virtual_kingpin_front()[0], "lower_front_link"),
    lambda: trailing_arm([60.0, 320.0, 300.0], [-90.0, 690.0, 350.0], toe_link=True,
                         steered=True),
    lambda: with_bar(trailing_arm([60.0, 320.0, 300.0], [-90.0, 690.0, 350.0]), None),
])
def test_virtual_work_of_the_multipliers(build):
    left = build()
    for corner in (left, left.mirrored()):
        rack = [4.0, 0.0, -6.0] if corner.steered else 0.0
        for state in states_of(corner, [-30.0, 0.0, 40.0], rack):
            loads = reference_loads(corner, state, LOAD)
            assert loads.residual_N < 1e-9 * 4200.0
            p = state.points_mm
            velocity, omega = travel_motion(corner, dict(p, spin_axis=state.spin_axis),
                                            state.travel_mm, state.rack_mm)
            w = omega[describe(corner).wheel_body]
            force, moment, _ = upright_wrench(LOAD, p["contact"], p["wheel_center"],
                                              state.spin_axis)
            at_contact = velocity["wheel_center"] + np.cross(w, p["contact"] - p["wheel_center"])
            power = force @ at_contact + moment @ w
            if "arb" in omega:
                power += 1000.0 * LOAD.arb_torque_Nm * corner.y_sign * omega["arb"][1]
            u = p["spring_outer"] - p["spring_inner"]
            u /= np.linalg.norm(u)
            spring_power = loads.spring_force_N * (u @ (velocity["spring_outer"]
                                                        - velocity["spring_inner"]))
            assert power == pytest.approx(spring_power, rel=1e-9, abs=1e-9 * 4200.0)


def test_multilink_in_pairs_carries_the_double_wishbone_forces():
    dw = load_corner("hardpoints/ecoprt_front.toml")
    dw = replace(dw, attach={**dw.attach, "spring_outer": "upright", "damper_outer": "upright"})
    ml = multilink_of_wishbone(dw)
    for a, b in ((dw, ml), (dw.mirrored(), ml.mirrored())):
        for sa, sb in zip(states_of(a, [-25.0, 20.0], [5.0, -5.0]),
                          states_of(b, [-25.0, 20.0], [5.0, -5.0]), strict=True):
            la, lb = reference_loads(a, sa, LOAD), reference_loads(b, sb, LOAD)
            scale = 1e-9 * 4200.0
            for joint, pair in (("lca_outer", "lower"), ("uca_outer", "upper")):
                together = (lb.upright_joints[f"{pair}_front_link_outer"].force_N
                            + lb.upright_joints[f"{pair}_rear_link_outer"].force_N)
                np.testing.assert_allclose(together, la.upright_joints[joint].force_N,
                                           rtol=0, atol=scale)
            for member in ("spring", "tie_rod"):
                assert lb.members_N[member] == pytest.approx(la.members_N[member], abs=scale)
            assert lb.rack_force_N == pytest.approx(la.rack_force_N, abs=scale)


def test_links_are_two_force_members():
    corner, _, _ = virtual_kingpin_front()
    state = states_of(corner, [15.0], [3.0])[0]
    loads = reference_loads(corner, state, LOAD)
    p = state.points_mm
    for link in ("upper_front_link", "upper_rear_link", "lower_front_link", "tie_rod"):
        inner, outer = f"{link}_inner", f"{link}_outer"
        u = (p[inner] - p[outer]) / np.linalg.norm(p[inner] - p[outer])
        on_upright = loads.upright_joints[outer].force_N
        # + tension pulls the upright end toward the inner end
        np.testing.assert_allclose(on_upright, loads.members_N[link] * u, atol=1e-9 * 4200.0)
        np.testing.assert_allclose(loads.chassis_pickups[inner].force_N, -on_upright,
                                   atol=1e-9 * 4200.0)
