"""The solver's kinematics kernel (suspkit.linkage.kernel), compiled and
interpreted, against Pinocchio's own functions on the same model: forward
kinematics, the world joint Jacobian, the loop-closure system (loop points by
Pinocchio's CONTACT_3D constraints, the travel row from the wheel center on the
upright) and integrate, at random configurations of every shipped corner; and
the two implementations against each other over whole paths."""

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from suspkit.hardpoints import load_corner
from suspkit.linkage import Linkage, backend

HP = Path(__file__).resolve().parent.parent / "hardpoints"
FILES = ["ecoprt_front.toml", "ecoprt_rear.toml", "macpherson_hatchback.toml",
         "pushrod_fsae.toml", "pullrod_fsae.toml", "sla_upper_spring.toml",
         "multilink_5link_rear.toml", "multilink_virtual_kingpin_front.toml",
         "trailing_arm_e30.toml"]


def _joint_jacobian(data, linkage: Linkage) -> np.ndarray:
    """Pinocchio's world joint Jacobian as (6, nv) (a one-joint model gives (6,))."""
    return np.asarray(data.J).reshape(6, linkage.nv)


def _pinocchio_system(linkage: Linkage, q: np.ndarray, travel: float, rack: float):
    """(placements, joint Jacobian, system Jacobian, residual) by Pinocchio."""
    pl = linkage.pin
    model, data = pl.model, pl.data
    pin.computeJointJacobians(model, data, q)
    n_loop = 3 * len(linkage.topology.loops)
    residual = np.zeros(linkage.nv)
    for k, (cm, cd) in enumerate(zip(pl.constraint_models, pl.constraint_datas, strict=True)):
        cm.calc(model, data, cd)
        residual[3 * k:3 * k + 3] = cd.oMc1.translation - cd.oMc2.translation
    system = np.zeros((linkage.nv, linkage.nv))
    if n_loop:                                     # a trailing arm may close no loop
        system[:n_loop] = pin.getConstraintsJacobian(model, data, pl.constraint_models,
                                                     pl.constraint_datas)
    wheel = linkage.topology.wheel_body            # the upright, or a trailing arm
    upright = data.oMi[pl.joint_id[wheel]]
    wc = upright.act(linkage.corner.wheel_center_mm - pl.origin_mm[wheel])
    residual[n_loop] = wc[2] - linkage.corner.wheel_center_mm[2] - travel
    # z row of the wheel center's velocity: v + w x p over the upright's joints
    J = _joint_jacobian(data, linkage) * pl.support_mask[wheel]
    system[n_loop] = J[2] + wc[1] * J[3] - wc[0] * J[4]
    if linkage.topology.rack_body is not None:
        jid = pl.joint_id[linkage.topology.rack_body]
        residual[n_loop + 1] = q[model.idx_qs[jid]] - rack
        system[n_loop + 1, model.idx_vs[jid]] = 1.0
    return data, system, residual


CODES = {"interpreted": lambda: backend._interpreted, "compiled": backend.compiled}


@pytest.mark.parametrize("code", CODES)
@pytest.mark.parametrize("name", FILES)
def test_kernel_equals_pinocchio(name, code):
    kernel = CODES[code]()
    linkage = Linkage(load_corner(HP / name))
    model = linkage.pin.model
    rng = np.random.default_rng(1)
    steered = linkage.topology.rack_body is not None
    for _ in range(4):
        q = pin.integrate(model, linkage.pin.q_design, rng.normal(scale=0.15, size=linkage.nv))
        travel, rack = rng.normal(scale=20.0), rng.normal(scale=8.0) if steered else 0.0
        res2 = linkage._evaluate(q, travel, rack, kernel)
        data, system, residual = _pinocchio_system(linkage, q, travel, rack)
        for k, spec in enumerate(linkage.topology.joints):
            placement = data.oMi[linkage.pin.joint_id[spec.body]]
            np.testing.assert_allclose(linkage._rotation[k], placement.rotation, atol=1e-14)
            np.testing.assert_allclose(linkage._translation[k], placement.translation,
                                       atol=1e-11)
        np.testing.assert_allclose(linkage._jac, _joint_jacobian(data, linkage), atol=1e-11)
        np.testing.assert_allclose(linkage._A, system, atol=1e-11)
        np.testing.assert_allclose(-linkage._minus_r, residual, atol=1e-11)
        assert res2 == pytest.approx(residual @ residual, rel=1e-12, abs=1e-20)
        v = rng.normal(scale=0.3, size=linkage.nv)
        out = np.empty(model.nq)
        kind, _parent, iq, iv, _nvj = linkage._structure
        kernel.integrate(kind, iq, iv, q, v, out)
        np.testing.assert_allclose(out, pin.integrate(model, q, v), atol=1e-15)


@pytest.mark.parametrize("name", FILES)
def test_interpreted_and_compiled_paths_agree(name, monkeypatch):
    """The same code run both ways: every point of a bump (and steer) path and
    its steering axis within 1e-9 mm, the same Newton iterations."""
    corner = load_corner(HP / name)
    travel = np.linspace(-45.0, 45.0, 7)
    rack = np.linspace(-10.0, 10.0, 7) if corner.steered else 0.0
    motions, axes = {}, {}
    for mode in ("interpreted", "compiled"):
        monkeypatch.setenv("SUSPKIT_KERNEL", mode)
        motions[mode] = Linkage(corner).solve_path(travel, rack)
        axes[mode] = motions[mode].steering_axis_mm      # computed in this mode
    a, b = motions["interpreted"], motions["compiled"]
    for got, want in zip(axes["interpreted"], axes["compiled"], strict=True):
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-9)
    for point in a.points_mm:
        np.testing.assert_allclose(a.points_mm[point], b.points_mm[point], rtol=0, atol=1e-9,
                                   err_msg=point)
    np.testing.assert_array_equal(a.iterations, b.iterations)


def test_kernel_choice(monkeypatch):
    monkeypatch.delenv("SUSPKIT_KERNEL", raising=False)
    monkeypatch.setattr(backend, "_expected", None)
    assert backend.kernel() is backend.compiled()          # a script, a study: compiled
    backend.expect_states(backend.INTERPRETED_BELOW - 1)
    assert backend.kernel() is backend._interpreted        # a small CLI job
    backend.expect_states(backend.INTERPRETED_BELOW)
    assert backend.kernel() is backend.compiled()
    monkeypatch.setenv("SUSPKIT_KERNEL", "interpreted")
    assert backend.kernel() is backend._interpreted
    monkeypatch.setenv("SUSPKIT_KERNEL", "compiled")
    backend.expect_states(1)
    assert backend.kernel() is backend.compiled()
