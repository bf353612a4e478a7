"""PNG plots of a simulation (roll, lateral acceleration, yaw rate, tire loads, and
a model's own) and its ``report.html``."""

from __future__ import annotations

from pathlib import Path

from matplotlib.figure import Figure

from suspkit.dynamics.model import CORNERS
from suspkit.dynamics.results import SimulationResult
from suspkit.report import PNG_COMPRESS_LEVEL

#: The summary entries the report's table shows, in order (``summary()`` keys).
REPORT_KEYS = ("duration_s", "max_roll_deg", "steady_roll_deg", "steady_lateral_accel_g",
               "steady_yaw_rate_deg_s", "max_lateral_accel_g", "max_yaw_rate_deg_s",
               "min_longitudinal_accel_g", "first_lift_off_s", "first_lift_off_wheel",
               "rollover", "rollover_s")

PLOTS = {
    "roll.png": (("roll_deg",), "roll angle (deg, + = left side up)"),
    "lateral_accel.png": (("ay_g",), "lateral acceleration (g)"),
    "yaw_rate.png": (("yaw_rate_deg_s",), "yaw rate (deg/s)"),
    "tire_loads.png": (tuple(f"fz_{c}_N" for c in CORNERS), "vertical tire load (N)"),
}


def write_plots(result: SimulationResult, out_dir: Path) -> list[Path]:
    """One PNG per entry of :data:`PLOTS` and of the model's own ``result.meta["plots"]``
    (same form, with an optional third item: the signal on the x axis instead of
    time), with the lift-off / rollover times marked on the time plots."""
    written = []
    for filename, entry in {**PLOTS, **result.meta.get("plots", {})}.items():
        signals, label = entry[:2]
        x_name = entry[2] if len(entry) > 2 else "time_s"
        t = result[x_name]
        fig = Figure(figsize=(7, 3.6), dpi=110)      # no pyplot: no global backend switch
        ax = fig.subplots()
        for name in signals:
            ax.plot(t, result[name], label=name)
        for when, what, style in ((result.first_lift_off_s, "first lift-off", ":"),
                                  (result.rollover_s, "rollover", "--")):
            if when is not None and x_name == "time_s":
                ax.axvline(when, color="k", linestyle=style, linewidth=0.8, label=what)
        ax.set_xlabel("time (s)" if x_name == "time_s" else x_name)
        ax.set_ylabel(label)
        ax.set_title(f"{result.meta['vehicle']}: {result.meta['description']}", fontsize=9)
        ax.grid(True, alpha=0.3)
        if len(signals) > 1 or result.first_lift_off_s is not None:
            ax.legend(fontsize=7)
        fig.tight_layout()
        path = out_dir / filename
        fig.savefig(path, pil_kwargs={"compress_level": PNG_COMPRESS_LEVEL})
        written.append(path)
    return written


def report_html(result: SimulationResult, summary: dict, plots: list[Path],
                data_files: list[str]) -> str:
    """The run's ``report.html`` in the reports' one style (:mod:`suspkit.report`): the
    run's meta, the summary's headline numbers, every plot embedded, the data files."""
    import html

    from suspkit.report import page_html, png_img_html

    meta = {k: result.meta[k] for k in ("vehicle", "description", "solver", "frame")
            if k in result.meta}
    meta["model"] = summary.get("model", "")
    rows = ["<h2>Summary</h2><table><tr><th>quantity</th><th>value</th></tr>"]
    for key in REPORT_KEYS:
        value = summary.get(key)
        text = f"{value:.4g}" if isinstance(value, float) else str(value)
        rows.append(f'<tr><td>{html.escape(key)}</td><td class="num">{html.escape(text)}'
                    "</td></tr>")
    rows.append("</table>")
    figures = [f"<h2>{html.escape(path.stem.replace('_', ' '))}</h2>"
               + png_img_html(path.read_bytes(), path.stem) for path in plots]
    title = f"{result.meta['vehicle']}: {result.meta['description']}"
    return page_html(title, meta, [*rows, *figures], data_files)
