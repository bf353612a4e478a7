"""Exports of the viewer's scene: a self-contained HTML playback of the bump
sweep (viser's scene serializer, opens from ``file://`` without a server) and
a GLB of one pose (trimesh). Both in metres, ISO frame (x forward, y left, z up).
"""

from __future__ import annotations

import contextlib
import io
import socket
from pathlib import Path

import numpy as np
import trimesh
import viser

from suspkit.errors import SuspkitInputError
from suspkit.files import check_output_file, write_output_file
from suspkit.web import geometry
from suspkit.web.model import AxleModel, axles_scene
from suspkit.web.render import M_PER_MM, SceneRenderer, segment_poses, sphere_poses
from suspkit.web.scene import Scene, Segments
from suspkit.web.stage import set_up_stage

FRAME_S = 1.0 / 20.0


def free_port(host: str = "127.0.0.1") -> int:
    """A TCP port that is free on ``host`` right now."""
    with socket.socket() as sock:
        sock.bind((host, 0))
        return sock.getsockname()[1]


def sweep_html(axles: list[AxleModel], travel_mm: np.ndarray, frame_s: float = FRAME_S) -> str:
    """Self-contained HTML that plays the bump sweep ``travel_mm`` forth and back.

    Built on a private viser server on 127.0.0.1 (stopped afterwards) with the
    viewer's stage (iso camera); each state is one recorded frame ``frame_s`` long.
    """
    with contextlib.redirect_stdout(io.StringIO()):   # viser prints its URL banner
        server = viser.ViserServer(host="127.0.0.1", port=free_port(), verbose=False)
    try:
        path = np.concatenate([travel_mm, travel_mm[-2:0:-1]])
        states = [m.solve(float(path[0])) for m in axles]
        set_up_stage(server, states)
        renderer = SceneRenderer(server.scene, axles_scene(axles, states))
        serializer = server.get_scene_serializer()
        for k, travel in enumerate(path):
            if k:     # the first frame is the state the renderer was built with
                renderer.update(axles_scene(axles, [m.solve(float(travel)) for m in axles]))
            serializer.insert_sleep(frame_s)
        return serializer.as_html()
    finally:
        with contextlib.redirect_stdout(io.StringIO()):
            server.stop()


def _placed(mesh: trimesh.Trimesh, position_m, wxyz, scale_m, rgb) -> trimesh.Trimesh:
    out = mesh.copy()
    out.apply_scale(np.broadcast_to(np.asarray(scale_m, dtype=float), (3,)))
    matrix = trimesh.transformations.quaternion_matrix(np.asarray(wxyz, dtype=float))
    matrix[:3, 3] = position_m
    out.apply_transform(matrix)
    out.visual.vertex_colors = np.tile([*rgb, 255], (len(out.vertices), 1)).astype(np.uint8)
    return out


def _segment_meshes(unit: trimesh.Trimesh, seg: Segments) -> dict[str, trimesh.Trimesh]:
    pos, wxyz, scale = segment_poses(seg)
    return {seg.names[i]: _placed(unit, pos[i], wxyz[i], scale[i], seg.color[i])
            for i in range(len(seg.names)) if scale[i, 2] > 0.0}


def pose_glb(scene: Scene) -> bytes:
    """GLB bytes of one pose: tubes, springs, joints, markers and wheels (metres),
    each a node named as in the scene (joints ``.../joint/<point>``)."""
    meshes = _segment_meshes(geometry.unit_tube(), scene.tubes)
    meshes.update({f"{k}/coil": v for k, v in
                   _segment_meshes(geometry.unit_coil(), scene.coils).items()})
    sphere = geometry.unit_sphere()
    for spheres, kind in ((scene.joints, "joint"), (scene.markers, "marker")):
        pos, radius = sphere_poses(spheres)
        for i, name in enumerate(spheres.names):
            if radius[i] > 0.0:
                prefix, point = name.rsplit("/", 1)
                meshes[f"{prefix}/{kind}/{point}"] = _placed(
                    sphere, pos[i], (1.0, 0.0, 0.0, 0.0), radius[i], spheres.color[i])
    wxyz = geometry.axis_transform(scene.wheels.spin_axis)
    for i, name in enumerate(scene.wheels.names):
        wheel = geometry.wheel_mesh(scene.wheels.radius_mm[i], scene.wheels.width_mm[i])
        wheel.apply_scale(M_PER_MM)
        matrix = trimesh.transformations.quaternion_matrix(wxyz[i])
        matrix[:3, 3] = scene.wheels.center_mm[i] * M_PER_MM
        wheel.apply_transform(matrix)
        meshes[name] = wheel
    out = trimesh.Scene()
    for name, mesh in meshes.items():
        out.add_geometry(mesh, geom_name=name, node_name=name)
    return out.export(file_type="glb")


def check_export(path: Path, *, force: bool = False, inputs: tuple[Path, ...] = ()) -> None:
    """Refuse an export path before any work: a suffix other than .html / .glb, or a
    file the overwrite policy (:mod:`suspkit.files`) does not let it replace."""
    if path.suffix.lower() not in (".html", ".glb"):
        raise SuspkitInputError("export file must end in .html or .glb", source=str(path))
    check_output_file(path, option="--export", force=force, inputs=inputs)


def write_export(path: str | Path, axles: list[AxleModel], travel_grid_mm: np.ndarray,
                 pose: tuple[float, float, float] = (0.0, 0.0, 0.0), *,
                 force: bool = False) -> Path:
    """Write ``path`` by its suffix: ``.html`` (sweep playback) or ``.glb`` (the
    pose (travel_mm, roll_deg, rack_mm)), atomically, under the overwrite policy."""
    path = Path(path)
    check_export(path, force=force)
    if path.suffix.lower() == ".html":
        data = sweep_html(axles, travel_grid_mm).encode()
    else:
        data = pose_glb(axles_scene(axles, [m.solve(*pose) for m in axles]))
    return write_output_file(path, data, option="--export", force=force)
