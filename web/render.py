"""Push a :class:`~suspkit.web.scene.Scene` into a viser scene, then update poses only.

The viser scene is in metres (ISO frame, z up); the scene data is in mm.
Tubes, coils, joints and markers are batched instanced meshes (one message
each per update), wheels are one trimesh each (pose updates), construction
lines one line-segment node. Works on ``server.scene`` and on a client's scene.
"""

from __future__ import annotations

import numpy as np

from suspkit.units import M_PER_MM
from suspkit.web import geometry
from suspkit.web.scene import Scene, Segments, Spheres

LINE_THICKNESS_M = 0.004


def segment_poses(seg: Segments):
    """(positions_m, wxyzs, scales_m) of unit tubes/coils for ``seg``."""
    pos, wxyz, scale = geometry.segment_transforms(seg.start_mm, seg.end_mm, seg.radius_mm)
    return (pos * M_PER_MM).astype(np.float32), wxyz.astype(np.float32), \
        (scale * M_PER_MM).astype(np.float32)


def sphere_poses(sph: Spheres):
    """(positions_m, scales_m) of unit spheres; a NaN center gives scale 0 at the origin."""
    hidden = ~np.all(np.isfinite(sph.center_mm), axis=1)
    pos = np.where(hidden[:, None], 0.0, sph.center_mm) * M_PER_MM
    scale = np.where(hidden, 0.0, sph.radius_mm) * M_PER_MM
    return pos.astype(np.float32), scale.astype(np.float32)


def line_points(seg: Segments) -> np.ndarray:
    """(N, 2, 3) metres; a segment with a NaN end collapses onto the origin."""
    pts = np.stack([seg.start_mm, seg.end_mm], axis=1)
    hidden = ~np.all(np.isfinite(pts), axis=(1, 2))
    pts = np.where(hidden[:, None, None], 0.0, pts)
    return (pts * M_PER_MM).astype(np.float32)


class SceneRenderer:
    """Owns the viser nodes of one scene topology under ``root``."""

    def __init__(self, scene_api, scene: Scene, root: str = "/suspkit"):
        self.api = scene_api
        self.root = root
        tube, sphere, coil = geometry.unit_tube(), geometry.unit_sphere(), geometry.unit_coil()

        def batch(name, mesh, colors, count, **kw):
            return scene_api.add_batched_meshes_simple(
                f"{root}/{name}", mesh.vertices.astype(np.float32),
                mesh.faces.astype(np.uint32), np.tile([1.0, 0.0, 0.0, 0.0], (count, 1)),
                np.zeros((count, 3)), batched_scales=np.zeros((count, 3)),
                batched_colors=colors, lod="off", cast_shadow=False, receive_shadow=False, **kw)

        self.tubes = batch("tubes", tube, scene.tubes.color, len(scene.tubes.names))
        self.coils = batch("coils", coil, scene.coils.color, len(scene.coils.names), side="double")
        self.joints = batch("joints", sphere, scene.joints.color, len(scene.joints.names))
        self.markers = batch("markers", sphere, scene.markers.color, len(scene.markers.names))
        self.wheels = []
        for i, name in enumerate(scene.wheels.names):
            mesh = geometry.wheel_mesh(scene.wheels.radius_mm[i], scene.wheels.width_mm[i])
            mesh.apply_scale(M_PER_MM)
            self.wheels.append(scene_api.add_mesh_trimesh(
                f"{root}/wheels/{name.replace('/', '_')}", mesh, cast_shadow=False,
                receive_shadow=False))
        line_colors = np.repeat(scene.lines.color[:, None, :], 2, axis=1)
        self.lines = scene_api.add_line_segments(
            f"{root}/construction", line_points(scene.lines), line_colors,
            thickness=LINE_THICKNESS_M)
        self.labels = [
            scene_api.add_label(f"{root}/labels/{name.replace('/', '_')}",
                                name.rsplit("/", 1)[-1], visible=False, font_screen_scale=0.7)
            for name in scene.joints.names]
        self._labels_visible = False
        self.update(scene)

    def update(self, scene: Scene) -> None:
        """Move every node to ``scene`` (same topology as at construction)."""
        for handle, seg in ((self.tubes, scene.tubes), (self.coils, scene.coils)):
            pos, wxyz, scale = segment_poses(seg)
            handle.batched_positions, handle.batched_wxyzs, handle.batched_scales = pos, wxyz, scale
        for handle, sph in ((self.joints, scene.joints), (self.markers, scene.markers)):
            pos, scale = sphere_poses(sph)
            handle.batched_positions = pos
            handle.batched_scales = np.repeat(scale[:, None], 3, axis=1)
        wheel_wxyz = geometry.axis_transform(scene.wheels.spin_axis)
        for i, handle in enumerate(self.wheels):
            handle.position = scene.wheels.center_mm[i] * M_PER_MM
            handle.wxyz = wheel_wxyz[i]
        self.lines.points = line_points(scene.lines)
        if self._labels_visible:
            self._place_labels(scene)
        self._last = scene

    def _place_labels(self, scene: Scene) -> None:
        for label, center in zip(self.labels, scene.joints.center_mm, strict=True):
            label.position = center * M_PER_MM

    def set_construction_visible(self, visible: bool) -> None:
        self.lines.visible = visible
        self.markers.visible = visible

    def set_labels_visible(self, visible: bool) -> None:
        self._labels_visible = visible
        if visible:
            self._place_labels(self._last)
        for label in self.labels:
            label.visible = visible

    def remove(self) -> None:
        for handle in (self.tubes, self.coils, self.joints, self.markers, self.lines,
                       *self.wheels, *self.labels):
            handle.remove()
