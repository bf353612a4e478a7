"""The viser viewer: scene, sliders, readouts, camera presets, sweep plot and
hardpoint editing for one or two axles.

The viser scene is in metres, ISO frame (x forward, y left, z up); the GUI
shows mm and degrees. Every slider event re-solves the axles (warm start),
rebuilds the pure scene and sends poses only; the time this takes is kept in
``Viewer.last_update_ms``. A state that does not assemble leaves the last valid
picture and shows the solver's message in the GUI.
"""

from __future__ import annotations

import math
import threading
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import viser

from suspkit.errors import SuspkitInputError
from suspkit.fields import field
from suspkit.hardpoints import write_corner
from suspkit.linkage import Linkage
from suspkit.loads.arrows import force_arrows
from suspkit.loads.bushings import compliances_of
from suspkit.loads.cases import CaseLoad, loads_at
from suspkit.loads.compliance import CompliantLoads, compliant_from_rigid
from suspkit.loads.load import WheelLoad
from suspkit.loads.statics import Statics
from suspkit.sweep import bump_sweep
from suspkit.units import M_PER_MM
from suspkit.web.model import AxleModel, AxleState, axles_scene
from suspkit.web.render import SceneRenderer
from suspkit.web.stage import add_status_readouts_view, apply_camera, set_up_stage

PLOT_COLUMNS = ("camber_deg", "toe_deg", "caster_deg", "kpi_deg", "scrub_radius_mm",
                "mechanical_trail_mm", "half_track_change_mm", "roll_center_height_mm",
                "fvsa_mm", "spring_motion_ratio", "spring_length_mm")
# per-wheel readouts: (column, decimals shown live); words and units from suspkit.fields
READOUT_ROWS = (("camber_deg", 3), ("camber_ground_deg", 3), ("toe_deg", 3), ("caster_deg", 2),
                ("kpi_deg", 2), ("scrub_radius_mm", 1), ("mechanical_trail_mm", 1),
                ("half_track_change_mm", 2), ("spring_motion_ratio", 4),
                ("damper_motion_ratio", 4), ("arb_motion_ratio", 4))
CURVE_COLORS = ("#1f77b4", "#d62728")
PLAY_FRAME_S = 1.0 / 30.0
NO_LOAD, CUSTOM_LOAD = "none", "custom (Fx, Fy, Fz)"
ARROW_MM_PER_N = 0.05      # force arrows: 50 mm per kN


@dataclass(frozen=True)
class Ranges:
    """Slider ranges: bump travel (mm), roll (+-deg), rack (+-mm), sweep steps."""

    travel_mm: tuple[float, float] = (-50.0, 50.0)
    roll_deg: float = 5.0
    rack_mm: float = 30.0
    steps: int = 51


class Viewer:
    """A running viser server showing ``axles`` (one or two :class:`AxleModel`)."""

    def __init__(self, axles: list[AxleModel], title: str, host: str = "127.0.0.1",
                 port: int = 8080, ranges: Ranges = Ranges(),
                 load_cases: dict[str, dict[str, CaseLoad]] | None = None):
        """``load_cases``: case name -> axle name -> its left wheel's load, for
        the load-case selector (besides none and a custom contact force)."""
        self.axles = list(axles)
        self.load_cases = dict(load_cases or {})
        self._statics: dict[str, tuple[object, Statics]] = {}
        self.loads = {}
        self.title = title
        self.ranges = ranges
        self.travel_grid_mm = np.linspace(*ranges.travel_mm, ranges.steps)
        self.server = viser.ViserServer(host=host, port=port, label=title, verbose=False)
        self._lock = threading.RLock()
        self._play_thread: threading.Thread | None = None
        self.last_update_ms = float("nan")
        self.update_count = 0
        self.states: list[AxleState] = [m.solve() for m in self.axles]
        self._shown = (0.0, 0.0, 0.0)   # slider values the picture shows
        self._sweeps = [self._sweep(m) for m in self.axles]
        self._presets = set_up_stage(self.server, self.states)
        self.renderer = SceneRenderer(self.server.scene, self._scene())
        self._build_gui()
        self._refresh_gui()

    # -- scene -----------------------------------------------------------------
    def _scene(self):
        return axles_scene(self.axles, [self._drawn(m, s) for m, s in
                                        zip(self.axles, self.states, strict=True)])

    def _drawn(self, model: AxleModel, state: AxleState) -> AxleState:
        """The state as drawn: a compliant left corner with its displacements
        from the rigid pose scaled by the deformation slider."""
        loads = self.loads.get(model.name)
        if not isinstance(loads, CompliantLoads):
            return state
        scale = float(self.deform_slider.value)
        rigid = state.left
        points = {k: p + scale * (loads.points_mm[k] - p) for k, p in rigid.points_mm.items()}
        spin = rigid.spin_axis + scale * (loads.spin_axis - rigid.spin_axis)
        return replace(state, left=replace(rigid, points_mm=points,
                                           spin_axis=spin / np.linalg.norm(spin)))

    def _sweep(self, model: AxleModel):
        return bump_sweep(model.left_corner, self.travel_grid_mm)

    # -- GUI -------------------------------------------------------------------
    def _build_gui(self) -> None:
        gui = self.server.gui
        r = self.ranges
        with gui.add_folder("Motion"):
            self.travel_slider = gui.add_slider("Bump travel (mm)", min=r.travel_mm[0],
                                                max=r.travel_mm[1], step=0.5, initial_value=0.0)
            self.roll_slider = gui.add_slider("Roll (deg)", min=-r.roll_deg, max=r.roll_deg,
                                              step=0.05, initial_value=0.0)
            steered = any(m.left_corner.steered for m in self.axles)
            self.rack_slider = gui.add_slider("Rack (mm)", min=-r.rack_mm, max=r.rack_mm,
                                              step=0.5, initial_value=0.0, disabled=not steered)
            self.play_checkbox = gui.add_checkbox("Play bump sweep (loop)", initial_value=False)
        add_status_readouts_view(gui, self, self.apply_camera)
        with gui.add_folder("Sweep plot"):
            self.plot_column = gui.add_dropdown("Quantity", PLOT_COLUMNS,
                                                initial_value="camber_deg")
            self.plot = gui.add_uplot(self._plot_data(), self._plot_series(), aspect=1.4,
                                      title="bump sweep (left wheel) vs travel (mm)",
                                      scales=self._plot_scales())
        with gui.add_folder("Loads", expand_by_default=False):
            self.load_dropdown = gui.add_dropdown(
                "Load case", (NO_LOAD, CUSTOM_LOAD, *self.load_cases), initial_value=NO_LOAD)
            self.custom_load = gui.add_vector3("Custom Fx Fy Fz (N)", (0.0, 0.0, 3000.0),
                                               step=100.0)
            self.bushed_checkbox = gui.add_checkbox(
                "Compliant (bushings)", initial_value=False,
                disabled=all(compliances_of(m.left_corner).rigid for m in self.axles),
                hint="The compliant equilibrium of a corner with [bushings]: bushing forces "
                     "at the pickups, loaded camber and toe")
            self.deform_slider = gui.add_slider(
                "Deformation x", min=1.0, max=100.0, step=1.0, initial_value=20.0,
                disabled=self.bushed_checkbox.disabled,
                hint="The compliant left corner is drawn with its displacements from the "
                     "rigid pose times this")
            self.load_readout = gui.add_markdown("")
        with gui.add_folder("Hardpoints", expand_by_default=False):
            self.point_dropdown = gui.add_dropdown("Point", self._point_options())
            self.point_input = gui.add_vector3("Position (mm)", self._selected_point_mm(),
                                               step=0.5)
            self.drag_checkbox = gui.add_checkbox("Drag handle", initial_value=False)
            self.save_path = gui.add_text("Save as", "edited.toml")
            self.save_button = gui.add_button("Save hardpoint file")
        self._gizmo = None
        self._syncing_point = False

        for slider in (self.travel_slider, self.roll_slider, self.rack_slider):
            slider.on_update(lambda _e: self.set_state())
        self.play_checkbox.on_update(lambda _e: self._toggle_play())
        self.plot_column.on_update(lambda _e: self._refresh_plot(rescale=True))
        self.point_dropdown.on_update(lambda _e: self._select_point())
        self.point_input.on_update(lambda _e: self._point_typed())
        self.drag_checkbox.on_update(lambda _e: self._toggle_gizmo())
        self.save_button.on_click(lambda _e: self._save_clicked())
        self.load_dropdown.on_update(lambda _e: self.refresh_loads())
        self.custom_load.on_update(lambda _e: self.refresh_loads())
        self.bushed_checkbox.on_update(lambda _e: self.refresh_loads())
        self.deform_slider.on_update(lambda _e: self.refresh_loads())

    def apply_camera(self, view: str) -> None:
        """Move every connected client's camera to the preset ``view``."""
        apply_camera(self.server, self._presets, view)

    # -- state -----------------------------------------------------------------
    def set_state(self, travel_mm: float | None = None, roll_deg: float | None = None,
                  rack_mm: float | None = None) -> bool:
        """Solve every axle at the sliders' values (or the given ones) and redraw.

        Returns False (and keeps the last valid state) when the linkage cannot
        reach the state; the reason is shown in the GUI."""
        with self._lock:
            # read the sliders under the lock: a burst of queued events then
            # solves the latest values once and the rest return at once
            travel = self.travel_slider.value if travel_mm is None else travel_mm
            roll = self.roll_slider.value if roll_deg is None else roll_deg
            rack = self.rack_slider.value if rack_mm is None else rack_mm
            if (travel, roll, rack) == self._shown:
                return True
            start = time.perf_counter()
            try:
                states = [m.solve(travel, roll, rack) for m in self.axles]
            except SuspkitInputError as err:
                self.status.content = f"**Cannot reach this state:** {err}"
                return False
            self.states = states
            self._shown = (travel, roll, rack)
            self._redraw(start)
        return True

    def _redraw(self, start: float) -> None:
        """Send the current states' scene; time the event from ``start``."""
        self.refresh_loads(redraw=False)          # the compliant pose is drawn with it
        with self.server.atomic():
            self.renderer.update(self._scene())
        self.last_update_ms = 1e3 * (time.perf_counter() - start)
        self.update_count += 1
        self.status.content = ""
        self._refresh_gui()

    def _refresh_gui(self) -> None:
        s0 = self.states[0]
        head = "| | " + " | ".join(f"{m.name} L | {m.name} R" for m in self.axles) + " |"
        rule = "|---|" + "---|---|" * len(self.axles)
        rows = [head, rule]
        for key, digits in READOUT_ROWS:
            if any(f"{key}_left" not in s.readouts for s in self.states):
                continue
            cells = " | ".join(f"{s.readouts[f'{key}_left']:.{digits}f} | "
                               f"{s.readouts[f'{key}_right']:.{digits}f}" for s in self.states)
            spec = field(key)
            rows.append(f"| {spec.label} {('(' + spec.unit + ')') if spec.unit else ''} | "
                        f"{cells} |")
        rc = "  \n".join(
            f"RC {m.name}: height {s.readouts['roll_center_height_mm']:.1f} mm, "
            f"lateral {s.readouts['roll_center_lateral_mm']:+.1f} mm"
            for m, s in zip(self.axles, self.states, strict=True))
        timing = (f"state: travel {s0.travel_mm:+.1f} mm, roll {s0.roll_deg:+.2f} deg, "
                  f"rack {s0.rack_mm:+.1f} mm" + update_text(self.last_update_ms))
        self.readouts.content = "\n".join(rows) + "\n\n" + rc + "  \n" + timing
        self._refresh_plot()

    # -- loads -----------------------------------------------------------------
    def _statics_of(self, model: AxleModel) -> Statics:
        """The statics of the axle's left corner (rebuilt after a hardpoint edit)."""
        corner = model.left_corner
        held = self._statics.get(model.name)
        if held is None or held[0] is not corner:
            held = (corner, Statics(Linkage(corner)))
            self._statics[model.name] = held
        return held[1]

    def _wheel_load(self, model: AxleModel, state: AxleState, statics: Statics) -> WheelLoad:
        case = self.load_dropdown.value
        if case == CUSTOM_LOAD:
            return WheelLoad(*(float(v) for v in self.custom_load.value))
        return loads_at(self.load_cases[case][model.name], state.motion.left, 0, statics.linkage)

    def refresh_loads(self, redraw: bool = True) -> None:
        """Statics of each axle's left corner at the shown state under the chosen
        load: member and pickup forces as arrows, member forces in a table; the
        compliant corners' pose redrawn (unless ``redraw`` is False: the caller
        draws the scene)."""
        with self._lock:
            chosen = self.load_dropdown.value != NO_LOAD
            self.loads = {}
            bushed = {}
            rows = ["| member (+ tension) | " + " | ".join(m.name for m in self.axles) + " |",
                    "|---|" + "---|" * len(self.axles)]
            for model, state in zip(self.axles, self.states, strict=True):
                name = f"/loads/{model.name}"
                if not chosen or model.name not in self.load_cases.get(
                        self.load_dropdown.value, {model.name: None}):
                    self.server.scene.add_line_segments(name, np.zeros((0, 2, 3)),
                                                        np.zeros((0, 2, 3)), visible=False)
                    continue
                statics = self._statics_of(model)
                loads = statics.solve(state.left, self._wheel_load(model, state, statics))
                comp = compliances_of(model.left_corner)
                if self.bushed_checkbox.value and not comp.rigid:
                    loads = compliant_from_rigid(model.left_corner, state.left, comp, loads)
                    bushed[model.name] = loads
                self.loads[model.name] = loads
                arrows = force_arrows(loads, self._drawn(model, state).left.points_mm,
                                      ARROW_MM_PER_N)
                colors = np.repeat(arrows.colors[:, None, :], 2, axis=1)
                self.server.scene.add_line_segments(
                    name, (arrows.segments_mm * M_PER_MM).astype(np.float32), colors,
                    thickness=3.0, thickness_units="screen")
            if self.loads:
                members = list(next(iter(self.loads.values())).members_N)
                rows += [f"| {k} N | " + " | ".join(
                    f"{self.loads[m.name].members_N[k]:+.0f}" if m.name in self.loads else "-"
                    for m in self.axles) + " |" for k in members]
                rows += [f"| {k} deg (bushed) | " + " | ".join(
                    f"{getattr(bushed[m.name], k + '_deg'):+.3f}" if m.name in bushed else "-"
                    for m in self.axles) + " |" for k in ("camber", "toe") if bushed]
                self.load_readout.content = "\n".join(rows) + (
                    "\n\nleft wheel; arrows: force on the chassis (black; the bushings' "
                    "forces when compliant), tire force (green), members red = tension, "
                    "blue = compression; 50 mm per kN")
            else:
                self.load_readout.content = ""
            if redraw:
                self.renderer.update(self._scene())

    def _plot_series(self):
        series = [{"label": "travel (mm)"}]
        for i, m in enumerate(self.axles):
            color = CURVE_COLORS[i % len(CURVE_COLORS)]
            series.append({"label": m.name, "stroke": color, "width": 2,
                           "points": {"show": False}})
            series.append({"label": f"{m.name} now", "stroke": color, "width": 0,
                           "points": {"show": True, "size": 9, "fill": color}})
        return tuple(series)

    def _plot_data(self) -> tuple[np.ndarray, ...]:
        key = self.plot_column.value
        travel = float(self.states[0].travel_mm)
        x = np.union1d(self.travel_grid_mm, [travel])
        data = [x]
        for sweep, state in zip(self._sweeps, self.states, strict=True):
            curve = np.interp(x, self.travel_grid_mm, sweep.columns[key])
            marker = np.full(len(x), np.nan)
            marker[np.searchsorted(x, travel)] = state.readouts.get(f"{key}_left",
                                                                    state.readouts.get(key))
            data += [curve, marker]
        return tuple(data)

    def _plot_scales(self) -> dict:
        """uPlot scales with an explicit y range: uPlot's auto-range fails on the
        NaN gaps of the marker series."""
        key = self.plot_column.value
        values = np.concatenate([s.columns[key] for s in self._sweeps])
        values = values[np.isfinite(values)]
        lo, hi = (float(values.min()), float(values.max())) if len(values) else (-1.0, 1.0)
        pad = max(0.06 * (hi - lo), 1e-3 * max(abs(lo), abs(hi)), 1e-3)
        return {"x": {"time": False, "auto": True},
                "y": {"auto": False, "range": (lo - pad, hi + pad)}}

    def _refresh_plot(self, rescale: bool = False) -> None:
        if rescale:
            self.plot.scales = self._plot_scales()
        self.plot.data = self._plot_data()

    # -- play ------------------------------------------------------------------
    def _toggle_play(self) -> None:
        if self.play_checkbox.value and self._play_thread is None:
            self._play_thread = threading.Thread(target=self._play_loop, daemon=True)
            self._play_thread.start()

    def _play_loop(self) -> None:
        grid = np.concatenate([self.travel_grid_mm, self.travel_grid_mm[-2:0:-1]])
        i = int(np.argmin(np.abs(grid - self.travel_slider.value)))
        while self.play_checkbox.value:
            i = (i + 1) % len(grid)
            self.travel_slider.value = float(grid[i])
            time.sleep(PLAY_FRAME_S)
        self._play_thread = None

    # -- hardpoint editing -----------------------------------------------------
    def _point_options(self) -> tuple[str, ...]:
        return tuple(f"{m.name}: {p}" for m in self.axles for p in m.left_corner.points)

    def _split(self, option: str) -> tuple[int, str]:
        axle, point = option.split(": ", 1)
        return [m.name for m in self.axles].index(axle), point

    def _selected_point_mm(self) -> tuple[float, float, float]:
        option = getattr(self, "point_dropdown", None)
        i, point = self._split(self._point_options()[0] if option is None else option.value)
        return tuple(float(v) for v in self.axles[i].left_corner.points[point])

    def _select_point(self) -> None:
        self._show_point(self._selected_point_mm())
        self._place_gizmo()

    def _show_point(self, xyz_mm) -> None:
        """Put a value in the position field without treating it as an edit."""
        self._syncing_point = True
        try:
            self.point_input.value = tuple(float(v) for v in xyz_mm)
        finally:
            self._syncing_point = False

    def _point_typed(self) -> None:
        if not self._syncing_point:
            self.edit_point(self.point_dropdown.value, self.point_input.value)

    def edit_point(self, option: str, xyz_mm) -> bool:
        """Move a left-corner hardpoint (the right side follows as its mirror),
        rebuild and re-solve. Returns False and restores the last valid point
        when the file would be invalid or the linkage cannot reach the state."""
        i, point = self._split(option)
        if self.point_dropdown.value != option:
            self.point_dropdown.value = option
        old = self.axles[i]
        xyz = np.asarray(xyz_mm, dtype=float)
        if np.array_equal(xyz, old.left_corner.points[point]):
            return True
        with self._lock:
            try:
                start = time.perf_counter()
                model = AxleModel(old.left_corner.with_points(**{point: xyz}), old.name)
                state = model.solve(*self.states[i].slider_values)
                sweep = self._sweep(model)
            except SuspkitInputError as err:
                self.status.content = f"**Hardpoint not accepted:** {err}"
                self._show_point(old.left_corner.points[point])
                self._place_gizmo()
                return False
            self.axles[i], self._sweeps[i], self.states[i] = model, sweep, state
            self._redraw(start)
            self._refresh_plot(rescale=True)
        return True

    def _toggle_gizmo(self) -> None:
        if self.drag_checkbox.value and self._gizmo is None:
            self._gizmo = self.server.scene.add_transform_controls(
                "/hardpoint_gizmo", scale=0.15, disable_rotations=True)
            self._gizmo.on_update(lambda _e: self._gizmo_moved())
            self._place_gizmo()
        elif not self.drag_checkbox.value and self._gizmo is not None:
            self._gizmo.remove()
            self._gizmo = None

    def _place_gizmo(self) -> None:
        if self._gizmo is not None:
            self._gizmo.position = np.asarray(self._selected_point_mm()) * M_PER_MM

    def _gizmo_moved(self) -> None:
        xyz = np.round(np.asarray(self._gizmo.position) / M_PER_MM, 2)
        if self.edit_point(self.point_dropdown.value, xyz):
            self._show_point(xyz)

    def save_as(self, path: Path) -> Path:
        """Write the (edited) left corner of the selected point's axle as a hardpoint file."""
        i, _ = self._split(self.point_dropdown.value)
        inputs = tuple(Path(a.left_corner.source) for a in self.axles if a.left_corner.source)
        write_corner(self.axles[i].left_corner, path, option="Save as", inputs=inputs)
        self.status.content = f"Saved {path}"
        return path

    def _save_clicked(self) -> None:
        try:
            self.save_as(Path(self.save_path.value))
        except SuspkitInputError as err:
            self.status.content = f"**Not saved:** {err}"

    def stop(self) -> None:
        self.play_checkbox.value = False
        self.server.stop()


def update_text(update_ms: float) -> str:
    """The readout's timing: the last update's time, nothing before the first
    (the opening state is solved before any slider moved)."""
    return f"; update {update_ms:.1f} ms" if math.isfinite(update_ms) else ""
