"""The stage shared by the live viewer and the HTML export: lights, ground
grid and camera presets sized to the axles shown (metres, ISO frame, z up)."""

from __future__ import annotations

import numpy as np
import viser

from suspkit.web.model import AxleState
from suspkit.web.render import M_PER_MM

VIEWS = ("front", "side", "top", "iso")


def extent_m(states: list[AxleState]) -> tuple[np.ndarray, float]:
    """(center, span) in metres of the wheel centers of ``states``; the center
    sits at half the wheel-center height, the span adds a margin of 0.6 m."""
    centers = np.concatenate([s.wheel_centers_mm for s in states])
    lo, hi = centers.min(0), centers.max(0)
    target = 0.5 * (lo + hi) * M_PER_MM
    target[2] = 0.5 * float(hi[2]) * M_PER_MM
    return target, float(np.max(hi - lo)) * M_PER_MM + 0.6


def camera_presets(target_m: np.ndarray, span_m: float) -> dict[str, tuple[np.ndarray,
                                                                          np.ndarray]]:
    """Camera (position, look-at) in metres for each of ``VIEWS``: front looks
    rearward from ahead of the car, side from the left, top straight down, iso
    from front-left-above."""
    d = 1.05 * span_m
    offsets = {"front": (d, 0.0, 0.0), "side": (0.0, d, 0.0), "top": (-1e-3 * d, 0.0, d),
               "iso": (0.75 * d, 0.75 * d, 0.55 * d)}
    return {name: (target_m + np.array(off), target_m.copy()) for name, off in offsets.items()}


def set_up_stage(server: viser.ViserServer, states: list[AxleState]) -> dict:
    """Lights (no environment map, no shadows: fast in software WebGL), a
    ground grid at z = 0 under the axles and the iso initial camera. Returns
    the camera presets."""
    scene = server.scene
    scene.set_up_direction("+z")
    scene.configure_environment_map(hdri=None)
    scene.configure_default_lights(cast_shadow=False)
    target, span = extent_m(states)
    scene.add_grid("/ground", width=span + 1.0, height=span + 1.0,
                   position=(target[0], target[1], 0.0), cell_size=0.1, section_size=0.5,
                   plane_color=(235, 238, 240), plane_opacity=0.6, shadow_opacity=0.0)
    presets = camera_presets(target, span)
    server.initial_camera.position, server.initial_camera.look_at = presets["iso"]
    server.initial_camera.up = (0.0, 0.0, 1.0)
    return presets


def apply_camera(server: viser.ViserServer, presets: dict, view: str) -> None:
    """Move every connected client's camera to the preset ``view`` of ``presets``."""
    position, look_at = presets[view]
    for client in server.get_clients().values():
        with client.atomic():
            client.camera.up_direction = (0.0, 0.0, 1.0)
            client.camera.position = position
            client.camera.look_at = look_at


def add_status_readouts_view(gui, owner, on_camera) -> None:
    """The GUI rows both viewers share, in order: a status line, the
    "Readouts" folder and the "View" folder (construction lines and labels
    on/off, camera presets), set on ``owner`` as ``status``, ``readouts``,
    ``lines_checkbox``, ``labels_checkbox``, ``camera_buttons``; the
    checkboxes act on ``owner.renderer``, a camera button calls
    ``on_camera(view)`` with the view's lower-case name."""
    owner.status = gui.add_markdown("")
    with gui.add_folder("Readouts"):
        owner.readouts = gui.add_markdown("")
    with gui.add_folder("View"):
        owner.lines_checkbox = gui.add_checkbox("Construction lines", initial_value=True)
        owner.labels_checkbox = gui.add_checkbox("Labels", initial_value=False)
        owner.camera_buttons = gui.add_button_group("Camera", ("Front", "Side", "Top", "Iso"))
    owner.lines_checkbox.on_update(
        lambda _e: owner.renderer.set_construction_visible(owner.lines_checkbox.value))
    owner.labels_checkbox.on_update(
        lambda _e: owner.renderer.set_labels_visible(owner.labels_checkbox.value))
    owner.camera_buttons.on_click(lambda e: on_camera(e.target.value.lower()))
