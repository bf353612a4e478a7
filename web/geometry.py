"""Trimesh geometry builders and placement maths for the viewer.

Meshes are built once in a local frame and placed per state by a transform
(position, wxyz quaternion, per-axis scale), so a slider event only sends
poses, never new meshes. Local frames:

- unit tube: a cylinder of radius 1 and length 1 along local z, centerd on the
  origin (ends at z = -0.5 and z = +0.5);
- unit sphere: radius 1 at the origin;
- unit coil: a helix of radius 1 along local z from z = -0.5 to +0.5;
- wheel: tire and rim of the given radius and width (mm), spin axis local y,
  centerd on the wheel center.

Quaternions are (w, x, y, z), the convention viser uses.
"""

from __future__ import annotations

import numpy as np
import trimesh

_Z = np.array([0.0, 0.0, 1.0])
_Y = np.array([0.0, 1.0, 0.0])


def quat_from_to(src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """Shortest-arc unit quaternions (N, 4) wxyz rotating unit ``src`` onto ``dst`` (N, 3).

    ``dst`` need not be unit length; a zero vector gives the identity. For an
    obtuse angle the rotation is composed as src -> -dst (a small, well
    conditioned arc) followed by a half turn about an axis perpendicular to
    ``dst``, so nearly opposite vectors stay exact.
    """
    dst = np.atleast_2d(np.asarray(dst, dtype=float))
    src = np.asarray(src, dtype=float) / np.linalg.norm(src)
    norm = np.linalg.norm(dst, axis=1, keepdims=True)
    unit = np.divide(dst, norm, out=np.tile(src, (len(dst), 1)), where=norm > 0)
    obtuse = unit @ src < 0.0
    target = np.where(obtuse[:, None], -unit, unit)
    w = 1.0 + target @ src
    xyz = np.cross(src, target)
    quat = np.column_stack([w, xyz])
    quat /= np.linalg.norm(quat, axis=1, keepdims=True)
    if np.any(obtuse):
        u = unit[obtuse]
        helper = np.where((np.abs(u[:, 1]) < 0.9)[:, None], _Y, _Z)
        perp = np.cross(u, helper)
        perp /= np.linalg.norm(perp, axis=1, keepdims=True)
        w1, v1 = quat[obtuse, 0], quat[obtuse, 1:]
        # (0, perp) * (w1, v1): the half turn about perp after the small arc
        quat[obtuse, 0] = -np.einsum("ni,ni->n", perp, v1)
        quat[obtuse, 1:] = w1[:, None] * perp + np.cross(perp, v1)
    return quat


def rotate(quat_wxyz: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Rotate vectors ``v`` (N, 3) by unit quaternions (N, 4) wxyz."""
    quat_wxyz = np.atleast_2d(quat_wxyz)
    w = quat_wxyz[:, :1]
    u = quat_wxyz[:, 1:]
    v = np.atleast_2d(v)
    t = 2.0 * np.cross(u, v)
    return v + w * t + np.cross(u, t)


def segment_transforms(start: np.ndarray, end: np.ndarray, radius: np.ndarray):
    """Place unit tubes/coils between ``start`` and ``end`` (N, 3), radius (N,).

    Returns ``(positions (N, 3), wxyzs (N, 4), scales (N, 3))``: the unit
    z-segment maps onto start -> end with cross-section ``radius``; a zero-length
    segment gets zero scale along its axis. Same length unit in as out.
    """
    start = np.atleast_2d(np.asarray(start, dtype=float))
    end = np.atleast_2d(np.asarray(end, dtype=float))
    delta = end - start
    length = np.linalg.norm(delta, axis=1)
    radius = np.broadcast_to(np.asarray(radius, dtype=float), length.shape)
    scales = np.column_stack([radius, radius, length])
    return 0.5 * (start + end), quat_from_to(_Z, delta), scales


def axis_transform(axis: np.ndarray) -> np.ndarray:
    """Quaternions (N, 4) turning the wheel mesh's local y (spin axis) onto ``axis`` (N, 3)."""
    return quat_from_to(_Y, axis)


def unit_tube(sections: int = 16) -> trimesh.Trimesh:
    """Cylinder of radius 1, length 1 along z, centerd on the origin."""
    return trimesh.creation.cylinder(radius=1.0, height=1.0, sections=sections)


def unit_sphere(subdivisions: int = 2) -> trimesh.Trimesh:
    """Icosphere of radius 1 at the origin."""
    return trimesh.creation.icosphere(subdivisions=subdivisions, radius=1.0)


def unit_coil(turns: float = 6.0, wire_ratio: float = 0.12, samples_per_turn: int = 24,
              sections: int = 8) -> trimesh.Trimesh:
    """Helical coil spring: radius 1 along z from -0.5 to +0.5, wire radius ``wire_ratio``.

    The wire is swept along the helix in the helix' Frenet frame (the inward
    normal is radial, so the frame is exact and twist-free).
    """
    t = np.linspace(0.0, 1.0, int(turns * samples_per_turn) + 1)
    angle = 2.0 * np.pi * turns * t
    center = np.column_stack([np.cos(angle), np.sin(angle), t - 0.5])
    tangent = np.column_stack([-np.sin(angle) * 2.0 * np.pi * turns,
                               np.cos(angle) * 2.0 * np.pi * turns, np.ones_like(t)])
    tangent /= np.linalg.norm(tangent, axis=1, keepdims=True)
    normal = np.column_stack([np.cos(angle), np.sin(angle), np.zeros_like(t)])
    binormal = np.cross(tangent, normal)
    ring = np.linspace(0.0, 2.0 * np.pi, sections, endpoint=False)
    offsets = (np.cos(ring)[None, :, None] * normal[:, None, :]
               + np.sin(ring)[None, :, None] * binormal[:, None, :])
    vertices = (center[:, None, :] + wire_ratio * offsets).reshape(-1, 3)
    i = np.arange(len(t) - 1)[:, None] * sections
    j = np.arange(sections)[None, :]
    a, b = i + j, i + (j + 1) % sections
    c, d = a + sections, b + sections
    faces = np.concatenate([np.stack([a, b, d], -1).reshape(-1, 3),
                            np.stack([a, d, c], -1).reshape(-1, 3)])
    return trimesh.Trimesh(vertices=vertices, faces=faces, process=False)


def wheel_mesh(radius_mm: float, width_mm: float, sections: int = 48) -> trimesh.Trimesh:
    """Tire (dark) and rim (grey) in mm, spin axis local y, centerd on the wheel center.

    The tire section spans 62-100 % of ``radius_mm``; the rim disc is slightly
    narrower than the tire. Colours are vertex colours (they survive the HTML
    export, face colours do not).
    """
    tire = trimesh.creation.annulus(r_min=0.62 * radius_mm, r_max=radius_mm,
                                    height=width_mm, sections=sections)
    rim = trimesh.creation.cylinder(radius=0.62 * radius_mm, height=0.8 * width_mm,
                                    sections=sections)
    hub = trimesh.creation.cylinder(radius=0.15 * radius_mm, height=1.05 * width_mm,
                                    sections=sections // 2)
    parts = [(tire, (40, 40, 44)), (rim, (175, 178, 186)), (hub, (110, 112, 120))]
    for mesh, rgb in parts:
        mesh.visual.vertex_colors = np.tile([*rgb, 255], (len(mesh.vertices), 1))
    wheel = trimesh.util.concatenate([m for m, _ in parts])
    to_y = trimesh.geometry.align_vectors(_Z, _Y)
    wheel.apply_transform(to_y)
    return wheel


def line_at_height(lower_mm: np.ndarray, upper_mm: np.ndarray,
                   height_mm: float) -> np.ndarray | None:
    """Where the line lower -> upper meets the horizontal plane z = ``height_mm``.

    Used for the steering axis' ground point: the ground under a wheel is the
    plane through its contact point. None when the line is horizontal.
    """
    dz = upper_mm[2] - lower_mm[2]
    if abs(dz) < 1e-9:
        return None
    return lower_mm + (upper_mm - lower_mm) * ((height_mm - lower_mm[2]) / dz)
