"""Assemble a Pinocchio model and its loop-closure constraints from a
:class:`~suspkit.linkage.topology.Topology`.

The chassis is Pinocchio's universe (fixed). Every joint frame has the identity
rotation at its design position, so ``pin.neutral(model)`` is the design pose.
Loop closures are 3-D point constraints (``RigidConstraintModel`` CONTACT_3D,
LOCAL_WORLD_ALIGNED). Lengths in mm.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from suspkit.linkage.topology import CHASSIS, Topology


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
    """Build the Pinocchio model, data and constraints of a topology."""
    model = pin.Model()
    joint_id = {CHASSIS: 0}
    origin = _origins(topology)
    written = {}
    for spec in topology.joints:
        parent = spec.parent
        offset = spec.origin_mm - origin[parent]
        joint_id[spec.body] = model.addJoint(joint_id[parent], _joint_model(spec.kind, spec.axes),
                                             pin.SE3(_IDENTITY, offset), spec.body)
        written[spec.body] = _joint_key(offset, spec.axes)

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

    support_mask = {CHASSIS: np.zeros(model.nv, dtype=bool)}
    for body, jid in joint_id.items():
        if jid == 0:
            continue
        mask = np.zeros(model.nv, dtype=bool)
        j = jid
        while j != 0:
            mask[model.idx_vs[j]:model.idx_vs[j] + model.nvs[j]] = True
            j = model.parents[j]
        support_mask[body] = mask
    return PinocchioLinkage(
        model=model, data=model.createData(), constraint_models=constraint_models,
        constraint_datas=constraint_datas, joint_id=joint_id, origin_mm=origin,
        support_mask=support_mask, q_design=pin.neutral(model), written=written)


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
