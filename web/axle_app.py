"""The viser viewer of a dependent axle (an axle file, docs/axles.md): the
axle drawn from its main-path solve (:mod:`suspkit.web.axle_scene`), posed by
a bump and a roll slider, with the axle's readouts (the sweep columns of the
state, :func:`suspkit.axle_sweep.axle_columns`) and the camera presets.

The viser scene is in metres, ISO frame (x forward, y left, z up); the GUI
shows mm and degrees. Every slider event re-solves the axle, rebuilds the pure
scene and sends poses only (``last_update_ms``). A state the axle cannot
reach leaves the last valid picture and shows the solver's message.
"""

from __future__ import annotations

import threading
import time

import viser

from suspkit.errors import SuspkitInputError
from suspkit.fields import field
from suspkit.web.app import Ranges, update_text
from suspkit.web.model import DependentAxleModel, DependentAxleState
from suspkit.web.render import SceneRenderer
from suspkit.web.stage import add_status_readouts_view, apply_camera, set_up_stage

# readouts: (column of axle_columns, its number format); a per-wheel column shows its
# _left and _right values; words and units from suspkit.fields
READOUT_ROWS = (("roll_center_height_mm", ".1f"), ("roll_center_lateral_mm", ".1f"),
                ("roll_steer_deg_per_deg", ".4f"), ("roll_camber_deg_per_deg", ".4f"),
                ("lateral_shift_mm", ".2f"), ("axle_yaw_deg", ".3f"), ("axle_pitch_deg", ".3f"),
                ("axle_roll_deg", ".3f"), ("camber_deg", ".3f"),
                ("wheel_center_x_change_mm", ".2f"), ("spring_motion_ratio", ".4f"),
                ("damper_motion_ratio", ".4f"), ("upper_bind_mm", ".3f"),
                ("closure_residual_mm", ".1e"))


def readout_table(state: DependentAxleState) -> str:
    """The readouts of ``state`` as a markdown table (left | right, or one value
    for an axle quantity), the rows whose columns the state has."""
    values = state.readouts
    rows = ["| quantity | left | right |", "|---|---|---|"]
    for key, fmt in READOUT_ROWS:
        spec = field(key)
        words = f"{spec.label} ({spec.unit})" if spec.unit else spec.label
        if key in values:
            rows.append(f"| {words} | {values[key]:{fmt}} | |")
        elif f"{key}_left" in values:
            rows.append(f"| {words} | {values[key + '_left']:{fmt}} | "
                        f"{values[key + '_right']:{fmt}} |")
    return "\n".join(rows)


class AxleFileViewer:
    """A running viser server showing one :class:`DependentAxleModel`."""

    def __init__(self, model: DependentAxleModel, title: str, host: str = "127.0.0.1",
                 port: int = 8080, ranges: Ranges = Ranges()):
        self.model = model
        self.title = title
        self.ranges = ranges
        self.server = viser.ViserServer(host=host, port=port, label=title, verbose=False)
        self._lock = threading.RLock()
        self.last_update_ms = float("nan")
        self.update_count = 0
        self.state = model.solve()
        self._shown = (0.0, 0.0)
        self._presets = set_up_stage(self.server, [self.state])
        self.renderer = SceneRenderer(self.server.scene, model.scene(self.state))
        gui = self.server.gui
        with gui.add_folder("Motion"):
            self.travel_slider = gui.add_slider("Bump travel (mm)", min=ranges.travel_mm[0],
                                                max=ranges.travel_mm[1], step=0.5,
                                                initial_value=0.0)
            self.roll_slider = gui.add_slider("Roll (deg)", min=-ranges.roll_deg,
                                              max=ranges.roll_deg, step=0.05, initial_value=0.0)
        add_status_readouts_view(gui, self,
                                 lambda view: apply_camera(self.server, self._presets, view))
        for slider in (self.travel_slider, self.roll_slider):
            slider.on_update(lambda _e: self.set_state())
        self._refresh_gui()

    def set_state(self, travel_mm: float | None = None, roll_deg: float | None = None) -> bool:
        """Solve the axle at the sliders' values (or the given ones) and redraw.
        Returns False (the last valid state kept, the reason shown) where the
        axle cannot reach the state."""
        with self._lock:
            travel = self.travel_slider.value if travel_mm is None else travel_mm
            roll = self.roll_slider.value if roll_deg is None else roll_deg
            if (travel, roll) == self._shown:
                return True
            start = time.perf_counter()
            try:
                state = self.model.solve(travel, roll)
            except SuspkitInputError as err:
                self.status.content = f"**Cannot reach this state:** {err}"
                return False
            self.state, self._shown = state, (travel, roll)
            with self.server.atomic():
                self.renderer.update(self.model.scene(state))
            self.last_update_ms = 1e3 * (time.perf_counter() - start)
            self.update_count += 1
            self.status.content = ""
            self._refresh_gui()
        return True

    def _refresh_gui(self) -> None:
        s = self.state
        self.readouts.content = (readout_table(s) + f"\n\nstate: travel {s.travel_mm:+.1f} mm, "
                                 f"roll {s.roll_deg:+.2f} deg" + update_text(self.last_update_ms))

    def stop(self) -> None:
        self.server.stop()
