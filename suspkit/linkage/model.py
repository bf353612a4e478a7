"""Assemble a Pinocchio model and its loop-closure constraints from a
:class:`~suspkit.linkage.topology.Topology`, and the model's numbering of the
joint coordinates (:func:`numbering`) without Pinocchio.

The chassis is Pinocchio's universe (fixed). Every joint frame has the identity
rotation at its design position, so ``pin.neutral(model)`` is the design pose.
Loop closures are 3-D point constraints (``RigidConstraintModel`` CONTACT_3D,
LOCAL_WORLD_ALIGNED). Lengths in mm.

Pinocchio (about 0.25 s to import) is imported when a model is assembled: the
solve itself runs the kinematics kernel (:mod:`suspkit.linkage.kernel`) on the
numbering alone, so a small job (``suspkit validate``) never loads it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from suspkit.linkage.topology import CHASSIS, Topology

if TYPE_CHECKING:
    import pinocchio as pin

# per joint kind: (nq, nv) and the neutral configuration (the design pose: a unit
# quaternion x, y, z, w for the ball joint), as Pinocchio's joint models have them
JOINT_COORDINATES = {
    "revolute": (1, 1, (0.0,)),       # JointModelRevoluteUnaligned
    "prismatic": (1, 1, (0.0,)),      # JointModelPrismaticUnaligned
    "spherical": (4, 3, (0.0, 0.0, 0.0, 1.0)),
    "universal": (2, 2, (0.0, 0.0)),
}


@dataclass(frozen=True)
class Numbering:
    """The coordinates of a topology's joints as its Pinocchio model numbers them
    (joints added in topology order, ids 1..J, the chassis 0): per joint (topology
    order) its configuration and velocity offsets and sizes; ``joint_id``, body
    name -> joint id; ``origin_mm``, body name -> joint origin at design (world, mm;
    the chassis at 0); ``support_mask``, body name -> bool (nv,) of the joints
    moving it; ``q_design`` the design pose (``pin.neutral``). :func:`assemble`
    checks it against the model it builds."""

    idx_q: tuple[int, ...]
    idx_v: tuple[int, ...]
    nv_joint: tuple[int, ...]
    nq: int
    nv: int
    joint_id: dict[str, int]
    origin_mm: dict[str, np.ndarray]
    support_mask: dict[str, np.ndarray]
    q_design: np.ndarray


def numbering(topology: Topology) -> Numbering:
    """The :class:`Numbering` of ``topology``'s joints (no Pinocchio)."""
    joint_id = {CHASSIS: 0}
    idx_q, idx_v, nv_joint, neutral = [], [], [], []
    for k, spec in enumerate(topology.joints):
        nq, nv, q0 = JOINT_COORDINATES[spec.kind]
        idx_q.append(len(neutral))
        idx_v.append(sum(nv_joint))
        nv_joint.append(nv)
        neutral.extend(q0)
        joint_id[spec.body] = k + 1
    n_v = sum(nv_joint)
    parent = {spec.body: spec.parent for spec in topology.joints}
    support_mask = {CHASSIS: np.zeros(n_v, dtype=bool)}
    for spec in topology.joints:
        mask = np.zeros(n_v, dtype=bool)
        body = spec.body
        while body != CHASSIS:
            k = joint_id[body] - 1
            mask[idx_v[k]:idx_v[k] + nv_joint[k]] = True
            body = parent[body]
        support_mask[spec.body] = mask
    return Numbering(tuple(idx_q), tuple(idx_v), tuple(nv_joint), len(neutral), n_v,
                     joint_id, _origins(topology), support_mask, np.array(neutral))


@dataclass
class PinocchioLinkage:
    model: pin.Model
    data: pin.Data
    constraint_models: pin.StdVec_RigidConstraintModel
    constraint_datas: pin.StdVec_RigidConstraintData
    joint_id: dict[str, int]          # body name -> joint id (chassis = 0)
    origin_mm: dict[str, np.ndarray]  # body name -> joint origin at design (world)
    support_mask: dict[str, np.ndarray]  # body name -> bool (nv,) of the joints moving it
    q_design: np.ndarray
    # the geometry last written into the model (body -> (placement, axes) and loop
    # point -> placements, as bytes), so that an update rewrites only what moved
    written: dict[str, tuple[bytes, bytes]]


_IDENTITY = np.eye(3)   # every joint and loop frame's rotation (pin.SE3 copies it)


def _joint_model(kind: str, axes: tuple[np.ndarray, ...]):
    import pinocchio as pin

    if kind == "revolute":
        return pin.JointModelRevoluteUnaligned(axes[0])
    if kind == "prismatic":
        return pin.JointModelPrismaticUnaligned(axes[0])
    if kind == "spherical":
        return pin.JointModelSpherical()
    if kind == "universal":
        return pin.JointModelUniversal(axes[0], axes[1])
    raise ValueError(f"unknown joint kind {kind}")


def _origins(topology: Topology) -> dict[str, np.ndarray]:
    """Body name -> its joint origin at design (world, mm); the chassis at 0."""
    origin = {CHASSIS: np.zeros(3)}
    for spec in topology.joints:
        origin[spec.body] = np.asarray(spec.origin_mm, dtype=float)
    return origin


def _loop_offsets(loop, origin: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """The loop point in the frames of its two bodies' joints (identity rotation), mm."""
    point = loop.position_mm
    return point - origin[loop.body_a], point - origin[loop.body_b]


def _joint_key(offset: np.ndarray, axes: tuple[np.ndarray, ...]) -> tuple[bytes, bytes]:
    """A joint's placement offset and axes, bit for bit."""
    return offset.tobytes(), b"".join(np.asarray(a, dtype=float).tobytes() for a in axes)


def assemble(topology: Topology) -> PinocchioLinkage:
    """Build the Pinocchio model, data and constraints of a topology (its
    numbering checked against :func:`numbering`'s)."""
    import pinocchio as pin

    model = pin.Model()
    joint_id = {CHASSIS: 0}
    numbers = numbering(topology)
    origin = numbers.origin_mm
    written = {}
    for spec in topology.joints:
        parent = spec.parent
        offset = spec.origin_mm - origin[parent]
        joint_id[spec.body] = model.addJoint(joint_id[parent], _joint_model(spec.kind, spec.axes),
                                             pin.SE3(_IDENTITY, offset), spec.body)
        written[spec.body] = _joint_key(offset, spec.axes)
    ids = [joint_id[spec.body] for spec in topology.joints]
    if (joint_id != numbers.joint_id or (model.nq, model.nv) != (numbers.nq, numbers.nv)
            or [model.idx_qs[j] for j in ids] != list(numbers.idx_q)
            or [model.idx_vs[j] for j in ids] != list(numbers.idx_v)
            or [model.nvs[j] for j in ids] != list(numbers.nv_joint)
            or not np.array_equal(pin.neutral(model), numbers.q_design)):
        raise RuntimeError("the Pinocchio model numbers its joints unlike numbering()")

    constraint_models = pin.StdVec_RigidConstraintModel()
    for loop in topology.loops:
        offset_a, offset_b = _loop_offsets(loop, origin)
        constraint_models.append(pin.RigidConstraintModel(
            pin.ContactType.CONTACT_3D, model, joint_id[loop.body_a], pin.SE3(_IDENTITY, offset_a),
            joint_id[loop.body_b], pin.SE3(_IDENTITY, offset_b),
            pin.ReferenceFrame.LOCAL_WORLD_ALIGNED))
        written[loop.point] = offset_a.tobytes(), offset_b.tobytes()
    constraint_datas = pin.StdVec_RigidConstraintData()
    for cm in constraint_models:
        constraint_datas.append(cm.createData())

    return PinocchioLinkage(
        model=model, data=model.createData(), constraint_models=constraint_models,
        constraint_datas=constraint_datas, joint_id=joint_id, origin_mm=dict(origin),
        support_mask=numbers.support_mask, q_design=pin.neutral(model), written=written)


def same_structure(a: Topology, b: Topology) -> bool:
    """Both topologies have the same bodies, joint kinds, parents, loops and
    point carriers (so one's Pinocchio model can take the other's geometry in
    place)."""
    def joints(t: Topology) -> list:
        return [(j.body, j.parent, j.kind, len(j.axes)) for j in t.joints]

    def loops(t: Topology) -> list:
        return [(lp.point, lp.body_a, lp.body_b) for lp in t.loops]

    return (a.point_body == b.point_body and a.rack_body == b.rack_body
            and joints(a) == joints(b) and loops(a) == loops(b))


def update_geometry(linkage: PinocchioLinkage, topology: Topology) -> None:
    """Rewrite ``linkage``'s joint placements, joint axes and loop placements
    (and ``origin_mm``) for ``topology``, which must have the linkage's
    structure (:func:`same_structure`); only those that changed (bit for bit)
    are written. The model then equals a fresh :func:`assemble` of
    ``topology`` value for value. The data and constraint data objects are
    kept (references into them stay valid): every evaluation overwrites them,
    except the per-joint data of jointed axes, which is remade when the axes
    change."""
    import pinocchio as pin

    model, written = linkage.model, linkage.written
    origin = _origins(topology)
    for spec in topology.joints:
        offset = spec.origin_mm - origin[spec.parent]
        placement, axes = key = _joint_key(offset, spec.axes)
        was_placement, was_axes = written[spec.body]
        if key == (was_placement, was_axes):
            continue
        jid = linkage.joint_id[spec.body]
        if placement != was_placement:
            model.jointPlacements[jid] = pin.SE3(_IDENTITY, offset)
        if axes != was_axes:
            old = model.joints[jid]
            new = _joint_model(spec.kind, spec.axes)
            new.setIndexes(old.id, old.idx_q, old.idx_v, old.idx_vExtended)
            model.joints[jid] = new
            # a joint's data holds its motion subspace, made from the axes at creation
            linkage.data.joints[jid] = new.createData()
        written[spec.body] = key
    for cm, loop in zip(linkage.constraint_models, topology.loops, strict=True):
        offset_a, offset_b = _loop_offsets(loop, origin)
        key = offset_a.tobytes(), offset_b.tobytes()
        was_a, was_b = written[loop.point]
        if key[0] != was_a:
            cm.joint1_placement = pin.SE3(_IDENTITY, offset_a)
        if key[1] != was_b:
            cm.joint2_placement = pin.SE3(_IDENTITY, offset_b)
        written[loop.point] = key
    linkage.origin_mm.update(origin)
