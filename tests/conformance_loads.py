"""Conformance checks of the loads, K&C, sensitivity and adjuster layer for
any corner (any suspension type, any topology): functions taking a Corner, so
tests/test_conformance.py can run them over every shipped template and
tests/test_loads_generic.py over hand-built topologies.

- :func:`check_statics`: every two-force link carries only axial force (the
  force at its two ends equal and opposite along it), every pickup is
  reported, the equilibrium residual is ~0 and the virtual work of the tire
  wrench along the travel tangent equals the spring's (1e-9 relative).
- :func:`check_compliance_symmetry`: the 6x6 contact compliance is
  symmetric (Maxwell-Betti, 1e-9 relative) and not zero.
- :func:`check_force_derivatives`: the Jet statics' member forces equal the
  statics and their derivatives equal central differences of re-solves of
  the perturbed corner (1e-6 relative).
- :func:`check_sensitivities`: bump-sweep sensitivities against central
  differences of re-solved sweeps (1e-6 relative).
- :func:`check_link_adjuster`: a perturbed two-force link length is solved
  back by its length adjuster (1e-7 mm; a slid inner pickup 1e-5 relative).

ISO 8855, mm, N; the loads used are a combined braking-cornering load."""

from __future__ import annotations

import numpy as np

from suspkit.linkage import Linkage
from suspkit.loads.bushings import Bushing, Compliances
from suspkit.loads.compliance import contact_compliance
from suspkit.loads.load import WheelLoad, upright_wrench
from suspkit.loads.mechanism import mechanism_of
from suspkit.loads.statics import Statics
from suspkit.study.implicit import Parameters, jet_corner, jet_motion
from suspkit.study.statics_jet import force_columns

LOAD = WheelLoad(fx_N=-1750.0, fy_N=-4500.0, fz_N=4500.0, mz_Nm=-40.0,
                 spin_torque_to_chassis=0.25, spin_torque_to_upright=0.5)
TRAVEL = (-20.0, 0.0, 20.0)


def _spring_speed(motion, i: int) -> float:
    p, v = motion.points_mm, motion.velocity_per_travel
    u = p["spring_outer"][i] - p["spring_inner"][i]
    u = u / np.linalg.norm(u)
    return float(u @ (v["spring_outer"][i] - v["spring_inner"][i]))


def check_statics(corner, travel=TRAVEL, load: WheelLoad = LOAD) -> None:
    """Two-force links axial, every pickup reported, residual and virtual work."""
    linkage = Linkage(corner)
    statics = Statics(linkage)
    mech = mechanism_of(linkage)
    motion = linkage.solve_path(np.asarray(travel, dtype=float))
    scale = 1.0 + float(np.abs(load.force_N).max())
    for i, state in enumerate(motion):
        loads = statics.solve(state, load)
        assert loads.residual_N < 1e-8 * scale, loads.residual_N
        p = state.points_mm
        force, moment, _ = upright_wrench(load, p["contact"], p["wheel_center"],
                                          state.spin_axis)
        power = (force @ motion.velocity_per_travel["contact"][i]
                 + moment @ motion.omega_per_travel["upright"][i])
        spring = loads.spring_force_N * _spring_speed(motion, i)
        assert abs(power - spring) <= 1e-9 * max(abs(power), scale), (power, spring)
        reported = {**loads.upright_joints, **loads.chassis_pickups}
        for link in mech.links:
            tension = loads.members_N[link.body]
            u = p[link.outer] - p[link.inner]
            u = u / np.linalg.norm(u)
            for end, sign in ((link.inner, 1.0), (link.outer, -1.0)):
                if end in reported:     # the end on the upright or on the chassis
                    np.testing.assert_allclose(reported[end].force_N, sign * tension * u,
                                               atol=1e-9 * scale)
        chassis = {n for n, b in mech.body_of.items() if b == "chassis"}
        mounted = {q for m in mech.mounts if m.side == "chassis" for q in m.points}
        link_ends = {e for link in mech.links for e in link.ends}
        force_ends = {e for ends in mech.members.values() for e in ends}
        # every chassis point that carries a load is reported
        assert (chassis & (mounted | link_ends | force_ends)) <= set(loads.chassis_pickups)


def uniform_compliances(corner, radial=4000.0, axial=900.0, link=25000.0) -> Compliances:
    """Bushings of the given rates at every chassis mount of the corner's
    mechanism (hinges, balls, arms on a universal joint; not the rack's
    guide or the bar's held lever), every two-force link elastic (``link``
    N/mm)."""
    mech = mechanism_of(Linkage(corner))
    top = mech.topology
    points = [q for m in mech.mounts if m.side == "chassis" and (
              m.kind in ("hinge", "ball") or m.body not in (top.rack_body, top.arb_body))
              for q in m.points]
    return Compliances({q: Bushing(radial, axial, 0.5, 2.0) for q in points},
                       link_rates_N_per_mm={link_.body: link for link_ in mech.links},
                       steering_N_per_mm=12000.0 if corner.steered else None)


def check_compliance_symmetry(corner, comp: Compliances | None = None, travel=TRAVEL) -> None:
    """Maxwell-Betti: the contact compliance is symmetric and not zero."""
    comp = uniform_compliances(corner) if comp is None else comp
    motion = Linkage(corner).solve_path(np.asarray(travel, dtype=float))
    scale = np.diag([1.0, 1.0, 1.0, 1e3, 1e3, 1e3])     # rad per N mm -> mm-like units
    for state in motion:
        G = scale @ contact_compliance(corner, state, comp) @ scale
        assert np.abs(G).max() > 0.0
        assert np.abs(G - G.T).max() <= 1e-9 * np.abs(G).max()


def check_force_derivatives(corner, index=(1, 4, 7), travel=TRAVEL, h=1e-4) -> None:
    """Jet statics: values equal the statics, derivatives central differences."""
    linkage = Linkage(corner)
    statics = Statics(linkage)
    motion = linkage.solve_path(np.asarray(travel, dtype=float))
    params = Parameters.of(corner)
    seeds = np.eye(len(params))[:, list(index)]
    jc = jet_corner(corner, seeds)
    jm = jet_motion(linkage, motion, jc)
    columns = force_columns(linkage, jc, motion, jm, [LOAD] * len(motion), statics.members,
                            statics.share)
    for name in statics.members:
        value = columns[f"{name}_N"]
        direct = [statics.solve(s, LOAD).members_N[name] for s in motion]
        np.testing.assert_allclose(value.v, direct, atol=1e-9 * (1 + np.abs(direct).max()))

    def members(values):
        c = params.corner(corner, values)
        lk = Linkage(c)
        st = Statics(lk)
        return np.array([[st.solve(s, LOAD).members_N[m] for m in statics.members]
                         for s in lk.solve_path(np.asarray(travel, dtype=float))])

    for k, i in enumerate(index):
        step = np.zeros(len(params))
        step[i] = h
        fd = (members(params.values + step) - members(params.values - step)) / (2 * h)
        exact = np.array([columns[f"{m}_N"].d[:, k] for m in statics.members]).T
        scale = max(np.abs(fd).max(), 1e-3)
        assert np.abs(exact - fd).max() <= 1e-6 * scale, (i, exact, fd)


def check_sensitivities(corner, columns=("camber_deg", "toe_deg"), index=(0, 5),
                        travel=(-10.0, 10.0), h=1.25e-4, atol=0.0) -> None:
    """Bump-sweep sensitivities vs central differences of re-solved sweeps:
    1e-6 relative to the largest difference quotient, plus ``atol`` (the
    round-off of the re-solves, per mm of the parameter)."""
    from suspkit import sweep
    from suspkit.study.sensitivity import bump_sensitivity

    sens = bump_sensitivity(corner, travel)
    params = Parameters.of(corner)
    for i in index:
        def table(step, i=i):
            values = params.values.copy()
            values[i] += step
            t = sweep.bump_sweep(params.corner(corner, values), travel)
            return np.array([t[c] for c in columns])

        fd = (table(h) - table(-h)) / (2 * h)
        for c, name in enumerate(columns):
            exact = sens.derivative[:, sens.columns.index(name), i]
            scale = max(np.abs(fd[c]).max(), 1e-6)
            assert np.abs(exact - fd[c]).max() <= 1e-6 * scale + atol, (name, i, exact, fd[c])


def check_link_adjuster(corner, link: str, delta_mm=0.8, column="toe_deg", end="outer") -> None:
    """A perturbed length of two-force link ``link`` is solved back."""
    from suspkit import sweep
    from suspkit.study.adjust import Adjuster, Target, adjusted_corner, solve_adjusters

    adjuster = Adjuster(f"{link}_length", "length", link, end=end)
    target = float(sweep.bump_sweep(corner, [0.0])[column][0])
    perturbed, _ = adjusted_corner(corner, [adjuster], [delta_mm])
    assert abs(float(sweep.bump_sweep(perturbed, [0.0])[column][0]) - target) > 1e-6
    result = solve_adjusters(perturbed, [adjuster], [Target(column, target)])
    assert not result.unreachable
    # lengthening is its own exact inverse; a slid pickup slides back along the
    # link's direction after the first slide (turned by it): within 1e-5
    tolerance = 1e-7 if end == "outer" else 1e-5 * delta_mm
    assert abs(result.values_mm[0] + delta_mm) < tolerance, result.values_mm
